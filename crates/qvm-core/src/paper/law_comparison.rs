//! The paper's question for every law, like for like: each law tuned on the double bump by the
//! paper's protocol under the bound's limits (the rattle space, `F_z >= 0`, optionally a force
//! limit), every semi-active law on the same variable damper with its range tuned within one
//! hardware box, on the linear plant where the clairvoyant optimum is a proven bound and on the
//! non-linear plant beside it. The share of the passive-to-optimum gap a law closes is
//! `(f_passive - f) / (f_passive - f*)`, with `f_passive` on the row's plant.

use super::comparison_setup::{ComparisonSetup, RangeChoice};
use super::limits::{run_measure, Measure, RunLimits};
use super::tuning::{law_box, law_starts, search_from_starts, SearchMap};
use crate::analysis::clairvoyant::{
    law_damping, Clairvoyant, ClairvoyantResult, DampingStart, SemiActiveClairvoyant,
    SemiActiveOptimum, TravelLimit,
};
use crate::analysis::comfort::{ride_metrics, Weighting};
use crate::error::{QvmError, Result};
use crate::model::laws::{LawInfo, LawSpec, LAWS};
use crate::model::{DamperRange, DamperSetting, Plant};
use crate::optimize::{Bounds, HookeJeevesOptions};
use crate::road::{Iso8608, RoadInput};
use crate::run::{simulate, SimulationConfig};
use crate::SystemKind;

/// The comparison's columns, as the CLI's CSV and Python's rows name them.
pub const LAW_COMPARISON_COLUMNS: [&str; 20] = [
    "law",
    "system",
    "device",
    "plant",
    "parameters",
    "at_edge",
    "f",
    "gap_closed",
    "semi_active_gap_closed",
    "peak_body_acceleration_m_s2",
    "rms_body_acceleration_m_s2",
    "peak_dynamic_tire_force_N",
    "max_suspension_travel_m",
    "min_contact_force_N",
    "peak_device_force_N",
    "dissipated_J",
    "injected_J",
    "active_constraints",
    "a_w_m_s2",
    "note",
];

/// One row of the comparison.
#[derive(Debug, Clone, PartialEq)]
pub struct LawRow {
    /// The law's name (`passive` for the passive system).
    pub law: &'static str,
    /// The system it runs on.
    pub system: SystemKind,
    /// The device that produces its force.
    pub device: &'static str,
    /// The plant it is tuned and measured on.
    pub plant: Plant,
    /// The tuned parameters by name, with the variable damper's range as `c_min`, `c_max`.
    pub parameters: Vec<(&'static str, f64)>,
    /// The tuned parameters that ended on an edge of their box: `(name, "lower" | "upper")`.
    pub at_edge: Vec<(&'static str, &'static str)>,
    /// The paper's objective on the double bump.
    pub f: f64,
    /// The share of the passive-to-optimum gap closed.
    pub gap_closed: f64,
    /// For a semi-active row, the share of the passive-to-semi-active-optimum gap closed,
    /// `(f_passive - f) / (f_passive - f_semi)`.
    pub semi_active_gap_closed: Option<f64>,
    /// Peak and RMS body acceleration, m/s².
    pub peak_body_acceleration: f64,
    /// RMS body acceleration, m/s².
    pub rms_body_acceleration: f64,
    /// Peak dynamic tire force, N.
    pub peak_dynamic_tire_force: f64,
    /// Largest suspension travel, m.
    pub max_travel: f64,
    /// Smallest contact force `F_z`, N.
    pub min_contact_force: f64,
    /// Largest device force `|D|`, N.
    pub peak_device_force: f64,
    /// Energy the device dissipated, J.
    pub dissipated: f64,
    /// Energy the device injected, J.
    pub injected: f64,
    /// ISO 2631-1 `a_w` (Wk) on the default ISO 8608 road (class C) with the same settings,
    /// m/s²; `Err` says why the run there failed (a law tuned on the bump can be unstable on a
    /// long road).
    pub a_w: std::result::Result<f64, String>,
    /// The limits active at the row's optimum (within 1 % of binding), or violated.
    pub active_constraints: Vec<&'static str>,
    /// Whether every limit holds.
    pub feasible: bool,
    /// What the row is, where that needs saying (the paper's own device, a law with nothing
    /// to tune, a violated limit).
    pub note: String,
}

impl LawRow {
    /// The row of a law whose tuning or measurement failed: NaN values and the reason.
    pub fn failed(law: &'static str, cfg: &SimulationConfig, why: &str) -> LawRow {
        LawRow {
            law,
            system: cfg.system,
            device: cfg.device().name(),
            plant: cfg.plant,
            parameters: Vec::new(),
            at_edge: Vec::new(),
            f: f64::NAN,
            gap_closed: f64::NAN,
            semi_active_gap_closed: None,
            peak_body_acceleration: f64::NAN,
            rms_body_acceleration: f64::NAN,
            peak_dynamic_tire_force: f64::NAN,
            max_travel: f64::NAN,
            min_contact_force: f64::NAN,
            peak_device_force: f64::NAN,
            dissipated: f64::NAN,
            injected: f64::NAN,
            a_w: Err(String::new()),
            active_constraints: Vec::new(),
            feasible: false,
            note: format!("failed: {why}"),
        }
    }

    /// Whether the row's law failed (its values are NaN and its note says why).
    pub fn is_failed(&self) -> bool {
        self.f.is_nan()
    }

    /// The row's note with why `a_w` is missing, where it is.
    pub fn full_note(&self) -> String {
        join_note(
            &self.note,
            self.a_w.as_ref().err().map_or("", |w| w.as_str()),
        )
    }
}

/// The comparison: a row per law, system and plant, the passive reference on each plant and
/// the optimum.
#[derive(Debug, Clone, PartialEq)]
pub struct LawComparison {
    /// The setup it ran with.
    pub setup: ComparisonSetup,
    /// The limits every law was tuned under (the travel limit resolved).
    pub limits: RunLimits,
    /// The hardware box of the damper range, N s/m, where the range was tuned.
    pub hardware: Option<(f64, f64)>,
    /// The passive system on each plant, in the order of `setup.plants`.
    pub passive: Vec<LawRow>,
    /// Every law on each of its systems and each plant, tuned.
    pub rows: Vec<LawRow>,
    /// The clairvoyant optimum on the double bump.
    pub optimum: ClairvoyantResult,
    /// The clairvoyant semi-active optimum on the same damper range (the hardware box where
    /// the range is tuned), started from every semi-active row's own `c(t)`.
    pub semi_active_optimum: SemiActiveOptimum,
}

impl LawComparison {
    /// The optimum as a row: its metrics at the nodes on the linear plant (it has no device
    /// energy of a damper, and is solved on the double bump only).
    pub fn optimum_row(&self, vehicle: &crate::Vehicle) -> LawRow {
        let o = &self.optimum;
        let n = o.t.len();
        let acc: Vec<f64> = (0..n).map(|k| o.accelerations(vehicle, k).0).collect();
        let peak = |v: &mut dyn Iterator<Item = f64>| v.fold(0.0f64, |m, x| m.max(x.abs()));
        let power: Vec<f64> = (0..o.force.len())
            .map(|k| o.force[k] * (o.states[k][1] - o.states[k][3]))
            .collect();
        let h = if n > 1 { o.t[1] - o.t[0] } else { 0.0 };
        LawRow {
            law: "clairvoyant",
            system: SystemKind::Active,
            device: "ideal actuator, the road known",
            plant: Plant::Linear,
            parameters: Vec::new(),
            at_edge: Vec::new(),
            f: o.f_star,
            // The optimum closes the whole gap by definition.
            gap_closed: 1.0,
            semi_active_gap_closed: None,
            peak_body_acceleration: peak(&mut acc.iter().copied()),
            rms_body_acceleration: (acc.iter().map(|x| x * x).sum::<f64>() / n as f64).sqrt(),
            peak_dynamic_tire_force: peak(&mut o.states.iter().map(|x| vehicle.kt1 * x[2])),
            max_travel: peak(&mut o.states.iter().map(|x| x[0])),
            min_contact_force: o
                .states
                .iter()
                .map(|x| vehicle.static_tire_load() - vehicle.kt1 * x[2])
                .fold(f64::INFINITY, f64::min),
            peak_device_force: peak(&mut o.force.iter().copied()),
            dissipated: -power.iter().filter(|p| **p < 0.0).sum::<f64>() * h,
            injected: power.iter().filter(|p| **p > 0.0).sum::<f64>() * h,
            a_w: Err("solved on the double bump only".into()),
            active_constraints: self.limits.active(&Measure {
                f: o.f_star,
                peak_travel: peak(&mut o.states.iter().map(|x| x[0])),
                min_contact_force: o
                    .states
                    .iter()
                    .map(|x| vehicle.static_tire_load() - vehicle.kt1 * x[2])
                    .fold(f64::INFINITY, f64::min),
                peak_force: peak(&mut o.force.iter().copied()),
                static_load: vehicle.static_tire_load(),
            }),
            feasible: true,
            note: format!(
                "the bound: the best force on the linear plant with the road known, under the same limits; open-loop on the non-linear plant f = {}",
                crate::error::readable(o.nonlinear_replay.f)
            ),
        }
    }
}

impl LawComparison {
    /// The semi-active optimum as a row: its metrics at the nodes on the linear plant.
    pub fn semi_active_optimum_row(&self, vehicle: &crate::Vehicle) -> LawRow {
        let o = &self.semi_active_optimum;
        let n = o.t.len();
        let force: Vec<f64> = (0..n).map(|k| o.force(k)).collect();
        let acc: Vec<f64> = (0..n)
            .map(|k| (-vehicle.ks1 * o.states[k][0] + force[k]) / vehicle.ms)
            .collect();
        let power: Vec<f64> = (0..n - 1)
            .map(|k| force[k] * (o.states[k][1] - o.states[k][3]))
            .collect();
        let h = o.t[1] - o.t[0];
        let peak = |v: &mut dyn Iterator<Item = f64>| v.fold(0.0f64, |m, x| m.max(x.abs()));
        let contact = o
            .states
            .iter()
            .map(|x| vehicle.static_tire_load() - vehicle.kt1 * x[2])
            .fold(f64::INFINITY, f64::min);
        let travel = peak(&mut o.states.iter().map(|x| x[0]));
        let f_passive = self
            .passive
            .iter()
            .find(|r| r.plant == Plant::Linear)
            .map_or(self.passive[0].f, |r| r.f);
        LawRow {
            law: "clairvoyant-semi-active",
            system: SystemKind::SemiActive,
            device: "variable damper, the road known",
            plant: Plant::Linear,
            parameters: vec![("c_min", o.range.c_min), ("c_max", o.range.c_max)],
            at_edge: Vec::new(),
            f: o.f,
            gap_closed: (f_passive - o.f) / (f_passive - self.optimum.f_star),
            semi_active_gap_closed: Some(1.0),
            peak_body_acceleration: peak(&mut acc.iter().copied()),
            rms_body_acceleration: (acc.iter().map(|x| x * x).sum::<f64>() / n as f64).sqrt(),
            peak_dynamic_tire_force: peak(&mut o.states.iter().map(|x| vehicle.kt1 * x[2])),
            max_travel: travel,
            min_contact_force: contact,
            peak_device_force: peak(&mut force.iter().copied()),
            dissipated: -power.iter().filter(|p| **p < 0.0).sum::<f64>() * h,
            injected: power.iter().filter(|p| **p > 0.0).sum::<f64>() * h,
            a_w: Err("solved on the double bump only".into()),
            active_constraints: self.limits.active(&Measure {
                f: o.f,
                peak_travel: travel,
                min_contact_force: contact,
                peak_force: peak(&mut force.iter().copied()),
                static_load: vehicle.static_tire_load(),
            }),
            feasible: o.violation <= crate::analysis::clairvoyant::semi_active::TOLERANCE,
            note: format!(
                "the achievable semi-active optimum: the best c(t) found in the range on the linear plant with the road known, under the same limits, from '{}' (of {} starts); replayed f = {} (non-linear plant {}){}",
                o.best_start,
                o.starts.len(),
                crate::error::readable(o.linear_replay.f),
                crate::error::readable(o.nonlinear_replay.f),
                o.halved_f.map_or(String::new(), |f| format!("; at dt/2 f = {}", crate::error::readable(f)))
            ),
        }
    }
}

/// The share of a parameter's box, in the search's coordinates, within which a tuned value
/// counts as on its edge (the pattern search stops a little short of an edge it presses on).
pub const EDGE_SHARE: f64 = 1e-4;

/// Progress of [`compare_laws`]: `(row index, rows in all, law, system)`.
pub type LawObserver<'a> = dyn FnMut(usize, usize, &str, SystemKind) + 'a;

/// A law's tunable vector: its parameters, then the damper range where it is tuned.
struct Tunable {
    cfg: SimulationConfig,
    names: Vec<&'static str>,
    lower: Vec<f64>,
    upper: Vec<f64>,
    starts: Vec<Vec<f64>>,
    n_law: usize,
    range_tuned: bool,
}

impl Tunable {
    fn new(cfg: SimulationConfig, hardware: Option<(f64, f64)>) -> Tunable {
        let info = cfg.law.info;
        let variable = matches!(cfg.device(), crate::model::Device::VariableDamper(_));
        let law = law_box(info).ok();
        let mut names: Vec<&'static str> = info.parameters.iter().map(|p| p.name).collect();
        let (mut lower, mut upper) = law.as_ref().map_or((Vec::new(), Vec::new()), |b| {
            (b.lower().to_vec(), b.upper().to_vec())
        });
        let n_law = names.len();
        let mut default = cfg.law_values();
        let range_tuned = variable && hardware.is_some();
        if let (true, Some((lo, hi))) = (range_tuned, hardware) {
            names.extend(["c_min", "c_max"]);
            lower.extend([lo, lo]);
            upper.extend([hi, hi]);
            let d = DamperRange::of_vehicle(&cfg.vehicle);
            default.extend([d.c_min.clamp(lo, hi), d.c_max.clamp(lo, hi)]);
        }
        let mut starts = match Bounds::new(lower.clone(), upper.clone()) {
            Ok(b) if !lower.is_empty() => law_starts(&b),
            _ => Vec::new(),
        };
        // The law's defaults on the vehicle's default range: the untuned setup is a start too.
        if !lower.is_empty() && !starts.contains(&default) {
            starts.push(default);
        }
        Tunable {
            cfg,
            names,
            lower,
            upper,
            starts,
            n_law,
            range_tuned,
        }
    }

    fn config(&self, x: &[f64]) -> SimulationConfig {
        let mut cfg = if self.n_law > 0 {
            self.cfg.with_law_values(&x[..self.n_law])
        } else {
            self.cfg.clone()
        };
        if self.range_tuned {
            cfg.damper = DamperSetting {
                c_min: Some(x[self.n_law]),
                c_max: Some(x[self.n_law + 1]),
            };
        }
        cfg
    }

    /// Deb's rule for the range too: `c_min > c_max` is a violation, not a failure.
    fn score(&self, limits: &RunLimits, x: &[f64]) -> f64 {
        if self.range_tuned && x[self.n_law] > x[self.n_law + 1] {
            return super::limits::INFEASIBLE
                + (x[self.n_law] - x[self.n_law + 1]) / x[self.n_law + 1];
        }
        limits.score(&self.config(x))
    }

    /// The best point of the searches from every start (the configuration as it is where
    /// there is nothing to tune).
    fn tune(&self, limits: &RunLimits, opts: &HookeJeevesOptions) -> Result<Vec<f64>> {
        if self.starts.is_empty() {
            return Ok(Vec::new());
        }
        let bounds = Bounds::new(self.lower.clone(), self.upper.clone())?;
        let f = |x: &[f64]| self.score(limits, x);
        let rows = search_from_starts(&f, &self.starts, &bounds, opts, None, &self.map())?;
        rows.into_iter()
            .filter(|r| r.result.f.is_finite())
            .min_by(|a, b| a.result.f.total_cmp(&b.result.f))
            .map(|r| r.result.x)
            .ok_or_else(|| QvmError::Numerical {
                reason: format!(
                    "every run of the {} search on {} failed",
                    self.cfg.law.info.name, self.cfg.system
                ),
            })
    }

    /// The parameters of `x` at an edge of their box.
    /// The coordinates the search moves in: the law's, and the range as it is.
    fn map(&self) -> SearchMap {
        let mut map = SearchMap::of(self.cfg.law.info);
        map.references.resize(self.lower.len(), None);
        map
    }

    /// The parameters of `x` at an edge of their box, judged in the search's coordinates.
    fn edges(&self, x: &[f64]) -> Vec<(&'static str, &'static str)> {
        let map = self.map();
        let (u, lo, hi) = (
            map.to_search(x),
            map.to_search(&self.lower),
            map.to_search(&self.upper),
        );
        let mut out = Vec::new();
        for i in 0..u.len() {
            let tol = EDGE_SHARE * (hi[i] - lo[i]);
            if u[i] <= lo[i] + tol {
                out.push((self.names[i], "lower"));
            } else if u[i] >= hi[i] - tol {
                out.push((self.names[i], "upper"));
            }
        }
        out
    }
}

/// Measure `cfg` as a row of the comparison.
fn row(
    law: &'static str,
    cfg: &SimulationConfig,
    iso: &RoadInput,
    limits: &RunLimits,
    f_passive: f64,
    f_star: f64,
) -> Result<LawRow> {
    let (m, run) = run_measure(cfg)?;
    let s = &run.samples;
    let peak = |f: fn(&crate::Sample) -> f64| s.iter().map(|x| f(x).abs()).fold(0.0, f64::max);
    let rms = (s.iter().map(|x| x.body_acceleration.powi(2)).sum::<f64>() / s.len() as f64).sqrt();
    let effort = run.summary.actuator.unwrap_or_default();
    let iso_cfg = SimulationConfig {
        road: iso.clone(),
        t_end: SimulationConfig::end_time(iso, None),
        ..cfg.clone()
    };
    let iso_run = simulate(&iso_cfg)?;
    let a_w = if iso_run.summary.status.is_success() {
        Ok(ride_metrics(
            &iso_run.samples,
            cfg.vehicle.static_tire_load(),
            Weighting::Wk,
        )?
        .comfort
        .a_w)
    } else {
        Err(format!(
            "on the ISO 8608 road: {}",
            iso_run.summary.status.message()
        ))
    };
    let mut parameters: Vec<(&'static str, f64)> = if cfg.system.uses_gains() {
        let names = cfg.law.info.parameters.iter().map(|p| p.name);
        names.zip(cfg.law_values()).collect()
    } else {
        Vec::new()
    };
    if let crate::model::Device::VariableDamper(r) = cfg.device() {
        parameters.extend([("c_min", r.c_min), ("c_max", r.c_max)]);
    }
    let violation = limits.violation(&m);
    Ok(LawRow {
        law,
        system: cfg.system,
        device: cfg.device().name(),
        plant: cfg.plant,
        parameters,
        at_edge: Vec::new(),
        f: m.f,
        gap_closed: (f_passive - m.f) / (f_passive - f_star),
        semi_active_gap_closed: None,
        peak_body_acceleration: peak(|x| x.body_acceleration),
        rms_body_acceleration: rms,
        peak_dynamic_tire_force: peak(|x| x.tire_force),
        max_travel: m.peak_travel,
        min_contact_force: m.min_contact_force,
        peak_device_force: m.peak_force,
        dissipated: effort.dissipated,
        injected: effort.injected,
        a_w,
        active_constraints: limits.active(&m),
        feasible: violation == 0.0,
        note: if violation > 0.0 {
            format!(
                "violates the limits (relative excess {})",
                crate::error::readable(violation)
            )
        } else {
            String::new()
        },
    })
}

/// The law/system pairs of the comparison, in registry order.
pub fn law_pairs() -> Vec<(&'static LawInfo, SystemKind)> {
    LAWS.iter()
        .flat_map(|l| {
            l.systems
                .iter()
                .filter(|s| matches!(s, SystemKind::Active | SystemKind::SemiActive))
                .map(move |s| (*l, *s))
        })
        .collect()
}

fn join_note(a: &str, b: &str) -> String {
    match (a.is_empty(), b.is_empty()) {
        (true, _) => b.to_string(),
        (_, true) => a.to_string(),
        _ => format!("{a}; {b}"),
    }
}

/// Tune every law on the double bump under `setup` (`base` gives the vehicle, `α` and the
/// solver) and measure it; `observer` sees each row start.
pub fn compare_laws(
    base: &SimulationConfig,
    setup: &ComparisonSetup,
    opts: &HookeJeevesOptions,
    mut observer: Option<&mut LawObserver<'_>>,
) -> Result<LawComparison> {
    let setup = setup.clone().validated(&base.vehicle)?;
    if base.damper != DamperSetting::default() {
        return Err(QvmError::Inconsistent {
            field: "c_min".into(),
            reason: "the comparison's damper range is its setup's (fixed, or tuned within the hardware box)".into(),
        });
    }
    let base = SimulationConfig {
        road: RoadInput::double_bump(),
        t_end: SimulationConfig::DEFAULT_T_END,
        ..base.clone()
    };
    // The rattle space is passive's peak as every row measures it, at the rows' samples.
    let travel_limit = match setup.travel_limit {
        TravelLimit::PassivePeak => {
            let passive = SimulationConfig {
                system: SystemKind::Passive,
                law: LawSpec::default(),
                ..base.clone()
            };
            TravelLimit::Given(run_measure(&passive)?.0.peak_travel)
        }
        given => given,
    };
    let optimum = Clairvoyant {
        vehicle: base.vehicle,
        alpha: base.alpha,
        road: base.road.clone(),
        t_end: base.t_end,
        travel_limit,
        contact: setup.contact,
        force_limit: setup.force_limit,
        dt: setup.dt,
    }
    .solve()?;
    let limits = RunLimits {
        travel: optimum.travel_limit,
        contact: setup.contact,
        force: setup.force_limit,
    };
    let (hardware, fixed) = match setup.damper {
        RangeChoice::Tuned(b) => (Some(b.resolve(&base.vehicle)?), DamperSetting::default()),
        RangeChoice::Fixed(d) => (None, d),
    };
    let iso = RoadInput::from(Iso8608::default_road().realise()?);
    let pairs = law_pairs();
    let total = pairs.len() * setup.plants.len();
    let (mut passive, mut rows) = (Vec::new(), Vec::with_capacity(total));
    let mut semi_active = Vec::new();
    for (p, &plant) in setup.plants.iter().enumerate() {
        let on_plant = SimulationConfig {
            plant,
            damper: fixed,
            ..base.clone()
        };
        let passive_cfg = SimulationConfig {
            system: SystemKind::Passive,
            law: LawSpec::default(),
            damper: DamperSetting::default(),
            ..on_plant.clone()
        };
        let f_passive = crate::run::objective(&passive_cfg)?.objective;
        let mut reference = row(
            "passive",
            &passive_cfg,
            &iso,
            &limits,
            f_passive,
            optimum.f_star,
        )?;
        reference.note = join_note("the reference", &reference.note);
        passive.push(reference);
        for (i, (info, system)) in pairs.iter().enumerate() {
            if let Some(o) = observer.as_deref_mut() {
                o(p * pairs.len() + i, total, info.name, *system);
            }
            let t = Tunable::new(
                SimulationConfig {
                    system: *system,
                    law: LawSpec::with_defaults(info),
                    ..on_plant.clone()
                },
                hardware,
            );
            // A law that fails is a row that says why; the others are kept.
            let tuned = t.tune(&limits, opts).and_then(|x| {
                let cfg = t.config(&x);
                row(info.name, &cfg, &iso, &limits, f_passive, optimum.f_star).map(|r| (x, cfg, r))
            });
            let (x, cfg, mut r) = match tuned {
                Ok(done) => done,
                Err(e) => {
                    rows.push(LawRow::failed(info.name, &t.cfg, &e.to_string()));
                    continue;
                }
            };
            if matches!(cfg.device(), crate::model::Device::VariableDamper(_)) {
                semi_active.push((rows.len(), cfg.clone()));
            }
            r.at_edge = t.edges(&x);
            let what = if info.paper_device && *system == SystemKind::SemiActive {
                "the paper's own device (Eq. 19): its c is unbounded, not the variable damper's"
            } else if t.starts.is_empty() {
                "nothing to tune: the damper range decides"
            } else {
                ""
            };
            r.note = join_note(what, &r.note);
            // No row claims more than the bound without saying why it can.
            if r.gap_closed > 1.0 {
                let why = match r.plant {
                    Plant::Linear => "below the active optimum f*, which bounds every feasible law on this plant: the limits do not hold here",
                    Plant::NonLinear => "below the active optimum f*, which is a bound on the linear plant only",
                };
                r.note = join_note(&r.note, why);
            }
            rows.push(r);
        }
    }
    if let Some(o) = observer {
        o(
            total,
            total,
            "clairvoyant-semi-active",
            SystemKind::SemiActive,
        );
    }
    let semi_active_optimum = semi_active_bound(
        &base,
        &setup,
        &optimum,
        hardware,
        fixed,
        &semi_active,
        &rows,
    )?;
    for (i, _) in &semi_active {
        let r = &mut rows[*i];
        let f_passive = passive[setup.plants.iter().position(|p| *p == r.plant).unwrap_or(0)].f;
        r.semi_active_gap_closed = Some((f_passive - r.f) / (f_passive - semi_active_optimum.f));
    }
    Ok(LawComparison {
        setup,
        limits,
        hardware,
        passive,
        rows,
        optimum,
        semi_active_optimum,
    })
}

/// The semi-active optimum on the comparison's range, started from every semi-active row's
/// `c(t)` on the linear plant.
fn semi_active_bound(
    base: &SimulationConfig,
    setup: &ComparisonSetup,
    optimum: &ClairvoyantResult,
    hardware: Option<(f64, f64)>,
    fixed: DamperSetting,
    semi_active: &[(usize, SimulationConfig)],
    rows: &[LawRow],
) -> Result<SemiActiveOptimum> {
    let problem = Clairvoyant {
        vehicle: base.vehicle,
        alpha: base.alpha,
        road: base.road.clone(),
        t_end: base.t_end,
        travel_limit: optimum
            .travel_limit
            .map_or(TravelLimit::Unlimited, TravelLimit::Given),
        contact: setup.contact,
        force_limit: setup.force_limit,
        dt: setup.dt,
    };
    let n = optimum.force.len();
    let h = base.t_end / n as f64;
    let starts = semi_active
        .iter()
        .filter_map(|(i, cfg)| {
            let on_linear = SimulationConfig {
                plant: Plant::Linear,
                ..cfg.clone()
            };
            law_damping(&on_linear, h, n)
                .ok()
                .map(|damping| DampingStart {
                    label: format!("{} tuned on the {} plant", rows[*i].law, rows[*i].plant),
                    damping,
                })
        })
        .collect();
    SemiActiveClairvoyant {
        problem,
        damper: match hardware {
            Some((lo, hi)) => DamperSetting {
                c_min: Some(lo),
                c_max: Some(hi),
            },
            None => fixed,
        },
        starts,
        // The rows' own tuned c(t) are the laws' starts here.
        library_starts: false,
        // The interval's effect is verified on the optimum alone (`clairvoyant`), not here.
        halve: false,
        ..Default::default()
    }
    .solve()
}
