//! Core errors as the CLI's: the flag a field is set by, usage errors and failures.

use crate::CliError;
use qvm_core::QvmError;

/// The flag that sets a core field.
pub fn flag_for(field: &str) -> String {
    // A half car's axle field: the flag that sets it, for that axle.
    if let Some(f @ ("law" | "system")) = field.strip_prefix("rear.") {
        return format!("--rear-{f}");
    }
    // An axle's or corner's own law parameter (`front.bs`): --corner-param sets it.
    if let Some(own) = field.strip_prefix(qvm_core::half_car::OWN_PARAM_FIELD) {
        return format!("--corner-param {own}");
    }
    for axle in ["front", "rear"] {
        if let Some(f) = field.strip_prefix(&format!("{axle}.")) {
            return format!("{} (the {axle} axle)", flag_for(f));
        }
    }
    // A corner's field of a model of several corners: the flag that sets it, for that corner.
    for corner in qvm_core::vehicle_model::models()
        .iter()
        .flat_map(|m| m.corners.iter())
    {
        if let Some(f) = field.strip_prefix(&format!("{corner}.")) {
            return format!("{} (the {corner} corner)", flag_for(f));
        }
    }
    // A body key of a model of several corners: a vehicle file's key, or --vehicle-key.
    if qvm_core::full_car::FullCarVehicle::BODY_KEYS.contains(&field) {
        return format!("--vehicle-key {field}=... (or the vehicle file's {field})");
    }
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
        "road_right" => "--profile (its right_height_m)".into(),
        // Hardware may come from the flags or the --vehicle file's sections.
        "damper_table" | "spring_table" | "mr_damper" => {
            format!(
                "--{} (or the vehicle file's [{field}])",
                field.replace('_', "-")
            )
        }
        "damper_tables" => "--damper-tables (or the vehicle file's [[damper_tables]])".into(),
        "mr_voltage" => "--mr-voltage (or the vehicle file's [mr_damper] voltage)".into(),
        f if f.starts_with("damper_tables[") => {
            let k = f.trim_start_matches("damper_tables[").trim_end_matches(']');
            format!("--damper-tables (its table {k}, from 0)")
        }
        f if f.starts_with("bump_stop.") || f.starts_with("rebound_stop.") => {
            let (stop, value) = f.split_once('.').unwrap_or((f, ""));
            format!(
                "--{} (its {})",
                stop.replace('_', "-"),
                value.to_uppercase()
            )
        }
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
                .replace(&format!(", {f}"), &format!(", {}", flag_for(f)))
                .replace(&format!("or {f}"), &format!("or {}", flag_for(f)))
        })
        .replace("--contact", "--no-contact")
        .replace("(model ", "(--model ")
}

/// A core reason with the run parameters it names as the CLI's flags (`t_end` as `--t-end`).
fn flags_in(reason: &str) -> String {
    [
        "t_end",
        "dt_out",
        "c_max",
        "c_min",
        "bs",
        "bu",
        "max_steps",
        "rtol",
        "atol",
    ]
    .iter()
    .fold(reason.to_string(), |r, f| {
        let r = replace_word(&r, &format!("{f} ="), &format!("{} =", flag_for(f)));
        r.replace(&format!("raise {f}"), &format!("raise {}", flag_for(f)))
            .replace(&format!("longer {f}"), &format!("longer {}", flag_for(f)))
            .replace(&format!("smaller {f}"), &format!("smaller {}", flag_for(f)))
            .replace(&format!("shorter {f}"), &format!("shorter {}", flag_for(f)))
    })
}

/// `text` with `from` replaced where it starts a word (`bs =`, not `front_left_bs =`).
fn replace_word(text: &str, from: &str, to: &str) -> String {
    let mut out = String::with_capacity(text.len());
    let mut rest = text;
    while let Some(i) = rest.find(from) {
        let starts = rest[..i]
            .chars()
            .next_back()
            .is_none_or(|c| !(c.is_alphanumeric() || c == '_'));
        out.push_str(&rest[..i]);
        out.push_str(if starts { to } else { from });
        rest = &rest[i + from.len()..];
    }
    out.push_str(rest);
    out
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
            flags_of(reason)
        ),
        QvmError::Inconsistent { field, reason } => {
            format!("invalid {}: {}", flag_for(field), flags_of(reason))
        }
        other => other.to_string(),
    })
}
