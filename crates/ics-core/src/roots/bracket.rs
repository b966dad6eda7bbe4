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

/// `|p|` below this at `x` is rounding noise: `4 ε Σ |c_k| |x|^k`.
fn noise(c: &[Real], x: Real) -> Real {
    let ax = x.abs();
    c.iter().rev().fold(0.0, |acc, &ck| acc * ax + ck.abs()) * 4.0 * Real::EPSILON
}

/// The root of `c` in `[a, b]` where `fa = p(a)` and `fb = p(b)` have
/// opposite signs (or one is zero): Newton steps kept inside the bracket,
/// starting from the regula falsi point, with bisection when a step leaves
/// the bracket. Stops at the rounding-noise floor of `p`.
fn refine(
    c: &[Real],
    mut a: Real,
    mut b: Real,
    mut fa: Real,
    fb: Real,
    start: Option<Real>,
) -> Real {
    if fa == 0.0 {
        return a;
    }
    if fb == 0.0 {
        return b;
    }
    let mut x = match start {
        Some(x) if x > a && x < b => x,
        _ => a - fa * (b - a) / (fb - fa),
    };
    if !(x > a && x < b) {
        x = 0.5 * (a + b);
    }
    for _ in 0..200 {
        let (f, df) = eval_d(c, x);
        if f == 0.0 || f.abs() <= noise(c, x) {
            return x;
        }
        if (f > 0.0) == (fa > 0.0) {
            a = x;
            fa = f;
        } else {
            b = x;
        }
        let newton = x - f / df;
        let next = if df != 0.0 && newton > a && newton < b {
            newton
        } else {
            0.5 * (a + b)
        };
        if (next - x).abs() <= 4.0 * Real::EPSILON * x.abs().max(Real::MIN_POSITIVE)
            || b - a <= 4.0 * Real::EPSILON * b.abs().max(a.abs())
        {
            return next;
        }
        x = next;
    }
    x
}

/// Largest degree handled by [`real_roots_small`].
pub const MAX_SMALL_DEGREE: usize = 8;

/// Up to [`MAX_SMALL_DEGREE`] real roots, stored inline (no allocation).
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct SmallRoots {
    len: usize,
    roots: [Real; MAX_SMALL_DEGREE],
}

impl SmallRoots {
    /// The roots, sorted increasingly.
    pub fn as_slice(&self) -> &[Real] {
        &self.roots[..self.len]
    }
    /// Number of roots.
    pub fn len(&self) -> usize {
        self.len
    }
    /// Whether there is no root.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }
    fn push(&mut self, x: Real) {
        if self.len < MAX_SMALL_DEGREE {
            self.roots[self.len] = x;
            self.len += 1;
        }
    }
}

/// Fujiwara's bound on the moduli of the roots of a polynomial of degree
/// `n = c.len() − 1` (leading coefficient non-zero).
fn root_bound(c: &[Real]) -> Real {
    let n = c.len() - 1;
    let lead = c[n];
    let mut b: Real = 0.0;
    for (k, &ck) in c[..n].iter().enumerate() {
        let mut q = (ck / lead).abs();
        if k == 0 {
            q *= 0.5;
        }
        if q > 0.0 {
            b = b.max(q.powf(1.0 / (n - k) as Real));
        }
    }
    2.0 * b * (1.0 + 1e-12) + Real::MIN_POSITIVE
}

/// All real roots of `Σ c[k] x^k` (increasing degree, at most
/// [`MAX_SMALL_DEGREE`]), sorted, each polished to machine precision, with
/// no allocation. Roots are isolated between consecutive real roots of the
/// derivative (found recursively); a critical point where the polynomial
/// nearly vanishes (relative `tangent_tol`) without a sign change on either
/// side is reported as a (double) root.
///
/// ```
/// use ics_core::roots::real_roots_small;
/// // (x − 1)(x + 2)(x − 3)(x² + 1)
/// let c = [6.0, -5.0, 4.0, -4.0, -2.0, 1.0];
/// let r = real_roots_small(&c, 1e-12);
/// assert_eq!(r.len(), 3);
/// assert!((r.as_slice()[0] + 2.0).abs() < 1e-14);
/// ```
///
/// # Panics
/// When the degree exceeds [`MAX_SMALL_DEGREE`].
pub fn real_roots_small(c: &[Real], tangent_tol: Real) -> SmallRoots {
    let mut deg = c.len();
    while deg > 0 && c[deg - 1] == 0.0 {
        deg -= 1;
    }
    assert!(
        deg <= MAX_SMALL_DEGREE + 1,
        "degree {} exceeds {MAX_SMALL_DEGREE}",
        deg.saturating_sub(1)
    );
    let c = &c[..deg];
    let mut out = SmallRoots::default();
    match deg {
        0 | 1 => return out,
        2 => {
            out.push(-c[0] / c[1]);
            return out;
        }
        _ => {}
    }
    let n = deg - 1;
    let bound = root_bound(c);
    let mut d = [0.0; MAX_SMALL_DEGREE];
    for k in 1..=n {
        d[k - 1] = c[k] * k as Real;
    }
    let crit = real_roots_small(&d[..n], tangent_tol);
    let mut pts = [0.0; MAX_SMALL_DEGREE + 2];
    let mut np = 0;
    pts[np] = -bound;
    np += 1;
    for &x in crit.as_slice() {
        if x.abs() < bound {
            pts[np] = x;
            np += 1;
        }
    }
    pts[np] = bound;
    np += 1;
    let pts = &pts[..np];
    let scale = c.iter().fold(0.0, |m: Real, v| m.max(v.abs()));
    // Second derivative, for quadratic-model starting points next to the
    // critical points: p(x) ≈ p(x_c) + p''(x_c) (x − x_c)² / 2.
    let mut d2 = [0.0; MAX_SMALL_DEGREE];
    for k in 2..=n {
        d2[k - 2] = c[k] * (k * (k - 1)) as Real;
    }
    let d2 = &d2[..n - 1];
    let taylor = |x: Real, f: Real, dir: Real| -> Option<Real> {
        let h = eval(d2, x);
        let s = -2.0 * f / h;
        (h != 0.0 && s > 0.0).then(|| x + dir * s.sqrt())
    };
    let mut sign_change = [false; MAX_SMALL_DEGREE + 1];
    let mut fprev = eval(c, pts[0]);
    for k in 0..np - 1 {
        let (a, b) = (pts[k], pts[k + 1]);
        let (fa, fb) = (fprev, eval(c, b));
        fprev = fb;
        if (fa > 0.0) != (fb > 0.0) || fa == 0.0 || fb == 0.0 {
            let a_crit = k > 0;
            let b_crit = k + 2 < np;
            let start = if a_crit && (!b_crit || fa.abs() <= fb.abs()) {
                taylor(a, fa, 1.0)
            } else if b_crit {
                taylor(b, fb, -1.0)
            } else {
                None
            };
            out.push(refine(c, a, b, fa, fb, start));
            sign_change[k] = true;
        }
    }
    // Tangencies: a critical point where p nearly vanishes but does not
    // change sign on either side is a double root.
    for k in 0..np - 2 {
        if sign_change[k] || sign_change[k + 1] {
            continue;
        }
        let x = pts[k + 1];
        let mut mag = 0.0;
        let mut xp = 1.0;
        for v in c {
            mag += (v * xp).abs();
            xp *= x;
        }
        if eval(c, x).abs() <= tangent_tol * Real::max(mag, scale) {
            out.push(x);
        }
    }
    let r = &mut out.roots[..out.len];
    r.sort_by(|a, b| a.total_cmp(b));
    // Remove duplicates (a root at a shared interval end).
    let mut m = 0;
    for k in 0..out.len {
        if m == 0 || (out.roots[k] - out.roots[m - 1]).abs() > 1e-14 * (1.0 + out.roots[k].abs()) {
            out.roots[m] = out.roots[k];
            m += 1;
        }
    }
    out.len = m;
    out
}

/// All real roots of `Σ c[k] x^k` (increasing degree), sorted, each polished
/// to machine precision: [`real_roots_small`] for degree up to
/// [`MAX_SMALL_DEGREE`], the same isolation with heap storage beyond.
///
/// ```
/// use ics_core::roots::real_roots_bracketed;
/// // (x − 1)(x + 2)(x − 3)(x² + 1)
/// let c = [6.0, -5.0, 4.0, -4.0, -2.0, 1.0];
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
    if deg <= MAX_SMALL_DEGREE + 1 {
        return real_roots_small(c, tangent_tol).as_slice().to_vec();
    }
    let n = deg - 1;
    let bound = root_bound(c);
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
            out.push(refine(c, a, b, fa, fb, None));
            sign_change[k] = true;
        }
    }
    for (k, &x) in pts[1..pts.len() - 1].iter().enumerate() {
        if sign_change[k] || sign_change[k + 1] {
            continue;
        }
        let mag = c
            .iter()
            .enumerate()
            .fold(0.0, |m: Real, (j, v)| m + (v * x.powi(j as i32)).abs());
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
        for deg in 2..=10 {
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
                    assert!(
                        a.iter().any(|x| (x - r).abs() < 1e-8 * (1.0 + r.abs())),
                        "deg {deg}: root {r} missed in {a:?}"
                    );
                }
                for x in &a {
                    let mag = c
                        .iter()
                        .enumerate()
                        .fold(0.0, |m: Real, (k, v)| m + (v * x.powi(k as i32)).abs());
                    assert!(
                        eval(&c, *x).abs() <= 1e-12 * mag.max(1.0),
                        "not a root: {x}"
                    );
                }
            }
        }
    }
}
