//! # ics-fixture
//!
//! Modular fixtures (thesis ch. 3): two parallel plates with holes on a
//! K×K grid and a continuous separation δ, and four spherical locators of
//! radius `r`, each with one of H heights. Type I puts two locators on each
//! plate, type II three on the first plate and one on the second.
//!
//! * [`faces`]: essential equilibrium of face quadruples, the equilibrium
//!   polytope and its sub-faces (§3.4.1).
//! * [`assignment`]: quadruples split between the plates.
//! * [`candidates`]: locator configurations by shell scan conversion
//!   (§3.4.2).
//! * [`pose`]: the pose of a part touching four locators, by a 4×4
//!   generalized eigenproblem (at most four real poses).
//! * [`system`]: the thesis's degree-64 formulation (§3.4.3), solved by
//!   homotopy continuation, as the reference.
//! * [`enumerate`]: the whole algorithm, in parallel.
//! * [`verify`]: an independent re-check of a fixture.
//! * [`planted`]: random pose problems with a known solution.

pub mod assignment;
pub mod candidates;
pub mod enumerate;
pub mod faces;
pub mod fixture;
pub mod params;
pub mod planted;
pub mod pose;
pub mod system;
pub mod verify;

pub use assignment::{Assignment, TypeSelection};
pub use enumerate::{
    all_fixtures, enumerate_fixtures, enumerate_fixtures_cancellable, FixtureCounts, FixtureSet,
    SearchOptions,
};
pub use fixture::{Fixture, Locator};
pub use ics_core::Pruning;
pub use params::{FixtureError, FixtureParams, FixtureType};
