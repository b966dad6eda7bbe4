//! CLI helpers shared by commands until the lead's shared layer
//! (`crate::out`) lands; each file is self-contained so it can be swapped.

pub mod outdir;
