//! The parameter sweeps of thesis §7.4 (Figs. 7.10–7.12): the jamming range
//! against the push direction, the robot radius, or the force ratio F/W.

use crate::error::{FrictionError, Parameter};
use crate::problem::JammingProblem;
use crate::range::{Method, Saturation};
use crate::setting::JammingSetting;
use ics_core::math::Real;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// Points of a sweep by default (thesis §7.4, Figs. 7.10–7.12:
/// `ics jamming --sweep --steps`, the Python module's `steps=`).
pub const DEFAULT_STEPS: usize = 200;

/// What a sweep varies.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "kebab-case")]
pub enum SweepParameter {
    /// The push direction (absolute, radians) — Fig. 7.10.
    Direction,
    /// The robot radius (the ch. 5 grasp is recomputed for each) — Fig. 7.11.
    Radius,
    /// `F/W` (support friction) — Fig. 7.12.
    ForceRatio,
}

impl SweepParameter {
    /// All of them.
    pub const ALL: [SweepParameter; 3] = [
        SweepParameter::Direction,
        SweepParameter::Radius,
        SweepParameter::ForceRatio,
    ];
    /// The name used on the command line and in JSON.
    pub fn name(&self) -> &'static str {
        match self {
            SweepParameter::Direction => "direction",
            SweepParameter::Radius => "radius",
            SweepParameter::ForceRatio => "force-ratio",
        }
    }
}

impl fmt::Display for SweepParameter {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for SweepParameter {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        SweepParameter::ALL
            .into_iter()
            .find(|p| p.name() == s)
            .ok_or_else(|| {
                format!("unknown sweep '{s}' (expected direction, radius or force-ratio)")
            })
    }
}

/// One row of a sweep.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct SweepRow {
    /// The parameter's value (direction in radians, radius in the
    /// polygon's units, F/W plain).
    pub parameter: Real,
    /// θ′.
    pub theta_cw: Real,
    /// θ″.
    pub theta_ccw: Real,
    /// How the row was computed.
    pub method: Method,
    /// Sides that reach the maximum ICS orientation range.
    pub saturated: Saturation,
}

/// `steps` values evenly spaced from `from` to `to` (both included).
pub fn values(from: Real, to: Real, steps: usize) -> Result<Vec<Real>, FrictionError> {
    if !(from.is_finite() && to.is_finite()) {
        return Err(FrictionError::invalid(
            Parameter::Sweep,
            "the sweep range must be finite",
        ));
    }
    if !(2..=100_000).contains(&steps) {
        return Err(FrictionError::invalid(
            Parameter::Sweep,
            format!("a sweep needs 2 to 100000 steps (got {steps})"),
        ));
    }
    Ok((0..steps)
        .map(|k| from + (to - from) * k as Real / (steps - 1) as Real)
        .collect())
}

/// The jamming range of `base` with `parameter` set to each of `values`
/// (thesis §7.4). A force-ratio sweep uses the base's support (centre of
/// pressure, n-gon) or the defaults.
///
/// ```
/// use ics_friction::cases::unit_triangle;
/// use ics_friction::sweep::{sweep, values, SweepParameter};
/// let base = unit_triangle(0.0, 10f64.to_radians());
/// let rows = sweep(&base, SweepParameter::Radius, &values(0.0, 0.2, 5).unwrap()).unwrap();
/// // A larger radius gives a smaller range (§7.3.2).
/// assert!(rows.windows(2).all(|w| w[1].theta_ccw < w[0].theta_ccw));
/// ```
pub fn sweep(
    base: &JammingSetting,
    parameter: SweepParameter,
    values: &[Real],
) -> Result<Vec<SweepRow>, FrictionError> {
    sweep_with_progress(base, parameter, values, &mut |_, _| {})
}

/// [`sweep`], calling `progress(done, total)` after each row (for a progress
/// bar; the rows are the same).
pub fn sweep_with_progress(
    base: &JammingSetting,
    parameter: SweepParameter,
    values: &[Real],
    progress: &mut dyn FnMut(usize, usize),
) -> Result<Vec<SweepRow>, FrictionError> {
    let mut out = Vec::with_capacity(values.len());
    for (i, &x) in values.iter().enumerate() {
        progress(i, values.len());
        let s = match parameter {
            SweepParameter::Direction => base.clone().with_direction(x),
            SweepParameter::Radius => base.clone().with_radius(x)?,
            SweepParameter::ForceRatio => {
                let mut s = base.clone().with_force_ratio(x);
                if let (Some(b), Some(n)) = (base.support, s.support.as_mut()) {
                    n.pressure_centre = b.pressure_centre;
                    n.polygon_sides = b.polygon_sides;
                }
                s
            }
        };
        let r = JammingProblem::new(&s)?.range()?;
        out.push(SweepRow {
            parameter: x,
            theta_cw: r.theta_cw,
            theta_ccw: r.theta_ccw,
            method: r.method,
            saturated: r.saturated,
        });
    }
    progress(values.len(), values.len());
    Ok(out)
}

/// The rows as CSV (`parameter,theta_cw,theta_ccw,method`, radians, full
/// precision).
pub fn csv(rows: &[SweepRow]) -> String {
    let mut s = String::from("parameter,theta_cw,theta_ccw,method\n");
    for r in rows {
        let m = match r.method {
            Method::ClosedForm => "closed_form",
            Method::Quartic => "quartic",
            Method::Lp => "lp",
        };
        s.push_str(&format!(
            "{},{},{},{m}\n",
            r.parameter, r.theta_cw, r.theta_ccw
        ));
    }
    s
}
