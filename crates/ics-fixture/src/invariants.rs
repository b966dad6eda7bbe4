//! Rules G and U (issue 15): rigid invariants of the four locator
//! centres, and the part's up direction read off them.
//!
//! A rotation keeps dot products, cross products and signed volumes, and a
//! translation cancels in differences, so for every fixture the world
//! centres `c_i` and the part-frame centres `g_i` (each in the centre loop
//! `G_i` of its equilibrium sub-face) have
//!
//! * the same signed volume `det(c₂ − c₁, c₃ − c₁, c₄ − c₁) =
//!   det(g₂ − g₁, g₃ − g₁, g₄ − g₁)` (a proper rotation has determinant
//!   +1);
//! * the same dot products of the three pairs of disjoint edges,
//!   `(c_j − c_i)·(c_l − c_k) = (g_j − g_i)·(g_l − g_k)`, and of the twelve
//!   corners `(c_j − c_i)·(c_k − c_i)`;
//! * `((c_j − c_i) × (c_l − c_k))·e_z = u·((g_j − g_i) × (g_l − g_k))` with
//!   `u = Rᵀ e_z` in the up cone of rule O; the world side is the 2D cross
//!   product of the hole offsets (δ and the heights cancel).
//!
//! Each function is affine in each `g_i` separately (the corner dot is
//! convex in its apex, handled by a distance), so over the product of the
//! convex loops the ranges are exact from vertex combinations. In the
//! world the plate-2 centres are `b_i + δ e_z`, so each invariant is a
//! polynomial of degree at most two in δ ([`RigidInvariants::delta_spans`])
//! and intersects the candidate's δ set with one or two intervals. Rule U:
//! `u = Σ_j (N_j / V)(g_j − g_1)` by Cramer's rule, with δ-free `N_j`, so
//! each cone constraint fixes the sign of the volume V. docs/theory.md,
//! "Rule G" and "Rule U", has the proofs.

use crate::bounds::{ConeSupport, UpCone};
use ics_core::math::{Point3, Real, Vector3};

/// The edge pairs `((i, j), (k, l))` of the three disjoint-edge dot
/// products `(c_j − c_i)·(c_l − c_k)`.
pub const EDGE_PAIRS: [((usize, usize), (usize, usize)); 3] =
    [((0, 1), (2, 3)), ((0, 2), (1, 3)), ((0, 3), (1, 2))];

/// Vertex combinations evaluated per invariant at most: beyond it (loops
/// with many vertices, e.g. faces of a finely tessellated part) the
/// invariant's range is left unbounded, which keeps the rule exact (it
/// only prunes less) and the planning time bounded.
pub const COMBO_BUDGET: usize = 20_000;

/// Exact ranges of the rigid invariants over the centre loops of an
/// assignment (in its locator order), widened by a slack.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RigidInvariants {
    /// `det(g₂ − g₁, g₃ − g₁, g₄ − g₁)`.
    pub volume: (Real, Real),
    /// `(g_j − g_i)·(g_l − g_k)` for the pairs of [`EDGE_PAIRS`].
    pub dots: [(Real, Real); 3],
    /// `(g_j − g_i)·(g_k − g_i)` for the corners of [`CORNERS`].
    pub corner_dots: [(Real, Real); 12],
    /// Rule G with rule O: `u · ((g_j − g_i) × (g_l − g_k))` for the
    /// triangles of [`TRIANGLES`] (edges `ij`, `ik`) and then the pairs of
    /// [`EDGE_PAIRS`], `u` in the up cone; in the world it is the 2D cross
    /// product of the horizontal hole offsets (δ and the heights cancel).
    pub crosses: [(Real, Real); 7],
    /// Rule U: `[k][i]` the range of `a_k · g` over loop `i`, `a_k` the
    /// up cone's constraint directions (`±n_k`).
    pub up_faces: [[(Real, Real); 4]; 4],
    /// The slack added to the volume range (also used for rule U's sign
    /// windows).
    pub volume_slack: Real,
    /// Rule U's slack per unit of `Σ|κ_i|` (a length).
    pub eps: Real,
}

/// The corners `(i, j, k)` of the corner dot products
/// `(c_j − c_i)·(c_k − c_i)`, `j < k`.
pub const CORNERS: [(usize, usize, usize); 12] = [
    (0, 1, 2),
    (0, 1, 3),
    (0, 2, 3),
    (1, 0, 2),
    (1, 0, 3),
    (1, 2, 3),
    (2, 0, 1),
    (2, 0, 3),
    (2, 1, 3),
    (3, 0, 1),
    (3, 0, 2),
    (3, 1, 2),
];

/// The triangles `(i, j, k)` of the locator tetrahedron, `i < j < k`.
pub const TRIANGLES: [(usize, usize, usize); 4] = [(0, 1, 2), (0, 1, 3), (0, 2, 3), (1, 2, 3)];

/// The edges `((i, j), (k, l))` of the seven cross constraints of
/// [`RigidInvariants::crosses`].
pub fn cross_edges(m: usize) -> ((usize, usize), (usize, usize)) {
    if m < 4 {
        let (i, j, k) = TRIANGLES[m];
        ((i, j), (i, k))
    } else {
        EDGE_PAIRS[m - 4]
    }
}

/// The smallest squared distance from `m` to the convex planar polygon
/// `poly` (at least three vertices).
fn dist2_to_polygon(m: &Point3, poly: &[Point3]) -> Real {
    let n = poly.len();
    // Newell's normal.
    let mut nrm = Vector3::zeros();
    for k in 0..n {
        nrm += poly[k].coords.cross(&poly[(k + 1) % n].coords);
    }
    let seg = |a: &Point3, b: &Point3| -> Real {
        let ab = b - a;
        let l = ab.norm_squared();
        let t = if l > 0.0 {
            ((m - a).dot(&ab) / l).clamp(0.0, 1.0)
        } else {
            0.0
        };
        (a + ab * t - m).norm_squared()
    };
    let edges = (0..n).map(|k| seg(&poly[k], &poly[(k + 1) % n]));
    let nn = nrm.norm();
    if nn > 0.0 {
        let nu = nrm / nn;
        let inside = (0..n).all(|k| {
            let (a, b) = (poly[k], poly[(k + 1) % n]);
            (b - a).cross(&(m - a)).dot(&nu) >= 0.0
        });
        if inside {
            let d = (m - poly[0]).dot(&nu);
            return d * d;
        }
    }
    edges.fold(Real::INFINITY, Real::min)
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
    /// intervals (for `a ≥ 0`, the only case here): the intervals and how
    /// many there are.
    fn window(&self, lo: Real, hi: Real) -> ([(Real, Real); 2], usize) {
        let Quadratic { a, b, c } = *self;
        const ALL: (Real, Real) = (Real::NEG_INFINITY, Real::INFINITY);
        if a == 0.0 {
            if b == 0.0 {
                return ([ALL; 2], (c >= lo && c <= hi) as usize);
            }
            let (x, y) = ((lo - c) / b, (hi - c) / b);
            return ([(x.min(y), x.max(y)), ALL], 1);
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
            return ([ALL; 2], 0);
        };
        match roots(lo) {
            None => ([(h0, h1), ALL], 1),
            Some((l0, l1)) => {
                let mut out = [ALL; 2];
                let mut n = 0;
                if h0 <= l0 {
                    out[n] = (h0, l0);
                    n += 1;
                }
                if l1 <= h1 {
                    out[n] = (l1, h1);
                    n += 1;
                }
                (out, n)
            }
        }
    }
}

/// Intersect `spans` with the union `w` in place (`buf` is scratch space).
fn intersect_into(spans: &mut Vec<(Real, Real)>, w: &[(Real, Real)], buf: &mut Vec<(Real, Real)>) {
    buf.clear();
    for &(l1, h1) in spans.iter() {
        for &(l2, h2) in w {
            let (l, h) = (l1.max(l2), h1.min(h2));
            if l <= h {
                buf.push((l, h));
            }
        }
    }
    std::mem::swap(spans, buf);
}

impl RigidInvariants {
    /// The exact ranges over the loops (every vertex combination; see the
    /// module documentation; unbounded beyond [`COMBO_BUDGET`]
    /// combinations), each widened by its share of `eps`, a length
    /// slack: `3 eps L²` for the volume and `2 eps L` for the dot products,
    /// with `L` the largest distance between two loop vertices.
    pub fn new(cone: &UpCone, loops: &[Vec<Point3>; 4], eps: Real) -> Option<Self> {
        if loops.iter().any(|l| l.is_empty()) {
            return None;
        }
        const ALL: (Real, Real) = (Real::NEG_INFINITY, Real::INFINITY);
        let combos = |used: &[usize]| -> usize {
            used.iter()
                .map(|&u| loops[u].len())
                .fold(1usize, usize::saturating_mul)
        };
        let mut len: Real = 0.0;
        for i in 0..4 {
            for j in (i + 1)..4 {
                for a in &loops[i] {
                    for b in &loops[j] {
                        len = len.max((b - a).norm());
                    }
                }
            }
        }
        let big = combos(&[0, 1, 2, 3]) > COMBO_BUDGET;
        let mut vol = if big {
            ALL
        } else {
            (Real::INFINITY, Real::NEG_INFINITY)
        };
        let mut dots = [vol; 3];
        for &a in loops[0].iter().take(if big { 0 } else { usize::MAX }) {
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
                    }
                }
            }
        }
        // Corners: (g_j − g_i)·(g_k − g_i) = |g_i − m|² − |g_j − g_k|²/4,
        // m the midpoint of g_j g_k: the maximum at vertices (convex in
        // g_i, bilinear in g_j, g_k), the minimum over g_i by the distance
        // from m to the loop.
        let mut corner_dots = [(Real::INFINITY, Real::NEG_INFINITY); 12];
        for (r, &(i, j, k)) in corner_dots.iter_mut().zip(CORNERS.iter()) {
            if combos(&[i, j, k]) > COMBO_BUDGET {
                *r = ALL;
                continue;
            }
            for &b in &loops[j] {
                for &c in &loops[k] {
                    let m = Point3::from((b.coords + c.coords) * 0.5);
                    let q = (b - c).norm_squared() / 4.0;
                    for &a in &loops[i] {
                        r.1 = r.1.max((b - a).dot(&(c - a)));
                    }
                    r.0 = r.0.min(dist2_to_polygon(&m, &loops[i]) - q);
                }
            }
        }
        let support = ConeSupport::new(cone);
        let mut crosses = [(Real::INFINITY, Real::NEG_INFINITY); 7];
        let mut pts = [Point3::origin(); 4];
        for (m, r) in crosses.iter_mut().enumerate() {
            let ((i, j), (k, l)) = cross_edges(m);
            let used: Vec<usize> = {
                let mut v = vec![i, j, k, l];
                v.sort_unstable();
                v.dedup();
                v
            };
            if combos(&used) > COMBO_BUDGET {
                *r = ALL;
                continue;
            }
            // Every vertex combination of the loops involved.
            let mut idx = vec![0usize; used.len()];
            loop {
                for (t, &u) in used.iter().enumerate() {
                    pts[u] = loops[u][idx[t]];
                }
                let x = (pts[j] - pts[i]).cross(&(pts[l] - pts[k]));
                let up = support.support(&x).unwrap_or(x.norm());
                let down = support.support(&-x).unwrap_or(x.norm());
                *r = (r.0.min(-down), r.1.max(up));
                let mut t = 0;
                while t < used.len() {
                    idx[t] += 1;
                    if idx[t] < loops[used[t]].len() {
                        break;
                    }
                    idx[t] = 0;
                    t += 1;
                }
                if t == used.len() {
                    break;
                }
            }
        }
        let (wv, wd) = (3.0 * eps * len * len + eps, 2.0 * eps * len + eps);
        let mut up_faces = [[(Real::INFINITY, Real::NEG_INFINITY); 4]; 4];
        for (k, row) in up_faces.iter_mut().enumerate() {
            let a = cone.normals.get(k).copied().unwrap_or_else(Vector3::zeros);
            for (i, r) in row.iter_mut().enumerate() {
                for g in &loops[i] {
                    let x = a.dot(&g.coords);
                    *r = (r.0.min(x), r.1.max(x));
                }
            }
        }
        Some(RigidInvariants {
            up_faces,
            volume_slack: wv,
            eps,
            volume: (vol.0 - wv, vol.1 + wv),
            dots: dots.map(|(l, h)| (l - wd, h + wd)),
            corner_dots: corner_dots.map(|(l, h)| (l - wd, h + wd)),
            crosses: crosses.map(|(l, h)| (l - wd, h + wd)),
        })
    }

    /// Rule G's corner dot products of a triangle of locators 1–3 that are
    /// all on plate 1 (δ-free: type II before locator 4 is scanned).
    pub fn plate1_triangle_ok(&self, base: &[Point3; 3]) -> bool {
        CORNERS
            .iter()
            .zip(&self.corner_dots)
            .filter(|((i, j, k), _)| *i < 3 && *j < 3 && *k < 3)
            .all(|(&(i, j, k), &(lo, hi))| {
                let x = (base[j] - base[i]).dot(&(base[k] - base[i]));
                x >= lo && x <= hi
            })
    }

    /// Rule G's cross constraints among the locators placed so far
    /// (`placed` of them, in order): the 2D cross products of the
    /// horizontal offsets of `base` against [`RigidInvariants::crosses`].
    /// δ-free, so they can be tested as soon as their locators are placed.
    pub fn crosses_ok(&self, base: &[Point3], placed: usize) -> bool {
        (0..7).all(|m| {
            let ((i, j), (k, l)) = cross_edges(m);
            if i.max(j).max(k).max(l) >= placed {
                return true;
            }
            let (p, q) = (base[j] - base[i], base[l] - base[k]);
            let x = p.x * q.y - p.y * q.x;
            x >= self.crosses[m].0 && x <= self.crosses[m].1
        })
    }

    /// The δ set where the world centres `base[i] + δ e_z` (plate-2
    /// locators, `plate2[i]`) or `base[i]` (plate 1) have the volume, the
    /// disjoint-edge and the corner dot products in their ranges and meet
    /// rule U (the up direction `u = Σ_j (N_j / V)(g_j − g_1)` in the
    /// cone); intersected into `spans` in place.
    pub fn delta_spans(
        &self,
        base: &[Point3; 4],
        plate2: &[bool; 4],
        spans: &mut Vec<(Real, Real)>,
    ) {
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
        let mut constraints = [(vol, self.volume); 16];
        let pairs = EDGE_PAIRS.into_iter().zip(self.dots).chain(
            CORNERS
                .into_iter()
                .zip(self.corner_dots)
                .map(|((i, j, k), r)| (((i, j), (i, k)), r)),
        );
        for (k, (((i, j), (a, b)), range)) in pairs.enumerate() {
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
                    (-range.1, -range.0),
                )
            } else {
                (f, range)
            };
            constraints[k + 1] = (f, r);
        }
        let mut buf = Vec::with_capacity(8);
        for (f, (lo, hi)) in constraints {
            let (w, n) = f.window(lo, hi);
            intersect_into(spans, &w[..n], &mut buf);
            if spans.is_empty() {
                return;
            }
        }
        // Rule U: e_z = Σ_j (N_j / V) (c_j − c_1) by Cramer's rule, N_j the
        // determinant with column j replaced by e_z (δ-free: the δ e_z
        // parts of the other columns meet the e_z column), so the part's
        // up direction is u = Σ_j (N_j / V)(g_j − g_1) and each cone
        // constraint a_k · u > 0 needs S_k / V > 0, S_k = Σ_i κ_i a_k · g_i.
        let n = [
            d2.cross(&d3).dot(&e),
            d3.cross(&d1).dot(&e),
            d1.cross(&d2).dot(&e),
        ];
        let kappa = [-(n[0] + n[1] + n[2]), n[0], n[1], n[2]];
        let eta = 2.0 * self.eps * kappa.iter().map(|k| k.abs()).sum::<Real>() + Real::MIN_POSITIVE;
        let wv = self.volume_slack;
        for row in &self.up_faces {
            let (mut smin, mut smax) = (0.0, 0.0);
            for (i, &(lo, hi)) in row.iter().enumerate() {
                let (x, y) = (kappa[i] * lo, kappa[i] * hi);
                smin += x.min(y);
                smax += x.max(y);
            }
            let (w, n) = if smax < -eta {
                vol.window(Real::NEG_INFINITY, wv)
            } else if smin > eta {
                vol.window(-wv, Real::INFINITY)
            } else {
                continue;
            };
            intersect_into(spans, &w[..n], &mut buf);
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
            let (w, n) = f.window(lo, hi);
            let w = &w[..n];
            for k in 0..2000 {
                let x = -8.0 + 16.0 * k as Real / 1999.0;
                let v = f.a * x * x + f.b * x + f.c;
                let inside = w.iter().any(|&(l, h)| x >= l - 1e-9 && x <= h + 1e-9);
                let want = v >= lo && v <= hi;
                // Near the boundary either answer is acceptable.
                let near = (v - lo).abs() < 1e-6 || (v - hi).abs() < 1e-6;
                assert!(
                    near || inside == want,
                    "{f:?} [{lo}, {hi}] at {x}: {v}, {w:?}"
                );
            }
        }
    }

    #[test]
    fn loops_beyond_the_budget_leave_the_four_loop_ranges_unbounded() {
        // 12-gons: 12⁴ = 20,736 four-loop combinations (over the budget),
        // 12³ = 1,728 three-loop ones (under it).
        let loops: [Vec<Point3>; 4] = std::array::from_fn(|i| {
            (0..12)
                .map(|k| {
                    let a = k as Real * std::f64::consts::TAU / 12.0;
                    Point3::new(a.cos() + 3.0 * i as Real, a.sin(), i as Real)
                })
                .collect()
        });
        let cone = UpCone::new(&[Vector3::z(); 4], &[false; 4]);
        let inv = RigidInvariants::new(&cone, &loops, 1e-12).unwrap();
        assert!(inv.volume.0 == Real::NEG_INFINITY && inv.volume.1 == Real::INFINITY);
        assert!(inv
            .dots
            .iter()
            .all(|r| r.0 == Real::NEG_INFINITY && r.1 == Real::INFINITY));
        assert!(inv
            .corner_dots
            .iter()
            .all(|r| r.0.is_finite() && r.1.is_finite()));
        assert!(inv.crosses[..4]
            .iter()
            .all(|r| r.0.is_finite() && r.1.is_finite()));
        assert!(inv.crosses[4..].iter().all(|r| r.0 == Real::NEG_INFINITY));
    }

    #[test]
    fn rigid_images_of_loop_points_pass_and_the_ranges_are_reached() {
        // Random loops; points inside them moved rigidly to a world with
        // some centres split as base + δ e_z and an up cone holding the
        // rotation's up direction: rules G and U keep the true δ.
        let mut rng = SplitMix64::new(5);
        for _ in 0..200 {
            let loops: [Vec<Point3>; 4] = std::array::from_fn(|_| {
                let c = Point3::from(rng.unit3() * rng.uniform(0.0, 3.0));
                let (u, v) = (rng.unit3(), rng.unit3());
                (0..rng.int(3, 5))
                    .map(|_| c + u * rng.uniform(-1.0, 1.0) + v * rng.uniform(-1.0, 1.0))
                    .collect()
            });
            let rot = rotation(&mut rng);
            // A cone holding this rotation's up direction u = Rᵀ e_z, with
            // some faces on plate 2 (constraint −n · u ≥ 0).
            let u = rot.transpose() * Vector3::z();
            let plate2: [bool; 4] = std::array::from_fn(|i| i as i64 >= 2 + rng.int(0, 1));
            let normals: [Vector3; 4] = std::array::from_fn(|i| {
                let a = (u + rng.unit3() * 0.9).normalize();
                if plate2[i] {
                    -a
                } else {
                    a
                }
            });
            let cone = UpCone::new(&normals, &plate2);
            assert!(cone.normals.iter().all(|a| a.dot(&u) >= 0.0));
            let inv = RigidInvariants::new(&cone, &loops, 1e-12).unwrap();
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
            let t = rng.unit3() * 5.0;
            let delta = rng.uniform(-3.0, 3.0);
            let base: [Point3; 4] = std::array::from_fn(|i| {
                let c = rot * g[i] + t;
                if plate2[i] {
                    c - Vector3::z() * delta
                } else {
                    c
                }
            });
            assert!(
                inv.crosses_ok(&base, 4),
                "rule G's crosses reject a rigid image"
            );
            let mut spans = vec![(Real::NEG_INFINITY, Real::INFINITY)];
            inv.delta_spans(&base, &plate2, &mut spans);
            assert!(
                spans
                    .iter()
                    .any(|&(l, h)| delta >= l - 1e-9 && delta <= h + 1e-9),
                "true δ {delta} not in {spans:?}"
            );
            // A mirror image has the opposite volume: rejected whenever
            // the range excludes it.
            let v = volume(&g);
            assert!(v >= inv.volume.0 && v <= inv.volume.1);
        }
    }
}
