//! The jamming range [θ′, θ″] of a push grasp (thesis §7.3) by the method
//! its setting calls for: closed form (point robots), the quartic of
//! §7.3.2 (robots of radius r) or, with support friction, LP plus bisection
//! bracketed between the W = 0 range and the maximum ICS orientation range
//! (§7.3.3).

use crate::closed::{ConeEdges, RuleCheck};
use crate::error::FrictionError;
use crate::problem::JammingProblem;
use crate::setting::{JammingSetting, Support};
use ics_core::math::Real;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};
use std::cell::Cell;
use std::f64::consts::PI;

/// How a range was computed.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum Method {
    /// Zero-radius robots, W = 0: the reduced equation (7.1)+(5.3) in closed form.
    ClosedForm,
    /// Robots of radius r, W = 0: the quartic of §7.3.2.
    Quartic,
    /// Support friction: LP feasibility and bisection (§7.3.3).
    Lp,
}

/// Whether a bound reached the end of the maximum ICS orientation range
/// (every reachable orientation on that side can jam).
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
pub struct Saturation {
    /// The clockwise side.
    pub cw: bool,
    /// The counter-clockwise side.
    pub ccw: bool,
}

/// The LP's brackets and n-gon error (thesis §7.3.3).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct LpBracket {
    /// The W = 0 range `[θ′, θ″]`: the bisection starts inside it.
    pub inner: [Real; 2],
    /// The orientation range of the maximum ICS region of ch. 5: the
    /// bisection never goes beyond it.
    pub outer: [Real; 2],
    /// The range with the largest inscribed n-gon instead of the smallest
    /// enclosing one: the true range (with the disc S_W) lies between it
    /// and `theta_cw`/`theta_ccw`.
    pub inscribed: [Real; 2],
    /// The n-gon's number of sides.
    pub polygon_sides: usize,
    /// `max(|θ′ − θ′_inscribed|, |θ″ − θ″_inscribed|)` plus the bisection
    /// tolerance: how far the reported bounds can be from the disc's.
    pub error_bound: Real,
    /// The bisection tolerance (radians).
    pub tolerance: Real,
    /// LP feasibility problems solved.
    pub lp_solves: usize,
}

/// A jamming range (thesis §7.3): the orientations θ (relative to the
/// immobilized one, radians, counter-clockwise positive) at which a
/// three-contact equilibrium can exist while robot 0 pushes.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct JammingRange {
    /// θ′ ≤ 0, the clockwise bound.
    pub theta_cw: Real,
    /// θ″ ≥ 0, the counter-clockwise bound.
    pub theta_ccw: Real,
    /// How it was computed.
    pub method: Method,
    /// The orientation range of the maximum ICS region (ch. 5) along this
    /// push; orientations outside cannot occur during the grasp. `None`
    /// when the cage does not exist along this direction.
    pub ics_range: Option<[Real; 2]>,
    /// Sides whose bound reaches `ics_range`.
    pub saturated: Saturation,
    /// Which cone edges meet at θ′ and θ″ by the thesis's rule (W = 0
    /// sides computed by it; `None` on sides computed by LP).
    pub cone_edges: [Option<ConeEdges>; 2],
    /// The W = 0 bounds by the thesis's rule (the three cone edges on one
    /// side meet): exact when `rule` holds, otherwise an inner bound.
    pub rule_bounds: [Real; 2],
    /// Whether the rule is exact here (docs/theory.md).
    pub rule: RuleCheck,
    /// LP details (method `lp`).
    pub bracket: Option<LpBracket>,
}

impl JammingRange {
    /// `θ″ − θ′`.
    pub fn width(&self) -> Real {
        self.theta_ccw - self.theta_cw
    }
}

/// The jamming range of a setting (thesis §7.3): validates it, picks the
/// method (closed form for point robots, quartic for discs, LP with
/// support friction) and solves.
///
/// ```
/// use ics_core::shapes::equilateral_triangle;
/// use ics_friction::{jamming_range, JammingSetting, Method};
/// let af = 20f64.to_radians();
/// let s = JammingSetting::new(&equilateral_triangle(1.0), [0, 1, 2], 0.0, af).unwrap();
/// let r = jamming_range(&s).unwrap();
/// // §7.3.1: pushing along the inward normal, θ″ = −θ′ = α_f.
/// assert_eq!(r.method, Method::ClosedForm);
/// assert!((r.theta_ccw - af).abs() < 1e-12 && (r.theta_cw + af).abs() < 1e-12);
/// // Support friction only widens it.
/// let w = jamming_range(&s.clone().with_force_ratio(2.0)).unwrap();
/// assert!(w.theta_ccw > r.theta_ccw && w.theta_cw < r.theta_cw);
/// ```
pub fn jamming_range(setting: &JammingSetting) -> Result<JammingRange, FrictionError> {
    JammingProblem::new(setting)?.range()
}

/// The W = 0 range (thesis §7.3, §7.3.2) with how each side was found.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct W0Range {
    /// `[θ′, θ″]`.
    pub bounds: [Real; 2],
    /// `closed_form` or `quartic` when the rule is exact on both sides,
    /// `lp` otherwise.
    pub method: Method,
    /// The bounds by the rule (inner bounds in any case).
    pub rule_bounds: [Real; 2],
    /// Cone edges at the bounds found by the rule.
    pub cone_edges: [Option<ConeEdges>; 2],
    /// The rule's hypotheses.
    pub rule: RuleCheck,
    /// Sides that reach the ICS range (or where robot 0 stops touching).
    pub saturated: Saturation,
    /// LP problems solved.
    pub lp_solves: usize,
}

impl JammingProblem {
    /// The W = 0 range: the thesis's rule in closed form (point robots) or
    /// by the quartic (discs); a side where the rule's hypotheses fail is
    /// found by LP bisection from the rule's bound (which is always inner)
    /// outward.
    pub fn w0_range(&self) -> W0Range {
        let (b, method) = if self.setting.robot_radius == 0.0 {
            (self.closed_form_bounds(), Method::ClosedForm)
        } else {
            (self.quartic_bounds(), Method::Quartic)
        };
        let rule = self.rule_check(&b);
        let limits = self.ics_range().unwrap_or_else(|| self.touch_limits());
        let rule_bounds = [b.theta_cw, b.theta_ccw];
        let mut bounds = rule_bounds;
        let mut cone_edges = [b.cw_edges, b.ccw_edges];
        let mut saturated = [false; 2];
        let count = Cell::new(0usize);
        let mut any_lp = false;
        for k in 0..2 {
            if rule.side_exact(k) {
                saturated[k] = if k == 0 {
                    bounds[0] <= limits[0]
                } else {
                    bounds[1] >= limits[1]
                };
            } else {
                any_lp = true;
                cone_edges[k] = None;
                let (v, sat) = self.bisect(
                    rule_bounds[k],
                    limits[k],
                    None,
                    1.0,
                    self.setting.tolerance,
                    &count,
                );
                bounds[k] = v;
                saturated[k] = sat;
            }
        }
        W0Range {
            bounds,
            method: if any_lp { Method::Lp } else { method },
            rule_bounds,
            cone_edges,
            rule,
            saturated: Saturation {
                cw: saturated[0],
                ccw: saturated[1],
            },
            lp_solves: count.get(),
        }
    }

    /// The jamming range of the setting.
    pub fn range(&self) -> Result<JammingRange, FrictionError> {
        let w0 = self.w0_range();
        let ics = self.ics_range();
        let Some(support) = self.setting.support else {
            return Ok(JammingRange {
                theta_cw: w0.bounds[0],
                theta_ccw: w0.bounds[1],
                method: w0.method,
                ics_range: ics,
                saturated: if ics.is_some() {
                    w0.saturated
                } else {
                    Saturation::default()
                },
                cone_edges: w0.cone_edges,
                rule_bounds: w0.rule_bounds,
                rule: w0.rule,
                bracket: None,
            });
        };
        let outer = match &self.cage {
            Ok(a) => a.theta_range,
            Err(e) => return Err(FrictionError::NoCage(e.clone())),
        };
        let count = Cell::new(w0.lp_solves);
        let tol = self.setting.tolerance;
        let side = |start: Real, limit: Real, apothem: Real| {
            self.bisect(start, limit, Some(&support), apothem, tol, &count)
        };
        let b = w0.bounds;
        let (cw, scw) = side(b[0], outer[0], 1.0);
        let (ccw, sccw) = side(b[1], outer[1], 1.0);
        // The inscribed n-gon's range lies between the W = 0 range and the
        // enclosing n-gon's.
        let shrink = (PI / support.polygon_sides as Real).cos();
        let (icw, _) = side(b[0], cw - tol * cw.signum(), shrink);
        let (iccw, _) = side(b[1], ccw - tol * ccw.signum(), shrink);
        let error_bound = (cw - icw).abs().max((ccw - iccw).abs()) + tol;
        Ok(JammingRange {
            theta_cw: cw,
            theta_ccw: ccw,
            method: Method::Lp,
            ics_range: Some(outer),
            saturated: Saturation { cw: scw, ccw: sccw },
            cone_edges: [None, None],
            rule_bounds: w0.rule_bounds,
            rule: w0.rule,
            bracket: Some(LpBracket {
                inner: b,
                outer,
                inscribed: [icw, iccw],
                polygon_sides: support.polygon_sides,
                error_bound,
                tolerance: tol,
                lp_solves: count.get(),
            }),
        })
    }

    /// Bisection from a feasible `start` toward `limit` (§7.3.3).
    fn bisect(
        &self,
        start: Real,
        limit: Real,
        support: Option<&Support>,
        apothem: Real,
        tol: Real,
        count: &Cell<usize>,
    ) -> (Real, bool) {
        let dir = (limit - start).signum();
        if dir == 0.0 || (limit - start) * limit.signum() <= 0.0 {
            return (limit, true); // the W = 0 range already covers the cage
        }
        let feasible = |t: Real| {
            count.set(count.get() + 1);
            self.equilibrium_at(t, support, apothem)
        };
        if feasible(limit) {
            return (limit, true);
        }
        let (mut lo, mut hi) = (start, limit);
        while (hi - lo).abs() > tol {
            let mid = 0.5 * (lo + hi);
            if feasible(mid) {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        (0.5 * (lo + hi), false)
    }
}
