//! Candidate pruning modes shared by the fixture and gripper planners (the
//! N, S and P+S columns of Tables 3.1 and 4.1).

use serde::{Deserialize, Serialize};
use std::fmt;
use std::str::FromStr;

/// How candidate finger (locator or pin) positions are generated. Every
/// mode returns the same solutions; they differ in how many candidates
/// reach the final checks.
#[derive(
    Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize, schemars::JsonSchema,
)]
#[serde(rename_all = "lowercase")]
pub enum Pruning {
    /// N: every grid position.
    None,
    /// S: positions inside the shells bounded by the min and max distances
    /// between the (projected) faces.
    Shells,
    /// P+S: shells between the *sub-faces* that can take part in an
    /// equilibrium (LP feasibility and polytope projection, §3.4.1). The
    /// default.
    #[default]
    Full,
}

impl Pruning {
    /// All modes, N first.
    pub const ALL: [Pruning; 3] = [Pruning::None, Pruning::Shells, Pruning::Full];
    /// The CLI name: `none`, `shells` or `full`.
    ///
    /// ```
    /// assert_eq!(ics_core::Pruning::Full.name(), "full");
    /// ```
    pub fn name(&self) -> &'static str {
        match self {
            Pruning::None => "none",
            Pruning::Shells => "shells",
            Pruning::Full => "full",
        }
    }
}

impl fmt::Display for Pruning {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}

impl FromStr for Pruning {
    type Err = String;
    /// Parse a CLI name (`none`, `shells`, `full`; also `N`, `S`, `P+S`).
    ///
    /// ```
    /// use ics_core::Pruning;
    /// assert_eq!("shells".parse::<Pruning>(), Ok(Pruning::Shells));
    /// assert_eq!("P+S".parse::<Pruning>(), Ok(Pruning::Full));
    /// assert!("fast".parse::<Pruning>().is_err());
    /// ```
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        match s.to_ascii_lowercase().as_str() {
            "none" | "n" => Ok(Pruning::None),
            "shells" | "s" => Ok(Pruning::Shells),
            "full" | "p+s" => Ok(Pruning::Full),
            _ => Err(format!(
                "unknown pruning mode '{s}': expected none (N), shells (S) or full (P+S)"
            )),
        }
    }
}
