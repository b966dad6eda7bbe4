//! # ics-fixture
//!
//! Modular fixtures (thesis ch. 3): two parallel plates with holes on a
//! K×K grid and a continuous separation δ, and four spherical locators of
//! radius `r`, each with one of H heights. Type I puts two locators on each
//! plate, type II three on the first plate and one on the second.
//!
//! * [`pose`]: the pose of a part touching four locators, by a 4×4
//!   generalized eigenproblem (at most four real poses).
//! * [`system`]: the thesis's degree-64 formulation, solved by homotopy
//!   continuation, as the reference.
//! * [`planted`]: random pose problems with a known solution.

pub mod planted;
pub mod pose;
pub mod system;
