//! The law comparison of any model on its non-linear plant: every law of the registry at
//! every corner, tuned by the paper's protocol (Hooke-Jeeves from its box's corners, centre
//! and defaults) under the bound's limits, against passive and the model's clairvoyant
//! optimum. The share of the passive-to-optimum gap a law closes is
//! `(f_passive - f) / (f_passive - f*)`.

use super::clairvoyant::{optimum, ModelOptimum, OptimumLimits};
use super::VehicleModel;
use crate::analysis::clairvoyant::TravelLimit;
use crate::error::{readable, Result};
use crate::model::laws::{LawInfo, LawSpec};
use crate::model::DamperSetting;
use crate::optimize::HookeJeevesOptions;
use crate::paper::tunable::at_edges;
use crate::paper::tuning::search_from_starts;
use crate::paper::{law_pairs_of, law_starts, Measure, RunLimits, SearchMap, INFEASIBLE};
use crate::SystemKind;

/// The limits every law is tuned under, as the bound's, and the laws compared.
#[derive(Debug, Clone, PartialEq)]
pub struct LawSetup {
    /// The travel limit of every corner (passive's peak over every corner by default).
    pub travel: TravelLimit,
    /// `F_z >= 0` at every wheel.
    pub contact: bool,
    /// `|D| <= force_limit` at every corner, N.
    pub force_limit: Option<f64>,
    /// The interval over which the optimum holds its forces, s.
    pub dt: f64,
    /// The laws compared (every law of the registry where `None`).
    pub laws: Option<Vec<&'static LawInfo>>,
    /// The variable damper's range of every semi-active law (the vehicle's default where a
    /// bound is `None`).
    pub damper: DamperSetting,
}

/// The columns of the comparison's rows, as the CLI's CSV names them.
pub const MODEL_LAW_COLUMNS: [&str; 11] = [
    "law",
    "system",
    "parameters",
    "at_edge",
    "f",
    "gap_closed",
    "max_suspension_travel_m",
    "min_contact_force_N",
    "peak_device_force_N",
    "active_constraints",
    "note",
];

/// One row: a law tuned on one system at every corner, passive, or the optimum.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelLawRow {
    /// The law's name (`passive`, `clairvoyant`).
    pub law: &'static str,
    /// The system it runs on.
    pub system: SystemKind,
    /// Its tuned parameters by the model's names (`front_bs`).
    pub parameters: Vec<(String, f64)>,
    /// The parameters tuned to an edge of their box, and which.
    pub at_edge: Vec<(String, &'static str)>,
    /// What it gives against the limits (NaN where it failed).
    pub measure: Measure,
    /// `(f_passive - f) / (f_passive - f*)`.
    pub gap_closed: f64,
    /// The limits within 1 % of binding, or violated.
    pub active_constraints: Vec<&'static str>,
    /// Every limit holds.
    pub feasible: bool,
    /// What the row needs said: why it failed, or what it is.
    pub note: String,
}

/// The comparison: passive, a row per law and system, and the optimum.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelLawComparison {
    /// The limits every law was tuned under, the travel limit resolved.
    pub limits: RunLimits,
    /// The passive reference.
    pub passive: ModelLawRow,
    /// Every law on each of its controlled systems, tuned.
    pub rows: Vec<ModelLawRow>,
    /// The clairvoyant optimum under the same limits.
    pub optimum: ModelOptimum,
    /// The optimum as a row (its measure at the nodes).
    pub optimum_row: ModelLawRow,
}

/// Progress: `(rows done, rows in all, the law just done, its system)`.
pub type ModelLawObserver<'a> = dyn FnMut(usize, usize, &str, SystemKind) + 'a;

/// Tune every law at every corner of `model` on its road under `limits` and measure it, the
/// rows on all cores; a law whose tuning fails is a row that says why.
pub fn compare_laws(
    model: &dyn VehicleModel,
    limits: &LawSetup,
    opts: &HookeJeevesOptions,
    mut observer: Option<&mut ModelLawObserver<'_>>,
) -> Result<ModelLawComparison> {
    model.check()?;
    DamperSetting::given(limits.damper.c_min, limits.damper.c_max)?;
    let passive_model = model.on_system(SystemKind::Passive);
    let passive = passive_model.measure_at(&[])?;
    // The rattle space is passive's peak as every row measures it; with end stops, the stops'
    // free travel on the bound, and the stops themselves on the rows.
    let stops = model
        .hardware()
        .map(|h| h.stops.clone())
        .unwrap_or_default();
    let (travel_setting, rows_limited) = limits.travel.with_stops(&stops)?;
    let travel = match travel_setting {
        TravelLimit::PassivePeak => TravelLimit::Given(passive.peak_travel),
        given => given,
    };
    // The optimum runs on the linear plant, which holds no stop: it keeps inside their free
    // travel instead.
    let unstopped = model.hardware().and_then(|h| {
        model.with_hardware(&crate::model::Hardware {
            stops: Default::default(),
            ..h.clone()
        })
    });
    let optimum = optimum(
        unstopped.as_deref().unwrap_or(model),
        &OptimumLimits {
            dt: limits.dt,
            travel,
            contact: limits.contact,
            force_limit: limits.force_limit,
        },
    )?;
    let run_limits = RunLimits {
        travel: optimum
            .travel_limit
            .symmetric_limit()
            .filter(|_| rows_limited),
        contact: limits.contact,
        force: limits.force_limit,
    };
    let reference = Reference {
        limits: run_limits,
        f_passive: passive.f,
        f_star: optimum.f_star,
        inside_stops: !rows_limited && optimum.travel_limit.any(),
    };
    let pairs = law_pairs_of(limits.laws.as_deref());
    let tune = |&(info, system): &(&'static LawInfo, SystemKind)| {
        law_row(model, info, system, limits.damper, &reference, opts)
    };
    let rows = crate::parallel::map_observed(&pairs, tune, &mut |n, i| {
        if let Some(o) = observer.as_deref_mut() {
            o(n, pairs.len(), pairs[i].0.name, pairs[i].1);
        }
    });
    let optimum_row = reference.row(
        "clairvoyant",
        SystemKind::Active,
        Vec::new(),
        Vec::new(),
        optimum_measure(model, &optimum),
        &format!(
            "the bound: the best force at every corner on the linear plant with the road known, under the same limits (F_z >= 0 at its nodes where the contact limit is set){}; replayed on it eight times finer f = {}",
            crate::paper::inside_the_stops(&run_limits, optimum.travel_limit),
            readable(optimum.replay_f)
        ),
    );
    Ok(ModelLawComparison {
        limits: run_limits,
        passive: reference.row(
            "passive",
            SystemKind::Passive,
            Vec::new(),
            Vec::new(),
            passive,
            "the reference",
        ),
        rows,
        optimum,
        optimum_row,
    })
}

/// What a row is measured against: the limits, passive's objective and the optimum's.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Reference {
    /// The limits, the travel limit resolved.
    pub limits: RunLimits,
    /// Whether end stops set the rattle space: the bound keeps inside their free travel, and
    /// the rows meet the stops.
    pub inside_stops: bool,
    /// Passive's objective on the same road.
    pub f_passive: f64,
    /// The clairvoyant optimum's `f*` under the same limits.
    pub f_star: f64,
}

impl Reference {
    fn row(
        &self,
        law: &'static str,
        system: SystemKind,
        parameters: Vec<(String, f64)>,
        at_edge: Vec<(String, &'static str)>,
        measure: Measure,
        note: &str,
    ) -> ModelLawRow {
        ModelLawRow {
            law,
            system,
            parameters,
            at_edge,
            measure,
            gap_closed: (self.f_passive - measure.f) / (self.f_passive - self.f_star),
            active_constraints: self.limits.active(&measure),
            feasible: self.limits.violation(&measure) == 0.0,
            note: note.to_string(),
        }
    }
}

/// `info` on `system` with the damper range `damper` at every corner of `model`, tuned under
/// `reference`'s limits and measured; a tuning that fails is a row that says why.
pub fn law_row(
    model: &dyn VehicleModel,
    info: &'static LawInfo,
    system: SystemKind,
    damper: DamperSetting,
    reference: &Reference,
    opts: &HookeJeevesOptions,
) -> ModelLawRow {
    let m = model.with_law(LawSpec::with_defaults(info), system, damper);
    match tuned(&*m, info, &reference.limits, opts) {
        Ok((x, measure, at_edge)) => {
            let names = m.parameter_names();
            let row = reference.row(
                info.name,
                system,
                names.into_iter().zip(x).collect(),
                at_edge,
                measure,
                "",
            );
            if row.gap_closed > 1.0 {
                let past_the_stops = reference.inside_stops && row.measure.stop_contacts > 0;
                ModelLawRow {
                    note: if past_the_stops {
                        "below the active optimum f*, which keeps inside the end stops' free travel, while this law's run meets the stops"
                    } else {
                        "below the active optimum f*, which is a bound on the linear plant only"
                    }
                    .into(),
                    ..row
                }
            } else {
                row
            }
        }
        Err(e) => ModelLawRow {
            feasible: false,
            ..reference.row(
                info.name,
                system,
                Vec::new(),
                Vec::new(),
                Measure::failed(),
                &e.to_string(),
            )
        },
    }
}

/// The best point of the searches from the box's corners, centre and the law's defaults, by
/// Deb's rule, with its measure and the parameters at an edge.
#[allow(clippy::type_complexity)]
fn tuned(
    m: &dyn VehicleModel,
    info: &LawInfo,
    limits: &RunLimits,
    opts: &HookeJeevesOptions,
) -> Result<(Vec<f64>, Measure, Vec<(String, &'static str)>)> {
    let names = m.parameter_names();
    if names.is_empty() {
        return Ok((Vec::new(), m.measure_at(&[])?, Vec::new()));
    }
    let bounds = m.tuning_box()?;
    let mut starts = law_starts(&bounds);
    let default = m.values();
    if !starts.contains(&default) {
        starts.push(default);
    }
    // The law's coordinates at every corner.
    let per_corner = SearchMap::of(info).references;
    let map = SearchMap {
        references: (0..names.len())
            .map(|i| per_corner[i % per_corner.len()])
            .collect(),
    };
    let score = |x: &[f64]| match m.measure_at(x) {
        Ok(measure) if measure.f.is_finite() => {
            let v = limits.violation(&measure);
            if v > 0.0 {
                INFEASIBLE + v
            } else {
                measure.f
            }
        }
        _ => f64::NAN,
    };
    let best = search_from_starts(&score, &starts, &bounds, opts, None, &map)?
        .into_iter()
        .filter(|r| r.result.f.is_finite())
        .min_by(|a, b| a.result.f.total_cmp(&b.result.f))
        .map(|r| r.result.x)
        .ok_or_else(|| crate::QvmError::Numerical {
            reason: format!("every run of the {} search failed", info.name),
        })?;
    let measure = m.measure_at(&best)?;
    let at_edge = at_edges(&map, bounds.lower(), bounds.upper(), &best)
        .into_iter()
        .map(|(i, side)| (names[i].clone(), side))
        .collect();
    Ok((best, measure, at_edge))
}

/// The optimum's measure at its nodes: the largest travel of any corner, and its force.
fn optimum_measure(model: &dyn VehicleModel, o: &ModelOptimum) -> Measure {
    let peak = |v: &[Vec<f64>]| v.iter().flatten().fold(0.0f64, |m, x| m.max(x.abs()));
    Measure {
        f: o.f_star,
        peak_travel: peak(&o.travel),
        // The QP keeps F_z >= 0 at the nodes where the contact limit is set; it reports no
        // contact force.
        min_contact_force: f64::NAN,
        peak_force: peak(&o.forces),
        static_load: model
            .static_loads()
            .into_iter()
            .fold(f64::INFINITY, f64::min),
        stop_contacts: 0,
    }
}
