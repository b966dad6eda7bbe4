//! Second-order immobility (Rimon and Burdick), specialised to a
//! polyhedron touched by spherical fingers (eq. 3.2) and to its planar
//! analogue, a polygon touched by disc fingers.

use super::equilibrium::{
    closure, equilibrium, essential_equilibrium, null_space, Closure, Equilibrium,
    EssentialEquilibrium,
};
use crate::math::{skew, Matrix3, Point2, Point3, Real, Twist2, Twist3, Vector2, Vector3};
use crate::tolerances::Tolerances;
use nalgebra::DMatrix;
use serde::{Deserialize, Serialize};

/// A spherical finger of radius `radius` touching a polyhedral body at
/// `point`, where the body's inward unit normal is `normal`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct SphereContact {
    /// Contact point on the body's surface.
    pub point: Point3,
    /// The body's inward unit normal at the contact.
    pub normal: Vector3,
    /// The finger's radius (0 for a point finger).
    pub radius: Real,
}

/// A disc finger of radius `radius` touching a polygonal body at `point`,
/// where the body's inward unit normal is `normal`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct DiscContact {
    /// Contact point on the body's boundary.
    pub point: Point2,
    /// The body's inward unit normal at the contact.
    pub normal: Vector2,
    /// The finger's radius (0 for a point finger).
    pub radius: Real,
}

impl SphereContact {
    /// The contact wrench `(n, p × n)`.
    pub fn wrench(&self) -> Vec<Real> {
        let t = self.point.coords.cross(&self.normal);
        vec![self.normal.x, self.normal.y, self.normal.z, t.x, t.y, t.z]
    }
    /// `K_i = ([n×]ᵀ[p×])^S − r [n×]ᵀ[n×]` (thesis eq. 3.2).
    pub fn curvature(&self) -> Matrix3 {
        let nx = skew(&self.normal);
        let px = skew(&self.point.coords);
        let a = nx.transpose() * px;
        (a + a.transpose()) * 0.5 - nx.transpose() * nx * self.radius
    }
}

impl DiscContact {
    /// The contact wrench `(n, p × n)`.
    pub fn wrench(&self) -> Vec<Real> {
        vec![
            self.normal.x,
            self.normal.y,
            crate::math::cross2(&self.point.coords, &self.normal),
        ]
    }
    /// The planar curvature term `n · p − r` (eq. 3.2 restricted to
    /// rotations about the normal of the plane).
    pub fn curvature(&self) -> Real {
        self.normal.dot(&self.point.coords) - self.radius
    }
}

/// Whether a mobile configuration escapes at first order (a twist that
/// breaks or slides on every contact) or only at second order (curvature).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub enum EscapeOrder {
    /// A first-order free motion exists.
    First,
    /// The first-order free motions are blocked only to first order; the
    /// relative curvature lets the body escape.
    Second,
}

/// The mobility of a polyhedron touched by spherical fingers.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Mobility3 {
    /// The origin is strictly inside the convex hull of the wrenches.
    FormClosure {
        /// Strictly positive weights of a zero combination.
        weights: Vec<Real>,
    },
    /// Essential equilibrium with `K` negative definite on the reciprocal
    /// twists: no finite motion is possible.
    SecondOrderImmobile {
        /// The equilibrium weights (sum 1).
        weights: Vec<Real>,
        /// `K = Σ λ_i K_i`.
        curvature: Matrix3,
        /// The largest eigenvalue of `K` on the rotations of reciprocal
        /// twists (negative; further from 0 is more robust).
        margin: Real,
    },
    /// The body can move.
    Mobile {
        /// A twist along which it escapes.
        escape_twist: Twist3,
        /// At which order the escape is seen.
        order: EscapeOrder,
    },
    /// Second-order analysis is inconclusive (a zero eigenvalue of `K`, or
    /// a non-essential equilibrium without a first-order escape).
    Indeterminate {
        /// Why.
        reason: String,
    },
}

impl Mobility3 {
    /// Whether the body is immobilized (form closure or second order).
    pub fn is_immobile(&self) -> bool {
        matches!(
            self,
            Mobility3::FormClosure { .. } | Mobility3::SecondOrderImmobile { .. }
        )
    }
}

/// The mobility of a polygon touched by disc fingers.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub enum Mobility2 {
    /// The origin is strictly inside the convex hull of the wrenches.
    FormClosure {
        /// Strictly positive weights of a zero combination.
        weights: Vec<Real>,
    },
    /// Essential equilibrium with negative relative curvature.
    SecondOrderImmobile {
        /// The equilibrium weights (sum 1).
        weights: Vec<Real>,
        /// `Σ λ_i (n_i · p_i − r_i)`, negative.
        margin: Real,
    },
    /// The body can move.
    Mobile {
        /// A twist along which it escapes.
        escape_twist: Twist2,
        /// At which order the escape is seen.
        order: EscapeOrder,
    },
    /// Inconclusive.
    Indeterminate {
        /// Why.
        reason: String,
    },
}

impl Mobility2 {
    /// Whether the body is immobilized (form closure or second order).
    pub fn is_immobile(&self) -> bool {
        matches!(
            self,
            Mobility2::FormClosure { .. } | Mobility2::SecondOrderImmobile { .. }
        )
    }
}

/// `K = Σ λ_i K_i` for the given weights (eq. 3.2).
pub fn curvature_matrix3(contacts: &[SphereContact], weights: &[Real]) -> Matrix3 {
    contacts
        .iter()
        .zip(weights)
        .fold(Matrix3::zeros(), |acc, (c, &l)| acc + c.curvature() * l)
}

/// `Σ λ_i (n_i · p_i − r_i)` for the given weights.
pub fn curvature_scalar2(contacts: &[DiscContact], weights: &[Real]) -> Real {
    contacts
        .iter()
        .zip(weights)
        .map(|(c, l)| l * c.curvature())
        .sum()
}

/// A twist with `w_i · t ≥ 0` for all wrenches and positive sum, if any.
fn breaking_twist(wrenches: &[Vec<Real>], tol: &Tolerances) -> Option<Vec<Real>> {
    use crate::lp::{Cmp, LinearProgram};
    let m = wrenches[0].len();
    let mut lp = LinearProgram::new(m);
    for k in 0..m {
        lp.set_bounds(k, -1.0, 1.0);
    }
    let mut obj = vec![0.0; m];
    for w in wrenches {
        lp.add((0..m).map(|k| (k, w[k])).collect(), Cmp::Ge, 0.0);
        for k in 0..m {
            obj[k] += w[k];
        }
    }
    lp.maximize(obj);
    let out = lp.solve();
    let v = out.value()?;
    (v > 1e3 * tol.lp.max(1e-9)).then(|| out.point().expect("optimal").to_vec())
}

/// Classify the mobility of a polyhedron under spherical-finger contacts:
/// form closure; else equilibrium (LP); else essential equilibrium; then
/// the sign of `K` on the reciprocal twists (§2.3, §3.3.1).
///
/// ```
/// use ics_core::mobility::{classify3, Mobility3, SphereContact};
/// use ics_core::{shapes, Tolerances};
/// // Point fingers at the face centroids of a regular tetrahedron.
/// let t = shapes::regular_tetrahedron(1.0);
/// let c: Vec<SphereContact> = (0..4)
///     .map(|f| SphereContact { point: t.face_center(f), normal: t.normal(f), radius: 0.0 })
///     .collect();
/// assert!(matches!(classify3(&c, &Tolerances::default()), Mobility3::SecondOrderImmobile { .. }));
/// ```
pub fn classify3(contacts: &[SphereContact], tol: &Tolerances) -> Mobility3 {
    let ws: Vec<Vec<Real>> = contacts.iter().map(|c| c.wrench()).collect();
    if let Closure::FormClosure { weights, .. } = closure(&ws, tol) {
        return Mobility3::FormClosure { weights };
    }
    if let Equilibrium::NotInEquilibrium { escape } = equilibrium(&ws, tol) {
        return Mobility3::Mobile {
            escape_twist: twist3(&escape),
            order: EscapeOrder::First,
        };
    }
    // Reciprocal twists: the null space of Wᵀ. A reciprocal pure
    // translation slides on every contact: the body is free to move.
    let w = DMatrix::from_fn(contacts.len(), 6, |r, c| ws[r][c]);
    let (_, recip) = null_space(&w, tol.eigen.max(1e-12) * 10.0);
    let omega = recip.rows(3, 3).into_owned();
    let (_, omega_null) = null_space(&omega, 1e-12);
    if omega_null.ncols() > 0 {
        let t = &recip * omega_null.column(0);
        return Mobility3::Mobile {
            escape_twist: twist3(t.as_slice()),
            order: EscapeOrder::First,
        };
    }
    let weights = match essential_equilibrium(&ws, tol) {
        EssentialEquilibrium::Essential { weights } => weights,
        other => {
            return match breaking_twist(&ws, tol) {
                Some(t) => Mobility3::Mobile {
                    escape_twist: twist3(&t),
                    order: EscapeOrder::First,
                },
                None => Mobility3::Indeterminate {
                    reason: format!("equilibrium is not essential ({other:?})"),
                },
            }
        }
    };
    let k = curvature_matrix3(contacts, &weights);
    // Orthonormal basis U of the rotations of reciprocal twists.
    let svd = omega.clone().svd(true, false);
    let u_full = svd.u.expect("requested U");
    let r = svd
        .singular_values
        .iter()
        .filter(|s| **s > 1e-12 * svd.singular_values.max())
        .count();
    let u = u_full.columns(0, r).into_owned();
    let q = u.transpose() * DMatrix::from_fn(3, 3, |i, j| k[(i, j)]) * &u;
    let eig = nalgebra::SymmetricEigen::new(q);
    let (imax, &lmax) = eig
        .eigenvalues
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))
        .expect("non-empty");
    let kscale = k.amax().max(1e-300);
    let etol = tol.eigen * kscale.max(1.0);
    if lmax < -etol {
        Mobility3::SecondOrderImmobile {
            weights,
            curvature: k,
            margin: lmax,
        }
    } else if lmax > etol {
        let om = &u * eig.eigenvectors.column(imax);
        // The reciprocal twist with this rotation: solve recip_ω c = om.
        let c = omega
            .clone()
            .svd(true, true)
            .solve(&om, 1e-12)
            .expect("solvable");
        let t = &recip * c;
        Mobility3::Mobile {
            escape_twist: twist3(t.as_slice()),
            order: EscapeOrder::Second,
        }
    } else {
        Mobility3::Indeterminate {
            reason: format!(
                "K is singular on the reciprocal twists (largest eigenvalue {lmax:.3e})"
            ),
        }
    }
}

fn twist3(t: &[Real]) -> Twist3 {
    Twist3::new(
        Vector3::new(t[0], t[1], t[2]),
        Vector3::new(t[3], t[4], t[5]),
    )
}

fn twist2(t: &[Real]) -> Twist2 {
    Twist2::new(Vector2::new(t[0], t[1]), t[2])
}

/// Classify the mobility of a polygon under disc-finger contacts (the
/// planar analogue of [`classify3`]).
///
/// ```
/// use ics_core::mobility::{classify2, DiscContact, Mobility2};
/// use ics_core::{shapes, Tolerances};
/// // Fingers at the edge midpoints of an equilateral triangle (§2.3).
/// let t = shapes::equilateral_triangle(1.0);
/// let c: Vec<DiscContact> = (0..3)
///     .map(|k| {
///         let (a, b) = t.edge(k);
///         DiscContact { point: nalgebra::center(&a, &b), normal: t.edge_normal(k), radius: 0.0 }
///     })
///     .collect();
/// assert!(matches!(classify2(&c, &Tolerances::default()), Mobility2::SecondOrderImmobile { .. }));
/// ```
pub fn classify2(contacts: &[DiscContact], tol: &Tolerances) -> Mobility2 {
    let ws: Vec<Vec<Real>> = contacts.iter().map(|c| c.wrench()).collect();
    if let Closure::FormClosure { weights, .. } = closure(&ws, tol) {
        return Mobility2::FormClosure { weights };
    }
    if let Equilibrium::NotInEquilibrium { escape } = equilibrium(&ws, tol) {
        return Mobility2::Mobile {
            escape_twist: twist2(&escape),
            order: EscapeOrder::First,
        };
    }
    let w = DMatrix::from_fn(contacts.len(), 3, |r, c| ws[r][c]);
    let (_, recip) = null_space(&w, tol.eigen.max(1e-12) * 10.0);
    // A reciprocal pure translation escapes at first order.
    let omega = recip.rows(2, 1).into_owned();
    let (_, omega_null) = null_space(&omega, 1e-12);
    if omega_null.ncols() > 0 {
        let t = &recip * omega_null.column(0);
        return Mobility2::Mobile {
            escape_twist: twist2(t.as_slice()),
            order: EscapeOrder::First,
        };
    }
    let weights = match essential_equilibrium(&ws, tol) {
        EssentialEquilibrium::Essential { weights } => weights,
        other => {
            return match breaking_twist(&ws, tol) {
                Some(t) => Mobility2::Mobile {
                    escape_twist: twist2(&t),
                    order: EscapeOrder::First,
                },
                None => Mobility2::Indeterminate {
                    reason: format!("equilibrium is not essential ({other:?})"),
                },
            }
        }
    };
    let kappa = curvature_scalar2(contacts, &weights);
    let scale = contacts
        .iter()
        .map(|c| c.point.coords.norm() + c.radius)
        .fold(1.0, Real::max);
    let etol = tol.eigen * scale;
    if kappa < -etol {
        Mobility2::SecondOrderImmobile {
            weights,
            margin: kappa,
        }
    } else if kappa > etol {
        // The reciprocal twist with unit rotation.
        let col = recip.column(0);
        let t = col / col[2];
        Mobility2::Mobile {
            escape_twist: twist2(t.as_slice()),
            order: EscapeOrder::Second,
        }
    } else {
        Mobility2::Indeterminate {
            reason: format!("relative curvature vanishes ({kappa:.3e})"),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shapes;

    fn tol() -> Tolerances {
        Tolerances::default()
    }

    fn midpoint_contacts(
        p: &crate::geometry::ConvexPolygon,
        edges: &[usize],
        r: Real,
    ) -> Vec<DiscContact> {
        edges
            .iter()
            .map(|&k| {
                let (a, b) = p.edge(k);
                DiscContact {
                    point: nalgebra::center(&a, &b),
                    normal: p.edge_normal(k),
                    radius: r,
                }
            })
            .collect()
    }

    #[test]
    fn equilateral_triangle_midpoints_are_second_order_immobile() {
        // Thesis §2.3: in equilibrium, not force closure, yet immobilized.
        let t = shapes::equilateral_triangle(2.0);
        let c = midpoint_contacts(&t, &[0, 1, 2], 0.0);
        let ws: Vec<Vec<Real>> = c.iter().map(|c| c.wrench()).collect();
        assert!(matches!(
            equilibrium(&ws, &tol()),
            Equilibrium::InEquilibrium { .. }
        ));
        assert!(matches!(closure(&ws, &tol()), Closure::NotClosure { .. }));
        match classify2(&c, &tol()) {
            Mobility2::SecondOrderImmobile { weights, margin } => {
                for w in weights {
                    assert!((w - 1.0 / 3.0).abs() < 1e-9);
                }
                // Σλ(n·p) = −inradius = −side/(2√3).
                assert!(
                    (margin + 2.0 / (2.0 * 3f64.sqrt())).abs() < 1e-9,
                    "{margin}"
                );
            }
            m => panic!("expected immobile, got {m:?}"),
        }
    }

    #[test]
    fn square_with_three_midpoint_fingers_is_mobile() {
        let sq = crate::geometry::ConvexPolygon::regular(4, 1.0, std::f64::consts::FRAC_PI_4);
        let c = midpoint_contacts(&sq, &[0, 1, 2], 0.0);
        match classify2(&c, &tol()) {
            Mobility2::Mobile {
                escape_twist,
                order,
            } => {
                assert_eq!(order, EscapeOrder::First);
                // The escape breaks or slides on every contact.
                for ci in &c {
                    let w = crate::math::Wrench2::from_contact(&ci.point, &ci.normal);
                    assert!(w.power(&escape_twist) >= -1e-9);
                }
            }
            m => panic!("expected mobile, got {m:?}"),
        }
    }

    #[test]
    fn tetrahedron_concurrent_normals_matches_hand_calculation() {
        // Regular tetrahedron of edge a, fingers of radius r at the face
        // centroids (normals concurrent at the centre). By symmetry
        // λ_i = 1/4, p_i = −ρ n_i (ρ the inradius) with the centre at the
        // origin, so K_i = −(ρ + r)(I − n_i n_iᵀ). Σ n_i n_iᵀ = (4/3) I for
        // the four normals, hence K = −(ρ + r)/4 · (4 − 4/3) I
        // = −(2/3)(ρ + r) I: negative definite.
        let a = 3.0;
        let r = 0.2;
        let t0 = shapes::regular_tetrahedron(a);
        let c0 = t0.centroid();
        let t = t0.transformed(&Matrix3::identity(), &-c0.coords);
        let rho = a / (2.0 * 6f64.sqrt());
        let contacts: Vec<SphereContact> = (0..4)
            .map(|f| SphereContact {
                point: t.face_center(f),
                normal: t.normal(f),
                radius: r,
            })
            .collect();
        for c in &contacts {
            assert!((c.point.coords + c.normal * rho).norm() < 1e-12);
        }
        match classify3(&contacts, &tol()) {
            Mobility3::SecondOrderImmobile {
                weights,
                curvature,
                margin,
            } => {
                for w in &weights {
                    assert!((w - 0.25).abs() < 1e-9);
                }
                let expect = Matrix3::identity() * (-(2.0 / 3.0) * (rho + r));
                assert!((curvature - expect).amax() < 1e-9, "{curvature}");
                assert!((margin + (2.0 / 3.0) * (rho + r)).abs() < 1e-9);
            }
            m => panic!("expected immobile, got {m:?}"),
        }
    }

    #[test]
    fn cube_with_four_fingers_can_translate() {
        let c = shapes::cube(1.0);
        // Fingers on the bottom, top, left and right faces: the cube slides
        // along y.
        let contacts: Vec<SphereContact> = [0, 1, 4, 5]
            .iter()
            .map(|&f| SphereContact {
                point: c.face_center(f),
                normal: c.normal(f),
                radius: 0.1,
            })
            .collect();
        match classify3(&contacts, &tol()) {
            Mobility3::Mobile { escape_twist, .. } => {
                for ci in &contacts {
                    let w = crate::math::Wrench3::from_contact(&ci.point, &ci.normal);
                    assert!(w.power(&escape_twist) >= -1e-9);
                }
            }
            m => panic!("expected mobile, got {m:?}"),
        }
    }
}
