"""robots.grasp() and robots.plan() against `ics robots grasp|plan`."""

import numpy as np
import pytest

import inescapable as ics
from inescapable import robots


def test_robots_grasp_equals_the_cli(cli_json):
    out = cli_json("robots", "grasp", "triangle", "--robot-radius", "31", "--pose", "10,20,0.3")
    g = robots.grasp("triangle", robot_radius=31.0, pose=(10.0, 20.0, 0.3))
    assert g.delta_star == pytest.approx(out["delta_star"], rel=1e-10)
    np.testing.assert_allclose(g.theta_range, out["theta_range"], rtol=1e-10)
    np.testing.assert_allclose(g.robots, np.array(out["robots"]), rtol=1e-10, atol=1e-9)
    np.testing.assert_allclose(g.grasp.weights, out["equilibrium_weights"], rtol=1e-10)
    assert g.capture_delta == pytest.approx(out["capture_delta"], rel=1e-10)
    poly = ics.Polygon.from_array(ics.Part.builtin("triangle").vertices, name="triangle")
    h = robots.grasp(poly, robot_radius=31.0, pose=(10.0, 20.0, 0.3))
    assert h.delta_star == pytest.approx(g.delta_star, rel=1e-12)


def test_robots_plan_equals_the_cli(cli_json):
    out = cli_json("robots", "plan", "triangle", "--robot-radius", "31", "--start=0,0,0", "--goal=300,100,1.2")
    p = robots.plan("triangle", robot_radius=31.0, start=(0.0, 0.0, 0.0), goal=(300.0, 100.0, 1.2))
    assert len(p.steps) == out["counts"]["steps"]
    assert list(p.grasp.edges) == out["edges"]
    assert p.final_pose.theta == pytest.approx(out["final_pose"]["theta"], rel=1e-9, abs=1e-12)
    np.testing.assert_allclose(p.final_pose.translation, out["final_pose"]["translation"], rtol=1e-9)


def test_robots_errors():
    with pytest.raises(ValueError):
        robots.grasp("triangle", robot_radius=-1.0)
    with pytest.raises(ValueError, match="expected a polygon"):
        robots.grasp("cube", robot_radius=1.0)
    with pytest.raises(ValueError, match="safety"):
        robots.plan("triangle", robot_radius=31.0, start=(0, 0, 0), goal=(1, 1, 0), safety=2.0)
