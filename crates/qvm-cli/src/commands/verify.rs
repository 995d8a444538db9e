//! `qvm-cli verify`: the passive linear model under the sine road against its exact solution.

use crate::args::{usage, VehicleArgs};
use crate::output::{fmt_f64, CsvOut};
use crate::CliError;
use clap::Args;
use qvm_core::paper::verification::{sine_verification, VERIFICATION_RTOLS};

#[derive(Debug, Args)]
pub struct VerifyArgs {
    /// Relative tolerances to check, comma separated (--rtol 1e-3,1e-6).
    #[arg(long, value_delimiter = ',', default_values_t = VERIFICATION_RTOLS)]
    rtol: Vec<f64>,
    #[command(flatten)]
    vehicle: VehicleArgs,
}

pub fn run(a: VerifyArgs) -> Result<(), CliError> {
    // The verification runs the linear passive system only.
    let vehicle = a
        .vehicle
        .vehicle_for(&[qvm_core::model::ElementForm::Linear])?;
    for r in &a.rtol {
        if !(r.is_finite() && *r > 0.0) {
            return Err(CliError::Usage(format!(
                "invalid --rtol = {r}: must be a finite number greater than 0"
            )));
        }
    }
    let rows = sine_verification(&vehicle, &a.rtol).map_err(|e| usage(&e))?;
    let mut out = CsvOut::stdout();
    out.header(&[
        "rtol",
        "max_abs_error_body_m",
        "max_abs_error_wheel_m",
        "nfev",
    ])?;
    for r in &rows {
        if !r.status.is_success() {
            // The rows before it are complete; this one covers only the time reached.
            out.finish()?;
            return Err(CliError::Runtime(format!(
                "the run at rtol {} failed: {}",
                fmt_f64(r.rtol),
                r.status.message()
            )));
        }
        out.row(&[
            fmt_f64(r.rtol),
            fmt_f64(r.max_abs_error_body),
            fmt_f64(r.max_abs_error_wheel),
            r.nfev.to_string(),
        ])?;
    }
    out.finish()
}
