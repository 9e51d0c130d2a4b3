//! HHT-alpha (Hilber-Hughes-Taylor), the implicit Newmark-family method structural dynamics
//! uses for stiff beam models: unconditionally stable for linear systems, second order, with
//! numerical damping of the unresolved high frequencies set by `alpha`.
//!
//! Written in the form of Arnold and Bruls (generalized-alpha with `alpha_m = 0`), which keeps
//! second order on nonlinear models with a configuration-dependent mass matrix (weighting only
//! the forces, `M(q1) a = (1 + alpha) F1 - alpha F0`, drops to first order there). Each step
//! solves the equation of motion at the new time, `M(q1) x = F(t1, q1, v1)`, for the true
//! acceleration `x`, with the algorithmic acceleration `a1 = (1 + alpha) x - alpha x0` and
//! `q1 = q0 + h v0 + h^2 ((1/2 - beta) a0 + beta a1)`, `v1 = v0 + h ((1 - gamma) a0 + gamma a1)`,
//! `gamma = 1/2 - alpha`, `beta = (1 - alpha)^2 / 4`. For linear systems this is exactly the
//! classical HHT-alpha. Newton's Jacobian with respect to `x` is taken by forward finite
//! differences (one evaluation per coordinate), which keeps the method usable on any model
//! without derivative code; it is kept across steps while Newton converges quickly (modified
//! Newton) and rebuilt when it does not.

use nalgebra::{SMatrix, SVector};

use super::{interpolate_step, min_step, IntegrateError, State, Stats, Stepper};
use crate::dynamics::{cholesky_solve, DynamicsError, SecondOrderSystem};

const MAX_ITERATIONS: u32 = 12;
/// Iterations above which the kept Jacobian is rebuilt for the next step.
const SLOW_CONVERGENCE: u32 = 4;

/// HHT-alpha with Newton iterations and a nominal fixed step, halved when Newton fails.
#[derive(Clone, Debug)]
pub struct Hht<const N: usize> {
    h_nominal: f64,
    h: f64,
    alpha: f64,
    beta: f64,
    gamma: f64,
    rtol: f64,
    atol: f64,
    state: State<N>,
    prev: State<N>,
    /// True acceleration at the current and previous state.
    acc: SVector<f64, N>,
    prev_acc: SVector<f64, N>,
    /// Algorithmic acceleration of the current state.
    alg: SVector<f64, N>,
    started: bool,
    jacobian: Option<(Lu<N>, f64)>,
    successes: u32,
    stats: Stats,
}

impl<const N: usize> Hht<N> {
    /// Starts at `state` with step `h`, `alpha` in `[-1/3, 0]` (0 is the trapezoidal rule,
    /// energy conserving for linear systems; -0.05 is a common mildly damped choice), and
    /// Newton tolerances on the increments of `q` and `q'`.
    pub fn new(
        state: State<N>,
        h: f64,
        alpha: f64,
        rtol: f64,
        atol: f64,
    ) -> Result<Self, IntegrateError> {
        if !(h.is_finite() && h > 0.0) {
            return Err(IntegrateError::InvalidSetting {
                name: "step",
                value: h,
                rule: "must be positive and finite",
            });
        }
        if !((-1.0 / 3.0..=0.0).contains(&alpha)) {
            return Err(IntegrateError::InvalidSetting {
                name: "alpha",
                value: alpha,
                rule: "must lie in [-1/3, 0]",
            });
        }
        for (name, value) in [("rtol", rtol), ("atol", atol)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(IntegrateError::InvalidSetting {
                    name,
                    value,
                    rule: "must be positive and finite",
                });
            }
        }
        Ok(Hht {
            h_nominal: h,
            h,
            alpha,
            beta: (1.0 - alpha).powi(2) / 4.0,
            gamma: 0.5 - alpha,
            rtol,
            atol,
            state,
            prev: state,
            acc: SVector::zeros(),
            prev_acc: SVector::zeros(),
            alg: SVector::zeros(),
            started: false,
            jacobian: None,
            successes: 0,
            stats: Stats::default(),
        })
    }

    /// The new algorithmic acceleration, coordinates and velocities for a trial acceleration.
    fn predict(
        &self,
        h: f64,
        x: &SVector<f64, N>,
    ) -> (SVector<f64, N>, SVector<f64, N>, SVector<f64, N>) {
        let State { q, qd, .. } = &self.state;
        let a1 = x * (1.0 + self.alpha) - self.acc * self.alpha;
        let q1 = q + qd * h + (self.alg * (0.5 - self.beta) + a1 * self.beta) * (h * h);
        let v1 = qd + (self.alg * (1.0 - self.gamma) + a1 * self.gamma) * h;
        (a1, q1, v1)
    }

    /// The equation-of-motion residual `M(q1) x - F(t1, q1, v1)` at a trial acceleration.
    fn residual<S: SecondOrderSystem<N>>(
        &mut self,
        sys: &mut S,
        t1: f64,
        h: f64,
        x: &SVector<f64, N>,
    ) -> Result<SVector<f64, N>, DynamicsError> {
        let (_, q1, v1) = self.predict(h, x);
        let mut m = SMatrix::zeros();
        let mut f = SVector::zeros();
        sys.mass_and_force(t1, &q1, &v1, &mut m, &mut f)?;
        self.stats.evaluations += 1;
        Ok(m * x - f)
    }

    fn build_jacobian<S: SecondOrderSystem<N>>(
        &mut self,
        sys: &mut S,
        t1: f64,
        h: f64,
        a: &SVector<f64, N>,
        r0: &SVector<f64, N>,
    ) -> Result<bool, DynamicsError> {
        let scale = a.amax().max(self.acc.amax()).max(1e-8);
        let mut jac = SMatrix::<f64, N, N>::zeros();
        for j in 0..N {
            let delta = f64::EPSILON.sqrt() * a[j].abs().max(scale);
            let mut ap = *a;
            ap[j] += delta;
            let rp = self.residual(sys, t1, h, &ap)?;
            jac.set_column(j, &((rp - r0) / delta));
        }
        self.jacobian = Lu::new(jac).map(|lu| (lu, h));
        Ok(self.jacobian.is_some())
    }

    /// Newton iterations for one step of size `h`; `Ok(None)` when they do not converge.
    fn solve<S: SecondOrderSystem<N>>(
        &mut self,
        sys: &mut S,
        t1: f64,
        h: f64,
    ) -> Result<Option<(SVector<f64, N>, u32)>, DynamicsError> {
        let mut a = self.acc;
        let mut fresh = false;
        if self.jacobian.as_ref().is_none_or(|(_, hj)| *hj != h) {
            let r0 = self.residual(sys, t1, h, &a)?;
            if !self.build_jacobian(sys, t1, h, &a, &r0)? {
                return Ok(None);
            }
            fresh = true;
        }
        let dq_scale = (1.0 + self.alpha) * self.beta * h * h;
        let dv_scale = (1.0 + self.alpha) * self.gamma * h;
        for iteration in 1..=MAX_ITERATIONS {
            self.stats.newton_iterations += 1;
            let r = self.residual(sys, t1, h, &a)?;
            let Some((lu, _)) = &self.jacobian else {
                return Ok(None);
            };
            let da = lu.solve(&r);
            a -= da;
            if !a.iter().all(|x| x.is_finite()) {
                break;
            }
            let (_, q1, v1) = self.predict(h, &a);
            let mut worst: f64 = 0.0;
            for i in 0..N {
                worst = worst
                    .max((dq_scale * da[i]).abs() / (self.atol + self.rtol * q1[i].abs()))
                    .max((dv_scale * da[i]).abs() / (self.atol + self.rtol * v1[i].abs()));
            }
            if worst <= 1.0 {
                return Ok(Some((a, iteration)));
            }
        }
        // A kept Jacobian may be stale: rebuild once before giving up on this step size.
        self.jacobian = None;
        if fresh {
            return Ok(None);
        }
        self.solve(sys, t1, h)
    }
}

impl<const N: usize> Stepper<N> for Hht<N> {
    fn state(&self) -> &State<N> {
        &self.state
    }

    fn step<S: SecondOrderSystem<N>>(
        &mut self,
        sys: &mut S,
        t_max: f64,
    ) -> Result<(), IntegrateError> {
        let t = self.state.t;
        if !self.started {
            let State { q, qd, .. } = self.state;
            self.acc = sys.acceleration(t, &q, &qd)?;
            self.alg = self.acc;
            self.stats.evaluations += 1;
            self.started = true;
        }
        loop {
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
            let t1 = if h == t_max - t { t_max } else { t + h };
            match self.solve(sys, t1, h)? {
                Some((x, iterations)) => {
                    let (a1, q1, v1) = self.predict(h, &x);
                    let mut m = SMatrix::zeros();
                    let mut f = SVector::zeros();
                    sys.mass_and_force(t1, &q1, &v1, &mut m, &mut f)?;
                    self.stats.evaluations += 1;
                    if cholesky_solve(&m, &f).is_none() {
                        return Err(DynamicsError::NotPositiveDefinite {
                            t: t1,
                            state: sys.describe_state(&q1, &v1),
                        }
                        .into());
                    }
                    self.prev = self.state;
                    self.prev_acc = self.acc;
                    self.state = State::new(t1, q1, v1);
                    self.acc = x;
                    self.alg = a1;
                    self.stats.accepted += 1;
                    if iterations > SLOW_CONVERGENCE {
                        self.jacobian = None;
                    }
                    self.successes += 1;
                    if self.h < self.h_nominal && self.successes >= 4 {
                        self.h = (2.0 * self.h).min(self.h_nominal);
                        self.successes = 0;
                    }
                    return Ok(());
                }
                None => {
                    self.stats.rejected += 1;
                    self.jacobian = None;
                    self.successes = 0;
                    self.h = 0.5 * h;
                }
            }
        }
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

/// LU factors with partial pivoting of a static matrix (nalgebra's `LU` needs type-level
/// dimensions that a generic `const N` cannot provide).
#[derive(Clone, Debug)]
struct Lu<const N: usize> {
    lu: SMatrix<f64, N, N>,
    perm: [usize; N],
}

impl<const N: usize> Lu<N> {
    /// Factors `a`; `None` when a pivot vanishes (singular to working precision).
    fn new(mut a: SMatrix<f64, N, N>) -> Option<Self> {
        let mut perm = [0; N];
        let norm = a.amax();
        for k in 0..N {
            let mut p = k;
            for i in k + 1..N {
                if a[(i, k)].abs() > a[(p, k)].abs() {
                    p = i;
                }
            }
            let pivot = a[(p, k)];
            if pivot.abs() <= norm * f64::EPSILON * N as f64 || !pivot.is_finite() {
                return None;
            }
            perm[k] = p;
            a.swap_rows(k, p);
            for i in k + 1..N {
                let l = a[(i, k)] / pivot;
                a[(i, k)] = l;
                for j in k + 1..N {
                    a[(i, j)] -= l * a[(k, j)];
                }
            }
        }
        Some(Lu { lu: a, perm })
    }

    /// Solves `A x = b`.
    fn solve(&self, b: &SVector<f64, N>) -> SVector<f64, N> {
        let mut x = *b;
        for k in 0..N {
            x.swap_rows(k, self.perm[k]);
        }
        for i in 0..N {
            for j in 0..i {
                x[i] -= self.lu[(i, j)] * x[j];
            }
        }
        for i in (0..N).rev() {
            for j in i + 1..N {
                x[i] -= self.lu[(i, j)] * x[j];
            }
            x[i] /= self.lu[(i, i)];
        }
        x
    }
}
