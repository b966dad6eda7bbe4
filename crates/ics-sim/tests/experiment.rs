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
    let env = |k: &str, d: f64| std::env::var(k).ok().and_then(|v| v.parse().ok()).unwrap_or(d);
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
        let s = PinSetting { bottom_face: g.bottom_face, pins: g.pins, ics: ics.clone(), shift: nalgebra::Vector2::zeros(), lift: 0, planned: ics_core::math::Pose3::new(g.rotation, g.translation) };
        let (lo, hi) = ics.theta_range;
        let mut sm = SliceSampler::new(lo, hi, |th| ics_slice(&ics, ics.delta_star, th));
        let (p, th) = sm.sample(&mut rng).unwrap();
        let r = close_on(&part, &params, &settings, 0.0, &s, (p.x, p.y, th), 0);
        if r.success(&acc) { ok += 1; }
        if std::env::var("Q").is_err() { println!("{k} grasp {gi} d*-d0 {:.3} range {:.3} start ({:.3},{:.3},{:.3}) vs ({:.3},{:.3},{:.3}): pos {:.2e} rot {:.2e} minC {:.2e} tilt {:.2e} pen {:.2e}/{:.2e} steps {}",
            ics.delta_star-ics.delta0, hi-lo, p.x, p.y, th, g.object_xy[0], g.object_xy[1], g.theta, r.position_error, r.rotation_error, r.min_clearance, r.max_tilt, r.penetration.pins, r.penetration.plate, r.steps); }
    }
    println!("{ok}/{n} in {:.2}s", t.elapsed().as_secs_f64());
}
