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
//!
//! With [`Hht::with_error_control`] the step adapts to a local error estimate (see
//! [`Hht::local_error`]): steps whose estimate exceeds `rtol`/`atol` are rejected and retried
//! shorter, and the step grows when the estimate allows, in jumps large enough that Newton's
//! kept Jacobian survives most steps.

mod newton;

use super::{
    interpolate_linear, interpolate_step, min_step, IntegrateError, State, Stats, Stepper,
};
use crate::dynamics::{DynamicsError, SecondOrderSystem};
use crate::linalg::{ArrowShape, Factorization, MassSolver};
use crate::linalg::{NewtonSolver, Singular};
use crate::model::{Allocator, Const, DefaultAllocator, Dim, Matrix, Vector};

/// Iterations above which the kept Jacobian is rebuilt for the next step.
const SLOW_CONVERGENCE: u32 = 4;
/// Step control: safety factor, bounds of the step ratio, and the smallest ratio worth
/// growing by (smaller ones keep the step, and with it Newton's Jacobian).
const SAFETY: f64 = 0.9;
const FAC_MIN: f64 = 0.2;
const FAC_MAX: f64 = 5.0;
const GROW_MIN: f64 = 1.25;

/// Tolerances of the local error, and the largest step.
#[derive(Clone, Copy, Debug)]
struct Control {
    rtol: f64,
    atol: f64,
    h_max: f64,
}

/// Buffers of one step, sized once.
#[derive(Clone, Debug)]
struct Work<D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// The Newton iterate (true acceleration at the new time) and a perturbed copy.
    x: Vector<D>,
    xp: Vector<D>,
    /// Residuals: at the iterate, at the perturbed iterate, the Newton increment.
    r0: Vector<D>,
    rp: Vector<D>,
    da: Vector<D>,
    /// The scale of the residual's rounding errors, then the increment it alone would cause.
    noise: Vector<D>,
    /// The predicted algorithmic acceleration, coordinates and velocities.
    a1: Vector<D>,
    q1: Vector<D>,
    v1: Vector<D>,
    /// Mass matrix and force at the new time; the matrix made on first use (a system with
    /// its own residual, a mesh model, never forms it).
    m: Option<Matrix<D>>,
    f: Vector<D>,
    /// The factorisation of `M` that checks it is positive definite at an accepted step.
    mass: MassSolver<D>,
    /// The end of a trial step and a state on its dense output (for node crossings).
    trial: State<D>,
    probe: State<D>,
}

/// HHT-alpha with Newton iterations and a nominal fixed step, halved when Newton fails.
#[derive(Clone, Debug)]
pub struct Hht<D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    h_nominal: f64,
    h: f64,
    alpha: f64,
    beta: f64,
    gamma: f64,
    rtol: f64,
    atol: f64,
    state: State<D>,
    prev: State<D>,
    /// True acceleration at the current state.
    acc: Vector<D>,
    /// Algorithmic acceleration of the current state.
    alg: Vector<D>,
    started: bool,
    /// Newton's Jacobian, factored, and the step it was built for (`None`: none kept).
    jacobian: NewtonSolver<D>,
    jacobian_step: Option<f64>,
    /// The last Newton matrix found singular, until a step is accepted.
    singular: Option<Singular>,
    successes: u32,
    /// `theta / (1 - theta)` of Newton's last converged iterations (`theta` their contraction
    /// rate), which judges the first iteration of the next step.
    eta: f64,
    /// Error control (`None`: the nominal fixed step).
    control: Option<Control>,
    work: Work<D>,
    stats: Stats,
}

impl<D: Dim> Hht<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// Starts at `state` with step `h`, `alpha` in `[-1/3, 0]` (0 is the trapezoidal rule,
    /// energy conserving for linear systems; -0.05 is a common mildly damped choice), and
    /// Newton tolerances on the increments of `q` (relative `rtol`, absolute `atol`; the
    /// velocity's absolute tolerance is `atol` scaled by how much farther `q'` moves than `q`
    /// in one iteration). Newton stops once the increment, or the distance to the solution
    /// its contraction rate predicts, is within them; see [`Hht::solve`].
    pub fn new(
        state: State<D>,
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
        let dim = state.dimension();
        let zero = Vector::zeros_generic(dim, Const::<1>);
        let (trial, probe) = (state.clone(), state.clone());
        Ok(Hht {
            h_nominal: h,
            h,
            alpha,
            beta: (1.0 - alpha).powi(2) / 4.0,
            gamma: 0.5 - alpha,
            rtol,
            atol,
            prev: state.clone(),
            state,
            acc: zero.clone(),
            alg: zero.clone(),
            started: false,
            jacobian: NewtonSolver::new(dim, None),
            jacobian_step: None,
            singular: None,
            successes: 0,
            eta: 1.0,
            control: None,
            work: Work {
                x: zero.clone(),
                xp: zero.clone(),
                r0: zero.clone(),
                rp: zero.clone(),
                da: zero.clone(),
                noise: zero.clone(),
                a1: zero.clone(),
                q1: zero.clone(),
                v1: zero.clone(),
                m: None,
                f: zero,
                mass: MassSolver::new(dim, None),
                trial,
                probe,
            },
            stats: Stats::default(),
        })
    }

    /// Adapts the step to the local error (`h` of [`Hht::new`] becomes the first step):
    /// positive finite `rtol`, `atol` on `q`, and the largest step `h_max`.
    pub fn with_error_control(
        mut self,
        rtol: f64,
        atol: f64,
        h_max: f64,
    ) -> Result<Self, IntegrateError> {
        for (name, value) in [("rtol", rtol), ("atol", atol)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(IntegrateError::InvalidSetting {
                    name,
                    value,
                    rule: "must be positive and finite",
                });
            }
        }
        if h_max.is_nan() || h_max <= 0.0 {
            return Err(IntegrateError::InvalidSetting {
                name: "max_step",
                value: h_max,
                rule: "must be positive",
            });
        }
        self.control = Some(Control { rtol, atol, h_max });
        self.h = self.h.min(h_max);
        Ok(self)
    }

    /// Solves Newton's systems, and checks `M` at accepted steps, in O(N) with the arrow
    /// structure `shape` of the model's mass matrix ([`crate::model::Model::mass_structure`],
    /// which Newton's matrix shares; see [`crate::linalg::ArrowLu`]); `None`, or a shape of
    /// another dimension, keeps the dense factorisations. A Newton matrix the pattern does not
    /// hold (an input law reading a field coordinate) is factored densely instead.
    pub fn with_structure(mut self, shape: Option<ArrowShape>) -> Self {
        let dim = self.state.dimension();
        self.jacobian = NewtonSolver::new(dim, shape.as_ref());
        self.work.mass = MassSolver::new(dim, shape.as_ref());
        self.jacobian_step = None;
        self
    }

    /// Whether Newton's systems are solved with an arrow structure
    /// ([`Hht::with_structure`]).
    pub fn is_structured(&self) -> bool {
        self.jacobian.is_structured()
    }

    /// Whether the last Newton matrix factored was factored in the arrow pattern (`false`
    /// before any, without a structure, or when the pattern did not hold).
    pub fn last_solve_was_structured(&self) -> bool {
        self.jacobian.last_was_structured()
    }

    /// The local error of a converged step of size `h` (the new state in `work.q1`, its
    /// acceleration in `work.x`) relative to the tolerances, as a root mean square over the
    /// coordinates like dopri5's (at most 1 passes). It is the Zienkiewicz-Xie estimate for
    /// this form of the method: Taylor expansion with the algorithmic acceleration
    /// `a_n = x_n + alpha h x'` gives `q` an error of `h^3 x' (beta + alpha/2 - 1/6)`, with
    /// `x' ~ (x1 - x0) / h`. Only `q` is measured: the velocities of the fast elastic modes
    /// this method exists to step over are unresolved by design, and measuring them would
    /// force the step down to their periods.
    fn local_error(&self, h: f64, c: Control) -> f64 {
        let w = &self.work;
        let c_q = (self.beta + 0.5 * self.alpha - 1.0 / 6.0) * h * h;
        let q0 = &self.state.q;
        let mut sum = 0.0;
        for i in 0..w.x.len() {
            let e = c_q * (w.x[i] - self.acc[i]);
            let scale = c.atol + c.rtol * q0[i].abs().max(w.q1[i].abs());
            sum += (e / scale).powi(2);
        }
        (sum / w.x.len().max(1) as f64).sqrt()
    }

    /// When the step of size `h` just solved (its end in `work.q1`, `work.v1`, `work.x`) ends
    /// in another mesh element than it starts in, the shorter step that ends just before the
    /// node (located on the step's quintic Hermite interpolant, accurate in the particle's
    /// coordinate; the output rows interpolate linearly, see [`interpolate_linear`]): `r` jumps
    /// at a node, and a step across it would iterate on two different right-hand sides. `None`
    /// when the element does not change, or changes within the step's first millionth (the
    /// step starts on the node).
    fn landing<S: SecondOrderSystem<D>>(&mut self, sys: &S, h: f64) -> Option<f64> {
        let start = sys.element(&self.state.q);
        if sys.element(&self.work.q1) == start {
            return None;
        }
        let w = &mut self.work;
        let t0 = self.state.t;
        w.trial.t = t0 + h;
        w.trial.q.copy_from(&w.q1);
        w.trial.qd.copy_from(&w.v1);
        let (mut lo, mut hi) = (t0, t0 + h);
        while hi - lo > 1e-9 * h {
            let mid = 0.5 * (lo + hi);
            interpolate_step(&self.state, &self.acc, &w.trial, &w.x, mid, &mut w.probe);
            if sys.element(&w.probe.q) == start {
                lo = mid;
            } else {
                hi = mid;
            }
        }
        let landing = lo - t0;
        (landing > 1e-6 * h).then_some(landing)
    }

    /// The algorithmic acceleration, coordinates and velocities for the trial acceleration
    /// `x`, into `work.a1`, `work.q1`, `work.v1`.
    fn predict(&mut self, h: f64, x: Trial) {
        let State { q, qd, .. } = &self.state;
        let w = &mut self.work;
        let x = match x {
            Trial::Iterate => &w.x,
            Trial::Perturbed => &w.xp,
        };
        let (alpha, beta, gamma) = (self.alpha, self.beta, self.gamma);
        for i in 0..q.len() {
            let a1 = x[i] * (1.0 + alpha) - self.acc[i] * alpha;
            w.a1[i] = a1;
            w.q1[i] = q[i] + qd[i] * h + (self.alg[i] * (0.5 - beta) + a1 * beta) * (h * h);
            w.v1[i] = qd[i] + (self.alg[i] * (1.0 - gamma) + a1 * gamma) * h;
        }
    }

    /// The equation-of-motion residual `M(q1) x - F(t1, q1, v1)` at a trial acceleration, into
    /// `work.r0` (iterate) or `work.rp` (perturbed).
    fn residual<S: SecondOrderSystem<D>>(
        &mut self,
        sys: &mut S,
        t1: f64,
        h: f64,
        x: Trial,
    ) -> Result<(), DynamicsError> {
        self.predict(h, x);
        let w = &mut self.work;
        self.stats.evaluations += 1;
        let (x, r) = match x {
            Trial::Iterate => (&w.x, &mut w.r0),
            Trial::Perturbed => (&w.xp, &mut w.rp),
        };
        if sys.residual(t1, &w.q1, &w.v1, x, r)? {
            return Ok(());
        }
        let dim = D::from_usize(x.len());
        let m = w.m.get_or_insert_with(|| Matrix::zeros_generic(dim, dim));
        sys.mass_and_force(t1, &w.q1, &w.v1, m, &mut w.f)?;
        r.gemv(1.0, m, x, 0.0);
        *r -= &w.f;
        Ok(())
    }

    /// Builds and factors Newton's Jacobian about `work.x`, whose residual is in `work.r0`:
    /// exact where the system has derivatives, else by forward differences; `false` when it is
    /// singular.
    fn build_jacobian<S: SecondOrderSystem<D>>(
        &mut self,
        sys: &mut S,
        t1: f64,
        h: f64,
    ) -> Result<bool, DynamicsError> {
        self.predict(h, Trial::Iterate);
        let c_q = (1.0 + self.alpha) * self.beta * h * h;
        let c_v = (1.0 + self.alpha) * self.gamma * h;
        let w = &self.work;
        if let Some(arrow) = self.jacobian.structured_mut() {
            if sys.newton_matrix_arrow(t1, &w.q1, &w.v1, &w.x, c_q, c_v, arrow)? {
                self.stats.evaluations += 1;
                self.stats.jacobians += 1;
                self.stats.factorizations += 1;
                if self.jacobian.factor_arrow().is_ok() {
                    self.singular = None;
                    self.jacobian_step = Some(h);
                    return Ok(true);
                }
                // The pattern did not hold or a pivot vanished: densely, as below.
                self.stats.dense_newton += 1;
            }
        }
        let w = &self.work;
        if sys.newton_matrix(t1, &w.q1, &w.v1, &w.x, c_q, c_v, self.jacobian.matrix())? {
            self.stats.evaluations += 1;
            self.stats.jacobians += 1;
            return Ok(self.factor_jacobian(h));
        }
        self.finite_difference_jacobian(sys, t1, h)
    }

    /// Factors the Newton matrix just formed for step `h`; `false` when it is singular.
    fn factor_jacobian(&mut self, h: f64) -> bool {
        let result = self.jacobian.factor_formed();
        self.stats.factorizations += 1;
        self.stats.dense_newton +=
            u64::from(self.jacobian.is_structured() && !self.jacobian.last_was_structured());
        self.singular = result.err();
        self.jacobian_step = result.is_ok().then_some(h);
        result.is_ok()
    }

    /// Newton's Jacobian by forward differences (one evaluation per coordinate), factored.
    fn finite_difference_jacobian<S: SecondOrderSystem<D>>(
        &mut self,
        sys: &mut S,
        t1: f64,
        h: f64,
    ) -> Result<bool, DynamicsError> {
        self.stats.jacobians += 1;
        let scale = self.work.x.amax().max(self.acc.amax()).max(1e-8);
        for j in 0..self.work.x.len() {
            let delta = f64::EPSILON.sqrt() * self.work.x[j].abs().max(scale);
            self.work.xp.copy_from(&self.work.x);
            self.work.xp[j] += delta;
            self.residual(sys, t1, h, Trial::Perturbed)?;
            let w = &self.work;
            let mut column = self.jacobian.matrix().column_mut(j);
            for i in 0..w.rp.len() {
                column[i] = (w.rp[i] - w.r0[i]) / delta;
            }
        }
        Ok(self.factor_jacobian(h))
    }
}

/// Which trial acceleration a prediction or residual is for.
#[derive(Clone, Copy, Debug)]
enum Trial {
    /// `work.x`
    Iterate,
    /// `work.xp`
    Perturbed,
}

impl<D: Dim> Stepper<D> for Hht<D>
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
        if !self.started {
            let State { q, qd, .. } = &self.state;
            sys.acceleration(t, q, qd, &mut self.acc)?;
            self.alg.copy_from(&self.acc);
            self.stats.evaluations += 1;
            self.started = true;
        }
        // The step that ends on a mesh node, once one is found inside the step.
        let mut landing = None;
        loop {
            let mut h = landing.unwrap_or(self.h);
            // A remainder below a millionth of a step joins this step instead of trailing it.
            if t + h > t_max || t_max - (t + h) < min_step(t_max).max(1e-6 * h) {
                h = t_max - t;
            }
            if h < min_step(t) {
                if let Some(Singular { coordinate, value }) = self.singular {
                    return Err(IntegrateError::SingularNewtonMatrix {
                        t,
                        coordinate,
                        value,
                    });
                }
                return Err(IntegrateError::StepUnderflow {
                    t,
                    h,
                    h_min: min_step(t),
                });
            }
            let t1 = if h == t_max - t { t_max } else { t + h };
            match self.solve(sys, t1, h)? {
                Some(iterations) => {
                    self.predict(h, Trial::Iterate);
                    if landing.is_none() {
                        if let Some(shorter) = self.landing(sys, h) {
                            landing = Some(shorter);
                            continue;
                        }
                    }
                    if let Some(c) = self.control {
                        let err = self.local_error(h, c);
                        let factor = if err > 0.0 {
                            (SAFETY * err.powf(-1.0 / 3.0)).clamp(FAC_MIN, FAC_MAX)
                        } else {
                            FAC_MAX
                        };
                        if err.is_nan() || err > 1.0 {
                            self.stats.rejected += 1;
                            landing = None;
                            self.h = h * factor.min(SAFETY);
                            continue;
                        }
                        if factor >= GROW_MIN {
                            self.h = (h * factor).min(c.h_max).max(self.h);
                        }
                    }
                    let w = &mut self.work;
                    self.stats.evaluations += 1;
                    if w.m.is_none() {
                        // Without a dense M (a system with its own residual) the solve of
                        // the accelerations checks that M is positive definite.
                        sys.acceleration(t1, &w.q1, &w.v1, &mut w.xp)?;
                    } else {
                        let dim = D::from_usize(w.x.len());
                        let m = w.m.get_or_insert_with(|| Matrix::zeros_generic(dim, dim));
                        sys.mass_and_force(t1, &w.q1, &w.v1, m, &mut w.f)?;
                        if let Err(e) = w.mass.factor(m) {
                            return Err(DynamicsError::NotPositiveDefinite {
                                t: t1,
                                pivot: e.pivot,
                                value: e.value,
                                state: sys.describe_state(&w.q1, &w.v1),
                            }
                            .into());
                        }
                    }
                    std::mem::swap(&mut self.prev, &mut self.state);
                    self.state.t = t1;
                    self.state.q.copy_from(&w.q1);
                    self.state.qd.copy_from(&w.v1);
                    self.acc.copy_from(&w.x);
                    self.alg.copy_from(&w.a1);
                    self.stats.accepted += 1;
                    self.singular = None;
                    self.stats.landings += u64::from(landing.is_some());
                    if iterations > SLOW_CONVERGENCE {
                        self.jacobian_step = None;
                    }
                    self.successes += 1;
                    if self.control.is_none() && self.h < self.h_nominal && self.successes >= 4 {
                        self.h = (2.0 * self.h).min(self.h_nominal);
                        self.successes = 0;
                    }
                    return Ok(());
                }
                None => {
                    self.stats.rejected += 1;
                    landing = None;
                    self.jacobian_step = None;
                    self.successes = 0;
                    self.h = 0.5 * h;
                }
            }
        }
    }

    fn interpolate_into(&self, t: f64, out: &mut State<D>) {
        interpolate_linear(&self.prev, &self.state, t, out)
    }

    fn previous_time(&self) -> f64 {
        self.prev.t
    }

    fn stats(&self) -> Stats {
        self.stats
    }
}
