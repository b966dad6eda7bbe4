//! Subcommands.

pub mod bench;
pub mod bench_fixture;
pub mod bench_manipulate;
pub mod demo;
pub mod fixture;
pub mod grasp;
pub mod manipulate;
pub mod mobility;
pub mod part;
pub mod robots;

pub use crate::opts::parse_reals;
