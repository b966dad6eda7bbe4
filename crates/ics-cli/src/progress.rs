//! A progress bar with an ETA on stderr that appears only for runs longer
//! than about a second, never when stderr is not a terminal, and never with
//! `--quiet`. `ICS_PROGRESS=always` draws it at once and on any stderr (a
//! log file, a test); `ICS_PROGRESS=never` hides it like `--quiet`.
//!
//! Results go to stdout through [`crate::out::write_stdout`], which hides
//! the bar while it writes, so a table printed line by line under a bar on
//! the same terminal stays intact.

use ics_core::watch::Watch;
use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle, TermLike};
use std::io::Write;
use std::sync::atomic::{AtomicBool, AtomicU64, Ordering};
use std::sync::{Arc, Mutex};
use std::time::Duration;

/// The bar being drawn, if any (one at a time).
static ACTIVE: Mutex<Option<(u64, ProgressBar)>> = Mutex::new(None);
/// Identifiers of bars.
static NEXT: AtomicU64 = AtomicU64::new(0);

/// How `ICS_PROGRESS` asks for bars to be drawn.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Mode {
    /// After a second, on a terminal.
    Auto,
    /// At once, on any stderr.
    Always,
    /// Never.
    Never,
}

fn mode() -> Mode {
    match std::env::var("ICS_PROGRESS").as_deref() {
        Ok("always") => Mode::Always,
        Ok("never") => Mode::Never,
        _ => Mode::Auto,
    }
}

/// stderr as a terminal-like target that is never hidden (`ICS_PROGRESS=always`).
#[derive(Debug)]
struct Stderr;

impl Stderr {
    fn put(&self, s: &str) -> std::io::Result<()> {
        std::io::stderr().lock().write_all(s.as_bytes())
    }
    /// A cursor move of `n` cells (`ESC [ n code`); none for `n = 0`.
    fn csi(&self, n: usize, code: char) -> std::io::Result<()> {
        if n == 0 {
            return Ok(());
        }
        self.put(&format!("\x1b[{n}{code}"))
    }
}

impl TermLike for Stderr {
    fn width(&self) -> u16 {
        100
    }
    fn move_cursor_up(&self, n: usize) -> std::io::Result<()> {
        self.csi(n, 'A')
    }
    fn move_cursor_down(&self, n: usize) -> std::io::Result<()> {
        self.csi(n, 'B')
    }
    fn move_cursor_right(&self, n: usize) -> std::io::Result<()> {
        self.csi(n, 'C')
    }
    fn move_cursor_left(&self, n: usize) -> std::io::Result<()> {
        self.csi(n, 'D')
    }
    fn write_line(&self, s: &str) -> std::io::Result<()> {
        self.put(&format!("{s}\n"))
    }
    fn write_str(&self, s: &str) -> std::io::Result<()> {
        self.put(s)
    }
    fn clear_line(&self) -> std::io::Result<()> {
        self.put("\r\x1b[2K")
    }
    fn flush(&self) -> std::io::Result<()> {
        std::io::stderr().flush()
    }
}

/// Run `f` (a write to stdout) with the active bar hidden.
pub fn suspend<R>(f: impl FnOnce() -> R) -> R {
    let bar = ACTIVE
        .lock()
        .ok()
        .and_then(|a| a.as_ref().map(|(_, b)| b.clone()));
    match bar {
        Some(b) => b.suspend(f),
        None => f(),
    }
}

/// Run `f` with a [`Watch`] whose reports drive a bar labelled `label`
/// (finished when `f` returns).
pub fn with_watch<R>(label: &str, quiet: bool, f: impl FnOnce(&Watch) -> R) -> R {
    let bar = Progress::new(1, label, quiet);
    let report = |done, total| bar.report(done, total);
    let r = f(&Watch::new(&report, None));
    bar.finish();
    r
}

/// A delayed progress bar.
pub struct Progress {
    bar: ProgressBar,
    done: Arc<AtomicBool>,
    id: u64,
}

impl Progress {
    /// A bar for `total` steps labelled `label`.
    pub fn new(total: u64, label: &str, quiet: bool) -> Self {
        let bar = ProgressBar::with_draw_target(Some(total), ProgressDrawTarget::hidden());
        bar.set_style(
            ProgressStyle::with_template("{msg} [{bar:30}] {pos}/{len} ({elapsed}, eta {eta})")
                .expect("valid template")
                .progress_chars("=> "),
        );
        bar.set_message(label.to_string());
        let done = Arc::new(AtomicBool::new(false));
        let id = NEXT.fetch_add(1, Ordering::Relaxed);
        match (quiet, mode()) {
            (true, _) | (_, Mode::Never) => {}
            (false, Mode::Always) => {
                bar.set_draw_target(ProgressDrawTarget::term_like(Box::new(Stderr)));
                bar.tick();
                Self::activate(id, &bar);
            }
            (false, Mode::Auto) => {
                let b = bar.clone();
                let d = done.clone();
                std::thread::spawn(move || {
                    std::thread::sleep(Duration::from_millis(1000));
                    if !d.load(Ordering::Relaxed) {
                        // Hidden automatically when stderr is not a terminal.
                        b.set_draw_target(ProgressDrawTarget::stderr());
                        Self::activate(id, &b);
                    }
                });
            }
        }
        Progress { bar, done, id }
    }
    fn activate(id: u64, bar: &ProgressBar) {
        if let Ok(mut a) = ACTIVE.lock() {
            *a = Some((id, bar.clone()));
        }
    }
    /// Set the total number of steps.
    pub fn set_length(&self, total: u64) {
        self.bar.set_length(total);
    }
    /// Set the position.
    pub fn set(&self, pos: u64) {
        self.bar.set_position(pos);
    }
    /// Report `done` of `total` (the shape of an [`ics_core::watch::Watch`]
    /// callback).
    pub fn report(&self, done: u64, total: u64) {
        if self.bar.length() != Some(total) {
            self.bar.set_length(total);
        }
        self.bar.set_position(done);
    }
    /// Change the label.
    pub fn set_label(&self, label: &str) {
        self.bar.set_message(label.to_string());
    }
    /// Finish and erase the bar.
    pub fn finish(&self) {
        self.done.store(true, Ordering::Relaxed);
        if let Ok(mut a) = ACTIVE.lock() {
            if a.as_ref().is_some_and(|(i, _)| *i == self.id) {
                *a = None;
            }
        }
        self.bar.finish_and_clear();
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.finish();
    }
}
