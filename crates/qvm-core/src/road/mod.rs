//! Road inputs `z_r(t)`.
//!
//! Every road gives its height and the instants where its formula changes (breakpoints). The
//! solver lands a step exactly on each breakpoint: an adaptive solver that is not told about a
//! 0.25 s bump that starts after a flat stretch steps straight over it.

mod behind;
mod bumps;
mod cosine;
mod delayed;
mod flat;
mod input;
mod iso8608;
mod kinds;
mod lanes;
mod open;
mod profile;
mod ramp;
mod sine;
mod travel;
mod two_track;

pub use bumps::{BumpSequence, CosineBump};
pub use delayed::Delayed;
pub use flat::Flat;
pub use input::RoadInput;
pub use iso8608::{Iso8608, RoadClass, SplitMix64, N0};
pub use kinds::{
    optional, register_road, road_named, road_parameter_names, roads, BuildRoad, RoadData,
    RoadKind, RoadParameter, DOUBLE_BUMP, FLAT, ISO8608, MEASURED, ROADS, SINE,
};
pub(crate) use lanes::lane_heights;
pub use open::OpenRoad;
pub use profile::DistanceProfile;
pub use ramp::{Ramp, KIND as RAMP_KIND};
pub use sine::Sine;
pub use travel::Travel;
pub use two_track::{Coherence, RandomOrigin};

/// A vertical road input as a function of time.
///
/// ```
/// use qvm_core::road::{Road, Sine};
/// let r = Sine::paper();
/// assert!((r.height(0.25 * std::f64::consts::PI) - 0.1).abs() < 1e-15);
/// assert!(r.breakpoints(0.0, 10.0).is_empty());
/// ```
pub trait Road: Send + Sync {
    /// Road height `z_r(t)`, m.
    fn height(&self, t: f64) -> f64;
    /// Instants in the open interval `(t0, t1)` where the road's formula changes, sorted.
    fn breakpoints(&self, t0: f64, t1: f64) -> Vec<f64>;
    /// The heights at the times `ts`, into `out` (as long as `ts`). The solver asks for all the
    /// stage times of a step at once; a road made of pieces then finds the piece once.
    fn heights(&self, ts: &[f64], out: &mut [f64]) {
        for (o, &t) in out.iter_mut().zip(ts) {
            *o = self.height(t);
        }
    }
}
