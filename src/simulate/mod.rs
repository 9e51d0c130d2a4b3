//! `flexlink simulate`: scenario files, input laws and events, the simulation loop, and its
//! CSV, SVG and JSON output.
//!
//! The driver is generic over [`Model`]; which model implementation runs (a generated kernel
//! compiled into the binary, or the interpreter of a freshly derived model) is decided by a
//! [`ModelLoader`], so the loop itself never knows.

mod driver;
mod expr;
mod output;
mod scenario;
mod symbolic;

use std::path::{Path, PathBuf};

pub use driver::{simulate, Event, Report, MAX_ROWS};
pub use expr::{compile, CompileError, Compiled, CompiledCondition};
pub use output::{json, summary, write_csv, write_svg};
pub use scenario::{line_column, IntegratorSpec, Location, Method, Scenario, ScenarioError, Value};
pub use symbolic::{load_derived, DerivedModel};

use crate::model::Model;

/// The built-in default scenario: a hub slew of the flexible beam under a PD torque law while a
/// spring force moves the particle outward.
pub const DEFAULT_SCENARIO: &str = include_str!("../../scenarios/default.toml");

/// A model of any supported dimension, boxed, with a word on how it is evaluated.
pub struct LoadedModel {
    /// Which implementation runs, for the summary (e.g. `generated kernel`, `interpreter`).
    pub evaluator: String,
    /// The model.
    pub model: AnyModel,
}

macro_rules! any_model {
    ($($variant:ident = $n:literal),*) => {
        /// A model whose dimension is known only at run time (1 to 12 coordinates).
        pub enum AnyModel {
            $(
                #[doc = concat!("A model with ", stringify!($n), " coordinate(s).")]
                $variant(Box<dyn Model<$n> + Send>),
            )*
        }

        impl AnyModel {
            /// Runs [`simulate`] at the model's static dimension.
            pub fn simulate(
                &mut self,
                scenario: &Scenario,
                evaluator: &str,
                progress: &mut dyn FnMut(f64),
            ) -> Result<Report, ScenarioError> {
                match self {
                    $(AnyModel::$variant(m) => simulate::<$n, _>(m.as_mut(), scenario, evaluator, progress),)*
                }
            }

            /// The number of coordinates.
            pub fn dimension(&self) -> usize {
                match self {
                    $(AnyModel::$variant(_) => $n,)*
                }
            }
        }
    };
}

any_model!(
    D1 = 1,
    D2 = 2,
    D3 = 3,
    D4 = 4,
    D5 = 5,
    D6 = 6,
    D7 = 7,
    D8 = 8,
    D9 = 9,
    D10 = 10,
    D11 = 11,
    D12 = 12
);

/// Turns a model file (its path and text) into a runnable model.
pub type ModelLoader = dyn Fn(&Path, &str) -> Result<LoadedModel, String>;

/// The loader the CLI uses: derives the model file at start-up and evaluates the derivation
/// term by term. Generated kernels (for the models compiled into the binary) and a compiled
/// interpreter plug in here as they land.
pub fn load_model(path: &Path, source_text: &str) -> Result<LoadedModel, String> {
    load_derived(path, source_text)
}

/// Why a simulation could not start.
#[derive(Debug, thiserror::Error)]
pub enum SimulateError {
    /// The scenario file is wrong; the message carries its location.
    #[error(transparent)]
    Scenario(#[from] ScenarioError),
    /// A file could not be read or written.
    #[error("cannot {action} `{path}`: {source}")]
    Io {
        /// `read` or `write`.
        action: &'static str,
        /// The file.
        path: PathBuf,
        /// The system's reason.
        source: std::io::Error,
    },
    /// The model file could not be loaded.
    #[error("{location}: cannot load model `{path}`: {message}")]
    Model {
        /// Where the scenario names the model.
        location: Location,
        /// The model file.
        path: PathBuf,
        /// The loader's reason.
        message: String,
    },
}

/// Reads a scenario file (or the built-in default when `path` is `None`).
pub fn read_scenario(path: Option<&Path>) -> Result<Scenario, SimulateError> {
    match path {
        None => {
            let base = Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
            Ok(Scenario::parse(
                DEFAULT_SCENARIO,
                "<built-in default scenario>",
                &base,
            )?)
        }
        Some(p) => {
            let text = std::fs::read_to_string(p).map_err(|source| SimulateError::Io {
                action: "read",
                path: p.to_path_buf(),
                source,
            })?;
            let base = p
                .parent()
                .map_or_else(|| PathBuf::from("."), Path::to_path_buf);
            let base = if base.as_os_str().is_empty() {
                PathBuf::from(".")
            } else {
                base
            };
            Ok(Scenario::parse(&text, &p.display().to_string(), &base)?)
        }
    }
}

/// Loads the scenario's model with `loader` and runs it.
pub fn run(
    scenario: &Scenario,
    loader: &ModelLoader,
    progress: &mut dyn FnMut(f64),
) -> Result<Report, SimulateError> {
    let path = &scenario.model;
    let text = std::fs::read_to_string(path).map_err(|source| SimulateError::Model {
        location: scenario.model_at.clone(),
        path: path.clone(),
        message: source.to_string(),
    })?;
    let mut loaded = loader(path, &text).map_err(|message| SimulateError::Model {
        location: scenario.model_at.clone(),
        path: path.clone(),
        message,
    })?;
    Ok(loaded
        .model
        .simulate(scenario, &loaded.evaluator, progress)?)
}
