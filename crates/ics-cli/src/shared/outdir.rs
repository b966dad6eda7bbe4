//! An output folder written as a unit: validated before computing, filled
//! in a hidden sibling folder, then swapped in place of the target (no
//! stale files from an earlier run, nothing half-written on failure).

use crate::error::InputError;
use std::path::{Path, PathBuf};

/// A folder being written.
pub struct OutDir {
    target: PathBuf,
    tmp: PathBuf,
}

fn input(msg: String) -> anyhow::Error {
    anyhow::Error::new(InputError(msg))
}

impl OutDir {
    /// Check that `path` can become a folder (exit 2 otherwise) and start a
    /// hidden sibling to fill. `flag` names the option in messages.
    pub fn prepare(path: &Path, flag: &str) -> anyhow::Result<OutDir> {
        let shown = path.display();
        let name = match path.file_name() {
            Some(n) if n != "." && n != ".." => n.to_string_lossy().to_string(),
            _ => {
                return Err(input(format!(
                    "{flag} {shown}: must name a folder (not . or ..)"
                )))
            }
        };
        if path.exists() && !path.is_dir() {
            return Err(input(format!("{flag} {shown}: exists and is not a folder")));
        }
        let parent = path
            .parent()
            .filter(|p| !p.as_os_str().is_empty())
            .map(Path::to_path_buf)
            .unwrap_or_else(|| PathBuf::from("."));
        if !parent.is_dir() {
            return Err(input(format!(
                "{flag} {shown}: the parent folder {} does not exist",
                parent.display()
            )));
        }
        let tmp = parent.join(format!(".{name}.partial-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&tmp);
        std::fs::create_dir(&tmp).map_err(|e| {
            input(format!(
                "{flag} {shown}: cannot write in {}: {e}",
                parent.display()
            ))
        })?;
        Ok(OutDir {
            target: path.to_path_buf(),
            tmp,
        })
    }

    /// Write one file into the folder.
    pub fn write(&self, name: &str, bytes: &[u8]) -> anyhow::Result<()> {
        std::fs::write(self.tmp.join(name), bytes)
            .map_err(|e| anyhow::anyhow!("cannot write {}: {e}", self.target.join(name).display()))
    }

    /// Swap the filled folder in place of the target.
    pub fn commit(self) -> anyhow::Result<PathBuf> {
        let old = self.tmp.with_file_name(format!(
            ".{}.old-{}",
            self.target
                .file_name()
                .unwrap_or_default()
                .to_string_lossy(),
            std::process::id()
        ));
        let had = self.target.is_dir();
        if had {
            std::fs::rename(&self.target, &old)
                .map_err(|e| anyhow::anyhow!("cannot replace {}: {e}", self.target.display()))?;
        }
        if let Err(e) = std::fs::rename(&self.tmp, &self.target) {
            if had {
                let _ = std::fs::rename(&old, &self.target);
            }
            return Err(anyhow::anyhow!(
                "cannot create {}: {e}",
                self.target.display()
            ));
        }
        if had {
            let _ = std::fs::remove_dir_all(&old);
        }
        let t = self.target.clone();
        std::mem::forget(self);
        Ok(t)
    }
}

impl Drop for OutDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.tmp);
    }
}
