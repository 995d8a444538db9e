//! One half-car run: the vehicle, each axle's system and law, the road and its speed, the
//! seat, the solver and the outputs, with every default defined once.

use super::model::HalfCar;
use super::vehicle::{Axle, HalfCarVehicle};
use crate::error::{QvmError, Result};
use crate::model::laws::LawSpec;
use crate::model::{Actuator, DamperSetting, SystemKind, TireContact};
use crate::ode::SolverOptions;
use crate::road::{Road, RoadInput};
use crate::run::SimulationConfig;

/// What one axle carries: its system (the device) and its law, as a quarter car's run gives
/// them.
#[derive(Debug, Clone, PartialEq)]
pub struct AxleSetup {
    /// The system form of the axle.
    pub system: SystemKind,
    /// The control law.
    pub law: LawSpec,
    /// The variable damper's range.
    pub damper: DamperSetting,
    /// Force limit, sampled control and semi-active low state (no lag: see
    /// [`HalfCarConfig::validated`]).
    pub actuator: Actuator,
}

impl Default for AxleSetup {
    /// The passive non-linear system, the paper's skyhook gains for when a law is set.
    fn default() -> Self {
        let quarter = SimulationConfig::default();
        AxleSetup {
            system: quarter.system,
            law: quarter.law,
            damper: quarter.damper,
            actuator: quarter.actuator,
        }
    }
}

impl AxleSetup {
    /// This axle on `system`, as [`SimulationConfig::for_system`]: with its law where the law
    /// runs there, the skyhook where it does not, no law on a passive system.
    pub fn for_system(&self, system: SystemKind) -> AxleSetup {
        let cfg = SimulationConfig {
            system: self.system,
            law: self.law.clone(),
            damper: self.damper,
            actuator: self.actuator,
            ..Default::default()
        }
        .for_system(system);
        AxleSetup {
            system,
            law: cfg.law,
            damper: cfg.damper,
            actuator: cfg.actuator,
        }
    }

    /// Its device, as a quarter car's run of its system and law has it.
    fn device(&self) -> crate::model::Device {
        SimulationConfig {
            system: self.system,
            law: self.law.clone(),
            damper: self.damper,
            ..Default::default()
        }
        .device()
    }

    /// Whether its device has the passive damper (a damper table's place).
    pub(crate) fn has_passive_damper(&self) -> bool {
        matches!(
            self.device(),
            crate::model::Device::PassiveDamper | crate::model::Device::Dissipative
        )
    }

    /// Whether its device is a variable damper (a band's place).
    pub(crate) fn has_variable_damper(&self) -> bool {
        matches!(self.device(), crate::model::Device::VariableDamper(_))
    }
}

/// Everything that defines one half-car run. The default is the terrain half car
/// ([`HalfCarVehicle::terrain`]) with passive non-linear axles on the paper's double bump, the
/// rear wheel meeting each bump a wheelbase later at the bump's speed, at 1 ms until both
/// wheels have settled after bump 2 (0-4.864 s, [`HalfCarConfig::end_time`]), the seat
/// above the centre of mass.
///
/// ```
/// use qvm_core::half_car::HalfCarConfig;
/// assert!(HalfCarConfig::default().validated().is_ok());
/// let bad = HalfCarConfig { seat: 2.0, ..Default::default() };
/// assert!(bad.validated().unwrap_err().to_string().contains("seat"));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct HalfCarConfig {
    /// The vehicle.
    pub vehicle: HalfCarVehicle,
    /// The front axle's system and law.
    pub front: AxleSetup,
    /// The rear axle's system and law.
    pub rear: AxleSetup,
    /// The road under the front wheel.
    pub road: RoadInput,
    /// The vehicle's speed for a road given in time (a sine, bumps without their own speed),
    /// m/s; `None`: each bump's own speed.
    pub speed: Option<f64>,
    /// End time, s; `None`: from the road, as [`HalfCarConfig::end_time`] gives it.
    pub t_end: Option<f64>,
    /// Output interval, s.
    pub dt_out: f64,
    /// Solver settings.
    pub solver: SolverOptions,
    /// Weight `α` of the wheel accelerations in the objective.
    pub alpha: f64,
    /// Bilateral or unilateral tires (both wheels).
    pub tire_contact: TireContact,
    /// Measured elements at both axles in place of the paper's laws.
    pub hardware: crate::model::Hardware,
    /// Seat position ahead of the centre of mass, m (negative: behind), within the wheelbase.
    pub seat: f64,
}

impl Default for HalfCarConfig {
    fn default() -> Self {
        HalfCarConfig {
            vehicle: HalfCarVehicle::default(),
            front: AxleSetup::default(),
            rear: AxleSetup::default(),
            road: RoadInput::double_bump(),
            speed: None,
            t_end: None,
            dt_out: SimulationConfig::DEFAULT_DT_OUT,
            solver: SolverOptions::default(),
            alpha: SimulationConfig::DEFAULT_ALPHA,
            tire_contact: TireContact::Bilateral,
            hardware: Default::default(),
            seat: HalfCarConfig::DEFAULT_SEAT,
        }
    }
}

impl HalfCarConfig {
    /// The default seat position: above the centre of mass, m.
    pub const DEFAULT_SEAT: f64 = 0.0;

    /// This run with both axles on `system` ([`AxleSetup::for_system`]), as the comparisons
    /// run each system.
    pub fn for_system(&self, system: SystemKind) -> HalfCarConfig {
        let mut cfg = HalfCarConfig {
            front: self.front.for_system(system),
            rear: self.rear.for_system(system),
            ..self.clone()
        };
        // A comparison's system without a passive damper at any axle runs without the table,
        // and one without a variable damper without the band.
        if !(cfg.front.has_passive_damper() || cfg.rear.has_passive_damper()) {
            cfg.hardware.damper = None;
        }
        if !(cfg.front.has_variable_damper() || cfg.rear.has_variable_damper()) {
            cfg.hardware.damper_band = None;
        }
        cfg
    }

    /// The axle's setup.
    pub fn setup(&self, axle: Axle) -> &AxleSetup {
        match axle {
            Axle::Front => &self.front,
            Axle::Rear => &self.rear,
        }
    }

    /// The road under `axle`'s wheel.
    pub fn road_of(&self, axle: Axle) -> Result<RoadInput> {
        match axle {
            Axle::Front => Ok(self.road.clone()),
            Axle::Rear => self.road.behind(self.vehicle.wheelbase(), self.speed),
        }
    }

    /// The run's end time, s: `t_end`, or the road's ([`HalfCarConfig::end_time`]).
    pub fn end(&self) -> Result<f64> {
        Self::end_time(&self.vehicle, &self.road, self.speed, self.t_end)
    }

    /// The end time on `road` at `speed` for a half car: `t_end` when given, else when the
    /// rear wheel leaves a road that has an end (a profile), else the quarter car's default
    /// window ([`SimulationConfig::settled_after`]) after the last bump under either wheel.
    ///
    /// ```
    /// use qvm_core::half_car::{HalfCarConfig, HalfCarVehicle};
    /// use qvm_core::RoadInput;
    /// // The rear wheel ends bump 2 at 2 + 2.4 m / (10 km/h) + 0.5 = 3.364 s; 1.5 s of settling.
    /// let t = HalfCarConfig::end_time(&HalfCarVehicle::terrain(), &RoadInput::double_bump(), None, None);
    /// assert!((t.unwrap() - 4.864).abs() < 1e-12);
    /// ```
    pub fn end_time(
        vehicle: &HalfCarVehicle,
        road: &RoadInput,
        speed: Option<f64>,
        t_end: Option<f64>,
    ) -> Result<f64> {
        Self::end_time_behind(vehicle.wheelbase(), road, speed, t_end)
    }

    /// [`HalfCarConfig::end_time`] for wheels `wheelbase` (m) behind the first ones.
    pub fn end_time_behind(
        wheelbase: f64,
        road: &RoadInput,
        speed: Option<f64>,
        t_end: Option<f64>,
    ) -> Result<f64> {
        if let Some(t) = t_end {
            return Ok(t);
        }
        match road {
            RoadInput::Profile(p) => {
                let t = p.behind(wheelbase).duration();
                if t.is_finite() {
                    Ok(t)
                } else {
                    Err(QvmError::Inconsistent {
                        field: "speed_end".into(),
                        reason: "the vehicle stops before its rear wheel leaves the road; give a larger speed_end or a t_end".into(),
                    })
                }
            }
            RoadInput::Bumps(_) => {
                let rear = road.behind(wheelbase, speed)?;
                let last = [rear.last_bump_end(), road.last_bump_end()];
                Ok(SimulationConfig::settled_after(
                    last.into_iter().flatten().reduce(f64::max),
                ))
            }
            RoadInput::Open(r) => {
                let rear = road.behind(wheelbase, speed)?;
                match (r.duration(), rear.duration()) {
                    (Some(a), Some(b)) => Ok(a.max(b)),
                    _ => {
                        let last = [rear.last_bump_end(), road.last_bump_end()];
                        Ok(SimulationConfig::settled_after(
                            last.into_iter().flatten().reduce(f64::max),
                        ))
                    }
                }
            }
            _ => Ok(SimulationConfig::DEFAULT_T_END),
        }
    }

    /// The quarter-car run of `axle`: its wheel and elements with the body's static share as
    /// `ms`, its system and law, its road. Its errors name the axle (`front.` + field).
    pub fn axle_config(&self, axle: Axle) -> Result<SimulationConfig> {
        let base = SimulationConfig {
            vehicle: self.vehicle.axle(axle),
            road: self.road_of(axle)?,
            t_end: self.end()?,
            dt_out: self.dt_out,
            solver: self.solver,
            alpha: self.alpha,
            tire_contact: self.tire_contact,
            hardware: self.hardware.clone(),
            ..Default::default()
        };
        self.setup(axle).corner_run(base, axle.name(), "half car")
    }

    /// Check every field; the error names it.
    pub fn validated(self) -> Result<Self> {
        self.vehicle.validated()?;
        let (a, b) = (self.vehicle.a, self.vehicle.b);
        if !(self.seat.is_finite() && (-b..=a).contains(&self.seat)) {
            return Err(QvmError::invalid(
                "seat",
                self.seat,
                &format!("must lie within the wheelbase, from -b = {} to a = {a} m ahead of the centre of mass", -b),
            ));
        }
        self.hardware.refuse_mr_damper_on("half car")?;
        let runs = Axle::BOTH.map(|a| self.axle_config(a));
        let runs: Vec<SimulationConfig> = runs.into_iter().collect::<Result<_>>()?;
        SimulationConfig::refuse_unfitted_hardware(&self.hardware, &runs, "half car")?;
        Ok(self)
    }

    /// The breakpoints of both wheels' roads in `(0, t_end)`, sorted.
    pub(super) fn breakpoints(&self, roads: &[RoadInput; 2], t_end: f64) -> Vec<f64> {
        let mut b: Vec<f64> = roads
            .iter()
            .flat_map(|r| r.breakpoints(0.0, t_end))
            .collect();
        b.sort_by(f64::total_cmp);
        b.dedup();
        b
    }

    /// The axles' runs and, from them, the model (each law built once).
    pub(super) fn model<'c>(&self, axles: &'c [SimulationConfig; 2]) -> Result<HalfCar<'c>> {
        let cars = [axles[0].model()?, axles[1].model()?];
        Ok(HalfCar::new(self.vehicle, cars, self.alpha))
    }
}

impl AxleSetup {
    /// The quarter-car run of a corner `name` of a `model` with this system, law and device
    /// on `base` (its vehicle, road and the run's shared settings), validated: its errors name
    /// the corner (`front.` + field) but for the run's shared settings.
    pub(crate) fn corner_run(
        &self,
        base: SimulationConfig,
        name: &str,
        model: &str,
    ) -> Result<SimulationConfig> {
        let prefix = format!("{name}.");
        if self.actuator.lag != 0.0 {
            return Err(QvmError::Inconsistent {
                field: format!("{prefix}lag"),
                reason: format!(
                    "the {model} has no actuator-lag state; the lag applies to the quarter car"
                ),
            });
        }
        let mut cfg = SimulationConfig {
            system: self.system,
            actuator: self.actuator,
            law: self.law.clone(),
            damper: self.damper,
            plant: crate::model::Plant::NonLinear,
            y0: [0.0; 4],
            ..base
        };
        // The vehicle's damper table, at the corners that have a passive damper.
        cfg.keep_hardware_where_it_fits();
        let shared = [
            "t_end",
            "dt_out",
            "rtol",
            "atol",
            "alpha",
            "first_step",
            "max_step",
            "max_steps",
        ];
        cfg.validated().map_err(|e| {
            if shared.contains(&e.field()) {
                e
            } else {
                e.in_field(&prefix)
            }
        })
    }
}
