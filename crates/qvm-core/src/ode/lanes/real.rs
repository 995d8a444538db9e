//! Numbers of one lane or of several: the arithmetic a right-hand side shares between its lone
//! runs and its runs in SIMD lanes, so that both do the same operations in the same order.

use std::ops::{Add, Div, Mul, Neg, Sub};

/// A number or a vector of lanes, each lane an independent `f64`: every operation is the
/// `f64` operation lane by lane (no fused multiply-add), so a lane's result is the lone
/// computation's bit for bit.
pub trait Real:
    Copy
    + Add<Output = Self>
    + Sub<Output = Self>
    + Mul<Output = Self>
    + Div<Output = Self>
    + Neg<Output = Self>
{
    /// `v` in every lane.
    fn splat(v: f64) -> Self;
    /// `|x|`.
    fn abs(self) -> Self;
    /// The larger of `x` and `o`, as [`f64::max`].
    fn max(self, o: Self) -> Self;
    /// `x` clamped to `[lo, hi]`, as [`f64::clamp`] (the bounds are the caller's, validated
    /// `lo <= hi`).
    fn clamp(self, lo: Self, hi: Self) -> Self;
}

impl Real for f64 {
    #[inline(always)]
    fn splat(v: f64) -> Self {
        v
    }
    #[inline(always)]
    fn abs(self) -> Self {
        f64::abs(self)
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        f64::max(self, o)
    }
    #[inline(always)]
    fn clamp(self, lo: Self, hi: Self) -> Self {
        f64::clamp(self, lo, hi)
    }
}

/// `L` independent `f64` lanes (the compiler keeps them in SIMD registers).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lane<const L: usize>(pub [f64; L]);

impl<const L: usize> Lane<L> {
    /// Lane `i`'s value.
    #[inline(always)]
    pub fn at(&self, i: usize) -> f64 {
        self.0[i]
    }

    #[inline(always)]
    fn map(self, f: impl Fn(f64) -> f64) -> Self {
        Lane(std::array::from_fn(|i| f(self.0[i])))
    }

    #[inline(always)]
    fn zip(self, o: Self, f: impl Fn(f64, f64) -> f64) -> Self {
        Lane(std::array::from_fn(|i| f(self.0[i], o.0[i])))
    }
}

macro_rules! lane_op {
    ($tr:ident, $f:ident, $op:tt) => {
        impl<const L: usize> $tr for Lane<L> {
            type Output = Self;
            #[inline(always)]
            fn $f(self, o: Self) -> Self {
                self.zip(o, |a, b| a $op b)
            }
        }
    };
}
lane_op!(Add, add, +);
lane_op!(Sub, sub, -);
lane_op!(Mul, mul, *);
lane_op!(Div, div, /);

impl<const L: usize> Neg for Lane<L> {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        self.map(|a| -a)
    }
}

impl<const L: usize> Real for Lane<L> {
    #[inline(always)]
    fn splat(v: f64) -> Self {
        Lane([v; L])
    }
    #[inline(always)]
    fn abs(self) -> Self {
        self.map(f64::abs)
    }
    #[inline(always)]
    fn max(self, o: Self) -> Self {
        self.zip(o, f64::max)
    }
    #[inline(always)]
    fn clamp(self, lo: Self, hi: Self) -> Self {
        // `f64::clamp`'s own steps, without its `lo <= hi` check (callers validate the bounds).
        Lane(std::array::from_fn(|i| {
            let mut x = self.0[i];
            if x < lo.0[i] {
                x = lo.0[i];
            }
            if x > hi.0[i] {
                x = hi.0[i];
            }
            x
        }))
    }
}
