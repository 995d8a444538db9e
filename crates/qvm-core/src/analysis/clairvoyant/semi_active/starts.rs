//! The semi-active optimum's starts: constants across the damper's command, and every
//! variable-damper law of the library run on the same damper, its command read off its run.

use super::super::damper_plant::Damping;
use super::{DampingStart, SemiActiveClairvoyant};
use crate::error::{QvmError, Result};
use crate::model::laws::{LawSpec, LAWS};
use crate::model::{on_weight, DamperSetting, Device, Hardware, Plant};
use crate::run::{simulate, SimulationConfig};
use crate::SystemKind;

impl SemiActiveClairvoyant {
    pub(super) fn constant_starts(&self, damping: &Damping, n: usize) -> Vec<DampingStart> {
        let (lo, hi) = damping.bounds();
        let names = match damping {
            Damping::Range(_) => ["constant c_min", "constant mid-range", "constant c_max"],
            Damping::Band { .. } => ["constant soft", "constant mid-band", "constant hard"],
        };
        names
            .into_iter()
            .zip([lo, 0.5 * (lo + hi), hi])
            .map(|(label, c)| DampingStart {
                label: label.into(),
                damping: vec![c; n],
            })
            .collect()
    }

    /// Every variable-damper law of the library at its defaults, on the linear plant, and the
    /// laws whose run gave none, with why.
    pub(super) fn law_starts(
        &self,
        damping: &Damping,
        h: f64,
        n: usize,
    ) -> (Vec<DampingStart>, Vec<String>) {
        // The laws run on the linear plant with the range, or with the band as hardware.
        let (damper, hardware) = match damping {
            Damping::Range(r) => (
                DamperSetting {
                    c_min: Some(r.c_min),
                    c_max: Some(r.c_max),
                },
                Hardware::default(),
            ),
            Damping::Band { .. } => (
                DamperSetting::default(),
                Hardware {
                    damper_band: self.band.clone(),
                    ..Hardware::default()
                },
            ),
        };
        let p = &self.problem;
        let mut skipped = Vec::new();
        let starts = LAWS
            .iter()
            .filter(|l| l.systems.contains(&SystemKind::SemiActive) && !l.paper_device)
            .filter_map(|l| {
                let cfg = SimulationConfig {
                    system: SystemKind::SemiActive,
                    vehicle: p.vehicle,
                    alpha: p.alpha,
                    road: p.road.clone(),
                    t_end: p.t_end,
                    law: LawSpec::with_defaults(l),
                    damper,
                    hardware: hardware.clone(),
                    plant: Plant::Linear,
                    ..Default::default()
                };
                match law_damping(&cfg, h, n) {
                    Ok(damping) => Some(DampingStart {
                        label: l.name.into(),
                        damping,
                    }),
                    Err(e) => {
                        skipped.push(format!("{}: {e}", l.name));
                        None
                    }
                }
            })
            .collect();
        (starts, skipped)
    }
}

/// The `c` a semi-active run on a variable damper holds at the middle of each of `n`
/// intervals of `h` (`-D / v`, the range's low end where `v` vanishes), or on a measured band
/// the share of the band its force takes: a law's own command, as a start of the optimum.
pub fn law_damping(cfg: &SimulationConfig, h: f64, n: usize) -> Result<Vec<f64>> {
    let range = match cfg.device() {
        Device::VariableDamper(r) => r,
        other => {
            return Err(QvmError::Inconsistent {
                field: "law".into(),
                reason: format!(
                    "{} runs on the {}; a damping trajectory needs the variable damper",
                    cfg.law.info.name,
                    other.name()
                ),
            })
        }
    };
    let run = simulate(&SimulationConfig {
        dt_out: h / 2.0,
        t_end: h * n as f64,
        ..cfg.clone()
    })?;
    if !run.summary.status.is_success() || run.samples.len() < 2 * n + 1 {
        return Err(QvmError::Numerical {
            reason: format!(
                "the {} run for its damping failed: {}",
                cfg.law.info.name,
                run.summary.message()
            ),
        });
    }
    Ok((0..n)
        .map(|k| {
            let s = &run.samples[2 * k + 1];
            let v = s.body_velocity - s.wheel_velocity;
            if let Some(band) = &cfg.hardware.damper_band {
                on_weight(s.device_force, band.high(v), band.low(v))
            } else if v.abs() > 1e-12 {
                (-s.device_force / v).clamp(range.c_min, range.c_max)
            } else {
                range.c_min
            }
        })
        .collect())
}
