//! The interpreter on a mesh: the element kernels ([`flexlink_codegen::MeshKernels`]) run by
//! the DAG interpreter and assembled over the elements at run time, as the emitted code does.
//!
//! Lowering the element kernels costs the same whatever the number of elements, where the
//! model's own programs (every entry of M, r and their Jacobians over all coordinates) grow
//! with it: at 64 elements they took most of a simulation's start-up. One evaluation costs one
//! element program per element, the particle's on the element holding it, and the terms
//! outside the elements.

use std::cell::RefCell;

use flexlink_codegen::{
    locate, Block, CseError, ElementKernelSet, EquationsOfMotion, Expr, Kernel as Program,
    MeshKernels, Slot,
};

use crate::model::{Allocator, DefaultAllocator, Dim, EvalError, Evaluation, Jacobians, Vector};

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
    nodes: Vec<f64>,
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
    field_start: usize,
    global: Vec<usize>,
    elements: usize,
    lower: Expr,
    step: Expr,
    parameter_names: Vec<String>,
    buffers: RefCell<Buffers>,
}

impl MeshAssembly {
    /// The element programs of a model with element equations and the program of its terms
    /// outside the elements (M, K, r, T, V and the named outputs over the model's state);
    /// `None` for a model without them.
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
            nodes: vec![0.0; el.elements + 1],
        };
        Ok(Some((
            MeshAssembly {
                element,
                particle,
                rest_mass_rhs,
                rest_jacobians,
                field_start: el.field_start,
                global: el.global.clone(),
                elements: el.elements,
                lower: el.lower.clone(),
                step: el.step.clone(),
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

    /// The model coordinate of element `e`'s coordinate `i`; `None` at the clamped node.
    fn dof(&self, e: usize, i: usize) -> Option<usize> {
        if i < LOCAL {
            let node = e + i / 2;
            (node > 0).then(|| self.field_start + 2 * (node - 1) + i % 2)
        } else {
            self.global.get(i - LOCAL).copied()
        }
    }

    /// The model index of the coordinate that selects the particle's element.
    pub(crate) fn selecting(&self) -> Option<usize> {
        self.particle.as_ref().and_then(|(c, _)| self.dof(0, *c))
    }

    /// The mesh nodes at parameters `params` into `nodes`, and the element length.
    fn nodes(&self, params: &[f64], nodes: &mut [f64]) -> Result<f64, EvalError> {
        let env = |name: &str| {
            self.parameter_names
                .iter()
                .position(|n| n == name)
                .and_then(|k| params.get(k).copied())
        };
        let lower = self.lower.eval(&env)?;
        let step = self.step.eval(&env)?;
        for (k, x) in nodes.iter_mut().enumerate() {
            *x = lower + k as f64 * step;
        }
        Ok(step)
    }

    /// The element holding the selecting coordinate at `q` and whether it lies on the mesh;
    /// `None` for a mesh without a particle.
    pub(crate) fn holder(&self, params: &[f64], q: &[f64]) -> Result<Option<Holder>, EvalError> {
        let Some((c, _)) = &self.particle else {
            return Ok(None);
        };
        let Some((g, x)) = self.dof(0, *c).and_then(|g| q.get(g).map(|x| (g, *x))) else {
            return Ok(None);
        };
        let mut guard = self.buffers.borrow_mut();
        let nodes = &mut guard.nodes;
        self.nodes(params, nodes)?;
        let (element, inside) = locate(nodes, &x);
        Ok(Some(Holder {
            element,
            inside,
            coordinate: (g, x),
            ends: (nodes[0], nodes[nodes.len() - 1]),
        }))
    }

    /// Loads element `e`'s inputs: parameters, `x_e`, `h_e`, `s_e`, its coordinates, their
    /// velocities and (when given) accelerations.
    fn load(
        &self,
        inputs: &mut [f64],
        params: &[f64],
        (x_e, h_e): (f64, f64),
        e: usize,
        motion: [Option<&[f64]>; 3],
    ) {
        let np = params.len();
        inputs[..np].copy_from_slice(params);
        inputs[np] = x_e;
        inputs[np + 1] = h_e;
        let ne = LOCAL + self.global.len();
        let value = |v: &[f64], i: usize| self.dof(e, i).and_then(|g| v.get(g)).copied();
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
        self.add_element_terms(params, q, qd, &|set| &set.fused, out)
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
        out.mass.fill(0.0);
        out.rhs.fill(0.0);
        {
            let mut guard = self.buffers.borrow_mut();
            let b = &mut *guard;
            let p = &self.rest_mass_rhs;
            let values = params.iter().chain(q.iter()).chain(qd.iter()).chain(inputs);
            for (slot, v) in b.inputs.iter_mut().zip(values) {
                *slot = *v;
            }
            let m = p.slots.len();
            p.dag
                .eval(&b.inputs[..p.inputs.len()], &mut b.scratch, &mut b.out[..m])?;
            for (slot, v) in p.slots.iter().zip(&b.out[..m]) {
                match *slot {
                    Slot::Mass(i, j) => {
                        out.mass[(i, j)] = *v;
                        out.mass[(j, i)] = *v;
                    }
                    Slot::Rhs(i) => out.rhs[i] = *v,
                    _ => {}
                }
            }
        }
        self.add_element_terms(params, q, qd, &|set| &set.mass_rhs, out)
    }

    /// Adds the values of one program of every element (and the particle's on its element).
    fn add_element_terms<D: Dim>(
        &self,
        params: &[f64],
        q: &Vector<D>,
        qd: &Vector<D>,
        program: &dyn Fn(&ElementPrograms) -> &Program,
        out: &mut Evaluation<D>,
    ) -> Result<(), EvalError>
    where
        DefaultAllocator: Allocator<D> + Allocator<D, D>,
    {
        let holder = self.holder(params, q.as_slice())?.map(|h| h.element);
        let mut guard = self.buffers.borrow_mut();
        let b = &mut *guard;
        let h_e = self.nodes(params, &mut b.nodes)?;
        for e in 0..self.elements {
            let x_e = b.nodes[e];
            let motion = [Some(q.as_slice()), Some(qd.as_slice()), None];
            self.load(&mut b.inputs, params, (x_e, h_e), e, motion);
            let sets = std::iter::once(&self.element).chain(
                self.particle
                    .as_ref()
                    .filter(|_| holder == Some(e))
                    .map(|(_, p)| p),
            );
            for set in sets {
                let p = program(set);
                let n = p.slots.len();
                p.dag
                    .eval(&b.inputs[..p.inputs.len()], &mut b.scratch, &mut b.out[..n])?;
                for (slot, v) in p.slots.iter().zip(&b.out[..n]) {
                    self.scatter(e, *slot, *v, out);
                }
            }
        }
        Ok(())
    }

    /// Adds one element slot's value to the model's matrices.
    fn scatter<D: Dim>(&self, e: usize, slot: Slot, v: f64, out: &mut Evaluation<D>)
    where
        DefaultAllocator: Allocator<D> + Allocator<D, D>,
    {
        let pair = |i: usize, j: usize| Some((self.dof(e, i)?, self.dof(e, j)?));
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
                if let Some(gi) = self.dof(e, i) {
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
        out.rhs_position.fill(0.0);
        out.rhs_velocity.fill(0.0);
        out.rhs_input.fill(0.0);
        out.mass_position.fill(0.0);
        let holder = self.holder(params, q.as_slice())?.map(|h| h.element);
        let mut guard = self.buffers.borrow_mut();
        let b = &mut *guard;
        let n = q.len();
        // The terms outside the elements, over the model's state.
        {
            let p = &self.rest_jacobians;
            let values = params
                .iter()
                .chain(q.iter())
                .chain(qd.iter())
                .chain(inputs)
                .chain(qdd.iter());
            for (slot, v) in b.inputs.iter_mut().zip(values) {
                *slot = *v;
            }
            let m = p.slots.len();
            p.dag
                .eval(&b.inputs[..p.inputs.len()], &mut b.scratch, &mut b.out[..m])?;
            for (slot, v) in p.slots.iter().zip(&b.out[..m]) {
                if let Slot::Derivative(block, i, j) = *slot {
                    add_derivative(out, block, (i, j), n, *v);
                }
            }
        }
        let h_e = self.nodes(params, &mut b.nodes)?;
        for e in 0..self.elements {
            let x_e = b.nodes[e];
            let motion = [
                Some(q.as_slice()),
                Some(qd.as_slice()),
                Some(qdd.as_slice()),
            ];
            self.load(&mut b.inputs, params, (x_e, h_e), e, motion);
            let sets = std::iter::once(&self.element).chain(
                self.particle
                    .as_ref()
                    .filter(|_| holder == Some(e))
                    .map(|(_, p)| p),
            );
            for set in sets {
                let p = &set.jacobians;
                let m = p.slots.len();
                p.dag
                    .eval(&b.inputs[..p.inputs.len()], &mut b.scratch, &mut b.out[..m])?;
                for (slot, v) in p.slots.iter().zip(&b.out[..m]) {
                    if let Slot::Derivative(block, i, j) = *slot {
                        if let (Some(gi), Some(gj)) = (self.dof(e, i), self.dof(e, j)) {
                            add_derivative(out, block, (gi, gj), n, *v);
                        }
                    }
                }
            }
        }
        Ok(())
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
