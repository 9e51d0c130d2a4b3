//! Dense output and the predictor.
//!
//! The collocation polynomial of a step is only of the stage order, 3: its error inside the
//! step is `O(h^4)`, the size of the embedded error estimate, which RADAU5 measures against
//! `0.1 rtol^(2/3)`, well above `rtol` at tight tolerances (46 `rtol` at `rtol = 1e-8`). The
//! output grid and events therefore read the quintic Hermite interpolant of `q` through `q`,
//! `q'` and `q''` at both ends of the step, whose values there are of the method's order 5
//! (`q'` is its derivative); the collocation polynomial of `q'` still extrapolates the next
//! step's stage accelerations, where its accuracy only costs Newton iterations.

use super::{Radau, State};
use crate::dynamics::SecondOrderSystem;
use crate::model::{Allocator, DefaultAllocator, Dim};

impl<D: Dim> Radau<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// The predictor: the stage accelerations from the last step's collocation polynomial,
    /// extrapolated (the start's acceleration before any step).
    #[allow(clippy::needless_range_loop)] // one index across the polynomial's four vectors
    pub(super) fn predict(&mut self, h: f64) {
        let w = &mut self.work;
        if !self.has_poly || self.first {
            for x in &mut w.x {
                x.copy_from(&self.acc);
            }
            return;
        }
        let h_old = self.state.t - self.prev.t;
        let c = self.tab.c;
        for i in 0..3 {
            let s = 1.0 + c[i] * h / h_old;
            let d = &self.poly_v;
            for k in 0..w.x[i].len() {
                let u2 = d[2][k] + (s - c[1]) * d[3][k];
                let u1 = d[1][k] + (s - c[0]) * u2;
                let du1 = u2 + (s - c[0]) * d[3][k];
                w.x[i][k] = (u1 + s * du1) / h_old;
            }
        }
    }

    /// The collocation polynomials of the accepted step (stages in `work`) in Newton form.
    pub(super) fn store_polynomials(&mut self) {
        let c = [0.0, self.tab.c[0], self.tab.c[1], 1.0];
        let w = &self.work;
        for (poly, start, stage) in [
            (&mut self.poly_q, &self.state.q, &w.q),
            (&mut self.poly_v, &self.state.qd, &w.v),
        ] {
            for k in 0..start.len() {
                let mut y = [start[k], stage[0][k], stage[1][k], stage[2][k]];
                // Divided differences in place.
                for level in 1..4 {
                    for i in (level..4).rev() {
                        y[i] = (y[i] - y[i - 1]) / (c[i] - c[i - level]);
                    }
                }
                for (p, v) in poly.iter_mut().zip(y) {
                    p[k] = v;
                }
            }
        }
        self.has_poly = true;
    }

    /// The state at `t` in the last step (`prev` to `state`) by the quintic Hermite
    /// interpolant of `q` through `(q, q', q'')` at both ends, and its derivative for `q'`.
    pub(super) fn hermite_into(&self, t: f64, out: &mut State<D>) {
        let h = self.state.t - self.prev.t;
        if h <= 0.0 || !self.has_poly {
            out.copy_from(&self.state);
            return;
        }
        let s = (t - self.prev.t) / h;
        let (s2, s3) = (s * s, s * s * s);
        let (s4, s5) = (s3 * s, s3 * s2);
        // The basis on s in [0, 1] for q0, h v0, h^2 a0, q1, h v1, h^2 a1, and its derivative.
        let p = [
            1.0 - 10.0 * s3 + 15.0 * s4 - 6.0 * s5,
            s - 6.0 * s3 + 8.0 * s4 - 3.0 * s5,
            0.5 * (s2 - 3.0 * s3 + 3.0 * s4 - s5),
            10.0 * s3 - 15.0 * s4 + 6.0 * s5,
            -4.0 * s3 + 7.0 * s4 - 3.0 * s5,
            0.5 * (s3 - 2.0 * s4 + s5),
        ];
        let d = [
            -30.0 * s2 + 60.0 * s3 - 30.0 * s4,
            1.0 - 18.0 * s2 + 32.0 * s3 - 15.0 * s4,
            0.5 * (2.0 * s - 9.0 * s2 + 12.0 * s3 - 5.0 * s4),
            30.0 * s2 - 60.0 * s3 + 30.0 * s4,
            -12.0 * s2 + 28.0 * s3 - 15.0 * s4,
            0.5 * (3.0 * s2 - 8.0 * s3 + 5.0 * s4),
        ];
        let (a, b) = (&self.prev, &self.state);
        out.t = t;
        for k in 0..out.q.len() {
            let y = [
                a.q[k],
                h * a.qd[k],
                h * h * self.prev_acc[k],
                b.q[k],
                h * b.qd[k],
                h * h * self.acc[k],
            ];
            out.q[k] = (0..6).map(|i| p[i] * y[i]).sum();
            out.qd[k] = (0..6).map(|i| d[i] * y[i]).sum::<f64>() / h;
        }
    }
}

impl<D: Dim> Radau<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// When the converged step of size `h` (stages in `work`) ends in another mesh element
    /// than it starts in, the shorter step that ends just before the node, located on the
    /// step's collocation polynomial of `q`: `r` jumps at a node (the shape functions' second
    /// derivative does), and a step across it collocates two right-hand sides, so its order
    /// and its estimate fail and it is rejected, often several times. `None` when the element
    /// does not change, or changes within the step's first millionth (the step starts on the
    /// node).
    pub(super) fn landing<S: SecondOrderSystem<D>>(&mut self, sys: &S, h: f64) -> Option<f64> {
        let start = sys.element(&self.state.q);
        if sys.element(&self.work.q[2]) == start {
            return None;
        }
        let c = [0.0, self.tab.c[0], self.tab.c[1], 1.0];
        let (mut lo, mut hi) = (0.0, 1.0);
        while hi - lo > 1e-9 {
            let s: f64 = 0.5 * (lo + hi);
            // Lagrange weights of the nodes 0, c1, c2, 1 at s.
            let weight = |j: usize| {
                (0..4)
                    .filter(|&m| m != j)
                    .map(|m| (s - c[m]) / (c[j] - c[m]))
                    .product::<f64>()
            };
            let l = [weight(0), weight(1), weight(2), weight(3)];
            let w = &mut self.work;
            let q0 = &self.state.q;
            for k in 0..q0.len() {
                w.shifted[k] =
                    l[0] * q0[k] + l[1] * w.q[0][k] + l[2] * w.q[1][k] + l[3] * w.q[2][k];
            }
            if sys.element(&self.work.shifted) == start {
                lo = s;
            } else {
                hi = s;
            }
        }
        (lo > 1e-6).then_some(lo * h)
    }
}
