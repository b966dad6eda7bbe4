//! Brute force from the part's real geometry (issue 14), shared by the
//! exact-region and plan-replay tests: pins are vertical capsules (a tip
//! sphere of radius r and a shaft of the same radius up to the top plate)
//! against the convex part itself — no shadows, no grown polytope, none of
//! the library's region code.

#![allow(dead_code)]

use ics_core::geometry::{point_segment_distance3, segment_segment_distance3, ConvexPolyhedron};
use ics_core::math::{rot_z, Point3, Pose3, Real, Vector3};
use std::collections::HashSet;

/// Distance from `p` to a convex face (vertex loop, unit normal).
fn point_face_distance(p: &Point3, face: &[Point3], normal: &Vector3) -> Real {
    let h = normal.dot(&(p - face[0]));
    let q = p - normal * h;
    let n = face.len();
    let (mut pos, mut neg) = (false, false);
    for k in 0..n {
        let s = (face[(k + 1) % n] - face[k])
            .cross(&(q - face[k]))
            .dot(normal);
        pos |= s > 0.0;
        neg |= s < 0.0;
    }
    if !(pos && neg) {
        return h.abs();
    }
    (0..n)
        .map(|k| point_segment_distance3(p, &face[k], &face[(k + 1) % n]))
        .fold(Real::INFINITY, Real::min)
}

/// Distance from the segment `[a, b]` to the convex polyhedron (0 when
/// they meet).
pub fn segment_part_distance(part: &ConvexPolyhedron, a: &Point3, b: &Point3) -> Real {
    // Does the segment enter the part? Clip its parameter by every face.
    let (mut lo, mut hi) = (0.0f64, 1.0f64);
    for f in 0..part.face_count() {
        let pl = part.plane(f);
        // Inside: signed_distance ≥ 0 (positive on the solid's side).
        let sa = pl.signed_distance(a);
        let sd = pl.signed_distance(b) - sa;
        if sd.abs() < 1e-300 {
            if sa < 0.0 {
                lo = 2.0;
                break;
            }
            continue;
        }
        let t = -sa / sd;
        if sd > 0.0 {
            lo = lo.max(t);
        } else {
            hi = hi.min(t);
        }
    }
    if lo <= hi {
        return 0.0;
    }
    let mut best = Real::INFINITY;
    for f in 0..part.face_count() {
        let vs = part.face_vertices(f);
        let n = -part.normal(f);
        best = best
            .min(point_face_distance(a, &vs, &n))
            .min(point_face_distance(b, &vs, &n));
        for k in 0..vs.len() {
            best = best.min(segment_segment_distance3(
                a,
                b,
                &vs[k],
                &vs[(k + 1) % vs.len()],
            ));
        }
    }
    best
}

/// A pin: tip centre `(x, y, z)` in the gripper frame; the capsule runs up
/// to `z_top`.
#[derive(Clone, Copy, Debug)]
pub struct Pin {
    /// Tip centre.
    pub tip: Point3,
}

/// Clearance of a pin from the placed part: distance of its axis segment
/// minus the radius (negative: the pin penetrates).
pub fn pin_clearance(placed: &ConvexPolyhedron, pin: &Pin, radius: Real, z_top: Real) -> Real {
    let top = Point3::new(pin.tip.x, pin.tip.y, z_top.max(pin.tip.z));
    segment_part_distance(placed, &pin.tip, &top) - radius
}

/// The free space of the part among fixed pins, over configurations
/// `(x, y, θ)`: the part at `Rz(θ)` about the vertical through `centre`
/// applied to `pose0`, then translated by `(x, y)`.
pub struct Scene {
    pub part: ConvexPolyhedron,
    pub pose0: Pose3,
    pub centre: Point3,
    pub pins: Vec<Pin>,
    pub radius: Real,
    pub z_top: Real,
}

impl Scene {
    pub fn new(part: &ConvexPolyhedron, pose0: Pose3, pins: Vec<Pin>, radius: Real) -> Self {
        let placed = part.placed(&pose0);
        let c = placed.centroid();
        let z_top = placed.vertices().iter().map(|v| v.z).fold(0.0, Real::max) + 2.0 * radius + 1.0;
        Scene {
            part: part.clone(),
            pose0,
            centre: Point3::new(c.x, c.y, 0.0),
            pins,
            radius,
            z_top,
        }
    }

    /// The part's pose at `(x, y, θ)`.
    pub fn pose(&self, x: Real, y: Real, th: Real) -> Pose3 {
        let rz = rot_z(th);
        let rot = rz * self.pose0.rotation;
        let c = self.centre.coords;
        let t = rz * (self.pose0.translation - c) + c + Vector3::new(x, y, 0.0);
        Pose3::new(rot, t)
    }

    /// The smallest pin clearance at `(x, y, θ)`.
    pub fn clearance(&self, x: Real, y: Real, th: Real) -> Real {
        let placed = self.part.placed(&self.pose(x, y, th));
        self.pins
            .iter()
            .map(|p| pin_clearance(&placed, p, self.radius, self.z_top))
            .fold(Real::INFINITY, Real::min)
    }

    /// Largest horizontal distance of a pin from the rotation centre.
    fn arm(&self) -> Real {
        self.pins
            .iter()
            .map(|p| (p.tip.x - self.centre.x).hypot(p.tip.y - self.centre.y))
            .fold(0.0, Real::max)
    }

    /// Flood fill from `start` over the box `[x ± half] × [y ± half] ×
    /// [θ range]` with `n × n × nt` cells (θ periodic when the range is the
    /// whole circle). Cells are classified from the clearance at their
    /// centre and a Lipschitz bound on the pins' motion relative to the
    /// part over the cell: *loose* floods every cell that may hold a free
    /// configuration (so "bounded" is certain), *strict* only cells entirely
    /// free (so "escaped" is certain). Returns `Some(true)` when the fill
    /// reaches the box boundary, `Some(false)` when it stays inside, `None`
    /// when the start cell is not flooded or `budget` cells are exceeded.
    pub fn escapes(
        &self,
        start: [Real; 3],
        half: Real,
        theta: (Real, Real),
        n: usize,
        nt: usize,
        strict: bool,
        budget: usize,
    ) -> Option<bool> {
        let periodic = theta.1 - theta.0 >= 2.0 * std::f64::consts::PI - 1e-12;
        let dx = 2.0 * half / n as Real;
        let dt = (theta.1 - theta.0) / nt as Real;
        let arm0 = self.arm();
        let (x0, y0) = (start[0] - half, start[1] - half);
        let free = |i: usize, j: usize, k: usize| {
            let x = x0 + (i as Real + 0.5) * dx;
            let y = y0 + (j as Real + 0.5) * dx;
            let t = theta.0 + (k as Real + 0.5) * dt;
            // Over the cell a pin moves relative to the part by at most the
            // translation's half-diagonal plus the rotation's arc at the
            // pin's distance from the (translated) rotation centre.
            let arm = arm0 + x.hypot(y) + 0.5 * dx * std::f64::consts::SQRT_2;
            let m = 0.5 * dx * std::f64::consts::SQRT_2 + 0.5 * dt * arm + 0.125 * dt * dt * arm;
            let c = self.clearance(x, y, t);
            if strict {
                c >= m
            } else {
                c > -m
            }
        };
        let si = ((start[0] - x0) / dx) as usize;
        let sj = ((start[1] - y0) / dx) as usize;
        let sk = (((start[2] - theta.0) / dt) as usize).min(nt - 1);
        if !free(si, sj, sk) {
            return None;
        }
        let mut seen: HashSet<(usize, usize, usize)> = HashSet::new();
        let mut stack = vec![(si, sj, sk)];
        seen.insert((si, sj, sk));
        while let Some((i, j, k)) = stack.pop() {
            if seen.len() > budget {
                return None;
            }
            if i == 0
                || j == 0
                || i + 1 == n
                || j + 1 == n
                || (!periodic && (k == 0 || k + 1 == nt))
            {
                return Some(true);
            }
            let kp = if k + 1 == nt { 0 } else { k + 1 };
            let km = if k == 0 { nt - 1 } else { k - 1 };
            for c in [
                (i - 1, j, k),
                (i + 1, j, k),
                (i, j - 1, k),
                (i, j + 1, k),
                (i, j, km),
                (i, j, kp),
            ] {
                if seen.insert(c) && free(c.0, c.1, c.2) {
                    stack.push(c);
                }
            }
        }
        Some(false)
    }
}

/// Pins of a step: plate cells and heights (in height steps) with the jaws
/// at `opening`.
pub fn pins_at(pins: &[(i64, i64, Real); 3], opening: Real, pitch: Real, step: Real) -> Vec<Pin> {
    pins.iter()
        .map(|&(c, r, h)| Pin {
            tip: Point3::new(c as Real * pitch, r as Real * pitch, opening - h * step),
        })
        .collect()
}
