//! One trial step of every lane at once, in structure-of-arrays form: the lone trial's stages
//! (`driver::Run::trial`) with the same operations in the same order, lane by lane.

use super::real::{Lane, Real};
use super::LaneSystem;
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

/// What a trial starts from in every lane: the state, its derivative, the signed step and the
/// input at each stage after the first.
pub(super) struct LaneStart<const N: usize, const L: usize> {
    pub(super) y: [Lane<L>; N],
    pub(super) f: [Lane<L>; N],
    pub(super) h: Lane<L>,
    pub(super) inputs: [Lane<L>; 6],
}

/// `y + h Σ c_j k_j`, in `driver::advance`'s order.
#[inline(always)]
fn advance<const N: usize, const L: usize>(
    y: &[Lane<L>; N],
    h: Lane<L>,
    k: &[[Lane<L>; N]],
    c: &[f64],
) -> [Lane<L>; N] {
    let last = k.len() - 1;
    std::array::from_fn(|i| {
        let mut earlier = Lane::splat(0.0);
        for (kj, cj) in k[..last].iter().zip(c) {
            earlier = earlier + kj[i] * Lane::splat(*cj);
        }
        (y[i] + earlier * h) + k[last][i] * (Lane::splat(c[last]) * h)
    })
}

/// The stages of one trial in every lane.
#[inline(always)]
pub(super) fn stages<P, S, const N: usize, const L: usize>(
    pack: &P,
    start: &LaneStart<N, L>,
    opts: &SolverOptions,
) -> LaneStages<N, L>
where
    S: OdeSystem<N>,
    P: LaneSystem<S, N, L>,
{
    let zero = [Lane::splat(0.0); N];
    let mut k = [zero; 7];
    let mut y = [zero; 6];
    let mut g = [Lane::splat(0.0); 6];
    k[0] = start.f;
    y[0] = start.y;
    for s in 1..6 {
        y[s] = advance(&start.y, start.h, &k[..s], &A[s][..s]);
        (k[s], g[s]) = pack.derivative(&y[s], start.inputs[s - 1]);
    }
    let y_new = advance(&start.y, start.h, &k[..6], &B);
    let (atol, rtol) = (Lane::splat(opts.atol), Lane::splat(opts.rtol));
    let h_over_scale: [Lane<L>; N] = std::array::from_fn(|i| {
        start.h / (atol + start.y[i].abs().max(y_new[i].abs()) * rtol)
    });
    let (f_new, g_end) = pack.derivative(&y_new, start.inputs[5]);
    k[6] = f_new;
    let weighted_error = std::array::from_fn(|i| {
        let mut e = Lane::splat(0.0);
        for (kj, ej) in k.iter().zip(E.iter()) {
            e = e + kj[i] * Lane::splat(*ej);
        }
        e * h_over_scale[i]
    });
    LaneStages {
        k,
        y,
        g,
        y_new,
        g_end,
        weighted_error,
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
) -> LaneStages<N, L>
where
    S: OdeSystem<N>,
    P: LaneSystem<S, N, L>,
{
    struct Op<'a, P, const N: usize, const L: usize> {
        pack: &'a P,
        start: &'a LaneStart<N, L>,
        opts: &'a SolverOptions,
    }
    impl<P, const N: usize, const L: usize> Op<'_, P, N, L> {
        #[inline(always)]
        fn run<S: OdeSystem<N>>(self) -> LaneStages<N, L>
        where
            P: LaneSystem<S, N, L>,
        {
            stages(self.pack, self.start, self.opts)
        }
    }
    struct Dispatch<'a, P, S, const N: usize, const L: usize>(
        Op<'a, P, N, L>,
        std::marker::PhantomData<fn(&S)>,
    );
    impl<P, S, const N: usize, const L: usize> pulp::WithSimd for Dispatch<'_, P, S, N, L>
    where
        S: OdeSystem<N>,
        P: LaneSystem<S, N, L>,
    {
        type Output = LaneStages<N, L>;
        #[inline(always)]
        fn with_simd<Simd: pulp::Simd>(self, _: Simd) -> Self::Output {
            self.0.run::<S>()
        }
    }
    arch.dispatch(Dispatch::<P, S, N, L>(
        Op { pack, start, opts },
        std::marker::PhantomData,
    ))
}
