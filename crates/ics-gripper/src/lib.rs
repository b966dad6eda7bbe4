//! # ics-gripper
//!
//! The reconfigurable gripper of thesis chapter 4: a bare bottom plate, a
//! top plate carrying a K×K grid of pins with H discrete heights, and a
//! continuous jaw separation δ. A part is held by three pin tips (spheres of
//! radius `pin_radius`) on three faces and by one face resting on the
//! bottom plate.
//!
//! * [`enumerate_grasps`]: every immobilizing grasp (§4.3), with the three
//!   pruning modes of Table 4.1.
//! * [`ContactSinusoid`]: the contact sinusoid `E(δ, θ) = δ − A cos(θ − α) − B`
//!   (eq. 4.4).
//! * [`verify_grasp`]: an independent re-check of a grasp from the 3D
//!   geometry.
//!
//! Model (as in the thesis): only the pin tips touch the part; pin rods and
//! the top plate are not modelled. The plate's reaction must fall inside
//! the bottom face (non-negative weights on its vertices), tips stay out of
//! the bottom plate, two pins never share a hole, and a contact exactly on
//! a face's edge counts as inside the face.
//!
//! ```
//! use ics_gripper::{enumerate_grasps, GripperParams, Pruning};
//! let part = ics_core::shapes::builtin_tetrahedron();
//! let params = GripperParams { grid: 4, heights: 6, ..GripperParams::default() };
//! let out = enumerate_grasps(&part, &params, Pruning::Full, &|_| {}).unwrap();
//! assert!(!out.grasps.is_empty());
//! assert!(out.grasps.iter().all(|g| g.immobility_margin > 0.0));
//! ```

mod caged;
mod dominance;
mod enumerate;
mod error;
mod exact;
mod frame;
mod graph;
mod grasp;
mod ics;
mod icsu;
mod params;
mod plan;
mod plan_report;
mod prune;
mod reach;
mod report;
mod sinusoid;
mod verify;

pub use caged::{CageTriple, CAGE_SPREAD};
pub use dominance::{all_pairs, dominance_pairs, dominance_pairs_with, DominanceScratch};
pub use enumerate::{
    enumerate_grasps, face_quadruples, for_each_grasp, for_each_grasp_cancellable, GraspCounts,
    GraspSet,
};
pub use error::GripperError;
pub use exact::{ExactModel, ExactOpening, GrownPart, IcsModel, DIRECTION_SPACING};
pub use frame::{BottomFrame, PinFace, Quadruple};
pub use graph::{CaptureGraph, Config, EdgeMethod, GraphStats, Node, SMALL_PAIR};
pub use grasp::Grasp;
pub use ics::{CriticalEvent, CriticalKind, CriticalSinusoid, GraspIcs, PinLine};
pub use icsu::{
    Affine2, Capture, IcsuGraph, IcsuNode, IcsuStats, LinearCritical, PieceHeights, PinTriple,
};
pub use icsu::{HeightSample, DENSE_GRID, MIN_SPAN, ROBUST};
pub use params::{GripperParams, Pruning};
pub use plan::{
    Endpoint, EndpointReport, ManipulationCounts, ManipulationOptions, ManipulationReport,
    PinSetting, PlanPose, PlanStep, Planner, Planning, PlanningGraph, Request, RequestError,
    StepKind, DEFAULT_MARGIN,
};
pub use plan_report::PlanError;
pub use reach::{reach, strongly_connected_components, Digraph, ReachStats};
pub use report::{GraspEntry, GraspIcsSummary, GraspReport};
pub use sinusoid::{grasp_quadruple, grasp_sinusoid, ContactSinusoid};
pub use verify::{verify_grasp, Verification};
