"""capture_graph() and plan() against `ics manipulate`."""

import json

import pytest

import inescapable as ics


@pytest.fixture(scope="module")
def graph():
    return ics.capture_graph("tetrahedron")


# The module's capture graph is the thesis's (§4.4.2): the CLI's discrete
# planner on the thesis model without an opening reserve.
THESIS = ("--planner", "discrete", "--ics", "thesis", "--margin", "0")


def test_plan_equals_the_cli(cli, cli_json, graph):
    p = ics.plan("tetrahedron", 0, 40)
    q = graph.plan(0, 40)
    assert p.path == q.path
    args = ("manipulate", "tetrahedron", *THESIS, "--from", "node:0", "--to", "node:40", "--quiet")
    if p.path is None:
        # No plan: exit code 3.
        assert cli(*args, "--json", check=False).returncode == 3
        return
    out = cli_json(*args)
    assert graph.node_count == out["counts"]["nodes"] and graph.edge_count == out["counts"]["edges"]
    assert p.path == [s["node"] for s in out["steps"]]
    assert p.steps == out["counts"]["moves"]
    for s in out["steps"]:
        n = s["node"]
        assert [[float(v) for v in r] for r in graph.pins(n)] == s["pins"]
        assert graph.delta0(n) == pytest.approx(s["close_to"], rel=1e-10)
        assert graph.delta_star(n) == pytest.approx(s["open_to"], rel=1e-10)
        c = graph.config(n)
        assert c.bottom_face == s["pose_after"]["bottom_face"]
        assert c.theta == pytest.approx(s["pose_after"]["pose"]["theta"], rel=1e-10, abs=1e-12)


def test_plan_from_configurations(cli, graph):
    p = graph.plan((0.5, 0.5, 0.1), (2.0, 2.0, 1.0), bottom_face=0)
    r = cli("manipulate", "tetrahedron", *THESIS, "--from=0.5,0.5,0.1", "--to=2,2,1", "--bottom-face", "0", "--quiet", "--json", check=False)
    if p.path is None:
        assert r.returncode == 3
        return
    out = json.loads(r.stdout)
    assert p.start == out["from"]["node"] and p.goal == out["to"]["node"]
    assert p.steps == out["counts"]["moves"]


def test_graph_queries(graph):
    d = graph.distances(0)
    for n in graph.successors(0):
        assert d[n] == 1
    path = graph.shortest_path(0, 0)
    assert path == [0]
    with pytest.raises(ValueError, match="node"):
        graph.config(graph.node_count)
