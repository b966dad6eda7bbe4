"""plan() and capture_graph() against `ics manipulate` (ics_gripper::Planning,
ManipulationReport)."""

import json

import pytest

import inescapable as ics
from conftest import assert_same_document, cli_error


@pytest.fixture(scope="module")
def graph():
    # The library's default model: ICSU on the exact regions with cages.
    return ics.capture_graph("tetrahedron")


# The thesis's capture graph (§4.4.2): the discrete planner on the thesis
# model without an opening reserve.
THESIS = dict(planner="discrete", ics="thesis", margin=0.0)
THESIS_ARGS = ("--planner", "discrete", "--ics", "thesis", "--margin", "0")


@pytest.fixture(scope="module")
def thesis_graph():
    return ics.capture_graph("tetrahedron", **THESIS)


def manipulate(cli, *args):
    return cli("manipulate", "tetrahedron", *args, "--quiet", "--json", check=False)


def test_default_plan_equals_the_cli(cli, graph):
    out = manipulate(cli, "--from", "node:0", "--to", "node:40")
    assert out.returncode == 0, out.stderr
    calls = []
    p = ics.plan("tetrahedron", 0, 40, progress=lambda d, t: calls.append((d, t)))
    assert_same_document(p.to_json(), out.stdout)
    # The reusable planner gives the same report.
    q = graph.plan(0, 40)
    assert_same_document(q.to_json(), out.stdout)
    doc = json.loads(out.stdout)
    assert p.command == "manipulate" and p.model.planner == "icsu" and p.model.cages is True
    assert p.path == [s["node"] for s in doc["steps"]] and p.moves == doc["counts"]["moves"] == len(p.steps) - 1
    assert p.from_.node == 0 and getattr(p, "from").node == 0 and p.to.node == 40
    assert p.from_.requested is None
    assert p.seconds > 0
    # Attributes are the JSON keys; steps are records.
    assert set(p.keys()) == set(doc) - {"schema_version", "command"}
    for s, d in zip(p.steps, doc["steps"]):
        for r, want in zip(s.pins, d["pins"]):
            assert list(r) == pytest.approx(want, rel=1e-11)
    assert p.steps[0].kind == "immobilize"
    # Progress: face quadruples, ending done == total.
    assert calls and calls[-1][0] == calls[-1][1] > 0
    assert graph.counts.to_dict() == {**doc["counts"], "moves": 0}
    assert graph.node_count >= doc["counts"]["nodes"] and graph.edge_count == doc["counts"]["edges"]


@pytest.mark.parametrize(
    "kw,flags",
    [
        (dict(THESIS), THESIS_ARGS),
        (dict(cages=False, ics="thesis", margin=0.2, grid=4, heights=6),
         ("--no-cages", "--ics", "thesis", "--margin", "0.2", "--grid", "4", "--heights", "6")),
    ],
)
def test_pose_endpoints_equal_the_cli(cli, kw, flags):
    out = manipulate(cli, *flags, "--from=0.5,0.5,0.1", "--to=2,2,1", "--bottom-face", "0")
    if out.returncode == 3:
        with pytest.raises(ics.NoPlanError) as e:
            ics.plan("tetrahedron", (0.5, 0.5, 0.1), (2.0, 2.0, 1.0), bottom_face=0, **kw)
        assert str(e.value) == cli_error(out)
        return
    assert out.returncode == 0, out.stderr
    p = ics.plan("tetrahedron", (0.5, 0.5, 0.1), (2.0, 2.0, 1.0), bottom_face=0, **kw)
    assert_same_document(p.to_json(), out.stdout)
    assert list(p.from_.requested) == [0.5, 0.5, 0.1]
    assert p.from_.config.bottom_face == p.to.config.bottom_face == 0


def test_discrete_graph_queries_match_the_plan(cli, thesis_graph):
    out = manipulate(cli, *THESIS_ARGS, "--from", "node:0", "--to", "node:40")
    p = thesis_graph.plan(0, 40)
    assert_same_document(p.to_json(), out.stdout)
    g = thesis_graph
    assert g.shortest_path(0, 40) == p.path
    d = g.distances(0)
    assert d[40] == p.moves
    for n in g.successors(0):
        assert d[n] == 1
    assert g.shortest_path(0, 0) == [0]
    for s in json.loads(out.stdout)["steps"]:
        n = s["node"]
        assert [[float(v) for v in r] for r in g.pins(n)] == s["pins"]
        assert g.delta0(n) == pytest.approx(s["close_to"], rel=1e-10)
        assert g.delta_star(n) == pytest.approx(s["open_to"], rel=1e-10)
        c = g.config(n)
        assert c.bottom_face == s["pose_after"]["bottom_face"]
        assert c.pose.theta == pytest.approx(s["pose_after"]["pose"]["theta"], rel=1e-10, abs=1e-12)
    assert g.resolve(7) == 7
    out = manipulate(cli, *THESIS_ARGS, "--from=0.5,0.5,0.1", "--to=0.5,0.5,0.1", "--bottom-face", "0")
    q = g.plan((0.5, 0.5, 0.1), (0.5, 0.5, 0.1), bottom_face=0)
    assert_same_document(q.to_json(), out.stdout)
    assert g.resolve((0.5, 0.5, 0.1), bottom_face=0) == q.from_.node == q.to.node and q.moves == 0


def test_icsu_graph_has_no_discrete_queries(graph):
    with pytest.raises(ValueError, match="discrete planner"):
        graph.pins(0)
    assert graph.is_configuration(0)
    cages = [n for n in range(graph.node_count) if not graph.is_configuration(n)]
    assert len(cages) == graph.counts.cages
    if cages:
        with pytest.raises(ValueError, match="is a cage"):
            graph.config(cages[0])
        with pytest.raises(ValueError, match="is a cage"):
            graph.plan(cages[0], 0)


def test_different_faces_and_unreachable_are_no_plan(cli, thesis_graph):
    g = thesis_graph
    a = 0
    b = next(n for n in range(len(g)) if g.config(n).bottom_face != g.config(a).bottom_face)
    out = manipulate(cli, *THESIS_ARGS, "--from", "node:0", "--to", f"node:{b}")
    assert out.returncode == 3
    with pytest.raises(ics.NoPlanError, match="different|face") as e:
        g.plan(a, b)
    assert str(e.value) == cli_error(out) and e.value.report is None


def test_bad_input_raises_the_cli_message(cli, thesis_graph):
    cases = [
        (dict(margin=1.0), ("--margin", "1"), "--margin", "margin"),
        (dict(), ("--from", "node:1000000"), "--from", "start"),
        (dict(), ("--to=99,0,0",), "--to", "goal"),
    ]
    for kw, flags, flag, name in cases:
        base = {"--from": "node:0", "--to": "node:1"}
        args = ["--planner", "discrete", "--ics", "thesis"] + ([] if kw else ["--margin", "0"])
        for f in ("--from", "--to"):
            if not any(x == f or x.startswith(f + "=") for x in flags):
                args += [f, base[f]]
        out = manipulate(cli, *args, *flags)
        assert out.returncode == 2, (flags, out.stderr)
        start = 1000000 if "node:1000000" in flags else 0
        goal = (99.0, 0.0, 0.0) if "--to=99,0,0" in flags else 1
        with pytest.raises(ValueError) as e:
            ics.plan("tetrahedron", start, goal, **{**THESIS, **kw})
        assert str(e.value) == cli_error(out).replace(flag, name, 1), flags
    with pytest.raises(ValueError, match="unknown planner"):
        ics.plan("tetrahedron", 0, 1, planner="astar")
    with pytest.raises(ValueError, match="unknown"):
        ics.capture_graph("tetrahedron", ics="approximate")
    with pytest.raises(ValueError, match="bottom_face 9: the part has 4 faces"):
        ics.plan("tetrahedron", (0.5, 0.5, 0.0), 0, bottom_face=9)
    with pytest.raises(ValueError, match="node id"):
        thesis_graph.plan("node:0", 1)
    with pytest.raises(ValueError, match="is not a number"):
        thesis_graph.plan((float("nan"), 0.0, 0.0), 1)
    with pytest.raises(ValueError, match="expected a polyhedron"):
        ics.capture_graph("triangle")


def test_ctrl_c_stops_a_planner_build():
    import _thread
    import threading
    import time

    from conftest import ROOT

    # The overhanging part at K = 7: several seconds of ICSU build on exact regions.
    part = str(ROOT / "data" / "parts" / "overhang.off")
    threading.Timer(0.5, _thread.interrupt_main).start()
    t = time.perf_counter()
    calls = []
    with pytest.raises(KeyboardInterrupt):
        ics.capture_graph(part, grid=7, progress=lambda d, n: calls.append((d, n)))
    assert time.perf_counter() - t < 3, "the interrupt did not stop the build promptly"
    assert all(n > 0 and d <= n for d, n in calls)
