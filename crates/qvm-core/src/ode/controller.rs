//! Step-size control: scipy's integral controller (default) and Hairer's PI controller.

const SAFETY: f64 = 0.9;
const MIN_FACTOR: f64 = 0.2;
const MAX_FACTOR: f64 = 10.0;

/// How the step size is adapted.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum StepController {
    /// scipy's `RK45` controller: `h <- h clamp(0.9 err^(-1/5), 0.2, 10)`.
    Integral,
    /// Lund-stabilised PI controller of Hairer's DOPRI5: `h <- h clamp(0.9 err^(-(0.2 - 0.75
    /// beta)) err_prev^beta, 0.1, 10)`.
    ProportionalIntegral {
        /// The integral weight, 0.04 in DOPRI5.
        beta: f64,
    },
}

/// The integral controller's `SAFETY ‖err‖^(-1/5)` (scipy's exponent `-1/(order + 1)` for the
/// fourth-order error estimate), from the mean square `‖err‖²`.
#[inline]
fn integral_factor(err_squared: f64) -> f64 {
    SAFETY * super::root::inv_tenth_root(err_squared)
}

/// A controller during a run: its kind and, for the PI controller, the previous step's error.
pub(super) struct ControllerState {
    kind: StepController,
    err_prev: f64,
}

impl ControllerState {
    pub(super) fn new(kind: StepController) -> Self {
        ControllerState {
            kind,
            err_prev: 1e-4,
        }
    }

    /// The factor on the step size after a rejected trial with squared error norm
    /// `err_squared` (at least `MIN_FACTOR`; a non-finite trial shrinks by it).
    #[inline]
    pub(super) fn reject_factor(&self, err_squared: f64) -> f64 {
        let shrink = match self.kind {
            StepController::Integral => integral_factor(err_squared),
            StepController::ProportionalIntegral { beta } => {
                SAFETY * err_squared.sqrt().powf(-(0.2 - 0.75 * beta))
            }
        };
        if shrink.is_nan() {
            MIN_FACTOR
        } else {
            shrink.max(MIN_FACTOR)
        }
    }

    /// The factor on the step size after an accepted step; no growth right after a rejection.
    #[inline]
    pub(super) fn accept_factor(&mut self, err_squared: f64, rejected: bool) -> f64 {
        let factor = match self.kind {
            StepController::Integral => {
                if err_squared == 0.0 {
                    MAX_FACTOR
                } else {
                    integral_factor(err_squared).min(MAX_FACTOR)
                }
            }
            StepController::ProportionalIntegral { beta } => {
                let err = err_squared.sqrt();
                let fac = SAFETY * err.powf(-(0.2 - 0.75 * beta)) * self.err_prev.powf(beta);
                self.err_prev = err.max(1e-4);
                if fac.is_finite() {
                    fac.clamp(MIN_FACTOR / 2.0, MAX_FACTOR)
                } else {
                    MAX_FACTOR
                }
            }
        };
        if rejected {
            factor.min(1.0)
        } else {
            factor
        }
    }
}
