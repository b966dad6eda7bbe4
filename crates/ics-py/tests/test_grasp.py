"""grasps(): results equal `ics grasp --json`; Grasp attributes; ICS."""

import json

import numpy as np
import pytest

import inescapable as ics
from conftest import drop_seconds, without_seconds_line

CASES = [
    ("tetrahedron", ["--grid", "4", "--heights", "6"], dict(grid=4, heights=6)),
    ("decahedron", ["--grid", "5", "--heights", "8", "--pruning", "shells"], dict(grid=5, heights=8, pruning="shells")),
    ("cube", ["--grid", "4", "--heights", "5", "--pin-radius", "0.2"], dict(grid=4, heights=5, pin_radius=0.2)),
]


@pytest.mark.parametrize("name,args,kw", CASES)
def test_to_json_is_what_the_cli_prints(cli, name, args, kw):
    out = cli("grasp", name, *args, "--json", "--quiet").stdout
    report = ics.grasps(name, **kw)
    mine = report.to_json()
    # Byte for byte, but for the wall-clock seconds.
    assert without_seconds_line(mine) == without_seconds_line(out)
    assert drop_seconds(json.loads(mine)) == drop_seconds(json.loads(out))


def test_defaults_are_the_cli_defaults(cli_json):
    out = cli_json("grasp", "tetrahedron", "--quiet")
    mine = json.loads(ics.grasps("tetrahedron").to_json())
    assert drop_seconds(mine) == drop_seconds(out)
    assert out["gripper"] == {"grid": 5, "heights": 10, "pitch": 1.0, "height_step": 1.0, "pin_radius": 0.25}


def test_with_ics_and_count_only(cli):
    out = cli("grasp", "tetrahedron", "--grid", "4", "--heights", "6", "--with-ics", "--json", "--quiet").stdout
    mine = ics.grasps("tetrahedron", grid=4, heights=6, with_ics=True).to_json()
    assert without_seconds_line(mine) == without_seconds_line(out)
    out = cli("grasp", "decahedron", "--grid", "4", "--count-only", "--json", "--quiet").stdout
    r = ics.grasps("decahedron", grid=4, count_only=True)
    assert without_seconds_line(r.to_json()) == without_seconds_line(out)
    assert len(r) == 0 and r.counts.grasps > 0


def test_attributes_follow_the_json(cli_json):
    r = ics.grasps("decahedron", grid=5, heights=8)
    doc = cli_json("grasp", "decahedron", "--grid", "5", "--heights", "8", "--quiet")
    assert r.counts.grasps == len(r) == len(doc["grasps"]) > 0
    assert r.gripper.grid == 5 and r.pruning == "full" and r.part.name == "decahedron"
    assert set(r.keys()) == set(doc) - {"schema_version", "command", "grasps"}
    for g, d in zip(r.grasps[:50], doc["grasps"]):
        assert set(g.keys()) == set(d)
        assert g.bottom_face == d["bottom_face"] and list(g.pin_faces) == d["pin_faces"]
        # numpy arrays where users compute.
        for key in ("contacts", "pin_tips", "equilibrium_weights"):
            a = getattr(g, key)
            assert isinstance(a, np.ndarray) and a.dtype == np.float64
            np.testing.assert_allclose(a, np.array(d[key]), rtol=1e-11, atol=1e-11)
        R = g.pose.rotation
        assert R.shape == (3, 3)
        np.testing.assert_allclose(R @ R.T, np.eye(3), atol=1e-12)
        np.testing.assert_allclose(R, np.array(d["pose"]["rotation"]), atol=1e-11)
        assert g.equilibrium_weights.sum() == pytest.approx(1.0)
        assert g.immobility_margin > 0
        # The pose maps part points to the contacts' frame: contacts lie on the placed part.
        placed = (R @ r.part.vertices.T).T + g.pose.translation
        assert placed[:, 2].min() == pytest.approx(0.0, abs=1e-9)
        assert json.loads(g.to_json()) == json.loads(json.dumps(d))


def test_grasp_ics_matches_with_ics(cli_json):
    doc = cli_json("grasp", "tetrahedron", "--grid", "4", "--heights", "6", "--with-ics", "--quiet")
    r = ics.grasps("tetrahedron", grid=4, heights=6)
    assert len(r) == len(doc["grasps"])
    for g, d in zip(r, doc["grasps"]):
        region = g.ics()
        if d["delta_star"] is None:
            assert region is None
            continue
        assert region.delta_star == pytest.approx(d["delta_star"], rel=1e-11)
        lo, hi = region.theta_range
        assert [lo, hi] == pytest.approx(d["theta_range"], rel=1e-11, abs=1e-11)
        assert json.loads(region.to_json()) == {"delta_star": d["delta_star"], "theta_range": d["theta_range"]}
        # The slices grow from the immobilizing configuration (δ0, θ0).
        assert region.delta0 == pytest.approx(g.jaw_separation)
        mid = region.range_at(0.5 * (region.delta0 + region.delta_star))
        assert mid is not None and mid[0] <= region.theta0 <= mid[1]


def test_indexing_and_iteration():
    r = ics.grasps("tetrahedron", grid=4, heights=6)
    assert r[-1].to_json() == r.grasps[-1].to_json()
    assert [g.to_json() for g in r] == [g.to_json() for g in r.grasps]
    with pytest.raises(IndexError):
        r[len(r)]


def test_progress_is_called():
    calls = []
    ics.grasps("decahedron", grid=7, progress=lambda done, total: calls.append((done, total)))
    assert calls, "the progress callback was never called"
    done, total = calls[-1]
    assert total == 34 and done == total
    assert all(d <= t for d, t in calls)
