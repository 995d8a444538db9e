//! Optimisation, with no knowledge of the paper: Hooke-Jeeves pattern search in a box, and
//! projected L-BFGS for many variables with exact gradients.

mod hooke_jeeves;
mod projected_lbfgs;

pub use hooke_jeeves::{
    hooke_jeeves, Bounds, HookeJeevesOptions, Iteration, OptimResult, StopReason,
};
pub use projected_lbfgs::{projected_lbfgs, LbfgsOptions, LbfgsResult};
