//! Polynomial roots: eigenvalues of the companion matrix, then Newton
//! polishing on the original coefficients.

use crate::math::Real;
use nalgebra::DMatrix;
use num_complex::Complex64;

/// Evaluate `Σ c[k] x^k` and its derivative at complex `x` (Horner).
pub fn eval_poly(c: &[Real], x: Complex64) -> (Complex64, Complex64) {
    let mut p = Complex64::new(0.0, 0.0);
    let mut dp = Complex64::new(0.0, 0.0);
    for &ck in c.iter().rev() {
        dp = dp * x + p;
        p = p * x + ck;
    }
    (p, dp)
}

/// All complex roots of `Σ c[k] x^k` (coefficients in increasing degree),
/// with multiplicity. Leading coefficients that are exactly zero are
/// dropped, so the number of roots is the true degree.
///
/// ```
/// use ics_core::roots::poly_roots;
/// // (x − 1)(x − 2)(x² + 1) = x⁴ − 3x³ + 3x² − 3x + 2
/// let mut r = poly_roots(&[2.0, -3.0, 3.0, -3.0, 1.0]);
/// r.sort_by(|a, b| a.re.total_cmp(&b.re).then(a.im.total_cmp(&b.im)));
/// assert!((r[0].re).abs() < 1e-12 && (r[0].im + 1.0).abs() < 1e-12);
/// assert!((r[2].re - 1.0).abs() < 1e-12 && (r[3].re - 2.0).abs() < 1e-12);
/// ```
pub fn poly_roots(c: &[Real]) -> Vec<Complex64> {
    let mut deg = c.len();
    while deg > 0 && c[deg - 1] == 0.0 {
        deg -= 1;
    }
    if deg <= 1 {
        return Vec::new();
    }
    let c = &c[..deg];
    // Roots at zero.
    let mut z0 = 0;
    while z0 < c.len() - 1 && c[z0] == 0.0 {
        z0 += 1;
    }
    let mut roots: Vec<Complex64> = vec![Complex64::new(0.0, 0.0); z0];
    let c_nz = &c[z0..];
    let n = c_nz.len() - 1;
    if n == 0 {
        return roots;
    }
    let lead = c_nz[n];
    if n == 1 {
        roots.push(Complex64::new(-c_nz[0] / lead, 0.0));
        return roots;
    }
    if n == 2 {
        let (a, b, cc) = (lead, c_nz[1], c_nz[0]);
        let disc = b * b - 4.0 * a * cc;
        if disc >= 0.0 {
            let s = disc.sqrt();
            let q = -0.5 * (b + b.signum() * s);
            let q = if q == 0.0 { -0.5 * s } else { q };
            let r1 = q / a;
            let r2 = if q != 0.0 { cc / q } else { 0.0 };
            roots.push(Complex64::new(r1, 0.0));
            roots.push(Complex64::new(r2, 0.0));
        } else {
            let re = -b / (2.0 * a);
            let im = (-disc).sqrt() / (2.0 * a.abs());
            roots.push(Complex64::new(re, im));
            roots.push(Complex64::new(re, -im));
        }
        return roots;
    }
    // Companion matrix of the monic polynomial.
    let mut m = DMatrix::<Real>::zeros(n, n);
    for i in 1..n {
        m[(i, i - 1)] = 1.0;
    }
    for i in 0..n {
        m[(i, n - 1)] = -c_nz[i] / lead;
    }
    let eig = m.complex_eigenvalues();
    for z in eig.iter() {
        roots.push(polish(c_nz, *z));
    }
    roots
}

fn polish(c: &[Real], mut z: Complex64) -> Complex64 {
    let (mut p, _) = eval_poly(c, z);
    for _ in 0..8 {
        let (pv, dp) = eval_poly(c, z);
        if dp.norm() == 0.0 {
            break;
        }
        let z1 = z - pv / dp;
        let (p1, _) = eval_poly(c, z1);
        if p1.norm() < p.norm() {
            z = z1;
            p = p1;
        } else {
            break;
        }
        if p.norm() == 0.0 {
            break;
        }
    }
    z
}

/// The real roots of `Σ c[k] x^k` in increasing order: complex roots whose
/// imaginary part is below `imag_tol · (1 + |z|)`, polished in real
/// arithmetic, duplicates within `1e-12` merged.
///
/// ```
/// use ics_core::roots::real_roots;
/// let r = real_roots(&[-2.0, 0.0, 1.0], 1e-9); // x² − 2
/// assert_eq!(r.len(), 2);
/// assert!((r[1] - 2f64.sqrt()).abs() < 1e-15);
/// ```
pub fn real_roots(c: &[Real], imag_tol: Real) -> Vec<Real> {
    let mut out: Vec<Real> = poly_roots(c)
        .into_iter()
        .filter(|z| z.im.abs() <= imag_tol * (1.0 + z.norm()))
        .map(|z| {
            let mut x = z.re;
            for _ in 0..4 {
                let (p, dp) = eval_poly(c, Complex64::new(x, 0.0));
                if dp.re == 0.0 {
                    break;
                }
                let x1 = x - p.re / dp.re;
                let (p1, _) = eval_poly(c, Complex64::new(x1, 0.0));
                if p1.re.abs() < p.re.abs() {
                    x = x1;
                } else {
                    break;
                }
            }
            x
        })
        .collect();
    out.sort_by(|a, b| a.total_cmp(b));
    out.dedup_by(|a, b| (*a - *b).abs() <= 1e-12 * (1.0 + a.abs()));
    out
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rng::SplitMix64;

    #[test]
    fn random_real_rooted_polynomials() {
        let mut rng = SplitMix64::new(3);
        for deg in 2..=6 {
            for _ in 0..50 {
                let rs: Vec<f64> = (0..deg).map(|_| rng.uniform(-3.0, 3.0)).collect();
                // Expand Π (x − r).
                let mut c = vec![1.0];
                for &r in &rs {
                    let mut d = vec![0.0; c.len() + 1];
                    for (k, &ck) in c.iter().enumerate() {
                        d[k + 1] += ck;
                        d[k] -= r * ck;
                    }
                    c = d;
                }
                let found = poly_roots(&c);
                assert_eq!(found.len(), deg);
                for r in &rs {
                    let best = found
                        .iter()
                        .map(|z| (z - r).norm())
                        .fold(f64::INFINITY, f64::min);
                    assert!(best < 1e-6, "root {r} missed (deg {deg}), best {best}");
                }
            }
        }
    }
}
