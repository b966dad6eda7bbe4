//! Seeded scenes shared by the tests, the criterion bench and
//! `ics bench robots`: the demo scene (data/parts/obstacles.json), the
//! same scene cluttered with small squares up to a given number of
//! obstacle edges, and the slalom of issue 17.

use ics_core::geometry::ConvexPolygon;
use ics_core::math::{Point2, Pose2, Real};
use ics_core::rng::SplitMix64;
use ics_core::Tolerances;

/// An axis-aligned rectangle.
pub fn rect(x0: Real, y0: Real, x1: Real, y1: Real) -> ConvexPolygon {
    ConvexPolygon::new(
        vec![
            Point2::new(x0, y0),
            Point2::new(x1, y0),
            Point2::new(x1, y1),
            Point2::new(x0, y1),
        ],
        &Tolerances::default(),
    )
    .expect("a rectangle is convex")
}

/// The two walls of data/parts/obstacles.json, with the demo's start
/// `(0, 0, 0)` and goal `(650, 120, 1)` for the triangle of side 125 and
/// robots of radius 31.
pub fn demo() -> (Vec<ConvexPolygon>, Pose2, Pose2) {
    (
        vec![
            rect(200.0, -60.0, 260.0, 140.0),
            rect(380.0, 60.0, 470.0, 260.0),
        ],
        Pose2::new(0.0, 0.0, 0.0),
        Pose2::new(650.0, 120.0, 1.0),
    )
}

/// The demo scene plus small squares (side 12) in two bands well above and
/// below it, up to `edges` obstacle edges in all (seeded placement): the
/// same free space near the path, many more edges for the R-tree to
/// filter out.
pub fn cluttered(edges: usize, seed: u64) -> Vec<ConvexPolygon> {
    let (mut obs, _, _) = demo();
    let mut rng = SplitMix64::new(seed);
    let mut k = 0usize;
    while obs.iter().map(|o| o.len()).sum::<usize>() + 4 <= edges {
        let band = if k % 2 == 0 {
            (600.0, 900.0)
        } else {
            (-800.0, -500.0)
        };
        let x = rng.uniform(-300.0, 950.0);
        let y = rng.uniform(band.0, band.1);
        obs.push(rect(x, y, x + 12.0, y + 12.0));
        k += 1;
    }
    obs
}

/// Issue 17's slalom (data/parts/slalom.json): two long walls and two
/// offset ones, for a pentagon 1.6 across and robots of radius 0.05.
pub fn slalom() -> Vec<ConvexPolygon> {
    vec![
        rect(-2.0, -4.3, 12.0, -4.0),
        rect(-2.0, 4.0, 12.0, 4.3),
        rect(3.0, -4.0, 3.3, 1.0),
        rect(6.5, -1.0, 6.8, 4.0),
    ]
}
