"""Cost of the Python layer for `grasps` (issue 13: under 5 %).

Times, in one process and interleaved, the bare Rust enumeration
(`inescapable._inescapable._time_grasps_rust`: `ics_gripper::for_each_grasp`
collecting the grasps, GIL released) and the Python call `inescapable.grasps`
(the same enumeration on a worker thread, plus a `Grasp` object per grasp and
the report), on the 10-face part at K = 7 with the default gripper.

    python crates/ics-py/bench/bench_grasps.py [--repeat N] [--part NAME] [--grid K] [--cli PATH]

With `--cli PATH` (the `ics` binary) it also compares, end to end and
interleaved, `ics grasp PART --grid K --json` (a process: start-up, the
enumeration, the JSON on a pipe) with `grasps(...).to_json()` in this process.
"""

import argparse
import resource
import statistics
import subprocess
import sys
import time

import inescapable as ics
from inescapable import _inescapable as native


def timed(f):
    w, c = time.perf_counter(), time.process_time()
    r = f()
    return r, time.perf_counter() - w, time.process_time() - c


def measure(part, grid, repeat, objects=False):
    """Interleaved (Rust, Python) pairs of wall and CPU seconds; with
    `objects`, the Python side also makes every `Grasp` object."""
    heights = ics.DEFAULTS["gripper"]["heights"]

    def rust():
        return native._time_grasps_rust(part, grid=grid, heights=heights)

    def python():
        return len(ics.grasps(part, grid=grid))

    def python_objects():
        return len(ics.grasps(part, grid=grid).grasps)

    f = python_objects if objects else python
    for _ in range(3):  # warm up
        rust(), f()
    pairs, n = [], 0
    for _ in range(repeat):
        _, rw, rc = timed(rust)
        n, pw, pc = timed(f)
        pairs.append((rw, rc, pw, pc))
    return pairs, n


def summary(pairs):
    """Overheads (ratio − 1) by four estimators; the median of the
    per-pair ratios of CPU time is the least sensitive to other load."""
    rw, rc, pw, pc = (list(x) for x in zip(*pairs))
    med = statistics.median
    return {
        "wall, ratio of medians": med(pw) / med(rw) - 1,
        "wall, ratio of minima": min(pw) / min(rw) - 1,
        "CPU, ratio of medians": med(pc) / med(rc) - 1,
        "CPU, median pair ratio": med([p / r for p, r in zip(pc, rc)]) - 1,
    }, (med(rw), med(pw), med(rc), med(pc))


def measure_cli(cli, part_name, grid, repeat):
    """Interleaved wall seconds (CLI process, Python call with to_json())."""
    part = ics.Part.builtin(part_name)
    args = [cli, "grasp", part_name, "--grid", str(grid), "--json", "--quiet"]

    def run_cli():
        return subprocess.run(args, stdout=subprocess.PIPE, check=True).stdout

    def children_cpu():
        r = resource.getrusage(resource.RUSAGE_CHILDREN)
        return r.ru_utime + r.ru_stime

    def run_python():
        return ics.grasps(part, grid=grid).to_json()

    for _ in range(3):  # warm up (page cache, allocator)
        run_cli(), run_python()
    pairs = []
    for _ in range(repeat):
        c0 = children_cpu()
        _, cw, _ = timed(run_cli)
        cc = children_cpu() - c0
        _, pw, pc = timed(run_python)
        pairs.append((cw, pw, cc, pc))
    return pairs


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--repeat", type=int, default=200)
    ap.add_argument("--part", default="decahedron")
    ap.add_argument("--grid", type=int, default=7)
    ap.add_argument("--cli", help="the ics binary: also compare with `ics grasp ... --json` end to end")
    a = ap.parse_args(argv)
    part = ics.Part.builtin(a.part)
    result = None
    for objects in (False, True):
        pairs, n = measure(part, a.grid, a.repeat, objects)
        over, (rw, pw, rc, pc) = summary(pairs)
        what = "grasps(...) and every Grasp object" if objects else "grasps(...)"
        print(f"{a.part}, K = {a.grid}, {n} grasps, {a.repeat} interleaved repetitions: {what}")
        print(f"  median wall ms: Rust {1e3 * rw:.3f}, Python {1e3 * pw:.3f}")
        print(f"  median CPU ms:  Rust {1e3 * rc:.3f}, Python {1e3 * pc:.3f}")
        for k, v in over.items():
            print(f"  overhead ({k}): {100 * v:+.2f} %")
        result = result or over
    if a.cli:
        pairs = measure_cli(a.cli, a.part, a.grid, a.repeat)
        cw, pw, cc, pc = (list(x) for x in zip(*pairs))
        med = statistics.median
        print(f"{a.part}, K = {a.grid}, {a.repeat} interleaved repetitions: `ics grasp --json` vs grasps(...).to_json()")
        print(f"  median wall ms: CLI {1e3 * med(cw):.3f}, Python {1e3 * med(pw):.3f}")
        print(f"  median CPU ms:  CLI {1e3 * med(cc):.3f}, Python {1e3 * med(pc):.3f}")
        print(f"  Python / CLI, wall (median pair ratio): {med([p / c for c, p in zip(cw, pw)]):.3f}")
        print(f"  Python / CLI, CPU (median pair ratio): {med([p / c for c, p in zip(cc, pc)]):.3f}")
    return result


if __name__ == "__main__":
    over = main()
    sys.exit(0 if over["CPU, median pair ratio"] < 0.05 else 1)
