"""fixtures(): a stream equal to `ics fixture`; count_fixtures(); bounded memory."""

import io
import json
import pathlib
import resource
import time

import numpy as np
import pytest

import inescapable as ics
from conftest import assert_same_document, cli_error, without_seconds_line

SMALL = dict(grid=2, heights=3)
SMALL_ARGS = ["--grid", "2", "--heights", "3"]
# About 13 s of enumeration on two cores (124,308 fixtures).
LONG_PART = "decahedron"
LONG = dict(grid=3, heights=4)
LONG_ARGS = ["--grid", "3", "--heights", "4"]


@pytest.fixture(scope="module")
def small_cli(cli_json):
    return cli_json("fixture", "tetrahedron", *SMALL_ARGS, "--quiet")


def test_stream_equals_the_cli(small_cli):
    stream = ics.fixtures("tetrahedron", **SMALL)
    got = list(stream)
    want = small_cli["fixtures"]
    assert len(got) == len(want) == small_cli["counts"]["fixtures"] > 0
    assert stream.counts.to_dict() == small_cli["counts"]
    assert stream.seconds > 0 and stream.yielded == len(got)
    for f, d in zip(got, want):
        assert list(f.faces) == d["faces"]
        assert [dict(plate=l.plate, cell=list(l.cell), height=l.height) for l in f.locators] == d["locators"]
        assert f.plate_separation == pytest.approx(d["plate_separation"], rel=1e-10)
        assert f.immobility_margin == pytest.approx(d["immobility_margin"], rel=1e-9, abs=1e-12)
        np.testing.assert_allclose(f.contacts, np.array(d["contacts"]), rtol=1e-9, atol=1e-10)
        np.testing.assert_allclose(f.equilibrium_weights, d["equilibrium_weights"], rtol=1e-9, atol=1e-10)
        np.testing.assert_allclose(f.pose.rotation, np.array(d["pose"]["rotation"]), atol=1e-10)
        assert f.stable == d["stable"]
    assert stream.fixture.grid == 2 and stream.fixture.type == "both"
    assert json.loads(stream.part.to_json()) == small_cli["part"]


def test_count_fixtures_equals_count_only(cli, cli_json):
    doc = cli_json("fixture", "tetrahedron", *SMALL_ARGS, "--type", "II", "--count-only", "--quiet")
    r = ics.count_fixtures("tetrahedron", type="II", **SMALL)
    assert r.counts.to_dict() == doc["counts"]
    assert r.listed == "none" and "fixtures" not in r.keys() and r.command == "fixture"
    out = cli("fixture", "tetrahedron", *SMALL_ARGS, "--type", "II", "--count-only", "--json", "--quiet").stdout
    assert_same_document(r.to_json(), out)


@pytest.mark.parametrize(
    "kw,flags",
    [
        ({}, []),
        ({"pruning": "none"}, ["--pruning", "none"]),
        ({"reductions": False, "table_counts": True}, ["--no-reductions", "--table-counts"]),
    ],
)
def test_count_fixtures_options_equal_the_cli(cli, kw, flags):
    out = cli("fixture", "tetrahedron", *SMALL_ARGS, *flags, "--count-only", "--json", "--quiet").stdout
    assert_same_document(ics.count_fixtures("tetrahedron", **SMALL, **kw).to_json(), out)


def test_fixture_lines_equal_the_cli_jsonl(cli, tmp_path):
    path = tmp_path / "f.jsonl"
    cli("fixture", "tetrahedron", *SMALL_ARGS, "--jsonl", path, "--quiet")
    want = path.read_text().splitlines()
    stream = ics.fixtures("tetrahedron", **SMALL)
    got = [f.to_json() for f in stream]
    assert len(got) == len(want) > 0
    assert got == want
    assert json.loads(stream.search.to_json()) == {
        "reductions": True, "shard": {"index": 0, "count": 1}, "complete": True, "stopped": None,
        "units_done": stream.search.units_total, "units_total": stream.search.units_total,
        "estimated_candidates": stream.search.estimated_candidates,
    }
    # A fixture's attributes are its JSON keys (docs/json.md, "Each fixture").
    f = next(iter(ics.fixtures("tetrahedron", **SMALL)))
    assert sorted(f.keys()) == sorted(json.loads(want[0]).keys())
    assert f.type in ("I", "II") and f.plate_gap > 0 and f.residual >= 0


def test_collect_equals_the_cli_document(cli):
    out = cli("fixture", "tetrahedron", *SMALL_ARGS, "--json", "--quiet").stdout
    r = ics.fixtures("tetrahedron", **SMALL).collect()
    assert r.command == "fixture" and r.listed == "all"
    assert len(r.fixtures) == r.counts.fixtures > 0
    assert_same_document(r.to_json(), out)


def test_write_json_streams_the_cli_document(cli):
    out = cli("fixture", "tetrahedron", *SMALL_ARGS, "--type", "I", "--json", "--quiet").stdout
    buf = io.StringIO()
    stream = ics.fixtures("tetrahedron", type="I", **SMALL)
    n = stream.write_json(buf)
    assert n == stream.counts.fixtures > 0
    assert_same_document(buf.getvalue(), out)
    # Consumed: neither can run again.
    with pytest.raises(RuntimeError, match="fresh stream"):
        stream.write_json(io.StringIO())
    s2 = ics.fixtures("tetrahedron", **SMALL)
    next(s2)
    with pytest.raises(RuntimeError, match="1 fixtures were already taken"):
        s2.collect()


def test_write_json_passes_on_the_file_error():
    class Full(io.StringIO):
        def write(self, s):
            raise OSError(28, "No space left on device")

    stream = ics.fixtures("tetrahedron", **SMALL)
    with pytest.raises(OSError, match="No space left"):
        stream.write_json(Full())
    assert next(stream, None) is None


def test_write_json_holds_no_fixture_in_memory():
    # Streamed straight into the file: the first bytes are written (the
    # head flushed) while the worker still has work ahead of it.
    seen = []

    class Probe(io.StringIO):
        def write(self, s):
            seen.append((len(s), stream.work))
            if len(seen) == 2:
                raise KeyboardInterrupt  # stop after the first block of fixtures
            return super().write(s)

    stream = ics.fixtures(LONG_PART, **LONG, buffer=4)
    with pytest.raises(KeyboardInterrupt):
        stream.write_json(Probe())
    (n0, _), (n1, (done, total)) = seen
    assert n0 > 0 and n1 > 10_000
    assert done < total, "the whole enumeration ran before the document was written"


def test_stream_does_not_hold_all_results():
    # This enumeration takes about 13 s on two cores and finds 124,308
    # fixtures; the first ones arrive after the first block of work and the
    # worker then waits for the consumer.
    rss0 = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    t = time.perf_counter()
    stream = ics.fixtures(LONG_PART, **LONG, buffer=4)
    first = [next(stream) for _ in range(5)]
    took = time.perf_counter() - t
    assert len(first) == 5 and all(f.immobility_margin > 0 for f in first)
    assert took < 10, f"first fixtures took {took:.1f} s"
    time.sleep(0.3)
    done1, total = stream.work
    time.sleep(1.0)
    done2, _ = stream.work
    assert 0 < done1 <= total // 4, (done1, total)
    assert done2 == done1, "the enumeration ran ahead of the consumer"
    t = time.perf_counter()
    stream.close()
    assert time.perf_counter() - t < 5, "closing did not stop the worker promptly"
    assert next(stream, None) is None and stream.counts is None
    grown_mb = (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - rss0) / 1024
    assert grown_mb < 200, f"memory grew by {grown_mb:.0f} MB"


def test_dropping_a_stream_stops_it():
    stream = ics.fixtures(LONG_PART, **LONG, buffer=2)
    next(stream)
    del stream  # the worker sees the cancellation flag and ends
    with ics.fixtures("tetrahedron", **SMALL) as s:
        assert next(s).immobility_margin > 0


def test_bad_fixture_input(cli):
    proc = cli("fixture", "tetrahedron", "--grid", "1", "--json", check=False)
    with pytest.raises(ValueError) as e:
        ics.fixtures("tetrahedron", grid=1)
    assert str(e.value) == cli_error(proc)
    with pytest.raises(ValueError, match="unknown fixture type"):
        ics.count_fixtures("tetrahedron", type="III")
    with pytest.raises(ValueError, match="expected a polyhedron"):
        ics.fixtures("triangle")


def test_ctrl_c_stops_count_fixtures():
    import _thread
    import threading

    # Interrupted after 1 s of about 13.
    threading.Timer(1.0, _thread.interrupt_main).start()
    t = time.perf_counter()
    calls = []
    with pytest.raises(KeyboardInterrupt):
        ics.count_fixtures(LONG_PART, **LONG, progress=lambda d, n: calls.append((d, n)))
    assert time.perf_counter() - t < 6, "the interrupt did not stop the enumeration promptly"
    assert calls and all(n > 0 and d <= n for d, n in calls)


def test_time_limit_stops_the_run_like_the_cli(cli):
    out = cli("fixture", LONG_PART, *LONG_ARGS, "--time-limit", "0.5", "--count-only", "--json", "--quiet").stdout
    t = time.perf_counter()
    r = ics.count_fixtures(LONG_PART, **LONG, time_limit=0.5)
    assert time.perf_counter() - t < 5
    want = json.loads(out)
    assert r.search.stopped == want["search"]["stopped"] == "time_limit"
    assert r.search.complete is False and r.search.units_done < r.search.units_total
    assert r.keys() == [k for k in want if k not in ("schema_version", "command")]
    s = ics.fixtures(LONG_PART, **LONG, time_limit=0.3)
    n = sum(1 for _ in s)
    assert n == s.counts.fixtures and s.search.stopped == "time_limit"
    proc = cli("fixture", "tetrahedron", "--time-limit=-1", check=False)
    assert proc.returncode == 2
    with pytest.raises(ValueError) as e:
        ics.count_fixtures("tetrahedron", time_limit=-1.0)
    assert str(e.value) == cli_error(proc).replace("--time-limit", "time_limit")
