//! The interpreter on a mesh: the element kernels ([`flexlink_codegen::ir::MeshKernels`]) run by
//! the DAG interpreter and assembled over the elements at run time, as the emitted code does.
//!
//! Lowering the element kernels costs the same whatever the number of elements, where the
//! model's own programs (every entry of M, r and their Jacobians over all coordinates) grow
//! with it: at 64 elements they took most of a simulation's start-up. One evaluation costs one
//! element program per element, the particle's on the element holding it, and the terms
//! outside the elements.

use std::cell::RefCell;

use flexlink_codegen::{
    ir::Block, ir::CseError, ir::ElementKernelSet, ir::Kernel as Program, ir::MeshKernels,
    ir::Slot, AlgebraError, EquationsOfMotion, Expr,
};

use crate::assembly::HermiteMesh;

use crate::model::{
    zero_matrix, Allocator, DefaultAllocator, Dim, EvalError, Evaluation, Jacobians, Vector,
};

/// The local field coordinates of a cubic Hermite element.
const LOCAL: usize = 4;

/// The programs of one set of element terms the interpreter runs.
#[derive(Clone, Debug)]
struct ElementPrograms {
    /// M, K, r, T and V over the element's inputs.
    fused: Program,
    /// M and r alone, what a time step needs besides the constant K.
    mass_rhs: Program,
    /// The exact derivatives over the element's inputs and accelerations.
    jacobians: Program,
}

/// Buffers of one evaluation, allocated once.
#[derive(Clone, Debug, Default)]
struct Buffers {
    inputs: Vec<f64>,
    scratch: Vec<f64>,
    out: Vec<f64>,
}

/// Where the selecting coordinate (a particle) is on the mesh.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct Holder {
    /// The element holding it (the lower one at a shared node, the end ones outside).
    pub(crate) element: usize,
    /// Whether it lies on the mesh.
    pub(crate) inside: bool,
    /// Its index among the model's coordinates and its value.
    pub(crate) coordinate: (usize, f64),
    /// The first and the last node.
    pub(crate) ends: (f64, f64),
}

/// The element programs of a mesh model, the mesh and where element coordinates go.
#[derive(Clone, Debug)]
pub(crate) struct MeshAssembly {
    element: ElementPrograms,
    /// The particle's programs and the element index of the coordinate that selects them.
    particle: Option<(usize, ElementPrograms)>,
    /// M and r of the terms outside the elements, over the model's state.
    rest_mass_rhs: Program,
    /// The exact derivatives of the terms outside the elements, over the model's state, inputs
    /// and accelerations (only the entries that are not zero).
    rest_jacobians: Program,
    /// Where element coordinates go, with the nodes of the current parameters.
    layout: HermiteMesh,
    /// The first node and the element length as expressions of the parameters.
    lower: Expr,
    step: Expr,
    /// Why the nodes could not be evaluated at the current parameters, if so.
    nodes_error: Option<AlgebraError>,
    parameter_names: Vec<String>,
    buffers: RefCell<Buffers>,
}

impl MeshAssembly {
    /// The element programs of a model with element equations and the program of its terms
    /// outside the elements (M, K, r, T, V and the named outputs over the model's state);
    /// `None` for a model without them. The nodes wait for [`MeshAssembly::set_parameters`].
    pub(crate) fn new(
        eom: &EquationsOfMotion,
    ) -> Result<Option<(MeshAssembly, Program)>, CseError> {
        let (Some(el), Some(kernels)) = (&eom.elements, MeshKernels::new(eom)?) else {
            return Ok(None);
        };
        let MeshKernels {
            element,
            particle,
            rest,
            rest_jacobians,
            ..
        } = kernels;
        let [rest_fused, rest_mass_rhs, ..] = rest;
        let programs = |set: ElementKernelSet| ElementPrograms {
            fused: set.fused,
            mass_rhs: set.mass_rhs,
            jacobians: set.jacobians,
        };
        let particle = match (particle, &el.particle) {
            (Some(set), Some((coordinate, _))) => Some((*coordinate, programs(set))),
            _ => None,
        };
        let element = programs(element);
        let all = std::iter::once(&element).chain(particle.as_ref().map(|(_, p)| p));
        let (mut inputs, mut scratch, mut out) = (0, 0, 0);
        let rest_programs = [&rest_mass_rhs, &rest_jacobians];
        for p in all
            .flat_map(|s| [&s.fused, &s.mass_rhs, &s.jacobians])
            .chain(rest_programs)
        {
            inputs = inputs.max(p.inputs.len());
            scratch = scratch.max(p.scratch_len());
            out = out.max(p.slots.len());
        }
        let buffers = Buffers {
            inputs: vec![0.0; inputs],
            scratch: vec![0.0; scratch],
            out: vec![0.0; out],
        };
        let layout = HermiteMesh {
            elements: el.elements,
            lower: f64::NAN,
            step: f64::NAN,
            field_start: el.field_start,
            others: el.global.clone(),
            dimension: eom.coordinates.len(),
        };
        Ok(Some((
            MeshAssembly {
                element,
                particle,
                rest_mass_rhs,
                rest_jacobians,
                layout,
                lower: el.lower.clone(),
                step: el.step.clone(),
                nodes_error: None,
                parameter_names: eom
                    .parameter_names()
                    .iter()
                    .map(|n| n.to_string())
                    .collect(),
                buffers: RefCell::new(buffers),
            },
            rest_fused,
        )))
    }

    /// Places the nodes for the parameter values `params` (in the model's order).
    pub(crate) fn set_parameters(&mut self, params: &[f64]) {
        let env = |name: &str| {
            self.parameter_names
                .iter()
                .position(|n| n == name)
                .and_then(|k| params.get(k).copied())
        };
        match (self.lower.eval(&env), self.step.eval(&env)) {
            (Ok(lower), Ok(step)) => {
                (self.layout.lower, self.layout.step) = (lower, step);
                self.nodes_error = None;
            }
            (Err(e), _) | (_, Err(e)) => self.nodes_error = Some(e),
        }
    }

    /// The error of the last [`MeshAssembly::set_parameters`], if the nodes did not evaluate.
    fn check_nodes(&self) -> Result<(), EvalError> {
        match &self.nodes_error {
            Some(e) => Err(e.clone().into()),
            None => Ok(()),
        }
    }

    /// The model index of the coordinate that selects the particle's element.
    pub(crate) fn selecting(&self) -> Option<usize> {
        self.particle
            .as_ref()
            .and_then(|(c, _)| self.layout.dof(0, *c))
    }

    /// The element holding the selecting coordinate at `q` and whether it lies on the mesh;
    /// `None` for a mesh without a particle.
    pub(crate) fn holder(&self, q: &[f64]) -> Result<Option<Holder>, EvalError> {
        self.check_nodes()?;
        let Some((g, x)) = self.selecting().and_then(|g| q.get(g).map(|x| (g, *x))) else {
            return Ok(None);
        };
        let mesh = &self.layout;
        let ends = (mesh.node(0), mesh.node(mesh.elements));
        Ok(Some(Holder {
            element: mesh.locate(x),
            inside: x >= ends.0 && x <= ends.1,
            coordinate: (g, x),
            ends,
        }))
    }

    /// Loads element `e`'s inputs: parameters, `x_e`, `h_e`, `s_e`, its coordinates, their
    /// velocities and (when given) accelerations.
    fn load(&self, inputs: &mut [f64], params: &[f64], e: usize, motion: [Option<&[f64]>; 3]) {
        let mesh = &self.layout;
        let (x_e, h_e) = (mesh.node(e), mesh.step);
        let np = params.len();
        inputs[..np].copy_from_slice(params);
        inputs[np] = x_e;
        inputs[np + 1] = h_e;
        let ne = LOCAL + mesh.others.len();
        let value = |v: &[f64], i: usize| mesh.dof(e, i).and_then(|g| v.get(g)).copied();
        let mut at = np + 3;
        for v in motion.into_iter().flatten() {
            for i in 0..ne {
                inputs[at + i] = value(v, i).unwrap_or(0.0);
            }
            at += ne;
        }
        // The particle's local coordinate, from its position among the element coordinates.
        let s_e = match (&self.particle, motion[0]) {
            (Some((c, _)), Some(q)) => value(q, *c).map_or(0.0, |u| (u - x_e) / h_e),
            _ => 0.0,
        };
        inputs[np + 2] = s_e;
    }

    /// Runs one program of every element (and the particle's on the element holding it) and
    /// hands each output, with its element, to `add`.
    fn each_element(
        &self,
        params: &[f64],
        motion: [Option<&[f64]>; 3],
        program: &dyn Fn(&ElementPrograms) -> &Program,
        add: &mut dyn FnMut(usize, Slot, f64),
    ) -> Result<(), EvalError> {
        let holder = match motion[0] {
            Some(q) => self.holder(q)?.map(|h| h.element),
            None => None,
        };
        let mut guard = self.buffers.borrow_mut();
        let b = &mut *guard;
        for e in 0..self.layout.elements {
            self.load(&mut b.inputs, params, e, motion);
            let particle = self.particle.as_ref().filter(|_| holder == Some(e));
            for set in std::iter::once(&self.element).chain(particle.map(|(_, p)| p)) {
                let p = program(set);
                let n = p.slots.len();
                p.dag
                    .eval(&b.inputs[..p.inputs.len()], &mut b.scratch, &mut b.out[..n])?;
                for (slot, v) in p.slots.iter().zip(&b.out[..n]) {
                    add(e, *slot, *v);
                }
            }
        }
        Ok(())
    }

    /// Runs a program of the terms outside the elements on the model's values `values` and
    /// hands each output to `add`.
    fn each_rest<'a>(
        &self,
        p: &Program,
        values: impl Iterator<Item = &'a f64>,
        add: &mut dyn FnMut(Slot, f64),
    ) -> Result<(), EvalError> {
        let mut guard = self.buffers.borrow_mut();
        let b = &mut *guard;
        for (slot, v) in b.inputs.iter_mut().zip(values) {
            *slot = *v;
        }
        let m = p.slots.len();
        p.dag
            .eval(&b.inputs[..p.inputs.len()], &mut b.scratch, &mut b.out[..m])?;
        for (slot, v) in p.slots.iter().zip(&b.out[..m]) {
            add(*slot, *v);
        }
        Ok(())
    }

    /// Adds every element's M, K, r, T and V (and the particle's on its element) to `out`,
    /// which holds the terms outside the elements.
    pub(crate) fn add_terms<D: Dim>(
        &self,
        params: &[f64],
        q: &Vector<D>,
        qd: &Vector<D>,
        out: &mut Evaluation<D>,
    ) -> Result<(), EvalError>
    where
        DefaultAllocator: Allocator<D> + Allocator<D, D>,
    {
        let motion = [Some(q.as_slice()), Some(qd.as_slice()), None];
        self.each_element(params, motion, &|set| &set.fused, &mut |e, slot, v| {
            self.scatter(e, slot, v, out)
        })
    }

    /// M and r at one state into `out` (the stiffness and the energies untouched): the terms
    /// outside the elements and every element's, from the programs of M and r alone.
    pub(crate) fn dynamics<D: Dim>(
        &self,
        params: &[f64],
        (q, qd, inputs): (&Vector<D>, &Vector<D>, &[f64]),
        out: &mut Evaluation<D>,
    ) -> Result<(), EvalError>
    where
        DefaultAllocator: Allocator<D> + Allocator<D, D>,
    {
        zero_matrix(&mut out.mass);
        out.rhs.fill(0.0);
        let values = params.iter().chain(q.iter()).chain(qd.iter()).chain(inputs);
        self.each_rest(&self.rest_mass_rhs, values, &mut |slot, v| match slot {
            Slot::Mass(i, j) => {
                out.mass[(i, j)] = v;
                out.mass[(j, i)] = v;
            }
            Slot::Rhs(i) => out.rhs[i] = v,
            _ => {}
        })?;
        let motion = [Some(q.as_slice()), Some(qd.as_slice()), None];
        self.each_element(params, motion, &|set| &set.mass_rhs, &mut |e, slot, v| {
            self.scatter(e, slot, v, out)
        })
    }

    /// Adds one element slot's value to the model's matrices.
    fn scatter<D: Dim>(&self, e: usize, slot: Slot, v: f64, out: &mut Evaluation<D>)
    where
        DefaultAllocator: Allocator<D> + Allocator<D, D>,
    {
        let dof = |i: usize| self.layout.dof(e, i);
        let pair = |i: usize, j: usize| Some((dof(i)?, dof(j)?));
        match slot {
            Slot::Mass(i, j) => {
                if let Some((gi, gj)) = pair(i, j) {
                    out.mass[(gi, gj)] += v;
                    if gi != gj {
                        out.mass[(gj, gi)] += v;
                    }
                }
            }
            Slot::Stiffness(i, j) => {
                if let Some((gi, gj)) = pair(i, j) {
                    out.stiffness[(gi, gj)] += v;
                    if gi != gj {
                        out.stiffness[(gj, gi)] += v;
                    }
                }
            }
            Slot::Rhs(i) => {
                if let Some(gi) = dof(i) {
                    out.rhs[gi] += v;
                }
            }
            Slot::Kinetic => out.kinetic += v,
            Slot::Potential => out.potential += v,
            _ => {}
        }
    }

    /// The exact derivatives assembled from the terms outside the elements and every
    /// element's, into `out` (every entry written).
    pub(crate) fn jacobians<D: Dim>(
        &self,
        params: &[f64],
        (q, qd, inputs, qdd): (&Vector<D>, &Vector<D>, &[f64], &Vector<D>),
        out: &mut Jacobians<D>,
    ) -> Result<(), EvalError>
    where
        DefaultAllocator: Allocator<D> + Allocator<D, D>,
    {
        zero_matrix(&mut out.rhs_position);
        zero_matrix(&mut out.rhs_velocity);
        out.rhs_input.fill(0.0);
        zero_matrix(&mut out.mass_position);
        let n = q.len();
        let values = params
            .iter()
            .chain(q.iter())
            .chain(qd.iter())
            .chain(inputs)
            .chain(qdd.iter());
        self.each_rest(&self.rest_jacobians, values, &mut |slot, v| {
            if let Slot::Derivative(block, i, j) = slot {
                add_derivative(out, block, (i, j), n, v);
            }
        })?;
        let motion = [
            Some(q.as_slice()),
            Some(qd.as_slice()),
            Some(qdd.as_slice()),
        ];
        let dof = |e: usize, i: usize| self.layout.dof(e, i);
        self.each_element(params, motion, &|set| &set.jacobians, &mut |e, slot, v| {
            if let Slot::Derivative(block, i, j) = slot {
                if let (Some(gi), Some(gj)) = (dof(e, i), dof(e, j)) {
                    add_derivative(out, block, (gi, gj), n, v);
                }
            }
        })
    }
}

/// Adds `v` to entry `(i, j)` of one derivative block (`dr/du` is stored column-major, `n`
/// rows).
fn add_derivative<D: Dim>(
    out: &mut Jacobians<D>,
    block: Block,
    (i, j): (usize, usize),
    n: usize,
    v: f64,
) where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    match block {
        Block::RhsPosition => out.rhs_position[(i, j)] += v,
        Block::RhsVelocity => out.rhs_velocity[(i, j)] += v,
        Block::MassPosition => out.mass_position[(i, j)] += v,
        Block::RhsInput => {
            if let Some(x) = out.rhs_input.get_mut(j * n + i) {
                *x += v;
            }
        }
    }
}
