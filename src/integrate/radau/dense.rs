//! The collocation polynomials: dense output for the output grid and events, and the
//! predictor of the next step.

use super::Radau;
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
}
