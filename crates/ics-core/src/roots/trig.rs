//! Trigonometric equations: `a cos θ + b sin θ = c`, and quadratic forms in
//! `(cos θ, sin θ)` solved as quartics in `t = tan(θ/2)` (thesis §5.2.5).

use super::poly::real_roots;
use crate::math::{wrap_angle, Real};
use std::f64::consts::PI;

/// Solutions in `(−π, π]` of `a cos θ + b sin θ = c`: none, one (tangency,
/// within `tol` relative to `hypot(a, b)`), or two.
///
/// ```
/// use ics_core::roots::solve_cos_sin;
/// let s = solve_cos_sin(1.0, 0.0, 0.5); // cos θ = 1/2
/// assert_eq!(s.len(), 2);
/// assert!(s.iter().any(|t| (t - std::f64::consts::FRAC_PI_3).abs() < 1e-12));
/// assert!(solve_cos_sin(1.0, 1.0, 2.0).is_empty());
/// ```
pub fn solve_cos_sin(a: Real, b: Real, c: Real) -> Vec<Real> {
    let r = a.hypot(b);
    if r == 0.0 {
        return Vec::new();
    }
    let phi = b.atan2(a);
    let q = c / r;
    if q.abs() > 1.0 + 1e-12 {
        return Vec::new();
    }
    if (q.abs() - 1.0).abs() <= 1e-12 {
        return vec![wrap_angle(if q > 0.0 { phi } else { phi + PI })];
    }
    let d = q.acos();
    let mut v = vec![wrap_angle(phi - d), wrap_angle(phi + d)];
    v.sort_by(|x, y| x.total_cmp(y));
    v
}

/// The equation
/// `k0 + kc cos θ + ks sin θ + kcc cos²θ + kcs cos θ sin θ + kss sin²θ = 0`.
///
/// ```
/// use ics_core::roots::TrigQuadratic;
/// // cos θ sin θ = 0: θ ∈ {−π/2, 0, π/2, π}.
/// let q = TrigQuadratic { kcs: 1.0, ..Default::default() };
/// let r = q.solve();
/// assert_eq!(r.len(), 4);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct TrigQuadratic {
    /// Constant term.
    pub k0: Real,
    /// Coefficient of cos θ.
    pub kc: Real,
    /// Coefficient of sin θ.
    pub ks: Real,
    /// Coefficient of cos²θ.
    pub kcc: Real,
    /// Coefficient of cos θ sin θ.
    pub kcs: Real,
    /// Coefficient of sin²θ.
    pub kss: Real,
}

impl TrigQuadratic {
    /// Value at θ.
    pub fn eval(&self, theta: Real) -> Real {
        let (s, c) = theta.sin_cos();
        self.k0 + self.kc * c + self.ks * s + self.kcc * c * c + self.kcs * c * s + self.kss * s * s
    }
    /// Derivative with respect to θ.
    pub fn derivative(&self, theta: Real) -> Real {
        let (s, c) = theta.sin_cos();
        -self.kc * s + self.ks * c - 2.0 * self.kcc * c * s
            + self.kcs * (c * c - s * s)
            + 2.0 * self.kss * s * c
    }
    /// The coefficients of the quartic in `t = tan(θ/2)` obtained by
    /// multiplying by `(1 + t²)²`, in increasing degree.
    pub fn half_angle_quartic(&self) -> [Real; 5] {
        let (k0, kc, ks, kcc, kcs, kss) = (self.k0, self.kc, self.ks, self.kcc, self.kcs, self.kss);
        [
            k0 + kc + kcc,
            2.0 * ks + 2.0 * kcs,
            2.0 * k0 - 2.0 * kcc + 4.0 * kss,
            2.0 * ks - 2.0 * kcs,
            k0 - kc + kcc,
        ]
    }
    /// All real solutions in `(−π, π]`, sorted, polished by Newton's method.
    /// `θ = π` (where `t` is infinite) is checked directly. Returns an empty
    /// list when the equation vanishes identically.
    pub fn solve(&self) -> Vec<Real> {
        let q = self.half_angle_quartic();
        let scale = q.iter().fold(0.0, |m: Real, v| m.max(v.abs()));
        if scale == 0.0 {
            return Vec::new();
        }
        let mut out: Vec<Real> = Vec::new();
        let lead_tol = 1e-13 * scale;
        let mut qq = q;
        for v in qq.iter_mut() {
            if v.abs() < 1e-15 * scale {
                *v = 0.0;
            }
        }
        if qq[4].abs() <= lead_tol {
            qq[4] = 0.0;
        }
        for t in real_roots(&qq, 1e-7) {
            out.push(2.0 * t.atan());
        }
        if self.eval(PI).abs() <= 1e-12 * scale {
            out.push(PI);
        }
        // Polish and deduplicate.
        for th in out.iter_mut() {
            for _ in 0..4 {
                let d = self.derivative(*th);
                if d == 0.0 {
                    break;
                }
                let n = *th - self.eval(*th) / d;
                if self.eval(n).abs() < self.eval(*th).abs() {
                    *th = n;
                } else {
                    break;
                }
            }
            *th = wrap_angle(*th);
        }
        out.sort_by(|a, b| a.total_cmp(b));
        out.dedup_by(|a, b| (*a - *b).abs() < 1e-10);
        if out.len() > 1 && (out[0] + PI).abs() < 1e-10 && (out[out.len() - 1] - PI).abs() < 1e-10 {
            out.remove(0);
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SplitMix64;

    #[test]
    fn trig_quadratic_roots_are_roots_and_complete() {
        let mut rng = SplitMix64::new(21);
        for _ in 0..300 {
            let q = TrigQuadratic {
                k0: rng.uniform(-1.0, 1.0),
                kc: rng.uniform(-1.0, 1.0),
                ks: rng.uniform(-1.0, 1.0),
                kcc: rng.uniform(-1.0, 1.0),
                kcs: rng.uniform(-1.0, 1.0),
                kss: rng.uniform(-1.0, 1.0),
            };
            let r = q.solve();
            for &t in &r {
                assert!(q.eval(t).abs() < 1e-9, "residual {}", q.eval(t));
            }
            // Completeness: count sign changes on a fine grid.
            let n = 20000;
            let mut changes = 0;
            let mut prev = q.eval(-PI);
            for k in 1..=n {
                let th = -PI + 2.0 * PI * k as f64 / n as f64;
                let v = q.eval(th);
                if (v > 0.0) != (prev > 0.0) {
                    changes += 1;
                    assert!(
                        r.iter()
                            .any(|&t| (wrap_angle(t - th)).abs() < 2.0 * PI / n as f64 * 2.0),
                        "missed a root near {th}"
                    );
                }
                prev = v;
            }
            assert!(r.len() >= changes.min(4));
        }
    }

    #[test]
    fn cos_sin_solutions_satisfy_equation() {
        let mut rng = SplitMix64::new(2);
        for _ in 0..200 {
            let (a, b, c) = (
                rng.uniform(-2.0, 2.0),
                rng.uniform(-2.0, 2.0),
                rng.uniform(-2.0, 2.0),
            );
            for t in solve_cos_sin(a, b, c) {
                assert!((a * t.cos() + b * t.sin() - c).abs() < 1e-9);
            }
        }
    }
}
