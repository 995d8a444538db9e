//! A dyno test of a run's suspension element: the element driven through a sinusoidal stroke,
//! its force against displacement and velocity, as a damper dyno measures it.

use crate::error::{require_positive, QvmError, Result};
use crate::model::{Device, Elements};
use crate::run::SimulationConfig;
use std::f64::consts::TAU;

/// Which element the dyno drives.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DynoElement {
    /// The run's damper: the paper's law (Eq. 9 or 14) or its table.
    Damper,
    /// The run's spring: the paper's law (Eq. 8 or 13) or its table.
    Spring,
    /// The variable damper at fixed damping levels, N s/m (its range's ends by default).
    VariableDamper,
    /// The run's MR damper at fixed voltages, V (0 and its largest by default), from rest.
    MrDamper,
    /// The variable damper's measured band at fixed command levels (its tables' by default),
    /// between its curves.
    DamperBand,
}

impl DynoElement {
    /// The element a dyno test drives when none is named.
    pub const DEFAULT: DynoElement = DynoElement::Damper;

    /// The system whose element laws a dyno test follows when none is named: the passive
    /// non-linear (Eq. 12-14).
    pub const DEFAULT_SYSTEM: crate::SystemKind = crate::SystemKind::Passive;

    /// Every element, by name.
    pub const ALL: [DynoElement; 5] = [
        DynoElement::Damper,
        DynoElement::Spring,
        DynoElement::VariableDamper,
        DynoElement::MrDamper,
        DynoElement::DamperBand,
    ];

    /// The name in the CLI and Python.
    pub fn name(self) -> &'static str {
        match self {
            DynoElement::Damper => "damper",
            DynoElement::Spring => "spring",
            DynoElement::VariableDamper => "variable-damper",
            DynoElement::MrDamper => "mr-damper",
            DynoElement::DamperBand => "damper-band",
        }
    }

    /// The name and unit of its command levels' column, where it has levels.
    pub fn level_column(self) -> Option<&'static str> {
        match self {
            DynoElement::VariableDamper => Some("damping_N_s_m"),
            DynoElement::MrDamper => Some("voltage_V"),
            DynoElement::DamperBand => Some("level"),
            DynoElement::Damper | DynoElement::Spring => None,
        }
    }
}

impl std::str::FromStr for DynoElement {
    type Err = QvmError;
    fn from_str(s: &str) -> Result<Self> {
        DynoElement::ALL
            .into_iter()
            .find(|e| e.name() == s.replace('_', "-"))
            .ok_or_else(|| QvmError::UnknownName {
                kind: "dyno element".into(),
                name: s.into(),
                expected: DynoElement::ALL.map(|e| e.name()).join(", "),
            })
    }
}

/// The stroke `x(t) = A sin(2π f t)` and its sampling. The default: 50 mm at 1.5 Hz (a peak
/// velocity of 0.47 m/s), one cycle of 200 samples.
///
/// ```
/// use qvm_core::analysis::dyno::Stroke;
/// let s = Stroke::default();
/// assert!((s.peak_velocity() - 0.05 * std::f64::consts::TAU * 1.5).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Stroke {
    /// Amplitude `A`, m.
    pub amplitude: f64,
    /// Frequency `f`, Hz.
    pub frequency: f64,
    /// Cycles driven.
    pub cycles: f64,
    /// Samples per cycle.
    pub points: usize,
}

impl Default for Stroke {
    fn default() -> Self {
        Stroke {
            amplitude: 0.05,
            frequency: 1.5,
            cycles: 1.0,
            points: 200,
        }
    }
}

impl Stroke {
    /// The most samples a test keeps.
    pub const MAX_SAMPLES: f64 = 1e7;
    /// The largest amplitude, m.
    pub const MAX_AMPLITUDE: f64 = 10.0;
    /// The largest peak velocity, m/s.
    pub const MAX_VELOCITY: f64 = 100.0;
    /// The most stroke `4 A cycles` an MR damper is driven through, m: each metre of
    /// Bouc–Wen stroke costs the explicit solver about 3e4 steps (benchmarks/mr_damper.md).
    pub const MAX_MR_TRAVEL: f64 = 20.0;

    /// The peak velocity `2π f A`, m/s.
    pub fn peak_velocity(&self) -> f64 {
        TAU * self.frequency * self.amplitude
    }

    /// Check every field; the error names it.
    pub fn validated(self) -> Result<Self> {
        require_positive("amplitude", self.amplitude)?;
        require_positive("frequency", self.frequency)?;
        if self.amplitude > Self::MAX_AMPLITUDE {
            return Err(QvmError::invalid(
                "amplitude",
                self.amplitude,
                "must be at most 10 m (a suspension's stroke)",
            ));
        }
        if self.peak_velocity() > Self::MAX_VELOCITY {
            return Err(QvmError::invalid(
                "frequency",
                self.frequency,
                &format!(
                    "gives a peak velocity 2 pi f A = {} m/s, more than the {} m/s a dyno test drives: a lower frequency or amplitude",
                    crate::error::readable(self.peak_velocity()),
                    Self::MAX_VELOCITY
                ),
            ));
        }
        require_positive("cycles", self.cycles)?;
        if self.cycles > 1e4 {
            return Err(QvmError::invalid(
                "cycles",
                self.cycles,
                "must be at most 10000",
            ));
        }
        if !(4..=100_000).contains(&self.points) {
            return Err(QvmError::invalid(
                "points",
                self.points as f64,
                "must be from 4 to 100000 samples per cycle",
            ));
        }
        if self.cycles * self.points as f64 > Self::MAX_SAMPLES {
            return Err(QvmError::invalid(
                "cycles",
                self.cycles,
                &format!(
                    "gives {} samples at {} per cycle, more than a dyno test keeps (1e7): fewer cycles or points",
                    crate::error::readable(self.cycles * self.points as f64),
                    self.points
                ),
            ));
        }
        Ok(self)
    }
}

/// One sample of a dyno test.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DynoRow {
    /// Time, s.
    pub time: f64,
    /// The stroke's displacement (the suspension's travel `d`, positive in rebound), m.
    pub displacement: f64,
    /// Its velocity `v`, m/s.
    pub velocity: f64,
    /// The element's force, positive resisting rebound (as `F_s`, `F_sh`), N.
    pub force: f64,
    /// The command level it ran at, where the element has levels.
    pub level: Option<f64>,
}

/// The dyno test of `element` of `config`'s suspension over `stroke`, at each of `levels` (a
/// variable damper's damping, its range's ends where none are given): the rows of each level in
/// turn. An element the run does not have, and a setting the element does not read (levels,
/// a range, another element's table, a stop), are refused.
///
/// ```
/// use qvm_core::analysis::dyno::{dyno, DynoElement, Stroke};
/// let rows = dyno(&Default::default(), DynoElement::Damper, Stroke::default(), &[]).unwrap();
/// // The first sample is at the peak velocity: Eq. 14 there.
/// let v = Stroke::default().peak_velocity();
/// assert!((rows[0].force - (3482.0 * v + 580.0 * v * v)).abs() < 1e-9);
/// ```
pub fn dyno(
    config: &SimulationConfig,
    element: DynoElement,
    stroke: Stroke,
    levels: &[f64],
) -> Result<Vec<DynoRow>> {
    let stroke = stroke.validated()?;
    // The dyno drives a band's curves directly, whatever the run's law: the run is checked
    // without it.
    let band = config.hardware.damper_band.clone();
    let mut config = config.clone();
    config.hardware.damper_band = None;
    let mut config = config.validated()?;
    config.hardware.damper_band = band;
    let elements = Elements::new(config.plant.elements(config.system)?, config.vehicle)
        .with_hardware(&config.hardware);
    let device = config.device();
    let h = &config.hardware;
    let range_field = if config.damper.c_min.is_some() {
        "c_min"
    } else {
        "c_max"
    };
    let range_given = config.damper.c_min.or(config.damper.c_max).is_some();
    let unread = [
        (
            "levels",
            element.level_column().is_none() && !levels.is_empty(),
            "levels apply to an element with command levels (the variable-damper, the mr-damper, the damper-band)",
        ),
        (
            range_field,
            element != DynoElement::VariableDamper && range_given,
            "the variable damper's range applies to the variable-damper",
        ),
        (
            "damper_table",
            element != DynoElement::Damper && h.damper.is_some(),
            "the damper's table applies to the damper",
        ),
        (
            "spring_table",
            element != DynoElement::Spring && h.spring.is_some(),
            "the spring's table applies to the spring",
        ),
        (
            "mr_damper",
            element != DynoElement::MrDamper && h.mr_damper.is_some(),
            "the MR damper applies to the mr-damper",
        ),
        (
            "mr_voltage",
            h.mr_damper.is_some_and(|m| m.voltage.is_some()),
            "the MR damper's fixed voltage is a passive run's; the dyno's levels set its voltage",
        ),
        (
            crate::model::DamperBand::FIELD,
            element != DynoElement::DamperBand && h.damper_band.is_some(),
            "the variable damper's tables apply to the damper-band",
        ),
        (
            "bump_stop",
            h.stops.bump.is_some(),
            "a stop acts in a run (simulate), not on the dyno",
        ),
        (
            "rebound_stop",
            h.stops.rebound.is_some(),
            "a stop acts in a run (simulate), not on the dyno",
        ),
    ];
    if let Some((field, _, why)) = unread.iter().find(|u| u.1) {
        return Err(QvmError::Inconsistent {
            field: (*field).into(),
            reason: format!("{why}; the dyno drives the {}", element.name()),
        });
    }
    let levels: Vec<Option<f64>> = match element {
        DynoElement::Spring => vec![None],
        DynoElement::Damper => {
            if matches!(device, Device::Actuator | Device::PrintedSignActuator) {
                return Err(QvmError::Inconsistent {
                    field: "element".into(),
                    reason: format!(
                        "damper: {} has an actuator and no passive damper; give system passive",
                        config.system
                    ),
                });
            }
            vec![None]
        }
        DynoElement::VariableDamper => {
            let range = config.damper.resolve(&config.vehicle);
            let given = if levels.is_empty() {
                vec![range.c_min, range.c_max]
            } else {
                levels.to_vec()
            };
            for (i, &c) in given.iter().enumerate() {
                if !(c.is_finite() && c >= range.c_min && c <= range.c_max) {
                    return Err(QvmError::invalid(
                        &format!("levels[{i}]"),
                        c,
                        &format!(
                            "must lie in the variable damper's range {} to {} N s/m (c_min, c_max)",
                            crate::error::readable(range.c_min),
                            crate::error::readable(range.c_max)
                        ),
                    ));
                }
            }
            given.into_iter().map(Some).collect()
        }
        DynoElement::MrDamper => {
            let Some(mr) = h.mr_damper else {
                return Err(QvmError::Inconsistent {
                    field: "element".into(),
                    reason:
                        "mr-damper: the run has no MR damper; give mr_damper (bouc-wen or tanh)"
                            .into(),
                });
            };
            let travel = 4.0 * stroke.amplitude * stroke.cycles;
            if travel > Stroke::MAX_MR_TRAVEL {
                return Err(QvmError::invalid(
                    "cycles",
                    stroke.cycles,
                    &format!(
                        "drives the MR damper through {} m of stroke (4 A cycles), more than its dyno test follows ({} m; each metre of its Bouc-Wen states costs about 3e4 solver steps): fewer cycles or a smaller amplitude",
                        crate::error::readable(travel),
                        Stroke::MAX_MR_TRAVEL
                    ),
                ));
            }
            let given = if levels.is_empty() {
                vec![0.0, mr.max_voltage]
            } else {
                levels.to_vec()
            };
            for (i, &u) in given.iter().enumerate() {
                if !(u.is_finite() && (0.0..=mr.max_voltage).contains(&u)) {
                    return Err(QvmError::invalid(
                        &format!("levels[{i}]"),
                        u,
                        &format!(
                            "must lie in the MR damper's command range 0 to {} V",
                            crate::error::readable(mr.max_voltage)
                        ),
                    ));
                }
            }
            given.into_iter().map(Some).collect()
        }
        DynoElement::DamperBand => {
            let Some(band) = &h.damper_band else {
                return Err(QvmError::Inconsistent {
                    field: "element".into(),
                    reason:
                    "damper-band: the run has no measured variable damper; give its dyno tables, soft to hard"
                        .into(),
                });
            };
            let given = if levels.is_empty() {
                band.levels().to_vec()
            } else {
                levels.to_vec()
            };
            let span = (band.levels()[0], band.levels()[band.levels().len() - 1]);
            for (i, &l) in given.iter().enumerate() {
                if band.force_at(l, 0.0).is_none() {
                    return Err(QvmError::invalid(
                        &format!("levels[{i}]"),
                        l,
                        &format!(
                            "must lie in the tables' levels, {} to {}",
                            crate::error::readable(span.0),
                            crate::error::readable(span.1)
                        ),
                    ));
                }
            }
            given.into_iter().map(Some).collect()
        }
    };
    let n = (stroke.cycles * stroke.points as f64).round() as usize;
    let w = TAU * stroke.frequency;
    let dt = 1.0 / (stroke.frequency * stroke.points as f64);
    let mut rows = Vec::with_capacity(levels.len() * (n + 1));
    for level in levels {
        let mr_forces = match (element, h.mr_damper, level) {
            (DynoElement::MrDamper, Some(mr), Some(u)) => Some(super::mr_dyno::forces(
                &mr,
                u,
                (stroke.amplitude, w),
                (n, dt),
                &config.solver,
            )?),
            _ => None,
        };
        for k in 0..=n {
            let t = k as f64 * dt;
            let (x, v) = (
                stroke.amplitude * (w * t).sin(),
                stroke.amplitude * w * (w * t).cos(),
            );
            let force = match (element, level) {
                (DynoElement::Spring, _) => elements.spring(x),
                (DynoElement::Damper, _) => elements.damper(v),
                (DynoElement::VariableDamper, c) => c.unwrap_or(0.0) * v,
                (DynoElement::MrDamper, _) => mr_forces.as_ref().map_or(0.0, |f| f[k]),
                (DynoElement::DamperBand, l) => h
                    .damper_band
                    .as_ref()
                    .and_then(|b| b.force_at(l.unwrap_or(0.0), v))
                    .unwrap_or(0.0),
            };
            rows.push(DynoRow {
                time: t,
                displacement: x,
                velocity: v,
                force,
                level,
            });
        }
    }
    Ok(rows)
}
