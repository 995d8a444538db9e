//! The sine road of the paper's verification (section 3).

use super::Road;
use crate::error::{require_finite, require_positive, Result};

/// A sine road `z_r = A sin(omega t + phase)`.
///
/// ```
/// use qvm_core::road::{Road, Sine};
/// let r = Sine::new(0.1, 2.0, 0.0).unwrap();
/// assert_eq!(r, Sine::paper());
/// assert!(Sine::new(0.1, -1.0, 0.0).is_err());
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Sine {
    /// Amplitude, m.
    pub amplitude: f64,
    /// Angular frequency, rad/s.
    pub omega: f64,
    /// Phase, rad.
    pub phase: f64,
}

impl Sine {
    /// A validated sine road: finite amplitude, angular frequency > 0, finite phase.
    pub fn new(amplitude: f64, omega: f64, phase: f64) -> Result<Self> {
        Ok(Sine {
            amplitude: require_finite("amplitude", amplitude)?,
            omega: require_positive("omega", omega)?,
            phase: require_finite("phase", phase)?,
        })
    }

    /// The verification input of the paper's section 3, `z_r = 0.1 sin(2 t)`: the sine
    /// road's defaults (the road registry's too).
    pub const PAPER: Sine = Sine {
        amplitude: 0.1,
        omega: 2.0,
        phase: 0.0,
    };

    /// [`Sine::PAPER`].
    pub fn paper() -> Self {
        Self::PAPER
    }
}

impl Road for Sine {
    fn height(&self, t: f64) -> f64 {
        self.amplitude * (self.omega * t + self.phase).sin()
    }
    fn breakpoints(&self, _t0: f64, _t1: f64) -> Vec<f64> {
        Vec::new()
    }
}
