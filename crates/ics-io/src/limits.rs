//! The size cap on part and obstacle files (README, "Limits").

use std::io::Read;
use std::path::Path;
use std::sync::atomic::{AtomicU64, Ordering};

/// The default cap: 1 GiB, far above a 1M-triangle binary STL (50 MB) or a
/// 1M-vertex OBJ (≈ 60 MB). `ics --max-file-size BYTES` raises it.
pub const DEFAULT_MAX_FILE_BYTES: u64 = 1 << 30;

static MAX_FILE_BYTES: AtomicU64 = AtomicU64::new(DEFAULT_MAX_FILE_BYTES);

/// Set the cap on input file sizes (bytes) for this process.
pub fn set_max_file_bytes(bytes: u64) {
    MAX_FILE_BYTES.store(bytes.max(1), Ordering::Relaxed);
}

/// The cap on input file sizes (bytes).
pub fn max_file_bytes() -> u64 {
    MAX_FILE_BYTES.load(Ordering::Relaxed)
}

/// Read a whole file, refusing one larger than the cap before reading it
/// (and, for a device or FIFO such as `/dev/zero`, after reading one byte
/// more than the cap). Errors are the operating system's (permission
/// denied, a symbolic-link loop, a name too long) or [`TooBig`].
pub(crate) fn read_capped(path: &Path) -> Result<Vec<u8>, ReadFailure> {
    let cap = max_file_bytes();
    let meta = std::fs::metadata(path).map_err(ReadFailure::Os)?;
    if meta.is_dir() {
        return Err(ReadFailure::Directory);
    }
    if meta.is_file() && meta.len() > cap {
        return Err(ReadFailure::TooBig {
            size: Some(meta.len()),
            cap,
        });
    }
    let f = std::fs::File::open(path).map_err(ReadFailure::Os)?;
    let mut buf = Vec::with_capacity(if meta.is_file() {
        meta.len() as usize
    } else {
        1 << 16
    });
    f.take(cap + 1)
        .read_to_end(&mut buf)
        .map_err(ReadFailure::Os)?;
    if buf.len() as u64 > cap {
        return Err(ReadFailure::TooBig { size: None, cap });
    }
    Ok(buf)
}

/// Why a file could not be read.
#[derive(Debug)]
pub(crate) enum ReadFailure {
    /// The operating system refused.
    Os(std::io::Error),
    /// A folder, not a file.
    Directory,
    /// Larger than the cap.
    TooBig {
        /// The size, when known.
        size: Option<u64>,
        /// The cap.
        cap: u64,
    },
}
