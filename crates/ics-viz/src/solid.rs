//! Orthographic views of polyhedra with flat shading (painter's algorithm),
//! plus markers for contact points and spherical fingers.

use crate::svg::{Bounds, Style, Svg};
use ics_core::geometry::ConvexPolyhedron;
use ics_core::math::{Matrix3, Point2, Point3, Real, Vector3};

/// A camera looking at a scene along `view` (from the eye toward the
/// scene), with `up` projected to the vertical of the picture.
#[derive(Clone, Debug)]
pub struct SolidView {
    rot: Matrix3,
    prims: Vec<Prim>,
}

#[derive(Clone, Debug)]
enum Prim {
    Poly(Vec<Point3>, Style),
    Sphere(Point3, Real, String),
    Segment(Point3, Point3, Style),
    Label(Point3, String),
}

impl SolidView {
    /// A view along direction `view` (pointing into the scene) with the
    /// given up vector.
    ///
    /// ```
    /// use ics_viz::SolidView;
    /// use ics_core::{math::Vector3, shapes};
    /// let mut v = SolidView::new(Vector3::new(-1.0, -0.6, -0.5), Vector3::z());
    /// v.add_solid(&shapes::cube(1.0), "#88aadd", 1.0);
    /// let svg = v.render(300.0, "cube");
    /// assert!(svg.matches("<polygon").count() >= 3);
    /// ```
    pub fn new(view: Vector3, up: Vector3) -> Self {
        let w = -view.normalize(); // towards the eye
        let u = up.cross(&w).normalize();
        let v = w.cross(&u);
        let rot = Matrix3::from_rows(&[u.transpose(), v.transpose(), w.transpose()]);
        SolidView {
            rot,
            prims: Vec::new(),
        }
    }
    fn cam(&self, p: &Point3) -> Vector3 {
        self.rot * p.coords
    }
    /// Add the faces of a solid with a base colour (shaded per face).
    pub fn add_solid(&mut self, s: &ConvexPolyhedron, color: &str, opacity: Real) {
        for f in 0..s.face_count() {
            let n_out = -s.normal(f);
            if (self.rot * n_out).z <= 0.0 && opacity >= 1.0 {
                continue; // back face
            }
            let shade = 0.55 + 0.45 * (self.rot * n_out).z.max(0.0);
            let col = shade_color(color, shade);
            let mut st = Style::filled(&col, "#333", 0.8);
            st.opacity = opacity;
            self.prims.push(Prim::Poly(s.face_vertices(f), st));
        }
    }
    /// Add a flat polygon in space (for example a plate).
    pub fn add_polygon(&mut self, pts: Vec<Point3>, style: Style) {
        self.prims.push(Prim::Poly(pts, style));
    }
    /// Add a sphere (drawn as a shaded disc).
    pub fn add_sphere(&mut self, c: Point3, r: Real, color: &str) {
        self.prims.push(Prim::Sphere(c, r, color.to_string()));
    }
    /// Add a segment.
    pub fn add_segment(&mut self, a: Point3, b: Point3, style: Style) {
        self.prims.push(Prim::Segment(a, b, style));
    }
    /// Add a text label at a point.
    pub fn add_label(&mut self, p: Point3, s: &str) {
        self.prims.push(Prim::Label(p, s.to_string()));
    }
    /// Render, `width` pixels wide, with a title.
    pub fn render(&mut self, width: Real, title: &str) -> String {
        let mut all: Vec<Point2> = Vec::new();
        for p in &self.prims {
            match p {
                Prim::Poly(v, _) => all.extend(v.iter().map(|q| {
                    let c = self.cam(q);
                    Point2::new(c.x, c.y)
                })),
                Prim::Sphere(c, r, _) => {
                    let k = self.cam(c);
                    all.push(Point2::new(k.x - r, k.y - r));
                    all.push(Point2::new(k.x + r, k.y + r));
                }
                Prim::Segment(a, b, _) => {
                    for q in [a, b] {
                        let c = self.cam(q);
                        all.push(Point2::new(c.x, c.y));
                    }
                }
                Prim::Label(..) => {}
            }
        }
        let bounds = Bounds::around(all, 0.08);
        let mut svg = Svg::new(bounds, width);
        svg.set_title(title);
        // Depth sort: farthest first (smallest camera z).
        let mut order: Vec<(Real, usize)> = self
            .prims
            .iter()
            .enumerate()
            .map(|(i, p)| {
                let z = match p {
                    Prim::Poly(v, _) => {
                        v.iter().map(|q| self.cam(q).z).sum::<Real>() / v.len() as Real
                    }
                    Prim::Sphere(c, r, _) => self.cam(c).z + r,
                    Prim::Segment(a, b, _) => (self.cam(a).z + self.cam(b).z) * 0.5,
                    Prim::Label(..) => Real::INFINITY,
                };
                (z, i)
            })
            .collect();
        order.sort_by(|a, b| a.0.total_cmp(&b.0));
        for (_, i) in order {
            match &self.prims[i] {
                Prim::Poly(v, st) => {
                    let pts: Vec<Point2> = v
                        .iter()
                        .map(|q| {
                            let c = self.cam(q);
                            Point2::new(c.x, c.y)
                        })
                        .collect();
                    svg.polygon(&pts, st);
                }
                Prim::Sphere(c, r, col) => {
                    let k = self.cam(c);
                    svg.circle(Point2::new(k.x, k.y), *r, &Style::filled(col, "#222", 0.8));
                    svg.circle(
                        Point2::new(k.x - 0.3 * r, k.y + 0.3 * r),
                        0.3 * r,
                        &Style::fill("#ffffff").with_opacity(0.45),
                    );
                }
                Prim::Segment(a, b, st) => {
                    let (ka, kb) = (self.cam(a), self.cam(b));
                    svg.line(Point2::new(ka.x, ka.y), Point2::new(kb.x, kb.y), st);
                }
                Prim::Label(p, s) => {
                    let k = self.cam(p);
                    svg.text(Point2::new(k.x, k.y), s, 11.0, "#111");
                }
            }
        }
        svg.render()
    }
}

fn shade_color(hex: &str, f: Real) -> String {
    let h = hex.trim_start_matches('#');
    if h.len() != 6 {
        return hex.to_string();
    }
    let c = |i: usize| u8::from_str_radix(&h[i..i + 2], 16).unwrap_or(128) as Real;
    let s = |v: Real| (v * f).clamp(0.0, 255.0) as u8;
    format!("#{:02x}{:02x}{:02x}", s(c(0)), s(c(2)), s(c(4)))
}
