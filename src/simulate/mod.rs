//! `flexlink simulate`: scenario files, input laws and events, the simulation loop, and its
//! CSV, SVG and JSON output.
//!
//! The driver is generic over [`Model`]; which model implementation runs (a generated kernel
//! compiled into the binary, or the interpreter of a freshly derived model) is decided by a
//! [`ModelLoader`], so the loop itself never knows.

/// Calls `$callback!(args.., D1 = 1, ..)` with every coordinate count `simulate` supports: the
/// one list to extend (each entry instantiates the integrators and the driver once more, which
/// costs compile time; see `SUPPORTED_DIMENSIONS`).
macro_rules! with_dimensions {
    ($callback:ident $(, $arg:expr)*) => {
        $callback! {
            $($arg,)*
            D1 = 1, D2 = 2, D3 = 3, D4 = 4, D5 = 5, D6 = 6, D7 = 7, D8 = 8, D9 = 9, D10 = 10,
            D11 = 11, D12 = 12, D14 = 14, D16 = 16, D18 = 18, D34 = 34
        }
    };
}

mod driver;
mod expr;
mod output;
mod scenario;
mod symbolic;
mod work;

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

/// How messages name the built-in default scenario.
const DEFAULT_FILE: &str = "<built-in default scenario>";

/// A model of any supported dimension, boxed, with a word on how it is evaluated.
pub struct LoadedModel {
    /// Which implementation runs, for the summary (e.g. `generated kernel`, `interpreter`).
    pub evaluator: String,
    /// The model.
    pub model: AnyModel,
}

macro_rules! any_model {
    ($($variant:ident = $n:literal),*) => {
        /// A model whose dimension is known only at run time (see [`SUPPORTED_DIMENSIONS`]).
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

with_dimensions!(any_model);

/// The coordinate counts [`AnyModel`] covers: every small model, and beams of 6, 7, 8 and 16
/// Hermite elements with a particle (`2 N + 2` coordinates). Each dimension instantiates the
/// integrators and the driver once more, so the list is kept short.
pub const SUPPORTED_DIMENSIONS: &str = "1 to 12, 14, 16, 18 or 34 coordinates";

/// Turns a model file (its path and text) into a runnable model.
pub type ModelLoader = dyn Fn(&Path, &str) -> Result<LoadedModel, String>;

/// The model files compiled into the binary, with the exact text their kernels were generated
/// from (a test of the generated kernels keeps them in step with these files).
const COMPILED: [(&str, &str); 5] = [
    (
        "beam_particle",
        include_str!("../../model/beam_particle.flex"),
    ),
    (
        "beam_particle_8",
        include_str!("../../model/beam_particle_8.flex"),
    ),
    (
        "beam_particle_seed",
        include_str!("../../model/beam_particle_seed.flex"),
    ),
    (
        "flexible_link",
        include_str!("../../model/flexible_link.flex"),
    ),
    (
        "two_link_flexible",
        include_str!("../../model/two_link_flexible.flex"),
    ),
];

/// The compiled kernel for a model text, when the text is one the binary was built from
/// (trailing spaces and line endings aside).
pub fn compiled_kernel(source_text: &str) -> Option<LoadedModel> {
    use crate::kernels::{
        BeamParticle, BeamParticle8, BeamParticleSeed, FlexibleLink, TwoLinkFlexible,
    };
    let same = |a: &str, b: &str| {
        a.lines()
            .map(str::trim_end)
            .eq(b.lines().map(str::trim_end))
    };
    let (name, _) = COMPILED.iter().find(|(_, text)| same(text, source_text))?;
    // A kernel whose dimension changed on regeneration fails to compile here, on purpose.
    let model = match *name {
        "beam_particle" => AnyModel::D4(Box::new(BeamParticle::new(Default::default()))),
        "beam_particle_8" => AnyModel::D18(Box::new(BeamParticle8::new(Default::default()))),
        "beam_particle_seed" => AnyModel::D4(Box::new(BeamParticleSeed::new(Default::default()))),
        "flexible_link" => AnyModel::D3(Box::new(FlexibleLink::new(Default::default()))),
        "two_link_flexible" => AnyModel::D10(Box::new(TwoLinkFlexible::new(Default::default()))),
        _ => return None,
    };
    Some(LoadedModel {
        evaluator: format!("generated kernel `flexlink_kernels::{name}`"),
        model,
    })
}

macro_rules! interpreted {
    ($eom:expr, $($variant:ident = $n:literal),*) => {
        match $eom.coordinates.len() {
            $($n => crate::kernels::InterpretedModel::<$n>::new($eom)
                .map(|m| Some(AnyModel::$variant(Box::new(m))))
                .map_err(|e| e.to_string()),)*
            _ => Ok(None),
        }
    };
}

/// The loader the CLI uses. A model file identical to one compiled into the binary runs on its
/// generated kernel; any other is derived at start-up and run by the interpreter of the same
/// shared-subexpression program the kernels are emitted from (on a mesh, the shared terms plus
/// those of the element holding the particle; [`DerivedModel`] is the reference it is checked
/// against).
pub fn load_model(path: &Path, source_text: &str) -> Result<LoadedModel, String> {
    if let Some(loaded) = compiled_kernel(source_text) {
        return Ok(loaded);
    }
    let eom = flexlink_codegen::EquationsOfMotion::from_source(source_text)
        .map_err(|d| d.render(&path.display().to_string(), source_text))?;
    let n = eom.coordinates.len();
    let model = with_dimensions!(interpreted, &eom)?.ok_or_else(|| {
        format!("the model has {n} coordinates; simulate supports {SUPPORTED_DIMENSIONS}")
    })?;
    Ok(LoadedModel {
        evaluator: "derived at start-up, interpreted".into(),
        model,
    })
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
            Ok(Scenario::parse(DEFAULT_SCENARIO, DEFAULT_FILE, &base)?)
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
    let text = match std::fs::read_to_string(path) {
        Ok(text) => text,
        // The built-in default also runs where the source tree is not at hand: its model is
        // compiled in.
        Err(_) if scenario.file == DEFAULT_FILE && path.ends_with("beam_particle.flex") => {
            COMPILED[0].1.to_string()
        }
        Err(source) => {
            return Err(SimulateError::Model {
                location: scenario.model_at.clone(),
                path: path.clone(),
                message: source.to_string(),
            })
        }
    };
    let mut loaded = loader(path, &text).map_err(|message| SimulateError::Model {
        location: scenario.model_at.clone(),
        path: path.clone(),
        message,
    })?;
    Ok(loaded
        .model
        .simulate(scenario, &loaded.evaluator, progress)?)
}
