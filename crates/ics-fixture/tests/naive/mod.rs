//! A naive fixture enumerator, independent of the planner's face
//! assignments, shell scan, pruning and pose checks: every face quadruple
//! and plate split, every *absolute* hole of the K×K plates and every
//! *physical* height 0..H−1 of every locator, each configuration solved
//! with the eigen pose solver (itself checked against homotopy
//! continuation in `tests/pose.rs`) and checked from the placed part. The
//! results are then reduced to the planner's relative form (locator 1 at
//! the origin, the first plate-2 locator at height 0) for comparison.

#![allow(dead_code)]

use ics_core::geometry::ConvexPolyhedron;
use ics_core::math::{Point3, Real, Vector3};
use ics_core::mobility::{curvature_matrix3, SphereContact};
use ics_fixture::pose::{solve_pose, PoseProblem};
use ics_fixture::{Fixture, FixtureParams, FixtureType, Locator, TypeSelection};
use std::collections::BTreeMap;

/// A fixture up to translation: type, faces (plate 1 increasing, then
/// plate 2 increasing) and relative locators.
pub type Key = (FixtureType, [usize; 4], [Locator; 4]);

/// The relative key of a planner fixture.
pub fn key_of(f: &Fixture) -> Key {
    (f.kind, f.faces, f.locators)
}

/// Equilibrium weights by a null vector of the 3×4 normal matrix (SVD),
/// scaled to sum 1; `None` unless they are all strictly of one sign and
/// the null space is one-dimensional.
fn weights(n: &[Vector3; 4]) -> Option<[Real; 4]> {
    let m = nalgebra::DMatrix::from_fn(4, 4, |r, c| if r < 3 { n[c][r] } else { 0.0 });
    let svd = m.svd(true, true);
    let vt = svd.v_t?;
    let mut sv: Vec<(usize, Real)> = svd.singular_values.iter().copied().enumerate().collect();
    sv.sort_by(|a, b| a.1.total_cmp(&b.1));
    // Two zero singular values: the padding row and the null space.
    if sv[1].1 < 1e-9 {
        return None;
    }
    let l: Vec<Real> = (0..4).map(|k| vt[(sv[0].0, k)]).collect();
    let s: Real = l.iter().sum();
    let l: Vec<Real> = l.iter().map(|x| x / s).collect();
    (l.iter().all(|&x| x > 1e-9)).then(|| [l[0], l[1], l[2], l[3]])
}

/// Every fixture found by brute force, with its relative δ values.
pub fn naive_fixtures(
    part: &ConvexPolyhedron,
    p: &FixtureParams,
    types: TypeSelection,
) -> BTreeMap<Key, Vec<Real>> {
    let nf = part.face_count();
    let k = p.grid as i64;
    let hh = p.heights as i64;
    let r = p.locator_radius;
    let tol = p.tol.length_at(part.diameter());
    let holes: Vec<(i64, i64)> = (0..k).flat_map(|x| (0..k).map(move |y| (x, y))).collect();
    let mut out: BTreeMap<Key, Vec<Real>> = BTreeMap::new();
    for a in 0..nf {
        for b in (a + 1)..nf {
            for c in (b + 1)..nf {
                for d in (c + 1)..nf {
                    let quad = [a, b, c, d];
                    let n = quad.map(|f| part.normal(f));
                    let Some(lambda) = weights(&n) else {
                        continue;
                    };
                    for mask in 0u32..16 {
                        let plate2: Vec<bool> = (0..4).map(|i| mask >> i & 1 == 1).collect();
                        let n2 = plate2.iter().filter(|x| **x).count();
                        let kind = match n2 {
                            2 => FixtureType::I,
                            1 => FixtureType::II,
                            _ => continue,
                        };
                        if !types.kinds().contains(&kind) {
                            continue;
                        }
                        // Plate-1 faces increasing, then plate-2 faces.
                        let order: Vec<usize> = (0..4)
                            .filter(|&i| !plate2[i])
                            .chain((0..4).filter(|&i| plate2[i]))
                            .collect();
                        let faces = [0, 1, 2, 3].map(|i| quad[order[i]]);
                        let on2 = [0, 1, 2, 3].map(|i| plate2[order[i]]);
                        let lam = [0, 1, 2, 3].map(|i| lambda[order[i]]);
                        search(part, p, kind, faces, on2, lam, &holes, hh, r, tol, &mut out);
                    }
                }
            }
        }
    }
    out
}

#[allow(clippy::too_many_arguments)]
fn search(
    part: &ConvexPolyhedron,
    p: &FixtureParams,
    kind: FixtureType,
    faces: [usize; 4],
    on2: [bool; 4],
    lambda: [Real; 4],
    holes: &[(i64, i64)],
    hh: i64,
    r: Real,
    tol: Real,
    out: &mut BTreeMap<Key, Vec<Real>>,
) {
    let normals = faces.map(|f| part.normal(f));
    let offsets = faces.map(|f| part.offset(f) - r);
    let nh = holes.len();
    let total_heights = (hh as usize).pow(4);
    let mut idx = [0usize; 4];
    let count = nh.pow(4);
    for code in 0..count {
        let mut c = code;
        for i in idx.iter_mut() {
            *i = c % nh;
            c /= nh;
        }
        // One locator per hole on each plate.
        let clash = (0..4).any(|i| ((i + 1)..4).any(|j| on2[i] == on2[j] && idx[i] == idx[j]));
        if clash {
            continue;
        }
        for hcode in 0..total_heights {
            let mut hc = hcode;
            let ph: [i64; 4] = std::array::from_fn(|_| {
                let v = (hc % hh as usize) as i64;
                hc /= hh as usize;
                v
            });
            // Plate 1's surface at z = 0, plate 2's at z = G (unknown):
            // a plate-2 centre is at G − h·step.
            let base: [Point3; 4] = std::array::from_fn(|i| {
                let (x, y) = holes[idx[i]];
                let z = ph[i] as Real * p.height_step;
                Point3::new(
                    x as Real * p.pitch,
                    y as Real * p.pitch,
                    if on2[i] { -z } else { z },
                )
            });
            let prob = PoseProblem {
                normals,
                offsets,
                lambda,
                base,
                plate2: on2,
            };
            for s in solve_pose(&prob) {
                let gap = s.delta;
                if gap <= 0.0 {
                    continue;
                }
                let placed = part.placed(&s.pose);
                let centre = |i: usize| prob.center(i, gap);
                let mut ok = true;
                let mut contacts = Vec::with_capacity(4);
                for i in 0..4 {
                    let f = faces[i];
                    let nw = placed.normal(f);
                    // Plate-1 faces face down (inward normal up), plate-2 up.
                    let up = if on2[i] { -nw.z } else { nw.z };
                    let c = centre(i);
                    let foot = c - nw * placed.plane(f).signed_distance(&c);
                    if up <= p.tol.angle || !placed.face_contains(f, &foot, tol) {
                        ok = false;
                        break;
                    }
                    contacts.push(SphereContact {
                        point: foot,
                        normal: nw,
                        radius: r,
                    });
                }
                if !ok {
                    continue;
                }
                if placed
                    .vertices()
                    .iter()
                    .any(|v| v.z < -tol || v.z > gap + tol)
                {
                    continue;
                }
                let kmat = curvature_matrix3(&contacts, &lambda);
                if -kmat.symmetric_eigenvalues().max() <= p.tol.eigen * part.diameter().max(1.0) {
                    continue;
                }
                // Relative form: cells from locator 1, heights from each
                // plate's first locator; δ between their centres.
                let first2 = (0..4).find(|&i| on2[i]).expect("a plate-2 locator");
                let (x0, y0) = holes[idx[0]];
                let locators: [Locator; 4] = std::array::from_fn(|i| {
                    let (x, y) = holes[idx[i]];
                    let reference = if on2[i] { ph[first2] } else { ph[0] };
                    Locator {
                        plate: if on2[i] { 2 } else { 1 },
                        cell: [x - x0, y - y0],
                        height: ph[i] - reference,
                    }
                });
                let delta = centre(first2).z - centre(0).z;
                let deltas = out.entry((kind, faces, locators)).or_default();
                if !deltas.iter().any(|d| (d - delta).abs() < 1e-6) {
                    deltas.push(delta);
                }
            }
        }
    }
}

/// Compare the planner's fixtures with the naive ones: the same keys with
/// the same δ values (to 1e−6). Returns a description of the first few
/// differences, empty when they agree.
pub fn differences(found: &[Fixture], naive: &BTreeMap<Key, Vec<Real>>) -> Vec<String> {
    let mut mine: BTreeMap<Key, Vec<Real>> = BTreeMap::new();
    for f in found {
        mine.entry(key_of(f)).or_default().push(f.plate_separation);
    }
    let mut diffs = Vec::new();
    let close = |a: &[Real], b: &[Real]| {
        a.len() == b.len() && a.iter().all(|x| b.iter().any(|y| (x - y).abs() < 1e-6))
    };
    for (k, d) in naive {
        match mine.get(k) {
            Some(m) if close(m, d) => {}
            m => diffs.push(format!("naive {k:?} δ {d:?}, planner {m:?}")),
        }
    }
    for (k, m) in &mine {
        if !naive.contains_key(k) {
            diffs.push(format!("planner only {k:?} δ {m:?}"));
        }
    }
    diffs
}
