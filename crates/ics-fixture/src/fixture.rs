//! A four-locator immobilizing fixture.

use crate::params::FixtureType;
use ics_core::math::{Point3, Pose3, Real};
use serde::{Deserialize, Serialize};

/// A locator: its plate (1 or 2), hole `cell` and height index, relative
/// to locator 1 (plate 1, cell [0, 0], height 0).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct Locator {
    /// 1 or 2.
    pub plate: u8,
    /// `[column, row]`.
    pub cell: [i64; 2],
    /// Height index.
    pub height: i64,
}

/// An immobilizing fixture (§3.4): four locators, the plate separation and
/// the part's pose. World frame: plate 1 at z = 0, plate 2 at z = δ facing
/// down; a plate-1 locator of height h has its centre at z = h·step, a
/// plate-2 locator at z = δ − h·step.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Fixture {
    /// Type I or II.
    pub kind: FixtureType,
    /// The faces touched: plate-1 faces in increasing order, then plate-2
    /// faces in increasing order.
    pub faces: [usize; 4],
    /// The locators, in the order of `faces`.
    pub locators: [Locator; 4],
    /// Locator sphere centres (world).
    pub locator_centers: [Point3; 4],
    /// δ.
    pub plate_separation: Real,
    /// The pose (part → world).
    pub pose: Pose3,
    /// Contact points on the part's surface (world frame).
    pub contacts: [Point3; 4],
    /// Equilibrium weights (sum 1).
    pub equilibrium_weights: [Real; 4],
    /// Minus the largest eigenvalue of `K = Σ λ_i K_i` (eq. 3.2): positive
    /// for an immobilizing fixture, larger is better (length units).
    pub immobility_margin: Real,
    /// Whether the spring model of §3.3.2 is stable (`F + S` positive
    /// definite).
    pub stable: bool,
    /// Largest residual of the pose equations after polishing.
    pub residual: Real,
}
