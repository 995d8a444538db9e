//! The monotone piecewise cubic (Fritsch–Carlson, with scipy's `PchipInterpolator` slopes),
//! continued linearly beyond its knots: the curve of a dyno table.
//!
//! Written here rather than taken from a crate: the small crates clamp or continue the end
//! cubic beyond the knots, and the general ones (scirs2-interpolate) pull a numerical stack in
//! for sixty lines; the slopes follow scipy's formulas so that the two agree to rounding.

/// A monotone cubic through `(x_k, y_k)` with slopes `d_k`, linear beyond its ends.
///
/// ```
/// use qvm_core::model::Pchip;
/// let p = Pchip::new(&[-1.0, 0.0, 1.0, 2.0], &[-2.0, 0.0, 1.0, 1.5]).unwrap();
/// assert_eq!(p.value(0.0), 0.0);
/// assert!(p.value(0.5) > 0.0 && p.value(0.5) < 1.0);
/// // Beyond the last knot the line of the end slope.
/// assert!((p.value(3.0) - (1.5 + p.slope(2.0))).abs() < 1e-15);
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Pchip {
    x: Vec<f64>,
    y: Vec<f64>,
    /// The slope at each knot.
    d: Vec<f64>,
    /// Each interval's power-form coefficients `[c3, c2, c1, c0]` in `s = x - x_k`, as scipy's
    /// `CubicHermiteSpline` builds them.
    c: Vec<[f64; 4]>,
    /// The same cubic about the interval's right knot, `[e3, e2, e1, e0]` in `r = x - x_{k+1}`:
    /// each half of an interval is evaluated from its nearer knot, so that a knot's value and
    /// the sign of the curve beside a zero at a knot are kept to rounding.
    e: Vec<[f64; 4]>,
}

/// Why a curve cannot be built: the index of the first knot at fault and the reason.
#[derive(Debug, Clone, PartialEq)]
pub enum PchipError {
    /// Fewer than two knots, or abscissae and ordinates of different lengths.
    Shape(String),
    /// Knot `k`'s abscissa is not finite or not above the previous one.
    Abscissa(usize, &'static str),
    /// Knot `k`'s ordinate is not finite.
    Ordinate(usize),
}

/// scipy's `_edge_case`: the one-sided three-point slope, limited to keep the shape.
fn edge_slope(h0: f64, h1: f64, m0: f64, m1: f64) -> f64 {
    let d = ((2.0 * h0 + h1) * m0 - h0 * m1) / (h0 + h1);
    if sign(d) != sign(m0) {
        0.0
    } else if sign(m0) != sign(m1) && d.abs() > 3.0 * m0.abs() {
        3.0 * m0
    } else {
        d
    }
}

/// numpy's `sign`: -1, 0 or 1.
fn sign(v: f64) -> f64 {
    if v > 0.0 {
        1.0
    } else if v < 0.0 {
        -1.0
    } else {
        0.0
    }
}

impl Pchip {
    /// The curve through the knots `x` (strictly increasing) and `y`, all finite.
    pub fn new(x: &[f64], y: &[f64]) -> Result<Self, PchipError> {
        if x.len() != y.len() {
            return Err(PchipError::Shape(format!(
                "has {} abscissae and {} ordinates; give one of each per row",
                x.len(),
                y.len()
            )));
        }
        if x.len() < 2 {
            return Err(PchipError::Shape(format!(
                "has {} rows; give at least two",
                x.len()
            )));
        }
        for k in 0..x.len() {
            if !x[k].is_finite() {
                return Err(PchipError::Abscissa(k, "must be finite"));
            }
            if k > 0 && x[k] <= x[k - 1] {
                return Err(PchipError::Abscissa(
                    k,
                    "must be greater than the previous row's (rows in increasing order, none twice)",
                ));
            }
            if !y[k].is_finite() {
                return Err(PchipError::Ordinate(k));
            }
        }
        let n = x.len();
        let h: Vec<f64> = x.windows(2).map(|w| w[1] - w[0]).collect();
        let m: Vec<f64> = (0..n - 1).map(|k| (y[k + 1] - y[k]) / h[k]).collect();
        let mut d = vec![0.0; n];
        if n == 2 {
            d = vec![m[0], m[0]];
        } else {
            for k in 1..n - 1 {
                let flat = sign(m[k]) != sign(m[k - 1]) || m[k] == 0.0 || m[k - 1] == 0.0;
                if !flat {
                    let (w1, w2) = (2.0 * h[k] + h[k - 1], h[k] + 2.0 * h[k - 1]);
                    d[k] = 1.0 / ((w1 / m[k - 1] + w2 / m[k]) / (w1 + w2));
                }
            }
            d[0] = edge_slope(h[0], h[1], m[0], m[1]);
            d[n - 1] = edge_slope(h[n - 2], h[n - 3], m[n - 2], m[n - 3]);
        }
        let c: Vec<[f64; 4]> = (0..n - 1)
            .map(|k| {
                let t = (d[k] + d[k + 1] - 2.0 * m[k]) / h[k];
                [t / h[k], (m[k] - d[k]) / h[k] - t, d[k], y[k]]
            })
            .collect();
        // Taylor's expansion at the right knot: p''(h)/2 = 3 c3 h + c2, p'(h) = d_{k+1}.
        let e = (0..n - 1)
            .map(|k| {
                let [c3, c2, _, _] = c[k];
                [c3, 3.0 * c3 * h[k] + c2, d[k + 1], y[k + 1]]
            })
            .collect();
        Ok(Pchip {
            x: x.to_vec(),
            y: y.to_vec(),
            d,
            c,
            e,
        })
    }

    /// The knots' abscissae.
    pub fn x(&self) -> &[f64] {
        &self.x
    }

    /// The knots' ordinates.
    pub fn y(&self) -> &[f64] {
        &self.y
    }

    /// The interval of `v` (the first or last beyond the ends).
    #[inline]
    fn interval(&self, v: f64) -> usize {
        self.x[1..self.x.len() - 1].partition_point(|&xk| xk <= v)
    }

    /// The curve's value at `v`.
    #[inline]
    pub fn value(&self, v: f64) -> f64 {
        let n = self.x.len();
        if v < self.x[0] {
            return self.y[0] + self.d[0] * (v - self.x[0]);
        }
        if v >= self.x[n - 1] {
            return self.y[n - 1] + self.d[n - 1] * (v - self.x[n - 1]);
        }
        let ([c3, c2, c1, c0], s) = self.local(v);
        ((c3 * s + c2) * s + c1) * s + c0
    }

    /// The power form about the knot of `v`'s interval nearer to it, and `v`'s offset from it.
    #[inline]
    fn local(&self, v: f64) -> ([f64; 4], f64) {
        let k = self.interval(v);
        let (s, r) = (v - self.x[k], v - self.x[k + 1]);
        if s <= -r {
            (self.c[k], s)
        } else {
            (self.e[k], r)
        }
    }

    /// The area under the curve from the first knot to `v >= x[0]`: each cubic piece by
    /// two-point Gauss–Legendre (exact for a cubic), the line beyond the last knot by its
    /// trapezoid.
    pub fn integral(&self, v: f64) -> f64 {
        let gauss = |a: f64, b: f64| {
            let (m, h) = (0.5 * (a + b), 0.5 * (b - a));
            let o = h / 3f64.sqrt();
            h * (self.value(m - o) + self.value(m + o))
        };
        let n = self.x.len();
        let mut area = 0.0;
        for k in 0..n - 1 {
            let (a, b) = (self.x[k], self.x[k + 1]);
            if v <= a {
                break;
            }
            area += gauss(a, b.min(v));
        }
        if v > self.x[n - 1] {
            area += 0.5 * (self.y[n - 1] + self.value(v)) * (v - self.x[n - 1]);
        }
        area
    }

    /// The curve's slope at `v`.
    pub fn slope(&self, v: f64) -> f64 {
        let n = self.x.len();
        if v <= self.x[0] {
            return self.d[0];
        }
        if v >= self.x[n - 1] {
            return self.d[n - 1];
        }
        let ([c3, c2, c1, _], s) = self.local(v);
        (3.0 * c3 * s + 2.0 * c2) * s + c1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reproduces_a_line_and_keeps_the_knots() {
        let x = [-1.0, -0.25, 0.0, 0.3, 2.0];
        let p = Pchip::new(&x, &x.map(|v| 3.0 * v - 1.0)).unwrap();
        for v in [-3.0, -1.0, -0.5, 0.1, 1.7, 2.0, 5.0] {
            assert!((p.value(v) - (3.0 * v - 1.0)).abs() < 1e-14, "{v}");
            assert!((p.slope(v) - 3.0).abs() < 1e-13, "{v}");
        }
    }

    #[test]
    fn monotone_data_give_a_monotone_curve() {
        // A knee, as a damper's blow-off valve makes.
        let x = [-1.0, -0.3, -0.05, 0.0, 0.05, 0.3, 1.0];
        let y = [-900.0, -700.0, -200.0, 0.0, 400.0, 1500.0, 2000.0];
        let p = Pchip::new(&x, &y).unwrap();
        let mut last = f64::NEG_INFINITY;
        for i in 0..=4000 {
            let v = -1.5 + 3.0 * i as f64 / 4000.0;
            assert!(p.value(v) >= last, "{v}");
            last = p.value(v);
        }
    }

    #[test]
    fn refuses_unordered_or_short_tables() {
        assert!(matches!(
            Pchip::new(&[0.0, 0.0], &[1.0, 2.0]),
            Err(PchipError::Abscissa(1, _))
        ));
        assert!(matches!(
            Pchip::new(&[0.0], &[1.0]),
            Err(PchipError::Shape(_))
        ));
        assert!(matches!(
            Pchip::new(&[0.0, 1.0], &[1.0, f64::NAN]),
            Err(PchipError::Ordinate(1))
        ));
    }
}
