//! Long calls: the Rust work runs on a worker thread while the calling
//! thread waits with the GIL released (`Python::detach`), waking every
//! [`TICK`] to call the `progress=` callback (GIL held, so at most ten
//! calls a second) and to check for Ctrl-C (`Python::check_signals`). On
//! an exception (KeyboardInterrupt, or one raised by the callback) the
//! worker is told to stop through [`Control::cancel`] and the exception
//! propagates.

use crate::errors::internal;
use pyo3::prelude::*;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::mpsc::{self, Receiver, RecvTimeoutError};
use std::time::Duration;

/// How often a waiting call wakes up.
pub const TICK: Duration = Duration::from_millis(100);

/// Shared between a worker and the waiting Python thread.
#[derive(Default)]
pub struct Control {
    /// Set to ask the worker to stop.
    pub cancel: AtomicBool,
    /// Units of work done.
    pub done: AtomicU64,
    /// Units of work in all (0 while unknown).
    pub total: AtomicU64,
}

impl Control {
    /// Record progress (called by the worker, from any thread).
    pub fn set(&self, done: u64, total: u64) {
        self.total.store(total, Ordering::Relaxed);
        self.done.fetch_max(done, Ordering::Relaxed);
    }
    /// Whether the worker should stop.
    pub fn cancelled(&self) -> bool {
        self.cancel.load(Ordering::Relaxed)
    }
    /// `(done, total)`.
    pub fn get(&self) -> (u64, u64) {
        (
            self.done.load(Ordering::Relaxed),
            self.total.load(Ordering::Relaxed),
        )
    }
}

/// The message of a worker's panic.
pub fn panic_message(p: Box<dyn std::any::Any + Send>) -> PyErr {
    let m = p
        .downcast_ref::<String>()
        .cloned()
        .or_else(|| p.downcast_ref::<&str>().map(|s| s.to_string()))
        .unwrap_or_else(|| "unknown panic".into());
    internal(format!("internal error: {m}"))
}

/// Call `progress(done, total)`, if given.
pub fn report(progress: Option<&Bound<'_, PyAny>>, ctl: &Control) -> PyResult<()> {
    if let Some(cb) = progress {
        let (d, t) = ctl.get();
        cb.call1((d, t))?;
    }
    Ok(())
}

/// Wait on `rx` for up to one tick with the GIL released. `Ok(true)`: the
/// worker finished (sent or hung up); the receiver is handed back.
fn wait<M: Send>(py: Python<'_>, rx: Receiver<M>) -> (bool, Receiver<M>) {
    py.detach(move || {
        let r = rx.recv_timeout(TICK);
        (!matches!(r, Err(RecvTimeoutError::Timeout)), rx)
    })
}

/// Run `work` on a worker thread (see the module doc). `work` must poll
/// `ctl.cancelled()` (or hand `ctl.cancel` to the library) and may record
/// progress with `ctl.set`.
pub fn run_long<T, F>(py: Python<'_>, progress: Option<&Bound<'_, PyAny>>, work: F) -> PyResult<T>
where
    F: FnOnce(&Control) -> T + Send,
    T: Send,
{
    let ctl = Control::default();
    std::thread::scope(|s| {
        let (tx, mut rx) = mpsc::sync_channel::<()>(1);
        let c = &ctl;
        let handle = s.spawn(move || {
            let r = work(c);
            let _ = tx.send(());
            r
        });
        let mut failure: Option<PyErr> = None;
        loop {
            let (finished, back) = wait(py, rx);
            rx = back;
            if finished {
                break;
            }
            let step = py.check_signals().and_then(|_| report(progress, &ctl));
            if let Err(e) = step {
                ctl.cancel.store(true, Ordering::Relaxed);
                failure = Some(e);
                break;
            }
        }
        let joined = py.detach(move || handle.join());
        if let Some(e) = failure {
            return Err(e);
        }
        let r = joined.map_err(panic_message)?;
        report(progress, &ctl)?;
        Ok(r)
    })
}
