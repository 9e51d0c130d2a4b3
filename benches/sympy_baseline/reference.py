#!/usr/bin/env python3
"""Reference values of the beam with a moving particle, for the Rust tests.

Writes tests/data/beam_particle_reference.json (exact kinematics) and
tests/data/beam_particle_seed_reference.json (seed kinematics): 3 parameter sets x 8 states.
Every value is evaluated with mpmath at 30 significant digits from the SymPy derivation in
derive.py and then rounded once to the nearest f64 (printed as its shortest round-trip repr).
Inputs are f64 values and are evaluated exactly as such.

Before writing, two checks that do not go through the Euler-Lagrange assembly:
  * power balance: d(T+V)/dt along the equations (a central difference of T+V in the
    direction (qd, qdd) of state space, qdd solved from M qdd = r - K q) equals f ud + tau thetad;
  * kinetic energy: adaptive quadrature of |dP/dt|^2 over the beam agrees with the closed form.
The script exits non-zero if either fails.

Usage: python3 reference.py [output_dir]   (default: ../../tests/data relative to this file)
"""

import json
import math
import os
import sys

import mpmath as mp
import sympy as sp

import derive as d

mp.mp.dps = 30

PARAM_SETS = [
    # Physically realistic laboratory beam.
    {"rho_a": 0.5, "ei": 20.0, "l": 1.0, "m": 0.1, "g": 9.81},
    # Soft, long beam with a particle heavier than the beam.
    {"rho_a": 3.7, "ei": 0.85, "l": 2.3, "m": 4.1, "g": 1.62},
    # Short, very stiff, light beam with a tiny particle.
    {"rho_a": 0.013, "ei": 1234.5, "l": 0.37, "m": 0.0021, "g": 3.3},
]

# (name, q, qd, inputs): q1, qd1, u, ud in units of l (per second for rates); q2 is a slope.
STATES = [
    ("rest_mid", [0.0, 0.0, 0.5, 0.0], [0.0, 0.0, 0.0, 0.0], [0.0, 0.0]),
    ("tip_vertical", [0.02, -0.03, 1.0, 1.5707963267948966], [0.0, 0.0, 0.0, 0.0], [0.3, 0.0]),
    ("hub", [-0.03, 0.05, 0.0, 0.25], [0.1, 0.2, 0.4, -0.5], [-0.4, 0.6]),
    ("generic", [0.05, -0.07, 0.3, 0.4], [0.2, -0.3, 0.5, 1.1], [0.7, -0.2]),
    ("large_deflection", [0.4, 0.6, 0.8, -2.1], [-1.3, 2.2, -0.9, -3.0], [-1.5, 0.9]),
    ("fast", [0.01, 0.02, 0.55, 0.9], [0.3, -0.6, 3.0, 12.0], [2.0, 1.0]),
    ("upside_down", [-0.01, 0.015, 0.62, 3.9], [0.05, -0.02, -0.4, 0.3], [0.0, 0.0]),
    ("near_tip", [0.12, -0.2, 0.97, -0.6], [-0.7, 0.9, 0.25, -1.8], [0.25, -0.05]),
]


def state_values(param, state):
    """Scale a state template by the beam length; returns f64 lists q, qd, inputs."""
    _, q, qd, inp = state
    length = param["l"]
    q = [q[0] * length, q[1], q[2] * length, q[3]]
    qd = [qd[0] * length, qd[1], qd[2] * length, qd[3]]
    return q, qd, list(inp)


def compile_model(eom):
    """mpmath callables of M, K, r, T, V over (params, q, qd, inputs)."""
    args = list(d.PARAMS) + list(d.COORDS) + list(d.VELS) + list(d.INPUTS)
    fn = {}
    for key in ("mass", "stiffness", "rhs", "kinetic", "potential"):
        expr = eom[key]
        # Nested lists, not a Matrix: a SymPy matrix would turn the mpf results into Floats.
        expr = expr.tolist() if isinstance(expr, sp.MatrixBase) else expr
        fn[key] = sp.lambdify(args, expr, modules="mpmath")
    return fn


def kinetic_integrand():
    """Beam kinetic energy density before integration over x (same for both kinematics)."""
    v_beam = d.position(d.X).applyfunc(d.time_derivative)
    density = d.RHO_A / 2 * (v_beam.T * v_beam)[0]
    args = list(d.PARAMS) + list(d.COORDS) + list(d.VELS) + [d.X]
    return sp.lambdify(args, density, modules="mpmath")


def to_mp(values):
    return [mp.mpf(v) for v in values]


def solve_qdd(fn, args):
    mass = mp.matrix(fn["mass"](*args))
    stiff = mp.matrix(fn["stiffness"](*args))
    rhs = mp.matrix(fn["rhs"](*args))
    q = mp.matrix(args[5:9])
    return mass, stiff, rhs, mp.lu_solve(mass, rhs - stiff * q)


def power_residual(fn, p, q, qd, inp, qdd):
    """Relative mismatch between d(T+V)/dt along (qd, qdd) and the input power."""
    h = mp.mpf("1e-20")

    def energy(s):
        qs = [q[i] + s * qd[i] for i in range(4)]
        vs = [qd[i] + s * qdd[i] for i in range(4)]
        a = p + qs + vs + inp
        return fn["kinetic"](*a) + fn["potential"](*a)

    with mp.workdps(60):  # the difference quotient needs digits beyond the 30 of qdd
        rate = (energy(h) - energy(-h)) / (2 * h)
    power = inp[1] * qd[2] + inp[0] * qd[3]
    scale = max(abs(rate), abs(power), mp.mpf(1))
    return abs(rate - power) / scale


def float_of(x):
    value = float(x)
    if not math.isfinite(value):
        raise ValueError(f"non-finite reference value `{x}`")
    return value


def build_cases(variant):
    eom = d.derive(variant)
    fn = compile_model(eom)
    density = kinetic_integrand()
    cases = []
    worst_power = mp.mpf(0)
    worst_quad = mp.mpf(0)
    for param in PARAM_SETS:
        p = to_mp([param[k] for k in d.PARAM_NAMES])
        for state in STATES:
            qf, qdf, inpf = state_values(param, state)
            q, qd, inp = to_mp(qf), to_mp(qdf), to_mp(inpf)
            args = p + q + qd + inp
            mass, stiff, rhs, qdd = solve_qdd(fn, args)
            kinetic = fn["kinetic"](*args)
            potential = fn["potential"](*args)

            worst_power = max(worst_power, power_residual(fn, p, q, qd, inp, qdd))
            # Closed-form beam kinetic energy against quadrature of the raw density; the
            # particle part is the closed form minus the beam part of the same expression.
            quad = mp.quad(lambda x: density(*(p + q + qd + [x])), [0, p[2]])
            beam_only = kinetic - particle_kinetic(variant, p, q, qd)
            worst_quad = max(worst_quad, abs(quad - beam_only) / max(abs(quad), mp.mpf(1)))

            cases.append(
                {
                    "name": state[0],
                    "param": dict(zip(d.PARAM_NAMES, [param[k] for k in d.PARAM_NAMES])),
                    "q": dict(zip(d.COORD_NAMES, qf)),
                    "qd": dict(zip(d.COORD_NAMES, qdf)),
                    "input": dict(zip(d.INPUT_NAMES, inpf)),
                    "mass_matrix": [[float_of(mass[i, j]) for j in range(4)] for i in range(4)],
                    "stiffness": [[float_of(stiff[i, j]) for j in range(4)] for i in range(4)],
                    "rhs": [float_of(rhs[i]) for i in range(4)],
                    "qdd": [float_of(qdd[i]) for i in range(4)],
                    "kinetic_energy": float_of(kinetic),
                    "potential_energy": float_of(potential),
                }
            )
    return cases, worst_power, worst_quad


def particle_kinetic(variant, p, q, qd):
    """Particle kinetic energy straight from its velocity vector (no Lagrangian machinery)."""
    rho_a, ei, length, mass, g = p
    q1, q2, u, theta = q
    qd1, qd2, ud, thetad = qd
    xi = u / length
    n1, n2 = 3 * xi**2 - 2 * xi**3, length * (xi**3 - xi**2)
    dn1, dn2 = (6 * xi - 6 * xi**2) / length, 3 * xi**2 - 2 * xi
    w, wt, wx = n1 * q1 + n2 * q2, n1 * qd1 + n2 * qd2, dn1 * q1 + dn2 * q2
    c, s = mp.cos(theta), mp.sin(theta)
    # Inertial velocity: thetad R'(theta) [u, w] + R(theta) [ud, wt + wx ud] (exact).
    lateral = wt + (wx * ud if variant == "beam_particle" else 0)
    vx = thetad * (-s * u - c * w) + c * ud - s * lateral
    vy = thetad * (c * u - s * w) + s * ud + c * lateral
    return mass / 2 * (vx**2 + vy**2)


def main():
    here = os.path.dirname(os.path.abspath(__file__))
    out_dir = sys.argv[1] if len(sys.argv) > 1 else os.path.join(here, "..", "..", "tests", "data")
    os.makedirs(out_dir, exist_ok=True)
    failed = False
    for variant in d.VARIANTS:
        cases, worst_power, worst_quad = build_cases(variant)
        print(
            f"{variant}: {len(cases)} cases; power balance max rel. residual "
            f"{mp.nstr(worst_power, 3)}; beam kinetic energy quadrature max rel. diff "
            f"{mp.nstr(worst_quad, 3)}"
        )
        if worst_power > mp.mpf("1e-24") or worst_quad > mp.mpf("1e-20"):
            print(f"{variant}: independent check failed", file=sys.stderr)
            failed = True
            continue
        path = os.path.join(out_dir, f"{variant}_reference.json")
        with open(path, "w", encoding="utf-8") as fh:
            json.dump(cases, fh, indent=1)
            fh.write("\n")
        print(f"wrote {os.path.relpath(path)}")
    if failed:
        sys.exit(1)


if __name__ == "__main__":
    main()
