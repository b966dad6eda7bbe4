//! Independent re-verification of a grasp from the 3D geometry: it uses
//! only the part, the pin tips and the pose, not the quantities computed by
//! the planner.

use crate::grasp::Grasp;
use crate::params::GripperParams;
use ics_core::geometry::ConvexPolyhedron;
use ics_core::lp::{Cmp, LinearProgram, LpOutcome};
use ics_core::math::{Real, Vector3};
use serde::{Deserialize, Serialize};

/// The outcome of [`verify_grasp`]; each field is an independent check.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Verification {
    /// Largest distance of a contact point outside its face (≤ 0 inside).
    pub contact_outside: Real,
    /// Smallest distance from a tip centre to the part minus the radius
    /// (≥ 0: no penetration; 0 at contact).
    pub clearance: Real,
    /// Largest |distance| of a tip centre from its grown face plane.
    pub plane_error: Real,
    /// Lowest bottom-face vertex height (should be 0: resting on the plate).
    pub bottom_height: Real,
    /// Lowest tip sphere bottom above the plate (≥ 0).
    pub tip_above_plate: Real,
    /// Residual of the equilibrium equations with non-negative weights
    /// found by LP over the three pin wrenches and the bottom-vertex
    /// wrenches (None: no equilibrium).
    pub equilibrium_residual: Option<Real>,
    /// `nᵀ K n` recomputed in the gripper frame from eq. (4.6).
    pub margin: Real,
    /// Whether small rotations θ₀ ± ε leave no position where all three
    /// pins are clear of their face planes (a direct check of isolation).
    pub isolated: bool,
}

impl Verification {
    /// Whether all checks pass with tolerance `tol`.
    pub fn ok(&self, tol: Real) -> bool {
        self.contact_outside <= tol
            && self.clearance >= -tol
            && self.plane_error <= tol
            && self.bottom_height.abs() <= tol
            && self.tip_above_plate >= -tol
            && self.equilibrium_residual.is_some_and(|r| r <= 1e-7)
            && self.margin < 0.0
            && self.isolated
    }
}

/// Re-check a grasp of `part` from scratch.
pub fn verify_grasp(part: &ConvexPolyhedron, g: &Grasp, params: &GripperParams) -> Verification {
    let r = params.pin_radius;
    let placed = part.placed(&g.pose);
    let mut contact_outside: Real = Real::NEG_INFINITY;
    let mut clearance = Real::INFINITY;
    let mut plane_error: Real = 0.0;
    for i in 0..3 {
        let f = g.pin_faces[i];
        let n = placed.normal(f);
        let tip = g.pin_tips[i];
        let contact = tip + n * r;
        plane_error = plane_error.max(placed.plane(f).signed_distance(&contact).abs());
        // Distance of the contact outside the face polygon (edge lines).
        let vs = placed.face_vertices(f);
        let mut out: Real = Real::NEG_INFINITY;
        for k in 0..vs.len() {
            let a = vs[k];
            let b = vs[(k + 1) % vs.len()];
            let m = (-n).cross(&(b - a)).normalize();
            out = out.max(-m.dot(&(contact - a)));
        }
        contact_outside = contact_outside.max(out);
        clearance = clearance.min(placed.signed_distance(&tip) - r);
    }
    let bottom_height = placed
        .face_vertices(g.bottom_face)
        .iter()
        .map(|p| p.z)
        .fold(Real::INFINITY, Real::min);
    let tip_above_plate = g
        .pin_tips
        .iter()
        .map(|t| t.z - r)
        .fold(Real::INFINITY, Real::min);
    // Equilibrium: pins push along the inward normals at the contacts, the
    // plate pushes up (+z) at the bottom-face vertices; find weights ≥ 0
    // summing to 1 with zero total wrench.
    let mut wrenches: Vec<[Real; 6]> = Vec::new();
    for i in 0..3 {
        let n = placed.normal(g.pin_faces[i]);
        let p = g.pin_tips[i] + n * r;
        let t = p.coords.cross(&n);
        wrenches.push([n.x, n.y, n.z, t.x, t.y, t.z]);
    }
    for v in placed.face_vertices(g.bottom_face) {
        let n = Vector3::z();
        let t = v.coords.cross(&n);
        wrenches.push([n.x, n.y, n.z, t.x, t.y, t.z]);
    }
    let nw = wrenches.len();
    let mut lp = LinearProgram::new(nw);
    for k in 0..nw {
        lp.set_bounds(k, 0.0, Real::INFINITY);
    }
    // Pins strictly loaded: weight at least a small fraction.
    for k in 0..3 {
        lp.add(vec![(k, 1.0)], Cmp::Ge, 1e-6);
    }
    lp.add((0..nw).map(|k| (k, 1.0)).collect(), Cmp::Eq, 1.0);
    for row in 0..6 {
        lp.add(
            (0..nw).map(|k| (k, wrenches[k][row])).collect(),
            Cmp::Eq,
            0.0,
        );
    }
    let equilibrium_residual = match lp.solve() {
        LpOutcome::Optimal { x, .. } => {
            let mut res: Real = 0.0;
            for row in 0..6 {
                let s: Real = (0..nw).map(|k| x[k] * wrenches[k][row]).sum();
                res = res.max(s.abs());
            }
            Some(res)
        }
        _ => None,
    };
    // (4.6) directly: n = +z (bottom face inward normal), P_i the contacts.
    let nz = Vector3::z();
    let mut margin = 0.0;
    let mut mu_sum = 0.0;
    // μ from n = −Σ μ_i n_i.
    let nmat = nalgebra_cols([0, 1, 2].map(|i| placed.normal(g.pin_faces[i])));
    let mu = nmat
        .try_inverse()
        .map(|m| m * -nz)
        .unwrap_or_else(Vector3::zeros);
    for i in 0..3 {
        let ni = placed.normal(g.pin_faces[i]);
        let pc = g.pin_tips[i] + ni * r;
        margin +=
            mu[i] * (ni.cross(&nz).dot(&pc.coords.cross(&nz)) - r * ni.cross(&nz).norm_squared());
        mu_sum += mu[i];
    }
    let margin = margin / (1.0 + mu_sum);
    // Isolation: for θ₀ ± ε (rotation about the vertical through the
    // origin, part translated freely in x, y), maximise the smallest signed
    // clearance of the tips above their face planes. A negative optimum
    // means no such position exists.
    let mut isolated = true;
    for eps in [1e-3, -1e-3, 1e-2, -1e-2, 0.1, -0.1] {
        let rz = ics_core::math::rot_z(eps);
        let rot = rz * g.pose.rotation;
        let mut lp = LinearProgram::new(3); // x, y, s
                                            // Tip i clear of plane of face i: n_i'·(tip − (rz·X + t)) ... in
                                            // terms of t: plane after motion is n'·p = o' + n'·t.
        for i in 0..3 {
            let f = g.pin_faces[i];
            let n_part = part.normal(f);
            let o_part = part.offset(f) - r;
            let n = rot * n_part;
            // Plane: n·p = o_part + n·(rz·g.translation + t) with p in gripper frame.
            let base = o_part + n.dot(&(rz * g.pose.translation));
            // Clearance of the tip on the *outside*: base + n·t − n·tip ≥ s.
            let tip = g.pin_tips[i].coords;
            lp.add(
                vec![(0, n.x), (1, n.y), (2, -1.0)],
                Cmp::Ge,
                n.dot(&tip) - base,
            );
        }
        lp.set_bounds(0, -1e3, 1e3);
        lp.set_bounds(1, -1e3, 1e3);
        lp.set_bounds(2, -1e3, 1e3);
        lp.maximize(vec![0.0, 0.0, 1.0]);
        if let LpOutcome::Optimal { value, .. } = lp.solve() {
            if value >= 0.0 {
                isolated = false;
            }
        }
    }
    Verification {
        contact_outside,
        clearance,
        plane_error,
        bottom_height,
        tip_above_plate,
        equilibrium_residual,
        margin,
        isolated,
    }
}

fn nalgebra_cols(c: [Vector3; 3]) -> ics_core::math::Matrix3 {
    ics_core::math::Matrix3::from_columns(&c)
}
