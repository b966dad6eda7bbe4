//! Uniform samples of the planned regions: the maximum ICS region V(δ*) of
//! a grasp (§4.4.1) and the triangles of a cage of three robots (§5.2).

use ics_core::math::{Point2, Real};
use ics_core::rng::SplitMix64;
use ics_gripper::GraspIcs;

/// A uniform point of the triangle `v`.
pub fn in_triangle(v: &[Point2; 3], rng: &mut SplitMix64) -> Point2 {
    let (mut u, mut w) = (rng.next_f64(), rng.next_f64());
    if u + w > 1.0 {
        u = 1.0 - u;
        w = 1.0 - w;
    }
    v[0] + (v[1] - v[0]) * u + (v[2] - v[0]) * w
}

/// The signed area of a triangle (positive counter-clockwise).
pub fn triangle_area(v: &[Point2; 3]) -> Real {
    0.5 * ((v[1] - v[0]).perp(&(v[2] - v[0])))
}

/// A sampler of configurations `(x, y, θ)` uniform over a region given by
/// its slices: an orientation interval and a triangle per orientation
/// (`None` when the slice is empty). θ is drawn with density proportional
/// to the slice's area by rejection against the largest area seen in a
/// dense pre-scan (a bound that is checked and raised if a draw exceeds
/// it), then `(x, y)` uniformly in the slice.
pub struct SliceSampler<F: Fn(Real) -> Option<[Point2; 3]>> {
    lo: Real,
    hi: Real,
    slice: F,
    bound: Real,
}

impl<F: Fn(Real) -> Option<[Point2; 3]>> SliceSampler<F> {
    /// The sampler of θ ∈ `[lo, hi]` with slices `slice(θ)`.
    pub fn new(lo: Real, hi: Real, slice: F) -> Self {
        let n = 512;
        let bound = (0..=n)
            .filter_map(|k| slice(lo + (hi - lo) * k as Real / n as Real))
            .map(|t| triangle_area(&t).abs())
            .fold(0.0, Real::max);
        SliceSampler {
            lo,
            hi,
            slice,
            bound: bound * 1.05,
        }
    }
    /// One sample `(x, y, θ)`, or `None` when the region looks empty.
    pub fn sample(&mut self, rng: &mut SplitMix64) -> Option<(Point2, Real)> {
        if self.bound <= 0.0 {
            return None;
        }
        for _ in 0..100_000 {
            let th = rng.uniform(self.lo, self.hi);
            let Some(t) = (self.slice)(th) else {
                continue;
            };
            let a = triangle_area(&t).abs();
            if a > self.bound {
                self.bound = a * 1.05;
            }
            if rng.next_f64() * self.bound <= a {
                return Some((in_triangle(&t, rng), th));
            }
        }
        None
    }
}

/// The slices of V(δ) of a grasp's ICS: the triangle `T(δ, θ)` when the
/// three pins can be clear of their planes at θ (`E(δ, θ) ≥ 0`).
pub fn ics_slice(ics: &GraspIcs, delta: Real, theta: Real) -> Option<[Point2; 3]> {
    if ics.sinusoid.eval(delta, theta) < 0.0 {
        return None;
    }
    Some(ics.vertices(delta, theta))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn triangle_samples_are_inside_and_spread() {
        let t = [
            Point2::new(0.0, 0.0),
            Point2::new(2.0, 0.0),
            Point2::new(0.0, 1.0),
        ];
        let mut rng = SplitMix64::new(3);
        let mut near_far_corner = 0;
        for _ in 0..4000 {
            let p = in_triangle(&t, &mut rng);
            assert!(p.x >= 0.0 && p.y >= 0.0 && p.x / 2.0 + p.y <= 1.0 + 1e-12);
            if p.x > 1.5 {
                near_far_corner += 1;
            }
        }
        // The corner x > 1.5 holds 1/16 of the area.
        assert!((near_far_corner as Real / 4000.0 - 1.0 / 16.0).abs() < 0.015);
    }

    #[test]
    fn theta_density_follows_the_slice_area() {
        // Slices grow linearly with θ in [0, 1]: area ∝ θ², so P(θ > 0.5) = 7/8.
        let mut s = SliceSampler::new(0.0, 1.0, |th: Real| {
            (th > 0.0).then(|| {
                [
                    Point2::new(0.0, 0.0),
                    Point2::new(th, 0.0),
                    Point2::new(0.0, th),
                ]
            })
        });
        let mut rng = SplitMix64::new(11);
        let n = 8000;
        let above = (0..n)
            .filter(|_| s.sample(&mut rng).unwrap().1 > 0.5)
            .count();
        assert!((above as Real / n as Real - 7.0 / 8.0).abs() < 0.015);
    }
}
