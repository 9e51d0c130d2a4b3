//! Energies to equations of motion: the Euler-Lagrange derivation, evaluation of the result
//! (in `f64` or exactly), linearisation and element location on a mesh. Uses
//! [`crate::algebra`] and the checked [`crate::lang::sema::Model`] of the language layer.
//!
//! - [`lagrange`]: `M`, `K`, `r` of one Lagrangian with generalized forces.
//! - [`evaluate`]: every expression at one state, one algorithm over any [`evaluate::Scalar`].
//! - [`linearize`]: tangent stiffness and damping about a state.
//! - [`mesh`]: which element holds a coordinate; the one rule every consumer of a mesh follows.
//! - [`Form`]: lumped, or a mesh held whole or as its generic element.
//! - [`element`]: the terms of one generic mesh element and their assembly over the mesh.
//! - [`point`]: the same equations with the values at a particle kept as symbols.
//! - [`solve`]: the exact `L D L^T` solve of `M x = b`.
//! - [`outline`]: the declarations-only equations of a model that does not check.

mod check;
pub(crate) mod element;
pub(crate) mod evaluate;
mod form;
pub mod jacobian;
pub(crate) mod lagrange;
pub(crate) mod linearize;
pub(crate) mod mesh;
pub(crate) mod outline;
pub(crate) mod point;
pub(crate) mod solve;

use crate::algebra::calculus::TimeCoordinate;
use crate::algebra::poly::Expr;
use crate::lang::diagnostic::Diagnostics;
use crate::lang::parse::Declaration;
use crate::lang::sema::{Model, PointSource, Shape};

pub use element::ElementEquations;
pub use form::{Form, RegionEquations, Selection};
use lagrange::lagrange;
pub(crate) use point::PointEquations;

/// The derived equations of motion of one model; immutable.
#[derive(Clone, Debug, PartialEq)]
pub struct EquationsOfMotion {
    /// The model's name.
    pub name: String,
    /// The model's documentation.
    pub doc: Option<String>,
    /// Parameters in declaration order.
    pub parameters: Vec<Declaration>,
    /// Coordinates in declaration order; rows and columns of M and K follow it.
    pub coordinates: Vec<Declaration>,
    /// Inputs with the coordinate index each acts on.
    pub inputs: Vec<(Declaration, usize)>,
    /// Mass matrix M(q), symmetric; on a mesh the terms every element shares. Empty (as are
    /// `stiffness` and `rhs`) in [`Form::Elements`], whose terms are the element's.
    pub mass: Vec<Vec<Expr>>,
    /// Constant stiffness K.
    pub stiffness: Vec<Vec<Expr>>,
    /// Right-hand side r(q, q', inputs).
    pub rhs: Vec<Expr>,
    /// Kinetic energy T.
    pub kinetic: Expr,
    /// Potential energy V.
    pub potential: Expr,
    /// Generalized forces Q (inputs and `force` items), already part of `rhs`.
    pub forces: Vec<Expr>,
    /// The Rayleigh dissipation function `D(q, q')`; its forces `-dD/dq'` are part of `rhs`.
    pub dissipation: Expr,
    /// The power the dissipation takes out, `P = sum_i q_i' dD/dq_i'` (`2 D` when `D` is
    /// quadratic in the velocities), so that `d(T + V)/dt = Q . q' - P`.
    pub dissipated_power: Expr,
    /// Named outputs.
    pub outputs: Vec<(Declaration, Expr)>,
    /// The geometry of the arm in the plane (`shape` items), sampled at fixed points.
    pub shapes: Vec<Shape>,
    /// The truncation applied to M and r, if any.
    pub truncation: Option<(Vec<String>, i32)>,
    /// Lumped, or on a mesh held whole or by its generic element: decided here, once.
    pub form: Form,
    /// M, K, r, T and V again with the values at the particle kept as symbols (a model
    /// without a mesh whose energy reads a field at a coordinate), for the kernels: the
    /// energies analysed and the equations derived the first time a kernel reads them
    /// ([`EquationsOfMotion::point`]), since printing or evaluating the equations never does.
    point: LazyPoint,
}

/// The source of the particle's energies and the generalized forces, kept until
/// [`EquationsOfMotion::point`] analyses the energies and derives the equations over the
/// values from them (once).
#[derive(Clone, Debug)]
struct LazyPoint {
    source: Option<PointSource>,
    forces: Vec<Expr>,
    derived: std::sync::OnceLock<Option<PointEquations>>,
}

/// Two sets of equations are equal when they were derived from the same model: whether
/// either has derived its equations over the values yet does not matter.
impl PartialEq for LazyPoint {
    fn eq(&self, other: &Self) -> bool {
        self.source == other.source && self.forces == other.forces
    }
}

/// M, K, r, T and V of one energy contribution.
#[derive(Clone, Debug, PartialEq)]
pub struct PieceEquations {
    /// Mass matrix part.
    pub mass: Vec<Vec<Expr>>,
    /// Stiffness part.
    pub stiffness: Vec<Vec<Expr>>,
    /// Right-hand side part.
    pub rhs: Vec<Expr>,
    /// Kinetic energy part.
    pub kinetic: Expr,
    /// Potential energy part.
    pub potential: Expr,
}

impl PieceEquations {
    /// `f` applied to every term (a change of variables); the first failure is returned.
    pub(crate) fn try_map(
        &self,
        f: &dyn Fn(&Expr) -> Result<Expr, crate::algebra::poly::AlgebraError>,
    ) -> Result<PieceEquations, crate::algebra::poly::AlgebraError> {
        let rows = |m: &Vec<Vec<Expr>>| -> Result<Vec<Vec<Expr>>, _> {
            m.iter().map(|row| row.iter().map(f).collect()).collect()
        };
        Ok(PieceEquations {
            mass: rows(&self.mass)?,
            stiffness: rows(&self.stiffness)?,
            rhs: self.rhs.iter().map(f).collect::<Result<_, _>>()?,
            kinetic: f(&self.kinetic)?,
            potential: f(&self.potential)?,
        })
    }
}

/// The generalized forces `Q - dD/dq'` of a model's inputs, `force` items and dissipation
/// function `D`, and the dissipated power `q' . dD/dq'`.
pub(crate) fn damped_forces(model: &Model, coords: &[TimeCoordinate]) -> (Vec<Expr>, Expr) {
    let damping: Vec<Expr> = coords
        .iter()
        .map(|c| model.dissipation.diff(&c.velocity))
        .collect();
    let forces = model
        .forces
        .iter()
        .zip(&damping)
        .map(|(q, d)| q - d)
        .collect();
    let power = coords
        .iter()
        .zip(&damping)
        .map(|(c, d)| &Expr::symbol(&c.velocity) * d)
        .sum();
    (forces, power)
}

/// The truncation of a model as the Euler-Lagrange derivation takes it.
fn truncation_of(model: &Model) -> Option<(&[String], i32)> {
    model
        .truncation
        .as_ref()
        .map(|(names, order)| (names.as_slice(), *order))
}

/// M, K, r, T and V of the whole model.
fn whole_equations(model: &Model) -> PieceEquations {
    let coords = model.time_coordinates();
    let forces = damped_forces(model, &coords).0;
    lagrange(
        &coords,
        &model.kinetic,
        &model.potential,
        &forces,
        truncation_of(model),
    )
}

/// The extra terms on each element of a coordinate on a mesh. The Euler-Lagrange operator is
/// linear in the Lagrangian, so each element's extra energy gives extra terms derived on their
/// own (no copy of the beam per element), on the machine's threads side by side.
fn region_equations(model: &Model) -> Option<RegionEquations> {
    let coords = model.time_coordinates();
    model.regions.as_ref().map(|r| {
        let no_force = vec![Expr::zero(); coords.len()];
        let energies: Vec<(&Expr, &Expr)> = r.kinetic.iter().zip(&r.potential).collect();
        RegionEquations {
            coordinate: r.coordinate,
            breaks: r.breaks.clone(),
            pieces: crate::algebra::parallel::map(
                &energies,
                crate::algebra::parallel::threads(),
                &|(t, v)| lagrange(&coords, t, v, &no_force, truncation_of(model)),
            ),
        }
    })
}

impl EquationsOfMotion {
    /// Parses, checks and derives a model from its text in one call.
    pub fn from_source(text: &str) -> Result<EquationsOfMotion, Diagnostics> {
        EquationsOfMotion::from_source_within(text, crate::lang::sema::Limits::default())
    }

    /// [`EquationsOfMotion::from_source`] for running the model on its kernels (what the
    /// interpreter of a model file does): a mesh whose kernels are all element kernels is held
    /// in [`Form::Elements`], without the dense
    /// per-element pieces of [`EquationsOfMotion::from_source`], which grow as the cube of the
    /// number of elements (3.4 GB at 256 elements).
    pub fn from_source_for_kernels(text: &str) -> Result<EquationsOfMotion, Diagnostics> {
        Ok(EquationsOfMotion::derive_for_kernels(&Model::from_source(
            text,
        )?))
    }

    /// [`EquationsOfMotion::from_source`] within other work limits than the defaults.
    pub fn from_source_within(
        text: &str,
        limits: crate::lang::sema::Limits,
    ) -> Result<EquationsOfMotion, Diagnostics> {
        let model = Model::from_source_within(text, limits)?;
        model.check_whole_derivation(limits)?;
        Ok(EquationsOfMotion::derive(&model))
    }

    /// Derives the equations of a checked model: [`Form::Lumped`] without a mesh, a mesh held
    /// [`Form::Whole`].
    pub fn derive(model: &Model) -> EquationsOfMotion {
        let (elements, regions) = match (&model.element, &model.regions) {
            (Some(_), Some(_)) => {
                crate::algebra::parallel::join(&|| ElementEquations::derive(model), || {
                    region_equations(model)
                })
            }
            // One part alone: no thread to start.
            _ => (ElementEquations::derive(model), region_equations(model)),
        };
        let form = match (regions, elements) {
            (None, None) => Form::Lumped,
            (regions, elements) => Form::Whole { regions, elements },
        };
        EquationsOfMotion::assemble(model, whole_equations(model), form)
    }

    /// [`EquationsOfMotion::derive`] for the kernels: a mesh whose kernels are all element
    /// kernels (the terms, their derivatives and the shapes) is held in [`Form::Elements`],
    /// as the kernels assemble everything from the element's terms; any other model as
    /// [`EquationsOfMotion::derive`] holds it. A test checks the emitted files are the same
    /// either way.
    pub(crate) fn derive_for_kernels(model: &Model) -> EquationsOfMotion {
        let elements = ElementEquations::derive(model);
        match elements {
            Some(elements) if elements.shapes.is_some() || model.shapes.is_empty() => {
                let selection = model.regions.as_ref().map(|r| Selection {
                    coordinate: r.coordinate,
                    breaks: r.breaks.clone(),
                });
                let lean = PieceEquations {
                    mass: Vec::new(),
                    stiffness: Vec::new(),
                    rhs: Vec::new(),
                    kinetic: model.kinetic.clone(),
                    potential: model.potential.clone(),
                };
                let form = Form::Elements {
                    elements,
                    selection,
                };
                EquationsOfMotion::assemble(model, lean, form)
            }
            elements => {
                let form = match (region_equations(model), elements) {
                    (None, None) => Form::Lumped,
                    (regions, elements) => Form::Whole { regions, elements },
                };
                EquationsOfMotion::assemble(model, whole_equations(model), form)
            }
        }
    }

    /// The equations of `model` with `base`'s M, K, r, T and V, held in `form`.
    fn assemble(model: &Model, base: PieceEquations, form: Form) -> EquationsOfMotion {
        let coords = model.time_coordinates();
        let (forces, dissipated_power) = damped_forces(model, &coords);
        EquationsOfMotion {
            name: model.name.clone(),
            doc: model.doc.clone(),
            parameters: model.parameters.clone(),
            coordinates: model.coordinates.clone(),
            inputs: model.inputs.clone(),
            mass: base.mass,
            stiffness: base.stiffness,
            rhs: base.rhs,
            kinetic: base.kinetic,
            potential: base.potential,
            forces: model.forces.clone(),
            dissipation: model.dissipation.clone(),
            dissipated_power,
            outputs: model.outputs.clone(),
            shapes: model.shapes.clone(),
            truncation: model.truncation.clone(),
            form,
            point: LazyPoint {
                source: model.point.clone(),
                forces,
                derived: std::sync::OnceLock::new(),
            },
        }
    }

    /// M, K, r, T and V with the values at the particle kept as symbols, with their
    /// derivatives through the values (Newton's matrix and the linearization evaluate them);
    /// `None` for a model without such a particle, or where they do not expand to the ordinary
    /// equations.
    pub(crate) fn point(&self) -> Option<&PointEquations> {
        self.point
            .derived
            .get_or_init(|| {
                let source = self.point.source.as_ref()?;
                let energy = source.energy(&self.kinetic, &self.potential)?;
                let coords = self.time_coordinates();
                let inputs = self.input_names();
                let ordinary =
                    jacobian::block_over(&coords, &inputs, &self.mass, &self.rhs, &mut |e, q| {
                        e.diff(q)
                    });
                let base = PieceEquations {
                    mass: self.mass.clone(),
                    stiffness: self.stiffness.clone(),
                    rhs: self.rhs.clone(),
                    kinetic: self.kinetic.clone(),
                    potential: self.potential.clone(),
                };
                PointEquations::derive(
                    &coords,
                    &energy,
                    &self.point.forces,
                    &base,
                    Some((&ordinary, &inputs)),
                )
            })
            .as_ref()
    }

    /// The coordinates with their velocity and acceleration symbols.
    pub fn time_coordinates(&self) -> Vec<TimeCoordinate> {
        self.coordinates
            .iter()
            .map(|c| TimeCoordinate::named(&c.name.name))
            .collect()
    }

    /// Names of the parameters, coordinates and inputs, in declaration order.
    pub fn parameter_names(&self) -> Vec<&str> {
        self.parameters
            .iter()
            .map(|d| d.name.name.as_str())
            .collect()
    }

    /// Names of the coordinates in order.
    pub fn coordinate_names(&self) -> Vec<&str> {
        self.coordinates
            .iter()
            .map(|d| d.name.name.as_str())
            .collect()
    }

    /// Names of the inputs in order.
    pub fn input_names(&self) -> Vec<&str> {
        self.inputs
            .iter()
            .map(|(d, _)| d.name.name.as_str())
            .collect()
    }

    /// The residual of the equations as polynomials in the accelerations:
    /// `M q'' + K q - r` for each coordinate (zero along solutions).
    pub fn residual(&self) -> Vec<Expr> {
        let coords = self.time_coordinates();
        (0..coords.len())
            .map(|i| {
                let mut e = -&self.rhs[i];
                for (j, c) in coords.iter().enumerate() {
                    e += &(&self.mass[i][j] * &Expr::symbol(&c.acceleration));
                    e += &(&self.stiffness[i][j] * &Expr::symbol(&c.position));
                }
                e
            })
            .collect()
    }
}
