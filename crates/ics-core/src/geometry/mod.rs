//! Convex polygons and polyhedra, planes, and distances between faces.

mod distance;
mod edges;
mod halfplane;
mod hull2;
mod hull3;
mod mesh;
mod polygon;
mod polyhedron;
mod scale;
mod weld;

pub use distance::{
    face_face_distance_range, point_segment_distance2, point_segment_distance3,
    polygon_polygon_distance_range2, projected_face_distance_range, segment_segment_distance2,
    segment_segment_distance3, DistanceRange,
};
pub use halfplane::{clip_polygon, polygon_from_halfplanes, HalfPlane2};
pub use hull2::convex_hull2;
pub use hull3::convex_hull3;
pub use mesh::{merge_coplanar_faces, MeshCleanup};
pub use polygon::ConvexPolygon;
pub use polyhedron::{ConvexPolyhedron, FaceFrame, Plane3};
pub use scale::{
    bbox_diagonal2, bbox_diagonal3, check_range, MAX_COORDINATE, MIN_SIZE, MIN_SIZE_RATIO,
};
pub use weld::{first_coincident2, first_coincident3, weld3};
