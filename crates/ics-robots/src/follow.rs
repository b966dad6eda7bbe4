//! Following a path of poses with MICaDs (thesis §6.3).
//!
//! With the robots in the discs Ω_i(p(s)) the polygon is caged. One step
//! advances the path parameter by δ: every robot moves in a straight line
//! to the point of `Ω_i(s) ∩ Ω_i(s + δ)` closest to the line of its edge at
//! `p(s + δ)` (Fig. 6.6), all three together; the segment lies in the
//! convex Ω_i(s), so the cage holds throughout, and the robots end in
//! Ω_i(s + δ). The largest δ keeps the two discs of each robot
//! overlapping: `|u_i(s + δ) − u_i(s)| ≤ 2ρ`, the first crossing of the
//! path with the helicoid of Figs. 6.7–6.8, found by a one-dimensional
//! search (Lipschitz marching: the centre moves no faster than its bound
//! on each path segment, so no crossing is skipped). Only at the goal do
//! the robots close onto the immobilizing points.

use crate::error::RobotsError;
use crate::micad::Micad;
use crate::motion::{Motion, Step};
use ics_core::math::{Point2, Pose2, Real, Vector2};
use ics_core::watch::Watch;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A path of poses, interpolated linearly in `(x, y, θ)` (θ is not
/// wrapped: give it continuous). Its parameter is the length
/// `∫ sqrt(|dt|² + (R dθ)²)` with `R` the polygon's radius.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct PosePath {
    /// The poses.
    pub poses: Vec<Pose2>,
    /// The radius `R` of the metric.
    pub radius: Real,
    /// Cumulative length at each pose.
    pub lengths: Vec<Real>,
}

impl PosePath {
    /// A path through `poses` (at least one) with metric radius `radius`.
    pub fn new(poses: Vec<Pose2>, radius: Real) -> Result<PosePath, RobotsError> {
        if poses.is_empty() {
            return Err(RobotsError::InvalidParameter("the path has no pose".into()));
        }
        if poses
            .iter()
            .any(|p| !(p.theta.is_finite() && p.translation.iter().all(|v| v.is_finite())))
        {
            return Err(RobotsError::InvalidParameter(
                "a path pose is not finite".into(),
            ));
        }
        let mut lengths = vec![0.0];
        for w in poses.windows(2) {
            let d = seg_len(&w[0], &w[1], radius);
            lengths.push(lengths.last().copied().unwrap_or(0.0) + d);
        }
        Ok(PosePath {
            poses,
            radius,
            lengths,
        })
    }
    /// The total length.
    pub fn length(&self) -> Real {
        self.lengths.last().copied().unwrap_or(0.0)
    }
    fn segment(&self, s: Real) -> usize {
        let n = self.poses.len();
        if n < 2 {
            return 0;
        }
        match self.lengths.binary_search_by(|x| x.total_cmp(&s)) {
            Ok(k) => k.min(n - 2),
            Err(k) => k.saturating_sub(1).min(n - 2),
        }
    }
    /// The pose at parameter `s` (clamped to the path).
    pub fn at(&self, s: Real) -> Pose2 {
        let n = self.poses.len();
        if n == 1 {
            return self.poses[0];
        }
        let s = s.clamp(0.0, self.length());
        let k = self.segment(s);
        let (a, b) = (&self.poses[k], &self.poses[k + 1]);
        let len = self.lengths[k + 1] - self.lengths[k];
        let u = if len > 0.0 {
            (s - self.lengths[k]) / len
        } else {
            0.0
        };
        Pose2 {
            theta: a.theta + (b.theta - a.theta) * u,
            translation: a.translation + (b.translation - a.translation) * u,
        }
    }
    /// A bound on the speed `|d(pose(s)·w)/ds|` of the polygon-frame point
    /// `w` on the segment containing `s`, and the parameter where that
    /// segment ends.
    fn speed(&self, s: Real, w: &Vector2) -> (Real, Real) {
        let n = self.poses.len();
        if n < 2 {
            return (0.0, Real::INFINITY);
        }
        let k = self.segment(s);
        let (a, b) = (&self.poses[k], &self.poses[k + 1]);
        let len = self.lengths[k + 1] - self.lengths[k];
        if len <= 0.0 {
            return (0.0, self.lengths[k + 1]);
        }
        let v =
            ((b.translation - a.translation).norm() + (b.theta - a.theta).abs() * w.norm()) / len;
        (v, self.lengths[k + 1])
    }
}

fn seg_len(a: &Pose2, b: &Pose2, r: Real) -> Real {
    let dt = (b.translation - a.translation).norm();
    let dth = (b.theta - a.theta) * r;
    dt.hypot(dth)
}

/// MAX_DELTA (§6.3): the largest δ such that each disc at `p(s + δ)` still
/// meets its copy at `p(s)`, up to the end of the path.
pub fn max_delta(m: &Micad, path: &PosePath, s: Real) -> Real {
    let end = path.length();
    let mut best = end - s;
    let p0 = path.at(s);
    for i in 0..3 {
        let w = m.centers[i].coords;
        let u0 = p0.apply(&m.centers[i]);
        let target = 2.0 * m.radius;
        let mut x = s;
        let mut iters = 0;
        loop {
            iters += 1;
            let gap = target - (path.at(x).apply(&m.centers[i]) - u0).norm();
            if gap <= 1e-12 * target || iters > 100_000 {
                best = best.min(x - s);
                break;
            }
            let (v, seg_end) = path.speed(x, &w);
            let step = if v > 0.0 { gap / v } else { Real::INFINITY };
            let next = (x + step).min(seg_end.max(x + 1e-15 * (1.0 + x.abs())));
            if next >= end {
                // The last segment: check the end itself.
                let g = target - (path.at(end).apply(&m.centers[i]) - u0).norm();
                if g > 0.0 {
                    break;
                }
                // Bisect the crossing within [x, end].
                let (mut lo, mut hi) = (x, end);
                for _ in 0..100 {
                    let mid = 0.5 * (lo + hi);
                    if target - (path.at(mid).apply(&m.centers[i]) - u0).norm() > 0.0 {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                best = best.min(lo - s);
                break;
            }
            x = next;
        }
    }
    best.max(0.0)
}

/// The point of the lens `disc(a, ρ) ∩ disc(b, ρ)` that maximizes `N·x`
/// (closest to the line with inward normal N touching disc b: Fig. 6.6),
/// `None` when the discs are disjoint.
pub fn lens_target(a: &Point2, b: &Point2, rho: Real, n: &Vector2) -> Option<Point2> {
    let d = (b - a).norm();
    let slack = 1e-12 * (rho + d + a.coords.norm());
    if d > 2.0 * rho + slack {
        return None;
    }
    let g = b + n * rho;
    if (g - a).norm() <= rho + slack {
        return Some(g);
    }
    let h = a + n * rho;
    if (h - b).norm() <= rho + slack {
        return Some(h);
    }
    // The two boundary intersections (equal radii: on the bisector).
    let mid = Point2::from((a.coords + b.coords) * 0.5);
    let half = (rho * rho - 0.25 * d * d).max(0.0).sqrt();
    let e = if d > 0.0 {
        (b - a) / d
    } else {
        Vector2::new(1.0, 0.0)
    };
    let perp = Vector2::new(-e.y, e.x);
    let (p1, p2) = (mid + perp * half, mid - perp * half);
    Some(if n.dot(&p1.coords) >= n.dot(&p2.coords) {
        p1
    } else {
        p2
    })
}

/// One step of the robots: where they go, for which advance.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct StepProposal {
    /// Path parameter before.
    pub s: Real,
    /// Advance δ.
    pub delta: Real,
    /// The pose whose discs hold the robots during the step.
    pub pose: Pose2,
    /// The pose after.
    pub next: Pose2,
    /// Robots before.
    pub from: [Point2; 3],
    /// Robots after.
    pub to: [Point2; 3],
}

/// The targets of §6.3 for a step of δ from s.
pub fn step_targets(m: &Micad, path: &PosePath, s: Real, delta: Real) -> Option<[Point2; 3]> {
    let (p0, p1) = (path.at(s), path.at(s + delta));
    let mut out = [Point2::origin(); 3];
    for i in 0..3 {
        let a = p0.apply(&m.centers[i]);
        let b = p1.apply(&m.centers[i]);
        let n = p1.apply_vector(&m.lines[i].normal);
        out[i] = lens_target(&a, &b, m.radius, &n)?;
    }
    Some(out)
}

/// Options of [`follow`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct FollowOptions {
    /// Give up when a step must shrink below this fraction of the MICaD
    /// radius (after halvings by the clearance test).
    pub min_step: Real,
    /// At most this many steps.
    pub max_steps: usize,
}

impl Default for FollowOptions {
    fn default() -> Self {
        FollowOptions {
            min_step: 1e-6,
            max_steps: 200_000,
        }
    }
}

/// A plan of simultaneous robot motions along a path.
#[derive(Clone, Debug, PartialEq)]
pub struct Following {
    /// The robots at the start: immobilizing the polygon at `p(0)`.
    pub robots_start: [Point2; 3],
    /// The motions; those of one step share `group`.
    pub steps: Vec<Step>,
    /// The path advance of each group (the last group, closing onto the
    /// goal, has 0).
    pub advances: Vec<Real>,
    /// The final pose (the path's end, immobilized).
    pub final_pose: Pose2,
    /// How many proposals the clearance test refused (halvings).
    pub halvings: usize,
}

/// Follow `path` with the MICaDs `m` (thesis §6.3); `clear` accepts or
/// refuses each proposed step (always `true` without obstacles: §6.4's
/// CLEAR otherwise), a refused step is halved.
pub fn follow(
    m: &Micad,
    path: &PosePath,
    opts: &FollowOptions,
    clear: &mut dyn FnMut(&StepProposal) -> bool,
) -> Result<Following, RobotsError> {
    follow_watched(m, path, opts, clear, &Watch::none())
}

/// [`follow`] reporting the path parameter reached (in thousandths of
/// the path's length) to `watch`, and stopping with
/// [`RobotsError::Cancelled`] when asked to (thesis §6.3).
pub fn follow_watched(
    m: &Micad,
    path: &PosePath,
    opts: &FollowOptions,
    clear: &mut dyn FnMut(&StepProposal) -> bool,
    watch: &Watch,
) -> Result<Following, RobotsError> {
    let start = path.at(0.0);
    let robots_start = m.robots_at(&start);
    let mut q = robots_start;
    let mut s = 0.0;
    let end = path.length();
    let mut steps = Vec::new();
    let mut advances = Vec::new();
    let mut halvings = 0;
    let min = opts.min_step * m.radius;
    let mut group = 0;
    while s < end {
        watch.check()?;
        watch.report((1000.0 * s / end).clamp(0.0, 1000.0) as u64, 1000);
        if advances.len() >= opts.max_steps {
            return Err(RobotsError::NoPlan(format!(
                "more than {} steps along the path",
                opts.max_steps
            )));
        }
        let mut delta = max_delta(m, path, s);
        if delta <= 0.0 {
            return Err(RobotsError::NoPlan(format!(
                "no progress along the path at parameter {s}"
            )));
        }
        // Snap a tiny remainder to the end.
        if end - (s + delta) < 1e-9 * end.max(1.0) {
            delta = end - s;
        }
        let prop = loop {
            let to = step_targets(m, path, s, delta).ok_or_else(|| {
                RobotsError::NoPlan("the capture discs of consecutive poses do not meet".into())
            })?;
            let p = StepProposal {
                s,
                delta,
                pose: path.at(s),
                next: path.at(s + delta),
                from: q,
                to,
            };
            if clear(&p) {
                break p;
            }
            halvings += 1;
            delta *= 0.5;
            if path
                .at(s + delta)
                .translation
                .metric_distance(&path.at(s).translation)
                < min
                && delta < min
            {
                return Err(RobotsError::NoPlan(format!(
                    "the step at path parameter {s:.6} must shrink below {min:.3e} to stay clear of the obstacles"
                )));
            }
        };
        for i in 0..3 {
            steps.push(Step {
                robot: i,
                motion: Motion::Line,
                from: q[i],
                to: prop.to[i],
                pose_after: None,
                group,
                step_size: Some(delta),
            });
        }
        group += 1;
        advances.push(delta);
        q = prop.to;
        s += delta;
    }
    let goal = path.at(end);
    let close = m.robots_at(&goal);
    let last = StepProposal {
        s: end,
        delta: 0.0,
        pose: goal,
        next: goal,
        from: q,
        to: close,
    };
    if !clear(&last) {
        return Err(RobotsError::NoPlan(
            "closing the robots onto the goal grasp collides".into(),
        ));
    }
    for i in 0..3 {
        steps.push(Step {
            robot: i,
            motion: Motion::Line,
            from: q[i],
            to: close[i],
            pose_after: if i == 2 { Some(goal) } else { None },
            group,
            step_size: Some(0.0),
        });
    }
    advances.push(0.0);
    Ok(Following {
        robots_start,
        steps,
        advances,
        final_pose: goal,
        halvings,
    })
}
