//! Time integrators for second-order systems over nalgebra vectors of any dimension.
//!
//! Four methods, one interface ([`Stepper`]): fixed-step [`Rk4`], adaptive [`Dopri5`] with PI
//! step control and dense output, implicit [`Hht`] (HHT-alpha, the Newmark family with
//! numerical damping of high frequencies) for stiff many-element beams, and implicit [`Radau`]
//! (three-stage Radau IIA, order 5) for tight tolerances on stiff models. None allocates inside a
//! step; a counting-allocator test holds them to it.

mod dopri5;
mod hht;
pub(crate) mod newton_matrix;
mod radau;
mod rk4;
pub mod root;

pub use dopri5::Dopri5;
pub use hht::Hht;
pub use newton_matrix::newton_matrix;
pub use radau::{Radau, VelocityErrors};
pub use rk4::Rk4;

use crate::dynamics::{DynamicsError, SecondOrderSystem};
use crate::model::{Allocator, Const, DefaultAllocator, Dim, Vector};

/// Time, coordinates and velocities.
#[derive(Clone, Debug, PartialEq)]
pub struct State<D: Dim>
where
    DefaultAllocator: Allocator<D>,
{
    /// Time.
    pub t: f64,
    /// Coordinates `q`.
    pub q: Vector<D>,
    /// Velocities `q'`.
    pub qd: Vector<D>,
}

/// A state of static dimension is plain data, copied like the vectors it holds.
impl<const N: usize> Copy for State<Const<N>> {}

impl<D: Dim> State<D>
where
    DefaultAllocator: Allocator<D>,
{
    /// A state at time `t`.
    pub fn new(t: f64, q: Vector<D>, qd: Vector<D>) -> Self {
        State { t, q, qd }
    }

    /// The state at rest at the origin, `t = 0` (allocates for `Dyn`).
    pub fn zeros(dim: D) -> Self {
        let zero = Vector::zeros_generic(dim, Const::<1>);
        State::new(0.0, zero.clone(), zero)
    }

    /// The dimension of the state.
    pub fn dimension(&self) -> D {
        self.q.shape_generic().0
    }

    /// Copies `other` into `self` without allocating.
    pub fn copy_from(&mut self, other: &State<D>) {
        self.t = other.t;
        self.q.copy_from(&other.q);
        self.qd.copy_from(&other.qd);
    }
}

/// Work counters of a run.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Stats {
    /// Accepted steps.
    pub accepted: u64,
    /// Rejected steps (error too large, or Newton failed to converge).
    pub rejected: u64,
    /// Right-hand-side (acceleration or mass-and-force) evaluations.
    pub evaluations: u64,
    /// Newton iterations (implicit methods only).
    pub newton_iterations: u64,
    /// Newton matrices built (implicit methods only), exact or by finite differences.
    pub jacobians: u64,
    /// Newton matrices factored (implicit methods only; Radau IIA factors a real and a complex
    /// one per step size).
    pub factorizations: u64,
    /// Steps shortened to end on a mesh node, where `r` jumps (HHT-alpha).
    pub landings: u64,
    /// Newton matrices factored densely although the system has an arrow structure (an entry
    /// outside the pattern, or a pivot the band cannot take); zero when the structured solve
    /// took every one (HHT-alpha).
    pub dense_newton: u64,
    /// What the rejections were (Radau IIA and Dopri5; HHT-alpha leaves it at zero).
    pub rejections: Rejections,
    /// Newton solves taken as converged because their increments stopped shrinking within the
    /// rounding of the residual, above the Newton tolerance (Radau IIA).
    pub rounding_converged: u64,
    /// Steps accepted with some velocity held only to its rounding, `eps |q| w` (a coordinate's
    /// rounding times its frequency), because the tolerance asked for is below it (Radau IIA).
    pub velocity_tolerance_lifted: u64,
}

/// The rejected steps of an implicit method split by cause; the causes sum to
/// [`Stats::rejected`].
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Rejections {
    /// The error estimate exceeded the tolerance.
    pub error: u64,
    /// Newton diverged: a contraction rate of 0.99 or more, or increments not finite.
    pub newton_diverged: u64,
    /// Newton contracted, but too slowly to converge within its iterations (the step is
    /// retried shorter before they are spent), or it spent them.
    pub newton_slow: u64,
    /// A Newton matrix was singular.
    pub singular: u64,
}

/// Why integration stopped early.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum IntegrateError {
    /// The system could not be evaluated (singular mass matrix, non-finite state).
    #[error(transparent)]
    Dynamics(#[from] DynamicsError),
    /// The step size fell below what floating point can resolve at `t`; usually a
    /// singularity or a tolerance far below the precision of the model.
    #[error("step size underflow at t = {t}: h = {h:e} is below the minimum {h_min:e}")]
    StepUnderflow {
        /// Time reached.
        t: f64,
        /// The step size that was needed.
        h: f64,
        /// The smallest step allowed at `t`.
        h_min: f64,
    },
    /// Newton's matrix stayed singular down to the smallest step: usually a coordinate without
    /// inertia or stiffness (a mass parameter set to zero), or a state that is not finite.
    #[error(
        "newton's matrix is singular at t = {t}: the pivot of coordinate {coordinate} is {value:e} \
         at every step size down to the smallest"
    )]
    SingularNewtonMatrix {
        /// Time reached.
        t: f64,
        /// The coordinate index whose pivot vanished (in the dense factorisation).
        coordinate: usize,
        /// The pivot.
        value: f64,
    },
    /// A setting that cannot work (non-positive step or tolerance).
    #[error("invalid integrator setting `{name}` = {value}: {rule}")]
    InvalidSetting {
        /// The setting.
        name: &'static str,
        /// Its value.
        value: f64,
        /// The rule it breaks.
        rule: &'static str,
    },
}

/// A one-step method: owns the current state and advances it one accepted step at a time.
///
/// Every buffer a step needs is allocated when the method is built; [`Stepper::step`] and
/// [`Stepper::interpolate_into`] allocate nothing.
pub trait Stepper<D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// The current state (the end of the last accepted step).
    fn state(&self) -> &State<D>;

    /// Takes one accepted step, ending no later than `t_max`.
    fn step<S: SecondOrderSystem<D>>(
        &mut self,
        sys: &mut S,
        t_max: f64,
    ) -> Result<(), IntegrateError>;

    /// The state at `t` inside the last accepted step, from the method's dense output, into
    /// `out` (no allocation).
    fn interpolate_into(&self, t: f64, out: &mut State<D>);

    /// The state at `t` inside the last accepted step (a new state: allocates for `Dyn`).
    fn interpolate(&self, t: f64) -> State<D> {
        let mut out = self.state().clone();
        self.interpolate_into(t, &mut out);
        out
    }

    /// The start time of the last accepted step (equal to the current time before any step).
    fn previous_time(&self) -> f64;

    /// Work counters so far.
    fn stats(&self) -> Stats;
}

/// The smallest step that still changes `t` meaningfully in floating point.
pub(crate) fn min_step(t: f64) -> f64 {
    16.0 * f64::EPSILON * t.abs().max(1.0)
}

/// The state at `t` between two accepted steps, from their states and accelerations: the
/// dense output of the steppers that keep `q''` at both ends of a step.
pub(crate) fn interpolate_step<D: Dim>(
    prev: &State<D>,
    prev_acc: &Vector<D>,
    state: &State<D>,
    acc: &Vector<D>,
    t: f64,
    out: &mut State<D>,
) where
    DefaultAllocator: Allocator<D>,
{
    let h = state.t - prev.t;
    if h <= 0.0 {
        out.copy_from(state);
        return;
    }
    let s = (t - prev.t) / h;
    out.t = t;
    hermite5(
        s,
        h,
        &prev.q,
        &prev.qd,
        prev_acc,
        &state.q,
        &state.qd,
        acc,
        &mut out.q,
        &mut out.qd,
    );
}

/// The state at `t` between two accepted steps by linear interpolation of `q` and `q'`: the
/// dense output of HHT-alpha, second order like the method. The Hermite interpolants carry
/// the step ends' accelerations (quintic) or velocities (cubic) of the fast elastic modes the
/// method steps over, which a step of `omega h >> 1` leaves unresolved; between the step ends
/// they grow those modes' energy by about `(omega h)^2` (docs/mesh.md, "Newton at 1024
/// elements"). A convex combination of the ends keeps every quadratic energy within theirs.
pub(crate) fn interpolate_linear<D: Dim>(
    prev: &State<D>,
    state: &State<D>,
    t: f64,
    out: &mut State<D>,
) where
    DefaultAllocator: Allocator<D>,
{
    let h = state.t - prev.t;
    if h <= 0.0 {
        out.copy_from(state);
        return;
    }
    let s = (t - prev.t) / h;
    out.t = t;
    for i in 0..state.q.len() {
        out.q[i] = prev.q[i] * (1.0 - s) + state.q[i] * s;
        out.qd[i] = prev.qd[i] * (1.0 - s) + state.qd[i] * s;
    }
}

/// Quintic Hermite interpolation of `q` from `q, q', q''` at both ends (fifth order), into
/// `q` and `v`; used for the coordinates where the accelerations at both ends are known.
#[allow(clippy::too_many_arguments)]
pub(crate) fn hermite5<D: Dim>(
    s: f64,
    h: f64,
    q0: &Vector<D>,
    v0: &Vector<D>,
    a0: &Vector<D>,
    q1: &Vector<D>,
    v1: &Vector<D>,
    a1: &Vector<D>,
    q: &mut Vector<D>,
    v: &mut Vector<D>,
) where
    DefaultAllocator: Allocator<D>,
{
    let (s2, s3) = (s * s, s * s * s);
    let (s4, s5) = (s3 * s, s3 * s2);
    // Basis polynomials and their derivatives with respect to s.
    let h0 = 1.0 - 10.0 * s3 + 15.0 * s4 - 6.0 * s5;
    let h1 = s - 6.0 * s3 + 8.0 * s4 - 3.0 * s5;
    let h2 = 0.5 * (s2 - 3.0 * s3 + 3.0 * s4 - s5);
    let h5 = 10.0 * s3 - 15.0 * s4 + 6.0 * s5;
    let h4 = -4.0 * s3 + 7.0 * s4 - 3.0 * s5;
    let h3 = 0.5 * (s3 - 2.0 * s4 + s5);
    let d0 = -30.0 * s2 + 60.0 * s3 - 30.0 * s4;
    let d1 = 1.0 - 18.0 * s2 + 32.0 * s3 - 15.0 * s4;
    let d2 = 0.5 * (2.0 * s - 9.0 * s2 + 12.0 * s3 - 5.0 * s4);
    let d5 = 30.0 * s2 - 60.0 * s3 + 30.0 * s4;
    let d4 = -12.0 * s2 + 28.0 * s3 - 15.0 * s4;
    let d3 = 0.5 * (3.0 * s2 - 8.0 * s3 + 5.0 * s4);
    let hh = h * h;
    for i in 0..q0.len() {
        q[i] = q0[i] * h0
            + v0[i] * (h1 * h)
            + a0[i] * (h2 * hh)
            + q1[i] * h5
            + v1[i] * (h4 * h)
            + a1[i] * (h3 * hh);
        v[i] =
            (q0[i] * d0 + q1[i] * d5) / h + v0[i] * d1 + v1[i] * d4 + (a0[i] * d2 + a1[i] * d3) * h;
    }
}
