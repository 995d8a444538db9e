//! The road flags: the kind of road (`--road`, from the core's registry), every road kind's
//! parameters as flags, ISO 8608's class, and a measured profile's file.

use super::number_flags::{FlagNames, NumberFlags};
use super::usage;
use crate::CliError;
use clap::Args;
use qvm_core::road::{
    road_named, road_parameter_names, roads, Iso8608, RoadClass, RoadData, RoadKind, ISO8608,
    MEASURED,
};
use qvm_core::sweep::SweptRoad;
use qvm_core::{QvmError, RoadInput};
use std::path::PathBuf;

/// The flag of a road parameter.
fn flag(name: &str) -> String {
    format!("--{}", name.replace('_', "-"))
}

/// Every road kind's parameters as flags (`--amplitude`, `--length`, `--ramp-height`, ...).
pub type RoadParameterArgs = NumberFlags<RoadParameters>;

/// The road registry's parameters, as flags.
#[derive(Debug, Clone)]
pub struct RoadParameters;

impl FlagNames for RoadParameters {
    fn names() -> Vec<&'static str> {
        road_parameter_names()
    }
    fn help(name: &str) -> String {
        parameter_help(name)
    }
}

/// The road kinds that have the parameter `name`.
fn kinds_with(name: &str) -> Vec<&'static RoadKind> {
    roads()
        .into_iter()
        .filter(|k| k.parameters.iter().any(|p| p.name == name))
        .collect()
}

/// The help of a road parameter's flag: what it is, its unit, its roads and its default.
fn parameter_help(name: &str) -> String {
    let kinds = kinds_with(name);
    let p = kinds[0]
        .parameters
        .iter()
        .find(|p| p.name == name)
        .expect("the kind has the parameter");
    let unit = if p.unit == "-" {
        String::new()
    } else {
        format!(", {}", p.unit)
    };
    let default = p
        .default
        .map_or_else(String::new, |d| format!(" [default: {d}]"));
    let roads: Vec<String> = kinds.iter().map(|k| format!("--road {}", k.name)).collect();
    let mut first = p.summary.to_string();
    if let Some(c) = first.get_mut(0..1) {
        c.make_ascii_uppercase();
    }
    format!("{first}{unit} ({}){default}", roads.join(", "))
}

/// The road and, for each kind, its parameters.
#[derive(Debug, Clone, Args)]
pub struct RoadArgs {
    #[arg(long, value_name = "ROAD", help = format!(
        "Road input: {}",
        roads().iter().map(|k| format!("{} ({})", k.name, k.summary)).collect::<Vec<_>>().join("; ")))]
    pub road: Option<String>,
    #[command(flatten)]
    pub iso: IsoArgs,
    /// CSV file of a measured profile (header, then distance_m,height_m rows; --road measured);
    /// distance_m,left_height_m,right_height_m for two tracks (--model full-car).
    #[arg(long, value_name = "FILE.csv")]
    pub profile: Option<PathBuf>,
}

/// The road kinds' parameters, and ISO 8608's class. A parameter that is not given keeps the
/// value of the command's default road.
#[derive(Debug, Clone, Args)]
pub struct IsoArgs {
    #[arg(long, help = format!(
        "ISO 8608 class, A (very good) to H (very poor): sets gd_n0 (--road iso8608) [default: {:?}]",
        Iso8608::DEFAULT_CLASS))]
    pub class: Option<String>,
    #[command(flatten)]
    pub params: RoadParameterArgs,
}

impl IsoArgs {
    /// Whether the road parameter `name` was given (`class` for --class).
    pub fn is_given(&self, name: &str) -> bool {
        match name {
            "class" => self.class.is_some(),
            _ => self.params.given.iter().any(|(n, _)| *n == name),
        }
    }

    /// The parameters given, with --class as `gd_n0` where --gd-n0 is not given.
    fn given(&self) -> Result<Vec<(&'static str, f64)>, CliError> {
        let mut given = self.params.given.clone();
        if let Some(c) = &self.class {
            let class: RoadClass = c
                .parse()
                .map_err(|e: QvmError| CliError::Usage(format!("invalid --class: {e}")))?;
            if !self.is_given("gd_n0") {
                given.push(("gd_n0", class.gd_n0()));
            }
        }
        Ok(given)
    }

    /// The ISO 8608 specification: `base` with the flags given applied over it; a flag of
    /// another road kind is refused.
    pub fn iso(&self, base: Iso8608) -> Result<Iso8608, CliError> {
        check_applies(&self.params.given, self.class.is_some(), false, &ISO8608)?;
        let values = ISO8608
            .values(&self.given()?, Some(&base.values()))
            .map_err(|e| usage(&e))?;
        Iso8608::of_values(&values).map_err(|e| usage(&e))
    }
}

/// Refuses a road flag that does not apply to the road `kind`, naming the roads it applies to.
fn check_applies(
    given: &[(&str, f64)],
    class: bool,
    profile: bool,
    kind: &RoadKind,
) -> Result<(), CliError> {
    let mut flags: Vec<(String, Vec<&RoadKind>)> = given
        .iter()
        .map(|(n, _)| (flag(n), kinds_with(n)))
        .collect();
    if class {
        flags.push(("--class".into(), vec![&ISO8608]));
    }
    if profile {
        flags.push(("--profile".into(), vec![&MEASURED]));
    }
    for (flag, kinds) in flags {
        if !kinds.iter().any(|k| std::ptr::eq(*k, kind)) {
            let names: Vec<&str> = kinds.iter().map(|k| k.name).collect();
            return Err(CliError::Usage(format!(
                "{flag} applies to --road {}, not to the road here ({})",
                names.join(" or --road "),
                kind.name
            )));
        }
    }
    Ok(())
}

impl RoadArgs {
    /// The road kind: --road, or `default`.
    pub fn kind(&self, default: &'static RoadKind) -> Result<&'static RoadKind, CliError> {
        match &self.road {
            Some(name) => {
                road_named(name).map_err(|e| CliError::Usage(format!("invalid --road: {e}")))
            }
            None => Ok(default),
        }
    }

    /// A half car's road and the vehicle's speed on a road given in time (`--speed` on a sine,
    /// the double bump or a flat road; a road given over distance is driven at its own
    /// `--speed`).
    pub fn half_car_road(
        &self,
        default: &'static RoadKind,
        iso_base: Iso8608,
    ) -> Result<(RoadInput, Option<f64>), CliError> {
        let (rest, speed) = self.half_car_split(default)?;
        Ok((rest.road(default, iso_base)?, speed))
    }

    /// A half car's road flags without the vehicle's `--speed` on a road given in time, and
    /// that speed: the road's own flags, and the speed at which the rear wheel follows.
    pub fn half_car_split(
        &self,
        default: &'static RoadKind,
    ) -> Result<(RoadArgs, Option<f64>), CliError> {
        let mut rest = self.clone();
        if self.kind(default)?.by_distance {
            return Ok((rest, None));
        }
        let speed = rest
            .iso
            .params
            .given
            .iter()
            .find(|(n, _)| *n == "speed")
            .map(|(_, v)| *v);
        rest.iso.params.given.retain(|(n, _)| *n != "speed");
        Ok((rest, speed))
    }

    /// The values of `kind` from the flags given over its base: the command's ISO road for
    /// ISO 8608 and (its speeds) for a measured profile, the kind's defaults otherwise.
    fn values(&self, kind: &'static RoadKind, iso_base: &Iso8608) -> Result<Vec<f64>, CliError> {
        let base = if std::ptr::eq(kind, &ISO8608) {
            Some(iso_base.values())
        } else if std::ptr::eq(kind, &MEASURED) {
            Some(vec![iso_base.speed, iso_base.speed_end.unwrap_or(f64::NAN)])
        } else {
            None
        };
        kind.values(&self.iso.given()?, base.as_deref())
            .map_err(|e| usage(&e))
    }

    /// The road's kind and values, for a sweep that varies them (`None` for a measured
    /// profile, whose samples are not among its values).
    pub fn swept(
        &self,
        default: &'static RoadKind,
        iso_base: Iso8608,
    ) -> Result<Option<SweptRoad>, CliError> {
        let kind = self.kind(default)?;
        if std::ptr::eq(kind, &MEASURED) {
            return Ok(None);
        }
        let values = self.values(kind, &iso_base)?;
        Ok(Some(SweptRoad { kind, values }))
    }

    /// The road, `default` when --road is not given; an ISO 8608 road starts from `iso_base`.
    /// A road flag that does not apply to that road is refused.
    pub fn road(
        &self,
        default: &'static RoadKind,
        iso_base: Iso8608,
    ) -> Result<RoadInput, CliError> {
        let kind = self.checked_kind(default)?;
        self.build(kind, iso_base, Side::Only)
    }

    /// The road's kind, with every road flag given checked to apply to it.
    fn checked_kind(&self, default: &'static RoadKind) -> Result<&'static RoadKind, CliError> {
        let kind = self.kind(default)?;
        check_applies(
            &self.iso.params.given,
            self.iso.class.is_some(),
            self.profile.is_some(),
            kind,
        )?;
        Ok(kind)
    }

    /// The left and right tracks' roads: of a profile with two tracks (`left_height_m`,
    /// `right_height_m`), each track's; otherwise the one road and no other.
    pub fn tracks(
        &self,
        default: &'static RoadKind,
        iso_base: Iso8608,
    ) -> Result<(RoadInput, Option<RoadInput>), CliError> {
        let kind = self.checked_kind(default)?;
        let two = match (std::ptr::eq(kind, &MEASURED), &self.profile) {
            (true, Some(path)) => read_profile(path)?.2.is_some(),
            _ => false,
        };
        if !two {
            return Ok((self.road(default, iso_base)?, None));
        }
        Ok((
            self.build(kind, iso_base.clone(), Side::Left)?,
            Some(self.build(kind, iso_base, Side::Right)?),
        ))
    }

    fn build(
        &self,
        kind: &'static RoadKind,
        iso_base: Iso8608,
        side: Side,
    ) -> Result<RoadInput, CliError> {
        let profile = match (std::ptr::eq(kind, &MEASURED), &self.profile) {
            (true, Some(path)) => {
                let (x, z, right) = read_profile(path)?;
                let z = match (side, right) {
                    (Side::Only, Some(_)) => {
                        return Err(CliError::Usage(format!(
                            "--profile {}: a profile of two tracks (left_height_m, right_height_m) is a model's with two tracks: give --model full-car to simulate or comfort",
                            path.display()
                        )))
                    }
                    (Side::Right, Some(r)) => r,
                    _ => z,
                };
                Some((path, (x, z)))
            }
            (true, None) => {
                return Err(CliError::Usage(
                    "--road measured needs --profile FILE.csv".into(),
                ))
            }
            _ => None,
        };
        let values = self.values(kind, &iso_base)?;
        let data = RoadData {
            profile: profile
                .as_ref()
                .map(|(_, (x, z))| (x.as_slice(), z.as_slice())),
        };
        (kind.build)(&values, &data).map_err(|e| match &profile {
            Some((path, _)) => profile_error(path, &e),
            None => usage(&e),
        })
    }
}

/// Which of a profile's tracks to build.
#[derive(Clone, Copy)]
enum Side {
    /// A profile of one track (a file of two is refused).
    Only,
    /// The left track (or the one).
    Left,
    /// The right track.
    Right,
}

/// A profile's distances and heights: `height_m`, or `left_height_m` and `right_height_m` for
/// one of two tracks (the right's then given too).
type Profile = (Vec<f64>, Vec<f64>, Option<Vec<f64>>);

fn read_profile(path: &std::path::Path) -> Result<Profile, CliError> {
    let bad = |m: String| CliError::Usage(format!("--profile {}: {m}", path.display()));
    let mut two = false;
    let mut cols = super::csv_file::columns(path, &bad, |header| {
        let find = |name: &str| header.iter().position(|h| h.trim() == name);
        let missing = || {
            bad(format!(
                "line 1: the header must name the columns distance_m and height_m (or left_height_m and right_height_m for two tracks), got '{}'",
                header.iter().collect::<Vec<_>>().join(",")
            ))
        };
        let cx = find("distance_m").ok_or_else(missing)?;
        match (
            find("height_m"),
            find("left_height_m"),
            find("right_height_m"),
        ) {
            (Some(z), None, None) => Ok(vec![cx, z]),
            (None, Some(l), Some(r)) => {
                two = true;
                Ok(vec![cx, l, r])
            }
            _ => Err(missing()),
        }
    })?;
    let right = two.then(|| cols.pop().unwrap_or_default());
    let zs = cols.pop().unwrap_or_default();
    let xs = cols.pop().unwrap_or_default();
    Ok((xs, zs, right))
}

/// A core error about a profile's samples (`distance[i]`, `height[i]`) as the file's line.
fn profile_error(path: &std::path::Path, e: &QvmError) -> CliError {
    let field = e.field();
    let row = field
        .split_once('[')
        .and_then(|(_, rest)| rest.trim_end_matches(']').parse::<usize>().ok());
    match (row, e) {
        (Some(i), QvmError::InvalidParameter { value, reason, .. }) => CliError::Usage(format!(
            "--profile {}: line {}: {} = {value}: {reason}",
            path.display(),
            i + 2,
            field.split('[').next().unwrap_or(field)
        )),
        _ => usage(e),
    }
}
