//! A progress bar on stderr that appears only for runs longer than about a
//! second, never when stderr is not a terminal, and never with `--quiet`.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Arc;
use std::time::Duration;

/// A delayed progress bar.
pub struct Progress {
    bar: ProgressBar,
    done: Arc<AtomicBool>,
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
        if !quiet {
            let b = bar.clone();
            let d = done.clone();
            std::thread::spawn(move || {
                std::thread::sleep(Duration::from_millis(1000));
                if !d.load(Ordering::Relaxed) {
                    // Hidden automatically when stderr is not a terminal.
                    b.set_draw_target(ProgressDrawTarget::stderr());
                }
            });
        }
        Progress { bar, done }
    }
    /// Set the total number of steps.
    pub fn set_length(&self, total: u64) {
        self.bar.set_length(total);
    }
    /// Set the position.
    pub fn set(&self, pos: u64) {
        self.bar.set_position(pos);
    }
    /// Finish and erase the bar.
    pub fn finish(&self) {
        self.done.store(true, Ordering::Relaxed);
        self.bar.finish_and_clear();
    }
}

impl Drop for Progress {
    fn drop(&mut self) {
        self.finish();
    }
}
