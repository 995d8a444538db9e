//! The quarter car through the door: one corner, its law's parameters, Eq. (24) and its
//! linearisation.

use super::build::{refuse, ModelInfo, ModelSpec, VehicleKey};
use super::{ComfortAxis, VehicleModel};
use super::{ReportLine, RunReport, Stat};
use crate::analysis::clairvoyant::Clairvoyant;
use crate::analysis::comfort::Weighting;
use crate::analysis::frequency::quarter_linear_model;
use crate::analysis::linear_model::LinearModel;
use crate::error::{QvmError, Result};
use crate::half_car::HalfCarVehicle;
use crate::model::laws::{choose, LawSpec};
use crate::model::TireContact;
use crate::model::{Actuator, DamperSetting};
use crate::ode::{LaneWidth, SolverStatus};
use crate::optimize::Bounds;
use crate::paper::{law_box, run_measure, Measure};
use crate::road::RoadInput;
use crate::run::{objective, simulate_with, Sample, SimulationConfig};
use crate::{Gains, SystemKind};

impl VehicleModel for SimulationConfig {
    fn vehicle_reads(&self) -> Vec<&'static str> {
        self.vehicle_fields()
    }

    fn columns(&self) -> Vec<String> {
        Sample::COLUMNS.iter().map(|c| c.to_string()).collect()
    }

    fn stream(&self, row: &mut dyn FnMut(&[f64]) -> bool, stats: bool) -> Result<RunReport> {
        let s = simulate_with(self, &mut |x| row(&x.values()))?;
        let e = s.actuator.expect("a simulated run reports its effort");
        let mut lines = vec![
            ReportLine::of(vec![
                ("nfev", Stat::Count(s.stats.nfev)),
                ("accepted", Stat::Count(s.stats.naccept)),
                ("rejected", Stat::Count(s.stats.nreject)),
                ("switches", Stat::Count(s.switches)),
                ("slides", Stat::Count(s.slides)),
                ("sliding_s", Stat::Value(s.sliding_time)),
                ("contact_loss_s", Stat::Value(s.contact_loss.total_time)),
            ]),
            ReportLine::of(vec![
                ("device_peak_force_N", Stat::Value(e.peak_force)),
                ("device_rms_force_N", Stat::Value(e.rms_force)),
                ("device_energy_J", Stat::Value(e.energy)),
                ("device_mean_power_W", Stat::Value(e.mean_power)),
                ("dissipated_J", Stat::Value(e.dissipated)),
                ("injected_J", Stat::Value(e.injected)),
            ]),
        ];
        if stats && self.hardware.stops.any() {
            lines.push(ReportLine::of(vec![
                ("bump_stop_contacts", Stat::Count(s.stops.bump.episodes)),
                ("bump_stop_s", Stat::Value(s.stops.bump.total_time)),
                (
                    "bump_stop_peak_m",
                    Stat::Value(s.stops.bump.peak_penetration),
                ),
                ("bump_stop_energy_J", Stat::Value(s.stops.bump.peak_energy)),
                (
                    "bump_stop_dissipated_J",
                    Stat::Value(s.stops.bump.dissipated),
                ),
                (
                    "rebound_stop_contacts",
                    Stat::Count(s.stops.rebound.episodes),
                ),
                ("rebound_stop_s", Stat::Value(s.stops.rebound.total_time)),
                (
                    "rebound_stop_peak_m",
                    Stat::Value(s.stops.rebound.peak_penetration),
                ),
                (
                    "rebound_stop_energy_J",
                    Stat::Value(s.stops.rebound.peak_energy),
                ),
                (
                    "rebound_stop_dissipated_J",
                    Stat::Value(s.stops.rebound.dissipated),
                ),
            ]));
        }
        // Flights are the unilateral tire's.
        if !stats {
            lines.clear();
        } else if self.tire_contact == TireContact::Unilateral {
            lines.push(ReportLine::of(vec![
                ("airborne", Stat::Count(s.airborne.episodes)),
                ("airborne_s", Stat::Value(s.airborne.total_time)),
                ("longest_flight_s", Stat::Value(s.airborne.longest)),
            ]));
        }
        Ok(RunReport {
            failure: (!s.status.is_success()).then(|| s.explain(&self.solver)),
            stats: lines,
            contact_loss: vec![(None, s.contact_loss)],
            range_exit: s.range_exit,
        })
    }

    fn name(&self) -> &'static str {
        "quarter-car"
    }

    fn corners(&self) -> Vec<&'static str> {
        Vec::new()
    }

    fn check(&self) -> Result<()> {
        self.clone().validated().map(|_| ())
    }

    fn parameter_names(&self) -> Vec<String> {
        if self.system.uses_gains() {
            self.law
                .info
                .parameters
                .iter()
                .map(|p| p.name.to_string())
                .collect()
        } else {
            Vec::new()
        }
    }

    fn values(&self) -> Vec<f64> {
        if self.system.uses_gains() {
            self.law_values()
        } else {
            Vec::new()
        }
    }

    fn tuning_box(&self) -> Result<Bounds> {
        law_box(self.law.info)
    }

    fn objective_at(&self, x: &[f64]) -> Result<(f64, SolverStatus)> {
        let s = objective(&self.at_law_values(x))?;
        Ok((s.objective, s.status))
    }

    fn objectives_at(&self, xs: &[Vec<f64>], lanes: LaneWidth) -> Vec<Result<(f64, SolverStatus)>> {
        let configs: Vec<SimulationConfig> = xs.iter().map(|x| self.at_law_values(x)).collect();
        crate::run::objectives(&configs, lanes)
            .0
            .into_iter()
            .map(|s| s.map(|s| (s.objective, s.status)))
            .collect()
    }

    fn runs_in_lanes(&self) -> bool {
        crate::run::runs_in_lanes(self)
    }

    fn linear_model(&self) -> Result<LinearModel> {
        quarter_linear_model(self)
    }

    fn actuated(&self) -> Result<LinearModel> {
        quarter_linear_model(&SimulationConfig {
            system: SystemKind::Active,
            law: LawSpec::skyhook(Gains::new(0.0, 0.0)?),
            actuator: Actuator::default(),
            ..self.clone()
        })
    }

    fn wheel_roads(&self) -> Result<(Vec<RoadInput>, f64)> {
        Ok((vec![self.road.clone()], self.t_end))
    }

    fn alpha(&self) -> f64 {
        self.alpha
    }

    fn passive_travel(&self, dt_out: f64) -> Result<f64> {
        Clairvoyant {
            vehicle: self.vehicle,
            road: self.road.clone(),
            t_end: self.t_end,
            ..Default::default()
        }
        .passive_peak_travel(dt_out)
    }

    fn on_system(&self, system: SystemKind) -> Box<dyn VehicleModel> {
        Box::new(self.for_system(system))
    }

    fn hardware(&self) -> Option<&crate::model::Hardware> {
        Some(&self.hardware)
    }

    fn with_hardware(&self, hardware: &crate::model::Hardware) -> Option<Box<dyn VehicleModel>> {
        Some(Box::new(SimulationConfig {
            hardware: hardware.clone(),
            ..self.clone()
        }))
    }

    fn laws(&self) -> Vec<Option<&'static str>> {
        vec![self.system.uses_gains().then_some(self.law.info.name)]
    }

    fn dt_out(&self) -> f64 {
        self.dt_out
    }

    fn static_loads(&self) -> Vec<f64> {
        vec![self.vehicle.static_tire_load()]
    }

    fn compared(&self) -> Vec<(&'static str, String)> {
        [
            ("body_acceleration", "body_acceleration_m_s2"),
            ("body_velocity", "body_velocity_m_s"),
            ("body_displacement", "body_displacement_m"),
            ("tire_force", "tire_force_N"),
        ]
        .map(|(n, c)| (n, c.to_string()))
        .to_vec()
    }

    fn comfort_axes(&self, weighting: Weighting) -> Result<Vec<ComfortAxis>> {
        Ok(vec![ComfortAxis {
            name: "vertical",
            column: "body_acceleration_m_s2".into(),
            unit: "m_s2",
            weighting,
            factor: 1.0,
        }])
    }

    fn with_law(
        &self,
        law: LawSpec,
        system: SystemKind,
        damper: DamperSetting,
    ) -> Box<dyn VehicleModel> {
        Box::new(SimulationConfig {
            system,
            law,
            damper,
            ..self.clone()
        })
    }

    fn measure_at(&self, x: &[f64]) -> Result<Measure> {
        let cfg = if self.system.uses_gains() {
            self.with_law_values(x)
        } else {
            self.clone()
        };
        Ok(run_measure(&cfg)?.0)
    }

    fn vehicle_parameters(&self) -> Vec<(String, f64, &'static str)> {
        crate::Vehicle::field_names()
            .into_iter()
            .map(|n| {
                let value = self.vehicle.get(n).expect("a field of the vehicle");
                (n.to_string(), value, crate::Vehicle::unit(n).unwrap_or(""))
            })
            .collect()
    }
}

/// The quarter car in the registry of models.
pub(super) static MODEL: ModelInfo = ModelInfo {
    name: "quarter-car",
    summary: "The paper's quarter car: one corner (docs/model.md).",
    corners: &[],
    follows: false,
    build,
};

impl SimulationConfig {
    /// The run with the law's parameters at `x`; a passive system has none, and its run is
    /// its own.
    fn at_law_values(&self, x: &[f64]) -> SimulationConfig {
        if self.system.uses_gains() {
            self.with_law_values(x)
        } else {
            self.clone()
        }
    }
}

/// The quarter car of `s`: a half car's settings are refused, naming the model that has them.
fn build(s: &ModelSpec) -> Result<Box<dyn VehicleModel>> {
    refuse(
        "seat_y",
        s.seat_y.is_some(),
        "applies to a model with two tracks (model full-car); the quarter car has one corner",
    )?;
    refuse(
        "track",
        s.track.is_some(),
        "applies to a model with two tracks (model full-car); the quarter car has one corner",
    )?;
    refuse(
        "track_offset",
        s.track_offset.is_some(),
        "applies to a model with two tracks (model full-car); the quarter car has one corner",
    )?;
    refuse(
        "coherence",
        s.coherence.is_some(),
        "relates a random road's two tracks, of a model with two tracks (model full-car); the quarter car has one corner",
    )?;
    refuse(
        "road_right",
        s.road_right.is_some(),
        "a road of its own under the right track applies to a model with two tracks (model full-car); the quarter car has one corner",
    )?;
    refuse(
        "seat",
        s.seat.is_some(),
        "applies to a model with a body (model half-car); the quarter car has none",
    )?;
    if let Some(c) = s.corner_laws.first() {
        let what = if c.system.is_some() { "system" } else { "law" };
        refuse(
            &format!("{}.{what}", c.corner),
            true,
            "applies to a model of several corners (model half-car); the quarter car has one",
        )?;
    }
    if let Some((name, _)) = s.params.iter().find(|(n, _)| n.contains('.')) {
        refuse(
            &crate::half_car::own_param_field(name),
            true,
            "gives an axle or corner its own value, on a model of several corners (model half-car or full-car); the quarter car has one corner",
        )?;
    }
    refuse(
        "speed",
        s.speed.is_some(),
        "applies to a model whose wheels follow one another; the quarter car's road carries its own speed",
    )?;
    let vehicle = quarter_vehicle(s.vehicle)?;
    let choice = choose(s.system, s.law, s.params, s.c_min, s.c_max)?;
    let config = SimulationConfig {
        system: s.system,
        vehicle,
        law: choice.law,
        damper: choice.damper,
        t_end: SimulationConfig::end_time(&s.road, s.t_end),
        road: s.road.clone(),
        dt_out: s.dt_out,
        solver: s.solver,
        alpha: s.alpha,
        tire_contact: s.tire_contact,
        hardware: s.hardware.clone(),
        actuator: s.actuator,
        plant: s.plant,
        ..Default::default()
    };
    Ok(Box::new(config.validated()?))
}

/// Table 1 with `keys` set, later keys winning; a half car's key is refused, naming it.
pub fn quarter_vehicle(keys: &[VehicleKey]) -> Result<crate::Vehicle> {
    let mut vehicle = crate::Vehicle::paper();
    for k in keys {
        k.apply(|key, x| {
            if key.contains('.') || HalfCarVehicle::BODY_KEYS.contains(&key) {
                return Err(QvmError::Inconsistent {
                    field: key.into(),
                    reason: "is a half car's key (model half-car: [front], [rear], mass, pitch_inertia, a, b); the quarter car has one corner".into(),
                });
            }
            vehicle.set(key, x)
        })?;
    }
    Ok(vehicle)
}
