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
use crate::fixture::Fixture;
use crate::params::{FixtureError, FixtureParams};
use crate::pose::{solve_pose, PoseProblem, PoseSolution};
use ics_core::geometry::ConvexPolyhedron;
use ics_core::math::{Point3, Real, Vector3};
use ics_core::mobility::{curvature_matrix3, stability3, SphereContact};
use ics_core::Pruning;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};

/// Counts reported with an enumeration (the columns of Table 3.1 and
/// more).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct FixtureCounts {
    /// Face quadruples in essential equilibrium (step 1).
    pub face_quadruples: u64,
    /// Locator configurations in the box (N): every grid offset within
    /// the plate and height ranges, one locator per hole.
    pub candidates_none: u64,
    /// Configurations satisfying the shell constraints of the whole faces
    /// (S).
    pub candidates_shells: u64,
    /// Configurations satisfying the shell constraints of the equilibrium
    /// sub-faces (P+S).
    pub candidates_full: u64,
    /// Pose systems solved (the candidates of the pruning mode used, when
    /// solving).
    pub systems_solved: u64,
    /// Real poses found (at most four per system).
    pub real_poses: u64,
    /// Immobilizing fixtures.
    pub fixtures: u64,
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

/// Check a pose of a candidate (§3.4.3 and "what counts as a fixture"):
/// δ > 0; each contact inside its face (edges count); plate-1 faces facing
/// down and plate-2 faces facing up (so a locator's post, below or above
/// its sphere, stays clear of a convex part); the part between the plates
/// of [`plate_levels`]; `K`
/// negative definite (eq. 3.2). Returns the fixture when all hold.
pub fn check_pose(
    ctx: &CheckContext,
    a: &Assignment,
    c: &Candidate,
    s: &PoseSolution,
) -> Option<Fixture> {
    let part = ctx.part;
    let r = ctx.params.locator_radius;
    let tol = ctx.tol_len;
    if s.delta <= 0.0 {
        return None;
    }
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

/// The result of one unit of work.
#[derive(Default)]
struct UnitResult {
    candidates: u64,
    real_poses: u64,
    fixtures: Vec<Fixture>,
}

fn solve_unit(
    ctx: &CheckContext,
    a: &Assignment,
    scan: &CandidateScan,
    l2: [i64; 3],
) -> UnitResult {
    let mut out = UnitResult::default();
    scan.for_each(l2, &mut |c| {
        out.candidates += 1;
        let sols = solve_pose(&pose_problem(a, c));
        out.real_poses += sols.len() as u64;
        for s in &sols {
            if let Some(f) = check_pose(ctx, a, c, s) {
                out.fixtures.push(f);
            }
        }
    });
    out
}

/// Enumerate every immobilizing fixture of a convex polyhedron (§3.4).
/// Fixtures are passed to `sink` in a deterministic order (assignment,
/// then locator 2, 3, 4 in scan order, then δ); `progress(done, total)`
/// reports units of work. Returns the counts.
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
/// assert!(counts.candidates_full <= counts.candidates_shells);
/// assert!(counts.candidates_shells <= counts.candidates_none);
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
    params.validate()?;
    if part.face_count() < 4 {
        return Err(FixtureError::InvalidParameter(format!(
            "the part has {} faces; a four-locator fixture needs at least 4",
            part.face_count()
        )));
    }
    let (nq, asg) = assignments(part, params, opts.types);
    let grid = Grid::new(params);
    let eps = 10.0 * params.tol.length_at(part.diameter());
    fn scan_of(a: &Assignment, pruning: Pruning, grid: Grid, eps: Real) -> CandidateScan<'_> {
        CandidateScan {
            kind: a.kind,
            grid,
            ranges: a.ranges(pruning),
            eps,
        }
    }
    let mut counts = FixtureCounts {
        face_quadruples: nq,
        candidates_none: asg
            .iter()
            .map(|a| box_count(a.kind, params.grid, params.heights))
            .sum(),
        ..FixtureCounts::default()
    };
    // Candidate counts of the modes not being solved.
    let count_mode = |pruning: Pruning| -> u64 {
        asg.par_iter()
            .map(|a| {
                if a.rejected(pruning) {
                    0
                } else {
                    scan_of(a, pruning, grid, eps).count()
                }
            })
            .sum()
    };
    for pruning in [Pruning::Shells, Pruning::Full] {
        if opts.solve && pruning == opts.pruning {
            continue;
        }
        let n = count_mode(pruning);
        match pruning {
            Pruning::Shells => counts.candidates_shells = n,
            _ => counts.candidates_full = n,
        }
    }
    if !opts.solve {
        return Ok(counts);
    }
    // Units: (assignment, locator 2).
    let mut units: Vec<(usize, [i64; 3])> = Vec::new();
    for (i, a) in asg.iter().enumerate() {
        if a.rejected(opts.pruning) {
            continue;
        }
        for l2 in scan_of(a, opts.pruning, grid, eps).second_locators() {
            units.push((i, l2));
        }
    }
    let total = units.len() as u64;
    let done = AtomicU64::new(0);
    progress(0, total);
    let ctx = CheckContext::new(part, params);
    let chunk = 256.max(rayon::current_num_threads() * 16);
    let mut candidates = 0;
    for block in units.chunks(chunk) {
        if cancel.load(Ordering::Relaxed) {
            break;
        }
        let results: Vec<UnitResult> = block
            .par_iter()
            .map(|&(i, l2)| {
                if cancel.load(Ordering::Relaxed) {
                    return UnitResult::default();
                }
                let a = &asg[i];
                let r = solve_unit(&ctx, a, &scan_of(a, opts.pruning, grid, eps), l2);
                let d = done.fetch_add(1, Ordering::Relaxed) + 1;
                progress(d, total);
                r
            })
            .collect();
        for r in results {
            candidates += r.candidates;
            counts.real_poses += r.real_poses;
            counts.fixtures += r.fixtures.len() as u64;
            for f in r.fixtures {
                sink(f);
            }
        }
    }
    counts.systems_solved = candidates;
    match opts.pruning {
        Pruning::None => {
            debug_assert!(cancel.load(Ordering::Relaxed) || candidates == counts.candidates_none)
        }
        Pruning::Shells => counts.candidates_shells = candidates,
        Pruning::Full => counts.candidates_full = candidates,
    }
    Ok(counts)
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
