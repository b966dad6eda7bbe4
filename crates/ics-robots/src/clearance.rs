//! Obstacles indexed by bounding rectangles in an R-tree (thesis §6.4,
//! Fig. 6.12): the envelope test, robot sweeps and polygon distances only
//! look at obstacle edges whose rectangles meet the query's.

use crate::envelope::{point_in_convex, Envelope};
use ics_core::geometry::{segment_segment_distance2, ConvexPolygon};
use ics_core::math::{Point2, Real};
use rstar::primitives::{GeomWithData, Rectangle};
use rstar::{RTree, AABB};

type Boxed = GeomWithData<Rectangle<[Real; 2]>, (usize, usize)>;

/// Convex polygonal obstacles with an R-tree of their edges and one of the
/// polygons.
#[derive(Clone, Debug)]
pub struct ObstacleSet {
    polygons: Vec<ConvexPolygon>,
    edges: RTree<Boxed>,
    shapes: RTree<Boxed>,
}

fn rect(a: &Point2, b: &Point2) -> Rectangle<[Real; 2]> {
    Rectangle::from_corners([a.x.min(b.x), a.y.min(b.y)], [a.x.max(b.x), a.y.max(b.y)])
}

impl ObstacleSet {
    /// Index `polygons`.
    pub fn new(polygons: Vec<ConvexPolygon>) -> ObstacleSet {
        let mut e = Vec::new();
        let mut s = Vec::new();
        for (k, p) in polygons.iter().enumerate() {
            let v = p.vertices();
            let (mut lo, mut hi) = (v[0], v[0]);
            for i in 0..v.len() {
                let (a, b) = (v[i], v[(i + 1) % v.len()]);
                e.push(GeomWithData::new(rect(&a, &b), (k, i)));
                lo = Point2::new(lo.x.min(a.x), lo.y.min(a.y));
                hi = Point2::new(hi.x.max(a.x), hi.y.max(a.y));
            }
            s.push(GeomWithData::new(rect(&lo, &hi), (k, 0)));
        }
        ObstacleSet {
            polygons,
            edges: RTree::bulk_load(e),
            shapes: RTree::bulk_load(s),
        }
    }
    /// The obstacles.
    pub fn polygons(&self) -> &[ConvexPolygon] {
        &self.polygons
    }
    /// Whether there are none.
    pub fn is_empty(&self) -> bool {
        self.polygons.is_empty()
    }
    /// The number of obstacle edges.
    pub fn edge_count(&self) -> usize {
        self.edges.size()
    }
    /// Obstacle edges whose rectangles meet the box `[lo, hi]`.
    pub fn edges_in(&self, lo: &Point2, hi: &Point2) -> Vec<(Point2, Point2)> {
        let q = AABB::from_corners([lo.x, lo.y], [hi.x, hi.y]);
        self.edges
            .locate_in_envelope_intersecting(q)
            .map(|g| {
                let (k, i) = g.data;
                let p = &self.polygons[k];
                (p.vertex(i), p.vertex((i + 1) % p.len()))
            })
            .collect()
    }
    fn polygons_in(&self, lo: &Point2, hi: &Point2) -> Vec<&ConvexPolygon> {
        let q = AABB::from_corners([lo.x, lo.y], [hi.x, hi.y]);
        self.shapes
            .locate_in_envelope_intersecting(q)
            .map(|g| &self.polygons[g.data.0])
            .collect()
    }
    /// Whether the point is inside an obstacle.
    pub fn contains(&self, p: &Point2) -> bool {
        self.polygons_in(p, p)
            .iter()
            .any(|o| point_in_convex(p, o.vertices()))
    }
    /// Whether no caged pose of `env` touches an obstacle (§6.4): the
    /// envelope's bounding box selects the candidate edges, each is tested
    /// exactly, and an envelope inside an obstacle is caught by one point.
    pub fn envelope_clear(&self, env: &Envelope) -> bool {
        let Some([lo, hi]) = env.bounding_box() else {
            return true;
        };
        for (a, b) in self.edges_in(&lo, &hi) {
            if env.hits_segment(&a, &b) {
                return false;
            }
        }
        match env.witness_point() {
            Some(p) => !self.contains(&p),
            None => true,
        }
    }
    /// Whether a disc of radius `r` moving from `a` to `b` stays more than
    /// `margin` from every obstacle.
    pub fn sweep_clear(&self, a: &Point2, b: &Point2, r: Real, margin: Real) -> bool {
        let pad = r + margin;
        let lo = Point2::new(a.x.min(b.x) - pad, a.y.min(b.y) - pad);
        let hi = Point2::new(a.x.max(b.x) + pad, a.y.max(b.y) + pad);
        for (c, d) in self.edges_in(&lo, &hi) {
            if segment_segment_distance2(a, b, &c, &d) <= pad {
                return false;
            }
        }
        !self.contains(a) && !self.contains(b)
    }
    /// The smallest distance from the convex polygon `poly` (world) to the
    /// obstacles, capped at `cutoff` (0 when they overlap).
    pub fn distance(&self, poly: &[Point2], cutoff: Real) -> Real {
        let (mut lo, mut hi) = (poly[0], poly[0]);
        for p in poly {
            lo = Point2::new(lo.x.min(p.x), lo.y.min(p.y));
            hi = Point2::new(hi.x.max(p.x), hi.y.max(p.y));
        }
        let lo = Point2::new(lo.x - cutoff, lo.y - cutoff);
        let hi = Point2::new(hi.x + cutoff, hi.y + cutoff);
        let mut best = cutoff;
        for o in self.polygons_in(&lo, &hi) {
            let d = crate::obstacles::convex_distance(poly, o.vertices());
            best = best.min(d);
            if best <= 0.0 {
                return 0.0;
            }
        }
        best
    }
}

/// The convex polygon offset outward by `d` with mitred corners: it
/// contains every point within `d` of `poly`.
pub fn offset_polygon(poly: &ConvexPolygon, d: Real) -> ConvexPolygon {
    if d <= 0.0 {
        return poly.clone();
    }
    let n = poly.len();
    let mut v = Vec::with_capacity(n);
    for k in 0..n {
        let (n0, n1) = (poly.edge_normal((k + n - 1) % n), poly.edge_normal(k));
        // Inward normals: the offset lines are n·p = n·vertex − d.
        let p = poly.vertex(k);
        let (b0, b1) = (n0.dot(&p.coords) - d, n1.dot(&p.coords) - d);
        let det = n0.x * n1.y - n0.y * n1.x;
        v.push(Point2::new(
            (b0 * n1.y - b1 * n0.y) / det,
            (n0.x * b1 - n1.x * b0) / det,
        ));
    }
    ConvexPolygon::new(v, &ics_core::Tolerances::default()).unwrap_or_else(|_| poly.clone())
}
