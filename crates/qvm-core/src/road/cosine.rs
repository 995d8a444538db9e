//! `cos(2π u)` for the cosine bumps, evaluated several times per solver step.
//!
//! The bump's phase `u = (t - t_start) / duration` lies in `[0, 1]`, so the range reduction is
//! exact arithmetic on quarter turns: `u = n/4 + r` with `|r| <= 1/8`, and `cos(2π u)` is
//! `±cos(2π r)` or `±sin(2π r)` with `|2π r| <= π/4`. On that interval the fdlibm kernels
//! (the polynomials of musl's `__cos` and `__sin`) are accurate to within an ulp; the test below
//! compares with the platform's `cos` over the whole turn. It avoids the general `cos`, which must
//! reduce arguments of any size, in the solver's inner loop.

// The kernel coefficients as fdlibm publishes them (they round to the same doubles).
#![allow(clippy::excessive_precision)]

use crate::ode::{Lane, Real};
use std::f64::consts::TAU;

const S1: f64 = -1.666_666_666_666_663_243_48e-1;
const S2: f64 = 8.333_333_333_322_489_461_24e-3;
const S3: f64 = -1.984_126_982_985_794_931_34e-4;
const S4: f64 = 2.755_731_370_707_006_767_89e-6;
const S5: f64 = -2.505_076_025_340_686_341_95e-8;
const S6: f64 = 1.589_690_995_211_550_102_21e-10;

const C1: f64 = 4.166_666_666_666_660_190_37e-2;
const C2: f64 = -1.388_888_888_887_410_957_49e-3;
const C3: f64 = 2.480_158_728_947_672_941_78e-5;
const C4: f64 = -2.755_731_435_139_066_330_35e-7;
const C5: f64 = 2.087_572_321_298_174_827_90e-9;
const C6: f64 = -1.135_964_755_778_819_482_65e-11;

/// `sin x` for `|x| <= π/4` (musl `__sin` with no tail), in one lane or several.
#[inline(always)]
fn kernel_sin<T: Real>(x: T) -> T {
    let c = T::splat;
    let z = x * x;
    let w = z * z;
    let r = c(S2) + z * (c(S3) + z * c(S4)) + z * w * (c(S5) + z * c(S6));
    let v = z * x;
    x + v * (c(S1) + z * r)
}

/// `cos x` for `|x| <= π/4` (musl `__cos` with no tail), in one lane or several.
#[inline(always)]
fn kernel_cos<T: Real>(x: T) -> T {
    let c = T::splat;
    let z = x * x;
    let w = z * z;
    let r = z * (c(C1) + z * (c(C2) + z * c(C3))) + w * w * (c(C4) + z * (c(C5) + z * c(C6)));
    let hz = c(0.5) * z;
    let one_minus = c(1.0) - hz;
    one_minus + (((c(1.0) - one_minus) - hz) + z * r)
}

// Rounds 4u to the nearest integer by the 1.5 * 2^52 shift (no libm call on baseline x86-64);
// q / 4 is exact, and so is the difference, for the |u| < 2^49 that matter here.
const SHIFT: f64 = 6_755_399_441_055_744.0;

/// The shifted `4u` and the reduced argument `x = 2π r`, `u = q/4 + r`.
#[inline(always)]
fn reduced<T: Real>(u: T) -> (T, T) {
    let shifted = T::splat(4.0) * u + T::splat(SHIFT);
    let q = shifted - T::splat(SHIFT);
    let r = u - T::splat(0.25) * q;
    (shifted, T::splat(TAU) * r)
}

/// The quadrant picks the kernel and the sign without a branch: both kernels are evaluated
/// (they overlap), then selected by bit masks. Quadrants 1 and 3 take the sine, 1 and 2
/// negate. The shifted value's last mantissa bits are those of 2^51 + q, so they give
/// q mod 4 with no conversion to an integer (which keeps the function vectorisable).
#[inline(always)]
fn select(shifted: f64, c: f64, s: f64) -> f64 {
    let quadrant = shifted.to_bits();
    let take_sin = (quadrant & 1).wrapping_neg();
    let negate = ((quadrant.wrapping_add(1) >> 1) & 1) << 63;
    f64::from_bits(((c.to_bits() & !take_sin) | (s.to_bits() & take_sin)) ^ negate)
}

/// `cos(2π u)`, accurate to about an ulp for moderate `|u|` (the bumps use `0 <= u <= 1`).
#[inline(always)]
pub(crate) fn cos_turns(u: f64) -> f64 {
    let (shifted, x) = reduced(u);
    select(shifted, kernel_cos(x), kernel_sin(x))
}

/// [`cos_turns`] in every lane: the same operations, lane by lane.
#[inline(always)]
pub(crate) fn cos_turns_lanes<const L: usize>(u: Lane<L>) -> Lane<L> {
    let (shifted, x) = reduced(u);
    let (c, s) = (kernel_cos(x), kernel_sin(x));
    let mut out = [0.0; L];
    for (i, o) in out.iter_mut().enumerate() {
        *o = select(shifted.at(i), c.at(i), s.at(i));
    }
    Lane(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn kernels_within_an_ulp_of_the_platform() {
        let n = 100_000;
        for i in -n..=n {
            let x = std::f64::consts::FRAC_PI_4 * i as f64 / n as f64;
            let (s, c) = (x.sin(), x.cos());
            // One ulp of the value (the platform's own result is within half an ulp).
            assert!(
                (kernel_sin(x) - s).abs() <= f64::EPSILON * s.abs(),
                "sin {x}"
            );
            assert!(
                (kernel_cos(x) - c).abs() <= f64::EPSILON * c.abs(),
                "cos {x}"
            );
        }
    }

    #[test]
    fn matches_the_platform_cos_over_a_turn() {
        let mut worst = 0.0f64;
        let n = 200_000;
        for i in 0..=n {
            let u = i as f64 / n as f64;
            worst = worst.max((cos_turns(u) - (TAU * u).cos()).abs());
        }
        // The platform's argument 2π u carries its own rounding (up to 4.4e-16 near u = 1).
        assert!(worst < 1e-15, "worst difference {worst:e}");
    }

    #[test]
    fn symmetric_and_periodic() {
        for &u in &[0.013, 0.2, 0.37, 0.49, 0.61, 0.875, 0.999] {
            assert!((cos_turns(u) - cos_turns(-u)).abs() < 1e-16);
            assert!((cos_turns(u) - cos_turns(u + 1.0)).abs() < 1e-15);
            assert!((cos_turns(u) + cos_turns(u + 0.5)).abs() < 1e-15);
        }
    }

    /// The quadrant's selection by masks against the plain `match` on the quadrant.
    #[test]
    fn mask_selection_equals_the_match() {
        let by_match = |u: f64| {
            let q = (4.0 * u + 6_755_399_441_055_744.0) - 6_755_399_441_055_744.0;
            let x = TAU * (u - 0.25 * q);
            match (q as i64).rem_euclid(4) {
                0 => kernel_cos(x),
                1 => -kernel_sin(x),
                2 => -kernel_cos(x),
                _ => kernel_sin(x),
            }
        };
        let n = 400_000;
        for i in -n..=3 * n {
            // Off the quarter points too, in every quadrant and on both sides of zero.
            let u = i as f64 / n as f64 + 1e-7 * (i % 7) as f64;
            assert_eq!(by_match(u).to_bits(), cos_turns(u).to_bits(), "u = {u}");
        }
    }
}
