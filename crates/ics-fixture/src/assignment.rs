//! Face assignments: a face quadruple in essential equilibrium with its
//! faces split between the plates (type II: three on plate 1, one on
//! plate 2; type I: two and two), and the distance ranges of its shell
//! pruning.

use crate::faces::{distance_ranges, equilibrium_subfaces, equilibrium_weights};
use crate::params::{FixtureParams, FixtureType};
use ics_core::geometry::{ConvexPolyhedron, DistanceRange};
use ics_core::math::{Real, Vector3};
use ics_core::Pruning;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};

/// Which fixture types to plan.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum TypeSelection {
    /// Type I only.
    I,
    /// Type II only.
    II,
    /// Both (type I first).
    Both,
}

impl TypeSelection {
    /// The selected types, in output order.
    pub fn kinds(&self) -> &'static [FixtureType] {
        match self {
            TypeSelection::I => &[FixtureType::I],
            TypeSelection::II => &[FixtureType::II],
            TypeSelection::Both => &[FixtureType::I, FixtureType::II],
        }
    }
    /// `I`, `II` or `both`.
    pub fn name(&self) -> &'static str {
        match self {
            TypeSelection::I => "I",
            TypeSelection::II => "II",
            TypeSelection::Both => "both",
        }
    }
}

/// A face quadruple with its faces assigned to the plates.
#[derive(Clone, Debug, PartialEq)]
pub struct Assignment {
    /// Type I or II.
    pub kind: FixtureType,
    /// Plate-1 faces in increasing order, then plate-2 faces in increasing
    /// order.
    pub faces: [usize; 4],
    /// Whether each locator is on plate 2.
    pub plate2: [bool; 4],
    /// Inward unit normals (part frame).
    pub normals: [Vector3; 4],
    /// Offsets of the faces grown by the locator radius: a locator centre
    /// `c` (part frame) touches face `i` when `n_i · c = offsets[i]`.
    pub offsets: [Real; 4],
    /// Equilibrium weights (positive, sum 1).
    pub lambda: [Real; 4],
    /// Centre-distance ranges between the whole faces (S).
    pub shells: [[DistanceRange; 4]; 4],
    /// Centre-distance ranges between the equilibrium sub-faces (P+S);
    /// `None` when the equilibrium LP is infeasible.
    pub subfaces: Option<[[DistanceRange; 4]; 4]>,
}

impl Assignment {
    /// The distance ranges of a pruning mode (`None` for N, and for P+S
    /// when the LP rejected the quadruple: see [`Assignment::rejected`]).
    pub fn ranges(&self, pruning: Pruning) -> Option<&[[DistanceRange; 4]; 4]> {
        match pruning {
            Pruning::None => None,
            Pruning::Shells => Some(&self.shells),
            Pruning::Full => self.subfaces.as_ref(),
        }
    }
    /// Whether a pruning mode rejects the whole assignment (P+S with an
    /// infeasible equilibrium LP).
    pub fn rejected(&self, pruning: Pruning) -> bool {
        pruning == Pruning::Full && self.subfaces.is_none()
    }
}

/// The plate splits of a sorted quadruple for one type: index sets of the
/// plate-1 faces.
fn splits(kind: FixtureType) -> &'static [[bool; 4]] {
    match kind {
        // plate2 flags per position of the sorted quadruple.
        FixtureType::II => &[
            [false, false, false, true],
            [false, false, true, false],
            [false, true, false, false],
            [true, false, false, false],
        ],
        FixtureType::I => &[
            [false, false, true, true],
            [false, true, false, true],
            [false, true, true, false],
            [true, false, false, true],
            [true, false, true, false],
            [true, true, false, false],
        ],
    }
}

/// Every assignment of the part, with the number of face quadruples in
/// essential equilibrium. Order: quadruples lexicographically, then types
/// (I before II), then splits. The equilibrium LPs run in parallel.
pub fn assignments(
    part: &ConvexPolyhedron,
    params: &FixtureParams,
    types: TypeSelection,
) -> (u64, Vec<Assignment>) {
    let nf = part.face_count();
    let scale = part.diameter().max(1.0);
    let tol = params.tol;
    let slack = 10.0 * tol.length_at(scale);
    let eps = 10.0 * tol.length_at(scale);
    let r = params.locator_radius;
    let mut quads = Vec::new();
    for a in 0..nf {
        for b in (a + 1)..nf {
            for c in (b + 1)..nf {
                for d in (c + 1)..nf {
                    let f = [a, b, c, d];
                    let n = f.map(|i| part.normal(i));
                    if let Some(l) = equilibrium_weights(&n, tol.angle.max(1e-9)) {
                        quads.push((f, l));
                    }
                }
            }
        }
    }
    let per_quad: Vec<Vec<Assignment>> = quads
        .par_iter()
        .map(|(f, l)| {
            let n = f.map(|i| part.normal(i));
            let whole: [Vec<_>; 4] = f.map(|i| part.grown_face_vertices(i, r));
            let shells = distance_ranges(&whole, &n, eps);
            let sub = equilibrium_subfaces(part, f, l, r, slack)
                .map(|loops| distance_ranges(&loops, &n, eps));
            let mut out = Vec::new();
            for &kind in types.kinds() {
                for split in splits(kind) {
                    let order: Vec<usize> = (0..4)
                        .filter(|&i| !split[i])
                        .chain((0..4).filter(|&i| split[i]))
                        .collect();
                    let perm = |i: usize| order[i];
                    let pick = |m: &[[DistanceRange; 4]; 4]| {
                        let mut o = [[DistanceRange { min: 0.0, max: 0.0 }; 4]; 4];
                        for i in 0..4 {
                            for j in 0..4 {
                                o[i][j] = m[perm(i)][perm(j)];
                            }
                        }
                        o
                    };
                    out.push(Assignment {
                        kind,
                        faces: [0, 1, 2, 3].map(|i| f[perm(i)]),
                        plate2: [0, 1, 2, 3].map(|i| split[perm(i)]),
                        normals: [0, 1, 2, 3].map(|i| n[perm(i)]),
                        offsets: [0, 1, 2, 3].map(|i| part.offset(f[perm(i)]) - r),
                        lambda: [0, 1, 2, 3].map(|i| l[perm(i)]),
                        shells: pick(&shells),
                        subfaces: sub.as_ref().map(pick),
                    });
                }
            }
            out
        })
        .collect();
    (quads.len() as u64, per_quad.into_iter().flatten().collect())
}

#[cfg(test)]
mod tests {
    use super::*;
    use ics_core::shapes;

    #[test]
    fn tetrahedron_has_ten_assignments() {
        let part = shapes::builtin_tetrahedron();
        let (q, a) = assignments(&part, &FixtureParams::default(), TypeSelection::Both);
        assert_eq!(q, 1);
        assert_eq!(a.len(), 10);
        for x in &a {
            let plate1 = x.plate2.iter().filter(|p| !**p).count();
            assert_eq!(plate1, x.kind.plate1_count());
            // Plate-1 faces first, each plate sorted.
            assert!(x.plate2.windows(2).all(|w| w[0] <= w[1]));
            let k = plate1;
            assert!(x.faces[..k].windows(2).all(|w| w[0] < w[1]));
            assert!(x.faces[k..].windows(2).all(|w| w[0] < w[1]));
        }
    }

    #[test]
    fn cube_has_no_essential_quadruple() {
        // Any four cube faces include three with coplanar normals.
        let (q, a) = assignments(
            &shapes::builtin_cube(),
            &FixtureParams::default(),
            TypeSelection::Both,
        );
        assert_eq!((q, a.len()), (0, 0));
    }
}
