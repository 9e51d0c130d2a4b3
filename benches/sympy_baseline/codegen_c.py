#!/usr/bin/env python3
"""SymPy-C baseline: the exact beam-particle model (upper triangle of M, and r) as C.

One `sympy.cse` over all 14 outputs, printed with `sympy.ccode` in two variants:
  expanded  integer powers written as repeated multiplications (x*x*x)
  pow       integer powers left as pow(x, n) calls, as plain ccode prints them
Both share one signature:
  void NAME(const double p[5], const double q[4], const double qd[4], const double in[2],
            double m_out[10], double r_out[4]);
with p = (rho_a, ei, l, m, g), q = (q1, q2, u, theta), in = (tau, f), and m the row-major
upper triangle (m_out) m11 m12 m13 m14 m22 m23 m24 m33 m34 m44.

Also writes ref_cases.h (the exact-kinematics reference JSON as C arrays) so the harness can
check the emitted code before timing it, and prints the operation counts after cse.

Usage: python3 codegen_c.py OUT_DIR
"""

import json
import os
import sys
import time

import sympy as sp
from sympy.codegen.rewriting import create_expand_pow_optimization

import derive as d

KERNELS = {"expanded": "beam_particle_expanded", "pow": "beam_particle_pow"}


def outputs(eom):
    upper = [eom["mass"][i, j] for i in range(4) for j in range(i, 4)]
    return upper + list(eom["rhs"])


class OpCount:
    """Floating-point operations as the printed C performs them (constants folded)."""

    def __init__(self, expand_powers):
        self.expand_powers = expand_powers
        self.adds = self.muls = self.divs = self.calls = 0

    def total(self):
        return self.adds + self.muls + self.divs + self.calls

    def power(self, exponent):
        """Cost of base**exponent for a positive integer exponent."""
        if exponent == 1:
            return
        if self.expand_powers:
            self.muls += exponent - 1
        else:
            self.calls += 1

    def visit(self, e):
        if e.is_Atom:
            return
        if e.is_Add:
            self.adds += len(e.args) - 1
            for a in e.args:
                self.visit(a)
        elif e.is_Mul:
            coeff, factors = e.as_coeff_mul()
            num, den = [], []
            for f in factors:
                if f.is_Pow and f.exp.is_Integer and f.exp < 0:
                    den.append(f.base**-f.exp)
                else:
                    num.append(f)
            if abs(coeff) != 1:
                num.append(sp.Integer(2))  # a folded constant factor costs one multiply
            self.muls += max(len(num) - 1, 0) + max(len(den) - 1, 0)
            if den:
                self.divs += 1
            for f in num + den:
                self.visit(f)
        elif e.is_Pow and e.exp.is_Integer:
            if e.exp < 0:
                # Printed as 1.0/(b*b*..) when expanded, as one pow(b, -k) call otherwise.
                if self.expand_powers or e.exp == -1:
                    self.divs += 1
                    self.power(int(-e.exp))
                else:
                    self.calls += 1
                self.visit(e.base)
            else:
                self.power(int(e.exp))
                self.visit(e.base)
        elif isinstance(e, (sp.sin, sp.cos)):
            self.calls += 1
            self.visit(e.args[0])
        else:
            raise ValueError(f"unexpected node `{e.func}` in emitted expression")


def arg_bindings():
    lines = []
    for i, s in enumerate(d.PARAMS):
        lines.append(f"    const double {s} = p[{i}];")
    for i, s in enumerate(d.COORDS):
        lines.append(f"    const double {s} = q[{i}];")
    for i, s in enumerate(d.VELS):
        lines.append(f"    const double {s} = qd[{i}];")
    for i, s in enumerate(d.INPUTS):
        lines.append(f"    const double {s} = in[{i}];")
    return lines


def emit(name, replacements, reduced, expand_powers):
    rewrite = create_expand_pow_optimization(64) if expand_powers else (lambda e: e)
    body = arg_bindings()
    for sym, expr in replacements:
        body.append(f"    const double {sym} = {sp.ccode(rewrite(expr))};")
    for k, expr in enumerate(reduced[:10]):
        body.append(f"    m_out[{k}] = {sp.ccode(rewrite(expr))};")
    for k, expr in enumerate(reduced[10:]):
        body.append(f"    r_out[{k}] = {sp.ccode(rewrite(expr))};")
    head = [
        f"/* Emitted by benches/sympy_baseline/codegen_c.py ({'powers expanded' if expand_powers else 'pow calls'}). */",
        "#include <math.h>",
        "",
        f"void {name}(const double p[5], const double q[4], const double qd[4], const double in[2],",
        "        double m_out[10], double r_out[4]) {",
    ]
    return "\n".join(head + body + ["}", ""])


def reference_header(path):
    with open(path, encoding="utf-8") as fh:
        cases = json.load(fh)
    rows = []
    for c in cases:
        p = [c["param"][k] for k in d.PARAM_NAMES]
        q = [c["q"][k] for k in d.COORD_NAMES]
        qd = [c["qd"][k] for k in d.COORD_NAMES]
        inp = [c["input"][k] for k in d.INPUT_NAMES]
        mm = c["mass_matrix"]
        upper = [mm[i][j] for i in range(4) for j in range(i, 4)]
        vals = p + q + qd + inp + upper + c["rhs"]
        rows.append("    {" + ", ".join(repr(float(v)) for v in vals) + "},")
    return "\n".join(
        [
            "/* Reference cases: p[5] q[4] qd[4] in[2] m_upper[10] r[4] (from tests/data). */",
            f"#define N_REF {len(cases)}",
            "static const double REF[N_REF][29] = {",
            *rows,
            "};",
            "",
        ]
    )


def main():
    if len(sys.argv) != 2:
        print("usage: codegen_c.py OUT_DIR", file=sys.stderr)
        sys.exit(2)
    out_dir = sys.argv[1]
    os.makedirs(out_dir, exist_ok=True)
    here = os.path.dirname(os.path.abspath(__file__))

    start = time.perf_counter()
    eom = d.derive("beam_particle")
    t_derive = time.perf_counter() - start
    exprs = outputs(eom)
    start = time.perf_counter()
    replacements, reduced = sp.cse(exprs, symbols=sp.numbered_symbols("x"))
    t_cse = time.perf_counter() - start
    print(f"derive: {t_derive:.3f} s, cse: {t_cse:.3f} s, {len(replacements)} temporaries")

    raw = OpCount(expand_powers=True)
    for e in exprs:
        raw.visit(e)
    print(
        f"before cse (powers expanded): {raw.total()} ops "
        f"(adds {raw.adds}, muls {raw.muls}, divs {raw.divs}, calls {raw.calls})"
    )
    for variant, name in KERNELS.items():
        count = OpCount(expand_powers=variant == "expanded")
        for _, e in replacements:
            count.visit(e)
        for e in reduced:
            count.visit(e)
        print(
            f"after cse ({variant}): {count.total()} ops "
            f"(adds {count.adds}, muls {count.muls}, divs {count.divs}, calls {count.calls})"
        )
        src = emit(name, replacements, reduced, expand_powers=variant == "expanded")
        with open(os.path.join(out_dir, f"kernel_{variant}.c"), "w", encoding="utf-8") as fh:
            fh.write(src)
    ref = os.path.join(here, "..", "..", "tests", "data", "beam_particle_reference.json")
    with open(os.path.join(out_dir, "ref_cases.h"), "w", encoding="utf-8") as fh:
        fh.write(reference_header(ref))


if __name__ == "__main__":
    main()
