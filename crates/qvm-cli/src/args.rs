//! Shared flag groups and their conversion into qvm-core settings.

use crate::CliError;
use clap::{Args, ValueEnum};
use qvm_core::model::laws::{choose, damper_range, LawChoice, LawInfo, LAWS, SKYHOOK};
use qvm_core::model::{DamperRange, SKYHOOK_PARAMETERS};
use qvm_core::optimize::Bounds;
use qvm_core::road::{DistanceProfile, Iso8608, RoadClass};
use qvm_core::{Gains, QvmError, RoadInput, SimulationConfig, SolverOptions, SystemKind, Vehicle};
use serde::Deserialize;
use std::path::PathBuf;

/// A suspension system.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum SystemArg {
    /// Passive with linear spring, damper and tire (Eq. 10).
    PassiveLinear,
    /// Passive with the non-linear spring, damper and tire (Eq. 15).
    Passive,
    /// Active skyhook actuator (Eq. 16-18, sign as docs/model.md).
    Active,
    /// Semi-active on-off skyhook (Eq. 19).
    SemiActive,
}

impl From<SystemArg> for SystemKind {
    fn from(s: SystemArg) -> Self {
        match s {
            SystemArg::PassiveLinear => SystemKind::PassiveLinear,
            SystemArg::Passive => SystemKind::Passive,
            SystemArg::Active => SystemKind::Active,
            SystemArg::SemiActive => SystemKind::SemiActive,
        }
    }
}

/// A controlled system whose gains can be optimised.
#[derive(Debug, Clone, Copy, PartialEq, Eq, ValueEnum)]
pub enum ControlledArg {
    /// Active skyhook actuator.
    Active,
    /// Semi-active on-off skyhook.
    SemiActive,
}

impl From<ControlledArg> for SystemKind {
    fn from(s: ControlledArg) -> Self {
        match s {
            ControlledArg::Active => SystemKind::Active,
            ControlledArg::SemiActive => SystemKind::SemiActive,
        }
    }
}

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

/// Solver settings.
#[derive(Debug, Clone, Args)]
pub struct SolverArgs {
    /// Relative tolerance.
    #[arg(long, default_value_t = SolverOptions::default().rtol, allow_negative_numbers = true)]
    pub rtol: f64,
    /// Absolute tolerance.
    #[arg(long, default_value_t = SolverOptions::default().atol, allow_negative_numbers = true)]
    pub atol: f64,
    /// Largest step, s (no limit by default).
    #[arg(long, allow_negative_numbers = true)]
    pub max_step: Option<f64>,
    /// Largest number of accepted steps; a run that needs more fails with exit code 1.
    #[arg(long, default_value_t = SolverOptions::default().max_steps)]
    pub max_steps: usize,
    /// Ignore the road's breakpoints (only to reproduce solvers that do; bumps may be missed).
    #[arg(long)]
    pub no_breakpoints: bool,
}

impl SolverArgs {
    pub fn options(&self) -> SolverOptions {
        let mut o = SolverOptions::default()
            .rtol(self.rtol)
            .atol(self.atol)
            .max_steps(self.max_steps)
            .use_breakpoints(!self.no_breakpoints);
        if let Some(h) = self.max_step {
            o = o.max_step(h);
        }
        o
    }
}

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
struct VehicleFile {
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
    fn entries(&self) -> [(&'static str, Option<f64>); 12] {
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

impl VehicleArgs {
    fn flags(&self) -> VehicleFile {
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

    /// Defaults < file < flags, each value checked with its key or flag named.
    pub fn vehicle(&self) -> Result<Vehicle, CliError> {
        let mut v = Vehicle::paper();
        if let Some(path) = &self.vehicle {
            let text = std::fs::read_to_string(path).map_err(|e| {
                CliError::Usage(format!("--vehicle: cannot read {}: {e}", path.display()))
            })?;
            let file: VehicleFile = toml::from_str(&text).map_err(|e| {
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

/// The flag that sets a core field.
pub fn flag_for(field: &str) -> String {
    match field {
        "t_end" => "--t-end".into(),
        "dt_out" => "--dt-out".into(),
        "max_step" => "--max-step".into(),
        "fs" => "--dt-out (sampling rate 1/dt_out)".into(),
        "harmonics" => "--harmonics".into(),
        "force_limit" => "--force-limit".into(),
        "sample_rate" => "--sample-rate".into(),
        "low_damping" => "--low-damping".into(),
        "lag" => "--lag".into(),
        "first_step" => "--first-step".into(),
        "start" | "start[0]" | "start[1]" => "--start".into(),
        f if f.starts_with("bounds") => "--bs-max/--bu-max".into(),
        "n_min/n_max" => "--n-min/--n-max".into(),
        f => format!("--{}", f.replace('_', "-")),
    }
}

/// A core reason with the run parameters it names as the CLI's flags (`t_end` as `--t-end`,
/// and the limits to loosen).
pub fn flags_of(reason: &str) -> String {
    ["travel_limit", "force_limit", "contact"]
        .iter()
        .fold(flags_in(reason), |r, f| {
            r.replace(&format!("loosen {f}"), &format!("loosen {}", flag_for(f)))
                .replace(&format!("or {f}"), &format!("or {}", flag_for(f)))
        })
        .replace("--contact", "--no-contact")
}

/// A core reason with the run parameters it names as the CLI's flags (`t_end` as `--t-end`).
fn flags_in(reason: &str) -> String {
    ["t_end", "dt_out", "c_max", "c_min", "bs", "bu"]
        .iter()
        .fold(reason.to_string(), |r, f| {
            r.replace(&format!("{f} ="), &format!("{} =", flag_for(f)))
                .replace(&format!("longer {f}"), &format!("longer {}", flag_for(f)))
                .replace(&format!("smaller {f}"), &format!("smaller {}", flag_for(f)))
        })
}

/// A core error as the CLI's: an input error as a usage error naming the flag (exit 2); a
/// numerical failure, or limits that no solution meets, as a failure (exit 1).
pub fn usage(e: &QvmError) -> CliError {
    match e {
        QvmError::Numerical { reason } => return CliError::Runtime(reason.clone()),
        QvmError::Infeasible { reason, .. } => {
            return CliError::Runtime(format!("infeasible: {}", flags_of(reason)))
        }
        _ => {}
    }
    CliError::Usage(match e {
        QvmError::InvalidParameter {
            field,
            value,
            reason,
        } => format!(
            "invalid {} = {}: {}",
            flag_for(field),
            qvm_core::error::readable(*value),
            flags_in(reason)
        ),
        QvmError::Inconsistent { field, reason } => {
            format!("invalid {}: {reason}", flag_for(field))
        }
        other => other.to_string(),
    })
}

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

    /// The validated gains of `system`; a gain given to a system without a controller is
    /// refused.
    pub fn gains_for(&self, system: SystemKind) -> Result<Gains, CliError> {
        Gains::given_for(system, self.bs, self.bu).map_err(|e| usage(&e))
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
        p.unit,
        laws.iter().map(|l| l.name).collect::<Vec<_>>().join(", "),
        p.default
    )
}

/// The control law, its parameters and the variable damper's range.
#[derive(Debug, Args)]
pub struct LawArgs {
    #[arg(long, help = format!(
        "Control law of the active or semi-active system: {} [default: {}]",
        LAWS.iter().map(|l| l.name).collect::<Vec<_>>().join(", "), SKYHOOK.name))]
    pub law: Option<String>,
    #[command(flatten)]
    pub gains: GainArgs,
    #[arg(long, allow_negative_numbers = true, help = law_parameter_help("bg"))]
    pub bg: Option<f64>,
    #[arg(long, allow_negative_numbers = true, help = law_parameter_help("gain"))]
    pub gain: Option<f64>,
    #[arg(long, allow_negative_numbers = true, help = law_parameter_help("blend"))]
    pub blend: Option<f64>,
    #[arg(long, allow_negative_numbers = true, help = law_parameter_help("q_travel"))]
    pub q_travel: Option<f64>,
    #[arg(long, allow_negative_numbers = true, help = law_parameter_help("q_tire"))]
    pub q_tire: Option<f64>,
    #[arg(long, allow_negative_numbers = true, help = law_parameter_help("r_force"))]
    pub r_force: Option<f64>,
    #[arg(long, allow_negative_numbers = true, help = law_parameter_help("alpha_x"))]
    pub alpha_x: Option<f64>,
    #[command(flatten)]
    pub damper: DamperArgs,
}

/// The variable damper's range, for the semi-active laws but the paper's.
#[derive(Debug, Args)]
pub struct DamperArgs {
    #[arg(long, allow_negative_numbers = true, help = format!(
        "Least damping of the variable damper (semi-active laws but the paper's), N s/m [default: {}]",
        DamperRange::DEFAULT_C_MIN))]
    pub c_min: Option<f64>,
    #[arg(long, allow_negative_numbers = true, help = format!(
        "Most damping of the variable damper (semi-active laws but the paper's), N s/m [default: {}]",
        DamperRange::DEFAULT_C_MAX))]
    pub c_max: Option<f64>,
}

impl DamperArgs {
    /// The range for `law` on `system`; a range given to a run without a variable damper is
    /// refused.
    pub fn range_for(&self, law: &LawInfo, system: SystemKind) -> Result<DamperRange, CliError> {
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
    /// Every law parameter flag's value, by the parameter's name.
    pub fn given(&self) -> [(&'static str, Option<f64>); 9] {
        [
            ("bs", self.gains.bs),
            ("bu", self.gains.bu),
            ("bg", self.bg),
            ("gain", self.gain),
            ("blend", self.blend),
            ("q_travel", self.q_travel),
            ("q_tire", self.q_tire),
            ("r_force", self.r_force),
            ("alpha_x", self.alpha_x),
        ]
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
        let given: Vec<(&str, f64)> = self
            .given()
            .iter()
            .filter_map(|(n, v)| v.map(|v| (*n, v)))
            .collect();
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

/// The objective weight and the box of Eq. 25 the gains live in.
#[derive(Debug, Args)]
pub struct GainBoxArgs {
    /// Weight α of the wheel acceleration.
    #[arg(long, default_value_t = SimulationConfig::DEFAULT_ALPHA, allow_negative_numbers = true)]
    pub alpha: f64,
    #[arg(long, allow_negative_numbers = true, help = format!(
        "Upper bound of b_s, N s/m [default: {}]", SKYHOOK_PARAMETERS[0].upper))]
    pub bs_max: Option<f64>,
    #[arg(long, allow_negative_numbers = true, help = format!(
        "Upper bound of b_u, N s/m [default: {}]", SKYHOOK_PARAMETERS[1].upper))]
    pub bu_max: Option<f64>,
}

impl GainBoxArgs {
    /// The box `[0, bs_max] x [0, bu_max]`.
    pub fn bounds(&self) -> Result<Bounds, CliError> {
        Bounds::new(
            vec![SKYHOOK_PARAMETERS[0].lower, SKYHOOK_PARAMETERS[1].lower],
            vec![
                positive_bound(
                    "--bs-max",
                    self.bs_max.unwrap_or(SKYHOOK_PARAMETERS[0].upper),
                )?,
                positive_bound(
                    "--bu-max",
                    self.bu_max.unwrap_or(SKYHOOK_PARAMETERS[1].upper),
                )?,
            ],
        )
        .map_err(|e| usage(&e))
    }

    /// The search box of `law`: the gain box for the skyhook, the law's own box otherwise
    /// (where `--bs-max` and `--bu-max` do not apply).
    pub fn bounds_for(&self, law: &LawInfo) -> Result<Bounds, CliError> {
        if std::ptr::eq(law, &SKYHOOK) {
            return self.bounds();
        }
        for (flag, v) in [("--bs-max", self.bs_max), ("--bu-max", self.bu_max)] {
            if v.is_some() {
                return Err(CliError::Usage(format!(
                    "invalid {flag}: applies to the skyhook's gains; the {} law is tuned over its own box",
                    law.name
                )));
            }
        }
        qvm_core::paper::law_box(law).map_err(|e| usage(&e))
    }
}

/// A finite bound greater than 0, or a usage error naming `flag`.
pub fn positive_bound(flag: &str, v: f64) -> Result<f64, CliError> {
    if v.is_finite() && v > 0.0 {
        Ok(v)
    } else {
        Err(CliError::Usage(format!(
            "invalid {flag} = {v}: must be a finite number greater than 0"
        )))
    }
}

/// `A,B`: two numbers.
/// `X1,X2,...`: one or more comma-separated numbers.
pub fn parse_numbers(s: &str) -> Result<Vec<f64>, String> {
    s.split(',')
        .map(|p| {
            p.trim()
                .parse::<f64>()
                .map_err(|_| format!("'{p}' is not a number"))
        })
        .collect()
}

pub fn parse_pair(s: &str) -> Result<[f64; 2], String> {
    let parts: Vec<&str> = s.split(',').collect();
    if parts.len() != 2 {
        return Err(format!("expected BS,BU (two numbers), got '{s}'"));
    }
    let num = |p: &str| {
        p.trim()
            .parse::<f64>()
            .map_err(|_| format!("'{p}' is not a number"))
    };
    Ok([num(parts[0])?, num(parts[1])?])
}
