//! # ics-friction
//!
//! Jamming of push grasps under Coulomb friction (thesis chapter 7).
//!
//! Three disc robots grasp a polygon as in chapter 5: robots 1 and 2 stay
//! at their immobilizing positions, robot 0 pushes along a line. With
//! friction at the contacts (half-cone angle α_f) the polygon may stop in
//! equilibrium before it is immobilized: it *jams*. This crate computes
//!
//! * the **jamming range** [θ′, θ″] of orientations where a three-contact
//!   equilibrium exists ([`jamming_range`], §7.3): in closed form for point
//!   robots, by the quartic of §7.3.2 for discs, and with friction against
//!   the supporting plane by LP and bisection (§7.3.3), with the n-gon
//!   error bound;
//! * the **sweeps** of §7.4 ([`sweep`]);
//! * the **four-robot strategy** of §7.5 ([`four`]): two pushers near the
//!   ends of the grasped edge, the check that no three-contact
//!   configuration along the push is in equilibrium, the search over
//!   placements and the plan.
//!
//! Everything is in the polygon frame with the immobilized pose at the
//! identity: θ is the polygon's orientation relative to the immobilized
//! one. [`sample`] is the brute force the tests compare against.

pub mod cases;
pub mod closed;
pub mod equilibrium;
pub mod error;
pub mod four;
pub mod problem;
pub mod range;
pub mod report;
pub mod sample;
pub mod setting;
pub mod sweep;
pub mod trig;

pub use closed::{ConeEdges, EdgeBounds, RuleCheck};
pub use error::{FrictionError, Parameter};
pub use problem::{JammingProblem, ThreeContact};
pub use range::{jamming_range, JammingRange, LpBracket, Method, Saturation, W0Range};
pub use setting::{JammingSetting, Support, DEFAULT_POLYGON_SIDES, DEFAULT_TOLERANCE};
