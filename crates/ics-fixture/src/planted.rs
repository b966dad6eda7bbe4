//! Random pose problems with a known ("planted") solution, shared by the
//! tests and benchmarks.

use crate::pose::PoseProblem;
use ics_core::math::{Matrix3, Point3, Real, Vector3};
use ics_core::rng::SplitMix64;

/// A random problem in essential equilibrium and its planted pose
/// `(R, t, δ)`. `plate2` locators: one (type II) or two (type I).
pub fn planted_problem(seed: u64) -> (PoseProblem, Matrix3, Vector3, Real) {
    let mut rng = SplitMix64::new(seed);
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
        let lam = [a, b, c, l4];
        let pt = |rng: &mut SplitMix64| {
            Vector3::new(
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
                rng.uniform(-1.0, 1.0),
            )
        };
        let p1 = pt(&mut rng);
        let p2 = pt(&mut rng);
        let mut p3 = pt(&mut rng);
        let tau = |p3: &Vector3| p1.cross(&n1) * a + p2.cross(&n2) * b + p3.cross(&n3) * c;
        let d = pt(&mut rng);
        let den = c * d.cross(&n3).dot(&n4);
        if den.abs() < 0.05 {
            continue;
        }
        p3 += d * (-tau(&p3).dot(&n4) / den);
        let q = -tau(&p3) / l4;
        let p4 = n4.cross(&q) + n4 * rng.uniform(-1.0, 1.0);
        let ps = [p1, p2, p3, p4];
        let ns = [n1, n2, n3, n4];
        let total: Real = lam.iter().sum();
        let lambda = lam.map(|l| l / total);
        let offsets = [0, 1, 2, 3].map(|i| ns[i].dot(&ps[i]));
        let rot =
            nalgebra::Rotation3::from_scaled_axis(rng.unit3() * rng.uniform(0.0, 3.1)).into_inner();
        let t = Vector3::new(
            rng.uniform(-2.0, 2.0),
            rng.uniform(-2.0, 2.0),
            rng.uniform(-2.0, 2.0),
        );
        let delta = rng.uniform(0.5, 3.0);
        let two = rng.next_f64() < 0.5;
        let plate2 = [false, false, two, true];
        let base = [0, 1, 2, 3].map(|i| {
            let q = Point3::from(rot * ps[i] + t);
            if plate2[i] {
                q - Vector3::z() * delta
            } else {
                q
            }
        });
        return (
            PoseProblem {
                normals: ns,
                offsets,
                lambda,
                base,
                plate2,
            },
            rot,
            t,
            delta,
        );
    }
}
