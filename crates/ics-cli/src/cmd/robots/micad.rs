//! `ics robots micad` (thesis §6.2).

use super::{load, parse_edges, user};
use crate::out::OutDir;
use crate::{no_solution, outln};
use clap::Args;
use ics_core::math::Real;
use ics_robots::micad::{all_micads, micad};
use ics_robots::report::{MicadCounts, MicadReport, MicadSummary, RobotsParams, TripleSummary};
use std::path::PathBuf;
use std::time::Instant;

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
    let t0 = Instant::now();
    let (m, triples) = match edges {
        Some(e) => (micad(&poly, a.robot_radius, e).map_err(user)?, None),
        None => {
            let all = all_micads(&poly, a.robot_radius);
            let Some(best) = all.iter().find_map(|t| t.micad.as_ref().ok()).cloned() else {
                no_solution!(
                    "no edge triple of {name} has capture discs for robots of radius {}",
                    a.robot_radius
                );
            };
            (best, Some(all))
        }
    };
    let seconds = t0.elapsed().as_secs_f64();
    let counts = match &triples {
        Some(t) => MicadCounts {
            triples: t.len(),
            with_discs: t.iter().filter(|x| x.micad.is_ok()).count(),
        },
        None => MicadCounts {
            triples: 1,
            with_discs: 1,
        },
    };
    let report = MicadReport {
        part: ics_core::report::PartReport::polygon(&name, &poly),
        robots: RobotsParams {
            robot_radius: a.robot_radius,
        },
        micad: MicadSummary::of(&m),
        triples: triples
            .as_ref()
            .map(|t| t.iter().map(TripleSummary::of).collect()),
        counts,
        seconds,
    };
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
