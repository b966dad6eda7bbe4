//! Locator configurations (§3.4.2): the candidates of one face
//! assignment, by scan conversion of spherical shells (S, P+S) or over the
//! whole box of grid offsets (N).
//!
//! Locator 1 is on plate 1 at cell [0, 0], height 0 (its centre is the
//! world origin). For type II, locators 2 and 3 are on plate 1 (three
//! integer coordinates each) and locator 4 on plate 2 at height 0 (two
//! coordinates; its centre's z is the plate separation δ). For type I,
//! locator 2 is on plate 1, locator 3 on plate 2 at height 0 and locator 4
//! on plate 2 with a height relative to locator 3's.
//!
//! With shells, locator 2 lies in the shell around locator 1; locator 3
//! (type II) in the intersection of the shells around 1 and 2; locator 4
//! (type II) in the projection onto the plate of the intersection of three
//! shells: a disc scan followed by a check that the vertical line through
//! the hole meets all three shells at a common δ > 0. For type I, locator
//! 3 is found the same way from the shells around 1 and 2, and locator 4
//! in the shell around locator 3 (their offset does not depend on δ), with
//! a common δ for all five shell constraints.

use crate::fixture::Locator;
use crate::invariants::RigidInvariants;
use crate::params::{FixtureParams, FixtureType};
use ics_core::geometry::DistanceRange;
use ics_core::lattice::{
    scan_shells2, scan_shells3, CircularShell, IndexBox, Lattice2, Lattice3, SphericalShell,
};
use ics_core::math::{Point2, Point3, Real};
use std::sync::atomic::{AtomicBool, Ordering};

/// A locator configuration to solve: the locators and their centres, with
/// plate-2 centres given at δ = 0 (add `δ e_z`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Candidate {
    /// The four locators, in the assignment's face order.
    pub locators: [Locator; 4],
    /// Their centres; plate-2 centres without the `δ e_z` term.
    pub base: [Point3; 4],
}

/// The grid of one enumeration.
#[derive(Clone, Copy, Debug)]
pub struct Grid {
    /// Hole spacing.
    pub pitch: Real,
    /// Height increment.
    pub step: Real,
    /// Largest cell offset, K − 1.
    pub cells: i64,
    /// Largest height offset, H − 1.
    pub heights: i64,
}

impl Grid {
    /// The grid of some parameters.
    pub fn new(p: &FixtureParams) -> Self {
        Grid {
            pitch: p.pitch,
            step: p.height_step,
            cells: p.grid as i64 - 1,
            heights: p.heights as i64 - 1,
        }
    }
    fn point(&self, x: i64, y: i64, z: Real) -> Point3 {
        Point3::new(x as Real * self.pitch, y as Real * self.pitch, z)
    }
    fn lattice3(&self) -> Lattice3 {
        Lattice3 {
            spacing: [self.pitch, self.pitch, self.step],
            origin: [0.0; 3],
        }
    }
    fn lattice2(&self) -> Lattice2 {
        Lattice2 {
            spacing: [self.pitch, self.pitch],
            origin: [0.0; 2],
        }
    }
    /// Index bounds keeping the span of `{vals…, v}` at most `span`.
    fn span_bounds(vals: &[i64], span: i64) -> (i64, i64) {
        let lo = vals.iter().copied().max().unwrap_or(0) - span;
        let hi = vals.iter().copied().min().unwrap_or(0) + span;
        (lo, hi)
    }
}

/// Number of `m`-tuples of integers whose first entry is 0 and whose span
/// is at most `k − 1`: `k^m − (k − 1)^m` (one per translation class of
/// tuples in `[0, k − 1]^m`).
fn tuples1(k: u128, m: u32) -> u128 {
    k.pow(m) - (k - 1).pow(m)
}

/// The number of N candidates of one assignment (every configuration in
/// the box: cells spanning at most K − 1 on both axes, heights spanning at
/// most H − 1 on each plate, one locator per hole), by inclusion–exclusion
/// over coinciding holes. Type II: `(T₄ − 3T₃ + 2T₂)(H³ − (H−1)³)`; type
/// I: `(T₄ − 2T₃ + T₂)(2H − 1)²`, with `T_m = (K^m − (K−1)^m)²`. Counts
/// beyond `u64::MAX` (K = 100 with H = 1000) saturate.
///
/// ```
/// use ics_fixture::candidates::box_count;
/// use ics_fixture::params::FixtureType;
/// // K = 2, H = 1: T₄ = 225, T₃ = 49, T₂ = 9 (checked by brute force in
/// // the tests).
/// assert_eq!(box_count(FixtureType::II, 2, 1), 225 - 3 * 49 + 2 * 9);
/// assert_eq!(box_count(FixtureType::I, 2, 1), 225 - 2 * 49 + 9);
/// assert_eq!(box_count(FixtureType::II, 100, 1000), u64::MAX);
/// ```
pub fn box_count(kind: FixtureType, grid: usize, heights: usize) -> u64 {
    let k = grid as u128;
    let h = heights as u128;
    let t = |m: u32| tuples1(k, m).pow(2);
    let n = match kind {
        FixtureType::II => (t(4) - 3 * t(3) + 2 * t(2)) * tuples1(h, 3),
        FixtureType::I => (t(4) - 2 * t(3) + t(2)) * tuples1(h, 2).pow(2),
    };
    u64::try_from(n).unwrap_or(u64::MAX)
}

fn shell(c: Point3, r: &DistanceRange) -> SphericalShell {
    SphericalShell::new(c, r.min, r.max)
}

/// A union of closed intervals.
type Spans = Vec<(Real, Real)>;

fn intersect(a: &mut Vec<(Real, Real)>, b: &[(Real, Real)]) {
    let mut out = Vec::with_capacity(a.len() + b.len());
    for &(l1, h1) in a.iter() {
        for &(l2, h2) in b {
            let (l, h) = (l1.max(l2), h1.min(h2));
            if l <= h {
                out.push((l, h));
            }
        }
    }
    *a = out;
}

/// The δ values (as intervals, at least `lo`) for which a plate-2 locator
/// at horizontal position `(x, y)` whose centre is at `z = δ − drop` lies
/// in every shell.
fn delta_spans(
    shells: &[SphericalShell],
    x: Real,
    y: Real,
    drop: Real,
    lo: Real,
    eps: Real,
) -> Vec<(Real, Real)> {
    let mut z = vec![(lo, Real::INFINITY)];
    for s in shells {
        let sp: Vec<(Real, Real)> = s
            .vertical_spans(x, y, eps)
            .into_iter()
            .map(|(a, b)| (a + drop, b + drop))
            .collect();
        intersect(&mut z, &sp);
        if z.is_empty() {
            break;
        }
    }
    z
}

/// Enumerates the candidates of one assignment.
#[derive(Clone, Copy, Debug)]
pub struct CandidateScan<'a> {
    /// Type I or II.
    pub kind: FixtureType,
    /// The grid.
    pub grid: Grid,
    /// Distance ranges between locator centres (`None`: the whole box, N).
    pub ranges: Option<&'a [[DistanceRange; 4]; 4]>,
    /// Slack for the vertical-span tests.
    pub eps: Real,
    /// A lower bound on the physical gap between the plates' surfaces
    /// (the part's smallest vertical extent, less the tolerances): see
    /// [`CandidateScan::delta_floor`].
    pub min_gap: Real,
    /// Rule H: intervals of the world height differences `z(c_j) − z(c_i)`
    /// ([`vertical_offsets`](crate::bounds::vertical_offsets)); `None`
    /// scans without them.
    pub offsets_z: Option<&'a [[(Real, Real); 4]; 4]>,
    /// Quarter-turn symmetry: keep only locator-2 hole offsets with
    /// `x > 0, y ≥ 0` ([`canonical_offset`](crate::symmetry::canonical_offset)).
    pub quadrant: bool,
    /// Rule G: ranges of the rigid invariants of the four centres
    /// ([`RigidInvariants`]); `None` scans without them.
    pub invariants: Option<&'a RigidInvariants>,
}

impl CandidateScan<'_> {
    /// A scan without the exact rules or the symmetry reduction (the
    /// thesis's N, S or P+S).
    pub fn plain(
        kind: FixtureType,
        grid: Grid,
        ranges: Option<&[[DistanceRange; 4]; 4]>,
        eps: Real,
        min_gap: Real,
    ) -> CandidateScan<'_> {
        CandidateScan {
            kind,
            grid,
            ranges,
            eps,
            min_gap,
            offsets_z: None,
            quadrant: false,
            invariants: None,
        }
    }

    /// Rule H for a same-plate pair: whether `z(c_j) − z(c_i) = dz` is
    /// possible.
    fn z_ok(&self, i: usize, j: usize, dz: Real) -> bool {
        match self.offsets_z {
            Some(z) => dz >= z[i][j].0 && dz <= z[i][j].1,
            None => true,
        }
    }

    /// Rule H for a cross-plate pair `i` (plate 1, centre height `zi`) and
    /// `j` (plate 2, centre height `δ − drop`): the δ interval.
    fn z_window(&self, i: usize, j: usize, zi: Real, drop: Real) -> (Real, Real) {
        match self.offsets_z {
            Some(z) => (z[i][j].0 + zi + drop, z[i][j].1 + zi + drop),
            None => (Real::NEG_INFINITY, Real::INFINITY),
        }
    }

    /// Rule G's δ-free cross constraints among the locators placed so
    /// far.
    fn crosses_ok(&self, base: &[Point3]) -> bool {
        self.invariants
            .is_none_or(|inv| inv.crosses_ok(base, base.len()))
    }

    fn keep_second(&self, [x, y, h]: [i64; 3]) -> bool {
        (x, y) != (0, 0)
            && (!self.quadrant || crate::symmetry::canonical_offset(x, y))
            && self.z_ok(0, 1, h as Real * self.grid.step)
    }

    /// The smallest δ a fixture can have once the largest relative height
    /// on plate 1 is `max1` and on plate 2 at most `max2`: in the most open
    /// realization ([`plate_levels`](crate::enumerate::plate_levels)) the
    /// plates' surfaces are `(H − 1 − max1)·step` below locator 1's centre
    /// and `(H − 1 − max2)·step` above δ, and the part, whose vertical
    /// extent is at least `min_gap`, lies between them. δ itself (the
    /// height of the first plate-2 centre above locator 1's) may be
    /// negative.
    pub fn delta_floor(&self, max1: i64, max2: i64) -> Real {
        let g = &self.grid;
        self.min_gap - ((g.heights - max1) + (g.heights - max2)) as Real * g.step
    }

    /// The positions `[column, row, height]` of locator 2 (plate 1), in
    /// scan order.
    pub fn second_locators(&self) -> Vec<[i64; 3]> {
        let g = &self.grid;
        let bounds = IndexBox {
            min: [-g.cells, -g.cells, -g.heights],
            max: [g.cells, g.cells, g.heights],
        };
        let mut out = Vec::new();
        match self.ranges {
            None => {
                for h in bounds.min[2]..=bounds.max[2] {
                    for y in bounds.min[1]..=bounds.max[1] {
                        for x in bounds.min[0]..=bounds.max[0] {
                            if self.keep_second([x, y, h]) {
                                out.push([x, y, h]);
                            }
                        }
                    }
                }
            }
            Some(r) => {
                scan_shells3(
                    &[shell(Point3::origin(), &r[0][1])],
                    &g.lattice3(),
                    &bounds,
                    |[x, y, h]| {
                        if self.keep_second([x, y, h]) {
                            out.push([x, y, h]);
                        }
                    },
                );
            }
        }
        out
    }

    /// Visit every candidate whose locator 2 is at `l2`.
    pub fn for_each(&self, l2: [i64; 3], visit: &mut dyn FnMut(&Candidate)) {
        self.for_each_until(l2, visit, None)
    }

    /// [`CandidateScan::for_each`] that returns early once `stop` is set
    /// (checked before each locator 3 and every few thousand locators 4).
    pub fn for_each_until(
        &self,
        l2: [i64; 3],
        visit: &mut dyn FnMut(&Candidate),
        stop: Option<&AtomicBool>,
    ) {
        let never = AtomicBool::new(false);
        let stop = stop.unwrap_or(&never);
        match self.kind {
            FixtureType::II => self.type_ii(l2, visit, stop),
            FixtureType::I => self.type_i(l2, visit, stop),
        }
    }

    /// Count the candidates of the whole assignment.
    pub fn count(&self) -> u64 {
        let mut n = 0;
        for l2 in self.second_locators() {
            self.for_each(l2, &mut |_| n += 1);
        }
        n
    }

    fn type_ii(
        &self,
        [x2, y2, h2]: [i64; 3],
        visit: &mut dyn FnMut(&Candidate),
        stop: &AtomicBool,
    ) {
        let g = self.grid;
        let c1 = Point3::origin();
        let c2 = g.point(x2, y2, h2 as Real * g.step);
        let (xl, xh) = Grid::span_bounds(&[0, x2], g.cells);
        let (yl, yh) = Grid::span_bounds(&[0, y2], g.cells);
        let (hl, hh) = Grid::span_bounds(&[0, h2], g.heights);
        let bounds3 = IndexBox {
            min: [xl, yl, hl],
            max: [xh, yh, hh],
        };
        let mut l3s: Vec<[i64; 3]> = Vec::new();
        let z2 = h2 as Real * g.step;
        let ok3 = |x: i64, y: i64, h: i64| {
            let z3 = h as Real * g.step;
            (x, y) != (0, 0)
                && (x, y) != (x2, y2)
                && self.z_ok(0, 2, z3)
                && self.z_ok(1, 2, z3 - z2)
                && self.crosses_ok(&[c1, c2, g.point(x, y, z3)])
                && self
                    .invariants
                    .is_none_or(|inv| inv.plate1_triangle_ok(&[c1, c2, g.point(x, y, z3)]))
        };
        match self.ranges {
            None => {
                for h in hl..=hh {
                    for y in yl..=yh {
                        for x in xl..=xh {
                            if ok3(x, y, h) {
                                l3s.push([x, y, h]);
                            }
                        }
                    }
                }
            }
            Some(r) => {
                scan_shells3(
                    &[shell(c1, &r[0][2]), shell(c2, &r[1][2])],
                    &g.lattice3(),
                    &bounds3,
                    |[x, y, h]| {
                        if ok3(x, y, h) {
                            l3s.push([x, y, h]);
                        }
                    },
                );
            }
        }
        for [x3, y3, h3] in l3s {
            if stop.load(Ordering::Relaxed) {
                return;
            }
            let c3 = g.point(x3, y3, h3 as Real * g.step);
            let (xl, xh) = Grid::span_bounds(&[0, x2, x3], g.cells);
            let (yl, yh) = Grid::span_bounds(&[0, y2, y3], g.cells);
            let mut emit = |x4: i64, y4: i64| {
                visit(&Candidate {
                    locators: [
                        Locator {
                            plate: 1,
                            cell: [0, 0],
                            height: 0,
                        },
                        Locator {
                            plate: 1,
                            cell: [x2, y2],
                            height: h2,
                        },
                        Locator {
                            plate: 1,
                            cell: [x3, y3],
                            height: h3,
                        },
                        Locator {
                            plate: 2,
                            cell: [x4, y4],
                            height: 0,
                        },
                    ],
                    base: [c1, c2, c3, g.point(x4, y4, 0.0)],
                })
            };
            match self.ranges {
                None => {
                    for y in yl..=yh {
                        for x in xl..=xh {
                            emit(x, y);
                        }
                    }
                }
                Some(r) => {
                    let shells = [
                        shell(c1, &r[0][3]),
                        shell(c2, &r[1][3]),
                        shell(c3, &r[2][3]),
                    ];
                    let discs = shells.map(|s| {
                        CircularShell::new(Point2::new(s.center.x, s.center.y), 0.0, s.outer)
                    });
                    let b2 = IndexBox {
                        min: [xl, yl],
                        max: [xh, yh],
                    };
                    let mut cells = Vec::new();
                    scan_shells2(&discs, &g.lattice2(), &b2, |c| cells.push(c));
                    let lo = self.delta_floor(h2.max(h3).max(0), 0);
                    let window = [
                        self.z_window(0, 3, 0.0, 0.0),
                        self.z_window(1, 3, c2.z, 0.0),
                        self.z_window(2, 3, c3.z, 0.0),
                    ];
                    for [x, y] in cells {
                        let p = g.point(x, y, 0.0);
                        if !self.crosses_ok(&[c1, c2, c3, p]) {
                            continue;
                        }
                        let mut z = delta_spans(&shells, p.x, p.y, 0.0, lo, self.eps);
                        for w in &window {
                            intersect(&mut z, &[*w]);
                        }
                        if let (Some(inv), false) = (self.invariants, z.is_empty()) {
                            inv.delta_spans(&[c1, c2, c3, p], &[false, false, false, true], &mut z);
                        }
                        if !z.is_empty() {
                            emit(x, y);
                        }
                    }
                }
            }
        }
    }

    fn type_i(&self, [x2, y2, h2]: [i64; 3], visit: &mut dyn FnMut(&Candidate), stop: &AtomicBool) {
        let g = self.grid;
        let c1 = Point3::origin();
        let c2 = g.point(x2, y2, h2 as Real * g.step);
        let (xl, xh) = Grid::span_bounds(&[0, x2], g.cells);
        let (yl, yh) = Grid::span_bounds(&[0, y2], g.cells);
        // Locator 3: plate 2, height 0, any cell (plate 2 is empty so far).
        let mut l3s: Vec<([i64; 2], Spans)> = Vec::new();
        match self.ranges {
            None => {
                for y in yl..=yh {
                    for x in xl..=xh {
                        l3s.push(([x, y], vec![(Real::NEG_INFINITY, Real::INFINITY)]));
                    }
                }
            }
            Some(r) => {
                let shells = [shell(c1, &r[0][2]), shell(c2, &r[1][2])];
                let discs = shells
                    .map(|s| CircularShell::new(Point2::new(s.center.x, s.center.y), 0.0, s.outer));
                let b2 = IndexBox {
                    min: [xl, yl],
                    max: [xh, yh],
                };
                let mut cells = Vec::new();
                scan_shells2(&discs, &g.lattice2(), &b2, |c| cells.push(c));
                // Plate 2's largest relative height is not known yet: take
                // the most permissive (0, the first locator's).
                let lo = self.delta_floor(h2.max(0), 0);
                let window = [
                    self.z_window(0, 2, 0.0, 0.0),
                    self.z_window(1, 2, c2.z, 0.0),
                ];
                for [x, y] in cells {
                    let p = g.point(x, y, 0.0);
                    if !self.crosses_ok(&[c1, c2, p]) {
                        continue;
                    }
                    let mut z = delta_spans(&shells, p.x, p.y, 0.0, lo, self.eps);
                    for w in &window {
                        intersect(&mut z, &[*w]);
                    }
                    if !z.is_empty() {
                        l3s.push(([x, y], z));
                    }
                }
            }
        }
        for ([x3, y3], z3) in l3s {
            if stop.load(Ordering::Relaxed) {
                return;
            }
            let c3 = g.point(x3, y3, 0.0);
            let (xl, xh) = Grid::span_bounds(&[0, x2, x3], g.cells);
            let (yl, yh) = Grid::span_bounds(&[0, y2, y3], g.cells);
            let mut emit = |x4: i64, y4: i64, h4: i64| {
                visit(&Candidate {
                    locators: [
                        Locator {
                            plate: 1,
                            cell: [0, 0],
                            height: 0,
                        },
                        Locator {
                            plate: 1,
                            cell: [x2, y2],
                            height: h2,
                        },
                        Locator {
                            plate: 2,
                            cell: [x3, y3],
                            height: 0,
                        },
                        Locator {
                            plate: 2,
                            cell: [x4, y4],
                            height: h4,
                        },
                    ],
                    base: [c1, c2, c3, g.point(x4, y4, -(h4 as Real) * g.step)],
                })
            };
            match self.ranges {
                None => {
                    // Same order as the shell scan (lattice z = −h4 increasing).
                    for k in -g.heights..=g.heights {
                        for y in yl..=yh {
                            for x in xl..=xh {
                                if (x, y) != (x3, y3) {
                                    emit(x, y, -k);
                                }
                            }
                        }
                    }
                }
                Some(r) => {
                    // Offsets from locator 3 do not depend on δ: scan the
                    // shell around it, with lattice z = −h4 · step.
                    let b3 = IndexBox {
                        min: [xl, yl, -g.heights],
                        max: [xh, yh, g.heights],
                    };
                    let mut l4s = Vec::new();
                    scan_shells3(&[shell(c3, &r[2][3])], &g.lattice3(), &b3, |[x, y, k]| {
                        if (x, y) != (x3, y3) && self.z_ok(2, 3, k as Real * g.step) {
                            l4s.push([x, y, -k]);
                        }
                    });
                    let shells = [shell(c1, &r[0][3]), shell(c2, &r[1][3])];
                    for (k, [x, y, h4]) in l4s.into_iter().enumerate() {
                        if k % 4096 == 4095 && stop.load(Ordering::Relaxed) {
                            return;
                        }
                        let p = g.point(x, y, 0.0);
                        if !self.crosses_ok(&[c1, c2, c3, p]) {
                            continue;
                        }
                        let lo = self.delta_floor(h2.max(0), h4.max(0));
                        let drop = h4 as Real * g.step;
                        let mut z = delta_spans(&shells, p.x, p.y, drop, lo, self.eps);
                        intersect(&mut z, &z3);
                        for w in [
                            self.z_window(0, 3, 0.0, drop),
                            self.z_window(1, 3, c2.z, drop),
                        ] {
                            intersect(&mut z, &[w]);
                        }
                        if let (Some(inv), false) = (self.invariants, z.is_empty()) {
                            let b4 = g.point(x, y, -drop);
                            inv.delta_spans(&[c1, c2, c3, b4], &[false, false, true, true], &mut z);
                        }
                        if !z.is_empty() {
                            emit(x, y, h4);
                        }
                    }
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn grid(k: i64, h: i64) -> Grid {
        Grid {
            pitch: 1.0,
            step: 1.0,
            cells: k - 1,
            heights: h - 1,
        }
    }

    fn span_ok(v: &[i64], s: i64) -> bool {
        v.iter().max().unwrap() - v.iter().min().unwrap() <= s
    }

    /// Brute force over all index tuples in a generous box.
    fn naive(kind: FixtureType, k: i64, h: i64) -> u64 {
        let r = 2 * k;
        let hr = 2 * h;
        let mut n = 0;
        let cells: Vec<(i64, i64)> = (-r..=r)
            .flat_map(|x| (-r..=r).map(move |y| (x, y)))
            .collect();
        for &c2 in &cells {
            for &c3 in &cells {
                for &c4 in &cells {
                    let xs = [0, c2.0, c3.0, c4.0];
                    let ys = [0, c2.1, c3.1, c4.1];
                    if !span_ok(&xs, k - 1) || !span_ok(&ys, k - 1) {
                        continue;
                    }
                    let distinct = match kind {
                        FixtureType::II => c2 != (0, 0) && c3 != (0, 0) && c3 != c2,
                        FixtureType::I => c2 != (0, 0) && c4 != c3,
                    };
                    if !distinct {
                        continue;
                    }
                    let mut hs = 0;
                    for ha in -hr..=hr {
                        for hb in -hr..=hr {
                            let ok = match kind {
                                FixtureType::II => span_ok(&[0, ha, hb], h - 1),
                                FixtureType::I => {
                                    span_ok(&[0, ha], h - 1) && span_ok(&[0, hb], h - 1)
                                }
                            };
                            hs += ok as u64;
                        }
                    }
                    n += hs;
                }
            }
        }
        n
    }

    #[test]
    fn box_count_matches_naive_enumeration_and_the_scan() {
        for kind in [FixtureType::I, FixtureType::II] {
            for (k, h) in [(2, 1), (2, 2), (3, 2)] {
                let want = naive(kind, k, h);
                assert_eq!(
                    box_count(kind, k as usize, h as usize),
                    want,
                    "{kind:?} K={k} H={h}"
                );
                let scan = CandidateScan::plain(kind, grid(k, h), None, 0.0, 0.0);
                assert_eq!(scan.count(), want, "{kind:?} K={k} H={h} box scan");
            }
        }
    }

    /// Whether some δ at least `floor(c)` puts every pair of centres within
    /// its range: breakpoints of the pair constraints, then midpoints
    /// between them.
    fn feasible(c: &Candidate, r: &[[DistanceRange; 4]; 4], g: &Grid, min_gap: Real) -> bool {
        // The plate gap δ + (H−1−max₁)·step + (H−1−max₂)·step must reach
        // min_gap (most open realization).
        let open = |plate: u8| {
            let m = c
                .locators
                .iter()
                .filter(|l| l.plate == plate)
                .map(|l| l.height)
                .max()
                .unwrap();
            (g.heights - m) as Real * g.step
        };
        let floor = min_gap - open(1) - open(2);
        let at = |d: Real| -> [Point3; 4] {
            std::array::from_fn(|i| {
                if c.locators[i].plate == 2 {
                    c.base[i] + ics_core::math::Vector3::z() * d
                } else {
                    c.base[i]
                }
            })
        };
        let ok = |d: Real| {
            let p = at(d);
            (0..4).all(|i| {
                ((i + 1)..4).all(|j| {
                    let x = (p[i] - p[j]).norm();
                    x >= r[i][j].min - 1e-9 && x <= r[i][j].max + 1e-9
                })
            })
        };
        let mut bp = vec![floor];
        for i in 0..4 {
            for j in 0..4 {
                if c.locators[i].plate == 1 && c.locators[j].plate == 2 {
                    let dxy = (c.base[j].x - c.base[i].x).hypot(c.base[j].y - c.base[i].y);
                    for rad in [r[i][j].min, r[i][j].max] {
                        if rad >= dxy {
                            let h = (rad * rad - dxy * dxy).sqrt();
                            let dz = c.base[j].z - c.base[i].z;
                            bp.push(-dz + h);
                            bp.push(-dz - h);
                        }
                    }
                }
            }
        }
        bp.retain(|&d| d >= floor);
        bp.sort_by(|a, b| a.total_cmp(b));
        let mut tests: Vec<Real> = bp.clone();
        for w in bp.windows(2) {
            tests.push(0.5 * (w[0] + w[1]));
        }
        tests.push(bp.last().unwrap() + 1.0);
        tests.into_iter().filter(|&d| d >= floor).any(ok)
    }

    #[test]
    fn shell_scan_equals_filtered_box() {
        // Random ranges: the shell scan must return exactly the box
        // candidates satisfying the distance constraints for some δ whose
        // plate gap reaches min_gap (δ itself may be negative).
        let mut rng = ics_core::rng::SplitMix64::new(12);
        for kind in [FixtureType::I, FixtureType::II] {
            for _ in 0..4 {
                let mut r = [[DistanceRange { min: 0.0, max: 0.0 }; 4]; 4];
                for i in 0..4 {
                    for j in (i + 1)..4 {
                        let a = rng.uniform(0.0, 2.0);
                        let d = DistanceRange {
                            min: a,
                            max: a + rng.uniform(0.3, 2.0),
                        };
                        r[i][j] = d;
                        r[j][i] = d;
                    }
                }
                let g = grid(3, 3);
                let min_gap = rng.uniform(0.0, 3.0);
                let shells = CandidateScan::plain(kind, g, Some(&r), 1e-12, min_gap);
                let boxed = CandidateScan::plain(kind, g, None, 1e-12, min_gap);
                let mut got = Vec::new();
                for l2 in shells.second_locators() {
                    shells.for_each(l2, &mut |c| got.push(c.locators));
                }
                let mut want = Vec::new();
                for l2 in boxed.second_locators() {
                    boxed.for_each(l2, &mut |c| {
                        if feasible(c, &r, &g, min_gap) {
                            want.push(c.locators);
                        }
                    });
                }
                let extra: Vec<_> = got.iter().filter(|l| !want.contains(l)).take(3).collect();
                let missing: Vec<_> = want.iter().filter(|l| !got.contains(l)).take(3).collect();
                assert!(
                    extra.is_empty() && missing.is_empty(),
                    "{kind:?}: {} scanned, {} wanted; extra {extra:?}; missing {missing:?}",
                    got.len(),
                    want.len()
                );
                assert_eq!(got, want, "{kind:?}: same order");
            }
        }
    }
}
