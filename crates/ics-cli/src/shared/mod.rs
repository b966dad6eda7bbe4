//! CLI pieces shared by several commands, added by the command owners (see
//! `opts` and `out` for the lead's shared layer).

pub mod fixture_opts;
pub mod memory;
