//! `flexlink._flexlink`: the Python face of the flexlink runtime. A model file is derived when it
//! is loaded and evaluated, simulated, linearized and analysed by the same library calls as the
//! `flexlink` command line; the Python package (`python/flexlink/`) adds the result classes and
//! the interop with SciPy, python-control and pandas.

mod convert;
mod engine;
mod error;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Mutex, OnceLock};

use numpy::ndarray::Array2;
use numpy::{IntoPyArray, PyArray1};
use pyo3::create_exception;
use pyo3::exceptions::{PyOSError, PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use flexlink::linearize::{linearize, Arithmetic, LinearizeError, Options};
use flexlink::simulate::Scenario;
use flexlink_codegen::{Diagnostics, EquationsOfMotion};

use convert::{array, listed, shielded, toml_text, values, Numbers};
use engine::{build, Engine, Evaluator};
use error::{EngineError, InternalError, StateFailure};

create_exception!(
    flexlink,
    ModelError,
    PyValueError,
    "A model file that does not derive: `.path`, `.line`, `.column` and `.message` of its first \
     error; the text is the rendering of every error, as `flexlink derive` prints it."
);
create_exception!(
    flexlink,
    SimulationError,
    PyRuntimeError,
    "A run that stopped early; `.partial` holds the rows computed so far."
);

/// Batches at least this large are split over threads.
const THREADED_BATCH: usize = 4096;

/// How many states a thread of a split batch takes at a time.
const SHARE: usize = 1024;

/// The `ModelError` for the diagnostics of `source` (named `file` in the text).
fn model_error(py: Python<'_>, file: &str, source: &str, d: &Diagnostics) -> PyErr {
    let text = d.render(file, source);
    let first = d.items.iter().min_by_key(|i| (i.span.start, i.span.end));
    let err = ModelError::new_err(text.trim_end().to_string());
    let value = err.value(py);
    let (line, column, message) = first.map_or((1, 1, String::new()), |i| {
        (
            i.span.start.line.max(1),
            i.span.start.column.max(1),
            i.message.clone(),
        )
    });
    let set = || -> PyResult<()> {
        value.setattr("path", file)?;
        value.setattr("line", line)?;
        value.setattr("column", column)?;
        value.setattr("message", message)?;
        Ok(())
    };
    match set() {
        Ok(()) => err,
        Err(e) => e,
    }
}

/// The parameters in force and the model they are set on.
struct Current {
    engine: Box<dyn Engine>,
    params: Option<Vec<f64>>,
}

impl Current {
    /// Sets the parameters unless they are the ones already set.
    fn ensure(&mut self, params: &[f64]) -> PyResult<()> {
        if self.params.as_deref() != Some(params) {
            self.params = None;
            self.engine.set_parameters(params).map_err(value_error)?;
            self.params = Some(params.to_vec());
        }
        Ok(())
    }
}

/// The converted arguments of `accelerations`.
struct StateArgs<'py> {
    p: Vec<f64>,
    q: Numbers<'py>,
    qd: Numbers<'py>,
    u: Numbers<'py>,
    /// 0 when one set of inputs serves every state, else `m`.
    stride: usize,
    /// The number of states of a batch; `None` for one state of shape `(n,)`.
    batch: Option<usize>,
}

impl StateArgs<'_> {
    fn states(&self) -> usize {
        self.batch.unwrap_or(1)
    }
}

/// A model file, derived and ready to run. Built by `flexlink.load` and `flexlink.loads`.
#[pyclass(name = "_Model", module = "flexlink", subclass)]
struct PyModel {
    name: String,
    coordinates: Vec<String>,
    parameters: Vec<String>,
    inputs: Vec<String>,
    outputs: Vec<String>,
    units: Vec<(String, String)>,
    source: String,
    path: Option<String>,
    requested: String,
    evaluator: &'static str,
    fallback: Option<String>,
    label: String,
    current: Mutex<Current>,
    /// The equations with every piece derived (what `linearize` and `eigen` read), derived
    /// on first use: a mesh's pieces grow as the cube of its elements.
    full: OnceLock<EquationsOfMotion>,
}

impl PyModel {
    fn file(&self) -> &str {
        self.path.as_deref().unwrap_or("<string>")
    }

    fn lock(&self) -> PyResult<std::sync::MutexGuard<'_, Current>> {
        self.current
            .lock()
            .map_err(|_| PyRuntimeError::new_err("the model was poisoned by an earlier failure"))
    }

    fn full(&self, py: Python<'_>) -> PyResult<&EquationsOfMotion> {
        if let Some(eom) = self.full.get() {
            return Ok(eom);
        }
        let eom = EquationsOfMotion::from_source(&self.source)
            .map_err(|d| model_error(py, self.file(), &self.source, &d))?;
        Ok(self.full.get_or_init(|| eom))
    }

    fn inputs_or_zero(
        &self,
        inputs: Option<&Bound<'_, PyAny>>,
        partial: bool,
    ) -> PyResult<Vec<f64>> {
        match inputs {
            Some(u) if !u.is_none() => values(u, &self.inputs, "input", partial),
            _ if self.inputs.is_empty() || partial => Ok(vec![0.0; self.inputs.len()]),
            _ => Err(PyValueError::new_err(format!(
                "missing inputs; expected: {}",
                listed(&self.inputs)
            ))),
        }
    }

    /// The arguments of `accelerations`: parameters, one state or a batch of them, the
    /// inputs shared or one row per state, every shape checked against the model.
    fn state_args<'py>(
        &self,
        params: &Bound<'py, PyAny>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        inputs: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<StateArgs<'py>> {
        let p = values(params, &self.parameters, "parameter", false)?;
        let n = self.coordinates.len();
        let m = self.inputs.len();
        // One state by name, or arrays of one state or a batch.
        let state = |v: &Bound<'py, PyAny>, what: &str| -> PyResult<(Numbers<'py>, Vec<usize>)> {
            if v.is_instance_of::<PyDict>() {
                let v = values(v, &self.coordinates, what, false)?;
                return Ok((Numbers::Owned(v), vec![n]));
            }
            array(v)
        };
        let (q, q_shape) = state(q, "coordinate")?;
        let (qd, qd_shape) = state(qd, "velocity")?;
        if q_shape != qd_shape {
            return Err(PyValueError::new_err(format!(
                "`q` and `qd` must have the same shape, got {q_shape:?} and {qd_shape:?}"
            )));
        }
        let batch = match q_shape.as_slice() {
            [k] if *k == n => None,
            [b, k] if *k == n => Some(*b),
            other => {
                return Err(PyValueError::new_err(format!(
                "`q` must have shape ({n},) or (batch, {n}) for the coordinates {}, got {other:?}",
                listed(&self.coordinates)
            )))
            }
        };
        let states = batch.unwrap_or(1);
        // The inputs: one set for every state, or one row per state.
        let (u, stride) = match inputs {
            Some(obj) if !obj.is_none() && !obj.is_instance_of::<PyDict>() => {
                let (ua, shape) = array(obj)?;
                match shape.as_slice() {
                    [k] if *k == m => (ua, 0),
                    [b, k] if *k == m && batch == Some(*b) => (ua, m),
                    other => {
                        return Err(PyValueError::new_err(format!(
                            "`inputs` must have shape ({m},) or ({states}, {m}) for the inputs {}, got {other:?}",
                            listed(&self.inputs)
                        )))
                    }
                }
            }
            other => (Numbers::Owned(self.inputs_or_zero(other, false)?), 0),
        };
        if let Some(i) = u.slice().iter().position(|x| !x.is_finite()) {
            return Err(PyValueError::new_err(format!(
                "input `{}` = {} must be finite",
                self.inputs[i % m.max(1)],
                u.slice()[i]
            )));
        }
        Ok(StateArgs {
            p,
            q,
            qd,
            u,
            stride,
            batch,
        })
    }

    /// Every symbol's value for the exact analyses: parameters, coordinates, `<c>_dot`, inputs.
    fn env(
        &self,
        params: &Bound<'_, PyAny>,
        q: Option<&Bound<'_, PyAny>>,
        qd: Option<&Bound<'_, PyAny>>,
        inputs: Option<&Bound<'_, PyAny>>,
    ) -> PyResult<BTreeMap<String, f64>> {
        let p = values(params, &self.parameters, "parameter", false)?;
        let state = |v: Option<&Bound<'_, PyAny>>| match v {
            Some(v) if !v.is_none() => values(v, &self.coordinates, "coordinate", true),
            _ => Ok(vec![0.0; self.coordinates.len()]),
        };
        let (q, qd) = (state(q)?, state(qd)?);
        let u = self.inputs_or_zero(inputs, true)?;
        let mut env = BTreeMap::new();
        env.extend(self.parameters.iter().cloned().zip(p));
        env.extend(self.coordinates.iter().cloned().zip(q));
        env.extend(self.coordinates.iter().map(|c| format!("{c}_dot")).zip(qd));
        env.extend(self.inputs.iter().cloned().zip(u));
        Ok(env)
    }
}

fn matrix<'py>(py: Python<'py>, n: usize, m: usize, data: Vec<f64>) -> PyResult<Bound<'py, PyAny>> {
    let a =
        Array2::from_shape_vec((n, m), data).map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    Ok(a.into_pyarray(py).into_any())
}

fn dmatrix<'py>(py: Python<'py>, m: &nalgebra::DMatrix<f64>) -> PyResult<Bound<'py, PyAny>> {
    let data = (0..m.nrows())
        .flat_map(|i| (0..m.ncols()).map(move |j| m[(i, j)]))
        .collect();
    matrix(py, m.nrows(), m.ncols(), data)
}

#[pymethods]
impl PyModel {
    /// Derives `source` (named `path` in messages) and builds its model with `evaluator`
    /// (`"jit"` or `"interpreter"`).
    #[new]
    #[pyo3(signature = (source, path=None, evaluator="jit"))]
    fn new(
        py: Python<'_>,
        source: String,
        path: Option<String>,
        evaluator: &str,
    ) -> PyResult<Self> {
        shielded(|| {
            let choice = Evaluator::parse(evaluator).map_err(value_error)?;
            let file = path.clone().unwrap_or_else(|| "<string>".into());
            let eom = py
                .detach(|| EquationsOfMotion::from_source_for_kernels(&source))
                .map_err(|d| model_error(py, &file, &source, &d))?;
            let warnings = eom.warnings();
            if !warnings.is_empty() {
                return Err(model_error(
                    py,
                    &file,
                    &source,
                    &Diagnostics { items: warnings },
                ));
            }
            let built = build(&eom, &source, choice).map_err(value_error)?;
            let names = |v: Vec<&str>| v.into_iter().map(String::from).collect::<Vec<_>>();
            let mut units = Vec::new();
            let declared = eom
                .parameters
                .iter()
                .chain(&eom.coordinates)
                .chain(eom.inputs.iter().map(|(d, _)| d))
                .chain(eom.outputs.iter().map(|(d, _)| d));
            for d in declared {
                units.push((d.name.name.clone(), d.unit.clone().unwrap_or_default()));
            }
            Ok(PyModel {
                name: eom.name.clone(),
                coordinates: names(eom.coordinate_names()),
                parameters: names(eom.parameter_names()),
                inputs: names(eom.input_names()),
                outputs: eom
                    .outputs
                    .iter()
                    .map(|(d, _)| d.name.name.clone())
                    .collect(),
                units,
                source,
                path,
                requested: evaluator.to_string(),
                evaluator: built.evaluator,
                fallback: built.fallback,
                label: built.label,
                current: Mutex::new(Current {
                    engine: built.engine,
                    params: None,
                }),
                full: OnceLock::new(),
            })
        })
    }

    /// The model's name (`model NAME;`).
    #[getter]
    fn name(&self) -> &str {
        &self.name
    }

    /// Coordinate names, in state order.
    #[getter]
    fn coordinates(&self) -> Vec<String> {
        self.coordinates.clone()
    }

    /// Input names, in declaration order.
    #[getter]
    fn inputs(&self) -> Vec<String> {
        self.inputs.clone()
    }

    /// Parameter names, in declaration order.
    #[getter]
    fn parameters(&self) -> Vec<String> {
        self.parameters.clone()
    }

    /// Output names, in declaration order.
    #[getter]
    fn outputs(&self) -> Vec<String> {
        self.outputs.clone()
    }

    /// The unit of every parameter, coordinate, input and output (`""` where none is given).
    #[getter]
    fn units<'py>(&self, py: Python<'py>) -> PyResult<Bound<'py, PyDict>> {
        let d = PyDict::new(py);
        for (k, v) in &self.units {
            d.set_item(k, v)?;
        }
        Ok(d)
    }

    /// Which implementation runs: `"compiled"` (a generated kernel compiled into the package),
    /// `"jit"` (compiled at run time) or `"interpreter"`.
    #[getter]
    fn evaluator(&self) -> &str {
        self.evaluator
    }

    /// Why another evaluator runs than the one asked for (a mesh is interpreted), or `None`.
    #[getter]
    fn fallback(&self) -> Option<&str> {
        self.fallback.as_deref()
    }

    /// The evaluator that was asked for (`"jit"` or `"interpreter"`).
    #[getter]
    fn requested_evaluator(&self) -> &str {
        &self.requested
    }

    /// The model file's text.
    #[getter]
    fn source(&self) -> &str {
        &self.source
    }

    /// The path it was loaded from (`None` for `loads`).
    #[getter]
    fn path(&self) -> Option<&str> {
        self.path.as_deref()
    }

    /// M, K, r, the accelerations, the energies and the outputs at one state.
    #[pyo3(signature = (params, q, qd, inputs=None))]
    fn eval<'py>(
        &self,
        py: Python<'py>,
        params: &Bound<'py, PyAny>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        inputs: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        shielded(|| {
            let p = values(params, &self.parameters, "parameter", false)?;
            let qv = values(q, &self.coordinates, "coordinate", false)?;
            let qdv = values(qd, &self.coordinates, "velocity", false)?;
            let u = self.inputs_or_zero(inputs, false)?;
            let e = {
                let mut current = self.lock()?;
                current.ensure(&p)?;
                current
                    .engine
                    .evaluate(&qv, &qdv, &u)
                    .map_err(value_error)?
            };
            let n = self.coordinates.len();
            let out = PyDict::new(py);
            out.set_item("mass_matrix", matrix(py, n, n, e.mass)?)?;
            out.set_item("stiffness", matrix(py, n, n, e.stiffness)?)?;
            out.set_item("rhs", PyArray1::from_vec(py, e.rhs))?;
            out.set_item("qdd", PyArray1::from_vec(py, e.qdd))?;
            out.set_item("kinetic", e.kinetic)?;
            out.set_item("potential", e.potential)?;
            let outputs = PyDict::new(py);
            for (name, v) in self.outputs.iter().zip(e.outputs) {
                outputs.set_item(name, v)?;
            }
            out.set_item("outputs", outputs)?;
            Ok(out)
        })
    }

    /// The accelerations `q''` of one state (`q`, `qd` of shape `(n,)`) or of a batch
    /// (`(batch, n)`; inputs `(m,)` for all or `(batch, m)`), computed as a simulation's
    /// right-hand side computes them. A batch runs with the GIL released, on several threads
    /// from 4096 states on, each state bit for bit its single call.
    #[pyo3(signature = (params, q, qd, inputs=None))]
    fn accelerations<'py>(
        &self,
        py: Python<'py>,
        params: &Bound<'py, PyAny>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        inputs: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyAny>> {
        shielded(|| {
            let args = self.state_args(params, q, qd, inputs)?;
            let n = self.coordinates.len();
            let (qs, qds, u, stride) =
                (args.q.slice(), args.qd.slice(), args.u.slice(), args.stride);
            let mut out = vec![0.0; args.states() * n];
            let mut current = self.lock()?;
            current.ensure(&args.p)?;
            let result = match args.batch {
                None => current.engine.accelerations(qs, qds, u, stride, &mut out),
                Some(_) => {
                    let engine = &mut *current.engine;
                    let rows: Rows<'_> = &|e, q, qd, u, s, out| e.accelerations(q, qd, u, s, out);
                    py.detach(|| {
                        batch_rows(engine, n, cores(), (qs, qds, u, stride), &mut out, rows)
                    })
                    .map_err(runtime_error)?
                }
            };
            drop(current);
            result.map_err(|failure| match args.batch {
                None => value_error(failure.error),
                Some(_) => {
                    PyValueError::new_err(format!("state {}: {}", failure.index, failure.error))
                }
            })?;
            match args.batch {
                None => Ok(PyArray1::from_slice(py, &out).into_any()),
                Some(b) => matrix(py, b, n, out),
            }
        })
    }

    /// The model's fused kernel alone over a batch (the arguments of `accelerations`), on
    /// `threads` threads split as `accelerations` splits them, nothing checked: the baseline
    /// `bench.py` measures `accelerations` against. A `ValueError` for a model without a
    /// fused kernel.
    #[pyo3(signature = (params, q, qd, inputs=None, threads=1))]
    fn _kernel_batch<'py>(
        &self,
        py: Python<'py>,
        params: &Bound<'py, PyAny>,
        q: &Bound<'py, PyAny>,
        qd: &Bound<'py, PyAny>,
        inputs: Option<&Bound<'py, PyAny>>,
        threads: usize,
    ) -> PyResult<Bound<'py, PyAny>> {
        shielded(|| {
            let args = self.state_args(params, q, qd, inputs)?;
            let n = self.coordinates.len();
            let (qs, qds, u, stride) =
                (args.q.slice(), args.qd.slice(), args.u.slice(), args.stride);
            let mut out = vec![0.0; args.states() * n];
            let mut current = self.lock()?;
            current.ensure(&args.p)?;
            let engine = &mut *current.engine;
            let rows: Rows<'_> = &|e, q, qd, u, s, out| match e.kernel_rows(q, qd, u, s, out) {
                true => Ok(()),
                false => Err(StateFailure::at(0, EngineError::NoFusedKernel)),
            };
            py.detach(|| batch_rows(engine, n, threads, (qs, qds, u, stride), &mut out, rows))
                .map_err(runtime_error)?
                .map_err(|failure| value_error(failure.error))?;
            drop(current);
            matrix(py, args.states(), n, out)
        })
    }

    /// Test build only (feature `test-hooks`): from now on a state whose first coordinate is
    /// `trigger` panics inside `eval` and `accelerations` (on whichever thread computes it),
    /// and `simulate` panics, so the tests can check that no panic reaches Python.
    #[cfg(feature = "test-hooks")]
    fn _arm_panic(&self, trigger: f64) -> PyResult<()> {
        let mut current = self.lock()?;
        let inner = current.engine.fork();
        current.engine = Box::new(engine::Panicking {
            inner,
            trigger,
            n: self.coordinates.len(),
        });
        Ok(())
    }

    /// Runs a scenario given as TOML text (from a dict) or as a file; returns the columns,
    /// the rows, the JSON summary and the error that ended the run early, if one did.
    #[pyo3(signature = (text=None, path=None))]
    fn _simulate<'py>(
        &self,
        py: Python<'py>,
        text: Option<&str>,
        path: Option<PathBuf>,
    ) -> PyResult<Bound<'py, PyAny>> {
        shielded(|| {
            let scenario = match (text, &path) {
                (_, Some(p)) => flexlink::simulate::read_scenario(Some(p))
                    .map_err(|e| scenario_error(e.to_string()))?,
                (Some(t), None) => Scenario::parse(t, "<scenario dict>", Path::new("."))
                    .map_err(|e| scenario_error(e.to_string()))?,
                (None, None) => flexlink::simulate::read_scenario(None)
                    .map_err(|e| scenario_error(e.to_string()))?,
            };
            let mut current = self.lock()?;
            current.params = None;
            let engine = &mut current.engine;
            let label = self.label.as_str();
            let report = py
                .detach(|| {
                    std::panic::catch_unwind(std::panic::AssertUnwindSafe(|| {
                        engine.simulate(&scenario, label)
                    }))
                })
                .map_err(convert::panic_error)?
                .map_err(|e| scenario_error(e.to_string()))?;
            drop(current);
            let columns = PyList::new(py, &report.columns)?;
            let cols = report.columns.len();
            let data: Vec<f64> = report.rows.iter().flatten().copied().collect();
            let rows = matrix(py, report.rows.len(), cols, data)?;
            let summary = flexlink::simulate::json(&report).to_string();
            let error = report.error.clone().map(|e| {
                if e.starts_with("t = ") {
                    format!("simulation stopped: {e}")
                } else {
                    format!("simulation stopped at t = {}: {e}", report.t_final)
                }
            });
            Ok((columns, rows, summary, error, report.coordinates.clone())
                .into_pyobject(py)?
                .into_any())
        })
    }

    /// A, B, C, D about a state as `flexlink linearize` computes them (exact arithmetic), as a
    /// dict of arrays and names.
    #[pyo3(signature = (params, q=None, qd=None, inputs=None, freeze=Vec::new(), outputs=Vec::new()))]
    #[allow(clippy::too_many_arguments)] // the Python signature, keyword by keyword
    fn _linearize<'py>(
        &self,
        py: Python<'py>,
        params: &Bound<'py, PyAny>,
        q: Option<&Bound<'py, PyAny>>,
        qd: Option<&Bound<'py, PyAny>>,
        inputs: Option<&Bound<'py, PyAny>>,
        freeze: Vec<String>,
        outputs: Vec<String>,
    ) -> PyResult<Bound<'py, PyDict>> {
        shielded(|| {
            let env = self.env(params, q, qd, inputs)?;
            let eom = self.full(py)?;
            let options = Options {
                freeze,
                outputs: (!outputs.is_empty()).then_some(outputs),
                arithmetic: Arithmetic::Exact,
            };
            let ss = py
                .detach(|| linearize(eom, &|n| env.get(n).copied(), &options))
                .map_err(|e| match e {
                    LinearizeError::UnknownCoordinate { .. }
                    | LinearizeError::UnknownOutput { .. }
                    | LinearizeError::FrozenOutput { .. }
                    | LinearizeError::NothingFree
                    | LinearizeError::NotFinite { .. } => PyValueError::new_err(e.to_string()),
                    other => PyRuntimeError::new_err(other.to_string()),
                })?;
            let out = PyDict::new(py);
            out.set_item("a", dmatrix(py, &ss.a)?)?;
            out.set_item("b", dmatrix(py, &ss.b)?)?;
            out.set_item("c", dmatrix(py, &ss.c)?)?;
            out.set_item("d", dmatrix(py, &ss.d)?)?;
            let poles: Vec<(f64, f64)> = ss.poles().iter().map(|c| (c.re, c.im)).collect();
            out.set_item("poles", poles)?;
            out.set_item("state", &ss.state)?;
            out.set_item("inputs", &ss.inputs)?;
            out.set_item("outputs", &ss.outputs)?;
            out.set_item("frozen", &ss.frozen)?;
            out.set_item(
                "accelerations",
                PyArray1::from_vec(py, ss.accelerations.clone()),
            )?;
            out.set_item("equilibrium_residual", ss.equilibrium_residual)?;
            Ok(out)
        })
    }

    /// Natural frequencies and mode shapes about a configuration, coordinates in `freeze`
    /// held, as `flexlink eigen --json` gives them (plus arrays).
    #[pyo3(signature = (params, q=None, freeze=Vec::new(), qd=None, inputs=None))]
    fn eigen<'py>(
        &self,
        py: Python<'py>,
        params: &Bound<'py, PyAny>,
        q: Option<&Bound<'py, PyAny>>,
        freeze: Vec<String>,
        qd: Option<&Bound<'py, PyAny>>,
        inputs: Option<&Bound<'py, PyAny>>,
    ) -> PyResult<Bound<'py, PyDict>> {
        shielded(|| {
            let env = self.env(params, q, qd, inputs)?;
            let eom = self.full(py)?;
            let result = py
                .detach(|| {
                    flexlink::eigen::small_oscillations(eom, &|n| env.get(n).copied(), &freeze)
                })
                .map_err(|e| match e {
                    flexlink::eigen::EigenError::UnknownCoordinate { .. }
                    | flexlink::eigen::EigenError::NothingFree => {
                        PyValueError::new_err(e.to_string())
                    }
                    other => PyRuntimeError::new_err(other.to_string()),
                })?;
            let out = PyDict::new(py);
            let modes = PyList::empty(py);
            let mut shapes = Vec::new();
            for m in &result.modes {
                let mode = PyDict::new(py);
                mode.set_item("eigenvalue", m.eigenvalue)?;
                mode.set_item("omega", m.omega())?;
                mode.set_item("frequency_hz", m.frequency_hz())?;
                mode.set_item("growth_rate", m.growth_rate())?;
                mode.set_item("stable", m.is_stable())?;
                let shape = PyDict::new(py);
                for (name, x) in result.free.iter().zip(&m.shape) {
                    shape.set_item(name, x)?;
                }
                mode.set_item("shape", shape)?;
                modes.append(mode)?;
                shapes.extend_from_slice(&m.shape);
            }
            // An unstable direction has no frequency and a stable one no growth rate: NaN in the
            // arrays, as `None` in `modes`.
            let column = |f: fn(&flexlink::eigen::Mode) -> Option<f64>| {
                let values = result.modes.iter().map(|m| f(m).unwrap_or(f64::NAN));
                PyArray1::from_vec(py, values.collect())
            };
            out.set_item("frequency_hz", column(flexlink::eigen::Mode::frequency_hz))?;
            out.set_item("omega", column(flexlink::eigen::Mode::omega))?;
            out.set_item("growth_rate", column(flexlink::eigen::Mode::growth_rate))?;
            out.set_item(
                "eigenvalues",
                PyArray1::from_vec(py, result.modes.iter().map(|m| m.eigenvalue).collect()),
            )?;
            out.set_item(
                "shapes",
                matrix(py, result.modes.len(), result.free.len(), shapes)?,
            )?;
            out.set_item("modes", modes)?;
            out.set_item("free", &result.free)?;
            out.set_item("frozen", &result.frozen)?;
            out.set_item("equilibrium_residual", result.equilibrium_residual)?;
            out.set_item("asymmetry", result.asymmetry)?;
            out.set_item("damping_norm", result.damping_norm)?;
            Ok(out)
        })
    }
}

/// A `ValueError` with the runtime's message.
fn value_error(error: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(error.to_string())
}

/// A `RuntimeError` with the runtime's message.
fn runtime_error(error: impl std::fmt::Display) -> PyErr {
    PyRuntimeError::new_err(error.to_string())
}

/// A scenario that cannot run (a wrong key, a missing parameter): a `ValueError` with the
/// scenario's location in its text.
fn scenario_error(message: String) -> PyErr {
    PyValueError::new_err(message)
}

/// What runs on each share of a batch: the rows of `out` from `q`, `qd` and the inputs
/// (`stride` apart), on one copy of the model.
type Rows<'a> = &'a (dyn Fn(&dyn Engine, &[f64], &[f64], &[f64], usize, &mut [f64]) -> Result<(), StateFailure>
         + Sync);

/// The rows of `out` computed by `rows` on up to `threads` threads (from [`THREADED_BATCH`]
/// states on; one copy of the model per thread). The threads take [`SHARE`] states at a time
/// until none are left, so a thread the host deschedules holds up no other; the error is the
/// first failing state in order, as a loop of single calls reports it. A panic on any thread
/// is the outer error, with its message.
fn batch_rows(
    engine: &mut dyn Engine,
    n: usize,
    threads: usize,
    (q, qd, u, stride): (&[f64], &[f64], &[f64], usize),
    out: &mut [f64],
    rows: Rows<'_>,
) -> Result<Result<(), StateFailure>, InternalError> {
    let states = out.len().checked_div(n).unwrap_or(0);
    let run = || -> Result<(), StateFailure> {
        if states < THREADED_BATCH || threads < 2 {
            return rows(engine, q, qd, u, stride, out);
        }
        let threads = threads.min(states / (THREADED_BATCH / 2)).max(1);
        let forks: Vec<Box<dyn Engine>> = (1..threads).map(|_| engine.fork()).collect();
        let shares = Mutex::new(out.chunks_mut(SHARE * n).enumerate());
        // The first failing state so far: shares after it are left undone.
        let first = AtomicUsize::new(usize::MAX);
        let failure = Mutex::new(None::<StateFailure>);
        let work = |engine: &dyn Engine| loop {
            let next = match shares.lock() {
                Ok(mut s) => s.next(),
                Err(_) => None,
            };
            let Some((c, chunk)) = next else { return };
            let start = c * SHARE;
            if start > first.load(Ordering::Relaxed) {
                continue;
            }
            let us = if stride == 0 { u } else { &u[start * stride..] };
            if let Err(StateFailure { index, error }) =
                rows(engine, &q[start * n..], &qd[start * n..], us, stride, chunk)
            {
                let at = start + index;
                first.fetch_min(at, Ordering::Relaxed);
                if let Ok(mut f) = failure.lock() {
                    if f.as_ref().is_none_or(|earlier| at < earlier.index) {
                        *f = Some(StateFailure::at(at, error));
                    }
                }
            }
        };
        let work = &work;
        std::thread::scope(|scope| {
            let handles: Vec<_> = forks
                .into_iter()
                .map(|fork| scope.spawn(move || work(fork.as_ref())))
                .collect();
            work(&*engine);
            // A worker's panic is re-raised here, so that its message is the one reported.
            for h in handles {
                if let Err(p) = h.join() {
                    std::panic::resume_unwind(p);
                }
            }
        });
        match failure.into_inner() {
            Ok(Some(e)) => Err(e),
            Ok(None) => Ok(()),
            Err(_) => Err(StateFailure::at(0, EngineError::WorkerFailed)),
        }
    };
    std::panic::catch_unwind(std::panic::AssertUnwindSafe(run)).map_err(InternalError::from_panic)
}

/// The machine's cores, the threads a large batch is split over.
fn cores() -> usize {
    std::thread::available_parallelism().map_or(1, |t| t.get())
}

/// Emits the kernels of the model file at `path`: Rust into the file `out` (or `NAME.rs` in the
/// directory `out`), or C99 (`NAME.h` and `NAME.c`) into the directory `out`; returns the files
/// written.
#[pyfunction]
#[pyo3(signature = (path, lang="rust", out=None))]
fn generate(
    py: Python<'_>,
    path: PathBuf,
    lang: &str,
    out: Option<PathBuf>,
) -> PyResult<Vec<String>> {
    shielded(|| {
        let out = out.ok_or_else(|| {
            PyValueError::new_err("`out` is required: the Rust file, or the directory for C")
        })?;
        let text = std::fs::read_to_string(&path).map_err(|e| {
            PyOSError::new_err(format!("cannot read model `{}`: {e}", path.display()))
        })?;
        let file = path.display().to_string();
        let eom =
            EquationsOfMotion::from_source(&text).map_err(|d| model_error(py, &file, &text, &d))?;
        let generate_error = |e: flexlink_codegen::GenerateError| match e {
            flexlink_codegen::GenerateError::Emit(e) => PyValueError::new_err(e.to_string()),
            other => PyOSError::new_err(other.to_string()),
        };
        match lang {
            "rust" => {
                // A directory gets `NAME.rs`, as C gets `NAME.h` and `NAME.c`.
                let out = if out.is_dir() {
                    out.join(format!("{}.rs", eom.name))
                } else {
                    out
                };
                py.detach(|| flexlink_codegen::generate_file(&path, &out))
                    .map_err(generate_error)?;
                Ok(vec![out.display().to_string()])
            }
            "c" => {
                if !out.is_dir() {
                    return Err(PyValueError::new_err(format!(
                        "`{}` is not a directory: for C, `out` names the directory for the header and the source file",
                        out.display()
                    )));
                }
                let w = py
                    .detach(|| flexlink_codegen::generate_c_files(&path, &out))
                    .map_err(generate_error)?;
                Ok(vec![
                    w.header.display().to_string(),
                    w.source.display().to_string(),
                ])
            }
            other => Err(PyValueError::new_err(format!(
                "unknown lang `{other}`; expected `rust` or `c`"
            ))),
        }
    })
}

/// A scenario dict (the TOML scenario's keys) as TOML text.
#[pyfunction]
fn scenario_toml(scenario: &Bound<'_, PyDict>) -> PyResult<String> {
    toml_text(scenario)
}

/// The default scenario built into the runtime, as TOML text.
#[pyfunction]
fn default_scenario() -> &'static str {
    flexlink::simulate::DEFAULT_SCENARIO
}

#[pymodule]
fn _flexlink(m: &Bound<'_, PyModule>) -> PyResult<()> {
    let py = m.py();
    m.add_class::<PyModel>()?;
    m.add_function(wrap_pyfunction!(generate, m)?)?;
    m.add_function(wrap_pyfunction!(default_scenario, m)?)?;
    m.add("ModelError", py.get_type::<ModelError>())?;
    m.add("SimulationError", py.get_type::<SimulationError>())?;
    m.add_function(wrap_pyfunction!(scenario_toml, m)?)?;
    Ok(())
}
