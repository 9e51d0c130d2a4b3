//! The simplified Newton iteration on the stage accelerations.

use super::{Radau, State, MAX_ITERATIONS};
use crate::dynamics::{DynamicsError, SecondOrderSystem};
use crate::linalg::Factorization;
use crate::model::{Allocator, DefaultAllocator, Dim, Matrix, Vector};

/// How many units of rounding of the residual's terms an increment may carry and still count
/// as converged (HHT-alpha's rule): below that, the increments are the noise of the
/// residual's own evaluation.
const ROUNDING_UNITS: f64 = 8.0;
/// The most the rounding floor loosens Newton's tolerance, in the norm where the error
/// estimate must stay below 1: RADAU5's loosest `FNEWT`. A larger floor means the step is
/// too long for the residual's precision, and it is retried shorter.
const ROUNDING_CAP: f64 = 0.03;
/// The velocity scales are lifted to this many units of the velocities' rounding: a tolerance
/// below it cannot be met by any step size (RADAU5 refuses `rtol` below ten units of rounding
/// for the same reason), and with it Newton's floor of [`ROUNDING_UNITS`] units stays within
/// the tolerance itself.
const LIFTED_ROUNDING: f64 = ROUNDING_UNITS;

impl<D: Dim> Radau<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// The stage coordinates and velocities of the stage accelerations in `work.x`.
    pub(super) fn stages(&mut self, h: f64) {
        let (tab, w) = (&self.tab, &mut self.work);
        let State { q, qd, .. } = &self.state;
        for i in 0..3 {
            let (ci, a, a2) = (tab.c[i], tab.a[i], tab.a2[i]);
            let (qi, vi) = (&mut w.q[i], &mut w.v[i]);
            for k in 0..q.len() {
                let (x0, x1, x2) = (w.x[0][k], w.x[1][k], w.x[2][k]);
                vi[k] = qd[k] + h * (a[0] * x0 + a[1] * x1 + a[2] * x2);
                qi[k] = q[k] + ci * h * qd[k] + h * h * (a2[0] * x0 + a2[1] * x1 + a2[2] * x2);
            }
        }
    }

    /// The weighted root mean square of `(dq, v_weight dv)` against the tolerances at the
    /// start.
    pub(super) fn norm(&self, dq: &Vector<D>, dv: &Vector<D>, v_weight: f64) -> f64 {
        let q = &self.state.q;
        let mut sum = 0.0;
        for k in 0..q.len() {
            let sq = self.atol + self.rtol * q[k].abs();
            let sv = self.velocity_scale(k);
            sum += (dq[k] / sq).powi(2) + (v_weight * dv[k] / sv).powi(2);
        }
        (sum / (2 * q.len()).max(1) as f64).sqrt()
    }

    /// The rounding of coordinate `k`'s velocity, `eps |q_k| w_k`: a coordinate is carried to
    /// `eps |q_k|`, and a velocity of a mode of frequency `w` is determined no better than its
    /// displacement times `w` (the residual's `K q` moves by `K` times the coordinates'
    /// rounding, which Newton turns into `w` times it in the velocities).
    pub(super) fn velocity_rounding(&self, k: usize) -> f64 {
        f64::EPSILON * self.state.q[k].abs() * self.frequency[k]
    }

    /// The scale of coordinate `k`'s velocity errors: `atol + rtol |q'_k|`, lifted where that
    /// is below what the arithmetic carries ([`LIFTED_ROUNDING`] units of
    /// [`Radau::velocity_rounding`]), so that Newton's increments can get below the
    /// tolerance.
    pub(super) fn velocity_scale(&self, k: usize) -> f64 {
        let asked = self.atol + self.rtol * self.state.qd[k].abs();
        asked.max(LIFTED_ROUNDING * self.velocity_rounding(k))
    }

    /// Whether some velocity's scale is lifted above the tolerance asked for.
    pub(super) fn velocity_tolerance_lifted(&self) -> bool {
        let State { q, qd, .. } = &self.state;
        (0..q.len()).any(|k| {
            self.atol + self.rtol * qd[k].abs() < LIFTED_ROUNDING * self.velocity_rounding(k)
        })
    }

    /// [`ROUNDING_UNITS`] units of the state's own rounding (`eps |q|` in the coordinates,
    /// [`Radau::velocity_rounding`] in the velocities) in Newton's norm: increments that size
    /// are as small as the arithmetic makes them. The velocity scales' lift keeps it below 1.
    fn attainable(&self) -> f64 {
        let q = &self.state.q;
        let mut sum = 0.0;
        for k in 0..q.len() {
            let dq = ROUNDING_UNITS * f64::EPSILON * q[k].abs();
            let dv = ROUNDING_UNITS * self.velocity_rounding(k);
            let sq = self.atol + self.rtol * q[k].abs();
            sum += (dq / sq).powi(2) + (self.v_weight * dv / self.velocity_scale(k)).powi(2);
        }
        (sum / (2 * q.len()).max(1) as f64).sqrt()
    }

    /// The Newton increments of the stage accelerations for the residuals in `work.r`, into
    /// `work.r`, and the increments of the last stage's coordinates and velocities into
    /// `work.eq`, `work.ev`: `W = -(T^-1 (x) I) R`, the real and complex block solves, then
    /// `dX = (T (x) I) W`.
    fn increment(&mut self, h: f64) {
        let w = &mut self.work;
        let ti = self.tab.ti;
        for k in 0..w.r[0].len() {
            let (r0, r1, r2) = (w.r[0][k], w.r[1][k], w.r[2][k]);
            for (j, row) in ti.iter().enumerate() {
                w.w[j][k] = -(row[0] * r0 + row[1] * r1 + row[2] * r2);
            }
        }
        self.real.solve_in_place(&mut w.w[0]);
        let [_, w1, w2] = &mut w.w;
        self.complex.solve_in_place(w1, w2);
        let t = self.tab.t;
        for k in 0..w.r[0].len() {
            let (y0, y1, y2) = (w.w[0][k], w.w[1][k], w.w[2][k]);
            for (i, row) in t.iter().enumerate() {
                w.r[i][k] = row[0] * y0 + row[1] * y1 + row[2] * y2;
            }
        }
        let (a, a2) = (self.tab.a[2], self.tab.a2[2]);
        for k in 0..w.r[0].len() {
            let (d0, d1, d2) = (w.r[0][k], w.r[1][k], w.r[2][k]);
            w.eq[k] = h * h * (a2[0] * d0 + a2[1] * d1 + a2[2] * d2);
            w.ev[k] = h * (a[0] * d0 + a[1] * d1 + a[2] * d2);
        }
    }

    /// The size, in Newton's norm, of the increment that [`ROUNDING_UNITS`] units of rounding
    /// of every term of the stage residuals (at the stages in `work`) would cause; zero when
    /// the system has no scale of its residual. Overwrites `work.r`, `work.w`, `work.eq`,
    /// `work.ev`.
    fn rounding_floor<S: SecondOrderSystem<D>>(
        &mut self,
        sys: &mut S,
        h: f64,
    ) -> Result<f64, DynamicsError> {
        let t0 = self.state.t;
        let w = &mut self.work;
        for i in 0..3 {
            let t = t0 + self.tab.c[i] * h;
            if !sys.residual_scale(t, &w.q[i], &w.v[i], &w.x[i], &mut w.r[i])? {
                return Ok(0.0);
            }
            w.r[i] *= ROUNDING_UNITS * f64::EPSILON;
        }
        self.stats.evaluations += 3;
        self.increment(h);
        Ok(self.norm(&self.work.eq, &self.work.ev, self.v_weight))
    }

    /// Simplified Newton iterations for step `h` from the predictor. `Ok(Ok(n))`: converged in
    /// `n` iterations; `Ok(Err(failure))`: not converging, retry with a shorter step.
    ///
    /// Converged means RADAU5's test, the increment times `theta / (1 - theta)` within
    /// `newton_tol`; or, where the iterations would be given up (increments that stopped
    /// shrinking, or shrink too slowly), an increment within the rounding of the residual's
    /// terms (up to [`ROUNDING_CAP`]) or of the state itself ([`Radau::attainable`]): on a fine
    /// mesh the velocities' round-off (about `eps |q| w_max`) exceeds `newton_tol` times a
    /// tight `atol`, and no step size brings the increments below it.
    pub(super) fn solve<S: SecondOrderSystem<D>>(
        &mut self,
        sys: &mut S,
        h: f64,
    ) -> Result<Result<u32, NewtonFailure>, DynamicsError> {
        self.predict(h);
        let t0 = self.state.t;
        self.eta = self.eta.max(f64::EPSILON).powf(0.8);
        // RADAU5 starts each iteration at `THETA = THET`: a step converged at once keeps the
        // Jacobian.
        self.theta = 0.0;
        let (mut previous, mut rate_old) = (1.0, 1.0);
        for iteration in 0..MAX_ITERATIONS {
            self.stats.newton_iterations += 1;
            self.stages(h);
            let w = &mut self.work;
            for i in 0..3 {
                let t = t0 + self.tab.c[i] * h;
                if sys.residual(t, &w.q[i], &w.v[i], &w.x[i], &mut w.r[i])? {
                    continue;
                }
                let dim = D::from_usize(w.f.len());
                let m = w.m.get_or_insert_with(|| Matrix::zeros_generic(dim, dim));
                sys.mass_and_force(t, &w.q[i], &w.v[i], m, &mut w.f)?;
                w.r[i].gemv(1.0, m, &w.x[i], 0.0);
                w.r[i] -= &w.f;
            }
            self.stats.evaluations += 3;
            self.increment(h);
            let size = self.norm(&self.work.eq, &self.work.ev, self.v_weight);
            if !size.is_finite() {
                return Ok(Err(NewtonFailure::Diverged));
            }
            let mut failure = None;
            if iteration >= 1 {
                let rate = size / previous;
                self.theta = if iteration == 1 {
                    rate
                } else {
                    (rate * rate_old).sqrt()
                };
                rate_old = rate;
                if self.theta < 0.99 {
                    self.eta = self.theta / (1.0 - self.theta);
                    let left = (MAX_ITERATIONS - 1 - iteration) as i32;
                    let expected = self.eta * size * self.theta.powi(left) / self.newton_tol;
                    if expected >= 1.0 {
                        let q = expected.clamp(1e-4, 20.0);
                        let ratio = 0.8 * q.powf(-1.0 / (4.0 + left as f64));
                        failure = Some(NewtonFailure::Slow(ratio));
                    }
                } else {
                    failure = Some(NewtonFailure::Diverged);
                }
            }
            previous = size.max(f64::EPSILON);
            let w = &mut self.work;
            for i in 0..3 {
                w.x[i] += &w.r[i];
            }
            if failure.is_none() && self.eta * size <= self.newton_tol {
                // The stages of the converged accelerations (the last increment included).
                self.stages(h);
                return Ok(Ok(iteration + 1));
            }
            if failure.is_some() || iteration + 1 == MAX_ITERATIONS {
                self.stages(h);
                // The residual's floor is capped (a larger one means a step too long for its
                // precision); the state's is not, as RADAU5's `10 eps / rtol'` is not: no step
                // size carries the state more precisely.
                let floor = self.rounding_floor(sys, h)?.min(ROUNDING_CAP);
                if size <= floor.max(self.attainable()) {
                    self.stats.rounding_converged += 1;
                    return Ok(Ok(iteration + 1));
                }
                return Ok(Err(failure.unwrap_or(NewtonFailure::Slow(0.5))));
            }
        }
        Ok(Err(NewtonFailure::Slow(0.5)))
    }
}

/// Why Newton's iterations were given up.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(super) enum NewtonFailure {
    /// A contraction rate of 0.99 or more, or increments not finite: retry at half the step.
    Diverged,
    /// Contracting, but not to the tolerance within the iterations left: retry at the step
    /// times this ratio (RADAU5's `0.8 QNEWT^(-1 / (4 + NIT - 1 - NEWT))`).
    Slow(f64),
}

impl NewtonFailure {
    /// The factor on the step for the retry.
    pub(super) fn ratio(self) -> f64 {
        match self {
            NewtonFailure::Diverged => 0.5,
            NewtonFailure::Slow(ratio) => ratio,
        }
    }
}
