//! Input errors, each naming the file and the problem.

use ics_core::GeometryError;
use thiserror::Error;

/// Why a part or obstacle file could not be used.
#[derive(Debug, Error)]
pub enum IoError {
    /// The file could not be read.
    #[error("{path}: cannot read the file: {error}")]
    Read {
        /// The file.
        path: String,
        /// The operating system's error.
        error: std::io::Error,
    },
    /// The path names a folder.
    #[error("{path}: is a folder, not a part file")]
    Directory {
        /// The path.
        path: String,
    },
    /// The file is larger than the cap.
    #[error("{path}: the file is {} — larger than the cap of {cap} bytes (raise it with --max-file-size BYTES)", size.map(|s| format!("{s} bytes")).unwrap_or_else(|| "longer than that".into()))]
    TooBig {
        /// The file.
        path: String,
        /// Its size, when known.
        size: Option<u64>,
        /// The cap.
        cap: u64,
    },
    /// The file is empty.
    #[error("{path}: the file is empty")]
    Empty {
        /// The file.
        path: String,
    },
    /// The extension is not a known part format.
    #[error("{path}: unknown part format '{ext}' (expected .off, .obj, .stl or .json)")]
    UnknownFormat {
        /// The file.
        path: String,
        /// The extension found.
        ext: String,
    },
    /// The contents could not be parsed.
    #[error("{path}: {}{message}", line.map(|l| format!("line {l}: ")).unwrap_or_default())]
    Parse {
        /// The file.
        path: String,
        /// The line, when known.
        line: Option<usize>,
        /// What is wrong.
        message: String,
    },
    /// The geometry is invalid (non-convex, open, degenerate, ...).
    #[error("{path}: {problem}")]
    Geometry {
        /// The file.
        path: String,
        /// The problem.
        problem: GeometryError,
    },
    /// Neither a file nor a built-in part.
    #[error("{}", unknown_part_message(name, known, *looks_like_file))]
    UnknownPart {
        /// What was asked for.
        name: String,
        /// The built-in names.
        known: String,
        /// Whether it looked like a path.
        looks_like_file: bool,
    },
    /// A polygon where a polyhedron is needed, or the reverse.
    #[error("{path}: expected {expected}, found {found}")]
    WrongKind {
        /// The file or name.
        path: String,
        /// What was needed.
        expected: &'static str,
        /// What was found.
        found: String,
    },
}

fn unknown_part_message(name: &str, known: &str, looks_like_file: bool) -> String {
    if looks_like_file {
        format!("{name}: no such file (and no built-in part of that name; built-ins: {known})")
    } else {
        format!("unknown part '{name}': not a file and not a built-in part (built-ins: {known})")
    }
}

impl IoError {
    pub(crate) fn parse(path: &str, line: Option<usize>, message: impl Into<String>) -> Self {
        IoError::Parse {
            path: path.to_string(),
            line,
            message: message.into(),
        }
    }
}
