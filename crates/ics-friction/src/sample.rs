//! The independent check of the issue: whether an equilibrium exists at a
//! given configuration, decided by sampling force directions inside the
//! friction cones (no LP, no closed form). Used by the tests; slow.

use crate::equilibrium::Contact;
use ics_core::math::{cross2, rotate2, Point2, Real, Vector2};

/// The direction angles sampled in `[−α_f, α_f]`.
fn grid(alpha_f: Real, steps: usize) -> Vec<Real> {
    if alpha_f == 0.0 || steps < 2 {
        return vec![0.0];
    }
    (0..steps)
        .map(|k| -alpha_f + 2.0 * alpha_f * k as Real / (steps - 1) as Real)
        .collect()
}

/// Three contacts, no support friction (W = 0): samples the directions
/// `d_i = R(φ_i) n_i` on a `steps³` grid. For each triple the force balance
/// fixes the magnitudes up to scale (`λ = (d_1 × d_2, d_2 × d_0, d_0 × d_1)`);
/// triples with all `λ_i > 0` are admissible and have a moment residual
/// `Σ λ_i (p_i × d_i)`. The cube of directions is connected, so when every
/// triple is admissible an equilibrium exists iff the residual takes both
/// signs (or zero) over the samples. Returns `None` when some triple is not
/// admissible (the test does not apply), else the decision.
pub fn three_contacts_w0(contacts: &[Contact; 3], alpha_f: Real, steps: usize) -> Option<bool> {
    let g = grid(alpha_f, steps);
    let (mut lo, mut hi) = (Real::INFINITY, Real::NEG_INFINITY);
    for &a in &g {
        let d0 = rotate2(&contacts[0].normal, a);
        for &b in &g {
            let d1 = rotate2(&contacts[1].normal, b);
            for &c in &g {
                let d2 = rotate2(&contacts[2].normal, c);
                let l = [cross2(&d1, &d2), cross2(&d2, &d0), cross2(&d0, &d1)];
                if !l.iter().all(|&x| x > 0.0) {
                    return None;
                }
                let s: Real = l.iter().sum();
                let o = contacts[0].point;
                let m = (l[0] * cross2(&(contacts[0].point - o), &d0)
                    + l[1] * cross2(&(contacts[1].point - o), &d1)
                    + l[2] * cross2(&(contacts[2].point - o), &d2))
                    / s;
                lo = lo.min(m);
                hi = hi.max(m);
            }
        }
    }
    Some(lo <= 0.0 && 0.0 <= hi)
}

/// Three contacts with support friction (thesis §7.3.3, the exact disc
/// S_W): robot 0 pushes with normal force `force`, so its force is
/// `force / cos φ_0 · R(φ_0) n_0`; for each sampled direction triple the
/// magnitudes `λ_1, λ_2 ≥ 0` of the other two forces lie on a segment or
/// ray (the moment about the centre of pressure must vanish), and the
/// support force `f_f = −(f_0 + λ_1 d_1 + λ_2 d_2)` of least magnitude on it
/// is found in closed form. An equilibrium is found when `|f_f| ≤ w`.
/// Sampling can only find equilibria, never miss one that is far from the
/// boundary: `true` is certain, `false` is certain away from the boundary.
pub fn three_contacts(
    contacts: &[Contact; 3],
    alpha_f: Real,
    force: Real,
    centre: &Point2,
    w: Real,
    steps: usize,
) -> bool {
    let g = grid(alpha_f, steps);
    for &a in &g {
        let d0 = rotate2(&contacts[0].normal, a);
        let f0 = d0 * (force / a.cos());
        let m0 = cross2(&(contacts[0].point - centre), &f0);
        for &b in &g {
            let d1 = rotate2(&contacts[1].normal, b);
            let m1 = cross2(&(contacts[1].point - centre), &d1);
            for &c in &g {
                let d2 = rotate2(&contacts[2].normal, c);
                let m2 = cross2(&(contacts[2].point - centre), &d2);
                if least_support(&f0, m0, &d1, m1, &d2, m2).is_some_and(|f| f <= w) {
                    return true;
                }
            }
        }
    }
    false
}

/// `min |f0 + λ1 d1 + λ2 d2|` over `λ ≥ 0` with `m0 + λ1 m1 + λ2 m2 = 0`.
fn least_support(
    f0: &Vector2,
    m0: Real,
    d1: &Vector2,
    m1: Real,
    d2: &Vector2,
    m2: Real,
) -> Option<Real> {
    // Parametrize by the λ whose moment coefficient is larger.
    let (fa, ma, da, mb, db) = if m2.abs() >= m1.abs() {
        (f0, m0, d2, m1, d1)
    } else {
        (f0, m0, d1, m2, d2)
    };
    let mm = if m2.abs() >= m1.abs() { m2 } else { m1 };
    if mm.abs() < 1e-15 {
        // No λ affects the moment: it must vanish already.
        if m0.abs() > 1e-12 {
            return None;
        }
        return Some(min_cone2(f0, d1, d2));
    }
    // λ_a = −(ma + λ_b mb)/mm ≥ 0, λ_b ≥ 0.
    // f = fa − (ma/mm) da + λ_b (db − (mb/mm) da) = A + λ_b B.
    let a = fa - da * (ma / mm);
    let b = db - da * (mb / mm);
    // Constraint: −(ma + λ_b mb)/mm ≥ 0  ⇔  (ma + λ_b mb)·sign(mm) ≤ 0.
    let s = mm.signum();
    let (p, q) = (ma * s, mb * s); // p + λ q ≤ 0
    let (mut lo, mut hi) = (0.0, Real::INFINITY);
    if q.abs() < 1e-300 {
        if p > 0.0 {
            return None;
        }
    } else if q > 0.0 {
        hi = -p / q;
    } else {
        lo = Real::max(lo, -p / q);
    }
    if lo > hi {
        return None;
    }
    let bb = b.norm_squared();
    let t = if bb > 0.0 { -a.dot(&b) / bb } else { 0.0 };
    let t = t.clamp(lo, hi);
    Some((a + b * t).norm())
}

/// `min |f0 + λ1 d1 + λ2 d2|` over `λ ≥ 0` (distance from −f0 to the cone).
fn min_cone2(f0: &Vector2, d1: &Vector2, d2: &Vector2) -> Real {
    let mut best = f0.norm();
    for d in [d1, d2] {
        let t = (-f0.dot(d) / d.norm_squared()).max(0.0);
        best = best.min((f0 + d * t).norm());
    }
    // −f0 inside the cone spanned by d1, d2.
    let det = cross2(d1, d2);
    if det.abs() > 1e-15 {
        let x = -f0;
        let l1 = cross2(&x, d2) / det;
        let l2 = cross2(d1, &x) / det;
        if l1 >= 0.0 && l2 >= 0.0 {
            best = 0.0;
        }
    }
    best
}
