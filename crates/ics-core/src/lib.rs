//! # ics-core
//!
//! Geometry, rigid-body mobility theory and numerical solvers shared by every
//! device of the thesis (A. Sudsang, *Geometry and algorithms for part
//! fixturing, grasping and manipulation ...*). Nothing in this crate performs
//! I/O.
//!
//! * [`math`]: `f64` aliases on nalgebra and the dual quantities
//!   [`Wrench2`](math::Wrench2), [`Twist2`](math::Twist2),
//!   [`Wrench3`](math::Wrench3), [`Twist3`](math::Twist3).
//! * [`geometry`]: convex polygons and polyhedra, face distances (§3.4.2).
//! * [`lattice`]: integer points in shells and polygons by scan conversion
//!   (§3.4.4, Fig. 3.5).
//! * [`lp`]: small linear programs and polytope projection (§3.4.1).
//! * [`roots`]: univariate polynomials and trigonometric equations.
//! * [`homotopy`]: total-degree homotopy continuation for square systems.
//! * [`pose`]: [`Pose2`](math::Pose2) and [`Pose3`](math::Pose3), the one
//!   rigid-motion type per dimension.
//! * [`output`]: the one JSON writer (12 significant digits) of every result.
//! * [`golden`]: the golden cases under `data/cases/` (thesis ch. 3–7).
//! * [`mobility`]: equilibrium, closure, second-order immobility (§2.3, §3.3).
//!
//! ```
//! use ics_core::shapes;
//! let tet = shapes::regular_tetrahedron(1.0);
//! assert_eq!(tet.face_count(), 4);
//! ```

pub mod error;
pub mod geometry;
pub mod golden;
pub mod homotopy;
pub mod lattice;
pub mod lp;
pub mod math;
pub mod mobility;
pub mod output;
pub mod pose;
pub mod pruning;
pub mod report;
pub mod rng;
pub mod roots;
pub mod shapes;
pub mod tolerances;
pub mod watch;
pub mod wire;

pub use error::GeometryError;
pub use math::{Real, Twist2, Twist3, Wrench2, Wrench3};
pub use pruning::Pruning;
pub use tolerances::Tolerances;
