//! Exact symmetries of the fixturing device (§3.4.2; docs/theory.md,
//! "Symmetry reduction").
//!
//! * **Quarter turns.** Turning the whole world by 90° about the vertical
//!   line through locator 1 maps the square hole grid onto itself, keeps
//!   both plates, every height and δ, and maps a fixture of a face
//!   assignment to a fixture of the same assignment with the hole offsets
//!   `(x, y) ↦ (−y, x)`. Locator 2 is never in locator 1's hole column
//!   (plate-1 holes are distinct), so exactly one of the four turns puts
//!   its offset in the quadrant `x > 0, y ≥ 0` ([`canonical_offset`]): the
//!   planner solves only those candidates and emits the four turns of each
//!   fixture found.
//! * **Plate flip** (type I only). Turning the world by 180° about the x
//!   axis swaps the plates (plate 2 becomes the lower one) and maps a type I
//!   fixture with plate-1 faces `A` and plate-2 faces `B` to one with
//!   plate-1 faces `B` and plate-2 faces `A` ([`flip_plates`]). The planner
//!   enumerates only the splits whose plate 1 holds the quadruple's
//!   smallest face and emits the flips of their fixtures for the others.
//!
//! Both maps are exact in floating point (coordinates are only permuted
//! and negated, apart from one translation by a locator centre for the
//! flip), so the images pass the same checks as the fixtures they come
//! from.

use crate::fixture::{Fixture, Locator};
use crate::params::FixtureType;
use ics_core::math::{Matrix3, Point3, Pose3, Vector3};

/// Whether a plate-1 hole offset of locator 2 is the canonical one of its
/// four quarter turns: `x > 0, y ≥ 0`.
pub fn canonical_offset(x: i64, y: i64) -> bool {
    x > 0 && y >= 0
}

/// `(x, y) ↦ (−y, x)`, `k` times.
pub fn turn_cell(c: [i64; 2], k: u8) -> [i64; 2] {
    let mut c = c;
    for _ in 0..(k % 4) {
        c = [-c[1], c[0]];
    }
    c
}

fn turn_vec(v: &Vector3, k: u8) -> Vector3 {
    let mut v = *v;
    for _ in 0..(k % 4) {
        v = Vector3::new(-v.y, v.x, v.z);
    }
    v
}

/// The world rotation by `k` quarter turns about the vertical axis.
fn turn_matrix(k: u8) -> Matrix3 {
    Matrix3::from_columns(&[
        turn_vec(&Vector3::x(), k),
        turn_vec(&Vector3::y(), k),
        Vector3::z(),
    ])
}

/// A fixture turned by `k` quarter turns about the vertical line through
/// locator 1 (the world origin): same faces, heights and δ, hole offsets
/// `(x, y) ↦ (−y, x)` per turn, pose `R ↦ Q R`, `t ↦ Q t`.
///
/// ```
/// use ics_fixture::symmetry::turn_fixture;
/// # use ics_fixture::*;
/// # use ics_core::shapes;
/// let part = shapes::builtin_tetrahedron();
/// let p = FixtureParams { grid: 3, heights: 2, ..FixtureParams::default() };
/// let set = all_fixtures(&part, &p, TypeSelection::Both, Pruning::Full).unwrap();
/// let f = &set.fixtures[0];
/// let g = turn_fixture(f, 1);
/// assert_eq!(g.locators[1].cell, [-f.locators[1].cell[1], f.locators[1].cell[0]]);
/// assert_eq!(turn_fixture(&g, 3), *f);
/// ics_fixture::verify::verify_fixture(&part, &p, &g).unwrap();
/// ```
pub fn turn_fixture(f: &Fixture, k: u8) -> Fixture {
    let q = turn_matrix(k);
    let tp = |p: &Point3| Point3::from(turn_vec(&p.coords, k));
    Fixture {
        locators: f.locators.map(|l| Locator {
            cell: turn_cell(l.cell, k),
            ..l
        }),
        locator_centers: f.locator_centers.map(|c| tp(&c)),
        pose: Pose3::new(q * f.pose.rotation, turn_vec(&f.pose.translation, k)),
        contacts: f.contacts.map(|c| tp(&c)),
        ..f.clone()
    }
}

/// The plate flip of a type I fixture (180° about the x axis through
/// locator 3's centre, then relabelled): plate-1 faces `[f₃, f₄]`, plate-2
/// faces `[f₁, f₂]`; new locator 1 is old locator 3, and δ is unchanged.
/// `None` for type II (the flip of three-plus-one is one-plus-three, not a
/// configuration of the device).
pub fn flip_plates(f: &Fixture) -> Option<Fixture> {
    if f.kind != FixtureType::I {
        return None;
    }
    // World map: p ↦ F (p − c₃) with F = diag(1, −1, −1); the new frame's
    // origin is old locator 3's centre (x₃·pitch, y₃·pitch, δ).
    let c3 = f.locator_centers[2];
    let map = |p: &Point3| Point3::new(p.x - c3.x, -(p.y - c3.y), -(p.z - c3.z));
    let order = [2usize, 3, 0, 1];
    let l = &f.locators;
    let cell = |i: usize| [l[i].cell[0] - l[2].cell[0], -(l[i].cell[1] - l[2].cell[1])];
    let locators = [
        Locator {
            plate: 1,
            cell: [0, 0],
            height: 0,
        },
        Locator {
            plate: 1,
            cell: cell(3),
            height: l[3].height,
        },
        Locator {
            plate: 2,
            cell: cell(0),
            height: 0,
        },
        Locator {
            plate: 2,
            cell: cell(1),
            height: l[1].height,
        },
    ];
    let flip = Matrix3::from_diagonal(&Vector3::new(1.0, -1.0, -1.0));
    let t = f.pose.translation - c3.coords;
    Some(Fixture {
        kind: FixtureType::I,
        faces: order.map(|i| f.faces[i]),
        locators,
        locator_centers: order.map(|i| map(&f.locator_centers[i])),
        plate_separation: f.plate_separation,
        pose: Pose3::new(flip * f.pose.rotation, flip * t),
        contacts: order.map(|i| map(&f.contacts[i])),
        equilibrium_weights: order.map(|i| f.equilibrium_weights[i]),
        immobility_margin: f.immobility_margin,
        stable: f.stable,
        residual: f.residual,
    })
}

/// The fixtures of one symmetry orbit, in emission order: the four quarter
/// turns of `f` (starting with `f`), then, when `flip` is set, the plate
/// flips of those four.
pub fn orbit(f: &Fixture, flip: bool, out: &mut Vec<Fixture>) {
    let start = out.len();
    for k in 0..4 {
        out.push(turn_fixture(f, k));
    }
    if flip {
        for i in start..start + 4 {
            if let Some(g) = flip_plates(&out[i]) {
                out.push(g);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn canonical_offsets_pick_one_turn_of_each_nonzero_cell() {
        for x in -4..=4 {
            for y in -4..=4 {
                if (x, y) == (0, 0) {
                    continue;
                }
                let n = (0..4)
                    .filter(|&k| {
                        let [a, b] = turn_cell([x, y], k);
                        canonical_offset(a, b)
                    })
                    .count();
                assert_eq!(n, 1, "({x}, {y})");
            }
        }
        assert!(!canonical_offset(0, 0));
    }

    #[test]
    fn turns_compose() {
        for k in 0..4u8 {
            let m = turn_matrix(k);
            assert!((m.determinant() - 1.0).abs() < 1e-15);
            assert_eq!(turn_cell(turn_cell([3, -2], k), 4 - k), [3, -2]);
        }
    }
}
