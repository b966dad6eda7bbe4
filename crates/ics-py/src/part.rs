//! Parts: `Part` (a convex polyhedron, or a polygon for `Polygon`) from a
//! file or built-in name (`ics_io`), from numpy arrays, or from any object
//! with `.vertices` and `.faces` (a trimesh mesh).

use crate::errors::bad_input;
use crate::record::Lazy;
use ics_core::geometry::{merge_coplanar_faces, ConvexPolygon, ConvexPolyhedron};
use ics_core::math::{Point2, Point3};
use ics_core::report::{PartReport, PartShow};
use ics_core::Tolerances;
use pyo3::prelude::*;
use pyo3::types::PyString;
use serde_json::Value;
use std::sync::Arc;

/// The geometry of a part.
#[derive(Clone, Debug)]
pub enum Shape {
    /// A solid.
    Solid(Arc<ConvexPolyhedron>),
    /// A planar part.
    Flat(Arc<ConvexPolygon>),
}

/// A part: its name and geometry. Attributes are those of the `part`
/// object of docs/json.md: `name`, `kind`, `vertices` (numpy), `faces`,
/// `normals` (numpy, inward).
#[pyclass(frozen, subclass, module = "inescapable", name = "Part")]
pub struct Part {
    pub name: String,
    pub shape: Shape,
    report: PartReport,
    value: Lazy,
}

/// A convex polygon (chapters 5–7): a [`Part`] whose kind is `"polygon"`.
#[pyclass(frozen, extends = Part, module = "inescapable", name = "Polygon")]
pub struct Polygon;

impl Part {
    fn new(name: String, shape: Shape) -> Self {
        let report = match &shape {
            Shape::Solid(s) => PartReport::polyhedron(&name, s),
            Shape::Flat(p) => PartReport::polygon(&name, p),
        };
        Part {
            name,
            shape,
            report,
            value: Lazy::new(),
        }
    }
    fn value(&self) -> PyResult<&Value> {
        self.value.get(&self.report)
    }
    /// The typed `part` object of every result.
    pub fn report(&self) -> &PartReport {
        &self.report
    }
    /// A Python object for a library part (`Polygon` for polygons).
    pub fn into_py(py: Python<'_>, p: ics_io::Part) -> PyResult<Py<PyAny>> {
        match p {
            ics_io::Part::Polyhedron { name, solid } => {
                Ok(Py::new(py, Part::new(name, Shape::Solid(Arc::new(solid))))?.into_any())
            }
            ics_io::Part::Polygon { name, polygon } => polygon_py(py, name, polygon),
        }
    }
}

fn polygon_py(py: Python<'_>, name: String, polygon: ConvexPolygon) -> PyResult<Py<PyAny>> {
    let init = PyClassInitializer::from(Part::new(name, Shape::Flat(Arc::new(polygon))))
        .add_subclass(Polygon);
    Ok(Py::new(py, init)?.into_any())
}

/// `x.tolist()` when `x` has it (numpy arrays), else `x`.
fn plain<'py>(x: &Bound<'py, PyAny>) -> PyResult<Bound<'py, PyAny>> {
    if x.hasattr("tolist")? {
        x.call_method0("tolist")
    } else {
        Ok(x.clone())
    }
}

/// An `N × dim` array of numbers.
pub fn points(x: &Bound<'_, PyAny>, dim: usize, what: &str) -> PyResult<Vec<Vec<f64>>> {
    let rows: Vec<Vec<f64>> = plain(x)?.extract().map_err(|_| {
        bad_input(format!(
            "{what} must be an N×{dim} array of numbers (one row [{}] per point)",
            if dim == 2 { "x, y" } else { "x, y, z" }
        ))
    })?;
    check_rows(&rows, dim, what)?;
    Ok(rows)
}

/// The rows of a 2-D array of numbers, whatever their length.
pub fn rows(x: &Bound<'_, PyAny>, what: &str) -> PyResult<Vec<Vec<f64>>> {
    plain(x)?.extract().map_err(|_| {
        bad_input(format!(
            "{what} must be a 2-D array of numbers (one row per point)"
        ))
    })
}

fn check_rows(rows: &[Vec<f64>], dim: usize, what: &str) -> PyResult<()> {
    for (i, r) in rows.iter().enumerate() {
        if r.len() != dim {
            return Err(bad_input(format!(
                "{what}: row {i} has {} coordinates, expected {dim}",
                r.len()
            )));
        }
    }
    Ok(())
}

fn faces(x: &Bound<'_, PyAny>) -> PyResult<Vec<Vec<usize>>> {
    let rows: Vec<Vec<i64>> = plain(x)?.extract().map_err(|_| {
        bad_input("faces must be a list of vertex-index loops (or an M×3 integer array)")
    })?;
    rows.iter()
        .enumerate()
        .map(|(fi, f)| {
            f.iter()
                .map(|&v| {
                    usize::try_from(v).map_err(|_| {
                        bad_input(format!(
                            "faces: face {fi} has the negative vertex index {v}"
                        ))
                    })
                })
                .collect()
        })
        .collect()
}

/// A polyhedron from vertex and face arrays (a triangulated mesh is welded
/// and its coplanar triangles merged, as for files).
fn solid_from_arrays(
    name: &str,
    vertices: &Bound<'_, PyAny>,
    faces_: &Bound<'_, PyAny>,
) -> PyResult<ConvexPolyhedron> {
    let v: Vec<Point3> = points(vertices, 3, "vertices")?
        .iter()
        .map(|r| Point3::new(r[0], r[1], r[2]))
        .collect();
    let f = faces(faces_)?;
    merge_coplanar_faces(&v, &f, &Tolerances::default())
        .map(|m| m.polyhedron)
        .map_err(|e| bad_input(format!("{name}: {e}")))
}

fn polygon_from_array(name: &str, vertices: &Bound<'_, PyAny>) -> PyResult<ConvexPolygon> {
    let v: Vec<Point2> = points(vertices, 2, "vertices")?
        .iter()
        .map(|r| Point2::new(r[0], r[1]))
        .collect();
    ConvexPolygon::new(v, &Tolerances::default()).map_err(|e| bad_input(format!("{name}: {e}")))
}

fn load(spec: &str) -> PyResult<ics_io::Part> {
    ics_io::load_part(spec).map_err(bad_input)
}

#[pymethods]
impl Part {
    /// Load a part from a .off/.obj/.stl/.json file, or a built-in part by
    /// name (as the CLI's PART argument).
    #[staticmethod]
    fn load(py: Python<'_>, path: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        let s = path.str()?.to_string();
        Part::into_py(py, load(&s)?)
    }
    /// A built-in part (`inescapable.builtins()` lists them).
    #[staticmethod]
    fn builtin(py: Python<'_>, name: &str) -> PyResult<Py<PyAny>> {
        match ics_io::library::builtin(name) {
            Some(p) => Part::into_py(py, p),
            None => Err(bad_input(format!(
                "unknown part '{name}': not a built-in part (built-ins: {})",
                ics_io::library::names().join(", ")
            ))),
        }
    }
    /// A convex polyhedron from an N×3 vertex array and a list of faces
    /// (vertex loops; a triangulated mesh is welded and merged).
    #[staticmethod]
    #[pyo3(signature = (vertices, faces, name = "mesh"))]
    fn from_arrays(
        vertices: &Bound<'_, PyAny>,
        faces: &Bound<'_, PyAny>,
        name: &str,
    ) -> PyResult<Part> {
        let s = solid_from_arrays(name, vertices, faces)?;
        Ok(Part::new(name.to_string(), Shape::Solid(Arc::new(s))))
    }
    /// Exactly what `ics part show PART --json` prints: `{"schema_version",
    /// "command": "part show", "part": {...}}` (the `part` object of every
    /// result).
    fn to_json(&self) -> PyResult<String> {
        crate::record::document(
            "part show",
            &PartShow {
                part: self.report.clone(),
            },
        )
    }
    /// The largest distance between two vertices.
    fn diameter(&self) -> f64 {
        match &self.shape {
            Shape::Solid(s) => s.diameter(),
            Shape::Flat(p) => p.diameter(),
        }
    }
    fn __len__(&self) -> usize {
        self.report.faces.len()
    }
    #[getter]
    fn name(&self) -> &str {
        &self.name
    }
}

crate::record_methods!(Part, "Part");

#[pymethods]
impl Polygon {
    /// A convex polygon from an N×2 vertex array (counter-clockwise; edge k
    /// runs from vertex k to vertex k + 1).
    #[staticmethod]
    #[pyo3(signature = (vertices, name = "polygon"))]
    fn from_array(py: Python<'_>, vertices: &Bound<'_, PyAny>, name: &str) -> PyResult<Py<PyAny>> {
        let p = polygon_from_array(name, vertices)?;
        polygon_py(py, name.to_string(), p)
    }
    /// Load a polygon (JSON file or built-in name).
    #[staticmethod]
    fn load(py: Python<'_>, path: &Bound<'_, PyAny>) -> PyResult<Py<PyAny>> {
        let s = path.str()?.to_string();
        let (name, p) = ics_io::load_polygon(&s).map_err(bad_input)?;
        polygon_py(py, name, p)
    }
    /// A built-in polygon.
    #[staticmethod]
    fn builtin(py: Python<'_>, name: &str) -> PyResult<Py<PyAny>> {
        let obj = Part::builtin(py, name)?;
        if obj.bind(py).cast::<Polygon>().is_err() {
            return Err(bad_input(format!(
                "{name}: expected a polygon, found the polyhedron '{name}'"
            )));
        }
        Ok(obj)
    }
}

/// The polyhedron a Python argument stands for: a `Part`, a file or
/// built-in name, or any object with `.vertices` and `.faces`.
pub fn solid_arg(arg: &Bound<'_, PyAny>) -> PyResult<(String, Arc<ConvexPolyhedron>, PartReport)> {
    if let Ok(p) = arg.cast::<Part>() {
        let p = p.get();
        return match &p.shape {
            Shape::Solid(s) => Ok((p.name.clone(), s.clone(), p.report.clone())),
            Shape::Flat(_) => Err(bad_input(format!(
                "{}: expected a polyhedron, found the polygon '{}'",
                p.name, p.name
            ))),
        };
    }
    if arg.is_instance_of::<PyString>() || arg.hasattr("__fspath__")? {
        let s = arg.str()?.to_string();
        let (name, solid) = ics_io::load_polyhedron(&s).map_err(bad_input)?;
        let report = PartReport::polyhedron(&name, &solid);
        return Ok((name, Arc::new(solid), report));
    }
    if arg.hasattr("vertices")? && arg.hasattr("faces")? {
        let name = "mesh";
        let s = solid_from_arrays(name, &arg.getattr("vertices")?, &arg.getattr("faces")?)?;
        let report = PartReport::polyhedron(name, &s);
        return Ok((name.to_string(), Arc::new(s), report));
    }
    Err(bad_input(
        "part must be an inescapable.Part, a file or built-in name, or an object with .vertices and .faces arrays",
    ))
}

/// The polygon a Python argument stands for: a `Polygon`, a JSON file or
/// built-in name, an object with `.vertices` (N×2), or an N×2 array.
pub fn polygon_arg(arg: &Bound<'_, PyAny>) -> PyResult<(String, Arc<ConvexPolygon>, PartReport)> {
    if let Ok(p) = arg.cast::<Part>() {
        let p = p.get();
        return match &p.shape {
            Shape::Flat(s) => Ok((p.name.clone(), s.clone(), p.report.clone())),
            Shape::Solid(_) => Err(bad_input(format!(
                "{}: expected a polygon, found the polyhedron '{}'",
                p.name, p.name
            ))),
        };
    }
    if arg.is_instance_of::<PyString>() || arg.hasattr("__fspath__")? {
        let s = arg.str()?.to_string();
        let (name, poly) = ics_io::load_polygon(&s).map_err(bad_input)?;
        let report = PartReport::polygon(&name, &poly);
        return Ok((name, Arc::new(poly), report));
    }
    let verts = if arg.hasattr("vertices")? {
        arg.getattr("vertices")?
    } else {
        arg.clone()
    };
    let name = "polygon";
    let p = polygon_from_array(name, &verts)?;
    let report = PartReport::polygon(name, &p);
    Ok((name.to_string(), Arc::new(p), report))
}

crate::typed_report!(
    PartList,
    "PartList",
    ics_io::library::PartList,
    "The built-in parts (`ics part list --json`): `parts`, a list of records `name`, `kind`, \
     `description`; iterating gives the records."
);

#[pymethods]
impl PartList {
    fn __len__(&self) -> usize {
        self.report.parts.len()
    }
    fn __iter__<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyAny>> {
        let items = self.getattr_parts(py)?;
        Ok(items.bind(py).try_iter()?.into_any())
    }
    fn __getitem__(&self, py: Python<'_>, i: isize) -> PyResult<Py<PyAny>> {
        Ok(self.getattr_parts(py)?.bind(py).get_item(i)?.unbind())
    }
}

impl PartList {
    fn getattr_parts(&self, py: Python<'_>) -> PyResult<Py<PyAny>> {
        crate::record::attr(py, self.value()?, "parts", "PartList")
    }
}

/// The built-in parts (`ics part list`): iterate for records `name`,
/// `kind`, `description`; `to_json()` is the CLI's document.
#[pyfunction]
fn builtins() -> PartList {
    PartList::new("part list", ics_io::library::PartList::builtins())
}

pub fn register(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_class::<Part>()?;
    m.add_class::<Polygon>()?;
    m.add_class::<PartList>()?;
    m.add_function(wrap_pyfunction!(builtins, m)?)?;
    Ok(())
}
