//! Random pose problems with a known ("planted") solution, shared by the
//! tests and benchmarks.

use crate::pose::PoseProblem;
use ics_core::math::{Matrix3, Point3, Real, Vector3};
use ics_core::rng::SplitMix64;

/// A random problem in essential equilibrium and its planted pose
/// `(R, t, δ)`. `plate2` locators: one (type II) or two (type I).
pub fn planted_problem(seed: u64) -> (PoseProblem, Matrix3, Vector3, Real) {
    let mut rng = SplitMix64::new(seed);
    let (ns, lam, ps) = ics_core::mobility::random_equilibrium(&mut rng);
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
    (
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
    )
}
