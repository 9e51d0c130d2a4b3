//! [`CompiledMesh`]: a generated mesh kernel ([`MeshKernel`]) as a runtime model, its element
//! kernels assembled by [`AssembledMesh`] over the kernel's own number of elements or any
//! other (when its terms outside the elements read no field coordinate).

use std::cell::RefCell;

use flexlink_codegen::{ir::Block, ir::Slot};
use flexlink_kernel_api::{ElementJacobians, ElementTerms, MeshKernel};

use super::assembled::AssembledMesh;
use super::source::{ElementSource, ElementState, LocalTerms, RestState, Terms};
use crate::linalg::{ArrowLu, ArrowShape};
use crate::model::{
    Dyn, EvalError, Evaluation, Jacobians, Model, ModelError, ShapeInfo, StateError, Units, Vector,
};

/// The kernel's own state vectors and outputs for its terms outside the elements.
#[derive(Clone, Debug)]
struct RestScratch<const N: usize> {
    q: [f64; N],
    qd: [f64; N],
    qdd: [f64; N],
    eval: Box<flexlink_kernel_api::Evaluation<N>>,
    jacobians: Box<flexlink_kernel_api::Jacobians<N>>,
    rhs_input: Vec<f64>,
}

/// The element kernels of a generated mesh module as an [`ElementSource`].
#[derive(Clone, Debug)]
pub struct KernelElements<K: MeshKernel<N, NE>, const N: usize, const NE: usize> {
    params: K::Params,
    /// The model index of each of the kernel's coordinates, `None` for a field coordinate on
    /// a mesh of another size.
    to_model: [Option<usize>; N],
    scratch: RefCell<RestScratch<N>>,
}

/// Borrows a slice as the fixed array a kernel takes.
fn array<const M: usize>(v: &[f64]) -> Result<&[f64; M], EvalError> {
    v.try_into().map_err(|_| EvalError::InputCount {
        expected: M,
        got: v.len(),
    })
}

impl<K: MeshKernel<N, NE>, const N: usize, const NE: usize> KernelElements<K, N, NE> {
    /// Loads the model state's coordinates into the kernel's order.
    fn load(&self, s: &mut RestScratch<N>, at: &RestState<'_>) {
        for (k, g) in self.to_model.iter().enumerate() {
            let value = |v: &[f64]| g.and_then(|g| v.get(g).copied()).unwrap_or(0.0);
            s.q[k] = value(at.q);
            s.qd[k] = value(at.qd);
            s.qdd[k] = value(at.qdd);
        }
    }
}

impl<K: MeshKernel<N, NE>, const N: usize, const NE: usize> ElementSource
    for KernelElements<K, N, NE>
{
    fn local_len(&self) -> usize {
        NE
    }

    fn selecting(&self) -> Option<usize> {
        K::LAYOUT.selecting
    }

    fn span(&self) -> Result<(f64, f64), EvalError> {
        Ok(K::mesh_span(&self.params))
    }

    fn set_parameters(&mut self, values: &[f64]) {
        if let Some(p) = K::params_from_slice(values) {
            self.params = p;
        }
    }

    fn element(
        &self,
        what: Terms,
        at: &ElementState<'_>,
        out: &mut LocalTerms,
    ) -> Result<(), EvalError> {
        let (qe, qde) = (array::<NE>(at.q)?, array::<NE>(at.qd)?);
        let p = &self.params;
        match what {
            Terms::Full => {
                let mut t = ElementTerms::ZERO;
                K::eval_element(p, at.x_e, at.h_e, qe, qde, &mut t);
                copy_terms(&t, out, true);
            }
            Terms::MassRhs => {
                let mut t = ElementTerms::ZERO;
                K::mass_and_rhs_element(p, at.x_e, at.h_e, qe, qde, &mut t);
                copy_terms(&t, out, false);
            }
            Terms::Jacobians => {
                let mut t = ElementJacobians::ZERO;
                let qdde = array::<NE>(at.qdd)?;
                K::jacobians_element(p, at.x_e, at.h_e, (qe, qde, qdde), &mut t);
                out.rhs_position
                    .copy_from_slice(t.rhs_position.as_flattened());
                out.rhs_velocity
                    .copy_from_slice(t.rhs_velocity.as_flattened());
                out.mass_position
                    .copy_from_slice(t.mass_position.as_flattened());
            }
        }
        Ok(())
    }

    fn particle(
        &self,
        what: Terms,
        at: &ElementState<'_>,
        out: &mut LocalTerms,
    ) -> Result<(), EvalError> {
        let (qe, qde) = (array::<NE>(at.q)?, array::<NE>(at.qd)?);
        let p = &self.params;
        let add = |to: &mut [f64], from: &[f64]| to.iter_mut().zip(from).for_each(|(a, b)| *a += b);
        match what {
            Terms::Full | Terms::MassRhs => {
                let mut t = ElementTerms::ZERO;
                if what == Terms::Full {
                    K::eval_particle(p, at.x_e, at.h_e, qe, qde, &mut t);
                    add(&mut out.stiffness, t.stiffness.as_flattened());
                    out.kinetic += t.kinetic;
                    out.potential += t.potential;
                } else {
                    K::mass_and_rhs_particle(p, at.x_e, at.h_e, qe, qde, &mut t);
                }
                add(&mut out.mass, t.mass.as_flattened());
                add(&mut out.rhs, &t.rhs);
            }
            Terms::Jacobians => {
                let mut t = ElementJacobians::ZERO;
                let qdde = array::<NE>(at.qdd)?;
                K::jacobians_particle(p, at.x_e, at.h_e, (qe, qde, qdde), &mut t);
                add(&mut out.rhs_position, t.rhs_position.as_flattened());
                add(&mut out.rhs_velocity, t.rhs_velocity.as_flattened());
                add(&mut out.mass_position, t.mass_position.as_flattened());
            }
        }
        Ok(())
    }

    fn mass_changing(&self) -> Option<&[(usize, usize)]> {
        Some(K::ELEMENT_MASS_CHANGING)
    }

    fn shared_len(&self) -> usize {
        K::ELEMENT_SHARED
    }

    fn shared(&self, at: &ElementState<'_>, out: &mut [f64]) {
        if let (Ok(qe), Ok(qde)) = (array::<NE>(at.q), array::<NE>(at.qd)) {
            K::element_shared(&self.params, qe, qde, out);
        }
    }

    fn changing(&self, at: &ElementState<'_>, shared: &[f64], rhs: &mut [f64], mass: &mut [f64]) {
        let (Ok(qe), Ok(qde)) = (array::<NE>(at.q), array::<NE>(at.qd)) else {
            return;
        };
        let Ok(rhs) = <&mut [f64; NE]>::try_from(rhs) else {
            return;
        };
        K::rhs_and_changing_mass_element(
            &self.params,
            at.x_e,
            at.h_e,
            (qe, qde),
            shared,
            rhs,
            mass,
        );
    }

    fn rest(
        &self,
        what: Terms,
        at: RestState<'_>,
        add: &mut dyn FnMut(Slot, f64),
    ) -> Result<(), EvalError> {
        let mut guard = self.scratch.borrow_mut();
        let s = &mut *guard;
        self.load(s, &at);
        let p = &self.params;
        let map = &self.to_model;
        // Entries of the kernel's `(i, j)` in the model's indices, the lower triangle of
        // symmetric matrices.
        let symmetric =
            |m: &[[f64; N]; N], slot: fn(usize, usize) -> Slot, add: &mut dyn FnMut(Slot, f64)| {
                for (i, row) in m.iter().enumerate() {
                    for (j, &v) in row.iter().enumerate().take(i + 1) {
                        if let (Some(gi), Some(gj), true) = (map[i], map[j], v != 0.0) {
                            add(slot(gi, gj), v);
                        }
                    }
                }
            };
        let vector = |r: &[f64; N], add: &mut dyn FnMut(Slot, f64)| {
            for (i, &v) in r.iter().enumerate() {
                if let (Some(gi), true) = (map[i], v != 0.0) {
                    add(Slot::Rhs(gi), v);
                }
            }
        };
        match what {
            Terms::Full => {
                K::eval_rest(p, &s.q, &s.qd, at.inputs, &mut s.eval)?;
                symmetric(&s.eval.mass, Slot::Mass, add);
                symmetric(&s.eval.stiffness, Slot::Stiffness, add);
                vector(&s.eval.rhs, add);
                add(Slot::Kinetic, s.eval.kinetic);
                add(Slot::Potential, s.eval.potential);
            }
            Terms::MassRhs => {
                let e = &mut *s.eval;
                K::mass_and_rhs_rest(p, &s.q, &s.qd, at.inputs, &mut e.mass, &mut e.rhs)?;
                symmetric(&e.mass, Slot::Mass, add);
                vector(&e.rhs, add);
            }
            Terms::Jacobians => {
                K::jacobians_rest(
                    p,
                    (&s.q, &s.qd, &s.qdd),
                    at.inputs,
                    &mut s.jacobians,
                    &mut s.rhs_input,
                )?;
                let j = &*s.jacobians;
                for (block, m) in [
                    (Block::RhsPosition, &j.rhs_position),
                    (Block::RhsVelocity, &j.rhs_velocity),
                    (Block::MassPosition, &j.mass_position),
                ] {
                    for (i, row) in m.iter().enumerate() {
                        for (c, &v) in row.iter().enumerate() {
                            if let (Some(gi), Some(gj), true) = (map[i], map[c], v != 0.0) {
                                add(Slot::Derivative(block, gi, gj), v);
                            }
                        }
                    }
                }
                for (k, column) in s.rhs_input.chunks(N).enumerate() {
                    for (i, &v) in column.iter().enumerate() {
                        if let (Some(gi), true) = (map[i], v != 0.0) {
                            add(Slot::Derivative(Block::RhsInput, gi, k), v);
                        }
                    }
                }
            }
        }
        Ok(())
    }
}

/// Copies an element's terms into the runtime's buffer (`full`: K and the energies too).
fn copy_terms<const NE: usize>(t: &ElementTerms<NE>, out: &mut LocalTerms, full: bool) {
    out.mass.copy_from_slice(t.mass.as_flattened());
    out.rhs.copy_from_slice(&t.rhs);
    if full {
        out.stiffness.copy_from_slice(t.stiffness.as_flattened());
        out.kinetic = t.kinetic;
        out.potential = t.potential;
    }
}

/// Why a generated mesh kernel cannot be assembled over the mesh asked for.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum CompiledMeshError {
    /// The mesh has no element.
    #[error("a mesh of model `{model}` needs at least one element")]
    NoElements {
        /// The model.
        model: String,
    },
    /// The terms outside the elements read a field coordinate, which exists only on the mesh
    /// the kernel was generated for.
    #[error(
        "model `{model}` has terms outside the elements that read the field: it runs on its \
         own {elements} elements only"
    )]
    RestReadsField {
        /// The model.
        model: String,
        /// Its number of elements.
        elements: usize,
    },
}

/// A generated mesh kernel as a runtime [`Model`] over `elements` elements (the kernel's own
/// number by [`CompiledMesh::new`]): the product path of compiled meshes, whose M, K and
/// Newton's matrix never leave arrow storage in a time step.
#[derive(Clone, Debug)]
pub struct CompiledMesh<K: MeshKernel<N, NE>, const N: usize, const NE: usize> {
    mesh: AssembledMesh<KernelElements<K, N, NE>>,
    params: K::Params,
    /// Whether the mesh is the kernel's own (every kernel function then applies as is).
    own: bool,
    coordinates: Vec<String>,
    parameters: Vec<String>,
    inputs: Vec<String>,
    outputs: Vec<String>,
    shapes: Vec<ShapeInfo>,
}

impl<K: MeshKernel<N, NE>, const N: usize, const NE: usize> CompiledMesh<K, N, NE> {
    /// The model on the kernel's own mesh with parameters `params`.
    pub fn new(params: K::Params) -> Self {
        Self::build(K::LAYOUT.elements, params)
    }

    /// The model with the kernel's element kernels assembled over `elements` elements (field
    /// first, the other coordinates after it, in the kernel's order).
    pub fn with_elements(elements: usize, params: K::Params) -> Result<Self, CompiledMeshError> {
        let layout = K::LAYOUT;
        let own = elements == layout.elements;
        if elements == 0 {
            return Err(CompiledMeshError::NoElements {
                model: K::NAME.into(),
            });
        }
        if !own && K::REST_READS_FIELD {
            return Err(CompiledMeshError::RestReadsField {
                model: K::NAME.into(),
                elements: layout.elements,
            });
        }
        Ok(Self::build(elements, params))
    }

    /// [`CompiledMesh::with_elements`] once the mesh is known to fit.
    fn build(elements: usize, params: K::Params) -> Self {
        let layout = K::LAYOUT;
        let own = elements == layout.elements;
        let field = 2 * layout.elements;
        let in_field = |k: usize| (layout.field_start..layout.field_start + field).contains(&k);
        let (field_start, dimension) = if own {
            (layout.field_start, N)
        } else {
            (0, 2 * elements + (N - field))
        };
        // Off its own mesh the field comes first and the other coordinates follow in order.
        let mut to_model = [None; N];
        let mut next = 2 * elements;
        let mut coordinates = Vec::with_capacity(dimension);
        let prefix = K::COORDINATES
            .get(layout.field_start)
            .map(|n| n.trim_end_matches(|c: char| c.is_ascii_digit()))
            .unwrap_or("q");
        if !own {
            coordinates.extend((1..=2 * elements).map(|k| format!("{prefix}{k}")));
        }
        for (k, slot) in to_model.iter_mut().enumerate() {
            if own {
                *slot = Some(k);
                coordinates.push(K::COORDINATES[k].to_string());
            } else if !in_field(k) {
                *slot = Some(next);
                next += 1;
                coordinates.push(K::COORDINATES[k].to_string());
            }
        }
        let others = layout.others.iter().filter_map(|&k| to_model[k]).collect();
        let source = KernelElements::<K, N, NE> {
            params: params.clone(),
            to_model,
            scratch: RefCell::new(RestScratch {
                q: [0.0; N],
                qd: [0.0; N],
                qdd: [0.0; N],
                eval: Box::new(flexlink_kernel_api::Evaluation::ZERO),
                jacobians: Box::new(flexlink_kernel_api::Jacobians::ZERO),
                rhs_input: vec![0.0; N * K::INPUTS.len()],
            }),
        };
        let names = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        let shapes = if own {
            K::SHAPES
                .iter()
                .map(|s| ShapeInfo {
                    name: s.name.into(),
                    curve: s.curve,
                    points: s.points,
                    dimension: s.dimension,
                    unit: s.unit.into(),
                })
                .collect()
        } else {
            Vec::new()
        };
        CompiledMesh {
            mesh: AssembledMesh::new(
                source,
                elements,
                field_start,
                others,
                dimension,
                K::INPUTS.len(),
            ),
            params,
            own,
            coordinates,
            parameters: names(K::PARAMETERS),
            inputs: names(K::INPUTS),
            outputs: if own { names(K::OUTPUTS) } else { Vec::new() },
            shapes,
        }
    }

    /// The assembly.
    pub fn mesh(&self) -> &AssembledMesh<KernelElements<K, N, NE>> {
        &self.mesh
    }

    /// A model vector as the kernel's (its own mesh only).
    fn own_array<'a>(&self, v: &'a Vector<Dyn>) -> Option<&'a [f64; N]> {
        self.own.then(|| v.as_slice().try_into().ok()).flatten()
    }

    /// The kernel's own vectors of the coordinates outside the field at a model state
    /// (zeros in the field), for the functions of the whole model off its own mesh.
    fn border_arrays(&self, q: &Vector<Dyn>, qd: &Vector<Dyn>) -> ([f64; N], [f64; N]) {
        let (mut kq, mut kqd) = ([0.0; N], [0.0; N]);
        for (k, g) in self.mesh.source().to_model.iter().enumerate() {
            if let Some(g) = g {
                kq[k] = q[*g];
                kqd[k] = qd[*g];
            }
        }
        (kq, kqd)
    }
}

impl<K: MeshKernel<N, NE>, const N: usize, const NE: usize> Model<Dyn> for CompiledMesh<K, N, NE> {
    fn name(&self) -> &str {
        K::NAME
    }

    fn coordinates(&self) -> &[String] {
        &self.coordinates
    }

    fn mass_structure(&self) -> Option<ArrowShape> {
        Some(self.mesh.shape())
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
        crate::kernels::check_parameters(K::NAME, &self.parameters, values)?;
        self.params = K::params_from_slice(values).ok_or_else(|| ModelError::ParameterCount {
            model: K::NAME.into(),
            expected: K::PARAMETERS.len(),
            got: values.len(),
        })?;
        self.mesh.set_parameters(values);
        Ok(())
    }

    fn eval(
        &self,
        q: &Vector<Dyn>,
        qd: &Vector<Dyn>,
        inputs: &[f64],
        out: &mut Evaluation<Dyn>,
    ) -> Result<(), EvalError> {
        check_inputs(inputs, self.inputs.len())?;
        self.mesh
            .eval_dense(q.as_slice(), qd.as_slice(), inputs, out)
    }

    fn accelerations(
        &self,
        q: &Vector<Dyn>,
        qd: &Vector<Dyn>,
        inputs: &[f64],
        out: &mut Vector<Dyn>,
    ) -> Result<bool, EvalError> {
        check_inputs(inputs, self.inputs.len())?;
        self.mesh
            .accelerations(q.as_slice(), qd.as_slice(), inputs, out.as_mut_slice())?;
        Ok(true)
    }

    fn mesh_residual(
        &self,
        (q, qd, inputs): (&Vector<Dyn>, &Vector<Dyn>, &[f64]),
        x: &Vector<Dyn>,
        out: &mut Vector<Dyn>,
    ) -> Result<bool, EvalError> {
        check_inputs(inputs, self.inputs.len())?;
        self.mesh.residual(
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
        (q, qd, inputs): (&Vector<Dyn>, &Vector<Dyn>, &[f64]),
        x: &Vector<Dyn>,
        out: &mut Vector<Dyn>,
    ) -> Result<bool, EvalError> {
        check_inputs(inputs, self.inputs.len())?;
        self.mesh.residual_scale(
            q.as_slice(),
            qd.as_slice(),
            inputs,
            x.as_slice(),
            out.as_mut_slice(),
        )?;
        Ok(true)
    }

    fn mesh_newton_tolerance(&self, atol: f64, rtol: f64) {
        self.mesh.set_newton_tolerance(atol, rtol);
    }

    fn mesh_newton_matrix(
        &self,
        (q, qd, inputs): (&Vector<Dyn>, &Vector<Dyn>, &[f64]),
        x: &Vector<Dyn>,
        c: (f64, f64),
        out: &mut ArrowLu,
        rhs_input: &mut [f64],
    ) -> Result<bool, EvalError> {
        check_inputs(inputs, self.inputs.len())?;
        self.mesh
            .newton_matrix(q.as_slice(), qd.as_slice(), inputs, x.as_slice(), c, out)?;
        rhs_input.copy_from_slice(&self.mesh.rhs_input());
        Ok(true)
    }

    fn energies(&self, q: &Vector<Dyn>, qd: &Vector<Dyn>) -> Result<Option<(f64, f64)>, EvalError> {
        self.mesh.energies(q.as_slice(), qd.as_slice()).map(Some)
    }

    fn generalized_forces(
        &self,
        q: &Vector<Dyn>,
        qd: &Vector<Dyn>,
        inputs: &[f64],
        out: &mut Vector<Dyn>,
    ) -> Result<(), EvalError> {
        let (kq, kqd) = self.border_arrays(q, qd);
        let mut forces = [0.0; N];
        K::generalized_forces(&self.params, &kq, &kqd, inputs, &mut forces)?;
        out.fill(0.0);
        for (k, g) in self.mesh.source().to_model.iter().enumerate() {
            if let Some(g) = g {
                out[*g] = forces[k];
            }
        }
        Ok(())
    }

    fn dissipated_power(&self, q: &Vector<Dyn>, qd: &Vector<Dyn>) -> Result<f64, EvalError> {
        let (kq, kqd) = self.border_arrays(q, qd);
        Ok(K::dissipated_power(&self.params, &kq, &kqd))
    }

    fn check_state(&self, q: &Vector<Dyn>) -> Result<(), StateError> {
        let name = |g: usize| self.coordinates.get(g).cloned().unwrap_or_default();
        match self.mesh.holder(q.as_slice()) {
            Ok(None) => Ok(()),
            Ok(Some(h)) if h.inside => Ok(()),
            Ok(Some(h)) => Err(StateError::OutsideMesh {
                coordinate: name(h.coordinate.0),
                value: h.coordinate.1,
                lower: h.ends.0,
                upper: h.ends.1,
            }),
            Err(e) => Err(StateError::Undetermined {
                coordinate: name(self.mesh.selecting().unwrap_or(usize::MAX)),
                reason: e.to_string(),
            }),
        }
    }

    fn element(&self, q: &Vector<Dyn>) -> Option<usize> {
        match self.mesh.holder(q.as_slice()) {
            Ok(Some(h)) if h.inside => Some(h.element),
            _ => None,
        }
    }

    fn eval_jacobians(
        &self,
        q: &Vector<Dyn>,
        qd: &Vector<Dyn>,
        inputs: &[f64],
        qdd: &Vector<Dyn>,
        out: &mut Jacobians<Dyn>,
    ) -> Result<bool, EvalError> {
        check_inputs(inputs, self.inputs.len())?;
        self.mesh
            .jacobians_dense(q.as_slice(), qd.as_slice(), inputs, qdd.as_slice(), out)?;
        Ok(true)
    }

    fn units(&self) -> Units {
        let units = |v: &[&str]| v.iter().map(|s| s.to_string()).collect::<Vec<_>>();
        let mut coordinates = Vec::with_capacity(self.coordinates.len());
        let field_unit = K::COORDINATE_UNITS
            .get(K::LAYOUT.field_start)
            .copied()
            .unwrap_or("");
        if !self.own {
            coordinates.resize(
                self.coordinates.len() - (N - 2 * K::LAYOUT.elements),
                field_unit.to_string(),
            );
        }
        for (k, g) in self.mesh.source().to_model.iter().enumerate() {
            if g.is_some() {
                coordinates.push(K::COORDINATE_UNITS[k].to_string());
            }
        }
        Units {
            coordinates,
            inputs: units(K::INPUT_UNITS),
            outputs: if self.own {
                units(K::OUTPUT_UNITS)
            } else {
                Vec::new()
            },
        }
    }

    fn shapes(&self) -> &[ShapeInfo] {
        &self.shapes
    }

    fn eval_shapes(&self, q: &Vector<Dyn>, out: &mut [f64]) -> Result<(), EvalError> {
        match self.own_array(q) {
            Some(q) => Ok(K::shapes(&self.params, q, out)?),
            None => Ok(flexlink_kernel_api::outputs::<0>(out).map(|_| ())?),
        }
    }

    fn eval_outputs(
        &self,
        q: &Vector<Dyn>,
        qd: &Vector<Dyn>,
        out: &mut [f64],
    ) -> Result<(), EvalError> {
        match (self.own_array(q), self.own_array(qd)) {
            (Some(q), Some(qd)) => Ok(K::outputs(&self.params, q, qd, out)?),
            _ => Ok(flexlink_kernel_api::outputs::<0>(out).map(|_| ())?),
        }
    }
}

/// The input slice's length against the model's inputs.
fn check_inputs(inputs: &[f64], expected: usize) -> Result<(), EvalError> {
    if inputs.len() == expected {
        Ok(())
    } else {
        Err(EvalError::InputCount {
            expected,
            got: inputs.len(),
        })
    }
}
