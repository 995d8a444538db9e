//! The suspension's passive elements: the spring (Eq. 8 or 13), the damper (Eq. 9 or 14) and
//! the tire (Eq. 7 or 12), in the paper's linear or non-linear form.

use super::damper_band::DamperBand;
use super::hardware::{ElementTable, Hardware};
use crate::ode::Real;
use crate::vehicle::Vehicle;
use std::sync::Arc;

/// Which form of the element laws a system uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ElementForm {
    /// `k_s d`, `c_sh v`, `k_t δ` (Eq. 7-9).
    Linear,
    /// `k_s1 d + k_s2 d³`, `c_sh1 v + c_sh2 v² sign v`, `k_t1 δ + k_t2 δ² - k_t3 δ³` (Eq. 12-14).
    NonLinear,
    /// The non-linear laws' tangent at equilibrium, `k_s1 d`, `c_sh1 v`, `k_t1 δ`: the linear
    /// plant of the LQR design and of the clairvoyant bound.
    Tangent,
}

impl ElementForm {
    /// The vehicle parameters this form's element laws read (the masses aside).
    ///
    /// ```
    /// use qvm_core::model::ElementForm;
    /// assert_eq!(ElementForm::Tangent.fields(), ["csh1", "ks1", "kt1"]);
    /// ```
    pub fn fields(self) -> &'static [&'static str] {
        match self {
            ElementForm::Linear => &["csh", "ks", "kt"],
            ElementForm::NonLinear => &["csh1", "csh2", "ks1", "ks2", "kt1", "kt2", "kt3"],
            ElementForm::Tangent => &["csh1", "ks1", "kt1"],
        }
    }
}

/// The quadratic damper's force `c1 v + c2 v |v|` (Eq. 14), in one lane or several.
#[inline(always)]
pub(crate) fn quadratic_damper<T: Real>([c1, c2]: [T; 2], rel: T) -> T {
    c1 * rel + c2 * rel * rel.abs()
}

/// The coefficients the element laws of a form read: the spring's `[k_1, k_3]`, the damper's
/// `[c_1, c_2]` and the tire's `[k_1, k_2, k_3]` (the linear forms read the first of each), in
/// numbers of one lane or several ([`Real`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Coefficients<T> {
    pub(crate) spring: [T; 2],
    pub(crate) damper: [T; 2],
    pub(crate) tire: [T; 3],
}

impl ElementForm {
    /// Spring force `F_s(d)` with the coefficients `k`.
    #[inline(always)]
    pub(crate) fn spring<T: Real>(self, k: &Coefficients<T>, d: T) -> T {
        let [k1, k3] = k.spring;
        match self {
            ElementForm::NonLinear => k1 * d + k3 * d * d * d,
            ElementForm::Linear | ElementForm::Tangent => k1 * d,
        }
    }

    /// Damper force `F_sh(v)` with the coefficients `k`.
    #[inline(always)]
    pub(crate) fn damper<T: Real>(self, k: &Coefficients<T>, rel: T) -> T {
        let [c1, c2] = k.damper;
        match self {
            ElementForm::NonLinear => quadratic_damper([c1, c2], rel),
            ElementForm::Linear | ElementForm::Tangent => c1 * rel,
        }
    }

    /// Dynamic tire force `F_t(δ)` with the coefficients `k`.
    #[inline(always)]
    pub(crate) fn tire<T: Real>(self, k: &Coefficients<T>, delta: T) -> T {
        let [k1, k2, k3] = k.tire;
        match self {
            ElementForm::NonLinear => delta * (k1 + delta * (k2 - k3 * delta)),
            ElementForm::Linear | ElementForm::Tangent => k1 * delta,
        }
    }

    /// The coefficients of `v`'s laws in this form.
    fn coefficients(self, v: &Vehicle) -> Coefficients<f64> {
        match self {
            ElementForm::Linear => Coefficients {
                spring: [v.ks, 0.0],
                damper: [v.csh, 0.0],
                tire: [v.kt, 0.0, 0.0],
            },
            ElementForm::NonLinear => Coefficients {
                spring: [v.ks1, v.ks2],
                damper: [v.csh1, v.csh2],
                tire: [v.kt1, v.kt2, v.kt3],
            },
            ElementForm::Tangent => Coefficients {
                spring: [v.ks1, 0.0],
                damper: [v.csh1, 0.0],
                tire: [v.kt1, 0.0, 0.0],
            },
        }
    }
}

/// The element laws of one vehicle in one form.
///
/// ```
/// use qvm_core::model::{ElementForm, Elements};
/// let e = Elements::new(ElementForm::NonLinear, qvm_core::Vehicle::paper());
/// assert!((e.spring(0.01) - (15302.0 * 0.01 + 2728.0 * 1e-6)).abs() < 1e-12);
/// assert_eq!(Elements::new(ElementForm::Linear, qvm_core::Vehicle::paper()).tire(0.01), 2014.41);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Elements {
    form: ElementForm,
    vehicle: Vehicle,
    coefficients: Coefficients<f64>,
    /// The spring's law: the form's, or its table.
    spring_law: Law,
    /// The damper's law: the form's, or its table.
    damper_law: Law,
    /// The measured spring and damper, where their law is [`Law::Table`].
    tables: [Option<Arc<ElementTable>>; 2],
    /// The variable damper's measured band, in place of its range.
    band: Option<Arc<DamperBand>>,
}

/// One element's law, decided once: the form's polynomial or its first term, or a table. A
/// plain byte, as the form is, so that the solver's loop decides it once too.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Law {
    /// The non-linear form's polynomial.
    NonLinear,
    /// The first term alone (the linear and tangent forms).
    Linear,
    /// A measured element.
    Table,
}

impl Law {
    fn of(form: ElementForm) -> Law {
        match form {
            ElementForm::NonLinear => Law::NonLinear,
            ElementForm::Linear | ElementForm::Tangent => Law::Linear,
        }
    }
}

/// The table of a law that is one (cold and out of line: the laws' own path stays as tight).
#[cold]
#[inline(never)]
fn table_force(table: &Option<Arc<ElementTable>>, x: f64) -> f64 {
    table
        .as_deref()
        .expect("a table law keeps its table")
        .force(x)
}

impl Elements {
    /// The laws of `vehicle` in `form`.
    pub fn new(form: ElementForm, vehicle: Vehicle) -> Self {
        Elements {
            form,
            vehicle,
            coefficients: form.coefficients(&vehicle),
            spring_law: Law::of(form),
            damper_law: Law::of(form),
            tables: [None, None],
            band: None,
        }
    }

    /// With the measured elements of `hardware` in place of the form's laws; in the tangent
    /// form, their tangents at 0.
    pub fn with_hardware(mut self, hardware: &Hardware) -> Self {
        if self.form == ElementForm::Tangent {
            if let Some(t) = &hardware.spring {
                self.coefficients.spring = [t.slope(0.0), 0.0];
            }
            if let Some(t) = &hardware.damper {
                self.coefficients.damper = [t.slope(0.0), 0.0];
            }
        } else {
            if hardware.spring.is_some() {
                self.spring_law = Law::Table;
            }
            if hardware.damper.is_some() {
                self.damper_law = Law::Table;
            }
            self.tables = [hardware.spring.clone(), hardware.damper.clone()];
        }
        self.band = hardware.damper_band.clone();
        self
    }

    /// Whether a measured element replaces a law (such elements run alone, not in lanes).
    pub(crate) fn has_tables(&self) -> bool {
        self.tables.iter().any(Option::is_some) || self.band.is_some()
    }

    /// The variable damper's measured band, where fitted.
    #[inline]
    pub fn band(&self) -> Option<&DamperBand> {
        self.band.as_deref()
    }

    /// The coefficients its laws read.
    pub(crate) fn coefficients(&self) -> &Coefficients<f64> {
        &self.coefficients
    }

    /// The form.
    pub fn form(&self) -> ElementForm {
        self.form
    }

    /// Spring force `F_s(d)`, `d = z_s - z_u`.
    #[inline]
    pub fn spring(&self, d: f64) -> f64 {
        match &self.spring_law {
            Law::NonLinear => ElementForm::NonLinear.spring(&self.coefficients, d),
            Law::Linear => ElementForm::Linear.spring(&self.coefficients, d),
            Law::Table => table_force(&self.tables[0], d),
        }
    }

    /// Damper force `F_sh(v)`, `v = ż_s - ż_u`.
    #[inline]
    pub fn damper(&self, rel: f64) -> f64 {
        match &self.damper_law {
            Law::NonLinear => ElementForm::NonLinear.damper(&self.coefficients, rel),
            Law::Linear => ElementForm::Linear.damper(&self.coefficients, rel),
            Law::Table => table_force(&self.tables[1], rel),
        }
    }

    /// Dynamic tire force `F_t(δ)`, `δ = z_u - z_r`.
    #[inline]
    pub fn tire(&self, delta: f64) -> f64 {
        self.form.tire(&self.coefficients, delta)
    }

    /// `dF_t/dδ`.
    fn tire_slope(&self, delta: f64) -> f64 {
        let v = &self.vehicle;
        match self.form {
            ElementForm::Linear => v.kt,
            ElementForm::NonLinear => v.kt1 + 2.0 * v.kt2 * delta - 3.0 * v.kt3 * delta * delta,
            ElementForm::Tangent => v.kt1,
        }
    }

    /// The linear spring and tire rates `(k_s, k_t)` about equilibrium.
    pub fn linear_rates(&self) -> (f64, f64) {
        let kt = match self.form {
            ElementForm::Linear => self.vehicle.kt,
            ElementForm::NonLinear | ElementForm::Tangent => self.vehicle.kt1,
        };
        let ks = match &self.tables[0] {
            Some(t) => t.slope(0.0),
            None => self.coefficients.spring[0],
        };
        (ks, kt)
    }

    /// The damper's linear rate about `v = 0`.
    pub fn linear_damping(&self) -> f64 {
        match &self.tables[1] {
            Some(t) => t.slope(0.0),
            None => self.coefficients.damper[0],
        }
    }

    /// The tire deflection `δ0` at which the dynamic tire force equals the static load (the
    /// tire's free length), by Newton's method from the linear estimate.
    pub fn free_length_deflection(&self) -> f64 {
        let load = self.vehicle.static_tire_load();
        let mut d = load / self.linear_rates().1;
        for _ in 0..50 {
            let step = (self.tire(d) - load) / self.tire_slope(d);
            d -= step;
            if step.abs() <= 1e-15 * d.abs() {
                break;
            }
        }
        d
    }
}

impl Elements {
    /// The tire deflections `δ` between which the tire's law stiffens (`dF_t/dδ > 0`), m:
    /// beyond them the non-linear polynomial (Eq. 12) softens as the tire is deformed, which no
    /// tire does, and the run is no longer physical. `None` where the law is linear.
    ///
    /// ```
    /// use qvm_core::model::{ElementForm, Elements};
    /// let (lo, hi) = Elements::new(ElementForm::NonLinear, qvm_core::Vehicle::paper()).tire_range().unwrap();
    /// assert!((lo + 0.50259).abs() < 1e-4 && (hi - 1.74144).abs() < 1e-4);
    /// ```
    pub fn tire_range(&self) -> Option<(f64, f64)> {
        let v = &self.vehicle;
        if self.form != ElementForm::NonLinear || (v.kt2 == 0.0 && v.kt3 == 0.0) {
            return None;
        }
        if v.kt3 == 0.0 {
            // kt1 + 2 kt2 δ vanishes below, only.
            return Some((-v.kt1 / (2.0 * v.kt2), f64::INFINITY));
        }
        // The roots of kt1 + 2 kt2 δ - 3 kt3 δ².
        let root = (v.kt2 * v.kt2 + 3.0 * v.kt1 * v.kt3).sqrt();
        Some((
            (v.kt2 - root) / (3.0 * v.kt3),
            (v.kt2 + root) / (3.0 * v.kt3),
        ))
    }
}
