//! `ics fixture`: every four-locator immobilizing fixture of a polyhedron
//! on the two-plate modular device (thesis ch. 3).

use crate::bad_input;
use crate::json::{num, p3};
use crate::legacy::{part_json, PruningArg};
use crate::progress::Progress;
use clap::{Args, ValueEnum};
use ics_fixture::enumerate::{physical_heights, plate_levels};
use ics_fixture::{
    enumerate_fixtures, Fixture, FixtureCounts, FixtureParams, Pruning, SearchOptions,
    TypeSelection,
};
use serde_json::{json, Value};
use std::cmp::Ordering;
use std::collections::BinaryHeap;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::Instant;

/// Fixture types on the command line.
#[derive(Clone, Copy, Debug, ValueEnum)]
pub enum TypeArg {
    /// Two locators on each plate
    #[value(name = "I")]
    I,
    /// Three locators on plate 1, one on plate 2
    #[value(name = "II")]
    II,
    /// Both types
    #[value(name = "both")]
    Both,
}

impl From<TypeArg> for TypeSelection {
    fn from(t: TypeArg) -> Self {
        match t {
            TypeArg::I => TypeSelection::I,
            TypeArg::II => TypeSelection::II,
            TypeArg::Both => TypeSelection::Both,
        }
    }
}

/// Device options.
#[derive(Args, Debug, Clone)]
pub struct FixtureOpts {
    /// K: each plate has K×K holes
    #[arg(long, default_value_t = 4)]
    pub grid: usize,
    /// H: number of discrete locator heights
    #[arg(long, default_value_t = 10)]
    pub heights: usize,
    /// Hole spacing, in the part's units
    #[arg(long, default_value_t = 1.0)]
    pub pitch: f64,
    /// Height increment of a locator, in the part's units
    #[arg(long, default_value_t = 1.0)]
    pub height_step: f64,
    /// Radius of the spherical locator tips, in the part's units
    #[arg(long, default_value_t = 0.25)]
    pub locator_radius: f64,
}

impl FixtureOpts {
    /// Validated device parameters.
    pub fn params(&self) -> anyhow::Result<FixtureParams> {
        let p = FixtureParams {
            grid: self.grid,
            heights: self.heights,
            pitch: self.pitch,
            height_step: self.height_step,
            locator_radius: self.locator_radius,
            ..FixtureParams::default()
        };
        if let Err(e) = p.validate() {
            bad_input!("{e}");
        }
        Ok(p)
    }
}

/// Arguments of `ics fixture`.
#[derive(Args, Debug)]
pub struct FixtureArgs {
    /// A built-in solid (see `ics part list`) or a .off/.obj/.stl/.json file; it must be convex
    pub part: String,
    #[command(flatten)]
    pub device: FixtureOpts,
    /// Fixture type: I (2 + 2 locators), II (3 + 1) or both
    #[arg(long = "type", value_enum, default_value = "both")]
    pub kind: TypeArg,
    /// Candidate pruning: none (N), shells (S) or full (P+S); all give the same fixtures
    #[arg(long, default_value_t = PruningArg::default())]
    pub pruning: PruningArg,
    /// Print only the counts (no fixture list; nothing is kept in memory)
    #[arg(long)]
    pub count_only: bool,
    /// Keep only the N fixtures with the largest immobility margin (listed best first)
    #[arg(long, value_name = "N")]
    pub limit: Option<usize>,
    /// Print JSON (documented in docs/json.md)
    #[arg(long)]
    pub json: bool,
    /// Stream every fixture to FILE, one JSON object per line, in enumeration order
    #[arg(long, value_name = "FILE")]
    pub jsonl: Option<PathBuf>,
    /// Draw the listed fixtures (at most 100) from two viewpoints into DIR
    #[arg(long, value_name = "DIR")]
    pub svg: Option<PathBuf>,
    /// No progress bar
    #[arg(long)]
    pub quiet: bool,
}

/// The JSON of one fixture (docs/json.md).
pub fn fixture_json(f: &Fixture, p: &FixtureParams) -> Value {
    json!({
        "type": f.kind.name(),
        "faces": f.faces,
        "locators": f.locators.iter().map(|l| json!({"plate": l.plate, "cell": l.cell, "height": l.height})).collect::<Vec<_>>(),
        "physical_heights": physical_heights(&f.locators, p),
        "locator_centers": f.locator_centers.iter().map(p3).collect::<Vec<_>>(),
        "plate_separation": num(f.plate_separation),
        "plate_levels": plate_levels(&f.locators, f.plate_separation, p).map(num),
        "pose": ics_core::output::to_value(&f.pose).expect("a pose serializes"),
        "contacts": f.contacts.iter().map(p3).collect::<Vec<_>>(),
        "equilibrium_weights": f.equilibrium_weights.iter().map(|w| num(*w)).collect::<Vec<_>>(),
        "immobility_margin": num(f.immobility_margin),
        "stable": f.stable,
    })
}

/// The `fixture` (device) object.
pub fn device_json(p: &FixtureParams, t: TypeSelection) -> Value {
    json!({
        "grid": p.grid,
        "pitch": num(p.pitch),
        "heights": p.heights,
        "height_step": num(p.height_step),
        "locator_radius": num(p.locator_radius),
        "type": t.name(),
    })
}

/// The `counts` object.
pub fn counts_json(c: &FixtureCounts) -> Value {
    json!({
        "face_quadruples": c.face_quadruples,
        "candidates_none": c.candidates_none,
        "candidates_shells": c.candidates_shells,
        "candidates_full": c.candidates_full,
        "systems_solved": c.systems_solved,
        "real_poses": c.real_poses,
        "fixtures": c.fixtures,
    })
}

/// A fixture ordered by margin (then enumeration index, earlier first).
struct Ranked(f64, u64, Fixture);

impl PartialEq for Ranked {
    fn eq(&self, o: &Self) -> bool {
        self.cmp(o) == Ordering::Equal
    }
}
impl Eq for Ranked {}
impl PartialOrd for Ranked {
    fn partial_cmp(&self, o: &Self) -> Option<Ordering> {
        Some(self.cmp(o))
    }
}
impl Ord for Ranked {
    // "Greater" = worse, so the max-heap's top is the worst kept fixture.
    fn cmp(&self, o: &Self) -> Ordering {
        o.0.total_cmp(&self.0).then(self.1.cmp(&o.1))
    }
}

/// A JSON-lines file written to a temporary name and renamed on success,
/// so that a failed run leaves nothing half-written.
struct JsonLines {
    tmp: PathBuf,
    dest: PathBuf,
    out: std::io::BufWriter<std::fs::File>,
    error: Option<std::io::Error>,
}

impl JsonLines {
    fn create(dest: &Path) -> anyhow::Result<Self> {
        let name = dest
            .file_name()
            .map(|n| n.to_string_lossy().to_string())
            .unwrap_or_default();
        if name.is_empty() {
            bad_input!("--jsonl {}: not a file name", dest.display());
        }
        let tmp = dest.with_file_name(format!(".{name}.partial"));
        let file = match std::fs::File::create(&tmp) {
            Ok(f) => f,
            Err(e) => bad_input!("--jsonl {}: cannot create: {e}", dest.display()),
        };
        Ok(JsonLines {
            tmp,
            dest: dest.to_path_buf(),
            out: std::io::BufWriter::new(file),
            error: None,
        })
    }
    fn write(&mut self, v: &Value) {
        if self.error.is_none() {
            if let Err(e) = writeln!(self.out, "{v}") {
                self.error = Some(e);
            }
        }
    }
    fn finish(mut self) -> anyhow::Result<()> {
        let r = match self.error.take() {
            Some(e) => Err(e),
            None => self.out.flush(),
        };
        if let Err(e) = r.and_then(|_| std::fs::rename(&self.tmp, &self.dest)) {
            let _ = std::fs::remove_file(&self.tmp);
            anyhow::bail!("--jsonl {}: cannot write: {e}", self.dest.display());
        }
        Ok(())
    }
    fn abandon(self) {
        let _ = std::fs::remove_file(&self.tmp);
    }
}

pub fn run(a: FixtureArgs) -> anyhow::Result<()> {
    let params = a.device.params()?;
    let (name, part) = ics_io::load_polyhedron(&a.part)?;
    if part.face_count() < 4 {
        bad_input!(
            "{}: the part has {} faces; a four-locator fixture needs at least 4",
            a.part,
            part.face_count()
        );
    }
    if a.limit == Some(0) {
        bad_input!("--limit must be at least 1");
    }
    let types: TypeSelection = a.kind.into();
    let pruning: Pruning = a.pruning;
    if let Some(dir) = &a.svg {
        if let Err(e) = std::fs::create_dir_all(dir) {
            bad_input!("--svg {}: cannot create the folder: {e}", dir.display());
        }
    }
    let mut jsonl = match &a.jsonl {
        Some(path) => Some(JsonLines::create(path)?),
        None => None,
    };
    // What to keep: all (JSON without a limit), the best N, or the best 20
    // for the text table.
    let keep_all = a.json && a.limit.is_none() && !a.count_only;
    let keep = if a.count_only {
        0
    } else {
        a.limit.unwrap_or(20)
    };
    let mut all: Vec<Fixture> = Vec::new();
    let mut best: BinaryHeap<Ranked> = BinaryHeap::new();
    let mut index = 0u64;
    let bar = Progress::new(1, "fixtures", a.quiet || a.json);
    let t = Instant::now();
    let opts = SearchOptions {
        types,
        pruning,
        solve: true,
    };
    let result = enumerate_fixtures(
        &part,
        &params,
        &opts,
        &mut |f| {
            if let Some(j) = jsonl.as_mut() {
                j.write(&fixture_json(&f, &params));
            }
            if keep_all {
                all.push(f);
            } else if keep > 0 {
                let r = Ranked(f.immobility_margin, index, f);
                if best.len() < keep {
                    best.push(r);
                } else if best.peek().is_some_and(|w| r < *w) {
                    best.pop();
                    best.push(r);
                }
            }
            index += 1;
        },
        &|done, total| {
            bar.set_length(total);
            bar.set(done);
        },
    );
    bar.finish();
    let counts = match result {
        Ok(c) => c,
        Err(e) => {
            if let Some(j) = jsonl {
                j.abandon();
            }
            bad_input!("{}: {e}", a.part);
        }
    };
    if let Some(j) = jsonl {
        j.finish()?;
    }
    let secs = t.elapsed().as_secs_f64();
    let listed: Vec<Fixture> = if keep_all {
        all
    } else {
        best.into_sorted_vec().into_iter().map(|r| r.2).collect()
    };
    if let Some(dir) = &a.svg {
        for (i, f) in listed.iter().enumerate().take(100) {
            let title = format!(
                "{name}: fixture {i} (type {}, faces {:?}, δ = {:.3})",
                f.kind.name(),
                f.faces,
                f.plate_separation
            );
            std::fs::write(
                dir.join(format!("fixture-{i:04}.svg")),
                ics_viz::fixture::fixture_views(&part, f, &params, &title),
            )
            .map_err(|e| anyhow::anyhow!("--svg {}: cannot write: {e}", dir.display()))?;
        }
    }
    if a.json {
        let mut v = json!({
            "part": part_json(&name, &part),
            "fixture": device_json(&params, types),
            "pruning": pruning.name(),
            "counts": counts_json(&counts),
            "seconds": num(secs),
        });
        if !a.count_only {
            v["listed"] = match a.limit {
                Some(n) => json!(format!("best {n} by immobility margin")),
                None => json!("all"),
            };
            v["fixtures"] = Value::Array(listed.iter().map(|f| fixture_json(f, &params)).collect());
        }
        crate::json::print(&v);
        return Ok(());
    }
    let c = counts;
    println!(
        "{name}: {} immobilizing fixtures on two {}x{} plates with {} heights, type {} ({} pruning, {:.2} s)",
        c.fixtures,
        params.grid,
        params.grid,
        params.heights,
        types.name(),
        pruning.name(),
        secs
    );
    println!(
        "  face quadruples {}; candidates N {}, S {}, P+S {}; systems solved {}; real poses {}",
        c.face_quadruples,
        c.candidates_none,
        c.candidates_shells,
        c.candidates_full,
        c.systems_solved,
        c.real_poses
    );
    if c.face_quadruples == 0 {
        println!("  no four faces of this part are in essential equilibrium (their normals must positively span R³ with no three coplanar), so no four-locator fixture exists");
    }
    if !listed.is_empty() {
        println!(
            "  best {} by immobility margin:\n  #   type  faces         locators (plate:[col,row]@height)                      delta    margin",
            listed.len()
        );
        for (i, f) in listed.iter().enumerate() {
            let locs: Vec<String> = f
                .locators
                .iter()
                .map(|l| format!("{}:[{},{}]@{}", l.plate, l.cell[0], l.cell[1], l.height))
                .collect();
            println!(
                "{i:>4}  {:<4}  {:<12}  {:<52}  {:>7.4}  {:>7.4}",
                f.kind.name(),
                format!("{:?}", f.faces),
                locs.join(" "),
                f.plate_separation,
                f.immobility_margin
            );
        }
    }
    if let Some(p) = &a.jsonl {
        println!("wrote {} fixtures to {}", c.fixtures, p.display());
    }
    if let Some(dir) = &a.svg {
        println!(
            "wrote {} fixture pictures to {}",
            listed.len().min(100),
            dir.display()
        );
    }
    Ok(())
}
