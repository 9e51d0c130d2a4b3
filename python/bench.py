"""The Python package's goals, measured in one run: each figure, its goal and the ratio.

    python python/bench.py            # after `pip install ./python`; needs the release CLI
                                      # (cargo build --release), or FLEXLINK_BIN

1. `Model.accelerations` on a batch of 10^5 `beam_particle` states: at least 20 million
   states per second.
2. One single-state `accelerations` call, argument conversion included: at most 2 us.
3. `Model.simulate` of the default slew within 1.2x of the CLI's integration time (the
   `wall_time_s` of `flexlink simulate --json`), the two run in turn.

Each figure is the median of several repetitions (the fastest is printed too): the host is
shared and noisy. Exits 1 when a goal is missed.
"""

from __future__ import annotations

import json
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np

# This file sits next to the package's source directory (`python/flexlink`, without the built
# extension): import the installed package, not that directory.
_HERE = pathlib.Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if pathlib.Path(p or ".").resolve() != _HERE]

import flexlink  # noqa: E402

ROOT = pathlib.Path(__file__).resolve().parents[1]
PARAMS = dict(rho_a=0.5, ei=20.0, l=1.0, m=0.1, g=9.81)


def states(count, seed=3):
    rng = np.random.default_rng(seed)
    q = rng.uniform(-0.2, 0.2, (count, 4))
    q[:, 2] = rng.uniform(0.1, 0.9, count)
    qd = rng.uniform(-1.0, 1.0, (count, 4))
    u = rng.uniform(-1.0, 1.0, (count, 2))
    return q, qd, u


def batch_rate(model, count=100_000, repeats=21):
    q, qd, u = states(count)
    p = np.array(list(PARAMS.values()))
    model.accelerations(p, q, qd, u)
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        model.accelerations(p, q, qd, u)
        times.append(time.perf_counter() - start)
    return count / statistics.median(times), count / min(times)


def single_call(model, calls=20_000, repeats=15):
    q, qd, u = states(1)
    p = np.array(list(PARAMS.values()))
    q, qd, u = q[0].copy(), qd[0].copy(), u[0].copy()
    f = model.accelerations
    for _ in range(1000):
        f(p, q, qd, u)
    times = []
    for _ in range(repeats):
        start = time.perf_counter()
        for _ in range(calls):
            f(p, q, qd, u)
        times.append((time.perf_counter() - start) / calls)
    return statistics.median(times), min(times)


def cli_binary():
    given = os.environ.get("FLEXLINK_BIN")
    if given:
        return given
    built = ROOT / "target" / "release" / "flexlink"
    if not built.exists():
        subprocess.run(["cargo", "build", "--release", "--bin", "flexlink"], cwd=ROOT, check=True)
    return str(built)


def simulate_ratio(model, repeats=7):
    binary = cli_binary()
    scenario = ROOT / "scenarios" / "default.toml"
    ours, theirs = [], []
    with tempfile.TemporaryDirectory() as out:
        for _ in range(repeats):
            done = subprocess.run(
                [binary, "simulate", str(scenario), "--out", out, "--json"], capture_output=True, text=True, check=True
            )
            theirs.append(json.loads(done.stdout)["wall_time_s"])
            start = time.perf_counter()
            model.simulate(scenario)
            ours.append(time.perf_counter() - start)
    return statistics.median(ours), statistics.median(theirs)


def main():
    model = flexlink.load(ROOT / "model" / "beam_particle.flex")
    print(f"model {model.name}, evaluator {model.evaluator}, {os.cpu_count()} cores")
    missed = []

    median, best = batch_rate(model)
    ratio = median / 20e6
    print(
        f"accelerations, batch of 10^5 states: {median / 1e6:.1f} million states/s "
        f"(fastest {best / 1e6:.1f}); goal at least 20: ratio {ratio:.2f}"
    )
    if ratio < 1:
        missed.append("batch")

    median, best = single_call(model)
    ratio = median / 2e-6
    print(
        f"accelerations, one state: {median * 1e6:.2f} us a call (fastest {best * 1e6:.2f}); "
        f"goal at most 2 us: ratio {ratio:.2f}"
    )
    if ratio > 1:
        missed.append("single")

    ours, theirs = simulate_ratio(model)
    ratio = ours / theirs
    print(
        f"simulate, default slew: {ours * 1e3:.1f} ms from Python, {theirs * 1e3:.1f} ms the CLI's "
        f"integration; goal at most 1.2x: ratio {ratio:.2f}"
    )
    if ratio > 1.2:
        missed.append("simulate")

    interpreted = flexlink.load(ROOT / "model" / "beam_particle.flex", evaluator="interpreter")
    median, _ = batch_rate(interpreted, repeats=5)
    print(f"(interpreter, for comparison: {median / 1e6:.2f} million states/s on the same batch)")

    if missed:
        print("missed: " + ", ".join(missed))
        sys.exit(1)


if __name__ == "__main__":
    main()
