//! A control law's force in SIMD lanes: the law's own generic formula, at each lane width the
//! batches use. A law that has one ([`ControlLaw::lane_force`]) runs in lanes on the actuator.

use super::control::Measured;
use crate::ode::{Lane, Real};

/// What a law measures, `[z_s, z_u, ż_s, ż_u, z_r]`, in one lane or several.
pub type Measures<T> = [T; 5];

impl Measured {
    /// As [`Measures`].
    #[inline(always)]
    pub(crate) fn measures(&self) -> Measures<f64> {
        [
            self.body_displacement,
            self.wheel_displacement,
            self.body_velocity,
            self.wheel_velocity,
            self.road_height,
        ]
    }
}

/// A law's formula at 4 and 8 lanes, with its coefficients `k` (see [`lane_formula!`]).
pub trait LaneFormula: Sync {
    /// At 4 lanes.
    fn four(&self, k: &[Lane<4>; 4], m: &Measures<Lane<4>>) -> Lane<4>;
    /// At 8 lanes.
    fn eight(&self, k: &[Lane<8>; 4], m: &Measures<Lane<8>>) -> Lane<8>;
}

/// A law in lanes: its name (batches group by it), its formula and its coefficients.
#[derive(Clone, Copy)]
pub struct LaneForce {
    /// The law's name.
    pub name: &'static str,
    /// Its formula.
    pub formula: &'static dyn LaneFormula,
    /// Its coefficients, as its formula reads them.
    pub coefficients: [f64; 4],
}

impl std::fmt::Debug for LaneForce {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "LaneForce({}, {:?})", self.name, self.coefficients)
    }
}

/// The lane widths a formula is given at.
pub trait LaneWidthOf: Real {
    /// `formula` at this width.
    fn force(formula: &dyn LaneFormula, k: &[Self; 4], m: &Measures<Self>) -> Self;
}

impl LaneWidthOf for Lane<4> {
    #[inline(always)]
    fn force(formula: &dyn LaneFormula, k: &[Self; 4], m: &Measures<Self>) -> Self {
        formula.four(k, m)
    }
}

impl LaneWidthOf for Lane<8> {
    #[inline(always)]
    fn force(formula: &dyn LaneFormula, k: &[Self; 4], m: &Measures<Self>) -> Self {
        formula.eight(k, m)
    }
}

/// A [`LaneFormula`] `$name` from the generic function `$f(k, m)` the law's `desired_force`
/// also calls.
macro_rules! lane_formula {
    ($name:ident, $f:path) => {
        struct $name;
        impl $crate::model::lane_law::LaneFormula for $name {
            fn four(
                &self,
                k: &[$crate::ode::Lane<4>; 4],
                m: &$crate::model::lane_law::Measures<$crate::ode::Lane<4>>,
            ) -> $crate::ode::Lane<4> {
                $f(k, m)
            }
            fn eight(
                &self,
                k: &[$crate::ode::Lane<8>; 4],
                m: &$crate::model::lane_law::Measures<$crate::ode::Lane<8>>,
            ) -> $crate::ode::Lane<8> {
                $f(k, m)
            }
        }
    };
}
pub(crate) use lane_formula;
