//! Integer lattice points inside shells and convex polygons by scan
//! conversion (thesis §3.4.4, Fig. 3.5).
//!
//! A scan visits only the rows (and, in 3D, the planes) between the exact
//! extremes of the region, computed from its boundary elements (circle or
//! sphere extremes, and intersections of pairs and triples of boundaries);
//! in each row it walks only the lattice points inside the spans between
//! boundary elements, plus at most one extra point at each span end.
//! Its work therefore grows with the region, not with a bounding box.
//! Every point reported satisfies the same closed predicate
//! ([`CircularShell::contains`], [`SphericalShell::contains`],
//! [`HalfPlane2::contains`](crate::geometry::HalfPlane2::contains)) that
//! the brute-force scans in this module use.

mod polygon;
mod shells2;
mod shells3;

pub use polygon::{brute_force_halfplanes2, scan_halfplanes2};
pub use shells2::{brute_force_shells2, scan_shells2, CircularShell};
pub use shells3::{brute_force_shells3, scan_shells3, SphericalShell};

use crate::math::Real;
use serde::{Deserialize, Serialize};

/// An axis-aligned planar lattice: index `(i, j)` is the point
/// `origin + (i sx, j sy)`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Lattice2 {
    /// Spacing along x and y (positive).
    pub spacing: [Real; 2],
    /// World position of index (0, 0).
    pub origin: [Real; 2],
}

/// An axis-aligned spatial lattice: index `(i, j, k)` is the point
/// `origin + (i sx, j sy, k sz)`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize, Deserialize)]
pub struct Lattice3 {
    /// Spacing along x, y and z (positive).
    pub spacing: [Real; 3],
    /// World position of index (0, 0, 0).
    pub origin: [Real; 3],
}

impl Lattice2 {
    /// The unit square lattice.
    pub fn unit() -> Self {
        Lattice2 {
            spacing: [1.0, 1.0],
            origin: [0.0, 0.0],
        }
    }
    /// World coordinates of an index.
    pub fn point(&self, idx: [i64; 2]) -> crate::math::Point2 {
        crate::math::Point2::new(
            self.origin[0] + idx[0] as Real * self.spacing[0],
            self.origin[1] + idx[1] as Real * self.spacing[1],
        )
    }
}

impl Lattice3 {
    /// The unit cubic lattice.
    pub fn unit() -> Self {
        Lattice3 {
            spacing: [1.0, 1.0, 1.0],
            origin: [0.0, 0.0, 0.0],
        }
    }
    /// World coordinates of an index.
    pub fn point(&self, idx: [i64; 3]) -> crate::math::Point3 {
        crate::math::Point3::new(
            self.origin[0] + idx[0] as Real * self.spacing[0],
            self.origin[1] + idx[1] as Real * self.spacing[1],
            self.origin[2] + idx[2] as Real * self.spacing[2],
        )
    }
}

/// Inclusive index bounds of a scan.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct IndexBox<const D: usize> {
    /// Smallest index along each axis.
    pub min: [i64; D],
    /// Largest index along each axis.
    pub max: [i64; D],
}

impl<const D: usize> IndexBox<D> {
    /// The box `[-r, r]^D`.
    pub fn symmetric(r: i64) -> Self {
        IndexBox {
            min: [-r; D],
            max: [r; D],
        }
    }
    /// Whether an index is in the box.
    pub fn contains(&self, idx: &[i64; D]) -> bool {
        (0..D).all(|a| idx[a] >= self.min[a] && idx[a] <= self.max[a])
    }
    /// Number of lattice points in the box.
    pub fn volume(&self) -> u64 {
        (0..D)
            .map(|a| (self.max[a] - self.min[a] + 1).max(0) as u64)
            .product()
    }
}

/// How much work a scan did.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct ScanStats {
    /// Planes visited (3D scans only).
    pub planes: u64,
    /// Rows visited.
    pub rows: u64,
    /// Points tested against the exact predicate.
    pub tested: u64,
    /// Points found.
    pub found: u64,
}

impl std::ops::AddAssign for ScanStats {
    fn add_assign(&mut self, o: ScanStats) {
        self.planes += o.planes;
        self.rows += o.rows;
        self.tested += o.tested;
        self.found += o.found;
    }
}

/// Intersect two sorted lists of disjoint closed intervals.
pub(crate) fn intersect_intervals(
    a: &[(Real, Real)],
    b: &[(Real, Real)],
    out: &mut Vec<(Real, Real)>,
) {
    out.clear();
    let (mut i, mut j) = (0, 0);
    while i < a.len() && j < b.len() {
        let lo = a[i].0.max(b[j].0);
        let hi = a[i].1.min(b[j].1);
        if lo <= hi {
            out.push((lo, hi));
        }
        if a[i].1 < b[j].1 {
            i += 1;
        } else {
            j += 1;
        }
    }
}

/// Walk the lattice indices along one row inside the spans `ivs` (world
/// x-coordinates), one index of slack at each end, calling `test` on each;
/// returns (tested, found).
pub(crate) fn walk_row(
    ivs: &[(Real, Real)],
    sx: Real,
    ox: Real,
    imin: i64,
    imax: i64,
    mut test: impl FnMut(i64) -> bool,
) -> (u64, u64) {
    let mut tested = 0;
    let mut found = 0;
    let mut last = i64::MIN;
    for &(a, b) in ivs {
        let lo = (((a - ox) / sx).ceil() as i64 - 1)
            .max(imin)
            .max(last.saturating_add(1));
        let hi = (((b - ox) / sx).floor() as i64 + 1).min(imax);
        let mut i = lo;
        while i <= hi {
            tested += 1;
            if test(i) {
                found += 1;
            }
            i += 1;
        }
        last = last.max(hi);
    }
    (tested, found)
}

/// Indices `k` with `origin + k·spacing` in `[lo, hi]` (one step of slack
/// each side), clipped to `[kmin, kmax]`.
pub(crate) fn index_range(
    lo: Real,
    hi: Real,
    spacing: Real,
    origin: Real,
    kmin: i64,
    kmax: i64,
) -> (i64, i64) {
    let a = ((lo - origin) / spacing).ceil();
    let b = ((hi - origin) / spacing).floor();
    let a = if a.is_finite() {
        (a as i64).saturating_sub(1)
    } else {
        kmin
    };
    let b = if b.is_finite() {
        (b as i64).saturating_add(1)
    } else {
        kmax
    };
    (a.max(kmin), b.min(kmax))
}
