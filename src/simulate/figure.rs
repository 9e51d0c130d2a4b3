//! Why a figure (the time plots, the strobe picture, the animation) could not be made: drawing
//! failed, the file could not be written, or the shapes could not be evaluated at a row.

use std::path::{Path, PathBuf};

use crate::model::EvalError;

/// Why a figure was not written. The file's path is kept so the message can name it.
#[derive(Debug, thiserror::Error)]
pub enum FigureError {
    /// The plotting library refused to draw (its error types differ per backend; its message
    /// is kept).
    #[error("cannot draw `{}`: {message}", path.display())]
    Draw {
        /// The figure's file.
        path: PathBuf,
        /// The plotting library's message.
        message: String,
    },
    /// The file could not be created or written.
    #[error("cannot write `{}`: {source}", path.display())]
    Write {
        /// The figure's file.
        path: PathBuf,
        /// The operating system's error.
        source: std::io::Error,
    },
    /// The PNG encoder failed.
    #[error("cannot write `{}`: {source}", path.display())]
    Encode {
        /// The figure's file.
        path: PathBuf,
        /// The encoder's error.
        source: png::EncodingError,
    },
}

impl FigureError {
    /// A drawing error of the plotting library, for the figure at `path`.
    pub(super) fn draw(path: &Path, e: impl std::fmt::Display) -> FigureError {
        FigureError::Draw {
            path: path.to_path_buf(),
            message: e.to_string(),
        }
    }

    /// A failed write of the figure at `path`.
    pub(super) fn write(path: &Path, source: std::io::Error) -> FigureError {
        FigureError::Write {
            path: path.to_path_buf(),
            source,
        }
    }

    /// A failed PNG encoding of the figure at `path`.
    pub(super) fn encode(path: &Path, source: png::EncodingError) -> FigureError {
        FigureError::Encode {
            path: path.to_path_buf(),
            source,
        }
    }
}

/// Why the arm's shapes could not be drawn at a row of the run (kept in the report as its
/// message: the run's rows and plots are still written).
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum ShapeError {
    /// A row shorter than the model's coordinates.
    #[error("a row without its coordinates")]
    ShortRow,
    /// The model's shape functions failed.
    #[error("cannot evaluate the shapes: {0}")]
    Evaluate(#[from] EvalError),
}
