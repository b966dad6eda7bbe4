//! A file written atomically, or in place onto a device.

use super::cleanup;
use crate::error::InputError;
use anyhow::Context;
use serde::Serialize;
use std::fs::{File, OpenOptions};
use std::io::{BufWriter, Write};
use std::path::{Path, PathBuf};

fn refuse(msg: String) -> anyhow::Error {
    anyhow::Error::new(InputError(msg))
}

/// An output file (`--jsonl FILE`). A regular file or a new path is written
/// to a hidden temporary file beside it and renamed over it by
/// [`commit`](OutFile::commit), so a failed or interrupted run leaves the
/// old file intact; a device or a FIFO (`/dev/null`, `/dev/stdout`, a named
/// pipe) is written in place and never replaced. A folder is refused.
pub struct OutFile {
    target: PathBuf,
    temp: Option<PathBuf>,
    writer: Option<BufWriter<File>>,
    committed: bool,
}

impl OutFile {
    /// Validate `path` and open it (before any computing). Errors are input
    /// errors (exit 2) that name the path and the problem.
    pub fn prepare(path: &Path) -> anyhow::Result<OutFile> {
        let shown = path.display();
        if path.as_os_str().is_empty() {
            return Err(refuse("the output file name is empty".into()));
        }
        let meta = std::fs::metadata(path);
        let (real, in_place) = match &meta {
            Ok(m) if m.is_dir() => {
                return Err(refuse(format!("'{shown}' is a folder, not a file")));
            }
            Ok(m) if m.is_file() => (
                std::fs::canonicalize(path)
                    .map_err(|e| refuse(format!("cannot use '{shown}': {e}")))?,
                false,
            ),
            Ok(_) => (path.to_path_buf(), true),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => {
                if std::fs::symlink_metadata(path).is_ok() {
                    return Err(refuse(format!("'{shown}' is a dangling symbolic link")));
                }
                (path.to_path_buf(), false)
            }
            Err(e) => return Err(refuse(format!("cannot use '{shown}': {e}"))),
        };
        if in_place {
            let f = OpenOptions::new()
                .write(true)
                .open(&real)
                .map_err(|e| refuse(format!("cannot write '{shown}': {e}")))?;
            return Ok(OutFile {
                target: path.to_path_buf(),
                temp: None,
                writer: Some(BufWriter::with_capacity(1 << 16, f)),
                committed: false,
            });
        }
        let parent = match real.parent() {
            Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
            _ => PathBuf::from("."),
        };
        if !parent.is_dir() {
            return Err(refuse(format!(
                "cannot write '{shown}': the folder '{}' does not exist",
                parent.display()
            )));
        }
        let name = real
            .file_name()
            .map(|n| n.to_string_lossy().to_string())
            .ok_or_else(|| refuse(format!("'{shown}' does not name a file")))?;
        let temp = parent.join(format!(".{name}.partial-{}", std::process::id()));
        let f = File::create(&temp).map_err(|e| refuse(format!("cannot write '{shown}': {e}")))?;
        cleanup::register(&temp);
        Ok(OutFile {
            target: real,
            temp: Some(temp),
            writer: Some(BufWriter::with_capacity(1 << 16, f)),
            committed: false,
        })
    }

    /// The writer.
    pub fn writer(&mut self) -> &mut impl Write {
        self.writer.as_mut().expect("an open output file")
    }

    /// Flush and move the file into place.
    pub fn commit(mut self) -> anyhow::Result<()> {
        let shown = self.target.display().to_string();
        let w = self.writer.take().expect("an open output file");
        let f = w
            .into_inner()
            .map_err(|e| e.into_error())
            .with_context(|| format!("cannot write {shown}"))?;
        if let Some(temp) = &self.temp {
            f.sync_all()
                .with_context(|| format!("cannot write {shown}"))?;
            drop(f);
            std::fs::rename(temp, &self.target).with_context(|| format!("cannot write {shown}"))?;
            cleanup::forget(temp);
        }
        self.committed = true;
        Ok(())
    }
}

impl Drop for OutFile {
    fn drop(&mut self) {
        if !self.committed {
            if let Some(t) = &self.temp {
                self.writer = None;
                let _ = std::fs::remove_file(t);
                cleanup::forget(t);
            }
        }
    }
}

/// A JSON Lines file: one compact, rounded JSON object per line.
pub struct JsonlSink {
    file: OutFile,
}

impl JsonlSink {
    /// Validate and open `path` (see [`OutFile::prepare`]).
    pub fn prepare(path: &Path) -> anyhow::Result<JsonlSink> {
        Ok(JsonlSink {
            file: OutFile::prepare(path)?,
        })
    }
    /// Append one item.
    pub fn write<T: Serialize + ?Sized>(&mut self, item: &T) -> anyhow::Result<()> {
        let shown = self.file.target.display().to_string();
        let w = self.file.writer();
        ics_core::output::to_writer_line(&mut *w, item)
            .and_then(|_| w.write_all(b"\n"))
            .with_context(|| format!("cannot write {shown}"))
    }
    /// Flush and move the file into place.
    pub fn commit(self) -> anyhow::Result<()> {
        self.file.commit()
    }
}
