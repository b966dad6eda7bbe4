//! The user-error marker: errors wrapping an [`InputError`] (or an
//! `ics_io::IoError`) exit with code 2.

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

/// Return early with an input error.
#[macro_export]
macro_rules! bad_input {
    ($($arg:tt)*) => {
        return Err(anyhow::Error::new($crate::error::InputError(format!($($arg)*))))
    };
}
