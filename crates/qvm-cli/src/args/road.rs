//! The road flags: the kind of road, ISO 8608's parameters, a measured profile file.

use super::usage;
use crate::CliError;
use clap::{Args, ValueEnum};
use qvm_core::road::{DistanceProfile, Iso8608, RoadClass};
use qvm_core::{QvmError, RoadInput};
use std::path::PathBuf;

/// A road input.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum RoadArg {
    /// The paper's double cosine bump (Eq. 23, Table 3).
    DoubleBump,
    /// The verification sine `0.1 sin(2t)` (section 3).
    Sine,
    /// A flat road.
    Flat,
    /// An ISO 8608 random road (--class or --gd-n0, --speed, --length, --seed).
    Iso8608,
    /// A measured profile from --profile FILE.csv (columns distance_m, height_m).
    Measured,
}

/// The default of an ISO 8608 flag, from the core, in its help text.
fn iso_help(what: &str, value: impl std::fmt::Display) -> String {
    format!("{what} [default: {value}]")
}

/// The road and, for ISO 8608 and measured roads, their parameters.
#[derive(Debug, Clone, Args)]
pub struct RoadArgs {
    /// Road input.
    #[arg(long, value_enum)]
    pub road: Option<RoadArg>,
    #[command(flatten)]
    pub iso: IsoArgs,
    /// CSV file of a measured profile (header, then distance_m,height_m rows).
    #[arg(long, value_name = "FILE.csv")]
    pub profile: Option<PathBuf>,
}

/// An ISO 8608 road's parameters and the speed along a road given by distance. A flag that is
/// not given keeps the value of the command's default ISO road.
#[derive(Debug, Clone, Args)]
pub struct IsoArgs {
    #[arg(long, help = iso_help(
        "ISO 8608 class, A (very good) to H (very poor)",
        format!("{:?}", Iso8608::DEFAULT_CLASS)))]
    pub class: Option<String>,
    /// Explicit ISO 8608 Gd(n0) in m^3 (overrides --class).
    #[arg(long, allow_negative_numbers = true)]
    pub gd_n0: Option<f64>,
    #[arg(long, allow_negative_numbers = true,
        help = iso_help("ISO 8608 waviness w", Iso8608::default_road().waviness))]
    pub waviness: Option<f64>,
    #[arg(long, allow_negative_numbers = true, help = iso_help(
        "Lower end of the spatial-frequency band, cycles/m", Iso8608::default_road().n_min))]
    pub n_min: Option<f64>,
    #[arg(long, allow_negative_numbers = true, help = iso_help(
        "Upper end of the spatial-frequency band, cycles/m", Iso8608::default_road().n_max))]
    pub n_max: Option<f64>,
    #[arg(long, allow_negative_numbers = true,
        help = iso_help("Vehicle speed on a profile road, m/s", Iso8608::default_road().speed))]
    pub speed: Option<f64>,
    /// Speed at the end of the road (a constant acceleration from --speed), m/s.
    #[arg(long, allow_negative_numbers = true)]
    pub speed_end: Option<f64>,
    #[arg(long, allow_negative_numbers = true, help = iso_help(
        "Length of an ISO 8608 road, m (200 for optimize --objective weighted)",
        Iso8608::default_road().length))]
    pub length: Option<f64>,
    #[arg(long, help = iso_help("Seed of the ISO 8608 road's phases", Iso8608::default_road().seed))]
    pub seed: Option<u64>,
}

impl IsoArgs {
    /// The ISO 8608 specification: `base` with the flags given applied over it.
    pub fn iso(&self, base: Iso8608) -> Result<Iso8608, CliError> {
        let class_gd_n0 = match &self.class {
            Some(c) => Some(
                c.parse::<RoadClass>()
                    .map_err(|e: QvmError| CliError::Usage(format!("invalid --class: {e}")))?
                    .gd_n0(),
            ),
            None => None,
        };
        Ok(Iso8608 {
            gd_n0: self.gd_n0.or(class_gd_n0).unwrap_or(base.gd_n0),
            waviness: self.waviness.unwrap_or(base.waviness),
            n_min: self.n_min.unwrap_or(base.n_min),
            n_max: self.n_max.unwrap_or(base.n_max),
            length: self.length.unwrap_or(base.length),
            speed: self.speed.unwrap_or(base.speed),
            speed_end: self.speed_end.or(base.speed_end),
            seed: self.seed.unwrap_or(base.seed),
            harmonics: base.harmonics,
        })
    }
}

impl RoadArgs {
    /// The flags given that set a road's parameters, with the roads they apply to.
    fn given(&self) -> [(&'static str, bool, &'static [RoadArg]); 10] {
        let i = &self.iso;
        const ISO: &[RoadArg] = &[RoadArg::Iso8608];
        const BY_DISTANCE: &[RoadArg] = &[RoadArg::Iso8608, RoadArg::Measured];
        [
            ("--class", i.class.is_some(), ISO),
            ("--gd-n0", i.gd_n0.is_some(), ISO),
            ("--waviness", i.waviness.is_some(), ISO),
            ("--n-min", i.n_min.is_some(), ISO),
            ("--n-max", i.n_max.is_some(), ISO),
            ("--length", i.length.is_some(), ISO),
            ("--seed", i.seed.is_some(), ISO),
            ("--speed", i.speed.is_some(), BY_DISTANCE),
            ("--speed-end", i.speed_end.is_some(), BY_DISTANCE),
            ("--profile", self.profile.is_some(), &[RoadArg::Measured]),
        ]
    }

    /// Refuses a road flag that does not apply to the road `kind`.
    fn check_applies(&self, kind: RoadArg) -> Result<(), CliError> {
        for (flag, given, roads) in self.given() {
            if given && !roads.contains(&kind) {
                let names: Vec<String> = roads
                    .iter()
                    .map(|r| {
                        r.to_possible_value()
                            .map_or_else(String::new, |v| v.get_name().to_string())
                    })
                    .collect();
                return Err(CliError::Usage(format!(
                    "{flag} applies to --road {}, not to the road here ({})",
                    names.join(" or --road "),
                    kind.to_possible_value()
                        .map_or_else(String::new, |v| v.get_name().to_string())
                )));
            }
        }
        Ok(())
    }

    /// A half car's road and the vehicle's speed on a road given in time (`--speed` on a sine,
    /// the double bump or a flat road; a profile is driven at its own `--speed`).
    pub fn half_car_road(
        &self,
        default: RoadArg,
        iso_base: Iso8608,
    ) -> Result<(RoadInput, Option<f64>), CliError> {
        let kind = self.road.unwrap_or(default);
        if matches!(kind, RoadArg::Iso8608 | RoadArg::Measured) {
            return Ok((self.road(default, iso_base)?, None));
        }
        let mut rest = self.clone();
        let speed = rest.iso.speed.take();
        Ok((rest.road(default, iso_base)?, speed))
    }

    /// The road, `default` when --road is not given; an ISO 8608 road starts from `iso_base`.
    /// A road flag that does not apply to that road is refused.
    pub fn road(&self, default: RoadArg, iso_base: Iso8608) -> Result<RoadInput, CliError> {
        let kind = self.road.unwrap_or(default);
        self.check_applies(kind)?;
        Ok(match kind {
            RoadArg::DoubleBump => RoadInput::double_bump(),
            RoadArg::Sine => RoadInput::Sine(qvm_core::road::Sine::paper()),
            RoadArg::Flat => RoadInput::Flat,
            RoadArg::Iso8608 => {
                RoadInput::from(self.iso.iso(iso_base)?.realise().map_err(|e| usage(&e))?)
            }
            RoadArg::Measured => {
                let path = self.profile.as_ref().ok_or_else(|| {
                    CliError::Usage("--road measured needs --profile FILE.csv".into())
                })?;
                let (xs, zs) = read_profile(path)?;
                let speed = self.iso.speed.unwrap_or(iso_base.speed);
                RoadInput::from(
                    DistanceProfile::from_samples(xs, zs, speed, self.iso.speed_end)
                        .map_err(|e| profile_error(path, &e))?,
                )
            }
        })
    }
}

fn read_profile(path: &std::path::Path) -> Result<(Vec<f64>, Vec<f64>), CliError> {
    let bad = |m: String| CliError::Usage(format!("--profile {}: {m}", path.display()));
    // Flexible: a row of the wrong width gets this function's message, with its line.
    let mut reader = csv::ReaderBuilder::new()
        .flexible(true)
        .from_path(path)
        .map_err(|e| bad(e.to_string()))?;
    // The header is required, and names the columns.
    let header = reader.headers().map_err(|e| bad(e.to_string()))?.clone();
    let column = |name: &str| {
        header.iter().position(|h| h.trim() == name).ok_or_else(|| {
            bad(format!(
                "line 1: the header must name the columns distance_m and height_m, got '{}'",
                header.iter().collect::<Vec<_>>().join(",")
            ))
        })
    };
    let (cx, cz) = (column("distance_m")?, column("height_m")?);
    let (mut xs, mut zs) = (Vec::new(), Vec::new());
    for (i, rec) in reader.records().enumerate() {
        let rec = rec.map_err(|e| bad(e.to_string()))?;
        let line = i + 2;
        if rec.len() != header.len() {
            return Err(bad(format!(
                "line {line}: expected {} columns, as the header, got {}",
                header.len(),
                rec.len()
            )));
        }
        let num = |k: usize| {
            rec[k]
                .trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| bad(format!("line {line}: '{}' is not a finite number", &rec[k])))
        };
        xs.push(num(cx)?);
        zs.push(num(cz)?);
    }
    Ok((xs, zs))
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
