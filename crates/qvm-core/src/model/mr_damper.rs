//! The magnetorheological (MR) damper: Spencer, Dyke, Sain and Carlson's modified Bouc–Wen
//! model (J. Eng. Mech. 123(3), 1997) and an algebraic tanh model, each with its command
//! voltage behind a first-order filter; the tanh model's inverse gives a law's command.
//!
//! Conventions as the paper's damper: the stroke is the travel `d = z_s - z_u`, its velocity
//! `v`, and the force `F` is positive resisting rebound (as `F_sh`); the body receives `-F`.
//! Forces are dynamic (from static equilibrium): the accumulator's preload `k1 x0` of the
//! Bouc–Wen model is carried by the static deflection, its stiffness `k1` stays.

use crate::error::{require_non_negative, require_positive, QvmError, Result};

/// The internal state of an MR damper: the filtered voltage `u`, the Bouc–Wen hysteretic
/// variable `z` (m) and the internal displacement `y` of its series dashpot (m). The tanh
/// model reads `u` alone.
pub type MrState = [f64; 3];

/// Spencer et al.'s modified Bouc–Wen model with voltage-dependent `α`, `c0`, `c1`, SI units:
///
/// ```text
/// F  = c1 ẏ + k1 d
/// ż  = -γ |v - ẏ| z |z|^(n-1) - β (v - ẏ) |z|^n + A (v - ẏ)
/// ẏ  = (α z + c0 v + k0 (d - y)) / (c0 + c1)
/// α = α_a + α_b u,  c0 = c0_a + c0_b u,  c1 = c1_a + c1_b u
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BoucWen {
    /// `α_a`, N/m, and `α_b`, N/(m V).
    pub alpha: [f64; 2],
    /// `c0_a`, N s/m, and `c0_b`, N s/(m V): the viscous damping at large velocity.
    pub c0: [f64; 2],
    /// `c1_a`, N s/m, and `c1_b`, N s/(m V): the dashpot of the roll-off at low velocity.
    pub c1: [f64; 2],
    /// `k0`, N/m: the stiffness at large velocity.
    pub k0: f64,
    /// `k1`, N/m: the accumulator's stiffness.
    pub k1: f64,
    /// `γ`, 1/m².
    pub gamma: f64,
    /// `β`, 1/m².
    pub beta: f64,
    /// `A`.
    pub a: f64,
    /// The exponent `n` (the published fit has 2).
    pub n: f64,
}

impl BoucWen {
    /// Table 1 of Spencer et al. (1997), converted from N, cm to SI: the prototype damper of
    /// the Lord Corporation, up to about 1.5 kN, commanded from 0 to 2.25 V.
    pub const SPENCER_1997: BoucWen = BoucWen {
        alpha: [14_000.0, 69_500.0],
        c0: [2_100.0, 350.0],
        c1: [28_300.0, 295.0],
        k0: 4_690.0,
        k1: 500.0,
        gamma: 3.63e6,
        beta: 3.63e6,
        a: 301.0,
        n: 2.0,
    };

    /// The largest `|z|`, `(A / (γ + β))^(1/n)`, m: where the hysteretic force saturates.
    pub fn z_max(&self) -> f64 {
        (self.a / (self.gamma + self.beta)).powf(1.0 / self.n)
    }

    /// `(α, c0, c1)` at voltage `u`.
    #[inline(always)]
    fn coefficients(&self, u: f64) -> (f64, f64, f64) {
        (
            self.alpha[0] + self.alpha[1] * u,
            self.c0[0] + self.c0[1] * u,
            self.c1[0] + self.c1[1] * u,
        )
    }

    /// `ẏ` at `(d, v)` with the state `s`.
    #[inline(always)]
    fn internal_velocity(&self, d: f64, v: f64, s: &MrState) -> f64 {
        let (alpha, c0, c1) = self.coefficients(s[0]);
        (alpha * s[1] + c0 * v + self.k0 * (d - s[2])) / (c0 + c1)
    }

    /// `|z|^n` and `z |z|^(n-1)`, exactly for the published `n = 2`.
    #[inline(always)]
    fn powers(&self, z: f64) -> (f64, f64) {
        if self.n == 2.0 {
            (z * z, z * z.abs())
        } else {
            let p = z.abs().powf(self.n);
            (p, if z == 0.0 { 0.0 } else { p / z.abs() * z })
        }
    }
}

/// An algebraic MR model, the tanh form of the Bingham plastic (Kwok et al., Sensors and
/// Actuators A 132, 2006, without the displacement term of their hysteresis):
///
/// ```text
/// F = (c_a + c_b u) v + (f_a + f_b u) tanh(v / v0) + k d
/// ```
///
/// Its force is affine in the voltage, so its inverse is exact: the command a law asks for.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TanhModel {
    /// `c_a`, N s/m, and `c_b`, N s/(m V): the post-yield viscous damping.
    pub damping: [f64; 2],
    /// `f_a`, N, and `f_b`, N/V: the yield force.
    pub yield_force: [f64; 2],
    /// `v0`, m/s: the velocity over which the yield force develops.
    pub v0: f64,
    /// `k`, N/m.
    pub stiffness: f64,
}

impl TanhModel {
    /// The tanh model of a Bouc–Wen damper at large velocity: its viscous `c0`, its yield
    /// force `α z_max`, its `k1`, and `v0` fitted to its loops (docs/hardware.md).
    pub fn of_bouc_wen(bw: &BoucWen) -> TanhModel {
        let z = bw.z_max();
        TanhModel {
            damping: bw.c0,
            yield_force: [bw.alpha[0] * z, bw.alpha[1] * z],
            v0: Self::V0_OF_SPENCER_1997,
            stiffness: bw.k1,
        }
    }

    /// `v0` least-squares fitted to [`BoucWen::SPENCER_1997`]'s loops of the default dyno
    /// stroke at 0 and 2.25 V (`benchmarks/mr_fit.py`), m/s.
    pub const V0_OF_SPENCER_1997: f64 = 0.0387;

    /// `F = F0 + u F1` at `(d, v)`: the parts `(F0, F1)`.
    #[inline(always)]
    fn parts(&self, d: f64, v: f64) -> (f64, f64) {
        let th = (v / self.v0).tanh();
        (
            self.damping[0] * v + self.yield_force[0] * th + self.stiffness * d,
            self.damping[1] * v + self.yield_force[1] * th,
        )
    }

    /// The force at `(d, v)` and voltage `u`, N.
    #[inline(always)]
    pub fn force(&self, d: f64, v: f64, u: f64) -> f64 {
        let (f0, f1) = self.parts(d, v);
        f0 + u * f1
    }

    /// The voltage in `[0, u_max]` whose force is nearest `wanted` at `(d, v)`: the exact
    /// inverse clipped to the range (0 at `v = 0`, where the voltage changes nothing).
    #[inline(always)]
    pub fn command(&self, wanted: f64, d: f64, v: f64, u_max: f64) -> f64 {
        let (f0, f1) = self.parts(d, v);
        if f1 == 0.0 {
            return 0.0;
        }
        ((wanted - f0) / f1).max(0.0).min(u_max)
    }
}

/// Which model gives the damper's force.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum MrModel {
    /// The modified Bouc–Wen model, hysteretic (two internal states).
    BoucWen(BoucWen),
    /// The algebraic tanh model (no internal state but the voltage's).
    Tanh(TanhModel),
}

impl MrModel {
    /// The models by name, with the published parameters.
    pub const NAMES: [&'static str; 2] = ["bouc-wen", "tanh"];

    /// The model called `name`: Spencer et al.'s damper, or its tanh form.
    pub fn named(name: &str) -> Result<MrModel> {
        match name.replace('_', "-").as_str() {
            "bouc-wen" => Ok(MrModel::BoucWen(BoucWen::SPENCER_1997)),
            "tanh" => Ok(MrModel::Tanh(TanhModel::of_bouc_wen(
                &BoucWen::SPENCER_1997,
            ))),
            _ => Err(QvmError::UnknownName {
                kind: "MR damper model".into(),
                name: name.into(),
                expected: Self::NAMES.join(", "),
            }),
        }
    }

    /// Its name.
    pub fn name(&self) -> &'static str {
        match self {
            MrModel::BoucWen(_) => Self::NAMES[0],
            MrModel::Tanh(_) => Self::NAMES[1],
        }
    }
}

/// An MR damper: its model, the command's range and its first-order filter
/// `u̇ = η (u_cmd - u)`, and the inverse model that turns a law's force into a command.
///
/// ```
/// use qvm_core::model::MrDamper;
/// let mr = MrDamper::named("bouc-wen").unwrap();
/// // At rest the damper carries no force, and a wanted force gives a command in range.
/// assert_eq!(mr.force(0.0, 0.0, &[0.0; 3]), 0.0);
/// assert_eq!(mr.command(1e5, 0.0, 0.3), mr.max_voltage);
/// assert_eq!(mr.command(-1e5, 0.0, 0.3), 0.0); // it cannot push
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MrDamper {
    /// The model of the force.
    pub model: MrModel,
    /// The model a law's command is found with: the tanh form of the damper.
    pub inverse: TanhModel,
    /// The largest command, V.
    pub max_voltage: f64,
    /// The filter's rate `η`, 1/s (Spencer et al.'s 190 1/s: a 5.3 ms time constant).
    pub lag_rate: f64,
    /// The fixed voltage of a passive run where given, V ([`MrDamper::VOLTAGE`] where not; a
    /// law commands it otherwise).
    pub voltage: Option<f64>,
}

impl MrDamper {
    /// The field that names the damper in every front end (a vehicle file's section).
    pub const FIELD: &'static str = "mr_damper";
    /// The field of its fixed voltage.
    pub const VOLTAGE_FIELD: &'static str = "mr_voltage";
    /// The published command range's top, V.
    pub const MAX_VOLTAGE: f64 = 2.25;
    /// The published filter rate, 1/s.
    pub const LAG_RATE: f64 = 190.0;
    /// The voltage of a passive run when none is given, V: the damper unpowered.
    pub const VOLTAGE: f64 = 0.0;

    /// The damper of model `name` with the published range and filter.
    pub fn named(name: &str) -> Result<MrDamper> {
        Ok(MrDamper {
            model: MrModel::named(name)?,
            inverse: TanhModel::of_bouc_wen(&BoucWen::SPENCER_1997),
            max_voltage: Self::MAX_VOLTAGE,
            lag_rate: Self::LAG_RATE,
            voltage: None,
        })
    }

    /// Check the range, the filter and the fixed voltage; the error names the field.
    pub fn validated(self) -> Result<Self> {
        let field = |f: &str| format!("mr_damper.{f}");
        require_positive(&field("max_voltage"), self.max_voltage)?;
        require_positive(&field("lag_rate"), self.lag_rate)?;
        let voltage = self.fixed_voltage();
        // The fixed voltage is a front end's own input (`mr_voltage`).
        require_non_negative("mr_voltage", voltage)?;
        if voltage > self.max_voltage {
            return Err(QvmError::invalid(
                "mr_voltage",
                voltage,
                &format!(
                    "must not exceed max_voltage = {} V",
                    crate::error::readable(self.max_voltage)
                ),
            ));
        }
        Ok(self)
    }

    /// The voltage of a passive run, V.
    pub fn fixed_voltage(&self) -> f64 {
        self.voltage.unwrap_or(Self::VOLTAGE)
    }

    /// The state at rest at travel `d` with the voltage `u`.
    pub fn at_rest(&self, d: f64, u: f64) -> MrState {
        [u, 0.0, d]
    }

    /// The force at `(d, v)` in state `s`, N (positive resisting rebound).
    #[inline]
    pub fn force(&self, d: f64, v: f64, s: &MrState) -> f64 {
        match &self.model {
            MrModel::BoucWen(bw) => {
                let (_, _, c1) = bw.coefficients(s[0]);
                c1 * bw.internal_velocity(d, v, s) + bw.k1 * d
            }
            MrModel::Tanh(m) => m.force(d, v, s[0]),
        }
    }

    /// The state's rates at `(d, v)` with the command `u_cmd`.
    #[inline]
    pub fn rates(&self, d: f64, v: f64, s: &MrState, u_cmd: f64) -> MrState {
        let du = self.lag_rate * (u_cmd - s[0]);
        match &self.model {
            MrModel::BoucWen(bw) => {
                let dy = bw.internal_velocity(d, v, s);
                let slip = v - dy;
                let (zn, zn1) = bw.powers(s[1]);
                let dz = -bw.gamma * slip.abs() * zn1 - bw.beta * slip * zn + bw.a * slip;
                [du, dz, dy]
            }
            MrModel::Tanh(_) => [du, 0.0, 0.0],
        }
    }

    /// The command in `[0, max_voltage]` for the force `wanted` (positive resisting rebound),
    /// by the inverse model.
    #[inline]
    pub fn command(&self, wanted: f64, d: f64, v: f64) -> f64 {
        self.inverse.command(wanted, d, v, self.max_voltage)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_tanh_inverse_gives_the_wanted_force_inside_the_range() {
        let m = TanhModel::of_bouc_wen(&BoucWen::SPENCER_1997);
        for &(d, v) in &[(0.01, 0.3), (-0.02, -0.1), (0.0, 0.05)] {
            for u in [0.3, 1.0, 2.0] {
                let f = m.force(d, v, u);
                let back = m.command(f, d, v, 2.25);
                assert!((back - u).abs() < 1e-12, "{d} {v} {u}: {back}");
            }
            // Beyond the range: the nearest end.
            assert_eq!(m.command(m.force(d, v, 3.0), d, v, 2.25), 2.25);
        }
    }

    #[test]
    fn the_bouc_wen_hysteresis_saturates_at_z_max() {
        // Constant slip: ż = A s - (γ + β) s z^2 for z, s > 0, so z → z_max.
        let bw = BoucWen::SPENCER_1997;
        let (zn, zn1) = bw.powers(bw.z_max());
        let slip = 0.1;
        let dz = -bw.gamma * slip * zn1 - bw.beta * slip * zn + bw.a * slip;
        assert!(dz.abs() < 1e-9 * bw.a * slip, "{dz}");
        assert!((bw.z_max() - (301.0f64 / 7.26e6).sqrt()).abs() < 1e-15);
    }

    #[test]
    fn refusals_name_the_field() {
        let mr = MrDamper::named("tanh").unwrap();
        let e = MrDamper {
            voltage: Some(3.0),
            ..mr
        }
        .validated()
        .unwrap_err();
        assert!(e.to_string().contains("mr_voltage"), "{e}");
        let e = MrDamper {
            lag_rate: 0.0,
            ..mr
        }
        .validated()
        .unwrap_err();
        assert!(e.to_string().contains("mr_damper.lag_rate"), "{e}");
        assert!(MrDamper::named("bingham").is_err());
    }
}
