//! `ics bench jamming`: timings of the jamming computations (thesis ch. 7)
//! against the targets of issue 16, as ratios within one run.

use crate::outln;
use crate::progress::Progress;
use clap::Args;
use ics_core::math::Real;
use ics_friction::cases::unit_triangle;
use ics_friction::four::{self, FourRobotSetting};
use ics_friction::sweep::{sweep, values, SweepParameter};
use ics_friction::{jamming_range, JammingProblem};
use std::hint::black_box;
use std::time::Instant;

/// Arguments of `ics bench jamming`.
#[derive(Args, Debug)]
pub struct JammingBench {
    /// Repetitions per measurement (the median is reported)
    #[arg(long, default_value_t = 7)]
    pub repeat: usize,
    #[command(flatten)]
    pub quiet: crate::opts::QuietOpt,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

/// Median seconds per call of `f`, each sample timing `inner` calls.
fn time(repeat: usize, inner: usize, mut f: impl FnMut()) -> f64 {
    let mut t = Vec::new();
    for _ in 0..repeat.max(1) {
        let s = Instant::now();
        for _ in 0..inner {
            f();
        }
        t.push(s.elapsed().as_secs_f64() / inner as f64);
    }
    median(t)
}

fn verdict(ok: bool) -> &'static str {
    if ok {
        "met"
    } else {
        "NOT met"
    }
}

/// Run the benchmark and print the table.
pub fn jamming(a: JammingBench) -> anyhow::Result<()> {
    let r = a.repeat;
    let bar = Progress::new(9, "bench jamming", a.quiet.quiet);
    let mut done = 0;
    let mut tick = || {
        done += 1;
        bar.set(done);
    };
    let af = 20f64.to_radians();
    outln!(
        "ics bench jamming: unit equilateral triangle, robots at the edge midpoints, α_f = 20°, median of {r} runs"
    )?;
    outln!()?;
    outln!("| computation | time | target | |")?;
    outln!("|---|---|---|---|")?;
    let closed = JammingProblem::new(&unit_triangle(0.0, af))?;
    let t_closed = time(r, 20_000, || {
        black_box(closed.range().expect("range"));
    });
    outln!(
        "| range, closed form (r = 0), prepared setting | {:.2} µs | < 10 µs | {} |",
        t_closed * 1e6,
        verdict(t_closed < 10e-6)
    )?;
    tick();
    let quartic = JammingProblem::new(&unit_triangle(0.1, af))?;
    let t_quartic = time(r, 20_000, || {
        black_box(quartic.range().expect("range"));
    });
    outln!(
        "| range, quartic (r = 0.1), prepared setting | {:.2} µs | < 10 µs | {} |",
        t_quartic * 1e6,
        verdict(t_quartic < 10e-6)
    )?;
    tick();
    let s0 = unit_triangle(0.0, af);
    let t_full = time(r, 2_000, || {
        black_box(jamming_range(&s0).expect("range"));
    });
    outln!(
        "| range, closed form, from the setting (grasp check + ch. 5 cage) | {:.2} µs | | |",
        t_full * 1e6
    )?;
    tick();
    let lp = JammingProblem::new(&unit_triangle(0.0, af).with_force_ratio(2.0))?;
    let mut solves = 0;
    let t_lp = time(r, 50, || {
        let x = lp.range().expect("range");
        solves = x.bracket.map_or(0, |b| b.lp_solves);
    });
    outln!(
        "| range, LP + bisection to 1e-6 rad (F/W = 2, 32-gon, with the inscribed bound: {solves} LPs) | {:.3} ms | < 5 ms | {} |",
        t_lp * 1e3,
        verdict(t_lp < 5e-3)
    )?;
    tick();
    let base = unit_triangle(0.0, af);
    let d = base.direction;
    let sweeps: [(&str, SweepParameter, Vec<Real>); 3] = [
        (
            "sweep of 200 directions (Fig. 7.10)",
            SweepParameter::Direction,
            values(d - 0.5, d + 0.5, 200)?,
        ),
        (
            "sweep of 200 radii 0–0.2 (Fig. 7.11)",
            SweepParameter::Radius,
            values(0.0, 0.2, 200)?,
        ),
        (
            "sweep of 200 force ratios 0.25–20 (Fig. 7.12)",
            SweepParameter::ForceRatio,
            values(0.25, 20.0, 200)?,
        ),
    ];
    let mut worst: f64 = 0.0;
    for (label, p, v) in &sweeps {
        let t = time(r.min(3), 1, || {
            black_box(sweep(&base, *p, v).expect("sweep"));
        });
        worst = worst.max(t);
        tick();
        outln!(
            "| {label} | {:.1} ms | < 1 s | {} |",
            t * 1e3,
            verdict(t < 1.0)
        )?;
    }
    let fs = FourRobotSetting::new(unit_triangle(0.0, 10f64.to_radians()), [0.2, 0.8]);
    let t_check = time(r, 5, || {
        black_box(four::check(&fs).expect("check"));
    });
    outln!(
        "| four-robot check of one placement (with its largest friction angle) | {:.2} ms | | |",
        t_check * 1e3
    )?;
    tick();
    let t_search = time(r.min(3), 1, || {
        black_box(four::search(&fs.base, 8, 1.0).expect("search"));
    });
    outln!(
        "| four-robot search, 8 × 8 placements | {:.1} ms | | |",
        t_search * 1e3
    )?;
    bar.finish();
    outln!()?;
    outln!("thesis (§7.4): every example under one second on a 450 MHz PC.")?;
    outln!(
        "LP + bisection / closed form: {:.0}×; slowest sweep {:.1} ms.",
        t_lp / t_closed,
        worst * 1e3
    )?;
    Ok(())
}
