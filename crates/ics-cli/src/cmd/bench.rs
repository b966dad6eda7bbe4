//! `ics bench`: time the planners on the thesis's test cases, measured as
//! ratios within one run (the machine is shared and noisy).

use clap::Subcommand;

/// Benchmarks.
#[derive(Subcommand, Debug)]
pub enum BenchCommand {
    /// Table 4.1: grasps, candidates and run time per pruning mode, K = 3..7
    Grasp(super::bench_grasp::GraspBench),
    /// §4.4.3, §4.5: reach of in-hand manipulation per part, grid and model; capture-graph timing
    Manipulate(super::bench_manipulate::ManipulateBench),
    /// Table 3.1: fixture candidates per pruning mode, and complete enumerations, K = 3..6
    Fixture(super::bench_fixture::FixtureBench),
    /// §3.4.3: the eigen pose solver against homotopy continuation (and PHCpack with --phc)
    Pose(super::bench_fixture::PoseBench),
    /// Ch. 6: MICaD time per edge triple, navigation of the demo scene and of the same scene with 1,000 obstacle edges
    Robots(super::bench_robots::RobotsBench),
    /// Issue 11: physics checks at full sample counts (gripper closings, robot plans, jam table)
    Simulate(super::bench_simulate::SimulateBench),
    /// Loading real-size meshes: a 1M-triangle CAD-like STL (target < 5 s)
    Load(super::bench_load::LoadBench),
    /// Serialization throughput of the typed results (JSON and JSONL)
    Output(super::bench_output::OutputBench),
    /// Ch. 7: jamming ranges by closed form, quartic and LP, the sweeps of §7.4, the four-robot search
    Jamming(super::bench_jamming::JammingBench),
}

pub fn run(c: BenchCommand) -> anyhow::Result<()> {
    match c {
        BenchCommand::Grasp(a) => super::bench_grasp::run(a),
        BenchCommand::Manipulate(a) => super::bench_manipulate::manipulate(a),
        BenchCommand::Fixture(a) => super::bench_fixture::fixture(a),
        BenchCommand::Pose(a) => super::bench_fixture::pose(a),
        BenchCommand::Robots(a) => super::bench_robots::robots(a),
        BenchCommand::Simulate(a) => super::bench_simulate::simulate(a),
        BenchCommand::Load(a) => super::bench_load::run(a),
        BenchCommand::Output(a) => super::bench_output::run(a),
        BenchCommand::Jamming(a) => super::bench_jamming::jamming(a),
    }
}
