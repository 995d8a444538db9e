//! The roads of kinds the core's own front ends do not spell out: any type that implements
//! [`OpenRoad`] runs as a [`RoadInput`] (`RoadInput::open`), with no arm of its own anywhere.

use super::kinds::RoadKind;
use super::{Road, RoadInput};
use crate::error::Result;

/// A road of a registered kind beyond the built-in ones: its kind and values (for its
/// description and to build it again), and how a wheel behind reads it.
pub trait OpenRoad: Road + std::fmt::Debug {
    /// Its registry entry.
    fn kind(&self) -> &'static RoadKind;
    /// Its parameter values, in the order of its kind's parameters.
    fn values(&self) -> Vec<f64>;
    /// This road as read by a wheel `distance` metres behind, at `speed` (m/s) where given.
    fn behind(&self, distance: f64, speed: Option<f64>) -> Result<RoadInput>;
    /// The time it takes to drive, when it has an end, s.
    fn duration(&self) -> Option<f64> {
        None
    }
    /// When its last bump ends, for a road of bumps, s.
    fn last_bump_end(&self) -> Option<f64> {
        None
    }
}

impl RoadInput {
    /// `road` as a road input.
    pub fn open(road: impl OpenRoad + 'static) -> Self {
        RoadInput::Open(std::sync::Arc::new(road))
    }
}
