//! A model evaluated at one state by any evaluator, behind one object-safe face with vectors
//! sized at run time: what the one-off analyses (`eval`, `eigen`, `linearize`, `bode`) read.
//! A compiled kernel keeps its static `Const<N>` inside; the caller never sees the dimension.

use nalgebra::{DMatrix, DVector};

use super::{compile_at_run_time, fallback_note, DynamicModelError, Evaluator, RunTimeCompiled};
use crate::kernels::{
    BeamParticle, BeamParticle8, BeamParticleSeed, FlexibleLink, InterpretedModel, SpatialArm,
    TwoLinkFlexible,
};
use crate::model::{
    Allocator, Const, DefaultAllocator, Dim, Dyn, EvalError, Evaluation, Jacobians, Model,
    ModelError, StateError, Vector,
};

/// M, K, r and the energies at one state.
#[derive(Clone, Debug, PartialEq)]
pub struct Values {
    /// `M(q)`.
    pub mass: DMatrix<f64>,
    /// `K`.
    pub stiffness: DMatrix<f64>,
    /// `r(q, q', u)`.
    pub rhs: DVector<f64>,
    /// `T`.
    pub kinetic: f64,
    /// `V`.
    pub potential: f64,
}

/// The exact derivatives at one state and acceleration (see [`Jacobians`]).
#[derive(Clone, Debug, PartialEq)]
pub struct Derivatives {
    /// `dr/dq`.
    pub rhs_position: DMatrix<f64>,
    /// `dr/dq'`.
    pub rhs_velocity: DMatrix<f64>,
    /// `(dM/dq) q''`.
    pub mass_position: DMatrix<f64>,
    /// `dr/du`, one column per input.
    pub rhs_input: DMatrix<f64>,
}

/// A model at one state, whichever evaluator runs it.
pub trait AtState: Send {
    /// Parameter names, in the order [`AtState::set_parameters`] takes them.
    fn parameters(&self) -> &[String];

    /// Sets every parameter.
    fn set_parameters(&mut self, values: &[f64]) -> Result<(), ModelError>;

    /// Whether `q` lies inside the model's domain (a particle on its mesh): evaluation
    /// extrapolates outside it, so an analysis checks first.
    fn check_state(&self, q: &[f64]) -> Result<(), StateError>;

    /// M, K, r and the energies (one value per coordinate in `q`, `qd`; per input in `u`).
    fn values(&self, q: &[f64], qd: &[f64], u: &[f64]) -> Result<Values, EvalError>;

    /// The exact derivatives at the acceleration `qdd`; `None` for a model without them.
    fn derivatives(
        &self,
        q: &[f64],
        qd: &[f64],
        u: &[f64],
        qdd: &[f64],
    ) -> Result<Option<Derivatives>, EvalError>;
}

struct Erased<M, D>(M, std::marker::PhantomData<fn() -> D>);

fn vector<D: Dim>(dim: D, values: &[f64]) -> Vector<D>
where
    DefaultAllocator: Allocator<D>,
{
    Vector::from_iterator_generic(dim, Const::<1>, values.iter().copied())
}

impl<D: Dim, M: Model<D> + Send> AtState for Erased<M, D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    fn parameters(&self) -> &[String] {
        self.0.parameters()
    }

    fn set_parameters(&mut self, values: &[f64]) -> Result<(), ModelError> {
        self.0.set_parameters(values)
    }

    fn check_state(&self, q: &[f64]) -> Result<(), StateError> {
        self.0.check_state(&vector(self.0.dimension(), q))
    }

    fn values(&self, q: &[f64], qd: &[f64], u: &[f64]) -> Result<Values, EvalError> {
        let dim = self.0.dimension();
        let n = dim.value();
        let mut e = Evaluation::with_dimension(dim);
        self.0.eval(&vector(dim, q), &vector(dim, qd), u, &mut e)?;
        Ok(Values {
            mass: DMatrix::from_fn(n, n, |i, j| e.mass[(i, j)]),
            stiffness: DMatrix::from_fn(n, n, |i, j| e.stiffness[(i, j)]),
            rhs: DVector::from_fn(n, |i, _| e.rhs[i]),
            kinetic: e.kinetic,
            potential: e.potential,
        })
    }

    fn derivatives(
        &self,
        q: &[f64],
        qd: &[f64],
        u: &[f64],
        qdd: &[f64],
    ) -> Result<Option<Derivatives>, EvalError> {
        let dim = self.0.dimension();
        let n = dim.value();
        let mut j = Jacobians::with_dimension(dim, u.len());
        let filled = self.0.eval_jacobians(
            &vector(dim, q),
            &vector(dim, qd),
            u,
            &vector(dim, qdd),
            &mut j,
        )?;
        Ok(filled.then(|| Derivatives {
            rhs_position: DMatrix::from_fn(n, n, |i, k| j.rhs_position[(i, k)]),
            rhs_velocity: DMatrix::from_fn(n, n, |i, k| j.rhs_velocity[(i, k)]),
            mass_position: DMatrix::from_fn(n, n, |i, k| j.mass_position[(i, k)]),
            rhs_input: DMatrix::from_fn(n, u.len(), |i, k| j.rhs_input[k * n + i]),
        }))
    }
}

fn boxed<D: Dim, M: Model<D> + Send + 'static>(model: M) -> Box<dyn AtState>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    Box::new(Erased::<M, D>(model, std::marker::PhantomData))
}

/// A model at one state with the evaluator that runs it.
pub struct Chosen {
    /// The model, parameters at zero.
    pub model: Box<dyn AtState>,
    /// Which evaluator runs it.
    pub evaluator: Evaluator,
    /// Why it is not the one asked for (or the default), in one line.
    pub fallback: Option<String>,
}

/// The model of `eom` (derived from `source_text`) for `evaluator`, as `simulate` chooses:
/// by default (`None`) the kernel compiled into the binary when the text is one it was built
/// from, otherwise the model compiled at run time; `Compiled` for a model without a kernel
/// is compiled at run time, and a model the run-time compiler refuses is interpreted, each
/// with the reason in [`Chosen::fallback`].
pub fn at_state(
    eom: &flexlink_codegen::EquationsOfMotion,
    source_text: &str,
    evaluator: Option<Evaluator>,
) -> Result<Chosen, DynamicModelError> {
    let wanted = evaluator.unwrap_or(Evaluator::Compiled);
    let mut fallback = None;
    if wanted == Evaluator::Compiled {
        let compiled = match crate::simulate::compiled_kernel_name(source_text) {
            Some("beam_particle") => Some(boxed(BeamParticle::new(Default::default()))),
            Some("beam_particle_8") => Some(boxed(BeamParticle8::new(Default::default()))),
            Some("beam_particle_seed") => Some(boxed(BeamParticleSeed::new(Default::default()))),
            Some("flexible_link") => Some(boxed(FlexibleLink::new(Default::default()))),
            Some("spatial_arm") => Some(boxed(SpatialArm::new(Default::default()))),
            Some("two_link_flexible") => Some(boxed(TwoLinkFlexible::new(Default::default()))),
            _ => None,
        };
        if let Some(model) = compiled {
            return Ok(Chosen {
                model,
                evaluator: Evaluator::Compiled,
                fallback: None,
            });
        }
        if evaluator.is_some() {
            fallback = Some(format!(
                "model `{}` has no kernel compiled into the binary; compiled at run time",
                eom.name
            ));
        }
    }
    if wanted != Evaluator::Interpreter {
        let model = match compile_at_run_time(eom)? {
            Ok(RunTimeCompiled::Whole(model)) => Some(boxed(*model)),
            Ok(RunTimeCompiled::Mesh(model)) => Some(boxed(*model)),
            Err(refusal) => {
                fallback = Some(fallback_note(&refusal));
                None
            }
        };
        if let Some(model) = model {
            return Ok(Chosen {
                model,
                evaluator: Evaluator::Jit,
                fallback,
            });
        }
    }
    Ok(Chosen {
        model: boxed(InterpretedModel::<Dyn>::new(eom)?),
        evaluator: Evaluator::Interpreter,
        fallback,
    })
}
