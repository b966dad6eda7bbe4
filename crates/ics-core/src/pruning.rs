//! Candidate pruning modes shared by the fixture and gripper planners (the
//! N, S and P+S columns of Tables 3.1 and 4.1).

use serde::{Deserialize, Serialize};

/// How candidate finger (locator or pin) positions are generated. Every
/// mode returns the same solutions; they differ in how many candidates
/// reach the final checks.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum Pruning {
    /// N: every grid position.
    None,
    /// S: positions inside the shells bounded by the min and max distances
    /// between the (projected) faces.
    Shells,
    /// P+S: shells between the *sub-faces* that can take part in an
    /// equilibrium (LP feasibility and polytope projection, §3.4.1).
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
