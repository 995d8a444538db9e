//! A sweep of half cars: each point's run, given as a quarter car's (its system, law, damper,
//! weight, road), on both axles of a half car, and the half car's metrics, a corner's after
//! the corner's name (`front_max_travel`).

use super::metrics::Metric;
use super::params::PointValues;
use crate::error::{QvmError, Result};
use crate::half_car::{
    half_car_objective, half_car_ride, simulate_half_car, Axle, AxleSetup, HalfCarConfig,
    HalfCarVehicle,
};
use crate::run::SimulationConfig;
use crate::vehicle::Vehicle;

/// The half car a sweep's points run on: its body and axles, the speed at which its rear
/// wheel follows on a road given in time, and its seat.
#[derive(Debug, Clone, PartialEq)]
pub struct HalfCarFrame {
    /// The vehicle; a point's body keys (`mass`, `pitch_inertia`, `a`, `b`) change its body
    /// and its quarter-car keys (`ks1`, ...) both axles.
    pub vehicle: HalfCarVehicle,
    /// The vehicle's speed for a road given in time, m/s.
    pub speed: Option<f64>,
    /// The seat, m ahead of the centre of mass, where given (the half car's default
    /// otherwise); only the seat's comfort metrics read it.
    pub seat: Option<f64>,
}

impl Default for HalfCarFrame {
    fn default() -> Self {
        let d = HalfCarConfig::default();
        HalfCarFrame {
            vehicle: d.vehicle,
            speed: d.speed,
            seat: None,
        }
    }
}

impl HalfCarFrame {
    /// The half car of a point: `point` (the quarter car's run of the point) on both axles,
    /// with the point's vehicle values `vehicle` applied and its end time `t_end`.
    pub(super) fn config(
        &self,
        point: &SimulationConfig,
        values: &PointValues<'_>,
        t_end: Option<f64>,
    ) -> Result<HalfCarConfig> {
        let vehicle = &values.vehicle;
        // What a quarter car's run has and a half car's has not is refused, not dropped.
        if point.y0 != [0.0; 4] {
            return Err(QvmError::Inconsistent {
                field: "y0".into(),
                reason: "applies to the quarter car; a half car starts at rest in equilibrium"
                    .into(),
            });
        }
        if point.plant != crate::model::Plant::NonLinear {
            return Err(QvmError::Inconsistent {
                field: "plant".into(),
                reason: "applies to the quarter car; the half car runs on its non-linear elements"
                    .into(),
            });
        }
        let mut v = self.vehicle;
        for &(name, value) in vehicle {
            v.set(name, value)?;
        }
        let axle = AxleSetup {
            system: point.system,
            law: point.law.clone(),
            damper: point.damper,
            actuator: point.actuator,
        };
        let mut setups = [axle.clone(), axle];
        // One axle's values override what both axles take.
        for &(which, name, value) in &values.axles {
            let field = format!("{}_{name}", which.name());
            if Vehicle::field_names().contains(&name) {
                v.set_axle(which, name, value)
                    .map_err(|e| e.renamed(|_| field.clone()))?;
                continue;
            }
            let s = &mut setups[which.index()];
            let at = s
                .law
                .info
                .parameters
                .iter()
                .position(|p| p.name == name)
                .filter(|_| s.system.uses_gains())
                .ok_or_else(|| QvmError::Inconsistent {
                    field: field.clone(),
                    reason: format!(
                        "the {} axle runs {} with the {} law, which has no {name}",
                        which.name(),
                        s.system,
                        s.law.info.name
                    ),
                })?;
            s.law.values[at] = value;
        }
        let [front, rear] = setups;
        HalfCarConfig {
            vehicle: v,
            front,
            rear,
            road: point.road.clone(),
            speed: self.speed,
            t_end,
            dt_out: point.dt_out,
            solver: point.solver,
            alpha: point.alpha,
            tire_contact: point.tire_contact,
            hardware: point.hardware.clone(),
            seat: self.seat.unwrap_or(HalfCarConfig::DEFAULT_SEAT),
        }
        .validated()
        // An axle's setting as the sweep names it (`front_bs`), not as the half car does.
        .map_err(|e| {
            e.renamed(|f| {
                Axle::BOTH
                    .iter()
                    .find_map(|a| {
                        f.strip_prefix(&format!("{}.", a.name()))
                            .map(|rest| format!("{}_{rest}", a.name()))
                    })
                    .unwrap_or_else(|| f.to_string())
            })
        })
    }
}

/// The half car's columns of `metrics`: a corner's metric once per corner, front first.
pub(super) fn columns(metrics: &[Metric]) -> Vec<String> {
    super::metrics::corner_columns(metrics, &Axle::BOTH.map(|a| a.name()))
}

/// The metrics of one half-car run in [`columns`]' order and its status (`None`: success):
/// the objective is the mean of the axles' Eq. 24, the comfort the seat's vertical (Wk), a
/// corner's metrics its axle's. A run that fails gives NaN (but its evaluations).
pub(super) fn measure(cfg: &HalfCarConfig, metrics: &[Metric]) -> (Vec<f64>, Option<String>) {
    let width = columns(metrics).len();
    if metrics == [Metric::F] {
        return match half_car_objective(cfg) {
            Ok((f, s)) if s.is_success() => (vec![f], None),
            Ok((_, s)) => (vec![f64::NAN], Some(cfg.solver.explain(&s, 0.0))),
            Err(e) => (vec![f64::NAN], Some(e.to_string())),
        };
    }
    let run = match simulate_half_car(cfg) {
        Ok(r) => r,
        Err(e) => return (vec![f64::NAN; width], Some(e.to_string())),
    };
    let s = &run.summary;
    if !s.status.is_success() {
        let values = metrics
            .iter()
            .flat_map(|&m| {
                let v = if m == Metric::Nfev {
                    s.stats.nfev as f64
                } else {
                    f64::NAN
                };
                vec![v; if m.per_corner() { 2 } else { 1 }]
            })
            .collect();
        return (values, Some(s.explain(&cfg.solver)));
    }
    let loads = Axle::BOTH.map(|a| cfg.vehicle.axle(a).static_tire_load());
    let ride = match metrics
        .iter()
        .any(|m| m.needs_comfort())
        .then(|| half_car_ride(&run.samples, loads))
        .transpose()
    {
        Ok(r) => r,
        Err(e) => return (vec![f64::NAN; width], Some(e.to_string())),
    };
    let corner = |m: Metric, i: usize| {
        let a = &s.axles[i];
        match m {
            Metric::TireLoadRatio => ride
                .as_ref()
                .map_or(f64::NAN, |r| r.axles[i].dynamic_load_ratio),
            Metric::PeakBodyAcceleration => run
                .samples
                .iter()
                .map(|x| x.axles[i].body_acceleration.abs())
                .fold(0.0, f64::max),
            Metric::MaxTravel => a.peak_travel,
            Metric::ContactLossTime => a.contact_loss.total_time,
            Metric::AirborneTime => a.airborne.total_time,
            _ => a.device.energy,
        }
    };
    let values = metrics
        .iter()
        .flat_map(|&m| match m {
            Metric::F => vec![s.objective],
            Metric::AW => vec![ride.as_ref().map_or(f64::NAN, |r| r.seat.vertical.a_w)],
            Metric::Vdv => vec![ride.as_ref().map_or(f64::NAN, |r| r.seat.vertical.vdv)],
            Metric::Mtvv => vec![ride.as_ref().map_or(f64::NAN, |r| r.seat.vertical.mtvv)],
            Metric::Nfev => vec![s.stats.nfev as f64],
            m => vec![corner(m, 0), corner(m, 1)],
        })
        .collect();
    (values, None)
}

/// A name of one axle's law parameter or vehicle key (`front_bs`, `rear_ks1`): the axle and
/// the name without it.
pub(super) fn axle_parameter(name: &str) -> Option<(Axle, &str)> {
    Axle::BOTH.into_iter().find_map(|a| {
        let rest = name.strip_prefix(a.name())?.strip_prefix('_')?;
        let known = crate::model::laws::parameter_names().contains(&rest)
            || (Vehicle::field_names().contains(&rest) && rest != "ms");
        known.then_some((a, rest))
    })
}

/// Every axle's law parameters and vehicle keys, front first (`front_bs`, ..., `rear_kt3`).
pub(super) fn axle_parameter_names() -> Vec<&'static str> {
    static NAMES: std::sync::OnceLock<Vec<&'static str>> = std::sync::OnceLock::new();
    NAMES
        .get_or_init(|| {
            let own: Vec<&str> = crate::model::laws::parameter_names()
                .into_iter()
                .chain(Vehicle::field_names().into_iter().filter(|n| *n != "ms"))
                .collect();
            Axle::BOTH
                .iter()
                .flat_map(|a| {
                    own.iter()
                        .map(move |n| &*Box::leak(format!("{}_{n}", a.name()).into_boxed_str()))
                })
                .collect()
        })
        .clone()
}
