//! The W = 0 jamming range in closed form (thesis §7.3, §7.3.2).
//!
//! At orientation θ on the contact curve, let the three cone edges on the
//! same side be `d_i = R(θ + φ) n_i` (φ = −α_f for the clockwise edges,
//! φ = α_f for the counter-clockwise ones) through the contact points
//! `p_i = q_i + r R(θ) n_i`. A uniform rotation keeps the equilibrium weights `w`, so
//! the three edges carry balanced forces `w_i d_i` and meet in one point iff
//! their moment vanishes:
//!
//! `D_φ = Σ w_i q_i × d_i + r sin φ = A(θ) + δ B(θ) + r sin φ = 0`   (7.1)
//!
//! with `A = Σ w_i q_i⁰ × R(θ+φ) n_i`, `B = w_0 v × R(θ+φ) n_0` (robot 0 at
//! `q_0⁰ + δ v`). The contact curve (5.3) is `F0 + δ G = 0`; eliminating δ
//! gives the quadratic form in (cos θ, sin θ), i.e. the quartic in
//! tan(θ/2) of §7.3.2:
//!
//! `Q_φ(θ) = (A + r sin φ) G − B F0 = 0`.
//!
//! For robots at an immobilizing configuration (normals meeting at c at
//! distances ρ_i from the robot centres, `Λ = Σ w_i ρ_i`), `A = −Λ sin(θ+φ)`,
//! `F0 = Λ (cos θ − 1)`, `G = −w_0 cos(θ + ψ0)`, `B = w_0 sin(θ + φ + ψ0)`
//! with `ψ0` the angle from v to n_0, and the quartic collapses (its
//! quadratic terms cancel) to the sinusoid
//!
//! `Λ sin(θ + φ + ψ0) − r sin φ cos(θ + ψ0) = Λ cos φ sin ψ0`,
//!
//! solved in closed form. With r = 0 this is `θ = arcsin(cos φ sin ψ0) − φ −
//! ψ0`: the range always has width 2α_f, and is `[−α_f, α_f]` when the push
//! is along the inward normal (§7.3.1).
//!
//! Equilibrium exists on the diagonal (all three forces rotated by the same
//! φ) iff `Q_{+α_f} ≤ 0 ≤ Q_{−α_f}` (G > 0), so the range is the component
//! of θ = 0 of that set: θ″ is the first root of either function above 0,
//! θ′ the last below. docs/theory.md proves that off-diagonal forces add
//! nothing under the stated hypotheses; the tests check it against the LP
//! and against sampling.

use crate::problem::JammingProblem;
use ics_core::math::{cross2, Real};
use ics_core::roots::solve_cos_sin;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Which edges of the friction cones meet at a bound of the range.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Serialize, Deserialize, JsonSchema)]
#[serde(rename_all = "snake_case")]
pub enum ConeEdges {
    /// The clockwise edges (normals rotated by −α_f).
    Clockwise,
    /// The counter-clockwise edges (normals rotated by +α_f).
    Counterclockwise,
}

/// The two bounds of a W = 0 range and the cone edges meeting at each.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct EdgeBounds {
    /// θ′ ≤ 0 (clockwise bound).
    pub theta_cw: Real,
    /// θ″ ≥ 0 (counter-clockwise bound).
    pub theta_ccw: Real,
    /// Edges meeting at θ′ (`None` when no root was found on that side).
    pub cw_edges: Option<ConeEdges>,
    /// Edges meeting at θ″.
    pub ccw_edges: Option<ConeEdges>,
}

impl JammingProblem {
    /// The reduced equation `a cos θ + b sin θ = c` for cone edges rotated
    /// by φ (valid for immobilizing robots), as `[a, b, c]`.
    pub fn reduced_equation(&self, phi: Real) -> [Real; 3] {
        let v = self.open();
        let n0 = self.line.lines[0].normal;
        let psi0 = cross2(&v, &n0).atan2(v.dot(&n0));
        let l = self.lambda;
        let r = self.setting.robot_radius;
        let beta = phi + psi0;
        let (sp, cp) = phi.sin_cos();
        let (sq, cq) = psi0.sin_cos();
        [
            l * beta.sin() - r * sp * cq,
            l * beta.cos() + r * sp * sq,
            l * cp * sq,
        ]
    }

    /// The W = 0 range by the reduced sinusoid (closed form).
    pub fn closed_form_bounds(&self) -> EdgeBounds {
        let a = self.setting.friction_angle;
        let roots = |phi: Real| {
            let [ca, cb, cc] = self.reduced_equation(phi);
            solve_cos_sin(ca, cb, cc)
        };
        self.select(a, roots(a), roots(-a))
    }

    /// The W = 0 range by the quartic of §7.3.2.
    pub fn quartic_bounds(&self) -> EdgeBounds {
        let a = self.setting.friction_angle;
        let roots = |phi: Real| {
            let (r, n) = crate::trig::form_roots(&self.quartic(phi));
            r[..n].to_vec()
        };
        self.select(a, roots(a), roots(-a))
    }

    /// The component of θ = 0 given the roots of `Q_{+α}` (`plus`, the
    /// counter-clockwise edges) and `Q_{−α}` (`minus`, the clockwise ones).
    fn select(&self, alpha: Real, plus: Vec<Real>, minus: Vec<Real>) -> EdgeBounds {
        if alpha == 0.0 {
            return EdgeBounds {
                theta_cw: 0.0,
                theta_ccw: 0.0,
                cw_edges: None,
                ccw_edges: None,
            };
        }
        let mut hi: Option<(Real, ConeEdges)> = None;
        let mut lo: Option<(Real, ConeEdges)> = None;
        let all = plus
            .into_iter()
            .map(|t| (t, ConeEdges::Counterclockwise))
            .chain(minus.into_iter().map(|t| (t, ConeEdges::Clockwise)));
        for (t, e) in all {
            if self.line.g.eval(t) <= 0.0 {
                continue; // robot 0 cannot touch there
            }
            if t > 0.0 && hi.is_none_or(|h| t < h.0) {
                hi = Some((t, e));
            }
            if t < 0.0 && lo.is_none_or(|l| t > l.0) {
                lo = Some((t, e));
            }
        }
        // Without a root the side is bounded only by where robot 0 can touch.
        let limit = self.touch_limits();
        EdgeBounds {
            theta_cw: lo.map_or(limit[0], |l| l.0),
            theta_ccw: hi.map_or(limit[1], |h| h.0),
            cw_edges: lo.map(|l| l.1),
            ccw_edges: hi.map(|h| h.1),
        }
    }

    /// The orientations around 0 where G vanishes (robot 0's line becomes
    /// parallel to its edge): the ends of the physical interval.
    pub fn touch_limits(&self) -> [Real; 2] {
        let r = solve_cos_sin(self.line.g.c, self.line.g.s, 0.0);
        let lo = r
            .iter()
            .copied()
            .filter(|&t| t < 0.0)
            .fold(-std::f64::consts::PI, Real::max);
        let hi = r
            .iter()
            .copied()
            .filter(|&t| t > 0.0)
            .fold(std::f64::consts::PI, Real::min);
        [lo, hi]
    }
}

/// Whether the thesis's rule (the three cone edges on one side meet at the
/// bound) gives the exact W = 0 range (docs/theory.md, §7.3): no two cones
/// contain opposite directions (two contacts alone cannot balance, H1), and
/// at each bound the meeting point of the three edges lies ahead of every
/// contact along its edge (H2). When it fails the range is computed by LP.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize, JsonSchema)]
pub struct RuleCheck {
    /// H1: every pair of edge normals is less than `π − 2α_f` apart.
    pub no_two_contact_equilibrium: bool,
    /// H2 at `[θ′, θ″]`: the smallest signed distance, along the cone
    /// edges, from a contact to the meeting point (positive: ahead of all
    /// three).
    pub lead: [Real; 2],
}

impl RuleCheck {
    /// Whether side `k` (0: clockwise, 1: counter-clockwise) is exact.
    pub fn side_exact(&self, k: usize) -> bool {
        self.no_two_contact_equilibrium && self.lead[k] > 0.0
    }
}

impl JammingProblem {
    /// H1 of [`RuleCheck`].
    pub fn no_two_contact_equilibrium(&self) -> bool {
        self.line
            .no_two_contact_equilibrium(self.setting.friction_angle)
    }

    /// The signed distances `ρ_i = (P − p_i)·d_i` from each contact to the
    /// meeting point P of edges 1 and 2 of the cones rotated by φ, at the
    /// three-contact configuration at θ (`None` off the contact curve or
    /// for parallel edges).
    pub fn lead(&self, theta: Real, phi: Real) -> Option<[Real; 3]> {
        let c = self.configuration(theta)?;
        let d = c.normals.map(|n| ics_core::math::rotate2(&n, phi));
        let p = crate::setting::normal_intersection(&c.contacts[1], &d[1], &c.contacts[2], &d[2])?;
        Some([0, 1, 2].map(|i| (p - c.contacts[i]).dot(&d[i])))
    }

    /// The [`RuleCheck`] of W = 0 bounds.
    pub fn rule_check(&self, b: &EdgeBounds) -> RuleCheck {
        let a = self.setting.friction_angle;
        let lead = |t: Real, e: Option<ConeEdges>| match e {
            None => {
                if a == 0.0 {
                    Real::INFINITY
                } else {
                    Real::NEG_INFINITY
                }
            }
            Some(e) => {
                let phi = if e == ConeEdges::Clockwise { -a } else { a };
                self.lead(t, phi).map_or(Real::NEG_INFINITY, |r| {
                    r.iter().copied().fold(Real::INFINITY, Real::min)
                })
            }
        };
        RuleCheck {
            no_two_contact_equilibrium: self.no_two_contact_equilibrium(),
            lead: [lead(b.theta_cw, b.cw_edges), lead(b.theta_ccw, b.ccw_edges)],
        }
    }
}
