//! The contact sinusoid of eq. (4.4).

use crate::frame::Quadruple;
use crate::grasp::Grasp;
use crate::params::GripperParams;
use ics_core::geometry::ConvexPolyhedron;
use ics_core::math::Real;
use serde::{Deserialize, Serialize};
use std::f64::consts::PI;

/// `E(δ, θ) = δ − A cos(θ − α) − B` (eq. 4.4): the three pins can touch
/// their face planes simultaneously at orientation θ exactly when
/// `E(δ, θ) = 0`, and `T(δ, θ)` is non-empty when `E ≥ 0`. Its minimum
/// `δ₀ = B − A` at `θ₀ = α + π` is the immobilizing configuration
/// (Lemma 1).
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct ContactSinusoid {
    /// Amplitude `A = √(C² + S²)`.
    pub amplitude: Real,
    /// Phase `α = Arg(C, S)`.
    pub alpha: Real,
    /// Offset `B = Σ (μ_i / l_i)(c_i + h_i)`.
    pub offset: Real,
}

impl ContactSinusoid {
    /// The sinusoid for pins at grid positions `pos` (world x, y) with tip
    /// offsets `h` (height index × height step, so the tip is at `δ − h`).
    pub fn new(q: &Quadruple, pos: &[[Real; 2]; 3], h: &[Real; 3]) -> Self {
        let (mut cc, mut ss, mut bb) = (0.0, 0.0, 0.0);
        for i in 0..3 {
            let p = &q.pins[i];
            let w = q.mu[i] / p.l;
            cc += w * (p.a * pos[i][0] + p.b * pos[i][1]);
            ss += w * (-p.b * pos[i][0] + p.a * pos[i][1]);
            bb += w * (p.c + h[i]);
        }
        ContactSinusoid {
            amplitude: cc.hypot(ss),
            alpha: ss.atan2(cc),
            offset: bb,
        }
    }
    /// `E(δ, θ)`.
    pub fn eval(&self, delta: Real, theta: Real) -> Real {
        delta - self.amplitude * (theta - self.alpha).cos() - self.offset
    }
    /// The jaw separation on the curve at orientation θ.
    pub fn delta_at(&self, theta: Real) -> Real {
        self.amplitude * (theta - self.alpha).cos() + self.offset
    }
    /// The immobilizing orientation `θ₀ = α + π`, wrapped to (−π, π].
    pub fn theta0(&self) -> Real {
        ics_core::math::wrap_angle(self.alpha + PI)
    }
    /// The immobilizing jaw separation `δ₀ = B − A`.
    pub fn delta0(&self) -> Real {
        self.offset - self.amplitude
    }
    /// The orientations `θ' ≤ θ₀ ≤ θ''` where `E(δ, θ) = 0` at jaw
    /// separation `δ` (the range of orientations of `T(δ, θ)` is `[θ', θ'']`),
    /// or `None` for `δ` outside `[δ₀, δ_max]`. The interval is centred on
    /// [`theta0`](Self::theta0) (in `(−π, π]`), so its ends may lie outside
    /// `(−π, π]`.
    pub fn orientation_range(&self, delta: Real) -> Option<(Real, Real)> {
        if self.amplitude <= 0.0 || delta < self.delta0() {
            return None;
        }
        // cos(θ − α); at δ = δ₀ the division may round just below −1.
        let c = ((delta - self.offset) / self.amplitude).max(-1.0);
        if c > 1.0 {
            return None;
        }
        let half = PI - c.acos(); // distance from θ₀
        let t0 = self.theta0();
        Some((t0 - half, t0 + half))
    }
}

/// The quadruple of a grasp (its bottom face and pin faces).
pub fn grasp_quadruple(
    part: &ConvexPolyhedron,
    g: &Grasp,
    params: &GripperParams,
) -> Option<Quadruple> {
    Quadruple::new(part, g.bottom_face, g.pin_faces, params.pin_radius)
}

/// The contact sinusoid of a grasp, with its pin heights: its minimum is
/// the grasp's `(θ₀, δ₀)`.
pub fn grasp_sinusoid(
    part: &ConvexPolyhedron,
    g: &Grasp,
    params: &GripperParams,
) -> ContactSinusoid {
    let q = grasp_quadruple(part, g, params).expect("a grasp's faces form a valid quadruple");
    let pos = [0, 1, 2].map(|i| {
        [
            g.pins[i][0] as Real * params.pitch,
            g.pins[i][1] as Real * params.pitch,
        ]
    });
    let h = [0, 1, 2].map(|i| g.pins[i][2] as Real * params.height_step);
    ContactSinusoid::new(&q, &pos, &h)
}

#[cfg(test)]
mod range_tests {
    use super::ContactSinusoid;

    #[test]
    fn the_range_at_delta0_is_the_immobilizing_orientation_despite_rounding() {
        // With A = 0.3, B = 1.1, (δ₀ − B)/A rounds to just below −1.
        let (a, b): (f64, f64) = (0.3, 1.1);
        assert!(((b - a) - b) / a < -1.0, "the case exercises the rounding");
        for (a, b) in [
            (0.1, 0.7),
            (0.3, 1.1),
            (1.0 / 3.0, 2.0 / 7.0),
            (0.123456789, 5.5),
        ] {
            let s = ContactSinusoid {
                amplitude: a,
                alpha: 0.2,
                offset: b,
            };
            let (lo, hi) = s.orientation_range(s.delta0()).expect("δ₀ is in range");
            assert!(
                (lo - s.theta0()).abs() < 1e-6 && (hi - s.theta0()).abs() < 1e-6,
                "{lo} {hi}"
            );
            assert!(s.orientation_range(s.delta0() - 1e-9).is_none());
            assert!(s.orientation_range(b + a + 1e-9).is_none());
        }
    }
}
