//! Writing the viewer folder of `ics view` all at once: the files go to a
//! temporary folder beside the target, which replaces the target only when
//! everything was written. An existing target is replaced only when it
//! carries this tool's marker file, so `ics view --out` never deletes a
//! folder it did not write.

use crate::error::InputError;
use anyhow::Context;
use std::path::{Path, PathBuf};

/// The marker file in every folder written by `ics view`.
pub const MARKER: &str = ".ics-view";

/// What the marker says.
const MARKER_TEXT: &str =
    "This folder was written by `ics view`; `ics view --out` may replace it.\n";

/// Refuse a target that exists but was not written by `ics view` (checked
/// before any computing).
pub fn check_target(target: &Path) -> anyhow::Result<()> {
    if !target.exists() {
        return Ok(());
    }
    if !target.is_dir() {
        return Err(InputError(format!(
            "--out {}: exists and is not a folder",
            target.display()
        ))
        .into());
    }
    if !target.join(MARKER).is_file() {
        return Err(InputError(format!(
            "--out {}: the folder exists and was not written by ics view (no {MARKER} marker); refusing to replace it — choose another --out or remove it",
            target.display()
        ))
        .into());
    }
    Ok(())
}

struct TmpDir(PathBuf, bool);

impl Drop for TmpDir {
    fn drop(&mut self) {
        if !self.1 {
            std::fs::remove_dir_all(&self.0).ok();
        }
    }
}

/// Write `files` (relative path, contents) as the folder `target`.
pub fn write_folder(target: &Path, files: &[(String, String)]) -> anyhow::Result<PathBuf> {
    check_target(target)?;
    let parent = target
        .parent()
        .filter(|p| !p.as_os_str().is_empty())
        .unwrap_or(Path::new("."));
    std::fs::create_dir_all(parent)
        .map_err(|e| InputError(format!("--out: cannot create {}: {e}", parent.display())))?;
    let name = target
        .file_name()
        .map(|n| n.to_string_lossy().to_string())
        .unwrap_or_else(|| "ics-view".into());
    let tmp = TmpDir(
        parent.join(format!(".{name}.tmp-{}", std::process::id())),
        false,
    );
    if tmp.0.exists() {
        std::fs::remove_dir_all(&tmp.0).ok();
    }
    std::fs::create_dir_all(&tmp.0)
        .map_err(|e| InputError(format!("--out: cannot create {}: {e}", tmp.0.display())))?;
    for (rel, text) in files {
        let p = tmp.0.join(rel);
        if let Some(d) = p.parent() {
            std::fs::create_dir_all(d).with_context(|| format!("cannot create {}", d.display()))?;
        }
        std::fs::write(&p, text).with_context(|| format!("cannot write {}", p.display()))?;
    }
    std::fs::write(tmp.0.join(MARKER), MARKER_TEXT)
        .with_context(|| format!("cannot write the marker in {}", tmp.0.display()))?;
    let old = parent.join(format!(".{name}.old-{}", std::process::id()));
    let replaced = target.exists();
    if replaced {
        std::fs::rename(target, &old)
            .with_context(|| format!("cannot replace {}", target.display()))?;
    }
    if let Err(e) = std::fs::rename(&tmp.0, target) {
        if replaced {
            std::fs::rename(&old, target).ok();
        }
        return Err(anyhow::Error::new(e).context(format!("cannot create {}", target.display())));
    }
    let mut tmp = tmp;
    tmp.1 = true;
    if replaced {
        std::fs::remove_dir_all(&old).ok();
    }
    Ok(target.to_path_buf())
}
