//! One trial step of every lane at once, in structure-of-arrays form: the lone trial's stages
//! (`driver::Run::trial`) with the same operations in the same order, lane by lane.

// The stages index several arrays by one component in step; index loops say that plainly.
#![allow(clippy::needless_range_loop)]

use super::real::{Lane, Real};
use super::LaneSystem;
use crate::ode::driver::{error_weight, stage_times};
use crate::ode::tableau::{A, B, E};
use crate::ode::{OdeSystem, SolverOptions};

/// A trial's stages in every lane: derivatives, states, the monitor, the new state and the
/// error estimate weighted by `h` over its scale, per component.
pub(super) struct LaneStages<const N: usize, const L: usize> {
    pub(super) k: [[Lane<L>; N]; 7],
    pub(super) y: [[Lane<L>; N]; 6],
    pub(super) g: [Lane<L>; 6],
    pub(super) y_new: [Lane<L>; N],
    pub(super) g_end: Lane<L>,
    pub(super) weighted_error: [Lane<L>; N],
}

/// What a trial starts from in every lane: its time and end, the state, its derivative and
/// the signed step.
pub(super) struct LaneStart<const N: usize, const L: usize> {
    pub(super) t: Lane<L>,
    pub(super) t_new: Lane<L>,
    pub(super) y: [Lane<L>; N],
    pub(super) f: [Lane<L>; N],
    pub(super) h: Lane<L>,
}

/// `y + h Σ c_j k_j` in `driver::advance`'s order (its stages in nalgebra's layout, these in
/// lanes'), into `out`.
#[inline(always)]
fn advance<const N: usize, const L: usize>(
    out: &mut [Lane<L>; N],
    y: &[Lane<L>; N],
    h: Lane<L>,
    k: &[[Lane<L>; N]],
    c: &[f64],
) {
    let last = k.len() - 1;
    let mut earlier = [Lane::splat(0.0); N];
    for (kj, cj) in k[..last].iter().zip(c) {
        let cj = Lane::splat(*cj);
        for i in 0..N {
            earlier[i] = earlier[i] + kj[i] * cj;
        }
    }
    let ch = Lane::splat(c[last]) * h;
    for i in 0..N {
        out[i] = (y[i] + earlier[i] * h) + k[last][i] * ch;
    }
}

/// The stages of one trial in every lane, into `out`.
#[inline(always)]
pub(super) fn stages<P, S, const N: usize, const L: usize>(
    pack: &P,
    start: &LaneStart<N, L>,
    opts: &SolverOptions,
    out: &mut LaneStages<N, L>,
) where
    S: OdeSystem<N>,
    P: LaneSystem<S, N, L>,
{
    // The stage times and the end, and the inputs there.
    let times = stage_times(start.t, start.h, start.t_new);
    let mut inputs = [Lane::splat(0.0); 6];
    pack.inputs(&times, &mut inputs);
    out.k[0] = start.f;
    out.y[0] = start.y;
    for s in 1..6 {
        advance(&mut out.y[s], &start.y, start.h, &out.k[..s], &A[s][..s]);
        (out.k[s], out.g[s]) = pack.derivative(&out.y[s], inputs[s - 1]);
    }
    advance(&mut out.y_new, &start.y, start.h, &out.k[..6], &B);
    let mut h_over_scale = [Lane::splat(0.0); N];
    for i in 0..N {
        h_over_scale[i] = error_weight(start.h, start.y[i], out.y_new[i], opts);
    }
    (out.k[6], out.g_end) = pack.derivative(&out.y_new, inputs[5]);
    let mut e = [Lane::splat(0.0); N];
    for (kj, ej) in out.k.iter().zip(E.iter()) {
        let ej = Lane::splat(*ej);
        for i in 0..N {
            e[i] = e[i] + kj[i] * ej;
        }
    }
    for i in 0..N {
        out.weighted_error[i] = e[i] * h_over_scale[i];
    }
}

impl<const N: usize, const L: usize> LaneStages<N, L> {
    /// Room for a trial's stages.
    pub(super) fn new() -> Self {
        let zero = [Lane::splat(0.0); N];
        LaneStages {
            k: [zero; 7],
            y: [zero; 6],
            g: [Lane::splat(0.0); 6],
            y_new: zero,
            g_end: Lane::splat(0.0),
            weighted_error: zero,
        }
    }
}

/// [`stages`] compiled for the widest instruction set `arch` has (pulp's run-time dispatch:
/// x86-64-v3 with AVX2, or v4 with AVX-512), the baseline otherwise.
#[inline(always)]
pub(super) fn stages_on<P, S, const N: usize, const L: usize>(
    arch: pulp::Arch,
    pack: &P,
    start: &LaneStart<N, L>,
    opts: &SolverOptions,
    out: &mut LaneStages<N, L>,
) where
    S: OdeSystem<N>,
    P: LaneSystem<S, N, L>,
{
    struct Dispatch<'a, P, S, const N: usize, const L: usize> {
        pack: &'a P,
        start: &'a LaneStart<N, L>,
        opts: &'a SolverOptions,
        out: &'a mut LaneStages<N, L>,
        system: std::marker::PhantomData<fn(&S)>,
    }
    impl<P, S, const N: usize, const L: usize> pulp::WithSimd for Dispatch<'_, P, S, N, L>
    where
        S: OdeSystem<N>,
        P: LaneSystem<S, N, L>,
    {
        type Output = ();
        #[inline(always)]
        fn with_simd<Simd: pulp::Simd>(self, _: Simd) -> Self::Output {
            stages(self.pack, self.start, self.opts, self.out)
        }
    }
    arch.dispatch(Dispatch::<P, S, N, L> {
        pack,
        start,
        opts,
        out,
        system: std::marker::PhantomData,
    })
}
