"""Errors of a 64-element slew run against a reference, judged three ways.

usage: python3 modal_error.py REF.csv RUN.csv...   (CSV files of `flexlink simulate`)

1. `q` (`q'`): the largest difference over the output points and the coordinates, relative to
   each coordinate's largest magnitude in the reference (docs/integrators.md's measure).
2. band: the same, after removing from the difference of (theta, q1..q128) its components on
   the modes above `WC` rad/s of the linearised arm (hub angle and beam, at the start, with the
   PD law's stiffness 0.8 N m/rad on theta): the 64-element mesh's modes above 1e5 rad/s are more
   than 1 % off the converged beam's frequencies (54 % at the top).
3. energy: sqrt of the error's energy (kinetic + strain, modal) over the reference's, largest over
   the output points, all modes and modes below WC.
"""
import csv, sys
import numpy as np, scipy.linalg as sl
N = 64; H = 1 / N; RHO, EI, L, MP, U0 = 0.5, 20.0, 1.0, 0.1, 0.2
WC = 1e5
def shape(x):
    e = min(int(x / H), N - 1); xi = (x - e * H) / H
    v = np.zeros(2 * N + 2)
    v[2*e:2*e+4] = [1-3*xi**2+2*xi**3, H*(xi-2*xi**2+xi**3), 3*xi**2-2*xi**3, H*(-xi**2+xi**3)]
    return v[2:]
def arm():
    me = RHO*H/420*np.array([[156,22*H,54,-13*H],[22*H,4*H*H,13*H,-3*H*H],[54,13*H,156,-22*H],[-13*H,-3*H*H,-22*H,4*H*H]])
    ke = EI/H**3*np.array([[12,6*H,-12,6*H],[6*H,4*H*H,-6*H,2*H*H],[-12,-6*H,12,-6*H],[6*H,2*H*H,-6*H,4*H*H]])
    n = 2*N + 2; mb = np.zeros((n, n)); kb = np.zeros((n, n))
    for e in range(N):
        i = slice(2*e, 2*e+4); mb[i, i] += me; kb[i, i] += ke
    mb, kb = mb[2:, 2:], kb[2:, 2:]
    p = shape(U0); mb += MP*np.outer(p, p)
    c = MP*U0*p; gx, gw = np.polynomial.legendre.leggauss(6)
    for e in range(N):
        for xg, wg in zip(gx, gw):
            x = e*H + (xg+1)/2*H; c += RHO*x*shape(x)*wg*H/2
    m = np.zeros((2*N+1, 2*N+1)); k = np.zeros_like(m)
    m[1:, 1:] = mb; k[1:, 1:] = kb; m[0, 0] = RHO*L**3/3 + MP*U0**2; m[0, 1:] = m[1:, 0] = c; k[0, 0] = 0.8
    w2, P = sl.eigh(k, m)
    return m, np.sqrt(np.abs(w2)), P
M, W, P = arm()
def load(path):
    with open(path) as f:
        rows = list(csv.reader(l for l in f if not l.startswith('#')))
    d = np.array([[float(x) for x in r] for r in rows[1:]])
    return {h: d[:, i] for i, h in enumerate(rows[0])}
def coords(d):
    names = ['theta'] + [f'q{i}' for i in range(1, 2*N+1)]
    return np.stack([d[n] for n in names], 1), np.stack([d[n + '_dot'] for n in names], 1), d['u'], d['u_dot']
def report(ref, run):
    Q, V, u, ud = coords(ref); q, v, uu, uud = coords(run); n = min(len(Q), len(q))
    Q, V, q, v = Q[:n], V[:n], q[:n], v[:n]
    sq = np.max(np.abs(Q), 0); sv = np.max(np.abs(V), 0)
    eq, ev = q - Q, v - V
    worst = lambda e, s: np.max(np.abs(e) / s)
    uq = np.max(np.abs(uu[:n]-u[:n]))/np.max(np.abs(u)); uv = np.max(np.abs(uud[:n]-ud[:n]))/np.max(np.abs(ud))
    low = W < WC; Pi = np.linalg.inv(P)   # modal coordinates: eta = P^-1 x
    bq = (eq @ Pi.T)[:, low] @ P[:, low].T; bv = (ev @ Pi.T)[:, low] @ P[:, low].T
    energy = lambda e, ed, s: 0.5*(((e@Pi.T)[:, s]*W[s])**2 + ((ed@Pi.T)[:, s])**2).sum(1)
    all_ = np.ones_like(low); er = energy(Q - Q[0], V, all_).max()
    return dict(q=max(worst(eq, sq), uq), v=max(worst(ev, sv), uv), bq=max(worst(bq, sq), uq), bv=max(worst(bv, sv), uv),
                e=np.sqrt(energy(eq, ev, all_).max()/er), be=np.sqrt(energy(eq, ev, low).max()/er))
if __name__ == '__main__':
    ref = load(sys.argv[1])
    print('%-28s %-20s %-20s %-19s' % ('run', 'q (q\')', 'band q (q\')', 'energy all, band'))
    for p in sys.argv[2:]:
        r = report(ref, load(p))
        print('%-28s %.1e (%.1e)    %.1e (%.1e)    %.1e, %.1e' % (p.split('/')[-1], r['q'], r['v'], r['bq'], r['bv'], r['e'], r['be']))
