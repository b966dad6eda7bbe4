//! Pruning by equilibrium (§4.3.2.1): the polytope of bottom-vertex weights
//! and contact positions satisfying (4.5) and (4.1) is tested for
//! emptiness by LP, then projected onto each pin face's `(u_i, v_i)` to
//! give the sub-face that can take part in an equilibrium.

use crate::frame::Quadruple;
use ics_core::lp::{project_polytope, Cmp, LinearProgram, Projection2};
use ics_core::math::{Point2, Real, Vector3};

/// The equilibrium polytope (4.5)+(4.1) of a quadruple: variables are the
/// bottom-vertex weights `λ_j ≥ −slack` (Σ = 1) followed by `(u_i, v_i)` of
/// the three pin contacts (grown face, object frame), each face relaxed
/// outward by `slack` (so that the pruning stays conservative under
/// rounding: contacts exactly on an edge count as inside).
pub fn equilibrium_polytope(q: &Quadruple, slack: Real) -> LinearProgram {
    let k = q.bottom.polygon.len();
    let mut lp = LinearProgram::new(k + 6);
    for j in 0..k {
        lp.set_bounds(j, -slack, Real::INFINITY);
    }
    lp.add((0..k).map(|j| (j, 1.0)).collect(), Cmp::Eq, 1.0);
    let ew = Vector3::z();
    for row in 0..3 {
        let mut coeffs: Vec<(usize, Real)> = Vec::new();
        for (j, v) in q.bottom.polygon.iter().enumerate() {
            let t = Vector3::new(v.x, v.y, 0.0).cross(&ew);
            coeffs.push((j, t[row]));
        }
        let mut rhs = 0.0;
        for i in 0..3 {
            let p = &q.pins[i];
            let n = p.normal;
            let du = Vector3::new(1.0, 0.0, p.a).cross(&n) * q.mu[i];
            let dv = Vector3::new(0.0, 1.0, p.b).cross(&n) * q.mu[i];
            let c0 = ew.cross(&n) * (p.c * q.mu[i]);
            coeffs.push((k + 2 * i, du[row]));
            coeffs.push((k + 2 * i + 1, dv[row]));
            rhs -= c0[row];
        }
        lp.add(coeffs, Cmp::Eq, rhs);
    }
    for i in 0..3 {
        for h in &q.pins[i].halfplanes {
            lp.add(
                vec![(k + 2 * i, h.normal.x), (k + 2 * i + 1, h.normal.y)],
                Cmp::Ge,
                h.offset - slack,
            );
        }
    }
    lp
}

/// The sub-face of each pin face that can take part in an equilibrium, as
/// a (possibly degenerate) convex polygon in `(u, v)`; `None` when no
/// equilibrium exists for this quadruple. When the LP solver fails on a
/// projection, the whole face is returned for it (pruning must never drop
/// a grasp).
pub fn equilibrium_subfaces(q: &Quadruple, slack: Real) -> Option<[Vec<Point2>; 3]> {
    let lp = equilibrium_polytope(q, slack);
    if !lp.is_feasible() {
        return None;
    }
    let k = q.bottom.polygon.len();
    let mut out: [Vec<Point2>; 3] = Default::default();
    for (i, o) in out.iter_mut().enumerate() {
        *o = match project_polytope(&lp, k + 2 * i, k + 2 * i + 1, slack * 1e-3) {
            Some(Projection2::Empty) => return None,
            Some(p) => p.vertices(),
            None => q.pins[i].polygon.clone(),
        };
    }
    Some(out)
}
