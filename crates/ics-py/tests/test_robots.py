"""robots.grasp/plan/micad/follow/navigate against `ics robots ...`: to_json()
is what the CLI prints; attributes; NoPlanError for "no plan" (exit 3)."""

import json

import numpy as np
import pytest

import inescapable as ics
from conftest import ROOT, assert_close, assert_same_document, cli_error, drop_seconds
from inescapable import robots

OBSTACLES = ROOT / "data" / "parts" / "obstacles.json"
SLALOM = ROOT / "data" / "parts" / "slalom.json"
# A pentagon small enough for the slalom (crates/ics-cli/tests/robots.rs).
PENTAGON = [[-0.72, -0.48], [0.4, -0.76], [0.84, 0.08], [0.28, 0.72], [-0.6, 0.44]]


@pytest.fixture(scope="module")
def small_pentagon(tmp_path_factory):
    path = tmp_path_factory.mktemp("robots") / "pent.json"
    path.write_text(json.dumps({"vertices": PENTAGON}))
    return path


GRASPS = [
    (["triangle", "--robot-radius", "31", "--pose", "10,20,0.3"], dict(robot_radius=31.0, pose=(10.0, 20.0, 0.3))),
    (["pentagon", "--robot-radius", "10", "--edges", "0,1,3", "--direction", "-80"], dict(robot_radius=10.0, edges=(0, 1, 3), direction=-80.0)),
    (["triangle", "--robot-radius", "0"], dict(robot_radius=0.0)),
]


@pytest.mark.parametrize("args,kw", GRASPS)
def test_robots_grasp_to_json_is_what_the_cli_prints(cli, args, kw):
    out = cli("robots", "grasp", *args, "--json").stdout
    g = robots.grasp(args[0], **kw)
    assert_same_document(g.to_json(), out)
    assert g.command == "robots grasp" and isinstance(g, robots.GraspReport)


def test_robots_grasp_attributes():
    g = robots.grasp("triangle", robot_radius=31.0, pose=(10.0, 20.0, 0.3))
    doc = json.loads(g.to_json())
    assert set(g.keys()) == set(doc) - {"schema_version", "command"}
    assert g.immobilizing.shape == (3, 2) and g.immobilizing.dtype == np.float64
    assert g.capture_triangle.shape == (3, 2)
    assert g.equilibrium_weights.sum() == pytest.approx(1.0)
    assert g.pose.theta == 0.3 and list(g.pose.translation) == [10.0, 20.0]
    assert g.robots.robot_radius == 31.0 and g.critical.kind in ("curve_minimum", "contact_curve_crossing")
    # Robot 0 opened by capture_delta along direction is the capture triangle's apex.
    np.testing.assert_allclose(g.immobilizing[0] + g.capture_delta * g.direction, g.capture_triangle[0], atol=1e-9)
    # The same from a Polygon built from arrays.
    poly = ics.Polygon.from_array(ics.Part.builtin("triangle").vertices, name="triangle")
    h = robots.grasp(poly, robot_radius=31.0, pose=(10.0, 20.0, 0.3))
    assert h.delta_star == pytest.approx(g.delta_star, rel=1e-12)


PLANS = [
    (["triangle", "--robot-radius", "31", "--start=0,0,0", "--goal=300,100,1.2"], dict(start=(0, 0, 0), goal=(300, 100, 1.2))),
    (
        ["triangle", "--robot-radius", "31", "--start=0,0,0", "--goal=650,120,1", "--obstacles", OBSTACLES],
        dict(start=(0, 0, 0), goal=(650, 120, 1), obstacles=OBSTACLES),
    ),
    (
        ["triangle", "--robot-radius", "31", "--start=0,0,0", "--goal=300,100,0.5", "--edges", "0,1,2", "--safety", "0.6", "--clearance", "2"],
        dict(start=(0, 0, 0), goal=(300, 100, 0.5), edges=(0, 1, 2), safety=0.6, clearance=2.0),
    ),
]


@pytest.mark.parametrize("args,kw", PLANS)
def test_robots_plan_to_json_is_what_the_cli_prints(cli, args, kw):
    out = cli("robots", "plan", *args, "--json").stdout
    p = robots.plan(args[0], robot_radius=31.0, **kw)
    assert_same_document(p.to_json(), out)
    assert p.counts.steps == len(p.steps) > 0
    assert p.robots_final.shape == (3, 2)
    immobilized = [s.pose_after for s in p.steps if s.pose_after is not None]
    assert len(immobilized) == p.counts.immobilized_steps
    last = immobilized[-1]
    assert last.theta == pytest.approx(p.final_pose.theta) and np.allclose(last.translation, p.final_pose.translation)


def test_robots_plan_obstacles_as_arrays_equal_the_file():
    doc = json.loads(OBSTACLES.read_text())["obstacles"]
    polys = [np.array(o["vertices"], dtype=float) for o in doc]
    a = robots.plan("triangle", robot_radius=31.0, start=(0, 0, 0), goal=(650, 120, 1), obstacles=OBSTACLES)
    b = robots.plan("triangle", robot_radius=31.0, start=(0, 0, 0), goal=(650, 120, 1), obstacles=polys)
    c = robots.plan(
        "triangle", robot_radius=31.0, start=(0, 0, 0), goal=(650, 120, 1), obstacles=[ics.Polygon.from_array(p) for p in polys]
    )
    assert a.to_dict() | {"seconds": 0} == b.to_dict() | {"seconds": 0} == c.to_dict() | {"seconds": 0}


MICADS = [
    (["triangle", "--robot-radius", "31", "--edges", "0,1,2"], dict(robot_radius=31.0, edges=(0, 1, 2))),
    (["pentagon", "--robot-radius", "10"], dict(robot_radius=10.0)),
]


@pytest.mark.parametrize("args,kw", MICADS)
def test_robots_micad_to_json_is_what_the_cli_prints(cli, args, kw):
    out = cli("robots", "micad", *args, "--json").stdout
    m = robots.micad(args[0], **kw)
    assert_same_document(m.to_json(), out)
    assert isinstance(m, robots.MicadReport)
    # The disc centres are the immobilizing centres moved out by the radius.
    off = np.linalg.norm(m.centers - m.immobilizing, axis=1)
    np.testing.assert_allclose(off, m.radius, rtol=1e-9)
    if "edges" not in kw:
        assert m.counts.triples == len(m.triples) == 10 and m.triples[0].radius == m.radius


@pytest.fixture(scope="module")
def navigation(cli, small_pentagon):
    args = ["robots", "navigate", small_pentagon, "--robot-radius", "0.05", "--obstacles", SLALOM, "--start", "0,0,0", "--goal", "10,0,0.5"]
    out = cli(*args, "--json").stdout
    nav = robots.navigate(small_pentagon, robot_radius=0.05, obstacles=SLALOM, start=(0, 0, 0), goal=(10, 0, 0.5))
    return out, nav


def test_robots_navigate_to_json_is_what_the_cli_prints(navigation):
    out, nav = navigation
    assert_same_document(nav.to_json(), out)
    assert nav.command == "robots navigate" and isinstance(nav, robots.NavigationReport)
    assert nav.counts.steps == len(nav.steps) and nav.counts.path_poses == len(nav.path)
    assert nav.path[-1].theta == pytest.approx(0.5) and np.allclose(nav.path[-1].translation, [10, 0])
    assert nav.micad.radius > 0 and nav.grown_by > 0


def test_robots_follow_to_json_is_what_the_cli_prints(cli, navigation, small_pentagon, tmp_path):
    out, nav = navigation
    path = tmp_path / "nav.json"
    path.write_text(out)
    want = cli("robots", "follow", small_pentagon, "--robot-radius", "0.05", "--path", path, "--json").stdout
    f = robots.follow(small_pentagon, robot_radius=0.05, path=path)
    assert_same_document(f.to_json(), want)
    assert f.command == "robots follow" and f.grown_by == 0
    # The same path as a NavigationReport, as (x, y, θ) rows, as an array, as dicts.
    rows = [(p.translation[0], p.translation[1], p.theta) for p in nav.path]
    dicts = [p.to_dict() for p in nav.path]
    # The file holds the path rounded to 12 digits, these the exact poses;
    # following amplifies the 1e-12 difference to about 1e-9.
    exact = drop_seconds(robots.follow(small_pentagon, robot_radius=0.05, path=nav).to_dict())
    assert_close(exact, drop_seconds(f.to_dict()), rel=1e-7)
    for given in (rows, np.array(rows), dicts):
        g = robots.follow(small_pentagon, robot_radius=0.05, path=given)
        assert drop_seconds(g.to_dict()) == exact


def test_no_plan_raises_no_plan_error_like_exit_3(cli, tmp_path):
    boxed = tmp_path / "box.json"
    boxed.write_text('{"obstacles": [{"vertices": [[-100,-100],[100,-100],[100,100],[-100,100]]}]}')
    assert issubclass(ics.NoPlanError, ics.IcsError) and not issubclass(ics.NoPlanError, ValueError)
    kw = dict(robot_radius=31.0, obstacles=boxed, start=(0, 0, 0), goal=(500, 0, 0))
    for cmd, f in (("navigate", robots.navigate), ("plan", robots.plan)):
        proc = cli("robots", cmd, "triangle", "--robot-radius", "31", "--obstacles", boxed, "--start", "0,0,0", "--goal", "500,0,0", "--json", check=False)
        assert proc.returncode == 3, proc.stderr
        with pytest.raises(ics.NoPlanError) as e:
            f("triangle", **kw)
        assert str(e.value) == cli_error(proc)
        assert e.value.report is None


@pytest.mark.parametrize(
    "cmd,args,call",
    [
        ("micad", ["--edges", "0,1,7"], lambda: robots.micad("triangle", robot_radius=31.0, edges=(0, 1, 7))),
        ("grasp", ["--edges", "0,0,1"], lambda: robots.grasp("triangle", robot_radius=31.0, edges=(0, 0, 1))),
        ("plan", ["--edges", "0,1,5", "--start=0,0,0", "--goal=1,1,0"], lambda: robots.plan("triangle", robot_radius=31.0, edges=(0, 1, 5), start=(0, 0, 0), goal=(1, 1, 0))),
    ],
)
def test_library_errors_have_the_cli_message(cli, cmd, args, call):
    proc = cli("robots", cmd, "triangle", "--robot-radius", "31", *args, "--json", check=False)
    assert proc.returncode == 2
    with pytest.raises(ValueError) as e:
        call()
    assert str(e.value) == cli_error(proc)


def test_robots_errors(tmp_path):
    with pytest.raises(ValueError, match="robot_radius"):
        robots.grasp("triangle", robot_radius=-1.0)
    with pytest.raises(ValueError, match="expected a polygon"):
        robots.grasp("cube", robot_radius=1.0)
    with pytest.raises(ValueError, match="safety"):
        robots.plan("triangle", robot_radius=31.0, start=(0, 0, 0), goal=(1, 1, 0), safety=2.0)
    with pytest.raises(ValueError, match="unknown planner"):
        robots.plan("triangle", robot_radius=31.0, start=(0, 0, 0), goal=(1, 1, 0), planner="astar")
    with pytest.raises(ValueError, match="epsilon"):
        robots.navigate("triangle", robot_radius=31.0, obstacles=OBSTACLES, start=(0, 0, 0), goal=(1, 1, 0), epsilon=0.0)
    with pytest.raises(ValueError, match="missing.json"):
        robots.navigate("triangle", robot_radius=31.0, obstacles=tmp_path / "missing.json", start=(0, 0, 0), goal=(1, 1, 0))
    with pytest.raises(ValueError, match="no pose"):
        robots.follow("triangle", robot_radius=31.0, path=[])
    with pytest.raises(ValueError, match="pose 1"):
        robots.follow("triangle", robot_radius=31.0, path=[(0, 0, 0), (1, 2)])
    bad = tmp_path / "bad-path.json"
    bad.write_text('{"path": [{"theta": 0}]}')
    with pytest.raises(ValueError, match="bad-path.json: not a path of poses"):
        robots.follow("triangle", robot_radius=31.0, path=bad)


def _box(x0, y0, x1, y1):
    return [[x0, y0], [x1, y0], [x1, y1], [x0, y1]]


# A closed ring of walls around the goal (500, 0): RRT-Connect spends its
# whole sample budget (200,000 samples: about 80 s) before giving up.
RING = [_box(250, -250, 750, -200), _box(250, 200, 750, 250), _box(250, -200, 300, 200), _box(700, -200, 750, 200)]


@pytest.mark.parametrize("call", ["navigate", "plan"])
def test_ctrl_c_stops_a_long_robot_planner(call):
    import _thread
    import threading
    import time

    calls = []
    kw = dict(robot_radius=31.0, obstacles=RING, start=(0, 0, 0), goal=(500, 0, 0), progress=lambda d, t: calls.append((d, t)))
    f = robots.navigate if call == "navigate" else robots.plan
    if call == "navigate":
        kw["max_samples"] = 200_000
    # robots.plan's global planner gives up after its fixed 20,000 samples
    # (about 2.7 s here), so it is interrupted sooner.
    threading.Timer(1.0 if call == "navigate" else 0.3, _thread.interrupt_main).start()
    t = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        f("triangle", **kw)
    took = time.perf_counter() - t
    assert took < 5, f"Ctrl-C took {took:.1f} s to stop robots.{call}"
    # Real progress: a total, rising reports.
    assert calls and all(t > 0 and 0 <= d <= t for d, t in calls), calls[:5]
    assert all(a[0] <= b[0] for a, b in zip(calls, calls[1:]))


def test_navigate_progress_reaches_the_end(small_pentagon):
    calls = []
    robots.navigate(small_pentagon, robot_radius=0.05, obstacles=SLALOM, start=(0, 0, 0), goal=(10, 0, 0.5),
                    progress=lambda d, t: calls.append((d, t)))
    assert calls[-1] == (1000, 1000)


def test_follow_reports_progress(navigation, small_pentagon):
    _, nav = navigation
    calls = []
    f = robots.follow(small_pentagon, robot_radius=0.05, path=nav, progress=lambda d, t: calls.append((d, t)))
    assert f.counts.steps > 0
    assert calls and all(t == 1000 and 0 <= d <= t for d, t in calls)
