//! `ics demo`: run every capability on the built-in parts and write a
//! report folder (index.html plus JSON and SVG files).

mod core;
mod fixture;
mod friction;
mod gripper;
mod manipulate;
mod mobility;
mod parts;
mod robots;
mod robots_ch6;
mod simulate;
mod viewer;

use crate::progress::Progress;
use crate::report::Report;
use clap::Args;
use std::path::PathBuf;

/// Arguments of `ics demo`.
#[derive(Args, Debug)]
pub struct DemoArgs {
    /// Output folder (replaced only if an earlier report wrote it)
    #[arg(long, default_value = "ics-report")]
    pub out: PathBuf,
    /// Do not print progress
    #[arg(long)]
    pub quiet: bool,
}

pub fn run(a: DemoArgs) -> anyhow::Result<()> {
    let mut report = Report::new(&a.out)?;
    type SectionFn = fn(&mut Report) -> anyhow::Result<()>;
    let sections: [(&str, SectionFn); 11] = [
        ("parts", parts::section),
        ("mobility theory", mobility::section),
        ("scan conversion and solvers", core::section),
        ("modular fixtures", fixture::section),
        ("gripper grasps", gripper::section),
        ("in-hand manipulation", manipulate::section),
        ("three disc robots", robots::section),
        ("friction", friction::section),
        ("capture discs and navigation", robots_ch6::section),
        ("physics checks", simulate::section),
        ("viewer", viewer::section),
    ];
    let bar = Progress::new(sections.len() as u64, "demo", a.quiet);
    for (k, (name, f)) in sections.into_iter().enumerate() {
        bar.set_label(&format!("demo: {name}"));
        bar.set(k as u64);
        f(&mut report)?;
    }
    bar.finish();
    let path = report.finish()?;
    println!("wrote {}", path.join("index.html").display());
    Ok(())
}
