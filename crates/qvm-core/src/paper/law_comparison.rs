//! The paper's question for every law, like for like: each law tuned on the double bump by the
//! paper's protocol under the bound's limits (the rattle space, `F_z >= 0`, optionally a force
//! limit), every semi-active law on the same variable damper with its range tuned within one
//! hardware box, on the linear plant where the clairvoyant optimum is a proven bound and on the
//! non-linear plant beside it. The share of the passive-to-optimum gap a law closes is
//! `(f_passive - f) / (f_passive - f*)`, with `f_passive` on the row's plant.

use super::comparison_setup::{ComparisonSetup, HardwareBox, RangeChoice};
use super::law_row::{join_note, row, LawRow};
use super::limits::{run_measure, Measure, RunLimits};
use super::tunable::Tunable;
use crate::analysis::clairvoyant::{
    law_damping, Clairvoyant, ClairvoyantResult, DampingStart, SemiActiveClairvoyant,
    SemiActiveOptimum, TravelBounds, TravelLimit,
};
use crate::error::{QvmError, Result};
use crate::model::laws::{LawInfo, LawSpec, LAWS};
use crate::model::{DamperSetting, Plant};
use crate::optimize::HookeJeevesOptions;
use crate::road::{Iso8608, RoadInput};
use crate::run::SimulationConfig;
use crate::SystemKind;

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

/// Where end stops set the rattle space (the runs unlimited on travel, the bound within
/// `bound`), what a bound's note adds: the stops' free travel it keeps inside.
pub fn inside_the_stops(runs: &RunLimits, bound: TravelBounds) -> String {
    if runs.travel.is_none() && bound.any() {
        format!(
            " and inside the end stops' free travel {} (the laws meet the stops themselves)",
            bound.amounts()
        )
    } else {
        String::new()
    }
}

impl LawComparison {
    /// [`inside_the_stops`] of this comparison.
    fn inside_the_stops(&self) -> String {
        inside_the_stops(&self.limits, self.optimum.travel_limit)
    }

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
            stop_contacts: 0,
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
                stop_contacts: 0,
            }),
            feasible: true,
            note: format!(
                "the bound: the best force on the linear plant with the road known, under the same limits{}; open-loop on the non-linear plant f = {}",
                self.inside_the_stops(),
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
            parameters: o
                .range()
                .map_or_else(Vec::new, |r| vec![("c_min", r.c_min), ("c_max", r.c_max)]),
            at_edge: Vec::new(),
            f: o.f,
            gap_closed: (f_passive - o.f) / (f_passive - self.optimum.f_star),
            semi_active_gap_closed: Some(1.0),
            peak_body_acceleration: peak(&mut acc.iter().copied()),
            rms_body_acceleration: (acc.iter().map(|x| x * x).sum::<f64>() / n as f64).sqrt(),
            peak_dynamic_tire_force: peak(&mut o.states.iter().map(|x| vehicle.kt1 * x[2])),
            max_travel: travel,
            stop_contacts: 0,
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
                stop_contacts: 0,
            }),
            feasible: o.violation <= crate::analysis::clairvoyant::semi_active::TOLERANCE,
            note: format!(
                "the achievable semi-active optimum: the best {} on the linear plant with the road known, under the same limits{}, from '{}' (of {} starts); replayed f = {} (non-linear plant {}){}",
                if o.range().is_some() { "c(t) found in the range" } else { "force found in the measured band" },
                self.inside_the_stops(),
                o.best_start,
                o.starts.len(),
                crate::error::readable(o.linear_replay.f),
                crate::error::readable(o.nonlinear_replay.f),
                o.halved_f.map_or(String::new(), |f| format!("; at dt/2 f = {}", crate::error::readable(f)))
            ),
        }
    }
}

/// Progress of [`compare_laws`]: `(rows done, rows in all, the law just done, its system)`.
pub type LawObserver<'a> = dyn FnMut(usize, usize, &str, SystemKind) + 'a;

/// The law/system pairs of the comparison, in registry order.
pub fn law_pairs() -> Vec<(&'static LawInfo, SystemKind)> {
    law_pairs_of(None)
}

/// The pairs of `laws` (every law where `None`), in registry order.
pub fn law_pairs_of(laws: Option<&[&'static LawInfo]>) -> Vec<(&'static LawInfo, SystemKind)> {
    LAWS.iter()
        .filter(|l| laws.is_none_or(|given| given.iter().any(|g| g.name == l.name)))
        .flat_map(|l| {
            l.systems
                .iter()
                .filter(|s| matches!(s, SystemKind::Active | SystemKind::SemiActive))
                .map(move |s| (*l, *s))
        })
        .collect()
}

/// Tune every law on the double bump under `setup` (`base` gives the vehicle, `α` and the
/// solver) and measure it, the rows on all cores; `observer` sees each row as it is done.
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
    // A measured band is the semi-active laws' damper, in place of a range: none is tuned.
    let band = base.hardware.damper_band.is_some();
    if let Some(b) = &base.hardware.damper_band {
        b.refuse_levels(
            "no row of the comparison reads the command, only the forces the curves bound",
        )?;
    }
    if band && setup.damper != RangeChoice::Tuned(HardwareBox::default()) {
        let field = match setup.damper {
            RangeChoice::Fixed(d) if d.c_min.is_some() => "c_min",
            RangeChoice::Fixed(_) => "c_max",
            RangeChoice::Tuned(b) if b.lower.is_some() => "c_box_min",
            RangeChoice::Tuned(_) => "c_box_max",
        };
        return Err(QvmError::Inconsistent {
            field: field.into(),
            reason: format!("sets the semi-active laws' linear range; the band of {} is their damper, whose curves bound its force: leave {field} out", crate::model::DamperBand::FIELD),
        });
    }
    let base = SimulationConfig {
        road: RoadInput::double_bump(),
        t_end: SimulationConfig::DEFAULT_T_END,
        ..base.clone()
    };
    // The rattle space is passive's peak as every row measures it, at the rows' samples; with
    // end stops, the stops' free travel on the bound, and the stops themselves on the rows.
    let (travel_setting, rows_limited) = setup.travel_limit.with_stops(&base.hardware.stops)?;
    let travel_limit = match travel_setting {
        TravelLimit::PassivePeak => {
            let mut passive = SimulationConfig {
                system: SystemKind::Passive,
                law: LawSpec::default(),
                ..base.clone()
            };
            passive.keep_hardware_where_it_fits();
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
        travel: optimum
            .travel_limit
            .symmetric_limit()
            .filter(|_| rows_limited),
        contact: setup.contact,
        force: setup.force_limit,
    };
    let (hardware, fixed) = match setup.damper {
        _ if band => (None, DamperSetting::default()),
        RangeChoice::Tuned(b) => (Some(b.resolve(&base.vehicle)?), DamperSetting::default()),
        RangeChoice::Fixed(d) => (None, d),
    };
    // Each run keeps the band where it has a variable damper.
    let fitted = |mut cfg: SimulationConfig| {
        if band {
            cfg.keep_hardware_where_it_fits();
        }
        cfg
    };
    let iso = RoadInput::from(Iso8608::default_road().realise()?);
    let pairs = law_pairs_of(setup.laws.as_deref());
    let total = pairs.len() * setup.plants.len();
    let mut passive = Vec::new();
    let mut plants = Vec::new();
    for &plant in &setup.plants {
        let on_plant = SimulationConfig {
            plant,
            damper: fixed,
            ..base.clone()
        };
        let passive_cfg = fitted(SimulationConfig {
            system: SystemKind::Passive,
            law: LawSpec::default(),
            damper: DamperSetting::default(),
            ..on_plant.clone()
        });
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
        plants.push((on_plant, f_passive));
    }
    // Every row is tuned on its own, on all cores; the observer sees each as it is done, on
    // the calling thread.
    let jobs: Vec<(usize, usize)> = (0..plants.len())
        .flat_map(|p| (0..pairs.len()).map(move |i| (p, i)))
        .collect();
    let tune_row = |&(p, i): &(usize, usize)| {
        let (info, system) = pairs[i];
        let (on_plant, f_passive) = &plants[p];
        let t = Tunable::new(
            fitted(SimulationConfig {
                system,
                law: LawSpec::with_defaults(info),
                ..on_plant.clone()
            }),
            hardware,
        );
        // A law that fails is a row that says why; the others are kept.
        let tuned = t.tune(&limits, opts).and_then(|x| {
            let cfg = t.config(&x);
            row(info.name, &cfg, &iso, &limits, *f_passive, optimum.f_star).map(|r| (x, cfg, r))
        });
        let (x, cfg, mut r) = match tuned {
            Ok(done) => done,
            Err(e) => return (LawRow::failed(info.name, &t.cfg, &e.to_string()), None),
        };
        r.at_edge = t.edges(&x);
        let what = if info.paper_device && system == SystemKind::SemiActive {
            "the paper's own device (Eq. 19): its c is unbounded, not the variable damper's"
        } else if t.starts.is_empty() && band {
            "nothing to tune: the band decides"
        } else if t.starts.is_empty() {
            "nothing to tune: the damper range decides"
        } else {
            ""
        };
        r.note = join_note(what, &r.note);
        // No row claims more than the bound without saying why it can.
        if r.gap_closed > 1.0 {
            let why = match r.plant {
                _ if limits.travel.is_none() && optimum.travel_limit.any() && r.stop_contacts > 0 => {
                    "below the active optimum f*, which keeps inside the end stops' free travel, while this law's run meets the stops"
                }
                Plant::Linear => "below the active optimum f*, which bounds every feasible law on this plant: the limits do not hold here",
                Plant::NonLinear => "below the active optimum f*, which is a bound on the linear plant only",
            };
            r.note = join_note(&r.note, why);
        }
        let variable = matches!(cfg.device(), crate::model::Device::VariableDamper(_));
        (r, variable.then_some(cfg))
    };
    let tuned: Vec<(LawRow, Option<SimulationConfig>)> =
        crate::parallel::map_observed(&jobs, tune_row, &mut |finished, job| {
            if let Some(o) = observer.as_deref_mut() {
                let (info, system) = pairs[jobs[job].1];
                o(finished, total, info.name, system);
            }
        });
    let mut rows = Vec::with_capacity(total);
    let mut semi_active = Vec::new();
    for (r, variable) in tuned {
        if let Some(cfg) = variable {
            semi_active.push((rows.len(), cfg));
        }
        rows.push(r);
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
        travel_limit: TravelLimit::of_bounds(optimum.travel_limit),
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
        band: base.hardware.damper_band.clone(),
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
