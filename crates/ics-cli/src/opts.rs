//! Argument groups shared by several commands. Defaults come from the
//! library's `Default` impls, never from literals repeated here.

use crate::bad_input;
use clap::Args;
use ics_gripper::GripperParams;

/// The pin-array gripper (thesis §4.3): `ics grasp`, `ics manipulate`.
#[derive(Args, Debug, Clone)]
pub struct GripperOpts {
    /// K: the top plate has K×K pin holes
    #[arg(long, default_value_t = GripperParams::default().grid)]
    pub grid: usize,
    /// H: number of discrete pin heights
    #[arg(long, default_value_t = GripperParams::default().heights)]
    pub heights: usize,
    /// Hole spacing, in the part's units
    #[arg(long, default_value_t = GripperParams::default().pitch)]
    pub pitch: f64,
    /// Height increment of a pin, in the part's units
    #[arg(long, default_value_t = GripperParams::default().height_step)]
    pub height_step: f64,
    /// Radius of the spherical pin tips, in the part's units (less than half the pitch)
    #[arg(long, default_value_t = GripperParams::default().pin_radius)]
    pub pin_radius: f64,
}

impl GripperOpts {
    /// Validated gripper parameters (exit 2 naming the problem).
    pub fn params(&self) -> anyhow::Result<GripperParams> {
        let p = GripperParams {
            grid: self.grid,
            heights: self.heights,
            pitch: self.pitch,
            height_step: self.height_step,
            pin_radius: self.pin_radius,
            ..Default::default()
        };
        if let Err(e) = p.validate() {
            bad_input!("{e}");
        }
        Ok(p)
    }
}

/// `--quiet`: no progress bar on stderr.
#[derive(Args, Debug, Clone, Copy)]
pub struct QuietOpt {
    /// No progress bar
    #[arg(long)]
    pub quiet: bool,
}

/// Parse `--FLAG a,b,...`: exactly `N` comma-separated finite numbers
/// (`form` names them in the error, e.g. `x,y,θ`).
pub fn parse_reals<const N: usize>(s: &str, flag: &str, form: &str) -> anyhow::Result<[f64; N]> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    if parts.len() != N {
        bad_input!("--{flag}: expected {form}, got '{s}'");
    }
    let mut v = [0.0; N];
    for (k, p) in parts.iter().enumerate() {
        v[k] = match p.parse::<f64>() {
            Ok(x) if x.is_finite() => x,
            _ => bad_input!("--{flag}: '{p}' is not a number"),
        };
    }
    Ok(v)
}
