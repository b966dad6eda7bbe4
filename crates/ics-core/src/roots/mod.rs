//! Univariate polynomial roots and the trigonometric equations of chapters
//! 4 and 5.

mod poly;
mod trig;

pub use poly::{eval_poly, poly_roots, real_roots};
pub use trig::{solve_cos_sin, TrigQuadratic};
