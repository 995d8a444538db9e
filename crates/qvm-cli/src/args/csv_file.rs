//! A CSV input file's named columns of numbers, each error with the file's line.

use crate::CliError;
use std::path::Path;

/// The columns of `path` that `pick` finds in its header (by index), as numbers, one vector per
/// column; `bad` turns a message into the flag's error. The header is required; a row of
/// another width or a value that is not a finite number is refused with its line.
pub(super) fn columns(
    path: &Path,
    bad: &dyn Fn(String) -> CliError,
    pick: impl FnOnce(&csv::StringRecord) -> Result<Vec<usize>, CliError>,
) -> Result<Vec<Vec<f64>>, CliError> {
    // Flexible: a row of the wrong width gets this function's message, with its line.
    let mut reader = csv::ReaderBuilder::new()
        .flexible(true)
        .from_path(path)
        .map_err(|e| bad(e.to_string()))?;
    let header = reader.headers().map_err(|e| bad(e.to_string()))?.clone();
    let picked = pick(&header)?;
    let mut out = vec![Vec::new(); picked.len()];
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
        for (col, &k) in out.iter_mut().zip(&picked) {
            let v = rec[k]
                .trim()
                .parse::<f64>()
                .ok()
                .filter(|v| v.is_finite())
                .ok_or_else(|| bad(format!("line {line}: '{}' is not a finite number", &rec[k])))?;
            col.push(v);
        }
    }
    Ok(out)
}
