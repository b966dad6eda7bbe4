//! `ics robots micad` (thesis §6.2).

use super::{load, parse_edges, user};
use crate::out::OutDir;
use crate::outln;
use clap::Args;
use ics_core::math::Real;
use ics_robots::report::MicadReport;
use std::path::PathBuf;

/// Arguments of `ics robots micad`.
#[derive(Args, Debug)]
pub struct MicadArgs {
    /// A built-in polygon (see `ics part list`) or a JSON file {"vertices": [[x,y],...]}
    pub polygon: String,
    /// Robot radius, in the polygon's units
    #[arg(long)]
    pub robot_radius: Real,
    /// The three edges `a,b,c`; default: every edge triple, the best one reported in full
    #[arg(long)]
    pub edges: Option<String>,
    /// Print JSON (documented in docs/json.md)
    #[arg(long)]
    pub json: bool,
    /// Write micads.svg (Fig. 6.13) and envelope.svg into the folder DIR
    #[arg(long, value_name = "DIR")]
    pub svg: Option<PathBuf>,
}

pub fn run(a: MicadArgs) -> anyhow::Result<()> {
    let edges = a.edges.as_deref().map(parse_edges).transpose()?;
    let (name, poly) = load(&a.polygon, a.robot_radius)?;
    let svg = a.svg.as_deref().map(OutDir::prepare).transpose()?;
    let (report, m) = MicadReport::compute(&name, &poly, a.robot_radius, edges).map_err(user)?;
    if let Some(dir) = svg {
        let title = format!(
            "{}: MICaDs of edges {:?}",
            crate::text::printable(&name),
            m.edges
        );
        dir.write("micads.svg", ics_viz::robots_ch6::micad_svg(&m, &title))?;
        dir.write(
            "envelope.svg",
            ics_viz::robots_ch6::envelope_svg(&m, &format!("{title}: envelope")),
        )?;
        let path = dir.commit()?;
        if !a.json {
            outln!("wrote {}/micads.svg and envelope.svg", path.display())?;
        }
    }
    if a.json {
        return crate::out::print_json("robots micad", &report);
    }
    outln!(
        "{}: MICaDs of edges {:?} for robots of radius {}: radius {:.6} ({:?} contact{})",
        crate::text::printable(&name),
        m.edges,
        a.robot_radius,
        m.radius,
        m.case,
        if m.lemma5_root { ", Lemma 5 root" } else { "" }
    )?;
    for i in 0..3 {
        outln!(
            "  disc {i}: centre ({:.4}, {:.4}), touching edge {} at ({:.4}, {:.4})",
            m.centers[i].x,
            m.centers[i].y,
            m.edges[i],
            m.immobilizing[i].x,
            m.immobilizing[i].y
        )?;
    }
    if let Some(t) = &report.triples {
        outln!(
            "  {} triples ({} with discs):",
            t.len(),
            report.counts.with_discs
        )?;
        for x in t {
            match (x.radius, x.case) {
                (Some(r), Some(c)) => outln!("    {:?}: {:.6} ({:?})", x.edges, r, c)?,
                _ => outln!("    {:?}: none", x.edges)?,
            }
        }
    }
    Ok(())
}
