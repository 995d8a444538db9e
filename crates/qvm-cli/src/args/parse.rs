//! Parsers of comma-separated numbers.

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

/// `A,B`: two numbers.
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

/// A `--lanes` value: `auto`, `1`, `4` or `8`.
pub fn parse_lanes(s: &str) -> Result<qvm_core::ode::LaneWidth, String> {
    s.parse().map_err(|e: qvm_core::QvmError| e.to_string())
}
