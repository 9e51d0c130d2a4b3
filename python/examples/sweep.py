"""A parameter sweep of the default slew over a Dask cluster.

Each task simulates the slew for one (payload mass, flexural rigidity) pair and returns the
largest tip deflection and the final hub angle. The model travels to the workers by pickling
(its source text; each worker derives it once). The same code runs on a `LocalCluster` of
processes on one machine or on a multi-machine cluster: only the client's address changes.

    python python/examples/sweep.py            # 1000 parameter sets on a local cluster
    python python/examples/sweep.py --count 50 --workers 2 --scheduler tcp://host:8786
"""

from __future__ import annotations

import argparse
import pathlib
import time

import numpy as np

import flexlink

ROOT = pathlib.Path(__file__).resolve().parents[2]
MODEL = ROOT / "model" / "beam_particle.flex"


def parameter_sets(count: int, seed: int = 1):
    """`count` (payload mass, flexural rigidity) pairs, drawn reproducibly."""
    rng = np.random.default_rng(seed)
    masses = rng.uniform(0.05, 0.3, count)
    rigidities = rng.uniform(10.0, 40.0, count)
    return list(zip(masses.tolist(), rigidities.tolist()))


def scenario(m: float, ei: float, t_end: float = 2.0):
    """The default slew (scenarios/default.toml) with this payload and beam."""
    return dict(
        t_end=t_end,
        output_interval=0.01,
        stop_when=["u > l", "u < 0"],
        params=dict(rho_a=0.5, ei=ei, l=1.0, m=m, g=9.81),
        initial=dict(q1=-0.031, q2=-0.041, u=0.2),
        inputs=dict(
            tau="0.8*(0.8 - theta) - 0.6*theta_dot + (rho_a*l^2/2 + m*u)*g*cos(theta)",
            f="-3.0*(u - 0.6) - 0.5*u_dot + m*g*sin(theta)",
        ),
        integrator=dict(method="dopri5", rtol=1e-9, atol=1e-12),
    )


def run_one(model: flexlink.Model, m: float, ei: float, t_end: float = 2.0):
    """The largest tip deflection and the final hub angle of one run."""
    sim = model.simulate(scenario(m, ei, t_end))
    return float(np.max(np.abs(sim.columns["tip_deflection"]))), float(sim.q[-1, 3])


def serial(model, sets, t_end=2.0):
    """The sweep as a plain loop, the reference for the cluster's results."""
    return [run_one(model, m, ei, t_end) for m, ei in sets]


def on_cluster(client, model, sets, t_end=2.0):
    """The sweep as one Dask task per parameter set; the model is scattered once."""
    shared = client.scatter(model, broadcast=True)
    futures = [client.submit(run_one, shared, m, ei, t_end, pure=False) for m, ei in sets]
    return client.gather(futures)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--count", type=int, default=1000)
    parser.add_argument("--workers", type=int, default=2)
    parser.add_argument("--t-end", type=float, default=2.0)
    parser.add_argument("--scheduler", help="address of a running Dask scheduler (default: a LocalCluster)")
    args = parser.parse_args()

    from dask.distributed import Client, LocalCluster

    model = flexlink.load(MODEL)
    sets = parameter_sets(args.count)
    if args.scheduler:
        client = Client(args.scheduler)
    else:
        client = Client(LocalCluster(n_workers=args.workers, threads_per_worker=1, processes=True))
    with client:
        start = time.perf_counter()
        results = on_cluster(client, model, sets, args.t_end)
        elapsed = time.perf_counter() - start
    worst = max(range(len(sets)), key=lambda k: results[k][0])
    print(f"{len(sets)} runs in {elapsed:.2f} s on the cluster ({len(sets) / elapsed:.0f} runs/s)")
    m, ei = sets[worst]
    print(f"largest tip deflection {results[worst][0]:.4f} m at m = {m:.3f} kg, EI = {ei:.2f} N m^2")


if __name__ == "__main__":
    main()
