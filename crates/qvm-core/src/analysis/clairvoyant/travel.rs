//! The rattle space an optimum keeps within: the travel limit as it is set (passive's peak, a
//! given limit, the end stops' gaps, or none), and the bounds it resolves to, each side its own.

use crate::error::{readable, QvmError, Result};
use crate::model::EndStops;

/// The travel an optimum keeps within at its nodes, each side on its own:
/// `-compression <= z_s - z_u <= extension`, m (`None`: that side is unlimited).
///
/// ```
/// use qvm_core::analysis::clairvoyant::TravelBounds;
/// let b = TravelBounds { compression: Some(0.03), extension: Some(0.05) };
/// assert!(b.keeps(-0.03) && b.keeps(0.05) && !b.keeps(-0.04));
/// assert_eq!(b.symmetric_limit(), None);
/// assert_eq!(TravelBounds::symmetric(0.06).symmetric_limit(), Some(0.06));
/// assert_eq!(b.describe(), "the travel limits 0.03 m in compression and 0.05 m in extension");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct TravelBounds {
    /// How far the suspension may compress (`z_s - z_u >= -compression`), m.
    pub compression: Option<f64>,
    /// How far it may extend (`z_s - z_u <= extension`), m.
    pub extension: Option<f64>,
}

impl TravelBounds {
    /// No limit on either side.
    pub const UNLIMITED: TravelBounds = TravelBounds {
        compression: None,
        extension: None,
    };

    /// `|z_s - z_u| <= limit`.
    pub fn symmetric(limit: f64) -> Self {
        TravelBounds {
            compression: Some(limit),
            extension: Some(limit),
        }
    }

    /// The end stops' free travel, each side its stop's gap (a side without a stop is free).
    pub fn of_stops(stops: &EndStops) -> Self {
        TravelBounds {
            compression: stops.bump.as_ref().map(|s| s.gap),
            extension: stops.rebound.as_ref().map(|s| s.gap),
        }
    }

    /// Whether either side is limited.
    pub fn any(&self) -> bool {
        self.compression.is_some() || self.extension.is_some()
    }

    /// The limit of a symmetric rattle space: both sides limited alike.
    pub fn symmetric_limit(&self) -> Option<f64> {
        match (self.compression, self.extension) {
            (Some(c), Some(e)) if c == e => Some(c),
            _ => None,
        }
    }

    /// Whether the travel `x` is within the bounds.
    pub fn keeps(&self, x: f64) -> bool {
        self.compression.is_none_or(|c| x >= -c) && self.extension.is_none_or(|e| x <= e)
    }

    /// The relative excess `g <= 0` of the travel `x` over the limit of the side it lies on,
    /// with `dg/dx`. On a free side it is the other side's, at most -1 there, so that `g` is
    /// continuous through `x = 0` (`None` where both sides are free).
    ///
    /// ```
    /// use qvm_core::analysis::clairvoyant::TravelBounds;
    /// let b = TravelBounds { compression: Some(0.02), extension: None };
    /// assert_eq!(b.excess(-0.03), Some((0.5, -50.0))); // half past the compression limit
    /// let (above, below) = (b.excess(1e-12).unwrap().0, b.excess(-1e-12).unwrap().0);
    /// assert!((above - below).abs() < 1e-9); // continuous through 0
    /// assert!(b.excess(0.5).unwrap().0 < -1.0); // the free side never binds
    /// assert_eq!(TravelBounds::UNLIMITED.excess(0.1), None);
    /// ```
    pub fn excess(&self, x: f64) -> Option<(f64, f64)> {
        let extension = self.extension.map(|e| (x / e - 1.0, 1.0 / e));
        let compression = self.compression.map(|c| (-x / c - 1.0, -1.0 / c));
        if x >= 0.0 {
            extension.or(compression)
        } else {
            compression.or(extension)
        }
    }

    /// The side whose limit a travel from `lowest` to `highest` passes by more than `rel` of
    /// it plus `abs`: `(side, its limit, the travel reached)`.
    pub fn passed(
        &self,
        lowest: f64,
        highest: f64,
        rel: f64,
        abs: f64,
    ) -> Option<(&'static str, f64, f64)> {
        let over =
            |limit: Option<f64>, reached: f64| limit.filter(|&l| reached > l * (1.0 + rel) + abs);
        if let Some(c) = over(self.compression, -lowest) {
            return Some(("compression", c, -lowest));
        }
        over(self.extension, highest).map(|e| ("extension", e, highest))
    }

    /// The tighter side's limit (`None`: unlimited on both).
    pub fn tightest(&self) -> Option<f64> {
        match (self.compression, self.extension) {
            (Some(c), Some(e)) => Some(c.min(e)),
            (c, e) => c.or(e),
        }
    }

    /// The limits' amounts in words: `0.06 m`, or `0.03 m in compression and 0.05 m in
    /// extension`, or one side's.
    pub fn amounts(&self) -> String {
        match (self.compression, self.extension) {
            _ if self.symmetric_limit().is_some() => {
                format!("{} m", readable(self.compression.unwrap_or(0.0)))
            }
            (Some(c), Some(e)) => format!(
                "{} m in compression and {} m in extension",
                readable(c),
                readable(e)
            ),
            (Some(c), None) => format!("{} m in compression", readable(c)),
            (None, Some(e)) => format!("{} m in extension", readable(e)),
            (None, None) => "none".into(),
        }
    }

    /// The bounds in words, as an error names them.
    pub fn describe(&self) -> String {
        match (self.compression, self.extension) {
            _ if self.symmetric_limit().is_some() => format!("the travel limit {}", self.amounts()),
            (Some(_), Some(_)) => format!("the travel limits {}", self.amounts()),
            (Some(_), None) | (None, Some(_)) => format!("the travel limit {}", self.amounts()),
            (None, None) => "no travel limit".into(),
        }
    }
}

/// The travel limit of an optimum, as it is set.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TravelLimit {
    /// The passive non-linear system's peak travel on the same road (the default), on both
    /// sides: the optimum uses no more rattle space than passive.
    PassivePeak,
    /// This limit on both sides, m.
    Given(f64),
    /// Each side its own limit: the end stops' gaps ([`TravelLimit::with_stops`]).
    Sides(TravelBounds),
    /// No limit.
    Unlimited,
}

impl TravelLimit {
    /// The limit from the settings given: a limit, none at all, or neither (passive's peak);
    /// both are refused.
    ///
    /// ```
    /// use qvm_core::analysis::clairvoyant::TravelLimit;
    /// assert_eq!(TravelLimit::given(None, false).unwrap(), TravelLimit::PassivePeak);
    /// assert_eq!(TravelLimit::given(Some(0.05), false).unwrap(), TravelLimit::Given(0.05));
    /// assert!(TravelLimit::given(Some(0.05), true).is_err());
    /// ```
    pub fn given(limit: Option<f64>, unlimited: bool) -> Result<TravelLimit> {
        match (limit, unlimited) {
            (Some(_), true) => Err(QvmError::Inconsistent {
                field: "travel_limit".into(),
                reason: "give a travel limit or no travel limit, not both".into(),
            }),
            (Some(l), false) => Ok(TravelLimit::Given(l)),
            (None, true) => Ok(TravelLimit::Unlimited),
            (None, false) => Ok(TravelLimit::PassivePeak),
        }
    }

    /// Refuses a limit that leaves no travel: a zero limit locks the suspension at the nodes,
    /// and with the force held between them that only chatters (the sampled plant's zero at -1).
    ///
    /// ```
    /// use qvm_core::analysis::clairvoyant::{TravelBounds, TravelLimit};
    /// let side = |c| TravelLimit::Sides(TravelBounds { compression: Some(c), extension: None });
    /// assert!(side(0.03).validated().is_ok());
    /// assert!(side(0.0).validated().unwrap_err().to_string().contains("travel_limit.compression"));
    /// assert!(TravelLimit::Given(-1.0).validated().is_err());
    /// ```
    pub fn validated(self) -> Result<Self> {
        match self {
            TravelLimit::Given(l) => {
                crate::error::require_positive("travel_limit", l)?;
            }
            TravelLimit::Sides(b) => {
                for (side, l) in [("compression", b.compression), ("extension", b.extension)] {
                    if let Some(l) = l {
                        crate::error::require_positive(&format!("travel_limit.{side}"), l)?;
                    }
                }
            }
            TravelLimit::PassivePeak | TravelLimit::Unlimited => {}
        }
        Ok(self)
    }

    /// The bounds this limit sets, with `passive_peak` the passive system's peak travel where
    /// the limit is passive's.
    pub fn bounds(self, passive_peak: impl FnOnce() -> Result<f64>) -> Result<TravelBounds> {
        Ok(match self {
            TravelLimit::PassivePeak => TravelBounds::symmetric(passive_peak()?),
            TravelLimit::Given(l) => TravelBounds::symmetric(l),
            TravelLimit::Sides(b) => b,
            TravelLimit::Unlimited => TravelBounds::UNLIMITED,
        })
    }

    /// The limit that gives exactly `bounds` again (to re-solve at another interval).
    pub fn of_bounds(bounds: TravelBounds) -> Self {
        match bounds.symmetric_limit() {
            Some(l) => TravelLimit::Given(l),
            None if !bounds.any() => TravelLimit::Unlimited,
            None => TravelLimit::Sides(bounds),
        }
    }

    /// The rattle space of a comparison on a suspension with `stops`: without stops this
    /// limit, on the bound and the runs alike. With them the stops are the hardware that
    /// limits the travel: the bound keeps inside each stop's gap on its own side, and the runs
    /// meet the stops themselves, unconstrained (`false`). A limit given beside the stops is
    /// refused; none at all stays none.
    ///
    /// ```
    /// use qvm_core::analysis::clairvoyant::{TravelBounds, TravelLimit};
    /// use qvm_core::model::{EndStop, EndStops};
    /// let stop = |gap| Some(EndStop { gap, k1: 2e5, k3: 0.0, damping: 0.0, table: None });
    /// let stops = EndStops { bump: stop(0.03), rebound: stop(0.05) };
    /// let sides = TravelBounds { compression: Some(0.03), extension: Some(0.05) };
    /// assert_eq!(TravelLimit::PassivePeak.with_stops(&stops).unwrap(), (TravelLimit::Sides(sides), false));
    /// assert_eq!(TravelLimit::PassivePeak.with_stops(&EndStops::default()).unwrap(), (TravelLimit::PassivePeak, true));
    /// assert!(TravelLimit::Given(0.04).with_stops(&stops).is_err());
    /// // Sides of their own come from the stops: without them the runs' limit could not follow.
    /// assert!(TravelLimit::Sides(sides).with_stops(&EndStops::default()).is_err());
    /// ```
    pub fn with_stops(self, stops: &EndStops) -> Result<(TravelLimit, bool)> {
        if !stops.any() {
            if let TravelLimit::Sides(_) = self {
                // The runs' limit is symmetric: sides of their own come from the stops.
                return Err(QvmError::Inconsistent {
                    field: "travel_limit".into(),
                    reason: "a limit per side is the end stops' gaps, and none is fitted: give a travel limit, or the stops".into(),
                });
            }
            return Ok((self, true));
        }
        for (field, stop) in EndStops::FIELDS.iter().zip([&stops.bump, &stops.rebound]) {
            if let Some(s) = stop.as_ref().filter(|s| s.gap <= 0.0) {
                return Err(QvmError::invalid(
                    &format!("{field}.gap"),
                    s.gap,
                    "leaves no free travel, which a comparison's bound keeps inside: give the stop a gap",
                ));
            }
        }
        let sides = TravelBounds::of_stops(stops);
        match self {
            TravelLimit::PassivePeak => Ok((TravelLimit::Sides(sides), false)),
            TravelLimit::Unlimited => Ok((TravelLimit::Unlimited, false)),
            TravelLimit::Given(_) | TravelLimit::Sides(_) => Err(QvmError::Inconsistent {
                field: "travel_limit".into(),
                reason: format!(
                    "is set by the end stops here: the bound keeps inside their free travel ({}) and the runs meet the stops; leave the travel limit out, or the stops",
                    sides.amounts()
                ),
            }),
        }
    }
}
