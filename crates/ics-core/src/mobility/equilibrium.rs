//! Equilibrium, essential equilibrium and closure of a set of wrenches,
//! in any dimension (3 for planar wrenches, 6 for spatial ones).

use crate::lp::{Cmp, LinearProgram, LpOutcome};
use crate::math::Real;
use crate::tolerances::Tolerances;
use nalgebra::{DMatrix, DVector};
use serde::{Deserialize, Serialize};

/// Whether a system of wrenches achieves equilibrium (Definition 2: a
/// non-trivial non-negative combination is zero).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Equilibrium {
    /// Weights `ξ ≥ 0`, `Σ ξ = 1`, with `Σ ξ_i w_i = 0`.
    InEquilibrium {
        /// The weights.
        weights: Vec<Real>,
    },
    /// No such weights; `escape` is a twist with `w_i · t > 0` for every
    /// wrench (Gordan's alternative): it breaks every contact.
    NotInEquilibrium {
        /// The escaping twist (coordinates in the wrenches' dimension).
        escape: Vec<Real>,
    },
}

/// Whether the equilibrium is essential (unique, strictly positive weights).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum EssentialEquilibrium {
    /// The unique weights (all strictly positive, summing to 1).
    Essential {
        /// The weights.
        weights: Vec<Real>,
    },
    /// The wrenches admit no non-trivial zero combination.
    NoDependency,
    /// More than one independent dependency: the weights are not unique.
    NotUnique {
        /// Dimension of the space of dependencies.
        nullity: usize,
    },
    /// The unique dependency has weights of both signs or a zero weight.
    MixedSigns {
        /// The dependency, scaled to sum of absolute values 1.
        dependency: Vec<Real>,
    },
}

/// Whether the wrenches achieve force (equivalently form) closure: the
/// origin strictly inside their convex hull.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Closure {
    /// Closure, with strictly positive weights of a zero combination.
    FormClosure {
        /// Weights (each at least `min_weight`).
        weights: Vec<Real>,
        /// The smallest weight.
        min_weight: Real,
    },
    /// No closure: `twist` has `w_i · t ≥ 0` for every wrench (the
    /// wrenches lie in a closed half-space), and it is non-zero.
    NotClosure {
        /// The witnessing twist.
        twist: Vec<Real>,
    },
}

fn matrix(wrenches: &[Vec<Real>]) -> DMatrix<Real> {
    let m = wrenches[0].len();
    DMatrix::from_fn(m, wrenches.len(), |r, c| wrenches[c][r])
}

fn scale_of(w: &DMatrix<Real>) -> Real {
    w.iter().fold(0.0, |a: Real, v| a.max(v.abs())).max(1e-300)
}

/// The equilibrium LP: weights `ξ ≥ 0`, `Σ ξ = 1`, `Σ ξ_i w_i = 0`.
///
/// ```
/// use ics_core::mobility::{equilibrium, Equilibrium};
/// use ics_core::Tolerances;
/// // Two opposite planar forces on the same line balance.
/// let w = vec![vec![1.0, 0.0, 0.0], vec![-1.0, 0.0, 0.0]];
/// match equilibrium(&w, &Tolerances::default()) {
///     Equilibrium::InEquilibrium { weights } => assert!((weights[0] - 0.5).abs() < 1e-9),
///     e => panic!("{e:?}"),
/// }
/// ```
pub fn equilibrium(wrenches: &[Vec<Real>], tol: &Tolerances) -> Equilibrium {
    let d = wrenches.len();
    let m = wrenches[0].len();
    let mut lp = LinearProgram::new(d);
    for i in 0..d {
        lp.set_bounds(i, 0.0, Real::INFINITY);
    }
    lp.add((0..d).map(|i| (i, 1.0)).collect(), Cmp::Eq, 1.0);
    for r in 0..m {
        lp.add((0..d).map(|i| (i, wrenches[i][r])).collect(), Cmp::Eq, 0.0);
    }
    if let LpOutcome::Optimal { x, .. } = lp.solve() {
        let scale = scale_of(&matrix(wrenches));
        let w = matrix(wrenches) * DVector::from_vec(x.clone());
        if w.amax() <= tol.lp.max(1e-9) * scale * 10.0 {
            return Equilibrium::InEquilibrium { weights: x };
        }
    }
    match first_order_escape(wrenches, tol) {
        Some(t) => Equilibrium::NotInEquilibrium { escape: t },
        None => {
            // Numerically borderline: the LP said infeasible but no strict
            // escape exists. Report the least-violating weights via the
            // max–min LP.
            let (weights, _) =
                max_min_equilibrium(wrenches).unwrap_or((vec![1.0 / d as Real; d], 0.0));
            Equilibrium::InEquilibrium { weights }
        }
    }
}

/// A twist `t` (max-norm 1) maximising `min_i w_i · t`, returned when that
/// minimum is strictly positive: every contact breaks.
pub fn first_order_escape(wrenches: &[Vec<Real>], tol: &Tolerances) -> Option<Vec<Real>> {
    let d = wrenches.len();
    let m = wrenches[0].len();
    let mut lp = LinearProgram::new(m + 1);
    for k in 0..m {
        lp.set_bounds(k, -1.0, 1.0);
    }
    lp.set_bounds(m, Real::NEG_INFINITY, 1.0);
    for w in wrenches.iter().take(d) {
        let mut c: Vec<(usize, Real)> = (0..m).map(|k| (k, w[k])).collect();
        c.push((m, -1.0));
        lp.add(c, Cmp::Ge, 0.0);
    }
    let mut obj = vec![0.0; m + 1];
    obj[m] = 1.0;
    lp.maximize(obj);
    let x = lp.solve().point()?.to_vec();
    let scale = scale_of(&matrix(wrenches));
    (x[m] > tol.lp.max(1e-9) * scale * 100.0).then(|| x[..m].to_vec())
}

/// The LP `max s` subject to `ξ_i ≥ s`, `Σ ξ = 1`, `Σ ξ_i w_i = 0`:
/// the most strictly positive equilibrium, with its smallest weight `s`.
pub fn max_min_equilibrium(wrenches: &[Vec<Real>]) -> Option<(Vec<Real>, Real)> {
    let d = wrenches.len();
    let m = wrenches[0].len();
    let mut lp = LinearProgram::new(d + 1);
    for i in 0..d {
        lp.set_bounds(i, 0.0, Real::INFINITY);
        lp.add(vec![(i, 1.0), (d, -1.0)], Cmp::Ge, 0.0);
    }
    lp.add((0..d).map(|i| (i, 1.0)).collect(), Cmp::Eq, 1.0);
    for r in 0..m {
        lp.add((0..d).map(|i| (i, wrenches[i][r])).collect(), Cmp::Eq, 0.0);
    }
    let mut obj = vec![0.0; d + 1];
    obj[d] = 1.0;
    lp.maximize(obj);
    let x = lp.solve().point()?.to_vec();
    Some((x[..d].to_vec(), x[d]))
}

/// Numerical rank and an orthonormal basis of the null space of `a`
/// (columns), from the eigen-decomposition of `aᵀa`.
pub(crate) fn null_space(a: &DMatrix<Real>, rel_tol: Real) -> (usize, DMatrix<Real>) {
    let ncols = a.ncols();
    if ncols == 0 {
        // No unknowns (e.g. an empty reciprocal space): an empty basis.
        return (0, DMatrix::zeros(0, 0));
    }
    let ata = a.transpose() * a;
    let eig = nalgebra::SymmetricEigen::new(ata);
    let max = eig
        .eigenvalues
        .iter()
        .fold(0.0, |m: Real, v| m.max(v.abs()))
        .max(1e-300);
    let null: Vec<usize> = (0..ncols)
        .filter(|&i| eig.eigenvalues[i].abs() <= rel_tol * max)
        .collect();
    let mut basis = DMatrix::zeros(ncols, null.len());
    for (c, &i) in null.iter().enumerate() {
        basis.set_column(c, &eig.eigenvectors.column(i));
    }
    (ncols - null.len(), basis)
}

/// Essential equilibrium: the wrenches have exactly one linear dependency
/// and its coefficients are all strictly of one sign (§3.4.1).
///
/// ```
/// use ics_core::mobility::{essential_equilibrium, EssentialEquilibrium};
/// use ics_core::Tolerances;
/// // Three planar unit forces at 120° through a common point.
/// let s = 3f64.sqrt() / 2.0;
/// let w = vec![vec![1.0, 0.0, 0.0], vec![-0.5, s, 0.0], vec![-0.5, -s, 0.0]];
/// let e = essential_equilibrium(&w, &Tolerances::default());
/// let EssentialEquilibrium::Essential { weights } = e else { panic!() };
/// assert!(weights.iter().all(|x| (x - 1.0 / 3.0).abs() < 1e-12));
/// ```
pub fn essential_equilibrium(wrenches: &[Vec<Real>], tol: &Tolerances) -> EssentialEquilibrium {
    let w = matrix(wrenches);
    let (_, null) = null_space(&w, tol.eigen.max(1e-12) * 10.0);
    match null.ncols() {
        0 => EssentialEquilibrium::NoDependency,
        1 => {
            let mut v: Vec<Real> = null.column(0).iter().copied().collect();
            let s: Real = v.iter().sum();
            let l1: Real = v.iter().map(|x| x.abs()).sum();
            if s < 0.0 {
                for x in v.iter_mut() {
                    *x = -*x;
                }
            }
            let min = v.iter().fold(Real::INFINITY, |m, x| m.min(*x));
            if min > 1e-9 * l1 {
                let total: Real = v.iter().sum();
                EssentialEquilibrium::Essential {
                    weights: v.iter().map(|x| x / total).collect(),
                }
            } else {
                EssentialEquilibrium::MixedSigns {
                    dependency: v.iter().map(|x| x / l1).collect(),
                }
            }
        }
        k => EssentialEquilibrium::NotUnique { nullity: k },
    }
}

/// Force/form closure test: the wrenches positively span their space, i.e.
/// full rank and a strictly positive zero combination (Mishra, Schwartz and
/// Sharir's criterion quoted in §2.2).
///
/// ```
/// use ics_core::mobility::{closure, Closure};
/// use ics_core::Tolerances;
/// // Four planar forces cannot have closure when all point into a half-plane.
/// let w = vec![vec![1.0, 0.0, 0.0], vec![0.0, 1.0, 0.0], vec![1.0, 1.0, 1.0], vec![0.5, 0.2, -1.0]];
/// assert!(matches!(closure(&w, &Tolerances::default()), Closure::NotClosure { .. }));
/// ```
pub fn closure(wrenches: &[Vec<Real>], tol: &Tolerances) -> Closure {
    let m = wrenches[0].len();
    let w = matrix(wrenches);
    let (rank, _) = null_space(&w.transpose(), tol.eigen.max(1e-12) * 10.0);
    let scale = scale_of(&w);
    if rank == m {
        if let Some((weights, s)) = max_min_equilibrium(wrenches) {
            if s > 1e-9 {
                let res = (&w * DVector::from_vec(weights.clone())).amax();
                if res <= 1e-8 * scale {
                    return Closure::FormClosure {
                        weights,
                        min_weight: s,
                    };
                }
            }
        }
    } else {
        // A twist reciprocal to every wrench.
        let (_, null_t) = null_space(&w.transpose(), tol.eigen.max(1e-12) * 10.0);
        if null_t.ncols() > 0 {
            return Closure::NotClosure {
                twist: null_t.column(0).iter().copied().collect(),
            };
        }
    }
    // Separating twist: w_i · t ≥ 0, maximise Σ w_i · t, |t|∞ ≤ 1.
    let d = wrenches.len();
    let mut lp = LinearProgram::new(m);
    for k in 0..m {
        lp.set_bounds(k, -1.0, 1.0);
    }
    for wi in wrenches.iter().take(d) {
        lp.add((0..m).map(|k| (k, wi[k])).collect(), Cmp::Ge, 0.0);
    }
    let mut obj = vec![0.0; m];
    for wi in wrenches.iter() {
        for k in 0..m {
            obj[k] += wi[k];
        }
    }
    lp.maximize(obj);
    let twist = lp
        .solve()
        .point()
        .map(|x| x.to_vec())
        .unwrap_or_else(|| vec![0.0; m]);
    Closure::NotClosure { twist }
}
