//! Subcommands.

pub mod bench;
pub mod demo;
pub mod grasp;
pub mod manipulate;
pub mod mobility;
pub mod part;
