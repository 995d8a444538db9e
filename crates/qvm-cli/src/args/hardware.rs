//! The measured-element flags: a damper's or spring's dyno table from a CSV file.

use super::{parse_numbers, usage, VehicleArgs};
use crate::CliError;
use clap::Args;
use qvm_core::model::{
    DamperBand, ElementTable, EndStop, EndStops, Hardware, MrDamper, MrModel, TableKind,
};
use qvm_core::QvmError;
use std::path::{Path, PathBuf};
use std::sync::Arc;

/// Measured elements in place of the paper's laws.
#[derive(Debug, Clone, Args)]
pub struct HardwareArgs {
    /// The damper from its dyno table: a CSV file with the columns velocity_m_s (positive in
    /// rebound) and force_N, in rows of increasing velocity through 0, 0. Interpolated by a
    /// monotone cubic (scipy's PCHIP), linear beyond its rows.
    #[arg(long, value_name = "FILE.csv")]
    pub damper_table: Option<PathBuf>,
    /// The spring from its table: a CSV file with the columns displacement_m (travel from
    /// static equilibrium, positive in rebound) and force_N (the dynamic force), through 0, 0.
    #[arg(long, value_name = "FILE.csv")]
    pub spring_table: Option<PathBuf>,
    #[command(flatten)]
    pub stops: StopArgs,
    #[command(flatten)]
    pub band: BandArgs,
    /// A magnetorheological damper in place of the damper (passive) or the variable damper
    /// (semi-active): bouc-wen (Spencer et al. 1997, hysteretic) or tanh (its algebraic form).
    /// A semi-active law commands its voltage through the inverse model; its command follows
    /// a first-order filter (docs/hardware.md).
    #[arg(long, value_name = "MODEL")]
    pub mr_damper: Option<String>,
    #[arg(long, value_name = "V", requires = "mr_damper", help = format!(
        "The MR damper's fixed voltage on a passive run, V (from 0 to its {} V) [default: {}]",
        MrDamper::MAX_VOLTAGE, MrDamper::VOLTAGE))]
    pub mr_voltage: Option<f64>,
}

/// A variable damper's band flags.
#[derive(Debug, Clone, Args)]
pub struct BandArgs {
    /// A variable damper measured on its dyno: two or more tables as --damper-table takes them,
    /// soft to hard (one per command level). A semi-active law with a variable damper then
    /// produces any force between the softest and the hardest curve, in place of c_min, c_max.
    #[arg(long, value_name = "SOFT.csv,...,HARD.csv", value_delimiter = ',', num_args = 1..)]
    pub damper_tables: Option<Vec<PathBuf>>,
    /// The command level of each of --damper-tables, increasing (a current, for example)
    /// [default: 0, 1, ...]; the signal device_on is the command as a share of their span.
    #[arg(long, value_name = "L,...", value_parser = parse_numbers, requires = "damper_tables", allow_hyphen_values = true)]
    pub damper_levels: Option<std::vec::Vec<f64>>,
}

impl BandArgs {
    /// The band of the tables given, at their levels.
    pub fn band(&self) -> Result<Option<Arc<DamperBand>>, CliError> {
        let Some(paths) = &self.damper_tables else {
            return Ok(None);
        };
        let tables = paths
            .iter()
            .map(|p| read_table(p, TableKind::Damper, "--damper-tables"))
            .collect::<Result<Vec<_>, _>>()?;
        DamperBand::new(tables, self.damper_levels.clone())
            .map(|b| Some(Arc::new(b)))
            .map_err(|e| usage(&e))
    }
}

/// The end stops' flags.
#[derive(Debug, Clone, Args)]
pub struct StopArgs {
    /// A bump (compression) stop: free for GAP m of compression, then the push
    /// K1 e + K3 e^3 + DAMPING de/dt on the penetration e (N/m, N/m^3, N s/m; K3 and DAMPING 0
    /// by default), which never pulls; K1 and K3 are left out (or 0) with --bump-stop-table.
    #[arg(long, value_name = "GAP[,K1[,K3[,DAMPING]]]", value_parser = parse_numbers, allow_hyphen_values = true)]
    pub bump_stop: Option<std::vec::Vec<f64>>,
    /// A rebound stop: free for GAP m of extension, then as --bump-stop.
    #[arg(long, value_name = "GAP[,K1[,K3[,DAMPING]]]", value_parser = parse_numbers, allow_hyphen_values = true)]
    pub rebound_stop: Option<std::vec::Vec<f64>>,
    /// The bump stop's push from its table, in place of K1 and K3: a CSV file with the columns
    /// penetration_m (beyond the gap) and force_N, from 0, 0 and never falling; monotone cubic
    /// between the rows, linear beyond. --bump-stop GAP[,0,0,DAMPING] gives the gap.
    #[arg(long, value_name = "FILE.csv", requires = "bump_stop")]
    pub bump_stop_table: Option<PathBuf>,
    /// The rebound stop's push from its table, as --bump-stop-table.
    #[arg(long, value_name = "FILE.csv", requires = "rebound_stop")]
    pub rebound_stop_table: Option<PathBuf>,
}

impl StopArgs {
    /// The stops given by the flags (none where a flag is not given).
    pub fn stops(&self) -> Result<EndStops, CliError> {
        Ok(EndStops {
            bump: stop("bump_stop", &self.bump_stop, &self.bump_stop_table)?,
            rebound: stop("rebound_stop", &self.rebound_stop, &self.rebound_stop_table)?,
        })
    }
}

impl HardwareArgs {
    /// The tables and stops given: the `--vehicle` file's sections, then the flags (a flag
    /// wins), read and checked.
    pub fn hardware(&self, vehicle: &VehicleArgs) -> Result<Hardware, CliError> {
        let file = match &vehicle.vehicle {
            Some(path) => file_hardware(path)?,
            None => Hardware::default(),
        };
        let read = |path: &Option<PathBuf>, kind| {
            path.as_deref()
                .map(|p| read_table(p, kind, &flag(kind)).map(Arc::new))
                .transpose()
        };
        Ok(Hardware {
            damper: read(&self.damper_table, TableKind::Damper)?.or(file.damper),
            spring: read(&self.spring_table, TableKind::Spring)?.or(file.spring),
            stops: {
                let flags = self.stops.stops()?;
                EndStops {
                    bump: flags.bump.or(file.stops.bump),
                    rebound: flags.rebound.or(file.stops.rebound),
                }
            },
            mr_damper: self.mr_damper()?.or(file.mr_damper),
            damper_band: self.band.band()?.or(file.damper_band),
        })
    }

    /// Refuses a variable damper's band on a command whose runs have no variable damper
    /// (`command`, which runs the paper's skyhook only).
    pub fn refuse_band(hardware: &Hardware, command: &str) -> Result<(), CliError> {
        if hardware.damper_band.is_some() {
            return Err(CliError::Usage(format!(
                "invalid --damper-tables (or a vehicle file's [[damper_tables]]): {command} runs the paper's skyhook, whose semi-active device (Eq. 19) has no variable damper; compare, comfort, simulate, objective, optimize and sweep take the band with a variable-damper --law"
            )));
        }
        Ok(())
    }

    /// The MR damper named, at its fixed voltage where given.
    fn mr_damper(&self) -> Result<Option<MrDamper>, CliError> {
        let Some(name) = &self.mr_damper else {
            return Ok(None);
        };
        let mut mr = MrDamper::named(name)
            .map_err(|e| CliError::Usage(format!("invalid --mr-damper {name}: {e}")))?;
        mr.voltage = self.mr_voltage;
        mr.validated().map(Some).map_err(|e| usage(&e))
    }
}

/// A vehicle file's hardware sections: `[damper_table]` and `[spring_table]` with their columns
/// as arrays, `[bump_stop]` and `[rebound_stop]` with their values by name, `[[damper_tables]]`
/// (a band's tables, soft to hard, each with its optional `level`) and `[mr_damper]` (`model`,
/// `voltage`).
fn file_hardware(path: &Path) -> Result<Hardware, CliError> {
    let source = path.display();
    let table = super::vehicle::read_toml(path)?;
    let bad =
        |section: &str, m: String| CliError::Usage(format!("--vehicle {source}: [{section}]: {m}"));
    let section = |name: &str| -> Result<Option<&toml::Table>, CliError> {
        match table.get(name) {
            None => Ok(None),
            Some(toml::Value::Table(t)) => Ok(Some(t)),
            Some(other) => Err(bad(
                name,
                format!("expected a table, got {}", other.type_str()),
            )),
        }
    };
    let number = |section: &str, key: &str, v: &toml::Value| match v {
        toml::Value::Float(x) => Ok(*x),
        toml::Value::Integer(i) => Ok(*i as f64),
        other => Err(bad(
            section,
            format!("{key}: expected a number, got {}", other.type_str()),
        )),
    };
    // One table's columns (and, in a band, its level) from its section `t`, named `name`.
    let element_table = |name: &str,
                         t: &toml::Table,
                         kind: TableKind,
                         level: bool|
     -> Result<(ElementTable, Option<f64>), CliError> {
        let known = |k: &str| k == kind.abscissa() || k == kind.force() || level && k == "level";
        if let Some(k) = t.keys().find(|k| !known(k)) {
            return Err(bad(
                name,
                format!(
                    "unknown key {k}: the table takes {} and {}{}",
                    kind.abscissa(),
                    kind.force(),
                    if level { ", and its level" } else { "" }
                ),
            ));
        }
        let column = |key: &str| -> Result<Vec<f64>, CliError> {
            match t.get(key) {
                Some(toml::Value::Array(a)) => a.iter().map(|v| number(name, key, v)).collect(),
                Some(other) => Err(bad(
                    name,
                    format!(
                        "{key}: expected an array of numbers, got {}",
                        other.type_str()
                    ),
                )),
                None => Err(bad(
                    name,
                    format!("needs the arrays {} and {}", kind.abscissa(), kind.force()),
                )),
            }
        };
        let (x, f) = (column(kind.abscissa())?, column(kind.force())?);
        let table = ElementTable::new(kind, &x, &f).map_err(|e| bad(name, e.to_string()))?;
        let level = t
            .get("level")
            .map(|v| number(name, "level", v))
            .transpose()?;
        Ok((table, level))
    };
    let mut hardware = Hardware::default();
    for kind in TableKind::ALL {
        let name = kind.field();
        let Some(t) = section(name)? else { continue };
        let (t, _) = element_table(name, t, kind, false)?;
        match kind {
            TableKind::Damper => hardware.damper = Some(Arc::new(t)),
            TableKind::Spring => hardware.spring = Some(Arc::new(t)),
        }
    }
    if let Some(band) = table.get(DamperBand::FIELD) {
        let name = DamperBand::FIELD;
        let toml::Value::Array(entries) = band else {
            return Err(bad(
                name,
                format!(
                    "expected an array of tables ([[{name}]] sections), got {}",
                    band.type_str()
                ),
            ));
        };
        let mut tables = Vec::new();
        let mut levels = Vec::new();
        for (k, e) in entries.iter().enumerate() {
            let entry = format!("{name}[{k}]");
            let toml::Value::Table(t) = e else {
                return Err(bad(
                    &entry,
                    format!("expected a table, got {}", e.type_str()),
                ));
            };
            let (t, level) = element_table(&entry, t, TableKind::Damper, true)?;
            tables.push(t);
            levels.push(level);
        }
        let levels = match levels.iter().filter(|l| l.is_some()).count() {
            0 => None,
            n if n == levels.len() => Some(levels.into_iter().flatten().collect()),
            _ => {
                return Err(bad(
                    name,
                    "gives a level to some tables only: give each table its level, or none".into(),
                ))
            }
        };
        let b = DamperBand::new(tables, levels).map_err(|e| bad(name, e.to_string()))?;
        hardware.damper_band = Some(Arc::new(b));
    }
    if let Some(t) = section(MrDamper::FIELD)? {
        let name = MrDamper::FIELD;
        if let Some(k) = t.keys().find(|k| *k != "model" && *k != "voltage") {
            return Err(bad(
                name,
                format!(
                    "unknown key {k}: the section takes model ({}) and voltage",
                    MrModel::NAMES.join(" or ")
                ),
            ));
        }
        let model = match t.get("model") {
            Some(toml::Value::String(m)) => m,
            Some(other) => {
                return Err(bad(
                    name,
                    format!(
                        "model: expected a string ({}), got {}",
                        MrModel::NAMES.join(" or "),
                        other.type_str()
                    ),
                ))
            }
            None => {
                return Err(bad(
                    name,
                    format!("needs the model ({})", MrModel::NAMES.join(" or ")),
                ))
            }
        };
        let mut mr = MrDamper::named(model).map_err(|e| bad(name, e.to_string()))?;
        mr.voltage = t
            .get("voltage")
            .map(|v| number(name, "voltage", v))
            .transpose()?;
        hardware.mr_damper = Some(mr.validated().map_err(|e| bad(name, e.to_string()))?);
    }
    for name in EndStops::FIELDS {
        let Some(t) = section(name)? else { continue };
        let columns = EndStop::TABLE_COLUMNS;
        let values = t
            .iter()
            .filter(|(k, _)| !columns.contains(&k.as_str()))
            .map(|(k, v)| Ok((k.as_str(), number(name, k, v)?)))
            .collect::<Result<Vec<_>, CliError>>()?;
        let mut s = EndStop::named(name, &values).map_err(|e| bad(name, e.to_string()))?;
        // A table of the push: both columns as arrays.
        let column = |key: &str| -> Result<Option<Vec<f64>>, CliError> {
            match t.get(key) {
                None => Ok(None),
                Some(toml::Value::Array(a)) => a
                    .iter()
                    .map(|v| number(name, key, v))
                    .collect::<Result<_, _>>()
                    .map(Some),
                Some(other) => Err(bad(
                    name,
                    format!(
                        "{key}: expected an array of numbers, got {}",
                        other.type_str()
                    ),
                )),
            }
        };
        s = match (column(columns[0])?, column(columns[1])?) {
            (Some(x), Some(f)) => s.with_table(name, &x, &f),
            (None, None) => s.validated(name),
            _ => {
                return Err(bad(
                    name,
                    format!(
                        "a table of the push needs both arrays {} and {}",
                        columns[0], columns[1]
                    ),
                ))
            }
        }
        .map_err(|e| bad(name, e.to_string()))?;
        if name == "bump_stop" {
            hardware.stops.bump = Some(s);
        } else {
            hardware.stops.rebound = Some(s);
        }
    }
    Ok(hardware)
}

/// A stop from its flag's values, with its push's table where given.
fn stop(
    field: &str,
    values: &Option<Vec<f64>>,
    table: &Option<PathBuf>,
) -> Result<Option<EndStop>, CliError> {
    let Some(v) = values.as_deref() else {
        return Ok(None);
    };
    let s = EndStop::listed(field, v).map_err(|e| usage(&e))?;
    let Some(path) = table else {
        return s.validated(field).map(Some).map_err(|e| usage(&e));
    };
    let flag = format!("--{}-table", field.replace('_', "-"));
    let [x, f] = EndStop::TABLE_COLUMNS;
    let bad = |m: String| CliError::Usage(format!("{flag} {}: {m}", path.display()));
    let cols = super::csv_file::columns(path, &bad, |header| {
        let find = |name: &str| header.iter().position(|h| h.trim() == name);
        match (find(x), find(f)) {
            (Some(a), Some(b)) => Ok(vec![a, b]),
            _ => Err(bad(format!(
                "line 1: the header must name the columns {x} and {f}, got '{}'",
                header.iter().collect::<Vec<_>>().join(",")
            ))),
        }
    })?;
    s.with_table(field, &cols[0], &cols[1])
        .map(Some)
        .map_err(|e| table_error(path, &flag, &e))
}

/// The flag of a table's kind.
fn flag(kind: TableKind) -> String {
    format!("--{}", kind.field().replace('_', "-"))
}

/// A table file given to `flag`: its header names the abscissa's and the force's columns.
fn read_table(path: &Path, kind: TableKind, flag: &str) -> Result<ElementTable, CliError> {
    let bad = |m: String| CliError::Usage(format!("{flag} {}: {m}", path.display()));
    let cols = super::csv_file::columns(path, &bad, |header| {
        let find = |name: &str| header.iter().position(|h| h.trim() == name);
        match (find(kind.abscissa()), find(kind.force())) {
            (Some(x), Some(f)) => Ok(vec![x, f]),
            _ => Err(bad(format!(
                "line 1: the header must name the columns {} and {}, got '{}'",
                kind.abscissa(),
                kind.force(),
                header.iter().collect::<Vec<_>>().join(",")
            ))),
        }
    })?;
    ElementTable::new(kind, &cols[0], &cols[1]).map_err(|e| table_error(path, flag, &e))
}

/// A core error about a table's row (`damper_table.force[i]`) as the file's line.
fn table_error(path: &Path, flag: &str, e: &QvmError) -> CliError {
    let field = e.field();
    let row = field
        .split_once('[')
        .and_then(|(_, rest)| rest.trim_end_matches(']').parse::<usize>().ok());
    match (row, e) {
        (Some(i), QvmError::InvalidParameter { value, reason, .. }) => {
            let column = field
                .split('[')
                .next()
                .and_then(|f| f.rsplit('.').next())
                .unwrap_or(field);
            CliError::Usage(format!(
                "{flag} {}: line {}: {column} = {value}: {reason}",
                path.display(),
                i + 2,
            ))
        }
        (_, QvmError::Inconsistent { reason, .. }) => {
            CliError::Usage(format!("{flag} {}: {reason}", path.display()))
        }
        _ => usage(e),
    }
}
