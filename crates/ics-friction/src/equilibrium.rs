//! Does an equilibrium exist? The LP of thesis §7.3.3: contact forces in
//! their friction cones, the pushing robot's normal force fixed, and the
//! support's friction force inside a regular n-gon replacing the disc S_W.

use ics_core::lp::{Cmp, LinearProgram};
use ics_core::math::{cross2, rotate2, Point2, Real, Vector2};
use std::f64::consts::PI;

/// A frictional point contact on the polygon: where the robot touches and
/// the inward unit normal of the edge there (the friction cone's axis).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Contact {
    /// Contact point.
    pub point: Point2,
    /// Inward unit normal.
    pub normal: Vector2,
}

/// Friction against the supporting plane for the LP (§7.3.3): a force at
/// `centre` inside the regular n-gon with `sides` sides, edge normals at
/// angles `2πk/n`, and apothem `apothem · w`. `apothem = 1` is the smallest
/// n-gon enclosing the disc of radius `w` (the thesis's choice); `apothem =
/// cos(π/n)` is the largest inscribed one.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SupportPolygon {
    /// The centre of pressure (world).
    pub centre: Point2,
    /// The disc radius W.
    pub w: Real,
    /// Number of sides.
    pub sides: usize,
    /// Apothem as a fraction of W.
    pub apothem: Real,
}

/// Whether forces `f_i` in the friction cones of half-angle `alpha_f` at
/// `contacts`, with `Σ_{j ∈ pushers} f_j · n_j = force`, and (when
/// `support` is given) a support force `f_f` in its n-gon balance each
/// other (forces and moment). Without `support`, `f_f = 0` (W = 0) and the
/// value of `force` is immaterial. `scale` (a length of the part) divides
/// the moment equation.
///
/// Each cone force is `a e⁺ + b e⁻` with `a, b ≥ 0` and `e^± = R(±α_f) n`,
/// so the program has two non-negative variables per contact.
///
/// ```
/// use ics_core::math::{Point2, Vector2};
/// use ics_friction::equilibrium::{equilibrium_exists, Contact};
/// // Two opposite contacts on a line squeeze: equilibrium without friction.
/// let c = [
///     Contact { point: Point2::new(0.0, 0.0), normal: Vector2::new(1.0, 0.0) },
///     Contact { point: Point2::new(1.0, 0.0), normal: Vector2::new(-1.0, 0.0) },
/// ];
/// assert!(equilibrium_exists(&c, &[0], 0.0, 1.0, None, 1.0));
/// // Offset contacts need friction to balance the moment.
/// let d = [c[0], Contact { point: Point2::new(1.0, 0.3), ..c[1] }];
/// assert!(!equilibrium_exists(&d, &[0], 0.1, 1.0, None, 1.0));
/// assert!(equilibrium_exists(&d, &[0], 0.4, 1.0, None, 1.0));
/// ```
pub fn equilibrium_exists(
    contacts: &[Contact],
    pushers: &[usize],
    alpha_f: Real,
    force: Real,
    support: Option<&SupportPolygon>,
    scale: Real,
) -> bool {
    let Some(s) = support.filter(|s| s.sides > 8) else {
        return equilibrium_program(contacts, pushers, alpha_f, force, support, scale)
            .is_feasible();
    };
    // Cutting planes: a subset of the n-gon's sides is a relaxation, so
    // its infeasibility is final; a solution of it that satisfies every
    // side is a solution. Start from 8 sides, add the most violated.
    let mut active: Vec<usize> = (0..8).map(|k| k * s.sides / 8).collect();
    let edges: Vec<[Vector2; 2]> = contacts
        .iter()
        .map(|c| [rotate2(&c.normal, alpha_f), rotate2(&c.normal, -alpha_f)])
        .collect();
    let tol = 1e-9 * s.w.max(1e-300);
    for _ in 0..s.sides {
        let mut lp = equilibrium_program(contacts, pushers, alpha_f, force, Some(s), scale);
        // Keep the moment and normal-force rows, then the active sides.
        lp.rows.truncate(2);
        for &k in &active {
            let u = side_normal(k, s.sides);
            lp.add(component(&edges, &u), Cmp::Ge, -s.apothem * s.w);
        }
        let out = lp.solve();
        let Some(x) = out.point() else {
            return false;
        };
        let mut f = Vector2::zeros();
        for (i, e) in edges.iter().enumerate() {
            f += e[0] * x[2 * i] + e[1] * x[2 * i + 1];
        }
        // The support force is −f; its worst n-gon side.
        let (k, v) = (0..s.sides)
            .map(|k| (k, (-f).dot(&side_normal(k, s.sides))))
            .max_by(|a, b| a.1.total_cmp(&b.1))
            .expect("at least three sides");
        if v <= s.apothem * s.w + tol {
            return true;
        }
        if active.contains(&k) {
            // Numerical trouble: fall back to the full program.
            return equilibrium_program(contacts, pushers, alpha_f, force, support, scale)
                .is_feasible();
        }
        active.push(k);
    }
    equilibrium_program(contacts, pushers, alpha_f, force, support, scale).is_feasible()
}

fn side_normal(k: usize, n: usize) -> Vector2 {
    let a = 2.0 * PI * k as Real / n as Real;
    Vector2::new(a.cos(), a.sin())
}

fn component(edges: &[[Vector2; 2]], axis: &Vector2) -> Vec<(usize, Real)> {
    (0..edges.len())
        .flat_map(|i| {
            [
                (2 * i, edges[i][0].dot(axis)),
                (2 * i + 1, edges[i][1].dot(axis)),
            ]
        })
        .collect()
}

/// The linear program of [`equilibrium_exists`] (variables `a_0, b_0, a_1,
/// b_1, ...`, all non-negative).
pub fn equilibrium_program(
    contacts: &[Contact],
    pushers: &[usize],
    alpha_f: Real,
    force: Real,
    support: Option<&SupportPolygon>,
    scale: Real,
) -> LinearProgram {
    let m = contacts.len();
    let mut lp = LinearProgram::new(2 * m);
    for j in 0..2 * m {
        lp.set_bounds(j, 0.0, Real::INFINITY);
    }
    let edges: Vec<[Vector2; 2]> = contacts
        .iter()
        .map(|c| [rotate2(&c.normal, alpha_f), rotate2(&c.normal, -alpha_f)])
        .collect();
    let origin = support.map(|s| s.centre).unwrap_or(contacts[0].point);
    let inv = 1.0 / scale.max(1e-300);
    // Moment about the centre of pressure (where f_f acts).
    let mut row = Vec::with_capacity(2 * m);
    for (i, c) in contacts.iter().enumerate() {
        let arm = (c.point - origin) * inv;
        row.push((2 * i, cross2(&arm, &edges[i][0])));
        row.push((2 * i + 1, cross2(&arm, &edges[i][1])));
    }
    lp.add(row, Cmp::Eq, 0.0);
    // The pushing force's normal component.
    let ca = alpha_f.cos();
    let row: Vec<(usize, Real)> = pushers
        .iter()
        .flat_map(|&j| [(2 * j, ca), (2 * j + 1, ca)])
        .collect();
    lp.add(row, Cmp::Eq, if support.is_some() { force } else { 1.0 });
    let comp = |axis: &Vector2| -> Vec<(usize, Real)> {
        (0..m)
            .flat_map(|i| {
                [
                    (2 * i, edges[i][0].dot(axis)),
                    (2 * i + 1, edges[i][1].dot(axis)),
                ]
            })
            .collect()
    };
    match support {
        None => {
            lp.add(comp(&Vector2::x()), Cmp::Eq, 0.0);
            lp.add(comp(&Vector2::y()), Cmp::Eq, 0.0);
        }
        Some(s) => {
            // f_f = −Σ f_i must satisfy f_f · u_k ≤ apothem W.
            for k in 0..s.sides {
                lp.add(comp(&side_normal(k, s.sides)), Cmp::Ge, -s.apothem * s.w);
            }
        }
    }
    lp
}
