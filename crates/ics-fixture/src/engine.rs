//! The enumeration engine: plan the units of work, then solve them in
//! parallel and hand the fixtures over in a deterministic order as soon as
//! they are found (streaming), with early stops for `--time-limit`, a
//! cancellation flag and `--limit` (when a bound proves that no remaining
//! unit can beat the N-th best margin).
//!
//! Workers claim units in processing order and may run at most a window
//! of units ahead of the one being handed over, so memory stays bounded by
//! the window (not by the number of fixtures). A stopped run hands over a
//! prefix of the units in processing order.

use crate::assignment::{assignments, set_margin_bounds, Assignment};
use crate::candidates::{CandidateScan, Grid};
use crate::enumerate::{
    check_pose, count_candidates, count_none, min_gap, pose_problem, scan_eps, CheckContext,
    FixtureCounts, SearchOptions,
};
use crate::fixture::Fixture;
use crate::params::{FixtureError, FixtureParams};
use crate::pose::solve_pose;
use crate::symmetry::orbit;
use crate::verify::verify_fixture;
use crate::work::{shard_units, units, Shard, Unit};
use ics_core::geometry::ConvexPolyhedron;
use ics_core::math::Real;
use ics_core::Pruning;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use std::collections::{BTreeMap, BinaryHeap};
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::{Condvar, Mutex};
use std::time::{Duration, Instant};

/// How to run an enumeration (beyond [`SearchOptions`]).
#[derive(Clone, Copy, Debug)]
pub struct RunOptions<'a> {
    /// The exact rules O, H, G and U (with `Pruning::Full`) and the symmetry
    /// reduction (quarter turns, plate flip). Off: the thesis's algorithm,
    /// every candidate of the pruning mode solved.
    pub reductions: bool,
    /// Enumerate only this shard of the units.
    pub shard: Shard,
    /// Keep the best N by immobility margin: process the units by
    /// decreasing margin bound and stop once the N-th best margin found
    /// exceeds every remaining bound.
    pub limit: Option<usize>,
    /// Stop cleanly at this instant.
    pub deadline: Option<Instant>,
    /// Stop cleanly once this is set.
    pub cancel: Option<&'a AtomicBool>,
    /// Re-check every fixture with [`verify_fixture`] before handing it
    /// over (a failure is an error of the run).
    pub verify: bool,
    /// Also count the thesis's S and P+S candidates (Table 3.1) by plain
    /// scans.
    pub table_counts: bool,
}

impl RunOptions<'_> {
    /// The defaults for a pruning mode: reductions on except for `none`
    /// (the unpruned reference), the whole run, no limit.
    pub fn for_pruning(p: Pruning) -> Self {
        RunOptions {
            reductions: p != Pruning::None,
            shard: Shard::WHOLE,
            limit: None,
            deadline: None,
            cancel: None,
            verify: false,
            table_counts: false,
        }
    }
}

/// Why a run stopped before handing over every unit.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum StopReason {
    /// `--time-limit` reached: the list is incomplete.
    TimeLimit,
    /// Cancelled (Ctrl-C, a dropped stream): the list is incomplete.
    Cancelled,
    /// `--limit N`: a bound proved that no remaining unit holds a fixture
    /// with a larger margin than the N-th best found, so the best N are
    /// complete.
    LimitProven,
}

/// The planned units of a run.
#[derive(Clone, Debug)]
pub struct Plan {
    /// The face assignments.
    pub asg: Vec<Assignment>,
    /// Every unit of the run (all shards).
    pub units: Vec<Unit>,
    /// This shard's units, as indices into `units`, in processing order.
    pub order: Vec<usize>,
    /// Face quadruples in essential equilibrium.
    pub face_quadruples: u64,
    /// Box (N) configurations of every assignment.
    pub candidates_none: u64,
    grid: Grid,
    eps: Real,
    min_gap: Real,
    pruning: Pruning,
    reductions: bool,
    /// Per assignment: whether its plate flip is emitted with it.
    flip: Vec<bool>,
}

impl Plan {
    /// The scan of assignment `i`.
    pub fn scan(&self, i: usize) -> CandidateScan<'_> {
        let a = &self.asg[i];
        CandidateScan {
            kind: a.kind,
            grid: self.grid,
            ranges: a.ranges(self.pruning),
            eps: self.eps,
            min_gap: self.min_gap,
            offsets_z: if self.reductions && self.pruning == Pruning::Full {
                a.offsets_z.as_ref()
            } else {
                None
            },
            quadrant: self.reductions,
            invariants: if self.reductions && self.pruning == Pruning::Full {
                a.invariants.as_ref()
            } else {
                None
            },
        }
    }
    /// How many candidate configurations a solved candidate of assignment
    /// `i` stands for (its symmetric images).
    pub fn multiplicity(&self, i: usize) -> u64 {
        if !self.reductions {
            1
        } else if self.flip[i] {
            8
        } else {
            4
        }
    }
    /// Estimated candidate configurations of this shard (symmetric images
    /// included).
    pub fn estimated_candidates(&self) -> u64 {
        self.order
            .iter()
            .map(|&u| {
                self.units[u]
                    .cost
                    .saturating_mul(self.multiplicity(self.units[u].asg as usize))
            })
            .fold(0u64, u64::saturating_add)
    }
    /// Estimated pose systems to solve in this shard.
    pub fn estimated_systems(&self) -> u64 {
        self.order
            .iter()
            .map(|&u| self.units[u].cost)
            .fold(0u64, u64::saturating_add)
    }
    /// Bytes the run holds besides its output: the units, the assignments,
    /// the window of buffered results, and `kept` fixtures (e.g. the best N
    /// of `--limit`).
    pub fn memory_bytes(&self, kept: u64) -> u64 {
        let unit = std::mem::size_of::<Unit>() as u64 + 8;
        let fixture = std::mem::size_of::<Fixture>() as u64 + 64;
        let threads = rayon::current_num_threads() as u64;
        self.units.len() as u64 * unit
            + self.asg.len() as u64 * 4096
            + window(threads as usize) as u64 * 256 * fixture
            + kept.saturating_mul(fixture)
            + (16 << 20)
    }
}

/// Units a worker may run ahead of the one being handed over.
fn window(threads: usize) -> usize {
    8 * threads.max(1)
}

/// What a run did.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct RunOutcome {
    /// The counts of the units handed over.
    pub counts: FixtureCounts,
    /// Whether every unit of the shard was handed over (or `--limit` proved
    /// the best N complete).
    pub complete: bool,
    /// Why it stopped early, if it did.
    pub stopped: Option<StopReason>,
    /// Units handed over.
    pub units_done: u64,
    /// Units of the shard.
    pub units_total: u64,
}

/// Plan a run: the assignments (with their rules and, for `--limit`,
/// margin bounds), the units and this shard's processing order.
pub fn plan(
    part: &ConvexPolyhedron,
    params: &FixtureParams,
    opts: &SearchOptions,
    run: &RunOptions,
) -> Result<Plan, FixtureError> {
    params.validate()?;
    if part.face_count() < 4 {
        return Err(FixtureError::InvalidParameter(format!(
            "the part has {} faces; a four-locator fixture needs at least 4",
            part.face_count()
        )));
    }
    let reductions = run.reductions && opts.pruning != Pruning::None;
    let (nq, mut asg) = assignments(part, params, opts.types);
    if run.limit.is_some() {
        set_margin_bounds(part, params, &mut asg);
    }
    let flip: Vec<bool> = (0..asg.len())
        .map(|i| reductions && asg.iter().any(|b| b.flip_of == Some(i)))
        .collect();
    let mut p = Plan {
        candidates_none: count_none(&asg, params),
        asg,
        units: Vec::new(),
        order: Vec::new(),
        face_quadruples: nq,
        grid: Grid::new(params),
        eps: scan_eps(part, params),
        min_gap: min_gap(part, params),
        pruning: opts.pruning,
        reductions,
        flip,
    };
    let scans: Vec<Option<CandidateScan<'_>>> = (0..p.asg.len())
        .map(|i| {
            let a = &p.asg[i];
            let skip = a.rejected(opts.pruning)
                || (reductions && a.flip_of.is_some())
                || (reductions && opts.pruning == Pruning::Full && a.rejected_exact());
            (!skip).then(|| p.scan(i))
        })
        .collect();
    let all = units(&p.asg, &scans);
    drop(scans);
    p.units = all;
    let mut order = shard_units(&p.units, run.shard);
    if run.limit.is_some() {
        // By decreasing margin bound, stable in the default order.
        order.sort_by(|&a, &b| {
            let ba = p.asg[p.units[a].asg as usize].margin_bound;
            let bb = p.asg[p.units[b].asg as usize].margin_bound;
            bb.total_cmp(&ba).then(a.cmp(&b))
        });
    }
    p.order = order;
    Ok(p)
}

/// The result of one unit.
#[derive(Default)]
struct UnitResult {
    candidates: u64,
    real_poses: u64,
    fixtures: Vec<Fixture>,
    failure: Option<String>,
}

fn process(
    ctx: &CheckContext,
    plan: &Plan,
    unit: &Unit,
    verify: bool,
    stop: &AtomicBool,
) -> UnitResult {
    let i = unit.asg as usize;
    let a = &plan.asg[i];
    let scan = plan.scan(i);
    let mut r = UnitResult::default();
    let mut images = Vec::with_capacity(8);
    scan.for_each_until(unit.l2, &mut |c| {
        if r.failure.is_some() || (r.candidates % 1024 == 0 && stop.load(Ordering::Relaxed)) {
            return;
        }
        r.candidates += 1;
        let sols = solve_pose(&pose_problem(a, c));
        r.real_poses += sols.len() as u64;
        for s in &sols {
            let Some(f) = check_pose(ctx, a, c, s) else {
                continue;
            };
            images.clear();
            if plan.reductions {
                orbit(&f, plan.flip[i], &mut images);
            } else {
                images.push(f);
            }
            for g in images.drain(..) {
                if verify {
                    if let Err(e) = verify_fixture(ctx.part, ctx.params, &g) {
                        r.failure = Some(format!(
                            "fixture on faces {:?} with locators {:?} failed the independent check: {e}",
                            g.faces, g.locators
                        ));
                        return;
                    }
                }
                r.fixtures.push(g);
            }
        }
    }, Some(stop));
    r
}

/// A margin ordered totally (for the heap of the best N); equality and
/// the partial order agree with `total_cmp`.
struct Margin(Real);
impl PartialEq for Margin {
    fn eq(&self, o: &Self) -> bool {
        self.cmp(o) == std::cmp::Ordering::Equal
    }
}
impl Eq for Margin {}
impl PartialOrd for Margin {
    fn partial_cmp(&self, o: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Margin {
    fn cmp(&self, o: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&o.0)
    }
}

/// Run a planned enumeration: hand every fixture of this shard to `sink`
/// in processing order; `progress(done, total)` in estimated candidates.
pub fn execute(
    part: &ConvexPolyhedron,
    params: &FixtureParams,
    opts: &SearchOptions,
    run: &RunOptions,
    plan: &Plan,
    sink: &mut dyn FnMut(Fixture),
    progress: &(dyn Fn(u64, u64) + Sync),
) -> Result<RunOutcome, FixtureError> {
    let mut counts = FixtureCounts {
        face_quadruples: plan.face_quadruples,
        candidates_none: plan.candidates_none,
        ..FixtureCounts::default()
    };
    if run.table_counts || !opts.solve {
        counts.candidates_shells = Some(count_candidates(part, params, &plan.asg, Pruning::Shells));
        counts.candidates_full = Some(count_candidates(part, params, &plan.asg, Pruning::Full));
    }
    let total_cost = plan.estimated_systems();
    let n = plan.order.len();
    if !opts.solve {
        // Count only: the candidates of the run's mode, by scanning.
        use rayon::prelude::*;
        counts.candidates = plan
            .order
            .par_iter()
            .map(|&u| {
                let unit = &plan.units[u];
                let mut k = 0u64;
                plan.scan(unit.asg as usize)
                    .for_each(unit.l2, &mut |_| k += 1);
                k * plan.multiplicity(unit.asg as usize)
            })
            .sum();
        return Ok(RunOutcome {
            counts,
            complete: true,
            stopped: None,
            units_done: n as u64,
            units_total: n as u64,
        });
    }
    progress(0, total_cost);
    let ctx = CheckContext::new(part, params);
    let threads = rayon::current_num_threads().max(1);
    let win = window(threads);
    let results: Mutex<BTreeMap<usize, UnitResult>> = Mutex::new(BTreeMap::new());
    let ready = Condvar::new();
    let next = AtomicUsize::new(0);
    let handed = AtomicUsize::new(0);
    let stop = AtomicBool::new(false);
    let mut stopped = None;
    let mut done = 0usize;
    let mut done_cost = 0u64;
    let mut best: BinaryHeap<std::cmp::Reverse<Margin>> = BinaryHeap::new();
    let mut failure: Option<String> = None;
    let stop_now = |reason: Option<StopReason>| -> Option<StopReason> {
        if let Some(c) = run.cancel {
            if c.load(Ordering::Relaxed) {
                return Some(StopReason::Cancelled);
            }
        }
        if let Some(d) = run.deadline {
            if Instant::now() >= d {
                return Some(StopReason::TimeLimit);
            }
        }
        reason
    };
    std::thread::scope(|s| {
        for _ in 0..threads.min(n.max(1)) {
            s.spawn(|| loop {
                if stop.load(Ordering::Relaxed) {
                    break;
                }
                let k = next.fetch_add(1, Ordering::Relaxed);
                if k >= n {
                    break;
                }
                {
                    let mut g = results.lock().expect("results lock");
                    while k >= handed.load(Ordering::Relaxed) + win && !stop.load(Ordering::Relaxed)
                    {
                        g = ready.wait(g).expect("results lock");
                    }
                }
                if stop.load(Ordering::Relaxed) {
                    break;
                }
                let r = process(&ctx, plan, &plan.units[plan.order[k]], run.verify, &stop);
                results.lock().expect("results lock").insert(k, r);
                ready.notify_all();
            });
        }
        // Hand over in order.
        while done < n {
            if let Some(reason) = stop_now(None) {
                stopped = Some(reason);
                break;
            }
            let r = {
                let mut g = results.lock().expect("results lock");
                loop {
                    if let Some(r) = g.remove(&done) {
                        break Some(r);
                    }
                    if stop_now(None).is_some() {
                        break None;
                    }
                    g = ready
                        .wait_timeout(g, Duration::from_millis(50))
                        .expect("results lock")
                        .0;
                }
            };
            let Some(r) = r else { continue };
            if let Some(e) = r.failure {
                failure = Some(e);
                break;
            }
            let unit = &plan.units[plan.order[done]];
            let i = unit.asg as usize;
            counts.systems_solved += r.candidates;
            counts.candidates += r.candidates * plan.multiplicity(i);
            counts.real_poses += r.real_poses;
            counts.fixtures += r.fixtures.len() as u64;
            for f in r.fixtures {
                if let Some(limit) = run.limit {
                    best.push(std::cmp::Reverse(Margin(f.immobility_margin)));
                    if best.len() > limit {
                        best.pop();
                    }
                }
                sink(f);
            }
            done += 1;
            done_cost = done_cost.saturating_add(unit.cost);
            handed.store(done, Ordering::Relaxed);
            ready.notify_all();
            progress(done_cost, total_cost);
            if let (Some(limit), true) = (run.limit, done < n) {
                let remaining = plan.asg[plan.units[plan.order[done]].asg as usize].margin_bound;
                if best.len() == limit && best.peek().is_some_and(|m| m.0 .0 > remaining) {
                    stopped = Some(StopReason::LimitProven);
                    break;
                }
            }
        }
        stop.store(true, Ordering::Relaxed);
        ready.notify_all();
    });
    if let Some(e) = failure {
        return Err(FixtureError::Verification(e));
    }
    if done == n && run.shard.count == 1 {
        fill_mode_count(&mut counts, opts.pruning, plan.reductions);
    }
    Ok(RunOutcome {
        counts,
        complete: done == n || stopped == Some(StopReason::LimitProven),
        stopped,
        units_done: done as u64,
        units_total: n as u64,
    })
}

/// A complete run's own candidate count is the thesis count of its mode
/// when the mode has no extra rules: S (the symmetry only adds images), or
/// any mode without reductions.
pub fn fill_mode_count(c: &mut FixtureCounts, pruning: Pruning, reductions: bool) {
    match (pruning, reductions) {
        (Pruning::Shells, _) => c.candidates_shells = Some(c.candidates),
        (Pruning::Full, false) => c.candidates_full = Some(c.candidates),
        _ => {}
    }
}
