//! The setup of the law comparison: the plants, the limits every law is tuned under, and the
//! variable damper's range (tuned within a hardware box, or fixed). Its default is the fair
//! setup: both plants, passive's rattle space, `F_z >= 0`, and every semi-active law tuning its
//! range within `c_sh1 / 10` to `5 c_sh1`.

use crate::analysis::clairvoyant::TravelLimit;
use crate::error::{require_positive, QvmError, Result};
use crate::model::{DamperSetting, Plant};
use crate::vehicle::Vehicle;

/// The box within which the semi-active laws tune their damper range, N s/m.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HardwareBox {
    /// The least damping any setting may have (the vehicle's `LOW_FRACTION c_sh1` where
    /// not given).
    pub lower: Option<f64>,
    /// The most (`HIGH_FRACTION c_sh1` where not given).
    pub upper: Option<f64>,
}

impl HardwareBox {
    /// The box's default lower end as a fraction of the vehicle's `c_sh1`.
    pub const LOW_FRACTION: f64 = 0.1;
    /// The box's default upper end as a fraction of `c_sh1`.
    pub const HIGH_FRACTION: f64 = 5.0;

    /// The box's ends for `vehicle`; an empty or non-positive box is refused.
    ///
    /// ```
    /// use qvm_core::paper::HardwareBox;
    /// let b = HardwareBox::default().resolve(&qvm_core::Vehicle::paper()).unwrap();
    /// assert_eq!(b, (0.1 * 3482.0, 17410.0));
    /// assert!(HardwareBox { lower: Some(5e4), upper: None }.resolve(&qvm_core::Vehicle::paper()).is_err());
    /// ```
    pub fn resolve(&self, vehicle: &Vehicle) -> Result<(f64, f64)> {
        // A default edge is a share of c_sh1: without damping there is no default box.
        if (self.lower.is_none() || self.upper.is_none())
            && vehicle.csh1.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater)
        {
            return Err(QvmError::invalid(
                "csh1",
                vehicle.csh1,
                "sets the default hardware box of the semi-active range (a share of c_sh1) and must be positive; give c_box_min and c_box_max, or a positive c_sh1",
            ));
        }
        let lo = require_positive(
            "c_box_min",
            self.lower
                .unwrap_or(HardwareBox::LOW_FRACTION * vehicle.csh1),
        )?;
        let hi = require_positive(
            "c_box_max",
            self.upper
                .unwrap_or(HardwareBox::HIGH_FRACTION * vehicle.csh1),
        )?;
        let most = crate::model::DamperRange::MAX_FRACTION * vehicle.csh1;
        if hi > most {
            return Err(QvmError::invalid(
                "c_box_max",
                hi,
                &format!(
                    "must be at most {} c_sh1 of the vehicle ({} N s/m): beyond, the damper locks the suspension",
                    crate::model::DamperRange::MAX_FRACTION,
                    crate::error::readable(most)
                ),
            ));
        }
        if lo >= hi {
            return Err(QvmError::invalid(
                if self.lower.is_some() { "c_box_min" } else { "c_box_max" },
                if self.lower.is_some() { lo } else { hi },
                &format!(
                    "the box needs c_box_min < c_box_max (here {} and {} N s/m; the defaults are {} c_sh1 and {} c_sh1)",
                    crate::error::readable(lo),
                    crate::error::readable(hi),
                    HardwareBox::LOW_FRACTION,
                    HardwareBox::HIGH_FRACTION
                ),
            ));
        }
        Ok((lo, hi))
    }
}

/// How the semi-active laws' damper range is chosen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum RangeChoice {
    /// Tuned with the law's parameters, `c_min <= c_max` both within the box.
    Tuned(HardwareBox),
    /// This range for every law (the vehicle's default where an end is not given).
    Fixed(DamperSetting),
}

impl RangeChoice {
    /// The choice from the settings given: a range (`c_min`, `c_max`) fixes it, a box
    /// (`c_box_min`, `c_box_max`) bounds a tuned one, nothing tunes it within the default box;
    /// both together are refused.
    ///
    /// ```
    /// use qvm_core::paper::{HardwareBox, RangeChoice};
    /// assert_eq!(RangeChoice::given(None, None, None, None).unwrap(), RangeChoice::Tuned(HardwareBox::default()));
    /// assert!(matches!(RangeChoice::given(Some(1e3), None, None, None).unwrap(), RangeChoice::Fixed(_)));
    /// assert!(RangeChoice::given(Some(1e3), None, Some(500.0), None).is_err());
    /// ```
    pub fn given(
        c_min: Option<f64>,
        c_max: Option<f64>,
        c_box_min: Option<f64>,
        c_box_max: Option<f64>,
    ) -> Result<RangeChoice> {
        let fixed = DamperSetting::given(c_min, c_max)?;
        let tuned = HardwareBox {
            lower: c_box_min,
            upper: c_box_max,
        };
        match (fixed == DamperSetting::default(), tuned == HardwareBox::default()) {
            (true, _) => Ok(RangeChoice::Tuned(tuned)),
            (false, true) => Ok(RangeChoice::Fixed(fixed)),
            (false, false) => Err(QvmError::Inconsistent {
                field: if c_box_min.is_some() { "c_box_min" } else { "c_box_max" }.into(),
                reason: "bounds a tuned damper range, and c_min or c_max fixes it: give one or the other".into(),
            }),
        }
    }
}

/// The comparison's setup.
#[derive(Debug, Clone, PartialEq)]
pub struct ComparisonSetup {
    /// The plants each law is tuned and measured on.
    pub plants: Vec<Plant>,
    /// The rattle space (by default the passive non-linear system's peak travel on the bump).
    pub travel_limit: TravelLimit,
    /// `F_z >= 0` throughout.
    pub contact: bool,
    /// The largest device force, N.
    pub force_limit: Option<f64>,
    /// The semi-active laws' damper range.
    pub damper: RangeChoice,
    /// The interval of both optima, and of the sampled limits, s.
    pub dt: f64,
    /// The laws compared (every law of the registry where `None`).
    pub laws: Option<Vec<&'static crate::model::laws::LawInfo>>,
}

impl Default for ComparisonSetup {
    fn default() -> Self {
        ComparisonSetup {
            plants: Plant::ALL.to_vec(),
            travel_limit: TravelLimit::PassivePeak,
            contact: true,
            force_limit: None,
            damper: RangeChoice::Tuned(HardwareBox::default()),
            dt: crate::analysis::clairvoyant::Clairvoyant::DEFAULT_DT,
            laws: None,
        }
    }
}

impl ComparisonSetup {
    /// Check every field for `vehicle`; the error names it.
    pub fn validated(self, vehicle: &Vehicle) -> Result<Self> {
        if let Some(p) = self
            .plants
            .iter()
            .enumerate()
            .find_map(|(i, p)| self.plants[..i].contains(p).then_some(p))
        {
            return Err(QvmError::Inconsistent {
                field: "plant".into(),
                reason: format!("names the {p} plant twice; give each plant once"),
            });
        }
        if self.plants.is_empty() {
            return Err(QvmError::Inconsistent {
                field: "plant".into(),
                reason: "needs at least one plant: linear, non-linear".into(),
            });
        }
        if let TravelLimit::Given(l) = self.travel_limit {
            require_positive("travel_limit", l)?;
        }
        if let Some(f) = self.force_limit {
            require_positive("force_limit", f)?;
        }
        require_positive("dt", self.dt)?;
        if self.dt > 0.1 {
            return Err(QvmError::invalid(
                "dt",
                self.dt,
                "must be at most 0.1 s: the optima hold their force or damping over it, and the bump lasts 0.2 s",
            ));
        }
        match self.damper {
            RangeChoice::Tuned(b) => {
                b.resolve(vehicle)?;
            }
            RangeChoice::Fixed(d) => {
                d.range(vehicle)?;
            }
        }
        Ok(self)
    }
}
