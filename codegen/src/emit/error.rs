//! Why a model could not be emitted, and why a kernel file could not be generated.

use std::path::PathBuf;

use crate::lower::dag::CseError;

/// Why a model could not be emitted.
#[derive(Debug, thiserror::Error)]
pub enum EmitError {
    /// The expressions could not be turned into a DAG.
    #[error(transparent)]
    Cse(#[from] CseError),
    /// Two generated constants would have the same name, e.g. a coordinate `n` and `N`.
    #[error("generated name `{name}` is used twice; rename the declaration that produces it")]
    NameClash {
        /// The clashing constant name.
        name: String,
    },
    /// The mesh nodes must be numbers fixed by the parameters; a node that moves with the state
    /// (a bound written with a coordinate) cannot select an element before the state is known.
    #[error("the mesh nodes of `{model}` depend on the state; bound the space by parameters")]
    MovingMesh {
        /// The model.
        model: String,
    },
    /// C reserves the word as a keyword, so the C kernels cannot use it as a name.
    #[error("`{name}` is a C keyword; rename it to emit C kernels")]
    CKeyword {
        /// The model or parameter name.
        name: String,
    },
    /// The emitted tokens did not parse as a Rust file (a defect of the emitter).
    #[error("emitted code does not parse: {message}")]
    Syntax {
        /// The parser's message.
        message: String,
    },
    /// One of the errors above, in the model file `file` (the path as the user wrote it).
    #[error("{file}: error: {error}")]
    InFile {
        /// The model file.
        file: String,
        /// What went wrong in it.
        error: Box<EmitError>,
    },
    /// A model file could not be read or has errors; the message is fully rendered.
    #[error("{message}")]
    Model {
        /// The rendered diagnostics, `model/x.flex:line:col: error: ...`.
        message: String,
    },
}

/// Why [`crate::generate_file`] wrote nothing.
#[derive(Debug, thiserror::Error)]
pub enum GenerateError {
    /// The model file could not be read; usually a path relative to another directory than
    /// the current one (a build script runs in its package's root).
    #[error("cannot read model `{}`: {source}", path.display())]
    Read {
        /// The model file, as given.
        path: PathBuf,
        /// The reason.
        source: std::io::Error,
    },
    /// The model has errors, or its kernels could not be emitted; displayed as the rendered
    /// diagnostics (`model/x.flex:line:col: error: ...` with the path as given, the source
    /// line, carets and `found N errors`), the text `model!` reports for the same file.
    #[error(transparent)]
    Emit(#[from] EmitError),
    /// The output file could not be written; usually a missing directory or no permission.
    #[error("cannot write `{}`: {source}", path.display())]
    Write {
        /// The output file, as given.
        path: PathBuf,
        /// The reason.
        source: std::io::Error,
    },
}
