"""Shared helpers: the `ics` binary built from the same workspace."""

import json
import os
import re
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[3]


def ics_binary() -> pathlib.Path:
    env = os.environ.get("ICS_BIN")
    if env:
        return pathlib.Path(env)
    target = pathlib.Path(os.environ.get("CARGO_TARGET_DIR", ROOT / "target"))
    return target / "release" / "ics"


@pytest.fixture(scope="session")
def cli():
    """Run the CLI: ics(*args) -> CompletedProcess (text)."""
    exe = ics_binary()
    if not exe.exists():
        pytest.fail(f"{exe} not found: build it with `cargo build --release -p ics-cli` (or set ICS_BIN)")

    def run(*args, check=True):
        p = subprocess.run([str(exe), *map(str, args)], capture_output=True, text=True)
        if check and p.returncode != 0:
            raise AssertionError(f"ics {' '.join(map(str, args))} failed ({p.returncode}): {p.stderr}")
        return p

    return run


@pytest.fixture(scope="session")
def cli_json(cli):
    """Run the CLI with --json and parse its output."""

    def run(*args):
        return json.loads(cli(*args, "--json").stdout)

    return run


def drop_seconds(doc):
    """The document without its non-reproducible `seconds` keys."""
    if isinstance(doc, dict):
        return {k: drop_seconds(v) for k, v in doc.items() if not k.endswith("seconds")}
    if isinstance(doc, list):
        return [drop_seconds(v) for v in doc]
    return doc


def cli_error(proc) -> str:
    """The message the CLI printed as `error: {message}`."""
    lines = [l for l in proc.stderr.splitlines() if l.startswith("error: ")]
    assert lines, f"no error line in: {proc.stderr!r}"
    return lines[0][len("error: "):]


def assert_close(a, b, rel=1e-9, path="$"):
    """Equal documents, floats to `rel` (for parts rebuilt from arrays,
    whose normals may differ in the last bit)."""
    if isinstance(a, dict):
        assert isinstance(b, dict) and a.keys() == b.keys(), f"{path}: keys differ"
        for k in a:
            assert_close(a[k], b[k], rel, f"{path}.{k}")
    elif isinstance(a, list):
        assert isinstance(b, list) and len(a) == len(b), f"{path}: lengths differ"
        for i, (x, y) in enumerate(zip(a, b)):
            assert_close(x, y, rel, f"{path}[{i}]")
    elif isinstance(a, float) or isinstance(b, float):
        assert abs(a - b) <= rel * max(1.0, abs(a), abs(b)), f"{path}: {a} != {b}"
    else:
        assert a == b, f"{path}: {a!r} != {b!r}"


def without_seconds_line(text):
    """A pretty document without its top-level `seconds` line (wall time)."""
    return re.sub(r'\n  "seconds": [^\n]*\n', "\n", text)


def assert_same_document(mine, out):
    """`to_json()` is byte for byte what the CLI printed, but for `seconds`."""
    assert mine.endswith("}\n") and out.endswith("}\n")
    assert without_seconds_line(mine) == without_seconds_line(out)
    assert drop_seconds(json.loads(mine)) == drop_seconds(json.loads(out))
