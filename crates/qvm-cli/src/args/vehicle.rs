//! The vehicle flags: Table 1, a TOML file, then single-parameter flags.

use super::usage;
use crate::CliError;
use clap::Args;
use qvm_core::half_car::HalfCarVehicle;
use qvm_core::model::ElementForm;
use qvm_core::vehicle_model::{quarter_vehicle, VehicleKey};
use qvm_core::Vehicle;
use std::path::PathBuf;

/// The vehicle: Table 1, a TOML file, then single-parameter flags (later wins).
#[derive(Debug, Clone, Args)]
pub struct VehicleArgs {
    /// TOML file with any of the Table 1 keys (ms, mu, csh, csh1, csh2, ks, ks1, ks2, kt, kt1,
    /// kt2, kt3); missing keys keep the paper's values. A half car's: its body keys (mass,
    /// pitch_inertia, a, b), the keys of both axles, and [front] and [rear] tables.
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
    /// One vehicle key as a vehicle file names it: KEY=VALUE, such as mass=600 (a half or full
    /// car's body), front.ks1=30000 or rear_left.csh1=1500; repeatable, after the file and the
    /// flags (later wins).
    #[arg(long, value_name = "KEY=VALUE")]
    pub vehicle_key: Vec<String>,
    /// Whether the command reads the file's measured hardware ([damper_table], [bump_stop],
    /// ...; `HardwareArgs`): a command that does not refuses them.
    #[arg(skip)]
    pub takes_hardware: bool,
}

/// A `--vehicle` TOML file, its syntax errors with line and column.
pub(super) fn read_toml(path: &std::path::Path) -> Result<toml::Table, CliError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| CliError::Usage(format!("--vehicle: cannot read {}: {e}", path.display())))?;
    text.parse::<toml::Table>().map_err(|e| {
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

/// A file's numbers as vehicle keys: a top-level key as it is, a table's as `table.key`.
fn file_keys(path: &std::path::Path, takes_hardware: bool) -> Result<Vec<VehicleKey>, CliError> {
    let source = path.display().to_string();
    let number = |key: &str, v: &toml::Value| match v {
        toml::Value::Float(x) => Ok(*x),
        toml::Value::Integer(i) => Ok(*i as f64),
        other => Err(CliError::Usage(format!(
            "--vehicle {source}: key {key}: expected a number, got {} {other}",
            other.type_str()
        ))),
    };
    let mut keys = Vec::new();
    for (key, value) in read_toml(path)? {
        // The sections that hold measured hardware, not vehicle keys.
        if qvm_core::model::Hardware::FIELDS.contains(&key.as_str()) {
            if takes_hardware {
                continue;
            }
            return Err(CliError::Usage(format!(
                "--vehicle {source}: [{key}]: measured hardware applies to simulate, objective, optimize, compare, comfort, report, landscape, sweep and device (controllers takes the stops' and the band's flags, clairvoyant the band's); leave it out here"
            )));
        }
        let mut push = |key: String, v: &toml::Value| -> Result<(), CliError> {
            keys.push(VehicleKey {
                value: number(&key, v)?,
                key,
                source: Some(source.clone()),
            });
            Ok(())
        };
        match &value {
            toml::Value::Table(table) => {
                for (inner, v) in table {
                    push(format!("{key}.{inner}"), v)?;
                }
            }
            v => push(key, v)?,
        }
    }
    Ok(keys)
}

impl VehicleArgs {
    /// The Table 1 flags, by key.
    fn flags(&self) -> [(&'static str, Option<f64>); 12] {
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

    /// The vehicle keys given: the file's, then the flags' (later wins).
    pub fn keys(&self) -> Result<Vec<VehicleKey>, CliError> {
        let mut keys = match &self.vehicle {
            Some(path) => file_keys(path, self.takes_hardware)?,
            None => Vec::new(),
        };
        keys.extend(
            self.flags()
                .into_iter()
                .filter_map(|(k, v)| v.map(|x| VehicleKey::given(k, x))),
        );
        for given in &self.vehicle_key {
            let bad =
                |why: &str| CliError::Usage(format!("invalid --vehicle-key '{given}': {why}"));
            let (key, value) = given
                .split_once('=')
                .ok_or_else(|| bad("expected KEY=VALUE, such as mass=600 or front.ks1=30000"))?;
            let value: f64 = value
                .trim()
                .parse()
                .map_err(|_| bad("its value is not a number"))?;
            keys.push(VehicleKey::given(key.trim(), value));
        }
        Ok(keys)
    }

    /// [`VehicleArgs::vehicle`] for a command whose runs use the element laws `forms`: a
    /// flag that none of them reads is refused, naming it.
    pub fn vehicle_for(&self, forms: &[ElementForm]) -> Result<Vehicle, CliError> {
        self.check_forms(forms)?;
        self.vehicle()
    }

    /// Refuses a flag that none of the element laws `forms` (nor the masses) reads.
    pub fn check_forms(&self, forms: &[ElementForm]) -> Result<(), CliError> {
        let mut fields = vec!["ms", "mu"];
        fields.extend(forms.iter().flat_map(|f| f.fields().iter().copied()));
        self.check_read(&fields)
    }

    /// Refuses a flag given that is not among the `fields` the command's runs read.
    pub fn check_read(&self, fields: &[&str]) -> Result<(), CliError> {
        // A Table 1 key given by --vehicle-key (a corner's after its name and a dot) as its flag.
        let keys = self.vehicle_key.iter().map(|given| {
            let key = given.split_once('=').map_or(given.as_str(), |(k, _)| k);
            (key.trim(), None)
        });
        let keyed = qvm_core::vehicle_model::unread_key(keys, fields)
            .map(|key| format!("--vehicle-key {key}=..."));
        let flagged = self
            .flags()
            .into_iter()
            .find(|(k, v)| v.is_some() && !fields.contains(k))
            .map(|(k, _)| format!("--{k}"));
        match flagged.or(keyed) {
            Some(k) => Err(CliError::Usage(format!(
                "invalid {k}: no run of this command reads it; they read {}. (--system passive-linear runs the linear laws (c_sh, k_s, k_t), the others the non-linear, --plant linear their tangent; an actuator has no damper; a --damper-table or --spring-table replaces its element's keys)",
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

    /// The quarter car: Table 1 < file < flags, each value checked with its key or flag named.
    pub fn vehicle(&self) -> Result<Vehicle, CliError> {
        quarter_vehicle(&self.keys()?).map_err(|e| usage(&e))
    }
}

/// The half car: the default terrain half car < file < flags (a flag sets both axles).
pub fn half_car_vehicle(v: &VehicleArgs) -> Result<HalfCarVehicle, CliError> {
    let keys = v.keys()?;
    qvm_core::vehicle_model::half_car_vehicle(&keys)
        .and_then(HalfCarVehicle::validated)
        .map_err(|e| usage(&e))
}
