//! Subcommands.

pub mod demo;
pub mod mobility;
pub mod part;
