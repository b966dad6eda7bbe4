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
//! * [`bounds`]: exact rules computed per assignment (orientation cone,
//!   vertical offsets, margin bounds).
//! * [`invariants`]: rules G and U, rigid invariants of the locator centres
//!   and the up direction read off them.
//! * [`symmetry`]: the quarter turns and the plate flip of the device.
//! * [`work`]: units of work, cost estimates, shards.
//! * [`engine`]: planning and the streaming parallel run.
//! * [`enumerate`]: pose checks and the whole algorithm.
//! * [`report`]: the typed results (`ics fixture`, shard files).
//! * [`verify`]: an independent re-check of a fixture.
//! * [`planted`]: random pose problems with a known solution.

pub mod assignment;
pub mod bounds;
pub mod candidates;
pub mod engine;
pub mod enumerate;
pub mod faces;
pub mod fixture;
pub mod invariants;
pub mod params;
pub mod planted;
pub mod pose;
pub mod report;
pub mod symmetry;
pub mod system;
pub mod verify;
pub mod work;

pub use assignment::{Assignment, TypeSelection};
pub use engine::{execute, plan, Plan, RunOptions, RunOutcome, StopReason};
pub use enumerate::{
    all_fixtures, enumerate_fixtures, enumerate_fixtures_cancellable, FixtureCounts, FixtureSet,
    SearchOptions,
};
pub use fixture::{Fixture, Locator};
pub use ics_core::Pruning;
pub use params::{FixtureError, FixtureParams, FixtureType};
pub use report::{DeviceReport, FixtureEntry, FixtureReport, ShardHeader, ShardTrailer};
pub use work::Shard;
