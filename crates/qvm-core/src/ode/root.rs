//! `x^(-1/10)`, the step-size controller's factor `‖err‖^(-1/5)` taken from the mean square
//! `x = ‖err‖²` of the scaled error (so that neither a square root nor a general `pow` stands
//! between one step's error and the next step's size, where every cycle of latency counts).
//!
//! For a positive normal `x = m 2^e` with `m` in `[1, 2)`, write `e = 10 q + r` with `r` in
//! `0..10` and take `c`, the reciprocal of the centre of the 64th of `[1, 2)` that holds `m`:
//!
//! `x^(-1/10) = 2^(-q) · 2^(-r/10) · c^(1/10) · (1 + u)^(-1/10)`, `u = m c - 1`, `|u| < 1/127`.
//!
//! The last factor is its Taylor polynomial of degree 6 (the first term left out is below
//! `4e-17`), the two middle ones come from tables built at compile time by Newton's method. The
//! result is within a few ulps of the exact root (tested below against `powf` from `1e-12` to
//! `1e8`, and by `y^10 x = 1` out to the ends of the range); zero, subnormal,
//! infinite and NaN inputs go to `powf`.

const BINS: usize = 64;

/// `a^(1/10)` for `a` in `[1/2, 1]`, by Newton's method on `y^10 = a` from `y = 1` (the
/// iterates decrease monotonically to the root; 40 iterations are far more than enough).
const fn tenth_root(a: f64) -> f64 {
    let mut y = 1.0;
    let mut i = 0;
    while i < 40 {
        let mut y9 = 1.0;
        let mut j = 0;
        while j < 9 {
            y9 *= y;
            j += 1;
        }
        y = (9.0 * y + a / y9) / 10.0;
        i += 1;
    }
    y
}

/// `c_i = 1 / (1 + (i + 1/2) / 64)`, the reciprocal of each bin's centre (rounded).
const fn recip_centres() -> [f64; BINS] {
    let mut t = [0.0; BINS];
    let mut i = 0;
    while i < BINS {
        t[i] = 1.0 / (1.0 + (i as f64 + 0.5) / BINS as f64);
        i += 1;
    }
    t
}

const RECIP: [f64; BINS] = recip_centres();

/// `c_i^(1/10)`.
const ROOT_RECIP: [f64; BINS] = {
    let mut t = [0.0; BINS];
    let mut i = 0;
    while i < BINS {
        t[i] = tenth_root(RECIP[i]);
        i += 1;
    }
    t
};

/// `2^(-r/10)` for `r` in `0..10`.
const ROOT_TWO: [f64; 10] = {
    let mut t = [0.0; 10];
    let mut r = 0;
    while r < 10 {
        let mut p = 1.0;
        let mut j = 0;
        while j < r {
            p *= 0.5;
            j += 1;
        }
        t[r] = tenth_root(p);
        r += 1;
    }
    t
};

/// The binomial coefficients of `(1 + u)^(-1/10)`, `C[k] = (-1/10 choose k)`.
const C: [f64; 7] = {
    let mut c = [1.0; 7];
    let mut k = 1;
    while k < 7 {
        c[k] = c[k - 1] * (-0.1 - (k - 1) as f64) / k as f64;
        k += 1;
    }
    c
};

/// `x^(-1/10)`.
#[inline(always)]
pub fn inv_tenth_root(x: f64) -> f64 {
    if !(f64::MIN_POSITIVE..f64::INFINITY).contains(&x) {
        return x.powf(-0.1);
    }
    let bits = x.to_bits();
    let e = ((bits >> 52) as i64) - 1023;
    let (q, r) = (e.div_euclid(10), e.rem_euclid(10) as usize);
    let i = ((bits >> 46) & (BINS as u64 - 1)) as usize;
    let m = f64::from_bits((bits & ((1u64 << 52) - 1)) | (1023u64 << 52));
    // 2^(-q) is exact: |q| <= 103 for normal x.
    let scale = ROOT_TWO[r] * ROOT_RECIP[i] * f64::from_bits(((1023 - q) as u64) << 52);
    // m c is within an ulp of the exact product and near 1, so u carries no more error.
    let u = m * RECIP[i] - 1.0;
    let u2 = u * u;
    let p = (C[0] + C[1] * u) + u2 * ((C[2] + C[3] * u) + u2 * ((C[4] + C[5] * u) + u2 * C[6]));
    p * scale
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ulps(a: f64, b: f64) -> f64 {
        (a - b).abs() / (f64::EPSILON * b.abs())
    }

    #[test]
    fn agrees_with_powf_over_many_binades() {
        // A deterministic walk over [1e-12, 1e8] with all 64 bins and 10 exponent residues.
        let mut x = 1e-12;
        let mut worst = 0.0f64;
        while x < 1e8 {
            let got = inv_tenth_root(x);
            worst = worst.max(ulps(got, x.powf(-0.1)));
            x *= 1.000_37;
        }
        assert!(worst <= 3.0, "worst error {worst} ulps");
    }

    #[test]
    fn powers_of_two_and_extremes() {
        // 2^(10 k) has the tenth root 2^-k; far from 1, powf(-0.1) is no reference (-0.1 is not
        // -1/10 in binary, which matters once |ln x| is large), so check y^10 x = 1 instead.
        for k in -100i32..=100 {
            let x = 2f64.powi(10 * k);
            assert!(
                ulps(inv_tenth_root(x), 2f64.powi(-k)) <= 2.0,
                "x = 2^{}",
                10 * k
            );
        }
        for x in [
            f64::MIN_POSITIVE,
            1e-300,
            3.7e-150,
            2.2e150,
            1e300,
            f64::MAX,
        ] {
            let y = inv_tenth_root(x);
            let y5 = y * y * y * y * y;
            let residual = (y5 * x) * y5 - 1.0;
            assert!(
                residual.abs() < 40.0 * f64::EPSILON,
                "x = {x:e}: {residual:e}"
            );
        }
    }

    #[test]
    fn tables_are_the_roots_they_claim() {
        for (i, (&c, &root)) in RECIP.iter().zip(ROOT_RECIP.iter()).enumerate() {
            assert!(ulps(root, c.powf(0.1)) <= 1.5, "bin {i}");
            let centre = 1.0 + (i as f64 + 0.5) / BINS as f64;
            assert!(ulps(c, 1.0 / centre) <= 0.5);
        }
        for (r, &s) in ROOT_TWO.iter().enumerate() {
            assert!(ulps(s, 2f64.powf(-(r as f64) / 10.0)) <= 1.0, "r = {r}");
        }
    }

    #[test]
    fn edge_inputs_follow_powf() {
        assert_eq!(inv_tenth_root(0.0), f64::INFINITY);
        assert_eq!(inv_tenth_root(f64::INFINITY), 0.0);
        assert!(inv_tenth_root(f64::NAN).is_nan());
        assert!(inv_tenth_root(-1.0).is_nan());
        let sub = f64::MIN_POSITIVE / 8.0;
        assert_eq!(inv_tenth_root(sub), sub.powf(-0.1));
    }
}
