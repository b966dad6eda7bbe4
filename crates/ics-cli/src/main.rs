//! `ics`: the command-line front end of inescapable.
//!
//! Exit codes: 0 success, 1 internal failure (including a failed write to
//! stdout), 2 bad input (unreadable or invalid files, bad arguments, output
//! paths that cannot be written; found before computing), 3 no solution
//! (a planner found no plan). Errors go to stderr.

mod cmd;
mod error;
mod opts;
mod out;
mod progress;
mod report;
mod schema;
mod shared;
mod text;
mod viewer;

use clap::{Parser, Subcommand};

/// Plans how to hold parts and move them with guarantees (second-order
/// immobility and inescapable configuration-space regions).
#[derive(Parser, Debug)]
#[command(name = "ics", version, about, long_about = None, propagate_version = true)]
struct Cli {
    /// Refuse part, obstacle and case files larger than BYTES (default 1 GiB)
    #[arg(long, global = true, value_name = "BYTES", default_value_t = ics_io::limits::DEFAULT_MAX_FILE_BYTES)]
    max_file_size: u64,
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand, Debug)]
enum Command {
    /// Show or list parts (built-in or from OFF/OBJ/STL/JSON files)
    #[command(subcommand)]
    Part(cmd::part::PartCommand),
    /// Classify the mobility of a body under given finger contacts
    Mobility(cmd::mobility::MobilityArgs),
    /// Enumerate every four-locator immobilizing fixture on the two-plate device (thesis ch. 3)
    Fixture(cmd::fixture::FixtureArgs),
    /// Enumerate every immobilizing grasp of the pin-array gripper (thesis §4.3)
    Grasp(cmd::grasp::GraspArgs),
    /// Plan in-hand manipulation with the gripper over the capture graph (thesis §4.4)
    Manipulate(cmd::manipulate::ManipulateArgs),
    /// Three disc robots: grasp, cage and manipulate a polygon (thesis ch. 5)
    #[command(subcommand)]
    Robots(cmd::robots::RobotsCommand),
    /// Jamming of push grasps under Coulomb friction, and jam-free grasping with four robots (thesis ch. 7)
    Jamming(cmd::jamming::JammingArgs),
    /// Check a planner's result in a physics engine (rapier): grasps, in-hand plans, robot plans, jamming
    Simulate(cmd::simulate::SimulateArgs),
    /// Time the planners against the thesis's tables
    #[command(subcommand)]
    Bench(cmd::bench::BenchCommand),
    /// Run every capability on the built-in parts and write an HTML report
    Demo(cmd::demo::DemoArgs),
    /// Print or write the JSON Schemas of the commands' output (docs/schema/)
    Schema(cmd::schema::SchemaArgs),
    /// Write the interactive offline viewer (3D, animated plans, ICS slices) for --json results
    View(cmd::view::ViewArgs),
}

fn run(cli: Cli) -> anyhow::Result<()> {
    ics_io::limits::set_max_file_bytes(cli.max_file_size);
    match cli.command {
        Command::Part(c) => cmd::part::run(c),
        Command::Mobility(a) => cmd::mobility::run(a),
        Command::Fixture(a) => cmd::fixture::run(a),
        Command::Grasp(a) => cmd::grasp::run(a),
        Command::Manipulate(a) => cmd::manipulate::run(a),
        Command::Robots(c) => cmd::robots::run(c),
        Command::Jamming(a) => cmd::jamming::run(a),
        Command::Simulate(a) => cmd::simulate::run_cmd(a),
        Command::Bench(c) => cmd::bench::run(c),
        Command::Demo(a) => cmd::demo::run(a),
        Command::Schema(a) => cmd::schema::run(a),
        Command::View(a) => cmd::view::run(a),
    }
}

fn main() {
    out::install_signal_handlers();
    std::panic::set_hook(Box::new(|info| {
        let msg = info.to_string();
        // `ics ... | head`: the reader went away; stop quietly.
        if msg.contains("Broken pipe") {
            std::process::exit(0);
        }
        // A `println!` that could not write (e.g. stdout on a full disk).
        if let Some(i) = msg.find("failed printing to stdout") {
            eprintln!(
                "error: cannot write to stdout{}",
                &msg[i + 25..].lines().next().unwrap_or("")
            );
            std::process::exit(1);
        }
        eprintln!("ics: internal error: {info}");
        eprintln!("This is a bug in ics; please report it with the command that triggered it.");
        std::process::exit(1);
    }));
    let cli = Cli::parse();
    if let Err(e) = run(cli) {
        eprintln!("error: {e:#}");
        std::process::exit(error::exit_code(&e));
    }
}
