"""Benchmark: `CoupledAnalysis.evaluate_batch` of N designs against the
Rust driver's own evaluation of the same designs
(`cargo run --release --example batch_evaluation`, the optimizer's
`evaluate_batch` on rayon), both on every core of this machine.

Run from the repository root, with the package installed in release mode
(`pip install ./python`):

    python python/benches/evaluate_batch.py [N] [ROUNDS]

N designs (default 1000) are a stratified random sample of the article's
design box (seed 20245); each side is timed ROUNDS times (default 3),
interleaved, and the medians are compared. The script also checks that the
two sides' results are equal bit for bit. A benchmark, not a test: its
figures depend on the machine and its load.
"""

import json
import os
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

import numpy as np

import lvmdo

REPO = Path(__file__).resolve().parents[2]


def designs(analysis: "lvmdo.CoupledAnalysis", n: int) -> np.ndarray:
    lower, upper = np.array(analysis.bounds).T
    rng = np.random.default_rng(20245)
    strata = (np.argsort(rng.random((n, lower.size)), axis=0) + rng.random((n, lower.size))) / n
    return lower + strata * (upper - lower)


def main() -> None:
    n = int(sys.argv[1]) if len(sys.argv) > 1 else 1000
    rounds = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    analysis = lvmdo.CoupledAnalysis.minotaur_i()
    x = designs(analysis, n)
    subprocess.run(
        ["cargo", "build", "--release", "--quiet", "--example", "batch_evaluation"], cwd=REPO, check=True
    )
    rust = REPO / "target" / "release" / "examples" / "batch_evaluation"
    with tempfile.TemporaryDirectory() as tmp:
        path = Path(tmp) / "designs.csv"
        out = Path(tmp) / "rust.csv"
        with open(path, "w") as f:
            f.write(",".join(analysis.variables) + "\n")
            for row in x:
                f.write(",".join(repr(float(v)) for v in row) + "\n")
        # The CSV round-trips every double exactly (repr), so both sides
        # evaluate the same designs.
        x = np.loadtxt(path, delimiter=",", skiprows=1, ndmin=2)
        py_s, rust_s = [], []
        for _ in range(rounds):
            started = time.perf_counter()
            y = analysis.evaluate_batch(x)
            py_s.append(time.perf_counter() - started)
            r = subprocess.run([str(rust), str(path), analysis.vehicle, str(out)], check=True, capture_output=True, text=True)
            rust_s.append(json.loads(r.stdout)["wall_s"])
        theirs = np.loadtxt(out, delimiter=",", ndmin=2)
    same = np.array_equal(y, theirs, equal_nan=True)
    py, rs = statistics.median(py_s), statistics.median(rust_s)
    print(
        json.dumps(
            {
                "designs": n,
                "cores": os.cpu_count(),
                "python_evaluate_batch_s": py_s,
                "rust_evaluate_batch_s": rust_s,
                "median_python_s": py,
                "median_rust_s": rs,
                "python_over_rust": py / rs,
                "bit_identical": bool(same),
            },
            indent=2,
        )
    )
    if not same:
        sys.exit("the Python and Rust evaluations differ")


if __name__ == "__main__":
    main()
