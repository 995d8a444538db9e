//! The vehicle flags: Table 1, a TOML file, then single-parameter flags.

use super::usage;
use crate::CliError;
use clap::Args;
use qvm_core::model::ElementForm;
use qvm_core::Vehicle;
use serde::Deserialize;
use std::path::PathBuf;

/// The vehicle: Table 1, a TOML file, then single-parameter flags (later wins).
#[derive(Debug, Clone, Args)]
pub struct VehicleArgs {
    /// TOML file with any of the Table 1 keys (ms, mu, csh, csh1, csh2, ks, ks1, ks2, kt, kt1,
    /// kt2, kt3); missing keys keep the paper's values.
    #[arg(long, value_name = "FILE.toml")]
    pub vehicle: Option<PathBuf>,
    /// Sprung mass m_s, kg.
    #[arg(long, allow_negative_numbers = true)]
    pub ms: Option<f64>,
    /// Unsprung mass m_u, kg.
    #[arg(long, allow_negative_numbers = true)]
    pub mu: Option<f64>,
    /// Linear damping c_sh, N s/m.
    #[arg(long, allow_negative_numbers = true)]
    pub csh: Option<f64>,
    /// Non-linear damper, linear part c_sh1, N s/m.
    #[arg(long, allow_negative_numbers = true)]
    pub csh1: Option<f64>,
    /// Non-linear damper, quadratic part c_sh2, N s^2/m^2.
    #[arg(long, allow_negative_numbers = true)]
    pub csh2: Option<f64>,
    /// Linear spring k_s, N/m.
    #[arg(long, allow_negative_numbers = true)]
    pub ks: Option<f64>,
    /// Non-linear spring, linear part k_s1, N/m.
    #[arg(long, allow_negative_numbers = true)]
    pub ks1: Option<f64>,
    /// Non-linear spring, cubic part k_s2, N/m^3.
    #[arg(long, allow_negative_numbers = true)]
    pub ks2: Option<f64>,
    /// Linear tire k_t, N/m.
    #[arg(long, allow_negative_numbers = true)]
    pub kt: Option<f64>,
    /// Non-linear tire, linear part k_t1, N/m.
    #[arg(long, allow_negative_numbers = true)]
    pub kt1: Option<f64>,
    /// Non-linear tire, quadratic part k_t2, N/m^2.
    #[arg(long, allow_negative_numbers = true)]
    pub kt2: Option<f64>,
    /// Non-linear tire, cubic part k_t3, N/m^3.
    #[arg(long, allow_negative_numbers = true)]
    pub kt3: Option<f64>,
}

/// The keys of a vehicle file; unknown keys are rejected.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
pub(super) struct VehicleFile {
    ms: Option<f64>,
    mu: Option<f64>,
    csh: Option<f64>,
    csh1: Option<f64>,
    csh2: Option<f64>,
    ks: Option<f64>,
    ks1: Option<f64>,
    ks2: Option<f64>,
    kt: Option<f64>,
    kt1: Option<f64>,
    kt2: Option<f64>,
    kt3: Option<f64>,
}

impl VehicleFile {
    pub(super) fn entries(&self) -> [(&'static str, Option<f64>); 12] {
        [
            ("ms", self.ms),
            ("mu", self.mu),
            ("csh", self.csh),
            ("csh1", self.csh1),
            ("csh2", self.csh2),
            ("ks", self.ks),
            ("ks1", self.ks1),
            ("ks2", self.ks2),
            ("kt", self.kt),
            ("kt1", self.kt1),
            ("kt2", self.kt2),
            ("kt3", self.kt3),
        ]
    }
}

/// The keys of a half car's vehicle file that a quarter car's does not have.
const HALF_CAR_KEYS: [&str; 6] = ["front", "rear", "mass", "pitch_inertia", "a", "b"];

/// A `--vehicle` TOML file, its syntax and key errors with line and column.
pub(super) fn read_toml<T: serde::de::DeserializeOwned>(
    path: &std::path::Path,
) -> Result<T, CliError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError::Usage(format!("--vehicle: cannot read {}: {e}", path.display())))?;
    toml::from_str(&text).map_err(|e| {
        // Where in the file: line and column of the span the parser names.
        let at = e.span().map_or(String::new(), |span| {
            let before = &text[..span.start.min(text.len())];
            let line = before.matches('\n').count() + 1;
            let column = before.len() - before.rfind('\n').map_or(0, |i| i + 1) + 1;
            format!("line {line}, column {column}: ")
        });
        CliError::Usage(format!(
            "--vehicle {}: {at}{}",
            path.display(),
            e.message().trim()
        ))
    })
}

impl VehicleArgs {
    /// The quarter-car flags given (`--ms`, ...), by flag.
    pub fn flags_given(&self) -> Vec<String> {
        self.flags()
            .entries()
            .iter()
            .filter(|(_, v)| v.is_some())
            .map(|(k, _)| format!("--{k}"))
            .collect()
    }

    pub(super) fn flags(&self) -> VehicleFile {
        VehicleFile {
            ms: self.ms,
            mu: self.mu,
            csh: self.csh,
            csh1: self.csh1,
            csh2: self.csh2,
            ks: self.ks,
            ks1: self.ks1,
            ks2: self.ks2,
            kt: self.kt,
            kt1: self.kt1,
            kt2: self.kt2,
            kt3: self.kt3,
        }
    }

    /// [`VehicleArgs::vehicle`] for a command whose runs use the element laws `forms`: a
    /// flag that none of them reads is refused, naming it.
    pub fn vehicle_for(&self, forms: &[ElementForm]) -> Result<Vehicle, CliError> {
        let mut fields = vec!["ms", "mu"];
        fields.extend(forms.iter().flat_map(|f| f.fields().iter().copied()));
        self.check_read(&fields)?;
        self.vehicle()
    }

    /// Refuses a flag given that is not among the `fields` the command's runs read.
    pub fn check_read(&self, fields: &[&str]) -> Result<(), CliError> {
        match self
            .flags()
            .entries()
            .into_iter()
            .find(|(k, v)| v.is_some() && !fields.contains(k))
        {
            Some((k, _)) => Err(CliError::Usage(format!(
                "invalid --{k}: no run of this command reads it; they read {}. (--system passive-linear runs the linear laws (c_sh, k_s, k_t), the others the non-linear, --plant linear their tangent; an actuator has no damper)",
                fields
                    .iter()
                    .enumerate()
                    .filter(|(i, f)| !fields[..*i].contains(f))
                    .map(|(_, f)| *f)
                    .collect::<Vec<_>>()
                    .join(", ")
            ))),
            None => Ok(()),
        }
    }

    /// Defaults < file < flags, each value checked with its key or flag named.
    pub fn vehicle(&self) -> Result<Vehicle, CliError> {
        let mut v = Vehicle::paper();
        if let Some(path) = &self.vehicle {
            let file: VehicleFile = read_toml(path).map_err(|e| match e {
                CliError::Usage(m) if HALF_CAR_KEYS.iter().any(|k| m.contains(&format!("`{k}`"))) => {
                    CliError::Usage(format!("{m} ([front], [rear] and the body keys are a half car's: give --model half-car)"))
                }
                e => e,
            })?;
            for (key, value) in file.entries() {
                if let Some(x) = value {
                    v.set(key, x).map_err(|e| {
                        CliError::Usage(format!("--vehicle {}: key {key}: {e}", path.display()))
                    })?;
                }
            }
        }
        for (key, value) in self.flags().entries() {
            if let Some(x) = value {
                v.set(key, x).map_err(|e| usage(&e))?;
            }
        }
        Ok(v)
    }
}
