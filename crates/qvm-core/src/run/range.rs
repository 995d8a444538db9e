//! Where a run leaves the range its element laws hold on: the non-linear tire past the fold
//! of its polynomial, which a rough road (ISO 8608 class G, H) drives it to.

use super::spec::SimulationConfig;

/// The first output sample at which an element's deformation left the range its law holds
/// on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RangeExit {
    /// The element ("tire").
    pub element: &'static str,
    /// The time, s.
    pub t: f64,
    /// Its deformation there, m.
    pub value: f64,
    /// The range its law holds on, m.
    pub range: (f64, f64),
}

impl std::fmt::Display for RangeExit {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "the {} deflection reached {:.4} m at t = {:.4} s (the first output sample past it), outside the {:.4} to {:.4} m on which its non-linear law (Eq. 12) stiffens; beyond it the fitted polynomial softens as the tire deforms, and the run is not physical (a rough road, or a law that destabilises the car, takes it there)",
            self.element, self.value, self.t, self.range.0, self.range.1
        )
    }
}

impl RangeExit {
    /// `message`, followed by where the tire left its range when `exit` says it did.
    pub fn appended(message: String, exit: Option<&RangeExit>) -> String {
        match exit {
            Some(exit) => format!("{message}; {exit}"),
            None => message,
        }
    }
}

/// Watches a run's tire deflection at its output samples for the first [`RangeExit`].
pub(super) struct RangeWatch {
    range: Option<(f64, f64)>,
    pub(super) exit: Option<RangeExit>,
}

impl RangeWatch {
    /// The watch of `config`'s tire (validated; none for linear elements).
    pub(super) fn new(config: &SimulationConfig) -> Self {
        let range = config
            .plant
            .elements(config.system)
            .ok()
            .and_then(|form| crate::model::Elements::new(form, config.vehicle).tire_range());
        RangeWatch { range, exit: None }
    }

    /// Whether a tire deflection needs watching at all.
    pub(super) fn is_active(&self) -> bool {
        self.range.is_some() && self.exit.is_none()
    }

    /// One sample: the tire deflection `delta` (m) at `t` (s).
    #[inline]
    pub(super) fn check(&mut self, t: f64, delta: f64) {
        if let (Some((lo, hi)), None) = (self.range, self.exit) {
            if !(lo..=hi).contains(&delta) {
                self.exit = Some(RangeExit {
                    element: "tire",
                    t,
                    value: delta,
                    range: (lo, hi),
                });
            }
        }
    }
}
