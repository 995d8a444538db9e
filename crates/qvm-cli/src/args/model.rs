//! The vehicle model's flags (`--model`, `--seat`, the rear axle's own system and law) and the
//! one call that builds any model of the core's registry from a command's settings.

use super::{usage, RoadArgs, SystemArg, VehicleArgs};
use crate::CliError;
use clap::builder::{PossibleValue, PossibleValuesParser};
use clap::Args;
use qvm_core::full_car::{FullCarConfig, Track};
use qvm_core::half_car::HalfCarConfig;
use qvm_core::road::{Coherence, Iso8608, RoadInput, RoadKind};
use qvm_core::vehicle_model::{
    model_named, models, CornerLaw, ModelInfo, ModelSpec, VehicleModel, DEFAULT_MODEL,
};

/// The registry's models as `--model`'s values, each with its summary.
fn model_names() -> PossibleValuesParser {
    PossibleValuesParser::new(
        models()
            .into_iter()
            .map(|m| PossibleValue::new(m.name).help(m.summary)),
    )
}

/// The vehicle model.
#[derive(Debug, Args)]
pub struct ModelArgs {
    /// Vehicle model: each law, device and vehicle flag applies to every corner it fits.
    #[arg(long, default_value = DEFAULT_MODEL.name, value_parser = model_names())]
    pub model: String,
}

/// The seat, for the commands whose outputs it changes.
#[derive(Debug, Args)]
pub struct SeatArgs {
    #[arg(long, allow_negative_numbers = true, help = format!(
        "Seat position ahead of the centre of mass of a model with a body (half-car, full-car), m [default: {}]",
        HalfCarConfig::DEFAULT_SEAT))]
    pub seat: Option<f64>,
    #[arg(long, allow_negative_numbers = true, help = format!(
        "Seat position left of the centreline of a model with two tracks (full-car), m [default: {}]",
        FullCarConfig::DEFAULT_SEAT[1]))]
    pub seat_y: Option<f64>,
}

/// The tracks the road lies on, for a model with two tracks.
#[derive(Debug, Args)]
pub struct TrackArgs {
    /// The tracks the road lies on, of a model with two (full-car): both, or the left or right
    /// alone with the other flat (the twist test) [default: both].
    #[arg(long, value_parser = parse_track)]
    pub track: Option<Track>,
    /// How far behind the left track's the right track's road lies, of a model with two tracks
    /// (full-car): its wheels meet each bump this much later, m [default: 0].
    #[arg(long, allow_negative_numbers = true)]
    pub track_offset: Option<f64>,
    /// How a random road's right track relates to its left one, of a model with two tracks
    /// (full-car) on an iso8608 road under both: isotropic (Robson's isotropic surface, the
    /// coherence falling with wavenumber and the front track width) or identical [default:
    /// isotropic].
    #[arg(long, value_parser = parse_coherence)]
    pub coherence: Option<Coherence>,
}

fn parse_coherence(s: &str) -> Result<Coherence, String> {
    s.parse().map_err(|e: qvm_core::QvmError| e.to_string())
}

fn parse_track(s: &str) -> Result<Track, String> {
    s.parse().map_err(|e: qvm_core::QvmError| e.to_string())
}

impl ModelArgs {
    /// The model's registry entry.
    pub fn info(&self) -> &'static ModelInfo {
        model_named(&self.model).expect("clap checks the model's name")
    }

    /// Whether the model is the default quarter car.
    pub fn is_quarter_car(&self) -> bool {
        self.info() == DEFAULT_MODEL
    }

    /// The model of `spec` with the vehicle of `vehicle`.
    pub fn build(
        &self,
        vehicle: &VehicleArgs,
        spec: ModelSpec,
    ) -> Result<Box<dyn VehicleModel>, CliError> {
        let keys = vehicle.keys()?;
        let spec = ModelSpec {
            vehicle: &keys,
            ..spec
        };
        (self.info().build)(&spec).map_err(|e| usage(&e))
    }

    /// The model of `spec` as the base of a comparison of `systems`: its hardware fitted to
    /// each system's run that has the device (`vehicle_model::compared`).
    pub fn build_compared(
        &self,
        vehicle: &VehicleArgs,
        spec: ModelSpec,
        systems: &[qvm_core::SystemKind],
    ) -> Result<Box<dyn VehicleModel>, CliError> {
        let keys = vehicle.keys()?;
        let spec = ModelSpec {
            vehicle: &keys,
            ..spec
        };
        qvm_core::vehicle_model::compared::build_compared(self.info().build, &spec, systems)
            .map_err(|e| usage(&e))
    }

    /// [`ModelArgs::road`] with the right track's own road, where `--profile` gives two tracks.
    pub fn road_tracks(
        &self,
        road: &RoadArgs,
        default: &'static RoadKind,
        iso_base: Iso8608,
    ) -> Result<(RoadInput, Option<f64>, Option<RoadInput>), CliError> {
        let (rest, speed) = if self.info().follows {
            road.half_car_split(default)?
        } else {
            (road.clone(), None)
        };
        let (left, right) = rest.tracks(default, iso_base)?;
        Ok((left, speed, right))
    }

    /// The road of `road`'s flags and, for a model whose wheels follow one another on a road
    /// given in time, the vehicle's `--speed`.
    pub fn road(
        &self,
        road: &RoadArgs,
        default: &'static RoadKind,
        iso_base: Iso8608,
    ) -> Result<(RoadInput, Option<f64>), CliError> {
        if self.info().follows {
            road.half_car_road(default, iso_base)
        } else {
            Ok((road.road(default, iso_base)?, None))
        }
    }
}

/// The rear axle's own system and law (`simulate`).
#[derive(Debug, Args)]
pub struct RearArgs {
    /// The rear axle's system, of a model with one (half-car; default: --system's).
    #[arg(long, value_enum)]
    pub rear_system: Option<SystemArg>,
    /// The rear axle's control law (default: --law where it runs on the rear's system); the law
    /// flags apply to each axle whose law has them.
    #[arg(long)]
    pub rear_law: Option<String>,
    /// One corner's own system, of a model of several corners (full-car): CORNER=SYSTEM, such as
    /// front_left=passive; repeatable.
    #[arg(long, value_name = "CORNER=SYSTEM")]
    pub corner_system: Vec<String>,
    /// One corner's own control law (default: its axle's where it runs on the corner's system):
    /// CORNER=LAW, such as rear_right=sh-add; repeatable.
    #[arg(long, value_name = "CORNER=LAW")]
    pub corner_law: Vec<String>,
    /// One axle's or corner's own value of a law parameter, of a model of several corners:
    /// UNIT.NAME=VALUE, such as front.bs=500 (both front corners) or rear_left.bu=1800;
    /// repeatable. It overrides the run's (--bs) there.
    #[arg(long, value_name = "UNIT.NAME=VALUE")]
    pub corner_param: Vec<String>,
}

impl RearArgs {
    /// The axles' and corners' own law parameters, as the core names them (`front.bs`).
    pub fn corner_params(&self) -> Result<Vec<(&str, f64)>, CliError> {
        self.corner_param
            .iter()
            .map(|given| {
                let bad =
                    |why: &str| CliError::Usage(format!("invalid --corner-param '{given}': {why}"));
                let (name, value) = given
                    .split_once('=')
                    .ok_or_else(|| bad("expected UNIT.NAME=VALUE, such as front.bs=500"))?;
                if !name.contains('.') {
                    return Err(bad(
                        "names an axle or corner and a parameter, such as front.bs",
                    ));
                }
                let value: f64 = value
                    .trim()
                    .parse()
                    .map_err(|_| bad("its value is not a number"))?;
                Ok((name.trim(), value))
            })
            .collect()
    }

    /// The rear axle's and each named corner's own system and law, where given.
    pub fn corner_laws<'a>(&'a self) -> Result<Vec<CornerLaw<'a>>, CliError> {
        let mut out = Vec::new();
        if self.rear_system.is_some() || self.rear_law.is_some() {
            out.push(CornerLaw {
                corner: "rear",
                system: self.rear_system.map(Into::into),
                law: self.rear_law.as_deref(),
            });
        }
        let split = |flag: &str, given: &'a str| -> Result<(&'a str, &'a str), CliError> {
            let (corner, value) = given
                .split_once('=')
                .map(|(c, v)| (c.trim(), v.trim()))
                .ok_or_else(|| {
                    CliError::Usage(format!(
                        "invalid --{flag} '{given}': expected CORNER=VALUE, such as front_left=passive"
                    ))
                })?;
            if matches!(corner, "front" | "rear") {
                return Err(CliError::Usage(format!(
                    "invalid --{flag} '{given}': names a corner, such as {corner}_left; an axle's own is --rear-system and --rear-law"
                )));
            }
            Ok((corner, value))
        };
        for given in &self.corner_system {
            let (corner, system) = split("corner-system", given)?;
            let system: qvm_core::SystemKind =
                system.parse().map_err(|e: qvm_core::QvmError| {
                    CliError::Usage(format!("invalid --corner-system '{given}': {e}"))
                })?;
            out.push(CornerLaw {
                corner,
                system: Some(system),
                law: None,
            });
        }
        for given in &self.corner_law {
            let (corner, law) = split("corner-law", given)?;
            match out.iter_mut().find(|c| {
                c.corner == corner && c.system.is_some() && c.law.is_none() && c.corner != "rear"
            }) {
                Some(c) => c.law = Some(law),
                None => out.push(CornerLaw {
                    corner,
                    system: None,
                    law: Some(law),
                }),
            }
        }
        // The same corner twice would leave one of its values unused.
        for (i, c) in out.iter().enumerate() {
            if out[..i].iter().any(|d| d.corner == c.corner) {
                return Err(CliError::Usage(format!(
                    "invalid --corner-system/--corner-law: {} is given twice; give each corner once",
                    c.corner
                )));
            }
        }
        Ok(out)
    }
}
