//! An independent re-check of a fixture, from its integer locators, its
//! pose and the part alone: nothing computed by the planner except the
//! pose is trusted.
//!
//! [`verify_fixture`] checks the locator placement rules, that each
//! locator centre is at distance `r` from the placed part with its closest
//! point inside the named face, that no locator penetrates, that the part
//! lies between the plates, equilibrium (by a fresh least-squares
//! solve), and `K ≺ 0` (recomputed in the world frame).
//! [`probe_motions`] tests second-order immobility by brute force: it
//! moves the part along sampled twists `ξ` that keep every contact at
//! first order and measures the actual λ-weighted second-order gap.

use crate::fixture::Fixture;
use crate::params::FixtureParams;
use ics_core::geometry::ConvexPolyhedron;
use ics_core::math::{skew, Matrix3, Point3, Real, Vector3};
use nalgebra::{DMatrix, SMatrix};

/// Re-check a fixture; the error lists every violated condition.
pub fn verify_fixture(
    part: &ConvexPolyhedron,
    params: &FixtureParams,
    f: &Fixture,
) -> Result<(), String> {
    let mut errs: Vec<String> = Vec::new();
    let scale = part.diameter().max(1.0);
    let tol = 1e-7 * scale;
    let r = params.locator_radius;
    let k = params.grid as i64 - 1;
    let h = params.heights as i64 - 1;
    // Placement rules.
    let l = &f.locators;
    if l[0].plate != 1 || l[0].cell != [0, 0] || l[0].height != 0 {
        errs.push(format!(
            "locator 1 is {:?}, not plate 1, cell [0, 0], height 0",
            l[0]
        ));
    }
    let p1: Vec<usize> = (0..4).filter(|&i| l[i].plate == 1).collect();
    let p2: Vec<usize> = (0..4).filter(|&i| l[i].plate == 2).collect();
    if p1.len() != f.kind.plate1_count() || p1.iter().any(|&i| i >= p1.len()) {
        errs.push(format!(
            "plates {:?} do not match type {}",
            l.map(|x| x.plate),
            f.kind.name()
        ));
    }
    if p2.first().map(|&i| l[i].height) != Some(0) {
        errs.push("the first plate-2 locator does not have height 0".into());
    }
    for idx in [&p1, &p2] {
        if idx.windows(2).any(|w| f.faces[w[0]] >= f.faces[w[1]]) {
            errs.push(format!(
                "faces {:?} are not increasing within a plate",
                f.faces
            ));
        }
        for a in 0..idx.len() {
            for b in (a + 1)..idx.len() {
                if l[idx[a]].cell == l[idx[b]].cell {
                    errs.push(format!(
                        "two locators in hole {:?} of plate {}",
                        l[idx[a]].cell, l[idx[a]].plate
                    ));
                }
            }
        }
        let hs: Vec<i64> = idx.iter().map(|&i| l[i].height).collect();
        if let (Some(lo), Some(hi)) = (hs.iter().min(), hs.iter().max()) {
            if hi - lo > h {
                errs.push(format!("heights {hs:?} span more than H − 1 = {h}"));
            }
        }
    }
    for axis in 0..2 {
        let v: Vec<i64> = l.iter().map(|x| x.cell[axis]).collect();
        if v.iter().max().unwrap() - v.iter().min().unwrap() > k {
            errs.push(format!("cells span more than K − 1 = {k} on axis {axis}"));
        }
    }
    // Centres from the integers.
    let delta = f.plate_separation;
    let centres: Vec<Point3> = l
        .iter()
        .map(|x| {
            let (cx, cy) = (
                x.cell[0] as Real * params.pitch,
                x.cell[1] as Real * params.pitch,
            );
            let z = x.height as Real * params.height_step;
            if x.plate == 1 {
                Point3::new(cx, cy, z)
            } else {
                Point3::new(cx, cy, delta - z)
            }
        })
        .collect();
    for i in 0..4 {
        if (centres[i] - f.locator_centers[i]).norm() > tol {
            errs.push(format!(
                "locator {} centre {:?} does not match its hole and height",
                i + 1,
                f.locator_centers[i]
            ));
        }
    }
    // The placed part.
    let rot = f.pose.rotation;
    if (rot.transpose() * rot - Matrix3::identity()).amax() > 1e-9
        || (rot.determinant() - 1.0).abs() > 1e-9
    {
        errs.push("the pose's rotation is not a rotation".into());
    }
    let placed = part.transformed(&rot, &f.pose.translation);
    for (i, c) in centres.iter().enumerate() {
        let d = placed.signed_distance(c);
        if (d - r).abs() > tol {
            errs.push(format!(
                "locator {} is at distance {d} from the part, not r = {r}",
                i + 1
            ));
        }
        // Its closest point: the foot on the named face's plane, inside.
        let fi = f.faces[i];
        let n = placed.normal(fi);
        let foot = c - n * placed.plane(fi).signed_distance(c);
        if placed.plane(fi).signed_distance(&foot).abs() > tol
            || !placed.face_contains(fi, &foot, tol)
        {
            errs.push(format!(
                "locator {} does not touch face {} inside it",
                i + 1,
                fi
            ));
        }
        if (foot - f.contacts[i]).norm() > tol {
            errs.push(format!(
                "contact {} is not the foot of locator {} on face {fi}",
                i + 1,
                i + 1
            ));
        }
        let up = if l[i].plate == 1 { n.z } else { -n.z };
        if up <= 0.0 {
            errs.push(format!("face {fi} does not face plate {}", l[i].plate));
        }
    }
    // Plates of the most open realization: the tallest locator of each
    // plate has height index H − 1.
    let top = params.heights as i64 - 1;
    let max1 = p1.iter().map(|&i| l[i].height).max().unwrap_or(0);
    let max2 = p2.iter().map(|&i| l[i].height).max().unwrap_or(0);
    let z_lo = -((top - max1) as Real) * params.height_step;
    let z_hi = delta + (top - max2) as Real * params.height_step;
    if placed
        .vertices()
        .iter()
        .any(|v| v.z < z_lo - tol || v.z > z_hi + tol)
    {
        errs.push("the part is not between the plates".into());
    }
    // Equilibrium: least-squares weights of the world wrenches.
    let normals: Vec<Vector3> = (0..4).map(|i| placed.normal(f.faces[i])).collect();
    let wr = wrench_matrix(f, &normals);
    let w = DMatrix::from_fn(6, 4, |row, i| wr[(i, row)]);
    let svd = w.clone().svd(true, true);
    let vt = svd.v_t.as_ref().expect("v_t");
    let (imin, smin) =
        svd.singular_values
            .iter()
            .enumerate()
            .fold(
                (0, Real::INFINITY),
                |m, (i, &s)| if s < m.1 { (i, s) } else { m },
            );
    let mut lam: Vec<Real> = vt.row(imin).iter().copied().collect();
    let s: Real = lam.iter().sum();
    lam.iter_mut().for_each(|x| *x /= s);
    if smin > 1e-7 * scale || lam.iter().any(|&x| x <= 0.0) {
        errs.push(format!(
            "no positive equilibrium (smallest singular value {smin:e}, weights {lam:?})"
        ));
    }
    if lam
        .iter()
        .zip(&f.equilibrium_weights)
        .any(|(a, b)| (a - b).abs() > 1e-6)
        || (f.equilibrium_weights.iter().sum::<Real>() - 1.0).abs() > 1e-9
    {
        errs.push(format!(
            "equilibrium weights {:?} differ from the recomputed {lam:?}",
            f.equilibrium_weights
        ));
    }
    // K in the world frame: K_i = sym([n×]ᵀ[p×]) − r [n×]ᵀ[n×].
    let mut kk = Matrix3::zeros();
    for i in 0..4 {
        let nx = skew(&normals[i]);
        let px = skew(&f.contacts[i].coords);
        let a = nx.transpose() * px;
        kk += ((a + a.transpose()) * 0.5 - nx.transpose() * nx * r) * lam[i];
    }
    let max_eig = kk.symmetric_eigenvalues().max();
    if max_eig >= 0.0 {
        errs.push(format!(
            "K is not negative definite (largest eigenvalue {max_eig:e})"
        ));
    } else if (-max_eig - f.immobility_margin).abs() > 1e-6 * scale {
        errs.push(format!(
            "immobility margin {} differs from the recomputed {}",
            f.immobility_margin, -max_eig
        ));
    }
    if errs.is_empty() {
        Ok(())
    } else {
        Err(errs.join("; "))
    }
}

/// The smallest gap `dist(c_i, part) − r` over the locators after moving
/// the part by the rigid motion `exp(ε ξ + ε² α)` (world frame, about the
/// origin; twists are `(v, ω)`). Negative: some locator penetrates.
pub fn motion_gap(
    part: &ConvexPolyhedron,
    f: &Fixture,
    r: Real,
    xi: &[Real; 6],
    alpha: &[Real; 6],
    eps: Real,
) -> Real {
    motion_gaps(part, f, r, xi, alpha, eps)
        .into_iter()
        .fold(Real::INFINITY, Real::min)
}

/// The gap `dist(c_i, part) − r` of each locator after the motion of
/// [`motion_gap`].
pub fn motion_gaps(
    part: &ConvexPolyhedron,
    f: &Fixture,
    r: Real,
    xi: &[Real; 6],
    alpha: &[Real; 6],
    eps: Real,
) -> [Real; 4] {
    let tw: [Real; 6] = std::array::from_fn(|k| eps * xi[k] + eps * eps * alpha[k]);
    let omega = Vector3::new(tw[3], tw[4], tw[5]);
    let v = Vector3::new(tw[0], tw[1], tw[2]);
    // exp of the twist: rotation exp([ω×]) and translation V v.
    let th = omega.norm();
    let wx = skew(&omega);
    let (a, b, c) = if th < 1e-8 {
        (
            1.0 - th * th / 6.0,
            0.5 - th * th / 24.0,
            1.0 / 6.0 - th * th / 120.0,
        )
    } else {
        (
            th.sin() / th,
            (1.0 - th.cos()) / (th * th),
            (th - th.sin()) / (th * th * th),
        )
    };
    let dr = Matrix3::identity() + wx * a + wx * wx * b;
    let vmat = Matrix3::identity() + wx * b + wx * wx * c;
    let dt = vmat * v;
    let rot = dr * f.pose.rotation;
    let t = dr * f.pose.translation + dt;
    let placed = part.transformed(&rot, &t);
    f.locator_centers.map(|c| placed.signed_distance(&c) - r)
}

/// The contact wrenches `(n, p × n)` of a fixture (world frame) as rows;
/// the power of a twist `(v, ω)` on row i is `n·v + (p × n)·ω`.
fn wrench_matrix(f: &Fixture, normals: &[Vector3]) -> SMatrix<Real, 4, 6> {
    SMatrix::<Real, 4, 6>::from_fn(|i, k| {
        let t = f.contacts[i].coords.cross(&normals[i]);
        if k < 3 {
            normals[i][k]
        } else {
            t[k - 3]
        }
    })
}

/// An orthonormal basis of the twists `(v, ω)` reciprocal to the four
/// contact wrenches of a fixture (world frame): the motions that keep
/// every contact at first order.
pub fn reciprocal_twists(part: &ConvexPolyhedron, f: &Fixture) -> [[Real; 6]; 2] {
    let normals: Vec<Vector3> = (0..4)
        .map(|i| f.pose.rotation * part.normal(f.faces[i]))
        .collect();
    let w = SMatrix::<Real, 4, 6>::from_fn(|i, k| {
        let t = f.contacts[i].coords.cross(&normals[i]);
        // Power of twist (v, ω) on wrench (n, p × n): n·v + (p×n)·ω.
        if k < 3 {
            normals[i][k]
        } else {
            t[k - 3]
        }
    });
    let svd = nalgebra::SVD::new(w.transpose() * w, true, true);
    let vt = svd.v_t.expect("v_t");
    let mut order: Vec<usize> = (0..6).collect();
    order.sort_by(|&a, &b| svd.singular_values[a].total_cmp(&svd.singular_values[b]));
    [0, 1].map(|j| std::array::from_fn(|k| vt[(order[j], k)]))
}

/// The brute-force second-order test of one reciprocal direction `ξ`:
/// `Σ λ_i g_i(ε ξ) / ε²`, where `g_i` is the actual gap of locator `i`
/// after the motion `exp(ε ξ)` (odd terms cancelled by averaging `±ε`).
/// Along a reciprocal twist the gaps vanish at first order, so this is the
/// λ-weighted second-order gap; by LP duality no acceleration can keep
/// every gap non-negative when it is negative (the weights are the unique
/// equilibrium), which is second-order immobility along `ξ` (§3.3.1).
pub fn second_order_gap(
    part: &ConvexPolyhedron,
    f: &Fixture,
    r: Real,
    xi: &[Real; 6],
    eps: Real,
) -> Real {
    let zero = [0.0; 6];
    let neg: [Real; 6] = xi.map(|x| -x);
    let gp = motion_gaps(part, f, r, xi, &zero, eps);
    let gm = motion_gaps(part, f, r, &neg, &zero, eps);
    (0..4)
        .map(|i| f.equilibrium_weights[i] * 0.5 * (gp[i] + gm[i]))
        .sum::<Real>()
        / (eps * eps)
}

/// Brute-force immobility probe: [`second_order_gap`] on `samples`
/// directions evenly spread over the circle of unit reciprocal twists.
/// Returns the largest value found: negative when every sampled direction
/// makes some locator penetrate whatever the acceleration.
pub fn probe_motions(
    part: &ConvexPolyhedron,
    f: &Fixture,
    r: Real,
    samples: usize,
    eps: Real,
) -> Real {
    let basis = reciprocal_twists(part, f);
    (0..samples)
        .map(|k| {
            let th = k as Real * std::f64::consts::PI / samples as Real;
            let (s, c) = th.sin_cos();
            let xi: [Real; 6] = std::array::from_fn(|j| c * basis[0][j] + s * basis[1][j]);
            second_order_gap(part, f, r, &xi, eps)
        })
        .fold(Real::NEG_INFINITY, Real::max)
}
