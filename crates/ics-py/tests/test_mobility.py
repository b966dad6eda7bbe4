"""mobility(): the same classification as `ics mobility` on the ch2 cases."""

import json

import numpy as np
import pytest

import inescapable as ics
from conftest import ROOT

CASES = sorted((ROOT / "data" / "cases" / "ch2").glob("*.json"))


@pytest.mark.parametrize("path", CASES, ids=lambda p: p.stem)
def test_mobility_equals_the_cli(cli_json, path):
    case = json.loads(path.read_text())
    out = cli_json("mobility", path)
    cs = case["contacts"]
    points = np.array([c["point"] for c in cs])
    normals = np.array([c["normal"] for c in cs])
    radii = [c.get("radius", 0.0) for c in cs]
    m = ics.mobility(points, normals, radii)
    assert m.mobility == out["mobility"]
    assert m.dimension == out["dimension"] and m.contacts == out["contacts"]
    for key in ("weights", "margin", "escape_twist", "curvature"):
        if key in out:
            np.testing.assert_allclose(np.asarray(getattr(m, key)), np.array(out[key]), rtol=1e-9, atol=1e-11)
    for key in ("stable", "order", "reason"):
        if key in out:
            assert getattr(m, key) == out[key]
    assert set(m.keys()) == set(out) - {"file"}


def test_mobility_errors():
    with pytest.raises(ValueError, match="at least two contacts"):
        ics.mobility([[0.0, 0.0]], [[0.0, 1.0]])
    with pytest.raises(ValueError, match="normal is zero"):
        ics.mobility([[0.0, 0.0], [1.0, 0.0]], [[0.0, 0.0], [1.0, 0.0]])
    with pytest.raises(ValueError, match="2 contacts but 3 normals"):
        ics.mobility([[0.0, 0.0], [1.0, 0.0]], [[0.0, 1.0]] * 3)
