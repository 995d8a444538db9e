//! The flat road.

use super::Road;

/// A flat road, `z_r = 0`.
///
/// ```
/// use qvm_core::road::{Flat, Road};
/// assert_eq!(Flat.height(1.0), 0.0);
/// ```
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Flat;

impl Road for Flat {
    fn height(&self, _t: f64) -> f64 {
        0.0
    }
    fn breakpoints(&self, _t0: f64, _t1: f64) -> Vec<f64> {
        Vec::new()
    }
}
