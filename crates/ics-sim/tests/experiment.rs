use ics_core::rng::SplitMix64;
use ics_gripper::{enumerate_grasps, GraspIcs, GripperParams, Pruning};
use ics_sim::closing::{close_on, Acceptance};
use ics_sim::gripper::PinSetting;
use ics_sim::sample::{ics_slice, SliceSampler};
use ics_sim::EngineSettings;

#[test]
#[ignore]
fn experiment() {
    let part = ics_core::shapes::builtin_tetrahedron();
    let params = GripperParams::default();
    let set = enumerate_grasps(&part, &params, Pruning::Full, &|_| {}).unwrap();
    let mut rng = SplitMix64::new(1);
    let mut settings = EngineSettings::default();
    let env = |k: &str, d: f64| {
        std::env::var(k)
            .ok()
            .and_then(|v| v.parse().ok())
            .unwrap_or(d)
    };
    settings.contact_frequency = env("F", settings.contact_frequency);
    settings.contact_damping = env("Z", settings.contact_damping);
    settings.gravity = env("G", settings.gravity);
    settings.dt = 1.0 / env("HZ", 1.0 / settings.dt);
    settings.speed = env("V", settings.speed);
    settings.squeeze = env("E", settings.squeeze);
    settings.settle = env("S", settings.settle);
    settings.damping = env("D", settings.damping);
    settings.solver_iterations = env("IT", 8.0) as usize;
    let acc = Acceptance::default();
    let t = std::time::Instant::now();
    let mut ok = 0;
    let n = 40;
    for k in 0..n {
        let gi = rng.int(0, set.grasps.len() as i64 - 1) as usize;
        let g = &set.grasps[gi];
        let ics = GraspIcs::new(&part, g, &params).unwrap();
        let s = PinSetting {
            bottom_face: g.bottom_face,
            pins: g.pins,
            ics: ics.clone(),
            shift: nalgebra::Vector2::zeros(),
            lift: 0,
            planned: g.pose,
        };
        let (lo, hi) = ics.theta_range;
        let mut sm = SliceSampler::new(lo, hi, |th| ics_slice(&ics, ics.delta_star, th));
        let (p, th) = sm.sample(&mut rng).unwrap();
        let r = close_on(&part, &params, &settings, 0.0, &s, (p.x, p.y, th), 0);
        if r.success(&acc) {
            ok += 1;
        }
        if std::env::var("Q").is_err() {
            println!("{k} grasp {gi} d*-d0 {:.3} range {:.3} start ({:.3},{:.3},{:.3}) vs ({:.3},{:.3},{:.3}): pos {:.2e} rot {:.2e} minC {:.2e} tilt {:.2e} pen {:.2e}/{:.2e} steps {}",
            ics.delta_star-ics.delta0, hi-lo, p.x, p.y, th, g.object_xy[0], g.object_xy[1], g.theta, r.position_error, r.rotation_error, r.min_clearance, r.max_tilt, r.penetration.pins, r.penetration.plate, r.steps);
        }
    }
    println!("{ok}/{n} in {:.2}s", t.elapsed().as_secs_f64());
}

#[test]
#[ignore]
fn robots_experiment() {
    use ics_core::math::Pose2;
    use ics_sim::robot_plan::{execute, nominal, perturb, RobotPlanInput};
    let tri = ics_core::shapes::equilateral_triangle(125.0);
    let p = ics_robots::plan(
        &tri,
        31.0,
        Pose2::identity(),
        Pose2::new(300.0, 100.0, 1.0),
        &ics_robots::PlanOptions::default(),
    )
    .unwrap();
    let input = RobotPlanInput::from_plan(&tri, &p, &[]);
    let settings = EngineSettings::default();
    let n: usize = std::env::var("N")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(5);
    let mut rng = SplitMix64::new(5);
    println!("plan steps {}", p.steps.len());
    for k in 0..n {
        let pert = if k == 0 {
            nominal(&input)
        } else {
            perturb(&input, &mut rng)
        };
        let t = std::time::Instant::now();
        let r = execute(&input, &settings, 0.0, &pert, 0);
        let wmax = r
            .waypoints
            .iter()
            .map(|w| w.rotation_error)
            .fold(0.0, f64::max);
        let wpmax = r
            .waypoints
            .iter()
            .map(|w| w.position_error)
            .fold(0.0, f64::max);
        println!("{k}: pos {:.2e} rot {:.2e} wp {:.2e}/{:.2e} cage {:.2e} @{} pen {:.2e} steps {} {:.2}s", r.position_error, r.rotation_error, wpmax, wmax, r.min_cage_margin, r.min_cage_step, r.max_penetration, r.steps, t.elapsed().as_secs_f64());
    }
}

#[test]
#[ignore]
fn friction_experiment() {
    use ics_core::math::Pose2;
    use ics_sim::friction::{lp_jamming_range, push, PushSetup};
    let tri = ics_core::shapes::equilateral_triangle(125.0);
    let g = ics_robots::immobilizing_grasp(&tri, 31.0, [0, 1, 2], Pose2::identity()).unwrap();
    let a = ics_robots::analyze_cage(&g, -g.world_normal(0)).unwrap();
    let mu: f64 = std::env::var("MU")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(0.3);
    let s = PushSetup {
        grasp: g.clone(),
        direction: a.direction,
        delta: 0.8 * a.capture_delta,
    };
    let range = lp_jamming_range(&s, mu, 1.0, 200);
    println!("range {:?} cage range {:?}", range, a.range_at(s.delta));
    let settings = EngineSettings::default();
    let acc = Acceptance::default();
    let r = a.range_at(s.delta).unwrap();
    for k in 0..12 {
        let th = r[0] + (r[1] - r[0]) * (k as f64 + 0.5) / 12.0;
        let q = a.robots_at(s.delta);
        let Some(t) = ics_sim::robots::cage_slice(&g.lines, &q, th) else {
            continue;
        };
        let c = (t[0].coords + t[1].coords + t[2].coords) / 3.0;
        let start = Pose2 {
            theta: th,
            translation: c,
        };
        let p = push(&s, &settings, mu, &start, &acc);
        println!(
            "th {:.4} three {:?} -> {:?} pos {:.2e} rot {:.2e} cage {:.2e} t {:.2}",
            th,
            p.three_contact_theta,
            p.outcome,
            p.position_error,
            p.rotation_error,
            p.min_cage_margin,
            p.sim_seconds
        );
    }
}

#[test]
#[ignore]
fn replay_file() {
    let path = std::env::var("FILE").unwrap();
    let seed: u64 = std::env::var("SEED").unwrap().parse().unwrap();
    let v: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
    let (_, l) = ics_sim::run::load(&v, None).unwrap();
    if let ics_sim::run::Loaded::Grasps {
        part,
        params,
        settings,
    } = l
    {
        let settings: Vec<_> = settings
            .iter()
            .filter(|(_, s)| s.ics.delta_star - s.ics.delta0 > 1e-9 * part.diameter())
            .collect();
        let mut rng = SplitMix64::new(seed);
        let k = rng.int(0, settings.len() as i64 - 1) as usize;
        let (gi, s) = settings[k];
        let start = ics_sim::run::sample_start(s, &mut rng).unwrap();
        let mut st = EngineSettings::default();
        let env = |k: &str, d: f64| {
            std::env::var(k)
                .ok()
                .and_then(|v| v.parse().ok())
                .unwrap_or(d)
        };
        st.damping = env("D", st.damping);
        st.speed = env("V", st.speed);
        st.gravity = env("G", st.gravity);
        st.contact_frequency = env("F", st.contact_frequency);
        let r = close_on(&part, &params, &st, 0.0, s, start, 1);
        println!(
            "RESULT pos {:.2e} rot {:.2e} minC {:.2e} tilt {:.2e} steps {}",
            r.position_error, r.rotation_error, r.min_clearance, r.max_tilt, r.steps
        );
        println!(
            "grasp {gi} d0 {} d* {} range {:?} start {:?}",
            s.ics.delta0, s.ics.delta_star, s.ics.theta_range, start
        );
        for (i, t) in r.trace.iter().enumerate() {
            let c = s.clearance(&t.config, &params, t.delta);
            if i % 20 == 0 || c < -1e-3 {
                println!(
                    "{i} d {:.5} x {:.5} y {:.5} th {:.5} tilt {:.2e} z {:.2e} C {:.3e}",
                    t.delta, t.config.x, t.config.y, t.config.theta, t.config.tilt, t.config.z, c
                );
            }
        }
    }
}

#[test]
#[ignore]
fn print_irregular() {
    use ics_core::math::Point3;
    let pts = [
        (0.0, 0.0, 0.0),
        (3.9, 0.4, 0.0),
        (3.3, 3.1, 0.0),
        (0.6, 3.5, 0.0),
        (0.9, 0.8, 2.4),
        (2.9, 0.9, 2.1),
        (2.3, 2.5, 2.7),
    ]
    .map(|(x, y, z)| Point3::new(x, y, z));
    let h = ics_core::geometry::convex_hull3(&pts, &ics_core::Tolerances::default()).unwrap();
    println!("OFF\n{} {} 0", h.vertices().len(), h.face_count());
    for v in h.vertices() {
        println!("{} {} {}", v.x, v.y, v.z);
    }
    for f in h.faces() {
        println!(
            "{} {}",
            f.len(),
            f.iter()
                .map(|i| i.to_string())
                .collect::<Vec<_>>()
                .join(" ")
        );
    }
}

#[test]
#[ignore]
fn stability_census() {
    for path in [
        "/tmp/simt/tet.json",
        "/tmp/simt/dec.json",
        "/tmp/simt/irr.json",
    ] {
        let v: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
        let (_, l) = ics_sim::run::load(&v, None).unwrap();
        if let ics_sim::run::Loaded::Grasps { part, settings, .. } = l {
            let faces: Vec<bool> = (0..part.face_count())
                .map(|f| ics_sim::gripper::rests_on(&part, f))
                .collect();
            let unstable = settings
                .iter()
                .filter(|(_, s)| !faces[s.bottom_face])
                .count();
            println!(
                "{path}: faces stable {faces:?}; grasps {} unstable-bottom {}",
                settings.len(),
                unstable
            );
        }
    }
}
