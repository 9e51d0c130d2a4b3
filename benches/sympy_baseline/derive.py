#!/usr/bin/env python3
"""Independent SymPy derivation of the rotating flexible beam carrying a moving particle.

One cubic Hermite element clamped at the hub (q1 = tip deflection, q2 = tip slope), the
particle at arc position u, the beam angle theta from the horizontal, gravity along -y.
Coordinates q1, q2, u, theta; inputs tau (on theta) and f (on u); parameters rho_a, ei, l, m, g.

Two particle kinematics:
  exact  v_p = d/dt P(u(t), t)                      (includes the convective term w'(u) u')
  seed   v_p = dP/dt|_(x=u) + R(theta) [u', 0]      (the book's assumption: no w'(u) u')

The equations are returned as M(q) qdd + K q = r(q, qd, inputs).  The derivation works in the
inertial frame (P = R(theta) [x, w]) and only uses sin^2 + cos^2 = 1 to simplify, so that it
does not share the body-frame shortcuts of the hand-written kernel it is used to check.

Usage:
  python3 derive.py            # derive both variants, print timing and every entry
  python3 derive.py --quiet    # timing only
"""

import sys
import time

import sympy as sp

PARAMS = sp.symbols("rho_a ei l m g", positive=True)
RHO_A, EI, L, MASS, G = PARAMS
COORDS = sp.symbols("q1 q2 u theta", real=True)
Q1, Q2, U, THETA = COORDS
VELS = sp.symbols("qd1 qd2 ud thetad", real=True)
ACCS = sp.symbols("qdd1 qdd2 udd thetadd", real=True)
INPUTS = sp.symbols("tau f", real=True)
TAU, F = INPUTS
X = sp.Symbol("x", real=True)

COORD_NAMES = ["q1", "q2", "u", "theta"]
PARAM_NAMES = ["rho_a", "ei", "l", "m", "g"]
INPUT_NAMES = ["tau", "f"]
VARIANTS = ("beam_particle", "beam_particle_seed")


def shape_functions(x):
    """Cubic Hermite shape functions of a clamped element: tip deflection and tip slope."""
    xi = x / L
    return 3 * xi**2 - 2 * xi**3, L * (xi**3 - xi**2)


def deflection(x):
    n1, n2 = shape_functions(x)
    return n1 * Q1 + n2 * Q2


def rotation():
    c, s = sp.cos(THETA), sp.sin(THETA)
    return sp.Matrix([[c, -s], [s, c]])


def position(x):
    """Inertial position of the beam point at arc coordinate x."""
    return rotation() * sp.Matrix([x, deflection(x)])


def time_derivative(expr, coords=COORDS, vels=VELS):
    """Total time derivative by the chain rule (no explicit time dependence)."""
    return sum((sp.diff(expr, qi) * vi for qi, vi in zip(coords, vels)), sp.Integer(0))


def trig_reduce(expr):
    """Expand and eliminate cos(theta)^2 with sin^2 + cos^2 = 1."""
    expr = sp.expand(expr)
    return sp.expand(expr.subs(sp.cos(THETA) ** 2, 1 - sp.sin(THETA) ** 2))


def integrate_beam(expr):
    """Exact integral over 0 <= x <= l of a polynomial in x."""
    poly = sp.Poly(sp.expand(expr), X)
    total = sp.Integer(0)
    for (k,), coeff in poly.terms():
        total += coeff * L ** (k + 1) / (k + 1)
    return sp.expand(total)


def energies(variant):
    """Kinetic and potential energy of the chosen kinematics variant."""
    p_beam = position(X)
    v_beam = p_beam.applyfunc(time_derivative)  # dP/dt at fixed x (u absent)
    t_beam = integrate_beam(trig_reduce(RHO_A / 2 * (v_beam.T * v_beam)[0]))

    p_part = position(U)
    if variant == "beam_particle":
        v_part = p_part.applyfunc(time_derivative)
    elif variant == "beam_particle_seed":
        v_fixed = v_beam.subs(X, U)
        v_part = v_fixed + rotation() * sp.Matrix([VELS[2], 0])
    else:
        raise ValueError(f"unknown variant `{variant}`")
    t_part = trig_reduce(MASS / 2 * (v_part.T * v_part)[0])

    w2 = sp.diff(deflection(X), X, 2)
    v_elastic = integrate_beam(EI / 2 * w2**2)
    v_grav_beam = integrate_beam(RHO_A * G * p_beam[1])
    v_grav_part = MASS * G * p_part[1]
    kinetic = sp.expand(t_beam + t_part)
    potential = sp.expand(v_elastic + v_grav_beam + v_grav_part)
    return kinetic, potential


def constant_part(expr):
    """Terms of expr with no coordinate dependence (sin/cos(theta) count as dependent)."""
    expr = sp.expand(expr)
    return sp.Add(*[t for t in sp.Add.make_args(expr) if not (t.free_symbols & set(COORDS))])


def truncate_elastic(expr, order=2):
    """Drop monomials of total degree >= order in the elastic coordinates q1, q2 (note (a))."""
    expr = sp.expand(expr)
    keep = []
    for t in sp.Add.make_args(expr):
        deg = sp.Poly(t, Q1, Q2).total_degree() if t.has(Q1, Q2) else 0
        if deg < order:
            keep.append(t)
    return sp.Add(*keep)


def derive(variant):
    """Euler-Lagrange equations as a dict with M, K, r, T, V (all expanded SymPy objects)."""
    kinetic, potential = energies(variant)
    n = len(COORDS)
    gen_force = [0, 0, F, TAU]
    dT_dqd = [sp.diff(kinetic, v) for v in VELS]
    mass = sp.Matrix(n, n, lambda i, j: sp.expand(sp.diff(dT_dqd[i], VELS[j])))
    dV_dq = [sp.diff(potential, q) for q in COORDS]
    stiff = sp.Matrix(n, n, lambda i, j: constant_part(sp.diff(dV_dq[i], COORDS[j])))
    rhs = []
    for i in range(n):
        # d/dt dT/dqd_i without its acceleration part M_i. qdd.
        ddt = time_derivative(dT_dqd[i]) + sum(
            (sp.diff(dT_dqd[i], v) * a for v, a in zip(VELS, ACCS)), sp.Integer(0)
        )
        ddt_rest = sp.expand(ddt - sum((mass[i, j] * ACCS[j] for j in range(n)), sp.Integer(0)))
        r_i = (
            gen_force[i]
            - ddt_rest
            + sp.diff(kinetic, COORDS[i])
            - dV_dq[i]
            + sum((stiff[i, j] * COORDS[j] for j in range(n)), sp.Integer(0))
        )
        rhs.append(sp.expand(r_i))
    return {
        "variant": variant,
        "mass": mass,
        "stiffness": stiff,
        "rhs": sp.Matrix(rhs),
        "kinetic": kinetic,
        "potential": potential,
        "gen_force": sp.Matrix(gen_force),
    }


def check_power_balance(eom):
    """d(T+V)/dt - Q.qd vanishes identically once M qdd + K q = r holds (symbolic route)."""
    energy = eom["kinetic"] + eom["potential"]
    power = time_derivative(energy) + sum(
        (sp.diff(energy, v) * a for v, a in zip(VELS, ACCS)), sp.Integer(0)
    )
    qd = sp.Matrix(VELS)
    qdd = sp.Matrix(ACCS)
    q = sp.Matrix(COORDS)
    residual = eom["mass"] * qdd + eom["stiffness"] * q - eom["rhs"]
    # power - Q.qd == qd . residual must hold for any qdd, not only the solution.
    diff = sp.expand(power - (eom["gen_force"].T * qd)[0] - (qd.T * residual)[0])
    return diff == 0


def main():
    quiet = "--quiet" in sys.argv
    results = {}
    for variant in VARIANTS:
        start = time.perf_counter()
        eom = derive(variant)
        elapsed = time.perf_counter() - start
        results[variant] = eom
        print(f"{variant}: derived in {elapsed:.3f} s")
    for variant, eom in results.items():
        ok = check_power_balance(eom)
        print(f"{variant}: symbolic power balance d(T+V)/dt = Q.qd: {'ok' if ok else 'FAILED'}")
        if not ok:
            sys.exit(1)
    if quiet:
        return
    names = COORD_NAMES
    for variant, eom in results.items():
        print(f"\n==== {variant} ====")
        for i in range(4):
            for j in range(i, 4):
                print(f"m{i+1}{j+1} ({names[i]},{names[j]}) = {sp.factor_terms(eom['mass'][i, j])}")
        for i in range(4):
            for j in range(i, 4):
                if eom["stiffness"][i, j] != 0:
                    print(f"k{i+1}{j+1} = {eom['stiffness'][i, j]}")
        for i in range(4):
            print(f"r{i+1} = {sp.collect(eom['rhs'][i], [MASS, RHO_A])}")
        print(f"T = {eom['kinetic']}")
        print(f"V = {eom['potential']}")


if __name__ == "__main__":
    main()
