//! Sinusoids `k + c cos θ + s sin θ` and their products (the quadratic forms
//! in `(cos θ, sin θ)` of thesis §5.2 and §7.3).

use ics_core::math::{cross2, Real, Vector2};
use ics_core::roots::{real_roots_small, TrigQuadratic};
use std::f64::consts::PI;

/// `k + c cos θ + s sin θ`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Trig {
    /// Constant term.
    pub k: Real,
    /// Coefficient of cos θ.
    pub c: Real,
    /// Coefficient of sin θ.
    pub s: Real,
}

impl Trig {
    /// A constant.
    pub fn constant(k: Real) -> Trig {
        Trig { k, c: 0.0, s: 0.0 }
    }
    /// Value at θ.
    pub fn eval(&self, theta: Real) -> Real {
        let (s, c) = theta.sin_cos();
        self.k + self.c * c + self.s * s
    }
    /// `R(θ) n · w = cos θ (n·w) + sin θ (n × w)`.
    pub fn rotated_dot(n: &Vector2, w: &Vector2) -> Trig {
        Trig {
            k: 0.0,
            c: n.dot(w),
            s: cross2(n, w),
        }
    }
    /// `q × R(θ + φ) n`, with `q × R(ψ) n = cos ψ (q × n) + sin ψ (q·n)`.
    pub fn cross_rotated(q: &Vector2, n: &Vector2, phi: Real) -> Trig {
        let (a, b) = (cross2(q, n), q.dot(n));
        let (sp, cp) = phi.sin_cos();
        Trig {
            k: 0.0,
            c: cp * a + sp * b,
            s: cp * b - sp * a,
        }
    }
    /// `a · self`.
    pub fn scale(self, a: Real) -> Trig {
        Trig {
            k: self.k * a,
            c: self.c * a,
            s: self.s * a,
        }
    }
    /// `self + o`.
    pub fn plus(self, o: Trig) -> Trig {
        Trig {
            k: self.k + o.k,
            c: self.c + o.c,
            s: self.s + o.s,
        }
    }
    /// The product `self · o` as a quadratic form in `(cos θ, sin θ)`.
    pub fn times(self, o: Trig) -> TrigQuadratic {
        TrigQuadratic {
            k0: self.k * o.k,
            kc: self.k * o.c + self.c * o.k,
            ks: self.k * o.s + self.s * o.k,
            kcc: self.c * o.c,
            kcs: self.c * o.s + self.s * o.c,
            kss: self.s * o.s,
        }
    }
}

/// `p − q` for quadratic forms.
pub fn sub(p: TrigQuadratic, q: TrigQuadratic) -> TrigQuadratic {
    TrigQuadratic {
        k0: p.k0 - q.k0,
        kc: p.kc - q.kc,
        ks: p.ks - q.ks,
        kcc: p.kcc - q.kcc,
        kcs: p.kcs - q.kcs,
        kss: p.kss - q.kss,
    }
}

/// The real roots in `(−π, π]` of a quadratic form, like
/// [`TrigQuadratic::solve`] but without allocating: the half-angle quartic
/// by [`real_roots_small`], θ = π checked directly, Newton-polished, sorted.
/// Returns the roots in a fixed array and their number.
pub fn form_roots(q: &TrigQuadratic) -> ([Real; 5], usize) {
    let mut c = q.half_angle_quartic();
    let scale = c.iter().fold(0.0, |m: Real, v| m.max(v.abs()));
    let mut out = [0.0; 5];
    if scale == 0.0 {
        return (out, 0);
    }
    for v in c.iter_mut() {
        if v.abs() < 1e-13 * scale {
            *v = 0.0;
        }
    }
    let mut n = 0;
    for &t in real_roots_small(&c, 1e-12).as_slice() {
        out[n] = 2.0 * t.atan();
        n += 1;
    }
    if q.eval(PI).abs() <= 1e-12 * scale {
        out[n] = PI;
        n += 1;
    }
    for th in out.iter_mut().take(n) {
        for _ in 0..3 {
            let d = q.derivative(*th);
            if d == 0.0 {
                break;
            }
            let x = *th - q.eval(*th) / d;
            if q.eval(x).abs() < q.eval(*th).abs() {
                *th = x;
            } else {
                break;
            }
        }
        *th = ics_core::math::wrap_angle(*th);
    }
    out[..n].sort_by(|a, b| a.total_cmp(b));
    // Deduplicate.
    let mut m = 0;
    for k in 0..n {
        if m == 0 || (out[k] - out[m - 1]).abs() > 1e-10 {
            out[m] = out[k];
            m += 1;
        }
    }
    if m > 1 && (out[0] + PI).abs() < 1e-10 && (out[m - 1] - PI).abs() < 1e-10 {
        out.copy_within(1..m, 0);
        m -= 1;
    }
    (out, m)
}

#[cfg(test)]
mod tests {
    use super::*;
    use ics_core::math::rotate2;
    use ics_core::rng::SplitMix64;

    #[test]
    fn forms_match_direct_evaluation() {
        let mut rng = SplitMix64::new(3);
        for _ in 0..100 {
            let n = Vector2::new(rng.normal(), rng.normal());
            let w = Vector2::new(rng.normal(), rng.normal());
            let phi = rng.uniform(-1.0, 1.0);
            let th = rng.uniform(-3.0, 3.0);
            let d = Trig::rotated_dot(&n, &w).eval(th);
            assert!((d - rotate2(&n, th).dot(&w)).abs() < 1e-12);
            let x = Trig::cross_rotated(&w, &n, phi).eval(th);
            assert!((x - cross2(&w, &rotate2(&n, th + phi))).abs() < 1e-12);
            let a = Trig {
                k: 0.3,
                c: -1.0,
                s: 2.0,
            };
            let b = Trig {
                k: -0.7,
                c: 0.4,
                s: 0.1,
            };
            assert!((a.times(b).eval(th) - a.eval(th) * b.eval(th)).abs() < 1e-12);
        }
    }
}
