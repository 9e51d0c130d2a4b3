//! The classical fourth-order Runge-Kutta method with a fixed step.

use nalgebra::SVector;

use super::{interpolate_step, min_step, IntegrateError, State, Stats, Stepper};
use crate::dynamics::SecondOrderSystem;

/// Fixed-step RK4 on `(q, q')`; the last step is shortened to land on `t_max`.
///
/// Four evaluations per step; the acceleration at the end of a step is the first stage of the
/// next, so dense output (quintic Hermite from `q, q', q''` at both ends) costs nothing extra.
#[derive(Clone, Debug)]
pub struct Rk4<const N: usize> {
    h: f64,
    state: State<N>,
    prev: State<N>,
    acc: SVector<f64, N>,
    prev_acc: SVector<f64, N>,
    have_acc: bool,
    stats: Stats,
}

impl<const N: usize> Rk4<N> {
    /// Starts at `state` with step `h` (positive and finite).
    pub fn new(state: State<N>, h: f64) -> Result<Self, IntegrateError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(IntegrateError::InvalidSetting {
                name: "step",
                value: h,
                rule: "must be positive and finite",
            });
        }
        Ok(Rk4 {
            h,
            state,
            prev: state,
            acc: SVector::zeros(),
            prev_acc: SVector::zeros(),
            have_acc: false,
            stats: Stats::default(),
        })
    }

    /// The nominal step.
    pub fn step_size(&self) -> f64 {
        self.h
    }
}

impl<const N: usize> Stepper<N> for Rk4<N> {
    fn state(&self) -> &State<N> {
        &self.state
    }

    fn step<S: SecondOrderSystem<N>>(
        &mut self,
        sys: &mut S,
        t_max: f64,
    ) -> Result<(), IntegrateError> {
        let State { t, q, qd } = self.state;
        let mut h = self.h;
        // A remainder below a millionth of a step joins this step instead of trailing it.
        if t + h > t_max || t_max - (t + h) < min_step(t_max).max(1e-6 * h) {
            h = t_max - t;
        }
        if h < min_step(t) {
            return Err(IntegrateError::StepUnderflow {
                t,
                h,
                h_min: min_step(t),
            });
        }
        if !self.have_acc {
            self.acc = sys.acceleration(t, &q, &qd)?;
            self.stats.evaluations += 1;
            self.have_acc = true;
        }
        let half = 0.5 * h;
        let a1 = self.acc;
        let v1 = qd;
        let q2 = q + v1 * half;
        let v2 = qd + a1 * half;
        let a2 = sys.acceleration(t + half, &q2, &v2)?;
        let q3 = q + v2 * half;
        let v3 = qd + a2 * half;
        let a3 = sys.acceleration(t + half, &q3, &v3)?;
        let q4 = q + v3 * h;
        let v4 = qd + a3 * h;
        let a4 = sys.acceleration(t + h, &q4, &v4)?;
        let sixth = h / 6.0;
        let q_new = q + (v1 + (v2 + v3) * 2.0 + v4) * sixth;
        let qd_new = qd + (a1 + (a2 + a3) * 2.0 + a4) * sixth;
        // Exactly t_max on the shortened last step, so the caller's end test is exact.
        let t_new = if h == t_max - t { t_max } else { t + h };
        let acc_new = sys.acceleration(t_new, &q_new, &qd_new)?;
        self.stats.evaluations += 4;
        self.prev = self.state;
        self.prev_acc = self.acc;
        self.state = State::new(t_new, q_new, qd_new);
        self.acc = acc_new;
        self.stats.accepted += 1;
        Ok(())
    }

    fn interpolate(&self, t: f64) -> State<N> {
        interpolate_step(&self.prev, &self.prev_acc, &self.state, &self.acc, t)
    }

    fn previous_time(&self) -> f64 {
        self.prev.t
    }

    fn stats(&self) -> Stats {
        self.stats
    }
}
