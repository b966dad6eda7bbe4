//! Manipulation planning among obstacles (thesis §6.4): a path of the
//! polygon grown by the robot diameter plus ε ([`crate::global`]), followed
//! with the MICaDs ([`crate::follow`]) in steps as large as MAX_DELTA
//! allows, halved until CLEAR accepts them.
//!
//! CLEAR: during a step each robot is somewhere on its segment, so by
//! Lemma 8 the polygon's configurations are those of the eight robot
//! triples with each robot at an end of its segment; each triple's
//! envelope is tested against the obstacle edges in its bounding box
//! (R-tree). A single quicker test comes first: the robots' segments lie
//! in the discs Ω_i(p(s)), and the union of the ICS over the discs is one
//! envelope ([`Envelope::for_discs`]); when it is clear, so are the eight.
//! The robots' discs are checked along their segments too.
//!
//! Completeness (the thesis's sense): along a path with clearance ε for the
//! grown polygon, halving δ brings the robots' segments and the eight
//! envelopes arbitrarily close to the polygon at p(s) with the robots at
//! its immobilizing points, which lies within the grown polygon: some δ > 0
//! is always accepted. The global path comes from RRT-Connect, which is
//! probabilistically complete: the sample budget bounds the search, and a
//! failure is reported as "no plan".

use crate::clearance::ObstacleSet;
use crate::envelope::Envelope;
use crate::error::RobotsError;
use crate::follow::{follow_watched, FollowOptions, Following, PosePath, StepProposal};
use crate::global::{global_path, GlobalOptions};
use crate::micad::{best_micad, micad, Micad};
use ics_core::geometry::ConvexPolygon;
use ics_core::math::{Point2, Pose2, Real};
use ics_core::watch::Watch;

/// Options of [`navigate`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NavigateOptions {
    /// The three edges; `None` picks the triple with the largest MICaDs.
    pub edges: Option<[usize; 3]>,
    /// ε: the polygon is grown by the robot diameter plus this, as a
    /// fraction of the polygon's diameter.
    pub epsilon: Real,
    /// The global planner.
    pub global: GlobalOptions,
    /// The path follower.
    pub follow: FollowOptions,
}

impl Default for NavigateOptions {
    fn default() -> Self {
        NavigateOptions {
            edges: None,
            epsilon: 0.02,
            global: GlobalOptions::default(),
            follow: FollowOptions::default(),
        }
    }
}

/// Work counters of a navigation.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct ClearStats {
    /// Steps proposed to CLEAR.
    pub proposals: usize,
    /// Proposals accepted by the single disc envelope.
    pub disc_accepts: usize,
    /// Corner envelopes tested (Lemma 8).
    pub corner_envelopes: usize,
    /// Obstacle edges tested exactly against an envelope.
    pub edge_tests: usize,
}

/// A navigation plan.
#[derive(Clone, Debug)]
pub struct Navigation {
    /// The capture discs used.
    pub micad: Micad,
    /// The object path (global planner), θ continuous.
    pub path: Vec<Pose2>,
    /// The robots' motions along it.
    pub following: Following,
    /// CLEAR's work.
    pub stats: ClearStats,
    /// The growth of the polygon for the global path (2r + ε).
    pub grown_by: Real,
    /// Seconds spent in the global planner and in following the path.
    pub seconds: [Real; 2],
}

/// CLEAR (§6.4) for one proposed step.
pub fn clear_step(
    m: &Micad,
    obstacles: &ObstacleSet,
    p: &StepProposal,
    stats: &mut ClearStats,
) -> bool {
    stats.proposals += 1;
    let r = m.robot_radius;
    for i in 0..3 {
        if !obstacles.sweep_clear(&p.from[i], &p.to[i], r, 0.0) {
            return false;
        }
    }
    let centers = m.centers.map(|c| p.pose.apply(&c));
    let discs = Envelope::for_discs(&m.polygon, &m.lines, &centers, m.radius);
    if obstacles.envelope_clear(&discs) {
        stats.disc_accepts += 1;
        return true;
    }
    for mask in 0..8u32 {
        let q: [Point2; 3] = std::array::from_fn(|i| {
            if mask & (1 << i) != 0 {
                p.to[i]
            } else {
                p.from[i]
            }
        });
        let env = Envelope::new(&m.polygon, &m.lines, &q);
        stats.corner_envelopes += 1;
        if let Some([lo, hi]) = env.bounding_box() {
            stats.edge_tests += obstacles.edges_in(&lo, &hi).len();
        }
        if !obstacles.envelope_clear(&env) {
            return false;
        }
    }
    true
}

/// The box sampled by the global planner: start, goal and obstacles,
/// padded by the grown polygon's size.
pub fn sampling_bounds(
    polygon: &ConvexPolygon,
    grow: Real,
    obstacles: &ObstacleSet,
    start: &Pose2,
    goal: &Pose2,
) -> [Point2; 2] {
    let mut lo = Point2::new(start.x().min(goal.x()), start.y().min(goal.y()));
    let mut hi = Point2::new(start.x().max(goal.x()), start.y().max(goal.y()));
    for o in obstacles.polygons() {
        for v in o.vertices() {
            lo = Point2::new(lo.x.min(v.x), lo.y.min(v.y));
            hi = Point2::new(hi.x.max(v.x), hi.y.max(v.y));
        }
    }
    let pad = polygon.diameter() + 2.0 * grow;
    [
        Point2::new(lo.x - pad, lo.y - pad),
        Point2::new(hi.x + pad, hi.y + pad),
    ]
}

/// Plan the manipulation of `polygon` by three robots of radius `radius`
/// from `start` to `goal` among `obstacles` (thesis §6.4).
pub fn navigate(
    polygon: &ConvexPolygon,
    radius: Real,
    obstacles: &ObstacleSet,
    start: Pose2,
    goal: Pose2,
    opts: &NavigateOptions,
) -> Result<Navigation, RobotsError> {
    navigate_watched(
        polygon,
        radius,
        obstacles,
        start,
        goal,
        opts,
        &Watch::none(),
    )
}

/// [`navigate`] reporting its progress to `watch` in thousandths: the
/// global path's samples (out of the budget) up to 500, the path parameter
/// followed from 500 to 1000. It stops with [`RobotsError::Cancelled`]
/// when asked to (thesis §6.4).
pub fn navigate_watched(
    polygon: &ConvexPolygon,
    radius: Real,
    obstacles: &ObstacleSet,
    start: Pose2,
    goal: Pose2,
    opts: &NavigateOptions,
    watch: &Watch,
) -> Result<Navigation, RobotsError> {
    for (name, p) in [("start", &start), ("goal", &goal)] {
        if !(p.theta.is_finite() && p.translation.iter().all(|v| v.is_finite())) {
            return Err(RobotsError::InvalidParameter(format!(
                "{name} pose must be finite"
            )));
        }
    }
    if !(opts.epsilon > 0.0 && opts.epsilon.is_finite()) {
        return Err(RobotsError::InvalidParameter("ε must be positive".into()));
    }
    let m = match opts.edges {
        Some(e) => micad(polygon, radius, e)?,
        None => best_micad(polygon, radius).ok_or_else(|| {
            RobotsError::NoPlan("no edge triple of the polygon has capture discs".into())
        })?,
    };
    let grow = 2.0 * radius + opts.epsilon * polygon.diameter();
    let bounds = sampling_bounds(polygon, grow, obstacles, &start, &goal);
    let t0 = std::time::Instant::now();
    let path = global_path(
        polygon,
        grow,
        obstacles,
        &start,
        &goal,
        bounds,
        &opts.global,
        &watch.with_progress(&|d, t| watch.report(500 * d / t.max(1), 1000)),
    )?;
    let t1 = t0.elapsed().as_secs_f64();
    let pp = PosePath::new(
        path.clone(),
        polygon
            .vertices()
            .iter()
            .map(|v| v.coords.norm())
            .fold(0.0, Real::max),
    )?;
    let mut stats = ClearStats::default();
    let following = follow_watched(
        &m,
        &pp,
        &opts.follow,
        &mut |p| clear_step(&m, obstacles, p, &mut stats),
        &watch.with_progress(&|d, t| watch.report(500 + 500 * d / t.max(1), 1000)),
    )?;
    watch.report(1000, 1000);
    Ok(Navigation {
        micad: m,
        path,
        following,
        stats,
        grown_by: grow,
        seconds: [t1, t0.elapsed().as_secs_f64() - t1],
    })
}
