//! Progress reports and cancellation for long computations.
//!
//! The planners that can run for seconds (the robots' RRT and path
//! following of thesis §6.4, the four-robot jamming search of §7.4) take a
//! [`Watch`]: they report how far they are and stop early, with a
//! [`Cancelled`] error, once the caller sets its cancel flag. The CLI draws a
//! progress bar from the reports; the Python module forwards them to a
//! `progress=` callback and sets the flag on Ctrl-C.
//!
//! ```
//! use ics_core::watch::Watch;
//! use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
//! let seen = AtomicU64::new(0);
//! let stop = AtomicBool::new(false);
//! let report = |done: u64, _total: u64| seen.store(done, Ordering::Relaxed);
//! let w = Watch::new(&report, Some(&stop));
//! w.report(3, 10);
//! assert_eq!(seen.load(Ordering::Relaxed), 3);
//! assert!(w.check().is_ok());
//! stop.store(true, Ordering::Relaxed);
//! assert!(w.check().is_err());
//! assert!(Watch::none().check().is_ok());
//! ```

use std::sync::atomic::{AtomicBool, Ordering};

/// The error of a computation stopped through its [`Watch`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, thiserror::Error)]
#[error("cancelled")]
pub struct Cancelled;

/// A progress callback `(done, total)` and an optional cancel flag.
#[derive(Clone, Copy)]
pub struct Watch<'a> {
    progress: Option<&'a (dyn Fn(u64, u64) + Sync)>,
    cancel: Option<&'a AtomicBool>,
}

impl std::fmt::Debug for Watch<'_> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("Watch")
            .field("progress", &self.progress.is_some())
            .field("cancelled", &self.cancelled())
            .finish()
    }
}

impl Default for Watch<'_> {
    fn default() -> Self {
        Watch::none()
    }
}

impl<'a> Watch<'a> {
    /// No reports, never cancelled.
    pub const fn none() -> Watch<'static> {
        Watch {
            progress: None,
            cancel: None,
        }
    }
    /// Report to `progress`; stop once `cancel` (when given) is set.
    pub fn new(progress: &'a (dyn Fn(u64, u64) + Sync), cancel: Option<&'a AtomicBool>) -> Self {
        Watch {
            progress: Some(progress),
            cancel,
        }
    }
    /// Only a cancel flag.
    pub fn cancellable(cancel: &'a AtomicBool) -> Self {
        Watch {
            progress: None,
            cancel: Some(cancel),
        }
    }
    /// The same cancel flag with another progress callback (a stage of a
    /// longer computation mapping its reports into the whole's).
    pub fn with_progress<'b>(&self, progress: &'b (dyn Fn(u64, u64) + Sync)) -> Watch<'b>
    where
        'a: 'b,
    {
        Watch {
            progress: Some(progress),
            cancel: self.cancel,
        }
    }
    /// Report `done` units of work out of `total`.
    pub fn report(&self, done: u64, total: u64) {
        if let Some(p) = self.progress {
            p(done, total);
        }
    }
    /// Whether the caller asked to stop.
    pub fn cancelled(&self) -> bool {
        self.cancel.is_some_and(|c| c.load(Ordering::Relaxed))
    }
    /// `Err(Cancelled)` once the caller asked to stop.
    pub fn check(&self) -> Result<(), Cancelled> {
        if self.cancelled() {
            Err(Cancelled)
        } else {
            Ok(())
        }
    }
}
