//! `ics view`: write the interactive offline viewer for results computed by
//! `ics fixture|grasp|manipulate|robots grasp|robots plan --json`.

use crate::bad_input;
use crate::out::OutDir;
use crate::viewer::{self, Options};
use clap::Args;
use std::path::PathBuf;

/// Arguments of `ics view`.
#[derive(Args, Debug)]
pub struct ViewArgs {
    /// JSON results of `ics fixture`, `ics grasp [--with-ics]`, `ics manipulate`, `ics robots grasp` or
    /// `ics robots plan` (with --json); the kind of each is detected
    #[arg(required = true, value_name = "RESULT.json")]
    pub results: Vec<PathBuf>,
    /// Output folder, written as a whole; replaced only if ics wrote it
    #[arg(long, default_value = "ics-view")]
    pub out: PathBuf,
    /// Obstacles drawn with robot plans: the --obstacles FILE given to `ics robots plan`
    #[arg(long, value_name = "FILE")]
    pub obstacles: Option<PathBuf>,
    /// Slices per ICS region V(δ*) of each grasp (2 to 400)
    #[arg(long, default_value_t = 24)]
    pub slices: usize,
    /// No progress bar
    #[arg(long)]
    pub quiet: bool,
}

pub fn run(a: ViewArgs) -> anyhow::Result<()> {
    if !(2..=400).contains(&a.slices) {
        bad_input!("--slices must be between 2 and 400 (got {})", a.slices);
    }
    let dir = OutDir::prepare(&a.out)?;
    let obstacles = match &a.obstacles {
        Some(f) => Some(ics_io::load_obstacles_file(f)?),
        None => None,
    };
    let opts = Options {
        slices: a.slices,
        obstacles,
        quiet: a.quiet,
    };
    let mut entries = Vec::with_capacity(a.results.len());
    for f in &a.results {
        let shown = f.display().to_string();
        let bytes = match std::fs::read(f) {
            Ok(b) => b,
            Err(e) => bad_input!("{shown}: cannot read: {e}"),
        };
        entries.push(viewer::prepare(&shown, &bytes, &opts)?);
    }
    for (rel, text) in viewer::files(&entries)? {
        dir.write(&rel, text)?;
    }
    let path = dir.commit()?;
    crate::outln!("wrote {}", path.join("index.html").display())?;
    Ok(())
}
