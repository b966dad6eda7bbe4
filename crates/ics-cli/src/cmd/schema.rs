//! `ics schema`: print or write the JSON Schemas of the commands' output.

use crate::outln;
use clap::Args;
use std::path::PathBuf;

/// Arguments of `ics schema`.
#[derive(Args, Debug)]
pub struct SchemaArgs {
    /// Print the schema of this command's output (e.g. grasp, "robots plan"); all names without it
    pub command: Option<String>,
    /// Write every schema into the folder DIR (one COMMAND.json each)
    #[arg(long, value_name = "DIR", conflicts_with = "check")]
    pub out: Option<PathBuf>,
    /// Compare every schema with the files in DIR; exit 1 listing the differences
    #[arg(long, value_name = "DIR")]
    pub check: Option<PathBuf>,
}

pub fn run(a: SchemaArgs) -> anyhow::Result<()> {
    let all = crate::schema::all();
    if let Some(dir) = &a.check {
        let mut bad = Vec::new();
        for (name, s) in &all {
            let p = dir.join(format!("{name}.json"));
            match std::fs::read_to_string(&p) {
                Ok(t) if t == crate::schema::text(s) => {}
                Ok(_) => bad.push(format!("{} differs", p.display())),
                Err(e) => bad.push(format!("{}: {e}", p.display())),
            }
        }
        if let Ok(rd) = std::fs::read_dir(dir) {
            for e in rd.flatten() {
                let n = e.file_name().to_string_lossy().to_string();
                if let Some(stem) = n.strip_suffix(".json") {
                    if !all.iter().any(|(k, _)| *k == stem) {
                        bad.push(format!(
                            "{} is not the schema of any command",
                            e.path().display()
                        ));
                    }
                }
            }
        }
        if !bad.is_empty() {
            anyhow::bail!(
                "the schemas in {} are out of date (run `ics schema --out {}`):\n  {}",
                dir.display(),
                dir.display(),
                bad.join("\n  ")
            );
        }
        return outln!("{} schemas match {}", all.len(), dir.display());
    }
    if let Some(dir) = &a.out {
        let out = crate::out::OutDir::prepare(dir)?;
        for (name, s) in &all {
            out.write(&format!("{name}.json"), crate::schema::text(s))?;
        }
        out.commit()?;
        return outln!("wrote {} schemas to {}", all.len(), dir.display());
    }
    match &a.command {
        Some(c) => {
            let stem = c.trim().replace(' ', "-");
            match all.iter().find(|(k, _)| *k == stem) {
                Some((_, s)) => crate::out::write_stdout(&crate::schema::text(s)),
                None => crate::bad_input!(
                    "no schema for '{c}': known: {}",
                    all.iter()
                        .map(|(k, _)| k.replace('-', " "))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            }
        }
        None => {
            for (k, _) in &all {
                outln!("{}", k.replace('-', " "))?;
            }
            Ok(())
        }
    }
}
