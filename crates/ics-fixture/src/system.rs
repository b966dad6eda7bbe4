//! The thesis's formulation of the pose (§3.4.3): the contact points
//! `p_i` on the (grown) faces, in part coordinates, satisfy the torque
//! balance (3.5) and reproduce the locator distances (3.7). Three of the
//! eight in-face coordinates are eliminated with the linear torque
//! equations, leaving six quadratics in five coordinates and δ (Bézout
//! number 64), solved by total-degree homotopy as a reference for
//! [`solve_pose`](crate::pose::solve_pose).

use crate::pose::PoseProblem;
use ics_core::homotopy::{solve_total_degree, HomotopyOptions, PolySystem, Polynomial};
use ics_core::math::{Matrix3, Point3, Real, Vector3};
use nalgebra::DMatrix;
use num_complex::Complex64 as C;

/// The reduced polynomial system of a pose problem, and how to map its
/// solutions back to contact points.
#[derive(Clone, Debug)]
pub struct ThesisSystem {
    /// Six quadratics in `(z₀..z₄, δ)`.
    pub system: PolySystem,
    /// Per face: a point of the grown plane and two in-plane axes.
    frames: [(Point3, Vector3, Vector3); 4],
    /// The eight in-face coordinates as affine functions of the five free
    /// ones: `y = map · z`.
    map: DMatrix<Real>,
}

/// A real solution of the thesis's system mapped back to a pose.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ThesisSolution {
    /// δ.
    pub delta: Real,
    /// Contact points (locator centres) in part coordinates.
    pub contacts: [Point3; 4],
    /// The rigid motion carrying the contacts onto the locators, when the
    /// two tetrahedra are congruent by a proper motion (`None` for a mirror
    /// image, which no real pose realizes).
    pub pose: Option<(Matrix3, Vector3)>,
}

impl ThesisSystem {
    /// Build the system of a problem.
    pub fn new(p: &PoseProblem) -> Self {
        let frames = [0, 1, 2, 3].map(|i| {
            let n = p.normals[i];
            let a = ics_core::math::orthogonal_unit(&n);
            let b = n.cross(&a);
            (Point3::from(n * p.offsets[i]), a, b)
        });
        // Torque (3.5): Σ λ_i n_i × p_i = 0 — linear and homogeneous in the
        // in-face coordinates y = (u_1, v_1, ..., u_4, v_4), since
        // n_i × origin_i = 0.
        let mut t = DMatrix::<Real>::zeros(3, 8);
        for i in 0..4 {
            let (_, a, b) = frames[i];
            let ca = p.normals[i].cross(&a) * p.lambda[i];
            let cb = p.normals[i].cross(&b) * p.lambda[i];
            for r in 0..3 {
                t[(r, 2 * i)] = ca[r];
                t[(r, 2 * i + 1)] = cb[r];
            }
        }
        // Gaussian elimination with full pivoting: choose 3 pivot columns.
        let mut m = t.clone();
        let mut cols: Vec<usize> = (0..8).collect();
        for k in 0..3 {
            let mut best = (0.0, k, k);
            for r in k..3 {
                for c in k..8 {
                    let v = m[(r, cols[c])].abs();
                    if v > best.0 {
                        best = (v, r, c);
                    }
                }
            }
            m.swap_rows(k, best.1);
            cols.swap(k, best.2);
            let piv = m[(k, cols[k])];
            for r in 0..3 {
                if r != k {
                    let f = m[(r, cols[k])] / piv;
                    for c in 0..8 {
                        let v = m[(k, c)];
                        m[(r, c)] -= f * v;
                    }
                }
            }
        }
        // y_pivot(k) = −Σ_free m[k][free] / m[k][pivot] · y_free.
        let mut map = DMatrix::<Real>::zeros(8, 5);
        for (fi, &c) in cols[3..].iter().enumerate() {
            map[(c, fi)] = 1.0;
        }
        for k in 0..3 {
            let piv = m[(k, cols[k])];
            for (fi, &c) in cols[3..].iter().enumerate() {
                map[(cols[k], fi)] = -m[(k, c)] / piv;
            }
        }
        // Contact i = origin_i + a_i y_{2i} + b_i y_{2i+1} = origin_i + G_i z.
        let g: Vec<DMatrix<Real>> = (0..4)
            .map(|i| {
                let (_, a, b) = frames[i];
                let mut gi = DMatrix::<Real>::zeros(3, 5);
                for k in 0..5 {
                    let v = a * map[(2 * i, k)] + b * map[(2 * i + 1, k)];
                    for r in 0..3 {
                        gi[(r, k)] = v[r];
                    }
                }
                gi
            })
            .collect();
        let mut polys = Vec::with_capacity(6);
        for i in 0..4 {
            for j in (i + 1)..4 {
                // |p_i − p_j|² − |q_i − q_j|²(δ) with p_i − p_j = c + D z.
                let c = frames[i].0 - frames[j].0;
                let d = &g[i] - &g[j];
                let mut poly = Polynomial::new(6);
                let mut e = [0u32; 6];
                let db = p.base[i] - p.base[j];
                let ds = (p.plate2[i] as i32 - p.plate2[j] as i32) as Real;
                poly.add_real(c.norm_squared() - db.norm_squared(), &e);
                for k in 0..5 {
                    let ck: Real = (0..3).map(|r| c[r] * d[(r, k)]).sum();
                    e[k] = 1;
                    poly.add_real(2.0 * ck, &e);
                    e[k] = 0;
                    for l in k..5 {
                        let gkl: Real = (0..3).map(|r| d[(r, k)] * d[(r, l)]).sum();
                        let coeff = if k == l { gkl } else { 2.0 * gkl };
                        e[k] += 1;
                        e[l] += 1;
                        poly.add_real(coeff, &e);
                        e[k] -= 1;
                        e[l] -= 1;
                    }
                }
                if ds != 0.0 {
                    e[5] = 1;
                    poly.add_real(-2.0 * ds * db.z, &e);
                    e[5] = 2;
                    poly.add_real(-ds * ds, &e);
                }
                polys.push(poly);
            }
        }
        ThesisSystem {
            system: PolySystem::new(polys),
            frames,
            map,
        }
    }

    /// Map a solution `(z₀..z₄, δ)` (real parts) back to contacts and a pose.
    pub fn decode(&self, p: &PoseProblem, x: &[C]) -> ThesisSolution {
        let z: Vec<Real> = x[..5].iter().map(|c| c.re).collect();
        let delta = x[5].re;
        let contacts = [0, 1, 2, 3].map(|i| {
            let (o, a, b) = self.frames[i];
            let u: Real = (0..5).map(|k| self.map[(2 * i, k)] * z[k]).sum();
            let v: Real = (0..5).map(|k| self.map[(2 * i + 1, k)] * z[k]).sum();
            o + a * u + b * v
        });
        let q = [0, 1, 2, 3].map(|i| p.center(i, delta));
        ThesisSolution {
            delta,
            contacts,
            pose: proper_fit(&contacts, &q),
        }
    }
}

/// The proper rigid motion `(R, t)` with `R p_i + t = q_i` (Kabsch), if the
/// fit is exact to 1e-6 relative; `None` for mirror images.
pub fn proper_fit(p: &[Point3; 4], q: &[Point3; 4]) -> Option<(Matrix3, Vector3)> {
    let pc = p.iter().fold(Vector3::zeros(), |a, v| a + v.coords) / 4.0;
    let qc = q.iter().fold(Vector3::zeros(), |a, v| a + v.coords) / 4.0;
    let mut h = Matrix3::zeros();
    for i in 0..4 {
        h += (p[i].coords - pc) * (q[i].coords - qc).transpose();
    }
    let svd = h.svd(true, true);
    let (u, vt) = (svd.u?, svd.v_t?);
    let v = vt.transpose();
    let d = (v * u.transpose()).determinant().signum();
    let r = v * Matrix3::from_diagonal(&Vector3::new(1.0, 1.0, d)) * u.transpose();
    let t = qc - r * pc;
    let scale = 1.0
        + q.iter()
            .fold(0.0, |m: Real, v| m.max((v.coords - qc).norm()));
    let err = (0..4)
        .map(|i| (r * p[i].coords + t - q[i].coords).norm())
        .fold(0.0, Real::max);
    (err <= 1e-6 * scale).then_some((r, t))
}

/// Solve a pose problem with the homotopy solver on the thesis's system;
/// returns the real solutions (proper and mirror) and the raw result.
pub fn solve_by_homotopy(
    p: &PoseProblem,
    opts: &HomotopyOptions,
) -> (Vec<ThesisSolution>, ics_core::homotopy::HomotopyResult) {
    let sys = ThesisSystem::new(p);
    let res = solve_total_degree(&sys.system, opts);
    let sols = res.real_solutions().map(|s| sys.decode(p, &s.x)).collect();
    (sols, res)
}

/// The finite solutions of the thesis's system gathered over up to
/// `runs` independent homotopy runs (stopping once all 8 generic finite
/// solutions are found).
#[derive(Clone, Debug)]
pub struct ReferenceSolutions {
    /// Distinct finite solutions found.
    pub finite: usize,
    /// The real ones realized by a proper rigid motion (valid poses).
    pub proper_real: Vec<ThesisSolution>,
    /// Real mirror images (no valid pose).
    pub mirror_real: usize,
    /// Runs used.
    pub runs: usize,
    /// Paths of the last run that ended neither at a finite regular
    /// solution nor at infinity (singular endpoints, typically).
    pub failed: usize,
}

/// Reference solutions by homotopy with tight tolerances.
pub fn reference_solutions(p: &PoseProblem, runs: usize) -> ReferenceSolutions {
    let sys = ThesisSystem::new(p);
    let mut finite: Vec<Vec<C>> = Vec::new();
    let mut used = 0;
    let mut failed = 0;
    for k in 0..runs.max(1) {
        used = k + 1;
        let opts = HomotopyOptions {
            seed: 0x5eed + 7919 * k as u64,
            ..HomotopyOptions::tight()
        };
        let res = solve_total_degree(&sys.system, &opts);
        failed = res.failed;
        for s in res.solutions {
            let scale = 1.0 + s.x.iter().map(|c| c.norm()).fold(0.0, Real::max);
            if !finite.iter().any(|f| {
                f.iter()
                    .zip(&s.x)
                    .map(|(a, b)| (a - b).norm())
                    .fold(0.0, Real::max)
                    < 1e-7 * scale
            }) {
                finite.push(s.x);
            }
        }
        if finite.len() >= 8 {
            break;
        }
    }
    let mut proper_real = Vec::new();
    let mut mirror_real = 0;
    for x in &finite {
        if x.iter().all(|c| c.im.abs() <= 1e-8 * (1.0 + c.norm())) {
            let d = sys.decode(p, x);
            if d.pose.is_some() {
                proper_real.push(d);
            } else {
                mirror_real += 1;
            }
        }
    }
    proper_real.sort_by(|a, b| a.delta.total_cmp(&b.delta));
    ReferenceSolutions {
        finite: finite.len(),
        proper_real,
        mirror_real,
        runs: used,
        failed,
    }
}
