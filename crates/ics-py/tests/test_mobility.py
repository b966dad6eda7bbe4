"""mobility(): `ics mobility --json` on the ch2 cases, from the file and from arrays."""

import json

import numpy as np
import pytest

import inescapable as ics
from conftest import ROOT, cli_error

CASES = sorted((ROOT / "data" / "cases" / "ch2").glob("*.json"))


def arrays(path):
    cs = json.loads(path.read_text())["contacts"]
    points = np.array([c["point"] for c in cs], dtype=float)
    normals = np.array([c["normal"] for c in cs], dtype=float)
    radii = [c.get("radius", 0.0) for c in cs]
    return points, normals, radii


@pytest.mark.parametrize("path", CASES, ids=lambda p: p.stem)
def test_mobility_to_json_is_what_the_cli_prints(cli, path):
    out = cli("mobility", path, "--json").stdout
    m = ics.mobility(path)
    assert m.to_json() == out
    assert ics.mobility(str(path)).to_json() == out
    assert m.command == "mobility" and m.file == str(path)


@pytest.mark.parametrize("path", CASES, ids=lambda p: p.stem)
def test_mobility_from_arrays_equals_the_file(cli_json, path):
    out = cli_json("mobility", path)
    m = ics.mobility(*arrays(path))
    assert m.file == "<arrays>"
    mine = json.loads(m.to_json())
    assert {**mine, "file": out["file"]} == out
    # Attributes follow the JSON keys; float arrays are numpy arrays.
    assert m.mobility == out["mobility"] and m.dimension == out["dimension"]
    assert set(m.keys()) == set(out) - {"schema_version", "command"}
    for key in ("weights", "escape_twist", "curvature"):
        if key in out:
            a = getattr(m, key)
            assert isinstance(a, np.ndarray) and a.dtype == np.float64
            np.testing.assert_allclose(a, np.array(out[key]), rtol=1e-11, atol=1e-12)
    if "immobility_margin" in out:
        assert m.immobility_margin > 0
    if "weights" in out:
        assert m.weights.sum() == pytest.approx(1.0)
        assert (m.weights > 0).all()


def test_a_single_radius_applies_to_every_contact():
    path = ROOT / "data" / "cases" / "ch2" / "tetrahedron_centroids_spheres.json"
    p, n, r = arrays(path)
    assert len(set(r)) == 1
    assert ics.mobility(p, n, r[0]).to_json() == ics.mobility(p, n, r).to_json()


def test_mobility_errors(cli, tmp_path):
    with pytest.raises(ValueError, match="at least two contacts"):
        ics.mobility([[0.0, 0.0]], [[0.0, 1.0]])
    with pytest.raises(ValueError, match="normal is zero"):
        ics.mobility([[0.0, 0.0], [1.0, 0.0]], [[0.0, 0.0], [1.0, 0.0]])
    with pytest.raises(ValueError, match="2 contacts but 3 normals"):
        ics.mobility([[0.0, 0.0], [1.0, 0.0]], [[0.0, 1.0]] * 3)
    with pytest.raises(ValueError, match="not a finite number"):
        ics.mobility([[0.0, np.nan], [1.0, 0.0]], [[0.0, 1.0]] * 2)
    with pytest.raises(ValueError, match="normals: needed"):
        ics.mobility([[0.0, 0.0], [1.0, 0.0]])
    # A bad file: the CLI's message.
    bad = tmp_path / "bad.json"
    bad.write_text('{"dimension": 4, "contacts": []}')
    proc = cli("mobility", bad, "--json", check=False)
    assert proc.returncode == 2
    with pytest.raises(ValueError) as e:
        ics.mobility(bad)
    assert str(e.value) == cli_error(proc)
