//! The error kinds that decide the exit code (README, "Exit codes"):
//! errors wrapping an [`InputError`] (or an `ics_io::IoError`) exit with
//! code 2, a [`NoSolution`] with code 3, anything else with code 1.

use std::fmt;

/// A problem with the user's input (as opposed to an internal failure).
#[derive(Debug)]
pub struct InputError(pub String);

impl fmt::Display for InputError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for InputError {}

/// The input was valid but the planner found nothing where its job was to
/// find something (no plan, no fixture): exit code 3.
#[derive(Debug)]
pub struct NoSolution(pub String);

impl fmt::Display for NoSolution {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(&self.0)
    }
}

impl std::error::Error for NoSolution {}

/// The exit code of an error: 2 for bad input, 3 for no solution, else 1.
pub fn exit_code(e: &anyhow::Error) -> i32 {
    if e.chain()
        .any(|c| c.is::<InputError>() || c.is::<ics_io::IoError>())
    {
        2
    } else if e.chain().any(|c| c.is::<NoSolution>()) {
        3
    } else {
        1
    }
}

/// Return early with an input error (exit 2).
#[macro_export]
macro_rules! bad_input {
    ($($arg:tt)*) => {
        return Err(anyhow::Error::new($crate::error::InputError(format!($($arg)*))))
    };
}

/// Return early with "no solution" (exit 3).
#[macro_export]
macro_rules! no_solution {
    ($($arg:tt)*) => {
        return Err(anyhow::Error::new($crate::error::NoSolution(format!($($arg)*))))
    };
}
