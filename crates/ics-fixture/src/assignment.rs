//! Face assignments: a face quadruple in essential equilibrium with its
//! faces split between the plates (type II: three on plate 1, one on
//! plate 2; type I: two and two), and the distance ranges of its shell
//! pruning.

use crate::bounds::{margin_bound, vertical_offsets, UpCone};
use crate::faces::{distance_ranges, equilibrium_subfaces, equilibrium_weights};
use crate::invariants::RigidInvariants;
use crate::params::{FixtureParams, FixtureType};
use ics_core::geometry::{ConvexPolyhedron, DistanceRange};
use ics_core::math::{Real, Vector3};
use ics_core::Pruning;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;

/// Which fixture types to plan.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize, schemars::JsonSchema)]
pub enum TypeSelection {
    /// Type I only.
    I,
    /// Type II only.
    II,
    /// Both (type I first).
    #[serde(rename = "both")]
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
    /// Parse `I`, `II` or `both` (any case).
    pub fn parse(s: &str) -> Result<TypeSelection, String> {
        [TypeSelection::I, TypeSelection::II, TypeSelection::Both]
            .into_iter()
            .find(|t| t.name().eq_ignore_ascii_case(s))
            .ok_or_else(|| format!("unknown fixture type '{s}': expected I, II or both"))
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

impl std::str::FromStr for TypeSelection {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, Self::Err> {
        TypeSelection::parse(s)
    }
}

impl std::fmt::Display for TypeSelection {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.name())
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
    /// Rule O: whether some up direction makes every plate-1 face face
    /// down and every plate-2 face face up ([`UpCone`]).
    pub cone_ok: bool,
    /// Rule H: intervals of the world height differences `z(c_j) − z(c_i)`
    /// ([`vertical_offsets`] over the equilibrium sub-faces); `None` when P
    /// or rule O rejects the assignment.
    pub offsets_z: Option<[[(Real, Real); 4]; 4]>,
    /// Rule G: ranges of the rigid invariants of the centres over the
    /// equilibrium sub-faces ([`RigidInvariants`]); `None` when P or rule
    /// O rejects the assignment.
    pub invariants: Option<RigidInvariants>,
    /// An upper bound on the immobility margin of its fixtures
    /// ([`margin_bound`], filled in by [`set_margin_bounds`]); `+∞` when
    /// none was computed.
    pub margin_bound: Real,
    /// For a type I split whose plate 1 does not hold the quadruple's
    /// smallest face: the index (in the list of [`assignments`]) of its
    /// plate flip, whose fixtures map onto this one's
    /// ([`flip_plates`](crate::symmetry::flip_plates)).
    pub flip_of: Option<usize>,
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
    /// Whether the exact rules (O, and P) reject the whole assignment.
    pub fn rejected_exact(&self) -> bool {
        self.subfaces.is_none() || !self.cone_ok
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
            let loops = equilibrium_subfaces(part, f, l, r, slack);
            let sub = loops.as_ref().map(|lp| distance_ranges(lp, &n, eps));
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
                    let normals = [0, 1, 2, 3].map(|i| n[perm(i)]);
                    let plate2 = [0, 1, 2, 3].map(|i| split[perm(i)]);
                    let cone = UpCone::new(&normals, &plate2);
                    let cone_ok = cone.may_be_nonempty(tol.angle);
                    let (offsets_z, invariants) = match (&loops, cone_ok) {
                        (Some(lp), true) => {
                            let ordered: [Vec<_>; 4] = [0, 1, 2, 3].map(|i| lp[perm(i)].clone());
                            (
                                Some(vertical_offsets(&cone, &ordered, eps)),
                                // A type I split without the smallest face
                                // on plate 1 is a plate flip, never scanned
                                // with the reductions (the only runs that
                                // use rule G).
                                if kind == FixtureType::I && split[0] {
                                    None
                                } else {
                                    RigidInvariants::new(&cone, &ordered, eps)
                                },
                            )
                        }
                        _ => (None, None),
                    };
                    out.push(Assignment {
                        kind,
                        faces: [0, 1, 2, 3].map(|i| f[perm(i)]),
                        plate2,
                        normals,
                        offsets: [0, 1, 2, 3].map(|i| part.offset(f[perm(i)]) - r),
                        lambda: [0, 1, 2, 3].map(|i| l[perm(i)]),
                        shells: pick(&shells),
                        subfaces: sub.as_ref().map(pick),
                        cone_ok,
                        offsets_z,
                        invariants,
                        margin_bound: Real::INFINITY,
                        flip_of: None,
                    });
                }
            }
            out
        })
        .collect();
    let mut all: Vec<Assignment> = per_quad.into_iter().flatten().collect();
    // Plate flips of type I: the split whose plate 1 lacks the quadruple's
    // smallest face is the flip of the split with the plates exchanged.
    for i in 0..all.len() {
        if all[i].kind != FixtureType::I || all[i].faces[0] < all[i].faces[2] {
            continue;
        }
        let want = [
            all[i].faces[2],
            all[i].faces[3],
            all[i].faces[0],
            all[i].faces[1],
        ];
        all[i].flip_of = all
            .iter()
            .position(|b| b.kind == FixtureType::I && b.faces == want);
    }
    (quads.len() as u64, all)
}

/// Fill in [`Assignment::margin_bound`] (one bound per face quadruple,
/// computed in parallel).
pub fn set_margin_bounds(part: &ConvexPolyhedron, params: &FixtureParams, asg: &mut [Assignment]) {
    let slack = 10.0 * params.tol.length_at(part.diameter().max(1.0));
    let mut quads: Vec<([usize; 4], [Real; 4])> = Vec::new();
    for a in asg.iter() {
        let mut order = [0, 1, 2, 3];
        order.sort_by_key(|&i| a.faces[i]);
        let key = order.map(|i| a.faces[i]);
        if !quads.iter().any(|q| q.0 == key) {
            quads.push((key, order.map(|i| a.lambda[i])));
        }
    }
    let bounds: HashMap<[usize; 4], Real> = quads
        .par_iter()
        .map(|(f, l)| {
            let b = margin_bound(part, f, l, params.locator_radius, slack);
            (*f, b.unwrap_or(Real::NEG_INFINITY))
        })
        .collect();
    for a in asg.iter_mut() {
        let mut key = a.faces;
        key.sort();
        a.margin_bound = bounds[&key];
    }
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
