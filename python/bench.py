"""The Python package's goals, measured in one run: each figure, its goal and the ratio.

    python python/bench.py            # after `pip install ./python`; needs the release CLI
                                      # (cargo build --release), or FLEXLINK_BIN

1. `Model.accelerations` on a batch of 10^5 `beam_particle` states: at least 20 million
   states per second. Measured beside the bare fused kernel over the same arrays in the same
   process (`Model._kernel_batch`: no conversion checks, no finiteness checks), on one thread
   and on the machine's cores, the three run in turn round after round.
2. One single-state `accelerations` call, argument conversion included: at most 2 us.
3. `Model.simulate` of the default slew within 1.2x of the CLI's integration time (the
   `wall_time_s` of `flexlink simulate --json`), the two run in turn.

The host is shared and noisy: each figure is the fastest of many short runs (what the code
can do when it gets the cores), with the median beside it; the goals are judged on the
fastest. The load average is printed before and after. Exits 1 when a goal is missed.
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


def batch_rates(model, count=100_000, rounds=41):
    """Rates (states per second) of `accelerations` and of the bare kernel on one thread and on
    every core, each over the same batch, run in turn round after round: {name: (median,
    fastest)}."""
    q, qd, u = states(count)
    p = np.array(list(PARAMS.values()))
    cores = os.cpu_count() or 1
    runs = {
        "accelerations": lambda: model.accelerations(p, q, qd, u),
        "kernel, 1 thread": lambda: model._kernel_batch(p, q, qd, u, threads=1),
        f"kernel, {cores} threads": lambda: model._kernel_batch(p, q, qd, u, threads=cores),
    }
    reference = runs["accelerations"]()
    for name, run in runs.items():
        if not np.array_equal(run(), reference):
            raise AssertionError(f"{name} differs from accelerations")
    times = {name: [] for name in runs}
    for _ in range(rounds):
        for name, run in runs.items():
            start = time.perf_counter()
            run()
            times[name].append(time.perf_counter() - start)
    return {name: (count / statistics.median(t), count / min(t)) for name, t in times.items()}


def single_call(model, calls=2_000, repeats=101):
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


def simulate_times(model, repeats=21):
    """Fastest of `repeats` rounds, each a CLI run then three from Python: the whole
    `Model.simulate` call, the integration time its summary reports, and the CLI's
    integration time."""
    binary = cli_binary()
    scenario = ROOT / "scenarios" / "default.toml"
    ours, inside, theirs = [], [], []
    with tempfile.TemporaryDirectory() as out:
        for _ in range(repeats):
            done = subprocess.run(
                [binary, "simulate", str(scenario), "--out", out, "--json"], capture_output=True, text=True, check=True
            )
            theirs.append(json.loads(done.stdout)["wall_time_s"])
            # Three in a row: the first after a process has started and exited runs on cold
            # caches, which the CLI's own timing (from inside the process) does not see.
            for _ in range(3):
                start = time.perf_counter()
                sim = model.simulate(scenario)
                ours.append(time.perf_counter() - start)
                inside.append(sim.summary["wall_time_s"])
    return min(ours), min(inside), min(theirs)


def load():
    one, five, _ = os.getloadavg()
    return f"load average {one:.2f} (5 min {five:.2f})"


def main():
    model = flexlink.load(ROOT / "model" / "beam_particle.flex")
    print(f"model {model.name}, evaluator {model.evaluator}, {os.cpu_count()} cores, {load()}")
    missed = []

    rates = batch_rates(model)
    median, best = rates["accelerations"]
    ratio = best / 20e6
    print(
        f"accelerations, batch of 10^5 states: {best / 1e6:.1f} million states/s fastest "
        f"(median {median / 1e6:.1f}); goal at least 20: ratio {ratio:.2f}"
    )
    for name, (m, b) in rates.items():
        if name != "accelerations":
            print(
                f"  bare {name}: {b / 1e6:.1f} million states/s fastest (median {m / 1e6:.1f}); "
                f"accelerations at {best / b:.2f} of it"
            )
    if ratio < 1:
        missed.append("batch")

    median, best = single_call(model)
    ratio = best / 2e-6
    print(
        f"accelerations, one state: {best * 1e6:.2f} us a call fastest (median {median * 1e6:.2f}); "
        f"goal at most 2 us: ratio {ratio:.2f}"
    )
    if ratio > 1:
        missed.append("single")

    ours, inside, theirs = simulate_times(model)
    ratio = ours / theirs
    print(
        f"simulate, default slew: {ours * 1e3:.1f} ms from Python (its integration {inside * 1e3:.1f} ms), "
        f"{theirs * 1e3:.1f} ms the CLI's integration (fastest of each); goal at most 1.2x: ratio {ratio:.2f}"
    )
    if ratio > 1.2:
        missed.append("simulate")

    interpreted = flexlink.load(ROOT / "model" / "beam_particle.flex", evaluator="interpreter")
    q, qd, u = states(100_000)
    p = np.array(list(PARAMS.values()))
    times = []
    for _ in range(5):
        start = time.perf_counter()
        interpreted.accelerations(p, q, qd, u)
        times.append(time.perf_counter() - start)
    print(f"(interpreter, for comparison: {1e5 / min(times) / 1e6:.2f} million states/s on the same batch)")
    print(load())

    if missed:
        print("missed: " + ", ".join(missed))
        sys.exit(1)


if __name__ == "__main__":
    main()
