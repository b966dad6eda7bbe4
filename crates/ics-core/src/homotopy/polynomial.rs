//! Sparse multivariate polynomials with complex coefficients.

use num_complex::Complex64;

/// A term `coeff · Π x_k^{exps[k]}`.
#[derive(Clone, Debug, PartialEq)]
pub struct Term {
    /// Coefficient.
    pub coeff: Complex64,
    /// Exponent of each variable.
    pub exps: Vec<u32>,
}

/// A polynomial in `nvars` variables, as a list of terms.
///
/// ```
/// use ics_core::homotopy::Polynomial;
/// use num_complex::Complex64 as C;
/// // p = x² y − 3
/// let mut p = Polynomial::new(2);
/// p.add_real(1.0, &[2, 1]);
/// p.add_real(-3.0, &[0, 0]);
/// assert_eq!(p.degree(), 3);
/// let v = p.eval(&[C::new(1.0, 0.0), C::new(3.0, 0.0)]);
/// assert_eq!(v, C::new(0.0, 0.0));
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Polynomial {
    /// Number of variables.
    pub nvars: usize,
    /// The terms.
    pub terms: Vec<Term>,
}

impl Polynomial {
    /// The zero polynomial.
    pub fn new(nvars: usize) -> Self {
        Polynomial {
            nvars,
            terms: Vec::new(),
        }
    }
    /// Add a term with a complex coefficient.
    pub fn add(&mut self, coeff: Complex64, exps: &[u32]) {
        assert_eq!(
            exps.len(),
            self.nvars,
            "exponent vector has the wrong length"
        );
        if coeff != Complex64::new(0.0, 0.0) {
            self.terms.push(Term {
                coeff,
                exps: exps.to_vec(),
            });
        }
    }
    /// Add a term with a real coefficient.
    pub fn add_real(&mut self, coeff: f64, exps: &[u32]) {
        self.add(Complex64::new(coeff, 0.0), exps);
    }
    /// Total degree.
    pub fn degree(&self) -> u32 {
        self.terms
            .iter()
            .map(|t| t.exps.iter().sum::<u32>())
            .max()
            .unwrap_or(0)
    }
    /// Value at `x`.
    pub fn eval(&self, x: &[Complex64]) -> Complex64 {
        let mut s = Complex64::new(0.0, 0.0);
        for t in &self.terms {
            let mut v = t.coeff;
            for (k, &e) in t.exps.iter().enumerate() {
                if e > 0 {
                    v *= x[k].powu(e);
                }
            }
            s += v;
        }
        s
    }
    /// Value and gradient at `x` (`grad` has length `nvars`).
    pub fn eval_grad(&self, x: &[Complex64], grad: &mut [Complex64]) -> Complex64 {
        for g in grad.iter_mut() {
            *g = Complex64::new(0.0, 0.0);
        }
        let mut s = Complex64::new(0.0, 0.0);
        for t in &self.terms {
            let mut v = t.coeff;
            for (k, &e) in t.exps.iter().enumerate() {
                if e > 0 {
                    v *= x[k].powu(e);
                }
            }
            s += v;
            for (k, &e) in t.exps.iter().enumerate() {
                if e == 0 {
                    continue;
                }
                let mut d = t.coeff * e as f64;
                for (m, &em) in t.exps.iter().enumerate() {
                    let p = if m == k { em - 1 } else { em };
                    if p > 0 {
                        d *= x[m].powu(p);
                    }
                }
                grad[k] += d;
            }
        }
        s
    }
    /// The largest coefficient modulus (for scaling residuals).
    pub fn coeff_scale(&self) -> f64 {
        self.terms
            .iter()
            .map(|t| t.coeff.norm())
            .fold(0.0, f64::max)
    }
}

/// A square system of polynomials (as many equations as variables).
#[derive(Clone, Debug, PartialEq)]
pub struct PolySystem {
    /// The equations.
    pub polys: Vec<Polynomial>,
}

impl PolySystem {
    /// A system from its equations; panics unless it is square.
    pub fn new(polys: Vec<Polynomial>) -> Self {
        let n = polys.len();
        assert!(polys.iter().all(|p| p.nvars == n), "system must be square");
        PolySystem { polys }
    }
    /// Number of variables (= equations).
    pub fn nvars(&self) -> usize {
        self.polys.len()
    }
    /// The Bézout number `Π deg f_i` (the number of homotopy paths).
    pub fn bezout_number(&self) -> u64 {
        self.polys
            .iter()
            .map(|p| p.degree().max(1) as u64)
            .product()
    }
    /// The system in PHCpack's input format (`n`, then one polynomial per
    /// line ending in `;`, variables `x1..xn`; real coefficients only, the
    /// imaginary parts are dropped).
    ///
    /// ```
    /// use ics_core::homotopy::{PolySystem, Polynomial};
    /// let mut p = Polynomial::new(1);
    /// p.add_real(1.0, &[2]);
    /// p.add_real(-2.0, &[0]);
    /// let s = PolySystem::new(vec![p]).to_phc();
    /// assert!(s.starts_with("1\n") && s.contains("x1^2") && s.trim_end().ends_with(';'));
    /// ```
    pub fn to_phc(&self) -> String {
        let mut out = format!("{}\n", self.nvars());
        for p in &self.polys {
            let mut line = String::new();
            for t in &p.terms {
                let c = t.coeff.re;
                if c == 0.0 {
                    continue;
                }
                line.push_str(if c < 0.0 { " - " } else { " + " });
                line.push_str(&format!("{:.17e}", c.abs()).replace('e', "E"));
                for (k, &e) in t.exps.iter().enumerate() {
                    match e {
                        0 => {}
                        1 => line.push_str(&format!("*x{}", k + 1)),
                        _ => line.push_str(&format!("*x{}^{e}", k + 1)),
                    }
                }
            }
            if line.is_empty() {
                line.push_str(" 0");
            }
            out.push_str(line.trim_start_matches(" + "));
            out.push_str(";\n");
        }
        out
    }
    /// Largest residual `|f_i(x)| / scale_i`.
    pub fn residual(&self, x: &[Complex64]) -> f64 {
        self.polys
            .iter()
            .map(|p| p.eval(x).norm() / p.coeff_scale().max(1e-300))
            .fold(0.0, f64::max)
    }
}
