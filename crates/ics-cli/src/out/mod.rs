//! The one output layer of every command (docs/json.md, README "Exit
//! codes"): results to stdout, atomic files and folders, and the cleanup of
//! temporary files on SIGINT/SIGTERM.
//!
//! * [`print_json`] / [`outln!`](crate::outln): stdout that never panics; a
//!   closed pipe ends the process quietly, any other write failure is a
//!   one-line error (exit 1).
//! * [`OutDir`]: a folder written as a unit (built beside the target, then
//!   swapped in); it only ever replaces a folder that ics wrote.
//! * [`OutFile`] / [`JsonlSink`]: a file written atomically when it is a
//!   regular file or a new path, in place when it is a device or a FIFO.
//!
//! Every `prepare` validates its path before any computing starts and fails
//! with an [`InputError`](crate::error::InputError) (exit 2).

mod cleanup;
mod dir;
mod file;
mod stdout;

pub use cleanup::install_signal_handlers;
pub use dir::OutDir;
pub use file::JsonlSink;
pub use stdout::{print_json, stdout_error, write_stdout};

/// The name of the marker file that says "ics wrote this folder".
pub const MARKER: &str = ".ics-output";
