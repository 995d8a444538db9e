//! The paper's question for every law: each tuned on the double bump by the paper's protocol,
//! measured against passive and against the clairvoyant optimum, which no causal law beats.
//! The share of the passive-to-optimum gap a law closes is `(f_passive - f) / (f_passive - f*)`.

use super::objective::ObjectiveKind;
use super::tuning::{law_box, law_starts, tune_law};
use crate::analysis::clairvoyant::{Clairvoyant, ClairvoyantResult};
use crate::analysis::comfort::{ride_metrics, Weighting};
use crate::error::Result;
use crate::model::laws::{LawInfo, LawSpec, LAWS};
use crate::optimize::HookeJeevesOptions;
use crate::road::{Iso8608, RoadInput};
use crate::run::{simulate, Simulation, SimulationConfig};
use crate::SystemKind;

/// The comparison's columns, as the CLI's CSV and Python's rows name them.
pub const LAW_COMPARISON_COLUMNS: [&str; 14] = [
    "law",
    "system",
    "device",
    "parameters",
    "f",
    "gap_closed",
    "peak_body_acceleration_m_s2",
    "rms_body_acceleration_m_s2",
    "peak_dynamic_tire_force_N",
    "max_suspension_travel_m",
    "dissipated_J",
    "injected_J",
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
    /// The tuned parameters by name (the laws without parameters run as they are).
    pub parameters: Vec<(&'static str, f64)>,
    /// The paper's objective on the double bump.
    pub f: f64,
    /// The share of the passive-to-optimum gap closed.
    pub gap_closed: f64,
    /// Peak and RMS body acceleration, m/s².
    pub peak_body_acceleration: f64,
    /// RMS body acceleration, m/s².
    pub rms_body_acceleration: f64,
    /// Peak dynamic tire force, N.
    pub peak_dynamic_tire_force: f64,
    /// Largest suspension travel, m.
    pub max_travel: f64,
    /// Energy the device dissipated, J.
    pub dissipated: f64,
    /// Energy the device injected, J.
    pub injected: f64,
    /// ISO 2631-1 `a_w` (Wk) on the default ISO 8608 road (class C) with the same settings,
    /// m/s²; `Err` says why the run there failed (a law tuned on the bump can be unstable on a
    /// long road).
    pub a_w: std::result::Result<f64, String>,
}

/// The comparison: a row per law and system, the passive reference and the optimum.
#[derive(Debug, Clone, PartialEq)]
pub struct LawComparison {
    /// The passive non-linear system.
    pub passive: LawRow,
    /// Every law on each of its systems, tuned.
    pub rows: Vec<LawRow>,
    /// The clairvoyant optimum on the double bump.
    pub optimum: ClairvoyantResult,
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
            parameters: Vec::new(),
            f: o.f_star,
            // The optimum closes the whole gap by definition.
            gap_closed: 1.0,
            peak_body_acceleration: peak(&mut acc.iter().copied()),
            rms_body_acceleration: (acc.iter().map(|x| x * x).sum::<f64>() / n as f64).sqrt(),
            peak_dynamic_tire_force: peak(&mut o.states.iter().map(|x| vehicle.kt1 * x[2])),
            max_travel: peak(&mut o.states.iter().map(|x| x[0])),
            dissipated: -power.iter().filter(|p| **p < 0.0).sum::<f64>() * h,
            injected: power.iter().filter(|p| **p > 0.0).sum::<f64>() * h,
            a_w: Err(format!(
                "the optimum on the linear plant with the road known (travel <= {} m, F_z >= 0), solved on the double bump only; open-loop on the non-linear plant f = {}",
                crate::error::readable(o.travel_limit.unwrap_or(f64::INFINITY)),
                o.nonlinear_replay.f
            )),
        }
    }
}

/// Progress of [`compare_laws`]: `(row index, rows in all, law, system)`.
pub type LawObserver<'a> = dyn FnMut(usize, usize, &str, SystemKind) + 'a;

fn row(
    law: &'static str,
    cfg: &SimulationConfig,
    iso: &RoadInput,
    f_passive: f64,
    f_star: f64,
) -> Result<LawRow> {
    let run: Simulation = simulate(cfg)?;
    let failed = |what: &str, r: &Simulation| crate::QvmError::Numerical {
        reason: format!(
            "the {law} run on {} ({what}) failed: {}",
            cfg.system,
            r.summary.status.message()
        ),
    };
    if !run.summary.status.is_success() {
        return Err(failed("the double bump", &run));
    }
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
    let f = run.summary.objective;
    let names = cfg.law.info.parameters.iter().map(|p| p.name);
    let parameters = if cfg.system.uses_gains() {
        names.zip(cfg.law_values()).collect()
    } else {
        Vec::new()
    };
    Ok(LawRow {
        law,
        system: cfg.system,
        device: cfg.device().name(),
        parameters,
        f,
        gap_closed: (f_passive - f) / (f_passive - f_star),
        peak_body_acceleration: peak(|x| x.body_acceleration),
        rms_body_acceleration: rms,
        peak_dynamic_tire_force: peak(|x| x.tire_force),
        max_travel: peak(|x| x.suspension_travel),
        dissipated: effort.dissipated,
        injected: effort.injected,
        a_w,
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

/// Tune every law on the double bump (`base` gives the vehicle, `α`, solver and damper range)
/// and measure it; `observer` sees each row start.
pub fn compare_laws(
    base: &SimulationConfig,
    opts: &HookeJeevesOptions,
    mut observer: Option<&mut LawObserver<'_>>,
) -> Result<LawComparison> {
    let base = SimulationConfig {
        road: RoadInput::double_bump(),
        t_end: SimulationConfig::DEFAULT_T_END,
        ..base.clone()
    };
    let optimum = Clairvoyant {
        vehicle: base.vehicle,
        alpha: base.alpha,
        road: base.road.clone(),
        t_end: base.t_end,
        ..Default::default()
    }
    .solve()?;
    let iso = RoadInput::from(Iso8608::default_road().realise()?);
    let passive_cfg = SimulationConfig {
        system: SystemKind::Passive,
        law: LawSpec::default(),
        ..base.clone()
    };
    let f_passive = crate::run::objective(&passive_cfg)?.objective;
    let passive = row("passive", &passive_cfg, &iso, f_passive, optimum.f_star)?;
    let pairs = law_pairs();
    let mut rows = Vec::with_capacity(pairs.len());
    for (i, (info, system)) in pairs.iter().enumerate() {
        if let Some(o) = observer.as_deref_mut() {
            o(i, pairs.len(), info.name, *system);
        }
        let cfg = SimulationConfig {
            system: *system,
            law: LawSpec::with_defaults(info),
            ..base.clone()
        };
        let cfg = match law_box(info) {
            Ok(bounds) => {
                let tuned = tune_law(
                    &cfg,
                    ObjectiveKind::Bump,
                    &law_starts(&bounds),
                    &bounds,
                    opts,
                    None,
                )?;
                let best = tuned
                    .iter()
                    .filter(|r| r.result.f.is_finite())
                    .min_by(|a, b| a.result.f.total_cmp(&b.result.f));
                match best {
                    Some(b) => cfg.with_law_values(&b.result.x),
                    None => cfg,
                }
            }
            Err(_) => cfg,
        };
        rows.push(row(info.name, &cfg, &iso, f_passive, optimum.f_star)?);
    }
    Ok(LawComparison {
        passive,
        rows,
        optimum,
    })
}
