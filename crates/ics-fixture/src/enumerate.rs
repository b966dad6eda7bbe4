//! The fixture planning algorithm of §3.4.
//!
//! For each face quadruple:
//! 1. keep it when it is in essential equilibrium ([`equilibrium_weights`](crate::faces::equilibrium_weights));
//! 2. (P, `Pruning::Full`) prune by the equilibrium LP and its projections;
//! 3. for each split of its faces between the plates, enumerate the
//!    locator configurations ([`CandidateScan`]);
//! 4. solve each configuration's poses ([`solve_pose`]);
//! 5. keep the physical, immobilizing ones ([`check_pose`]).
//!
//! Every mode runs the same final checks and the pruning only drops
//! candidates that cannot pass them, so all modes return the same
//! fixtures. Work is split into units (an assignment and the position of
//! its locator 2), solved in parallel with rayon and emitted in unit
//! order, whatever the number of threads.

use crate::assignment::{assignments, Assignment, TypeSelection};
use crate::candidates::{box_count, Candidate, CandidateScan, Grid};
use crate::engine::{execute, plan, RunOptions};
use crate::fixture::Fixture;
use crate::params::{FixtureError, FixtureParams};
use crate::pose::{PoseProblem, PoseSolution};
use ics_core::geometry::ConvexPolyhedron;
use ics_core::math::{Point3, Real, Vector3};
use ics_core::mobility::{curvature_matrix3, stability3, SphereContact};
use ics_core::Pruning;
use rayon::prelude::*;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use std::sync::atomic::AtomicBool;

/// Counts reported with an enumeration (the columns of Table 3.1 and
/// more).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
pub struct FixtureCounts {
    /// Face quadruples in essential equilibrium (step 1).
    pub face_quadruples: u64,
    /// Locator configurations in the box (N): every grid offset within
    /// the plate and height ranges, one locator per hole.
    pub candidates_none: u64,
    /// Configurations satisfying the shell constraints of the whole faces
    /// (S, Table 3.1); `None` unless counted (`--table-counts`, or a run
    /// with `--pruning shells`).
    pub candidates_shells: Option<u64>,
    /// Configurations satisfying the shell constraints of the equilibrium
    /// sub-faces (P+S, Table 3.1); `None` unless counted
    /// (`--table-counts`).
    pub candidates_full: Option<u64>,
    /// Configurations meeting every test of the run's pruning mode before
    /// the pose solve (with `full`: P+S and the exact rules O, H, G and U), the
    /// symmetric images included.
    pub candidates: u64,
    /// Pose systems solved: one per candidate, up to the symmetry of the
    /// device (a quarter of them, an eighth for type I).
    pub systems_solved: u64,
    /// Real poses found by the solved systems (at most four per system).
    pub real_poses: u64,
    /// Immobilizing fixtures, the symmetric images included.
    pub fixtures: u64,
}

impl FixtureCounts {
    /// Add the additive counts of another part of the same run (a shard);
    /// the global ones (`face_quadruples`, `candidates_none`, the table
    /// counts) are kept.
    pub fn add(&mut self, o: &FixtureCounts) {
        self.candidates += o.candidates;
        self.systems_solved += o.systems_solved;
        self.real_poses += o.real_poses;
        self.fixtures += o.fixtures;
    }
}

/// What to enumerate.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct SearchOptions {
    /// Fixture types.
    pub types: TypeSelection,
    /// Pruning mode used for the candidates that are solved.
    pub pruning: Pruning,
    /// Solve the poses (`false`: count the candidates only).
    pub solve: bool,
}

impl Default for SearchOptions {
    fn default() -> Self {
        SearchOptions {
            types: TypeSelection::Both,
            pruning: Pruning::Full,
            solve: true,
        }
    }
}

/// Context for checking poses.
#[derive(Clone, Copy, Debug)]
pub struct CheckContext<'a> {
    /// The part.
    pub part: &'a ConvexPolyhedron,
    /// The device.
    pub params: &'a FixtureParams,
    /// Absolute length tolerance.
    pub tol_len: Real,
}

impl<'a> CheckContext<'a> {
    /// The context of a part and device.
    pub fn new(part: &'a ConvexPolyhedron, params: &'a FixtureParams) -> Self {
        CheckContext {
            part,
            params,
            tol_len: params.tol.length_at(part.diameter()),
        }
    }
}

/// The pose problem of a candidate.
pub fn pose_problem(a: &Assignment, c: &Candidate) -> PoseProblem {
    PoseProblem {
        normals: a.normals,
        offsets: a.offsets,
        lambda: a.lambda,
        base: c.base,
        plate2: a.plate2,
    }
}

/// The plate surfaces `[z₁, z₂]` of the most open realization of some
/// relative locator heights: each plate's tallest locator gets the
/// largest height index H − 1, so the physical index of a locator is
/// `height + H − 1 − max(heights on its plate)` (see
/// [`physical_heights`]). Plate 1 is then at `z₁ = −(H − 1 − max h)·step ≤ 0`
/// and plate 2 at `z₂ = δ + (H − 1 − max h)·step ≥ δ`.
pub fn plate_levels(
    locators: &[crate::fixture::Locator; 4],
    delta: Real,
    params: &FixtureParams,
) -> [Real; 2] {
    let top = params.heights as i64 - 1;
    let max_h = |plate: u8| {
        locators
            .iter()
            .filter(|l| l.plate == plate)
            .map(|l| l.height)
            .max()
            .unwrap_or(0)
    };
    let s = params.height_step;
    [
        -((top - max_h(1)) as Real) * s,
        delta + (top - max_h(2)) as Real * s,
    ]
}

/// The physical height indices (0 to H − 1) of the realization of
/// [`plate_levels`].
pub fn physical_heights(
    locators: &[crate::fixture::Locator; 4],
    params: &FixtureParams,
) -> [i64; 4] {
    let top = params.heights as i64 - 1;
    let max_h = |plate: u8| {
        locators
            .iter()
            .filter(|l| l.plate == plate)
            .map(|l| l.height)
            .max()
            .unwrap_or(0)
    };
    locators.map(|l| l.height + top - max_h(l.plate))
}

/// A lower bound on the vertical extent of the part in any orientation:
/// twice the radius of the largest ball about the centroid inside it (the
/// smallest distance from the centroid to a face plane).
pub fn min_vertical_extent(part: &ConvexPolyhedron) -> Real {
    let g = part.centroid();
    let rho = (0..part.face_count())
        .map(|f| part.plane(f).signed_distance(&g))
        .fold(Real::INFINITY, Real::min);
    2.0 * rho.max(0.0)
}

/// Check a pose of a candidate (§3.4.3 and "what counts as a fixture"):
/// each contact inside its face (edges count); plate-1 faces facing down
/// and plate-2 faces facing up (so a locator's post, below or above its
/// sphere, stays clear of a convex part); the part between the plates of
/// [`plate_levels`], with a positive gap between their surfaces; `K`
/// negative definite (eq. 3.2). Returns the fixture when all hold.
///
/// δ, the height of the first plate-2 locator's centre above locator 1's,
/// is a relative quantity and may be negative (a plate-2 reference locator
/// hanging lower than the plate-1 one): only the physical gap between the
/// plates' surfaces must be positive.
pub fn check_pose(
    ctx: &CheckContext,
    a: &Assignment,
    c: &Candidate,
    s: &PoseSolution,
) -> Option<Fixture> {
    let part = ctx.part;
    let r = ctx.params.locator_radius;
    let tol = ctx.tol_len;
    let rt = s.pose.rotation.transpose();
    let mut centers = [Point3::origin(); 4];
    let mut contacts_part = [Point3::origin(); 4];
    for i in 0..4 {
        let m = s.pose.rotation * a.normals[i];
        // Inward normal up = outward normal down (plate 1), and conversely.
        let up = if a.plate2[i] { -m.z } else { m.z };
        if up <= ctx.params.tol.angle {
            return None;
        }
        centers[i] = if a.plate2[i] {
            c.base[i] + Vector3::z() * s.delta
        } else {
            c.base[i]
        };
        let x = Point3::from(rt * (centers[i].coords - s.pose.translation));
        let p = x + a.normals[i] * r;
        if !part.face_contains(a.faces[i], &p, tol) {
            return None;
        }
        contacts_part[i] = p;
    }
    // Between the plates, realized with the tallest locators the heights
    // allow (see [`plate_levels`]).
    let [z_lo, z_hi] = plate_levels(&c.locators, s.delta, ctx.params);
    if z_hi <= z_lo {
        return None;
    }
    for v in part.vertices() {
        let z = s.pose.apply(v).z;
        if z < z_lo - tol || z > z_hi + tol {
            return None;
        }
    }
    let sc: Vec<SphereContact> = (0..4)
        .map(|i| SphereContact {
            point: contacts_part[i],
            normal: a.normals[i],
            radius: r,
        })
        .collect();
    let k = curvature_matrix3(&sc, &a.lambda);
    let max_eig = k.symmetric_eigenvalues().max();
    let margin = -max_eig;
    if margin <= ctx.params.tol.eigen * part.diameter().max(1.0) {
        return None;
    }
    let stable = stability3(&sc, &a.lambda, ctx.params.tol.eigen).is_stable();
    let contacts = contacts_part.map(|p| s.pose.apply(&p));
    Some(Fixture {
        kind: a.kind,
        faces: a.faces,
        locators: c.locators,
        locator_centers: centers,
        plate_separation: s.delta,
        pose: s.pose,
        contacts,
        equilibrium_weights: a.lambda,
        immobility_margin: margin,
        stable,
        residual: s.residual,
    })
}

/// Enumerate every immobilizing fixture of a convex polyhedron (§3.4).
/// Fixtures are passed to `sink` in a deterministic order (units of work
/// in processing order, see [`crate::work::units`]; within a unit,
/// locators 3 and 4 in scan order, then δ, then the symmetric images);
/// `progress(done, total)` reports estimated candidates. Returns the
/// counts. The exact rules and the symmetry reduction are used for every
/// pruning mode but `none` ([`RunOptions`] chooses otherwise).
///
/// ```
/// use ics_fixture::{enumerate_fixtures, FixtureParams, SearchOptions, TypeSelection};
/// use ics_core::{shapes, Pruning};
/// let part = shapes::builtin_tetrahedron();
/// let params = FixtureParams { grid: 3, heights: 3, ..FixtureParams::default() };
/// let opts = SearchOptions { types: TypeSelection::II, pruning: Pruning::Full, solve: true };
/// let mut found = Vec::new();
/// let counts = enumerate_fixtures(&part, &params, &opts, &mut |f| found.push(f), &|_, _| {}).unwrap();
/// assert_eq!(counts.fixtures as usize, found.len());
/// assert!(counts.systems_solved * 4 == counts.candidates);
/// assert!(counts.candidates <= counts.candidates_none);
/// assert!(found.iter().all(|f| f.immobility_margin > 0.0));
/// ```
pub fn enumerate_fixtures(
    part: &ConvexPolyhedron,
    params: &FixtureParams,
    opts: &SearchOptions,
    sink: &mut dyn FnMut(Fixture),
    progress: &(dyn Fn(u64, u64) + Sync),
) -> Result<FixtureCounts, FixtureError> {
    let never = AtomicBool::new(false);
    enumerate_fixtures_cancellable(part, params, opts, sink, progress, &never)
}

/// [`enumerate_fixtures`] that stops early once `cancel` is set (checked
/// before each unit of work; used by the Python module for Ctrl-C and for
/// streams dropped before their end). After a cancellation the counts and
/// the fixtures passed to `sink` cover only the work done.
pub fn enumerate_fixtures_cancellable(
    part: &ConvexPolyhedron,
    params: &FixtureParams,
    opts: &SearchOptions,
    sink: &mut dyn FnMut(Fixture),
    progress: &(dyn Fn(u64, u64) + Sync),
    cancel: &AtomicBool,
) -> Result<FixtureCounts, FixtureError> {
    let run = RunOptions {
        cancel: Some(cancel),
        ..RunOptions::for_pruning(opts.pruning)
    };
    let p = plan(part, params, opts, &run)?;
    Ok(execute(part, params, opts, &run, &p, sink, progress)?.counts)
}

/// The number of box (N) configurations of some assignments.
pub(crate) fn count_none(asg: &[Assignment], params: &FixtureParams) -> u64 {
    asg.iter()
        .map(|a| box_count(a.kind, params.grid, params.heights))
        .fold(0u64, u64::saturating_add)
}

/// The thesis's candidate counts of a pruning mode (Table 3.1), by plain
/// scans of every assignment (no rules, no symmetry), in parallel.
pub fn count_candidates(
    part: &ConvexPolyhedron,
    params: &FixtureParams,
    asg: &[Assignment],
    pruning: Pruning,
) -> u64 {
    if pruning == Pruning::None {
        return count_none(asg, params);
    }
    let grid = Grid::new(params);
    let eps = scan_eps(part, params);
    let gap = min_gap(part, params);
    asg.par_iter()
        .map(|a| {
            if a.rejected(pruning) {
                0
            } else {
                CandidateScan::plain(a.kind, grid, a.ranges(pruning), eps, gap).count()
            }
        })
        .sum()
}

/// The slack of the shell tests: 10 × the length tolerance at the part's
/// size.
pub fn scan_eps(part: &ConvexPolyhedron, params: &FixtureParams) -> Real {
    10.0 * params.tol.length_at(part.diameter())
}

/// The lower bound on the plate gap used by the scans
/// ([`CandidateScan::min_gap`]).
pub fn min_gap(part: &ConvexPolyhedron, params: &FixtureParams) -> Real {
    let ctx = CheckContext::new(part, params);
    min_vertical_extent(part) - 2.0 * ctx.tol_len - scan_eps(part, params)
}

/// The face assignments of a run ([`assignments`]).
pub fn run_assignments(
    part: &ConvexPolyhedron,
    params: &FixtureParams,
    types: TypeSelection,
) -> (u64, Vec<Assignment>) {
    assignments(part, params, types)
}

/// All the fixtures of [`enumerate_fixtures`], collected.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct FixtureSet {
    /// The device.
    pub params: FixtureParams,
    /// The pruning mode used.
    pub pruning: Pruning,
    /// Counts.
    pub counts: FixtureCounts,
    /// The fixtures, in enumeration order.
    pub fixtures: Vec<Fixture>,
}

/// Enumerate and collect every fixture (see [`enumerate_fixtures`]).
pub fn all_fixtures(
    part: &ConvexPolyhedron,
    params: &FixtureParams,
    types: TypeSelection,
    pruning: Pruning,
) -> Result<FixtureSet, FixtureError> {
    let mut fixtures = Vec::new();
    let opts = SearchOptions {
        types,
        pruning,
        solve: true,
    };
    let counts = enumerate_fixtures(part, params, &opts, &mut |f| fixtures.push(f), &|_, _| {})?;
    Ok(FixtureSet {
        params: *params,
        pruning,
        counts,
        fixtures,
    })
}
