//! The clairvoyant problem as a sparse convex QP for Clarabel: the states at the nodes and the
//! held forces as variables, the exact discretisation as equalities, the travel, contact and
//! force limits as inequalities, and the exact interval costs as the objective.

use super::discretise::Interval;
use super::TravelBounds;
use clarabel::algebra::CscMatrix;
use clarabel::solver::{
    DefaultSettings, DefaultSolver, IPSolver, NonnegativeConeT, SolverStatus, SupportedConeT,
    ZeroConeT,
};

/// Which limits the optimum respects.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Limits {
    /// `-compression <= z_s - z_u <= extension` at every node.
    pub(super) travel: TravelBounds,
    /// `z_u - z_r <= tire_deflection` at every node (`F_z >= 0` on the linear tire), m.
    pub(super) tire_deflection: Option<f64>,
    /// `|F| <= force` on every interval, N.
    pub(super) force: Option<f64>,
}

/// What the QP found: the node states (4 per node) and the held forces, or Clarabel's status.
pub(super) struct QpSolution {
    pub(super) status: SolverStatus,
    pub(super) states: Vec<[f64; 4]>,
    pub(super) forces: Vec<f64>,
    pub(super) iterations: u32,
}

/// Solve for the forces on the `w.len()` intervals from the state `x0`, the road velocity
/// `w[k]` held over interval `k`, each interval's cost scaled by `scale`.
pub(super) fn solve(
    iv: &Interval,
    w: &[f64],
    x0: [f64; 4],
    limits: Limits,
    scale: f64,
) -> QpSolution {
    let n_int = w.len();
    let nx = 4 * (n_int + 1);
    let n = nx + n_int;
    let x = |k: usize, i: usize| 4 * k + i;
    let u = |k: usize| nx + k;

    // Objective: 1/2 vᵀ P v + qᵀ v, P upper triangular; each interval's [x_k; u_k] block.
    let (mut pi, mut pj, mut pv) = (Vec::new(), Vec::new(), Vec::new());
    let mut q = vec![0.0; n];
    for (k, &wk) in w.iter().enumerate() {
        let idx = [x(k, 0), x(k, 1), x(k, 2), x(k, 3), u(k)];
        for a in 0..5 {
            for b in a..5 {
                let v = 2.0 * scale * iv.m[(a, b)];
                if v != 0.0 {
                    pi.push(idx[a]);
                    pj.push(idx[b]);
                    pv.push(v);
                }
            }
            q[idx[a]] += 2.0 * scale * iv.m[(a, 5)] * wk;
        }
    }
    let p = CscMatrix::new_from_triplets(n, n, pi, pj, pv);

    // Constraints A v + s = b: equalities (s = 0) first, then inequalities (s >= 0).
    let (mut ai, mut aj, mut av, mut b) = (Vec::new(), Vec::new(), Vec::new(), Vec::new());
    let mut row = 0;
    let push = |ai: &mut Vec<usize>, aj: &mut Vec<usize>, av: &mut Vec<f64>, r, c, v: f64| {
        if v != 0.0 {
            ai.push(r);
            aj.push(c);
            av.push(v);
        }
    };
    for (i, &xi) in x0.iter().enumerate() {
        push(&mut ai, &mut aj, &mut av, row, x(0, i), 1.0);
        b.push(xi);
        row += 1;
    }
    for (k, &wk) in w.iter().enumerate() {
        for i in 0..4 {
            push(&mut ai, &mut aj, &mut av, row, x(k + 1, i), 1.0);
            for j in 0..4 {
                push(&mut ai, &mut aj, &mut av, row, x(k, j), -iv.phi[(i, j)]);
            }
            push(&mut ai, &mut aj, &mut av, row, u(k), -iv.phi[(i, 4)]);
            b.push(iv.phi[(i, 5)] * wk);
            row += 1;
        }
    }
    let n_eq = row;
    for k in 1..=n_int {
        let sides = [
            (1.0, limits.travel.extension),
            (-1.0, limits.travel.compression),
        ];
        for (sign, limit) in sides {
            if let Some(limit) = limit {
                push(&mut ai, &mut aj, &mut av, row, x(k, 0), sign);
                b.push(limit);
                row += 1;
            }
        }
        if let Some(limit) = limits.tire_deflection {
            push(&mut ai, &mut aj, &mut av, row, x(k, 2), 1.0);
            b.push(limit);
            row += 1;
        }
    }
    if let Some(limit) = limits.force {
        for k in 0..n_int {
            for sign in [1.0, -1.0] {
                push(&mut ai, &mut aj, &mut av, row, u(k), sign);
                b.push(limit);
                row += 1;
            }
        }
    }
    let a = CscMatrix::new_from_triplets(row, n, ai, aj, av);
    let Some(sol) = clarabel(&p, &q, &a, &b, n_eq) else {
        return QpSolution {
            status: SolverStatus::NumericalError,
            states: Vec::new(),
            forces: Vec::new(),
            iterations: 0,
        };
    };
    let v = &sol.x;
    QpSolution {
        status: sol.status,
        states: (0..=n_int)
            .map(|k| [v[x(k, 0)], v[x(k, 1)], v[x(k, 2)], v[x(k, 3)]])
            .collect(),
        forces: (0..n_int).map(|k| v[u(k)]).collect(),
        iterations: sol.iterations,
    }
}

/// What Clarabel found: its status, the variables and its iterations.
pub(crate) struct Found {
    pub(crate) status: SolverStatus,
    pub(crate) x: Vec<f64>,
    pub(crate) iterations: u32,
}

/// `min ½ vᵀ P v + qᵀ v` subject to `A v + s = b` with `s = 0` on the first `n_eq` rows and
/// `s >= 0` on the rest, by Clarabel without its log; `None` where it refuses the data.
pub(crate) fn clarabel(
    p: &CscMatrix<f64>,
    q: &[f64],
    a: &CscMatrix<f64>,
    b: &[f64],
    n_eq: usize,
) -> Option<Found> {
    let mut cones: Vec<SupportedConeT<f64>> = vec![ZeroConeT(n_eq)];
    if b.len() > n_eq {
        cones.push(NonnegativeConeT(b.len() - n_eq));
    }
    let settings = DefaultSettings {
        verbose: false,
        ..DefaultSettings::default()
    };
    let mut solver = DefaultSolver::new(p, q, a, b, &cones, settings).ok()?;
    solver.solve();
    Some(Found {
        status: solver.solution.status,
        x: solver.solution.x.clone(),
        iterations: solver.solution.iterations,
    })
}
