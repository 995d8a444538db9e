//! The control law flags: the skyhook's gains, a law and its parameters, the damper range.

use super::number_flags::{FlagNames, NumberFlags};
use super::usage;
use crate::CliError;
use clap::Args;
use qvm_core::model::laws::{
    choose, damper_range, parameter_names, LawChoice, LawInfo, LawSpec, DEFAULT_LAW, LAWS,
};
use qvm_core::model::{DamperRange, DamperSetting};
use qvm_core::vehicle_model::ModelSpec;
use qvm_core::{Gains, SystemKind, Vehicle};

/// The skyhook gains; the paper's best when not given.
#[derive(Debug, Args)]
pub struct GainArgs {
    #[arg(long, allow_negative_numbers = true, help = format!(
        "Body skyhook gain b_s, N s/m [default: {}]", Gains::paper_best().bs))]
    pub bs: Option<f64>,
    #[arg(long, allow_negative_numbers = true, help = format!(
        "Wheel skyhook gain b_u, N s/m [default: {}]", Gains::paper_best().bu))]
    pub bu: Option<f64>,
}

impl GainArgs {
    /// The validated gains, for a command whose runs include a controlled system.
    pub fn gains(&self) -> Result<Gains, CliError> {
        self.gains_for(SystemKind::Active)
    }

    /// The paper's skyhook with these gains, for a command whose runs include a controlled system.
    pub fn skyhook(&self) -> Result<LawSpec, CliError> {
        let g = self.gains()?;
        LawSpec::given(
            DEFAULT_LAW,
            SystemKind::Active,
            &[("bs", g.bs), ("bu", g.bu)],
        )
        .map_err(|e| usage(&e))
    }

    /// The validated gains of `system`; a gain given to a system without a controller is
    /// refused.
    pub fn gains_for(&self, system: SystemKind) -> Result<Gains, CliError> {
        Gains::given_for(system, self.bs, self.bu).map_err(|e| usage(&e))
    }
}

/// Every law parameter of the registry as a flag (`--bs`, `--blend`, `--q-travel`, ...).
pub type LawParameterArgs = NumberFlags<LawParameters>;

/// The law registry's parameters, as flags.
#[derive(Debug, Clone)]
pub struct LawParameters;

impl FlagNames for LawParameters {
    fn names() -> Vec<&'static str> {
        parameter_names()
    }
    fn help(name: &str) -> String {
        law_parameter_help(name)
    }
}

/// The help of a law parameter's flag: its unit, default and the laws that have it.
fn law_parameter_help(name: &str) -> String {
    let laws: Vec<&LawInfo> = LAWS
        .iter()
        .copied()
        .filter(|l| l.parameters.iter().any(|p| p.name == name))
        .collect();
    let p = laws[0]
        .parameters
        .iter()
        .find(|p| p.name == name)
        .expect("the law has the parameter");
    format!(
        "Law parameter {name}, {} ({}) [default: {}]",
        if p.unit == "-" {
            "dimensionless"
        } else {
            p.unit
        },
        laws.iter().map(|l| l.name).collect::<Vec<_>>().join(", "),
        p.default
    )
}

/// The control law, its parameters and the variable damper's range.
#[derive(Debug, Args)]
pub struct LawArgs {
    #[arg(long, help = format!(
        "Control law of the active or semi-active system: {} [default: {}]",
        LAWS.iter().map(|l| l.name).collect::<Vec<_>>().join(", "), DEFAULT_LAW.name))]
    pub law: Option<String>,
    #[command(flatten)]
    pub params: LawParameterArgs,
    #[command(flatten)]
    pub damper: DamperArgs,
}

/// The variable damper's range, for the semi-active laws but the paper's.
#[derive(Debug, Args)]
pub struct DamperArgs {
    #[arg(long, allow_negative_numbers = true, help = format!(
        "Least damping of the variable damper (the semi-active laws but the paper's skyhook, and clairvoyant --device semi-active), N s/m [default: {} c_sh1 of the vehicle, {} for Table 1's]",
        DamperRange::LOW_FRACTION, DamperRange::of_vehicle(&Vehicle::paper()).c_min))]
    pub c_min: Option<f64>,
    #[arg(long, allow_negative_numbers = true, help = format!(
        "Most damping of the variable damper (the semi-active laws but the paper's skyhook, and clairvoyant --device semi-active), N s/m [default: {} c_sh1 of the vehicle, {} for Table 1's]",
        DamperRange::HIGH_FRACTION, DamperRange::of_vehicle(&Vehicle::paper()).c_max))]
    pub c_max: Option<f64>,
}

impl DamperArgs {
    /// The range for `law` on `system`; a range given to a run without a variable damper is
    /// refused.
    pub fn range_for(&self, law: &LawInfo, system: SystemKind) -> Result<DamperSetting, CliError> {
        damper_range(law, system, self.c_min, self.c_max).map_err(|e| usage(&e))
    }
}

/// The law named by `--law` (the skyhook without it); a law named for a system without a
/// controller is refused.
pub fn law_for(name: Option<&str>, system: SystemKind) -> Result<&'static LawInfo, CliError> {
    choose(system, name, &[], None, None)
        .map(|c| c.law.info)
        .map_err(|e| usage(&e))
}

impl LawArgs {
    /// A model's settings with these law flags on `system`, the rest the defaults.
    pub fn spec(&self, system: SystemKind) -> ModelSpec<'_> {
        ModelSpec {
            system,
            law: self.law.as_deref(),
            params: &self.params.given,
            c_min: self.damper.c_min,
            c_max: self.damper.c_max,
            ..Default::default()
        }
    }

    /// The law parameters given, by name.
    pub fn given_values(&self) -> Vec<(&'static str, f64)> {
        self.params.given.clone()
    }

    /// The law of a command that runs several systems (comfort, compare): checked on the
    /// semi-active system where the law runs there (so that the damper range applies), else on
    /// the active one; each system then runs it where it can ([`SimulationConfig::for_system`]).
    pub fn choice_for_comparison(&self) -> Result<(LawChoice, SystemKind), CliError> {
        let info = law_for(self.law.as_deref(), SystemKind::SemiActive)?;
        let system = if info.systems.contains(&SystemKind::SemiActive) {
            SystemKind::SemiActive
        } else {
            SystemKind::Active
        };
        Ok((self.choice_for(system)?, system))
    }

    /// The law of `system` with the parameters given; a law, parameter or damper range that
    /// does not apply to the run is refused, naming why.
    pub fn choice_for(&self, system: SystemKind) -> Result<LawChoice, CliError> {
        let given = self.given_values();
        choose(
            system,
            self.law.as_deref(),
            &given,
            self.damper.c_min,
            self.damper.c_max,
        )
        .map_err(|e| usage(&e))
    }
}

#[cfg(test)]
mod tests {
    use super::LawArgs;
    use clap::Parser;

    #[derive(Parser)]
    struct Cli {
        #[command(flatten)]
        law: LawArgs,
    }

    #[test]
    fn every_law_parameter_of_the_registry_has_a_flag() {
        // Each parameter of the registry parses from its flag, under its name.
        for name in qvm_core::model::laws::parameter_names() {
            let flag = format!("--{}", name.replace('_', "-"));
            let parsed = Cli::parse_from(["qvm-cli", &flag, "-1.5"]);
            assert_eq!(parsed.law.given_values(), [(name, -1.5)], "{flag}");
        }
        assert!(Cli::parse_from(["qvm-cli"]).law.given_values().is_empty());
    }
}
