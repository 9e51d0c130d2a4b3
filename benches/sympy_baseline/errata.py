#!/usr/bin/env python3
"""Checks behind docs/seed-errata.md (rotating beam with a moving particle).

1. Each printed entry of the seed (our cleaned reading of the OCR, below) minus the derivation
   under both kinematics, and the repaired entry minus the seed-kinematics derivation.
2. Smallest eigenvalue of M as q1 grows, with and without note (a)'s truncation
   (drop every term of degree >= 2 in q1, q2), both kinematics.
3. Energy drift of free motion (tau = f = 0) with and without the truncation, RK4 at two
   step sizes, so that a drift that does not shrink with the step is the model's, not the
   integrator's.

Usage: python3 errata.py
"""

import math

import mpmath as mp
import sympy as sp

import derive as d

mp.mp.dps = 30

rho, ei, l, m, g = d.PARAMS
q1, q2, u, th = d.COORDS
qd1, qd2, ud, thd = d.VELS
S, C = sp.sin(th), sp.cos(th)


def printed_entries():
    """The printed formulas, cleaned: L -> l, rho A -> rho_a, E I_z -> ei.

    Where a leading factor is lost in the OCR ("=" in place of "- m" or "+ m"), the reading
    that r3 shows legibly ("-m {...}") is used and stated in the errata.
    """
    p = {}
    p["m11"] = sp.Rational(13, 35) * rho * l + m * (9 * u**4 / l**4 - 12 * u**5 / l**5 + 4 * u**6 / l**6)
    p["m12"] = -sp.Rational(11, 210) * rho * l**2 + m * (-3 * u**4 / l**3 + 5 * u**5 / l**4 - 2 * u**6 / l**5)
    p["m13"] = sp.Integer(0)
    p["m14"] = sp.Rational(7, 20) * rho * l**2 + m * (3 * u**3 / l**2 - 2 * u**4 / l**3)
    p["m22"] = sp.Rational(1, 105) * rho * l**3 + m * (u**4 / l**2 - 2 * u**5 / l**3 + u**6 / l**4)
    p["m23"] = sp.Integer(0)
    p["m24"] = -sp.Rational(1, 20) * rho * l**3 + m * (-(u**3) / l + u**4 / l**2)
    p["m33"] = m
    p["m34"] = m * (u**2 / l + (-3 * u**2 / l**2 + 2 * u**3 / l**3) * q1 - u**3 / l**2 * q2)
    p["m44"] = (
        sp.Rational(1, 3) * rho * l**4
        + rho * l / 105 * (39 * q1**2 - 11 * l * q1 * q2 + l**2 * q2**2)
        + m
        * (
            u**2
            + (9 * u**4 / l**4 - 12 * u**5 / l**5 + 4 * u**6 / l**6) * q1**2
            + (-6 * u**4 / l**3 + 10 * u**5 / l**4 - 4 * u**6 / l**5) * q1 * q2
            + (u**4 / l**2 - 2 * u**5 / l**3 + u**6 / l**4) * q2**2
        )
    )
    p["k11"] = 12 * ei / l**2
    p["k12"] = -6 * ei / l**2
    p["k22"] = 4 * ei / l
    p["r1"] = (
        -rho * l / 210 * thd**2 * (-78 * q1 + 11 * l * q2)
        - m
        * (
            ud
            * (
                (36 * u**3 / l**4 - 60 * u**4 / l**5 + 24 * u**5 / l**6) * qd1
                + (-12 * u**3 / l**3 + 25 * u**4 / l**4 - 12 * u**5 / l**5) * qd2
                + (12 * u**2 / l**2 - 10 * u**3 / l**3) * thd
            )
            + thd**2
            * (
                (-9 * u**4 / l**4 + 12 * u**5 / l**5 - 4 * u**6 / l**6) * q1
                + (3 * u**4 / l**3 - 5 * u**5 / l**4 + 2 * u**6 / l**5) * q2
            )
        )
        - g * C * (rho * l / 2 + m * (3 * u**2 / l**2 - 2 * u**3 / l**3))
    )
    p["r2"] = (
        -rho * l**2 / 210 * thd**2 * (11 * q1 - 2 * l * q2)
        - m
        * (
            ud
            * (
                (-12 * u**3 / l**3 + 25 * u**4 / l**4 - 12 * u**5 / l**5) * qd1
                + (4 * u**3 / l**2 - 10 * u**4 / l**3 + 6 * u**5 / l**4) * qd2
                + (-4 * u**2 / l + 5 * u**3 / l**2) * thd
            )
            + thd**2
            * (
                (3 * u**4 / l**3 - 5 * u**5 / l**4 + 2 * u**6 / l**5) * q1
                + (-(u**4) / l**2 + 2 * u**5 / l**3 - u**6 / l**4) * q2
            )
        )
        - g * C * (-rho * l**2 / 12 + m * (-(u**2) / l + u**3 / l**2))
    )
    a3 = -18 * u**3 / l**4 + 30 * u**4 / l**5 - 12 * u**5 / l**6
    b3 = 12 * u**3 / l**3 - 25 * u**4 / l**4 + 12 * u**5 / l**5
    c3 = -2 * u**3 / l**2 + 5 * u**4 / l**3 - 3 * u**5 / l**4
    p["r3"] = -m * (
        a3 * qd1**2
        + b3 * qd1 * qd2
        + c3 * qd2**2
        + thd * ((-12 * u**2 / l**2 + 10 * u**3 / l**3) * qd1 + (4 * u**2 / l - 5 * u**3 / l**2) * qd2)
        + thd**2 * (-u + a3 * q1**2 + b3 * q1 * q2 + c3 * q2**2)
    ) - m * g * (S + C * ((6 * u / l**2 - 6 * u**2 / l**3) * q1 + (-2 * u / l + 3 * u**2 / l**2) * q2))
    return p


def repaired_entries(p):
    """The printed entries with the typos named in the errata corrected."""
    r = dict(p)
    r["m34"] = m * ((-3 * u**2 / l**2 + 2 * u**3 / l**3) * q1 + (u**2 / l - u**3 / l**2) * q2)
    r["m44"] = p["m44"] - sp.Rational(1, 3) * rho * l**4 + sp.Rational(1, 3) * rho * l**3
    r["k11"] = 12 * ei / l**3
    r["r3"] = p["r3"] + d.F
    return r


def derived_entry(eom, name):
    kind, i, j = name[0], int(name[1]) - 1, int(name[2]) - 1 if len(name) > 2 else None
    if kind == "m":
        return eom["mass"][i, j]
    if kind == "k":
        return eom["stiffness"][i, j]
    return eom["rhs"][i]


def show(expr):
    expr = sp.factor_terms(sp.expand(expr))
    return "0" if expr == 0 else str(expr)


def r4_pieces(expr):
    """Split r4 into the groups that are printed separately (legible or not)."""
    expr = sp.expand(expr)
    groups = {
        "beam theta' q q'": [],
        "gravity": [],
        "m u'^2": [],
        "m u' q' (no theta')": [],
        "m theta' u' (no q)": [],
        "m theta' u' q q": [],
        "m theta' q q'": [],
        "input": [],
        "other": [],
    }
    for t in sp.Add.make_args(expr):
        if t.has(g):
            key = "gravity"
        elif t.has(d.TAU):
            key = "input"
        elif t.has(rho):
            key = "beam theta' q q'"
        elif t.has(ud) and sp.degree(t, ud) == 2:
            key = "m u'^2"
        elif t.has(ud) and not t.has(thd):
            key = "m u' q' (no theta')"
        elif t.has(ud) and t.has(thd) and not t.has(q1, q2):
            key = "m theta' u' (no q)"
        elif t.has(ud) and t.has(thd):
            key = "m theta' u' q q"
        elif t.has(thd) and t.has(qd1, qd2):
            key = "m theta' q q'"
        else:
            key = "other"
        groups[key].append(t)
    return {k: sp.Add(*v) for k, v in groups.items()}


def printed_r4_pieces():
    """The legible pieces of the printed r4, in the -m{...} reading."""
    return {
        "beam theta' q q'": rho * l / 105 * thd
        * ((78 * q1 - 11 * l * q2) * qd1 + (-11 * l * q1 + 2 * l**2 * q2) * qd2),
        "gravity": -rho * l / 12 * g * (6 * l * C + (-6 * q1 + l * q2) * S)
        - m * g * (u * C + ((-3 * u**2 / l**2 + 2 * u**3 / l**3) * q1 + (u**2 / l - u**3 / l**2) * q2) * S),
        # As printed: "-6 u^2/L^2 + 6 u^2/L^3" and "(2 u/L + 3 u^2/L^2)".
        "m u'^2": -m * ud**2 * ((-6 * u**2 / l**2 + 6 * u**2 / l**3) * q1 + (2 * u / l + 3 * u**2 / l**2) * q2),
        "m u' q' (no theta')": -m * ud
        * ((6 * u**2 / l**2 - 6 * u**3 / l**3) * qd1 + (-2 * u**2 / l + 3 * u**3 / l**2) * qd2),
    }


def truncated(eom):
    out = dict(eom)
    out["mass"] = eom["mass"].applyfunc(d.truncate_elastic)
    out["rhs"] = eom["rhs"].applyfunc(d.truncate_elastic)
    return out


def lambda_min_fn(mass):
    args = list(d.PARAMS) + list(d.COORDS)
    f = sp.lambdify(args, mass.tolist(), modules="mpmath")

    def lam(param, q):
        a = [mp.mpf(param[k]) for k in d.PARAM_NAMES] + [mp.mpf(x) for x in q]
        ev = mp.eigsy(mp.matrix(f(*a)), eigvals_only=True)
        return min(ev)

    return lam


def first_crossing(lam, param, u_frac, slope_ratio, q_max=1000.0):
    """Smallest q1/l > 0 with lambda_min <= 0 (q2 = slope_ratio * q1 / l), or None."""
    length = param["l"]

    def at(a):
        return lam(param, [a * length, slope_ratio * a, u_frac * length, 0.0])

    grid = [0.0] + [10 ** (k / 20) for k in range(-60, int(20 * math.log10(q_max)) + 1)]
    prev = grid[0]
    for a in grid[1:]:
        if at(a) <= 0:
            lo, hi = prev, a
            for _ in range(60):
                mid = (lo + hi) / 2
                lo, hi = (lo, mid) if at(mid) <= 0 else (mid, hi)
            return hi
        prev = a
    return None


def float_model(eom):
    args = list(d.PARAMS) + list(d.COORDS) + list(d.VELS) + list(d.INPUTS)
    fm = sp.lambdify(args, eom["mass"].tolist(), modules="math")
    fk = sp.lambdify(args, eom["stiffness"].tolist(), modules="math")
    fr = sp.lambdify(args, list(eom["rhs"]), modules="math")
    return fm, fk, fr


def solve4(a, b):
    """Gaussian elimination with partial pivoting on a 4x4 system."""
    n = 4
    a = [row[:] + [b[i]] for i, row in enumerate(a)]
    for c in range(n):
        piv = max(range(c, n), key=lambda i: abs(a[i][c]))
        a[c], a[piv] = a[piv], a[c]
        for i in range(c + 1, n):
            f = a[i][c] / a[c][c]
            for j in range(c, n + 1):
                a[i][j] -= f * a[c][j]
    x = [0.0] * n
    for i in reversed(range(n)):
        x[i] = (a[i][n] - sum(a[i][j] * x[j] for j in range(i + 1, n))) / a[i][i]
    return x


def energy_drift(model, energy, param, q0, qd0, t_end, dt):
    fm, fk, fr = model
    p = [param[k] for k in d.PARAM_NAMES]
    inp = [0.0, 0.0]

    def accel(q, qd):
        a = p + q + qd + inp
        mm, kk, rr = fm(*a), fk(*a), fr(*a)
        rhs = [rr[i] - sum(kk[i][j] * q[j] for j in range(4)) for i in range(4)]
        return solve4(mm, rhs)

    q, qd = list(q0), list(qd0)
    e0 = energy(*(p + q + qd + inp))
    steps = int(round(t_end / dt))
    for _ in range(steps):
        k1q, k1v = qd, accel(q, qd)
        q2_ = [q[i] + dt / 2 * k1q[i] for i in range(4)]
        v2 = [qd[i] + dt / 2 * k1v[i] for i in range(4)]
        k2q, k2v = v2, accel(q2_, v2)
        q3 = [q[i] + dt / 2 * k2q[i] for i in range(4)]
        v3 = [qd[i] + dt / 2 * k2v[i] for i in range(4)]
        k3q, k3v = v3, accel(q3, v3)
        q4 = [q[i] + dt * k3q[i] for i in range(4)]
        v4 = [qd[i] + dt * k3v[i] for i in range(4)]
        k4q, k4v = v4, accel(q4, v4)
        q = [q[i] + dt / 6 * (k1q[i] + 2 * k2q[i] + 2 * k3q[i] + k4q[i]) for i in range(4)]
        qd = [qd[i] + dt / 6 * (k1v[i] + 2 * k2v[i] + 2 * k3v[i] + k4v[i]) for i in range(4)]
    e1 = energy(*(p + q + qd + inp))
    return (e1 - e0) / abs(e0), q


def main():
    eoms = {v: d.derive(v) for v in d.VARIANTS}
    exact, seed = eoms["beam_particle"], eoms["beam_particle_seed"]

    print("== 1. printed entry minus derivation ==")
    printed = printed_entries()
    repaired = repaired_entries(printed)
    for name, expr in printed.items():
        print(f"{name}:")
        print(f"  printed - seed  = {show(expr - derived_entry(seed, name))}")
        print(f"  printed - exact = {show(expr - derived_entry(exact, name))}")
        if repaired[name] is not expr:
            print(f"  repaired - seed = {show(repaired[name] - derived_entry(seed, name))}")
    for name in ("m13", "m23", "m33", "m34"):
        print(f"exact {name} = {sp.factor(derived_entry(exact, name))}")
    others = [
        (i, j) for i in range(4) for j in range(4) if (i, j) not in ((0, 0), (0, 1), (1, 0), (1, 1))
    ]
    print("other k entries all zero (both):", all(e["stiffness"][i, j] == 0 for e in eoms.values() for i, j in others))

    print("\n== r4 by groups (seed derivation, printed legible pieces) ==")
    pieces = r4_pieces(seed["rhs"][3])
    pieces_exact = r4_pieces(exact["rhs"][3])
    legible = printed_r4_pieces()
    for key, expr in pieces.items():
        print(f"{key}:")
        print(f"  seed  = {show(expr)}")
        print(f"  exact - seed = {show(pieces_exact[key] - expr)}")
        if key in legible:
            print(f"  printed - seed = {show(legible[key] - expr)}")
    # Repairs: exponent typo u^2 -> u in the q1 term, sign typo in the q2 term.
    fixed = -m * ud**2 * ((-6 * u / l**2 + 6 * u**2 / l**3) * q1 + (2 * u / l - 3 * u**2 / l**2) * q2)
    print("repaired m u'^2 - seed =", show(fixed - pieces["m u'^2"]))
    fixed = -rho * l / 105 * thd * ((78 * q1 - 11 * l * q2) * qd1 + (-11 * l * q1 + 2 * l**2 * q2) * qd2)
    print("repaired (sign) beam theta' q q' - seed =", show(fixed - pieces["beam theta' q q'"]))
    # Legible q1 q2 and q2^2 coefficients of the theta' u' group, in the -m {2 u' theta' [..]} reading.
    group = sp.Poly(pieces["m theta' u' q q"], q1, q2)
    print_q1q2 = -2 * m * thd * ud * (-12 * u**3 / l**3 + 25 * u**4 / l**4 - 12 * u**5 / l**5)
    print_q2q2 = -2 * m * thd * ud * (2 * u**3 / l**2 - 5 * u**4 / l**3 + 3 * u**5 / l**4)
    print(f"theta' u' group, printed - seed: q1 q2 coeff {show(print_q1q2 - group.coeff_monomial(q1 * q2))}, "
          f"q2^2 coeff {show(print_q2q2 - group.coeff_monomial(q2**2))}")
    # theta' q q' group: seed = -2 m theta' w w_t (the q'1 bracket printed with N1 N2 on q1 is garbled).
    n1_, n2_ = 3 * (u / l)**2 - 2 * (u / l)**3, l * ((u / l)**3 - (u / l)**2)
    ww = (n1_ * q1 + n2_ * q2) * (n1_ * qd1 + n2_ * qd2)
    print("theta' q q' group + 2 m theta' w w_t =", show(pieces["m theta' q q'"] + 2 * m * thd * ww))

    print("\n== compact forms (checked) ==")
    s = u / l
    n1, n2 = 3 * s**2 - 2 * s**3, l * (s**3 - s**2)
    n1x, n2x = sp.diff(n1, u), sp.diff(n2, u)
    n1xx, n2xx = sp.diff(n1x, u), sp.diff(n2x, u)
    w, wx, wxx = n1 * q1 + n2 * q2, n1x * q1 + n2x * q2, n1xx * q1 + n2xx * q2
    wt, wxt = n1 * qd1 + n2 * qd2, n1x * qd1 + n2x * qd2
    cx = -2 * thd * (wt + wx * ud) - thd**2 * u
    cy = ud * (2 * wxt + wxx * ud + 2 * thd) - thd**2 * w
    e11, e12, e22 = sp.Rational(13, 35) * l, -sp.Rational(11, 210) * l**2, l**3 / 105
    eq1, eq2 = e11 * q1 + e12 * q2, e12 * q1 + e22 * q2
    compact_exact = [
        rho * thd**2 * eq1 - m * n1 * (cy + g * C) - rho * g * C * l / 2,
        rho * thd**2 * eq2 - m * n2 * (cy + g * C) + rho * g * C * l**2 / 12,
        d.F - m * cx - m * wx * cy - m * g * (S + C * wx),
        d.TAU - 2 * rho * thd * (qd1 * eq1 + qd2 * eq2) + m * w * cx - m * u * cy
        - m * g * (C * u - S * w) - rho * g * (C * l**2 / 2 - S * (l * q1 / 2 - l**2 * q2 / 12)),
    ]
    for i, e in enumerate(compact_exact):
        print(f"exact r{i+1} compact form - derivation = {show(e - exact['rhs'][i])}")
    # Seed kinematics: the lateral velocity lacks wx*ud, the rest is the same bookkeeping.
    cy_seed_1 = ud * (n1x * wt + n1 * wxt + (n1x * u + 2 * n1) * thd)  # appears with -m in r1
    compact_seed_r1 = rho * thd**2 * eq1 - m * cy_seed_1 + m * thd**2 * n1 * w - g * C * (rho * l / 2 + m * n1)
    compact_seed = [
        compact_seed_r1,
        rho * thd**2 * eq2
        - m * ud * (n2x * wt + n2 * wxt + (n2x * u + 2 * n2) * thd)
        + m * thd**2 * n2 * w
        - g * C * (-rho * l**2 / 12 + m * n2),
        d.F + m * (thd**2 * (u + w * wx) + thd * (2 * wt + u * wxt) + wt * wxt) - m * g * (S + C * wx),
        d.TAU - 2 * rho * thd * (qd1 * eq1 + qd2 * eq2)
        + m * (wx * ud**2 - u * ud * wxt - 2 * thd * w * (wt + wx * ud) - 2 * thd * u * ud)
        - m * g * (C * u - S * w) - rho * g * (C * l**2 / 2 - S * (l * q1 / 2 - l**2 * q2 / 12)),
    ]
    for i, e in enumerate(compact_seed):
        print(f"seed r{i+1} compact form - derivation = {show(e - seed['rhs'][i])}")

    print("\n== 2. smallest eigenvalue of M (rho_a=0.5, ei=20, l=1, m=0.1, g=9.81) ==")
    lams = {}
    for v, e in eoms.items():
        lams[(v, "full")] = lambda_min_fn(e["mass"])
        lams[(v, "trunc")] = lambda_min_fn(e["mass"].applyfunc(d.truncate_elastic))
    realistic = {"rho_a": 0.5, "ei": 20.0, "l": 1.0, "m": 0.1, "g": 9.81}
    heavy = {"rho_a": 3.7, "ei": 0.85, "l": 2.3, "m": 4.1, "g": 1.62}
    cols = [(v, k) for v in d.VARIANTS for k in ("full", "trunc")]
    for u_frac, ratio in ((0.5, 0.0), (0.5, 1.5), (1.0, 1.5)):
        print(f"u = {u_frac} l, q2 = {ratio} q1/l")
        print("  q1/l | " + " | ".join(f"{v[13:] or 'exact'} {k}" for v, k in cols))
        for a in (0.0, 0.05, 0.1, 0.2, 0.5, 1.0, 2.0, 5.0):
            q = [a, ratio * a, u_frac, 0.0]
            vals = [lams[c](realistic, q) for c in cols]
            print(f"  {a:4} | " + " | ".join(mp.nstr(x, 4) for x in vals))
    for name, param in (("realistic", realistic), ("heavy particle", heavy)):
        for u_frac, ratio in ((0.5, 0.0), (0.5, 1.5), (1.0, 1.5), (0.8, 1.5)):
            crossings = [first_crossing(lams[c], param, u_frac, ratio) for c in cols]
            text = ", ".join(
                f"{v[13:] or 'exact'} {k}: {'none' if x is None else f'{x:.4g}'}"
                for (v, k), x in zip(cols, crossings)
            )
            print(f"{name}, u = {u_frac} l, q2 = {ratio} q1/l: first q1/l with lambda_min <= 0: {text}")

    # g = 0 keeps the free beam spinning instead of falling, so the particle stays on it.
    print("\n== 3. energy drift of free motion, 1.5 s, realistic parameters with g = 0 ==")
    q0, qd0 = [0.05, 0.075, 0.2, 0.0], [0.0, 0.0, 0.0, 1.0]
    spinning = dict(realistic, g=0.0)
    args = list(d.PARAMS) + list(d.COORDS) + list(d.VELS) + list(d.INPUTS)
    for v, e in eoms.items():
        energy = sp.lambdify(args, e["kinetic"] + e["potential"], modules="math")
        for kind, model_eom in (("full", e), ("trunc", truncated(e))):
            model = float_model(model_eom)
            out = []
            for dt in (2e-4, 1e-4):
                drift, qend = energy_drift(model, energy, spinning, q0, qd0, 1.5, dt)
                out.append(f"dt={dt:g}: {drift:+.3e}")
            print(f"{v} {kind}: relative energy change " + ", ".join(out) + f" (u_end = {qend[2]:.3f})")


if __name__ == "__main__":
    main()
