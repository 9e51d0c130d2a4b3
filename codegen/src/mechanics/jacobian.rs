//! Exact derivatives of the equations of motion, what linearization and Newton's method need.
//!
//! With `M(q) q'' + K q = r(q, q', u)` the accelerations are `q'' = M^-1 (r - K q)`, and
//!
//! ```text
//! d q''/d q_j  = M^-1 (dr/dq_j - K e_j - (dM/dq_j) q'')
//! d q''/d q'_j = M^-1 dr/dq'_j
//! d q''/d u_k  = M^-1 dr/du_k
//! ```
//!
//! Each block here is an exact expression: `dr/dq`, `dr/dq'`, `dr/du`, and `dM/dq` contracted
//! with the acceleration symbols `<coord>_ddot` (entry `(i, j)` is `sum_k dM_ik/dq_j q_k''`),
//! so that binding the accelerations to the solved `q''` gives the term that a tangent
//! stiffness taken at rest leaves out. On a mesh the terms of the element that holds the
//! selecting coordinate are added to the base terms, block by block, exactly as M and r are.

use crate::algebra::calculus::TimeCoordinate;
use crate::algebra::poly::{AlgebraError, Expr};
use crate::algebra::rational::Rational;
use crate::mechanics::EquationsOfMotion;

/// The derivatives of one energy contribution (the base model, or one element's extra terms).
#[derive(Clone, Debug, PartialEq)]
pub struct JacobianBlock {
    /// `dr_i/dq_j`.
    pub rhs_position: Vec<Vec<Expr>>,
    /// `dr_i/dq'_j`.
    pub rhs_velocity: Vec<Vec<Expr>>,
    /// `dr_i/du_k`, one column per input in declaration order.
    pub rhs_input: Vec<Vec<Expr>>,
    /// `sum_k dM_ik/dq_j q_k''`, in the acceleration symbols `<coord>_ddot`.
    pub mass_position: Vec<Vec<Expr>>,
}

/// The derivatives of the named outputs; outputs are the same on every mesh element.
#[derive(Clone, Debug, PartialEq)]
pub struct OutputJacobians {
    /// `dy_i/dq_j`.
    pub position: Vec<Vec<Expr>>,
    /// `dy_i/dq'_j`.
    pub velocity: Vec<Vec<Expr>>,
    /// `dy_i/du_k`.
    pub input: Vec<Vec<Expr>>,
}

/// Every exact derivative of a model: the base terms, each element's terms on a mesh, and the
/// outputs.
#[derive(Clone, Debug, PartialEq)]
pub struct Jacobians {
    /// Derivatives of the terms that hold everywhere.
    pub base: JacobianBlock,
    /// Derivatives of each element's extra terms, in element order; empty without a mesh.
    pub pieces: Vec<JacobianBlock>,
    /// Derivatives of the named outputs.
    pub outputs: OutputJacobians,
}

/// A [`JacobianBlock`] evaluated exactly at one state.
#[derive(Clone, Debug, PartialEq)]
pub struct ExactJacobianBlock {
    /// `dr/dq`.
    pub rhs_position: Vec<Vec<Rational>>,
    /// `dr/dq'`.
    pub rhs_velocity: Vec<Vec<Rational>>,
    /// `dr/du`.
    pub rhs_input: Vec<Vec<Rational>>,
    /// `(dM/dq_j) q''` with the accelerations bound in the environment.
    pub mass_position: Vec<Vec<Rational>>,
}

impl JacobianBlock {
    /// `dr/dq`, `dr/dq'`, `dr/du` and `(dM/dq) q''`, in that order.
    pub(crate) fn blocks(&self) -> [&Vec<Vec<Expr>>; 4] {
        [
            &self.rhs_position,
            &self.rhs_velocity,
            &self.rhs_input,
            &self.mass_position,
        ]
    }

    /// `f` applied to every entry (a change of variables); the first failure is returned.
    pub(crate) fn try_map(
        &self,
        f: &dyn Fn(&Expr) -> Result<Expr, AlgebraError>,
    ) -> Result<JacobianBlock, AlgebraError> {
        let mut mapped = self.clone();
        for block in mapped.blocks_mut() {
            for entry in block.iter_mut().flatten() {
                *entry = f(entry)?;
            }
        }
        Ok(mapped)
    }

    /// The same blocks, to change in place.
    pub(crate) fn blocks_mut(&mut self) -> [&mut Vec<Vec<Expr>>; 4] {
        [
            &mut self.rhs_position,
            &mut self.rhs_velocity,
            &mut self.rhs_input,
            &mut self.mass_position,
        ]
    }
}

fn jacobian(rows: &[Expr], by: &[&str]) -> Vec<Vec<Expr>> {
    rows.iter()
        .map(|e| by.iter().map(|x| e.diff(x)).collect())
        .collect()
}

fn block(eom: &EquationsOfMotion, mass: &[Vec<Expr>], rhs: &[Expr]) -> JacobianBlock {
    let coords = eom.time_coordinates();
    block_over(&coords, &eom.input_names(), mass, rhs, &mut |e, q| {
        e.diff(q)
    })
}

/// The derivatives of the terms `mass` and `rhs` over `coords` and `inputs`; `derivative`
/// differentiates by one symbol (plain `diff`, or with a chain rule through symbols that
/// depend on it, such as the particle's local coordinate `s_e` or the values at the particle).
pub(crate) fn block_over(
    coords: &[TimeCoordinate],
    inputs: &[&str],
    mass: &[Vec<Expr>],
    rhs: &[Expr],
    derivative: &mut dyn FnMut(&Expr, &str) -> Expr,
) -> JacobianBlock {
    let positions: Vec<&str> = coords.iter().map(|c| &*c.position).collect();
    let velocities: Vec<&str> = coords.iter().map(|c| &*c.velocity).collect();
    // A mesh's M is mostly zeros, and most entries depend on few coordinates: skip both
    // before multiplying (the sum is O(N^3) products otherwise).
    let accelerations: Vec<Expr> = coords
        .iter()
        .map(|c| Expr::symbol(&c.acceleration))
        .collect();
    let mass_position = mass
        .iter()
        .map(|row| {
            positions
                .iter()
                .map(|q| {
                    let mut total = Expr::zero();
                    for (m, a) in row.iter().zip(&accelerations) {
                        if m.is_zero() {
                            continue;
                        }
                        let d = derivative(m, q);
                        if !d.is_zero() {
                            total += &(&d * a);
                        }
                    }
                    total
                })
                .collect()
        })
        .collect();
    let mut rows = |by: &[&str]| -> Vec<Vec<Expr>> {
        rhs.iter()
            .map(|e| by.iter().map(|z| derivative(e, z)).collect())
            .collect()
    };
    JacobianBlock {
        rhs_position: rows(&positions),
        rhs_velocity: rows(&velocities),
        rhs_input: rows(inputs),
        mass_position,
    }
}

impl EquationsOfMotion {
    /// The derivatives of the terms that hold everywhere (all of them without a mesh).
    pub fn jacobian_block(&self) -> JacobianBlock {
        block(self, &self.mass, &self.rhs)
    }

    /// [`EquationsOfMotion::jacobian_block`] for a kernel: without a mesh, derived through the
    /// values at the particle when they derive, with the values' definitions.
    pub(crate) fn base_jacobian(&self) -> (JacobianBlock, Vec<(String, Expr)>) {
        self.point()
            .and_then(|p| Some((p.jacobian.clone()?, p.definitions())))
            .unwrap_or_else(|| (self.jacobian_block(), Vec::new()))
    }

    /// The derivatives of the right-hand side alone, `dr/dq`, `dr/dq'` and `dr/du`, of the
    /// terms that hold everywhere, or with `Some(e)` of element `e`'s extra terms on a mesh
    /// (`None` for an element the model does not have); `mass_position` is left empty (no
    /// rows): what a tangent about a configuration at rest needs, without differentiating M.
    pub fn rhs_jacobian_block(&self, element: Option<usize>) -> Option<JacobianBlock> {
        let rhs = match element {
            None => &self.rhs,
            Some(e) => &self.regions()?.pieces.get(e)?.rhs,
        };
        let coords = self.time_coordinates();
        Some(block_over(
            &coords,
            &self.input_names(),
            &[],
            rhs,
            &mut |e, q| e.diff(q),
        ))
    }

    /// The derivatives of element `e`'s extra terms on a mesh; `None` for a model without a
    /// mesh or an element it does not have.
    pub fn element_jacobian_block(&self, e: usize) -> Option<JacobianBlock> {
        let piece = self.regions()?.pieces.get(e)?;
        Some(block(self, &piece.mass, &piece.rhs))
    }

    /// The derivatives of the named outputs in the coordinates, velocities and inputs.
    pub fn output_jacobians(&self) -> OutputJacobians {
        let coords = self.time_coordinates();
        let positions: Vec<&str> = coords.iter().map(|c| &*c.position).collect();
        let velocities: Vec<&str> = coords.iter().map(|c| &*c.velocity).collect();
        let outputs: Vec<Expr> = self.outputs.iter().map(|(_, e)| e.clone()).collect();
        OutputJacobians {
            position: jacobian(&outputs, &positions),
            velocity: jacobian(&outputs, &velocities),
            input: jacobian(&outputs, &self.input_names()),
        }
    }

    /// Every exact derivative: base, each mesh element, outputs.
    pub fn jacobians(&self) -> Jacobians {
        let pieces = self.regions().map_or(0, |r| r.pieces.len());
        Jacobians {
            base: block(self, &self.mass, &self.rhs),
            pieces: (0..pieces)
                .filter_map(|e| self.element_jacobian_block(e))
                .collect(),
            outputs: self.output_jacobians(),
        }
    }

    /// The mesh element holding the state in `env`, `None` for a model without a mesh; the
    /// values are read as `f64` (they are exact binary values, so nothing is lost).
    pub fn element_exact(
        &self,
        env: &dyn Fn(&str) -> Option<Rational>,
    ) -> Result<Option<usize>, AlgebraError> {
        match self.regions() {
            None => Ok(None),
            Some(regions) => self
                .element(regions, &|name| env(name).map(|x| x.to_f64()))
                .map(Some),
        }
    }
}

type Exact<T> = Result<T, AlgebraError>;

fn exact_matrix(
    m: &[Vec<Expr>],
    env: &dyn Fn(&str) -> Option<Rational>,
) -> Exact<Vec<Vec<Rational>>> {
    m.iter()
        .map(|row| row.iter().map(|e| e.eval_exact(env)).collect())
        .collect()
}

/// The entries of `m` in `f64` at the values in `env`.
pub(crate) fn float_matrix(
    m: &[Vec<Expr>],
    env: &dyn Fn(&str) -> Option<f64>,
) -> Exact<Vec<Vec<f64>>> {
    m.iter()
        .map(|row| row.iter().map(|e| e.eval(env)).collect())
        .collect()
}

/// `a + b` entry by entry.
fn add_into(a: &mut [Vec<Rational>], b: &[Vec<Rational>]) {
    for (ra, rb) in a.iter_mut().zip(b) {
        for (x, y) in ra.iter_mut().zip(rb) {
            *x = &*x + y;
        }
    }
}

impl JacobianBlock {
    /// Exact values at the rational symbol values in `env`, which must also bind the
    /// accelerations `<coord>_ddot` (for `mass_position`).
    pub fn evaluate_exact(
        &self,
        env: &dyn Fn(&str) -> Option<Rational>,
    ) -> Exact<ExactJacobianBlock> {
        Ok(ExactJacobianBlock {
            rhs_position: exact_matrix(&self.rhs_position, env)?,
            rhs_velocity: exact_matrix(&self.rhs_velocity, env)?,
            rhs_input: exact_matrix(&self.rhs_input, env)?,
            mass_position: exact_matrix(&self.mass_position, env)?,
        })
    }

    /// The four blocks in `f64`, in the order `rhs_position`, `rhs_velocity`, `rhs_input`,
    /// `mass_position`.
    pub fn evaluate(&self, env: &dyn Fn(&str) -> Option<f64>) -> Exact<[Vec<Vec<f64>>; 4]> {
        Ok([
            float_matrix(&self.rhs_position, env)?,
            float_matrix(&self.rhs_velocity, env)?,
            float_matrix(&self.rhs_input, env)?,
            float_matrix(&self.mass_position, env)?,
        ])
    }
}

impl ExactJacobianBlock {
    /// Adds another block's values (an element's terms onto the base terms).
    pub fn add(&mut self, other: &ExactJacobianBlock) {
        add_into(&mut self.rhs_position, &other.rhs_position);
        add_into(&mut self.rhs_velocity, &other.rhs_velocity);
        add_into(&mut self.rhs_input, &other.rhs_input);
        add_into(&mut self.mass_position, &other.mass_position);
    }
}

impl OutputJacobians {
    /// Exact values of the three blocks `(position, velocity, input)`.
    pub fn evaluate_exact(
        &self,
        env: &dyn Fn(&str) -> Option<Rational>,
    ) -> Exact<[Vec<Vec<Rational>>; 3]> {
        Ok([
            exact_matrix(&self.position, env)?,
            exact_matrix(&self.velocity, env)?,
            exact_matrix(&self.input, env)?,
        ])
    }
}

impl Jacobians {
    /// The derivatives that hold at the state in `env`: the base block plus, on a mesh, the
    /// block of the element holding the selecting coordinate, evaluated exactly (`env` binds
    /// the accelerations too).
    pub fn evaluate_exact(
        &self,
        eom: &EquationsOfMotion,
        env: &dyn Fn(&str) -> Option<Rational>,
    ) -> Exact<ExactJacobianBlock> {
        let mut out = self.base.evaluate_exact(env)?;
        if let Some(e) = eom.element_exact(env)? {
            if let Some(piece) = self.pieces.get(e) {
                out.add(&piece.evaluate_exact(env)?);
            }
        }
        Ok(out)
    }
}
