//! Analyses of a vehicle or a run beyond the paper: ISO 2631-1 comfort, the frequency
//! response and the dyno test of an element.

pub mod clairvoyant;
pub mod comfort;
pub mod dyno;
pub mod frequency;
pub mod linear_model;
mod mr_dyno;
