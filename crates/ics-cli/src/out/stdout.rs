//! Results on stdout, without panics.

use serde::Serialize;
use std::io::{self, Write};

/// What a failed write to stdout means: a closed pipe (`ics ... | head`)
/// ends the process quietly with code 0; anything else (a full disk) is an
/// error for `main` to report in one line (exit 1).
pub fn stdout_error(e: io::Error) -> anyhow::Error {
    if e.kind() == io::ErrorKind::BrokenPipe {
        super::cleanup::remove_all();
        std::process::exit(0);
    }
    anyhow::anyhow!("cannot write to stdout: {e}")
}

/// Write text to stdout (flushed), with any progress bar hidden meanwhile.
pub fn write_stdout(s: &str) -> anyhow::Result<()> {
    crate::progress::suspend(|| {
        let mut out = io::stdout().lock();
        out.write_all(s.as_bytes()).and_then(|_| out.flush())
    })
    .map_err(stdout_error)
}

/// Print a result as the documented JSON document
/// `{"schema_version", "command", ...}` (pretty, 12 significant digits).
pub fn print_json<T: Serialize>(command: &str, result: &T) -> anyhow::Result<()> {
    let doc = ics_core::output::Document::new(command, result);
    let mut out = io::BufWriter::with_capacity(1 << 16, io::stdout().lock());
    ics_core::output::to_writer_pretty(&mut out, &doc)
        .and_then(|_| out.write_all(b"\n"))
        .and_then(|_| out.flush())
        .map_err(stdout_error)
}

/// `println!` for results: writes a line to stdout and returns
/// `anyhow::Result<()>` instead of panicking when stdout fails.
#[macro_export]
macro_rules! outln {
    () => { $crate::out::write_stdout("\n") };
    ($($arg:tt)*) => { $crate::out::write_stdout(&(format!($($arg)*) + "\n")) };
}
