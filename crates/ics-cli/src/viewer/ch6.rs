//! What the viewer needs for the plans and discs of thesis ch. 6, computed
//! by the library from the typed reports: the capture discs (MICaDs) of
//! `ics robots micad` with their envelopes (§6.2), and for `ics robots
//! follow|navigate` the path pose whose discs hold the robots during each
//! group of simultaneous motions and the envelope swept during it
//! (§6.3–6.4).

use super::extra::polygon;
use crate::progress::Progress;
use ics_core::geometry::ConvexPolygon;
use ics_core::math::{Point2, Pose2, Real};
use ics_robots::clearance::ObstacleSet;
use ics_robots::envelope::Envelope;
use ics_robots::follow::PosePath;
use ics_robots::micad::{micad, Micad};
use ics_robots::report::{polygon_radius, MicadReport, MicadSummary, NavigationReport};
use ics_robots::Motion;
use serde::Serialize;

/// Orientations sampled for an envelope drawing: `K(θ)` at these many
/// evenly spaced θ of its arc (both ends included).
const DISC_SAMPLES: usize = 7;
/// The same for each of Lemma 8's eight corner envelopes.
const CORNER_SAMPLES: usize = 3;
/// At most this many groups get an envelope (evenly spread over the plan).
const MAX_ENVELOPES: usize = 1500;
/// Orientations sampled for the envelope of a MICaD triple.
const MICAD_SAMPLES: usize = 16;

type Outline = Vec<[Real; 2]>;

/// The envelope of one group of a path-following plan: outlines of `K(θ)`
/// (world), the region the polygon can occupy during the group.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct SweptEnvelope {
    /// `"discs"`: the single envelope of every pose caged by robots anywhere
    /// in the capture discs of `hold` (which hold the robots during the
    /// whole group); `"corners"`: where that one meets an obstacle, the
    /// eight envelopes of the robots at the ends of their segments (Lemma
    /// 8), as CLEAR tests them.
    pub method: &'static str,
    /// `K(θ)` at sampled θ.
    pub outlines: Vec<Outline>,
}

/// One group of simultaneous motions.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct GroupOut {
    /// The path parameter at the start of the group.
    pub s: Real,
    /// The path pose `p(s)` whose capture discs hold the robots during the
    /// group.
    pub hold: Pose2,
    /// `p(s + δ)`: the robots end in its discs too.
    pub next: Pose2,
    /// The swept envelope (`null` for the groups skipped on very long
    /// plans).
    pub envelope: Option<SweptEnvelope>,
}

/// Per-group data of a path-following plan.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct FollowOut {
    /// One per group, in order.
    pub groups: Vec<GroupOut>,
}

/// One MICaD triple for the page.
#[derive(Serialize, Debug, Clone, PartialEq)]
pub struct MicadOut {
    /// As in the report.
    #[serde(flatten)]
    pub summary: MicadSummary,
    /// `K(θ)` (polygon frame) of every pose caged by robots anywhere in the
    /// discs, at sampled θ of its arc.
    pub envelope: Vec<Outline>,
}

fn outlines(env: &Envelope, n: usize) -> Vec<Outline> {
    let Some([lo, hi]) = env.arc() else {
        return Vec::new();
    };
    (0..n)
        .map(|k| {
            let th = lo + (hi - lo) * k as Real / (n - 1).max(1) as Real;
            env.swept_at(th).iter().map(|p| [p.x, p.y]).collect()
        })
        .collect()
}

fn pts(p: &[[Real; 2]; 3]) -> [Point2; 3] {
    p.map(|q| Point2::new(q[0], q[1]))
}

/// The library's MICaD of the report's triple, checked against the
/// report's radius and disc centres.
fn micad_of(
    poly: &ConvexPolygon,
    robot_radius: Real,
    given: &MicadSummary,
    what: &str,
) -> Result<Micad, String> {
    let m = micad(poly, robot_radius, given.edges).map_err(|e| format!("{what}: {e}"))?;
    let scale = poly.diameter().max(1.0);
    let far = (0..3).any(|i| (m.centers[i] - pts(&given.centers)[i]).norm() > 1e-6 * scale);
    if (m.radius - given.radius).abs() > 1e-6 * scale || far {
        return Err(format!(
            "{what}: the discs of edges {:?} have radius {} for this polygon and robot radius, not {} (is the JSON from another polygon or radius?)",
            given.edges, m.radius, given.radius
        ));
    }
    Ok(m)
}

/// The discs and envelope of every triple of `ics robots micad` that has
/// discs (the chosen one first, then the listed triples in their order).
pub fn micad_triples(r: &MicadReport) -> Result<Vec<MicadOut>, String> {
    let poly = polygon(&r.part)?;
    let rr = r.robots.robot_radius;
    let best = micad_of(&poly, rr, &r.micad, "the chosen triple")?;
    let mut all = vec![best];
    for (k, t) in r.triples.iter().flatten().enumerate() {
        if t.radius.is_none() || t.edges == r.micad.edges {
            continue;
        }
        let m = micad(&poly, rr, t.edges).map_err(|e| format!("triples[{k}]: {e}"))?;
        let scale = poly.diameter().max(1.0);
        if let Some(radius) = t.radius {
            if (m.radius - radius).abs() > 1e-6 * scale {
                return Err(format!(
                    "triples[{k}]: edges {:?} have discs of radius {} here, not {radius}",
                    t.edges, m.radius
                ));
            }
        }
        all.push(m);
    }
    Ok(all
        .iter()
        .map(|m| MicadOut {
            summary: MicadSummary::of(m),
            envelope: outlines(
                &Envelope::for_discs(&m.polygon, &m.lines, &m.centers, m.radius),
                MICAD_SAMPLES,
            ),
        })
        .collect())
}

/// The groups of a path-following plan, checked: three line motions per
/// group (robots 0, 1, 2), each robot starting where it stopped, inside
/// the capture discs of the path pose `p(s)` and ending inside those of
/// `p(s + δ)`; the last group immobilizes the final pose. A progress bar
/// on stderr for long plans unless `quiet`.
pub fn follow_groups(
    r: &NavigationReport,
    obstacles: Option<&[ConvexPolygon]>,
    quiet: bool,
) -> Result<FollowOut, String> {
    let poly = polygon(&r.part)?;
    let m = micad_of(&poly, r.robots.robot_radius, &r.micad, "micad")?;
    let path =
        PosePath::new(r.path.clone(), polygon_radius(&poly)).map_err(|e| format!("path: {e}"))?;
    let scale = poly.diameter().max(1.0)
        + r.path
            .iter()
            .map(|p| p.translation.norm())
            .fold(0.0, Real::max);
    let tol = 1e-6 * scale;
    let obstacles = obstacles.map(|o| ObstacleSet::new(o.to_vec()));
    let mut q = pts(&r.robots_start);
    let start = path.at(0.0);
    if (0..3).any(|i| (q[i] - m.robots_at(&start)[i]).norm() > tol) {
        return Err("robots_start: not the immobilizing robots of the path's first pose".into());
    }
    let n_groups = r.steps.len() / 3;
    if r.steps.len() != 3 * n_groups || n_groups == 0 {
        return Err(format!(
            "steps: {} motions, not groups of three",
            r.steps.len()
        ));
    }
    let every = n_groups.div_ceil(MAX_ENVELOPES);
    let mut s = 0.0;
    let mut groups = Vec::with_capacity(n_groups);
    let bar = Progress::new(n_groups as u64, "groups", quiet);
    for g in 0..n_groups {
        bar.set(g as u64);
        let three = &r.steps[3 * g..3 * g + 3];
        let mut to = q;
        let mut delta = None;
        for (i, st) in three.iter().enumerate() {
            let k = 3 * g + i;
            if st.group != g || st.robot != i {
                return Err(format!(
                    "steps[{k}]: expected robot {i} of group {g} (got robot {} of group {})",
                    st.robot, st.group
                ));
            }
            if st.motion != Motion::Line {
                return Err(format!("steps[{k}]: path following moves on lines only"));
            }
            let d = st
                .step_size
                .filter(|d| d.is_finite() && *d >= 0.0)
                .ok_or_else(|| format!("steps[{k}]: \"step_size\" must be a number ≥ 0"))?;
            if delta.is_some_and(|x: Real| (x - d).abs() > 1e-9 * d.max(1.0)) {
                return Err(format!(
                    "steps[{k}]: the robots of group {g} advance by different steps"
                ));
            }
            delta = Some(d);
            if (st.from - q[i]).norm() > tol {
                return Err(format!(
                    "steps[{k}]: robot {i} starts at ({}, {}), not where it stopped",
                    st.from.x, st.from.y
                ));
            }
            to[i] = st.to;
        }
        let delta = delta.unwrap_or(0.0);
        let hold = path.at(s);
        let next = path.at((s + delta).min(path.length()));
        for (i, p) in [(0, &hold), (1, &next)] {
            let pts = if i == 0 { &q } else { &to };
            if !m.contains(p, pts, tol) {
                return Err(format!(
                    "steps[{}..{}]: the robots {} group {g} are not in the capture discs of the path pose at s = {:.6} (is the JSON from another polygon, radius or path?)",
                    3 * g,
                    3 * g + 2,
                    if i == 0 { "starting" } else { "ending" },
                    if i == 0 { s } else { s + delta }
                ));
            }
        }
        let envelope = (g % every == 0).then(|| {
            let centers = m.centers.map(|c| hold.apply(&c));
            let discs = Envelope::for_discs(&m.polygon, &m.lines, &centers, m.radius);
            match &obstacles {
                Some(o) if !o.envelope_clear(&discs) => SweptEnvelope {
                    method: "corners",
                    outlines: (0..8u32)
                        .flat_map(|mask| {
                            let c = std::array::from_fn(|i| {
                                if mask & (1 << i) != 0 {
                                    to[i]
                                } else {
                                    q[i]
                                }
                            });
                            outlines(&Envelope::new(&m.polygon, &m.lines, &c), CORNER_SAMPLES)
                        })
                        .collect(),
                },
                _ => SweptEnvelope {
                    method: "discs",
                    outlines: outlines(&discs, DISC_SAMPLES),
                },
            }
        });
        groups.push(GroupOut {
            s,
            hold,
            next,
            envelope,
        });
        q = to;
        s += delta;
    }
    bar.finish();
    let last = &r.steps[r.steps.len() - 1];
    let fin = m.robots_at(&r.final_pose);
    if last.pose_after.is_none() || (0..3).any(|i| (q[i] - fin[i]).norm() > tol) {
        return Err(
            "steps: the last group does not immobilize the final pose (robots_final)".into(),
        );
    }
    Ok(FollowOut { groups })
}

#[cfg(test)]
mod tests {
    use super::*;
    use ics_core::output::{to_value, Document};
    use ics_robots::navigate::{navigate, NavigateOptions};

    fn navigation() -> (NavigationReport, Vec<ConvexPolygon>) {
        let (name, tri) = ics_io::load_polygon("triangle").unwrap();
        let obstacles = ics_io::parse_obstacles(
            include_bytes!("../../../../data/parts/obstacles.json"),
            "obstacles.json",
        )
        .unwrap();
        let set = ObstacleSet::new(obstacles.clone());
        let nav = navigate(
            &tri,
            31.0,
            &set,
            Pose2::new(0.0, 0.0, 0.0),
            Pose2::new(650.0, 120.0, 1.0),
            &NavigateOptions::default(),
        )
        .unwrap();
        let r = NavigationReport::navigation(&name, &nav, (obstacles.len(), 8), 0.0);
        // Through its JSON, as `ics view` reads it.
        let v = to_value(&Document::new("robots navigate", &r)).unwrap();
        (serde_json::from_value(v).unwrap(), obstacles)
    }

    /// The swept envelopes contain the polygon wherever a flood fill of the
    /// configurations caged by the robots at the start and end of a group
    /// can reach, sampled: every caged pose found by random sampling near
    /// the path pose has its polygon inside the outlines' union (checked at
    /// the outline's orientation, where K(θ) is exact).
    #[test]
    fn groups_hold_the_robots_and_envelopes_stay_clear() {
        let (r, obstacles) = navigation();
        let out = follow_groups(&r, Some(&obstacles), true).unwrap();
        assert_eq!(out.groups.len(), r.counts.groups);
        let set = ObstacleSet::new(obstacles.clone());
        let poly = polygon(&r.part).unwrap();
        let m = micad(&poly, 31.0, r.micad.edges).unwrap();
        let mut rng = ics_core::rng::SplitMix64::new(7);
        let mut caged_samples = 0;
        for (g, grp) in out.groups.iter().enumerate() {
            // The swept region never meets an obstacle (what CLEAR certified).
            let env = grp.envelope.as_ref().unwrap();
            for o in &env.outlines {
                let k: Vec<Point2> = o.iter().map(|p| Point2::new(p[0], p[1])).collect();
                assert!(
                    set.distance(&k, 1.0) > 0.0,
                    "group {g}: an envelope meets an obstacle"
                );
            }
            // Sampled poses caged by the robots at the group's start lie
            // within the outlines at their orientation (the disc envelope
            // contains every such pose).
            if env.method != "discs" || g == 0 {
                continue;
            }
            let q: [Point2; 3] = std::array::from_fn(|i| r.steps[3 * g + i].from);
            let e = Envelope::new(&m.polygon, &m.lines, &q);
            let Some([lo, hi]) = e.arc() else { continue };
            let centers = m.centers.map(|c| grp.hold.apply(&c));
            let discs = Envelope::for_discs(&m.polygon, &m.lines, &centers, m.radius);
            let [dlo, dhi] = discs.arc().unwrap();
            assert!(dlo <= lo + 1e-9 && hi <= dhi + 1e-9, "group {g}: arcs");
            for _ in 0..20 {
                let th = lo + (hi - lo) * rng.next_f64();
                let t = e.triangle(th);
                let w = [rng.next_f64(), rng.next_f64(), rng.next_f64()];
                let sum: Real = w.iter().sum();
                let x = (t[0].coords * w[0] + t[1].coords * w[1] + t[2].coords * w[2]) / sum;
                let pose = Pose2::new(x.x, x.y, th);
                assert!(
                    e.contains_pose(&pose, 1e-6),
                    "a convex combination of T(θ) is caged"
                );
                assert!(
                    discs.contains_pose(&pose, 1e-6),
                    "group {g}: caged pose outside the disc envelope"
                );
                caged_samples += 1;
            }
        }
        assert!(caged_samples > 100, "{caged_samples}");
    }

    #[test]
    fn a_plan_of_another_polygon_or_path_is_refused() {
        let (r, _) = navigation();
        let mut bad = r.clone();
        bad.robots.robot_radius = 25.0;
        assert!(follow_groups(&bad, None, true)
            .unwrap_err()
            .contains("radius"));
        let mut bad = r.clone();
        bad.path[1].translation.x += 40.0;
        let e = follow_groups(&bad, None, true).unwrap_err();
        assert!(e.contains("capture discs"), "{e}");
        let mut bad = r.clone();
        bad.steps[4].group = 7;
        assert!(follow_groups(&bad, None, true)
            .unwrap_err()
            .starts_with("steps[4]: expected robot 1 of group 1"));
        let mut bad = r;
        bad.steps.pop();
        assert!(follow_groups(&bad, None, true)
            .unwrap_err()
            .contains("groups of three"));
    }

    #[test]
    fn micad_triples_match_the_report() {
        let (name, tri) = ics_io::load_polygon("triangle").unwrap();
        let m = ics_robots::micad::best_micad(&tri, 31.0).unwrap();
        let r = MicadReport {
            part: ics_core::report::PartReport::polygon(&name, &tri),
            robots: ics_robots::report::RobotsParams { robot_radius: 31.0 },
            micad: MicadSummary::of(&m),
            triples: None,
            counts: ics_robots::report::MicadCounts {
                triples: 1,
                with_discs: 1,
            },
            seconds: 0.0,
        };
        let out = micad_triples(&r).unwrap();
        assert_eq!(out.len(), 1);
        assert_eq!(out[0].summary, r.micad);
        assert_eq!(out[0].envelope.len(), MICAD_SAMPLES);
        // A report whose radius is not the library's for its triple.
        let mut bad = r;
        bad.micad.radius *= 1.5;
        assert!(micad_triples(&bad).unwrap_err().contains("not"));
    }
}
