//! Line plots with axes, ticks and a legend.

use crate::svg::{escape, Bounds, Svg};
use ics_core::math::Real;
use std::fmt::Write;

/// One curve of a plot.
#[derive(Clone, Debug)]
pub struct Series {
    /// Legend label.
    pub label: String,
    /// The points, in order (a NaN y breaks the line).
    pub points: Vec<(Real, Real)>,
    /// Colour.
    pub color: String,
    /// Line width in pixels (0 draws markers only).
    pub width: Real,
    /// Dash pattern ("" for solid).
    pub dash: String,
}

impl Series {
    /// A solid line.
    pub fn line(label: &str, points: Vec<(Real, Real)>, color: &str, width: Real) -> Self {
        Series {
            label: label.into(),
            points,
            color: color.into(),
            width,
            dash: String::new(),
        }
    }
    /// Markers only.
    pub fn markers(label: &str, points: Vec<(Real, Real)>, color: &str) -> Self {
        Series {
            label: label.into(),
            points,
            color: color.into(),
            width: 0.0,
            dash: String::new(),
        }
    }
    /// The same series dashed.
    pub fn dashed(mut self) -> Self {
        self.dash = "6 4".into();
        self
    }
}

/// An x–y plot.
///
/// ```
/// use ics_viz::{Plot, Series};
/// let mut p = Plot::new("sinusoid", "θ (rad)", "δ");
/// p.add(Series::line("E = 0", (0..50).map(|k| (k as f64 * 0.1, (k as f64 * 0.1).cos())).collect(), "#0072B2", 2.0));
/// let svg = p.render(480.0, 300.0);
/// assert!(svg.contains("polyline") && svg.contains("E = 0"));
/// ```
#[derive(Clone, Debug)]
pub struct Plot {
    /// Title.
    pub title: String,
    /// X axis label.
    pub xlabel: String,
    /// Y axis label.
    pub ylabel: String,
    /// Curves.
    pub series: Vec<Series>,
    /// Fixed x range (otherwise from the data).
    pub xrange: Option<(Real, Real)>,
    /// Fixed y range (otherwise from the data).
    pub yrange: Option<(Real, Real)>,
    /// Horizontal reference lines `(y, label)`.
    pub hlines: Vec<(Real, String)>,
    /// Vertical reference lines `(x, label)`.
    pub vlines: Vec<(Real, String)>,
    /// Text notes at data coordinates `(x, y, text)`.
    pub notes: Vec<(Real, Real, String)>,
}

fn nice_ticks(lo: Real, hi: Real, n: usize) -> Vec<Real> {
    let span = (hi - lo).abs().max(1e-12);
    let raw = span / n as Real;
    let mag = 10f64.powf(raw.log10().floor());
    let step = [1.0, 2.0, 2.5, 5.0, 10.0]
        .iter()
        .map(|m| m * mag)
        .find(|s| *s >= raw)
        .unwrap_or(10.0 * mag);
    let mut t = (lo / step).ceil() * step;
    let mut out = Vec::new();
    while t <= hi + 1e-9 * step {
        out.push(if t.abs() < 1e-12 * step { 0.0 } else { t });
        t += step;
    }
    out
}

impl Plot {
    /// An empty plot.
    pub fn new(title: &str, xlabel: &str, ylabel: &str) -> Self {
        Plot {
            title: title.into(),
            xlabel: xlabel.into(),
            ylabel: ylabel.into(),
            series: Vec::new(),
            xrange: None,
            yrange: None,
            hlines: Vec::new(),
            vlines: Vec::new(),
            notes: Vec::new(),
        }
    }
    /// Add a curve.
    pub fn add(&mut self, s: Series) {
        self.series.push(s);
    }
    /// Render to SVG text.
    pub fn render(&self, width: Real, height: Real) -> String {
        let pts = self
            .series
            .iter()
            .flat_map(|s| s.points.iter())
            .filter(|p| p.0.is_finite() && p.1.is_finite());
        let (mut x0, mut x1, mut y0, mut y1) = (
            Real::INFINITY,
            Real::NEG_INFINITY,
            Real::INFINITY,
            Real::NEG_INFINITY,
        );
        for &(x, y) in pts {
            x0 = x0.min(x);
            x1 = x1.max(x);
            y0 = y0.min(y);
            y1 = y1.max(y);
        }
        for (y, _) in &self.hlines {
            y0 = y0.min(*y);
            y1 = y1.max(*y);
        }
        if let Some((a, b)) = self.xrange {
            x0 = a;
            x1 = b;
        }
        if let Some((a, b)) = self.yrange {
            y0 = a;
            y1 = b;
        } else if y0.is_finite() {
            let m = (y1 - y0).max(1e-9) * 0.05;
            y0 -= m;
            y1 += m;
        }
        if !x0.is_finite() || x1 <= x0 {
            x0 = 0.0;
            x1 = 1.0;
        }
        if !y0.is_finite() || y1 <= y0 {
            y0 = 0.0;
            y1 = 1.0;
        }
        let (ml, mr, mt, mb) = (62.0, 16.0, 30.0, 46.0);
        let pw = width - ml - mr;
        let ph = height - mt - mb;
        let tx = |x: Real| ml + (x - x0) / (x1 - x0) * pw;
        let ty = |y: Real| mt + (y1 - y) / (y1 - y0) * ph;
        let mut svg = Svg::new(Bounds::new(0.0, 0.0, width, height), width);
        let mut b = String::new();
        let _ = writeln!(b, "<rect x=\"{ml}\" y=\"{mt}\" width=\"{pw:.1}\" height=\"{ph:.1}\" fill=\"none\" stroke=\"#444\"/>");
        for t in nice_ticks(x0, x1, 8) {
            let x = tx(t);
            let _ = writeln!(
                b,
                "<line x1=\"{x:.1}\" y1=\"{mt}\" x2=\"{x:.1}\" y2=\"{:.1}\" stroke=\"#eee\"/>",
                mt + ph
            );
            let _ = writeln!(
                b,
                "<text x=\"{x:.1}\" y=\"{:.1}\" font-family=\"sans-serif\" font-size=\"11\" text-anchor=\"middle\">{}</text>",
                mt + ph + 15.0,
                fmt_num(t)
            );
        }
        for t in nice_ticks(y0, y1, 6) {
            let y = ty(t);
            let _ = writeln!(
                b,
                "<line x1=\"{ml}\" y1=\"{y:.1}\" x2=\"{:.1}\" y2=\"{y:.1}\" stroke=\"#eee\"/>",
                ml + pw
            );
            let _ = writeln!(
                b,
                "<text x=\"{:.1}\" y=\"{:.1}\" font-family=\"sans-serif\" font-size=\"11\" text-anchor=\"end\">{}</text>",
                ml - 5.0,
                y + 4.0,
                fmt_num(t)
            );
        }
        let _ = writeln!(
            b,
            "<clipPath id=\"plotarea\"><rect x=\"{ml}\" y=\"{mt}\" width=\"{pw:.1}\" height=\"{ph:.1}\"/></clipPath><g clip-path=\"url(#plotarea)\">"
        );
        for (y, label) in &self.hlines {
            let yy = ty(*y);
            let _ = writeln!(b, "<line x1=\"{ml}\" y1=\"{yy:.1}\" x2=\"{:.1}\" y2=\"{yy:.1}\" stroke=\"#888\" stroke-dasharray=\"4 3\"/>", ml + pw);
            let _ = writeln!(b, "<text x=\"{:.1}\" y=\"{:.1}\" font-family=\"sans-serif\" font-size=\"11\" fill=\"#555\">{}</text>", ml + 4.0, yy - 3.0, escape(label));
        }
        for (x, label) in &self.vlines {
            let xx = tx(*x);
            let _ = writeln!(b, "<line x1=\"{xx:.1}\" y1=\"{mt}\" x2=\"{xx:.1}\" y2=\"{:.1}\" stroke=\"#888\" stroke-dasharray=\"4 3\"/>", mt + ph);
            let _ = writeln!(b, "<text x=\"{:.1}\" y=\"{:.1}\" font-family=\"sans-serif\" font-size=\"11\" fill=\"#555\">{}</text>", xx + 3.0, mt + 12.0, escape(label));
        }
        for s in &self.series {
            if s.width > 0.0 {
                let mut seg: Vec<String> = Vec::new();
                let flush = |seg: &mut Vec<String>, b: &mut String| {
                    if seg.len() > 1 {
                        let dash = if s.dash.is_empty() {
                            String::new()
                        } else {
                            format!(" stroke-dasharray=\"{}\"", s.dash)
                        };
                        let _ = writeln!(
                            b,
                            "<polyline points=\"{}\" fill=\"none\" stroke=\"{}\" stroke-width=\"{:.1}\"{dash}/>",
                            seg.join(" "),
                            s.color,
                            s.width
                        );
                    }
                    seg.clear();
                };
                for &(x, y) in &s.points {
                    if x.is_finite() && y.is_finite() {
                        seg.push(format!("{:.2},{:.2}", tx(x), ty(y)));
                    } else {
                        flush(&mut seg, &mut b);
                    }
                }
                flush(&mut seg, &mut b);
            } else {
                for &(x, y) in &s.points {
                    if x.is_finite() && y.is_finite() {
                        let _ = writeln!(
                            b,
                            "<circle cx=\"{:.2}\" cy=\"{:.2}\" r=\"3\" fill=\"{}\"/>",
                            tx(x),
                            ty(y),
                            s.color
                        );
                    }
                }
            }
        }
        for (x, y, t) in &self.notes {
            let _ = writeln!(b, "<text x=\"{:.1}\" y=\"{:.1}\" font-family=\"sans-serif\" font-size=\"11\" fill=\"#333\" text-anchor=\"middle\">{}</text>", tx(*x), ty(*y), escape(t));
        }
        b.push_str("</g>\n");
        // Legend.
        let longest = self
            .series
            .iter()
            .map(|s| s.label.chars().count())
            .max()
            .unwrap_or(0) as Real;
        let lw = 30.0 + 6.3 * longest;
        let mut ly = mt + 14.0;
        for s in &self.series {
            if s.label.is_empty() {
                continue;
            }
            let lx = ml + pw - lw;
            if s.width > 0.0 {
                let _ = writeln!(b, "<line x1=\"{lx:.1}\" y1=\"{:.1}\" x2=\"{:.1}\" y2=\"{:.1}\" stroke=\"{}\" stroke-width=\"{:.1}\"/>", ly - 4.0, lx + 18.0, ly - 4.0, s.color, s.width);
            } else {
                let _ = writeln!(
                    b,
                    "<circle cx=\"{:.1}\" cy=\"{:.1}\" r=\"3\" fill=\"{}\"/>",
                    lx + 9.0,
                    ly - 4.0,
                    s.color
                );
            }
            let _ = writeln!(b, "<text x=\"{:.1}\" y=\"{ly:.1}\" font-family=\"sans-serif\" font-size=\"11\">{}</text>", lx + 24.0, escape(&s.label));
            ly += 15.0;
        }
        let _ = writeln!(b, "<text x=\"{:.1}\" y=\"{:.1}\" font-family=\"sans-serif\" font-size=\"12\" text-anchor=\"middle\">{}</text>", ml + pw / 2.0, height - 8.0, escape(&self.xlabel));
        let _ = writeln!(b, "<text transform=\"translate(14,{:.1}) rotate(-90)\" font-family=\"sans-serif\" font-size=\"12\" text-anchor=\"middle\">{}</text>", mt + ph / 2.0, escape(&self.ylabel));
        let _ = writeln!(b, "<text x=\"{ml}\" y=\"18\" font-family=\"sans-serif\" font-size=\"13\" font-weight=\"bold\">{}</text>", escape(&self.title));
        svg.raw(&b);
        svg.render()
    }
}

fn fmt_num(v: Real) -> String {
    let a = v.abs();
    if a == 0.0 {
        "0".into()
    } else if !(1e-3..1e5).contains(&a) {
        format!("{v:.1e}")
    } else if a >= 100.0 {
        format!("{v:.0}")
    } else {
        let s = format!("{v:.3}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    }
}
