//! A vehicle model's linearisation about equilibrium, `ẋ = A x + Σ_k B_k z_r,k`, with one road
//! input per wheel (each a distance behind the front) and its named outputs, and the frequency
//! response and modes of any such model.

use crate::error::{require_positive, QvmError, Result};
use nalgebra::{Complex, DMatrix, DVector};
use std::f64::consts::PI;

/// A named output `y = (jω)^order (c x + Σ_k d_k z_r,k)` of a [`LinearModel`].
#[derive(Debug, Clone, PartialEq)]
pub struct LinearOutput {
    /// The output's name (`body_acceleration`; a corner's carries its prefix, `front_`).
    pub name: String,
    /// The gain's unit as a column suffix (`_1_s2`, `_N_m`; empty for m/m).
    pub gain_unit: &'static str,
    /// `c`, one weight per state.
    pub state: DVector<f64>,
    /// `d`, one weight per road input.
    pub road: DVector<f64>,
    /// The time derivatives taken of `c x + d z_r` (2 for an acceleration from positions).
    pub order: u32,
}

impl LinearOutput {
    /// The output `c x + d z_r` with `c` weighting the given states, and no road term.
    pub fn of_states(
        name: impl Into<String>,
        gain_unit: &'static str,
        n: usize,
        roads: usize,
        weights: &[(usize, f64)],
        order: u32,
    ) -> LinearOutput {
        let mut state = DVector::zeros(n);
        for &(i, w) in weights {
            state[i] += w;
        }
        LinearOutput {
            name: name.into(),
            gain_unit,
            state,
            road: DVector::zeros(roads),
            order,
        }
    }

    /// This output with `w` times the road input `k` added.
    pub fn with_road(mut self, k: usize, w: f64) -> LinearOutput {
        self.road[k] += w;
        self
    }
}

/// The linearisation of a vehicle model and what it reports.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearModel {
    /// `A`, n x n.
    pub a: DMatrix<f64>,
    /// `B`, n x (road inputs): column `k` is wheel `k`'s road height, front first.
    pub road: DMatrix<f64>,
    /// How far behind the first wheel each wheel meets the road, m (0 for the first).
    pub behind: Vec<f64>,
    /// n x (corners): column `i` is a force pair at corner `i`, up on the body and down on
    /// the wheel, N (an actuator's force there).
    pub force: DMatrix<f64>,
    /// Each corner's static tire load `g (m_s,i + m_u,i)`, N.
    pub static_loads: Vec<f64>,
    /// The outputs, in column order.
    pub outputs: Vec<LinearOutput>,
    /// The names of the modes, lowest frequency first (`body bounce`, `wheel hop`).
    pub mode_names: Vec<String>,
    /// The tunable parameters' names and values, to name in a message.
    pub parameters: Vec<(String, f64)>,
    /// The corners' names, the prefixes of their outputs and parameters (none for one corner).
    pub corners: Vec<&'static str>,
}

/// One frequency of a response: each output's complex gain from the first wheel's road.
#[derive(Debug, Clone, PartialEq)]
pub struct ResponseRow {
    /// Frequency, Hz.
    pub f: f64,
    /// The gains, in the model's output order.
    pub gains: Vec<Complex<f64>>,
}

/// A vibration mode from the eigenvalues of `A`.
#[derive(Debug, Clone, PartialEq)]
pub struct ModeShape {
    /// The mode's name.
    pub name: String,
    /// Undamped natural frequency `|λ| / 2π`, Hz.
    pub natural_frequency: f64,
    /// Damping ratio `-Re λ / |λ|`.
    pub damping_ratio: f64,
}

impl LinearModel {
    /// The output `name` of `corner` (its prefix; a model of one corner has none), or an
    /// error naming it.
    pub fn corner_output(&self, corner: usize, name: &str) -> Result<&LinearOutput> {
        let full = match self.corners.get(corner) {
            Some(c) => format!("{c}_{name}"),
            None => name.to_string(),
        };
        self.outputs
            .iter()
            .find(|o| o.name == full)
            .ok_or_else(|| QvmError::Inconsistent {
                field: "model".into(),
                reason: format!("the linear model has no output {full}"),
            })
    }

    /// The number of corners: one force column each.
    pub fn corner_count(&self) -> usize {
        self.force.ncols()
    }

    /// Whether a wheel meets the road behind another, so that the response needs a speed.
    pub fn needs_speed(&self) -> bool {
        self.behind.iter().any(|d| *d != 0.0)
    }

    /// The response at each frequency (Hz) to the first wheel's road, each wheel behind it
    /// meeting the same road `behind / speed` later (`speed` in m/s: needed exactly when a
    /// wheel follows another).
    pub fn response(&self, speed: Option<f64>, frequencies: &[f64]) -> Result<Vec<ResponseRow>> {
        crate::analysis::frequency::check_frequency_count(frequencies.len())?;
        let delays: Vec<f64> = match (self.needs_speed(), speed) {
            (true, None) => {
                return Err(QvmError::Inconsistent {
                    field: "speed".into(),
                    reason: "the frequency response needs the vehicle's speed (m/s): a wheel behind meets the road its distance over the speed later".into(),
                })
            }
            (false, Some(_)) => {
                return Err(QvmError::Inconsistent {
                    field: "speed".into(),
                    reason: "applies to a model whose wheels follow one another on the road (a half car); this one has one wheel".into(),
                })
            }
            (true, Some(v)) => {
                require_positive("speed", v)?;
                self.behind.iter().map(|d| d / v).collect()
            }
            (false, None) => vec![0.0; self.behind.len()],
        };
        self.check_stable()?;
        let n = self.a.nrows();
        let ac = self.a.map(|v| Complex::new(v, 0.0));
        frequencies
            .iter()
            .map(|&f| {
                require_positive("frequency", f)?;
                let w = 2.0 * PI * f;
                let jw = Complex::new(0.0, w);
                let z: Vec<Complex<f64>> = delays
                    .iter()
                    .map(|&d| {
                        if d == 0.0 {
                            Complex::new(1.0, 0.0)
                        } else {
                            Complex::from_polar(1.0, -w * d)
                        }
                    })
                    .collect();
                let mut u = DVector::<Complex<f64>>::zeros(n);
                for (k, zk) in z.iter().enumerate() {
                    u += self.road.column(k).map(|v| *zk * v);
                }
                let m = DMatrix::<Complex<f64>>::identity(n, n) * jw - &ac;
                let x = m.lu().solve(&u).ok_or_else(|| QvmError::Inconsistent {
                    field: "frequency".into(),
                    reason: format!("{f} Hz is an undamped natural frequency"),
                })?;
                let gains = self
                    .outputs
                    .iter()
                    .map(|o| {
                        let mut y = Complex::new(0.0, 0.0);
                        for (i, c) in o.state.iter().enumerate() {
                            if *c != 0.0 {
                                y += x[i] * *c;
                            }
                        }
                        for (k, d) in o.road.iter().enumerate() {
                            if *d != 0.0 {
                                y += z[k] * *d;
                            }
                        }
                        (0..o.order).fold(y, |y, _| y * jw)
                    })
                    .collect();
                Ok(ResponseRow { f, gains })
            })
            .collect()
    }

    /// An unstable loop has no steady state to respond with: an error naming the parameters.
    fn check_stable(&self) -> Result<()> {
        let Some(p) = self
            .a
            .complex_eigenvalues()
            .iter()
            .find(|p| p.re > 0.0)
            .copied()
        else {
            return Ok(());
        };
        let given: Vec<String> = self
            .parameters
            .iter()
            .map(|(n, v)| format!("{n} = {}", crate::error::readable(*v)))
            .collect();
        Err(QvmError::Inconsistent {
            // The field is the parameter as given to every corner (`bs` for `front_bs`).
            field: self.parameters.first().map_or("system".into(), |(n, _)| {
                self.corners
                    .iter()
                    .find_map(|c| n.strip_prefix(&format!("{c}_")))
                    .unwrap_or(n)
                    .to_string()
            }),
            reason: format!(
                "the closed loop with {} is unstable (a pole at {:.4} {:+.4}i 1/s): it has no frequency response; parameters that stabilise it",
                if given.is_empty() { "these elements".into() } else { given.join(" and ") },
                p.re,
                p.im
            ),
        })
    }

    /// The modes from the eigenvalues of `A`, lowest natural frequency first: one per
    /// conjugate pair, and the real roots of overdamped modes paired by their eigenvectors,
    /// the two whose motions (the first half of the states, the positions) are the most alike
    /// first: the two roots of one overdamped degree of freedom move it alike.
    pub fn modes(&self) -> Vec<ModeShape> {
        let eig: Vec<Complex<f64>> = self.a.complex_eigenvalues().iter().copied().collect();
        let mode = |p: f64, q: f64| {
            let wn = (p.abs() * q.abs()).sqrt();
            (wn / (2.0 * PI), -(p + q) / (2.0 * wn))
        };
        let mut out: Vec<(f64, f64)> = eig
            .iter()
            .filter(|p| p.im > 0.0)
            .map(|p| {
                let wn = p.norm();
                (wn / (2.0 * PI), -p.re / wn)
            })
            .collect();
        let n = self.a.nrows();
        let positions = (n / 2).max(1);
        // Each real root's motion: the null vector of A - λI, its positions normalised.
        let motion = |l: f64| -> DVector<f64> {
            let svd = (&self.a - DMatrix::identity(n, n) * l).svd(false, true);
            let k = svd.singular_values.imin();
            let v = svd.v_t.map_or_else(
                || DVector::zeros(positions),
                |vt| vt.row(k).transpose().rows(0, positions).into_owned(),
            );
            let norm = v.norm();
            if norm > 0.0 {
                v / norm
            } else {
                v
            }
        };
        let mut real: Vec<(f64, DVector<f64>)> = eig
            .iter()
            .filter(|p| p.im == 0.0)
            .map(|p| (p.re, motion(p.re)))
            .collect();
        while real.len() >= 2 {
            let mut best = (0, 1, -1.0);
            for i in 0..real.len() {
                for j in i + 1..real.len() {
                    let alike = real[i].1.dot(&real[j].1).abs();
                    if alike > best.2 {
                        best = (i, j, alike);
                    }
                }
            }
            let (q, _) = real.remove(best.1);
            let (p, _) = real.remove(best.0);
            out.push(mode(p, q));
        }
        out.sort_by(|p, q| p.0.total_cmp(&q.0));
        out.into_iter()
            .enumerate()
            .map(|(i, (f, zeta))| ModeShape {
                name: self
                    .mode_names
                    .get(i)
                    .cloned()
                    .unwrap_or_else(|| format!("mode {}", i + 1)),
                natural_frequency: f,
                damping_ratio: zeta,
            })
            .collect()
    }
}
