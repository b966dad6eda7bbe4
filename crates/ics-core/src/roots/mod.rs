//! Univariate polynomial roots and the trigonometric equations of chapters
//! 4 and 5.

mod bracket;
mod poly;
mod trig;

pub use bracket::{real_roots_bracketed, real_roots_small, SmallRoots, MAX_SMALL_DEGREE};
pub use poly::{eval_poly, poly_roots, real_roots};
pub use trig::{solve_cos_sin, TrigQuadratic};
