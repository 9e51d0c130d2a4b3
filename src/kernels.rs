//! Runtime adapters: every generated kernel of `flexlink-kernels` as a [`Model`], and the DAG
//! interpreter as a [`Model`] for model files that are not compiled into the binary.
//!
//! The adapters only copy between nalgebra's static types and the kernels' plain arrays, so a
//! call allocates nothing and costs little more than the kernel itself.

use std::cell::RefCell;

use flexlink_codegen::{CseError, EquationsOfMotion, Kernel, Slot};
use nalgebra::SVector;

use crate::model::{Evaluation, Model, ModelError};

/// The kernel of `model/beam_particle.flex` expanded in place by the proc macro; a test checks
/// that it is the same code as the checked-in `flexlink_kernels::beam_particle`. This crate has
/// no `libm` feature, so the kernel's `sin`/`cos` shims take the `std` branch.
#[allow(unexpected_cfgs)]
pub mod beam_particle_macro {
    flexlink_macros::model!("model/beam_particle.flex");
}

fn names(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| s.to_string()).collect()
}

fn check_parameters(model: &str, names: &[String], values: &[f64]) -> Result<(), ModelError> {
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

/// Copies a slice into a fixed array, missing entries zero, so a short slice cannot panic.
fn fixed<const K: usize>(values: &[f64]) -> [f64; K] {
    let mut out = [0.0; K];
    for (o, v) in out.iter_mut().zip(values) {
        *o = *v;
    }
    out
}

/// The message of a state whose selecting coordinate left the mesh.
fn outside_mesh(coordinate: &str, value: f64, nodes: &[f64]) -> String {
    let lower = nodes.first().copied().unwrap_or(f64::NAN);
    let upper = nodes.last().copied().unwrap_or(f64::NAN);
    format!("coordinate `{coordinate}` = {value} lies outside the mesh [{lower}, {upper}]")
}

macro_rules! kernel_model {
    ($(#[$doc:meta])* $ty:ident, $($m:ident)::+, $name:literal) => {
        $(#[$doc])*
        #[derive(Clone, Debug)]
        pub struct $ty {
            params: $($m)::+::Params,
            coordinates: Vec<String>,
            parameters: Vec<String>,
            inputs: Vec<String>,
            outputs: Vec<String>,
        }

        impl $ty {
            /// The model with the given parameters.
            pub fn new(params: $($m)::+::Params) -> Self {
                use $($m)::+ as k;
                $ty {
                    params,
                    coordinates: names(&k::COORDINATES),
                    parameters: names(&k::PARAMETERS),
                    inputs: names(&k::INPUTS),
                    outputs: names(&k::OUTPUTS),
                }
            }

            /// The current parameters.
            pub fn params(&self) -> &$($m)::+::Params {
                &self.params
            }
        }

        impl Model<{ $($m)::+::N }> for $ty {
            fn name(&self) -> &str {
                $name
            }

            fn coordinates(&self) -> &[String] {
                &self.coordinates
            }

            fn parameters(&self) -> &[String] {
                &self.parameters
            }

            fn inputs(&self) -> &[String] {
                &self.inputs
            }

            fn outputs(&self) -> &[String] {
                &self.outputs
            }

            fn set_parameters(&mut self, values: &[f64]) -> Result<(), ModelError> {
                use $($m)::+ as k;
                check_parameters($name, &self.parameters, values)?;
                self.params = k::Params::from_array(fixed(values));
                Ok(())
            }

            fn eval(
                &self,
                q: &SVector<f64, { $($m)::+::N }>,
                qd: &SVector<f64, { $($m)::+::N }>,
                inputs: &[f64],
                out: &mut Evaluation<{ $($m)::+::N }>,
            ) {
                use $($m)::+ as k;
                let mut o = k::Output::ZERO;
                k::eval(&self.params, &(*q).into(), &(*qd).into(), &fixed(inputs), &mut o);
                for i in 0..k::N {
                    for j in 0..k::N {
                        out.mass[(i, j)] = o.mass[i][j];
                        out.stiffness[(i, j)] = o.stiffness[i][j];
                    }
                }
                out.rhs = SVector::from(o.rhs);
                out.kinetic = o.kinetic;
                out.potential = o.potential;
            }

            fn generalized_forces(
                &self,
                q: &SVector<f64, { $($m)::+::N }>,
                qd: &SVector<f64, { $($m)::+::N }>,
                inputs: &[f64],
                out: &mut SVector<f64, { $($m)::+::N }>,
            ) {
                use $($m)::+ as k;
                let mut f = [0.0; k::N];
                k::generalized_forces(&self.params, &(*q).into(), &(*qd).into(), &fixed(inputs), &mut f);
                *out = SVector::from(f);
            }

            fn dissipated_power(
                &self,
                q: &SVector<f64, { $($m)::+::N }>,
                qd: &SVector<f64, { $($m)::+::N }>,
            ) -> f64 {
                use $($m)::+ as k;
                let mut p = 0.0;
                k::dissipated_power(&self.params, &(*q).into(), &(*qd).into(), &mut p);
                p
            }

            fn state_error(&self, q: &SVector<f64, { $($m)::+::N }>) -> Option<String> {
                use $($m)::+ as k;
                let c = k::ELEMENT_COORDINATE?;
                let q: [f64; k::N] = (*q).into();
                if k::element_of(&self.params, &q).is_some() {
                    return None;
                }
                Some(outside_mesh(
                    k::COORDINATES.get(c).copied().unwrap_or("?"),
                    q.get(c).copied().unwrap_or(f64::NAN),
                    &k::mesh_nodes(&self.params),
                ))
            }

            fn eval_outputs(
                &self,
                q: &SVector<f64, { $($m)::+::N }>,
                qd: &SVector<f64, { $($m)::+::N }>,
                out: &mut [f64],
            ) {
                use $($m)::+ as k;
                let mut o = k::Output::ZERO;
                k::eval(&self.params, &(*q).into(), &(*qd).into(), &[0.0; k::NU], &mut o);
                for (d, s) in out.iter_mut().zip(o.outputs) {
                    *d = s;
                }
            }
        }
    };
}

kernel_model!(
    /// The exact beam with a sliding particle, `model/beam_particle.flex`, compiled.
    BeamParticle,
    flexlink_kernels::beam_particle,
    "beam_particle"
);
kernel_model!(
    /// The beam with a particle in the seed's kinematics, `model/beam_particle_seed.flex`.
    BeamParticleSeed,
    flexlink_kernels::beam_particle_seed,
    "beam_particle_seed"
);
kernel_model!(
    /// The exact beam of eight elements with a sliding particle, `model/beam_particle_8.flex`.
    BeamParticle8,
    flexlink_kernels::beam_particle_8,
    "beam_particle_8"
);
kernel_model!(
    /// The motor-driven flexible link in assumed modes, `model/flexible_link.flex`.
    FlexibleLink,
    flexlink_kernels::flexible_link,
    "flexible_link"
);
kernel_model!(
    /// The planar arm of two flexible links, `model/two_link_flexible.flex`.
    TwoLinkFlexible,
    flexlink_kernels::two_link_flexible,
    "two_link_flexible"
);
kernel_model!(
    /// The same beam-with-particle kernel as [`BeamParticle`], expanded by `model!`.
    BeamParticleMacro,
    crate::kernels::beam_particle_macro,
    "beam_particle"
);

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

/// Any derived model run by the DAG interpreter ([`flexlink_codegen::Dag::eval`]): the same
/// shared-subexpression program the kernels are emitted from, without compiling it.
///
/// Buffers are allocated once in [`InterpretedModel::new`]; evaluation allocates nothing.
#[derive(Clone, Debug)]
pub struct InterpretedModel<const N: usize> {
    name: String,
    fused: Kernel,
    forces: Kernel,
    dissipation: Kernel,
    coordinates: Vec<String>,
    parameters: Vec<String>,
    inputs: Vec<String>,
    outputs: Vec<String>,
    params: Vec<f64>,
    buffers: RefCell<Buffers>,
}

/// Why a derived model cannot be interpreted with `N` coordinates.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum InterpretError {
    /// The model has a different number of coordinates than the caller's `N`.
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

impl<const N: usize> InterpretedModel<N> {
    /// Compiles the equations into DAGs; parameters start at zero.
    pub fn new(eom: &EquationsOfMotion) -> Result<Self, InterpretError> {
        if eom.coordinates.len() != N {
            return Err(InterpretError::Dimension {
                model: eom.name.clone(),
                expected: N,
                got: eom.coordinates.len(),
            });
        }
        let fused = Kernel::fused(eom)?;
        let forces = Kernel::forces(eom)?;
        let dissipation = Kernel::dissipation(eom)?;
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
            coordinates: names(&eom.coordinate_names()),
            parameters: names(&eom.parameter_names()),
            inputs: names(&eom.input_names()),
            outputs: eom
                .outputs
                .iter()
                .map(|(d, _)| d.name.name.clone())
                .collect(),
            params: vec![0.0; eom.parameters.len()],
            fused,
            forces,
            dissipation,
            buffers: RefCell::new(buffers),
        })
    }

    /// The fused kernel it interprets.
    pub fn kernel(&self) -> &Kernel {
        &self.fused
    }

    /// Fills the input vector: parameters, coordinates, velocities, inputs (missing ones zero).
    fn load(&self, b: &mut Buffers, q: &SVector<f64, N>, qd: &SVector<f64, N>, inputs: &[f64]) {
        let values = self
            .params
            .iter()
            .chain(q.iter())
            .chain(qd.iter())
            .copied()
            .chain(inputs.iter().copied().chain(std::iter::repeat(0.0)));
        for (slot, v) in b.inputs.iter_mut().zip(values) {
            *slot = v;
        }
    }
}

impl<const N: usize> Model<N> for InterpretedModel<N> {
    fn name(&self) -> &str {
        &self.name
    }

    fn coordinates(&self) -> &[String] {
        &self.coordinates
    }

    fn parameters(&self) -> &[String] {
        &self.parameters
    }

    fn inputs(&self) -> &[String] {
        &self.inputs
    }

    fn outputs(&self) -> &[String] {
        &self.outputs
    }

    fn set_parameters(&mut self, values: &[f64]) -> Result<(), ModelError> {
        check_parameters(&self.name, &self.parameters, values)?;
        self.params.copy_from_slice(values);
        Ok(())
    }

    fn eval(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        inputs: &[f64],
        out: &mut Evaluation<N>,
    ) {
        let mut guard = self.buffers.borrow_mut();
        let b = &mut *guard;
        self.load(b, q, qd, inputs);
        // Lengths come from the DAG itself, so this cannot fail.
        if self
            .fused
            .eval(&b.inputs, &mut b.scratch, &mut b.out)
            .is_err()
        {
            return;
        }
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
                Slot::Output(_) | Slot::Force(_) | Slot::DissipatedPower => {}
            }
        }
    }

    fn generalized_forces(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        inputs: &[f64],
        out: &mut SVector<f64, N>,
    ) {
        let mut guard = self.buffers.borrow_mut();
        let b = &mut *guard;
        self.load(b, q, qd, inputs);
        let Buffers {
            inputs,
            forces_scratch,
            forces_out,
            ..
        } = b;
        if self
            .forces
            .dag
            .eval(inputs, forces_scratch, forces_out)
            .is_err()
        {
            return;
        }
        for (slot, v) in self.forces.slots.iter().zip(forces_out.iter()) {
            if let Slot::Force(i) = *slot {
                out[i] = *v;
            }
        }
    }

    fn dissipated_power(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> f64 {
        let mut guard = self.buffers.borrow_mut();
        let b = &mut *guard;
        self.load(b, q, qd, &[]);
        // Its inputs (parameters, coordinates, velocities) lead the fused kernel's.
        let n = self.dissipation.inputs.len().min(b.inputs.len());
        let mut power = [0.0];
        match self
            .dissipation
            .dag
            .eval(&b.inputs[..n], &mut b.power_scratch, &mut power)
        {
            Ok(()) => power[0],
            Err(_) => f64::NAN,
        }
    }

    fn state_error(&self, q: &SVector<f64, N>) -> Option<String> {
        let el = self.fused.elements.as_ref()?;
        let mut guard = self.buffers.borrow_mut();
        let b = &mut *guard;
        self.load(b, q, &SVector::zeros(), &[]);
        let Buffers {
            inputs,
            scratch,
            nodes,
            ..
        } = b;
        let (_, inside) = self.fused.element(inputs, scratch).ok()?;
        if inside || el.nodes.eval(inputs, scratch, nodes).is_err() {
            return None;
        }
        let name = self
            .coordinates
            .get(el.coordinate)
            .map_or("?", |s| s.as_str());
        let value = q.get(el.coordinate).copied().unwrap_or(f64::NAN);
        Some(outside_mesh(name, value, nodes))
    }

    fn eval_outputs(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>, out: &mut [f64]) {
        let mut guard = self.buffers.borrow_mut();
        let b = &mut *guard;
        self.load(b, q, qd, &[]);
        if self
            .fused
            .eval(&b.inputs, &mut b.scratch, &mut b.out)
            .is_err()
        {
            return;
        }
        for (slot, v) in self.fused.slots.iter().zip(&b.out) {
            if let Slot::Output(k) = *slot {
                if let Some(o) = out.get_mut(k) {
                    *o = *v;
                }
            }
        }
    }
}
