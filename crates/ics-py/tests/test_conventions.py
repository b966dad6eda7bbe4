"""Conventions: GIL released, Ctrl-C, progress errors, library defaults,
stubs, the quick-start example."""

import _thread
import ast
import pathlib
import subprocess
import sys
import threading
import time

import pytest

import inescapable as ics
from conftest import ROOT

# A long enumeration (about a minute on two cores): the decahedron on a fine grid.
LONG = dict(grid=12, heights=24, pitch=0.25, height_step=0.25, pin_radius=0.05, count_only=True)


def test_ctrl_c_interrupts_and_the_gil_is_released():
    ticks = []
    stop = threading.Event()

    def other_thread():
        while not stop.is_set():
            ticks.append(time.perf_counter())
            time.sleep(0.01)

    t = threading.Thread(target=other_thread)
    t.start()
    threading.Timer(1.0, _thread.interrupt_main).start()
    start = time.perf_counter()
    with pytest.raises(KeyboardInterrupt):
        ics.grasps("decahedron", **LONG)
    took = time.perf_counter() - start
    stop.set()
    t.join()
    assert took < 20, f"the interrupt took {took:.1f} s to stop the call"
    during = [x for x in ticks if start + 0.2 < x < start + 0.9]
    assert len(during) > 20, "another Python thread did not run while Rust worked"
    # The module still works afterwards.
    assert ics.grasps("tetrahedron", grid=3, heights=3).counts.grasps >= 0


def test_an_exception_in_progress_propagates_and_stops_the_call():
    class Stop(Exception):
        pass

    def progress(done, total):
        raise Stop(f"{done}/{total}")

    start = time.perf_counter()
    with pytest.raises(Stop):
        ics.grasps("decahedron", progress=progress, **LONG)
    assert time.perf_counter() - start < 20


def test_progress_rate_is_limited():
    calls = []
    start = time.perf_counter()
    ics.grasps("decahedron", grid=7, progress=lambda d, t: calls.append(time.perf_counter()))
    took = time.perf_counter() - start
    assert 1 <= len(calls) <= took / 0.1 + 2


def stub_defaults(path, func):
    tree = ast.parse(path.read_text())
    for node in tree.body:
        if isinstance(node, ast.FunctionDef) and node.name == func:
            a = node.args
            return {
                k.arg: ast.literal_eval(d)
                for k, d in zip(a.kwonlyargs, a.kw_defaults)
                if d is not None and not (isinstance(d, ast.Constant) and d.value is None)
            }
    raise AssertionError(f"{func} not in {path}")


PKG = pathlib.Path(ics.__file__).parent


def test_defaults_are_the_library_defaults_and_the_stubs_say_so():
    gripper = ics.DEFAULTS["gripper"]
    assert ics.grasps("tetrahedron").gripper.to_dict() == gripper
    for f in ("grasps", "capture_graph", "plan"):
        d = stub_defaults(PKG / "__init__.pyi", f)
        assert {k: d[k] for k in gripper} == gripper, f
    manipulate = ics.DEFAULTS["manipulate"]
    assert manipulate == {"planner": "icsu", "ics": "exact", "margin": 0.1, "cages": True}
    for f in ("capture_graph", "plan"):
        d = stub_defaults(PKG / "__init__.pyi", f)
        assert {k: d[k] for k in manipulate} == manipulate, f
    d = stub_defaults(PKG / "__init__.pyi", "grasps")
    assert d["pruning"] == ics.DEFAULTS["pruning"]
    fixture = ics.DEFAULTS["fixture"]
    for f in ("fixtures", "count_fixtures"):
        d = stub_defaults(PKG / "__init__.pyi", f)
        assert {k: d[k] for k in fixture} == fixture, f
    s = ics.fixtures("tetrahedron", grid=2, heights=1)
    assert {k: v for k, v in s.fixture.to_dict().items() if k != "type"} == {**fixture, "grid": 2, "heights": 1}
    s.close()
    for f in ("jamming_sweep", "four_robots"):
        d = stub_defaults(PKG / "__init__.pyi", f)
        assert {k: d[k] for k in ics.DEFAULTS[f]} == ics.DEFAULTS[f], f
    d = stub_defaults(PKG / "robots.pyi", "plan")
    assert {k: d[k] for k in ics.DEFAULTS["robots_plan"]} == ics.DEFAULTS["robots_plan"]
    d = stub_defaults(PKG / "robots.pyi", "navigate")
    assert {k: d[k] for k in ics.DEFAULTS["robots_navigate"]} == ics.DEFAULTS["robots_navigate"]


def stubbed_names(path):
    names = set()
    for n in ast.parse(path.read_text()).body:
        if hasattr(n, "name"):
            names.add(n.name)
        for a in getattr(n, "names", []):
            names.add(a.asname or a.name)
    return names


def test_package_ships_stubs_and_marker():
    assert (PKG / "py.typed").exists()
    assert (PKG / "__init__.pyi").exists() and (PKG / "robots.pyi").exists()
    stubbed = stubbed_names(PKG / "__init__.pyi")
    for name in ics.__all__:
        if not name.startswith("__") and name != "robots":
            assert name in stubbed or name in ("DEFAULTS", "SCHEMA_VERSION"), name
    stubbed = stubbed_names(PKG / "robots.pyi")
    for name in ics.robots.__all__:
        assert name in stubbed, name


def test_stubs_list_the_real_keyword_arguments():
    """Every stubbed function's parameters are those of the native function."""
    import inspect

    for path, mod in ((PKG / "__init__.pyi", ics), (PKG / "robots.pyi", ics.robots)):
        for node in ast.parse(path.read_text()).body:
            if isinstance(node, ast.FunctionDef):
                a = node.args
                stub = [x.arg for x in a.posonlyargs + a.args + a.kwonlyargs]
                real = list(inspect.signature(getattr(mod, node.name)).parameters)
                assert stub == real, (node.name, stub, real)


def test_typed_results_print_what_their_command_prints():
    # Each typed result class names its command; to_json() starts with it.
    r = ics.robots.grasp("triangle", robot_radius=31)
    head = r.to_json().splitlines()[:3]
    assert head == ["{", f'  "schema_version": {ics.SCHEMA_VERSION},', '  "command": "robots grasp",']
    assert r.schema_version == ics.SCHEMA_VERSION


def test_quickstart_runs():
    p = subprocess.run([sys.executable, str(ROOT / "examples" / "quickstart.py")], capture_output=True, text=True)
    assert p.returncode == 0, p.stderr
    assert "grasps; best margin" in p.stdout and "box:" in p.stdout
