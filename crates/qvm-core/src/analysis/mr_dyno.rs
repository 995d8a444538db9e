//! An MR damper on the dyno: its internal states driven through the stroke at a fixed
//! voltage, solved as the run's own model is.

use crate::error::Result;
use crate::model::{MrDamper, MrState};
use crate::ode::{self, NoGuard, OdeSystem, SolverOptions};
use nalgebra::SVector;

/// The damper's states under the stroke `d = a sin(w t)` at the voltage `u`.
struct Stroked {
    mr: MrDamper,
    a: f64,
    w: f64,
    u: f64,
}

impl Stroked {
    fn stroke(&self, t: f64) -> (f64, f64) {
        let (s, c) = (self.w * t).sin_cos();
        (self.a * s, self.a * self.w * c)
    }
}

impl OdeSystem<3> for Stroked {
    type Mode = ();
    type Guard = NoGuard;
    const GUARDS: &'static [NoGuard] = &[];
    fn initial_mode(&self, _t: f64, _y: &SVector<f64, 3>) {}
    fn derivative(
        &self,
        t: f64,
        y: &SVector<f64, 3>,
        _m: (),
        _input: f64,
    ) -> (SVector<f64, 3>, f64) {
        let (d, v) = self.stroke(t);
        let s: MrState = [y[0], y[1], y[2]];
        (SVector::from(self.mr.rates(d, v, &s, self.u)), 0.0)
    }
}

/// The force of `mr` at voltage `u` at each of the `n + 1` times `k dt` of the stroke
/// `d = a sin(w t)`, from rest at the voltage; the solve's failure is an error.
pub(super) fn forces(
    mr: &MrDamper,
    u: f64,
    (a, w): (f64, f64),
    (n, dt): (usize, f64),
    solver: &SolverOptions,
) -> Result<Vec<f64>> {
    let system = Stroked { mr: *mr, a, w, u };
    let y0 = SVector::from(mr.at_rest(0.0, u));
    let mut out = Vec::with_capacity(n + 1);
    let problem = ode::Problem::new(0.0, n as f64 * dt, y0, dt);
    let report = ode::solve(&system, &problem, solver, &mut |t, y, _| {
        let (d, v) = system.stroke(t);
        out.push(mr.force(d, v, &[y[0], y[1], y[2]]));
        true
    })?;
    if !report.status.is_success() {
        return Err(crate::error::QvmError::Numerical {
            reason: format!(
                "the MR damper's dyno stroke did not solve: {:?} at t = {} s",
                report.status, report.t
            ),
        });
    }
    Ok(out)
}
