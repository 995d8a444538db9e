//! The half car's flags: its vehicle file ([front], [rear] and the body keys), the seat, the
//! rear axle's system.

use super::vehicle::{read_toml, VehicleFile};
use super::{usage, SystemArg, VehicleArgs};
use crate::CliError;
use clap::{Args, ValueEnum};
use qvm_core::half_car::{Axle, HalfCarConfig, HalfCarVehicle};
use serde::Deserialize;

/// The vehicle model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ModelArg {
    /// The paper's quarter car.
    QuarterCar,
    /// A half car: bounce and pitch, the rear wheel a wheelbase behind (docs/half-car.md).
    HalfCar,
}

/// The flags of `simulate`'s half car: the model and seat, and the rear axle's system and law.
#[derive(Debug, Args)]
pub struct HalfCarArgs {
    #[command(flatten)]
    pub model_seat: ModelSeatArgs,
    /// Half car: the rear axle's system (default: --system's), with --law where it runs there.
    #[arg(long, value_enum)]
    pub rear_system: Option<SystemArg>,
    /// Half car: the rear axle's control law (default: --law where it runs on the rear's
    /// system); law flags apply to each axle whose law has them.
    #[arg(long)]
    pub rear_law: Option<String>,
}

impl HalfCarArgs {
    /// Whether the run is a half car's; a half car's flag on a quarter car is refused.
    pub fn half_car(&self) -> Result<bool, CliError> {
        if self.model_seat.half_car()? {
            return Ok(true);
        }
        let given = [
            ("--rear-system", self.rear_system.is_some()),
            ("--rear-law", self.rear_law.is_some()),
        ];
        match given.iter().find(|(_, g)| *g) {
            Some((flag, _)) => Err(CliError::Usage(format!(
                "{flag} applies to a half car; give --model half-car"
            ))),
            None => Ok(false),
        }
    }
}

/// The model and, for a half car, the seat (`simulate`, `compare`, `comfort`).
#[derive(Debug, Args)]
pub struct ModelSeatArgs {
    /// Vehicle model (a half car: both axles take the law flags; docs/half-car.md).
    #[arg(long, value_enum, default_value_t = ModelArg::QuarterCar)]
    pub model: ModelArg,
    #[arg(long, allow_negative_numbers = true, help = format!(
        "Half car: seat position ahead of the centre of mass, m [default: {}]",
        HalfCarConfig::DEFAULT_SEAT))]
    pub seat: Option<f64>,
}

impl ModelSeatArgs {
    /// Whether the run is a half car's; `--seat` on a quarter car is refused.
    pub fn half_car(&self) -> Result<bool, CliError> {
        match (self.model, self.seat) {
            (ModelArg::HalfCar, _) => Ok(true),
            (_, Some(_)) => Err(CliError::Usage(
                "--seat applies to a half car; give --model half-car".into(),
            )),
            _ => Ok(false),
        }
    }

    /// The seat position, m.
    pub fn seat(&self) -> f64 {
        self.seat.unwrap_or(HalfCarConfig::DEFAULT_SEAT)
    }
}

/// A half car's vehicle file: the body keys and a table per axle.
#[derive(Debug, Default, Deserialize)]
#[serde(deny_unknown_fields)]
struct HalfCarFile {
    mass: Option<f64>,
    pitch_inertia: Option<f64>,
    a: Option<f64>,
    b: Option<f64>,
    front: Option<VehicleFile>,
    rear: Option<VehicleFile>,
}

/// The half car: the default terrain half car, then the file's keys. The quarter car's flags
/// (`--ms`, ...) are refused: an axle's parameters are set in the file's tables.
pub fn half_car_vehicle(v: &VehicleArgs) -> Result<HalfCarVehicle, CliError> {
    if let Some(flag) = v.flags_given().first() {
        return Err(CliError::Usage(format!(
            "{flag} sets the quarter car; a half car's axles are set in the --vehicle file's [front] and [rear] tables"
        )));
    }
    let mut out = HalfCarVehicle::default();
    let Some(path) = &v.vehicle else {
        return Ok(out);
    };
    let file: HalfCarFile = read_toml(path)?;
    let at = |key: &str, e: qvm_core::QvmError| {
        CliError::Usage(format!("--vehicle {}: key {key}: {e}", path.display()))
    };
    for (key, value) in [
        ("mass", file.mass),
        ("pitch_inertia", file.pitch_inertia),
        ("a", file.a),
        ("b", file.b),
    ] {
        if let Some(x) = value {
            out.set_body(key, x).map_err(|e| at(key, e))?;
        }
    }
    for (axle, table) in [(Axle::Front, &file.front), (Axle::Rear, &file.rear)] {
        for (key, value) in table.iter().flat_map(|t| t.entries()) {
            if let Some(x) = value {
                out.set_axle(axle, key, x)
                    .map_err(|e| at(&format!("{}.{key}", axle.name()), e))?;
            }
        }
    }
    out.validated().map_err(|e| usage(&e))
}
