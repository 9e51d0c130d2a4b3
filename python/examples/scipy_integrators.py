"""SciPy's stiff integrators over `Model.rhs`, beside flexlink's own, on the beam slews.

    python python/examples/scipy_integrators.py                   # 8 and 64 elements
    python python/examples/scipy_integrators.py --elements 8 --cap 120

The slews of `scenarios/default_8_elements.toml` and `default_64_elements.toml`, first 0.5 s
(101 output points, as in the table of `docs/integrators.md`), integrated by
`scipy.integrate.solve_ivp` with `method="Radau"` and `"BDF"` at `rtol` 1e-6 and 1e-8
(`atol = rtol / 100` as in the table, `--atol-ratio` to change it), over `Model.rhs`: the first-order form
`y = [q, q']` whose `q''` comes from the model's accelerations (the compiled kernel for 8
elements, the interpreter for the 64-element mesh), the scenario's input laws written in
Python. SciPy forms its Jacobian by finite differences (no Jacobian is passed).

For each run: steps (accepted), right-hand-side evaluations (`nfev`), Jacobians (`njev`),
LU factorisations (`nlu`), wall and CPU time (the process's: on a shared host the CPU time is
the steadier figure), and the error at the output points against flexlink's
reference: the largest difference over the output points and the coordinates, relative to each
coordinate's largest magnitude, for `q` and `q'`. The references are those of the table:
dopri5 at `rtol` 1e-12 on 8 elements, flexlink's radau at 1e-11 on 64 (each taken by
`Model.simulate`; `--reference-rtol` to choose another radau tolerance for 64 elements). Each
SciPy run stops at `--cap` seconds of CPU time (default 300) and is reported as capped, with
the time it reached. NumPy's BLAS runs on one thread (`OPENBLAS_NUM_THREADS=1` unless set).
"""

from __future__ import annotations

import argparse
import math
import os
import pathlib
import sys
import time

# One BLAS thread: the systems are small (36 and 260 unknowns), and idle BLAS threads that spin
# would count in the CPU time and take cores from the host.
os.environ.setdefault("OPENBLAS_NUM_THREADS", "1")

import numpy as np  # noqa: E402

# This file sits under the package's source directory: import the installed package.
_HERE = pathlib.Path(__file__).resolve().parent
sys.path[:] = [p for p in sys.path if pathlib.Path(p or ".").resolve() not in (_HERE, _HERE.parent)]

import flexlink  # noqa: E402

try:
    import tomllib
except ModuleNotFoundError:  # Python < 3.11
    import tomli as tomllib

ROOT = pathlib.Path(__file__).resolve().parents[2]
T_END = 0.5
POINTS = 101

SLEWS = {
    8: ROOT / "scenarios" / "default_8_elements.toml",
    64: ROOT / "scenarios" / "default_64_elements.toml",
}


class Capped(Exception):
    """A run stopped at its CPU-time cap."""


def slew(elements):
    """The model, the scenario table and the initial state of a slew."""
    path = SLEWS[elements]
    scenario = tomllib.loads(path.read_text())
    model = flexlink.load((path.parent / scenario["model"]).resolve())
    initial = scenario.get("initial", {})
    n = len(model.coordinates)
    y0 = np.zeros(2 * n)
    for name, value in initial.items():
        if name.endswith("_dot"):
            y0[n + model.coordinates.index(name[:-4])] = value
        else:
            y0[model.coordinates.index(name)] = value
    return model, scenario, y0


def input_law(p, model):
    """The slews' `[inputs]` (`default_8_elements.toml`, `default_64_elements.toml`) in Python."""
    iu, it = model.coordinates.index("u"), model.coordinates.index("theta")
    rho_a, l, m, g = p["rho_a"], p["l"], p["m"], p["g"]

    def law(t, q, qd):
        theta, u = q[it], q[iu]
        tau = 0.8 * (0.8 - theta) - 0.6 * qd[it] + (rho_a * l**2 / 2 + m * u) * g * math.cos(theta)
        f = -3.0 * (u - 0.6) - 0.5 * qd[iu] + m * g * math.sin(theta)
        return (tau, f)

    return law


def reference(model, scenario, method, rtol, atol):
    """flexlink's run of the slew's first 0.5 s on the output grid: (t, q, qd, summary,
    (wall, cpu))."""
    table = dict(scenario)
    table["t_end"] = T_END
    table["integrator"] = dict(method=method, rtol=rtol, atol=atol)
    table.pop("plot", None)
    start, cpu = time.perf_counter(), time.process_time()
    sim = model.simulate(table)
    wall, cpu = time.perf_counter() - start, time.process_time() - cpu
    return sim.t, sim.q, sim.qd, sim.summary, (wall, cpu)


def error(q, qd, ref_q, ref_qd):
    """Largest difference over points and coordinates, relative to each coordinate's largest
    magnitude: (q, q')."""

    def rel(a, b):
        scale = np.maximum(np.abs(b).max(axis=0), 1e-300)
        return float((np.abs(a - b) / scale).max())

    return rel(q, ref_q), rel(qd, ref_qd)


def scipy_run(model, scenario, y0, method, rtol, atol, cap, t_grid):
    """One `solve_ivp` run: a dict of steps, nfev, njev, nlu, wall and CPU time, and the solution on
    `t_grid` (or how far it got under the cap)."""
    from scipy.integrate import solve_ivp

    p = scenario["params"]
    f = model.rhs(p, inputs=input_law(p, model))
    reached, calls = [0.0], [0]
    start, cpu = time.perf_counter(), time.process_time()

    def capped(t, y):
        if time.process_time() - cpu > cap:
            raise Capped()
        reached[0] = max(reached[0], t)
        calls[0] += 1
        return f(t, y)

    try:
        sol = solve_ivp(capped, (0.0, T_END), y0, method=method, rtol=rtol, atol=atol, dense_output=True)
    except Capped:
        return dict(capped=True, wall=time.perf_counter() - start, reached=reached[0], calls=calls[0])
    wall, cpu = time.perf_counter() - start, time.process_time() - cpu
    if not sol.success:
        return dict(failed=sol.message, wall=wall)
    n = len(y0) // 2
    y = sol.sol(t_grid)
    return dict(
        steps=len(sol.t) - 1,
        nfev=sol.nfev,
        njev=sol.njev,
        nlu=sol.nlu,
        wall=wall,
        cpu=cpu,
        q=y[:n].T,
        qd=y[n:].T,
    )


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--elements", type=int, nargs="+", default=[8, 64], choices=sorted(SLEWS))
    parser.add_argument("--rtol", type=float, nargs="+", default=[1e-6, 1e-8])
    parser.add_argument("--methods", nargs="+", default=["Radau", "BDF"])
    parser.add_argument("--cap", type=float, default=300.0, help="CPU-time cap of each SciPy run, seconds")
    parser.add_argument(
        "--reference-rtol", type=float, default=1e-11, help="rtol of flexlink's radau reference on 64 elements"
    )
    parser.add_argument("--no-reference", action="store_true", help="skip flexlink's reference runs")
    parser.add_argument(
        "--atol-ratio", type=float, default=0.01, help="atol as a fraction of rtol (the table's 1/100)"
    )
    args = parser.parse_args()

    for elements in args.elements:
        model, scenario, y0 = slew(elements)
        t_grid = np.linspace(0.0, T_END, POINTS)
        print(f"{elements} elements: {model.name}, {len(model.coordinates)} coordinates, evaluator {model.evaluator}")
        ref = None
        if not args.no_reference:
            if elements == 8:
                method, rtol, atol = "dopri5", 1e-12, 1e-14
            else:
                method, rtol, atol = "radau", args.reference_rtol, args.reference_rtol
            t, q, qd, summary, wall = reference(model, scenario, method, rtol, atol)
            if len(t) != POINTS or not np.allclose(t, t_grid, rtol=0, atol=1e-12):
                raise SystemExit(f"the reference's output grid is not the {POINTS} points of 0 to {T_END} s")
            ref = (q, qd)
            print(
                f"  reference: flexlink {method} {rtol:g} / {atol:g}: {summary['steps']} steps, "
                f"{wall[0]:.2f} s ({wall[1]:.2f} s CPU)"
            )
        for rtol in args.rtol:
            if ref is not None and elements == 8:
                # flexlink's own radau at the same tolerances, in the same sitting (the
                # 64-element ones take minutes: see docs/integrators.md).
                atol = args.atol_ratio * rtol
                _, q, qd, summary, (wall, cpu) = reference(model, scenario, "radau", rtol, atol)
                eq, eqd = error(q, qd, *ref)
                print(
                    f"  flexlink radau {rtol:g} / {atol:g}: {summary['steps']} steps, "
                    f"{summary['evaluations']} evaluations, {summary['jacobians']} Jacobians, "
                    f"{summary['factorizations']} factorizations, {wall:.2f} s ({cpu:.2f} s CPU), "
                    f"error q {eq:.1e} (q' {eqd:.1e})"
                )
            for method in args.methods:
                r = scipy_run(model, scenario, y0, method, rtol, args.atol_ratio * rtol, args.cap, t_grid)
                label = f"  scipy {method} {rtol:g} / {args.atol_ratio * rtol:g}:"
                if r.get("capped"):
                    print(
                        f"{label} capped at {args.cap:.0f} s CPU ({r['wall']:.0f} s wall), reached "
                        f"t = {r['reached']:.4f} s of {T_END} after {r['calls']} evaluations"
                    )
                    continue
                if "failed" in r:
                    print(f"{label} failed after {r['wall']:.2f} s: {r['failed']}")
                    continue
                err = ""
                if ref is not None:
                    eq, eqd = error(r["q"], r["qd"], *ref)
                    err = f", error q {eq:.1e} (q' {eqd:.1e})"
                print(
                    f"{label} {r['steps']} steps, nfev {r['nfev']}, njev {r['njev']}, nlu {r['nlu']}, "
                    f"{r['wall']:.2f} s ({r['cpu']:.2f} s CPU){err}"
                )
            sys.stdout.flush()


if __name__ == "__main__":
    main()
