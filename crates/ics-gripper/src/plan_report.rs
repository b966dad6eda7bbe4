//! Assembling the typed result of `ics manipulate` (docs/json.md) from a
//! [`Planning`] and two requested endpoints.

use crate::plan::{EndpointReport, ManipulationReport, Planning, Request, RequestError};
use ics_core::geometry::ConvexPolyhedron;
use ics_core::math::Real;
use ics_core::report::PartReport;

/// Why no plan report could be made (thesis §4.4.3, §4.5).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum PlanError {
    /// The start request is invalid (bad input).
    #[error("{0}")]
    Start(RequestError),
    /// The goal request is invalid (bad input).
    #[error("{0}")]
    Goal(RequestError),
    /// The endpoints rest on different bottom faces (no solution).
    #[error("no plan: the start rests on face {from} and the goal on face {to} (moves keep the bottom face on the plate)")]
    DifferentFaces {
        /// Start's bottom face.
        from: usize,
        /// Goal's bottom face.
        to: usize,
    },
    /// The goal is not reachable from the start (no solution).
    #[error("no plan from node {from} to node {to}: the goal is not reachable ({reachable} configurations are)")]
    Unreachable {
        /// Start node.
        from: usize,
        /// Goal node.
        to: usize,
        /// Immobilizing configurations reachable from the start.
        reachable: usize,
    },
}

impl PlanError {
    /// Whether the error is the caller's input (a request that names no
    /// configuration) rather than the absence of a plan.
    pub fn is_bad_input(&self) -> bool {
        matches!(self, PlanError::Start(_) | PlanError::Goal(_))
    }
}

fn requested(r: &Request) -> Option<[Real; 3]> {
    match *r {
        Request::Node(_) => None,
        Request::Pose { x, y, theta, .. } => Some([x, y, theta]),
    }
}

impl ManipulationReport {
    /// Thesis §4.4.3 (discrete planner) and §4.5 (ICSU planner): resolve
    /// `from` and `to` in `planning` (built for `part`, named `name`), find
    /// a shortest plan and report it. `seconds` is the wall-clock time the
    /// caller attributes to the run (graph build included).
    ///
    /// ```
    /// use ics_gripper::{GripperParams, ManipulationOptions, ManipulationReport, Planning, Request};
    /// let part = ics_core::shapes::builtin_tetrahedron();
    /// let params = GripperParams { grid: 4, heights: 6, ..GripperParams::default() };
    /// let planning = Planning::build(&part, &params, &ManipulationOptions::default(), &|_| {}).unwrap();
    /// let r = ManipulationReport::compute("t", &part, &planning, &Request::Node(0), &Request::Node(0), 0.0)
    ///     .unwrap();
    /// assert_eq!(r.counts.moves, 0);
    /// assert_eq!(r.steps.len(), 1);
    /// ```
    pub fn compute(
        name: &str,
        part: &ConvexPolyhedron,
        planning: &Planning,
        from: &Request,
        to: &Request,
        seconds: Real,
    ) -> Result<Self, PlanError> {
        let s = planning.resolve(from, part).map_err(PlanError::Start)?;
        let g = planning.resolve(to, part).map_err(PlanError::Goal)?;
        if s.config.bottom_face != g.config.bottom_face {
            return Err(PlanError::DifferentFaces {
                from: s.config.bottom_face,
                to: g.config.bottom_face,
            });
        }
        let Some(steps) = planning.plan(&s, &g) else {
            let reachable = planning
                .digraph
                .distances(s.node)
                .iter()
                .enumerate()
                .filter(|&(v, &d)| d != u32::MAX && planning.is_configuration(v))
                .count();
            return Err(PlanError::Unreachable {
                from: s.node,
                to: g.node,
                reachable,
            });
        };
        let mut counts = planning.counts();
        counts.moves = steps.len().saturating_sub(1);
        Ok(ManipulationReport {
            part: PartReport::polyhedron(name, part),
            gripper: planning.params,
            model: planning.options,
            from: EndpointReport {
                requested: requested(from),
                node: s.node,
                config: planning.pose(&s.config),
            },
            to: EndpointReport {
                requested: requested(to),
                node: g.node,
                config: planning.pose(&g.config),
            },
            steps,
            counts,
            seconds,
        })
    }
}
