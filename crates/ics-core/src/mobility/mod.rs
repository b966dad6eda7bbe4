//! Rigid-body mobility theory (thesis ch. 2 and §3.3): equilibrium,
//! essential equilibrium, force/form closure, second-order immobility of a
//! polyhedron touched by spherical fingers (eq. 3.2) and of a polygon
//! touched by disc fingers, and the stability test of §3.3.2.
//!
//! Conventions: a contact is given on the *body*: the contact point `p`,
//! the body's **inward** unit normal `n` there, and the finger radius `r`.
//! The contact wrench is `(n, p × n)`; a twist `t` is first-order free for
//! that contact when `w · t ≥ 0` (the body moves away from the finger).
//!
//! Every test returns a value that explains itself.

mod equilibrium;
mod random;
mod report;
mod second_order;
mod stability;

pub use equilibrium::{
    closure, equilibrium, essential_equilibrium, first_order_escape, max_min_equilibrium, Closure,
    Equilibrium, EssentialEquilibrium,
};
pub use random::random_equilibrium;
pub use report::{MobilityClass, MobilityReport};
pub use second_order::{
    classify2, classify3, curvature_matrix3, curvature_scalar2, DiscContact, EscapeOrder,
    Mobility2, Mobility3, SphereContact,
};
pub use stability::{stability2, stability3, stiffness_matrix2, stiffness_matrix3, Stability};
