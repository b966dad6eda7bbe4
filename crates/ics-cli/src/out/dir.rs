//! A folder written as a unit.

use super::cleanup;
use super::MARKER;
use crate::error::InputError;
use anyhow::Context;
use std::path::{Component, Path, PathBuf};

/// An output folder (`--svg DIR`, `ics demo --out DIR`, `ics view --out
/// DIR`) built in a hidden folder beside the target and swapped in by
/// [`commit`](OutDir::commit). A run that fails or is interrupted leaves the
/// target as it was. Only a folder that ics wrote (it holds the marker file
/// [`MARKER`]) or an empty folder is ever replaced.
pub struct OutDir {
    target: PathBuf,
    staging: PathBuf,
    committed: bool,
}

fn refuse(msg: String) -> anyhow::Error {
    anyhow::Error::new(InputError(msg))
}

impl OutDir {
    /// Validate `path` (before any computing) and create the staging folder
    /// beside it. Errors are input errors (exit 2): `.`, `..` or a parent
    /// of the working folder, an existing file, a folder that ics did not
    /// write, a symbolic link, or a place that cannot be written.
    pub fn prepare(path: &Path) -> anyhow::Result<OutDir> {
        let shown = path.display();
        if path.as_os_str().is_empty() {
            return Err(refuse("the output folder name is empty".into()));
        }
        if matches!(
            path.components().next_back(),
            Some(Component::CurDir | Component::ParentDir | Component::RootDir) | None
        ) {
            return Err(refuse(format!(
                "refusing to write the output folder onto '{shown}': name a new folder"
            )));
        }
        let abs = std::path::absolute(path)
            .map_err(|e| refuse(format!("cannot use '{shown}' as an output folder: {e}")))?;
        if let Ok(cwd) = std::env::current_dir() {
            if cwd.starts_with(&abs) {
                return Err(refuse(format!(
                    "refusing to replace '{shown}': it holds the current folder"
                )));
            }
        }
        match std::fs::symlink_metadata(path) {
            Ok(m) if m.file_type().is_symlink() => {
                return Err(refuse(format!(
                    "'{shown}' is a symbolic link; name a real folder"
                )))
            }
            Ok(m) if m.is_dir() => {
                let ours = path.join(MARKER).is_file();
                let empty = std::fs::read_dir(path)
                    .map_err(|e| refuse(format!("cannot read the folder '{shown}': {e}")))?
                    .next()
                    .is_none();
                if !ours && !empty {
                    return Err(refuse(format!(
                        "'{shown}' is a folder that ics did not write (no {MARKER} in it); \
                         refusing to replace its contents: name a new folder or remove it"
                    )));
                }
            }
            Ok(_) => {
                return Err(refuse(format!(
                    "'{shown}' is an existing file, not a folder"
                )))
            }
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {}
            Err(e) => return Err(refuse(format!("cannot use '{shown}': {e}"))),
        }
        let parent = abs.parent().unwrap_or(Path::new("/")).to_path_buf();
        std::fs::create_dir_all(&parent).map_err(|e| {
            refuse(format!(
                "cannot create the folder '{}': {e}",
                parent.display()
            ))
        })?;
        let name = abs
            .file_name()
            .map(|n| n.to_string_lossy().to_string())
            .unwrap_or_else(|| "out".into());
        let staging = parent.join(format!(".{name}.ics-tmp-{}", std::process::id()));
        if staging.exists() {
            let _ = std::fs::remove_dir_all(&staging);
        }
        std::fs::create_dir(&staging)
            .map_err(|e| refuse(format!("cannot write into '{}': {e}", parent.display())))?;
        cleanup::register(&staging);
        Ok(OutDir {
            target: path.to_path_buf(),
            staging,
            committed: false,
        })
    }

    /// Write `rel` (a path relative to the folder; subfolders are created).
    pub fn write(&self, rel: &str, contents: impl AsRef<[u8]>) -> anyhow::Result<()> {
        let _writing = cleanup::write_guard();
        let p = self.staging.join(rel);
        // Subfolders are made one by one below the staging folder, never the
        // staging folder itself: once a signal handler has removed it,
        // nothing here can bring it back.
        let mut d = self.staging.clone();
        if let Some(parent) = Path::new(rel).parent() {
            for c in parent.components() {
                d.push(c);
                if !d.is_dir() {
                    std::fs::create_dir(&d)
                        .with_context(|| format!("cannot write {}/{rel}", self.target.display()))?;
                }
            }
        }
        std::fs::write(&p, contents)
            .with_context(|| format!("cannot write {}/{rel}", self.target.display()))
    }

    /// Read back a file written earlier into this folder (before `commit`).
    pub fn read(&self, rel: &str) -> anyhow::Result<Vec<u8>> {
        std::fs::read(self.staging.join(rel))
            .with_context(|| format!("cannot read {}/{rel}", self.target.display()))
    }

    /// Write a result as pretty JSON (the documented document shape).
    pub fn write_json<T: serde::Serialize>(
        &self,
        rel: &str,
        command: &str,
        result: &T,
    ) -> anyhow::Result<()> {
        let doc = ics_core::output::Document::new(command, result);
        let mut s = ics_core::output::to_string_pretty(&doc)?;
        s.push('\n');
        self.write(rel, s)
    }

    /// Mark the folder as written by ics and swap it in for the target.
    pub fn commit(mut self) -> anyhow::Result<PathBuf> {
        self.write(
            MARKER,
            format!(
                "Written by ics {}. The next run that writes here replaces this folder as a whole.\n",
                env!("CARGO_PKG_VERSION")
            ),
        )?;
        // The swap is not interrupted halfway by a signal's cleanup.
        let _swapping = cleanup::write_guard();
        let target = self.target.clone();
        if std::fs::symlink_metadata(&target).is_ok() {
            let old = self.staging.with_file_name(
                self.staging
                    .file_name()
                    .map(|n| n.to_string_lossy().replace(".ics-tmp-", ".ics-old-"))
                    .unwrap_or_else(|| ".ics-old".into()),
            );
            std::fs::rename(&target, &old)
                .with_context(|| format!("cannot replace {}", target.display()))?;
            cleanup::register(&old);
            if let Err(e) = std::fs::rename(&self.staging, &target) {
                let _ = std::fs::rename(&old, &target);
                cleanup::forget(&old);
                return Err(e).with_context(|| format!("cannot write {}", target.display()));
            }
            let _ = std::fs::remove_dir_all(&old);
            cleanup::forget(&old);
        } else {
            std::fs::rename(&self.staging, &target)
                .with_context(|| format!("cannot write {}", target.display()))?;
        }
        cleanup::forget(&self.staging);
        self.committed = true;
        Ok(target)
    }
}

impl Drop for OutDir {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_dir_all(&self.staging);
            cleanup::forget(&self.staging);
        }
    }
}
