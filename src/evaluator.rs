//! Which implementation evaluates a model: the kernels compiled into the binary, the kernels
//! compiled at run time ([`crate::kernels::JitModel`]), or the DAG interpreter
//! ([`crate::kernels::InterpretedModel`]), the reference.

pub mod at_state;

use crate::kernels::{InterpretError, InterpretedModel, JitModel, JitModelError};
use crate::model::{Dyn, Model};

/// An evaluator of a model's kernels, as `--evaluator` and the JSON key `evaluator` name it.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Evaluator {
    /// The generated Rust kernel compiled into the binary (only for the model files it was
    /// generated from).
    Compiled,
    /// The lowered programs compiled to native code at run time (Cranelift); the default for
    /// every model not compiled in.
    #[default]
    Jit,
    /// The DAG interpreter, the reference.
    Interpreter,
}

impl Evaluator {
    /// Every evaluator, in the order `--help` lists them.
    pub const ALL: [Evaluator; 3] = [Evaluator::Jit, Evaluator::Interpreter, Evaluator::Compiled];

    /// The word naming it: `compiled`, `jit` or `interpreter`.
    pub fn as_str(self) -> &'static str {
        match self {
            Evaluator::Compiled => "compiled",
            Evaluator::Jit => "jit",
            Evaluator::Interpreter => "interpreter",
        }
    }
}

impl std::fmt::Display for Evaluator {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// An evaluator name that is none of `compiled`, `jit`, `interpreter`.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("unknown evaluator `{0}`: expected `jit`, `interpreter` or `compiled`")]
pub struct UnknownEvaluator(pub String);

impl std::str::FromStr for Evaluator {
    type Err = UnknownEvaluator;

    fn from_str(s: &str) -> Result<Self, Self::Err> {
        Evaluator::ALL
            .into_iter()
            .find(|e| e.as_str() == s)
            .ok_or_else(|| UnknownEvaluator(s.to_string()))
    }
}

/// Why [`dynamic_model`] could not build a model.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum DynamicModelError {
    /// The interpreter's programs could not be built.
    #[error(transparent)]
    Interpret(#[from] InterpretError),
    /// `Evaluator::Compiled` asks for a kernel compiled into the binary, which equations
    /// derived at run time never have.
    #[error("model `{model}` has no kernel compiled into the binary; use `jit` or `interpreter`")]
    NotCompiledIn {
        /// The model.
        model: String,
    },
}

/// A model derived at run time, at a dimension chosen at run time, boxed, with the
/// evaluator that runs it and, when `Jit` was asked for but could not compile the model (a
/// mesh, a machine Cranelift does not support), the reason it fell back to the interpreter.
pub struct DynamicModel {
    /// The model, with parameters at zero until [`Model::set_parameters`].
    pub model: Box<dyn Model<Dyn> + Send>,
    /// Which evaluator runs it.
    pub evaluator: Evaluator,
    /// Why the run-time compiler was not used, when it was asked for and is not.
    pub fallback: Option<String>,
}

/// The model of `eom` evaluated by `evaluator` as a boxed [`Model<Dyn>`]: the constructor
/// for callers outside Rust's type system (the Python package) and for commands that take
/// `--evaluator`. `Jit` falls back to the interpreter, saying why in
/// [`DynamicModel::fallback`]; `Compiled` is an error (no derived model is compiled in).
pub fn dynamic_model(
    eom: &flexlink_codegen::EquationsOfMotion,
    evaluator: Evaluator,
) -> Result<DynamicModel, DynamicModelError> {
    let interpreted = |fallback| -> Result<DynamicModel, DynamicModelError> {
        Ok(DynamicModel {
            model: Box::new(InterpretedModel::<Dyn>::new(eom)?),
            evaluator: Evaluator::Interpreter,
            fallback,
        })
    };
    match evaluator {
        Evaluator::Compiled => Err(DynamicModelError::NotCompiledIn {
            model: eom.name.clone(),
        }),
        Evaluator::Interpreter => interpreted(None),
        Evaluator::Jit => match compile_at_run_time(eom)? {
            Ok(RunTimeCompiled::Whole(model)) => Ok(DynamicModel {
                model,
                evaluator: Evaluator::Jit,
                fallback: None,
            }),
            Ok(RunTimeCompiled::Mesh(model)) => Ok(DynamicModel {
                model,
                evaluator: Evaluator::Jit,
                fallback: None,
            }),
            Err(refusal) => interpreted(Some(fallback_note(&refusal))),
        },
    }
}

/// A model compiled at run time: every kernel of a model without a mesh, or on a mesh its
/// element programs (assembled as the interpreter assembles them).
pub(crate) enum RunTimeCompiled {
    /// Every kernel function compiled ([`JitModel`]).
    Whole(Box<JitModel<Dyn>>),
    /// The element programs of a mesh compiled ([`InterpretedModel::compile_mesh`]).
    Mesh(Box<InterpretedModel<Dyn>>),
}

/// The run-time compiler on `eom`; `Ok(Err(refusal))` when it refuses the model (the function
/// it refused, or the machine), for the interpreter to go on ([`fallback_note`] says so).
pub(crate) fn compile_at_run_time(
    eom: &flexlink_codegen::EquationsOfMotion,
) -> Result<Result<RunTimeCompiled, JitModelError>, InterpretError> {
    match JitModel::<Dyn>::new(eom) {
        Ok(model) => Ok(Ok(RunTimeCompiled::Whole(Box::new(model)))),
        Err(JitModelError::Mesh { .. }) => {
            let mut model = InterpretedModel::<Dyn>::new(eom)?;
            Ok(match model.compile_mesh() {
                Ok(_) => Ok(RunTimeCompiled::Mesh(Box::new(model))),
                Err(e) => Err(JitModelError::Compile(e)),
            })
        }
        Err(e) => Ok(Err(e)),
    }
}

/// The one line that says why a run goes on with the interpreter.
pub(crate) fn fallback_note(e: &JitModelError) -> String {
    format!("not compiled at run time ({e}); interpreted instead")
}
