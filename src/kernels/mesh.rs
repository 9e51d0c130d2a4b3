//! The interpreter on a mesh: the element kernels ([`flexlink_codegen::ir::MeshKernels`]) run by
//! the DAG interpreter and assembled over the elements at run time, as the emitted code does.
//!
//! Lowering the element kernels costs the same whatever the number of elements, where the
//! model's own programs (every entry of M, r and their Jacobians over all coordinates) grow
//! with it: at 64 elements they took most of a simulation's start-up. One evaluation costs one
//! element program per element, the particle's on the element holding it, and the terms
//! outside the elements.
//!
//! The same programs compiled to native code at run time ([`MeshAssembly::compile`]) run in
//! place of the interpreter with the same inputs, outputs and assembly: the run-time compiler
//! on a mesh.

use std::cell::RefCell;

use flexlink_codegen::{
    ir::Block, ir::ChangeKernels, ir::CseError, ir::ElementKernelSet, ir::Kernel as Program,
    ir::MeshKernels, ir::Slot, EquationsOfMotion, Expr,
};

use flexlink_jit::{CompiledFunction, Function, JitError, Place, Store, StoreKind};

use crate::assembly::{AssembledMesh, ElementSource, ElementState, LocalTerms, Terms, LOCAL};
use crate::model::EvalError;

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

/// The element programs of one set compiled to native code, in the order of [`Terms`].
#[derive(Clone, Debug)]
struct NativeSet([CompiledFunction; 3]);

/// Every program of a [`MeshAssembly`] compiled to native code: the element's, the
/// particle's and the terms outside the elements.
#[derive(Clone, Debug)]
struct NativePrograms {
    element: NativeSet,
    particle: Option<NativeSet>,
    rest: NativeSet,
    /// The beam element's shared values and its changing part ([`ChangeKernels`]).
    change: [CompiledFunction; 2],
}

/// The index of `what` in a [`NativeSet`].
fn terms_index(what: Terms) -> usize {
    match what {
        Terms::Full => 0,
        Terms::MassRhs => 1,
        Terms::Jacobians => 2,
    }
}

/// The native function of a program: its inputs read from one slice in the program's order,
/// its outputs written to one slice in the order of its slots, as the interpreter does (the
/// terms outside the elements, which the assembly takes slot by slot).
fn native_function(name: String, p: &Program) -> Function<'_> {
    Function {
        name,
        dag: &p.dag,
        inputs: (0..p.dag.input_len()).map(|k| Place::new(0, k)).collect(),
        stores: (0..p.slots.len())
            .map(|k| Store {
                output: k,
                place: Place::new(0, k),
                kind: StoreKind::Set,
            })
            .collect(),
        checks: Vec::new(),
    }
}

/// The input slices of a native element function: the parameters, the element's geometry
/// `[x_e, h_e, s_e]`, then its coordinates, velocities and accelerations, each read where the
/// caller holds it (no input vector is assembled per element).
const ELEMENT_INPUTS: usize = 5;

/// The output slices of a native element function, the fields of [`LocalTerms`]: `mass`,
/// `stiffness`, `rhs`, the energies `[kinetic, potential]`, `rhs_position`, `rhs_velocity`,
/// `mass_position`.
const ELEMENT_OUTPUTS: usize = 7;

/// The native function of an element program (the element's or the particle's), reading its
/// inputs from the slices of [`ELEMENT_INPUTS`] and writing each slot straight into its place
/// in [`LocalTerms`] (both triangles of the symmetric blocks), set (`kind` `Set`, into terms
/// cleared before) or added (`Add`, the particle's onto the element's). An element program
/// over `np` parameters and `ne` element coordinates reads, in order, the parameters, `x_e`,
/// `h_e`, `s_e` and `ne` coordinates, velocities and accelerations (what
/// [`MeshAssembly::load`] writes for the interpreter).
fn element_function(
    name: String,
    p: &Program,
    np: usize,
    ne: usize,
    kind: StoreKind,
) -> Function<'_> {
    let inputs = (0..p.dag.input_len())
        .map(|k| match k {
            k if k < np => Place::new(0, k),
            k if k < np + 3 => Place::new(1, k - np),
            k => Place::new(2 + (k - np - 3) / ne, (k - np - 3) % ne),
        })
        .collect();
    let both = |argument: usize, i: usize, j: usize| {
        let mut v = vec![Place::new(argument, i * ne + j)];
        if i != j {
            v.push(Place::new(argument, j * ne + i));
        }
        v
    };
    let mut stores: Vec<Store> = Vec::new();
    for (output, slot) in p.slots.iter().enumerate() {
        let places = match *slot {
            Slot::Mass(i, j) => both(0, i, j),
            Slot::Stiffness(i, j) => both(1, i, j),
            Slot::Rhs(i) => vec![Place::new(2, i)],
            Slot::Kinetic => vec![Place::new(3, 0)],
            Slot::Potential => vec![Place::new(3, 1)],
            Slot::Derivative(Block::RhsPosition, i, j) => vec![Place::new(4, i * ne + j)],
            Slot::Derivative(Block::RhsVelocity, i, j) => vec![Place::new(5, i * ne + j)],
            Slot::Derivative(Block::MassPosition, i, j) => vec![Place::new(6, i * ne + j)],
            _ => vec![],
        };
        stores.extend(places.into_iter().map(|place| Store {
            output,
            place,
            kind,
        }));
    }
    // A place written twice is a sum, as the interpreter's `+=` makes it.
    let mut places: Vec<(usize, usize)> = stores
        .iter()
        .map(|s| (s.place.argument, s.place.offset))
        .collect();
    places.sort_unstable();
    if places.windows(2).any(|w| w[0] == w[1]) {
        for s in &mut stores {
            s.kind = StoreKind::Add;
        }
    }
    Function {
        name,
        dag: &p.dag,
        inputs,
        stores,
        checks: Vec::new(),
    }
}

/// The native functions of a beam element's changing part: `shared` (the values every element
/// reads alike, over the inputs of [`ELEMENT_INPUTS`], into one slice) and `change` (the
/// element's r into the first output slice and its changing mass entries, in the order of
/// [`ChangeKernels::mass_entries`], into the second), which reads the shared values from a
/// fifth input slice after the element's own inputs.
fn change_functions<'p>(
    model: &str,
    c: &'p ChangeKernels,
    (np, ne): (usize, usize),
) -> [Function<'p>; 2] {
    let own = np + 3 + 2 * ne;
    let place = |k: usize| match k {
        k if k < np => Place::new(0, k),
        k if k < np + 3 => Place::new(1, k - np),
        k if k < own => Place::new(2 + (k - np - 3) / ne, (k - np - 3) % ne),
        k => Place::new(4, k - own),
    };
    let set = |output, place| Store {
        output,
        place,
        kind: StoreKind::Set,
    };
    let shared = Function {
        name: format!("{model}::element_shared"),
        dag: &c.shared.dag,
        inputs: (0..c.shared.dag.input_len()).map(place).collect(),
        stores: (0..c.shared.slots.len())
            .map(|k| set(k, Place::new(0, k)))
            .collect(),
        checks: Vec::new(),
    };
    let stores = c
        .change
        .slots
        .iter()
        .enumerate()
        .filter_map(|(output, slot)| match *slot {
            Slot::Rhs(i) => Some(set(output, Place::new(0, i))),
            Slot::Mass(i, j) => {
                let m = c.mass_entries.iter().position(|&e| e == (i, j))?;
                Some(set(output, Place::new(1, m)))
            }
            _ => None,
        })
        .collect();
    let change = Function {
        name: format!("{model}::rhs_and_changing_mass_element"),
        dag: &c.change.dag,
        inputs: (0..c.change.dag.input_len()).map(place).collect(),
        stores,
        checks: Vec::new(),
    };
    [shared, change]
}

/// Buffers of one evaluation, allocated once.
#[derive(Clone, Debug, Default)]
struct Buffers {
    inputs: Vec<f64>,
    scratch: Vec<f64>,
    out: Vec<f64>,
}

/// The element programs of a mesh model and the programs of its terms outside the elements,
/// run by the interpreter: an [`ElementSource`] that [`AssembledMesh`] assembles.
#[derive(Clone, Debug)]
pub(crate) struct MeshAssembly {
    element: ElementPrograms,
    /// The particle's programs and the element index of the coordinate that selects them.
    particle: Option<(usize, ElementPrograms)>,
    /// M, K, r, T, V and the outputs of the terms outside the elements, over the model's
    /// state.
    rest_fused: Program,
    /// M and r of the terms outside the elements, over the model's state.
    rest_mass_rhs: Program,
    /// The exact derivatives of the terms outside the elements, over the model's state, inputs
    /// and accelerations (only the entries that are not zero).
    rest_jacobians: Program,
    /// The number of element coordinates.
    local: usize,
    /// The number of elements.
    elements: usize,
    /// The first node and the element length as expressions of the parameters.
    lower: Expr,
    step: Expr,
    parameter_names: Vec<String>,
    params: Vec<f64>,
    buffers: RefCell<Buffers>,
    /// The beam element's changing part and the values all elements share, which the
    /// assembly reads to keep the factors of the fixed part of M (run natively only).
    change: ChangeKernels,
    /// The same programs compiled to native code, once [`MeshAssembly::compile`] succeeded.
    native: Option<NativePrograms>,
}

impl MeshAssembly {
    /// The assembly of the element programs of a model with element equations, and the
    /// program of its terms outside the elements (M, K, r, T, V and the named outputs over the
    /// model's state); `None` for a model without them. Parameters start at zero.
    pub(crate) fn new(
        eom: &EquationsOfMotion,
    ) -> Result<Option<(AssembledMesh<MeshAssembly>, Program)>, CseError> {
        let Some(el) = eom.elements() else {
            return Ok(None);
        };
        let kernels = MeshKernels::new(eom, el)?;
        let MeshKernels {
            element,
            particle,
            rest,
            rest_jacobians,
            change,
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
        let rest_programs = [&rest_fused, &rest_mass_rhs, &rest_jacobians];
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
        let source = MeshAssembly {
            element,
            particle,
            rest_fused: rest_fused.clone(),
            rest_mass_rhs,
            rest_jacobians,
            local: LOCAL + el.global.len(),
            elements: el.elements,
            lower: el.lower.clone(),
            step: el.step.clone(),
            parameter_names: eom
                .parameter_names()
                .iter()
                .map(|n| n.to_string())
                .collect(),
            params: vec![0.0; eom.parameters.len()],
            buffers: RefCell::new(buffers),
            change,
            native: None,
        };
        let mesh = AssembledMesh::new(
            source,
            el.elements,
            el.field_start,
            el.global.clone(),
            eom.coordinates.len(),
            eom.input_names().len(),
        );
        Ok(Some((mesh, rest_fused)))
    }

    /// Compiles every program (the element's, the particle's, the terms outside the elements)
    /// to native code; from then on they run natively. On an error nothing changes and the
    /// interpreter goes on running them; the error names the function.
    pub(crate) fn compile(&mut self, model: &str) -> Result<(), JitError> {
        fn set<'p>(
            name: &str,
            s: &'p ElementPrograms,
            (np, ne): (usize, usize),
            kind: StoreKind,
        ) -> [Function<'p>; 3] {
            let f = |part: &str, p| element_function(format!("{name}_{part}"), p, np, ne, kind);
            [
                f("fused", &s.fused),
                f("mass_rhs", &s.mass_rhs),
                f("jacobians", &s.jacobians),
            ]
        }
        let sizes = (self.params.len(), self.local);
        let mut functions: Vec<Function<'_>> = set(
            &format!("{model}::element"),
            &self.element,
            sizes,
            StoreKind::Set,
        )
        .into();
        if let Some((_, p)) = &self.particle {
            functions.extend(set(&format!("{model}::particle"), p, sizes, StoreKind::Add));
        }
        functions.push(native_function(
            format!("{model}::rest_fused"),
            &self.rest_fused,
        ));
        functions.push(native_function(
            format!("{model}::rest_mass_rhs"),
            &self.rest_mass_rhs,
        ));
        functions.push(native_function(
            format!("{model}::rest_jacobians"),
            &self.rest_jacobians,
        ));
        functions.extend(change_functions(model, &self.change, sizes));
        let mut compiled = flexlink_jit::compile(&functions)?
            .into_functions()
            .into_iter();
        // The backend returns one function per function asked for, in order.
        let mut take = || -> Result<NativeSet, JitError> {
            let mut next = || {
                compiled.next().ok_or_else(|| JitError::Malformed {
                    function: model.to_string(),
                    reason: "fewer compiled functions than asked for".into(),
                })
            };
            Ok(NativeSet([next()?, next()?, next()?]))
        };
        let element = take()?;
        let particle = match self.particle {
            Some(_) => Some(take()?),
            None => None,
        };
        let rest = take()?;
        let mut next = || {
            compiled.next().ok_or_else(|| JitError::Malformed {
                function: model.to_string(),
                reason: "fewer compiled functions than asked for".into(),
            })
        };
        let change = [next()?, next()?];
        self.native = Some(NativePrograms {
            element,
            particle,
            rest,
            change,
        });
        Ok(())
    }

    /// Whether the programs run natively.
    pub(crate) fn is_native(&self) -> bool {
        self.native.is_some()
    }

    /// Runs a native element function ([`element_function`]) at `at`, straight from the
    /// caller's slices into `out`.
    fn run_element(
        &self,
        f: &CompiledFunction,
        at: &ElementState<'_>,
        out: &mut LocalTerms,
    ) -> Result<(), EvalError> {
        let s_e = match &self.particle {
            Some((c, _)) => (at.q[*c] - at.x_e) / at.h_e,
            None => 0.0,
        };
        let geometry = [at.x_e, at.h_e, s_e];
        let mut energies = [out.kinetic, out.potential];
        let inputs: [&[f64]; ELEMENT_INPUTS] = [&self.params, &geometry, at.q, at.qd, at.qdd];
        let outputs: [&mut [f64]; ELEMENT_OUTPUTS] = [
            &mut out.mass,
            &mut out.stiffness,
            &mut out.rhs,
            &mut energies,
            &mut out.rhs_position,
            &mut out.rhs_velocity,
            &mut out.mass_position,
        ];
        let mut outputs = outputs;
        f.call(&inputs, &mut outputs).map_err(EvalError::Jit)?;
        [out.kinetic, out.potential] = energies;
        Ok(())
    }

    /// Runs `p` (natively through `native` when it is compiled) on the element inputs loaded
    /// in the buffers and hands each output to `add`.
    fn run(
        &self,
        p: &Program,
        native: Option<&CompiledFunction>,
        add: &mut dyn FnMut(Slot, f64),
    ) -> Result<(), EvalError> {
        let mut guard = self.buffers.borrow_mut();
        let b = &mut *guard;
        let n = p.slots.len();
        match native {
            Some(f) => {
                f.call(&[&b.inputs[..p.inputs.len()]], &mut [&mut b.out[..n]])
                    .map_err(EvalError::Jit)?;
            }
            None => {
                p.dag
                    .eval(&b.inputs[..p.inputs.len()], &mut b.scratch, &mut b.out[..n])?;
            }
        }
        for (slot, v) in p.slots.iter().zip(&b.out[..n]) {
            add(*slot, *v);
        }
        Ok(())
    }

    /// Loads one element's inputs: parameters, `x_e`, `h_e`, `s_e`, its coordinates, their
    /// velocities and (for the derivatives) accelerations.
    fn load(&self, what: Terms, at: &ElementState<'_>) {
        let mut guard = self.buffers.borrow_mut();
        let inputs = &mut guard.inputs;
        let np = self.params.len();
        inputs[..np].copy_from_slice(&self.params);
        inputs[np] = at.x_e;
        inputs[np + 1] = at.h_e;
        // The particle's local coordinate, from its position among the element coordinates.
        inputs[np + 2] = match &self.particle {
            Some((c, _)) => (at.q[*c] - at.x_e) / at.h_e,
            None => 0.0,
        };
        let ne = self.local;
        let mut at_input = np + 3;
        let motion = [
            Some(at.q),
            Some(at.qd),
            (what == Terms::Jacobians).then_some(at.qdd),
        ];
        for v in motion.into_iter().flatten() {
            inputs[at_input..at_input + ne].copy_from_slice(&v[..ne]);
            at_input += ne;
        }
    }

    /// The element program of `what` in `set`.
    fn program(set: &ElementPrograms, what: Terms) -> &Program {
        match what {
            Terms::Full => &set.fused,
            Terms::MassRhs => &set.mass_rhs,
            Terms::Jacobians => &set.jacobians,
        }
    }

    /// Adds one element slot's value to the element's terms.
    fn add_local(out: &mut LocalTerms, ne: usize, slot: Slot, v: f64) {
        let symmetric = |m: &mut [f64], i: usize, j: usize| {
            m[i * ne + j] += v;
            if i != j {
                m[j * ne + i] += v;
            }
        };
        match slot {
            Slot::Mass(i, j) => symmetric(&mut out.mass, i, j),
            Slot::Stiffness(i, j) => symmetric(&mut out.stiffness, i, j),
            Slot::Rhs(i) => out.rhs[i] += v,
            Slot::Kinetic => out.kinetic += v,
            Slot::Potential => out.potential += v,
            Slot::Derivative(Block::RhsPosition, i, j) => out.rhs_position[i * ne + j] += v,
            Slot::Derivative(Block::RhsVelocity, i, j) => out.rhs_velocity[i * ne + j] += v,
            Slot::Derivative(Block::MassPosition, i, j) => out.mass_position[i * ne + j] += v,
            _ => {}
        }
    }
}

impl ElementSource for MeshAssembly {
    fn local_len(&self) -> usize {
        self.local
    }

    fn selecting(&self) -> Option<usize> {
        self.particle.as_ref().map(|(c, _)| *c)
    }

    fn span(&self) -> Result<(f64, f64), EvalError> {
        let env = |name: &str| {
            self.parameter_names
                .iter()
                .position(|n| n == name)
                .and_then(|k| self.params.get(k).copied())
        };
        let lower = self.lower.eval(&env)?;
        let step = self.step.eval(&env)?;
        Ok((lower, step * self.elements as f64))
    }

    fn set_parameters(&mut self, values: &[f64]) {
        self.params.copy_from_slice(values);
    }

    fn element(
        &self,
        what: Terms,
        at: &ElementState<'_>,
        out: &mut LocalTerms,
    ) -> Result<(), EvalError> {
        out.clear(what);
        if let Some(n) = &self.native {
            return self.run_element(&n.element.0[terms_index(what)], at, out);
        }
        self.load(what, at);
        let ne = self.local;
        self.run(Self::program(&self.element, what), None, &mut |slot, v| {
            Self::add_local(out, ne, slot, v)
        })
    }

    fn particle(
        &self,
        what: Terms,
        at: &ElementState<'_>,
        out: &mut LocalTerms,
    ) -> Result<(), EvalError> {
        let Some((_, set)) = &self.particle else {
            return Ok(());
        };
        if let Some(p) = self.native.as_ref().and_then(|n| n.particle.as_ref()) {
            return self.run_element(&p.0[terms_index(what)], at, out);
        }
        // The element's inputs, loaded by [`ElementSource::element`] at the same state.
        let ne = self.local;
        self.run(Self::program(set, what), None, &mut |slot, v| {
            Self::add_local(out, ne, slot, v)
        })
    }

    fn rest(
        &self,
        what: Terms,
        at: crate::assembly::RestState<'_>,
        add: &mut dyn FnMut(Slot, f64),
    ) -> Result<(), EvalError> {
        let p = match what {
            Terms::Full => &self.rest_fused,
            Terms::MassRhs => &self.rest_mass_rhs,
            Terms::Jacobians => &self.rest_jacobians,
        };
        {
            let mut guard = self.buffers.borrow_mut();
            let values = self
                .params
                .iter()
                .chain(at.q)
                .chain(at.qd)
                .chain(at.inputs)
                .chain(at.qdd);
            for (slot, v) in guard.inputs.iter_mut().zip(values) {
                *slot = *v;
            }
        }
        let native = self.native.as_ref().map(|n| &n.rest.0[terms_index(what)]);
        self.run(p, native, add)
    }

    /// Only when the programs run natively: the interpreter, the reference, assembles M whole.
    fn mass_changing(&self) -> Option<&[(usize, usize)]> {
        self.native.as_ref()?;
        Some(&self.change.mass_entries)
    }

    fn shared_len(&self) -> usize {
        self.change.shared.slots.len()
    }

    /// A refused call (slices the assembly sized wrong, a bug) leaves NaN, which the
    /// factorization reports as a mass matrix that is not positive definite.
    fn shared(&self, at: &ElementState<'_>, out: &mut [f64]) {
        let Some(n) = &self.native else {
            out.fill(f64::NAN);
            return;
        };
        let geometry = [at.x_e, at.h_e, 0.0];
        if n.change[0]
            .call(&[&self.params, &geometry, at.q, at.qd], &mut [out])
            .is_err()
        {
            out.fill(f64::NAN);
        }
    }

    fn changing(&self, at: &ElementState<'_>, shared: &[f64], rhs: &mut [f64], mass: &mut [f64]) {
        let Some(n) = &self.native else {
            rhs.fill(f64::NAN);
            return;
        };
        let geometry = [at.x_e, at.h_e, 0.0];
        if n.change[1]
            .call(
                &[&self.params, &geometry, at.q, at.qd, shared],
                &mut [rhs, mass],
            )
            .is_err()
        {
            rhs.fill(f64::NAN);
        }
    }
}
