"""capture_graph() and plan() against `ics manipulate`."""

import pytest

import inescapable as ics


@pytest.fixture(scope="module")
def graph():
    return ics.capture_graph("tetrahedron")


def test_plan_equals_the_cli(cli_json, graph):
    out = cli_json("manipulate", "tetrahedron", "--from", "node:0", "--to", "node:40", "--quiet")
    assert graph.node_count == out["graph"]["nodes"] and graph.edge_count == out["graph"]["edges"]
    p = ics.plan("tetrahedron", 0, 40)
    q = graph.plan(0, 40)
    assert p.path == q.path
    if out["plan"] is None:
        assert p.path is None
    else:
        assert p.path == [s["node"] for s in out["plan"]]
        assert p.steps == out["steps"]
        for s in out["plan"]:
            n = s["node"]
            assert [list(r) for r in graph.pins(n)] == s["pins"]
            assert graph.delta0(n) == pytest.approx(s["close_to"], rel=1e-10)
            assert graph.delta_star(n) == pytest.approx(s["open_to"], rel=1e-10)
            c = graph.config(n)
            assert c.bottom_face == s["pose_after"]["bottom_face"]
            assert c.theta == pytest.approx(s["pose_after"]["theta"], rel=1e-10, abs=1e-12)


def test_plan_from_configurations(cli_json, graph):
    out = cli_json("manipulate", "tetrahedron", "--from=0.5,0.5,0.1", "--to=2,2,1", "--bottom-face", "0", "--quiet")
    p = graph.plan((0.5, 0.5, 0.1), (2.0, 2.0, 1.0), bottom_face=0)
    assert p.start == out["from"]["node"] and p.goal == out["to"]["node"]
    assert p.steps == out["steps"]


def test_graph_queries(graph):
    d = graph.distances(0)
    for n in graph.successors(0):
        assert d[n] == 1
    path = graph.shortest_path(0, 0)
    assert path == [0]
    with pytest.raises(ValueError, match="node"):
        graph.config(graph.node_count)
