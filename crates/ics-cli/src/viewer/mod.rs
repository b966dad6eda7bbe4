//! The offline report viewer shared by `ics view` and `ics demo`: the page
//! (built from viewer/ and embedded in the binary, so that `cargo build`
//! alone can write it), the checks of the results it shows, what it needs
//! computed beyond them, and its data files.
//!
//! A viewer folder holds `index.html`, `ics-viewer.js` (one classic script:
//! the page and three.js, since browsers block module imports and `fetch`
//! from `file://`), `ics-viewer.css` and `data/NNN.js`, one per result, each
//! `(window.ICS_DATA = window.ICS_DATA || []).push({kind, source, result,
//! extra})`.

mod ch6;
mod extra;
mod inputs;
mod jamming;
mod kind;

pub use ch6::{FollowOut, MicadOut};
pub use extra::{CaptureOut, IcsSlices};
pub use jamming::JammingOut;
pub use kind::Kind;

use crate::error::InputError;
use ics_core::geometry::ConvexPolygon;
use ics_friction::report::JammingReport;
use ics_gripper::GraspReport;
use ics_robots::report::{
    GraspReport as RobotGraspReport, MicadReport, NavigationReport, PlanReport,
};
use ics_robots::Step;
use inputs::{FixtureResultIn, ManipulateResultIn};
use serde::{Deserialize, Serialize};
use serde_json::Value;

/// The bundled page script (viewer/dist, rebuilt and compared by CI).
pub const JS: &str = include_str!("../../../../viewer/dist/ics-viewer.js");
/// The page's stylesheet.
pub const CSS: &str = include_str!("../../../../viewer/dist/ics-viewer.css");
/// The page, with a placeholder for the data scripts.
pub const HTML: &str = include_str!("../../../../viewer/dist/index.html");

const PLACEHOLDER: &str = "<!-- ICS_DATA_SCRIPTS -->";

/// How `prepare` works.
#[derive(Debug, Clone)]
pub struct Options {
    /// Slices per ICS region (at least 2).
    pub slices: usize,
    /// Obstacles drawn with robot plans and navigations, which do not list
    /// them.
    pub obstacles: Option<Vec<ConvexPolygon>>,
    /// No progress bar.
    pub quiet: bool,
}

impl Default for Options {
    fn default() -> Self {
        Options {
            slices: 24,
            obstacles: None,
            quiet: true,
        }
    }
}

/// What `ics view` adds to a result for the page.
#[derive(Serialize, Debug, Default)]
pub struct Extra {
    /// ICS slices of each grasp (`null` where the library finds no ICS).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ics: Option<Vec<Option<IcsSlices>>>,
    /// Capture triangles of a robot plan's robots (polygon frame).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub capture_triangles: Option<Vec<CaptureOut>>,
    /// Obstacles of a robot plan or navigation (vertex lists).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub obstacles: Option<Vec<Vec<[f64; 2]>>>,
    /// The groups of a path-following plan.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub follow: Option<FollowOut>,
    /// The MICaD triples of `ics robots micad`.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub micads: Option<Vec<MicadOut>>,
    /// The configurations of a jamming result.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub jamming: Option<JammingOut>,
}

/// One result ready for the page.
#[derive(Serialize, Debug)]
pub struct Entry {
    /// The `command` of the result.
    pub kind: &'static str,
    /// Where it came from (shown in the page).
    pub source: String,
    /// The result, unchanged.
    pub result: Value,
    /// What was computed for it.
    pub extra: Extra,
}

fn bad(source: &str, msg: impl std::fmt::Display) -> anyhow::Error {
    anyhow::Error::new(InputError(format!("{source}: {msg}")))
}

fn typed<'a, T: Deserialize<'a>>(source: &str, v: &'a Value, kind: Kind) -> anyhow::Result<T> {
    // The error names the field that is missing or wrong (e.g. `grasps[3].pose`).
    serde_path_to_error::deserialize(v).map_err(|e| {
        let at = e.path().to_string();
        let at = if at == "." {
            String::new()
        } else {
            format!("{at}: ")
        };
        bad(
            source,
            format!(
                "not a valid `ics {} --json` result: {at}{}",
                kind.command(),
                e.inner()
            ),
        )
    })
}

/// Check one result (the bytes of `source`) and compute what the page
/// needs for it. Every problem is an input error naming `source`. Each
/// kind is read through its library's report type (fixtures and
/// manipulation plans through `inputs`, until those are typed).
pub fn prepare(source: &str, bytes: &[u8], opts: &Options) -> anyhow::Result<Entry> {
    let result: Value = serde_json::from_slice(bytes).map_err(|e| {
        bad(
            source,
            format!(
                "invalid JSON (line {}, column {}): {e}",
                e.line(),
                e.column()
            ),
        )
    })?;
    let kind = Kind::detect(&result).map_err(|e| bad(source, e))?;
    let mut extra = Extra::default();
    let err = |e: String| bad(source, e);
    match kind {
        Kind::Fixture => {
            let r: FixtureResultIn = typed(source, &result, kind)?;
            extra::polyhedron(&r.part).map_err(err)?;
            if r.fixtures.is_none() {
                return Err(bad(source, "a --count-only fixture result lists no fixture to show; run ics fixture without --count-only (with --limit N for big runs)"));
            }
        }
        Kind::Grasp => {
            let r: GraspReport = typed(source, &result, kind)?;
            if r.grasps.is_none() {
                return Err(bad(
                    source,
                    "a --count-only grasp result lists no grasp to show; run ics grasp without --count-only",
                ));
            }
            extra.ics =
                Some(extra::grasp_result_slices(&r, opts.slices.max(2), opts.quiet).map_err(err)?);
        }
        Kind::Manipulate => {
            let r: ManipulateResultIn = typed(source, &result, kind)?;
            extra::polyhedron(&r.part).map_err(err)?;
            match &r.steps {
                Some(p) if !p.is_empty() => {}
                _ => {
                    return Err(bad(
                        source,
                        "the result has no plan (the goal was unreachable): nothing to animate",
                    ))
                }
            }
        }
        Kind::RobotsPlan => {
            let r: PlanReport = typed(source, &result, kind)?;
            check_steps(source, "steps", r.steps.iter())?;
            extra.capture_triangles = Some(extra::plan_capture_triangles(&r).map_err(err)?);
            extra.obstacles = plan_obstacles(source, r.counts.obstacles, opts)?;
        }
        Kind::RobotsGrasp => {
            let r: RobotGraspReport = typed(source, &result, kind)?;
            extra::polygon(&r.part).map_err(err)?;
            check_steps(source, "execution.push", std::iter::once(&r.execution.push))?;
        }
        Kind::RobotsMicad => {
            let r: MicadReport = typed(source, &result, kind)?;
            extra.micads = Some(ch6::micad_triples(&r).map_err(err)?);
        }
        Kind::RobotsFollow | Kind::RobotsNavigate => {
            let r: NavigationReport = typed(source, &result, kind)?;
            check_steps(source, "steps", r.steps.iter())?;
            extra.obstacles = plan_obstacles(source, r.counts.obstacles, opts)?;
            let given = extra
                .obstacles
                .is_some()
                .then_some(opts.obstacles.as_deref())
                .flatten();
            extra.follow = Some(ch6::follow_groups(&r, given, opts.quiet).map_err(err)?);
        }
        Kind::Jamming => {
            let r: JammingReport = typed(source, &result, kind)?;
            extra.jamming = Some(jamming::jamming_contacts(&r).map_err(err)?);
        }
    }
    Ok(Entry {
        kind: kind.command(),
        source: source.to_string(),
        result,
        extra,
    })
}

/// The obstacles drawn with a plan: those given, when the plan avoided
/// that many (a plan without obstacles gets none).
fn plan_obstacles(
    source: &str,
    avoided: usize,
    opts: &Options,
) -> anyhow::Result<Option<Vec<Vec<[f64; 2]>>>> {
    match &opts.obstacles {
        _ if avoided == 0 => Ok(None),
        Some(o) if o.len() == avoided => Ok(Some(
            o.iter()
                .map(|p| p.vertices().iter().map(|v| [v.x, v.y]).collect())
                .collect(),
        )),
        Some(o) => Err(bad(
            source,
            format!(
                "the plan avoided {avoided} obstacles but --obstacles gives {}",
                o.len()
            ),
        )),
        None => {
            if !opts.quiet {
                eprintln!("note: {source}: the plan avoided {avoided} obstacles; pass --obstacles FILE to draw them");
            }
            Ok(None)
        }
    }
}

/// The robot of every step is one of the three (the motion's shape is
/// checked by its type).
fn check_steps<'a>(
    source: &str,
    what: &str,
    steps: impl Iterator<Item = &'a Step>,
) -> anyhow::Result<()> {
    for (k, s) in steps.enumerate() {
        if s.robot > 2 {
            let at = if what == "steps" {
                format!("steps[{k}]")
            } else {
                what.to_string()
            };
            return Err(bad(
                source,
                format!("{at}: robot {} (there are three robots, 0 to 2)", s.robot),
            ));
        }
    }
    Ok(())
}

/// The files of a viewer folder for these results (relative path, text).
pub fn files(entries: &[Entry]) -> anyhow::Result<Vec<(String, String)>> {
    let mut out = Vec::with_capacity(entries.len() + 3);
    let mut scripts = String::new();
    for (k, e) in entries.iter().enumerate() {
        let rel = format!("data/{k:03}.js");
        // Every number rounded to 12 significant digits, as in the results.
        let json = ics_core::output::to_line(e)?;
        out.push((
            rel.clone(),
            format!("(window.ICS_DATA = window.ICS_DATA || []).push({json});\n"),
        ));
        scripts.push_str(&format!("<script src=\"{rel}\"></script>\n"));
    }
    let html = HTML.replacen(PLACEHOLDER, scripts.trim_end(), 1);
    out.push(("index.html".into(), html));
    out.push(("ics-viewer.js".into(), JS.to_string()));
    out.push(("ics-viewer.css".into(), CSS.to_string()));
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn page_has_the_placeholder_and_loads_the_bundle() {
        assert!(HTML.contains(PLACEHOLDER));
        assert!(HTML.contains("<script src=\"ics-viewer.js\"></script>"));
        assert!(
            !HTML.contains("type=\"module\""),
            "module scripts do not load from file://"
        );
        assert!(JS.len() > 100_000, "the bundle holds three.js");
        assert!(!JS.contains("import("), "no dynamic imports in the bundle");
    }

    #[test]
    fn bad_inputs_name_the_source() {
        let o = Options::default();
        for (bytes, want) in [
            (&b"{not json"[..], "invalid JSON"),
            (b"{\"name\": \"x\"}", "not a result the viewer knows"),
            (
                b"{\"part\": {}, \"gripper\": {}, \"grasps\": [{}]}",
                "no \"command\" field",
            ),
            (
                b"{\"command\": \"grasp\", \"part\": {\"name\": \"t\", \"kind\": \"polyhedron\"}, \"gripper\": {}, \"grasps\": [{}]}",
                "not a valid `ics grasp --json` result: part: missing field `vertices`",
            ),
            (
                br#"{"command": "robots plan", "part": {"name": "t", "kind": "polygon", "vertices": [], "faces": [], "normals": []}, "robots": {"robot_radius": null}}"#,
                "robots.robot_radius: invalid type: null, expected f64",
            ),
            (
                br#"{"command": "jamming four-robots"}"#,
                "the viewer does not show \"jamming four-robots\" results",
            ),
        ] {
            let e = prepare("in.json", bytes, &o).unwrap_err();
            let s = format!("{e:#}");
            assert!(s.starts_with("in.json: ") && s.contains(want), "{s}");
            assert!(e.chain().any(|c| c.is::<InputError>()));
        }
    }
}
