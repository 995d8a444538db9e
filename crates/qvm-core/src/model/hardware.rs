//! Measured hardware in place of the paper's element laws: a damper from its dyno's
//! force–velocity table and a spring from its force–displacement table; a variable damper from
//! two or more such tables ([`DamperBand`]); the end stops; and the MR damper.

use super::damper_band::DamperBand;
use super::end_stop::EndStops;
use super::mr_damper::MrDamper;
use super::pchip::{Pchip, PchipError};
use crate::error::{QvmError, Result};
use std::sync::Arc;

/// Which element a table describes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TableKind {
    /// The damper's force against the relative velocity `v = ż_s - ż_u` (positive in
    /// rebound, as the body and wheel part), positive as `F_sh`.
    Damper,
    /// The spring's dynamic force against the travel `d = z_s - z_u` from static
    /// equilibrium, positive as `F_s`.
    Spring,
}

impl TableKind {
    /// Both kinds, the damper's first.
    pub const ALL: [TableKind; 2] = [TableKind::Damper, TableKind::Spring];

    /// The field that names the table in every front end.
    pub fn field(self) -> &'static str {
        match self {
            TableKind::Damper => Hardware::FIELDS[0],
            TableKind::Spring => Hardware::FIELDS[1],
        }
    }

    /// The name of its abscissa's column, with its unit.
    pub fn abscissa(self) -> &'static str {
        match self {
            TableKind::Damper => "velocity_m_s",
            TableKind::Spring => "displacement_m",
        }
    }

    /// The name of its force's column.
    pub fn force(self) -> &'static str {
        "force_N"
    }

    fn quantity(self) -> &'static str {
        match self {
            TableKind::Damper => "velocity",
            TableKind::Spring => "displacement",
        }
    }
}

/// A measured element: a monotone table interpolated by a monotone cubic ([`Pchip`]) and
/// continued linearly beyond its rows. Bump (compression, `v < 0`) and rebound (`v > 0`) are the
/// table's two sides, so they may differ.
///
/// A table is refused, naming its row, where its abscissae do not increase, its force falls
/// (not monotone), or its force has the sign opposite to its abscissa (a damper that would
/// push, `F v < 0`); and where its force at 0 is not 0. Passing those, the curve is monotone
/// through the origin and so dissipative (a damper's) everywhere, its extrapolation included.
///
/// ```
/// use qvm_core::model::ElementTable;
/// let t = ElementTable::damper(&[-1.0, 0.0, 0.5, 1.0], &[-800.0, 0.0, 1200.0, 1800.0]).unwrap();
/// assert_eq!(t.force(0.5), 1200.0);
/// let push = ElementTable::damper(&[-1.0, 0.0, 1.0], &[100.0, 0.0, 100.0]).unwrap_err();
/// assert!(push.to_string().contains("damper_table.force[0]"));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct ElementTable {
    kind: TableKind,
    curve: Pchip,
}

impl ElementTable {
    /// A damper's table: force (N) against the relative velocity (m/s).
    pub fn damper(velocity: &[f64], force: &[f64]) -> Result<Self> {
        Self::new(TableKind::Damper, velocity, force)
    }

    /// A spring's table: dynamic force (N) against the travel from equilibrium (m).
    pub fn spring(displacement: &[f64], force: &[f64]) -> Result<Self> {
        Self::new(TableKind::Spring, displacement, force)
    }

    /// A table of `kind`, checked.
    pub fn new(kind: TableKind, x: &[f64], force: &[f64]) -> Result<Self> {
        let field = kind.field();
        let q = kind.quantity();
        let curve = Pchip::new(x, force).map_err(|e| match e {
            PchipError::Shape(reason) => QvmError::Inconsistent {
                field: field.into(),
                reason,
            },
            PchipError::Abscissa(k, reason) => {
                QvmError::invalid(&format!("{field}.{q}[{k}]"), x[k], reason)
            }
            PchipError::Ordinate(k) => {
                QvmError::invalid(&format!("{field}.force[{k}]"), force[k], "must be finite")
            }
        })?;
        for k in 0..x.len() {
            if k > 0 && force[k] < force[k - 1] {
                return Err(QvmError::invalid(
                    &format!("{field}.force[{k}]"),
                    force[k],
                    &format!(
                        "is less than the previous row's {} N: the force must not fall as the {q} rises (a monotone table)",
                        crate::error::readable(force[k - 1])
                    ),
                ));
            }
            if force[k] * x[k] < 0.0 {
                return Err(QvmError::invalid(
                    &format!("{field}.force[{k}]"),
                    force[k],
                    &format!(
                        "has the sign opposite to its {q} {}: the element would push (F {} < 0); give the force with the sign of the {q}",
                        crate::error::readable(x[k]),
                        if kind == TableKind::Damper { "v" } else { "d" }
                    ),
                ));
            }
        }
        let at_zero = curve.value(0.0);
        if at_zero != 0.0 {
            return Err(QvmError::Inconsistent {
                field: field.into(),
                reason: format!(
                    "gives {} N at {q} 0, where the force must be 0; add the row {q} 0, force 0",
                    crate::error::readable(at_zero)
                ),
            });
        }
        Ok(ElementTable { kind, curve })
    }

    /// The element it describes.
    pub fn kind(&self) -> TableKind {
        self.kind
    }

    /// The force at `x` (velocity or travel), N.
    #[inline]
    pub fn force(&self, x: f64) -> f64 {
        self.curve.value(x)
    }

    /// The force's slope at `x`: the element's tangent rate there.
    pub fn slope(&self, x: f64) -> f64 {
        self.curve.slope(x)
    }

    /// The rows: abscissae and forces.
    pub fn rows(&self) -> (&[f64], &[f64]) {
        (self.curve.x(), self.curve.y())
    }
}

/// The measured elements fitted in place of the paper's laws (none by default): each replaces
/// its element's law in the run's every form, and its tangent at 0 is the linear plant's rate
/// (a variable damper's band stays the device there); and the end stops, in parallel with the
/// spring (none by default).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Hardware {
    /// The damper's force–velocity table.
    pub damper: Option<Arc<ElementTable>>,
    /// The spring's force–displacement table.
    pub spring: Option<Arc<ElementTable>>,
    /// The bump and rebound stops.
    pub stops: EndStops,
    /// An MR damper in place of the damper or the variable damper.
    pub mr_damper: Option<MrDamper>,
    /// The variable damper's band from its tables, in place of its range `c_min`, `c_max`.
    pub damper_band: Option<Arc<DamperBand>>,
}

impl Hardware {
    /// The fields of every piece of hardware, as every front end names them (a vehicle file's
    /// sections): the tables', then the stops'.
    pub const FIELDS: [&'static str; 6] = [
        "damper_table",
        "spring_table",
        EndStops::FIELDS[0],
        EndStops::FIELDS[1],
        DamperBand::FIELD,
        MrDamper::FIELD,
    ];

    /// Refuses what a linearisation about equilibrium cannot hold: the stops, and an MR
    /// damper (hysteretic, its command clipped).
    pub fn refuse_in_linearisation(&self) -> Result<()> {
        self.stops.refuse_in_linearisation()?;
        self.refuse_band_in_linearisation()?;
        if self.mr_damper.is_some() {
            return Err(QvmError::Inconsistent {
                field: "mr_damper".into(),
                reason: "is hysteretic and its command is clipped to its range, which no linear model holds; leave it out of the linearisation".into(),
            });
        }
        Ok(())
    }

    /// Refuses a variable damper's band in a linearisation (its ends are not linear).
    fn refuse_band_in_linearisation(&self) -> Result<()> {
        if self.damper_band.is_some() {
            return Err(QvmError::Inconsistent {
                field: DamperBand::FIELD.into(),
                reason: "bound a variable damper's force by measured curves, which no linear model holds; leave them out of the linearisation".into(),
            });
        }
        Ok(())
    }

    /// Refuses an MR damper on a vehicle of more than one corner (`model`).
    pub fn refuse_mr_damper_on(&self, model: &str) -> Result<()> {
        if self.mr_damper.is_some() {
            return Err(QvmError::Inconsistent {
                field: "mr_damper".into(),
                reason: format!("runs on the quarter car; the {model}'s corners do not take it"),
            });
        }
        Ok(())
    }

    /// Each table is of its own element, each stop checked.
    pub fn validated(self) -> Result<Self> {
        self.stops.clone().validated()?;
        if let Some(mr) = self.mr_damper {
            mr.validated()?;
        }
        for (t, kind) in [
            (&self.damper, TableKind::Damper),
            (&self.spring, TableKind::Spring),
        ] {
            if let Some(t) = t {
                if t.kind() != kind {
                    return Err(QvmError::Inconsistent {
                        field: kind.field().into(),
                        reason: format!(
                            "holds force against {}; it takes force against {}",
                            t.kind().quantity(),
                            kind.quantity()
                        ),
                    });
                }
            }
        }
        Ok(self)
    }
}
