"""Natural frequencies of a uniform clamped-free beam with a point mass at its tip.

The Euler-Bernoulli frequency equation (tip mass M, no rotary inertia, mu = M / (rho A l)):

    1 + cos(b) cosh(b) + mu b (cos(b) sinh(b) - sin(b) cosh(b)) = 0,   omega = b^2 sqrt(EI / (rho A l^4))

solved by bisection between sign changes on a fine grid. Usage:
python3 tip_mass_frequencies.py RHO_A EI L M_TIP [COUNT]
"""
import math
import sys


def frequency_equation(b, mu):
    return 1 + math.cos(b) * math.cosh(b) + mu * b * (math.cos(b) * math.sinh(b) - math.sin(b) * math.cosh(b))


def roots(mu, count):
    found, step, b = [], 1e-3, 1e-3
    while len(found) < count:
        lo, hi = b, b + step
        if frequency_equation(lo, mu) * frequency_equation(hi, mu) < 0:
            for _ in range(200):
                mid = 0.5 * (lo + hi)
                if frequency_equation(lo, mu) * frequency_equation(mid, mu) <= 0:
                    hi = mid
                else:
                    lo = mid
            found.append(0.5 * (lo + hi))
        b += step
    return found


def main():
    rho_a, ei, l, m_tip = (float(v) for v in sys.argv[1:5])
    count = int(sys.argv[5]) if len(sys.argv) > 5 else 2
    mu = m_tip / (rho_a * l)
    print(f"clamped-free beam with a tip mass, mu = {mu:.6f}")
    for k, b in enumerate(roots(mu, count), start=1):
        omega = b * b * math.sqrt(ei / (rho_a * l**4))
        print(f"  mode {k}: beta l = {b:.6f}, omega = {omega:.6f} rad/s")


main()
