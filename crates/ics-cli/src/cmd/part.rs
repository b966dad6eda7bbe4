//! `ics part`: show and list parts.

use crate::outln;
use crate::text::printable;
use clap::{Args, Subcommand};
use ics_core::report::{PartReport, PartShow};
use ics_io::{library, Part};

/// Part commands.
#[derive(Subcommand, Debug)]
pub enum PartCommand {
    /// Show a part: its vertices, faces and inward normals
    Show(ShowArgs),
    /// List the built-in parts
    List(ListArgs),
}

/// Arguments of `ics part show`.
#[derive(Args, Debug)]
pub struct ShowArgs {
    /// A built-in name (see `ics part list`) or a .off/.obj/.stl/.json file
    pub part: String,
    /// Print JSON (documented in docs/json.md)
    #[arg(long)]
    pub json: bool,
}

/// Arguments of `ics part list`.
#[derive(Args, Debug)]
pub struct ListArgs {
    /// Print JSON
    #[arg(long)]
    pub json: bool,
}

pub fn run(c: PartCommand) -> anyhow::Result<()> {
    match c {
        PartCommand::Show(a) => show(a),
        PartCommand::List(a) => list(a),
    }
}

fn show(a: ShowArgs) -> anyhow::Result<()> {
    let part = ics_io::load_part(&a.part)?;
    if a.json {
        let report = match &part {
            Part::Polyhedron { name, solid } => PartReport::polyhedron(name, solid),
            Part::Polygon { name, polygon } => PartReport::polygon(name, polygon),
        };
        return crate::out::print_json("part show", &PartShow { part: report });
    }
    match &part {
        Part::Polyhedron { name, solid } => {
            outln!(
                "{}: convex polyhedron, {} vertices, {} faces",
                printable(name),
                solid.vertices().len(),
                solid.face_count()
            )?;
            outln!(
                "volume {:.6}, diameter {:.6}",
                solid.volume(),
                solid.diameter()
            )?;
            for f in 0..solid.face_count() {
                let n = solid.normal(f);
                outln!(
                    "  face {f:>2}: vertices {:?}, inward normal ({:+.4}, {:+.4}, {:+.4}), area {:.4}",
                    solid.face(f),
                    n.x + 0.0,
                    n.y + 0.0,
                    n.z + 0.0,
                    solid.face_area(f)
                )?;
            }
        }
        Part::Polygon { name, polygon } => {
            outln!(
                "{}: convex polygon, {} vertices",
                printable(name),
                polygon.len()
            )?;
            outln!(
                "area {:.6}, diameter {:.6}",
                polygon.area(),
                polygon.diameter()
            )?;
            for k in 0..polygon.len() {
                let (a, b) = polygon.edge(k);
                let n = polygon.edge_normal(k);
                outln!(
                    "  edge {k}: ({:.4}, {:.4}) -> ({:.4}, {:.4}), inward normal ({:+.4}, {:+.4})",
                    a.x,
                    a.y,
                    b.x,
                    b.y,
                    n.x + 0.0,
                    n.y + 0.0
                )?;
            }
        }
    }
    Ok(())
}

fn list(a: ListArgs) -> anyhow::Result<()> {
    if a.json {
        crate::out::print_json("part list", &library::PartList::builtins())?;
    } else {
        for b in library::BUILTINS {
            outln!("{:<14} {:<11} {}", b.name, b.kind, b.description)?;
        }
    }
    Ok(())
}
