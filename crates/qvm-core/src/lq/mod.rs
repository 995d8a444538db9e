//! Linear-quadratic design on the linear active quarter car: the plant and the paper's cost as
//! matrices ([`plant`]), and the continuous algebraic Riccati equation ([`care`]).

pub mod care;
pub mod plant;

pub use care::solve_care;
pub use plant::{LinearPlant, LqWeights};
