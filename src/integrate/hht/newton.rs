//! Newton's iterations of one HHT-alpha step and their convergence test: increments measured
//! in units of the tolerances as the step that follows feels them, the contraction rate's
//! estimate of the remaining distance, and the rounding floor of the residual below which no
//! increment can shrink.

use super::{Hht, Trial};
use crate::dynamics::{DynamicsError, SecondOrderSystem};
use crate::linalg::Factorization;
use crate::model::{Allocator, DefaultAllocator, Dim, Vector};

/// The most Newton iterations of one step.
const MAX_ITERATIONS: u32 = 12;
/// How many units of rounding of the residual's terms an increment may carry and still count
/// as converged: below that, the increments are the noise of the residual's own evaluation.
const ROUNDING_UNITS: f64 = 8.0;
/// The most the rounding floor loosens the Newton tolerances (to about `1e-8` relative with
/// the defaults, what the beam scenarios once set by hand): a larger floor means the step is
/// too long for the residual's precision, and the step is halved instead.
const ROUNDING_CAP: f64 = 100.0;

impl<D: Dim> Hht<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// The scaled size ([`scaled_norm`]) of the increment that [`ROUNDING_UNITS`] units of
    /// rounding of every term of the residual at the iterate would cause through the current
    /// Newton matrix; zero when the system has no scale of its residual.
    fn rounding_floor<S: SecondOrderSystem<D>>(
        &mut self,
        sys: &mut S,
        t1: f64,
        scales: (f64, f64),
    ) -> Result<f64, DynamicsError> {
        let w = &mut self.work;
        if !sys.residual_scale(t1, &w.q1, &w.v1, &w.x, &mut w.noise)? {
            return Ok(0.0);
        }
        self.stats.evaluations += 1;
        w.noise *= ROUNDING_UNITS * f64::EPSILON;
        self.jacobian.solve_in_place(&mut w.noise);
        let atol_v = self.atol * scales.1 / scales.0;
        Ok(scaled_norm(
            (&w.noise, &w.q1, &w.v1),
            scales,
            (self.atol, atol_v, self.rtol),
        ))
    }

    /// The longest step that may follow a step of size `h`: the nominal step without error
    /// control, else the step the control proposed (a step cut to land on a node is shorter).
    pub(super) fn following_step(&self, h: f64) -> f64 {
        match self.control {
            None => h.max(self.h_nominal),
            Some(_) => h.max(self.h),
        }
    }

    /// Newton iterations for one step of size `h` from `work.x = acc`; the converged
    /// acceleration is left in `work.x`. `Ok(None)` when they do not converge.
    ///
    /// Converged means the last increment, or the remaining distance `theta / (1 - theta)`
    /// times it that the contraction rate `theta` of successive increments predicts (Hairer and
    /// Wanner, IV.8), is within the tolerances; iterations whose increments stop shrinking end
    /// at once. Judged this way the same default tolerances serve 2 coordinates and 130: the
    /// iterations never chase increments below the residual's round-off.
    pub(super) fn solve<S: SecondOrderSystem<D>>(
        &mut self,
        sys: &mut S,
        t1: f64,
        h: f64,
    ) -> Result<Option<u32>, DynamicsError> {
        self.work.x.copy_from(&self.acc);
        let mut fresh = false;
        if self.jacobian_step != Some(h) {
            self.residual(sys, t1, h, Trial::Iterate)?;
            if !self.build_jacobian(sys, t1, h)? {
                return Ok(None);
            }
            fresh = true;
        }
        // The increments are measured as the step that follows would feel them: HHT-alpha hands
        // the acceleration on (`q2` moves `h2^2 (1/2 - beta)` times its error), so an
        // acceleration converged only to `atol / c_q(h)` on a short step (one cut to land on a
        // node, or halved) would become a displacement error `(h2 / h)^2` times the
        // tolerance on the next, full step, which the stiff modes of a fine mesh turn into
        // energy (docs/mesh.md, "Newton at 1024 elements").
        let reach = self.following_step(h);
        let dq_scale = (1.0 + self.alpha) * self.beta * reach * reach;
        let dv_scale = (1.0 + self.alpha) * self.gamma * reach;
        // The velocity moves `dv_scale / dq_scale` times as far as the coordinate for the same
        // increment of the acceleration: its absolute tolerance is the coordinate's scaled by
        // that ratio, so both measure the same increment (an absolute tolerance in `q'` as small
        // as the one in `q` sits below the round-off of the residual on a fine mesh).
        let atol_v = self.atol * dv_scale / dq_scale;
        // The contraction rate `theta` of the iterations, carried from the last step at the first
        // iteration (Hairer and Wanner's `FACCON`): the distance to the solution after an
        // increment `d` is about `theta / (1 - theta) d`.
        let mut eta = self.eta.max(f64::EPSILON).powf(0.8);
        let mut previous = f64::INFINITY;
        // The scaled size of the increment that the rounding of the residual alone causes,
        // found once the increments stop shrinking (one more evaluation, on few steps).
        let mut floor: Option<f64> = None;
        for iteration in 1..=MAX_ITERATIONS {
            self.stats.newton_iterations += 1;
            self.residual(sys, t1, h, Trial::Iterate)?;
            if self.jacobian_step.is_none() {
                return Ok(None);
            }
            let w = &mut self.work;
            w.da.copy_from(&w.r0);
            self.jacobian.solve_in_place(&mut w.da);
            w.x -= &w.da;
            if !w.x.iter().all(|x| x.is_finite()) {
                break;
            }
            self.predict(h, Trial::Iterate);
            let w = &self.work;
            let tolerances = (self.atol, atol_v, self.rtol);
            let worst = scaled_norm((&w.da, &w.q1, &w.v1), (dq_scale, dv_scale), tolerances);
            let mut stalled = false;
            if iteration > 1 {
                let theta = worst / previous;
                // Diverging, or the increments stopped shrinking.
                stalled = theta >= 1.0;
                if !stalled {
                    eta = theta / (1.0 - theta);
                }
            }
            previous = worst;
            if worst <= 1.0 || (!stalled && eta * worst <= 1.0) {
                self.eta = eta;
                return Ok(Some(iteration));
            }
            if stalled || iteration == MAX_ITERATIONS {
                // An increment within the rounding of the residual is as converged as the
                // arithmetic allows, whatever the tolerances ask for.
                let floor = match floor {
                    Some(f) => f,
                    None => *floor.insert(self.rounding_floor(sys, t1, (dq_scale, dv_scale))?),
                };
                if worst <= floor.min(ROUNDING_CAP) {
                    self.eta = eta;
                    return Ok(Some(iteration));
                }
                break;
            }
        }
        // A kept Jacobian may be stale: rebuild once before giving up on this step size.
        self.jacobian_step = None;
        if fresh {
            return Ok(None);
        }
        self.solve(sys, t1, h)
    }
}

/// The largest increment of the coordinates and velocities that an increment `da` of the
/// accelerations makes (`dq_scale da`, `dv_scale da`), in units of the tolerances
/// `atol + rtol |q|` and `atol_v + rtol |v|`.
fn scaled_norm<D: Dim>(
    (da, q, v): (&Vector<D>, &Vector<D>, &Vector<D>),
    (dq_scale, dv_scale): (f64, f64),
    (atol, atol_v, rtol): (f64, f64, f64),
) -> f64
where
    DefaultAllocator: Allocator<D>,
{
    let mut worst: f64 = 0.0;
    for i in 0..da.len() {
        worst = worst
            .max((dq_scale * da[i]).abs() / (atol + rtol * q[i].abs()))
            .max((dv_scale * da[i]).abs() / (atol_v + rtol * v[i].abs()));
    }
    worst
}
