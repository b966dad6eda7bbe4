//! Subcommands.

pub mod bench;
pub mod bench_fixture;
pub mod bench_grasp;
pub mod bench_jamming;
pub mod bench_load;
pub mod bench_manipulate;
pub mod bench_output;
pub mod bench_robots;
pub mod bench_simulate;
pub mod demo;
pub mod fixture;
pub mod grasp;
pub mod jamming;
pub mod manipulate;
pub mod mobility;
pub mod part;
pub mod robots;
pub mod schema;
pub mod simulate;
pub mod view;
