//! The size of a point set, used to scale tolerances (thesis-independent
//! numerics; docs/theory.md, "Tolerances and coordinate range").

use crate::error::GeometryError;
use crate::math::{Point2, Point3, Real};

/// The largest accepted absolute coordinate. Squared norms of cross
/// products (fourth powers of coordinates) stay below `f64::MAX` (≈ 1.8e308).
pub const MAX_COORDINATE: Real = 1e70;

/// The smallest accepted part size (bounding-box diagonal): fourth powers
/// of lengths stay above the smallest normal `f64` (≈ 2.2e-308).
pub const MIN_SIZE: Real = 1e-70;

/// The smallest accepted ratio of a part's size to its largest coordinate:
/// below it, the coordinates carry fewer than about seven significant
/// digits of the part's own shape.
pub const MIN_SIZE_RATIO: Real = 1e-9;

/// The diagonal of the axis-aligned bounding box (between the diameter and
/// √3 times it), in O(n).
///
/// ```
/// use ics_core::geometry::bbox_diagonal3;
/// use ics_core::math::Point3;
/// let d = bbox_diagonal3(&[Point3::origin(), Point3::new(1.0, 2.0, 2.0)]);
/// assert_eq!(d, 3.0);
/// ```
pub fn bbox_diagonal3(vs: &[Point3]) -> Real {
    if vs.is_empty() {
        return 0.0;
    }
    let mut lo = vs[0];
    let mut hi = vs[0];
    for v in vs {
        lo = lo.inf(v);
        hi = hi.sup(v);
    }
    (hi - lo).norm()
}

/// The diagonal of the axis-aligned bounding box of planar points.
pub fn bbox_diagonal2(vs: &[Point2]) -> Real {
    if vs.is_empty() {
        return 0.0;
    }
    let mut lo = vs[0];
    let mut hi = vs[0];
    for v in vs {
        lo = lo.inf(v);
        hi = hi.sup(v);
    }
    (hi - lo).norm()
}

/// Check the coordinate range: finite, `|x| ≤ MAX_COORDINATE`, a size of
/// at least `MIN_SIZE`, and of at least `MIN_SIZE_RATIO` times the largest
/// coordinate. `coords`
/// yields `(vertex index, coordinate)`.
pub fn check_range(
    coords: impl Iterator<Item = (usize, Real)>,
    size: Real,
) -> Result<(), GeometryError> {
    let mut offset: Real = 0.0;
    for (index, x) in coords {
        if !x.is_finite() {
            return Err(GeometryError::NonFinite { index });
        }
        if x.abs() > MAX_COORDINATE {
            return Err(GeometryError::OutOfRange { index, value: x });
        }
        offset = offset.max(x.abs());
    }
    if size < MIN_SIZE && offset > 0.0 {
        return Err(GeometryError::SizeOutOfRange { size });
    }
    if size < MIN_SIZE_RATIO * offset {
        return Err(GeometryError::TooFarOut { size, offset });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn range_checks_name_the_problem() {
        let ok = [(0, 1e-5), (1, -2e-5)];
        assert!(check_range(ok.into_iter(), 3e-5).is_ok());
        assert_eq!(
            check_range([(0, 1.0), (2, 1e155)].into_iter(), 1.0),
            Err(GeometryError::OutOfRange {
                index: 2,
                value: 1e155
            })
        );
        assert!(matches!(
            check_range([(0, 1e3)].into_iter(), 1e-9),
            Err(GeometryError::TooFarOut { .. })
        ));
        assert_eq!(
            check_range([(4, f64::NAN)].into_iter(), 1.0),
            Err(GeometryError::NonFinite { index: 4 })
        );
    }
}
