//! The half car through the door: two corners (`front_`, `rear_`), both axles' parameters,
//! the mean of the axles' Eq. (24) and the linearisation with the rear a wheelbase behind.

use super::build::{refuse, ModelInfo, ModelSpec, VehicleKey};
use super::corners::{corner_line, corner_parameters, measure_over, run_line, seat_line};
use super::RunReport;
use super::{ComfortAxis, VehicleModel};
use crate::analysis::comfort::Weighting;
use crate::analysis::linear_model::LinearModel;
use crate::error::{QvmError, Result};
use crate::half_car::{
    half_car_linear_model, half_car_objective, seat_comfort, simulate_half_car, Axle, AxleSetup,
    HalfCarConfig, HalfCarSample, HalfCarVehicle, PITCH_FACTOR,
};
use crate::model::laws::LawSpec;
use crate::model::DamperSetting;
use crate::ode::SolverStatus;
use crate::optimize::Bounds;
use crate::paper::Measure;
use crate::road::RoadInput;
use crate::{Gains, SystemKind};

impl VehicleModel for HalfCarConfig {
    fn vehicle_reads(&self) -> Vec<&'static str> {
        let mut keys = HalfCarVehicle::BODY_KEYS.to_vec();
        for axle in Axle::BOTH {
            let fields = self.axle_config(axle).map(|c| c.vehicle_fields());
            for k in fields.unwrap_or_default() {
                if !keys.contains(&k) {
                    keys.push(k);
                }
            }
        }
        keys
    }

    fn columns(&self) -> Vec<String> {
        HalfCarSample::columns()
    }

    fn stream(&self, row: &mut dyn FnMut(&[f64]) -> bool, stats: bool) -> Result<RunReport> {
        let run = simulate_half_car(self)?;
        for s in &run.samples {
            if !row(&s.values()) {
                break;
            }
        }
        let s = &run.summary;
        let mut lines = vec![run_line(&s.stats, s.objective)];
        for axle in Axle::BOTH {
            lines.push(corner_line(&s.axles[axle.index()], axle.name()));
        }
        // The seat's comfort weighs every sample: only when the stats are asked for.
        if stats {
            lines.push(seat_line(seat_comfort(&run.samples).map(|c| {
                vec![
                    ("a_w_vertical_m_s2", c.vertical.a_w),
                    ("a_w_pitch_rad_s2", c.pitch.a_w),
                    ("a_v_m_s2", c.combined),
                ]
            })));
        } else {
            lines.clear();
        }
        Ok(RunReport {
            failure: (!s.status.is_success()).then(|| s.explain(&self.solver)),
            stats: lines,
            contact_loss: Axle::BOTH
                .iter()
                .map(|a| (Some(a.name()), s.axles[a.index()].contact_loss))
                .collect(),
            range_exit: s.range_exit,
        })
    }

    fn name(&self) -> &'static str {
        "half-car"
    }

    fn corners(&self) -> Vec<&'static str> {
        Axle::BOTH.iter().map(|a| a.name()).collect()
    }

    fn check(&self) -> Result<()> {
        self.clone().validated().map(|_| ())
    }

    fn parameter_names(&self) -> Vec<String> {
        HalfCarConfig::parameter_names(self)
    }

    fn values(&self) -> Vec<f64> {
        HalfCarConfig::values(self)
    }

    fn tuning_box(&self) -> Result<Bounds> {
        HalfCarConfig::tuning_box(self)
    }

    fn objective_at(&self, x: &[f64]) -> Result<(f64, SolverStatus)> {
        half_car_objective(&self.with_values(x))
    }

    fn linear_model(&self) -> Result<LinearModel> {
        half_car_linear_model(self)
    }

    fn actuated(&self) -> Result<LinearModel> {
        let axle = AxleSetup {
            system: SystemKind::Active,
            law: LawSpec::skyhook(Gains::new(0.0, 0.0)?),
            ..Default::default()
        };
        half_car_linear_model(&HalfCarConfig {
            front: axle.clone(),
            rear: axle,
            ..self.clone()
        })
    }

    fn wheel_roads(&self) -> Result<(Vec<RoadInput>, f64)> {
        Ok((
            Axle::BOTH
                .iter()
                .map(|&a| self.road_of(a))
                .collect::<Result<_>>()?,
            self.end()?,
        ))
    }

    fn alpha(&self) -> f64 {
        self.alpha
    }

    fn passive_travel(&self, dt_out: f64) -> Result<f64> {
        let passive = HalfCarConfig {
            front: AxleSetup::default(),
            rear: AxleSetup::default(),
            dt_out,
            ..self.clone()
        };
        let run = simulate_half_car(&passive)?;
        if !run.summary.status.is_success() {
            return Err(QvmError::Numerical {
                reason: format!(
                    "the passive run that sets the default travel limit failed: {}",
                    run.summary.explain(&passive.solver)
                ),
            });
        }
        Ok(run
            .summary
            .axles
            .iter()
            .map(|a| a.peak_travel)
            .fold(0.0, f64::max))
    }

    fn on_system(&self, system: SystemKind) -> Box<dyn VehicleModel> {
        Box::new(self.for_system(system))
    }

    fn hardware(&self) -> Option<&crate::model::Hardware> {
        Some(&self.hardware)
    }

    fn with_hardware(&self, hardware: &crate::model::Hardware) -> Option<Box<dyn VehicleModel>> {
        Some(Box::new(HalfCarConfig {
            hardware: hardware.clone(),
            ..self.clone()
        }))
    }

    fn laws(&self) -> Vec<Option<&'static str>> {
        [&self.front, &self.rear]
            .map(|a| a.system.uses_gains().then_some(a.law.info.name))
            .to_vec()
    }

    fn dt_out(&self) -> f64 {
        self.dt_out
    }

    fn static_loads(&self) -> Vec<f64> {
        Axle::BOTH
            .map(|a| self.vehicle.axle(a).static_tire_load())
            .to_vec()
    }

    fn compared(&self) -> Vec<(&'static str, String)> {
        [
            ("seat_acceleration", "seat_acceleration_m_s2"),
            ("bounce_acceleration", "bounce_acceleration_m_s2"),
            ("pitch_acceleration", "pitch_acceleration_rad_s2"),
            ("pitch", "pitch_rad"),
            ("front_tire_force", "front_tire_force_N"),
            ("rear_tire_force", "rear_tire_force_N"),
        ]
        .map(|(n, c)| (n, c.to_string()))
        .to_vec()
    }

    fn comfort_axes(&self, weighting: Weighting) -> Result<Vec<ComfortAxis>> {
        if weighting != Weighting::Wk {
            return Err(QvmError::Inconsistent {
                field: "weighting".into(),
                reason: "applies to the quarter car; a half car's seat is weighted by ISO 2631-1's Wk (vertical) and We (pitch)".into(),
            });
        }
        Ok(vec![
            ComfortAxis {
                name: "vertical",
                column: "seat_acceleration_m_s2".into(),
                unit: "m_s2",
                weighting: Weighting::Wk,
                factor: 1.0,
            },
            ComfortAxis {
                name: "pitch",
                column: "pitch_acceleration_rad_s2".into(),
                unit: "rad_s2",
                weighting: Weighting::We,
                factor: PITCH_FACTOR,
            },
        ])
    }

    fn with_law(
        &self,
        law: LawSpec,
        system: SystemKind,
        damper: DamperSetting,
    ) -> Box<dyn VehicleModel> {
        let on = |a: &AxleSetup| AxleSetup {
            system,
            law: law.clone(),
            damper,
            ..a.clone()
        };
        Box::new(HalfCarConfig {
            front: on(&self.front),
            rear: on(&self.rear),
            ..self.clone()
        })
    }

    fn measure_at(&self, x: &[f64]) -> Result<Measure> {
        let cfg = self.with_values(x);
        let run = simulate_half_car(&cfg)?;
        let s = &run.summary;
        if !s.status.is_success() {
            return Err(QvmError::Numerical {
                reason: format!("the half car's run failed: {}", s.explain(&cfg.solver)),
            });
        }
        Ok(measure_over(
            s.objective,
            &s.axles,
            run.samples.iter().map(|x| &x.axles),
            &self.static_loads(),
        ))
    }

    fn vehicle_parameters(&self) -> Vec<(String, f64, &'static str)> {
        let v = &self.vehicle;
        let mut out = vec![
            ("mass".to_string(), v.mass, "kg"),
            ("pitch_inertia".to_string(), v.pitch_inertia, "kg m²"),
            ("a".to_string(), v.a, "m"),
            ("b".to_string(), v.b, "m"),
        ];
        out.push(("seat".to_string(), self.seat, "m"));
        out.extend(corner_parameters(
            Axle::BOTH.into_iter().map(|a| (a.name(), v.axle(a))),
        ));
        out
    }
}

/// The half car in the registry of models.
pub(super) static MODEL: ModelInfo = ModelInfo {
    name: "half-car",
    summary: "A half car: bounce and pitch, the rear wheel a wheelbase behind (docs/half-car.md).",
    corners: &["front", "rear"],
    follows: true,
    build,
};

fn build(s: &ModelSpec) -> Result<Box<dyn VehicleModel>> {
    Ok(Box::new(half_car_config(s)?))
}

/// The half car of `s`: each setting applies to every axle it fits (a vehicle key without an
/// axle's name to both), the rear's own system and law where given.
pub fn half_car_config(s: &ModelSpec) -> Result<HalfCarConfig> {
    refuse(
        "seat_y",
        s.seat_y.is_some(),
        "applies to a model with two tracks (model full-car); the half car has one track",
    )?;
    refuse(
        "track",
        s.track.is_some(),
        "applies to a model with two tracks (model full-car); the half car has one track",
    )?;
    refuse(
        "track_offset",
        s.track_offset.is_some(),
        "applies to a model with two tracks (model full-car); the half car has one track",
    )?;
    refuse(
        "coherence",
        s.coherence.is_some(),
        "relates a random road's two tracks, of a model with two tracks (model full-car); the half car has one track",
    )?;
    refuse(
        "road_right",
        s.road_right.is_some(),
        "a road of its own under the right track applies to a model with two tracks (model full-car); the half car has one track",
    )?;
    let [front, rear] = s.axle_setups("half car")?;
    let vehicle = half_car_vehicle(s.vehicle)?;
    let config = HalfCarConfig {
        vehicle,
        front,
        rear,
        road: s.road.clone(),
        speed: s.speed,
        t_end: s.t_end,
        dt_out: s.dt_out,
        solver: s.solver,
        alpha: s.alpha,
        tire_contact: s.tire_contact,
        hardware: s.hardware.clone(),
        seat: s.seat.unwrap_or(HalfCarConfig::DEFAULT_SEAT),
    };
    config.validated()
}

/// The default half car with `keys` set ([`HalfCarVehicle::set`]), later keys winning.
pub fn half_car_vehicle(keys: &[VehicleKey]) -> Result<HalfCarVehicle> {
    let mut v = HalfCarVehicle::default();
    for k in keys {
        k.apply(|key, x| v.set(key, x))?;
    }
    Ok(v)
}
