//! The four-robot strategy (thesis §7.5) checked by other routes: jam-free
//! placements by sampling forces in the cones at dense orientations, jam
//! intervals confirmed by sampling, the side argument by direct
//! penetration tests, the cage by a flood fill of (x, y, θ), and the final
//! grasp's form closure by an LP.

use ics_core::lp::{Cmp, LinearProgram};
use ics_core::math::{cross2, rotate2, Point2, Pose2, Real, Vector2};
use ics_core::rng::SplitMix64;
use ics_friction::cases::{random_setting, unit_triangle};
use ics_friction::four::{self, FourRobotSetting};
use ics_friction::sample;
use ics_friction::{JammingProblem, JammingSetting};
use ics_robots::grasp::GrownEdge;
use std::collections::{HashSet, VecDeque};

fn settings() -> Vec<JammingSetting> {
    let mut v = vec![
        unit_triangle(0.0, 10f64.to_radians()),
        unit_triangle(0.08, 15f64.to_radians()),
        JammingSetting::new(
            &ics_core::shapes::equilateral_triangle(125.0),
            [0, 1, 2],
            31.0,
            12f64.to_radians(),
        )
        .unwrap(),
    ];
    let mut rng = SplitMix64::new(404);
    while v.len() < 10 {
        if let Some(s) = random_setting(&mut rng, 0.08, 0.3, 0.15) {
            if JammingProblem::new(&s).is_ok() {
                v.push(s);
            }
        }
    }
    v
}

/// Orientations covering the two sides of a check's range.
fn side_samples(c: &four::FourRobotCheck, n: usize) -> Vec<(usize, Real)> {
    let mut out = Vec::new();
    for k in 1..=n {
        let f = k as Real / n as Real;
        out.push((0, c.orientation_range[1] * f));
        out.push((1, c.orientation_range[0] * f));
    }
    out
}

#[test]
fn jam_free_placements_have_no_equilibrium_by_sampling() {
    let mut checked = 0;
    for base in settings() {
        let search = four::search(&base, 5, 1.0).unwrap();
        for &i in &search.jam_free {
            let c = &search.placements[i];
            let s = FourRobotSetting::new(base.clone(), c.pushers);
            let tr = four::triples(&s).unwrap();
            for (side, th) in side_samples(c, 40) {
                let conf = tr[side].configuration(th).unwrap();
                assert!(conf.delta >= -1e-12 && conf.delta <= c.start_opening * (1.0 + 1e-9));
                let d = sample::three_contacts_w0(&conf.frictional(), base.friction_angle, 11);
                assert_eq!(
                    d,
                    Some(false),
                    "{:?} θ {th}: sampling finds an equilibrium",
                    c.pushers
                );
                assert!(!tr[side].equilibrium_at(th, base.friction_angle, None, 1.0));
            }
            checked += 1;
        }
    }
    assert!(checked >= 20, "only {checked} jam-free placements checked");
}

#[test]
fn jam_intervals_are_real_equilibria() {
    let mut found = 0;
    for base in settings() {
        let search = four::search(&base, 4, 1.0).unwrap();
        for c in &search.placements {
            let s = FourRobotSetting::new(base.clone(), c.pushers);
            let tr = four::triples(&s).unwrap();
            for j in &c.jams {
                let mid = 0.5 * (j.theta[0] + j.theta[1]);
                let conf = tr[j.pusher].configuration(mid).unwrap();
                assert_eq!(
                    sample::three_contacts_w0(&conf.frictional(), base.friction_angle, 15),
                    Some(true),
                    "{:?} {j:?}",
                    c.pushers
                );
                found += 1;
            }
        }
    }
    assert!(found >= 10, "only {found} jam intervals checked");
}

#[test]
fn max_friction_angle_is_tight() {
    for base in settings().into_iter().take(5) {
        for p in [[0.15, 0.85], [0.3, 0.75]] {
            let s = FourRobotSetting::new(
                base.clone(),
                [
                    p[0] * 2.0 * four::foot_fraction(&base),
                    four::foot_fraction(&base)
                        + (p[1] - 0.5) * 2.0 * (1.0 - four::foot_fraction(&base)),
                ],
            );
            let Ok(c) = four::check(&s) else { continue };
            if c.cage.is_none() {
                continue;
            }
            let a = c.max_friction_angle;
            let tr = four::triples(&s).unwrap();
            let limit = tr[0].two_contact_limit();
            let below = four::check(&FourRobotSetting {
                base: base.clone().with_friction_angle(a - 1e-4),
                ..s.clone()
            })
            .unwrap();
            assert!(
                below.jam_free,
                "{:?} not jam-free just below its limit {a}",
                s.pushers
            );
            if a < limit - 2e-3 {
                let above = four::check(&FourRobotSetting {
                    base: base.clone().with_friction_angle(a + 1e-3),
                    ..s.clone()
                })
                .unwrap();
                assert!(
                    !above.jam_free,
                    "{:?} still jam-free above its limit {a}",
                    s.pushers
                );
                // Sampling confirms a jam just above the limit.
                let j = above.jams[0];
                let mid = 0.5 * (j.theta[0] + j.theta[1]);
                let conf = tr[j.pusher].configuration(mid).unwrap();
                assert_eq!(
                    sample::three_contacts_w0(&conf.frictional(), a + 1e-3, 21),
                    Some(true)
                );
            }
        }
    }
}

/// The side argument: at θ > 0 a polygon touching B1 (on the contact curve
/// of triple 1) keeps B2 outside its grown edge line, and at θ < 0 it would
/// have B2 inside (so those configurations cannot occur).
#[test]
fn the_other_pusher_decides_the_side() {
    let base = unit_triangle(0.05, 0.2);
    let s = FourRobotSetting::new(base.clone(), [0.2, 0.7]);
    let tr = four::triples(&s).unwrap();
    let q = four::robots(&s);
    let l = base.lines()[0];
    let v = -base.push();
    for k in 1..=30 {
        for sign in [1.0, -1.0] {
            let th = sign * 0.02 * k as Real;
            for (j, other) in [(0usize, 1usize), (1, 0)] {
                let Some(c) = tr[j].configuration(th) else {
                    continue;
                };
                let b_other = q[other] + v * c.delta;
                // Depth of the other pusher behind the edge line (positive: penetrating).
                let n = rotate2(&l.normal, th);
                let depth = n.dot(&(b_other - Point2::from(c.translation))) - l.offset;
                let penetrates = depth > 1e-12;
                let expected = (j == 0) != (th > 0.0);
                assert_eq!(penetrates, expected, "triple {j} θ {th}: depth {depth}");
            }
        }
    }
}

/// Clearance of a point robot against the model obstacle of one grown edge
/// segment (positive: free).
fn clearance(l: &GrownEdge, p: &Point2) -> Real {
    let h = l.offset - l.normal.dot(&p.coords);
    let eta = l.direction.dot(&p.coords);
    h.max(l.eta_min - eta).max(eta - l.eta_max)
}

/// Flood fill of the (x, y, θ) cells that may contain a free configuration
/// (over-approximation), from `seed`: `Some(true)` bounded, `Some(false)`
/// escaped beyond `bound`, `None` inconclusive; and the cells visited.
fn flood(
    robots: &[(Point2, GrownEdge)],
    seed: &Pose2,
    cell: Real,
    dth: Real,
    bound: Real,
    max: usize,
) -> (Option<bool>, usize) {
    let nth = (std::f64::consts::TAU / dth).ceil() as i64;
    let dth = std::f64::consts::TAU / nth as Real;
    let key = |x: Real, y: Real, t: Real| {
        (
            (x / cell).round() as i64,
            (y / cell).round() as i64,
            ((t / dth).round() as i64).rem_euclid(nth),
        )
    };
    let free = |k: (i64, i64, i64)| -> bool {
        let t = Vector2::new(k.0 as Real * cell, k.1 as Real * cell);
        let th = k.2 as Real * dth;
        robots.iter().all(|(q, l)| {
            let p = Point2::from(rotate2(&(q.coords - t), -th));
            let slack = cell * std::f64::consts::FRAC_1_SQRT_2 + 0.5 * dth * (q.coords - t).norm();
            clearance(l, &p) > -slack
        })
    };
    let start = key(seed.translation.x, seed.translation.y, seed.theta);
    assert!(free(start), "the seed cell is not free");
    let mut seen = HashSet::new();
    let mut queue = VecDeque::new();
    seen.insert(start);
    queue.push_back(start);
    while let Some(k) = queue.pop_front() {
        if ((k.0 as Real).hypot(k.1 as Real)) * cell > bound {
            return (Some(false), seen.len());
        }
        if seen.len() > max {
            return (None, seen.len());
        }
        for d in [
            (1, 0, 0),
            (-1, 0, 0),
            (0, 1, 0),
            (0, -1, 0),
            (0, 0, 1),
            (0, 0, -1),
        ] {
            let n = (k.0 + d.0, k.1 + d.1, (k.2 + d.2).rem_euclid(nth));
            if !seen.contains(&n) && free(n) {
                seen.insert(n);
                queue.push_back(n);
            }
        }
    }
    (Some(true), seen.len())
}

/// The centroid of the free triangle at θ = 0 with the pushers opened by s.
fn interior(lines: &[GrownEdge; 3], q: &[Point2; 4], v: &Vector2, s: Real) -> Pose2 {
    // Half-planes N_i·t ≥ N_i·q_i − g_i; vertices of the triangle.
    let rows = [
        (
            lines[0].normal,
            lines[0].normal.dot(&(q[0] + v * s).coords) - lines[0].offset,
        ),
        (
            lines[1].normal,
            lines[1].normal.dot(&q[2].coords) - lines[1].offset,
        ),
        (
            lines[2].normal,
            lines[2].normal.dot(&q[3].coords) - lines[2].offset,
        ),
    ];
    let meet = |a: usize, b: usize| {
        let (n1, b1) = rows[a];
        let (n2, b2) = rows[b];
        let det = cross2(&n1, &n2);
        Vector2::new((b1 * n2.y - b2 * n1.y) / det, (n1.x * b2 - n2.x * b1) / det)
    };
    Pose2 {
        theta: 0.0,
        translation: (meet(0, 1) + meet(1, 2) + meet(0, 2)) / 3.0,
    }
}

#[test]
fn four_robot_cage_by_flood_fill() {
    let base = unit_triangle(0.0, 0.2);
    let lines = base.lines();
    let v = -base.push();
    for p in [[0.1, 0.9], [0.3, 0.75], [0.45, 0.6]] {
        let s = FourRobotSetting::new(base.clone(), p);
        let cage = four::cage_opening(&s).unwrap().unwrap();
        let q = four::robots(&s);
        let at = |open: Real| -> Vec<(Point2, GrownEdge)> {
            vec![
                (q[0] + v * open, lines[0]),
                (q[1] + v * open, lines[0]),
                (q[2], lines[1]),
                (q[3], lines[2]),
            ]
        };
        let open = 0.9 * cage.opening;
        let h = open / 25.0;
        let seed = interior(&lines, &q, &v, open);
        let (r, cells) = flood(&at(open), &seed, h, (h / 0.7).min(0.01), 3.0, 4_000_000);
        assert_eq!(
            r,
            Some(true),
            "{p:?}: not caged at 0.9 × {} by flood fill",
            cage.opening
        );
        assert!(
            cells > 500,
            "{p:?}: only {cells} cells: the fill did not explore the cage"
        );
        // Far above the opening the polygon escapes (sanity of the fill).
        let wide = 4.0 * cage.opening + 0.6;
        let hw = wide / 25.0;
        let (r, _) = flood(
            &at(wide),
            &interior(&lines, &q, &v, wide),
            hw,
            (hw / 0.7).min(0.02),
            3.0,
            4_000_000,
        );
        assert_eq!(r, Some(false), "{p:?}: caged even at {wide}");
    }
}

/// Form closure at the end: the four frictionless contact wrenches have a
/// strictly positive equilibrium and span the plane's wrenches.
#[test]
fn final_configuration_is_form_closure() {
    for base in settings() {
        for c in four::search(&base, 3, 1.0).unwrap().placements {
            let s = FourRobotSetting::new(base.clone(), c.pushers);
            let lines = base.lines();
            let q = four::robots(&s);
            let normals = [
                lines[0].normal,
                lines[0].normal,
                lines[1].normal,
                lines[2].normal,
            ];
            let w: Vec<[Real; 3]> = (0..4)
                .map(|i| {
                    let p = q[i] + normals[i] * base.robot_radius;
                    [normals[i].x, normals[i].y, cross2(&p.coords, &normals[i])]
                })
                .collect();
            let mut lp = LinearProgram::new(4);
            for i in 0..4 {
                lp.set_bounds(i, 1.0, Real::INFINITY);
            }
            for r in 0..3 {
                lp.add((0..4).map(|i| (i, w[i][r])).collect(), Cmp::Eq, 0.0);
            }
            assert!(lp.is_feasible(), "{:?}: no positive equilibrium", c.pushers);
            let m = ics_core::math::Matrix3::from_fn(|r, k| w[k][r]);
            assert!(
                m.determinant().abs() > 1e-9,
                "{:?}: wrenches degenerate",
                c.pushers
            );
        }
    }
}

#[test]
fn plan_pushes_both_pushers_together() {
    let base = unit_triangle(0.0, 10f64.to_radians());
    let s = FourRobotSetting::new(base.clone(), [0.2, 0.8]);
    let c = four::check(&s).unwrap();
    assert!(c.jam_free);
    let pose = Pose2::new(3.0, -1.0, 0.7);
    let p = four::plan(&s, &c, pose);
    assert_eq!(p.steps.len(), 2);
    assert!(p.steps.iter().all(|st| st.group == 0));
    let v = pose.apply_vector(&-base.push());
    for (j, st) in p.steps.iter().enumerate() {
        assert_eq!(st.robot, j);
        assert!((st.from - st.to - v * c.start_opening).norm() < 1e-12);
        assert!((st.to - pose.apply(&c.robots[j])).norm() < 1e-12);
    }
    assert_eq!(p.steps[1].pose_after, Some(pose));
    for i in 0..4 {
        assert!((p.robots_final[i] - pose.apply(&c.robots[i])).norm() < 1e-12);
    }
    // JSON: the documented step shape.
    let j = ics_core::output::to_value(&p).unwrap();
    assert_eq!(j["steps"][0]["motion"], "line");
    assert!(j["steps"][0]["pose_after"].is_null());
    assert_eq!(j["steps"][1]["pose_after"]["theta"], 0.7);
}

#[test]
fn bad_placements_are_rejected() {
    let base = unit_triangle(0.0, 0.1);
    for p in [
        [0.6, 0.9],
        [0.1, 0.4],
        [0.0, 0.9],
        [0.2, 1.0],
        [f64::NAN, 0.8],
    ] {
        let e = four::check(&FourRobotSetting::new(base.clone(), p)).unwrap_err();
        assert_eq!(e.parameter(), Some(ics_friction::Parameter::Placement));
    }
}

/// The four-robot report serializes through the workspace's writer and
/// validates against its JSON schema.
#[test]
fn report_matches_its_schema() {
    use ics_friction::report::{FourRobotCounts, FourRobotReport, FrictionParams};
    let base = unit_triangle(0.02, 10f64.to_radians());
    let s = FourRobotSetting::new(base.clone(), [0.2, 0.8]);
    let c = four::check(&s).unwrap();
    let search = four::search(&base, 2, 1.0).unwrap();
    let plan = four::plan(&s, &c, Pose2::identity());
    let rep = FourRobotReport {
        part: ics_core::report::PartReport::polygon("unit", &base.polygon),
        friction: FrictionParams::of(&base),
        edges: base.edges,
        robots: base.robots.map(|p| [p.x, p.y]),
        direction: base.direction,
        foot_fraction: four::foot_fraction(&base),
        counts: FourRobotCounts {
            placements: search.placements.len(),
            jam_free: search.jam_free.len(),
        },
        seconds: 0.0,
        check: Some(c),
        search,
        plan: Some(plan),
    };
    let v = ics_core::output::to_value(&rep).unwrap();
    let schema = serde_json::to_value(schemars::schema_for!(FourRobotReport)).unwrap();
    let validator = jsonschema::validator_for(&schema).unwrap();
    let errors: Vec<String> = validator.iter_errors(&v).map(|e| e.to_string()).collect();
    assert!(errors.is_empty(), "{errors:?}");
    assert_eq!(v["plan"]["steps"][0]["motion"], "line");
}

/// The search's progress hook sees every placement, a set cancel flag
/// stops it with `Cancelled`, and watching changes nothing.
#[test]
fn search_watched_reports_placements_and_cancels() {
    use ics_core::watch::Watch;
    use std::sync::atomic::AtomicBool;
    use std::sync::Mutex;
    let s = ics_friction::four::FourRobotSetting::new(
        ics_friction::cases::unit_triangle(0.0, 10f64.to_radians()),
        [0.2, 0.8],
    );
    let seen = Mutex::new(Vec::new());
    let report = |d: u64, t: u64| seen.lock().unwrap().push((d, t));
    let w =
        ics_friction::four::search_watched(&s.base, 3, 1.0, &Watch::new(&report, None)).unwrap();
    assert_eq!(w, ics_friction::four::search(&s.base, 3, 1.0).unwrap());
    let seen = seen.into_inner().unwrap();
    assert_eq!(seen, (0..=9).map(|k| (k, 9)).collect::<Vec<_>>());
    let stop = AtomicBool::new(true);
    let r = ics_friction::four::search_watched(&s.base, 3, 1.0, &Watch::cancellable(&stop));
    assert_eq!(r.err(), Some(ics_friction::FrictionError::Cancelled));
}
