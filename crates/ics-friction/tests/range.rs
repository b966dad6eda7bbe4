//! Jamming ranges (thesis §7.3) checked by other routes: the closed form
//! against the quartic, both against the LP, the LP against a dense scan
//! and against the vertex-quartic breakpoints, and everything against
//! sampling forces inside the friction cones (`ics_friction::sample`).

use ics_core::math::Real;
use ics_core::rng::SplitMix64;
use ics_friction::cases::{random_setting, unit_triangle};
use ics_friction::sample;
use ics_friction::*;
use proptest::prelude::*;

fn cases(default: u32) -> u32 {
    std::env::var("ICS_PROPTEST_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(default)
}

/// A random setting from `seed` (retrying until one is immobilizable).
fn setting(seed: u64, r_max: Real, p_zero: Real, tilt: Real) -> JammingSetting {
    let mut rng = SplitMix64::new(seed);
    loop {
        if let Some(s) = random_setting(&mut rng, r_max, p_zero, tilt) {
            if JammingProblem::new(&s).is_ok() {
                return s;
            }
        }
    }
}

fn limits(p: &JammingProblem) -> [Real; 2] {
    p.ics_range().unwrap_or_else(|| p.touch_limits())
}

proptest! {
    #![proptest_config(ProptestConfig { cases: cases(48), rng_seed: proptest::test_runner::RngSeed::Fixed(16), .. ProptestConfig::default() })]

    /// §7.3.1: pushing along the inward normal with point robots gives
    /// θ″ = −θ′ = α_f on any polygon; with discs, tan θ″ = (1 − r/Λ) tan α_f.
    #[test]
    fn special_case_inward_normal(seed in 0u64..1_000_000) {
        let s = setting(seed, 0.15, 0.5, 0.0);
        let p = JammingProblem::new(&s).unwrap();
        let a = s.friction_angle;
        let b = p.closed_form_bounds();
        let expect = ((1.0 - s.robot_radius / p.lambda) * a.tan()).atan();
        prop_assert!((b.theta_ccw - expect).abs() < 1e-9, "{} vs {}", b.theta_ccw, expect);
        prop_assert!((b.theta_cw + expect).abs() < 1e-9);
        if s.robot_radius == 0.0 {
            prop_assert!((b.theta_ccw - a).abs() < 1e-12);
        }
        // The bound at θ″ is where the clockwise cone edges meet (Fig. 7.4).
        prop_assert_eq!(b.ccw_edges, Some(ConeEdges::Clockwise));
        prop_assert_eq!(b.cw_edges, Some(ConeEdges::Counterclockwise));
    }

    /// The reduced sinusoid and the general quartic of §7.3.2 give the same
    /// bounds.
    #[test]
    fn reduced_equation_is_the_quartic(seed in 0u64..1_000_000) {
        let s = setting(seed, 0.2, 0.2, 0.5);
        let p = JammingProblem::new(&s).unwrap();
        let a = p.closed_form_bounds();
        let q = p.quartic_bounds();
        prop_assert!((a.theta_cw - q.theta_cw).abs() < 1e-8, "{a:?} {q:?}");
        prop_assert!((a.theta_ccw - q.theta_ccw).abs() < 1e-8, "{a:?} {q:?}");
        prop_assert_eq!(a.ccw_edges, q.ccw_edges);
    }

    /// The W = 0 range against the LP: equilibrium just inside, none just
    /// outside, none anywhere between the bound and the end of the ICS
    /// range (a dense scan), and the same single interval from the
    /// vertex-quartic breakpoints.
    #[test]
    fn w0_range_matches_the_lp(seed in 0u64..1_000_000) {
        let s = setting(seed, 0.1, 0.3, 0.5);
        let p = JammingProblem::new(&s).unwrap();
        let w = p.w0_range();
        let lim = limits(&p);
        let e = 1e-5;
        prop_assert!(w.bounds[0] <= 0.0 && w.bounds[1] >= 0.0);
        if !w.saturated.ccw {
            prop_assert!(p.equilibrium_at(w.bounds[1] - e, None, 1.0));
            prop_assert!(!p.equilibrium_at(w.bounds[1] + e, None, 1.0));
            for k in 1..60 {
                let t = w.bounds[1] + (lim[1] - w.bounds[1]) * k as Real / 60.0;
                prop_assert!(!p.equilibrium_at(t, None, 1.0), "equilibrium beyond θ″ at {t}");
            }
        }
        if !w.saturated.cw {
            prop_assert!(p.equilibrium_at(w.bounds[0] + e, None, 1.0));
            prop_assert!(!p.equilibrium_at(w.bounds[0] - e, None, 1.0));
            for k in 1..60 {
                let t = w.bounds[0] + (lim[0] - w.bounds[0]) * k as Real / 60.0;
                prop_assert!(!p.equilibrium_at(t, None, 1.0), "equilibrium beyond θ′ at {t}");
            }
        }
        // The rule's bounds are inner bounds in every case.
        prop_assert!(w.rule_bounds[0] >= w.bounds[0] - 1e-9 || w.saturated.cw);
        prop_assert!(w.rule_bounds[1] <= w.bounds[1] + 1e-9 || w.saturated.ccw);
        if p.line.no_two_contact_equilibrium(s.friction_angle) {
            let iv = p.line.equilibrium_intervals(s.friction_angle, lim[0], lim[1]);
            prop_assert_eq!(iv.len(), 1, "{:?}", iv);
            prop_assert!((iv[0][0] - w.bounds[0].max(lim[0])).abs() < 1e-5);
            prop_assert!((iv[0][1] - w.bounds[1].min(lim[1])).abs() < 1e-5);
        }
    }

    /// Sampling force directions inside the cones (no LP, no closed form):
    /// an equilibrium inside the W = 0 range, none outside it.
    #[test]
    fn sampling_agrees_without_support_friction(seed in 0u64..1_000_000) {
        let s = setting(seed, 0.1, 0.3, 0.5);
        let p = JammingProblem::new(&s).unwrap();
        prop_assume!(p.no_two_contact_equilibrium());
        let w = p.w0_range();
        let lim = limits(&p);
        for k in 0..2 {
            let sat = if k == 0 { w.saturated.cw } else { w.saturated.ccw };
            let b = w.bounds[k];
            let inside = 0.8 * b;
            let c = p.configuration(inside).unwrap();
            prop_assert_eq!(sample::three_contacts_w0(&c.frictional(), s.friction_angle, 15), Some(true));
            let outside = b + 0.15 * b + 0.004 * b.signum();
            if !sat && outside.abs() < lim[k].abs() {
                if let Some(c) = p.configuration(outside) {
                    prop_assert_eq!(sample::three_contacts_w0(&c.frictional(), s.friction_angle, 15), Some(false), "θ = {}", outside);
                }
            }
        }
    }

    /// With support friction: sampling with the exact disc S_W finds an
    /// equilibrium inside the inscribed n-gon's range and none beyond the
    /// enclosing n-gon's.
    #[test]
    fn sampling_agrees_with_support_friction(seed in 0u64..1_000_000) {
        let mut rng = SplitMix64::new(seed ^ 0x5eed);
        let base = setting(seed, 0.1, 0.3, 0.3);
        let fw = rng.uniform(0.5, 5.0);
        let s = base.with_force_ratio(fw);
        let p = JammingProblem::new(&s).unwrap();
        prop_assume!(p.no_two_contact_equilibrium() && p.cage.is_ok());
        let r = p.range().unwrap();
        let b = r.bracket.unwrap();
        let sup = s.support.unwrap();
        for k in 0..2 {
            let sat = if k == 0 { r.saturated.cw } else { r.saturated.ccw };
            prop_assume!(!sat);
            let (w0, inner, outer) = (b.inner[k], b.inscribed[k], if k == 0 { r.theta_cw } else { r.theta_ccw });
            let inside = w0 + 0.7 * (inner - w0);
            let c = p.configuration(inside).unwrap();
            prop_assert!(sample::three_contacts(&c.frictional(), s.friction_angle, fw, &c.world(&sup.pressure_centre), 1.0, 31), "none found at {inside} (w0 {w0}, inscribed {inner})");
            let out = outer + 0.1 * (outer - w0) + 0.002 * outer.signum();
            if out.abs() < b.outer[k].abs() {
                let c = p.configuration(out).unwrap();
                prop_assert!(!sample::three_contacts(&c.frictional(), s.friction_angle, fw, &c.world(&sup.pressure_centre), 1.0, 31), "found one at {out} beyond {outer}");
            }
        }
    }

    /// The LP brackets: W = 0 range ⊆ inscribed ⊆ enclosing ⊆ ICS range.
    #[test]
    fn lp_brackets_nest(seed in 0u64..1_000_000) {
        let mut rng = SplitMix64::new(seed ^ 0xb0b);
        let s = setting(seed, 0.1, 0.3, 0.3).with_force_ratio(rng.uniform(0.3, 20.0));
        let p = JammingProblem::new(&s).unwrap();
        prop_assume!(p.cage.is_ok());
        let r = p.range().unwrap();
        let b = r.bracket.unwrap();
        let tol = 2.0 * s.tolerance;
        prop_assert!(b.outer[0] - tol <= r.theta_cw && r.theta_cw <= b.inscribed[0] + tol);
        prop_assert!(b.inscribed[0] <= b.inner[0].max(b.outer[0]) + tol);
        prop_assert!(b.inner[1].min(b.outer[1]) - tol <= b.inscribed[1] && b.inscribed[1] <= r.theta_ccw + tol);
        prop_assert!(r.theta_ccw <= b.outer[1] + tol);
        prop_assert!(b.error_bound >= (r.theta_ccw - b.inscribed[1]).abs());
    }
}

#[test]
fn thesis_triangle_special_case_and_lp() {
    for deg in [5.0, 10.0, 20.0, 29.0] {
        let a = (deg as Real).to_radians();
        let p = JammingProblem::new(&unit_triangle(0.0, a)).unwrap();
        let r = p.range().unwrap();
        assert_eq!(r.method, Method::ClosedForm);
        assert!((r.theta_ccw - a).abs() < 1e-12 && (r.theta_cw + a).abs() < 1e-12);
        assert!(p.equilibrium_at(a - 1e-7, None, 1.0) && !p.equilibrium_at(a + 1e-7, None, 1.0));
    }
}

/// Fig. 7.11's curve in closed form on the unit triangle: the inradius d
/// is the distance from the concurrency point to each edge, Λ = d + r, so
/// tan θ″ = d / (d + r) · tan α_f.
#[test]
fn fig_7_11_formula() {
    let d = 0.5 / 3f64.sqrt();
    for deg in [5.0f64, 10.0, 15.0, 20.0, 25.0] {
        let a = deg.to_radians();
        for k in 0..=10 {
            let r = 0.02 * k as Real;
            let x = jamming_range(&unit_triangle(r, a)).unwrap();
            let want = (d / (d + r) * a.tan()).atan();
            assert!(
                (x.theta_ccw - want).abs() < 1e-10,
                "α_f {deg} r {r}: {} vs {want}",
                x.theta_ccw
            );
        }
    }
}

/// §7.3.1 and Fig. 7.10: as the push direction α decreases, the
/// counter-clockwise range shrinks and the clockwise one grows (and the
/// reverse as it increases). Point robots keep the width at 2α_f.
#[test]
fn direction_monotonicity() {
    let mut settings = vec![
        unit_triangle(0.0, 0.3),
        unit_triangle(0.1, 0.3),
        unit_triangle(0.05, 0.1),
    ];
    let mut rng = SplitMix64::new(77);
    while settings.len() < 30 {
        if let Some(s) = random_setting(&mut rng, 0.1, 0.3, 0.0) {
            if JammingProblem::new(&s).is_ok() {
                settings.push(s);
            }
        }
    }
    for s in settings {
        let d0 = s.direction;
        let rows = sweep::sweep(
            &s,
            sweep::SweepParameter::Direction,
            &sweep::values(d0 - 0.4, d0 + 0.4, 41).unwrap(),
        )
        .unwrap();
        for w in rows.windows(2) {
            if !(w[0].saturated.ccw || w[1].saturated.ccw) {
                assert!(
                    w[1].theta_ccw > w[0].theta_ccw,
                    "θ″ not increasing with α: {w:?}"
                );
            }
            if !(w[0].saturated.cw || w[1].saturated.cw) {
                assert!(
                    w[1].theta_cw > w[0].theta_cw,
                    "θ′ not increasing with α: {w:?}"
                );
            }
            if s.robot_radius == 0.0 && w[0].method == Method::ClosedForm {
                assert!((w[0].theta_ccw - w[0].theta_cw - 2.0 * s.friction_angle).abs() < 1e-9);
            }
        }
    }
}

/// §7.3.2: a larger radius gives a smaller range (unit triangle, several
/// friction angles; and random polygons pushed along the inward normal).
#[test]
fn radius_shrinks_the_range() {
    for deg in [5.0f64, 10.0, 20.0, 28.0] {
        let base = unit_triangle(0.0, deg.to_radians());
        let rows = sweep::sweep(
            &base,
            sweep::SweepParameter::Radius,
            &sweep::values(0.0, 0.2, 21).unwrap(),
        )
        .unwrap();
        for w in rows.windows(2) {
            assert!(
                w[1].theta_ccw < w[0].theta_ccw && w[1].theta_cw > w[0].theta_cw,
                "{w:?}"
            );
        }
    }
    let mut rng = SplitMix64::new(99);
    let mut n = 0;
    while n < 40 {
        let Some(s) = random_setting(&mut rng, 0.0, 1.0, 0.0) else {
            continue;
        };
        let Ok(p0) = JammingProblem::new(&s) else {
            continue;
        };
        let r = 0.05 * s.polygon.diameter();
        let Ok(s1) = s.clone().with_radius(r) else {
            continue;
        };
        let Ok(p1) = JammingProblem::new(&s1) else {
            continue;
        };
        n += 1;
        let (a, b) = (p0.closed_form_bounds(), p1.closed_form_bounds());
        assert!(
            b.theta_ccw < a.theta_ccw && b.theta_cw > a.theta_cw,
            "{a:?} {b:?}"
        );
    }
}

/// §7.3.3 and Fig. 7.12: the range shrinks as F/W grows and converges to
/// the W = 0 range.
#[test]
fn force_ratio_converges_to_w0() {
    let mut settings = vec![
        unit_triangle(0.0, 20f64.to_radians()),
        unit_triangle(0.1, 20f64.to_radians()),
    ];
    let mut rng = SplitMix64::new(5);
    while settings.len() < 12 {
        if let Some(s) = random_setting(&mut rng, 0.1, 0.3, 0.2) {
            if JammingProblem::new(&s).is_ok_and(|p| p.cage.is_ok()) {
                settings.push(s);
            }
        }
    }
    for s in settings {
        let w0 = jamming_range(&s).unwrap();
        let rows = sweep::sweep(
            &s,
            sweep::SweepParameter::ForceRatio,
            &[0.5, 1.0, 2.0, 5.0, 20.0, 100.0, 1e4],
        )
        .unwrap();
        for w in rows.windows(2) {
            assert!(
                w[1].theta_ccw <= w[0].theta_ccw + 2e-6 && w[1].theta_cw >= w[0].theta_cw - 2e-6,
                "{w:?}"
            );
        }
        let last = rows.last().unwrap();
        let ics = w0.ics_range.unwrap();
        assert!(
            (last.theta_ccw - w0.theta_ccw.min(ics[1])).abs() < 2e-3,
            "{last:?} vs {w0:?}"
        );
        assert!(
            (last.theta_cw - w0.theta_cw.max(ics[0])).abs() < 2e-3,
            "{last:?} vs {w0:?}"
        );
    }
}

/// A finer n-gon tightens the error bound.
#[test]
fn n_gon_error_bound_shrinks() {
    let base = unit_triangle(0.0, 20f64.to_radians()).with_force_ratio(1.5);
    let mut last = Real::INFINITY;
    for n in [6usize, 12, 32, 128] {
        let mut s = base.clone();
        s.support.as_mut().unwrap().polygon_sides = n;
        let r = jamming_range(&s).unwrap();
        let b = r.bracket.unwrap();
        assert!(b.error_bound < last, "n {n}: {} ≥ {last}", b.error_bound);
        last = b.error_bound;
    }
    assert!(last < 1e-4);
}

#[test]
fn bad_settings_name_the_parameter() {
    let tri = ics_core::shapes::equilateral_triangle(1.0);
    let p = |e: FrictionError| e.parameter();
    assert_eq!(
        p(JammingSetting::new(&tri, [0, 1, 2], 0.0, 1.6).unwrap_err()),
        Some(Parameter::FrictionAngle)
    );
    assert_eq!(
        p(JammingSetting::new(&tri, [0, 1, 2], 0.0, -0.1).unwrap_err()),
        Some(Parameter::FrictionAngle)
    );
    assert_eq!(
        p(JammingSetting::new(&tri, [0, 1, 3], 0.0, 0.1).unwrap_err()),
        Some(Parameter::Edges)
    );
    assert_eq!(
        p(JammingSetting::new(&tri, [0, 1, 2], -0.1, 0.1).unwrap_err()),
        Some(Parameter::RobotRadius)
    );
    let s = unit_triangle(0.0, 0.2);
    assert_eq!(
        p(JammingProblem::new(&s.clone().with_direction(-1.0)).unwrap_err()),
        Some(Parameter::Direction)
    );
    assert_eq!(
        p(JammingProblem::new(&s.clone().with_force_ratio(0.0)).unwrap_err()),
        Some(Parameter::ForceRatio)
    );
    let mut moved = s.clone();
    moved.robots[0].x += 0.05;
    assert_eq!(
        p(JammingProblem::new(&moved).unwrap_err()),
        Some(Parameter::Robots)
    );
    let sq = ics_core::geometry::ConvexPolygon::regular(4, 1.0, 0.0);
    assert_eq!(
        p(JammingSetting::new(&sq, [0, 1, 2], 0.0, 0.1).unwrap_err()),
        Some(Parameter::Edges)
    );
}

/// The report serializes through the workspace's writer and validates
/// against its JSON schema.
#[test]
fn report_matches_its_schema() {
    let s = unit_triangle(0.05, 0.3).with_force_ratio(2.0);
    let r = jamming_range(&s).unwrap();
    let mut rep = report::JammingReport::new("unit", &s, r);
    rep.sweep = sweep::sweep(&s, sweep::SweepParameter::Radius, &[0.0, 0.1]).unwrap();
    rep.sweep_parameter = Some(sweep::SweepParameter::Radius);
    let v = ics_core::output::to_value(&rep).unwrap();
    let schema = serde_json::to_value(schemars::schema_for!(report::JammingReport)).unwrap();
    let validator = jsonschema::validator_for(&schema).unwrap();
    let errors: Vec<String> = validator.iter_errors(&v).map(|e| e.to_string()).collect();
    assert!(errors.is_empty(), "{errors:?}");
    assert_eq!(v["method"], "lp");
    assert!(v["bracket"]["inscribed"].is_array());
    assert_eq!(v["sweep_parameter"], "radius");
}

/// The cutting-plane LP (a subset of the n-gon's sides, growing) decides
/// exactly like the full program, and like microlp on the full program.
#[test]
fn cutting_planes_match_the_full_program() {
    use ics_friction::equilibrium::{equilibrium_exists, equilibrium_program, SupportPolygon};
    let mut rng = SplitMix64::new(8);
    let (mut yes, mut no) = (0, 0);
    let mut n = 0;
    while n < 400 {
        let Some(s) = random_setting(&mut rng, 0.1, 0.3, 0.3) else {
            continue;
        };
        let Ok(p) = JammingProblem::new(&s) else {
            continue;
        };
        let lim = limits(&p);
        let th = rng.uniform(lim[0], lim[1]);
        let Some(c) = p.configuration(th) else {
            continue;
        };
        n += 1;
        let sides = [12usize, 32, 64][(rng.next_u64() % 3) as usize];
        let sp = SupportPolygon {
            centre: c.world(&s.polygon.centroid()),
            w: 1.0,
            sides,
            apothem: 1.0,
        };
        let f = rng.uniform(0.2, 10.0);
        let d = s.polygon.diameter();
        let fast = equilibrium_exists(&c.frictional(), &[0], s.friction_angle, f, Some(&sp), d);
        let full = equilibrium_program(&c.frictional(), &[0], s.friction_angle, f, Some(&sp), d);
        assert_eq!(fast, full.is_feasible(), "θ {th}");
        let micro = full
            .solve_with(ics_core::lp::LpBackend::MicroLp)
            .point()
            .is_some();
        assert_eq!(fast, micro, "θ {th} (microlp)");
        if fast {
            yes += 1
        } else {
            no += 1
        }
    }
    assert!(yes > 50 && no > 50, "{yes} feasible, {no} infeasible");
}
