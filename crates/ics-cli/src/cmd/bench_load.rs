//! `ics bench load`: loading real-size meshes (issue 9). A CAD export of a
//! convex part has 10⁴–10⁶ triangles, most of them coplanar pieces of a few
//! true faces; this bench writes such meshes (a 120 × 80 × 46 block with
//! every face finely triangulated) and times `ics_io::load_part` on them.

use crate::outln;
use clap::Args;
use std::time::Instant;

/// Arguments of `ics bench load`.
#[derive(Args, Debug)]
pub struct LoadBench {
    /// Triangles of the largest mesh (about; the faces are n×n grids)
    #[arg(long, default_value_t = 1_000_000)]
    pub triangles: usize,
    /// Repetitions per measurement (the median is reported)
    #[arg(long, default_value_t = 3)]
    pub repeat: usize,
    #[command(flatten)]
    pub quiet: crate::opts::QuietOpt,
}

fn median(mut v: Vec<f64>) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

fn obj_text(v: &[ics_core::math::Point3], f: &[[usize; 3]]) -> String {
    use std::fmt::Write;
    let mut s = String::with_capacity(40 * v.len() + 20 * f.len());
    for p in v {
        let _ = writeln!(s, "v {} {} {}", p.x, p.y, p.z);
    }
    for t in f {
        let _ = writeln!(s, "f {} {} {}", t[0] + 1, t[1] + 1, t[2] + 1);
    }
    s
}

pub fn run(a: LoadBench) -> anyhow::Result<()> {
    if a.repeat == 0 {
        crate::bad_input!("--repeat must be at least 1");
    }
    if !(12..=20_000_000).contains(&a.triangles) {
        crate::bad_input!(
            "--triangles must be between 12 and 20000000, got {}",
            a.triangles
        );
    }
    let dir = std::env::temp_dir().join(format!("ics-bench-load-{}", std::process::id()));
    std::fs::create_dir_all(&dir)?;
    let result = table(&a, &dir);
    let _ = std::fs::remove_dir_all(&dir);
    result
}

fn table(a: &LoadBench, dir: &std::path::Path) -> anyhow::Result<()> {
    let n_big = ((a.triangles as f64 / 12.0).sqrt().round() as usize).max(1);
    let n_small = (n_big / 4).max(1);
    outln!(
        "ics bench load: a 120 x 80 x 46 block, every face an n x n grid of triangle pairs; median of {} loads; loading is single-threaded, so its CPU time is what an idle machine takes (the wall time grows with other load on a shared machine)",
        a.repeat
    )?;
    outln!()?;
    outln!("| format | triangles | file size (MB) | load, wall (s) | load, CPU (s) | faces after merging | vertices |")?;
    outln!("|---|---|---|---|---|---|---|")?;
    let mut times = Vec::new();
    // Progress in triangles loaded (writing a mesh counts as one load).
    let sizes = [n_small, n_big];
    let work: u64 = sizes
        .iter()
        .map(|&n| 12 * (n * n) as u64 * (2 * a.repeat as u64 + 1))
        .sum();
    let bar = crate::progress::Progress::new(work, "bench load (triangles)", a.quiet.quiet);
    let mut done = 0u64;
    for n in sizes {
        let (v, f) = ics_io::synth::tessellated_box(120.0, 80.0, 46.0, n);
        let stl = dir.join(format!("block-{n}.stl"));
        std::fs::write(&stl, ics_io::synth::binary_stl(&v, &f))?;
        let obj = dir.join(format!("block-{n}.obj"));
        std::fs::write(&obj, obj_text(&v, &f))?;
        done += f.len() as u64;
        bar.set(done);
        for (fmt, path) in [("binary STL", &stl), ("OBJ", &obj)] {
            let mut t = Vec::new();
            let mut cpu = Vec::new();
            let mut last = None;
            for _ in 0..a.repeat {
                let s = Instant::now();
                let c = cpu_time::ThreadTime::now();
                let p = ics_io::load_part(path.to_str().expect("a UTF-8 temp path"))?;
                cpu.push(c.elapsed().as_secs_f64());
                t.push(s.elapsed().as_secs_f64());
                last = Some(p);
                done += f.len() as u64;
                bar.set(done);
            }
            let part = last.expect("at least one load");
            let solid = part.as_polyhedron().expect("a block is a polyhedron");
            let wall = median(t);
            let secs = median(cpu);
            outln!(
                "| {fmt} | {} | {:.1} | {:.3} | {:.3} | {} | {} |",
                f.len(),
                std::fs::metadata(path)?.len() as f64 / 1e6,
                wall,
                secs,
                solid.face_count(),
                solid.vertices().len()
            )?;
            times.push((fmt, f.len(), secs));
        }
    }
    bar.finish();
    outln!()?;
    let big_stl = times[2];
    let small_stl = times[0];
    let growth = big_stl.2 / small_stl.2.max(1e-9);
    let size_ratio = big_stl.1 as f64 / small_stl.1 as f64;
    outln!(
        "target: {} triangles (binary STL) in {:.2} s of CPU (< 5 s: {}); {:.0}x the triangles took {:.1}x the time (linear would be {:.0}x)",
        big_stl.1,
        big_stl.2,
        if big_stl.2 < 5.0 { "met" } else { "NOT met" },
        size_ratio,
        growth,
        size_ratio
    )?;
    Ok(())
}
