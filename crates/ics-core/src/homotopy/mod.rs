//! Homotopy continuation for small square polynomial systems (the solver
//! the thesis used for the fixture pose, §3.4.3).
//!
//! The system is homogenized and tracked in projective space on a random
//! affine chart, from the total-degree start system `z_i^{d_i} = z_0^{d_i}`
//! with the "gamma trick" `H = (1 − t) γ g + t f` (random complex `γ`), by
//! an adaptive RK4 predictor and Newton corrector. Paths that end with
//! `z_0 ≈ 0` are solutions at infinity; finite endpoints are polished by
//! Newton's method on the original system.

mod linalg;
mod polynomial;
mod track;

pub use polynomial::{PolySystem, Polynomial, Term};
pub use track::{solve_total_degree, HomotopyOptions, HomotopyResult, HomotopySolution};
