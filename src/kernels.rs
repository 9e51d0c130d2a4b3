//! Runtime adapters: any generated kernel (a module implementing
//! [`flexlink_kernel_api::Kernel`]) as a [`Model`] at its static dimension through one generic
//! adapter, [`Compiled`], and the DAG interpreter as a [`Model`] for model files that are not
//! compiled into the binary, at a dimension chosen at run time.
//!
//! The kernel adapter only hands nalgebra's static storage to the kernels' plain arrays, so a
//! call allocates nothing and costs little more than the kernel itself.

mod compiled;
mod jacobian;
mod jit;
mod mesh;
mod names;

pub use compiled::Compiled;
use jacobian::InterpretedJacobians;
pub use jit::{JitModel, JitModelError, LoweredModel};
use mesh::MeshAssembly;
use names::Names;

use std::cell::RefCell;

use flexlink_codegen::{ir::CseError, ir::Kernel as Program, ir::Slot, EquationsOfMotion};

use crate::assembly::AssembledMesh;
use crate::linalg::{zero_matrix, ArrowShape};
use crate::model::{
    Allocator, DefaultAllocator, Dim, Dyn, EvalError, Evaluation, Jacobians, Model, ModelError,
    ShapeInfo, StateError, Units, Vector,
};

/// The kernel of `model/beam_particle.flex` expanded in place by the proc macro; a test checks
/// that it is the same code as the checked-in `flexlink_kernels::beam_particle`. This crate has
/// no `libm` feature, so the kernel's `sin`/`cos` shims take the `std` branch.
#[allow(unexpected_cfgs)]
pub mod beam_particle_macro {
    flexlink_macros::model!("model/beam_particle.flex");
}

/// The exact beam with a sliding particle, `model/beam_particle.flex`, compiled.
pub type BeamParticle =
    Compiled<flexlink_kernels::beam_particle::Kernel, { flexlink_kernels::beam_particle::N }>;
/// The beam with a particle in the seed's kinematics, `model/beam_particle_seed.flex`.
pub type BeamParticleSeed = Compiled<
    flexlink_kernels::beam_particle_seed::Kernel,
    { flexlink_kernels::beam_particle_seed::N },
>;
/// The exact beam of eight elements with a sliding particle, `model/beam_particle_8.flex`.
pub type BeamParticle8 =
    Compiled<flexlink_kernels::beam_particle_8::Kernel, { flexlink_kernels::beam_particle_8::N }>;
/// The same eight-element beam on the product path of compiled meshes: its element kernels
/// assembled in arrow storage by [`crate::assembly::AssembledMesh`] (what `simulate` runs), on
/// its own eight elements or, by [`crate::assembly::CompiledMesh::with_elements`], on any
/// number.
pub type BeamParticle8Mesh = crate::assembly::CompiledMesh<
    flexlink_kernels::beam_particle_8::Kernel,
    { flexlink_kernels::beam_particle_8::N },
    { flexlink_kernels::beam_particle_8::NE },
>;
/// The motor-driven flexible link in assumed modes, `model/flexible_link.flex`.
pub type FlexibleLink =
    Compiled<flexlink_kernels::flexible_link::Kernel, { flexlink_kernels::flexible_link::N }>;
/// The planar arm of two flexible links, `model/two_link_flexible.flex`.
pub type TwoLinkFlexible = Compiled<
    flexlink_kernels::two_link_flexible::Kernel,
    { flexlink_kernels::two_link_flexible::N },
>;
/// The flexible link in space on an azimuth and an elevation joint, `model/spatial_arm.flex`.
pub type SpatialArm =
    Compiled<flexlink_kernels::spatial_arm::Kernel, { flexlink_kernels::spatial_arm::N }>;
/// The same beam-with-particle kernel as [`BeamParticle`], expanded by `model!`.
pub type BeamParticleMacro = Compiled<beam_particle_macro::Kernel, { beam_particle_macro::N }>;

pub(crate) fn check_parameters(
    model: &str,
    names: &[String],
    values: &[f64],
) -> Result<(), ModelError> {
    if values.len() != names.len() {
        return Err(ModelError::ParameterCount {
            model: model.into(),
            expected: names.len(),
            got: values.len(),
        });
    }
    if let Some((name, value)) = names.iter().zip(values).find(|(_, v)| !v.is_finite()) {
        return Err(ModelError::InvalidParameter {
            name: name.clone(),
            value: *value,
            rule: "must be finite".into(),
        });
    }
    Ok(())
}

/// Buffers of the interpreter, reused by every call.
#[derive(Clone, Debug)]
struct Buffers {
    inputs: Vec<f64>,
    scratch: Vec<f64>,
    out: Vec<f64>,
    forces_scratch: Vec<f64>,
    forces_out: Vec<f64>,
    power_scratch: Vec<f64>,
    nodes: Vec<f64>,
}

/// Any derived model run by the DAG interpreter ([`flexlink_codegen::ir::Dag::eval`]): the same
/// shared-subexpression program the kernels are emitted from, without compiling it.
///
/// Runs at any dimension: `InterpretedModel<Dyn>` for a model file read at start-up (what
/// `simulate` uses), or `InterpretedModel<Const<N>>` to compare with a compiled kernel of `N`
/// coordinates. Buffers are allocated once in [`InterpretedModel::new`]; evaluation allocates
/// nothing.
#[derive(Clone, Debug)]
pub struct InterpretedModel<D: Dim = Dyn> {
    name: String,
    dim: D,
    fused: Program,
    forces: Program,
    dissipation: Program,
    shapes: Program,
    /// The exact Jacobians of a model without element kernels.
    jacobians: Option<InterpretedJacobians>,
    /// On a mesh, the element programs assembled in arrow storage at every evaluation;
    /// `fused` then holds the terms outside the elements.
    mesh: Option<AssembledMesh<MeshAssembly>>,
    names: Names,
    params: Vec<f64>,
    buffers: RefCell<Buffers>,
    structure: Option<ArrowShape>,
}

/// Why a derived model cannot be interpreted at the requested dimension.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum InterpretError {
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
    /// The expressions could not be compiled into a DAG.
    #[error(transparent)]
    Cse(#[from] CseError),
}

/// The dimension `D` for `n` coordinates: any `n` for `Dyn`, exactly `N` for `Const<N>`.
pub(crate) fn dimension_for<D: Dim>(n: usize) -> Option<D> {
    match D::try_to_usize() {
        Some(fixed) if fixed != n => None,
        _ => Some(D::from_usize(n)),
    }
}

impl<D: Dim> InterpretedModel<D> {
    /// Compiles the equations into DAGs; parameters start at zero.
    pub fn new(eom: &EquationsOfMotion) -> Result<Self, InterpretError> {
        let n = eom.coordinates.len();
        let dim = dimension_for::<D>(n).ok_or_else(|| InterpretError::Dimension {
            model: eom.name.clone(),
            expected: D::try_to_usize().unwrap_or(n),
            got: n,
        })?;
        // On a mesh the element programs, whose lowering does not grow with the number of
        // elements, replace the model's own programs of M, r and their Jacobians.
        let (fused, mesh) = match MeshAssembly::new(eom)? {
            Some((mesh, rest)) => (rest, Some(mesh)),
            None => (Program::fused(eom)?, None),
        };
        let jacobians = match mesh {
            Some(_) => None,
            None => Some(InterpretedJacobians::new(eom)?),
        };
        let forces = Program::forces(eom)?;
        let dissipation = Program::dissipation(eom)?;
        let shapes = Program::shapes(eom)?;
        let buffers = Buffers {
            inputs: vec![0.0; fused.inputs.len()],
            scratch: vec![0.0; fused.scratch_len()],
            out: vec![0.0; fused.slots.len()],
            forces_scratch: vec![0.0; forces.scratch_len()],
            forces_out: vec![0.0; forces.slots.len()],
            power_scratch: vec![0.0; dissipation.scratch_len()],
            nodes: vec![
                0.0;
                fused
                    .elements
                    .as_ref()
                    .map_or(0, |e| e.nodes.outputs().len())
            ],
        };
        Ok(InterpretedModel {
            name: eom.name.clone(),
            dim,
            names: Names::of_equations(eom),
            params: vec![0.0; eom.parameters.len()],
            fused,
            forces,
            dissipation,
            shapes,
            jacobians,
            mesh,
            buffers: RefCell::new(buffers),
            structure: eom
                .elements()
                .map(|el| ArrowShape::hermite(n, el.field_start, el.elements))
                .filter(ArrowShape::is_valid),
        })
    }

    /// On a mesh, compiles the element programs (the element's, the particle's, the terms
    /// outside the elements) to native code at run time, which then run in place of the
    /// interpreter in every evaluation, the assembly unchanged; `Ok(false)` for a model
    /// without a mesh (nothing compiled). On an error the interpreter goes on running them.
    pub fn compile_mesh(&mut self) -> Result<bool, flexlink_jit::JitError> {
        let name = self.name.clone();
        match &mut self.mesh {
            Some(mesh) => {
                mesh.source_mut().compile(&name)?;
                // What the assembly kept of the interpreted programs (K, the factors of the
                // fixed part of M, which the native programs let it keep) is taken anew.
                mesh.set_parameters(&self.params);
                Ok(true)
            }
            None => Ok(false),
        }
    }

    /// Whether its mesh's element programs run as native code ([`InterpretedModel::compile_mesh`]).
    pub fn mesh_is_native(&self) -> bool {
        self.mesh.as_ref().is_some_and(|m| m.source().is_native())
    }

    /// The fused kernel it interprets.
    pub fn kernel(&self) -> &Program {
        &self.fused
    }

    /// Checks the input slice against the model's inputs.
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

impl<D: Dim> InterpretedModel<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// Fills the input vector: parameters, coordinates, velocities, inputs (all zero when
    /// `inputs` is `None`). The lengths were checked by the caller or fixed at construction.
    fn load(&self, b: &mut Buffers, q: &Vector<D>, qd: Option<&Vector<D>>, inputs: Option<&[f64]>) {
        // Parameters, coordinates, `n` velocities (zeros without), then the inputs and zeros to
        // the end, each copied as a slice: a mesh's programs read hundreds of values.
        let n = q.len();
        let slots = b.inputs.as_mut_slice();
        let mut at = 0;
        for (values, len) in [
            (self.params.as_slice(), self.params.len()),
            (q.as_slice(), n),
            (qd.map_or(&[][..], |v| v.as_slice()), n),
            (inputs.unwrap_or(&[]), usize::MAX),
        ] {
            let room = &mut slots[at..];
            let len = len.min(room.len());
            let copied = values.len().min(len);
            room[..copied].copy_from_slice(&values[..copied]);
            room[copied..len].fill(0.0);
            at += len;
        }
    }
}

impl<D: Dim> Model<D> for InterpretedModel<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    fn name(&self) -> &str {
        &self.name
    }

    fn coordinates(&self) -> &[String] {
        &self.names.coordinates
    }

    fn mass_structure(&self) -> Option<ArrowShape> {
        self.structure.clone()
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
        if let Some(mesh) = &mut self.mesh {
            mesh.set_parameters(values);
        }
        Ok(())
    }

    /// On a mesh, the accelerations from M assembled and factored in arrow storage, in O(N).
    fn accelerations(
        &self,
        q: &Vector<D>,
        qd: &Vector<D>,
        inputs: &[f64],
        out: &mut Vector<D>,
    ) -> Result<bool, EvalError> {
        let Some(mesh) = &self.mesh else {
            return Ok(false);
        };
        self.check_inputs(inputs)?;
        mesh.accelerations(q.as_slice(), qd.as_slice(), inputs, out.as_mut_slice())?;
        Ok(true)
    }

    fn mesh_residual(
        &self,
        (q, qd, inputs): (&Vector<D>, &Vector<D>, &[f64]),
        x: &Vector<D>,
        out: &mut Vector<D>,
    ) -> Result<bool, EvalError> {
        let Some(mesh) = &self.mesh else {
            return Ok(false);
        };
        self.check_inputs(inputs)?;
        mesh.residual(
            q.as_slice(),
            qd.as_slice(),
            inputs,
            x.as_slice(),
            out.as_mut_slice(),
        )?;
        Ok(true)
    }

    fn mesh_residual_scale(
        &self,
        (q, qd, inputs): (&Vector<D>, &Vector<D>, &[f64]),
        x: &Vector<D>,
        out: &mut Vector<D>,
    ) -> Result<bool, EvalError> {
        let Some(mesh) = &self.mesh else {
            return Ok(false);
        };
        self.check_inputs(inputs)?;
        mesh.residual_scale(
            q.as_slice(),
            qd.as_slice(),
            inputs,
            x.as_slice(),
            out.as_mut_slice(),
        )?;
        Ok(true)
    }

    fn mesh_newton_tolerance(&self, atol: f64, rtol: f64) {
        if let Some(mesh) = &self.mesh {
            mesh.set_newton_tolerance(atol, rtol);
        }
    }

    fn mesh_newton_matrix(
        &self,
        (q, qd, inputs): (&Vector<D>, &Vector<D>, &[f64]),
        x: &Vector<D>,
        c: (f64, f64),
        out: &mut crate::linalg::ArrowLu,
        rhs_input: &mut [f64],
    ) -> Result<bool, EvalError> {
        let Some(mesh) = &self.mesh else {
            return Ok(false);
        };
        self.check_inputs(inputs)?;
        mesh.newton_matrix(q.as_slice(), qd.as_slice(), inputs, x.as_slice(), c, out)?;
        rhs_input.copy_from_slice(&mesh.rhs_input());
        Ok(true)
    }

    fn energies(&self, q: &Vector<D>, qd: &Vector<D>) -> Result<Option<(f64, f64)>, EvalError> {
        match &self.mesh {
            Some(mesh) => mesh.energies(q.as_slice(), qd.as_slice()).map(Some),
            None => Ok(None),
        }
    }

    fn eval(
        &self,
        q: &Vector<D>,
        qd: &Vector<D>,
        inputs: &[f64],
        out: &mut Evaluation<D>,
    ) -> Result<(), EvalError> {
        self.check_inputs(inputs)?;
        if let Some(mesh) = &self.mesh {
            return mesh.eval_dense(q.as_slice(), qd.as_slice(), inputs, out);
        }
        let mut guard = self.buffers.borrow_mut();
        let b = &mut *guard;
        self.load(b, q, Some(qd), Some(inputs));
        self.fused.eval(&b.inputs, &mut b.scratch, &mut b.out)?;
        // Entries the program does not name are zero; nothing of an earlier call survives.
        zero_matrix(&mut out.mass);
        zero_matrix(&mut out.stiffness);
        out.rhs.fill(0.0);
        out.kinetic = 0.0;
        out.potential = 0.0;
        for (slot, v) in self.fused.slots.iter().zip(&b.out) {
            match *slot {
                Slot::Mass(i, j) => {
                    out.mass[(i, j)] = *v;
                    out.mass[(j, i)] = *v;
                }
                Slot::Stiffness(i, j) => {
                    out.stiffness[(i, j)] = *v;
                    out.stiffness[(j, i)] = *v;
                }
                Slot::Rhs(i) => out.rhs[i] = *v,
                Slot::Kinetic => out.kinetic = *v,
                Slot::Potential => out.potential = *v,
                Slot::Output(_)
                | Slot::Force(_)
                | Slot::DissipatedPower
                | Slot::Derivative(..)
                | Slot::Shape(_)
                | Slot::Pivot(_)
                | Slot::PivotScale(_)
                | Slot::Acceleration(_) => {}
            }
        }
        Ok(())
    }

    fn generalized_forces(
        &self,
        q: &Vector<D>,
        qd: &Vector<D>,
        inputs: &[f64],
        out: &mut Vector<D>,
    ) -> Result<(), EvalError> {
        self.check_inputs(inputs)?;
        let mut guard = self.buffers.borrow_mut();
        let b = &mut *guard;
        self.load(b, q, Some(qd), Some(inputs));
        let Buffers {
            inputs,
            forces_scratch,
            forces_out,
            ..
        } = b;
        self.forces.dag.eval(inputs, forces_scratch, forces_out)?;
        out.fill(0.0);
        for (slot, v) in self.forces.slots.iter().zip(forces_out.iter()) {
            if let Slot::Force(i) = *slot {
                out[i] = *v;
            }
        }
        Ok(())
    }

    fn dissipated_power(&self, q: &Vector<D>, qd: &Vector<D>) -> Result<f64, EvalError> {
        let mut guard = self.buffers.borrow_mut();
        let b = &mut *guard;
        self.load(b, q, Some(qd), None);
        // Its inputs (parameters, coordinates, velocities) lead the fused program's.
        let n = self.dissipation.inputs.len().min(b.inputs.len());
        let mut power = [0.0];
        self.dissipation
            .dag
            .eval(&b.inputs[..n], &mut b.power_scratch, &mut power)?;
        Ok(power[0])
    }

    fn element(&self, q: &Vector<D>) -> Option<usize> {
        if let Some(mesh) = &self.mesh {
            return match mesh.holder(q.as_slice()) {
                Ok(Some(h)) if h.inside => Some(h.element),
                _ => None,
            };
        }
        self.fused.elements.as_ref()?;
        let mut guard = self.buffers.borrow_mut();
        let b = &mut *guard;
        self.load(b, q, None, None);
        let Buffers {
            inputs, scratch, ..
        } = b;
        match self.fused.element(inputs, scratch) {
            Ok((e, true)) => Some(e),
            _ => None,
        }
    }

    fn check_state(&self, q: &Vector<D>) -> Result<(), StateError> {
        if let Some(mesh) = &self.mesh {
            let holder = mesh.holder(q.as_slice());
            return match holder {
                Ok(None) => Ok(()),
                Ok(Some(h)) if h.inside => Ok(()),
                Ok(Some(h)) => Err(StateError::OutsideMesh {
                    coordinate: self.names.coordinates[h.coordinate.0].clone(),
                    value: h.coordinate.1,
                    lower: h.ends.0,
                    upper: h.ends.1,
                }),
                Err(e) => Err(StateError::Undetermined {
                    coordinate: self
                        .names
                        .coordinates
                        .get(mesh.selecting().unwrap_or(usize::MAX))
                        .cloned()
                        .unwrap_or_default(),
                    reason: e.to_string(),
                }),
            };
        }
        let Some(el) = self.fused.elements.as_ref() else {
            return Ok(());
        };
        let coordinate = || {
            self.names
                .coordinates
                .get(el.coordinate)
                .map_or("?", |s| s.as_str())
                .to_string()
        };
        let mut guard = self.buffers.borrow_mut();
        let b = &mut *guard;
        self.load(b, q, None, None);
        let Buffers {
            inputs,
            scratch,
            nodes,
            ..
        } = b;
        let undetermined = |e: CseError| StateError::Undetermined {
            coordinate: coordinate(),
            reason: e.to_string(),
        };
        let (_, inside) = self.fused.element(inputs, scratch).map_err(undetermined)?;
        if inside {
            return Ok(());
        }
        el.nodes
            .eval(inputs, scratch, nodes)
            .map_err(undetermined)?;
        Err(StateError::OutsideMesh {
            coordinate: coordinate(),
            value: q.get(el.coordinate).copied().unwrap_or(f64::NAN),
            lower: nodes.first().copied().unwrap_or(f64::NAN),
            upper: nodes.last().copied().unwrap_or(f64::NAN),
        })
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
        match (&self.mesh, &self.jacobians) {
            (Some(mesh), _) => {
                mesh.jacobians_dense(q.as_slice(), qd.as_slice(), inputs, qdd.as_slice(), out)?
            }
            (None, Some(j)) => j.eval(&self.params, q, qd, inputs, qdd, out)?,
            (None, None) => return Ok(false),
        }
        Ok(true)
    }

    fn units(&self) -> Units {
        self.names.units.clone()
    }

    fn shapes(&self) -> &[ShapeInfo] {
        &self.names.shapes
    }

    fn eval_shapes(&self, q: &Vector<D>, out: &mut [f64]) -> Result<(), EvalError> {
        if out.len() != self.shapes.slots.len() {
            return Err(EvalError::OutputCount {
                expected: self.shapes.slots.len(),
                got: out.len(),
            });
        }
        // Parameters then coordinates: the start of the fused program's inputs.
        let inputs: Vec<f64> = self.params.iter().chain(q.iter()).copied().collect();
        let mut scratch = vec![0.0; self.shapes.scratch_len()];
        self.shapes.eval(&inputs, &mut scratch, out)?;
        Ok(())
    }

    fn eval_outputs(
        &self,
        q: &Vector<D>,
        qd: &Vector<D>,
        out: &mut [f64],
    ) -> Result<(), EvalError> {
        if out.len() != self.names.outputs.len() {
            return Err(EvalError::OutputCount {
                expected: self.names.outputs.len(),
                got: out.len(),
            });
        }
        let mut guard = self.buffers.borrow_mut();
        let b = &mut *guard;
        self.load(b, q, Some(qd), None);
        self.fused.eval(&b.inputs, &mut b.scratch, &mut b.out)?;
        for (slot, v) in self.fused.slots.iter().zip(&b.out) {
            if let Slot::Output(k) = *slot {
                if let Some(o) = out.get_mut(k) {
                    *o = *v;
                }
            }
        }
        Ok(())
    }
}
