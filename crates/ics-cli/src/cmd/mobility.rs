//! `ics mobility`: classify a body's mobility under finger contacts
//! (thesis ch. 2, §3.3) from a contact file.

use crate::outln;
use clap::Args;
use ics_core::mobility::{classify2, classify3, MobilityReport};
use ics_core::Tolerances;
use ics_io::ContactCase;
use std::path::PathBuf;

/// Arguments of `ics mobility`.
#[derive(Args, Debug)]
pub struct MobilityArgs {
    /// A contact file: {"dimension": 2|3, "contacts": [{"point": [..], "normal": [..], "radius": r}, ...]};
    /// normals are the body's inward normals (see data/cases/ch2/)
    pub file: PathBuf,
    /// Print JSON (documented in docs/json.md)
    #[arg(long)]
    pub json: bool,
}

pub fn run(a: MobilityArgs) -> anyhow::Result<()> {
    let file = a.file.display().to_string();
    let tol = Tolerances::default();
    let report = match ics_io::load_contact_case(&a.file)? {
        ContactCase::Planar(c) => MobilityReport::planar(&file, &c, &classify2(&c, &tol)),
        ContactCase::Spatial(c) => MobilityReport::spatial(&file, &c, &classify3(&c, &tol)),
    };
    if a.json {
        return crate::out::print_json("mobility", &report);
    }
    outln!("{}: {:?}", crate::text::printable(&file), report.mobility)?;
    let v = ics_core::output::to_value(&report)?;
    for (k, x) in v.as_object().into_iter().flatten() {
        if !matches!(k.as_str(), "file" | "mobility") {
            outln!("  {k}: {x}")?;
        }
    }
    Ok(())
}
