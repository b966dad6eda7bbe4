//! A minimal SVG builder in world coordinates (y up).

use ics_core::math::{Point2, Real};
use std::fmt::Write;

/// Escape text for XML.
pub fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// An axis-aligned world rectangle.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Bounds {
    /// Minimum x.
    pub xmin: Real,
    /// Minimum y.
    pub ymin: Real,
    /// Maximum x.
    pub xmax: Real,
    /// Maximum y.
    pub ymax: Real,
}

impl Bounds {
    /// A rectangle from its corners.
    pub fn new(xmin: Real, ymin: Real, xmax: Real, ymax: Real) -> Self {
        Bounds {
            xmin,
            ymin,
            xmax,
            ymax,
        }
    }
    /// The bounding box of points, padded by `pad` times its size (at least
    /// a small absolute margin).
    pub fn around(points: impl IntoIterator<Item = Point2>, pad: Real) -> Self {
        let mut b = Bounds::new(
            Real::INFINITY,
            Real::INFINITY,
            Real::NEG_INFINITY,
            Real::NEG_INFINITY,
        );
        for p in points {
            b.xmin = b.xmin.min(p.x);
            b.ymin = b.ymin.min(p.y);
            b.xmax = b.xmax.max(p.x);
            b.ymax = b.ymax.max(p.y);
        }
        if !b.xmin.is_finite() {
            return Bounds::new(-1.0, -1.0, 1.0, 1.0);
        }
        let m = ((b.xmax - b.xmin).max(b.ymax - b.ymin) * pad).max(1e-6);
        Bounds::new(b.xmin - m, b.ymin - m, b.xmax + m, b.ymax + m)
    }
    /// Width.
    pub fn width(&self) -> Real {
        self.xmax - self.xmin
    }
    /// Height.
    pub fn height(&self) -> Real {
        self.ymax - self.ymin
    }
}

/// Fill and stroke of an element.
#[derive(Clone, Debug, PartialEq)]
pub struct Style {
    /// Fill colour (`none` for no fill).
    pub fill: String,
    /// Stroke colour (`none` for no stroke).
    pub stroke: String,
    /// Stroke width in pixels.
    pub stroke_width: Real,
    /// Opacity in `[0, 1]`.
    pub opacity: Real,
    /// Dash pattern in pixels (empty for solid).
    pub dash: String,
}

impl Style {
    /// A filled shape without outline.
    pub fn fill(color: &str) -> Self {
        Style {
            fill: color.into(),
            stroke: "none".into(),
            stroke_width: 0.0,
            opacity: 1.0,
            dash: String::new(),
        }
    }
    /// An outline without fill.
    pub fn stroke(color: &str, width: Real) -> Self {
        Style {
            fill: "none".into(),
            stroke: color.into(),
            stroke_width: width,
            opacity: 1.0,
            dash: String::new(),
        }
    }
    /// A filled shape with an outline.
    pub fn filled(fill: &str, stroke: &str, width: Real) -> Self {
        Style {
            fill: fill.into(),
            stroke: stroke.into(),
            stroke_width: width,
            opacity: 1.0,
            dash: String::new(),
        }
    }
    /// The same style with an opacity.
    pub fn with_opacity(mut self, o: Real) -> Self {
        self.opacity = o;
        self
    }
    /// The same style dashed.
    pub fn dashed(mut self, pattern: &str) -> Self {
        self.dash = pattern.into();
        self
    }
    fn attrs(&self) -> String {
        let mut s = format!(
            "fill=\"{}\" stroke=\"{}\" stroke-width=\"{:.2}\"",
            self.fill, self.stroke, self.stroke_width
        );
        if self.opacity < 1.0 {
            let _ = write!(s, " opacity=\"{:.3}\"", self.opacity);
        }
        if !self.dash.is_empty() {
            let _ = write!(s, " stroke-dasharray=\"{}\"", self.dash);
        }
        s
    }
}

/// An SVG document whose elements are given in world coordinates.
#[derive(Clone, Debug)]
pub struct Svg {
    bounds: Bounds,
    width: Real,
    height: Real,
    body: String,
    title: Option<String>,
}

impl Svg {
    /// A document showing `bounds`, `width` pixels wide (height follows the
    /// aspect ratio).
    pub fn new(bounds: Bounds, width: Real) -> Self {
        let height = (width * bounds.height() / bounds.width()).max(1.0);
        Svg {
            bounds,
            width,
            height,
            body: String::new(),
            title: None,
        }
    }
    /// The pixel size.
    pub fn size(&self) -> (Real, Real) {
        (self.width, self.height)
    }
    /// Pixels per world unit.
    pub fn scale(&self) -> Real {
        self.width / self.bounds.width()
    }
    /// A title shown at the top left.
    pub fn set_title(&mut self, t: &str) {
        self.title = Some(t.to_string());
    }
    /// World to pixel coordinates.
    pub fn px(&self, p: Point2) -> (Real, Real) {
        (
            (p.x - self.bounds.xmin) * self.scale(),
            (self.bounds.ymax - p.y) * self.scale(),
        )
    }
    /// A closed polygon.
    pub fn polygon(&mut self, pts: &[Point2], style: &Style) {
        let d: Vec<String> = pts
            .iter()
            .map(|p| {
                let (x, y) = self.px(*p);
                format!("{x:.2},{y:.2}")
            })
            .collect();
        let _ = writeln!(
            self.body,
            "<polygon points=\"{}\" {}/>",
            d.join(" "),
            style.attrs()
        );
    }
    /// An open polyline.
    pub fn polyline(&mut self, pts: &[Point2], style: &Style) {
        let d: Vec<String> = pts
            .iter()
            .map(|p| {
                let (x, y) = self.px(*p);
                format!("{x:.2},{y:.2}")
            })
            .collect();
        let mut st = style.clone();
        st.fill = "none".into();
        let _ = writeln!(
            self.body,
            "<polyline points=\"{}\" {}/>",
            d.join(" "),
            st.attrs()
        );
    }
    /// A segment.
    pub fn line(&mut self, a: Point2, b: Point2, style: &Style) {
        let (x1, y1) = self.px(a);
        let (x2, y2) = self.px(b);
        let _ = writeln!(
            self.body,
            "<line x1=\"{x1:.2}\" y1=\"{y1:.2}\" x2=\"{x2:.2}\" y2=\"{y2:.2}\" {}/>",
            style.attrs()
        );
    }
    /// A circle of world radius `r`.
    pub fn circle(&mut self, c: Point2, r: Real, style: &Style) {
        let (x, y) = self.px(c);
        let _ = writeln!(
            self.body,
            "<circle cx=\"{x:.2}\" cy=\"{y:.2}\" r=\"{:.2}\" {}/>",
            r * self.scale(),
            style.attrs()
        );
    }
    /// A dot of pixel radius `r`.
    pub fn dot(&mut self, c: Point2, r_px: Real, color: &str) {
        let (x, y) = self.px(c);
        let _ = writeln!(
            self.body,
            "<circle cx=\"{x:.2}\" cy=\"{y:.2}\" r=\"{r_px:.2}\" fill=\"{color}\"/>"
        );
    }
    /// A circular arc from `from`, rotating about `center` by `angle`
    /// radians (counter-clockwise positive).
    pub fn arc(&mut self, center: Point2, from: Point2, angle: Real, style: &Style) {
        let n = ((angle.abs() / 0.05).ceil() as usize).max(2);
        let v = from - center;
        let pts: Vec<Point2> = (0..=n)
            .map(|k| {
                let a = angle * k as Real / n as Real;
                let (s, c) = a.sin_cos();
                center + ics_core::math::Vector2::new(c * v.x - s * v.y, s * v.x + c * v.y)
            })
            .collect();
        self.polyline(&pts, style);
    }
    /// An arrow from `a` to `b`.
    pub fn arrow(&mut self, a: Point2, b: Point2, color: &str, width: Real) {
        self.line(a, b, &Style::stroke(color, width));
        let (x1, y1) = self.px(a);
        let (x2, y2) = self.px(b);
        let (dx, dy) = (x2 - x1, y2 - y1);
        let l = (dx * dx + dy * dy).sqrt().max(1e-9);
        let (ux, uy) = (dx / l, dy / l);
        let h = (6.0 + 2.0 * width).min(l * 0.5);
        let p1 = (x2 - ux * h - uy * h * 0.5, y2 - uy * h + ux * h * 0.5);
        let p2 = (x2 - ux * h + uy * h * 0.5, y2 - uy * h - ux * h * 0.5);
        let _ = writeln!(
            self.body,
            "<polygon points=\"{x2:.2},{y2:.2} {:.2},{:.2} {:.2},{:.2}\" fill=\"{color}\"/>",
            p1.0, p1.1, p2.0, p2.1
        );
    }
    /// Text at a world point (pixel font size).
    pub fn text(&mut self, p: Point2, s: &str, size: Real, color: &str) {
        let (x, y) = self.px(p);
        let _ = writeln!(
            self.body,
            "<text x=\"{x:.2}\" y=\"{y:.2}\" font-family=\"sans-serif\" font-size=\"{size:.1}\" fill=\"{color}\">{}</text>",
            escape(s)
        );
    }
    /// Text at a pixel position.
    pub fn text_px(&mut self, x: Real, y: Real, s: &str, size: Real, color: &str, anchor: &str) {
        let _ = writeln!(
            self.body,
            "<text x=\"{x:.2}\" y=\"{y:.2}\" font-family=\"sans-serif\" font-size=\"{size:.1}\" fill=\"{color}\" text-anchor=\"{anchor}\">{}</text>",
            escape(s)
        );
    }
    /// Raw SVG markup (pixel coordinates).
    pub fn raw(&mut self, s: &str) {
        self.body.push_str(s);
        self.body.push('\n');
    }
    /// The document text.
    pub fn render(&self) -> String {
        let mut out = format!(
            "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w:.0}\" height=\"{h:.0}\" viewBox=\"0 0 {w:.2} {h:.2}\">\n<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n",
            w = self.width,
            h = self.height
        );
        out.push_str(&self.body);
        if let Some(t) = &self.title {
            let _ = writeln!(
                out,
                "<text x=\"6\" y=\"16\" font-family=\"sans-serif\" font-size=\"13\" fill=\"#222\">{}</text>",
                escape(t)
            );
        }
        out.push_str("</svg>\n");
        out
    }
}
