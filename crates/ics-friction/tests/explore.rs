use ics_core::rng::SplitMix64;
use ics_friction::cases::*;
use ics_friction::*;

#[test]
fn explore() {
    let s = unit_triangle(0.0, 20f64.to_radians());
    let p = JammingProblem::new(&s).unwrap();
    println!("cf {:?}", p.closed_form_bounds());
    println!("q  {:?}", p.quartic_bounds());
    println!("ics {:?}", p.ics_range());
    let b = p.closed_form_bounds();
    for d in [-1e-4, 1e-4] {
        println!(
            "lp at ccw{:+e}: {}",
            d,
            p.equilibrium_at(b.theta_ccw + d, None, 1.0)
        );
        println!(
            "lp at cw{:+e}: {}",
            d,
            p.equilibrium_at(b.theta_cw + d, None, 1.0)
        );
    }
    let r = jamming_range(&s.clone().with_force_ratio(2.0)).unwrap();
    println!("{r:?}");
    let t = std::time::Instant::now();
    let r = jamming_range(&s.clone().with_force_ratio(5.0)).unwrap();
    println!("{r:?} {:?}", t.elapsed());
    let s1 = unit_triangle(0.1, 20f64.to_radians());
    let p1 = JammingProblem::new(&s1).unwrap();
    println!(
        "r=0.1 cf {:?}\n q {:?}",
        p1.closed_form_bounds(),
        p1.quartic_bounds()
    );
    let mut rng = SplitMix64::new(1);
    let mut bad = 0;
    let mut n = 0;
    while n < 300 {
        let Some(s) = random_setting(&mut rng, 0.1, 0.3, 0.5) else {
            continue;
        };
        let Ok(p) = JammingProblem::new(&s) else {
            continue;
        };
        n += 1;
        let a = p.closed_form_bounds();
        let q = p.quartic_bounds();
        let ok = (a.theta_ccw - q.theta_ccw).abs() < 1e-7 && (a.theta_cw - q.theta_cw).abs() < 1e-7;
        let e = 1e-5;
        let lp = [
            p.equilibrium_at(a.theta_ccw - e, None, 1.0),
            !p.equilibrium_at(a.theta_ccw + e, None, 1.0),
            p.equilibrium_at(a.theta_cw + e, None, 1.0),
            !p.equilibrium_at(a.theta_cw - e, None, 1.0),
        ];
        if !ok || lp.iter().any(|x| !x) {
            bad += 1;
            let n = p.lines().map(|l| l.normal);
            let ang = |a: &ics_core::math::Vector2, b: &ics_core::math::Vector2| {
                a.dot(b).clamp(-1.0, 1.0).acos().to_degrees()
            };
            let gaps = [ang(&n[0], &n[1]), ang(&n[1], &n[2]), ang(&n[0], &n[2])];
            println!(
                "BAD lp {:?} af {:.2} limit {:.2} pair angles {:?}",
                lp,
                s.friction_angle.to_degrees(),
                180.0 - 2.0 * s.friction_angle.to_degrees(),
                gaps
            );
        }
    }
    println!("bad {bad}/{n}");
}

#[test]
fn diagnose() {
    use ics_core::math::{cross2, rotate2};
    use ics_friction::equilibrium::*;
    let mut rng = SplitMix64::new(1);
    let mut n = 0;
    while n < 300 {
        let Some(s) = random_setting(&mut rng, 0.1, 0.3, 0.5) else {
            continue;
        };
        let Ok(p) = JammingProblem::new(&s) else {
            continue;
        };
        n += 1;
        let a = p.closed_form_bounds();
        let nn = p.lines().map(|l| l.normal);
        let ang = |a: &ics_core::math::Vector2, b: &ics_core::math::Vector2| {
            a.dot(b).clamp(-1.0, 1.0).acos()
        };
        let gmax = ang(&nn[0], &nn[1])
            .max(ang(&nn[1], &nn[2]))
            .max(ang(&nn[0], &nn[2]));
        if gmax >= std::f64::consts::PI - 2.0 * s.friction_angle {
            continue;
        }
        for (t, name) in [(a.theta_ccw + 1e-5, "ccw"), (a.theta_cw - 1e-5, "cw")] {
            if !p.equilibrium_at(t, None, 1.0) {
                continue;
            }
            let c = p.configuration(t).unwrap();
            let contacts = [0, 1, 2].map(|i| Contact {
                point: c.contacts[i],
                normal: c.normals[i],
            });
            let lp = equilibrium_program(
                &contacts,
                &[0],
                s.friction_angle,
                1.0,
                None,
                s.polygon.diameter(),
            );
            let x = lp.solve();
            let x = x.point().unwrap().to_vec();
            let af = s.friction_angle;
            let f: Vec<_> = (0..3)
                .map(|i| {
                    rotate2(&c.normals[i], af) * x[2 * i]
                        + rotate2(&c.normals[i], -af) * x[2 * i + 1]
                })
                .collect();
            let phis: Vec<f64> = (0..3)
                .map(|i| {
                    cross2(&c.normals[i], &f[i])
                        .atan2(c.normals[i].dot(&f[i]))
                        .to_degrees()
                })
                .collect();
            let mags: Vec<f64> = f.iter().map(|v| v.norm()).collect();
            println!(
                "{name} t {:.4} af {:.2} phis {:?} mags {:?} delta {:.4} tilt {:.2}",
                t,
                af.to_degrees(),
                phis,
                mags,
                c.delta,
                (s.direction - nn[0].y.atan2(nn[0].x)).to_degrees()
            );
        }
    }
}

#[test]
fn quantify() {
    use ics_core::math::rotate2;
    let mut rng = SplitMix64::new(1);
    let mut n = 0;
    while n < 300 {
        let Some(s) = random_setting(&mut rng, 0.1, 0.3, 0.5) else {
            continue;
        };
        let Ok(p) = JammingProblem::new(&s) else {
            continue;
        };
        n += 1;
        let a = p.closed_form_bounds();
        let nn = p.lines().map(|l| l.normal);
        let ang = |a: &ics_core::math::Vector2, b: &ics_core::math::Vector2| {
            a.dot(b).clamp(-1.0, 1.0).acos()
        };
        let gmax = ang(&nn[0], &nn[1])
            .max(ang(&nn[1], &nn[2]))
            .max(ang(&nn[0], &nn[2]));
        let h1 = gmax < std::f64::consts::PI - 2.0 * s.friction_angle;
        let af = s.friction_angle;
        for (t, phi, name) in [(a.theta_ccw, -af, "ccw"), (a.theta_cw, af, "cw")] {
            let c = p.configuration(t).unwrap();
            let d = [0, 1, 2].map(|i| rotate2(&c.normals[i], t.signum() * 0.0 + phi));
            let pp = ics_friction::setting::normal_intersection(
                &c.contacts[1],
                &d[1],
                &c.contacts[2],
                &d[2],
            )
            .unwrap();
            let rho = [0, 1, 2].map(|i| (pp - c.contacts[i]).dot(&d[i]));
            // exact boundary by bisection
            let lim = if t > 0.0 { 1.5 } else { -1.5 };
            let (mut lo, mut hi) = (t, t + (lim - t) * 0.5);
            if p.equilibrium_at(hi, None, 1.0) {
                println!("{name} far feasible");
                continue;
            }
            for _ in 0..50 {
                let m = 0.5 * (lo + hi);
                if p.equilibrium_at(m, None, 1.0) {
                    lo = m
                } else {
                    hi = m
                }
            }
            let diff = lo - t;
            if diff.abs() > 1e-7 || rho.iter().any(|&r| r < 0.0) {
                println!(
                    "{name} h1 {h1} diff {:.3e} rho {:?} af {:.2}",
                    diff,
                    rho,
                    af.to_degrees()
                );
            }
        }
    }
}

#[test]
fn exactness() {
    let mut rng = SplitMix64::new(7);
    let mut n = 0;
    let mut lp = 0;
    let mut bad = 0;
    let t0 = std::time::Instant::now();
    while n < 500 {
        let Some(s) = random_setting(&mut rng, 0.1, 0.3, 0.5) else {
            continue;
        };
        let Ok(p) = JammingProblem::new(&s) else {
            continue;
        };
        n += 1;
        let w = p.w0_range();
        if w.method == Method::Lp {
            lp += 1;
        }
        let e = 2e-6;
        let chk = [
            p.equilibrium_at(w.bounds[1] - e, None, 1.0),
            !p.equilibrium_at(w.bounds[1] + e, None, 1.0) || w.saturated.ccw,
            p.equilibrium_at(w.bounds[0] + e, None, 1.0),
            !p.equilibrium_at(w.bounds[0] - e, None, 1.0) || w.saturated.cw,
        ];
        // scan beyond: any feasible between bound and ics limit?
        let lim = p.ics_range().unwrap_or(p.touch_limits());
        let mut beyond = false;
        for k in 1..100 {
            let t = w.bounds[1] + (lim[1] - w.bounds[1]) * k as f64 / 100.0;
            if !w.saturated.ccw && p.equilibrium_at(t, None, 1.0) {
                beyond = true;
            }
            let t = w.bounds[0] + (lim[0] - w.bounds[0]) * k as f64 / 100.0;
            if !w.saturated.cw && p.equilibrium_at(t, None, 1.0) {
                beyond = true;
            }
        }
        if chk.iter().any(|x| !x) || beyond {
            bad += 1;
            println!(
                "BAD {:?} {:?} beyond {beyond} rule {:?} sat {:?} method {:?}",
                w.bounds, chk, w.rule, w.saturated, w.method
            );
        }
    }
    println!("n {n} lp {lp} bad {bad} {:?}", t0.elapsed());
}

#[test]
fn intervals_vs_w0() {
    let mut rng = SplitMix64::new(11);
    let mut n = 0;
    let mut bad = 0;
    while n < 500 {
        let Some(s) = random_setting(&mut rng, 0.1, 0.3, 0.5) else {
            continue;
        };
        let Ok(p) = JammingProblem::new(&s) else {
            continue;
        };
        if !p.line.no_two_contact_equilibrium(s.friction_angle) {
            continue;
        }
        n += 1;
        let w = p.w0_range();
        let lim = p.ics_range().unwrap_or(p.touch_limits());
        let iv = p
            .line
            .equilibrium_intervals(s.friction_angle, lim[0], lim[1]);
        // expect one interval containing 0 matching w.bounds (clipped to lim)
        let e0 = w.bounds[0].max(lim[0]);
        let e1 = w.bounds[1].min(lim[1]);
        let ok = iv.len() == 1 && (iv[0][0] - e0).abs() < 1e-5 && (iv[0][1] - e1).abs() < 1e-5;
        if !ok {
            bad += 1;
            println!(
                "BAD iv {:?} w0 {:?} lim {:?} method {:?}",
                iv, w.bounds, lim, w.method
            );
        }
    }
    println!("n {n} bad {bad}");
}

#[test]
fn four_explore() {
    use ics_friction::four::*;
    for af in [5.0f64, 8.0, 12.0, 20.0] {
        let base = unit_triangle(0.0, af.to_radians());
        println!("foot {}", foot_fraction(&base));
        for p in [[0.1, 0.9], [0.3, 0.7], [0.45, 0.55], [0.05, 0.95]] {
            let t = std::time::Instant::now();
            let c = check(&FourRobotSetting::new(base.clone(), p)).unwrap();
            println!("af {af} p {:?} cage {:?} start {:.4} range {:?} jams {:?} free {} amax {:.3}° {:?}", p, c.cage.map(|c| c.opening), c.start_opening, c.orientation_range, c.jams, c.jam_free, c.max_friction_angle.to_degrees(), t.elapsed());
        }
        let t = std::time::Instant::now();
        let s = search(&base, 8, 1.0).unwrap();
        println!(
            "search: free {} best {:?} amax {:.3}° {:?}",
            s.jam_free.len(),
            s.best.map(|b| s.placements[b].pushers),
            s.max_friction_angle.to_degrees(),
            t.elapsed()
        );
    }
    let p = JammingProblem::new(&unit_triangle(0.0, 0.2)).unwrap();
    println!(
        "3-robot cage delta* {:?}",
        p.cage.as_ref().map(|a| (a.delta_star, a.theta_range))
    );
}
