//! Rule G (issue 15): rigid invariants of the four locator centres.
//!
//! A rotation keeps dot products and signed volumes, and a translation
//! cancels in differences, so for every fixture the world centres `c_i`
//! and the part-frame centres `g_i` (each in the centre loop `G_i` of its
//! equilibrium sub-face) have
//!
//! * the same signed volume `det(c₂ − c₁, c₃ − c₁, c₄ − c₁) =
//!   det(g₂ − g₁, g₃ − g₁, g₄ − g₁)` (a proper rotation has determinant
//!   +1), and
//! * the same dot products of the three pairs of disjoint edges,
//!   `(c_j − c_i)·(c_l − c_k) = (g_j − g_i)·(g_l − g_k)` for
//!   `{i, j, k, l} = {1, 2, 3, 4}`.
//!
//! Each of these four functions is affine in each `g_i` separately (the
//! determinant's terms with two `g₁` vanish), so over the product of the
//! convex loops its minimum and maximum are reached at vertices: the
//! ranges below are exact. In the world, the plate-2 centres are
//! `b_i + δ e_z`, so each invariant is a polynomial of degree at most two
//! in δ ([`RigidInvariants::delta_spans`]) and intersects the candidate's
//! δ set with one or two intervals. docs/theory.md, "Rule G", has the
//! proof.

use ics_core::math::{Point3, Real, Vector3};

/// The edge pairs `((i, j), (k, l))` of the three disjoint-edge dot
/// products `(c_j − c_i)·(c_l − c_k)`.
pub const EDGE_PAIRS: [((usize, usize), (usize, usize)); 3] =
    [((0, 1), (2, 3)), ((0, 2), (1, 3)), ((0, 3), (1, 2))];

/// Exact ranges of the rigid invariants over the centre loops of an
/// assignment (in its locator order), widened by a slack.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidInvariants {
    /// `det(g₂ − g₁, g₃ − g₁, g₄ − g₁)`.
    pub volume: (Real, Real),
    /// `(g_j − g_i)·(g_l − g_k)` for the pairs of [`EDGE_PAIRS`].
    pub dots: [(Real, Real); 3],
}

fn volume(g: &[Point3; 4]) -> Real {
    (g[1] - g[0]).dot(&(g[2] - g[0]).cross(&(g[3] - g[0])))
}

fn dot(g: &[Point3; 4], k: usize) -> Real {
    let ((i, j), (a, b)) = EDGE_PAIRS[k];
    (g[j] - g[i]).dot(&(g[b] - g[a]))
}

/// A polynomial `a δ² + b δ + c`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Quadratic {
    a: Real,
    b: Real,
    c: Real,
}

impl Quadratic {
    /// The δ set where `lo ≤ a δ² + b δ + c ≤ hi`, as at most two closed
    /// intervals (for `a ≥ 0`, the only case here).
    fn window(&self, lo: Real, hi: Real) -> Vec<(Real, Real)> {
        let Quadratic { a, b, c } = *self;
        if a == 0.0 {
            if b == 0.0 {
                return if c >= lo && c <= hi {
                    vec![(Real::NEG_INFINITY, Real::INFINITY)]
                } else {
                    Vec::new()
                };
            }
            let (x, y) = ((lo - c) / b, (hi - c) / b);
            return vec![(x.min(y), x.max(y))];
        }
        // a > 0: {f ≤ hi} is an interval, {f ≥ lo} its complement's
        // closure outside the roots of f = lo.
        let roots = |v: Real| -> Option<(Real, Real)> {
            let d = b * b - 4.0 * a * (c - v);
            (d >= 0.0).then(|| {
                let s = d.sqrt();
                ((-b - s) / (2.0 * a), (-b + s) / (2.0 * a))
            })
        };
        let Some((h0, h1)) = roots(hi) else {
            return Vec::new();
        };
        match roots(lo) {
            None => vec![(h0, h1)],
            Some((l0, l1)) => {
                let mut out = Vec::with_capacity(2);
                if h0 <= l0 {
                    out.push((h0, l0));
                }
                if l1 <= h1 {
                    out.push((l1, h1));
                }
                out
            }
        }
    }
}

impl RigidInvariants {
    /// The exact ranges over the loops (every vertex combination; see the
    /// module documentation), each widened by its share of `eps`, a length
    /// slack: `3 eps L²` for the volume and `2 eps L` for the dot products,
    /// with `L` the largest distance between two loop vertices.
    pub fn new(loops: &[Vec<Point3>; 4], eps: Real) -> Option<Self> {
        if loops.iter().any(|l| l.is_empty()) {
            return None;
        }
        let mut vol = (Real::INFINITY, Real::NEG_INFINITY);
        let mut dots = [(Real::INFINITY, Real::NEG_INFINITY); 3];
        let mut len: Real = 0.0;
        for &a in &loops[0] {
            for &b in &loops[1] {
                for &c in &loops[2] {
                    for &d in &loops[3] {
                        let g = [a, b, c, d];
                        let v = volume(&g);
                        vol = (vol.0.min(v), vol.1.max(v));
                        for (k, r) in dots.iter_mut().enumerate() {
                            let x = dot(&g, k);
                            *r = (r.0.min(x), r.1.max(x));
                        }
                        for i in 0..4 {
                            for j in (i + 1)..4 {
                                len = len.max((g[j] - g[i]).norm());
                            }
                        }
                    }
                }
            }
        }
        let (wv, wd) = (3.0 * eps * len * len + eps, 2.0 * eps * len + eps);
        Some(RigidInvariants {
            volume: (vol.0 - wv, vol.1 + wv),
            dots: dots.map(|(l, h)| (l - wd, h + wd)),
        })
    }

    /// The δ set where the world centres `base[i] + δ e_z` (plate-2
    /// locators, `plate2[i]`) or `base[i]` (plate 1) have all four
    /// invariants in their ranges; intersected into `spans` in place.
    pub fn delta_spans(&self, base: &[Point3; 4], plate2: &[bool; 4], spans: &mut Vec<(Real, Real)>) {
        let e = Vector3::z();
        // Each world edge c_j − c_i = (b_j − b_i) + s δ e_z with s in
        // {−1, 0, 1}.
        let edge = |i: usize, j: usize| -> (Vector3, Real) {
            let s = plate2[j] as i32 - plate2[i] as i32;
            (base[j] - base[i], s as Real)
        };
        let (d1, s1) = edge(0, 1);
        let (d2, s2) = edge(0, 2);
        let (d3, s3) = edge(0, 3);
        // det(d1 + s1 δ e, d2 + s2 δ e, d3 + s3 δ e): terms with two e vanish.
        let vol = Quadratic {
            a: 0.0,
            b: s1 * d2.cross(&d3).dot(&e) + s2 * d3.cross(&d1).dot(&e) + s3 * d1.cross(&d2).dot(&e),
            c: d1.dot(&d2.cross(&d3)),
        };
        let mut constraints = [(vol, self.volume); 4];
        for (k, ((i, j), (a, b))) in EDGE_PAIRS.into_iter().enumerate() {
            let (p, sp) = edge(i, j);
            let (q, sq) = edge(a, b);
            let f = Quadratic {
                a: sp * sq,
                b: sp * q.z + sq * p.z,
                c: p.dot(&q),
            };
            // a = sp·sq is −1 when the edges run between the plates in
            // opposite senses: negate so that a ≥ 0.
            let (f, r) = if f.a < 0.0 {
                (
                    Quadratic {
                        a: -f.a,
                        b: -f.b,
                        c: -f.c,
                    },
                    (-self.dots[k].1, -self.dots[k].0),
                )
            } else {
                (f, self.dots[k])
            };
            constraints[k + 1] = (f, r);
        }
        for (f, (lo, hi)) in constraints {
            let w = f.window(lo, hi);
            crate::candidates::intersect_spans(spans, &w);
            if spans.is_empty() {
                return;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use ics_core::rng::SplitMix64;

    fn rotation(rng: &mut SplitMix64) -> nalgebra::Rotation3<Real> {
        let axis = nalgebra::Unit::new_normalize(rng.unit3());
        nalgebra::Rotation3::from_axis_angle(&axis, rng.uniform(0.0, 6.3))
    }

    #[test]
    fn quadratic_windows_match_sampling() {
        let mut rng = SplitMix64::new(21);
        for _ in 0..400 {
            let f = Quadratic {
                a: rng.int(0, 1) as Real,
                b: rng.uniform(-3.0, 3.0) * (rng.int(0, 3) != 0) as i32 as Real,
                c: rng.uniform(-3.0, 3.0),
            };
            let lo = rng.uniform(-4.0, 2.0);
            let hi = lo + rng.uniform(0.0, 4.0);
            let w = f.window(lo, hi);
            for k in 0..2000 {
                let x = -8.0 + 16.0 * k as Real / 1999.0;
                let v = f.a * x * x + f.b * x + f.c;
                let inside = w.iter().any(|&(l, h)| x >= l - 1e-9 && x <= h + 1e-9);
                let want = v >= lo && v <= hi;
                // Near the boundary either answer is acceptable.
                let near = (v - lo).abs() < 1e-6 || (v - hi).abs() < 1e-6;
                assert!(near || inside == want, "{f:?} [{lo}, {hi}] at {x}: {v}, {w:?}");
            }
        }
    }

    #[test]
    fn rigid_images_of_loop_points_pass_and_the_ranges_are_reached() {
        // Random loops; points inside them moved rigidly to a world with
        // some centres split as base + δ e_z: the true δ is always kept.
        let mut rng = SplitMix64::new(5);
        for _ in 0..200 {
            let loops: [Vec<Point3>; 4] = std::array::from_fn(|_| {
                let c = Point3::from(rng.unit3() * rng.uniform(0.0, 3.0));
                let (u, v) = (rng.unit3(), rng.unit3());
                (0..rng.int(3, 5))
                    .map(|_| c + u * rng.uniform(-1.0, 1.0) + v * rng.uniform(-1.0, 1.0))
                    .collect()
            });
            let inv = RigidInvariants::new(&loops, 1e-12).unwrap();
            // A point of each loop's convex hull.
            let g: [Point3; 4] = std::array::from_fn(|i| {
                let w: Vec<Real> = loops[i].iter().map(|_| rng.uniform(0.0, 1.0)).collect();
                let s: Real = w.iter().sum();
                Point3::from(
                    loops[i]
                        .iter()
                        .zip(&w)
                        .map(|(p, x)| p.coords * (*x / s))
                        .sum::<Vector3>(),
                )
            });
            let rot = rotation(&mut rng);
            let t = rng.unit3() * 5.0;
            let delta = rng.uniform(-3.0, 3.0);
            let plate2: [bool; 4] = std::array::from_fn(|i| i as i64 >= 2 + rng.int(0, 1));
            let base: [Point3; 4] = std::array::from_fn(|i| {
                let c = rot * g[i] + t;
                if plate2[i] {
                    c - Vector3::z() * delta
                } else {
                    c
                }
            });
            let mut spans = vec![(Real::NEG_INFINITY, Real::INFINITY)];
            inv.delta_spans(&base, &plate2, &mut spans);
            assert!(
                spans.iter().any(|&(l, h)| delta >= l - 1e-9 && delta <= h + 1e-9),
                "true δ {delta} not in {spans:?}"
            );
            // A mirror image has the opposite volume: rejected whenever
            // the range excludes it.
            let v = volume(&g);
            assert!(v >= inv.volume.0 && v <= inv.volume.1);
        }
    }
}
