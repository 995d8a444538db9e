//! Shared flag groups and their conversion into qvm-core settings, one concern a file.

mod csv_file;
mod errors;
mod gain_box;
mod hardware;
mod law;
mod limits;
mod model;
mod number_flags;
mod parse;
mod road;
mod solver;
mod system;
mod vehicle;

pub use errors::*;
pub use gain_box::*;
pub use hardware::*;
pub use law::*;
pub use limits::*;
pub use model::*;
pub use parse::*;
pub use road::*;
pub use solver::*;
pub use system::*;
pub use vehicle::*;
