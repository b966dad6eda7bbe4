//! Gripper physics: the sampler covers V(δ*) uniformly, the engine's own
//! contact error is small, poses read back exactly, and closings from
//! V(δ*) end at the planned pose (the 200-start acceptance runs are in the
//! CLI tests and `ics bench simulate`).

use ics_core::math::{Pose3, Real, Vector2};
use ics_core::rng::SplitMix64;
use ics_gripper::{enumerate_grasps, GraspIcs, GripperParams, Pruning};
use ics_sim::closing::{close_on, Acceptance};
use ics_sim::gripper::{pose_error, FaceReader, GripperWorld, PinSetting};
use ics_sim::run::sample_start;
use ics_sim::sample::triangle_area;
use ics_sim::EngineSettings;

fn settings_of(part: &ics_core::geometry::ConvexPolyhedron) -> Vec<PinSetting> {
    let params = GripperParams::default();
    let set = enumerate_grasps(part, &params, Pruning::Full, &|_| {}).unwrap();
    set.grasps
        .iter()
        .filter_map(|g| {
            let ics = GraspIcs::new(part, g, &params)?;
            Some(PinSetting {
                bottom_face: g.bottom_face,
                pins: g.pins,
                ics,
                shift: Vector2::zeros(),
                lift: 0,
                planned: g.pose,
                offsets: None,
                caged_at: None,
                shafts: false,
            })
        })
        .collect()
}

#[test]
fn samples_are_in_v_delta_star_and_uniform_in_theta() {
    let part = ics_core::shapes::builtin_tetrahedron();
    let all = settings_of(&part);
    // A grasp with a wide orientation range (and a region that is not a
    // single point: when δ* = δ₀ rounding can make GraspIcs report the full
    // circle as the range).
    let s = all
        .iter()
        .filter(|s| s.ics.delta_star - s.ics.delta0 > 1e-6)
        .filter(|s| s.ics.theta_range.1 - s.ics.theta_range.0 < 6.0)
        .max_by(|a, b| {
            let w = |s: &PinSetting| s.ics.theta_range.1 - s.ics.theta_range.0;
            w(a).total_cmp(&w(b))
        })
        .unwrap();
    let ics = &s.ics;
    let (lo, hi) = ics.theta_range;
    let mut rng = SplitMix64::new(9);
    let n = 3000;
    let samples: Vec<(Real, Real, Real)> =
        (0..n).map(|_| sample_start(s, &mut rng).unwrap()).collect();
    // Every sample is in V(δ*): all three pins clear of their face planes.
    for &(x, y, th) in &samples {
        assert!(ics.contains(x, y, th, ics.delta_star), "({x}, {y}, {th})");
        assert!(th >= lo - 1e-12 && th <= hi + 1e-12);
    }
    // The θ distribution follows the slice areas (the volume measure):
    // compare the fraction in the outer thirds of the range with the
    // brute-force integral of the slice areas.
    let area = |th: Real| triangle_area(&ics.vertices(ics.delta_star, th)).abs();
    let m = 3000;
    let h = (hi - lo) / m as Real;
    let mut total = 0.0;
    let mut outer = 0.0;
    for k in 0..m {
        let th = lo + (k as Real + 0.5) * h;
        let a = if ics.sinusoid.eval(ics.delta_star, th) >= 0.0 {
            area(th)
        } else {
            0.0
        };
        total += a;
        if th < lo + (hi - lo) / 3.0 || th > hi - (hi - lo) / 3.0 {
            outer += a;
        }
    }
    let expect = outer / total;
    let got = samples
        .iter()
        .filter(|s| s.2 < lo + (hi - lo) / 3.0 || s.2 > hi - (hi - lo) / 3.0)
        .count() as Real
        / n as Real;
    assert!(expect > 0.05, "the outer thirds carry volume ({expect})");
    assert!(
        (got - expect).abs() < 0.03,
        "outer thirds: {got} vs {expect}"
    );
    // Not only near the centre: some samples have a pin within 5% of the
    // region's size of its plane.
    let size = ics.delta_star - ics.delta0;
    let near_wall = samples
        .iter()
        .filter(|&&(x, y, th)| {
            ics.lines
                .iter()
                .any(|l| l.eval(x, y, th, ics.delta_star) < 0.05 * size * l.d)
        })
        .count();
    assert!(near_wall > n / 50, "{near_wall} samples near a wall");
}

#[test]
fn pose_reading_round_trips_and_errors_are_measured() {
    let part = ics_core::shapes::builtin_decahedron();
    for f in 0..part.face_count() {
        let r = FaceReader::new(&part, f);
        let p = r.pose(0.3, -1.2, 2.0);
        let c = r.read(&p, 0.0);
        assert!((c.x - 0.3).abs() < 1e-12 && (c.y + 1.2).abs() < 1e-12);
        assert!((c.theta - 2.0).abs() < 1e-12 && c.tilt < 1e-7 && c.z.abs() < 1e-12);
        // The bottom face lies on the plate.
        let placed = part.transformed(&p.rotation, &p.translation);
        let low = placed
            .face_vertices(f)
            .iter()
            .map(|v| v.z.abs())
            .fold(0.0, Real::max);
        assert!(low < 1e-12);
        let q = r.pose(0.3 + 1e-3 * part.diameter(), -1.2, 2.0 + 2e-3);
        let (dp, dr) = pose_error(&part, &q, &p);
        assert!((dr - 2e-3).abs() < 1e-9, "{dr}");
        assert!(dp > 1e-3 - 1e-12, "{dp}");
    }
}

#[test]
fn the_engines_resting_contact_error_is_below_the_tolerances() {
    // The part alone on the plate, pins far above: after settling, the
    // deepest interpenetration is the engine's contact error.
    let part = ics_core::shapes::builtin_tetrahedron();
    let params = GripperParams::default();
    let s = &settings_of(&part)[0];
    let settings = EngineSettings::default();
    let pose = FaceReader::new(&part, s.bottom_face).pose(0.0, 0.0, 0.4);
    let mut w = GripperWorld::new(&part, &params, settings, 0.0, &pose, s, 100.0);
    w.settle(s, 100.0, &mut |_, _| {});
    w.settle(s, 100.0, &mut |_, _| {});
    let pen = w.penetration(s, 100.0);
    let l = part.diameter();
    assert!(pen.plate < 1e-5 * l, "plate penetration {}", pen.plate);
    let (dp, dr) = pose_error(&part, &w.pose(), &pose);
    assert!(
        dp < 1e-5 && dr < 1e-5,
        "the resting part drifted: {dp} {dr}"
    );
}

#[test]
fn closings_from_v_delta_star_end_at_the_planned_pose() {
    let part = ics_core::shapes::builtin_tetrahedron();
    let params = GripperParams::default();
    let all: Vec<PinSetting> = settings_of(&part)
        .into_iter()
        .filter(|s| s.ics.delta_star - s.ics.delta0 > 1e-3)
        .collect();
    let settings = EngineSettings::default();
    let acc = Acceptance::default();
    let mut rng = SplitMix64::new(21);
    let mut moved = 0;
    for _ in 0..12 {
        let s = &all[rng.int(0, all.len() as i64 - 1) as usize];
        let start = sample_start(s, &mut rng).unwrap();
        let r = close_on(&part, &params, &settings, 0.0, s, start, 0);
        assert!(
            r.success(&acc),
            "{start:?}: {} {}",
            r.position_error,
            r.rotation_error
        );
        assert!(r.stayed(&acc), "{start:?}: left V: {}", r.min_clearance);
        // The start was away from the planned pose: the closing moved it.
        let (d0, _) = pose_error(
            &part,
            &FaceReader::new(&part, s.bottom_face).pose(start.0, start.1, start.2),
            &s.planned,
        );
        if d0 > 1e-3 {
            moved += 1;
        }
    }
    assert!(
        moved >= 6,
        "most starts are away from the planned pose ({moved})"
    );
}

#[test]
fn closing_from_outside_v_delta_star_is_not_guaranteed_and_is_detected() {
    // A negative control for the checks: a part whose start has a pin
    // inside its face plane at δ* is outside V(δ*); the region check sees
    // it at once (negative clearance).
    let part = ics_core::shapes::builtin_tetrahedron();
    let params = GripperParams::default();
    let s = settings_of(&part)
        .into_iter()
        .find(|s| s.ics.delta_star - s.ics.delta0 > 0.05)
        .unwrap();
    let c0 = FaceReader::new(&part, s.bottom_face).read(&s.planned, s.ics.theta0);
    // Push the start across pin 0's line by 0.2 along its normal.
    let l = &s.ics.lines[0];
    let (sn, cs) = (c0.theta + l.alpha).sin_cos();
    let start = (c0.x - 0.2 * cs, c0.y - 0.2 * sn, c0.theta);
    let reader = FaceReader::new(&part, s.bottom_face);
    let cfg = reader.read(&reader.pose(start.0, start.1, start.2), start.2);
    assert!(s.clearance(&cfg, &params, s.delta_star(&params)) < 0.0);
    let planned: Pose3 = s.planned;
    let (dp, _) = pose_error(&part, &reader.pose(start.0, start.1, start.2), &planned);
    assert!(dp > 1e-3);
}
