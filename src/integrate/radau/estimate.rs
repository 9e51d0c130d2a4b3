//! RADAU5's error estimate, adapted to the second-order form.

use super::{Radau, State};
use crate::dynamics::{DynamicsError, SecondOrderSystem};
use crate::linalg::Factorization;
use crate::model::{Allocator, DefaultAllocator, Dim};

impl<D: Dim> Radau<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// RADAU5's error estimate of the converged step `h` (stages in `work`), in the norm of
    /// the tolerances; `refine` evaluates `f` once more at the estimate, as RADAU5 does on the
    /// first step and after a rejection, to tame the estimate on stiff components.
    pub(super) fn error<S: SecondOrderSystem<D>>(
        &mut self,
        sys: &mut S,
        h: f64,
        refine: bool,
    ) -> Result<f64, DynamicsError> {
        // g = f(y0) + sum d_i Z_i / h, split into its q and q' parts.
        self.embedded(h, false);
        self.filter();
        let mut err = self.norm(&self.work.eq, &self.work.ev, self.v_weight);
        if refine && err >= 1.0 {
            let (State { t, q, qd }, w) = (&self.state, &mut self.work);
            w.shifted.copy_from(q);
            w.shifted += &w.eq;
            w.f2.copy_from(qd);
            w.f2 += &w.ev;
            sys.acceleration(*t, &w.shifted, &w.f2, &mut w.tmp)?;
            self.stats.evaluations += 1;
            self.embedded(h, true);
            self.filter();
            err = self.norm(&self.work.eq, &self.work.ev, self.v_weight);
        }
        Ok(err)
    }

    /// `g = f(y) + sum d_i Z_i / h` into `work.gq`, `work.gv`, with `f(y)` at the start, or
    /// (`shifted`) the velocity in `work.f2` and the acceleration in `work.tmp`.
    pub(super) fn embedded(&mut self, h: f64, shifted: bool) {
        let d = self.tab.d;
        let (State { q, qd, .. }, w) = (&self.state, &mut self.work);
        for k in 0..q.len() {
            let zq = [w.q[0][k] - q[k], w.q[1][k] - q[k], w.q[2][k] - q[k]];
            let zv = [w.v[0][k] - qd[k], w.v[1][k] - qd[k], w.v[2][k] - qd[k]];
            let (fq, fv) = if shifted {
                (w.f2[k], w.tmp[k])
            } else {
                (qd[k], self.acc[k])
            };
            w.gq[k] = fq + (d[0] * zq[0] + d[1] * zq[1] + d[2] * zq[2]) / h;
            w.gv[k] = fv + (d[0] * zv[0] + d[1] * zv[1] + d[2] * zv[2]) / h;
        }
    }

    /// `(eq, ev) = (fac I - J)^-1 (gq, gv)` with `fac = gamma / h` and `J` the first-order
    /// Jacobian `[[0, I], [M^-1 (-K_t), M^-1 C]]`: `E1 eq = M (gv / fac + gq) / fac -
    /// C gq / fac^2` with the real Newton matrix `E1 = M + K_t / fac^2 - C / fac`, then
    /// `ev = fac eq - gq`.
    pub(super) fn filter(&mut self) {
        let (w, b) = (&mut self.work, &self.blocks);
        let fac = 1.0 / (self.factored.unwrap_or(0.0) * self.tab.l_real);
        w.tmp.copy_from(&w.gv);
        w.tmp /= fac;
        w.tmp += &w.gq;
        b.mass_damping((1.0 / fac, &w.tmp), (-1.0 / (fac * fac), &w.gq), &mut w.eq);
        self.real.solve_in_place(&mut w.eq);
        for k in 0..w.eq.len() {
            w.ev[k] = fac * w.eq[k] - w.gq[k];
        }
    }
}
