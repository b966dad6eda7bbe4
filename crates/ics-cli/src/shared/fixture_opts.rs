//! The modular fixturing device (thesis ch. 3) on the command line:
//! `ics fixture` and `ics bench fixture`. Defaults come from
//! `FixtureParams::default()`.

use crate::bad_input;
use clap::Args;
use ics_fixture::FixtureParams;

/// Device options.
#[derive(Args, Debug, Clone)]
pub struct FixtureOpts {
    /// K: each plate has K×K holes
    #[arg(long, default_value_t = FixtureParams::default().grid)]
    pub grid: usize,
    /// H: number of discrete locator heights
    #[arg(long, default_value_t = FixtureParams::default().heights)]
    pub heights: usize,
    /// Hole spacing, in the part's units
    #[arg(long, default_value_t = FixtureParams::default().pitch)]
    pub pitch: f64,
    /// Height increment of a locator, in the part's units
    #[arg(long, default_value_t = FixtureParams::default().height_step)]
    pub height_step: f64,
    /// Radius of the spherical locator tips, in the part's units (less than half the pitch)
    #[arg(long, default_value_t = FixtureParams::default().locator_radius)]
    pub locator_radius: f64,
}

impl FixtureOpts {
    /// Validated device parameters (exit 2 naming the problem).
    pub fn params(&self) -> anyhow::Result<FixtureParams> {
        let p = FixtureParams {
            grid: self.grid,
            heights: self.heights,
            pitch: self.pitch,
            height_step: self.height_step,
            locator_radius: self.locator_radius,
            ..FixtureParams::default()
        };
        if let Err(e) = p.validate() {
            bad_input!("{e}");
        }
        Ok(p)
    }
}
