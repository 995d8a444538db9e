//! One validated description of a run: system, vehicle, gains, road, solver, actuator and
//! outputs, with every default defined once.

use crate::error::{
    require_each, require_finite, require_non_negative, require_positive, QvmError, Result,
};
use crate::model::laws::{LawContext, LawSpec, RunLaw};
use crate::model::{
    Actuator, DamperSetting, Device, Hardware, Plant, QuarterCar, SystemKind, TireContact,
};
use crate::ode::SolverOptions;
use crate::road::RoadInput;
use crate::vehicle::Vehicle;

/// Everything that defines one run. [`SimulationConfig::default`] is the paper's setting:
/// passive non-linear system, the skyhook at `b_s = 841`, `b_u = 2512`, double bump, 0-4 s, 1 ms output,
/// `rtol = 1e-6`, `atol = 1e-9`, `α = 5`.
///
/// ```
/// use qvm_core::{SimulationConfig, SystemKind};
/// let cfg = SimulationConfig { system: SystemKind::Active, ..Default::default() };
/// assert!(cfg.validated().is_ok());
/// let bad = SimulationConfig { t_end: 0.0, ..Default::default() };
/// assert!(bad.validated().unwrap_err().to_string().contains("t_end"));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct SimulationConfig {
    /// The system form.
    pub system: SystemKind,
    /// The vehicle.
    pub vehicle: Vehicle,
    /// The road.
    pub road: RoadInput,
    /// End time, s (the run starts at 0).
    pub t_end: f64,
    /// Output interval, s.
    pub dt_out: f64,
    /// Solver settings.
    pub solver: SolverOptions,
    /// Initial state `[z_s, z_u, ż_s, ż_u]` relative to static equilibrium on the road at
    /// `t = 0` (a road that starts at height `h0` adds `h0` to both displacements).
    pub y0: [f64; 4],
    /// Weight `α` of the wheel acceleration in the objective (Eq. 24).
    pub alpha: f64,
    /// Bilateral (the paper's default) or unilateral tire contact.
    pub tire_contact: TireContact,
    /// Actuator limits, sampled control, semi-active low state.
    pub actuator: Actuator,
    /// The control law and its parameter values (the paper's skyhook at Table 2's best by
    /// default).
    pub law: LawSpec,
    /// The variable damper's range, for the semi-active laws other than the paper's (the
    /// vehicle's default, `c_sh1 / 2` to `2 c_sh1`, where not given).
    pub damper: DamperSetting,
    /// The plant: the system's own elements, or their tangent at equilibrium.
    pub plant: Plant,
    /// Measured elements in place of the paper's spring and damper laws (none by default).
    pub hardware: Hardware,
}

impl Default for SimulationConfig {
    fn default() -> Self {
        SimulationConfig {
            system: SystemKind::Passive,
            vehicle: Vehicle::paper(),
            road: RoadInput::double_bump(),
            t_end: SimulationConfig::DEFAULT_T_END,
            dt_out: SimulationConfig::DEFAULT_DT_OUT,
            solver: SolverOptions::default(),
            y0: [0.0; 4],
            alpha: SimulationConfig::DEFAULT_ALPHA,
            tire_contact: TireContact::Bilateral,
            actuator: Actuator::default(),
            law: LawSpec::default(),
            damper: DamperSetting::default(),
            plant: Plant::default(),
            hardware: Hardware::default(),
        }
    }
}

impl SimulationConfig {
    /// The default end time, s: the paper's 4 s horizon.
    pub const DEFAULT_T_END: f64 = 4.0;
    /// The default output interval, s.
    pub const DEFAULT_DT_OUT: f64 = 1e-3;
    /// The default weight `α` of the wheel acceleration (Eq. 24).
    pub const DEFAULT_ALPHA: f64 = 5.0;

    /// The settling time a default window leaves after the road's last bump, s: the paper's
    /// window ends 1.5 s after its bump 2.
    pub const DEFAULT_SETTLING: f64 = 1.5;

    /// The end time of a run on `road`: `t_end` when given, else the time to drive a road that
    /// has an end (a profile), else the default 4 s, made longer where a bump ends less than
    /// [`Self::DEFAULT_SETTLING`] before it (no bump is cut off).
    ///
    /// ```
    /// use qvm_core::{road::{BumpSequence, CosineBump}, RoadInput, SimulationConfig};
    /// assert_eq!(SimulationConfig::end_time(&RoadInput::double_bump(), None), 4.0);
    /// assert_eq!(SimulationConfig::end_time(&RoadInput::Flat, Some(2.5)), 2.5);
    /// let late = BumpSequence::new(vec![CosineBump::new(0.05, 6.0, 0.3).unwrap()]).unwrap();
    /// assert!((SimulationConfig::end_time(&RoadInput::Bumps(late), None) - 7.8).abs() < 1e-12);
    /// ```
    pub fn end_time(road: &RoadInput, t_end: Option<f64>) -> f64 {
        t_end
            .or_else(|| road.duration())
            .unwrap_or_else(|| Self::settled_after(road.last_bump_end()))
    }

    /// The default window on roads whose last bump ends at `last` (s): 4 s, or the settling
    /// time after it when that is longer.
    pub fn settled_after(last: Option<f64>) -> f64 {
        last.map_or(Self::DEFAULT_T_END, |t| {
            Self::DEFAULT_T_END.max(t + Self::DEFAULT_SETTLING)
        })
    }

    /// Check every field; the error names it.
    pub fn validated(self) -> Result<Self> {
        self.vehicle.validated()?;
        self.plant.elements(self.system)?;
        if !(self.t_end.is_finite() && self.t_end > 0.0 && self.t_end <= 1e9) {
            return Err(QvmError::invalid(
                "t_end",
                self.t_end,
                "must be greater than 0 and at most 1e9 s",
            ));
        }
        require_positive("dt_out", self.dt_out)?;
        if self.dt_out > self.t_end {
            return Err(QvmError::invalid(
                "dt_out",
                self.dt_out,
                &format!(
                    "must not exceed t_end = {} s (a smaller dt_out, or a longer t_end)",
                    crate::error::readable(self.t_end)
                ),
            ));
        }
        if self.t_end / self.dt_out >= (1u64 << 52) as f64 {
            return Err(QvmError::invalid(
                "dt_out",
                self.dt_out,
                "gives more than 2^52 output samples; use a larger dt_out",
            ));
        }
        self.solver.validated()?;
        require_each("y0", &self.y0, require_finite)?;
        require_non_negative("alpha", self.alpha)?;
        self.actuator.validated()?;
        self.damper.range(&self.vehicle)?;
        self.law.validated()?;
        if self.system.uses_gains() || !self.law.is_default_law() {
            self.law.check_system(self.system)?;
        }
        self.check_actuator_applies()?;
        self.check_hardware_applies()?;
        super::mr::check_applies(&self)?;
        super::damper_band::check_applies(&self)?;
        Ok(self)
    }

    /// Refuses a damper table where the device has no passive damper (an actuator, a
    /// variable damper) or where the low state replaces it.
    fn check_hardware_applies(&self) -> Result<()> {
        let h = self.hardware.clone().validated()?;
        if h.damper.is_none() {
            return Ok(());
        }
        let reason = match self.device() {
            Device::PassiveDamper => return Ok(()),
            Device::Dissipative if self.actuator.low_damping.is_none() => return Ok(()),
            Device::Dissipative => "low_damping replaces the passive damper in the semi-active OFF state; give one of them".to_string(),
            Device::VariableDamper(_) => format!(
                "applies to the passive damper and the paper's semi-active OFF state; the {} law runs on a variable damper, set by c_min and c_max",
                self.law.info.name
            ),
            Device::Actuator | Device::PrintedSignActuator => format!(
                "applies to the passive damper and the paper's semi-active OFF state; {} has an actuator and no passive damper",
                self.system
            ),
        };
        Err(QvmError::Inconsistent {
            field: "damper_table".into(),
            reason,
        })
    }

    /// Refuses actuator settings that the system's device does not have: a passive damper has
    /// no force limit, lag or controller, and only a semi-active device has a low state.
    fn check_actuator_applies(&self) -> Result<()> {
        let (a, ideal) = (&self.actuator, Actuator::default());
        let device = self.device();
        // An MR damper under an on-off law decides at the controller's samples where given
        // (its other settings are its own check's).
        let mr = self.hardware.mr_damper.is_some();
        if let Device::VariableDamper(_) = device {
            let set = [
                ("force_limit", a.force_limit != ideal.force_limit),
                ("sample_rate", a.sample_rate.is_some() && !mr),
                ("lag", a.lag != ideal.lag),
                ("low_damping", a.low_damping.is_some()),
            ];
            if let Some((field, _)) = set.iter().find(|(_, given)| *given) {
                return Err(QvmError::Inconsistent {
                    field: (*field).into(),
                    reason: format!(
                        "applies to the actuator and the paper's semi-active device; the {} law runs on a variable damper, set by c_min and c_max",
                        self.law.info.name
                    ),
                });
            }
        }
        let set = [
            ("force_limit", a.force_limit != ideal.force_limit),
            ("sample_rate", a.sample_rate.is_some()),
            ("lag", a.lag != ideal.lag),
        ];
        if !device.uses_law() {
            if let Some((field, _)) = set.iter().find(|(_, given)| *given) {
                return Err(QvmError::Inconsistent {
                    field: (*field).into(),
                    reason: format!(
                        "applies to the active and semi-active systems; {} has no actuator",
                        self.system
                    ),
                });
            }
        }
        if a.low_damping.is_some() && device != Device::Dissipative {
            return Err(QvmError::Inconsistent {
                field: "low_damping".into(),
                reason: format!(
                    "applies to the semi-active system only; {} has no low state",
                    self.system
                ),
            });
        }
        Ok(())
    }

    /// The device of the run: the system's, except that a semi-active law other than the
    /// paper's runs on a variable damper.
    pub fn device(&self) -> Device {
        match self.system.device() {
            Device::Dissipative if !self.law.info.paper_device => {
                Device::VariableDamper(self.damper.resolve(&self.vehicle))
            }
            d => d,
        }
    }

    /// The variable damper's linear range, where the run's device is one set by it (not by a
    /// measured band, nor replaced by an MR damper).
    pub fn damper_range(&self) -> Option<crate::model::DamperRange> {
        match self.device() {
            Device::VariableDamper(r)
                if self.hardware.damper_band.is_none() && self.hardware.mr_damper.is_none() =>
            {
                Some(r)
            }
            _ => None,
        }
    }

    /// The vehicle parameters this run reads: the masses, its spring's and tire's, and its
    /// device's damping (an actuator has no damper; a variable damper reads `c_sh1` for its
    /// default range and its bound).
    ///
    /// ```
    /// use qvm_core::{SimulationConfig, SystemKind};
    /// let active = SimulationConfig { system: SystemKind::Active, ..Default::default() };
    /// assert_eq!(active.vehicle_fields(), ["ms", "mu", "ks1", "ks2", "kt1", "kt2", "kt3"]);
    /// ```
    pub fn vehicle_fields(&self) -> Vec<&'static str> {
        let form = self
            .plant
            .elements(self.system)
            .unwrap_or(self.system.elements());
        let damping = |k: &&str| k.starts_with("csh");
        let spring = |k: &&str| k.starts_with("ks");
        let mut fields = vec!["ms", "mu"];
        fields.extend(
            form.fields()
                .iter()
                .filter(|k| !(damping(k) || spring(k) && self.hardware.spring.is_some())),
        );
        let damper = form.fields().iter().copied().filter(|k| damping(k));
        if self.hardware.mr_damper.is_some() {
            // The MR damper replaces the passive damper and the variable damper.
            return fields;
        }
        match self.device() {
            Device::PassiveDamper | Device::Dissipative if self.hardware.damper.is_some() => {}
            Device::PassiveDamper | Device::Dissipative => fields.extend(damper),
            // A band replaces the default range, which reads c_sh1; a model-based law's design
            // still does.
            Device::VariableDamper(_) if self.hardware.damper_band.is_some() => {
                if crate::model::laws::reads_passive_damping(self.law.info) {
                    fields.push("csh1");
                }
            }
            Device::VariableDamper(_) => fields.push("csh1"),
            Device::Actuator | Device::PrintedSignActuator => {
                if crate::model::laws::reads_passive_damping(self.law.info) {
                    fields.push("csh1");
                }
            }
        }
        fields
    }

    /// This configuration on `system`: with its law where the law runs there, with the
    /// paper's skyhook (and its gains) on a controlled system where it does not, and with no
    /// law on a passive one. Multi-system comparisons run each of their systems through it.
    /// A damper table stays where the system has the passive damper: the active system runs
    /// its actuator instead, a variable damper its range.
    pub fn for_system(&self, system: SystemKind) -> SimulationConfig {
        let law = if self.law.info.systems.contains(&system) {
            self.law.clone()
        } else {
            LawSpec::default()
        };
        let mut cfg = SimulationConfig {
            system,
            law,
            ..self.clone()
        };
        cfg.keep_hardware_where_it_fits();
        super::mr::keep_where_it_fits(&mut cfg);
        cfg
    }

    /// Drops the damper table where the device has no passive damper (an actuator, a variable
    /// damper), and the variable damper's band where it has none: a vehicle's table fits the
    /// systems and corners that have its device.
    pub(crate) fn keep_hardware_where_it_fits(&mut self) {
        if !matches!(self.device(), Device::PassiveDamper | Device::Dissipative) {
            self.hardware.damper = None;
        }
        super::damper_band::keep_where_it_fits(self);
    }

    /// Refuses a damper table or a band given to a vehicle none of whose `runs` (its corners')
    /// keeps it.
    pub(crate) fn refuse_unfitted_hardware(
        given: &crate::model::Hardware,
        runs: &[SimulationConfig],
        model: &str,
    ) -> Result<()> {
        if given.damper.is_some() && runs.iter().all(|r| r.hardware.damper.is_none()) {
            return Err(QvmError::Inconsistent {
                field: "damper_table".into(),
                reason: format!(
                    "applies to the passive damper and the paper's semi-active OFF state; no corner of the {model} has one (each runs an actuator or a variable damper)"
                ),
            });
        }
        if given.damper_band.is_some() && runs.iter().all(|r| r.hardware.damper_band.is_none()) {
            return Err(QvmError::Inconsistent {
                field: crate::model::DamperBand::FIELD.into(),
                reason: format!(
                    "are a variable damper's curves; no corner of the {model} has one: give system semi-active with a variable-damper law"
                ),
            });
        }
        Ok(())
    }

    /// This configuration with the law's tunable parameters set to `x`.
    pub fn with_law_values(&self, x: &[f64]) -> SimulationConfig {
        let mut cfg = self.clone();
        cfg.law.values = x.to_vec();
        cfg
    }

    /// The values of the law's tunable parameters.
    pub fn law_values(&self) -> Vec<f64> {
        self.law.values.clone()
    }

    /// The run's control law, built (and, for a model-based law, designed).
    pub fn control_law(&self) -> Result<RunLaw> {
        self.law.build(&LawContext {
            vehicle: self.design_vehicle(),
            alpha: self.alpha,
        })
    }

    /// The vehicle a model-based law is designed on: with a measured spring's or damper's
    /// tangent at 0 as its linear rates `k_s1`, `c_sh1`.
    fn design_vehicle(&self) -> crate::Vehicle {
        let mut v = self.vehicle;
        if let Some(t) = &self.hardware.spring {
            (v.ks, v.ks1) = (t.slope(0.0), t.slope(0.0));
        }
        if let Some(t) = &self.hardware.damper {
            (v.csh, v.csh1) = (t.slope(0.0), t.slope(0.0));
        }
        v
    }

    /// The run's linearisation `ẋ = A x + b z_r` about equilibrium (with its law's linear
    /// feedback); `None` for a switching device or a non-linear law.
    pub fn linearisation(
        &self,
    ) -> Result<Option<(nalgebra::Matrix4<f64>, nalgebra::SVector<f64, 4>)>> {
        self.hardware.refuse_in_linearisation()?;
        Ok(self.model()?.linearisation())
    }

    /// The run's model, with its law built once (a model-based law is designed here, and a
    /// design that fails is an error naming the law's parameters).
    pub(crate) fn model(&self) -> Result<QuarterCar<'_, RoadInput, RunLaw>> {
        let law = self.control_law()?;
        Ok(QuarterCar::assemble(
            crate::model::Elements::new(self.plant.elements(self.system)?, self.vehicle)
                .with_hardware(&self.hardware),
            // An MR damper's force is produced as an actuator's (crate::model::MrQuarterCar).
            if self.hardware.mr_damper.is_some() {
                Device::Actuator
            } else {
                self.device()
            },
            law,
            self.vehicle,
            &self.road,
        )
        .with_alpha(self.alpha)
        .with_tire_contact(self.tire_contact)
        .with_actuator(self.actuator)
        .with_stops(self.hardware.stops.clone()))
    }
}
