//! A dense two-phase simplex for the small LPs of the planners (tens of
//! variables and constraints). Profiling the grasp planner showed the
//! equilibrium-polytope projections (§4.3.2.1) dominated by LP set-up and
//! solve time in `good_lp`/`microlp`; this solver keeps the phase-1 basis so
//! that the many support queries of a projection (same constraints,
//! different objectives) each take a few pivots. `good_lp` (microlp and
//! clarabel) remains the reference in the tests.
//!
//! Bland's rule is used for pivoting, so the method terminates on
//! degenerate problems.

use super::{Cmp, LinearProgram, LpOutcome};
use crate::math::Real;

/// How an original variable is expressed in the non-negative variables `y`
/// of the standard form: `x = offset + sign · y[col]` or, for free
/// variables, `x = y[col] − y[col + 1]`.
#[derive(Clone, Copy, Debug)]
enum VarMap {
    Shifted {
        offset: Real,
        sign: Real,
        col: usize,
    },
    Free {
        col: usize,
    },
}

/// A feasible basis of a linear program's constraints, ready to optimise
/// any objective.
#[derive(Clone, Debug)]
pub struct DenseSimplex {
    n: usize,
    map: Vec<VarMap>,
    /// Number of structural + slack columns (artificial columns follow).
    ncols: usize,
    width: usize,
    rows: usize,
    tab: Vec<Real>,
    basis: Vec<usize>,
    feasible: bool,
    eps: Real,
}

impl DenseSimplex {
    /// Phase 1 on the constraints of `lp` (its objective is ignored).
    pub fn new(lp: &LinearProgram) -> Self {
        let n = lp.num_vars();
        let mut map = Vec::with_capacity(n);
        let mut ny = 0;
        // Extra rows for finite upper bounds of lower-bounded variables.
        let mut bound_rows: Vec<(usize, Real)> = Vec::new();
        for j in 0..n {
            let (lo, hi) = (lp.lower[j], lp.upper[j]);
            if lo.is_finite() {
                map.push(VarMap::Shifted {
                    offset: lo,
                    sign: 1.0,
                    col: ny,
                });
                if hi.is_finite() {
                    bound_rows.push((ny, hi - lo));
                }
                ny += 1;
            } else if hi.is_finite() {
                map.push(VarMap::Shifted {
                    offset: hi,
                    sign: -1.0,
                    col: ny,
                });
                ny += 1;
            } else {
                map.push(VarMap::Free { col: ny });
                ny += 2;
            }
        }
        // Rows in y: (coeffs over y, cmp, rhs).
        let mut rows: Vec<(Vec<Real>, Cmp, Real)> =
            Vec::with_capacity(lp.rows.len() + bound_rows.len());
        let mut scale: Real = 0.0;
        for r in &lp.rows {
            let mut a = vec![0.0; ny];
            let mut rhs = r.rhs;
            for &(j, c) in &r.coeffs {
                scale = scale.max(c.abs());
                match map[j] {
                    VarMap::Shifted { offset, sign, col } => {
                        a[col] += c * sign;
                        rhs -= c * offset;
                    }
                    VarMap::Free { col } => {
                        a[col] += c;
                        a[col + 1] -= c;
                    }
                }
            }
            rows.push((a, r.cmp, rhs));
        }
        for (col, ub) in bound_rows {
            let mut a = vec![0.0; ny];
            a[col] = 1.0;
            rows.push((a, Cmp::Le, ub));
        }
        // Scale every row to unit largest coefficient, drop negligible
        // coefficients, and make every rhs non-negative.
        for (a, _, rhs) in rows.iter_mut() {
            let m = a.iter().fold(0.0, |m: Real, v| m.max(v.abs()));
            if m > 0.0 {
                for v in a.iter_mut() {
                    *v /= m;
                    if v.abs() < 1e-14 {
                        *v = 0.0;
                    }
                }
                *rhs /= m;
            }
        }
        scale = 1.0;
        // Drop numerically redundant equalities (rank-deficient systems,
        // such as equilibrium equations whose torque rows depend on each
        // other, otherwise leave round-off rows that wreck the pivoting).
        // An inconsistent dependent row makes the problem infeasible.
        let mut basis_rows: Vec<(Vec<Real>, Real)> = Vec::new();
        let mut inconsistent = false;
        rows.retain(|(a, cmp, rhs)| {
            if *cmp != Cmp::Eq {
                return true;
            }
            let mut r = a.clone();
            let mut rr = *rhs;
            for (q, qr) in &basis_rows {
                let d: Real = r.iter().zip(q).map(|(x, y)| x * y).sum();
                for (x, y) in r.iter_mut().zip(q) {
                    *x -= d * y;
                }
                rr -= d * qr;
            }
            let nr = r.iter().map(|x| x * x).sum::<Real>().sqrt();
            if nr > 1e-9 {
                basis_rows.push((r.iter().map(|x| x / nr).collect(), rr / nr));
                true
            } else {
                if rr.abs() > 1e-7 {
                    inconsistent = true;
                }
                false
            }
        });
        for (a, cmp, rhs) in rows.iter_mut() {
            if *rhs < 0.0 {
                for v in a.iter_mut() {
                    *v = -*v;
                }
                *rhs = -*rhs;
                *cmp = match *cmp {
                    Cmp::Le => Cmp::Ge,
                    Cmp::Ge => Cmp::Le,
                    Cmp::Eq => Cmp::Eq,
                };
            }
        }
        let m = rows.len();
        let nslack = rows.iter().filter(|r| r.1 != Cmp::Eq).count();
        let nart = rows.iter().filter(|r| r.1 != Cmp::Le).count();
        let ncols = ny + nslack;
        let width = ncols + nart + 1;
        let mut tab = vec![0.0; (m + 1) * width];
        let mut basis = vec![0; m];
        let (mut s, mut art) = (ny, ncols);
        for (i, (a, cmp, rhs)) in rows.iter().enumerate() {
            let row = &mut tab[i * width..(i + 1) * width];
            row[..ny].copy_from_slice(a);
            row[width - 1] = *rhs;
            match cmp {
                Cmp::Le => {
                    row[s] = 1.0;
                    basis[i] = s;
                    s += 1;
                }
                Cmp::Ge => {
                    row[s] = -1.0;
                    s += 1;
                    row[art] = 1.0;
                    basis[i] = art;
                    art += 1;
                }
                Cmp::Eq => {
                    row[art] = 1.0;
                    basis[i] = art;
                    art += 1;
                }
            }
        }
        let eps = 1e-10 * scale.max(1.0);
        let mut me = DenseSimplex {
            n,
            map,
            ncols,
            width,
            rows: m,
            tab,
            basis,
            feasible: false,
            eps,
        };
        // Phase 1: minimise the sum of artificials.
        let mut cost = vec![0.0; width - 1];
        for c in cost.iter_mut().skip(ncols) {
            *c = 1.0;
        }
        me.set_objective(&cost);
        let _ = me.iterate(width - 1);
        let infeas = -me.tab[m * width + width - 1];
        me.feasible = !inconsistent && infeas <= 1e-9 * (1.0 + scale);
        if me.feasible {
            // Drive artificials out of the basis where possible.
            for i in 0..m {
                if me.basis[i] >= ncols {
                    if let Some(j) = (0..ncols).find(|&j| me.tab[i * width + j].abs() > 1e-9) {
                        me.pivot(i, j);
                    }
                }
            }
        }
        me
    }

    /// Whether the constraints are feasible.
    pub fn is_feasible(&self) -> bool {
        self.feasible
    }

    fn pivot(&mut self, r: usize, c: usize) {
        let w = self.width;
        let p = self.tab[r * w + c];
        let inv = 1.0 / p;
        for j in 0..w {
            self.tab[r * w + j] *= inv;
        }
        self.tab[r * w + c] = 1.0;
        let (before, rest) = self.tab.split_at_mut(r * w);
        let (prow, after) = rest.split_at_mut(w);
        for row in before.chunks_exact_mut(w).chain(after.chunks_exact_mut(w)) {
            let f = row[c];
            if f != 0.0 {
                for j in 0..w {
                    row[j] -= f * prow[j];
                }
                row[c] = 0.0;
            }
        }
        self.basis[r] = c;
    }

    /// Load reduced costs for `cost` (over all columns but the rhs).
    fn set_objective(&mut self, cost: &[Real]) {
        let w = self.width;
        let m = self.rows;
        let (body, obj) = self.tab.split_at_mut(m * w);
        obj[..w - 1].copy_from_slice(cost);
        obj[w - 1] = 0.0;
        for i in 0..m {
            let cb = if self.basis[i] < cost.len() {
                cost[self.basis[i]]
            } else {
                0.0
            };
            if cb != 0.0 {
                let row = &body[i * w..(i + 1) * w];
                for j in 0..w {
                    obj[j] -= cb * row[j];
                }
            }
        }
    }

    /// Simplex iterations on columns `< limit`; `false` when unbounded.
    fn iterate(&mut self, limit: usize) -> bool {
        let w = self.width;
        let m = self.rows;
        // Rows start scaled to unit size, so an absolute pivot threshold
        // keeps eliminated (redundant) rows, whose entries are round-off,
        // from ever becoming pivot rows.
        let piv_tol = 1e-9;
        let mut guard = 0;
        loop {
            guard += 1;
            if guard > 50_000 {
                return true;
            }
            let obj = &self.tab[m * w..(m + 1) * w];
            let Some(c) = (0..limit).find(|&j| obj[j] < -self.eps) else {
                return true;
            };
            // Ratio test; among (nearly) tied rows take the largest pivot.
            let mut min_ratio = Real::INFINITY;
            for i in 0..m {
                let a = self.tab[i * w + c];
                if a > piv_tol {
                    min_ratio = min_ratio.min(self.tab[i * w + w - 1].max(0.0) / a);
                }
            }
            if !min_ratio.is_finite() {
                return false;
            }
            let slack = 1e-12 * (1.0 + min_ratio.abs());
            let mut best: Option<(Real, usize)> = None;
            for i in 0..m {
                let a = self.tab[i * w + c];
                if a > piv_tol && self.tab[i * w + w - 1].max(0.0) / a <= min_ratio + slack {
                    let better = match best {
                        None => true,
                        Some((ba, bi)) => {
                            a > ba * (1.0 + 1e-9)
                                || (a >= ba * (1.0 - 1e-9) && self.basis[i] < self.basis[bi])
                        }
                    };
                    if better {
                        best = Some((a, i));
                    }
                }
            }
            let (_, r) = best.expect("a row attains the minimum ratio");
            self.pivot(r, c);
        }
    }

    /// Optimise `objective` (over the original variables; `maximize`
    /// flips the sense) from the current basis.
    pub fn optimize(&mut self, objective: &[Real], maximize: bool) -> LpOutcome {
        if !self.feasible {
            return LpOutcome::Infeasible;
        }
        let sgn = if maximize { -1.0 } else { 1.0 };
        let mut cost = vec![0.0; self.width - 1];
        for (j, &c) in objective.iter().enumerate().take(self.n) {
            match self.map[j] {
                VarMap::Shifted { sign, col, .. } => cost[col] += sgn * c * sign,
                VarMap::Free { col } => {
                    cost[col] += sgn * c;
                    cost[col + 1] -= sgn * c;
                }
            }
        }
        self.set_objective(&cost);
        if !self.iterate(self.ncols) {
            return LpOutcome::Unbounded;
        }
        let x = self.solution();
        let value = objective.iter().zip(&x).map(|(c, v)| c * v).sum();
        LpOutcome::Optimal { x, value }
    }

    /// The current basic solution in the original variables.
    pub fn solution(&self) -> Vec<Real> {
        let w = self.width;
        let mut y = vec![0.0; self.ncols];
        for i in 0..self.rows {
            if self.basis[i] < self.ncols {
                y[self.basis[i]] = self.tab[i * w + w - 1];
            }
        }
        self.map
            .iter()
            .map(|m| match *m {
                VarMap::Shifted { offset, sign, col } => offset + sign * y[col],
                VarMap::Free { col } => y[col] - y[col + 1],
            })
            .collect()
    }
}
