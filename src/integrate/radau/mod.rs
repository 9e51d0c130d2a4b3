//! Radau IIA of three stages (order 5, stiffly accurate, L-stable) for `M(q) q'' = F(t, q, q')`,
//! after Hairer and Wanner's RADAU5 (Solving ODEs II, IV.8), written for the second-order form.
//!
//! Applied to `y = (q, q')`, `y' = (q', M^-1 F)`, the stages are `V_i = v0 + h sum_j a_ij X_j`
//! and `Q_i = q0 + c_i h v0 + h^2 sum_j (A^2)_ij X_j`, so the stage accelerations `X_i` are the
//! only unknowns, and the residuals are the equations of motion at the stages,
//! `R_i = M(Q_i) X_i - F(t0 + c_i h, Q_i, V_i)`. The simplified Newton iteration takes the
//! Jacobian at the step's start, `I (x) M + h^2 A^2 (x) K_t - h A (x) C`, with
//! `K_t = (dM/dq) q'' - dr/dq + K` and `C = dr/dq'`; the transformation that diagonalises `A`
//! splits it into one real and one complex `n x n` system,
//!
//! ```text
//! M + (h l)^2 K_t - (h l) C,     l = 1/gamma (real) and 1/(alpha + i beta)
//! ```
//!
//! (`gamma`, `alpha +- i beta` the eigenvalues of `A^-1`): Newton's matrix of HHT-alpha's step
//! with other coefficients, so both are factored in the arrow pattern on a mesh (the complex one
//! as a real matrix of 2 x 2 blocks, `complex`). The
//! blocks `M`, `K_t`, `C` are kept across steps while Newton converges quickly and rebuilt when
//! an iteration on them fails; only the factorisations follow the step size.
//!
//! The error estimate is RADAU5's, `(I - h gamma0 J)^-1 (gamma0 h f(y0) + sum e_i Z_i)`, on
//! `q` and `q'`, solved with the real factors (the `q'` block eliminated); the step follows
//! Gustafsson's predictive controller; the dense output is the quintic Hermite interpolant
//! through `q`, `q'`, `q''` at both ends of the step (`dense`).
//!
//! Files: `tableau` (the coefficients), `linear` (the Jacobian blocks and the real Newton
//! matrix), `complex` (the complex one), `iteration` (Newton), `estimate` (the error),
//! `dense` (output and predictor); the step and its control are here.

mod complex;
mod dense;
mod estimate;
mod iteration;
mod linear;
mod tableau;

use super::{min_step, IntegrateError, State, Stats, Stepper};
use crate::dynamics::SecondOrderSystem;
use crate::linalg::ArrowShape;
use crate::linalg::{NewtonSolver, Singular};
use crate::model::{Allocator, Const, DefaultAllocator, Dim, Matrix, Vector};
use complex::ComplexSolver;
use iteration::NewtonFailure;
use linear::Blocks;
use tableau::Tableau;

/// Most Newton iterations of one step.
const MAX_ITERATIONS: u32 = 7;
/// Safety factor and bounds of the step ratio (RADAU5's `FACL`, `FACR`).
const SAFETY: f64 = 0.9;
const SHRINK_MAX: f64 = 5.0;
const GROW_MAX: f64 = 8.0;
/// The contraction rate below which the Jacobian blocks are kept for the next step (RADAU5's
/// `THET`, raised from 0.001 because a model's exact Jacobians cost many evaluations).
const KEEP_JACOBIAN: f64 = 0.1;
/// Step ratios in `[1, KEEP_STEP]` keep the step, and with it the factorisations.
const KEEP_STEP: f64 = 1.2;

/// How the error estimate and Newton's convergence test weigh the errors of `q'`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum VelocityErrors {
    /// Like those of `q`, against `atol + rtol |q'|`: RADAU5 on the first-order form, every
    /// component of `(q, q')` held to the tolerances, so every mode whose velocity exceeds them
    /// is followed, however fast.
    #[default]
    Full,
    /// Times the step, as RADAU5 scales its index-2 variables (the velocities of a mechanical
    /// system written as an index-3 DAE): a velocity error counts by the displacement it makes
    /// over one step. Modes whose displacement is below the tolerances, though their velocity
    /// is not (the highest modes of a fine mesh, rung by the start), are stepped over and
    /// damped, in far fewer steps; but only each step's displacement error is held to the
    /// tolerances, and the modes still followed drift over many periods, so the error at the
    /// end is far above `rtol` (measured in `docs/integrators.md`).
    PerStep,
}

/// Three vectors, one per stage.
type Stages<D> = [Vector<D>; 3];

/// Buffers of one step, sized once.
#[derive(Clone, Debug)]
struct Work<D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// Stage accelerations (the unknowns), coordinates, velocities, residuals.
    x: Stages<D>,
    q: Stages<D>,
    v: Stages<D>,
    r: Stages<D>,
    /// Transformed right-hand sides and increments.
    w: Stages<D>,
    /// Mass matrix and force at a stage; the matrix made on first use (a system with its own
    /// residual, a mesh model, never forms it).
    m: Option<Matrix<D>>,
    f: Vector<D>,
    /// The error estimate's vectors.
    gq: Vector<D>,
    gv: Vector<D>,
    eq: Vector<D>,
    ev: Vector<D>,
    tmp: Vector<D>,
    /// Finite differences of the Jacobian blocks.
    shifted: Vector<D>,
    m2: Option<Matrix<D>>,
    f2: Vector<D>,
}

/// Three-stage Radau IIA with simplified Newton iterations, error control and dense output.
#[derive(Clone, Debug)]
pub struct Radau<D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    tab: Tableau,
    state: State<D>,
    prev: State<D>,
    /// The acceleration at the current state and at the previous one (dense output).
    acc: Vector<D>,
    prev_acc: Vector<D>,
    started: bool,
    h: f64,
    h_max: f64,
    /// RADAU5's transformed tolerances (`0.1 rtol^(2/3)`), and Newton's tolerance in their
    /// norm.
    rtol: f64,
    atol: f64,
    newton_tol: f64,
    blocks: Blocks<D>,
    /// Whether the blocks were formed at the current state.
    fresh: bool,
    /// Whether any blocks are held.
    have_blocks: bool,
    real: NewtonSolver<D>,
    complex: ComplexSolver<D>,
    /// The step the factors are for (`None`: none valid).
    factored: Option<f64>,
    singular: Option<Singular>,
    /// Newton's contraction-rate factor `theta / (1 - theta)`, carried between steps.
    eta: f64,
    theta: f64,
    /// The last accepted step and its error, for Gustafsson's controller.
    h_accepted: f64,
    err_accepted: f64,
    first: bool,
    rejected: bool,
    /// The collocation polynomials of the last accepted step, in Newton form over the nodes
    /// `0, c1, c2, 1` of `s = (t - t0) / h`.
    poly_q: [Vector<D>; 4],
    poly_v: [Vector<D>; 4],
    /// Whether the polynomials hold a step (the predictor extrapolates them).
    has_poly: bool,
    /// Fixed step, no error control ([`Radau::fixed`]).
    fixed: Option<f64>,
    work: Work<D>,
    stats: Stats,
    /// How the velocities' errors count ([`Radau::with_velocity_errors`]), and their weight in
    /// the norm of the step being taken (1, or the step).
    velocity_errors: VelocityErrors,
    v_weight: f64,
    /// Each coordinate's own frequency at the blocks' state (`Blocks::frequencies`), which
    /// bounds how precisely its velocity can be computed.
    frequency: Vector<D>,
}

impl<D: Dim> Radau<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// Starts at `state` with tolerances `rtol`, `atol` on `q` and `q'`, and the first step `h0`
    /// (`None`: a thousandth of the tolerance-scaled guess `rtol^(1/4)`).
    pub fn new(
        state: State<D>,
        rtol: f64,
        atol: f64,
        h0: Option<f64>,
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
        let h = h0.unwrap_or(1e-6);
        if !(h.is_finite() && h > 0.0) {
            return Err(IntegrateError::InvalidSetting {
                name: "step",
                value: h,
                rule: "must be positive and finite",
            });
        }
        // RADAU5 measures its (third-order) estimate against 0.1 rtol^(2/3), which makes the
        // global error come out near `rtol`.
        let rtol_t = 0.1 * rtol.powf(2.0 / 3.0);
        let atol_t = atol * rtol_t / rtol;
        let newton_tol = (10.0 * f64::EPSILON / rtol_t).max(0.03f64.min(rtol_t.sqrt()));
        let dim = state.dimension();
        let zero = Vector::zeros_generic(dim, Const::<1>);
        let stages = || std::array::from_fn(|_| zero.clone());
        Ok(Radau {
            tab: Tableau::new(),
            prev: state.clone(),
            state,
            acc: zero.clone(),
            prev_acc: zero.clone(),
            started: false,
            h,
            h_max: f64::INFINITY,
            rtol: rtol_t,
            atol: atol_t,
            newton_tol,
            blocks: Blocks::new(dim, None),
            fresh: false,
            have_blocks: false,
            real: NewtonSolver::new(dim, None),
            complex: ComplexSolver::new(dim, None),
            factored: None,
            singular: None,
            eta: 1.0,
            theta: 1.0,
            h_accepted: h,
            err_accepted: 1e-2,
            first: true,
            rejected: false,
            poly_q: std::array::from_fn(|_| zero.clone()),
            poly_v: std::array::from_fn(|_| zero.clone()),
            has_poly: false,
            fixed: None,
            work: Work {
                x: stages(),
                q: stages(),
                v: stages(),
                r: stages(),
                w: stages(),
                m: None,
                f: zero.clone(),
                gq: zero.clone(),
                gv: zero.clone(),
                eq: zero.clone(),
                ev: zero.clone(),
                tmp: zero.clone(),
                shifted: zero.clone(),
                m2: None,
                f2: zero.clone(),
            },
            stats: Stats::default(),
            velocity_errors: VelocityErrors::Full,
            v_weight: 1.0,
            frequency: zero.clone(),
        })
    }

    /// A fixed step `h` without error control (to measure the order), Newton converged to
    /// near round-off.
    pub fn fixed(state: State<D>, h: f64) -> Result<Self, IntegrateError> {
        let mut radau = Radau::new(state, 1e-14, 1e-14, Some(h))?;
        radau.rtol = 1e-12;
        radau.atol = 1e-12;
        radau.newton_tol = 1e-2;
        radau.fixed = Some(h);
        Ok(radau)
    }

    /// Caps the step at `h_max` (ignored unless positive).
    pub fn with_max_step(mut self, h_max: f64) -> Self {
        if h_max > 0.0 {
            self.h_max = h_max;
            self.h = self.h.min(h_max);
        }
        self
    }

    /// Keeps the Jacobian blocks in the arrow pattern `shape` of the model's mass matrix and
    /// factors the real and the complex Newton matrices there when it holds (see
    /// [`crate::linalg::ArrowLu`]); with a system that builds its Newton matrix and residual in
    /// that pattern (a mesh model) no `N x N` matrix is formed. `None` keeps everything
    /// dense.
    pub fn with_structure(mut self, shape: Option<ArrowShape>) -> Self {
        self.blocks = Blocks::new(self.state.dimension(), shape.as_ref());
        self.have_blocks = false;
        self.real = NewtonSolver::new(self.state.dimension(), shape.as_ref());
        self.complex = ComplexSolver::new(self.state.dimension(), shape.as_ref());
        self.factored = None;
        self
    }

    /// How the velocities' errors count in the error estimate and in Newton's convergence
    /// test (see [`VelocityErrors`]; [`VelocityErrors::Full`] by default).
    pub fn with_velocity_errors(mut self, velocity_errors: VelocityErrors) -> Self {
        self.velocity_errors = velocity_errors;
        self
    }

    /// The step size the next step will try.
    pub fn step_size(&self) -> f64 {
        self.h
    }
}

impl<D: Dim> Stepper<D> for Radau<D>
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
            self.stats.evaluations += 1;
            self.started = true;
        }
        // A step cut short to end before a mesh node ([`Radau::landing`]).
        let mut landing: Option<f64> = None;
        loop {
            let mut h = landing.unwrap_or(self.h).min(self.h_max);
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
            self.v_weight = match self.velocity_errors {
                VelocityErrors::Full => 1.0,
                VelocityErrors::PerStep => h,
            };
            if !self.have_blocks {
                self.form_blocks(sys)?;
            }
            if self.factored != Some(h) && !self.factor(h) {
                self.stats.rejected += 1;
                self.stats.rejections.singular += 1;
                self.rejected = true;
                landing = None;
                self.h = 0.5 * h;
                if !self.fresh {
                    self.form_blocks(sys)?;
                }
                continue;
            }
            let iterations = match self.solve(sys, h)? {
                Ok(n) => n,
                Err(failure) => {
                    let ratio = failure.ratio();
                    self.stats.rejected += 1;
                    match failure {
                        NewtonFailure::Diverged => self.stats.rejections.newton_diverged += 1,
                        NewtonFailure::Slow(_) => self.stats.rejections.newton_slow += 1,
                    }
                    self.rejected = true;
                    landing = None;
                    self.h = h * ratio;
                    // RADAU5's rule: a failed iteration on kept blocks rebuilds them before the
                    // retry (a kept Jacobian that no longer contracts fails again at every
                    // shorter step).
                    if !self.fresh {
                        self.form_blocks(sys)?;
                    }
                    continue;
                }
            };
            if self.fixed.is_none() && landing.is_none() {
                if let Some(shorter) = self.landing(sys, h) {
                    landing = Some(shorter);
                    continue;
                }
            }
            let err = match self.fixed {
                Some(_) => 0.0,
                None => self.error(sys, h, self.first || self.rejected)?,
            };
            let fac = SAFETY.min(
                SAFETY * (1.0 + 2.0 * MAX_ITERATIONS as f64)
                    / (iterations as f64 + 2.0 * MAX_ITERATIONS as f64),
            );
            let mut quot = (err.powf(0.25) / fac).clamp(1.0 / GROW_MAX, SHRINK_MAX);
            if !err.is_finite() || err >= 1.0 {
                self.stats.rejected += 1;
                self.stats.rejections.error += 1;
                landing = None;
                self.h = if self.first || !err.is_finite() {
                    0.1 * h
                } else {
                    h / quot
                };
                self.rejected = true;
                if !self.fresh {
                    self.form_blocks(sys)?;
                }
                continue;
            }
            // Accepted.
            if !self.first {
                let gus =
                    (self.h_accepted / h) * (err * err / self.err_accepted).powf(0.25) / SAFETY;
                quot = quot.max(gus.clamp(1.0 / GROW_MAX, SHRINK_MAX));
            }
            self.h_accepted = h;
            self.err_accepted = err.max(1e-2);
            let mut h_new = (h / quot).min(self.h_max);
            if self.rejected {
                h_new = h_new.min(h);
            }
            self.first = false;
            self.rejected = false;
            let t1 = if h == t_max - t { t_max } else { t + h };
            self.store_polynomials();
            std::mem::swap(&mut self.prev, &mut self.state);
            self.state.t = t1;
            self.state.q.copy_from(&self.work.q[2]);
            self.state.qd.copy_from(&self.work.v[2]);
            // Stiffly accurate: the last stage is the end of the step, and its acceleration
            // the equation of motion's there.
            std::mem::swap(&mut self.prev_acc, &mut self.acc);
            self.acc.copy_from(&self.work.x[2]);
            self.stats.accepted += 1;
            self.stats.landings += u64::from(landing.is_some());
            self.stats.velocity_tolerance_lifted += u64::from(self.velocity_tolerance_lifted());
            self.singular = None;
            self.fresh = false;
            if self.theta > KEEP_JACOBIAN {
                self.have_blocks = false;
            }
            let ratio = h_new / h;
            // After a landing the step planned before it, unless the controller asks for less.
            let planned = self.h;
            self.h = if let Some(fixed) = self.fixed {
                fixed
            } else if self.theta <= KEEP_JACOBIAN && (1.0..=KEEP_STEP).contains(&ratio) {
                h
            } else {
                h_new
            };
            if landing.is_some() && h_new >= h {
                self.h = self.h.max(planned);
            }
            return Ok(());
        }
    }

    fn interpolate_into(&self, t: f64, out: &mut State<D>) {
        self.hermite_into(t, out);
    }

    fn previous_time(&self) -> f64 {
        self.prev.t
    }

    fn stats(&self) -> Stats {
        self.stats
    }
}
