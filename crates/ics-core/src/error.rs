//! Errors for invalid geometric input.

use thiserror::Error;

/// Why a polygon or polyhedron was rejected. Every variant names the
/// offending element so that a caller can report it.
#[derive(Clone, Debug, PartialEq, Error)]
pub enum GeometryError {
    /// Too few vertices or faces to bound a region.
    #[error("too few {what}: {found} (at least {needed} needed)")]
    TooFew {
        /// "vertices" or "faces".
        what: &'static str,
        /// How many were given.
        found: usize,
        /// The minimum.
        needed: usize,
    },
    /// A coordinate is NaN or infinite.
    #[error("vertex {index} has a coordinate that is not a finite number")]
    NonFinite {
        /// Index of the vertex.
        index: usize,
    },
    /// A face refers to a vertex that does not exist.
    #[error("face {face} refers to vertex {vertex}, but there are only {count} vertices")]
    BadIndex {
        /// Face index.
        face: usize,
        /// The bad vertex index.
        vertex: usize,
        /// Number of vertices.
        count: usize,
    },
    /// Two vertices coincide.
    #[error("vertices {a} and {b} coincide")]
    DuplicateVertex {
        /// First vertex.
        a: usize,
        /// Second vertex.
        b: usize,
    },
    /// A face (or polygon) has (nearly) zero area or repeats a vertex.
    #[error("face {face} is degenerate (zero area, repeated or collinear vertices)")]
    DegenerateFace {
        /// Face index (0 for a polygon).
        face: usize,
    },
    /// The vertices of a face are not coplanar.
    #[error("face {face} is not planar (a vertex is {} off its plane)", length(*deviation))]
    NonPlanarFace {
        /// Face index.
        face: usize,
        /// Largest distance of a vertex from the face plane.
        deviation: f64,
    },
    /// The same face appears twice.
    #[error("faces {a} and {b} are duplicates")]
    DuplicateFace {
        /// First face.
        a: usize,
        /// Second face.
        b: usize,
    },
    /// Two different faces lie in the same plane.
    #[error("faces {a} and {b} lie in the same plane")]
    CoplanarFaces {
        /// First face.
        a: usize,
        /// Second face.
        b: usize,
    },
    /// An edge is used by only one face: the mesh has a hole.
    #[error("the mesh is open: edge {a}-{b} belongs to only one face")]
    OpenMesh {
        /// Edge start vertex.
        a: usize,
        /// Edge end vertex.
        b: usize,
    },
    /// An edge is traversed twice in the same direction, or by more than two
    /// faces: inconsistent orientation or a non-manifold mesh.
    #[error("edge {a}-{b} is used inconsistently (faces wound inconsistently, or more than two faces share it)")]
    NonManifold {
        /// Edge start vertex.
        a: usize,
        /// Edge end vertex.
        b: usize,
    },
    /// The part is not convex.
    #[error("the part is not convex: vertex {vertex} lies {} outside the plane of face {face}", length(*distance))]
    NonConvex {
        /// The face whose plane is violated.
        face: usize,
        /// The vertex beyond it.
        vertex: usize,
        /// How far beyond.
        distance: f64,
    },
    /// A polygon's vertices are not in counter-clockwise order.
    #[error("the polygon's vertices are not in counter-clockwise order")]
    Clockwise,
    /// A polygon's boundary crosses itself (a bowtie).
    #[error("the polygon is self-intersecting: edges {a} and {b} cross")]
    SelfIntersecting {
        /// First edge (edge k runs from vertex k to vertex k + 1).
        a: usize,
        /// Second edge.
        b: usize,
    },
    /// A polygon vertex lies on the line through its neighbours.
    #[error("vertex {vertex} is collinear with its neighbours (it lies {} from the line through them); remove it", length(*distance))]
    CollinearVertex {
        /// The vertex.
        vertex: usize,
        /// Its distance from the line through its neighbours.
        distance: f64,
    },
    /// All vertices lie on one line (or coincide).
    #[error("the polygon has zero area (all its vertices lie on one line)")]
    ZeroArea,
    /// The faces do not form a locally convex closed surface of genus 0
    /// (a vertex whose faces wind around it more than once, several
    /// components, or a surface with handles).
    #[error("the part is not convex: {reason}")]
    NotConvexSurface {
        /// What is wrong.
        reason: String,
    },
    /// A coordinate is outside the accepted range (docs/json.md).
    #[error("vertex {index} has a coordinate {value:e} outside the accepted range |x| ≤ 1e70")]
    OutOfRange {
        /// The vertex.
        index: usize,
        /// The coordinate.
        value: f64,
    },
    /// The part is smaller than the accepted range.
    #[error("the part is {size:e} across, below the accepted size 1e-70")]
    SizeOutOfRange {
        /// The part's size (bounding-box diagonal).
        size: f64,
    },
    /// The part is too small for the precision of its coordinates.
    #[error("the part is {size:e} across but lies {offset:e} from the origin: coordinates that far out carry too few digits for it (the size must be at least 1e-9 of the distance); move it nearer the origin")]
    TooFarOut {
        /// The part's size (bounding-box diagonal).
        size: f64,
        /// Its largest coordinate.
        offset: f64,
    },
    /// A vertex is not used by any face.
    #[error("vertex {index} is not used by any face")]
    UnusedVertex {
        /// The vertex.
        index: usize,
    },
}

/// A length formatted for messages: fixed point when not tiny.
fn length(d: f64) -> String {
    if d >= 1e-3 || d == 0.0 {
        format!("{d:.4}")
    } else {
        format!("{d:.2e}")
    }
}
