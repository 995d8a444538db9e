//! Optimisation, with no knowledge of the paper: Hooke-Jeeves pattern search in a box.

mod hooke_jeeves;

pub use hooke_jeeves::{
    hooke_jeeves, Bounds, HookeJeevesOptions, Iteration, OptimResult, StopReason,
};
