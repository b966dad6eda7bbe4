//! Small linear programs (feasibility and optimum) on top of `good_lp`,
//! and the projection of a polytope onto a coordinate plane (§3.4.1).
//!
//! Backends: [`LpBackend::Dense`], the crate's own dense two-phase simplex
//! ([`DenseSimplex`], the default: fastest on these tiny problems);
//! `microlp` and `clarabel` through `good_lp`, kept as references (the
//! tests compare all three).

mod projection;
mod simplex;

pub use projection::{project_polytope, Projection2};
pub use simplex::DenseSimplex;

use crate::math::Real;
use good_lp::{
    variable, Expression, ProblemVariables, ResolutionError, Solution, SolverModel, Variable,
};
use serde::{Deserialize, Serialize};

/// The sense of a linear constraint.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum Cmp {
    /// `a·x ≤ b`
    Le,
    /// `a·x ≥ b`
    Ge,
    /// `a·x = b`
    Eq,
}

/// A sparse linear constraint `Σ coeffs · x  cmp  rhs`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LinearConstraint {
    /// `(variable index, coefficient)` pairs.
    pub coeffs: Vec<(usize, Real)>,
    /// Comparison.
    pub cmp: Cmp,
    /// Right-hand side.
    pub rhs: Real,
}

/// Which solver runs the program.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum LpBackend {
    /// The built-in dense simplex (the default).
    Dense,
    /// `microlp` through `good_lp`.
    MicroLp,
    /// `clarabel`, an interior-point conic solver (for cross-checks).
    Clarabel,
}

/// The result of solving a linear program.
#[derive(Clone, Debug, PartialEq)]
pub enum LpOutcome {
    /// An optimal point and the objective value there.
    Optimal {
        /// The optimal point.
        x: Vec<Real>,
        /// The objective value.
        value: Real,
    },
    /// No point satisfies the constraints.
    Infeasible,
    /// The objective is unbounded.
    Unbounded,
    /// The solver failed (numerical trouble).
    Failed(String),
}

impl LpOutcome {
    /// The optimal point, if any.
    pub fn point(&self) -> Option<&[Real]> {
        match self {
            LpOutcome::Optimal { x, .. } => Some(x),
            _ => None,
        }
    }
    /// The optimal value, if any.
    pub fn value(&self) -> Option<Real> {
        match self {
            LpOutcome::Optimal { value, .. } => Some(*value),
            _ => None,
        }
    }
}

/// A linear program over `n` real variables: bounds, sparse constraints and
/// a linear objective (zero objective for a pure feasibility problem).
///
/// ```
/// use ics_core::lp::{Cmp, LinearProgram};
/// // maximise x + 2y  s.t.  x + y ≤ 4,  x ≥ 0,  0 ≤ y ≤ 3
/// let mut lp = LinearProgram::new(2);
/// lp.set_bounds(0, 0.0, f64::INFINITY);
/// lp.set_bounds(1, 0.0, 3.0);
/// lp.add(vec![(0, 1.0), (1, 1.0)], Cmp::Le, 4.0);
/// lp.maximize(vec![1.0, 2.0]);
/// let v = lp.solve().value().unwrap();
/// assert!((v - 7.0).abs() < 1e-9);
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct LinearProgram {
    /// Lower bounds (may be `-∞`).
    pub lower: Vec<Real>,
    /// Upper bounds (may be `+∞`).
    pub upper: Vec<Real>,
    /// Constraints.
    pub rows: Vec<LinearConstraint>,
    /// Objective coefficients.
    pub objective: Vec<Real>,
    /// `true` to maximise, `false` to minimise.
    pub maximize: bool,
}

impl LinearProgram {
    /// `n` free variables, no constraints, zero objective.
    pub fn new(n: usize) -> Self {
        LinearProgram {
            lower: vec![Real::NEG_INFINITY; n],
            upper: vec![Real::INFINITY; n],
            rows: Vec::new(),
            objective: vec![0.0; n],
            maximize: false,
        }
    }
    /// Number of variables.
    pub fn num_vars(&self) -> usize {
        self.lower.len()
    }
    /// Set the bounds of variable `i`.
    pub fn set_bounds(&mut self, i: usize, lo: Real, hi: Real) {
        self.lower[i] = lo;
        self.upper[i] = hi;
    }
    /// Add a constraint.
    pub fn add(&mut self, coeffs: Vec<(usize, Real)>, cmp: Cmp, rhs: Real) {
        self.rows.push(LinearConstraint { coeffs, cmp, rhs });
    }
    /// Add a dense constraint `a · x cmp rhs`.
    pub fn add_dense(&mut self, a: &[Real], cmp: Cmp, rhs: Real) {
        let coeffs = a
            .iter()
            .enumerate()
            .filter(|(_, v)| **v != 0.0)
            .map(|(i, v)| (i, *v))
            .collect();
        self.add(coeffs, cmp, rhs);
    }
    /// Maximise `c · x`.
    pub fn maximize(&mut self, c: Vec<Real>) {
        self.objective = c;
        self.maximize = true;
    }
    /// Minimise `c · x`.
    pub fn minimize(&mut self, c: Vec<Real>) {
        self.objective = c;
        self.maximize = false;
    }
    /// Solve with the default backend ([`LpBackend::Dense`]).
    pub fn solve(&self) -> LpOutcome {
        self.solve_with(LpBackend::Dense)
    }
    /// Whether the constraints admit a point.
    pub fn is_feasible(&self) -> bool {
        DenseSimplex::new(self).is_feasible()
    }
    /// Largest violation of the constraints and bounds at `x`.
    pub fn violation(&self, x: &[Real]) -> Real {
        let mut v: Real = 0.0;
        for i in 0..self.num_vars() {
            v = v.max(self.lower[i] - x[i]).max(x[i] - self.upper[i]);
        }
        for r in &self.rows {
            let s: Real = r.coeffs.iter().map(|&(i, c)| c * x[i]).sum();
            let d = match r.cmp {
                Cmp::Le => s - r.rhs,
                Cmp::Ge => r.rhs - s,
                Cmp::Eq => (s - r.rhs).abs(),
            };
            v = v.max(d);
        }
        v
    }
    /// Solve with a chosen backend.
    pub fn solve_with(&self, backend: LpBackend) -> LpOutcome {
        if backend == LpBackend::Dense {
            return DenseSimplex::new(self).optimize(&self.objective, self.maximize);
        }
        let n = self.num_vars();
        let mut vars = ProblemVariables::new();
        let xs: Vec<Variable> = (0..n)
            .map(|i| {
                let mut d = variable();
                if self.lower[i].is_finite() {
                    d = d.min(self.lower[i]);
                }
                if self.upper[i].is_finite() {
                    d = d.max(self.upper[i]);
                }
                vars.add(d)
            })
            .collect();
        let mut obj = Expression::with_capacity(n);
        for (i, &c) in self.objective.iter().enumerate() {
            if c != 0.0 {
                obj.add_mul(c, xs[i]);
            }
        }
        let problem = if self.maximize {
            vars.maximise(obj.clone())
        } else {
            vars.minimise(obj.clone())
        };
        let constraints: Vec<good_lp::Constraint> = self
            .rows
            .iter()
            .map(|r| {
                let mut e = Expression::with_capacity(r.coeffs.len());
                for &(i, c) in &r.coeffs {
                    e.add_mul(c, xs[i]);
                }
                match r.cmp {
                    Cmp::Le => e.leq(r.rhs),
                    Cmp::Ge => e.geq(r.rhs),
                    Cmp::Eq => e.eq(r.rhs),
                }
            })
            .collect();
        let res: Result<Vec<Real>, ResolutionError> = match backend {
            LpBackend::MicroLp => {
                let mut m = problem.using(good_lp::microlp);
                for c in constraints {
                    m = m.with(c);
                }
                m.solve().map(|s| xs.iter().map(|v| s.value(*v)).collect())
            }
            LpBackend::Dense => unreachable!("handled above"),
            LpBackend::Clarabel => {
                let mut m = problem.using(good_lp::clarabel);
                m.settings()
                    .tol_feas(1e-10)
                    .tol_gap_abs(1e-10)
                    .tol_gap_rel(1e-10);
                for c in constraints {
                    m = m.with(c);
                }
                m.solve().map(|s| xs.iter().map(|v| s.value(*v)).collect())
            }
        };
        match res {
            Ok(x) => {
                let value = self.objective.iter().zip(&x).map(|(c, v)| c * v).sum();
                LpOutcome::Optimal { x, value }
            }
            Err(ResolutionError::Infeasible) => LpOutcome::Infeasible,
            Err(ResolutionError::Unbounded) => LpOutcome::Unbounded,
            Err(e) => LpOutcome::Failed(e.to_string()),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn backends_agree_on_small_lps() {
        let mut rng = crate::rng::SplitMix64::new(5);
        for _ in 0..30 {
            let n = 3;
            let mut lp = LinearProgram::new(n);
            for i in 0..n {
                lp.set_bounds(i, -2.0, 2.0);
            }
            for _ in 0..4 {
                let a: Vec<f64> = (0..n).map(|_| rng.uniform(-1.0, 1.0)).collect();
                lp.add_dense(&a, Cmp::Le, rng.uniform(-0.5, 1.0));
            }
            lp.maximize((0..n).map(|_| rng.uniform(-1.0, 1.0)).collect());
            let a = lp.solve_with(LpBackend::MicroLp);
            let b = lp.solve_with(LpBackend::Clarabel);
            let d = lp.solve_with(LpBackend::Dense);
            match (&a, &d) {
                (LpOutcome::Optimal { value: va, .. }, LpOutcome::Optimal { value: vd, x }) => {
                    assert!((va - vd).abs() < 1e-7, "dense {vd} vs microlp {va}");
                    assert!(lp.violation(x) < 1e-9);
                }
                (LpOutcome::Infeasible, LpOutcome::Infeasible)
                | (LpOutcome::Unbounded, LpOutcome::Unbounded) => {}
                _ => panic!("dense {d:?} vs microlp {a:?}"),
            }
            match (&a, &b) {
                (LpOutcome::Optimal { value: va, x }, LpOutcome::Optimal { value: vb, .. }) => {
                    assert!((va - vb).abs() < 1e-6, "{va} vs {vb}");
                    assert!(lp.violation(x) < 1e-9);
                }
                (LpOutcome::Infeasible, LpOutcome::Infeasible) => {}
                (LpOutcome::Infeasible, _) | (_, LpOutcome::Infeasible) => {
                    // Clarabel may report near-infeasible problems differently;
                    // require microlp's verdict to be verifiable.
                    if let LpOutcome::Optimal { x, .. } = &a {
                        assert!(lp.violation(x) < 1e-9);
                    }
                }
                _ => panic!("unexpected outcomes {a:?} {b:?}"),
            }
        }
    }

    #[test]
    fn infeasible_and_unbounded() {
        let mut lp = LinearProgram::new(1);
        lp.add(vec![(0, 1.0)], Cmp::Ge, 2.0);
        lp.add(vec![(0, 1.0)], Cmp::Le, 1.0);
        assert_eq!(lp.solve(), LpOutcome::Infeasible);
        assert_eq!(lp.solve_with(LpBackend::MicroLp), LpOutcome::Infeasible);
        assert!(!lp.is_feasible());
        let mut lp = LinearProgram::new(1);
        lp.add(vec![(0, 1.0)], Cmp::Ge, 2.0);
        lp.maximize(vec![1.0]);
        assert_eq!(lp.solve(), LpOutcome::Unbounded);
        assert_eq!(lp.solve_with(LpBackend::MicroLp), LpOutcome::Unbounded);
    }
}
