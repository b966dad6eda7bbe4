//! Demo section: jamming under friction (ch. 7): the critical
//! orientations, the three sweeps of §7.4 beside the thesis's descriptions,
//! and the four-robot strategy of §7.5.

use crate::report::{figure, table, Report, Section};
use ics_core::math::{Pose2, Real};
use ics_friction::cases::unit_triangle;
use ics_friction::four::{self, FourRobotSetting};
use ics_friction::report::JammingReport;
use ics_friction::sample;
use ics_friction::sweep::{self, SweepParameter, SweepRow};
use ics_friction::JammingProblem;
use std::time::Instant;

fn deg(x: Real) -> String {
    format!("{:.2}°", x.to_degrees())
}

/// Write the sweep's JSON and CSV beside its picture.
fn sweep_files(
    r: &Report,
    stem: &str,
    name: &str,
    base: &ics_friction::JammingSetting,
    p: SweepParameter,
    rows: &[SweepRow],
) -> anyhow::Result<()> {
    let mut rep = JammingReport::new(name, base, JammingProblem::new(base)?.range()?);
    rep.sweep = rows.to_vec();
    rep.sweep_parameter = Some(p);
    rep.counts.sweep_rows = rows.len();
    r.write_doc(&format!("friction/{stem}.json"), "jamming", &rep)?;
    r.write(&format!("friction/{stem}.csv"), &sweep::csv(rows))
}

pub fn section(r: &mut Report) -> anyhow::Result<()> {
    let name = "unit-triangle";
    let af = 20f64.to_radians();
    let mut html = String::from("<p>Chapter 7 asks when a push grasp of chapter 5 <em>jams</em>: with Coulomb friction (half-cone angle α_f) at the robot contacts, the polygon can stop in a three-contact equilibrium before it is immobilized. <code>ics jamming</code> computes the range [θ′, θ″] of orientations where that can happen: in closed form for point robots, by the quartic of §7.3.2 for discs, and with friction against the supporting plane by LP and bisection (§7.3.3). The sample object is the thesis's: the equilateral triangle with unit edges, robots at the edge midpoints, robot 0 pushing the bottom edge. The thesis prints no numbers for this chapter, only the figures' shapes, which the checks below reproduce.</p>\n");
    // Critical orientations.
    let s = unit_triangle(0.05, af);
    let p = JammingProblem::new(&s)?;
    let range = p.range()?;
    r.write(
        "friction/critical.svg",
        &ics_viz::friction::range_svg(&p, &range, "unit triangle, r = 0.05, α_f = 20°"),
    )?;
    r.write_doc(
        "friction/critical.json",
        "jamming",
        &JammingReport::new(name, &s, range),
    )?;
    // Brute force: sampling force directions in the cones, no LP, no closed form.
    let mut rows = Vec::new();
    let mut sampling_ok = true;
    for (label, th, expect) in [
        ("0.9 θ″", 0.9 * range.theta_ccw, true),
        ("θ″ + 0.5°", range.theta_ccw + 0.5f64.to_radians(), false),
        ("0.9 θ′", 0.9 * range.theta_cw, true),
        ("θ′ − 0.5°", range.theta_cw - 0.5f64.to_radians(), false),
    ] {
        let c = p
            .configuration(th)
            .ok_or_else(|| anyhow::anyhow!("no configuration at {th}"))?;
        let got = sample::three_contacts_w0(&c.frictional(), af, 21);
        sampling_ok &= got == Some(expect);
        rows.push(vec![
            label.to_string(),
            deg(th),
            format!("{got:?}"),
            format!("{}", p.equilibrium_at(th, None, 1.0)),
        ]);
    }
    html.push_str(&figure("friction/critical.svg", "the triangle immobilized (filled) and at θ′ (orange) and θ″ (green), each with its friction cones: at θ″ the clockwise cone edges meet in one point (Figs. 7.3–7.4); robots of radius 0.05"));
    html.push_str(&format!(
        "<p>Range {} to {} by the {} (<a href=\"friction/critical.json\">critical.json</a>). The thesis's special case (§7.3.1) holds exactly for point robots: pushing along the inward normal, θ″ = −θ′ = α_f on any polygon; for discs tan θ″ = (1 − r/Λ) tan α_f (docs/theory.md). Independent check by sampling 21³ force directions inside the three cones:</p>\n",
        deg(range.theta_cw),
        deg(range.theta_ccw),
        if range.method == ics_friction::Method::Quartic { "quartic" } else { "LP" }
    ));
    html.push_str(&table(
        &[
            "orientation",
            "θ",
            "sampling: equilibrium",
            "LP: equilibrium",
        ],
        &rows,
    ));
    // Fig. 7.10.
    let t0 = Instant::now();
    let base = unit_triangle(0.0, af);
    let d = base.direction;
    let dir_rows = sweep::sweep(
        &base,
        SweepParameter::Direction,
        &sweep::values(d - 0.5, d + 0.5, 200)?,
    )?;
    let disc = unit_triangle(0.1, af);
    let disc_rows = sweep::sweep(
        &disc,
        SweepParameter::Direction,
        &sweep::values(d - 0.5, d + 0.5, 200)?,
    )?;
    r.write(
        "friction/fig-7-10.svg",
        &ics_viz::friction::sweep_plot(
            &dir_rows,
            SweepParameter::Direction,
            "Fig. 7.10: point robots, α_f = 20°",
            Some(af),
        ),
    )?;
    r.write(
        "friction/fig-7-10-r0.1.svg",
        &ics_viz::friction::sweep_plot(
            &disc_rows,
            SweepParameter::Direction,
            "Fig. 7.10: robots of radius 0.1, α_f = 20°",
            Some(af),
        ),
    )?;
    sweep_files(
        r,
        "fig-7-10",
        name,
        &base,
        SweepParameter::Direction,
        &dir_rows,
    )?;
    sweep_files(
        r,
        "fig-7-10-r0.1",
        name,
        &disc,
        SweepParameter::Direction,
        &disc_rows,
    )?;
    let mono = |rows: &[SweepRow]| {
        rows.windows(2)
            .all(|w| w[1].theta_ccw > w[0].theta_ccw && w[1].theta_cw > w[0].theta_cw)
    };
    let balanced = dir_rows
        .iter()
        .min_by(|a, b| (a.parameter - d).abs().total_cmp(&(b.parameter - d).abs()))
        .map(|r| (r.theta_ccw + r.theta_cw).abs() < 1e-2)
        .unwrap_or(false);
    html.push_str("<h3>Fig. 7.10: the range against the direction of the trajectory</h3>\n");
    html.push_str("<blockquote>“when the direction α is π/2, the range is well balanced […]. As we decrease α, the trajectory line slants to the right side and the range of counterclockwise jamming orientations becomes smaller while the range of clockwise jamming orientations becomes larger. The opposite happens when we increase α.” (§7.4)</blockquote>\n");
    html.push_str(&figure("friction/fig-7-10.svg", "θ′ and θ″ against the push direction (π/2 = 90° is the inward normal of the bottom edge, the thesis's α = π/2): both bounds move with α, so the ccw range grows and the cw range shrinks as α increases; for point robots the width stays exactly 2α_f"));
    html.push_str(&figure(
        "friction/fig-7-10-r0.1.svg",
        "the same with robots of radius 0.1 (quartic): narrower, the same trend",
    ));
    html.push_str(&format!("<p>Both bounds increase with α on every row: {}; balanced at α = 90°: {} (data: <a href=\"friction/fig-7-10.json\">JSON</a>, <a href=\"friction/fig-7-10.csv\">CSV</a>; <a href=\"friction/fig-7-10-r0.1.json\">JSON</a>, <a href=\"friction/fig-7-10-r0.1.csv\">CSV</a> for r = 0.1).</p>\n", mono(&dir_rows) && mono(&disc_rows), balanced));
    // Fig. 7.11.
    let mut family = Vec::new();
    for a in [5.0f64, 10.0, 15.0, 20.0, 25.0] {
        let b = unit_triangle(0.0, a.to_radians());
        family.push((
            a.to_radians(),
            sweep::sweep(&b, SweepParameter::Radius, &sweep::values(0.0, 0.2, 41)?)?,
        ));
    }
    r.write(
        "friction/fig-7-11.svg",
        &ics_viz::friction::radius_family_plot(&family, "Fig. 7.11: θ″ against the robot radius"),
    )?;
    let b20 = unit_triangle(0.0, af);
    sweep_files(
        r,
        "fig-7-11-20deg",
        name,
        &b20,
        SweepParameter::Radius,
        &family[3].1,
    )?;
    let shrinks = family
        .iter()
        .all(|(_, rows)| rows.windows(2).all(|w| w[1].theta_ccw < w[0].theta_ccw));
    html.push_str("<h3>Fig. 7.11: the counter-clockwise range against the robot radius</h3>\n");
    html.push_str("<blockquote>“The trajectory line is set at α = π/2 so the range is well balanced. […] we show only the counterclockwise jamming range of orientations as we vary the radius of the robots from 0 to 0.2 unit. The range becomes smaller as the radius gets larger as explained in Section 7.3.2.” (§7.4)</blockquote>\n");
    html.push_str(&figure("friction/fig-7-11.svg", "θ″ against the robot radius at α_f = 5°, 10°, 15°, 20°, 25° (quartic of §7.3.2); on this triangle it is tan θ″ = d/(d + r) · tan α_f with d = 1/(2√3) the inradius"));
    html.push_str(&format!("<p>Every curve decreases with the radius: {shrinks} (data for α_f = 20°: <a href=\"friction/fig-7-11-20deg.json\">JSON</a>, <a href=\"friction/fig-7-11-20deg.csv\">CSV</a>).</p>\n"));
    // Fig. 7.12.
    let ratios: Vec<Real> = (0..80)
        .map(|k| 0.25 * (80f64).powf(k as Real / 79.0))
        .collect();
    let fw_rows = sweep::sweep(&base, SweepParameter::ForceRatio, &ratios)?;
    r.write(
        "friction/fig-7-12.svg",
        &ics_viz::friction::sweep_plot(
            &fw_rows,
            SweepParameter::ForceRatio,
            "Fig. 7.12: α_f = 20°, point robots, support friction at the centroid",
            Some(af),
        ),
    )?;
    sweep_files(
        r,
        "fig-7-12",
        name,
        &base,
        SweepParameter::ForceRatio,
        &fw_rows,
    )?;
    let last = fw_rows.last().expect("rows");
    let converges = (last.theta_ccw - af).abs() < 5e-3
        && fw_rows
            .windows(2)
            .all(|w| w[1].theta_ccw <= w[0].theta_ccw + 2e-6);
    html.push_str("<h3>Fig. 7.12: the range against F/W</h3>\n");
    html.push_str("<blockquote>“The half cone angle α_f is set to 20 degrees. We can see that the effect of the friction force f_f on the range of jamming orientations decreases as the ratio F/W increases. The range converges to the case of no friction f_f as F/W increases.” (§7.4)</blockquote>\n");
    html.push_str(&figure("friction/fig-7-12.svg", "θ′ and θ″ against F/W (0.25 to 20, log-spaced), by LP with the enclosing 32-gon and bisection to 1e-6 rad; it widens quickly as F/W falls (a bound that reaches the maximum ICS range is reported as saturated); the dashed lines are ±α_f, the W = 0 range"));
    html.push_str(&format!("<p>Decreasing in F/W and within 0.3° of ±α_f at F/W = 20: {converges} (data: <a href=\"friction/fig-7-12.json\">JSON</a>, <a href=\"friction/fig-7-12.csv\">CSV</a>). The three sweeps took {:.2} s together (the thesis: under one second each on a 450 MHz PC).</p>\n", t0.elapsed().as_secs_f64()));
    // §7.5.
    let fb = unit_triangle(0.0, 10f64.to_radians());
    let search = four::search(&fb, 8, 1.0)?;
    let best = search.best.map(|i| search.placements[i].clone());
    let mut rows = Vec::new();
    for c in search.placements.iter().filter(|c| {
        (c.pushers[0] * 16.0).round() as i64 % 4 == 1
            && (c.pushers[1] * 16.0).round() as i64 % 4 == 3
    }) {
        rows.push(vec![
            format!("{:.3}, {:.3}", c.pushers[0], c.pushers[1]),
            c.cage.map_or("—".into(), |g| format!("{:.4}", g.opening)),
            deg(c.max_friction_angle),
            format!("{}", c.jams.len()),
            if c.jam_free {
                "<span class=\"ok\">jam-free</span>".into()
            } else {
                "<span class=\"bad\">can jam</span>".into()
            },
        ]);
    }
    html.push_str("<h3>Four robots: jam-free pushing (§7.5)</h3>\n");
    html.push_str("<blockquote>“we have two pushing robots B1 and B2. The goal is to grasp the object by placing each robots near the end points of the grasped edge […] at any point during the translation, when three simultaneous contacts with the object are possible, the three friction cones at the contacts do not intersect.” (§7.5, only sketched there)</blockquote>\n");
    html.push_str(&format!("<p><code>ics jamming four-robots</code> places two pushers on the grasped edge on either side of the foot of the concurrency point and translates them together. For θ > 0 only B1 can touch, for θ < 0 only B2, so the three-contact configurations are those of two triples; a placement is jam-free when neither triple has an equilibrium anywhere in the orientations the cage allows (decided exactly between the roots of the vertex quartics), and the four contacts end in form closure. On the unit triangle at α_f = 10°, {} of {} placements are jam-free; the largest friction angle for which some placement is jam-free is {} (the limit where two cones contain opposite directions is 30°). A sample of the grid:</p>\n", search.jam_free.len(), search.placements.len(), deg(search.max_friction_angle)));
    html.push_str(&table(
        &[
            "pushers (fractions of the edge)",
            "cage opening",
            "jam-free up to",
            "jam intervals at 10°",
            "at 10°",
        ],
        &rows,
    ));
    let mut four_ok = false;
    if let Some(c) = &best {
        let s = FourRobotSetting::new(fb.clone(), c.pushers);
        let plan = four::plan(&s, c, Pose2::identity());
        r.write(
            "friction/four-robots.svg",
            &ics_viz::friction::four_svg(
                &fb.polygon,
                0.0,
                fb.friction_angle,
                c,
                &plan,
                "unit triangle, α_f = 10°: the chosen placement",
            ),
        )?;
        r.write_doc(
            "friction/four-robots-plan.json",
            "jamming four-robots",
            &plan,
        )?;
        // Brute force: no sampled equilibrium over the orientations of both sides.
        let tr = four::triples(&s)?;
        four_ok = (1..=60).all(|k| {
            let f = k as Real / 60.0;
            [
                (0usize, c.orientation_range[1] * f),
                (1, c.orientation_range[0] * f),
            ]
            .iter()
            .all(|&(j, th)| {
                tr[j].configuration(th).is_some_and(|conf| {
                    sample::three_contacts_w0(&conf.frictional(), fb.friction_angle, 9)
                        == Some(false)
                })
            })
        });
        html.push_str(&figure("friction/four-robots.svg", &format!("the placement with the largest cage among the jam-free ones (pushers at {:.3} and {:.3} of the edge): start positions dashed, the final form closure with its friction cones (Fig. 7.13)", c.pushers[0], c.pushers[1])));
        html.push_str(&format!("<p>Sampling 9³ force directions at 120 orientations on both sides finds no equilibrium: {four_ok} (<a href=\"friction/four-robots-plan.json\">plan</a> in the step format of <code>ics robots plan</code>, plus a <code>group</code>: both pushers move at once).</p>\n"));
    }
    let special = (JammingProblem::new(&base)?.range()?.theta_ccw - af).abs() < 1e-12;
    if !(sampling_ok && mono(&dir_rows) && shrinks && converges && special && four_ok) {
        anyhow::bail!(
            "friction demo: a check failed (sampling {sampling_ok}, direction {}, radius {shrinks}, F/W {converges}, special case {special}, four robots {four_ok})",
            mono(&dir_rows)
        );
    }
    r.add(Section {
        id: "friction".into(),
        title: "Jamming under friction and jam-free grasping with four robots (ch. 7)".into(),
        html,
    });
    Ok(())
}
