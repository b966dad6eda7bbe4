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

mod extra;
mod inputs;
mod kind;

pub use extra::{CaptureOut, IcsSlices};
pub use kind::Kind;

use crate::error::InputError;
use inputs::{FixtureResultIn, GraspResultIn, ManipulateResultIn, RobotGraspIn, RobotPlanIn};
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
    /// Obstacles (vertex lists) drawn with robot plans, which do not list them.
    pub obstacles: Option<Vec<Vec<[f64; 2]>>>,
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
    /// Obstacles of a robot plan.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub obstacles: Option<Vec<Vec<[f64; 2]>>>,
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
/// needs for it. Every problem is an input error naming `source`.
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
    match kind {
        Kind::Fixture => {
            let r: FixtureResultIn = typed(source, &result, kind)?;
            extra::polyhedron(&r.part).map_err(|e| bad(source, e))?;
            if r.fixtures.is_none() {
                return Err(bad(source, "a --count-only fixture result lists no fixture to show; run ics fixture without --count-only (with --limit N for big runs)"));
            }
        }
        Kind::Grasp => {
            let r: GraspResultIn = typed(source, &result, kind)?;
            extra.ics = Some(
                extra::grasp_result_slices(&r, opts.slices.max(2), opts.quiet)
                    .map_err(|e| bad(source, e))?,
            );
        }
        Kind::Manipulate => {
            let r: ManipulateResultIn = typed(source, &result, kind)?;
            extra::polyhedron(&r.part).map_err(|e| bad(source, e))?;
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
            let r: RobotPlanIn = typed(source, &result, kind)?;
            check_steps(source, r.steps.iter())?;
            extra.capture_triangles =
                Some(extra::plan_capture_triangles(&r).map_err(|e| bad(source, e))?);
            extra.obstacles = plan_obstacles(source, &r, opts)?;
        }
        Kind::RobotsGrasp => {
            let r: RobotGraspIn = typed(source, &result, kind)?;
            check_steps(source, std::iter::once(&r.execution.push))?;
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
    r: &RobotPlanIn,
    opts: &Options,
) -> anyhow::Result<Option<Vec<Vec<[f64; 2]>>>> {
    let avoided = r.counts.as_ref().and_then(|c| c.obstacles).unwrap_or(0);
    match &opts.obstacles {
        _ if avoided == 0 => Ok(None),
        Some(o) if o.len() == avoided => Ok(Some(o.clone())),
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

fn check_steps<'a>(
    source: &str,
    steps: impl Iterator<Item = &'a inputs::RobotStepIn>,
) -> anyhow::Result<()> {
    for (k, s) in steps.enumerate() {
        if s.robot > 2 {
            return Err(bad(
                source,
                format!(
                    "steps[{k}]: robot {} (there are three robots, 0 to 2)",
                    s.robot
                ),
            ));
        }
        match s.motion.as_str() {
            "line" => {}
            "arc" if s.center.is_some() && s.angle.is_some() => {}
            "arc" => {
                return Err(bad(
                    source,
                    format!("steps[{k}]: an arc needs \"center\" and \"angle\""),
                ))
            }
            m => {
                return Err(bad(
                    source,
                    format!("steps[{k}]: motion \"{m}\" is neither \"line\" nor \"arc\""),
                ))
            }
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
                "not a valid `ics grasp --json` result: part: missing field `vertices`",
            ),
            (
                br#"{"part": {"vertices": [], "faces": []}, "gripper": {"grid": 5, "pitch": 1, "heights": 10, "height_step": 1, "pin_radius": null}, "grasps": []}"#,
                "gripper.pin_radius: invalid type: null, expected f64",
            ),
        ] {
            let e = prepare("in.json", bytes, &o).unwrap_err();
            let s = format!("{e:#}");
            assert!(s.starts_with("in.json: ") && s.contains(want), "{s}");
            assert!(e.chain().any(|c| c.is::<InputError>()));
        }
    }
}
