//! Vehicle parameters: Table 1 of the paper.

use crate::error::{require_physical, QvmError, Result};

/// Standard gravity used for the static tire load and the objective, m/s^2.
pub const G: f64 = 9.81;

/// Quarter-vehicle parameters (Table 1 of the paper).
///
/// The linear set (`csh`, `ks`, `kt`) drives the passive linear model (Eq. 10); the non-linear
/// set (`csh1`, `csh2`, `ks1`, `ks2`, `kt1`, `kt2`, `kt3`) drives the other three (Eq. 12-14).
/// Field names are the paper's symbols and the keys of a `--vehicle` TOML file.
///
/// ```
/// use qvm_core::Vehicle;
/// let v = Vehicle::default();
/// assert_eq!(v.ms, 295.0);
/// assert!(v.validated().is_ok());
/// let mut bad = Vehicle::default();
/// bad.ms = -1.0;
/// assert!(bad.validated().unwrap_err().to_string().contains("ms"));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Vehicle {
    /// Sprung (body) mass `m_s`, kg.
    pub ms: f64,
    /// Unsprung (wheel) mass `m_u`, kg.
    pub mu: f64,
    /// Linear damping coefficient `c_sh` (Eq. 9), N s/m.
    pub csh: f64,
    /// Linear part of the non-linear damper `c_sh1` (Eq. 14), N s/m.
    pub csh1: f64,
    /// Quadratic part of the non-linear damper `c_sh2` (Eq. 14), N s^2/m^2.
    pub csh2: f64,
    /// Linear spring stiffness `k_s` (Eq. 8), N/m.
    pub ks: f64,
    /// Linear part of the non-linear spring `k_s1` (Eq. 13), N/m.
    pub ks1: f64,
    /// Cubic part of the non-linear spring `k_s2` (Eq. 13), N/m^3 (the paper prints N/m^2).
    pub ks2: f64,
    /// Linear tire stiffness `k_t` (Eq. 7), N/m.
    pub kt: f64,
    /// Linear part of the non-linear tire `k_t1` (Eq. 12), N/m.
    pub kt1: f64,
    /// Quadratic part of the non-linear tire `k_t2` (Eq. 12), N/m^2.
    pub kt2: f64,
    /// Cubic part of the non-linear tire `k_t3` (Eq. 12), N/m^3 (enters with a minus sign).
    pub kt3: f64,
}

impl Default for Vehicle {
    fn default() -> Self {
        Self::paper()
    }
}

/// What a field must satisfy.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Rule {
    Positive,
    NonNegative,
}

/// A parameter's place in [`Vehicle`].
type Slot = fn(&mut Vehicle) -> &mut f64;

/// Each parameter: name, rule, place and unit.
const FIELDS: [(&str, Rule, Slot, &str); 12] = [
    ("ms", Rule::Positive, |v| &mut v.ms, "kg"),
    ("mu", Rule::Positive, |v| &mut v.mu, "kg"),
    ("csh", Rule::NonNegative, |v| &mut v.csh, "N s/m"),
    ("csh1", Rule::NonNegative, |v| &mut v.csh1, "N s/m"),
    ("csh2", Rule::NonNegative, |v| &mut v.csh2, "N s²/m²"),
    ("ks", Rule::Positive, |v| &mut v.ks, "N/m"),
    ("ks1", Rule::Positive, |v| &mut v.ks1, "N/m"),
    ("ks2", Rule::NonNegative, |v| &mut v.ks2, "N/m³"),
    ("kt", Rule::Positive, |v| &mut v.kt, "N/m"),
    ("kt1", Rule::Positive, |v| &mut v.kt1, "N/m"),
    ("kt2", Rule::NonNegative, |v| &mut v.kt2, "N/m²"),
    ("kt3", Rule::NonNegative, |v| &mut v.kt3, "N/m³"),
];

impl Vehicle {
    /// The terrain vehicle of the paper's Table 1.
    ///
    /// ```
    /// let v = qvm_core::Vehicle::paper();
    /// assert_eq!((v.mu, v.kt1), (39.0, 60063.0));
    /// ```
    pub fn paper() -> Self {
        Vehicle {
            ms: 295.0,
            mu: 39.0,
            csh: 5230.0,
            csh1: 3482.0,
            csh2: 580.0,
            ks: 55227.0,
            ks1: 15302.0,
            ks2: 2728.0,
            kt: 201441.0,
            kt1: 60063.0,
            kt2: 42509.0,
            kt3: 22875.0,
        }
    }

    /// The names of all twelve parameters, in Table 1 order.
    ///
    /// ```
    /// assert_eq!(qvm_core::Vehicle::field_names().len(), 12);
    /// ```
    pub fn field_names() -> [&'static str; 12] {
        FIELDS.map(|(name, _, _, _)| name)
    }

    /// The unit of the parameter called `name`, or `None` for an unknown name.
    ///
    /// ```
    /// assert_eq!(qvm_core::Vehicle::unit("ks2"), Some("N/m³"));
    /// ```
    pub fn unit(name: &str) -> Option<&'static str> {
        FIELDS.iter().find(|(n, ..)| *n == name).map(|f| f.3)
    }

    fn slot(&mut self, name: &str) -> Option<&mut f64> {
        let (_, _, slot, _) = FIELDS.iter().find(|(n, _, _, _)| *n == name)?;
        Some(slot(self))
    }

    /// The value of the parameter called `name`, or `None` for an unknown name.
    ///
    /// ```
    /// assert_eq!(qvm_core::Vehicle::paper().get("ks1"), Some(15302.0));
    /// ```
    pub fn get(&self, name: &str) -> Option<f64> {
        let mut copy = *self;
        copy.slot(name).map(|v| *v)
    }

    /// Set the parameter called `name`, checking the name and the value.
    ///
    /// ```
    /// let mut v = qvm_core::Vehicle::paper();
    /// v.set("ms", 300.0).unwrap();
    /// assert_eq!(v.ms, 300.0);
    /// assert!(v.set("mass", 1.0).is_err());
    /// assert!(v.set("kt", 0.0).is_err());
    /// ```
    pub fn set(&mut self, name: &str, value: f64) -> Result<()> {
        let (_, rule, slot, _) =
            FIELDS
                .iter()
                .find(|(n, _, _, _)| *n == name)
                .ok_or_else(|| QvmError::UnknownName {
                    kind: "vehicle parameter".into(),
                    name: name.into(),
                    expected: Self::field_names().join(", "),
                })?;
        *slot(self) = check(name, *rule, value)?;
        Ok(())
    }

    /// Check every field: masses and linear stiffnesses (`ks`, `ks1`, `kt`, `kt1`) strictly
    /// positive, everything else finite and non-negative.
    ///
    /// ```
    /// let mut v = qvm_core::Vehicle::paper();
    /// v.csh2 = f64::NAN;
    /// assert!(v.validated().is_err());
    /// ```
    pub fn validated(self) -> Result<Self> {
        let mut copy = self;
        for (name, rule, slot, _) in FIELDS {
            check(name, rule, *slot(&mut copy))?;
        }
        Ok(self)
    }

    /// Total mass `m_s + m_u`, kg.
    ///
    /// ```
    /// assert_eq!(qvm_core::Vehicle::paper().total_mass(), 334.0);
    /// ```
    pub fn total_mass(&self) -> f64 {
        self.ms + self.mu
    }

    /// Static tire load `F_sta = g (m_s + m_u)` (Eq. 26), N.
    ///
    /// ```
    /// assert!((qvm_core::Vehicle::paper().static_tire_load() - 3276.54).abs() < 1e-9);
    /// ```
    pub fn static_tire_load(&self) -> f64 {
        G * self.total_mass()
    }
}

fn check(name: &str, rule: Rule, value: f64) -> Result<f64> {
    require_physical(name, value, rule == Rule::Positive)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_name_sets_its_own_field() {
        let mut v = Vehicle::paper();
        for (i, name) in Vehicle::field_names().into_iter().enumerate() {
            v.set(name, 1.0 + i as f64).unwrap();
            assert_eq!(v.get(name), Some(1.0 + i as f64));
        }
        let expected = Vehicle {
            ms: 1.0,
            mu: 2.0,
            csh: 3.0,
            csh1: 4.0,
            csh2: 5.0,
            ks: 6.0,
            ks1: 7.0,
            ks2: 8.0,
            kt: 9.0,
            kt1: 10.0,
            kt2: 11.0,
            kt3: 12.0,
        };
        assert_eq!(v, expected);
        assert_eq!(v.validated(), Ok(expected));
        assert!(v.get("mass").is_none());
    }
}
