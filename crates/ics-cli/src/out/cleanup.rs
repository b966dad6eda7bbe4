//! Temporary paths to remove when the process is interrupted.

use std::path::{Path, PathBuf};
use std::sync::Mutex;

static TEMPS: Mutex<Vec<PathBuf>> = Mutex::new(Vec::new());

/// Held while a file is written into a temporary folder, and by
/// [`remove_all`] until the process exits: a removal never races a write
/// (a folder receiving new files could not be removed), and nothing is
/// written after it.
static WRITES: Mutex<()> = Mutex::new(());

/// The guard to hold while writing into a registered temporary folder.
pub(crate) fn write_guard() -> std::sync::MutexGuard<'static, ()> {
    WRITES.lock().unwrap_or_else(|e| e.into_inner())
}

/// Remember a temporary file or folder.
pub(crate) fn register(p: &Path) {
    if let Ok(mut v) = TEMPS.lock() {
        v.push(p.to_path_buf());
    }
}

/// Forget a temporary path (it was renamed into place or removed).
pub(crate) fn forget(p: &Path) {
    if let Ok(mut v) = TEMPS.lock() {
        v.retain(|q| q != p);
    }
}

/// Remove every registered temporary path; the process must exit next
/// (no more writes into temporary folders are allowed).
pub(crate) fn remove_all() {
    // Kept locked until the process exits: a write in progress finishes
    // first, and none starts after.
    std::mem::forget(write_guard());
    let paths = match TEMPS.lock() {
        Ok(mut v) => std::mem::take(&mut *v),
        Err(_) => return,
    };
    for p in paths {
        // Retry a few times in case the file system is slow to let go.
        for _ in 0..20 {
            if p.is_dir() {
                let _ = std::fs::remove_dir_all(&p);
            } else {
                let _ = std::fs::remove_file(&p);
            }
            if std::fs::symlink_metadata(&p).is_err() {
                break;
            }
            std::thread::sleep(std::time::Duration::from_millis(10));
        }
    }
}

/// On SIGINT, SIGTERM or SIGHUP: remove the temporary files and exit with
/// 128 + 2 (the shell's code for an interrupted command).
pub fn install_signal_handlers() {
    let _ = ctrlc::set_handler(|| {
        remove_all();
        eprintln!("ics: interrupted; temporary files removed");
        std::process::exit(130);
    });
}
