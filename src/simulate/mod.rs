//! `flexlink simulate`: scenario files, input laws, prescribed motion and events, the
//! simulation loop, and its CSV, SVG and JSON output.
//!
//! The driver is generic over [`Model`]; which model implementation runs (a generated kernel
//! compiled into the binary, or the interpreter of a freshly derived model) is decided by a
//! [`ModelLoader`], so the loop itself never knows.

mod animate;
mod arm;
mod derivative;
mod driver;
mod events;
mod expr;
mod figure;
mod output;
mod picture;
mod plot;
mod prescribed;
mod raster;
mod scenario;
mod setup;
mod slots;
mod symbolic;
mod work;

use std::path::{Path, PathBuf};

pub use animate::{animation, write_arm_animation};
pub use arm::{ArmFrames, Frame, View};
pub use derivative::derivative;
pub use driver::{simulate, Event, Report};
pub use events::EVENT_SAMPLES;
pub use expr::{compile, CompileError, Compiled, CompiledCondition};
pub use figure::{FigureError, ShapeError};
pub use output::{csv_header_comment, csv_number, json, summary, write_csv};
pub use picture::{write_arm_png, write_arm_svg};
pub use plot::{axis_label, label, write_png_plot, write_svg};
pub(crate) use raster::register_font;
pub use scenario::{
    line_column, ArmSpec, Instants, IntegratorSpec, Location, Method, Scenario, ScenarioError,
    Value, MAX_ROWS,
};
pub use symbolic::{load_derived, DerivedModel};

use crate::evaluator::{compile_at_run_time, fallback_note, Evaluator, RunTimeCompiled};
use crate::kernels::{InterpretError, InterpretedModel};
use crate::model::{Allocator, DefaultAllocator, Dim, Dyn, Model};

/// The built-in default scenario: a hub slew of the flexible beam under a PD torque law while a
/// spring force moves the particle outward.
pub const DEFAULT_SCENARIO: &str = include_str!("../../scenarios/default.toml");

/// How messages name the built-in default scenario.
const DEFAULT_FILE: &str = "<built-in default scenario>";

/// A runnable model, boxed, with a word on how it is evaluated.
pub struct LoadedModel {
    /// Which implementation runs, for the summary (e.g. `generated kernel`, `interpreter`).
    pub evaluator: String,
    /// The model.
    pub model: AnyModel,
    /// Which evaluator runs it, as the JSON key `evaluator` names it.
    pub kind: Evaluator,
    /// Why the evaluator asked for is not the one that runs (the run-time compiler refused
    /// the model, or no kernel of it is compiled in), in one line.
    pub fallback: Option<String>,
}

/// A model of any dimension behind one type: a compiled kernel keeps its static `Const<N>`
/// (the driver is instantiated for it once, when it is boxed), a model derived at start-up
/// runs at `Dyn`. No list of supported sizes: any [`Model`] can be boxed.
pub struct AnyModel(Box<dyn Runnable + Send>);

/// The object-safe face of a [`Model`] at its own dimension.
trait Runnable {
    fn simulate(
        &mut self,
        scenario: &Scenario,
        evaluator: &str,
        progress: &mut dyn FnMut(f64),
    ) -> Result<Report, ScenarioError>;

    fn dimension(&self) -> usize;

    fn name(&self) -> &str;
}

struct Erased<M, D>(M, std::marker::PhantomData<fn() -> D>);

impl<D: Dim, M: Model<D>> Runnable for Erased<M, D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    fn simulate(
        &mut self,
        scenario: &Scenario,
        evaluator: &str,
        progress: &mut dyn FnMut(f64),
    ) -> Result<Report, ScenarioError> {
        simulate::<D, M>(&mut self.0, scenario, evaluator, progress)
    }

    fn dimension(&self) -> usize {
        self.0.dimension().value()
    }

    fn name(&self) -> &str {
        self.0.name()
    }
}

impl AnyModel {
    /// Boxes a model of any dimension.
    pub fn new<D: Dim, M: Model<D> + Send + 'static>(model: M) -> Self
    where
        DefaultAllocator: Allocator<D> + Allocator<D, D>,
    {
        AnyModel(Box::new(Erased(model, std::marker::PhantomData)))
    }

    /// Runs [`simulate`] at the model's own dimension.
    pub fn simulate(
        &mut self,
        scenario: &Scenario,
        evaluator: &str,
        progress: &mut dyn FnMut(f64),
    ) -> Result<Report, ScenarioError> {
        self.0.simulate(scenario, evaluator, progress)
    }

    /// The number of coordinates.
    pub fn dimension(&self) -> usize {
        self.0.dimension()
    }

    /// The model's name.
    pub fn name(&self) -> &str {
        self.0.name()
    }
}

/// Why a model file could not be turned into a runnable model.
#[derive(Debug)]
pub enum LoadError {
    /// The model file does not derive (a syntax or semantic error); displayed as the rendered
    /// diagnostics with `file:line:col`.
    Derive {
        /// The model file, as messages name it.
        file: String,
        /// Its text.
        source_text: String,
        /// What is wrong with it.
        diagnostics: flexlink_codegen::Diagnostics,
    },
    /// The derived equations could not be compiled for the interpreter.
    Interpret(InterpretError),
    /// The reason of a loader other than the built-in ones (one that builds hand-written
    /// models, say).
    Custom(Box<dyn std::error::Error + Send + Sync>),
}

impl LoadError {
    /// The diagnostics of a model file that does not derive.
    pub fn derive(path: &Path, text: &str, diagnostics: flexlink_codegen::Diagnostics) -> Self {
        LoadError::Derive {
            file: path.display().to_string(),
            source_text: text.to_string(),
            diagnostics,
        }
    }
}

impl std::fmt::Display for LoadError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            LoadError::Derive {
                file,
                source_text,
                diagnostics,
            } => f.write_str(&diagnostics.render(file, source_text)),
            LoadError::Interpret(e) => e.fmt(f),
            LoadError::Custom(e) => e.fmt(f),
        }
    }
}

impl std::error::Error for LoadError {
    fn source(&self) -> Option<&(dyn std::error::Error + 'static)> {
        match self {
            LoadError::Derive { .. } => None,
            LoadError::Interpret(e) => Some(e),
            LoadError::Custom(e) => Some(e.as_ref()),
        }
    }
}

impl From<InterpretError> for LoadError {
    fn from(e: InterpretError) -> Self {
        LoadError::Interpret(e)
    }
}

/// Turns a model file (its path and text) into a runnable model.
pub type ModelLoader = dyn Fn(&Path, &str) -> Result<LoadedModel, LoadError>;

/// The model files compiled into the binary, with the exact text their kernels were generated
/// from (a test of the generated kernels keeps them in step with these files).
const COMPILED: [(&str, &str); 6] = [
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
    ("spatial_arm", include_str!("../../model/spatial_arm.flex")),
    (
        "two_link_flexible",
        include_str!("../../model/two_link_flexible.flex"),
    ),
];

/// The name of the kernel compiled into the binary from this model text (`beam_particle`,
/// `two_link_flexible`, ...), when the text is one the binary was built from (trailing spaces
/// and line endings aside); other front ends (the Python package) pick their own adapter by it.
pub fn compiled_kernel_name(source_text: &str) -> Option<&'static str> {
    let same = |a: &str, b: &str| {
        a.lines()
            .map(str::trim_end)
            .eq(b.lines().map(str::trim_end))
    };
    COMPILED
        .iter()
        .find(|(_, text)| same(text, source_text))
        .map(|(name, _)| *name)
}

/// The compiled kernel for a model text, when the text is one the binary was built from
/// (trailing spaces and line endings aside).
pub fn compiled_kernel(source_text: &str) -> Option<LoadedModel> {
    use crate::kernels::{
        BeamParticle, BeamParticle8Mesh, BeamParticleSeed, FlexibleLink, SpatialArm,
        TwoLinkFlexible,
    };
    let name = compiled_kernel_name(source_text)?;
    let model = match name {
        "beam_particle" => AnyModel::new(BeamParticle::new(Default::default())),
        "beam_particle_8" => AnyModel::new(BeamParticle8Mesh::new(Default::default())),
        "beam_particle_seed" => AnyModel::new(BeamParticleSeed::new(Default::default())),
        "flexible_link" => AnyModel::new(FlexibleLink::new(Default::default())),
        "spatial_arm" => AnyModel::new(SpatialArm::new(Default::default())),
        "two_link_flexible" => AnyModel::new(TwoLinkFlexible::new(Default::default())),
        _ => return None,
    };
    Some(LoadedModel {
        evaluator: format!("generated kernel `flexlink_kernels::{name}`"),
        model,
        kind: Evaluator::Compiled,
        fallback: None,
    })
}

/// The loader the CLI uses by default: [`load_model_with`] and [`Evaluator::Compiled`], so a
/// model file identical to one compiled into the binary runs on its generated kernel and any
/// other is compiled at run time.
pub fn load_model(path: &Path, source_text: &str) -> Result<LoadedModel, LoadError> {
    load(path, source_text, Evaluator::Compiled, false)
}

/// Loads a model file for `evaluator`. `Compiled`: the generated kernel when the text is one
/// the binary was built from, otherwise the model derived at start-up and compiled at run
/// time. `Jit`: derived and compiled at run time ([`JitModel`]). `Interpreter`: derived and
/// run by the interpreter of the same shared-subexpression program ([`InterpretedModel`]; on
/// a mesh the element programs and their assembly). When the run-time compiler refuses the
/// model (a mesh, a machine it does not support), the interpreter runs it and
/// [`LoadedModel::fallback`] says why.
pub fn load_model_with(
    path: &Path,
    source_text: &str,
    evaluator: Evaluator,
) -> Result<LoadedModel, LoadError> {
    load(path, source_text, evaluator, true)
}

/// [`load_model_with`]; a `Compiled` request for a model without a generated kernel is noted
/// in [`LoadedModel::fallback`] when `asked`.
fn load(
    path: &Path,
    source_text: &str,
    evaluator: Evaluator,
    asked: bool,
) -> Result<LoadedModel, LoadError> {
    if evaluator == Evaluator::Compiled {
        if let Some(loaded) = compiled_kernel(source_text) {
            return Ok(loaded);
        }
    }
    let eom = flexlink_codegen::EquationsOfMotion::from_source_for_kernels(source_text)
        .map_err(|d| LoadError::derive(path, source_text, d))?;
    refuse_warnings(path, source_text, &eom)?;
    let mut fallback = (asked && evaluator == Evaluator::Compiled).then(|| {
        format!(
            "model `{}` has no kernel compiled into the binary; compiled at run time",
            eom.name
        )
    });
    if evaluator != Evaluator::Interpreter {
        let (model, evaluator) = match compile_at_run_time(&eom)? {
            Ok(RunTimeCompiled::Whole(model)) => (
                AnyModel::new(*model),
                "derived at start-up, compiled at run time",
            ),
            Ok(RunTimeCompiled::Mesh(model)) => (
                AnyModel::new(*model),
                "derived at start-up, element kernels compiled at run time",
            ),
            Err(refusal) => {
                fallback = Some(fallback_note(&refusal));
                return interpreted(&eom, fallback);
            }
        };
        return Ok(LoadedModel {
            evaluator: evaluator.into(),
            model,
            kind: Evaluator::Jit,
            fallback,
        });
    }
    interpreted(&eom, fallback)
}

/// The interpreter on `eom`, with the note saying why it runs when another was asked for.
fn interpreted(
    eom: &flexlink_codegen::EquationsOfMotion,
    fallback: Option<String>,
) -> Result<LoadedModel, LoadError> {
    let model = InterpretedModel::<Dyn>::new(eom)?;
    Ok(LoadedModel {
        evaluator: "derived at start-up, interpreted".into(),
        model: AnyModel::new(model),
        kind: Evaluator::Interpreter,
        fallback,
    })
}

/// A model with warnings (a coordinate without inertia) derives but cannot be integrated: its
/// warnings become the error, before any step.
pub fn refuse_warnings(
    path: &Path,
    text: &str,
    eom: &flexlink_codegen::EquationsOfMotion,
) -> Result<(), LoadError> {
    let items = eom.warnings();
    if items.is_empty() {
        return Ok(());
    }
    Err(LoadError::derive(
        path,
        text,
        flexlink_codegen::Diagnostics { items },
    ))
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
    /// The model file could not be read.
    #[error("{location}: cannot load model `{path}`: {source}")]
    ModelFile {
        /// Where the scenario names the model.
        location: Location,
        /// The model file.
        path: PathBuf,
        /// The system's reason.
        source: std::io::Error,
    },
    /// The model file could not be loaded.
    #[error("{location}: cannot load model `{path}`: {source}")]
    Model {
        /// Where the scenario names the model.
        location: Location,
        /// The model file.
        path: PathBuf,
        /// The loader's reason.
        source: Box<LoadError>,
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
            return Err(SimulateError::ModelFile {
                location: scenario.model_at.clone(),
                path: path.clone(),
                source,
            })
        }
    };
    let mut loaded = loader(path, &text).map_err(|source| SimulateError::Model {
        location: scenario.model_at.clone(),
        path: path.clone(),
        source: Box::new(source),
    })?;
    let mut report = loaded
        .model
        .simulate(scenario, &loaded.evaluator, progress)?;
    report.evaluator_kind = Some(loaded.kind);
    report.fallback = loaded.fallback;
    Ok(report)
}
