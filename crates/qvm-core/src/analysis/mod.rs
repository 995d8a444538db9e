//! Analyses of a vehicle or a run beyond the paper: ISO 2631-1 comfort and the frequency
//! response.

pub mod clairvoyant;
pub mod comfort;
pub mod frequency;
pub mod linear_model;
