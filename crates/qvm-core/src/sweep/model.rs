//! A sweep of a model of the registry through the one door (the full car, and models
//! registered from outside the core): each point's run, given as a quarter car's, on every
//! corner of the model, and the model's metrics, a corner's after the corner's name
//! (`front_left_max_travel`).

use super::metrics::{Measured, Metric};
use super::params::PointValues;
use crate::analysis::comfort::{ride_metrics_of, Weighting};
use crate::error::{QvmError, Result};
use crate::full_car::Track;
use crate::road::Coherence;
use crate::run::SimulationConfig;
use crate::vehicle::Vehicle;
use crate::vehicle_model::{corner_column, ModelInfo, ModelSpec, Stat, VehicleKey, VehicleModel};

/// The model a sweep's points run on, with the settings every point shares.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelFrame {
    /// The model.
    pub model: &'static ModelInfo,
    /// The vehicle every point starts from (its file's and flags' keys); a point's vehicle
    /// values come after them.
    pub vehicle: Vec<VehicleKey>,
    /// The vehicle's speed for a road given in time, m/s.
    pub speed: Option<f64>,
    /// The seat ahead of the centre of mass, m.
    pub seat: Option<f64>,
    /// The seat left of the centreline, m.
    pub seat_y: Option<f64>,
    /// The tracks the road lies on.
    pub track: Option<Track>,
    /// The right track's road offset, m.
    pub track_offset: Option<f64>,
    /// A random road's two tracks' coherence.
    pub coherence: Option<Coherence>,
}

impl ModelFrame {
    /// The frame of `model` with nothing else given.
    pub fn of(model: &'static ModelInfo) -> Self {
        ModelFrame {
            model,
            vehicle: Vec::new(),
            speed: None,
            seat: None,
            seat_y: None,
            track: None,
            track_offset: None,
            coherence: None,
        }
    }

    /// The model of a point: `point` (the quarter car's run of the point) on every corner, with
    /// the point's vehicle values and its end time `t_end`.
    pub(super) fn model_of(
        &self,
        point: &SimulationConfig,
        values: &PointValues<'_>,
        t_end: Option<f64>,
    ) -> Result<ModelPoint> {
        if self.model.corners.is_empty() {
            return Err(QvmError::Inconsistent {
                field: "model".into(),
                reason: format!(
                    "{} has one corner: a sweep runs such a model as the quarter car",
                    self.model.name
                ),
            });
        }
        if point.y0 != [0.0; 4] {
            return Err(QvmError::Inconsistent {
                field: "y0".into(),
                reason: format!(
                    "applies to the quarter car; the {} starts at rest",
                    self.model.name
                ),
            });
        }
        let mut keys = self.vehicle.clone();
        keys.extend(values.vehicle.iter().map(|&(k, x)| VehicleKey::given(k, x)));
        // One axle's law parameter (`front_bs`) goes to both its corners, as `front.bs`.
        let mut axle_params: Vec<(String, f64)> = Vec::new();
        for &(axle, name, x) in &values.axles {
            if Vehicle::field_names().contains(&name) {
                keys.push(VehicleKey::given(&format!("{}.{name}", axle.name()), x));
            } else {
                axle_params.push((format!("{}.{name}", axle.name()), x));
            }
        }
        let gains = point.system.uses_gains();
        let mut params: Vec<(&str, f64)> = if gains {
            point
                .law
                .info
                .parameters
                .iter()
                .map(|p| p.name)
                .zip(point.law.values.iter().copied())
                .collect()
        } else {
            Vec::new()
        };
        // The point's own value of a parameter that both axles set reaches no corner.
        params.retain(|(name, _)| {
            !["front", "rear"]
                .iter()
                .all(|a| axle_params.iter().any(|(n, _)| *n == format!("{a}.{name}")))
        });
        params.extend(axle_params.iter().map(|(n, x)| (n.as_str(), *x)));
        let semi = point.system == crate::SystemKind::SemiActive;
        let spec = ModelSpec {
            system: point.system,
            law: gains.then_some(point.law.info.name),
            params: &params,
            c_min: point.damper.c_min.filter(|_| semi),
            c_max: point.damper.c_max.filter(|_| semi),
            actuator: point.actuator,
            corner_laws: &[],
            vehicle: &keys,
            road: point.road.clone(),
            speed: self.speed,
            t_end,
            dt_out: point.dt_out,
            solver: point.solver,
            alpha: point.alpha,
            tire_contact: point.tire_contact,
            hardware: point.hardware.clone(),
            plant: point.plant,
            seat: self.seat,
            seat_y: self.seat_y,
            track: self.track,
            track_offset: self.track_offset,
            road_right: None,
            coherence: self.coherence,
        };
        // An axle's setting as the sweep names it (`front_bs`), not as the model does.
        let model = (self.model.build)(&spec).map_err(|e| {
            e.renamed(|f| {
                let f = f
                    .strip_prefix(crate::half_car::OWN_PARAM_FIELD)
                    .unwrap_or(f);
                ["front.", "rear."]
                    .iter()
                    .find_map(|a| {
                        f.strip_prefix(a)
                            .map(|rest| format!("{}_{rest}", &a[..a.len() - 1]))
                    })
                    .unwrap_or_else(|| f.to_string())
            })
        })?;
        Ok(ModelPoint(model, point.solver))
    }

    /// The columns of `metrics`: a corner's metric once per corner, in the model's order.
    pub(super) fn columns(&self, metrics: &[Metric]) -> Vec<String> {
        super::metrics::corner_columns(metrics, self.model.corners)
    }
}

/// A point's model, as a sweep measures it.
pub(crate) struct ModelPoint(Box<dyn VehicleModel>, crate::ode::SolverOptions);

impl Measured for ModelPoint {
    fn check(&self) -> Result<()> {
        self.0.check()
    }

    fn measure(&self, metrics: &[Metric]) -> (Vec<f64>, Option<String>) {
        measure(self.0.as_ref(), &self.1, metrics)
    }
}

/// The metrics of one run of `model` and its status (`None`: success): the objective its
/// own, the comfort its seat's vertical (Wk), a corner's metrics from its rows and report.
fn measure(
    model: &dyn VehicleModel,
    solver: &crate::ode::SolverOptions,
    metrics: &[Metric],
) -> (Vec<f64>, Option<String>) {
    let corners = model.corners();
    let width = metrics
        .iter()
        .map(|&m| if m.per_corner() { corners.len() } else { 1 })
        .sum();
    if metrics == [Metric::F] {
        return match model.objective_at(&model.values()) {
            Ok((f, s)) if s.is_success() => (vec![f], None),
            Ok((_, s)) => (vec![f64::NAN], Some(solver.explain(&s, 0.0))),
            Err(e) => (vec![f64::NAN], Some(e.to_string())),
        };
    }
    let columns = model.columns();
    let mut rows: Vec<Vec<f64>> = Vec::new();
    let report = match model.stream(
        &mut |r| {
            rows.push(r.to_vec());
            true
        },
        true,
    ) {
        Ok(r) => r,
        Err(e) => return (vec![f64::NAN; width], Some(e.to_string())),
    };
    let stat = |label: Option<&str>, name: &str| -> f64 {
        report
            .stats
            .iter()
            .find(|l| l.label.as_deref() == label)
            .and_then(|l| l.values.iter().find(|(n, _)| n == name))
            .map_or(f64::NAN, |(_, s)| match s {
                Stat::Count(n) => *n as f64,
                Stat::Value(x) => *x,
            })
    };
    if let Some(why) = report.failure {
        let values = metrics
            .iter()
            .flat_map(|&m| {
                let v = if m == Metric::Nfev {
                    stat(None, "nfev")
                } else {
                    f64::NAN
                };
                vec![v; if m.per_corner() { corners.len() } else { 1 }]
            })
            .collect();
        return (values, Some(why));
    }
    let column = |name: &str| -> Vec<f64> {
        let i = columns.iter().position(|c| c == name);
        rows.iter().map(|r| i.map_or(f64::NAN, |i| r[i])).collect()
    };
    let t = column("t_s");
    let loads = model.static_loads();
    // The seat's vertical axis, and each corner's tire force and travel.
    let ride = if metrics.iter().any(|m| m.needs_comfort()) {
        let seat = match model.comfort_axes(Weighting::Wk) {
            Ok(axes) => column(&axes[0].column),
            Err(e) => return (vec![f64::NAN; width], Some(e.to_string())),
        };
        let each: Result<Vec<_>> = corners
            .iter()
            .enumerate()
            .map(|(i, c)| {
                ride_metrics_of(
                    &t,
                    &seat,
                    &column(&corner_column(Some(c), "tire_force_N")),
                    &column(&corner_column(Some(c), "suspension_travel_m")),
                    loads[i],
                    Weighting::Wk,
                )
            })
            .collect();
        match each {
            Ok(r) => Some(r),
            Err(e) => return (vec![f64::NAN; width], Some(e.to_string())),
        }
    } else {
        None
    };
    let peak = |name: &str| column(name).iter().fold(0.0f64, |m, x| m.max(x.abs()));
    let corner = |m: Metric, i: usize| {
        let c = corners[i];
        match m {
            Metric::TireLoadRatio => ride.as_ref().map_or(f64::NAN, |r| r[i].dynamic_load_ratio),
            Metric::PeakBodyAcceleration => peak(&corner_column(Some(c), "body_acceleration_m_s2")),
            Metric::MaxTravel => stat(Some(c), "peak_travel_m"),
            Metric::ContactLossTime => report
                .contact_loss
                .iter()
                .find(|(n, _)| *n == Some(c))
                .map_or(f64::NAN, |(_, l)| l.total_time),
            Metric::AirborneTime => stat(Some(c), "airborne_s"),
            // The device's net work on the masses: what it put in less what it took out.
            _ => stat(Some(c), "injected_J") - stat(Some(c), "dissipated_J"),
        }
    };
    let values = metrics
        .iter()
        .flat_map(|&m| match m {
            Metric::F => vec![stat(None, "objective")],
            Metric::AW => vec![ride.as_ref().map_or(f64::NAN, |r| r[0].comfort.a_w)],
            Metric::Vdv => vec![ride.as_ref().map_or(f64::NAN, |r| r[0].comfort.vdv)],
            Metric::Mtvv => vec![ride.as_ref().map_or(f64::NAN, |r| r[0].comfort.mtvv)],
            Metric::Nfev => vec![stat(None, "nfev")],
            m => (0..corners.len()).map(|i| corner(m, i)).collect(),
        })
        .collect();
    (values, None)
}
