//! Golden cases stored as data under `data/cases/<chapter>/`.
//!
//! Each case file names an `ics` command (`args`), says where its values
//! come from (`"source": "thesis"` for a value printed in the thesis,
//! `"snapshot"` for a value of this implementation confirmed by an
//! independent check), and lists the values the command's JSON must hold as
//! dotted paths (`"counts.fixtures"`, `"robots.0.1"`: array indices are
//! numbers). The same files are run through the CLI (`crates/ics-cli/tests/
//! golden.rs`) and through the libraries directly (each device crate's
//! `tests/golden.rs`), so a value is pinned at both levels.
//!
//! Thesis ch. 3–7 (the golden values of each chapter's experiments).
//!
//! ```
//! use ics_core::golden::{CaseSource, GoldenCase};
//! let case = GoldenCase::parse(
//!     "x.json",
//!     r#"{"description": "d", "source": "thesis", "args": ["robots", "grasp", "triangle",
//!         "--robot-radius", "31"], "tolerance": 1e-6, "expect": {"delta_star": 42.8, "a.1": 2}}"#,
//! )
//! .unwrap();
//! assert_eq!(case.source, CaseSource::Thesis);
//! assert_eq!(case.flag("--robot-radius"), Some("31"));
//! assert_eq!(case.positional(2), Some("triangle"));
//! let out = serde_json::json!({"delta_star": 42.80000001, "a": [1, 2]});
//! assert_eq!(case.check(&out), Ok(2));
//! let bad = serde_json::json!({"delta_star": 40.0, "a": [1, 2]});
//! assert!(case.check(&bad).is_err());
//! ```

use crate::math::Real;
use serde_json::Value;
use std::path::{Path, PathBuf};

/// Where a golden value comes from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum CaseSource {
    /// A number printed in the thesis (or a property it states).
    Thesis,
    /// A value of this implementation, confirmed by an independent check
    /// named in the case's description.
    Snapshot,
}

/// A golden case file that cannot be read or does not hold its fields.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum CaseError {
    /// The file cannot be read.
    #[error("{file}: cannot read: {reason}")]
    Read {
        /// The case file.
        file: String,
        /// The operating system's message.
        reason: String,
    },
    /// The file is not a valid case.
    #[error("{file}: {reason}")]
    Invalid {
        /// The case file.
        file: String,
        /// What is wrong.
        reason: String,
    },
}

/// One golden case (see the module documentation for the file format).
#[derive(Debug, Clone)]
pub struct GoldenCase {
    /// The file it was read from.
    pub file: PathBuf,
    /// What the case is and how its values are confirmed.
    pub description: String,
    /// Thesis value or snapshot.
    pub source: CaseSource,
    /// The `ics` arguments, command words first.
    pub args: Vec<String>,
    /// Relative tolerance of numeric values (`|got − want| ≤ tol·max(1, |want|)`).
    pub tolerance: Real,
    /// Expected values by dotted path, numbers and strings.
    pub expect: Vec<(String, Value)>,
}

impl GoldenCase {
    /// Parses a case from its text; `file` names it in errors.
    pub fn parse(file: impl AsRef<Path>, text: &str) -> Result<GoldenCase, CaseError> {
        let file = file.as_ref().to_path_buf();
        let bad = |reason: String| CaseError::Invalid {
            file: file.display().to_string(),
            reason,
        };
        let v: Value = serde_json::from_str(text).map_err(|e| bad(e.to_string()))?;
        let source = match v["source"].as_str() {
            Some("thesis") => CaseSource::Thesis,
            Some("snapshot") => CaseSource::Snapshot,
            _ => return Err(bad("\"source\" must be \"thesis\" or \"snapshot\"".into())),
        };
        let args = v["args"]
            .as_array()
            .ok_or_else(|| bad("\"args\" must be an array of strings".into()))?
            .iter()
            .map(|a| a.as_str().map(str::to_string))
            .collect::<Option<Vec<_>>>()
            .ok_or_else(|| bad("\"args\" must be an array of strings".into()))?;
        let mut expect = Vec::new();
        for key in ["expect", "expect_text"] {
            if let Some(m) = v[key].as_object() {
                for (path, want) in m {
                    if !(want.is_number() || want.is_string()) {
                        return Err(bad(format!("{key}.{path}: expected a number or a string")));
                    }
                    expect.push((path.clone(), want.clone()));
                }
            }
        }
        if expect.is_empty() {
            return Err(bad("no expected values".into()));
        }
        Ok(GoldenCase {
            description: v["description"].as_str().unwrap_or("").to_string(),
            source,
            args,
            tolerance: v["tolerance"].as_f64().unwrap_or(0.0),
            expect,
            file,
        })
    }

    /// Reads one case file.
    pub fn load(file: impl AsRef<Path>) -> Result<GoldenCase, CaseError> {
        let file = file.as_ref();
        let text = std::fs::read_to_string(file).map_err(|e| CaseError::Read {
            file: file.display().to_string(),
            reason: e.to_string(),
        })?;
        GoldenCase::parse(file, &text)
    }

    /// Every `*.json` case directly in `dir`, sorted by file name.
    pub fn load_dir(dir: impl AsRef<Path>) -> Result<Vec<GoldenCase>, CaseError> {
        let dir = dir.as_ref();
        let read = |e: std::io::Error| CaseError::Read {
            file: dir.display().to_string(),
            reason: e.to_string(),
        };
        let mut files = Vec::new();
        for entry in std::fs::read_dir(dir).map_err(read)? {
            let p = entry.map_err(read)?.path();
            if p.extension().is_some_and(|e| e == "json") {
                files.push(p);
            }
        }
        files.sort();
        files.iter().map(GoldenCase::load).collect()
    }

    /// The value following `flag` in the arguments, if the flag is given.
    pub fn flag(&self, flag: &str) -> Option<&str> {
        let i = self.args.iter().position(|a| a == flag)?;
        self.args.get(i + 1).map(String::as_str)
    }

    /// Whether a switch (a flag without a value, e.g. `--json`) is given.
    pub fn has(&self, flag: &str) -> bool {
        self.args.iter().any(|a| a == flag)
    }

    /// The `i`-th argument that is neither a flag nor a flag's value
    /// (command words count: `["robots", "grasp", "triangle"]`).
    pub fn positional(&self, i: usize) -> Option<&str> {
        let mut out = Vec::new();
        let mut k = 0;
        while k < self.args.len() {
            let a = &self.args[k];
            if a.starts_with("--") {
                let takes_value = !SWITCHES.contains(&a.as_str())
                    && self.args.get(k + 1).is_some_and(|n| !n.starts_with("--"));
                k += if takes_value { 2 } else { 1 };
            } else {
                out.push(a.as_str());
                k += 1;
            }
        }
        out.get(i).copied()
    }

    /// Checks every expected value in `out` (a command's JSON). Returns the
    /// number of values checked, or every mismatch, one per line.
    pub fn check(&self, out: &Value) -> Result<usize, String> {
        let mut errors = Vec::new();
        for (path, want) in &self.expect {
            let mut v = out;
            for key in path.split('.') {
                v = match key.parse::<usize>() {
                    Ok(i) => &v[i],
                    Err(_) => &v[key],
                };
            }
            let ok = match (want.as_str(), want.as_f64()) {
                (Some(w), _) => v.as_str() == Some(w),
                (None, Some(w)) => v
                    .as_f64()
                    .is_some_and(|g| (g - w).abs() <= self.tolerance * w.abs().max(1.0)),
                _ => false,
            };
            if !ok {
                errors.push(format!(
                    "{}: {path} = {v}, expected {want}",
                    self.file.display()
                ));
            }
        }
        if errors.is_empty() {
            Ok(self.expect.len())
        } else {
            Err(errors.join("\n"))
        }
    }
}

/// Flags of `ics` that take no value.
const SWITCHES: &[&str] = &["--json", "--count-only", "--quiet", "--with-ics"];
