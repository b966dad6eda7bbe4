//! Path tracking in projective space.

use super::linalg::solve_in_place;
use super::polynomial::PolySystem;
use crate::rng::SplitMix64;
use num_complex::Complex64 as C;

/// Options of [`solve_total_degree`].
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct HomotopyOptions {
    /// Seed for γ and the projective chart.
    pub seed: u64,
    /// Newton corrector tolerance (relative to `|z|`).
    pub corrector_tol: f64,
    /// Smallest step in `t` before a path is declared failed.
    pub min_step: f64,
    /// Largest step in `t`.
    pub max_step: f64,
    /// Maximum number of accepted steps per path.
    pub max_steps: usize,
    /// A path whose final `|z_0| / |z|` is below this ends at infinity.
    pub infinity_tol: f64,
    /// Newton iterations to polish each finite endpoint.
    pub polish_iterations: usize,
    /// A solution is real when every `|Im x_k| ≤ real_tol (1 + |x_k|)`.
    pub real_tol: f64,
    /// A polished endpoint is a solution only if its scaled residual is
    /// below this; otherwise the path is counted at infinity (when
    /// `|z_0| / |z| < endgame_z0`) or failed.
    pub accept_residual: f64,
    /// A path that stalls after this `t` ...
    pub endgame_t: f64,
    /// ... with `|z_0| / |z|` below this is counted at infinity (singular
    /// solutions at infinity make the step size collapse just before
    /// `t = 1`).
    pub endgame_z0: f64,
}

impl Default for HomotopyOptions {
    fn default() -> Self {
        HomotopyOptions {
            seed: 0x1c5,
            corrector_tol: 1e-10,
            min_step: 1e-10,
            max_step: 0.1,
            max_steps: 20_000,
            infinity_tol: 1e-7,
            polish_iterations: 12,
            real_tol: 1e-8,
            accept_residual: 1e-8,
            endgame_t: 0.99,
            endgame_z0: 0.05,
        }
    }
}

impl HomotopyOptions {
    /// Tight settings for reference runs (smaller steps, stricter corrector).
    pub fn tight() -> Self {
        HomotopyOptions {
            corrector_tol: 1e-12,
            max_step: 0.02,
            min_step: 1e-13,
            max_steps: 200_000,
            ..Default::default()
        }
    }
}

/// One finite solution.
#[derive(Clone, Debug, PartialEq)]
pub struct HomotopySolution {
    /// The solution.
    pub x: Vec<C>,
    /// Largest scaled residual `|f_i(x)| / max|coeff|`.
    pub residual: f64,
    /// Whether all coordinates are real (within `real_tol`).
    pub is_real: bool,
    /// Index of the path that reached it.
    pub path: usize,
}

/// The result of a homotopy run.
#[derive(Clone, Debug, PartialEq)]
pub struct HomotopyResult {
    /// Distinct finite solutions.
    pub solutions: Vec<HomotopySolution>,
    /// Number of paths tracked (the Bézout number).
    pub paths: usize,
    /// Paths that ended at infinity.
    pub at_infinity: usize,
    /// Paths that failed (step size underflow or too many steps).
    pub failed: usize,
    /// Finite endpoints that duplicated another path's (a sign of path
    /// jumping or of a singular solution).
    pub duplicates: usize,
    /// Total accepted steps over all paths.
    pub steps: usize,
    /// For each failed path: its index, the `t` it reached and its final
    /// `|z_0| / |z|`.
    pub failures: Vec<(usize, f64, f64)>,
}

impl HomotopyResult {
    /// The real solutions.
    pub fn real_solutions(&self) -> impl Iterator<Item = &HomotopySolution> {
        self.solutions.iter().filter(|s| s.is_real)
    }
}

/// Terms of a homogenized equation: coefficient and exponents over z0..zn.
type HomTerms = Vec<(C, Vec<u32>)>;

struct Hom {
    n: usize,
    /// When every equation is quadratic: its homogenized quadratic form
    /// `f^h(z) = zᵀ Q z` (row-major `(n+1)²`), evaluated densely.
    quad: Option<Vec<Vec<C>>>,
    // For each equation: degree, and terms (coeff, exps over z0..zn).
    eqs: Vec<(u32, HomTerms)>,
    gamma: C,
    chart: Vec<C>,
}

impl Hom {
    /// Evaluate H (length n+1), J (row-major (n+1)²) and H_t at (z, t).
    fn eval(&self, z: &[C], t: f64, h: &mut [C], j: Option<&mut [C]>, ht: Option<&mut [C]>) {
        let n = self.n;
        let m = n + 1;
        let one = C::new(1.0, 0.0);
        let s = one * (1.0 - t);
        let mut jbuf = j;
        let mut htbuf = ht;
        for (i, (d, terms)) in self.eqs.iter().enumerate() {
            let d = *d;
            // f^h and its gradient.
            let mut fv = C::new(0.0, 0.0);
            let mut grad = [C::new(0.0, 0.0); 32];
            if let Some(q) = &self.quad {
                let q = &q[i];
                for a in 0..m {
                    let mut row = C::new(0.0, 0.0);
                    for b in 0..m {
                        row += q[a * m + b] * z[b];
                    }
                    fv += z[a] * row;
                    grad[a] = row * 2.0;
                }
            }
            for (c, e) in terms.iter().filter(|_| self.quad.is_none()) {
                let mut v = *c;
                for (k, &ek) in e.iter().enumerate() {
                    if ek > 0 {
                        v *= z[k].powu(ek);
                    }
                }
                fv += v;
                if jbuf.is_some() {
                    for (k, &ek) in e.iter().enumerate() {
                        if ek == 0 {
                            continue;
                        }
                        let mut dv = *c * ek as f64;
                        for (q, &eq) in e.iter().enumerate() {
                            let p = if q == k { eq - 1 } else { eq };
                            if p > 0 {
                                dv *= z[q].powu(p);
                            }
                        }
                        grad[k] += dv;
                    }
                }
            }
            let zi = z[i + 1];
            let gv = zi.powu(d) - z[0].powu(d);
            h[i] = s * self.gamma * gv + fv * t;
            if let Some(jj) = jbuf.as_deref_mut() {
                for k in 0..m {
                    jj[i * m + k] = grad[k] * t;
                }
                let dd = d as f64;
                jj[i * m + i + 1] += s * self.gamma * zi.powu(d - 1) * dd;
                jj[i * m] -= s * self.gamma * z[0].powu(d - 1) * dd;
            }
            if let Some(tt) = htbuf.as_deref_mut() {
                tt[i] = fv - self.gamma * gv;
            }
        }
        let mut l = C::new(-1.0, 0.0);
        for k in 0..m {
            l += self.chart[k] * z[k];
        }
        h[n] = l;
        if let Some(jj) = jbuf {
            for k in 0..m {
                jj[n * m + k] = self.chart[k];
            }
        }
        if let Some(tt) = htbuf {
            tt[n] = C::new(0.0, 0.0);
        }
    }
}

fn norm(v: &[C]) -> f64 {
    v.iter().map(|c| c.norm_sqr()).sum::<f64>().sqrt()
}

struct Work {
    h: Vec<C>,
    j: Vec<C>,
    ht: Vec<C>,
    tmp: Vec<C>,
    k: [Vec<C>; 4],
}

impl Work {
    fn new(m: usize) -> Self {
        Work {
            h: vec![C::new(0.0, 0.0); m],
            j: vec![C::new(0.0, 0.0); m * m],
            ht: vec![C::new(0.0, 0.0); m],
            tmp: vec![C::new(0.0, 0.0); m],
            k: [
                vec![C::new(0.0, 0.0); m],
                vec![C::new(0.0, 0.0); m],
                vec![C::new(0.0, 0.0); m],
                vec![C::new(0.0, 0.0); m],
            ],
        }
    }
}

/// dz/dt = −J⁻¹ H_t at (z, t), into `out`.
fn velocity(hom: &Hom, z: &[C], t: f64, w: &mut Work, out_idx: usize) -> bool {
    let m = hom.n + 1;
    hom.eval(z, t, &mut w.h, Some(&mut w.j), Some(&mut w.ht));
    for k in 0..m {
        w.k[out_idx][k] = -w.ht[k];
    }
    let (jm, kv) = (&mut w.j, &mut w.k[out_idx]);
    solve_in_place(jm, kv, m)
}

enum Step {
    Ok,
    Fail,
}

fn correct(hom: &Hom, z: &mut [C], t: f64, w: &mut Work, tol: f64, iters: usize) -> Step {
    let m = hom.n + 1;
    let z0 = norm(z).max(1e-300);
    for it in 0..iters {
        hom.eval(z, t, &mut w.h, Some(&mut w.j), None);
        for k in 0..m {
            w.tmp[k] = -w.h[k];
        }
        if !solve_in_place(&mut w.j, &mut w.tmp, m) {
            return Step::Fail;
        }
        let dn = norm(&w.tmp);
        if it == 0 && dn > 0.1 * z0 {
            return Step::Fail;
        }
        for k in 0..m {
            z[k] += w.tmp[k];
        }
        if dn <= tol * (1.0 + norm(z)) {
            return Step::Ok;
        }
    }
    Step::Fail
}

/// Solve a square polynomial system by total-degree homotopy
/// continuation, returning every finite solution found, each flagged real
/// or complex, with its residual.
///
/// ```
/// use ics_core::homotopy::{solve_total_degree, HomotopyOptions, PolySystem, Polynomial};
/// // x² + y² = 5, x y = 2: (1,2), (2,1), (−1,−2), (−2,−1).
/// let mut f = Polynomial::new(2);
/// f.add_real(1.0, &[2, 0]); f.add_real(1.0, &[0, 2]); f.add_real(-5.0, &[0, 0]);
/// let mut g = Polynomial::new(2);
/// g.add_real(1.0, &[1, 1]); g.add_real(-2.0, &[0, 0]);
/// let r = solve_total_degree(&PolySystem::new(vec![f, g]), &HomotopyOptions::default());
/// assert_eq!(r.solutions.len(), 4);
/// assert!(r.solutions.iter().all(|s| s.is_real && s.residual < 1e-12));
/// ```
pub fn solve_total_degree(sys: &PolySystem, opts: &HomotopyOptions) -> HomotopyResult {
    let n = sys.nvars();
    assert!((1..31).contains(&n), "homotopy supports 1 to 30 variables");
    let m = n + 1;
    let mut rng = SplitMix64::new(opts.seed);
    let phi = rng.uniform(0.0, 2.0 * std::f64::consts::PI);
    let gamma = C::new(phi.cos(), phi.sin());
    let chart: Vec<C> = (0..m).map(|_| C::new(rng.normal(), rng.normal())).collect();
    let eqs: Vec<(u32, HomTerms)> = sys
        .polys
        .iter()
        .map(|p| {
            let d = p.degree().max(1);
            let terms = p
                .terms
                .iter()
                .map(|t| {
                    let deg: u32 = t.exps.iter().sum();
                    let mut e = Vec::with_capacity(m);
                    e.push(d - deg);
                    e.extend_from_slice(&t.exps);
                    (t.coeff, e)
                })
                .collect();
            (d, terms)
        })
        .collect();
    let degrees: Vec<u32> = eqs.iter().map(|e| e.0).collect();
    let quad = degrees.iter().all(|&d| d == 2).then(|| {
        eqs.iter()
            .map(|(_, terms)| {
                let mut q = vec![C::new(0.0, 0.0); m * m];
                for (c, e) in terms {
                    let idx: Vec<usize> = e
                        .iter()
                        .enumerate()
                        .flat_map(|(k, &ek)| std::iter::repeat_n(k, ek as usize))
                        .collect();
                    let (a, b) = (idx[0], idx[1]);
                    if a == b {
                        q[a * m + a] += *c;
                    } else {
                        q[a * m + b] += *c * 0.5;
                        q[b * m + a] += *c * 0.5;
                    }
                }
                q
            })
            .collect()
    });
    let hom = Hom {
        n,
        quad,
        eqs,
        gamma,
        chart,
    };
    let total: usize = degrees.iter().map(|&d| d as usize).product();
    let mut w = Work::new(m);
    let mut result = HomotopyResult {
        solutions: Vec::new(),
        paths: total,
        at_infinity: 0,
        failed: 0,
        duplicates: 0,
        steps: 0,
        failures: Vec::new(),
    };
    let mut z = vec![C::new(0.0, 0.0); m];
    let mut zs = vec![C::new(0.0, 0.0); m];
    for path in 0..total {
        // Start point: z_i = ω_i z_0 with ω_i a d_i-th root of unity.
        let mut idx = path;
        let mut omega = vec![C::new(1.0, 0.0); m];
        for i in 0..n {
            let d = degrees[i] as usize;
            let r = idx % d;
            idx /= d;
            let a = 2.0 * std::f64::consts::PI * r as f64 / d as f64;
            omega[i + 1] = C::new(a.cos(), a.sin());
        }
        let denom: C = (0..m).map(|k| hom.chart[k] * omega[k]).sum();
        let z0 = C::new(1.0, 0.0) / denom;
        for k in 0..m {
            z[k] = omega[k] * z0;
        }
        let mut t = 0.0f64;
        let mut h = 0.02f64.min(opts.max_step);
        let mut good = 0;
        let mut steps = 0;
        let mut failed = false;
        while t < 1.0 {
            if steps >= opts.max_steps {
                failed = true;
                break;
            }
            let hh = h.min(1.0 - t);
            // RK4 predictor.
            let ok = velocity(&hom, &z, t, &mut w, 0)
                && {
                    for k in 0..m {
                        zs[k] = z[k] + w.k[0][k] * (0.5 * hh);
                    }
                    velocity(&hom, &zs, t + 0.5 * hh, &mut w, 1)
                }
                && {
                    for k in 0..m {
                        zs[k] = z[k] + w.k[1][k] * (0.5 * hh);
                    }
                    velocity(&hom, &zs, t + 0.5 * hh, &mut w, 2)
                }
                && {
                    for k in 0..m {
                        zs[k] = z[k] + w.k[2][k] * hh;
                    }
                    velocity(&hom, &zs, t + hh, &mut w, 3)
                };
            let mut accepted = false;
            if ok {
                for k in 0..m {
                    zs[k] = z[k]
                        + (w.k[0][k] + w.k[1][k] * 2.0 + w.k[2][k] * 2.0 + w.k[3][k]) * (hh / 6.0);
                }
                if let Step::Ok = correct(&hom, &mut zs, t + hh, &mut w, opts.corrector_tol, 4) {
                    accepted = zs.iter().all(|c| c.re.is_finite() && c.im.is_finite());
                }
            }
            if accepted {
                z.copy_from_slice(&zs);
                t += hh;
                steps += 1;
                good += 1;
                if good >= 3 {
                    h = (h * 2.0).min(opts.max_step);
                    good = 0;
                }
            } else {
                good = 0;
                h *= 0.5;
                if h < opts.min_step {
                    failed = true;
                    break;
                }
            }
        }
        result.steps += steps;
        let zn = norm(&z).max(1e-300);
        if z[0].norm() / zn < opts.infinity_tol {
            result.at_infinity += 1;
            continue;
        }
        if failed {
            // A path that stalls just before t = 1 with z₀ shrinking is
            // heading for a singular solution at infinity (z₀ ~ (1 − t)^{1/m}).
            if t >= opts.endgame_t && z[0].norm() / zn < opts.endgame_z0 {
                result.at_infinity += 1;
            } else {
                result.failed += 1;
                result.failures.push((path, t, z[0].norm() / zn));
            }
            continue;
        }
        // Finite endpoint: polish on the affine system.
        let mut x: Vec<C> = (1..m).map(|k| z[k] / z[0]).collect();
        polish(sys, &mut x, opts.polish_iterations);
        let residual = sys.residual(&x);
        if !x.iter().all(|c| c.re.is_finite() && c.im.is_finite())
            || residual.is_nan()
            || residual > opts.accept_residual
        {
            if z[0].norm() / zn < opts.endgame_z0 {
                result.at_infinity += 1;
            } else {
                result.failed += 1;
                result.failures.push((path, t, z[0].norm() / zn));
            }
            continue;
        }
        let scale = 1.0 + x.iter().map(|c| c.norm()).fold(0.0, f64::max);
        if result.solutions.iter().any(|s| {
            s.x.iter()
                .zip(&x)
                .map(|(a, b)| (a - b).norm())
                .fold(0.0, f64::max)
                < 1e-8 * scale
        }) {
            result.duplicates += 1;
            continue;
        }
        let is_real = x
            .iter()
            .all(|c| c.im.abs() <= opts.real_tol * (1.0 + c.norm()));
        result.solutions.push(HomotopySolution {
            x,
            residual,
            is_real,
            path,
        });
    }
    result
}

/// Newton's method on the affine system (stops when the residual stops
/// decreasing).
pub(crate) fn polish(sys: &PolySystem, x: &mut [C], iters: usize) {
    let n = sys.nvars();
    let mut jac = vec![C::new(0.0, 0.0); n * n];
    let mut rhs = vec![C::new(0.0, 0.0); n];
    let mut grad = vec![C::new(0.0, 0.0); n];
    let mut res = sys.residual(x);
    for _ in 0..iters {
        for (i, p) in sys.polys.iter().enumerate() {
            let v = p.eval_grad(x, &mut grad);
            rhs[i] = -v;
            jac[i * n..(i + 1) * n].copy_from_slice(&grad);
        }
        if !solve_in_place(&mut jac, &mut rhs, n) {
            return;
        }
        let old: Vec<C> = x.to_vec();
        for k in 0..n {
            x[k] += rhs[k];
        }
        let r = sys.residual(x);
        if r.is_nan() || r > res {
            x.copy_from_slice(&old);
            return;
        }
        if r == res || r == 0.0 {
            return;
        }
        res = r;
    }
}
