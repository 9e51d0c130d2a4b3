//! Time integrators for second-order systems over nalgebra static vectors.
//!
//! Three methods, one interface ([`Stepper`]): fixed-step [`Rk4`], adaptive [`Dopri5`] with PI
//! step control and dense output, and implicit [`Hht`] (HHT-alpha, the Newmark family with
//! numerical damping of high frequencies) for stiff many-element beams. None allocates inside a
//! step; a counting-allocator test holds them to it.

mod dopri5;
mod hht;
mod rk4;

pub use dopri5::Dopri5;
pub use hht::Hht;
pub use rk4::Rk4;

use nalgebra::SVector;

use crate::dynamics::{DynamicsError, SecondOrderSystem};

/// Time, coordinates and velocities.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct State<const N: usize> {
    /// Time.
    pub t: f64,
    /// Coordinates `q`.
    pub q: SVector<f64, N>,
    /// Velocities `q'`.
    pub qd: SVector<f64, N>,
}

impl<const N: usize> State<N> {
    /// A state at time `t`.
    pub fn new(t: f64, q: SVector<f64, N>, qd: SVector<f64, N>) -> Self {
        State { t, q, qd }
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
pub trait Stepper<const N: usize> {
    /// The current state (the end of the last accepted step).
    fn state(&self) -> &State<N>;

    /// Takes one accepted step, ending no later than `t_max`.
    fn step<S: SecondOrderSystem<N>>(
        &mut self,
        sys: &mut S,
        t_max: f64,
    ) -> Result<(), IntegrateError>;

    /// The state at `t` inside the last accepted step, from the method's dense output.
    fn interpolate(&self, t: f64) -> State<N>;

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
pub(crate) fn interpolate_step<const N: usize>(
    prev: &State<N>,
    prev_acc: &SVector<f64, N>,
    state: &State<N>,
    acc: &SVector<f64, N>,
    t: f64,
) -> State<N> {
    let h = state.t - prev.t;
    if h <= 0.0 {
        return *state;
    }
    let s = (t - prev.t) / h;
    let (q, qd) = hermite5(s, h, &prev.q, &prev.qd, prev_acc, &state.q, &state.qd, acc);
    State::new(t, q, qd)
}

/// Quintic Hermite interpolation of `q` from `q, q', q''` at both ends (fifth order); used for
/// the coordinates where the accelerations at both ends are known.
#[allow(clippy::too_many_arguments)]
pub(crate) fn hermite5<const N: usize>(
    s: f64,
    h: f64,
    q0: &SVector<f64, N>,
    v0: &SVector<f64, N>,
    a0: &SVector<f64, N>,
    q1: &SVector<f64, N>,
    v1: &SVector<f64, N>,
    a1: &SVector<f64, N>,
) -> (SVector<f64, N>, SVector<f64, N>) {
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
    let q = q0 * h0 + v0 * (h1 * h) + a0 * (h2 * hh) + q1 * h5 + v1 * (h4 * h) + a1 * (h3 * hh);
    let v = (q0 * d0 + q1 * d5) / h + v0 * d1 + v1 * d4 + (a0 * d2 + a1 * d3) * h;
    (q, v)
}
