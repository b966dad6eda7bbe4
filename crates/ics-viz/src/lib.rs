//! # ics-viz
//!
//! Self-contained SVG output: a small document builder in world
//! coordinates ([`Svg`]), line plots ([`Plot`]) and orthographic views of
//! polyhedra ([`SolidView`]), the device pictures ([`gripper`], [`fixture`], [`robots`], [`robots_ch6`], [`friction`]) and
//! pictures of physics runs ([`sim`]). No fonts or external renderers are needed;
//! the files open in any browser.
//!
//! ```
//! use ics_viz::{Svg, Style, Bounds};
//! use ics_core::math::Point2;
//! let mut s = Svg::new(Bounds::new(0.0, 0.0, 10.0, 10.0), 200.0);
//! s.circle(Point2::new(5.0, 5.0), 1.0, &Style::fill("#c33"));
//! let text = s.render();
//! assert!(text.starts_with("<svg") && text.contains("<circle"));
//! ```

pub mod fixture;
pub mod friction;
pub mod gripper;
mod plot;
pub mod robots;
pub mod robots_ch6;
pub mod sim;
mod solid;
mod svg;

pub use plot::{Plot, Series};
pub use solid::SolidView;
pub use svg::{escape, Bounds, Style, Svg};

/// A categorical palette (colour-blind friendly, Okabe–Ito).
pub const PALETTE: [&str; 8] = [
    "#0072B2", "#D55E00", "#009E73", "#CC79A7", "#E69F00", "#56B4E9", "#F0E442", "#000000",
];
