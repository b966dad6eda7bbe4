"""jamming(), jamming_sweep(), four_robots() against `ics jamming [four-robots]`."""

import json
import re

import numpy as np
import pytest

import inescapable as ics
from conftest import ROOT, assert_same_document, cli_error

TRIANGLE = ROOT / "data" / "cases" / "ch7" / "polygons" / "unit-triangle.json"


def golden(name):
    return json.loads((ROOT / "data" / "cases" / "ch7" / name).read_text())


RANGES = [
    (["--friction-angle", "20"], dict(friction_angle=20.0)),
    (["--friction-angle", "20", "--robot-radius", "0.1"], dict(friction_angle=20.0, robot_radius=0.1)),
    (["--friction-angle", "20", "--force-ratio", "2"], dict(friction_angle=20.0, force_ratio=2.0)),
    (["--friction-angle", "20", "--force-ratio", "2", "--polygon-sides", "12"], dict(friction_angle=20.0, force_ratio=2.0, polygon_sides=12)),
    (["--friction-angle", "20", "--direction", "80"], dict(friction_angle=20.0, direction=80.0)),
    (["--friction-angle", "0"], dict(friction_angle=0.0)),
]


@pytest.mark.parametrize("args,kw", RANGES)
def test_jamming_to_json_is_what_the_cli_prints(cli, args, kw):
    out = cli("jamming", TRIANGLE, *args, "--json").stdout
    r = ics.jamming(TRIANGLE, **kw)
    assert_same_document(r.to_json(), out)
    assert r.command == "jamming" and r.theta_cw <= 0 <= r.theta_ccw
    assert r.friction.friction_angle == pytest.approx(np.radians(kw["friction_angle"]))


@pytest.mark.parametrize("case", ["special_case.json", "radius.json", "support.json", "tilted.json"])
def test_golden_cases(case):
    g = golden(case)
    a = g["args"][2:-1]
    kw = {}
    for flag, value in zip(a[::2], a[1::2]):
        kw[flag[2:].replace("-", "_")] = float(value)
    r = json.loads(ics.jamming(TRIANGLE, **kw).to_json())
    for path, want in g["expect"].items():
        x = r
        for k in path.split("."):
            x = x[int(k)] if isinstance(x, list) else x[k]
        assert x == pytest.approx(want, rel=g["tolerance"], abs=g["tolerance"]), path


SWEEPS = [
    ("direction", ["--steps", "7"], dict(steps=7)),
    # --from/--to are absolute directions: ±10° around the default push ("{lo}", "{hi}").
    ("direction", ["--from", "{lo}", "--to", "{hi}", "--steps", "5"], {"from_": "{lo}", "to": "{hi}", "steps": 5}),
    ("radius", ["--steps", "5"], dict(steps=5)),
    ("force-ratio", ["--from", "1", "--to", "4", "--steps", "4"], {"from_": 1.0, "to": 4.0, "steps": 4}),
]


@pytest.mark.parametrize("param,args,kw", SWEEPS)
def test_sweep_to_json_is_what_the_cli_prints(cli, param, args, kw):
    base = np.degrees(ics.jamming(TRIANGLE, friction_angle=15.0).direction)
    fill = {"{lo}": round(base - 10, 6), "{hi}": round(base + 10, 6)}
    args = [str(fill.get(a, a)) for a in args]
    kw = {k: fill.get(v, v) for k, v in kw.items()}
    out = cli("jamming", TRIANGLE, "--friction-angle", "15", "--sweep", param, *args, "--json").stdout
    r = ics.jamming_sweep(TRIANGLE, param, friction_angle=15.0, **kw)
    assert_same_document(r.to_json(), out)
    assert r.sweep_parameter == param and r.counts.sweep_rows == len(r.sweep) == kw["steps"]
    rows = np.array([[s.parameter, s.theta_cw, s.theta_ccw] for s in r.sweep])
    assert (rows[:, 1] <= 0).all() and (rows[:, 2] >= 0).all()


FOURS = [
    (["--friction-angle", "10", "--pushers", "0.2,0.8", "--grid", "4"], dict(friction_angle=10.0, pushers=(0.2, 0.8), grid=4)),
    (["--friction-angle", "10", "--grid", "3", "--pose", "1,2,0.5", "--start-fraction", "0.5"], dict(friction_angle=10.0, grid=3, pose=(1, 2, 0.5), start_fraction=0.5)),
]


@pytest.mark.parametrize("args,kw", FOURS)
def test_four_robots_to_json_is_what_the_cli_prints(cli, args, kw):
    out = cli("jamming", "four-robots", TRIANGLE, *args, "--json").stdout
    r = ics.four_robots(TRIANGLE, **kw)
    assert_same_document(r.to_json(), out)
    assert r.command == "jamming four-robots" and r.plan is not None
    assert r.plan.robots_start.shape == (4, 2)
    assert r.counts.placements == len(r.search.placements) == kw["grid"] ** 2
    assert r.plan.final_pose.theta == pytest.approx(kw.get("pose", (0, 0, 0))[2])


def test_four_robots_golden_case():
    g = golden("four_robots.json")
    r = ics.four_robots(TRIANGLE, friction_angle=10.0, pushers=(0.2, 0.8), grid=4)
    assert r.check.jam_free
    assert r.check.max_friction_angle == pytest.approx(g["expect"]["check.max_friction_angle"], rel=1e-6)
    assert r.search.max_friction_angle == pytest.approx(g["expect"]["search.max_friction_angle"], rel=1e-6)


def test_no_jam_free_placement_raises_no_plan_error_with_the_report(cli):
    proc = cli("jamming", "four-robots", "triangle", "--friction-angle", "29", "--grid", "3", "--json", check=False)
    assert proc.returncode == 3
    with pytest.raises(ics.NoPlanError) as e:
        ics.four_robots("triangle", friction_angle=29.0, grid=3)
    assert str(e.value) == cli_error(proc)
    report = e.value.report
    assert isinstance(report, ics.FourRobotReport) and report.plan is None
    assert_same_document(report.to_json(), proc.stdout)


def python_message(cli_message):
    """The CLI's message with its flags spelled as keyword arguments."""
    flags, rest = cli_message.split(": ", 1)
    names = {"--sweep/--from/--to/--steps": "parameter/from_/to/steps", "--from/--to": "from_/to"}
    # Flags named inside the message are keyword arguments too.
    rest = re.sub(r"--([a-z][a-z-]*)", lambda m: "from_" if m[1] == "from" else m[1].replace("-", "_"), rest)
    return f"{names.get(flags, flags[2:].replace('-', '_'))}: {rest}"


@pytest.mark.parametrize(
    "args,call",
    [
        (["--friction-angle", "90"], lambda: ics.jamming("triangle", friction_angle=90.0)),
        (["--friction-angle", "10", "--edges", "0,1,7"], lambda: ics.jamming("triangle", friction_angle=10.0, edges=(0, 1, 7))),
        (["--friction-angle", "10", "--edges", "0,1,1"], lambda: ics.jamming("triangle", friction_angle=10.0, edges=(0, 1, 1))),
        (["--friction-angle", "10", "--robot-radius", "-1"], lambda: ics.jamming("triangle", friction_angle=10.0, robot_radius=-1.0)),
        (["--friction-angle", "10", "--force-ratio", "0"], lambda: ics.jamming("triangle", friction_angle=10.0, force_ratio=0.0)),
        (["--friction-angle", "10", "--direction", "270"], lambda: ics.jamming("triangle", friction_angle=10.0, direction=270.0)),
        (["--friction-angle", "10", "--polygon-sides", "16"], lambda: ics.jamming("triangle", friction_angle=10.0, polygon_sides=16)),
        (["--friction-angle", "10", "--force-ratio", "1", "--polygon-sides", "2"], lambda: ics.jamming("triangle", friction_angle=10.0, force_ratio=1.0, polygon_sides=2)),
        (["--friction-angle", "10", "--sweep", "radius", "--steps", "1"], lambda: ics.jamming_sweep("triangle", "radius", friction_angle=10.0, steps=1)),
        (["--friction-angle", "10", "--sweep", "radius", "--from=-1"], lambda: ics.jamming_sweep("triangle", "radius", friction_angle=10.0, from_=-1.0)),
    ],
)
def test_bad_input_has_the_cli_message(cli, args, call):
    proc = cli("jamming", "triangle", *args, "--json", check=False)
    assert proc.returncode == 2
    with pytest.raises(ValueError) as e:
        call()
    assert str(e.value) == python_message(cli_error(proc))


@pytest.mark.parametrize(
    "args,call",
    [
        (["--pushers", "0.7,0.8"], lambda: ics.four_robots("triangle", friction_angle=10.0, pushers=(0.7, 0.8))),
        (["--grid", "0"], lambda: ics.four_robots("triangle", friction_angle=10.0, grid=0)),
        (["--start-fraction", "1.5"], lambda: ics.four_robots("triangle", friction_angle=10.0, start_fraction=1.5)),
    ],
)
def test_four_robots_bad_input(cli, args, call):
    proc = cli("jamming", "four-robots", "triangle", "--friction-angle", "10", *args, "--json", check=False)
    assert proc.returncode == 2
    with pytest.raises(ValueError) as e:
        call()
    assert str(e.value) == python_message(cli_error(proc))


def test_unknown_sweep_parameter():
    with pytest.raises(ValueError, match="unknown sweep 'angle'"):
        ics.jamming_sweep("triangle", "angle", friction_angle=10.0)


def test_sweep_progress_counts_rows_and_an_exception_stops_it():
    calls = []
    r = ics.jamming_sweep(TRIANGLE, "radius", friction_angle=15.0, steps=50, progress=lambda d, t: calls.append((d, t)))
    assert calls and calls[-1] == (50, 50) and len(r.sweep) == 50
    assert all(d1 <= d2 for (d1, _), (d2, _) in zip(calls, calls[1:]))

    class Stop(Exception):
        pass

    def stop(done, total):
        raise Stop(f"{done}/{total}")

    with pytest.raises(Stop):
        ics.jamming_sweep(TRIANGLE, "force-ratio", friction_angle=15.0, steps=2000, progress=stop)


def test_keyword_defaults_are_the_cli_defaults(cli):
    # steps=200 (sweep), grid=8, start_fraction=1, pose=(0, 0, 0) (four robots), edges=(0, 1, 2).
    out = cli("jamming", TRIANGLE, "--friction-angle", "15", "--sweep", "direction", "--json").stdout
    assert_same_document(ics.jamming_sweep(TRIANGLE, "direction", friction_angle=15.0).to_json(), out)
    out = cli("jamming", "four-robots", TRIANGLE, "--friction-angle", "10", "--json").stdout
    assert_same_document(ics.four_robots(TRIANGLE, friction_angle=10.0).to_json(), out)


def test_four_robots_progress_and_ctrl_c():
    import _thread
    import threading
    import time

    calls = []
    ics.four_robots(TRIANGLE, friction_angle=10.0, grid=20, progress=lambda d, t: calls.append((d, t)))
    assert calls and all(t == 400 and 0 <= d <= t for d, t in calls)
    assert calls[-1] == (400, 400)
    # 3,600 placements (about 4 s): interrupted after 0.5 s.
    threading.Timer(0.5, _thread.interrupt_main).start()
    t = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        ics.four_robots(TRIANGLE, friction_angle=10.0, grid=60, progress=lambda d, t: None)
    assert time.perf_counter() - t < 3
