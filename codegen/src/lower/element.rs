//! Element kernels: the DAGs of one generic mesh element (and of the particle on the element
//! that holds it) over the element's own inputs, and of the terms outside the elements over
//! the model's state. Their number and size do not depend on the number of elements: the
//! assembly loop over the mesh is ordinary code around them.

use crate::algebra::poly::Expr;
use crate::algebra::rational::Rational;
use crate::lang::sema::{ElementShapes, ShapeSource};
use crate::lower::cse;
use crate::lower::dag::{CseError, InputClass};
use crate::lower::element_change::ChangeKernels;
use crate::lower::element_inputs::{accelerations, element_inputs};
use crate::lower::kernel::{block_expr, derivative_slots, piece_expr, Block, Kernel, Slot};
use crate::mechanics::jacobian::JacobianBlock;
use crate::mechanics::{ElementEquations, EquationsOfMotion, PieceEquations, PointEquations};

/// The kernels of one set of element terms: fused (M, K, r, T, V), M and r, M alone.
#[derive(Clone, Debug)]
pub struct ElementKernelSet {
    /// M, K, r, T and V of the element, over `p`, `x_e`, `h_e` and its coordinates.
    pub fused: Kernel,
    /// M and r.
    pub mass_rhs: Kernel,
    /// M alone, over the parameters, `x_e`, `h_e` and the element's coordinates.
    pub mass: Kernel,
    /// The exact derivatives `dr/dq`, `dr/dq'` and `(dM/dq) q''` of the element's terms over
    /// its coordinates (the entries that are not zero), over the element's inputs and its
    /// accelerations `<c>_ddot`.
    pub jacobians: Kernel,
}

/// The kernels of a mesh model: the element, the particle on its element and the rest.
#[derive(Clone, Debug)]
pub struct MeshKernels {
    /// The element equations these kernels were lowered from (the mesh's sizes, its
    /// degree-of-freedom rule and the particle's coordinate), so that a printer needs nothing
    /// else of the equations' form.
    pub equations: ElementEquations,
    /// The beam element's terms.
    pub element: ElementKernelSet,
    /// The particle's terms on the element that holds it.
    pub particle: Option<ElementKernelSet>,
    /// The terms outside the elements over the model's state (only the slots that are not
    /// zero): fused with the named outputs, M and r, M alone; and the generalized forces, every
    /// entry, as the emitted `generalized_forces` writes its whole output.
    pub rest: [Kernel; 4],
    /// The exact derivatives of the terms outside the elements (the entries that are not
    /// zero), over the model's state, inputs and accelerations.
    pub rest_jacobians: Kernel,
    /// The positions of the `shape` items by element, when every shape has an element form.
    pub(crate) shapes: Option<ShapeKernels>,
    /// What changes in a beam element from one state to the next.
    pub change: ChangeKernels,
    /// The mesh's lower end and span (`ELEMENTS` times the element length) over the
    /// parameters: one DAG every printer's `mesh_nodes` and `element_length` read.
    pub geometry: Kernel,
}

/// The positions of the `shape` items of a mesh model: one element's samples, the particle's
/// points on its element and the points outside the mesh, assembled as the terms are.
#[derive(Clone, Debug)]
pub(crate) struct ShapeKernels {
    /// Where the positions come from, and how many samples each element has.
    pub layout: ElementShapes,
    /// The samples of every curve on one element ([`Slot::Shape`] `2 i` and `2 i + 1` for
    /// `x` and `y` of sample `i`), over the parameters, `x_e`, `h_e` and its coordinates.
    pub element: Kernel,
    /// The particle's points on its element, over the same and `s_e`.
    pub particle: Option<Kernel>,
    /// The points outside the mesh, over the parameters and the model's coordinates.
    pub rest: Kernel,
}

impl MeshKernels {
    /// The kernels of the element equations `el` of the mesh model `eom`.
    pub fn new(eom: &EquationsOfMotion, el: &ElementEquations) -> Result<MeshKernels, CseError> {
        let element =
            ElementKernelSet::new(eom, el, (&el.beam, &[]), (&el.element_jacobian(), &[]))?;
        // M, K, r, T and V, and their derivatives, over the values at the particle when they
        // derive; the ordinary ones otherwise.
        let particle = match (&el.particle, el.particle_kernel_jacobian()) {
            (Some((_, ordinary)), Some((jacobian, read))) => {
                let point = el.particle_point.as_ref();
                let terms = point.map_or(ordinary, |p| &p.terms);
                let definitions = point.map(PointEquations::definitions).unwrap_or_default();
                Some(ElementKernelSet::new(
                    eom,
                    el,
                    (terms, &definitions),
                    (&jacobian, &read),
                )?)
            }
            _ => None,
        };
        let (n, nu) = (eom.coordinates.len(), eom.inputs.len());
        let state = Kernel::state_inputs(eom);
        let configuration: Vec<(String, InputClass)> = state
            .iter()
            .filter(|(_, c)| matches!(c, InputClass::Parameter | InputClass::Coordinate))
            .cloned()
            .collect();
        let outputs = |k: usize| eom.outputs[k].1.clone();
        // The terms outside the elements involve `rest_coordinates` only: their slots are
        // those coordinates' rows and columns (the others are zero), numbered as the model's.
        let at = &el.rest_coordinates;
        let upper_at =
            |slot: fn(usize, usize) -> Slot| upper(at.len(), slot).map(|s| rest_to_model(at, s));
        let fused: Vec<Slot> = upper_at(Slot::Mass)
            .chain(upper_at(Slot::Stiffness))
            .chain(at.iter().map(|&i| Slot::Rhs(i)))
            .chain([Slot::Kinetic, Slot::Potential, Slot::DissipatedPower])
            .chain((0..eom.outputs.len()).map(Slot::Output))
            .collect();
        let mass_rhs: Vec<Slot> = upper_at(Slot::Mass)
            .chain(at.iter().map(|&i| Slot::Rhs(i)))
            .collect();
        let mass: Vec<Slot> = upper_at(Slot::Mass).collect();
        let forces: Vec<Slot> = (0..n).map(Slot::Force).collect();
        let rest = &el.rest;
        let mut local = vec![0; n];
        for (k, &i) in at.iter().enumerate() {
            local[i] = k;
        }
        let to_rest = |s: Slot| match s {
            Slot::Mass(i, j) => Slot::Mass(local[i], local[j]),
            Slot::Stiffness(i, j) => Slot::Stiffness(local[i], local[j]),
            Slot::Rhs(i) => Slot::Rhs(local[i]),
            Slot::Derivative(Block::RhsInput, i, k) => {
                Slot::Derivative(Block::RhsInput, local[i], k)
            }
            Slot::Derivative(b, i, j) => Slot::Derivative(b, local[i], local[j]),
            s => s,
        };
        let value = |s: Slot| match s {
            Slot::Output(k) => outputs(k),
            Slot::Force(i) => eom.forces[i].clone(),
            // The dissipation is not split by element: all of it is outside the elements.
            Slot::DissipatedPower => eom.dissipated_power.clone(),
            s => piece_expr(rest, to_rest(s)),
        };
        let mut with_accelerations = state.clone();
        with_accelerations.extend(accelerations(&eom.coordinate_names()));
        let rest_jacobian = el.rest_jacobian(eom);
        let slots = derivative_slots(at.len(), nu)
            .into_iter()
            .map(|s| rest_to_model(at, s))
            .collect();
        let rest_jacobians = nonzero(with_accelerations, &[], slots, &|s| {
            block_expr(&rest_jacobian, to_rest(s))
        })?;
        let shapes = match &el.shapes {
            Some(layout) => Some(ShapeKernels::new(eom, el, layout)?),
            None => None,
        };
        let span = el.step.scale(&Rational::integer(el.elements as i64));
        let geometry = Kernel {
            dag: cse::optimise(&state, &[el.lower.clone(), span])?,
            inputs: state.clone(),
            slots: Vec::new(),
            elements: None,
        };
        Ok(MeshKernels {
            equations: el.clone(),
            change: ChangeKernels::new(eom, el, &el.beam)?,
            geometry,
            shapes,
            element,
            particle,
            rest_jacobians,
            rest: [
                nonzero(state.clone(), &[], fused, &value)?,
                nonzero(state.clone(), &[], mass_rhs, &value)?,
                nonzero(configuration, &[], mass, &value)?,
                // Every entry of Q, zeros too: `generalized_forces` writes its whole output.
                Kernel {
                    dag: cse::optimise(&state, &eom.forces)?,
                    inputs: state,
                    slots: forces,
                    elements: None,
                },
            ],
        })
    }
}

impl ElementKernelSet {
    fn new(
        eom: &EquationsOfMotion,
        el: &ElementEquations,
        (terms, definitions): (&PieceEquations, &[(String, Expr)]),
        (jacobian, jacobian_definitions): (&JacobianBlock, &[(String, Expr)]),
    ) -> Result<ElementKernelSet, CseError> {
        let ne = el.coordinates.len();
        let inputs = element_inputs(eom, el);
        let configuration: Vec<(String, InputClass)> = inputs
            .iter()
            .filter(|(_, c)| *c != InputClass::Velocity)
            .cloned()
            .collect();
        let fused = upper(ne, Slot::Mass)
            .chain(upper(ne, Slot::Stiffness))
            .chain((0..ne).map(Slot::Rhs))
            .chain([Slot::Kinetic, Slot::Potential])
            .collect();
        let mass_rhs = upper(ne, Slot::Mass)
            .chain((0..ne).map(Slot::Rhs))
            .collect();
        let mass = upper(ne, Slot::Mass).collect();
        let build = |inputs: Vec<(String, InputClass)>, slots: Vec<Slot>| {
            let exprs: Vec<Expr> = slots.iter().map(|s| piece_expr(terms, *s)).collect();
            let dag = cse::optimise_defined(&inputs, definitions, &exprs)?;
            Ok::<Kernel, CseError>(Kernel {
                inputs,
                slots,
                dag,
                elements: None,
            })
        };
        let mut with_accelerations = inputs.clone();
        with_accelerations.extend(accelerations(&el.coordinates));
        let jacobians = nonzero(
            with_accelerations,
            jacobian_definitions,
            derivative_slots(ne, 0),
            &|s| block_expr(jacobian, s),
        )?;
        Ok(ElementKernelSet {
            fused: build(inputs.clone(), fused)?,
            mass_rhs: build(inputs, mass_rhs)?,
            mass: build(configuration, mass)?,
            jacobians,
        })
    }
}

impl ShapeKernels {
    fn new(
        eom: &EquationsOfMotion,
        el: &ElementEquations,
        layout: &ElementShapes,
    ) -> Result<ShapeKernels, CseError> {
        let local: Vec<(String, InputClass)> = element_inputs(eom, el)
            .into_iter()
            .filter(|(_, c)| *c != InputClass::Velocity)
            .collect();
        let global: Vec<(String, InputClass)> = Kernel::state_inputs(eom)
            .into_iter()
            .filter(|(_, c)| matches!(c, InputClass::Parameter | InputClass::Coordinate))
            .collect();
        let build = |inputs: &[(String, InputClass)], points: &[[Expr; 2]]| {
            let exprs: Vec<Expr> = points.iter().flatten().cloned().collect();
            Ok::<Kernel, CseError>(Kernel {
                dag: cse::optimise(inputs, &exprs)?,
                inputs: inputs.to_vec(),
                slots: (0..exprs.len()).map(Slot::Shape).collect(),
                elements: None,
            })
        };
        let mut rest = build(&global, &layout.rest)?;
        // The points outside the mesh are written where the model's vector has them.
        let [_, _, at] = ShapeKernels::offsets(layout, el.elements);
        rest.slots = at
            .iter()
            .flat_map(|&o| [Slot::Shape(o), Slot::Shape(o + 1)])
            .collect();
        Ok(ShapeKernels {
            layout: layout.clone(),
            element: build(&local, &layout.element)?,
            particle: match layout.particle.is_empty() {
                true => None,
                false => Some(build(&local, &layout.particle)?),
            },
            rest,
        })
    }

    /// Where each curve, each particle point and each point outside the mesh starts in the
    /// model's vector of positions (`x` at the offset, `y` after it), on `elements` elements.
    pub(crate) fn offsets(layout: &ElementShapes, elements: usize) -> [Vec<usize>; 3] {
        let mut out = [Vec::new(), Vec::new(), Vec::new()];
        let mut offset = 0;
        for source in &layout.sources {
            let (which, points) = match source {
                ShapeSource::Curve => (0, 1 + elements * layout.segments),
                ShapeSource::Particle => (1, 1),
                ShapeSource::Rest => (2, 1),
            };
            out[which].push(offset);
            offset += 2 * points;
        }
        out
    }
}

/// The kernel of the slots of `slots` whose expression is not zero; the expressions may read
/// `definitions` (the values at a particle).
fn nonzero(
    inputs: Vec<(String, InputClass)>,
    definitions: &[(String, Expr)],
    slots: Vec<Slot>,
    value: &dyn Fn(Slot) -> Expr,
) -> Result<Kernel, CseError> {
    let (slots, exprs): (Vec<Slot>, Vec<Expr>) = slots
        .into_iter()
        .map(|s| (s, value(s)))
        .filter(|(_, e)| !e.is_zero())
        .unzip();
    let dag = cse::optimise_defined(&inputs, definitions, &exprs)?;
    Ok(Kernel {
        inputs,
        slots,
        dag,
        elements: None,
    })
}

/// A slot over the coordinates `at` (row `i` is coordinate `at[i]`) as the model numbers it.
fn rest_to_model(at: &[usize], slot: Slot) -> Slot {
    match slot {
        Slot::Mass(i, j) => Slot::Mass(at[i], at[j]),
        Slot::Stiffness(i, j) => Slot::Stiffness(at[i], at[j]),
        Slot::Rhs(i) => Slot::Rhs(at[i]),
        Slot::Derivative(Block::RhsInput, i, k) => Slot::Derivative(Block::RhsInput, at[i], k),
        Slot::Derivative(b, i, j) => Slot::Derivative(b, at[i], at[j]),
        s => s,
    }
}

/// The slots of the upper triangle of an `n x n` matrix, row by row.
fn upper(n: usize, slot: fn(usize, usize) -> Slot) -> impl Iterator<Item = Slot> {
    (0..n).flat_map(move |i| (i..n).map(move |j| slot(i, j)))
}
