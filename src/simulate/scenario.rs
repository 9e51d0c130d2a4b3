//! Scenario files: which model, its parameters, the initial state, input laws, integrator,
//! duration, output and stop events, read from TOML with the location of every value kept for
//! error messages.
//!
//! ```toml
//! model = "../model/beam_particle.flex"   # relative to this file, or absolute
//! t_end = 4.0
//! output_interval = 0.01
//! stop_when = ["u > l", "u < 0"]
//! record_when = ["u > 0.5"]                # events logged without stopping the run
//! plot = ["q1", "theta", "u", "energy"]    # columns of the CSV, one panel each ("x:y": y vs x)
//! [params]            # every model parameter, as numbers
//! [initial]           # coordinates (missing ones start at 0)
//! [initial_velocity]  # velocities (missing ones start at 0)
//! [inputs]            # expressions of t, coordinates, `<coord>_dot` and parameters
//! [prescribed]        # coordinates that follow a law of t: theta = "0.5*t^2"
//! [integrator]        # method = "rk4" | "dopri5" | "hht" | "radau"; rtol, atol, step, alpha,
//!                     # max_step,
//!                     # newton_rtol, newton_atol,
//!                     # jacobian = "exact" | "finite-differences" (hht's Newton matrix)
//!                     # velocity_error = "full" | "per-step" (radau)
//! [record]            # extra CSV columns: name = expression (may also use inputs, outputs,
//!                     # `kinetic`, `potential`, `energy`)
//! ```

mod reader;

use std::fmt;
use std::path::PathBuf;

/// Most rows a run may produce: a mistyped `output_interval` is an error, not a run that
/// exhausts memory (a million rows of twenty columns is 160 MB).
pub const MAX_ROWS: f64 = 1e6;

/// A place in a scenario file: `file:line:column`, with the TOML key it belongs to.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Location {
    /// The scenario file as given (or `<built-in default>`).
    pub file: String,
    /// 1-based line; 0 for the file as a whole (a key that is missing).
    pub line: usize,
    /// 1-based column (0 with line 0).
    pub column: usize,
    /// The TOML key path, e.g. `inputs.tau`.
    pub key: String,
}

impl fmt::Display for Location {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        if self.line == 0 {
            f.write_str(&self.file)?;
        } else {
            write!(f, "{}:{}:{}", self.file, self.line, self.column)?;
        }
        if !self.key.is_empty() {
            write!(f, " (`{}`)", self.key)?;
        }
        Ok(())
    }
}

/// An error in a scenario file, located.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{location}: {message}")]
pub struct ScenarioError {
    /// Where.
    pub location: Location,
    /// What is wrong, and the rule.
    pub message: String,
}

/// The integration method a scenario asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Method {
    /// Fixed-step classical Runge-Kutta.
    Rk4,
    /// Adaptive Dormand-Prince 5(4).
    Dopri5,
    /// Implicit HHT-alpha with Newton iterations, for stiff models.
    Hht,
    /// Implicit three-stage Radau IIA (order 5), for tight tolerances on stiff models.
    Radau,
}

impl Method {
    /// The name used in scenario files.
    pub fn name(self) -> &'static str {
        match self {
            Method::Rk4 => "rk4",
            Method::Dopri5 => "dopri5",
            Method::Hht => "hht",
            Method::Radau => "radau",
        }
    }
}

/// Integrator settings (`None`: the method's default).
#[derive(Clone, Debug, PartialEq)]
pub struct IntegratorSpec {
    /// The method.
    pub method: Method,
    /// Relative tolerance of the error control (dopri5; hht, which then adapts its step).
    pub rtol: Option<f64>,
    /// Absolute tolerance.
    pub atol: Option<f64>,
    /// Step size (rk4, hht) or first step (dopri5, radau).
    pub step: Option<f64>,
    /// HHT-alpha's `alpha` in `[-1/3, 0]`.
    pub alpha: Option<f64>,
    /// Largest step dopri5, radau or adaptive hht may take.
    pub max_step: Option<f64>,
    /// HHT-alpha's Newton tolerances on the increments of `q` and `q'` (relative, absolute).
    pub newton_rtol: Option<f64>,
    /// See `newton_rtol`.
    pub newton_atol: Option<f64>,
    /// HHT-alpha's Newton matrix by finite differences even where the model has exact
    /// Jacobians (`jacobian = "finite-differences"`; the default is `"exact"`), to compare.
    pub finite_differences: bool,
    /// Dense factorisations of `M` and of Newton's matrix even where the model reports an
    /// arrow structure (`linear_solve = "dense"`; the default is `"structured"`), to compare.
    pub dense_solve: bool,
    /// Radau's velocity errors scaled by the step (`velocity_error = "per-step"`, RADAU5's
    /// index-2 scaling; the default is `"full"`), for fine meshes whose highest modes ring.
    pub velocity_error_per_step: bool,
}

/// `[arm]`: which instants the strobe picture of the arm shows, and how much its deflections
/// are exaggerated.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmSpec {
    /// The instants drawn.
    pub instants: Instants,
    /// Deflections are drawn this many times their size (1: to scale).
    pub exaggeration: f64,
}

impl Default for ArmSpec {
    fn default() -> Self {
        ArmSpec {
            instants: Instants::Count(9),
            exaggeration: 1.0,
        }
    }
}

/// The instants of the arm picture.
#[derive(Clone, Debug, PartialEq)]
pub enum Instants {
    /// This many, evenly spaced from the start to the end of the run.
    Count(usize),
    /// These times (those past the end of the run are left out).
    Times(Vec<f64>),
}

/// A named number with its location.
#[derive(Clone, Debug, PartialEq)]
pub struct Value<T> {
    /// The key (`rho_a`, `u`).
    pub name: String,
    /// The value.
    pub value: T,
    /// Where the value was written.
    pub at: Location,
}

/// A parsed scenario, not yet checked against a model.
#[derive(Clone, Debug, PartialEq)]
pub struct Scenario {
    /// The model file, resolved against the scenario's directory.
    pub model: PathBuf,
    /// Where `model` was written.
    pub model_at: Location,
    /// `[params]`.
    pub params: Vec<Value<f64>>,
    /// Where `[params]` starts (the file's start when it is missing).
    pub params_at: Location,
    /// `[initial]`.
    pub initial: Vec<Value<f64>>,
    /// `[initial_velocity]`.
    pub initial_velocity: Vec<Value<f64>>,
    /// `[inputs]`: expression texts.
    pub inputs: Vec<Value<String>>,
    /// `[record]`: extra columns.
    pub record: Vec<Value<String>>,
    /// `[prescribed]`: coordinates that follow a law of time, `theta = "0.5*t^2"`.
    pub prescribed: Vec<Value<String>>,
    /// `[integrator]`.
    pub integrator: IntegratorSpec,
    /// End time, positive.
    pub t_end: f64,
    /// Sampling interval of the CSV, positive.
    pub output_interval: f64,
    /// Events that end the run.
    pub stop_when: Vec<Value<String>>,
    /// Events logged each time they become true, without stopping the run.
    pub record_when: Vec<Value<String>>,
    /// Panels to plot, each a list of columns (`x:y` draws `y` against `x`).
    pub plot: Vec<Vec<Value<String>>>,
    /// `[arm]`: the instants of the arm picture and its exaggeration of the deflections.
    pub arm: ArmSpec,
    /// The scenario file's name for messages.
    pub file: String,
}

/// 1-based line and column of a byte offset.
pub fn line_column(text: &str, offset: usize) -> (usize, usize) {
    let mut offset = offset.min(text.len());
    while !text.is_char_boundary(offset) {
        offset -= 1;
    }
    let before = &text[..offset];
    let line = before.matches('\n').count() + 1;
    let column = before.rsplit('\n').next().map_or(0, |l| l.chars().count()) + 1;
    (line, column)
}
