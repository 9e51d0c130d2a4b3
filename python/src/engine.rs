//! The model behind a Python `Model`: one object-safe face over any [`Model`] of the runtime at
//! its own dimension (a generated kernel at `Const<N>`, the interpreter at `Dyn`), and the one
//! function that chooses which runs.

use std::cell::RefCell;

use flexlink::dynamics::{Dynamics, SecondOrderSystem};
use flexlink::kernels::{
    BeamParticle, BeamParticle8, BeamParticleSeed, FlexibleLink, InterpretedModel, JitModel,
    JitModelError, SpatialArm, TwoLinkFlexible,
};
use flexlink::model::{Allocator, Const, DefaultAllocator, Dim, Dyn, Evaluation, Model, Vector};
use flexlink::simulate::{Report, Scenario, ScenarioError};
use flexlink_codegen::EquationsOfMotion;

use crate::error::{EngineError, StateFailure};

/// Which implementation a user asks for.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Evaluator {
    /// Compiled at run time; until the run-time compiler is in, the generated kernel compiled
    /// into the package when the model text is one of those, the interpreter otherwise.
    Jit,
    /// The interpreter of the derived program.
    Interpreter,
}

impl Evaluator {
    /// Parses the `evaluator=` argument.
    pub(crate) fn parse(name: &str) -> Result<Evaluator, EngineError> {
        match name {
            "jit" => Ok(Evaluator::Jit),
            "interpreter" => Ok(Evaluator::Interpreter),
            other => Err(EngineError::UnknownEvaluator(other.to_owned())),
        }
    }
}

/// Everything one evaluation at a state gives, matrices row by row.
pub(crate) struct Evaluated {
    pub mass: Vec<f64>,
    pub stiffness: Vec<f64>,
    pub rhs: Vec<f64>,
    pub qdd: Vec<f64>,
    pub kinetic: f64,
    pub potential: f64,
    pub outputs: Vec<f64>,
}

/// A runnable model of any dimension, evaluated with slices.
pub(crate) trait Engine: Send {
    /// An independent copy (same parameters), for another thread.
    fn fork(&self) -> Box<dyn Engine>;

    /// Sets every parameter, in declaration order.
    fn set_parameters(&mut self, values: &[f64]) -> Result<(), EngineError>;

    /// M, K, r, the energies, the outputs and the accelerations at one state.
    fn evaluate(&self, q: &[f64], qd: &[f64], inputs: &[f64]) -> Result<Evaluated, EngineError>;

    /// The accelerations of `out.len() / n` states, state `k` at `q[k n..]`, `qd[k n..]` and
    /// inputs `inputs[k stride..]` (stride 0: the same inputs for every state), each computed
    /// exactly as a simulation's right-hand side computes it. The first failing state is the
    /// error, with its index.
    ///
    /// While every state runs cleanly (finite numbers in and out, the fused kernel succeeds)
    /// the model's fused kernel writes the rows directly: bit for bit what
    /// [`Dynamics::acceleration`] returns, without its per-call set-up. From the first state
    /// that does not (or for a model without a fused kernel) `Dynamics` runs, and reports.
    fn accelerations(
        &self,
        q: &[f64],
        qd: &[f64],
        inputs: &[f64],
        stride: usize,
        out: &mut [f64],
    ) -> Result<(), StateFailure>;

    /// The fused kernel alone over the same rows, nothing checked: the baseline the bench
    /// compares [`Engine::accelerations`] with. `false` when the model has no fused kernel
    /// or a state fails it.
    fn kernel_rows(
        &self,
        q: &[f64],
        qd: &[f64],
        inputs: &[f64],
        stride: usize,
        out: &mut [f64],
    ) -> bool;

    /// Runs a scenario (its parameters replace the ones set).
    fn simulate(&mut self, scenario: &Scenario, evaluator: &str) -> Result<Report, ScenarioError>;
}

struct Erased<M, D>(M, std::marker::PhantomData<fn() -> D>);

fn vector<D: Dim>(dim: D, values: &[f64]) -> Vector<D>
where
    DefaultAllocator: Allocator<D>,
{
    Vector::from_iterator_generic(dim, Const::<1>, values.iter().copied())
}

/// Whether every number is finite, without a branch per number (so that it vectorizes).
fn finite(values: &[f64]) -> bool {
    const EXPONENT: u64 = 0x7ff0_0000_0000_0000;
    !values
        .iter()
        .fold(false, |any, x| any | (x.to_bits() & EXPONENT == EXPONENT))
}

impl<D: Dim, M: Model<D>> Erased<M, D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// The inputs of state `k`.
    fn inputs_of(inputs: &[f64], stride: usize, m: usize, k: usize) -> &[f64] {
        &inputs[k * stride..k * stride + m]
    }

    /// The model's fused kernel state by state straight into `out`; returns how many rows it
    /// wrote: all of them, unless the model has no fused kernel, a state fails it or, when
    /// `checked`, a state, its inputs or its accelerations are not finite.
    fn fused_rows(
        &self,
        q: &[f64],
        qd: &[f64],
        inputs: &[f64],
        stride: usize,
        out: &mut [f64],
        checked: bool,
    ) -> usize {
        let dim = self.0.dimension();
        let n = dim.value();
        let m = self.0.inputs().len();
        let mut qv = Vector::zeros_generic(dim, Const::<1>);
        let mut qdv = Vector::zeros_generic(dim, Const::<1>);
        let mut acc = Vector::zeros_generic(dim, Const::<1>);
        for (k, row) in out.chunks_exact_mut(n).enumerate() {
            let (qk, qdk) = (&q[k * n..(k + 1) * n], &qd[k * n..(k + 1) * n]);
            let u = Self::inputs_of(inputs, stride, m, k);
            if checked && !(finite(qk) & finite(qdk) & finite(u)) {
                return k;
            }
            qv.as_mut_slice().copy_from_slice(qk);
            qdv.as_mut_slice().copy_from_slice(qdk);
            match self.0.accelerations(&qv, &qdv, u, &mut acc) {
                Ok(true) if !checked || finite(acc.as_slice()) => {
                    row.copy_from_slice(acc.as_slice())
                }
                _ => return k,
            }
        }
        out.len() / n
    }

    /// The rows from `start` on, each through [`Dynamics::acceleration`] exactly as a
    /// simulation's right-hand side (every check, the `L D L^T` solve where there is no fused
    /// kernel); the first failing state is the error, with its index.
    fn stepped_rows(
        &self,
        start: usize,
        q: &[f64],
        qd: &[f64],
        inputs: &[f64],
        stride: usize,
        out: &mut [f64],
    ) -> Result<(), StateFailure> {
        let dim = self.0.dimension();
        let n = dim.value();
        let m = self.0.inputs().len();
        // The inputs of the state at hand, read by the input law of the one `Dynamics` that
        // serves every state (buffers sized once).
        let current = RefCell::new(vec![0.0; m]);
        let law = |_t: f64, _q: &Vector<D>, _qd: &Vector<D>, u: &mut [f64]| {
            u.copy_from_slice(&current.borrow());
        };
        let mut dynamics = Dynamics::new(&self.0, law);
        let mut qv = Vector::zeros_generic(dim, Const::<1>);
        let mut qdv = Vector::zeros_generic(dim, Const::<1>);
        let mut acc = Vector::zeros_generic(dim, Const::<1>);
        for (k, row) in out.chunks_exact_mut(n).enumerate().skip(start) {
            qv.as_mut_slice().copy_from_slice(&q[k * n..(k + 1) * n]);
            qdv.as_mut_slice().copy_from_slice(&qd[k * n..(k + 1) * n]);
            current
                .borrow_mut()
                .copy_from_slice(Self::inputs_of(inputs, stride, m, k));
            dynamics
                .acceleration(0.0, &qv, &qdv, &mut acc)
                .map_err(|e| StateFailure::at(k, e))?;
            row.copy_from_slice(acc.as_slice());
        }
        Ok(())
    }
}

impl<D: Dim, M: Model<D> + Clone + Send + 'static> Engine for Erased<M, D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    fn fork(&self) -> Box<dyn Engine> {
        Box::new(Erased::<M, D>(self.0.clone(), std::marker::PhantomData))
    }

    fn set_parameters(&mut self, values: &[f64]) -> Result<(), EngineError> {
        Ok(self.0.set_parameters(values)?)
    }

    fn evaluate(&self, q: &[f64], qd: &[f64], inputs: &[f64]) -> Result<Evaluated, EngineError> {
        let dim = self.0.dimension();
        let n = dim.value();
        let (qv, qdv) = (vector(dim, q), vector(dim, qd));
        let mut e = Evaluation::with_dimension(dim);
        self.0.eval(&qv, &qdv, inputs, &mut e)?;
        let mut outputs = vec![0.0; self.0.outputs().len()];
        self.0.eval_outputs(&qv, &qdv, &mut outputs)?;
        let mut qdd = vec![0.0; n];
        self.accelerations(q, qd, inputs, 0, &mut qdd)
            .map_err(|failure| failure.error)?;
        let rows = |m: &flexlink::model::Matrix<D>| {
            (0..n)
                .flat_map(|i| (0..n).map(move |j| (i, j)))
                .map(|ij| m[ij])
                .collect::<Vec<f64>>()
        };
        Ok(Evaluated {
            mass: rows(&e.mass),
            stiffness: rows(&e.stiffness),
            rhs: e.rhs.iter().copied().collect(),
            qdd,
            kinetic: e.kinetic,
            potential: e.potential,
            outputs,
        })
    }

    fn accelerations(
        &self,
        q: &[f64],
        qd: &[f64],
        inputs: &[f64],
        stride: usize,
        out: &mut [f64],
    ) -> Result<(), StateFailure> {
        let n = self.0.dimension().value();
        if n == 0 {
            return Ok(());
        }
        // While every number is finite the fused kernel's rows are the simulation step's own;
        // from the first row it does not finish cleanly on, the step itself runs (and reports).
        let done = self.fused_rows(q, qd, inputs, stride, out, true);
        if done < out.len() / n {
            self.stepped_rows(done, q, qd, inputs, stride, out)?;
        }
        Ok(())
    }

    fn kernel_rows(
        &self,
        q: &[f64],
        qd: &[f64],
        inputs: &[f64],
        stride: usize,
        out: &mut [f64],
    ) -> bool {
        let n = self.0.dimension().value();
        n == 0 || self.fused_rows(q, qd, inputs, stride, out, false) == out.len() / n
    }

    fn simulate(&mut self, scenario: &Scenario, evaluator: &str) -> Result<Report, ScenarioError> {
        flexlink::simulate::simulate::<D, M>(&mut self.0, scenario, evaluator, &mut |_| {})
    }
}

fn boxed<D: Dim, M: Model<D> + Clone + Send + 'static>(model: M) -> Box<dyn Engine>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    Box::new(Erased::<M, D>(model, std::marker::PhantomData))
}

/// What [`build`] made: the model and which implementation actually runs.
pub(crate) struct Built {
    pub engine: Box<dyn Engine>,
    /// `compiled`, `jit` or `interpreter`, for `Model.evaluator`.
    pub evaluator: &'static str,
    /// How a simulation's report names it (`generated kernel ...`, as the CLI's).
    pub label: String,
    /// Why the interpreter runs although the run-time compiler was asked for.
    pub fallback: Option<String>,
}

/// Builds the model of a derived model file with the evaluator asked for: the one place that
/// decides which implementation runs.
///
/// `Evaluator::Jit` runs the generated kernel compiled into the package when the model text is
/// one of those, and any other model compiled at run time (what `flexlink simulate` does); a
/// model the run-time compiler does not take (a mesh) runs on the interpreter, with the reason
/// in `fallback`.
pub(crate) fn build(
    eom: &EquationsOfMotion,
    source: &str,
    evaluator: Evaluator,
) -> Result<Built, EngineError> {
    if evaluator == Evaluator::Jit {
        if let Some(name) = flexlink::simulate::compiled_kernel_name(source) {
            let engine = match name {
                "beam_particle" => Some(boxed(BeamParticle::new(Default::default()))),
                "beam_particle_8" => Some(boxed(BeamParticle8::new(Default::default()))),
                "beam_particle_seed" => Some(boxed(BeamParticleSeed::new(Default::default()))),
                "flexible_link" => Some(boxed(FlexibleLink::new(Default::default()))),
                "spatial_arm" => Some(boxed(SpatialArm::new(Default::default()))),
                "two_link_flexible" => Some(boxed(TwoLinkFlexible::new(Default::default()))),
                _ => None,
            };
            if let Some(engine) = engine {
                return Ok(Built {
                    engine,
                    evaluator: "compiled",
                    label: format!("generated kernel `flexlink_kernels::{name}`"),
                    fallback: None,
                });
            }
        }
    }
    let mut fallback = None;
    if evaluator == Evaluator::Jit {
        // Any other model is compiled at run time, as `flexlink simulate` does (on a mesh its
        // element programs); a model the run-time compiler refuses goes on with the
        // interpreter, saying why.
        match JitModel::<Dyn>::new(eom) {
            Ok(model) => {
                return Ok(Built {
                    engine: boxed(model),
                    evaluator: "jit",
                    label: "derived at start-up, compiled at run time".into(),
                    fallback: None,
                })
            }
            Err(JitModelError::Mesh { .. }) => {
                let mut model = InterpretedModel::<Dyn>::new(eom)?;
                match model.compile_mesh() {
                    Ok(_) => {
                        return Ok(Built {
                            engine: boxed(model),
                            evaluator: "jit",
                            label: "derived at start-up, element kernels compiled at run time"
                                .into(),
                            fallback: None,
                        })
                    }
                    Err(e) => {
                        fallback = Some(format!(
                            "not compiled at run time ({e}); interpreted instead"
                        ))
                    }
                }
            }
            Err(e) => {
                fallback = Some(format!(
                    "not compiled at run time ({e}); interpreted instead"
                ))
            }
        }
    }
    let model = InterpretedModel::<Dyn>::new(eom)?;
    Ok(Built {
        engine: boxed(model),
        evaluator: "interpreter",
        label: "derived at start-up, interpreted".into(),
        fallback,
    })
}

/// A model that panics: the test build's way to check that a panic inside the library reaches
/// Python as a `RuntimeError` (compiled only with the `test-hooks` feature).
#[cfg(feature = "test-hooks")]
pub(crate) struct Panicking {
    pub inner: Box<dyn Engine>,
    /// A state whose first coordinate is this value panics.
    pub trigger: f64,
    /// The model's number of coordinates.
    pub n: usize,
}

#[cfg(feature = "test-hooks")]
impl Panicking {
    fn check(&self, q: &[f64], rows: usize) {
        let n = self.n;
        if n > 0
            && q[..rows * n]
                .chunks_exact(n)
                .any(|row| row[0] == self.trigger)
        {
            panic!(
                "test hook: a state with the first coordinate {}",
                self.trigger
            );
        }
    }
}

#[cfg(feature = "test-hooks")]
impl Engine for Panicking {
    fn fork(&self) -> Box<dyn Engine> {
        Box::new(Panicking {
            inner: self.inner.fork(),
            trigger: self.trigger,
            n: self.n,
        })
    }

    fn set_parameters(&mut self, values: &[f64]) -> Result<(), EngineError> {
        self.inner.set_parameters(values)
    }

    fn evaluate(&self, q: &[f64], qd: &[f64], inputs: &[f64]) -> Result<Evaluated, EngineError> {
        self.check(q, 1);
        self.inner.evaluate(q, qd, inputs)
    }

    fn accelerations(
        &self,
        q: &[f64],
        qd: &[f64],
        inputs: &[f64],
        stride: usize,
        out: &mut [f64],
    ) -> Result<(), StateFailure> {
        self.check(q, out.len() / self.n.max(1));
        self.inner.accelerations(q, qd, inputs, stride, out)
    }

    fn kernel_rows(
        &self,
        q: &[f64],
        qd: &[f64],
        inputs: &[f64],
        stride: usize,
        out: &mut [f64],
    ) -> bool {
        self.inner.kernel_rows(q, qd, inputs, stride, out)
    }

    fn simulate(&mut self, _: &Scenario, _: &str) -> Result<Report, ScenarioError> {
        panic!("test hook: simulate");
    }
}
