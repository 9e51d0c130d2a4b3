//! Element equations: the Euler-Lagrange terms of one generic mesh element, derived once in the
//! element's own coordinates, and their assembly over the mesh.
//!
//! The Euler-Lagrange operator is linear in the Lagrangian and the element's coordinates are
//! a selection of the model's (node `e` and `e + 1` of the field, zero at the clamped node 0,
//! and the coordinates that are not the field's), so the model's M, K and r are the sums over
//! the elements of the element's terms scattered to the model's rows and columns, plus the terms
//! outside the elements, plus the particle's terms on the element that holds it.

use crate::algebra::calculus::TimeCoordinate;
use crate::algebra::poly::{AlgebraError, Expr};
use crate::lang::sema::{
    ElementModel, ElementShapes, Model, ELEMENT_LENGTH, ELEMENT_START, PARTICLE_LOCAL,
};

use super::evaluate::NumericEquations;
use super::jacobian::{block_over, JacobianBlock};
use super::lagrange::lagrange;
use super::mesh::locate;
use super::{EquationsOfMotion, PieceEquations, PointEquations};

/// The number of local field coordinates of a cubic Hermite element: deflection and slope of
/// its two nodes.
pub(crate) const LOCAL: usize = 4;

/// How [`ElementEquations::assemble_by`] evaluates one expression.
pub type Evaluator<'a> =
    dyn Fn(&Expr, &dyn Fn(&str) -> Option<f64>) -> Result<f64, AlgebraError> + 'a;

/// A mesh model's equations as element terms and an assembly rule.
#[derive(Clone, Debug, PartialEq)]
pub struct ElementEquations {
    /// The element's coordinates: [`LOCAL`] field coordinates, then the model's others.
    pub coordinates: Vec<String>,
    /// For each element coordinate after the local ones, its index among the model's.
    pub global: Vec<usize>,
    /// Index in the model of the field's first coordinate; the others follow it.
    pub field_start: usize,
    /// The number of elements.
    pub elements: usize,
    /// The mesh's first node.
    pub lower: Expr,
    /// The element length.
    pub step: Expr,
    /// One element's M, K, r, T and V over `x_e`, `h_e` and the element's coordinates.
    pub beam: PieceEquations,
    /// The selecting coordinate's element index and its terms on the element holding it.
    pub particle: Option<(usize, PieceEquations)>,
    /// The model coordinates the terms outside every element involve (their energies,
    /// generalized forces and dissipation), in increasing order: a hub's terms on a mesh of
    /// thousands of coordinates read two of them, and the rest's matrices stay that small.
    pub rest_coordinates: Vec<usize>,
    /// The terms outside every element (with the generalized forces), over
    /// `rest_coordinates`: row `i` is the model's coordinate `rest_coordinates[i]`.
    pub rest: PieceEquations,
    /// The particle's terms again with the values at the particle kept as symbols, in
    /// `s_e` as `particle`'s, for the kernels.
    pub(crate) particle_point: Option<PointEquations>,
    /// The `shape` items in element form (the particle's points in `s_e`), when every shape
    /// has one.
    pub(crate) shapes: Option<ElementShapes>,
}

impl ElementEquations {
    /// Derives the element equations of a model with an element form.
    pub(crate) fn derive(model: &Model) -> Option<ElementEquations> {
        let form: &ElementModel = model.element.as_ref()?;
        let coords: Vec<TimeCoordinate> = form
            .coordinates
            .iter()
            .map(|c| TimeCoordinate::named(c))
            .collect();
        let local_truncation = match &model.truncation {
            None => None,
            Some((names, order)) => {
                // The field's coordinates (or their velocities) are truncated all or none: the
                // element's local ones stand for every node's.
                let field = |n: &str, velocity: bool| {
                    let k = n.strip_prefix(form.field.as_str());
                    let k = match velocity {
                        true => k.and_then(|k| k.strip_suffix("_dot")),
                        false => k,
                    };
                    k.is_some_and(|k| k.parse::<usize>().is_ok())
                };
                let mut local: Vec<String> = names
                    .iter()
                    .filter(|n| !field(n, false) && !field(n, true))
                    .cloned()
                    .collect();
                for velocity in [false, true] {
                    let fields = names.iter().filter(|n| field(n, velocity)).count();
                    if fields != 0 && fields != 2 * form.elements {
                        return None;
                    }
                    if fields != 0 {
                        let suffix = if velocity { "_dot" } else { "" };
                        let own = form.coordinates[..LOCAL].iter();
                        local.extend(own.map(|c| format!("{c}{suffix}")));
                    }
                }
                Some((local, *order))
            }
        };
        let truncation = local_truncation
            .as_ref()
            .map(|(names, order)| (names.as_slice(), *order));
        let no_force = vec![Expr::zero(); coords.len()];
        let beam = lagrange(
            &coords,
            &form.kinetic,
            &form.potential,
            &no_force,
            truncation,
        );
        let mut particle_point = None;
        let particle = form.particle.as_ref().map(|p| {
            let terms = lagrange(&coords, &p.kinetic, &p.potential, &no_force, truncation);
            let at = &form.coordinates[p.coordinate];
            let local = in_particle_coordinate(&terms, at);
            particle_point = p
                .point
                .as_ref()
                .and_then(|energy| {
                    // The kernels' derivatives come from the values too (Newton's matrix and
                    // the linearization evaluate them); the ordinary ones say which are zero.
                    let ordinary =
                        block_over(&coords, &[], &terms.mass, &terms.rhs, &mut |e, q| e.diff(q));
                    let jacobian = Some((&ordinary, &[][..]));
                    PointEquations::derive(&coords, energy, &no_force, &terms, jacobian)
                })
                .zip(local.as_ref())
                .and_then(|(point, _)| point.map(&|e| in_local(e, at)).ok());
            (p.coordinate, local.unwrap_or(terms))
        });
        let global = model.time_coordinates();
        let model_truncation = model
            .truncation
            .as_ref()
            .map(|(names, order)| (names.as_slice(), *order));
        // The dissipation is not split by element: its forces act outside the elements.
        let forces = super::damped_forces(model, &global).0;
        let rest_coordinates = involved(
            &global,
            &[&form.rest_kinetic, &form.rest_potential],
            &forces,
        );
        let rest = lagrange(
            &rest_coordinates
                .iter()
                .map(|&i| global[i].clone())
                .collect::<Vec<_>>(),
            &form.rest_kinetic,
            &form.rest_potential,
            &rest_coordinates
                .iter()
                .map(|&i| forces[i].clone())
                .collect::<Vec<_>>(),
            model_truncation,
        );
        let shapes = form.shapes.as_ref().and_then(|shapes| {
            let mut shapes = shapes.clone();
            let u = &form.coordinates[form.particle.as_ref()?.coordinate];
            for p in &mut shapes.particle {
                *p = [in_local(&p[0], u).ok()?, in_local(&p[1], u).ok()?];
            }
            Some(shapes)
        });
        let shapes = shapes.or_else(|| {
            form.shapes
                .clone()
                .filter(|s| s.particle.is_empty() && form.particle.is_none())
        });
        Some(ElementEquations {
            shapes,
            coordinates: form.coordinates.clone(),
            global: form.global.clone(),
            field_start: form.field_start,
            elements: form.elements,
            lower: form.lower.clone(),
            step: form.step.clone(),
            beam,
            particle,
            rest_coordinates,
            rest,
            particle_point,
        })
    }

    /// The model coordinates that the beam's or the particle's terms give inertia on some
    /// element (a nonzero row of the element's mass matrix), in increasing order.
    pub(crate) fn moved_coordinates(&self) -> Vec<usize> {
        let terms = std::iter::once(&self.beam).chain(self.particle.as_ref().map(|(_, p)| p));
        let mut moved: Vec<usize> = terms
            .flat_map(|t| {
                let local = t.mass.iter().enumerate();
                local.filter(|(_, row)| row.iter().any(|e| !e.is_zero()))
            })
            .flat_map(|(k, _)| (0..self.elements).filter_map(move |e| self.dof(e, k)))
            .collect();
        moved.sort_unstable();
        moved.dedup();
        moved
    }

    /// The model coordinate of element `e`'s coordinate `i`; `None` at the clamped node.
    pub fn dof(&self, e: usize, i: usize) -> Option<usize> {
        if i < LOCAL {
            let node = e + i / 2;
            (node > 0).then(|| self.field_start + 2 * (node - 1) + i % 2)
        } else {
            self.global.get(i - LOCAL).copied()
        }
    }

    /// The element of the selecting coordinate (the lower one at a shared node, the end ones
    /// outside the mesh), whether it lies on the mesh, and its model index.
    pub fn particle_element(
        &self,
        env: &dyn Fn(&str) -> Option<f64>,
        coordinate_names: &[&str],
    ) -> Result<Option<(usize, bool)>, AlgebraError> {
        let Some((c, _)) = &self.particle else {
            return Ok(None);
        };
        let Some(name) = self.dof(0, *c).and_then(|g| coordinate_names.get(g)) else {
            return Ok(None);
        };
        let x = env(name).ok_or_else(|| AlgebraError::Unbound {
            name: name.to_string(),
        })?;
        let (lower, step) = (self.lower.eval(env)?, self.step.eval(env)?);
        let nodes: Vec<f64> = (0..=self.elements)
            .map(|k| lower + k as f64 * step)
            .collect();
        Ok(Some(locate(&nodes, &x)))
    }

    /// M, K, r, T and V at one state, assembled in `f64` from the element terms: the reference
    /// of the emitted assembly. `names` are the model's coordinate names.
    pub fn assemble(
        &self,
        names: &[&str],
        env: &dyn Fn(&str) -> Option<f64>,
    ) -> Result<NumericEquations, AlgebraError> {
        self.assemble_by(names, env, &|e, env| e.eval(env))
    }

    /// [`ElementEquations::assemble`] with each expression's value given by `value` (such as
    /// the sum of its terms' magnitudes, the scale of its rounding errors).
    pub fn assemble_by(
        &self,
        names: &[&str],
        env: &dyn Fn(&str) -> Option<f64>,
        value: &Evaluator<'_>,
    ) -> Result<NumericEquations, AlgebraError> {
        let n = names.len();
        let mut out = NumericEquations {
            mass: vec![vec![0.0; n]; n],
            stiffness: vec![vec![0.0; n]; n],
            rhs: vec![0.0; n],
            kinetic: 0.0,
            potential: 0.0,
            outputs: Vec::new(),
        };
        let rest = &self.rest_coordinates;
        add_terms(&mut out, &self.rest, &|i| rest.get(i).copied(), env, value)?;
        let (lower, step) = (self.lower.eval(env)?, self.step.eval(env)?);
        let particle = self.particle_element(env, names)?;
        for e in 0..self.elements {
            let x_e = lower + e as f64 * step;
            let local = |name: &str| self.local_value(names, env, e, (x_e, step), name);
            let map = |i: usize| self.dof(e, i);
            add_terms(&mut out, &self.beam, &map, &local, value)?;
            if let (Some((_, terms)), Some((pe, _))) = (&self.particle, particle) {
                if pe == e {
                    add_terms(&mut out, terms, &map, &local, value)?;
                }
            }
        }
        Ok(out)
    }
}

impl ElementEquations {
    /// The value of the element-local symbol `name` on element `e` from the model's values in
    /// `env`: `x_e`, `h_e`, `s_e`, the local field coordinates and their rates (zero at the
    /// clamped node), anything else as `env` has it.
    fn local_value(
        &self,
        names: &[&str],
        env: &dyn Fn(&str) -> Option<f64>,
        e: usize,
        (x_e, step): (f64, f64),
        name: &str,
    ) -> Option<f64> {
        match name {
            ELEMENT_START => return Some(x_e),
            ELEMENT_LENGTH => return Some(step),
            PARTICLE_LOCAL => {
                let g = self.dof(0, self.particle.as_ref()?.0)?;
                return Some((env(names[g])? - x_e) / step);
            }
            _ => {}
        }
        let (base, suffix) = ["_ddot", "_dot"]
            .iter()
            .find_map(|s| name.strip_suffix(s).map(|b| (b, *s)))
            .unwrap_or((name, ""));
        match self.coordinates[..LOCAL].iter().position(|c| c == base) {
            None => env(name),
            Some(i) => match self.dof(e, i) {
                None => Some(0.0),
                Some(g) => env(&format!("{}{suffix}", names[g])),
            },
        }
    }

    /// The element coordinates as time coordinates (`<c>_dot`, `<c>_ddot`).
    fn element_coordinates(&self) -> Vec<TimeCoordinate> {
        self.coordinates
            .iter()
            .map(|c| TimeCoordinate::named(c))
            .collect()
    }

    /// The exact derivatives of the beam element's terms over its own coordinates: `dr/dq`,
    /// `dr/dq'` and `(dM/dq) q''` in the element accelerations `<c>_ddot`; element terms read
    /// no inputs, so `rhs_input` has no columns.
    pub fn element_jacobian(&self) -> JacobianBlock {
        let coords = self.element_coordinates();
        block_over(
            &coords,
            &[],
            &self.beam.mass,
            &self.beam.rhs,
            &mut |e, q| e.diff(q),
        )
    }

    /// The exact derivatives of the particle's terms on its element, over the element
    /// coordinates; the particle's local coordinate `s_e = (u - x_e) / h_e` moves with `u`,
    /// so `d/du` is `∂/∂u + (1/h_e) ∂/∂s_e`. `None` without a particle.
    pub fn particle_jacobian(&self) -> Option<JacobianBlock> {
        let (c, terms) = self.particle.as_ref()?;
        let coords = self.element_coordinates();
        let u = self.coordinates[*c].as_str();
        let per_length = Expr::symbol(ELEMENT_LENGTH).pow(-1).ok()?;
        let mut by_position = |e: &Expr, q: &str| {
            if q == u {
                &e.diff(q) + &(&e.diff(PARTICLE_LOCAL) * &per_length)
            } else {
                e.diff(q)
            }
        };
        Some(block_over(
            &coords,
            &[],
            &terms.mass,
            &terms.rhs,
            &mut by_position,
        ))
    }

    /// [`ElementEquations::particle_jacobian`] for a kernel: derived through the values at the
    /// particle when they derive, with the values' definitions. `None` without a particle.
    pub(crate) fn particle_kernel_jacobian(&self) -> Option<(JacobianBlock, Vec<(String, Expr)>)> {
        self.particle_point
            .as_ref()
            .and_then(|p| Some((p.jacobian.clone()?, p.definitions())))
            .or_else(|| Some((self.particle_jacobian()?, Vec::new())))
    }

    /// The exact derivatives of the terms outside the elements (with the generalized forces),
    /// over the coordinates of `rest_coordinates` (rows and columns as there), their
    /// velocities and accelerations, and the inputs; every other derivative is zero.
    pub fn rest_jacobian(&self, eom: &EquationsOfMotion) -> JacobianBlock {
        let all = eom.time_coordinates();
        let coords: Vec<TimeCoordinate> = self
            .rest_coordinates
            .iter()
            .map(|&i| all[i].clone())
            .collect();
        block_over(
            &coords,
            &eom.input_names(),
            &self.rest.mass,
            &self.rest.rhs,
            &mut |e, q| e.diff(q),
        )
    }

    /// `dr/dq`, `dr/dq'`, `dr/du` and `(dM/dq) q''` at one state, assembled in `f64` from the
    /// element blocks as [`ElementEquations::assemble`] assembles M and r: the reference of
    /// the emitted `jacobians` of a mesh model. `env` binds the accelerations `<c>_ddot` too.
    pub fn assemble_jacobians(
        &self,
        eom: &EquationsOfMotion,
        env: &dyn Fn(&str) -> Option<f64>,
    ) -> Result<[Vec<Vec<f64>>; 4], AlgebraError> {
        let names = eom.coordinate_names();
        let n = names.len();
        let inputs = eom.inputs.len();
        let mut out = [n, n, inputs, n].map(|columns| vec![vec![0.0; columns]; n]);
        let rest = self.rest_jacobian(eom).evaluate(env)?;
        let rest_at = &self.rest_coordinates;
        for (k, block) in rest.iter().enumerate() {
            for (i, row) in block.iter().enumerate() {
                for (j, v) in row.iter().enumerate() {
                    // The inputs' block keeps its columns; the others are coordinates.
                    let gj = if k == 2 { j } else { rest_at[j] };
                    out[k][rest_at[i]][gj] += v;
                }
            }
        }
        let (lower, step) = (self.lower.eval(env)?, self.step.eval(env)?);
        let particle = self.particle_element(env, &names)?.map(|(e, _)| e);
        let (element, on_particle) = (self.element_jacobian(), self.particle_jacobian());
        for e in 0..self.elements {
            let x_e = lower + e as f64 * step;
            let local = |name: &str| self.local_value(&names, env, e, (x_e, step), name);
            let mut blocks = vec![element.evaluate(&local)?];
            if let (Some(b), Some(pe)) = (&on_particle, particle) {
                if pe == e {
                    blocks.push(b.evaluate(&local)?);
                }
            }
            for values in &blocks {
                for (k, block) in values.iter().enumerate() {
                    for (i, row) in block.iter().enumerate() {
                        let Some(gi) = self.dof(e, i) else { continue };
                        for (j, v) in row.iter().enumerate() {
                            if let Some(gj) = self.dof(e, j) {
                                out[k][gi][gj] += v;
                            }
                        }
                    }
                }
            }
        }
        Ok(out)
    }
}

/// The indices of the coordinates whose position or velocity one of `energies` or `forces`
/// reads, or that a force acts on, in increasing order.
fn involved(coords: &[TimeCoordinate], energies: &[&Expr], forces: &[Expr]) -> Vec<usize> {
    let mut names = crate::algebra::poly::NameSet::default();
    for e in energies.iter().copied().chain(forces) {
        names.extend(e.names());
    }
    (0..coords.len())
        .filter(|&i| {
            !forces[i].is_zero()
                || names.contains(&*coords[i].position)
                || names.contains(&*coords[i].velocity)
        })
        .collect()
}

/// The particle's terms with the element's first node written as `x_e = u - h_e s_e`: the
/// expansions in `u` and `x_e` of the shape functions at the particle collapse to polynomials
/// in `s_e`. `None` where an expression does not allow it (then the terms stay as derived).
fn in_particle_coordinate(terms: &PieceEquations, u: &str) -> Option<PieceEquations> {
    terms.try_map(&|e| in_local(e, u)).ok()
}

/// `e` with `x_e = u - h_e s_e`.
fn in_local(e: &Expr, u: &str) -> Result<Expr, AlgebraError> {
    let start = &Expr::symbol(u) - &(&Expr::symbol(ELEMENT_LENGTH) * &Expr::symbol(PARTICLE_LOCAL));
    e.subs(ELEMENT_START, &start)
}

/// Adds one set of terms, its rows and columns mapped to the model's by `map` (`None`: a
/// clamped coordinate, dropped).
fn add_terms(
    out: &mut NumericEquations,
    terms: &PieceEquations,
    map: &dyn Fn(usize) -> Option<usize>,
    env: &dyn Fn(&str) -> Option<f64>,
    value: &Evaluator<'_>,
) -> Result<(), AlgebraError> {
    for (i, row) in terms.mass.iter().enumerate() {
        let Some(gi) = map(i) else { continue };
        for (j, m) in row.iter().enumerate() {
            let Some(gj) = map(j) else { continue };
            if !m.is_zero() {
                out.mass[gi][gj] += value(m, env)?;
            }
            let k = &terms.stiffness[i][j];
            if !k.is_zero() {
                out.stiffness[gi][gj] += value(k, env)?;
            }
        }
        out.rhs[gi] += value(&terms.rhs[i], env)?;
    }
    out.kinetic += value(&terms.kinetic, env)?;
    out.potential += value(&terms.potential, env)?;
    Ok(())
}
