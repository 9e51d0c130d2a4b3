//! The classical fourth-order Runge-Kutta method with a fixed step.

use super::{interpolate_step, min_step, IntegrateError, State, Stats, Stepper};
use crate::dynamics::SecondOrderSystem;
use crate::model::{Allocator, Const, DefaultAllocator, Dim, Vector};

/// Stage buffers of one step, sized once.
#[derive(Clone, Debug)]
struct Work<D: Dim>
where
    DefaultAllocator: Allocator<D>,
{
    /// Stage coordinates and velocities.
    q: Vector<D>,
    v: [Vector<D>; 3],
    a: [Vector<D>; 3],
}

/// A stage's state `(q + c v, qd + c a)` into `(q_out, v_out)`, in one pass.
fn stage<D: Dim>(
    q_out: &mut Vector<D>,
    v_out: &mut Vector<D>,
    (q, qd): (&Vector<D>, &Vector<D>),
    c: f64,
    (v, a): (&Vector<D>, &Vector<D>),
) where
    DefaultAllocator: Allocator<D>,
{
    for i in 0..q.len() {
        q_out[i] = q[i] + c * v[i];
        v_out[i] = qd[i] + c * a[i];
    }
}

/// Fixed-step RK4 on `(q, q')`; the last step is shortened to land on `t_max`.
///
/// Four evaluations per step; the acceleration at the end of a step is the first stage of the
/// next, so dense output (quintic Hermite from `q, q', q''` at both ends) costs nothing extra.
#[derive(Clone, Debug)]
pub struct Rk4<D: Dim>
where
    DefaultAllocator: Allocator<D>,
{
    h: f64,
    state: State<D>,
    prev: State<D>,
    acc: Vector<D>,
    prev_acc: Vector<D>,
    have_acc: bool,
    work: Work<D>,
    stats: Stats,
}

impl<D: Dim> Rk4<D>
where
    DefaultAllocator: Allocator<D>,
{
    /// Starts at `state` with step `h` (positive and finite).
    pub fn new(state: State<D>, h: f64) -> Result<Self, IntegrateError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(IntegrateError::InvalidSetting {
                name: "step",
                value: h,
                rule: "must be positive and finite",
            });
        }
        let zero = Vector::zeros_generic(state.dimension(), Const::<1>);
        Ok(Rk4 {
            h,
            prev: state.clone(),
            state,
            acc: zero.clone(),
            prev_acc: zero.clone(),
            have_acc: false,
            work: Work {
                q: zero.clone(),
                v: [zero.clone(), zero.clone(), zero.clone()],
                a: [zero.clone(), zero.clone(), zero],
            },
            stats: Stats::default(),
        })
    }

    /// The nominal step.
    pub fn step_size(&self) -> f64 {
        self.h
    }
}

impl<D: Dim> Stepper<D> for Rk4<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    fn state(&self) -> &State<D> {
        &self.state
    }

    fn step<S: SecondOrderSystem<D>>(
        &mut self,
        sys: &mut S,
        t_max: f64,
    ) -> Result<(), IntegrateError> {
        let t = self.state.t;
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
        let State { q, qd, .. } = &self.state;
        if !self.have_acc {
            sys.acceleration(t, q, qd, &mut self.acc)?;
            self.stats.evaluations += 1;
            self.have_acc = true;
        }
        let half = 0.5 * h;
        let w = &mut self.work;
        let [v2, v3, v4] = &mut w.v;
        let [a2, a3, a4] = &mut w.a;
        // Stage 2: q + v1 h/2, qd + a1 h/2 (v1 = qd, a1 = the acceleration at the start).
        stage(&mut w.q, v2, (q, qd), half, (qd, &self.acc));
        sys.acceleration(t + half, &w.q, v2, a2)?;
        // Stage 3.
        stage(&mut w.q, v3, (q, qd), half, (v2, a2));
        sys.acceleration(t + half, &w.q, v3, a3)?;
        // Stage 4.
        stage(&mut w.q, v4, (q, qd), h, (v3, a3));
        sys.acceleration(t + h, &w.q, v4, a4)?;
        // Exactly t_max on the shortened last step, so the caller's end test is exact.
        let t_new = if h == t_max - t { t_max } else { t + h };
        // The new state, `+ (v1 + 2 (v2 + v3) + v4) h/6` and the same for the accelerations,
        // into the stage buffers first: a failed evaluation there leaves the stepper at the
        // start of the step.
        let sixth = h / 6.0;
        for i in 0..q.len() {
            let dq = (qd[i] + (v2[i] + v3[i]) * 2.0 + v4[i]) * sixth;
            let dv = (self.acc[i] + (a2[i] + a3[i]) * 2.0 + a4[i]) * sixth;
            w.q[i] = q[i] + dq;
            v2[i] = qd[i] + dv;
        }
        sys.acceleration(t_new, &w.q, v2, a2)?;
        std::mem::swap(&mut self.prev, &mut self.state);
        std::mem::swap(&mut self.prev_acc, &mut self.acc);
        self.state.t = t_new;
        std::mem::swap(&mut self.state.q, &mut w.q);
        std::mem::swap(&mut self.state.qd, v2);
        std::mem::swap(&mut self.acc, a2);
        self.stats.evaluations += 4;
        self.stats.accepted += 1;
        Ok(())
    }

    fn interpolate_into(&self, t: f64, out: &mut State<D>) {
        interpolate_step(&self.prev, &self.prev_acc, &self.state, &self.acc, t, out)
    }

    fn previous_time(&self) -> f64 {
        self.prev.t
    }

    fn stats(&self) -> Stats {
        self.stats
    }
}
