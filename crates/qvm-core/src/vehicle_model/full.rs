//! The full car through the door: four corners (`front_left_`, ...), every corner's law
//! parameters, the mean of the corners' Eq. (24), and the seat's ISO 2631-1 comfort in
//! vertical, pitch and roll.

use super::build::{ModelInfo, ModelSpec};
use super::corners::{corner_line, corner_parameters, measure_over, run_line, seat_line};
use super::{ComfortAxis, VehicleModel};
use super::{ReportLine, RunReport, Stat};
use crate::analysis::comfort::Weighting;
use crate::analysis::linear_model::LinearModel;
use crate::error::{QvmError, Result};
use crate::full_car::{
    full_car_linear_model, full_car_objective, full_car_seat_comfort, simulate_full_car, Corner,
    FullCarConfig, FullCarSample, FullCarVehicle, ROLL_FACTOR,
};
use crate::half_car::{Axle, AxleSetup, PITCH_FACTOR};
use crate::model::laws::LawSpec;
use crate::model::DamperSetting;
use crate::ode::SolverStatus;
use crate::optimize::Bounds;
use crate::paper::Measure;
use crate::road::RoadInput;
use crate::{Gains, SystemKind};

impl VehicleModel for FullCarConfig {
    fn name(&self) -> &'static str {
        "full-car"
    }

    fn corners(&self) -> Vec<&'static str> {
        Corner::ALL.iter().map(|c| c.name()).collect()
    }

    fn check(&self) -> Result<()> {
        self.clone().validated().map(|_| ())
    }

    fn parameter_names(&self) -> Vec<String> {
        FullCarConfig::parameter_names(self)
    }

    fn values(&self) -> Vec<f64> {
        FullCarConfig::values(self)
    }

    fn tuning_box(&self) -> Result<Bounds> {
        FullCarConfig::tuning_box(self)
    }

    fn objective_at(&self, x: &[f64]) -> Result<(f64, SolverStatus)> {
        full_car_objective(&self.with_values(x))
    }

    fn linear_model(&self) -> Result<LinearModel> {
        full_car_linear_model(self)
    }

    fn actuated(&self) -> Result<LinearModel> {
        let corner = AxleSetup {
            system: SystemKind::Active,
            law: LawSpec::skyhook(Gains::new(0.0, 0.0)?),
            ..Default::default()
        };
        full_car_linear_model(&FullCarConfig {
            corners: std::array::from_fn(|_| corner.clone()),
            ..self.clone()
        })
    }

    fn wheel_roads(&self) -> Result<(Vec<RoadInput>, f64)> {
        Ok((
            Corner::ALL
                .iter()
                .map(|&c| self.road_of(c))
                .collect::<Result<_>>()?,
            self.end()?,
        ))
    }

    fn alpha(&self) -> f64 {
        self.alpha
    }

    fn passive_travel(&self, dt_out: f64) -> Result<f64> {
        let passive = FullCarConfig {
            corners: std::array::from_fn(|_| AxleSetup::default()),
            dt_out,
            ..self.clone()
        };
        let run = simulate_full_car(&passive)?;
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
            .corners
            .iter()
            .map(|c| c.peak_travel)
            .fold(0.0, f64::max))
    }

    fn columns(&self) -> Vec<String> {
        FullCarSample::columns()
    }

    fn stream(&self, row: &mut dyn FnMut(&[f64]) -> bool, stats: bool) -> Result<RunReport> {
        let run = simulate_full_car(self)?;
        for s in &run.samples {
            if !row(&s.values()) {
                break;
            }
        }
        let s = &run.summary;
        let mut lines = vec![run_line(&s.stats, s.objective)];
        for c in Corner::ALL {
            lines.push(corner_line(&s.corners[c.index()], c.name()));
        }
        if self.vehicle.arb_front_play > 0.0 || self.vehicle.arb_rear_play > 0.0 {
            lines.push(
                ReportLine::of(vec![
                    ("front_engagements", Stat::Count(s.bar_engagements[0])),
                    ("rear_engagements", Stat::Count(s.bar_engagements[1])),
                ])
                .labelled("anti_roll_bars"),
            );
        }
        if stats {
            lines.push(seat_line(full_car_seat_comfort(&run.samples).map(|c| {
                vec![
                    ("a_w_vertical_m_s2", c.vertical.a_w),
                    ("a_w_pitch_rad_s2", c.pitch.a_w),
                    ("a_w_roll_rad_s2", c.roll.a_w),
                    ("a_v_m_s2", c.combined),
                ]
            })));
        } else {
            lines.clear();
        }
        Ok(RunReport {
            failure: (!s.status.is_success()).then(|| s.explain(&self.solver)),
            stats: lines,
            contact_loss: Corner::ALL
                .iter()
                .map(|c| (Some(c.name()), s.corners[c.index()].contact_loss))
                .collect(),
            range_exit: None,
        })
    }

    fn on_system(&self, system: SystemKind) -> Box<dyn VehicleModel> {
        Box::new(self.for_system(system))
    }

    fn hardware(&self) -> Option<&crate::model::Hardware> {
        Some(&self.hardware)
    }

    fn with_hardware(&self, hardware: &crate::model::Hardware) -> Option<Box<dyn VehicleModel>> {
        Some(Box::new(FullCarConfig {
            hardware: hardware.clone(),
            ..self.clone()
        }))
    }

    fn laws(&self) -> Vec<Option<&'static str>> {
        self.corners
            .iter()
            .map(|a| a.system.uses_gains().then_some(a.law.info.name))
            .collect()
    }

    fn dt_out(&self) -> f64 {
        self.dt_out
    }

    fn static_loads(&self) -> Vec<f64> {
        Corner::ALL
            .map(|c| self.vehicle.corner(c).static_tire_load())
            .to_vec()
    }

    fn compared(&self) -> Vec<(&'static str, String)> {
        let mut out = [
            ("seat_acceleration", "seat_acceleration_m_s2"),
            ("heave_acceleration", "heave_acceleration_m_s2"),
            ("pitch_acceleration", "pitch_acceleration_rad_s2"),
            ("roll_acceleration", "roll_acceleration_rad_s2"),
            ("pitch", "pitch_rad"),
            ("roll", "roll_rad"),
        ]
        .map(|(n, c)| (n, c.to_string()))
        .to_vec();
        for (n, c) in [
            ("front_left_tire_force", "front_left_tire_force_N"),
            ("front_right_tire_force", "front_right_tire_force_N"),
            ("rear_left_tire_force", "rear_left_tire_force_N"),
            ("rear_right_tire_force", "rear_right_tire_force_N"),
        ] {
            out.push((n, c.to_string()));
        }
        out
    }

    fn comfort_axes(&self, weighting: Weighting) -> Result<Vec<ComfortAxis>> {
        if weighting != Weighting::Wk {
            return Err(QvmError::Inconsistent {
                field: "weighting".into(),
                reason: "applies to the quarter car; a full car's seat is weighted by ISO 2631-1's Wk (vertical) and We (pitch, roll)".into(),
            });
        }
        let axis = |name, column: &str, unit, weighting, factor| ComfortAxis {
            name,
            column: column.into(),
            unit,
            weighting,
            factor,
        };
        Ok(vec![
            axis(
                "vertical",
                "seat_acceleration_m_s2",
                "m_s2",
                Weighting::Wk,
                1.0,
            ),
            axis(
                "pitch",
                "pitch_acceleration_rad_s2",
                "rad_s2",
                Weighting::We,
                PITCH_FACTOR,
            ),
            axis(
                "roll",
                "roll_acceleration_rad_s2",
                "rad_s2",
                Weighting::We,
                ROLL_FACTOR,
            ),
        ])
    }

    fn vehicle_parameters(&self) -> Vec<(String, f64, &'static str)> {
        let v = &self.vehicle;
        let mut out = vec![
            ("mass".to_string(), v.mass, "kg"),
            ("pitch_inertia".to_string(), v.pitch_inertia, "kg m²"),
            ("roll_inertia".to_string(), v.roll_inertia, "kg m²"),
            ("a".to_string(), v.a, "m"),
            ("b".to_string(), v.b, "m"),
            ("track_front".to_string(), v.track_front, "m"),
            ("track_rear".to_string(), v.track_rear, "m"),
            ("arb_front".to_string(), v.arb_front, "N m/rad"),
            ("arb_rear".to_string(), v.arb_rear, "N m/rad"),
            ("arb_front_play".to_string(), v.arb_front_play, "m"),
            ("arb_rear_play".to_string(), v.arb_rear_play, "m"),
            ("seat".to_string(), self.seat[0], "m"),
            ("seat_y".to_string(), self.seat[1], "m"),
        ];
        out.extend(corner_parameters(
            Corner::ALL.into_iter().map(|c| (c.name(), v.corner(c))),
        ));
        out
    }

    fn vehicle_reads(&self) -> Vec<&'static str> {
        let mut keys = FullCarVehicle::BODY_KEYS.to_vec();
        for c in Corner::ALL {
            let fields = self.corner_config(c).map(|q| q.vehicle_fields());
            for k in fields.unwrap_or_default() {
                if !keys.contains(&k) {
                    keys.push(k);
                }
            }
        }
        keys
    }

    fn with_law(
        &self,
        law: LawSpec,
        system: SystemKind,
        damper: DamperSetting,
    ) -> Box<dyn VehicleModel> {
        Box::new(FullCarConfig {
            corners: self.corners.clone().map(|a| AxleSetup {
                system,
                law: law.clone(),
                damper,
                ..a
            }),
            ..self.clone()
        })
    }

    fn measure_at(&self, x: &[f64]) -> Result<Measure> {
        let cfg = self.with_values(x);
        let run = simulate_full_car(&cfg)?;
        let s = &run.summary;
        if !s.status.is_success() {
            return Err(QvmError::Numerical {
                reason: format!("the full car's run failed: {}", s.explain(&cfg.solver)),
            });
        }
        Ok(measure_over(
            s.objective,
            &s.corners,
            run.samples.iter().map(|x| &x.corners),
            &self.static_loads(),
        ))
    }
}

/// The full car in the registry of models.
pub(super) static MODEL: ModelInfo = ModelInfo {
    name: "full-car",
    summary:
        "A full car: heave, pitch and roll on four corners, a road per track (docs/full-car.md).",
    corners: &["front_left", "front_right", "rear_left", "rear_right"],
    follows: true,
    build,
};

fn build(s: &ModelSpec) -> Result<Box<dyn VehicleModel>> {
    Ok(Box::new(full_car_config(s)?))
}

/// The full car of `s`: each setting applies to every corner it fits (the law flags per axle,
/// the rear's own system and law to both rear corners; a vehicle key without a table to every
/// corner).
pub fn full_car_config(s: &ModelSpec) -> Result<FullCarConfig> {
    let corners: Vec<(&str, Axle)> = Corner::ALL.iter().map(|c| (c.name(), c.axle())).collect();
    let setups = s.corner_setups("full car", &corners)?;
    let mut vehicle = FullCarVehicle::default();
    for k in s.vehicle {
        k.apply(|key, x| vehicle.set(key, x))?;
    }
    let default = FullCarConfig::DEFAULT_SEAT;
    let corners: [AxleSetup; 4] = std::array::from_fn(|i| setups[i].clone());
    let config = FullCarConfig {
        vehicle,
        corners,
        road: s.road.clone(),
        track: s.track.unwrap_or_default(),
        track_offset: s.track_offset.unwrap_or(0.0),
        road_right: s.road_right.clone(),
        coherence: s.coherence.unwrap_or_default(),
        speed: s.speed,
        t_end: s.t_end,
        dt_out: s.dt_out,
        solver: s.solver,
        alpha: s.alpha,
        tire_contact: s.tire_contact,
        hardware: s.hardware.clone(),
        seat: [s.seat.unwrap_or(default[0]), s.seat_y.unwrap_or(default[1])],
    };
    if s.coherence.is_some() && !config.coherence_applies() {
        return Err(QvmError::Inconsistent {
            field: "coherence".into(),
            reason: if config.track != crate::full_car::Track::Both {
                format!("relates the two tracks' random roads; with the road on the {} track alone the other is flat", config.track.name())
            } else if config.road_right.is_some() {
                "relates the two tracks of a random road; the right track has a road of its own (a profile of two tracks)".into()
            } else {
                "relates the two tracks of a random road (iso8608); this road is not one".into()
            },
        });
    }
    config.validated()
}
