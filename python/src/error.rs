//! What can go wrong behind a Python `Model`, as values: `lib.rs` turns each into the Python
//! exception that fits it, with the runtime's own message.

use flexlink::dynamics::DynamicsError;
use flexlink::kernels::InterpretError;
use flexlink::model::{EvalError, ModelError};

/// A model that cannot be built, set or evaluated.
#[derive(Debug, thiserror::Error)]
pub(crate) enum EngineError {
    /// `evaluator=` names no implementation.
    #[error("unknown evaluator `{0}`; expected `jit` or `interpreter`")]
    UnknownEvaluator(String),
    /// The derived model cannot be interpreted.
    #[error(transparent)]
    Interpret(#[from] InterpretError),
    /// The parameters do not fit the model.
    #[error(transparent)]
    Parameters(#[from] ModelError),
    /// An evaluation of `M`, `K`, `r` or the outputs failed.
    #[error(transparent)]
    Evaluation(#[from] EvalError),
    /// The accelerations failed as a simulation's right-hand side would.
    #[error(transparent)]
    Dynamics(#[from] DynamicsError),
    /// The fused kernel alone was asked for, and the model has none (or it did not finish).
    #[error("no fused kernel ran")]
    NoFusedKernel,
    /// A batch's worker thread left the shared record of failures poisoned.
    #[error("a worker thread failed")]
    WorkerFailed,
}

/// The first state of a batch that failed, and why.
#[derive(Debug)]
pub(crate) struct StateFailure {
    /// The state's index in the batch.
    pub index: usize,
    /// What failed there.
    pub error: EngineError,
}

impl StateFailure {
    /// The failure of state `index`.
    pub(crate) fn at(index: usize, error: impl Into<EngineError>) -> StateFailure {
        StateFailure {
            index,
            error: error.into(),
        }
    }
}

/// A panic inside the library, caught before it reaches Python.
#[derive(Debug, thiserror::Error)]
#[error("internal error in flexlink: {0}")]
pub(crate) struct InternalError(pub String);

impl InternalError {
    /// The error of a caught panic's payload.
    pub(crate) fn from_panic(payload: Box<dyn std::any::Any + Send>) -> InternalError {
        let text = payload
            .downcast_ref::<String>()
            .map(String::as_str)
            .or_else(|| payload.downcast_ref::<&str>().copied())
            .unwrap_or("unknown cause");
        InternalError(text.to_owned())
    }
}
