//! Random four-contact equilibria, shared by tests and benchmarks.

use crate::math::{Real, Vector3};
use crate::rng::SplitMix64;

/// A random four-contact essential equilibrium: unit normals `n` that
/// positively span R³ with weights `λ` (`Σ λ_i n_i = 0`, unnormalized,
/// each at least 0.2), and points `p` in the torque balance
/// `Σ λ_i p_i × n_i = 0`, coordinates in about `[−1, 1]`.
///
/// ```
/// use ics_core::mobility::random_equilibrium;
/// use ics_core::rng::SplitMix64;
/// let (n, l, p) = random_equilibrium(&mut SplitMix64::new(1));
/// let f: ics_core::math::Vector3 = (0..4).map(|i| n[i] * l[i]).sum();
/// let t: ics_core::math::Vector3 = (0..4).map(|i| p[i].cross(&n[i]) * l[i]).sum();
/// assert!(f.norm() < 1e-12 && t.norm() < 1e-12);
/// ```
pub fn random_equilibrium(rng: &mut SplitMix64) -> ([Vector3; 4], [Real; 4], [Vector3; 4]) {
    loop {
        let n1 = rng.unit3();
        let n2 = rng.unit3();
        let n3 = rng.unit3();
        let (a, b, c) = (
            rng.uniform(0.2, 1.0),
            rng.uniform(0.2, 1.0),
            rng.uniform(0.2, 1.0),
        );
        let s = n1 * a + n2 * b + n3 * c;
        let l4 = s.norm();
        if l4 < 0.2 || n1.cross(&n2).dot(&n3).abs() < 0.1 {
            continue;
        }
        let n4 = -s / l4;
        let pt = |rng: &mut SplitMix64| {
            Vector3::new(
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
            )
        };
        let p1 = pt(rng);
        let p2 = pt(rng);
        let mut p3 = pt(rng);
        let tau = |p3: &Vector3| p1.cross(&n1) * a + p2.cross(&n2) * b + p3.cross(&n3) * c;
        let d = pt(rng);
        let den = c * d.cross(&n3).dot(&n4);
        if den.abs() < 0.05 {
            continue;
        }
        // Move p3 along d to cancel the torque's n4 component, then put p4
        // on the line that cancels the rest: (p4 × n4) λ4 = −τ.
        p3 += d * (-tau(&p3).dot(&n4) / den);
        let q = -tau(&p3) / l4;
        let p4 = n4.cross(&q) + n4 * rng.uniform(-1.0, 1.0);
        return ([n1, n2, n3, n4], [a, b, c, l4], [p1, p2, p3, p4]);
    }
}
