//! Euler-Lagrange equations in the seed's form `M(q) q'' + K q = r(q, q', inputs)`.
//!
//! With `p_i = dT/dq'_i`: `M_ij = dp_i/dq'_j` (the Hessian of T in the velocities, symmetric by
//! construction); `K_ij` is the part of `d^2 V / dq_i dq_j` free of every coordinate (the elastic
//! stiffness); and `r_i = Q_i - sum_k dp_i/dq_k q'_k + dT/dq_i - dV/dq_i + sum_j K_ij q_j` is the
//! rest, so that `d/dt p_i - dT/dq_i + dV/dq_i = Q_i` holds exactly.

use crate::algebra::calculus::TimeCoordinate;
use crate::algebra::poly::{AlgebraError, Expr};
use crate::algebra::rational::Rational;
use crate::lang::diagnostic::Diagnostics;
use crate::lang::parse::Declaration;
use crate::lang::sema::Model;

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
    /// Mass matrix M(q), symmetric.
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
    /// Named outputs.
    pub outputs: Vec<(Declaration, Expr)>,
    /// The truncation applied to M and r, if any.
    pub truncation: Option<(Vec<String>, i32)>,
    /// Extra terms that hold while a coordinate lies in one mesh element (a particle on a
    /// multi-element beam): the full equations there are these plus the ones above.
    pub regions: Option<RegionEquations>,
}

/// The per-element parts of a model whose energy depends on the element holding a coordinate.
#[derive(Clone, Debug, PartialEq)]
pub struct RegionEquations {
    /// Index of the selecting coordinate.
    pub coordinate: usize,
    /// The mesh nodes, increasing; element `e` is `breaks[e] <= q <= breaks[e + 1]`.
    pub breaks: Vec<Expr>,
    /// The terms added on each element.
    pub pieces: Vec<PieceEquations>,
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

/// The Euler-Lagrange terms of one Lagrangian `T - V` with generalized forces `Q`.
fn lagrange(
    coords: &[TimeCoordinate],
    kinetic: &Expr,
    potential: &Expr,
    forces: &[Expr],
    truncation: Option<(&[String], i32)>,
) -> PieceEquations {
    let n = coords.len();
    let momenta: Vec<Expr> = coords.iter().map(|c| kinetic.diff(&c.velocity)).collect();
    let mut mass = vec![vec![Expr::zero(); n]; n];
    for i in 0..n {
        for j in i..n {
            let mij = momenta[i].diff(&coords[j].velocity);
            mass[j][i] = mij.clone();
            mass[i][j] = mij;
        }
    }
    let gradient: Vec<Expr> = coords.iter().map(|c| potential.diff(&c.position)).collect();
    let depends_on_state = |m: &crate::algebra::poly::Monomial| {
        coords
            .iter()
            .any(|c| m.mentions(&c.position) || m.mentions(&c.velocity))
    };
    let stiffness: Vec<Vec<Expr>> = gradient
        .iter()
        .map(|g| {
            coords
                .iter()
                .map(|c| g.diff(&c.position).filter_terms(|m| !depends_on_state(m)))
                .collect()
        })
        .collect();
    let mut rhs: Vec<Expr> = (0..n)
        .map(|i| {
            let mut r = forces[i].clone();
            for c in coords {
                r -= &(&momenta[i].diff(&c.position) * &Expr::symbol(&c.velocity));
            }
            r += &kinetic.diff(&coords[i].position);
            r -= &gradient[i];
            for (j, c) in coords.iter().enumerate() {
                r += &(&stiffness[i][j] * &Expr::symbol(&c.position));
            }
            r
        })
        .collect();
    if let Some((names, order)) = truncation {
        let small: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
        mass = mass
            .iter()
            .map(|row| row.iter().map(|e| e.truncate(&small, order)).collect())
            .collect();
        rhs = rhs.iter().map(|e| e.truncate(&small, order)).collect();
    }
    PieceEquations {
        mass,
        stiffness,
        rhs,
        kinetic: kinetic.clone(),
        potential: potential.clone(),
    }
}

impl EquationsOfMotion {
    /// Parses, checks and derives a model from its text in one call.
    pub fn from_source(text: &str) -> Result<EquationsOfMotion, Diagnostics> {
        Ok(EquationsOfMotion::derive(&Model::from_source(text)?))
    }

    /// Derives the equations of a checked model.
    pub fn derive(model: &Model) -> EquationsOfMotion {
        let coords = model.time_coordinates();
        let truncation = model
            .truncation
            .as_ref()
            .map(|(names, order)| (names.as_slice(), *order));
        let base = lagrange(
            &coords,
            &model.kinetic,
            &model.potential,
            &model.forces,
            truncation,
        );
        // The Euler-Lagrange operator is linear in the Lagrangian, so each element's extra
        // energy gives extra terms derived on their own: no copy of the beam per element.
        let regions = model.regions.as_ref().map(|r| {
            let no_force = vec![Expr::zero(); coords.len()];
            RegionEquations {
                coordinate: r.coordinate,
                breaks: r.breaks.clone(),
                pieces: r
                    .kinetic
                    .iter()
                    .zip(&r.potential)
                    .map(|(t, v)| lagrange(&coords, t, v, &no_force, truncation))
                    .collect(),
            }
        });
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
            outputs: model.outputs.clone(),
            truncation: model.truncation.clone(),
            regions,
        }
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

/// The equations evaluated at one state: what `flexlink eval` prints.
#[derive(Clone, Debug, PartialEq)]
pub struct NumericEquations {
    /// M(q), row by row.
    pub mass: Vec<Vec<f64>>,
    /// K, row by row.
    pub stiffness: Vec<Vec<f64>>,
    /// r(q, q', inputs).
    pub rhs: Vec<f64>,
    /// T.
    pub kinetic: f64,
    /// V.
    pub potential: f64,
    /// The named outputs, in declaration order.
    pub outputs: Vec<f64>,
}

impl EquationsOfMotion {
    /// Evaluates every expression with the symbol values from `env` (parameters, coordinates,
    /// `<coord>_dot` velocities and inputs); an unbound symbol is an error naming it.
    pub fn evaluate(
        &self,
        env: &dyn Fn(&str) -> Option<f64>,
    ) -> Result<NumericEquations, crate::algebra::poly::AlgebraError> {
        type R<T> = Result<T, crate::algebra::poly::AlgebraError>;
        let matrix = |m: &Vec<Vec<Expr>>| -> R<Vec<Vec<f64>>> {
            m.iter()
                .map(|row| row.iter().map(|e| e.eval(env)).collect())
                .collect()
        };
        let vector = |v: &Vec<Expr>| -> R<Vec<f64>> { v.iter().map(|e| e.eval(env)).collect() };
        let mut out = NumericEquations {
            mass: matrix(&self.mass)?,
            stiffness: matrix(&self.stiffness)?,
            rhs: vector(&self.rhs)?,
            kinetic: self.kinetic.eval(env)?,
            potential: self.potential.eval(env)?,
            outputs: self
                .outputs
                .iter()
                .map(|(_, e)| e.eval(env))
                .collect::<R<_>>()?,
        };
        if let Some(regions) = &self.regions {
            let e = self.element(regions, env)?;
            let piece = &regions.pieces[e];
            let add =
                |a: &mut Vec<f64>, b: Vec<f64>| a.iter_mut().zip(b).for_each(|(x, y)| *x += y);
            for (row, extra) in out.mass.iter_mut().zip(matrix(&piece.mass)?) {
                add(row, extra);
            }
            for (row, extra) in out.stiffness.iter_mut().zip(matrix(&piece.stiffness)?) {
                add(row, extra);
            }
            add(&mut out.rhs, vector(&piece.rhs)?);
            out.kinetic += piece.kinetic.eval(env)?;
            out.potential += piece.potential.eval(env)?;
        }
        Ok(out)
    }

    /// The mesh element that holds the selecting coordinate (the lower one at a shared node).
    pub fn element(
        &self,
        regions: &RegionEquations,
        env: &dyn Fn(&str) -> Option<f64>,
    ) -> Result<usize, crate::algebra::poly::AlgebraError> {
        let name = &self.coordinates[regions.coordinate].name.name;
        let value = env(name)
            .ok_or_else(|| crate::algebra::poly::AlgebraError::Unbound { name: name.clone() })?;
        let nodes: Vec<f64> = regions
            .breaks
            .iter()
            .map(|b| b.eval(env))
            .collect::<Result<_, _>>()?;
        let (lower, upper) = (nodes[0], nodes[nodes.len() - 1]);
        if !(value >= lower && value <= upper) {
            return Err(crate::algebra::poly::AlgebraError::OutsideMesh {
                coordinate: name.clone(),
                value,
                lower,
                upper,
            });
        }
        Ok(nodes
            .windows(2)
            .position(|w| value <= w[1])
            .unwrap_or(nodes.len() - 2))
    }
}

/// The equations linearised about one state: what small oscillations see.
#[derive(Clone, Debug, PartialEq)]
pub struct Linearization {
    /// M at the state.
    pub mass: Vec<Vec<f64>>,
    /// The tangent stiffness `K - dr/dq`.
    pub stiffness: Vec<Vec<f64>>,
    /// The tangent damping `-dr/dq'` (gyroscopic and dissipative terms).
    pub damping: Vec<Vec<f64>>,
    /// `r - K q` at the state: zero at an equilibrium.
    pub residual: Vec<f64>,
}

impl EquationsOfMotion {
    /// Linearises `M q'' + K q - r = 0` about the state in `env`, exactly: the derivatives of r
    /// are taken symbolically, then evaluated (with the element that holds the state, on a mesh).
    pub fn linearize(
        &self,
        env: &dyn Fn(&str) -> Option<f64>,
    ) -> Result<Linearization, crate::algebra::poly::AlgebraError> {
        let coords = self.time_coordinates();
        let n = coords.len();
        let piece = match &self.regions {
            Some(regions) => Some(&regions.pieces[self.element(regions, env)?]),
            None => None,
        };
        let sum = |a: &Expr, b: Option<&Expr>| -> Result<f64, crate::algebra::poly::AlgebraError> {
            Ok(a.eval(env)? + b.map(|b| b.eval(env)).transpose()?.unwrap_or(0.0))
        };
        let mut out = Linearization {
            mass: vec![vec![0.0; n]; n],
            stiffness: vec![vec![0.0; n]; n],
            damping: vec![vec![0.0; n]; n],
            residual: vec![0.0; n],
        };
        for i in 0..n {
            let rhs_piece = piece.map(|p| &p.rhs[i]);
            let mut residual = sum(&self.rhs[i], rhs_piece)?;
            for (j, c) in coords.iter().enumerate() {
                let k = sum(&self.stiffness[i][j], piece.map(|p| &p.stiffness[i][j]))?;
                out.mass[i][j] = sum(&self.mass[i][j], piece.map(|p| &p.mass[i][j]))?;
                let dr_dq = sum(
                    &self.rhs[i].diff(&c.position),
                    rhs_piece.map(|r| r.diff(&c.position)).as_ref(),
                )?;
                let dr_dv = sum(
                    &self.rhs[i].diff(&c.velocity),
                    rhs_piece.map(|r| r.diff(&c.velocity)).as_ref(),
                )?;
                out.stiffness[i][j] = k - dr_dq;
                out.damping[i][j] = -dr_dv;
                let q = env(&c.position).ok_or_else(|| {
                    crate::algebra::poly::AlgebraError::Unbound {
                        name: c.position.to_string(),
                    }
                })?;
                residual -= k * q;
            }
            out.residual[i] = residual;
        }
        Ok(out)
    }
}

/// The equations evaluated exactly at rational symbol values (sin and cos rounded once).
#[derive(Clone, Debug, PartialEq)]
pub struct ExactEquations {
    /// M(q), row by row.
    pub mass: Vec<Vec<Rational>>,
    /// K, row by row.
    pub stiffness: Vec<Vec<Rational>>,
    /// r(q, q', inputs).
    pub rhs: Vec<Rational>,
    /// T.
    pub kinetic: Rational,
    /// V.
    pub potential: Rational,
}

impl EquationsOfMotion {
    /// Evaluates M, K, r, T and V with exact rational arithmetic: inputs given as `f64` are
    /// taken at their exact binary values, so the results are exact up to the rounding of
    /// sin and cos, however much the expanded terms cancel.
    pub fn evaluate_exact(
        &self,
        env: &dyn Fn(&str) -> Option<Rational>,
    ) -> Result<ExactEquations, AlgebraError> {
        let matrix = |m: &Vec<Vec<Expr>>| -> Result<Vec<Vec<Rational>>, AlgebraError> {
            m.iter()
                .map(|row| row.iter().map(|e| e.eval_exact(env)).collect())
                .collect()
        };
        let vector = |v: &Vec<Expr>| -> Result<Vec<Rational>, AlgebraError> {
            v.iter().map(|e| e.eval_exact(env)).collect()
        };
        let mut out = ExactEquations {
            mass: matrix(&self.mass)?,
            stiffness: matrix(&self.stiffness)?,
            rhs: vector(&self.rhs)?,
            kinetic: self.kinetic.eval_exact(env)?,
            potential: self.potential.eval_exact(env)?,
        };
        if let Some(regions) = &self.regions {
            let name = &self.coordinates[regions.coordinate].name.name;
            let value = env(name).ok_or_else(|| AlgebraError::Unbound { name: name.clone() })?;
            let nodes: Vec<Rational> = regions
                .breaks
                .iter()
                .map(|b| b.eval_exact(env))
                .collect::<Result<_, _>>()?;
            let (lower, upper) = (&nodes[0], &nodes[nodes.len() - 1]);
            if value < *lower || value > *upper {
                return Err(AlgebraError::OutsideMesh {
                    coordinate: name.clone(),
                    value: value.to_f64(),
                    lower: lower.to_f64(),
                    upper: upper.to_f64(),
                });
            }
            let e = nodes
                .windows(2)
                .position(|w| value <= w[1])
                .unwrap_or(nodes.len() - 2);
            let piece = &regions.pieces[e];
            let add_matrix = |a: &mut Vec<Vec<Rational>>, b: Vec<Vec<Rational>>| {
                for (ra, rb) in a.iter_mut().zip(b) {
                    for (x, y) in ra.iter_mut().zip(rb) {
                        *x = &*x + &y;
                    }
                }
            };
            add_matrix(&mut out.mass, matrix(&piece.mass)?);
            add_matrix(&mut out.stiffness, matrix(&piece.stiffness)?);
            for (x, y) in out.rhs.iter_mut().zip(vector(&piece.rhs)?) {
                *x = &*x + &y;
            }
            out.kinetic = &out.kinetic + &piece.kinetic.eval_exact(env)?;
            out.potential = &out.potential + &piece.potential.eval_exact(env)?;
        }
        Ok(out)
    }
}

/// Solves `M x = b` exactly for a symmetric positive definite `M` by `L D L^T`; `None` when a
/// pivot is not positive (M not positive definite).
pub fn solve_positive_definite(mass: &[Vec<Rational>], b: &[Rational]) -> Option<Vec<Rational>> {
    let n = b.len();
    let mut l = vec![vec![Rational::ZERO; n]; n];
    let mut d = vec![Rational::ZERO; n];
    for j in 0..n {
        let mut dj = mass[j][j].clone();
        for k in 0..j {
            dj = &dj - &(&(&l[j][k] * &l[j][k]) * &d[k]);
        }
        if dj <= Rational::ZERO {
            return None;
        }
        d[j] = dj;
        l[j][j] = Rational::ONE;
        for i in j + 1..n {
            let mut v = mass[i][j].clone();
            for k in 0..j {
                v = &v - &(&(&l[i][k] * &l[j][k]) * &d[k]);
            }
            l[i][j] = v.checked_div(&d[j])?;
        }
    }
    let mut y = b.to_vec();
    for i in 0..n {
        for k in 0..i {
            y[i] = &y[i] - &(&l[i][k] * &y[k]);
        }
    }
    for i in 0..n {
        y[i] = y[i].checked_div(&d[i])?;
    }
    for i in (0..n).rev() {
        for k in i + 1..n {
            y[i] = &y[i] - &(&l[k][i] * &y[k]);
        }
    }
    Some(y)
}
