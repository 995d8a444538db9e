//! A reference for `benchmarks/compare.py`: the 4 s double-bump run of the passive linear
//! quarter car written as a minimal compiled Dormand-Prince, `scipy.integrate.RK45`'s
//! algorithm line for line on plain `[f64; 4]` arrays, with none of qvm's solver (no events,
//! no modes, no checks). Only Table 1 comes from qvm-core.
//!
//!     cargo run --release -p qvm-core --example minimal_dopri -- [REPEATS]
//!
//! Like the benchmark's scipy run it restarts at the road's breakpoints (a fresh initial step
//! in each segment) and keeps the tolerances rtol 1e-6, atol 1e-9. It first checks its samples
//! against qvm's run of the same system (within 1e-5 of each state's peak), then times two
//! variants, alternating, and prints one line, `nfev naccept nreject samples none_us grid_us`:
//! - `none`: no output but the final state;
//! - `grid`: the 4001 samples of a 1 ms grid from scipy's dense output (`y_old + h Q θ`, with
//!   `Q = K^T P`), stored as five rows (`t` and the four states), as `solve_ivp` returns them.
//!
//! The times are medians over REPEATS runs (default 201), in microseconds.

use std::hint::black_box;
use std::time::Instant;

const RTOL: f64 = 1e-6;
const ATOL: f64 = 1e-9;
const T_END: f64 = 4.0;
const DT_OUT: f64 = 1e-3;
const BREAKS: [f64; 6] = [0.0, 0.5, 0.75, 2.0, 2.5, 4.0];
const SAFETY: f64 = 0.9;
const MIN_FACTOR: f64 = 0.2;
const MAX_FACTOR: f64 = 10.0;

const C: [f64; 6] = [0.0, 1.0 / 5.0, 3.0 / 10.0, 4.0 / 5.0, 8.0 / 9.0, 1.0];
const A: [[f64; 5]; 6] = [
    [0.0; 5],
    [1.0 / 5.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
    ],
];
const B: [f64; 6] = [
    35.0 / 384.0,
    0.0,
    500.0 / 1113.0,
    125.0 / 192.0,
    -2187.0 / 6784.0,
    11.0 / 84.0,
];
const E: [f64; 7] = [
    -71.0 / 57600.0,
    0.0,
    71.0 / 16695.0,
    -71.0 / 1920.0,
    17253.0 / 339200.0,
    -22.0 / 525.0,
    1.0 / 40.0,
];
/// scipy's `RK45.P`.
const P: [[f64; 4]; 7] = [
    [
        1.0,
        -8048581381.0 / 2820520608.0,
        8663915743.0 / 2820520608.0,
        -12715105075.0 / 11282082432.0,
    ],
    [0.0; 4],
    [
        0.0,
        131558114200.0 / 32700410799.0,
        -68118460800.0 / 10900136933.0,
        87487479700.0 / 32700410799.0,
    ],
    [
        0.0,
        -1754552775.0 / 470086768.0,
        14199869525.0 / 1410260304.0,
        -10690763975.0 / 1880347072.0,
    ],
    [
        0.0,
        127303824393.0 / 49829197408.0,
        -318862633887.0 / 49829197408.0,
        701980252875.0 / 199316789632.0,
    ],
    [
        0.0,
        -282668133.0 / 205662961.0,
        2019193451.0 / 616988883.0,
        -1453857185.0 / 822651844.0,
    ],
    [
        0.0,
        40617522.0 / 29380423.0,
        -110615467.0 / 29380423.0,
        69997945.0 / 29380423.0,
    ],
];

type V = [f64; 4];

/// The passive linear quarter car (Eq. 10) on the double cosine bump.
struct Car {
    ms: f64,
    mu: f64,
    ks: f64,
    kt: f64,
    csh: f64,
}

fn road(t: f64) -> f64 {
    use std::f64::consts::PI;
    if (0.5..=0.75).contains(&t) {
        0.025 * (1.0 - (8.0 * PI * t).cos())
    } else if (2.0..=2.5).contains(&t) {
        0.05 * (1.0 - (4.0 * PI * t).cos())
    } else {
        0.0
    }
}

impl Car {
    fn rhs(&self, t: f64, x: &V) -> V {
        let [zs, zu, vs, vu] = *x;
        let fs = self.ks * (zs - zu);
        let fd = self.csh * (vs - vu);
        let ft = self.kt * (zu - road(t));
        [vs, vu, (-fs - fd) / self.ms, (fs + fd - ft) / self.mu]
    }
}

fn rms(x: &V) -> f64 {
    (x.iter().map(|v| v * v).sum::<f64>() / 4.0).sqrt()
}

/// `y + h Σ c_j k_j`.
fn combine(y: &V, h: f64, k: &[V], c: &[f64]) -> V {
    let mut out = *y;
    for (kj, cj) in k.iter().zip(c) {
        for i in 0..4 {
            out[i] += h * cj * kj[i];
        }
    }
    out
}

/// scipy's `select_initial_step` for order 4.
fn initial_step(car: &Car, t0: f64, y0: &V, f0: &V, interval: f64) -> f64 {
    let scale: V = std::array::from_fn(|i| ATOL + y0[i].abs() * RTOL);
    let d0 = rms(&std::array::from_fn(|i| y0[i] / scale[i]));
    let d1 = rms(&std::array::from_fn(|i| f0[i] / scale[i]));
    let h0 = if d0 < 1e-5 || d1 < 1e-5 {
        1e-6
    } else {
        0.01 * d0 / d1
    }
    .min(interval);
    let y1: V = std::array::from_fn(|i| y0[i] + h0 * f0[i]);
    let f1 = car.rhs(t0 + h0, &y1);
    let d2 = rms(&std::array::from_fn(|i| (f1[i] - f0[i]) / scale[i])) / h0;
    let h1 = if d1 <= 1e-15 && d2 <= 1e-15 {
        (h0 * 1e-3).max(1e-6)
    } else {
        (0.01 / d1.max(d2)).powf(0.2)
    };
    (100.0 * h0).min(h1).min(interval)
}

#[derive(Default)]
struct Counts {
    nfev: usize,
    naccept: usize,
    nreject: usize,
}

/// The output rows `t, z_s, z_u, ż_s, ż_u`, filled up to the grid's `count` points (the next
/// grid index is the rows' length).
struct Rows {
    t: Vec<f64>,
    y: [Vec<f64>; 4],
    count: usize,
}

/// One run; with `rows`, the grid samples are stored.
fn run(car: &Car, mut rows: Option<&mut Rows>) -> (V, Counts) {
    let mut counts = Counts::default();
    let mut y: V = [0.0; 4];
    for seg in BREAKS.windows(2) {
        let (mut t, t_bound) = (seg[0], seg[1]);
        let mut f = car.rhs(t, &y);
        let mut h_abs = initial_step(car, t, &y, &f, t_bound - t);
        counts.nfev += 2;
        while t < t_bound {
            let min_step = 10.0 * (t.next_up() - t);
            h_abs = h_abs.max(min_step);
            let mut rejected = false;
            let mut k = [[0.0; 4]; 7];
            let (h, t_new, y_new) = loop {
                let mut t_new = t + h_abs;
                if t_new > t_bound {
                    t_new = t_bound;
                }
                let h = t_new - t;
                h_abs = h;
                k[0] = f;
                for s in 1..6 {
                    let ys = combine(&y, h, &k[..s], &A[s][..s]);
                    k[s] = car.rhs(t + C[s] * h, &ys);
                }
                let y_new = combine(&y, h, &k[..6], &B);
                k[6] = car.rhs(t_new, &y_new);
                counts.nfev += 6;
                let err: V = std::array::from_fn(|i| {
                    let e: f64 = k.iter().zip(E).map(|(kj, ej)| kj[i] * ej).sum();
                    e * h / (ATOL + y[i].abs().max(y_new[i].abs()) * RTOL)
                });
                let norm = rms(&err);
                if norm < 1.0 {
                    let mut factor = if norm == 0.0 {
                        MAX_FACTOR
                    } else {
                        (SAFETY * norm.powf(-0.2)).min(MAX_FACTOR)
                    };
                    if rejected {
                        factor = factor.min(1.0);
                    }
                    h_abs *= factor;
                    break (h, t_new, y_new);
                }
                h_abs *= (SAFETY * norm.powf(-0.2)).max(MIN_FACTOR);
                rejected = true;
                counts.nreject += 1;
            };
            counts.naccept += 1;
            if let Some(r) = rows.as_deref_mut() {
                // Q = K^T P, then y_old + h Q [θ, θ², θ³, θ⁴] at each grid time in the step
                // (the first step's first is its start, θ = 0).
                let q: [[f64; 4]; 4] = std::array::from_fn(|i| {
                    std::array::from_fn(|j| k.iter().zip(&P).map(|(kk, p)| kk[i] * p[j]).sum())
                });
                while r.t.len() < r.count {
                    // k / 1000: the double nearest the exact grid time, as qvm computes it.
                    let ts = (r.t.len() as f64 / (1.0 / DT_OUT)).min(T_END);
                    if ts > t_new {
                        break;
                    }
                    let x = (ts - t) / h;
                    r.t.push(ts);
                    for i in 0..4 {
                        let q = &q[i];
                        let poly = x * (q[0] + x * (q[1] + x * (q[2] + x * q[3])));
                        r.y[i].push(y[i] + h * poly);
                    }
                }
            }
            t = t_new;
            y = y_new;
            f = k[6];
        }
    }
    (y, counts)
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(f64::total_cmp);
    v[v.len() / 2]
}

fn main() {
    let repeats: usize = match std::env::args().nth(1) {
        None => 201,
        Some(s) => match s.parse() {
            Ok(n) if n > 0 => n,
            _ => {
                eprintln!("error: invalid REPEATS = {s}: must be a whole number greater than 0");
                std::process::exit(2);
            }
        },
    };
    let v = qvm_core::Vehicle::default();
    let car = Car {
        ms: v.ms,
        mu: v.mu,
        ks: v.ks,
        kt: v.kt,
        csh: v.csh,
    };
    let samples = qvm_core::ode::output_len(0.0, T_END, DT_OUT);
    let new_rows = || Rows {
        t: Vec::with_capacity(samples),
        y: std::array::from_fn(|_| Vec::with_capacity(samples)),
        count: samples,
    };
    let (_, counts) = run(&car, None);
    let mut check = new_rows();
    run(&car, Some(&mut check));
    assert_eq!(
        check.t.len(),
        samples,
        "the grid run must store every sample"
    );
    // The same solution as qvm's run of the same system: a different step sequence (qvm does
    // not restart at the breakpoints), so agreement within the tolerances' reach.
    let qvm = qvm_core::simulate_states(&qvm_core::SimulationConfig {
        system: qvm_core::SystemKind::PassiveLinear,
        ..Default::default()
    })
    .expect("qvm's passive linear run");
    assert_eq!(qvm.t, check.t, "the same output grid");
    for (i, row) in check.y.iter().enumerate() {
        let theirs = &qvm.states[i * samples..(i + 1) * samples];
        let peak = theirs.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let worst = row
            .iter()
            .zip(theirs)
            .fold(0.0f64, |m, (a, b)| m.max((a - b).abs()));
        assert!(
            worst <= 1e-5 * peak,
            "state {i}: {worst:e} from qvm's run (peak {peak:e})"
        );
    }
    let (mut none, mut grid) = (Vec::new(), Vec::new());
    for _ in 0..repeats {
        let t0 = Instant::now();
        black_box(run(black_box(&car), None));
        none.push(t0.elapsed().as_secs_f64());
        let t0 = Instant::now();
        let mut rows = new_rows();
        black_box(run(black_box(&car), Some(&mut rows)));
        black_box(rows);
        grid.push(t0.elapsed().as_secs_f64());
    }
    println!(
        "{} {} {} {} {:.2} {:.2}",
        counts.nfev,
        counts.naccept,
        counts.nreject,
        check.t.len(),
        median(none) * 1e6,
        median(grid) * 1e6
    );
}
