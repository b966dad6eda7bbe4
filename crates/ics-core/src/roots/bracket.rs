//! Real roots of low-degree polynomials by isolation between the real
//! roots of the derivative (recursively) and safeguarded Newton steps: no
//! eigenvalue computation, exact sign logic, fast for degree ≤ 6.

use crate::math::Real;

fn eval(c: &[Real], x: Real) -> Real {
    c.iter().rev().fold(0.0, |acc, &ck| acc * x + ck)
}

fn eval_d(c: &[Real], x: Real) -> (Real, Real) {
    let mut p = 0.0;
    let mut dp = 0.0;
    for &ck in c.iter().rev() {
        dp = dp * x + p;
        p = p * x + ck;
    }
    (p, dp)
}

/// The root of `c` in `[a, b]` where `p(a)` and `p(b)` have opposite signs
/// (or one is zero): Newton steps kept inside the bracket, bisection when
/// they leave it.
fn refine(c: &[Real], mut a: Real, mut b: Real) -> Real {
    let mut fa = eval(c, a);
    if fa == 0.0 {
        return a;
    }
    if eval(c, b) == 0.0 {
        return b;
    }
    let mut x = 0.5 * (a + b);
    for _ in 0..100 {
        let (f, df) = eval_d(c, x);
        if f == 0.0 {
            return x;
        }
        if (f > 0.0) == (fa > 0.0) {
            a = x;
            fa = f;
        } else {
            b = x;
        }
        let newton = x - f / df;
        let next = if df != 0.0 && newton > a && newton < b { newton } else { 0.5 * (a + b) };
        if (next - x).abs() <= 4.0 * Real::EPSILON * x.abs().max(Real::MIN_POSITIVE) || b - a <= 4.0 * Real::EPSILON * b.abs().max(a.abs()) {
            return next;
        }
        x = next;
    }
    x
}

/// All real roots of `Σ c[k] x^k` (increasing degree), sorted, each polished
/// to machine precision. Roots are isolated between consecutive real
/// roots of the derivative; a critical point where the polynomial nearly
/// vanishes (relative `tangent_tol`) is reported as a (double) root.
///
/// ```
/// use ics_core::roots::real_roots_bracketed;
/// // (x − 1)(x + 2)(x − 3)(x² + 1)
/// let c = [6.0, -5.0, 4.0, -5.0, -2.0, 1.0];
/// let r = real_roots_bracketed(&c, 1e-12);
/// assert_eq!(r.len(), 3);
/// assert!((r[0] + 2.0).abs() < 1e-14 && (r[1] - 1.0).abs() < 1e-14 && (r[2] - 3.0).abs() < 1e-14);
/// ```
pub fn real_roots_bracketed(c: &[Real], tangent_tol: Real) -> Vec<Real> {
    let mut deg = c.len();
    while deg > 0 && c[deg - 1] == 0.0 {
        deg -= 1;
    }
    let c = &c[..deg];
    match deg {
        0 | 1 => return Vec::new(),
        2 => return vec![-c[0] / c[1]],
        _ => {}
    }
    let n = deg - 1;
    // Cauchy bound on the roots.
    let lead = c[n];
    let bound = 1.0 + c[..n].iter().fold(0.0, |m: Real, v| m.max((v / lead).abs()));
    let d: Vec<Real> = (1..=n).map(|k| c[k] * k as Real).collect();
    let crit = real_roots_bracketed(&d, tangent_tol);
    let mut pts = Vec::with_capacity(crit.len() + 2);
    pts.push(-bound);
    pts.extend(crit.iter().copied().filter(|x| x.abs() < bound));
    pts.push(bound);
    let scale = c.iter().fold(0.0, |m: Real, v| m.max(v.abs()));
    let mut out: Vec<Real> = Vec::with_capacity(n);
    let mut sign_change = vec![false; pts.len() - 1];
    for (k, w) in pts.windows(2).enumerate() {
        let (a, b) = (w[0], w[1]);
        let (fa, fb) = (eval(c, a), eval(c, b));
        if (fa > 0.0) != (fb > 0.0) || fa == 0.0 || fb == 0.0 {
            out.push(refine(c, a, b));
            sign_change[k] = true;
        }
    }
    // Tangencies: a critical point where p nearly vanishes but does not
    // change sign on either side is a double root.
    for (k, &x) in pts[1..pts.len() - 1].iter().enumerate() {
        if sign_change[k] || sign_change[k + 1] {
            continue;
        }
        let mag = c.iter().enumerate().fold(0.0, |m: Real, (j, v)| m + (v * x.powi(j as i32)).abs());
        if eval(c, x).abs() <= tangent_tol * mag.max(scale) {
            out.push(x);
        }
    }
    out.sort_by(|a, b| a.total_cmp(b));
    out.dedup_by(|a, b| (*a - *b).abs() <= 1e-14 * (1.0 + a.abs()));
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SplitMix64;

    #[test]
    fn matches_companion_roots_on_random_polynomials() {
        let mut rng = SplitMix64::new(8);
        for deg in 2..=6 {
            for _ in 0..300 {
                let c: Vec<Real> = (0..=deg).map(|_| rng.normal()).collect();
                let a = real_roots_bracketed(&c, 0.0);
                let b = crate::roots::real_roots(&c, 1e-9);
                // Well-separated real roots must agree.
                for r in &b {
                    let (p, dp) = eval_d(&c, *r);
                    if dp.abs() < 1e-3 || p.abs() > 1e-6 {
                        continue;
                    }
                    assert!(a.iter().any(|x| (x - r).abs() < 1e-8 * (1.0 + r.abs())), "deg {deg}: root {r} missed in {a:?}");
                }
                for x in &a {
                    let mag = c.iter().enumerate().fold(0.0, |m: Real, (k, v)| m + (v * x.powi(k as i32)).abs());
                    assert!(eval(&c, *x).abs() <= 1e-12 * mag.max(1.0), "not a root: {x}");
                }
            }
        }
    }
}
