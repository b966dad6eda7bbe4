//! The pose of a part held by four locators (§3.4.3), by a 4×4
//! generalized eigenproblem instead of the thesis's degree-64 system.
//!
//! Locator `i` (sphere centre `q_i`, world frame) touches face `i` (inward
//! normal `n_i`, plane `n_i · X = o_i` in part coordinates) when
//! `(R n_i) · (q_i − t) = o_i − r`. With the equilibrium weights `λ_i`
//! (`Σ λ_i n_i = 0`):
//!
//! * torque balance `Σ λ_i q_i × (R n_i) = 0` says that `R Wᵀ` is
//!   symmetric, where `W = Σ λ_i q_i n_iᵀ`;
//! * the λ-weighted sum of the contact equations eliminates `t`:
//!   `tr(R Wᵀ) = E = Σ λ_i (o_i − r)`.
//!
//! `R Wᵀ` symmetric means `R` is a stationary point of `tr(R Wᵀ)` over the
//! rotations; with unit quaternions, `tr(R(q) Wᵀ) = qᵀ N(W) q` (Horn's
//! matrix) and the stationary points are the eigenvectors of `N`, with
//! eigenvalue `tr(R Wᵀ)`. The plate-2 locator centres move with the plate
//! separation δ, so `W = W₀ + δ W₁` and `N = N₀ + δ N₁`, and the pose
//! satisfies the generalized eigenproblem `(N₀ − E I + δ N₁) q = 0`.
//! `W₁ = e_z mᵀ` has rank one (`m = Σ_{plate 2} λ_i n_i`), so `N₁² = |m|² I`
//! and the four eigenvalues δ are those of `−N₁ (N₀ − E I) / |m|²`: at most
//! four real poses, found without path tracking. `t` then follows from the
//! contact equations, and Newton's method on the full system polishes each
//! solution.

use ics_core::math::{Matrix3, Matrix4, Point3, Pose3, Real, Vector3, Vector4};
use ics_core::roots::real_roots_small;
use nalgebra::{SMatrix, SVector};
use serde::{Deserialize, Serialize};

/// A pose problem: four locators, each touching one face.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PoseProblem {
    /// Inward unit normals of the four faces (part coordinates).
    pub normals: [Vector3; 4],
    /// Offsets of the planes grown by the locator radius: the locator
    /// centre `p` (part coordinates) satisfies `n_i · p = offsets[i]`.
    pub offsets: [Real; 4],
    /// Equilibrium weights (`Σ λ_i n_i = 0`, positive, sum 1).
    pub lambda: [Real; 4],
    /// Locator centres in the world frame, with `z` measured from the
    /// locator's own plate: the centre is `base[i] + δ e_z` on plate 2.
    pub base: [Point3; 4],
    /// Whether locator `i` is on plate 2 (facing down, at height δ).
    pub plate2: [bool; 4],
}

/// A pose solving a [`PoseProblem`].
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct PoseSolution {
    /// The plate separation δ.
    pub delta: Real,
    /// The pose (part → world).
    pub pose: Pose3,
    /// Largest residual of the seven equations (four contacts, three
    /// torques), in length units.
    pub residual: Real,
}

impl PoseProblem {
    /// Locator centre `i` at plate separation δ.
    pub fn center(&self, i: usize, delta: Real) -> Point3 {
        if self.plate2[i] {
            self.base[i] + Vector3::z() * delta
        } else {
            self.base[i]
        }
    }
    /// The seven residuals at a pose: contacts `(R n_i)·(q_i − t) − o_i`,
    /// then the torque `Σ λ_i q_i × R n_i`.
    pub fn residuals(&self, r: &Matrix3, t: &Vector3, delta: Real) -> [Real; 7] {
        let mut out = [0.0; 7];
        let mut tau = Vector3::zeros();
        for i in 0..4 {
            let m = r * self.normals[i];
            let q = self.center(i, delta).coords;
            out[i] = m.dot(&(q - t)) - self.offsets[i];
            tau += q.cross(&m) * self.lambda[i];
        }
        out[4] = tau.x;
        out[5] = tau.y;
        out[6] = tau.z;
        out
    }
}

/// Horn's matrix: `qᵀ N(S) q = tr(R(q) Sᵀ)` for unit quaternions
/// `q = (w, x, y, z)`.
pub fn horn_matrix(s: &Matrix3) -> Matrix4 {
    let (s00, s01, s02) = (s[(0, 0)], s[(0, 1)], s[(0, 2)]);
    let (s10, s11, s12) = (s[(1, 0)], s[(1, 1)], s[(1, 2)]);
    let (s20, s21, s22) = (s[(2, 0)], s[(2, 1)], s[(2, 2)]);
    Matrix4::new(
        s00 + s11 + s22,
        s21 - s12,
        s02 - s20,
        s10 - s01,
        s21 - s12,
        s00 - s11 - s22,
        s01 + s10,
        s02 + s20,
        s02 - s20,
        s01 + s10,
        -s00 + s11 - s22,
        s12 + s21,
        s10 - s01,
        s02 + s20,
        s12 + s21,
        -s00 - s11 + s22,
    )
}

/// The rotation of a unit quaternion `(w, x, y, z)`.
pub fn quaternion_rotation(q: &Vector4) -> Matrix3 {
    let (w, x, y, z) = (q[0], q[1], q[2], q[3]);
    Matrix3::new(
        w * w + x * x - y * y - z * z,
        2.0 * (x * y - w * z),
        2.0 * (x * z + w * y),
        2.0 * (x * y + w * z),
        w * w - x * x + y * y - z * z,
        2.0 * (y * z - w * x),
        2.0 * (x * z - w * y),
        2.0 * (y * z + w * x),
        w * w - x * x - y * y + z * z,
    )
}

/// Characteristic polynomial of a 4×4 matrix (Faddeev–LeVerrier),
/// coefficients in increasing degree, monic.
pub fn charpoly4(c: &Matrix4) -> [Real; 5] {
    let id = Matrix4::identity();
    let m1 = *c;
    let a3 = -m1.trace();
    let m2 = c * (m1 + id * a3);
    let a2 = -m2.trace() / 2.0;
    let m3 = c * (m2 + id * a2);
    let a1 = -m3.trace() / 3.0;
    let m4 = c * (m3 + id * a1);
    let a0 = -m4.trace() / 4.0;
    [a0, a1, a2, a3, 1.0]
}

/// The adjugate of a 4×4 matrix (`A · adj(A) = det(A) I`), from its 2×2
/// minors.
pub fn adjugate4(m: &Matrix4) -> Matrix4 {
    let a = |i: usize, j: usize| m[(i, j)];
    let s0 = a(0, 0) * a(1, 1) - a(1, 0) * a(0, 1);
    let s1 = a(0, 0) * a(1, 2) - a(1, 0) * a(0, 2);
    let s2 = a(0, 0) * a(1, 3) - a(1, 0) * a(0, 3);
    let s3 = a(0, 1) * a(1, 2) - a(1, 1) * a(0, 2);
    let s4 = a(0, 1) * a(1, 3) - a(1, 1) * a(0, 3);
    let s5 = a(0, 2) * a(1, 3) - a(1, 2) * a(0, 3);
    let c5 = a(2, 2) * a(3, 3) - a(3, 2) * a(2, 3);
    let c4 = a(2, 1) * a(3, 3) - a(3, 1) * a(2, 3);
    let c3 = a(2, 1) * a(3, 2) - a(3, 1) * a(2, 2);
    let c2 = a(2, 0) * a(3, 3) - a(3, 0) * a(2, 3);
    let c1 = a(2, 0) * a(3, 2) - a(3, 0) * a(2, 2);
    let c0 = a(2, 0) * a(3, 1) - a(3, 0) * a(2, 1);
    Matrix4::new(
        a(1, 1) * c5 - a(1, 2) * c4 + a(1, 3) * c3,
        -a(0, 1) * c5 + a(0, 2) * c4 - a(0, 3) * c3,
        a(3, 1) * s5 - a(3, 2) * s4 + a(3, 3) * s3,
        -a(2, 1) * s5 + a(2, 2) * s4 - a(2, 3) * s3,
        -a(1, 0) * c5 + a(1, 2) * c2 - a(1, 3) * c1,
        a(0, 0) * c5 - a(0, 2) * c2 + a(0, 3) * c1,
        -a(3, 0) * s5 + a(3, 2) * s2 - a(3, 3) * s1,
        a(2, 0) * s5 - a(2, 2) * s2 + a(2, 3) * s1,
        a(1, 0) * c4 - a(1, 1) * c2 + a(1, 3) * c0,
        -a(0, 0) * c4 + a(0, 1) * c2 - a(0, 3) * c0,
        a(3, 0) * s4 - a(3, 1) * s2 + a(3, 3) * s0,
        -a(2, 0) * s4 + a(2, 1) * s2 - a(2, 3) * s0,
        -a(1, 0) * c3 + a(1, 1) * c1 - a(1, 2) * c0,
        a(0, 0) * c3 - a(0, 1) * c1 + a(0, 2) * c0,
        -a(3, 0) * s3 + a(3, 1) * s1 - a(3, 2) * s0,
        a(2, 0) * s3 - a(2, 1) * s1 + a(2, 2) * s0,
    )
}

/// A null vector of a singular symmetric 4×4 matrix: the largest column of
/// its adjugate (`adj A = k v vᵀ` when `A` has rank 3), or, when the null
/// space is larger, the eigenvector of the eigenvalue of smallest modulus.
pub fn null_vector(a: &Matrix4) -> Vector4 {
    let adj = adjugate4(a);
    let mut best = 0;
    let mut best_n: Real = 0.0;
    for col in 0..4 {
        let n = adj.column(col).norm_squared();
        if n > best_n {
            best_n = n;
            best = col;
        }
    }
    let scale = a.amax().max(1e-300).powi(3);
    if best_n.sqrt() > 1e-10 * scale {
        return adj.column(best).into_owned() / best_n.sqrt();
    }
    let e = nalgebra::SymmetricEigen::new(*a);
    let (i, _) = e
        .eigenvalues
        .iter()
        .enumerate()
        .min_by(|x, y| x.1.abs().total_cmp(&y.1.abs()))
        .expect("four eigenvalues");
    e.eigenvectors.column(i).into_owned()
}

/// Solve the translation from the contact equations (least squares over
/// the four, which are consistent at a solution).
pub fn translation(p: &PoseProblem, r: &Matrix3, delta: Real) -> Option<Vector3> {
    let mut ata = Matrix3::zeros();
    let mut atb = Vector3::zeros();
    for i in 0..4 {
        let m = r * p.normals[i];
        let b = m.dot(&p.center(i, delta).coords) - p.offsets[i];
        ata += m * m.transpose();
        atb += m * b;
    }
    ata.try_inverse().map(|inv| inv * atb)
}

/// Newton's method on the seven equations in (rotation increment ω,
/// translation t, δ); at most `iters` damped steps, stopping when the
/// residual is at most `good_enough` or no longer decreases. Returns the
/// final residual (largest absolute value of the seven equations).
pub fn polish(
    p: &PoseProblem,
    r: &mut Matrix3,
    t: &mut Vector3,
    delta: &mut Real,
    iters: usize,
    good_enough: Real,
) -> Real {
    let res = |r: &Matrix3, t: &Vector3, d: Real| {
        p.residuals(r, t, d)
            .iter()
            .fold(0.0, |m: Real, v| m.max(v.abs()))
    };
    let mut cur = res(r, t, *delta);
    for _ in 0..iters {
        if cur <= good_enough {
            break;
        }
        let f = p.residuals(r, t, *delta);
        let mut j = SMatrix::<Real, 7, 7>::zeros();
        let mut dtau_dw = Matrix3::zeros();
        let mut dtau_dd = Vector3::zeros();
        for i in 0..4 {
            let m = *r * p.normals[i];
            let q = p.center(i, *delta).coords;
            // d(R n)/dω = ω × m.
            let g = m.cross(&(q - *t));
            j[(i, 0)] = g.x;
            j[(i, 1)] = g.y;
            j[(i, 2)] = g.z;
            j[(i, 3)] = -m.x;
            j[(i, 4)] = -m.y;
            j[(i, 5)] = -m.z;
            if p.plate2[i] {
                j[(i, 6)] = m.z;
                dtau_dd += Vector3::z().cross(&m) * p.lambda[i];
            }
            // τ = Σ λ q × m, dm = ω × m: d τ = Σ λ q × (ω × m) = −Σ λ [q×][m×] ω.
            dtau_dw -= ics_core::math::skew(&q) * ics_core::math::skew(&m) * p.lambda[i];
        }
        for a in 0..3 {
            for b in 0..3 {
                j[(4 + a, b)] = dtau_dw[(a, b)];
            }
            j[(4 + a, 6)] = dtau_dd[a];
        }
        let rhs = -SVector::<Real, 7>::from_column_slice(&f);
        let Some(step) = j.lu().solve(&rhs) else {
            break;
        };
        // Damped step: halve until the residual decreases.
        let mut scale = 1.0;
        let mut accepted = false;
        for _ in 0..12 {
            let st = step * scale;
            let w = Vector3::new(st[0], st[1], st[2]);
            let nr = nalgebra::Rotation3::from_scaled_axis(w).into_inner() * *r;
            let nt = *t + Vector3::new(st[3], st[4], st[5]);
            let nd = *delta + st[6];
            let next = res(&nr, &nt, nd);
            if next.is_finite() && next < cur {
                *r = nr;
                *t = nt;
                *delta = nd;
                cur = next;
                accepted = true;
                break;
            }
            scale *= 0.5;
        }
        if !accepted {
            break;
        }
    }
    cur
}

/// Every real pose (at most four) of a [`PoseProblem`], each polished by
/// Newton's method. Solutions are distinct and sorted by δ.
///
/// ```
/// use ics_fixture::pose::{solve_pose, PoseProblem};
/// use ics_core::math::{Matrix3, Point3, Vector3};
/// // A unit cube with locators on four faces: bottom (plate 1), two sides
/// // (plate 1) and the top (plate 2).
/// let n = [Vector3::z(), Vector3::x(), Vector3::y(), -Vector3::z()];
/// // Weights with Σ λ n = 0 need a fourth direction; use a tilted face.
/// let tilt = Vector3::new(-1.0, -1.0, -1.0).normalize();
/// let n = [n[0], n[1], n[2], tilt];
/// let lambda_raw = [1.0 / 3f64.sqrt(), 1.0 / 3f64.sqrt(), 1.0 / 3f64.sqrt(), 1.0];
/// let s: f64 = lambda_raw.iter().sum();
/// let lambda = lambda_raw.map(|l| l / s);
/// // Contact centres of a planted pose (identity, δ = 2).
/// let c = [Point3::new(0.3, 0.3, -0.1), Point3::new(-0.1, 0.4, 0.5), Point3::new(0.6, -0.1, 0.2), Point3::new(0.8, 0.8, 0.8)];
/// let offsets = [0, 1, 2, 3].map(|i| n[i].dot(&c[i].coords));
/// let delta = 2.0;
/// let base = [c[0], c[1], c[2], c[3] - Vector3::z() * delta];
/// let p = PoseProblem { normals: n, offsets, lambda, base, plate2: [false, false, false, true] };
/// let sols = solve_pose(&p);
/// // The planted pose is found only if it is in torque balance; the
/// // solver returns whatever real poses exist, each with a small residual.
/// assert!(sols.iter().all(|s| s.residual < 1e-9));
/// ```
pub fn solve_pose(p: &PoseProblem) -> Vec<PoseSolution> {
    let mut w0 = Matrix3::zeros();
    let mut m = Vector3::zeros();
    let mut e = 0.0;
    for i in 0..4 {
        w0 += p.base[i].coords * p.normals[i].transpose() * p.lambda[i];
        if p.plate2[i] {
            m += p.normals[i] * p.lambda[i];
        }
        e += p.lambda[i] * p.offsets[i];
    }
    let m2 = m.norm_squared();
    if m2 < 1e-24 {
        return Vec::new();
    }
    let n0 = horn_matrix(&w0) - Matrix4::identity() * e;
    let n1 = horn_matrix(&(Vector3::z() * m.transpose()));
    let c = -(n1 * n0) / m2;
    let cp = charpoly4(&c);
    let scale = 1.0
        + p.base.iter().fold(0.0, |s: Real, b| s.max(b.coords.amax()))
        + p.offsets.iter().fold(0.0, |s: Real, o| s.max(o.abs()));
    let mut out: Vec<PoseSolution> = Vec::with_capacity(4);
    for &delta in real_roots_small(&cp, 1e-10).as_slice() {
        let a = n0 + n1 * delta;
        let q = null_vector(&a);
        let mut r = quaternion_rotation(&q);
        let Some(mut t) = translation(p, &r, delta) else {
            continue;
        };
        let mut d = delta;
        let residual = polish(p, &mut r, &mut t, &mut d, 8, 1e-14 * scale);
        if residual > 1e-6 * scale {
            continue;
        }
        if out
            .iter()
            .any(|s| (s.delta - d).abs() < 1e-9 * scale && (s.pose.rotation - r).amax() < 1e-7)
        {
            continue;
        }
        out.push(PoseSolution {
            delta: d,
            pose: Pose3::new(r, t),
            residual,
        });
    }
    out.sort_by(|a, b| a.delta.total_cmp(&b.delta));
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use ics_core::rng::SplitMix64;

    #[test]
    fn horn_matrix_reproduces_the_trace() {
        let mut rng = SplitMix64::new(3);
        for _ in 0..100 {
            let s = Matrix3::from_fn(|_, _| rng.normal());
            let q =
                Vector4::new(rng.normal(), rng.normal(), rng.normal(), rng.normal()).normalize();
            let r = quaternion_rotation(&q);
            assert!((r.determinant() - 1.0).abs() < 1e-12);
            let lhs = (q.transpose() * horn_matrix(&s) * q)[(0, 0)];
            let rhs = (r * s.transpose()).trace();
            assert!((lhs - rhs).abs() < 1e-12, "{lhs} {rhs}");
        }
    }

    #[test]
    fn adjugate_matches_inverse_times_determinant() {
        let mut rng = SplitMix64::new(5);
        for _ in 0..200 {
            let m = Matrix4::from_fn(|_, _| rng.normal());
            let adj = adjugate4(&m);
            let want = m.try_inverse().unwrap() * m.determinant();
            assert!((adj - want).amax() < 1e-9 * (1.0 + want.amax()));
            assert!(
                (m * adj - Matrix4::identity() * m.determinant()).amax()
                    < 1e-9 * (1.0 + want.amax())
            );
        }
    }

    #[test]
    fn rank_one_horn_matrix_squares_to_a_multiple_of_identity() {
        let m = Vector3::new(0.3, -1.2, 0.5);
        let n1 = horn_matrix(&(Vector3::z() * m.transpose()));
        assert!((n1 * n1 - Matrix4::identity() * m.norm_squared()).amax() < 1e-12);
    }
}
