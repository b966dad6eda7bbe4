"""The Python layer costs under 5 % over the Rust call for `grasps` on the
10-face part at K = 7 (issue 13); bench/bench_grasps.py has the details."""

import importlib.util
import pathlib

import inescapable as ics

BENCH = pathlib.Path(__file__).resolve().parents[1] / "bench" / "bench_grasps.py"


def load_bench():
    spec = importlib.util.spec_from_file_location("bench_grasps", BENCH)
    mod = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(mod)
    return mod


def test_python_overhead_for_grasps_is_under_five_percent():
    bench = load_bench()
    pairs, n = bench.measure(ics.Part.builtin("decahedron"), 7, 60)
    over, _ = bench.summary(pairs)
    assert n > 1000
    assert over["CPU, median pair ratio"] < 0.05, over
