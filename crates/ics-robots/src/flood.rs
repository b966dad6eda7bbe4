//! Brute-force cage check: a flood fill of the discretized (x, y, θ) free
//! space of the polygon among three fixed point robots.
//!
//! It shares nothing with the closed forms of [`crate::cage`]: a cell is a
//! box of configurations, free-ness is judged from a clearance function
//! that is 1-Lipschitz in the robot's polygon-frame position, and the
//! margin of a cell bounds how far a robot can move (in the polygon frame)
//! across it. [`FloodMode::Possible`] keeps every cell that might contain a
//! free configuration (an over-approximation: if it is bounded, the true
//! free component is bounded); [`FloodMode::Definite`] keeps only cells
//! entirely free (an under-approximation: an escape it finds is real).

use crate::grasp::GrownEdge;
use ics_core::geometry::ConvexPolygon;
use ics_core::math::Pose2;
use ics_core::math::{Point2, Real, Vector2};
use std::collections::{BinaryHeap, HashSet};

/// What blocks a robot.
#[derive(Clone, Debug)]
pub enum Geometry {
    /// The true geometry: robot discs of the given radius against the whole
    /// polygon (Minkowski sum with rounded corners).
    True {
        /// The polygon (not grown).
        polygon: ConvexPolygon,
        /// Robot radius.
        radius: Real,
    },
    /// The thesis model: robot i is blocked only by the half-strip behind
    /// its grown edge segment (`lines[i]`), nothing else.
    Model {
        /// One grown edge per robot.
        lines: [GrownEdge; 3],
    },
}

impl Geometry {
    /// Clearance of robot `i` at polygon-frame position `p` (positive free,
    /// 1-Lipschitz in `p`).
    pub fn clearance(&self, i: usize, p: &Point2) -> Real {
        match self {
            Geometry::True { polygon, radius } => polygon.signed_distance(p) - radius,
            Geometry::Model { lines } => {
                let l = &lines[i];
                let h = l.offset - l.normal.dot(&p.coords);
                let eta = l.direction.dot(&p.coords);
                h.max(l.eta_min - eta).max(eta - l.eta_max)
            }
        }
    }
}

/// How cells are judged.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FloodMode {
    /// Keep cells that may contain a free configuration.
    Possible,
    /// Keep cells that are entirely free.
    Definite,
}

/// Grid and limits of a flood fill.
#[derive(Clone, Copy, Debug)]
pub struct FloodParams {
    /// Cell size in x and y.
    pub cell: Real,
    /// Cell size in θ (rounded so that 2π is a whole number of cells).
    pub dtheta: Real,
    /// Escape: a reached translation farther than this from the seed.
    pub bound: Real,
    /// Give up (inconclusive) after this many cells.
    pub max_cells: usize,
}

/// The outcome of a flood fill.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FloodResult {
    /// The component is bounded (all of it was visited).
    Bounded {
        /// Cells visited.
        cells: usize,
    },
    /// A cell beyond `bound` was reached.
    Escaped {
        /// Cells visited.
        cells: usize,
    },
    /// The seed cell is not kept in this mode.
    SeedBlocked,
    /// `max_cells` reached first.
    Inconclusive {
        /// Cells visited.
        cells: usize,
    },
}

/// Flood fill from the cell of `seed` among robots at world points `robots`.
///
/// ```
/// use ics_core::shapes::equilateral_triangle;
/// use ics_robots::flood::{flood_fill, FloodMode, FloodParams, FloodResult, Geometry};
/// use ics_robots::immobilizing_grasp;
/// use ics_core::math::Pose2;
/// let tri = equilateral_triangle(125.0);
/// let g = immobilizing_grasp(&tri, 31.0, [0, 1, 2], Pose2::identity()).unwrap();
/// let mut q = g.robots();
/// q[0] -= g.world_normal(0) * 5.0; // open robot 0 a little: still caged
/// let geo = Geometry::True { polygon: tri.clone(), radius: 31.0 };
/// let p = FloodParams { cell: 1.0, dtheta: 0.005, bound: 300.0, max_cells: 2_000_000 };
/// let r = flood_fill(&geo, &q, &g.pose, FloodMode::Possible, &p);
/// assert!(matches!(r, FloodResult::Bounded { .. }));
/// ```
pub fn flood_fill(
    geo: &Geometry,
    robots: &[Point2; 3],
    seed: &Pose2,
    mode: FloodMode,
    params: &FloodParams,
) -> FloodResult {
    flood(geo, robots, seed, mode, params, false).0
}

/// [`flood_fill`], also returning the centre pose of every visited cell
/// (all of the component when the result is `Bounded`).
pub fn flood_fill_poses(
    geo: &Geometry,
    robots: &[Point2; 3],
    seed: &Pose2,
    mode: FloodMode,
    params: &FloodParams,
) -> (FloodResult, Vec<Pose2>) {
    flood(geo, robots, seed, mode, params, true)
}

fn flood(
    geo: &Geometry,
    robots: &[Point2; 3],
    seed: &Pose2,
    mode: FloodMode,
    params: &FloodParams,
    collect: bool,
) -> (FloodResult, Vec<Pose2>) {
    let n_theta = ((2.0 * std::f64::consts::PI / params.dtheta).round() as i64).max(8);
    let dth = 2.0 * std::f64::consts::PI / n_theta as Real;
    let h = params.cell;
    let config = |c: (i64, i64, i64)| Pose2 {
        theta: seed.theta + c.2 as Real * dth,
        translation: seed.translation + Vector2::new(c.0 as Real * h, c.1 as Real * h),
    };
    let keep = |c: (i64, i64, i64)| -> bool {
        let pose = config(c);
        (0..3).all(|i| {
            let arm = (robots[i].coords - pose.translation).norm();
            let margin = h * std::f64::consts::FRAC_1_SQRT_2 + 0.5 * dth * (arm + h);
            let cl = geo.clearance(i, &pose.inverse_apply(&robots[i]));
            match mode {
                FloodMode::Possible => cl >= -margin,
                FloodMode::Definite => cl > margin,
            }
        })
    };
    let poses = |seen: &HashSet<(i64, i64, i64)>| -> Vec<Pose2> {
        if !collect {
            return Vec::new();
        }
        let mut v: Vec<(i64, i64, i64)> = seen.iter().copied().collect();
        v.sort_unstable();
        v.into_iter().map(config).collect()
    };
    let start = (0i64, 0i64, 0i64);
    if !keep(start) {
        return (FloodResult::SeedBlocked, Vec::new());
    }
    let mut seen: HashSet<(i64, i64, i64)> = HashSet::new();
    seen.insert(start);
    // Best-first by distance from the seed: escapes are found quickly.
    let mut heap: BinaryHeap<(i64, (i64, i64, i64))> = BinaryHeap::new();
    heap.push((0, start));
    while let Some((_, c)) = heap.pop() {
        let d = ((c.0 * c.0 + c.1 * c.1) as Real).sqrt() * h;
        if d > params.bound {
            return (FloodResult::Escaped { cells: seen.len() }, poses(&seen));
        }
        if seen.len() > params.max_cells {
            return (
                FloodResult::Inconclusive { cells: seen.len() },
                poses(&seen),
            );
        }
        let nbrs = [
            (c.0 + 1, c.1, c.2),
            (c.0 - 1, c.1, c.2),
            (c.0, c.1 + 1, c.2),
            (c.0, c.1 - 1, c.2),
            (c.0, c.1, (c.2 + 1).rem_euclid(n_theta)),
            (c.0, c.1, (c.2 - 1).rem_euclid(n_theta)),
        ];
        for nb in nbrs {
            if !seen.contains(&nb) && keep(nb) {
                seen.insert(nb);
                let key = nb.0 * nb.0 + nb.1 * nb.1;
                heap.push((key, nb));
            }
        }
    }
    (FloodResult::Bounded { cells: seen.len() }, poses(&seen))
}
