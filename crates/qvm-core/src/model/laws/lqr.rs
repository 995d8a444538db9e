//! LQR: full-state feedback `D = -K x` on `x = [z_s - z_u, ż_s, z_u - z_r, ż_u]`, designed on
//! the linear active plant for the paper's cost `z̈_s² + α z̈_u²` plus travel, tire and force
//! weights ([`crate::lq`]). On a variable damper it is clipped-optimal (Butsuen 1989).

use super::{LawInfo, BOTH};
use crate::lq::{solve_care, LinearPlant, LqWeights};
use crate::model::control::{ControlLaw, LawParameter, LinearFeedback, Measured};
use nalgebra::RowVector4;

/// The LQR law with its gain.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Lqr {
    /// The weights it was designed for.
    pub weights: LqWeights,
    /// The gain `K` (`D = -K x`).
    pub gain: [f64; 4],
}

// Without a travel weight the optimum cancels the spring and lets the body drift (an
// eigenvalue at rounding level), hence the positive lower bound on q_travel.
const PARAMETERS: [LawParameter; 3] = [
    LawParameter {
        name: "q_travel",
        unit: "1/s^4",
        lower: 1.0,
        upper: 1e13,
        default: 1000.0,
        log_reference: Some(1.0),
    },
    LawParameter {
        name: "q_tire",
        unit: "1/s^4",
        lower: 0.0,
        upper: 1e13,
        default: 0.0,
        log_reference: Some(1.0),
    },
    LawParameter {
        name: "r_force",
        unit: "(m/s^2)^2/N^2",
        lower: 0.0,
        upper: 1e-2,
        default: 0.0,
        log_reference: Some(1e-8),
    },
];

pub(super) static INFO: LawInfo = LawInfo {
    name: "lqr",
    summary: "LQR on the linear plant for the paper's cost (Hrovat 1997); semi-active: clipped-optimal (Butsuen 1989)",
    systems: BOTH,
    parameters: &PARAMETERS,
    paper_device: false,
    build: |v, ctx| {
        let weights = LqWeights {
            q_travel: v[0],
            q_tire: v[1],
            r: v[2],
        }
        .validated()?;
        Ok(super::RunLaw::boxed(Lqr::design(&ctx.vehicle, ctx.alpha, weights)?))
    },
};

impl Lqr {
    /// The LQR of `vehicle`'s linear active plant for the objective weight `alpha` and the
    /// extra weights; the Riccati equation is solved from the passive damper's gain.
    pub fn design(vehicle: &crate::Vehicle, alpha: f64, weights: LqWeights) -> crate::Result<Self> {
        let p = LinearPlant::new(vehicle, alpha, weights);
        let c = vehicle.csh1;
        let k0 = RowVector4::new(0.0, c, 0.0, -c);
        // The failure is blamed on the weight farthest outside its box, in decades.
        let values = [weights.q_travel, weights.q_tire, weights.r];
        let outside = |i: usize| {
            let (q, b) = (values[i], &PARAMETERS[i]);
            let r = b.log_reference.unwrap_or(1.0);
            let u = |x: f64| (x / r).ln_1p();
            (u(q) - u(b.upper)).max(u(b.lower) - u(q)).max(0.0)
        };
        let worst = (0..3)
            .max_by(|&a, &b| outside(a).total_cmp(&outside(b)))
            .unwrap_or(0);
        let (_, k) = solve_care(&p.a, &p.b, &p.q, &p.n, p.r, &k0).map_err(|e| {
            crate::QvmError::Inconsistent {
                field: PARAMETERS[worst].name.into(),
                reason: format!(
                    "the LQR design failed for q_travel = {}, q_tire = {}, r_force = {} ({e}); weights far outside the box ({}) make the Riccati equation ill-conditioned",
                    crate::error::readable(weights.q_travel),
                    crate::error::readable(weights.q_tire),
                    crate::error::readable(weights.r),
                    PARAMETERS
                        .iter()
                        .map(|p| format!(
                            "{} {} to {}",
                            p.name,
                            crate::error::readable(p.lower),
                            crate::error::readable(p.upper)
                        ))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            }
        })?;
        Ok(Lqr {
            weights,
            gain: [k[0], k[1], k[2], k[3]],
        })
    }
}

/// `-(k_0 (z_s - z_u) + k_1 ż_s + k_2 (z_u - z_r) + k_3 ż_u)`, in one lane or several.
#[inline(always)]
fn lqr_force<T: crate::ode::Real>(k: &[T; 4], m: &crate::model::Measures<T>) -> T {
    -(k[0] * (m[0] - m[1]) + k[1] * m[2] + k[2] * (m[1] - m[4]) + k[3] * m[3])
}
crate::model::lane_law::lane_formula!(LqrFormula, lqr_force);

impl ControlLaw for Lqr {
    fn name(&self) -> &'static str {
        INFO.name
    }
    #[inline]
    fn desired_force(&self, m: &Measured) -> f64 {
        lqr_force(&self.gain, &m.measures())
    }
    fn lane_force(&self) -> Option<crate::model::LaneForce> {
        Some(crate::model::LaneForce {
            name: INFO.name,
            formula: &LqrFormula,
            coefficients: self.gain,
        })
    }
    fn force_scale(&self, m: &Measured) -> f64 {
        let k = &self.gain;
        (k[0] * (m.body_displacement - m.wheel_displacement)).abs()
            + (k[1] * m.body_velocity).abs()
            + (k[2] * (m.wheel_displacement - m.road_height)).abs()
            + (k[3] * m.wheel_velocity).abs()
    }
    fn uses_road_height(&self) -> bool {
        true
    }
    fn linear_feedback(&self) -> Option<LinearFeedback> {
        let k = &self.gain;
        Some(LinearFeedback {
            state: [-k[0], k[0] - k[2], -k[1], -k[3]],
            road: k[2],
        })
    }
    fn parameters(&self) -> &'static [LawParameter] {
        &PARAMETERS
    }
    fn values(&self) -> Vec<f64> {
        vec![self.weights.q_travel, self.weights.q_tire, self.weights.r]
    }
}
