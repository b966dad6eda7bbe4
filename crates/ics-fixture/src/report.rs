//! The typed results of `ics fixture` (docs/json.md): the document, its
//! fixture entries, the shard files of `--shard I/N` and their merge.

use crate::assignment::TypeSelection;
use crate::engine::{RunOutcome, StopReason};
use crate::enumerate::{physical_heights, plate_levels, FixtureCounts};
use crate::fixture::{Fixture, Locator};
use crate::params::{FixtureParams, FixtureType};
use crate::work::{fingerprint, Shard};
use ics_core::math::{Point3, Pose3, Real};
use ics_core::report::PartReport;
use ics_core::Pruning;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use std::collections::BTreeSet;

/// Bumped whenever a change to the planner could change its output, so
/// that shards of different versions are never merged.
pub const ALGORITHM_VERSION: u32 = 2;

/// The `fixture` object: the device and the fixture types planned.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct DeviceReport {
    /// K: each plate has K × K holes.
    pub grid: usize,
    /// Hole spacing.
    pub pitch: Real,
    /// H: number of locator heights.
    pub heights: usize,
    /// Height increment of a locator.
    pub height_step: Real,
    /// Radius of a locator's spherical tip.
    pub locator_radius: Real,
    /// `"I"`, `"II"` or `"both"`.
    #[serde(rename = "type")]
    pub types: TypeSelection,
}

impl DeviceReport {
    /// The object of some parameters and types.
    pub fn new(p: &FixtureParams, types: TypeSelection) -> Self {
        DeviceReport {
            grid: p.grid,
            pitch: p.pitch,
            heights: p.heights,
            height_step: p.height_step,
            locator_radius: p.locator_radius,
            types,
        }
    }
}

/// One listed fixture (docs/json.md, "Each fixture"): a [`Fixture`] with
/// its physical realization.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct FixtureEntry {
    /// `"I"` or `"II"`.
    #[serde(rename = "type")]
    pub kind: FixtureType,
    /// Faces touched: plate-1 faces increasing, then plate-2 faces.
    pub faces: [usize; 4],
    /// Locators relative to locator 1.
    pub locators: [Locator; 4],
    /// Height indices 0..H−1 of the most open realization.
    pub physical_heights: [i64; 4],
    /// Locator sphere centres (world).
    #[schemars(with = "[[f64; 3]; 4]")]
    pub locator_centers: [Point3; 4],
    /// δ: height of the first plate-2 locator's centre above locator 1's
    /// (relative, may be negative).
    pub plate_separation: Real,
    /// The physical gap between the plates' surfaces, `z₂ − z₁ > 0`.
    pub plate_gap: Real,
    /// `[z₁, z₂]`: the plate surfaces of the most open realization.
    pub plate_levels: [Real; 2],
    /// The part's pose (part → world).
    pub pose: Pose3,
    /// Contact points on the part (world).
    #[schemars(with = "[[f64; 3]; 4]")]
    pub contacts: [Point3; 4],
    /// Equilibrium weights (sum 1).
    pub equilibrium_weights: [Real; 4],
    /// `−λ_max(K)` (eq. 3.2): positive, larger is more robust.
    pub immobility_margin: Real,
    /// The spring-model stability test of §3.3.2.
    pub stable: bool,
}

impl FixtureEntry {
    /// The entry of a fixture.
    pub fn new(f: &Fixture, p: &FixtureParams) -> Self {
        let levels = plate_levels(&f.locators, f.plate_separation, p);
        FixtureEntry {
            kind: f.kind,
            faces: f.faces,
            locators: f.locators,
            physical_heights: physical_heights(&f.locators, p),
            locator_centers: f.locator_centers,
            plate_separation: f.plate_separation,
            plate_gap: levels[1] - levels[0],
            plate_levels: levels,
            pose: f.pose,
            contacts: f.contacts,
            equilibrium_weights: f.equilibrium_weights,
            immobility_margin: f.immobility_margin,
            stable: f.stable,
        }
    }
    /// The canonical sort key: type, faces, locators, then δ.
    pub fn key(&self) -> (FixtureType, [usize; 4], [Locator; 4], i64) {
        (
            self.kind,
            self.faces,
            self.locators,
            (self.plate_separation * 1e9).round() as i64,
        )
    }
}

/// How a run went (`search` in the document).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct SearchReport {
    /// Whether the exact rules and the symmetry reduction were used.
    pub reductions: bool,
    /// The shard enumerated (`{"index": 0, "count": 1}`: everything).
    pub shard: Shard,
    /// Whether the list is complete: every unit of the shard was
    /// enumerated, or `--limit` proved the best N complete.
    pub complete: bool,
    /// Why the run stopped early: `"time_limit"`, `"cancelled"` or
    /// `"limit_proven"`; `null` when it enumerated everything.
    pub stopped: Option<StopReason>,
    /// Units of work done.
    pub units_done: u64,
    /// Units of work of the shard.
    pub units_total: u64,
    /// The estimate made before the run (candidate configurations, the
    /// symmetric images included).
    pub estimated_candidates: u64,
}

impl SearchReport {
    /// The report of a run.
    pub fn new(o: &RunOutcome, reductions: bool, shard: Shard, estimated_candidates: u64) -> Self {
        SearchReport {
            reductions,
            shard,
            complete: o.complete,
            stopped: o.stopped,
            units_done: o.units_done,
            units_total: o.units_total,
            estimated_candidates,
        }
    }
}

/// The result of `ics fixture` (thesis ch. 3).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct FixtureReport {
    /// The part as used.
    pub part: PartReport,
    /// The device.
    pub fixture: DeviceReport,
    /// The pruning mode (every mode gives the same fixtures).
    pub pruning: Pruning,
    /// `"all"` (enumeration order), `"best N by immobility margin"`
    /// (decreasing margin) or `"none"` (`--count-only`).
    pub listed: String,
    /// The fixtures (absent with `--count-only`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fixtures: Option<Vec<FixtureEntry>>,
    /// How the run went.
    pub search: SearchReport,
    /// Counts.
    pub counts: FixtureCounts,
    /// Wall-clock seconds (not reproducible).
    pub seconds: f64,
}

/// The keys of [`FixtureReport`] before `fixtures` (for streaming with
/// [`ics_core::output::JsonArrayStream`]).
#[derive(Clone, Debug, Serialize)]
pub struct FixtureHead<'a> {
    /// See [`FixtureReport::part`].
    pub part: &'a PartReport,
    /// See [`FixtureReport::fixture`].
    pub fixture: DeviceReport,
    /// See [`FixtureReport::pruning`].
    pub pruning: Pruning,
    /// See [`FixtureReport::listed`].
    pub listed: String,
}

/// The keys of [`FixtureReport`] after `fixtures`.
#[derive(Clone, Debug, Serialize)]
pub struct FixtureTail {
    /// See [`FixtureReport::search`].
    pub search: SearchReport,
    /// See [`FixtureReport::counts`].
    pub counts: FixtureCounts,
    /// See [`FixtureReport::seconds`].
    pub seconds: f64,
}

/// What a shard file records about its run's inputs.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ShardInfo {
    /// Hash of the inputs (part, device, pruning, reductions, limit,
    /// algorithm version): shards merge only with equal fingerprints.
    pub fingerprint: String,
    /// This shard.
    pub shard: Shard,
    /// The part.
    pub part: PartReport,
    /// The device.
    pub fixture: DeviceReport,
    /// The pruning mode.
    pub pruning: Pruning,
    /// Whether the reductions were used.
    pub reductions: bool,
    /// `--limit N`, if any.
    pub limit: Option<usize>,
}

impl ShardInfo {
    /// The record of a run's inputs.
    pub fn new(
        part: PartReport,
        fixture: DeviceReport,
        pruning: Pruning,
        reductions: bool,
        limit: Option<usize>,
        shard: Shard,
    ) -> Self {
        #[derive(Serialize)]
        struct Inputs<'a> {
            version: u32,
            vertices: &'a [Vec<f64>],
            faces: &'a [Vec<usize>],
            fixture: &'a DeviceReport,
            pruning: Pruning,
            reductions: bool,
            limit: Option<usize>,
        }
        let text = ics_core::output::to_line(&Inputs {
            version: ALGORITHM_VERSION,
            vertices: &part.vertices,
            faces: &part.faces,
            fixture: &fixture,
            pruning,
            reductions,
            limit,
        })
        .expect("inputs serialize");
        ShardInfo {
            fingerprint: fingerprint(text.as_bytes()),
            shard,
            part,
            fixture,
            pruning,
            reductions,
            limit,
        }
    }
}

/// The first line of a shard file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ShardHeader {
    /// The run's inputs.
    pub shard_header: ShardInfo,
}

/// What a shard file records at its end.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ShardEnd {
    /// The header's fingerprint.
    pub fingerprint: String,
    /// This shard.
    pub shard: Shard,
    /// Whether the shard enumerated all its units (or proved its best N).
    pub complete: bool,
    /// Why it stopped early.
    pub stopped: Option<StopReason>,
    /// Fixture lines written.
    pub fixtures: u64,
    /// The shard's counts.
    pub counts: FixtureCounts,
}

/// The last line of a shard file.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct ShardTrailer {
    /// The shard's end record.
    pub shard_end: ShardEnd,
}

/// Shards merged by [`merge_shards`].
#[derive(Clone, Debug, PartialEq)]
pub struct Merged {
    /// The inputs (the first shard's header, as shard 0/1).
    pub info: ShardInfo,
    /// The fixture lines, verbatim, in canonical order (with a limit: the
    /// best N by decreasing margin, ties in canonical order).
    pub lines: Vec<String>,
    /// The entries of `lines`.
    pub entries: Vec<FixtureEntry>,
    /// The summed counts.
    pub counts: FixtureCounts,
}

/// Why shards cannot be merged; each message names the file.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
#[error("{0}")]
pub struct MergeError(pub String);

/// Merge shard files (`(name, contents)`): every shard `0..N` exactly
/// once, all from the same inputs (fingerprint) and all complete. The
/// fixture lines are kept byte for byte.
pub fn merge_shards(files: &[(String, String)]) -> Result<Merged, MergeError> {
    let err = |m: String| Err(MergeError(m));
    if files.is_empty() {
        return err("no shard files given".into());
    }
    let mut info: Option<ShardInfo> = None;
    let mut seen: BTreeSet<usize> = BTreeSet::new();
    let mut rows: Vec<(FixtureEntry, String)> = Vec::new();
    let mut counts: Option<FixtureCounts> = None;
    for (name, text) in files {
        let mut lines = text.lines();
        let first = lines.next().unwrap_or("");
        let Ok(h) = serde_json::from_str::<ShardHeader>(first) else {
            return err(format!(
                "{name}: not a shard file (its first line is not a shard header; write shards with `ics fixture ... --shard I/N --jsonl FILE`)"
            ));
        };
        let h = h.shard_header;
        match &info {
            None => info = Some(h.clone()),
            Some(i) if i.fingerprint != h.fingerprint => {
                return err(format!(
                    "{name}: comes from different inputs (fingerprint {} instead of {}: another part, device, pruning or limit)",
                    h.fingerprint, i.fingerprint
                ));
            }
            Some(i) if i.shard.count != h.shard.count => {
                return err(format!(
                    "{name}: is shard {} but the first file is shard {}",
                    h.shard, i.shard
                ));
            }
            _ => {}
        }
        if !seen.insert(h.shard.index) {
            return err(format!("{name}: shard {} given twice", h.shard));
        }
        let body: Vec<&str> = lines.collect();
        let Some((last, fixtures)) = body.split_last() else {
            return err(format!("{name}: truncated (no end record)"));
        };
        let Ok(t) = serde_json::from_str::<ShardTrailer>(last) else {
            return err(format!(
                "{name}: truncated (its last line is not the end record of the shard)"
            ));
        };
        let t = t.shard_end;
        if t.fingerprint != h.fingerprint || t.shard != h.shard {
            return err(format!("{name}: its end record does not match its header"));
        }
        if !t.complete {
            return err(format!(
                "{name}: shard {} is incomplete (stopped: {:?}); rerun it without --time-limit",
                h.shard, t.stopped
            ));
        }
        if t.fixtures != fixtures.len() as u64 {
            return err(format!(
                "{name}: has {} fixture lines but its end record says {}",
                fixtures.len(),
                t.fixtures
            ));
        }
        for (k, line) in fixtures.iter().enumerate() {
            match serde_json::from_str::<FixtureEntry>(line) {
                Ok(e) => rows.push((e, line.to_string())),
                Err(e) => return err(format!("{name}: line {}: not a fixture: {e}", k + 2)),
            }
        }
        match &mut counts {
            None => counts = Some(t.counts),
            Some(c) => c.add(&t.counts),
        }
    }
    let info = info.expect("at least one file");
    let n = info.shard.count;
    let missing: Vec<usize> = (0..n).filter(|i| !seen.contains(i)).collect();
    if !missing.is_empty() {
        let list: Vec<String> = missing.iter().map(|i| format!("{i}/{n}")).collect();
        return err(format!("missing shards: {}", list.join(", ")));
    }
    rows.sort_by(|a, b| a.0.key().cmp(&b.0.key()).then(a.1.cmp(&b.1)));
    if let Some(limit) = info.limit {
        rows.sort_by(|a, b| {
            b.0.immobility_margin
                .total_cmp(&a.0.immobility_margin)
                .then(a.0.key().cmp(&b.0.key()))
        });
        rows.truncate(limit);
    }
    let mut counts = counts.expect("at least one file");
    if info.limit.is_none() {
        crate::engine::fill_mode_count(&mut counts, info.pruning, info.reductions);
    }
    let (entries, lines) = rows.into_iter().unzip();
    Ok(Merged {
        info: ShardInfo {
            shard: Shard::WHOLE,
            ..info
        },
        lines,
        entries,
        counts,
    })
}
