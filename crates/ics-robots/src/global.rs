//! The global path of §6.4: a path of the polygon grown by the robot
//! diameter (plus a margin ε) among the obstacles, by RRT-Connect on
//! `(x, y, θ)` (Kuffner and LaValle), seeded and deterministic, with exact
//! polygon collision: a motion is accepted only when the grown polygon
//! cannot touch an obstacle anywhere along it (conservative advancement:
//! from a pose at distance d from the obstacles the polygon may move until
//! none of its points has travelled d). The path is then shortened by
//! greedy shortcuts checked the same way.

use crate::clearance::ObstacleSet;
use crate::error::RobotsError;
use ics_core::geometry::ConvexPolygon;
use ics_core::math::{wrap_angle, Point2, Pose2, Real, Vector2};
use ics_core::rng::SplitMix64;
use ics_core::watch::Watch;

/// Options of [`global_path`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct GlobalOptions {
    /// Seed of the sampler.
    pub seed: u64,
    /// Samples before giving up.
    pub max_samples: usize,
    /// Extension length of RRT-Connect, as a fraction of the grown
    /// polygon's diameter.
    pub step: Real,
    /// Shortcut attempts on the found path.
    pub shortcuts: usize,
}

impl Default for GlobalOptions {
    fn default() -> Self {
        GlobalOptions {
            seed: 0x6_4,
            max_samples: 20_000,
            step: 0.5,
            shortcuts: 200,
        }
    }
}

/// The polygon grown by `d`: the outer offset with each corner's arc
/// replaced by tangent segments, so that it contains the rounded offset
/// and lies within `d + tol` of the polygon.
pub fn grown_polygon(poly: &ConvexPolygon, d: Real, tol: Real) -> Vec<Point2> {
    let n = poly.len();
    let mut out = Vec::new();
    for k in 0..n {
        let prev = poly.edge_normal((k + n - 1) % n);
        let next = poly.edge_normal(k);
        // Outward normals turn from −prev to −next around vertex k.
        let a0 = (-prev).y.atan2((-prev).x);
        let mut a1 = (-next).y.atan2((-next).x);
        while a1 < a0 {
            a1 += 2.0 * std::f64::consts::PI;
        }
        let span = a1 - a0;
        // Pieces so that d / cos(half piece) ≤ d + tol.
        let mut m = 1usize;
        while d / (span / (2.0 * m as Real)).cos() > d + tol && m < 64 {
            m += 1;
        }
        let r = d / (span / (2.0 * m as Real)).cos();
        let v = poly.vertex(k);
        // Tangent points at the two ends, the circumscribed corners between.
        out.push(v + Vector2::new(a0.cos(), a0.sin()) * d);
        for j in 0..m {
            let a = a0 + span * (j as Real + 0.5) / m as Real;
            out.push(v + Vector2::new(a.cos(), a.sin()) * r);
        }
        out.push(v + Vector2::new(a1.cos(), a1.sin()) * d);
    }
    out
}

struct Body {
    verts: Vec<Point2>,
    radius: Real,
}

impl Body {
    fn at(&self, p: &Pose2) -> Vec<Point2> {
        self.verts.iter().map(|v| p.apply(v)).collect()
    }
}

/// The configuration distance used by the planner.
fn dist(a: &Pose2, b: &Pose2, r: Real) -> Real {
    let dt = (b.translation - a.translation).norm();
    dt.hypot(wrap_angle(b.theta - a.theta) * r)
}

fn interp(a: &Pose2, b: &Pose2, u: Real) -> Pose2 {
    Pose2 {
        theta: a.theta + wrap_angle(b.theta - a.theta) * u,
        translation: a.translation + (b.translation - a.translation) * u,
    }
}

/// Whether the motion `a → b` (linear in x, y and the short way in θ) is
/// free, by conservative advancement; `min_gap` is the smallest distance
/// accepted at a sample.
fn motion_free(body: &Body, obs: &ObstacleSet, a: &Pose2, b: &Pose2, min_gap: Real) -> bool {
    let dt = (b.translation - a.translation).norm();
    let dth = wrap_angle(b.theta - a.theta).abs();
    // Largest displacement of a body point over the whole motion.
    let total = dt + dth * body.radius;
    // Distances beyond a fraction of the body's size are not needed to
    // advance: keep the R-tree queries local.
    let cutoff = total.min(0.5 * body.radius).max(min_gap) + min_gap;
    let mut u = 0.0;
    loop {
        let p = interp(a, b, u);
        let d = obs.distance(&body.at(&p), cutoff);
        if d <= min_gap {
            return false;
        }
        if u >= 1.0 || total <= 0.0 {
            return true;
        }
        // Points move at most `total · Δu`: advance while that stays below d.
        u = (u + (d - 0.5 * min_gap) / total).min(1.0);
    }
}

struct Tree {
    nodes: Vec<Pose2>,
    parent: Vec<usize>,
}

impl Tree {
    fn nearest(&self, q: &Pose2, r: Real) -> usize {
        let mut best = (Real::INFINITY, 0);
        for (k, n) in self.nodes.iter().enumerate() {
            let d = dist(n, q, r);
            if d < best.0 {
                best = (d, k);
            }
        }
        best.1
    }
    fn path_to_root(&self, mut k: usize) -> Vec<Pose2> {
        let mut out = vec![self.nodes[k]];
        while k != 0 {
            k = self.parent[k];
            out.push(self.nodes[k]);
        }
        out
    }
}

enum Ext {
    Trapped,
    Advanced(usize),
    Reached(usize),
}

fn extend(t: &mut Tree, q: &Pose2, body: &Body, obs: &ObstacleSet, step: Real, gap: Real) -> Ext {
    let k = t.nearest(q, body.radius);
    let from = t.nodes[k];
    let d = dist(&from, q, body.radius);
    let (to, reached) = if d <= step {
        (*q, true)
    } else {
        (interp(&from, q, step / d), false)
    };
    if !motion_free(body, obs, &from, &to, gap) {
        return Ext::Trapped;
    }
    t.nodes.push(to);
    t.parent.push(k);
    let id = t.nodes.len() - 1;
    if reached {
        Ext::Reached(id)
    } else {
        Ext::Advanced(id)
    }
}

/// A collision-free path from `start` to `goal` for `poly` grown by
/// `grow` among `obstacles` (thesis §6.4's first stage). `bounds` is the
/// box sampled for translations. The poses have continuous θ (no wrap),
/// ending at `goal.theta` plus a multiple of 2π. `watch` receives the
/// samples drawn out of `opts.max_samples` and can stop the search
/// ([`RobotsError::Cancelled`]).
#[allow(clippy::too_many_arguments)]
pub fn global_path(
    poly: &ConvexPolygon,
    grow: Real,
    obstacles: &ObstacleSet,
    start: &Pose2,
    goal: &Pose2,
    bounds: [Point2; 2],
    opts: &GlobalOptions,
    watch: &Watch,
) -> Result<Vec<Pose2>, RobotsError> {
    let tol = 0.02 * grow.max(1e-9 * poly.diameter());
    let verts = grown_polygon(poly, grow, tol);
    let radius = verts.iter().map(|v| v.coords.norm()).fold(0.0, Real::max);
    let body = Body { verts, radius };
    let gap = 1e-6 * (poly.diameter() + grow);
    let check = |p: &Pose2, what: &str| -> Result<(), RobotsError> {
        if obstacles.distance(&body.at(p), 2.0 * gap) <= gap {
            return Err(RobotsError::NoPlan(format!(
                "the polygon grown by {grow:.6} (the robot diameter plus ε) touches an obstacle at the {what} pose"
            )));
        }
        Ok(())
    };
    check(start, "start")?;
    check(goal, "goal")?;
    let step = opts.step * 2.0 * radius;
    let mut rng = SplitMix64::new(opts.seed);
    let mut path = if motion_free(&body, obstacles, start, goal, gap) {
        vec![*start, *goal]
    } else {
        // Sample a box around start and goal first, doubling it up to
        // `bounds` when a round finds nothing: the search stays local when
        // a local path exists, and covers everything otherwise.
        let span = (goal.translation - start.translation).norm();
        let mut pad = (0.5 * span).max(4.0 * radius);
        let lo0 = Vector2::new(start.x().min(goal.x()), start.y().min(goal.y()));
        let hi0 = Vector2::new(start.x().max(goal.x()), start.y().max(goal.y()));
        let mut ta = Tree {
            nodes: vec![*start],
            parent: vec![0],
        };
        let mut tb = Tree {
            nodes: vec![*goal],
            parent: vec![0],
        };
        let mut a_is_start = true;
        let mut used = 0usize;
        loop {
            let lo = Vector2::new(
                (lo0.x - pad).max(bounds[0].x),
                (lo0.y - pad).max(bounds[0].y),
            );
            let hi = Vector2::new(
                (hi0.x + pad).min(bounds[1].x),
                (hi0.y + pad).min(bounds[1].y),
            );
            let full = lo.x <= bounds[0].x
                && lo.y <= bounds[0].y
                && hi.x >= bounds[1].x
                && hi.y >= bounds[1].y;
            let budget = if full {
                opts.max_samples - used
            } else {
                (opts.max_samples / 4).min(opts.max_samples - used)
            };
            for _ in 0..budget {
                used += 1;
                if used % 64 == 0 {
                    watch.check()?;
                    watch.report(used as u64, opts.max_samples as u64);
                }
                let q = Pose2 {
                    theta: rng.uniform(-std::f64::consts::PI, std::f64::consts::PI),
                    translation: Vector2::new(rng.uniform(lo.x, hi.x), rng.uniform(lo.y, hi.y)),
                };
                if let Some(p) = rrt_connect_step(
                    &mut ta, &mut tb, &q, &body, obstacles, step, gap, a_is_start,
                ) {
                    return finish(p, &body, obstacles, gap, opts, &mut rng, goal);
                }
                std::mem::swap(&mut ta, &mut tb);
                a_is_start = !a_is_start;
            }
            if full || used >= opts.max_samples {
                break;
            }
            pad *= 2.0;
        }
        return Err(RobotsError::NoPlan(format!(
            "RRT-Connect found no path for the grown polygon in {} samples",
            opts.max_samples
        )));
    };
    unwrap_theta(&mut path);
    Ok(path)
}

/// One iteration of RRT-Connect: extend `ta` toward `q`, then connect `tb`
/// to the new node. Returns the start-to-goal path when the trees meet.
fn rrt_connect_step(
    ta: &mut Tree,
    tb: &mut Tree,
    q: &Pose2,
    body: &Body,
    obstacles: &ObstacleSet,
    step: Real,
    gap: Real,
    a_is_start: bool,
) -> Option<Vec<Pose2>> {
    let (Ext::Advanced(k) | Ext::Reached(k)) = extend(ta, q, body, obstacles, step, gap) else {
        return None;
    };
    let target = ta.nodes[k];
    loop {
        match extend(tb, &target, body, obstacles, step, gap) {
            Ext::Trapped => return None,
            Ext::Advanced(_) => continue,
            Ext::Reached(j) => {
                let mut pa = ta.path_to_root(k);
                pa.reverse();
                let pb = tb.path_to_root(j);
                let mut p = pa;
                p.extend(pb.into_iter().skip(1));
                if !a_is_start {
                    p.reverse();
                }
                return Some(p);
            }
        }
    }
}

fn finish(
    mut p: Vec<Pose2>,
    body: &Body,
    obs: &ObstacleSet,
    gap: Real,
    opts: &GlobalOptions,
    rng: &mut SplitMix64,
    goal: &Pose2,
) -> Result<Vec<Pose2>, RobotsError> {
    for _ in 0..opts.shortcuts {
        if p.len() < 3 {
            break;
        }
        let i = (rng.next_u64() as usize) % (p.len() - 2);
        let j = i + 2 + (rng.next_u64() as usize) % (p.len() - i - 2);
        if motion_free(body, obs, &p[i], &p[j], gap) {
            p.drain(i + 1..j);
        }
    }
    if let Some(last) = p.last_mut() {
        *last = *goal;
    }
    unwrap_theta(&mut p);
    Ok(p)
}

/// Make θ continuous along the path (each step the short way).
fn unwrap_theta(p: &mut [Pose2]) {
    for k in 1..p.len() {
        let prev = p[k - 1].theta;
        p[k].theta = prev + wrap_angle(p[k].theta - prev);
    }
}

/// Whether a whole path is free for `poly` grown by `grow` (the same test
/// as the planner's, for callers that check a given path).
pub fn path_free(
    poly: &ConvexPolygon,
    grow: Real,
    obstacles: &ObstacleSet,
    path: &[Pose2],
) -> bool {
    let tol = 0.02 * grow.max(1e-9 * poly.diameter());
    let verts = grown_polygon(poly, grow, tol);
    let radius = verts.iter().map(|v| v.coords.norm()).fold(0.0, Real::max);
    let body = Body { verts, radius };
    let gap = 1e-6 * (poly.diameter() + grow);
    path.windows(2)
        .all(|w| motion_free(&body, obstacles, &w[0], &w[1], gap))
}
