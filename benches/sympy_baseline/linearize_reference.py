#!/usr/bin/env python3
"""Linearization references of the beam with a moving particle, for the Rust tests.

Writes tests/data/beam_particle_linearize_reference.json: A = df/dx, B = df/du and the output
rows C (tip_deflection, particle_deflection) of x' = f(x, u) = [qd, M^-1 (r - K q)], x = [q, qd]
in the order q1, q2, u, theta, then their rates, at the states of reference.py (3 parameter sets
x 8 states, most far from any equilibrium) and at a few of them with coordinates frozen (held
at their position and velocity, zero acceleration: their rows and columns are dropped).

Route: M, K, r from the SymPy derivation in derive.py, evaluated with mpmath; every column of
A and B is a central difference of f at 60 digits with step 1e-18 (truncation ~1e-36, rounding
~1e-42), which uses no derivative formula at all. Check before writing: the same columns from
the closed form M^-1 (dr/dq - K - (dM/dq) qdd) with SymPy's derivatives must agree to 1e-25.
Values are rounded once to f64.

Usage: python3 linearize_reference.py [output_dir]   (default: ../../tests/data)
"""

import json
import os
import sys

import mpmath as mp
import sympy as sp

import derive as d
from reference import PARAM_SETS, STATES, float_of, state_values

mp.mp.dps = 60
STEP = mp.mpf("1e-18")
FROZEN_CASES = [("generic", ["theta"]), ("fast", ["u", "theta"]), ("near_tip", ["theta"])]


def compile_all(eom):
    args = list(d.PARAMS) + list(d.COORDS) + list(d.VELS) + list(d.INPUTS)
    lam = lambda e: sp.lambdify(args, e, modules="mpmath")  # noqa: E731
    mass, stiff, rhs = eom["mass"], eom["stiffness"], eom["rhs"]
    n = len(d.COORDS)
    fn = {
        "mass": lam(mass.tolist()),
        "stiffness": lam(stiff.tolist()),
        "rhs": lam(rhs.tolist()),
        "dr_dq": lam([[sp.diff(rhs[i], q) for q in d.COORDS] for i in range(n)]),
        "dr_dv": lam([[sp.diff(rhs[i], v) for v in d.VELS] for i in range(n)]),
        "dr_du": lam([[sp.diff(rhs[i], u) for u in d.INPUTS] for i in range(n)]),
        # dM_ik/dq_j as [j][i][k]
        "dm_dq": lam([[[sp.diff(mass[i, k], q) for k in range(n)] for i in range(n)] for q in d.COORDS]),
    }
    xi = d.X / d.L
    n1, n2 = 3 * xi**2 - 2 * xi**3, d.L * (xi**3 - xi**2)
    w = n1 * d.Q1 + n2 * d.Q2
    outputs = [w.subs(d.X, d.L), w.subs(d.X, d.U)]
    fn["outputs"] = lam(outputs)
    fn["dy_dq"] = lam([[sp.diff(y, q) for q in d.COORDS] for y in outputs])
    return fn


def accelerations(fn, p, q, qd, inp, free):
    """qdd of the free coordinates, the frozen ones at zero acceleration."""
    args = p + q + qd + inp
    mass = mp.matrix(fn["mass"](*args))
    stiff = mp.matrix(fn["stiffness"](*args))
    rhs = mp.matrix(fn["rhs"](*args))
    force = rhs - stiff * mp.matrix(q)
    m_ff = mp.matrix(len(free), len(free))
    f_f = mp.matrix(len(free), 1)
    for a, i in enumerate(free):
        f_f[a] = force[i]
        for b, j in enumerate(free):
            m_ff[a, b] = mass[i, j]
    return mp.lu_solve(m_ff, f_f)


def by_differences(fn, p, q, qd, inp, free):
    """A and B by central differences of f over the free state."""
    nf = len(free)
    cols_a, cols_b = [], []
    for kind in ("q", "v"):
        for i in free:
            def f(s):
                qs, vs = list(q), list(qd)
                (qs if kind == "q" else vs)[i] += s
                acc = accelerations(fn, p, qs, vs, inp, free)
                return [vs[j] for j in free] + [acc[a] for a in range(nf)]
            plus, minus = f(STEP), f(-STEP)
            cols_a.append([(x - y) / (2 * STEP) for x, y in zip(plus, minus)])
    for k in range(len(inp)):
        def g(s):
            us = list(inp)
            us[k] += s
            acc = accelerations(fn, p, q, qd, us, free)
            return [mp.mpf(0)] * nf + [acc[a] for a in range(nf)]
        plus, minus = g(STEP), g(-STEP)
        cols_b.append([(x - y) / (2 * STEP) for x, y in zip(plus, minus)])
    a = [[cols_a[j][i] for j in range(2 * nf)] for i in range(2 * nf)]
    b = [[cols_b[k][i] for k in range(len(inp))] for i in range(2 * nf)]
    return a, b


def by_formula(fn, p, q, qd, inp, free):
    """The lower blocks of A and B from M^-1 (dr/dq - K - (dM/dq) qdd), M^-1 dr/dv, M^-1 dr/du."""
    args = p + q + qd + inp
    n = len(q)
    acc_f = accelerations(fn, p, q, qd, inp, free)
    acc = [mp.mpf(0)] * n
    for a, i in enumerate(free):
        acc[i] = acc_f[a]
    stiff = fn["stiffness"](*args)
    dr_dq, dr_dv, dr_du = fn["dr_dq"](*args), fn["dr_dv"](*args), fn["dr_du"](*args)
    dm = fn["dm_dq"](*args)
    mass = fn["mass"](*args)
    m_ff = mp.matrix([[mass[i][j] for j in free] for i in free])
    lower_q = mp.matrix([[dr_dq[i][j] - stiff[i][j] - sum(dm[j][i][k] * acc[k] for k in range(n)) for j in free] for i in free])
    lower_v = mp.matrix([[dr_dv[i][j] for j in free] for i in free])
    lower_u = mp.matrix([[dr_du[i][k] for k in range(len(inp))] for i in free])
    inv = m_ff**-1
    return inv * lower_q, inv * lower_v, inv * lower_u


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "..", "tests", "data")
    eom = d.derive("beam_particle")
    fn = compile_all(eom)
    cases = []
    worst = mp.mpf(0)
    plan = [(state, []) for state in STATES] + [
        (next(s for s in STATES if s[0] == name), frozen) for name, frozen in FROZEN_CASES
    ]
    for param in PARAM_SETS:
        p = [mp.mpf(param[k]) for k in d.PARAM_NAMES]
        for state, frozen in plan:
            qf, qdf, inpf = state_values(param, state)
            q, qd, inp = [mp.mpf(x) for x in qf], [mp.mpf(x) for x in qdf], [mp.mpf(x) for x in inpf]
            free = [i for i, c in enumerate(d.COORD_NAMES) if c not in frozen]
            nf = len(free)
            a, b = by_differences(fn, p, q, qd, inp, free)
            lq, lv, lu = by_formula(fn, p, q, qd, inp, free)
            scale_a = max([abs(x) for row in a for x in row] + [mp.mpf(1)])
            scale_b = max([abs(x) for row in b for x in row] + [mp.mpf(1)])
            for i in range(nf):
                for j in range(nf):
                    worst = max(worst, abs(a[nf + i][j] - lq[i, j]) / scale_a)
                    worst = max(worst, abs(a[nf + i][nf + j] - lv[i, j]) / scale_a)
                for k in range(len(inp)):
                    worst = max(worst, abs(b[nf + i][k] - lu[i, k]) / scale_b)
            args = p + q + qd + inp
            dy = fn["dy_dq"](*args)
            c = [[dy[o][j] for j in free] + [mp.mpf(0)] * nf for o in range(2)]
            acc = accelerations(fn, p, q, qd, inp, free)
            names = [d.COORD_NAMES[i] for i in free]
            cases.append(
                {
                    "name": state[0] + ("" if not frozen else "_frozen_" + "_".join(frozen)),
                    "param": dict(zip(d.PARAM_NAMES, [param[k] for k in d.PARAM_NAMES])),
                    "q": dict(zip(d.COORD_NAMES, qf)),
                    "qd": dict(zip(d.COORD_NAMES, qdf)),
                    "input": dict(zip(d.INPUT_NAMES, inpf)),
                    "freeze": frozen,
                    "state": names + [f"{n}_dot" for n in names],
                    "inputs": list(d.INPUT_NAMES),
                    "outputs": ["tip_deflection", "particle_deflection"],
                    "a": [[float_of(x) for x in row] for row in a],
                    "b": [[float_of(x) for x in row] for row in b],
                    "c": [[float_of(x) for x in row] for row in c],
                    "qdd": [float_of(acc[i]) for i in range(nf)],
                }
            )
    print(f"{len(cases)} cases; differences vs closed form: max rel. {mp.nstr(worst, 3)}")
    if worst > mp.mpf("1e-25"):
        print("independent check failed", file=sys.stderr)
        sys.exit(1)
    path = os.path.join(out_dir, "beam_particle_linearize_reference.json")
    with open(path, "w", encoding="utf-8") as fh:
        json.dump(cases, fh, indent=1)
        fh.write("\n")
    print(f"wrote {os.path.relpath(path)}")


if __name__ == "__main__":
    main()
