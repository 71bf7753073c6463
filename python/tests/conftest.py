"""Shared fixtures: the `lvmdo` command line the package is compared with.

The tests run on the installed package (not on this source tree): `.ci/run`
installs the wheel in a fresh virtual environment and runs pytest from here.
The command line is `$LVMDO_BIN`, or the repository's `target/debug/lvmdo`
or `target/release/lvmdo` (built by `cargo test` or `cargo build`); without
one the comparison tests fail, saying so, rather than skip.
"""

import json
import math
import os
import subprocess
from pathlib import Path

import pytest

REPO = Path(__file__).resolve().parents[2]


def _cli_path() -> Path:
    env = os.environ.get("LVMDO_BIN")
    if env:
        return Path(env)
    for profile in ("debug", "release"):
        p = REPO / "target" / profile / "lvmdo"
        if p.exists():
            return p
    pytest.fail("no lvmdo command line: set LVMDO_BIN or run `cargo build` in the repository", pytrace=False)


@pytest.fixture(scope="session")
def cli():
    """Run `lvmdo ARGS... --json` and return the parsed output."""
    path = _cli_path()

    def run(*args: str):
        out = subprocess.run([str(path), *args], check=True, capture_output=True, text=True).stdout
        return json.loads(out)

    return run


@pytest.fixture(scope="session")
def repo() -> Path:
    return REPO


def normalised(value):
    """A JSON-like value with NaN as None (the command line's JSON writes
    NaN as null; Python gets the float)."""
    if isinstance(value, float) and math.isnan(value):
        return None
    if isinstance(value, dict):
        return {k: normalised(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [normalised(v) for v in value]
    return value
