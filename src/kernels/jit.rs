//! [`JitModel`]: a model derived at run time whose kernels are compiled to native code in the
//! process ([`flexlink_jit`], Cranelift), at the speed of a kernel compiled into the binary.
//!
//! Every function the runtime calls runs compiled: `eval` (M, K, r, T, V), `mass_and_rhs`
//! with the constant K kept per parameter set, the fused accelerations on prepared
//! parameters with their pivot checks, the generalized forces, the dissipated power, the
//! outputs, the shapes and the exact Jacobians. The compiled functions read the caller's
//! vectors and write the caller's matrices in place, so a call allocates nothing and the model
//! holds no mutable buffer: it is `Send + Sync`.

use flexlink_codegen::{
    ir::split_at_parameters, ir::Accelerations, ir::Block, ir::InputClass, ir::Kernel as Program,
    ir::Slot, EquationsOfMotion,
};
use flexlink_jit::{Check, CompiledFunction, Function, JitError, Place, Store, StoreKind};

use super::{check_parameters, dimension_for, Names};
use crate::model::{
    Allocator, DefaultAllocator, Dim, Dyn, EvalError, Evaluation, Jacobians, Model, ModelError,
    ShapeInfo, Units, Vector,
};

/// Why a derived model could not be compiled at run time; the loader then interprets it.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum JitModelError {
    /// The model has a different number of coordinates than the caller's static `N`.
    #[error("model `{model}` has {got} coordinate(s), expected {expected}")]
    Dimension {
        /// The model.
        model: String,
        /// The caller's `N`.
        expected: usize,
        /// The model's count.
        got: usize,
    },
    /// The model's programs could not be lowered.
    #[error(transparent)]
    Lower(#[from] flexlink_codegen::ir::CseError),
    /// The backend refused a function (named in the message).
    #[error(transparent)]
    Compile(#[from] JitError),
    /// A compiled function refused the slices the model sized for it (a bug).
    #[error(transparent)]
    Call(#[from] flexlink_jit::CallError),
    /// A model on a mesh: its element kernels and their assembly are not compiled at run time
    /// (the interpreter runs them).
    #[error("model `{model}` is on a mesh, whose element kernels are not compiled at run time")]
    Mesh {
        /// The model.
        model: String,
    },
}

/// The argument slice each input class is read from.
const PARAMS: usize = 0;
const COORDINATES: usize = 1;
const VELOCITIES: usize = 2;
const INPUTS: usize = 3;
/// Accelerations (the Jacobians' `q''`) or the prepared values (the fused accelerations').
const EXTRA: usize = 4;

/// The places of a kernel's inputs: each class in its own argument slice, in order; inputs
/// past `inputs` (the prepared values of a split program) in [`EXTRA`].
fn input_places(inputs: &[(String, InputClass)], total: usize) -> Vec<Place> {
    let mut count = [0usize; 5];
    let mut places: Vec<Place> = inputs
        .iter()
        .map(|(_, class)| {
            let argument = match class {
                InputClass::Parameter => PARAMS,
                InputClass::Coordinate => COORDINATES,
                InputClass::Velocity => VELOCITIES,
                InputClass::Input => INPUTS,
                InputClass::Acceleration => EXTRA,
            };
            count[argument] += 1;
            Place::new(argument, count[argument] - 1)
        })
        .collect();
    let extra = count[EXTRA];
    places.extend((0..total.saturating_sub(inputs.len())).map(|k| Place::new(EXTRA, extra + k)));
    places
}

/// A set of the stores of `slots` (an output per slot) chosen by `place`.
fn stores(slots: &[Slot], place: impl Fn(Slot) -> Vec<Place>) -> Vec<Store> {
    slots
        .iter()
        .enumerate()
        .flat_map(|(output, &slot)| {
            place(slot).into_iter().map(move |place| Store {
                output,
                place,
                kind: StoreKind::Set,
            })
        })
        .collect()
}

/// Both places of a symmetric entry of a column-major `n x n` matrix in argument `argument`.
fn symmetric(argument: usize, n: usize, i: usize, j: usize) -> Vec<Place> {
    let mut v = vec![Place::new(argument, i + j * n)];
    if i != j {
        v.push(Place::new(argument, j + i * n));
    }
    v
}

/// A derived model run on kernels compiled at run time, at any dimension (`Dyn` for a model
/// file read at start-up, `Const<N>` to compare with a kernel compiled into the binary).
/// Models on a mesh are refused ([`JitModelError::Mesh`]).
#[derive(Clone, Debug)]
pub struct JitModel<D: Dim = Dyn> {
    name: String,
    dim: D,
    names: Names,
    params: Vec<f64>,
    /// The values of the parameters alone the fused accelerations read, per parameter set.
    prepared: Vec<f64>,
    /// K (column-major) at the current parameters.
    stiffness: Vec<f64>,
    eval: CompiledFunction,
    dynamics: CompiledFunction,
    outputs: CompiledFunction,
    forces: CompiledFunction,
    dissipation: CompiledFunction,
    shapes: CompiledFunction,
    jacobians: CompiledFunction,
    /// The fused accelerations on prepared values, or the pivot that fails at every state.
    accelerations: Result<CompiledFunction, (usize, f64)>,
    prepare: CompiledFunction,
    outputs_len: usize,
    shapes_len: usize,
    /// The inputs at zero, for the outputs (which the model defines without them).
    zero_inputs: Vec<f64>,
}

/// The lowered programs of a model without a mesh, what [`JitModel::from_lowered`] compiles
/// (lowering is the expensive half of building a [`JitModel`]; compiling them the other).
#[derive(Clone, Debug)]
pub struct LoweredModel {
    name: String,
    n: usize,
    names: Names,
    fused: Program,
    mass_rhs: Program,
    forces: Program,
    dissipation: Program,
    shapes: Program,
    jacobians: Program,
    accelerations: Accelerations,
}

impl LoweredModel {
    /// Lowers every kernel of `eom`; a model on a mesh is refused.
    pub fn new(eom: &EquationsOfMotion) -> Result<Self, JitModelError> {
        if !matches!(eom.form, flexlink_codegen::equations::Form::Lumped) {
            return Err(JitModelError::Mesh {
                model: eom.name.clone(),
            });
        }
        Ok(LoweredModel {
            name: eom.name.clone(),
            n: eom.coordinates.len(),
            names: Names::of_equations(eom),
            fused: Program::fused(eom)?,
            mass_rhs: Program::mass_rhs(eom)?,
            forces: Program::forces(eom)?,
            dissipation: Program::dissipation(eom)?,
            shapes: Program::shapes(eom)?,
            jacobians: Program::jacobians(eom)?,
            accelerations: Accelerations::new(eom)?,
        })
    }
}

impl<D: Dim> JitModel<D> {
    /// Lowers and compiles every kernel of `eom`; parameters start at zero.
    pub fn new(eom: &EquationsOfMotion) -> Result<Self, JitModelError> {
        JitModel::from_lowered(&LoweredModel::new(eom)?)
    }

    /// Compiles lowered programs to native code; parameters start at zero.
    pub fn from_lowered(p: &LoweredModel) -> Result<Self, JitModelError> {
        let n = p.n;
        let dim = dimension_for::<D>(n).ok_or_else(|| JitModelError::Dimension {
            model: p.name.clone(),
            expected: D::try_to_usize().unwrap_or(n),
            got: n,
        })?;
        let mut model = JitModel::compile(dim, p)?;
        model.cache_parameter_values()?;
        Ok(model)
    }

    fn compile(dim: D, p: &LoweredModel) -> Result<Self, JitModelError> {
        let n = p.n;
        let eom = p;
        let f =
            |name: &str, kernel, stores| function(format!("{}::{name}", eom.name), kernel, stores);
        // eval: M, K, r into slices 0, 1, 2, T and V into slice 3.
        let eval = f(
            "eval",
            &p.fused,
            stores(&p.fused.slots, |s| match s {
                Slot::Mass(i, j) => symmetric(0, n, i, j),
                Slot::Stiffness(i, j) => symmetric(1, n, i, j),
                Slot::Rhs(i) => vec![Place::new(2, i)],
                Slot::Kinetic => vec![Place::new(3, 0)],
                Slot::Potential => vec![Place::new(3, 1)],
                _ => vec![],
            }),
        );
        let outputs = f(
            "outputs",
            &p.fused,
            stores(&p.fused.slots, |s| match s {
                Slot::Output(k) => vec![Place::new(0, k)],
                _ => vec![],
            }),
        );
        let dynamics = f(
            "mass_and_rhs",
            &p.mass_rhs,
            stores(&p.mass_rhs.slots, |s| match s {
                Slot::Mass(i, j) => symmetric(0, n, i, j),
                Slot::Rhs(i) => vec![Place::new(1, i)],
                _ => vec![],
            }),
        );
        let forces = f(
            "generalized_forces",
            &p.forces,
            stores(&p.forces.slots, |s| match s {
                Slot::Force(i) => vec![Place::new(0, i)],
                _ => vec![],
            }),
        );
        let dissipation = f(
            "dissipated_power",
            &p.dissipation,
            stores(&p.dissipation.slots, |s| match s {
                Slot::DissipatedPower => vec![Place::new(0, 0)],
                _ => vec![],
            }),
        );
        let shapes = f(
            "shapes",
            &p.shapes,
            stores(&p.shapes.slots, |s| match s {
                Slot::Shape(k) => vec![Place::new(0, k)],
                _ => vec![],
            }),
        );
        // The Jacobians' blocks into slices 0 to 3, column-major (`dr/du`: `k n + i`).
        let jacobians = f(
            "jacobians",
            &p.jacobians,
            stores(&p.jacobians.slots, |s| match s {
                Slot::Derivative(block, i, j) => vec![match block {
                    Block::RhsPosition => Place::new(0, i + j * n),
                    Block::RhsVelocity => Place::new(1, i + j * n),
                    Block::MassPosition => Place::new(2, i + j * n),
                    Block::RhsInput => Place::new(3, j * n + i),
                }],
                _ => vec![],
            }),
        );
        // The fused accelerations split at the parameters: `prepare` once per parameter set,
        // the state program with its pivot checks (the failing value into slice 1) per call.
        let acc = &p.accelerations.kernel;
        let parameter: Vec<bool> = acc
            .inputs
            .iter()
            .map(|(_, c)| *c == InputClass::Parameter)
            .collect();
        let split = split_at_parameters(&acc.dag, &parameter);
        let prepare = Function {
            name: format!("{}::prepare", eom.name),
            dag: &split.prepare,
            inputs: input_places(&acc.inputs, split.prepare.input_len()),
            stores: (0..split.values())
                .map(|k| Store {
                    output: k,
                    place: Place::new(0, k),
                    kind: StoreKind::Set,
                })
                .collect(),
            checks: Vec::new(),
        };
        let mut checks: Vec<Check> = Vec::new();
        for (output, slot) in acc.slots.iter().enumerate() {
            match *slot {
                Slot::Pivot(k) => checks.push(Check {
                    value: output,
                    scale: None,
                    report: Place::new(1, 0),
                    code: k as u32 + 1,
                }),
                Slot::PivotScale(_) => {
                    if let Some(c) = checks.last_mut() {
                        c.scale = Some(output);
                    }
                }
                _ => {}
            }
        }
        let accelerations = Function {
            name: format!("{}::accelerations_prepared", eom.name),
            dag: &split.state,
            inputs: input_places(&acc.inputs, split.state.input_len()),
            stores: stores(&acc.slots, |s| match s {
                Slot::Acceleration(i) => vec![Place::new(0, i)],
                _ => vec![],
            }),
            checks,
        };
        let module = flexlink_jit::compile(&[
            eval,
            dynamics,
            outputs,
            forces,
            dissipation,
            shapes,
            jacobians,
            prepare,
            accelerations,
        ])?;
        let [eval, dynamics, outputs, forces, dissipation, shapes, jacobians, prepare, accelerations]: [CompiledFunction; 9] =
            module
                .into_functions()
                .try_into()
                .map_err(|_| JitError::Malformed {
                    function: eom.name.clone(),
                    reason: "the module lost a function".into(),
                })?;
        Ok(JitModel {
            name: eom.name.clone(),
            dim,
            names: p.names.clone(),
            params: vec![0.0; p.names.parameters.len()],
            prepared: vec![0.0; split.values()],
            stiffness: vec![0.0; n * n],
            eval,
            dynamics,
            outputs,
            forces,
            dissipation,
            shapes,
            jacobians,
            accelerations: match p.accelerations.singular {
                Some(s) => Err(s),
                None => Ok(accelerations),
            },
            prepare,
            outputs_len: p.names.outputs.len(),
            shapes_len: p.shapes.slots.len(),
            zero_inputs: vec![0.0; p.names.inputs.len()],
        })
    }

    /// K and the prepared values at the current parameters.
    fn cache_parameter_values(&mut self) -> Result<(), flexlink_jit::CallError> {
        let n = self.dim.value();
        let zeros = vec![0.0; n];
        let inputs = vec![0.0; self.names.inputs.len()];
        let mut mass = vec![0.0; n * n];
        let mut rhs = vec![0.0; n];
        let mut energies = [0.0; 2];
        self.eval.call(
            &[&self.params, &zeros, &zeros, &inputs],
            &mut [&mut mass, &mut self.stiffness, &mut rhs, &mut energies],
        )?;
        self.prepare
            .call(&[&self.params], &mut [&mut self.prepared])?;
        Ok(())
    }

    fn check_inputs(&self, inputs: &[f64]) -> Result<(), EvalError> {
        if inputs.len() == self.names.inputs.len() {
            Ok(())
        } else {
            Err(EvalError::InputCount {
                expected: self.names.inputs.len(),
                got: inputs.len(),
            })
        }
    }
}

/// The function of a kernel's whole program writing `stores`.
fn function(name: String, kernel: &Program, stores: Vec<Store>) -> Function<'_> {
    Function {
        name,
        dag: &kernel.dag,
        inputs: input_places(&kernel.inputs, kernel.dag.input_len()),
        stores,
        checks: Vec::new(),
    }
}

/// A refused call: the model sized every slice itself, so this is a bug in its construction.
fn jit_call(e: flexlink_jit::CallError) -> EvalError {
    EvalError::Jit(e)
}

impl<D: Dim> Model<D> for JitModel<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    fn name(&self) -> &str {
        &self.name
    }

    fn coordinates(&self) -> &[String] {
        &self.names.coordinates
    }

    fn dimension(&self) -> D {
        self.dim
    }

    fn parameters(&self) -> &[String] {
        &self.names.parameters
    }

    fn inputs(&self) -> &[String] {
        &self.names.inputs
    }

    fn outputs(&self) -> &[String] {
        &self.names.outputs
    }

    fn set_parameters(&mut self, values: &[f64]) -> Result<(), ModelError> {
        check_parameters(&self.name, &self.names.parameters, values)?;
        self.params.copy_from_slice(values);
        // Every slice is sized from the programs at construction, so this cannot fail.
        let _ = self.cache_parameter_values();
        Ok(())
    }

    fn eval(
        &self,
        q: &Vector<D>,
        qd: &Vector<D>,
        inputs: &[f64],
        out: &mut Evaluation<D>,
    ) -> Result<(), EvalError> {
        self.check_inputs(inputs)?;
        let mut energies = [0.0; 2];
        // Every entry of M, K and r is a slot of the program, so nothing is zeroed first.
        self.eval
            .call(
                &[&self.params, q.as_slice(), qd.as_slice(), inputs],
                &mut [
                    out.mass.as_mut_slice(),
                    out.stiffness.as_mut_slice(),
                    out.rhs.as_mut_slice(),
                    &mut energies,
                ],
            )
            .map_err(jit_call)?;
        out.kinetic = energies[0];
        out.potential = energies[1];
        Ok(())
    }

    fn eval_dynamics(
        &self,
        q: &Vector<D>,
        qd: &Vector<D>,
        inputs: &[f64],
        out: &mut Evaluation<D>,
    ) -> Result<(), EvalError> {
        self.check_inputs(inputs)?;
        self.dynamics
            .call(
                &[&self.params, q.as_slice(), qd.as_slice(), inputs],
                &mut [out.mass.as_mut_slice(), out.rhs.as_mut_slice()],
            )
            .map_err(jit_call)?;
        out.stiffness
            .as_mut_slice()
            .copy_from_slice(&self.stiffness);
        Ok(())
    }

    fn accelerations(
        &self,
        q: &Vector<D>,
        qd: &Vector<D>,
        inputs: &[f64],
        out: &mut Vector<D>,
    ) -> Result<bool, EvalError> {
        self.check_inputs(inputs)?;
        let f = match &self.accelerations {
            Ok(f) => f,
            Err((pivot, value)) => {
                return Err(EvalError::NotPositiveDefinite {
                    pivot: *pivot,
                    value: *value,
                })
            }
        };
        let mut report = [0.0];
        let code = f
            .call(
                &[
                    &self.params,
                    q.as_slice(),
                    qd.as_slice(),
                    inputs,
                    &self.prepared,
                ],
                &mut [out.as_mut_slice(), &mut report],
            )
            .map_err(jit_call)?;
        match code {
            0 => Ok(true),
            k => Err(EvalError::NotPositiveDefinite {
                pivot: k as usize - 1,
                value: report[0],
            }),
        }
    }

    fn generalized_forces(
        &self,
        q: &Vector<D>,
        qd: &Vector<D>,
        inputs: &[f64],
        out: &mut Vector<D>,
    ) -> Result<(), EvalError> {
        self.check_inputs(inputs)?;
        out.fill(0.0);
        self.forces
            .call(
                &[&self.params, q.as_slice(), qd.as_slice(), inputs],
                &mut [out.as_mut_slice()],
            )
            .map_err(jit_call)?;
        Ok(())
    }

    fn dissipated_power(&self, q: &Vector<D>, qd: &Vector<D>) -> Result<f64, EvalError> {
        let mut power = [0.0];
        self.dissipation
            .call(
                &[&self.params, q.as_slice(), qd.as_slice()],
                &mut [&mut power],
            )
            .map_err(jit_call)?;
        Ok(power[0])
    }

    fn eval_jacobians(
        &self,
        q: &Vector<D>,
        qd: &Vector<D>,
        inputs: &[f64],
        qdd: &Vector<D>,
        out: &mut Jacobians<D>,
    ) -> Result<bool, EvalError> {
        self.check_inputs(inputs)?;
        let Jacobians {
            rhs_position,
            rhs_velocity,
            mass_position,
            rhs_input,
        } = out;
        self.jacobians
            .call(
                &[
                    &self.params,
                    q.as_slice(),
                    qd.as_slice(),
                    inputs,
                    qdd.as_slice(),
                ],
                &mut [
                    rhs_position.as_mut_slice(),
                    rhs_velocity.as_mut_slice(),
                    mass_position.as_mut_slice(),
                    rhs_input.as_mut_slice(),
                ],
            )
            .map_err(jit_call)?;
        Ok(true)
    }

    fn units(&self) -> Units {
        self.names.units.clone()
    }

    fn shapes(&self) -> &[ShapeInfo] {
        &self.names.shapes
    }

    fn eval_shapes(&self, q: &Vector<D>, out: &mut [f64]) -> Result<(), EvalError> {
        if out.len() != self.shapes_len {
            return Err(EvalError::OutputCount {
                expected: self.shapes_len,
                got: out.len(),
            });
        }
        self.shapes
            .call(&[&self.params, q.as_slice()], &mut [out])
            .map_err(jit_call)?;
        Ok(())
    }

    fn eval_outputs(
        &self,
        q: &Vector<D>,
        qd: &Vector<D>,
        out: &mut [f64],
    ) -> Result<(), EvalError> {
        if out.len() != self.outputs_len {
            return Err(EvalError::OutputCount {
                expected: self.outputs_len,
                got: out.len(),
            });
        }
        self.outputs
            .call(
                &[&self.params, q.as_slice(), qd.as_slice(), &self.zero_inputs],
                &mut [out],
            )
            .map_err(jit_call)?;
        Ok(())
    }
}
