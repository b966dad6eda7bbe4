"""Parts: files, built-ins, numpy arrays, trimesh-like objects, errors."""

import json

import numpy as np
import pytest

import inescapable as ics
from conftest import ROOT, assert_close, cli_error, drop_seconds


@pytest.mark.parametrize("name", ["tetrahedron", "decahedron", "cube", "triangle", "pentagon"])
def test_part_json_is_ics_part_show(cli, name):
    p = ics.Part.builtin(name)
    assert p.to_json() == cli("part", "show", name, "--json").stdout
    assert p.kind == ("polygon" if name in ("triangle", "pentagon") else "polyhedron")
    assert isinstance(p, ics.Polygon) == (p.kind == "polygon")
    # Attributes hold the exact values; to_json() rounds to 12 digits.
    assert_close(json.loads(p.to_json())["part"], p.to_dict(), rel=1e-11)


def test_part_json_of_files_is_ics_part_show(cli):
    for path in sorted((ROOT / "data" / "parts").glob("*")):
        if path.name in ("obstacles.json", "slalom.json"):
            continue
        assert ics.Part.load(path).to_json() == cli("part", "show", path, "--json").stdout, path


def test_builtins_list(cli):
    out = cli("part", "list", "--json").stdout
    b = ics.builtins()
    assert b.to_json() == out
    assert [x.to_dict() for x in b] == json.loads(out)["parts"]
    assert len(b) == len(b.parts) and b[0].name == b.parts[0].name
    assert all(ics.Part.builtin(x.name).kind == x.kind for x in b)


def test_numpy_round_trip():
    p = ics.Part.builtin("decahedron")
    assert p.vertices.dtype == np.float64 and p.vertices.shape == (7, 3)
    q = ics.Part.from_arrays(p.vertices, p.faces, name="decahedron")
    np.testing.assert_array_equal(q.vertices, p.vertices)
    assert q.faces == p.faces
    np.testing.assert_allclose(q.normals, p.normals, rtol=0, atol=1e-15)
    assert q.to_json() == p.to_json()
    # The same grasps from the rebuilt part.
    a = ics.grasps(p, grid=4, heights=6).to_json()
    b = ics.grasps(q, grid=4, heights=6).to_json()
    assert_close(drop_seconds(json.loads(a)), drop_seconds(json.loads(b)))
    # A polygon too.
    t = ics.Part.builtin("pentagon")
    u = ics.Polygon.from_array(t.vertices, name="pentagon")
    assert u.to_json() == t.to_json()


def cube_triangles(edge=3.0):
    v = np.array([[(i & 1) * edge, ((i >> 1) & 1) * edge, ((i >> 2) & 1) * edge] for i in range(8)], dtype=float)
    quads = [[0, 2, 3, 1], [4, 5, 7, 6], [0, 1, 5, 4], [2, 6, 7, 3], [0, 4, 6, 2], [1, 3, 7, 5]]
    f = np.array([t for q in quads for t in ([q[0], q[1], q[2]], [q[0], q[2], q[3]])], dtype=np.int64)
    return v, f


def test_mesh_built_with_numpy_equals_the_cli_on_the_same_file(cli, tmp_path):
    v, f = cube_triangles()
    part = ics.Part.from_arrays(v, f, name="box")
    assert len(part.faces) == 6  # coplanar triangles merged
    path = tmp_path / "box.off"
    lines = ["OFF", f"{len(v)} {len(f)} 0"]
    lines += [" ".join(repr(float(x)) for x in row) for row in v]
    lines += ["3 " + " ".join(str(int(i)) for i in tri) for tri in f]
    path.write_text("\n".join(lines) + "\n")
    out = json.loads(cli("grasp", path, "--grid", "4", "--heights", "5", "--json", "--quiet").stdout)
    mine = json.loads(ics.grasps(part, grid=4, heights=5).to_json())
    assert drop_seconds(mine) == drop_seconds(out)
    assert ics.Part.load(path).to_json() == part.to_json()


class FakeTrimesh:
    """What trimesh.Trimesh offers: .vertices (N×3 float) and .faces (M×3 int)."""

    def __init__(self, vertices, faces):
        self.vertices = vertices
        self.faces = faces


def test_trimesh_like_objects_are_parts():
    v, f = cube_triangles()
    mesh = FakeTrimesh(v, f)
    a = ics.grasps(mesh, grid=4, heights=5)
    b = ics.grasps(ics.Part.from_arrays(v, f), grid=4, heights=5)
    assert drop_seconds(json.loads(a.to_json())) == drop_seconds(json.loads(b.to_json()))
    assert a.part.name == "mesh"


def test_load_accepts_paths(tmp_path):
    p = tmp_path / "tri.json"
    p.write_text('{"vertices": [[0, 0], [4, 0], [0, 3]]}')
    t = ics.Part.load(p)
    assert isinstance(t, ics.Polygon) and t.name == "tri"
    assert ics.Polygon.load(str(p)).to_json() == t.to_json()


@pytest.mark.parametrize(
    "spec,content",
    [
        ("nope.off", None),
        ("dodecahedron", None),
        ("empty.off", ""),
        ("bad.obj", "v 0 0 0\nv 1 0 0\nf 1 2 3\n"),
        ("flat.json", '{"vertices": [[0,0,0],[1,0,0],[0,1,0],[1,1,0]], "faces": [[0,1,2],[1,3,2],[0,2,1],[1,2,3]]}'),
        ("part.txt", "hello"),
    ],
)
def test_bad_parts_raise_value_error_with_the_cli_message(cli, tmp_path, monkeypatch, spec, content):
    monkeypatch.chdir(tmp_path)
    if content is not None:
        (tmp_path / spec).write_text(content)
    proc = cli("grasp", spec, "--json", "--quiet", check=False)
    assert proc.returncode == 2
    with pytest.raises(ValueError) as e:
        ics.grasps(spec)
    assert str(e.value) == cli_error(proc)
    with pytest.raises(ValueError) as e:
        ics.Part.load(spec)
    assert str(e.value) == cli_error(proc)


def test_polygon_where_a_polyhedron_is_needed(cli):
    proc = cli("grasp", "triangle", "--json", "--quiet", check=False)
    with pytest.raises(ValueError) as e:
        ics.grasps("triangle")
    assert str(e.value) == cli_error(proc)
    with pytest.raises(ValueError, match="expected a polyhedron"):
        ics.grasps(ics.Part.builtin("triangle"))


def test_bad_arrays():
    with pytest.raises(ValueError, match="vertices"):
        ics.Part.from_arrays([[0, 0], [1, 1]], [[0, 1, 2]])
    with pytest.raises(ValueError, match="negative"):
        ics.Part.from_arrays(np.eye(3), [[0, -1, 2]])
    v, f = cube_triangles()
    v[0] = [1.5, 1.5, 1.5]  # dent a corner into the middle: not convex
    with pytest.raises(ValueError):
        ics.Part.from_arrays(v, f)
    with pytest.raises(ValueError):
        ics.Polygon.from_array([[0, 0], [1, 1], [2, 2]])  # collinear
    with pytest.raises(ValueError):
        ics.grasps(42)
    v, f = cube_triangles()
    v[3, 1] = np.nan
    with pytest.raises(ValueError, match="finite"):
        ics.Part.from_arrays(v, f)


@pytest.mark.parametrize(
    "cli_args,kw",
    [
        (["--grid", "1"], dict(grid=1)),
        (["--heights", "0"], dict(heights=0)),
        (["--pitch=-1"], dict(pitch=-1.0)),
        (["--pin-radius", "0.6"], dict(pin_radius=0.6)),
    ],
)
def test_bad_gripper_parameters(cli, cli_args, kw):
    proc = cli("grasp", "tetrahedron", *cli_args, "--json", "--quiet", check=False)
    assert proc.returncode == 2
    with pytest.raises(ValueError) as e:
        ics.grasps("tetrahedron", **kw)
    assert str(e.value) == cli_error(proc)


def test_bad_pruning_and_module_exception():
    with pytest.raises(ValueError, match="unknown pruning mode 'fast'"):
        ics.grasps("tetrahedron", pruning="fast")
    assert issubclass(ics.IcsError, Exception) and not issubclass(ics.IcsError, ValueError)
