//! Linearization of any derived model about any state: `x' = A x + B u`, `y = C x + D u`.
//!
//! The state is `x = [q, q']` (the free coordinates in model order, then their velocities) and
//! `x' = f(x, u) = [q', M^-1 (r - K q)]`. With the exact derivatives of
//! [`flexlink_codegen::equations::jacobian`],
//!
//! ```text
//! A = [[0, I], [M^-1 (dr/dq - K - (dM/dq) q''), M^-1 dr/dq']],   B = [[0], [M^-1 dr/du]]
//! ```
//!
//! and C, D are the derivatives of the chosen outputs (named outputs or coordinates). Frozen
//! coordinates keep their given position and velocity (a prescribed motion at constant rate,
//! zero acceleration); their equations and their rows and columns leave the system. Every
//! entry is an exact expression evaluated at the state, exactly by default (only sin and cos
//! are rounded), so entries whose terms cancel keep their relative accuracy; only the solve
//! with `M` is done in `f64`.

pub mod frequency;

use flexlink_codegen::{AlgebraError, EquationsOfMotion, Expr, Rational};

use crate::evaluator::at_state::AtState;
use nalgebra::{Complex, DMatrix, DVector};

/// How the expressions are evaluated at the state.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum Arithmetic {
    /// Exact rationals (the state's `f64` values taken exactly), rounded once per entry.
    #[default]
    Exact,
    /// `f64` throughout: much faster on large meshes, but sums that cancel lose digits.
    Float,
}

/// What to linearize about and what to keep.
#[derive(Clone, Debug, Default)]
pub struct Options {
    /// Coordinates held at their values.
    pub freeze: Vec<String>,
    /// Output names (named outputs or free coordinates), in order; `None` for every named
    /// output followed by every free coordinate.
    pub outputs: Option<Vec<String>>,
    /// How to evaluate.
    pub arithmetic: Arithmetic,
}

/// A linear model about one state.
#[derive(Clone, Debug, PartialEq)]
pub struct StateSpace {
    /// Names of the state entries: free coordinates, then their `<coord>_dot` velocities.
    pub state: Vec<String>,
    /// Names of the inputs, the columns of B and D.
    pub inputs: Vec<String>,
    /// Names of the outputs, the rows of C and D.
    pub outputs: Vec<String>,
    /// Frozen coordinates, in model order.
    pub frozen: Vec<String>,
    /// `df/dx`.
    pub a: DMatrix<f64>,
    /// `df/du`.
    pub b: DMatrix<f64>,
    /// `dy/dx`.
    pub c: DMatrix<f64>,
    /// `dy/du`.
    pub d: DMatrix<f64>,
    /// The accelerations `q''` of the free coordinates at the state.
    pub accelerations: Vec<f64>,
    /// `|q''|` over the free coordinates: zero exactly at an equilibrium (or a steady motion
    /// of the frozen coordinates).
    pub equilibrium_residual: f64,
    /// The residual below which the state is an equilibrium: what rounding leaves of the
    /// forces that cancel there, [`equilibrium_tolerance`].
    pub equilibrium_tolerance: f64,
}

/// `1000 eps (|M^-1 r| + |M^-1 K q| + |A_q| |q|)` over the free coordinates: the size of the
/// forces that cancel at an equilibrium, and of the change a rounding of `q` makes (the
/// tangent `A_q = M^-1 (dr/dq - K - (dM/dq) q'')`, Frobenius norm), times a thousand
/// roundings. A residual `|q''|` at or below it is an equilibrium to working precision: a
/// pendulum at `theta = pi` (where `sin` rounds to 1.2e-16) is one, a state a thousandth of a
/// radian off it is not.
pub fn equilibrium_tolerance(
    solved_rhs: f64,
    solved_stiffness_force: f64,
    tangent: f64,
    q: f64,
) -> f64 {
    1000.0 * f64::EPSILON * (solved_rhs + solved_stiffness_force + tangent * q)
}

/// Why a model could not be linearized.
#[derive(Debug, thiserror::Error)]
pub enum LinearizeError {
    /// `--freeze` named something that is not a coordinate.
    #[error("cannot freeze `{name}`: not a coordinate; coordinates: {expected}")]
    UnknownCoordinate {
        /// The name given.
        name: String,
        /// The model's coordinates.
        expected: String,
    },
    /// An output name that is neither a named output nor a coordinate.
    #[error(
        "unknown output `{name}`; outputs are the named outputs and the coordinates: {expected}"
    )]
    UnknownOutput {
        /// The name given.
        name: String,
        /// What is available.
        expected: String,
    },
    /// A frozen coordinate asked for as an output (it does not move).
    #[error("output `{name}` is a frozen coordinate, so it does not move; unfreeze it or drop it from the outputs")]
    FrozenOutput {
        /// The coordinate.
        name: String,
    },
    /// Every coordinate was frozen.
    #[error("every coordinate is frozen: the linear model would have no state")]
    NothingFree,
    /// The mass matrix over the free coordinates is singular or indefinite.
    #[error("the mass matrix over the free coordinates is not positive definite at this state, so the accelerations are undefined")]
    MassNotPositiveDefinite,
    /// A value is infinite or not a number.
    #[error("value of `{name}` must be a finite number")]
    NotFinite {
        /// The symbol.
        name: String,
    },
    /// Evaluating the equations failed (a missing value, a particle off the mesh).
    #[error(transparent)]
    Algebra(#[from] AlgebraError),
    /// The model's evaluator failed at the state.
    #[error(transparent)]
    Model(#[from] crate::model::EvalError),
    /// The state lies outside the model's domain (a particle off its mesh).
    #[error(transparent)]
    State(#[from] crate::model::StateError),
    /// The model's evaluator has no exact derivatives.
    #[error("model `{model}` has no exact derivatives with this evaluator")]
    NoDerivatives {
        /// The model.
        model: String,
    },
}

fn listed(names: &[&str]) -> String {
    names
        .iter()
        .map(|n| format!("`{n}`"))
        .collect::<Vec<_>>()
        .join(", ")
}

/// Evaluates expressions at one state with the chosen arithmetic.
struct Evaluator<'a> {
    env: &'a dyn Fn(&str) -> Option<f64>,
    arithmetic: Arithmetic,
}

impl Evaluator<'_> {
    fn value(&self, e: &Expr) -> Result<f64, LinearizeError> {
        let check = |name: &str| -> Result<(), LinearizeError> {
            match (self.env)(name) {
                Some(x) if !x.is_finite() => Err(LinearizeError::NotFinite { name: name.into() }),
                _ => Ok(()),
            }
        };
        for s in e.symbols() {
            check(&s)?;
        }
        Ok(match self.arithmetic {
            Arithmetic::Float => e.eval(self.env)?,
            Arithmetic::Exact => e
                .eval_exact(&|n| (self.env)(n).and_then(Rational::from_f64))?
                .to_f64(),
        })
    }

    fn matrix(&self, m: &[Vec<Expr>]) -> Result<Vec<Vec<f64>>, LinearizeError> {
        m.iter()
            .map(|row| row.iter().map(|e| self.value(e)).collect())
            .collect()
    }
}

fn plus(a: &[Vec<Expr>], b: Option<&[Vec<Expr>]>) -> Vec<Vec<Expr>> {
    match b {
        None => a.to_vec(),
        Some(b) => a
            .iter()
            .zip(b)
            .map(|(ra, rb)| ra.iter().zip(rb).map(|(x, y)| x + y).collect())
            .collect(),
    }
}

/// Indices of the coordinates not in `freeze`, every frozen name checked.
fn free_coordinates(names: &[&str], freeze: &[String]) -> Result<Vec<usize>, LinearizeError> {
    for f in freeze {
        if !names.contains(&f.as_str()) {
            return Err(LinearizeError::UnknownCoordinate {
                name: f.clone(),
                expected: listed(names),
            });
        }
    }
    let free: Vec<usize> = (0..names.len())
        .filter(|&i| !freeze.iter().any(|f| f == names[i]))
        .collect();
    if free.is_empty() {
        return Err(LinearizeError::NothingFree);
    }
    Ok(free)
}

/// M, K and `r - K q` with the terms of the element holding the state added.
struct Equations {
    mass: Vec<Vec<Expr>>,
    stiffness: Vec<Vec<Expr>>,
    rhs: Vec<Expr>,
    force: Vec<Expr>,
}

fn equations_on(eom: &EquationsOfMotion, element: Option<usize>) -> Equations {
    let coords = eom.time_coordinates();
    let piece = element.and_then(|e| eom.regions().map(|r| &r.pieces[e]));
    let mass = plus(&eom.mass, piece.map(|p| p.mass.as_slice()));
    let stiffness = plus(&eom.stiffness, piece.map(|p| p.stiffness.as_slice()));
    let rhs: Vec<Expr> = match piece {
        None => eom.rhs.clone(),
        Some(p) => eom.rhs.iter().zip(&p.rhs).map(|(a, b)| a + b).collect(),
    };
    // r - K q as one expression, so that its cancellation happens in the chosen arithmetic.
    let force: Vec<Expr> = (0..coords.len())
        .map(|i| {
            let mut f = rhs[i].clone();
            for (j, c) in coords.iter().enumerate() {
                f -= &(&stiffness[i][j] * &Expr::symbol(&c.position));
            }
            f
        })
        .collect();
    Equations {
        mass,
        stiffness,
        rhs,
        force,
    }
}

/// The derivatives of `M q'' + K q - r` over the free rows and columns, as expressions in the
/// state and the accelerations: `dr/dq - K - (dM/dq) q''`, `dr/dq'` and `dr/du`.
struct Derivatives {
    position: Vec<Vec<Expr>>,
    velocity: Vec<Vec<Expr>>,
    input: Vec<Vec<Expr>>,
}

fn derivatives_on(
    eom: &EquationsOfMotion,
    element: Option<usize>,
    stiffness: &[Vec<Expr>],
    free: &[usize],
) -> Derivatives {
    let base = eom.jacobian_block();
    let extra = element.and_then(|e| eom.element_jacobian_block(e));
    let dr_dq = plus(
        &base.rhs_position,
        extra.as_ref().map(|b| b.rhs_position.as_slice()),
    );
    let dr_dv = plus(
        &base.rhs_velocity,
        extra.as_ref().map(|b| b.rhs_velocity.as_slice()),
    );
    let dr_du = plus(
        &base.rhs_input,
        extra.as_ref().map(|b| b.rhs_input.as_slice()),
    );
    let dm = plus(
        &base.mass_position,
        extra.as_ref().map(|b| b.mass_position.as_slice()),
    );
    Derivatives {
        position: free
            .iter()
            .map(|&i| {
                free.iter()
                    .map(|&j| &(&dr_dq[i][j] - &stiffness[i][j]) - &dm[i][j])
                    .collect()
            })
            .collect(),
        velocity: free
            .iter()
            .map(|&i| free.iter().map(|&j| dr_dv[i][j].clone()).collect())
            .collect(),
        input: free.iter().map(|&i| dr_du[i].clone()).collect(),
    }
}

/// `A = [[0, I], [Aq, Av]]` and `B = [[0], [Bu]]` from the solved blocks.
fn first_order(
    aq: &DMatrix<f64>,
    av: &DMatrix<f64>,
    bu: &DMatrix<f64>,
) -> (DMatrix<f64>, DMatrix<f64>) {
    let (n, m_in) = (aq.nrows(), bu.ncols());
    let mut a = DMatrix::zeros(2 * n, 2 * n);
    let mut b = DMatrix::zeros(2 * n, m_in);
    for i in 0..n {
        a[(i, n + i)] = 1.0;
        for j in 0..n {
            a[(n + i, j)] = aq[(i, j)];
            a[(n + i, n + j)] = av[(i, j)];
        }
        for k in 0..m_in {
            b[(n + i, k)] = bu[(i, k)];
        }
    }
    (a, b)
}

/// C and D: a named output's derivatives, or a unit row for a coordinate.
fn output_matrices(
    eom: &EquationsOfMotion,
    eval: &Evaluator,
    outputs: &[OutputRow],
    free: &[usize],
) -> Result<(DMatrix<f64>, DMatrix<f64>), LinearizeError> {
    let (n, m_in) = (free.len(), eom.input_names().len());
    let out_jac = eom.output_jacobians();
    let mut c = DMatrix::zeros(outputs.len(), 2 * n);
    let mut d = DMatrix::zeros(outputs.len(), m_in);
    for (row, out) in outputs.iter().enumerate() {
        match out {
            OutputRow::Coordinate(k) => c[(row, *k)] = 1.0,
            OutputRow::Named(o) => {
                for (k, &j) in free.iter().enumerate() {
                    c[(row, k)] = eval.value(&out_jac.position[*o][j])?;
                    c[(row, n + k)] = eval.value(&out_jac.velocity[*o][j])?;
                }
                for k in 0..m_in {
                    d[(row, k)] = eval.value(&out_jac.input[*o][k])?;
                }
            }
        }
    }
    Ok((c, d))
}

/// Linearizes `eom` about the state in `env` (parameters, coordinates, `<coord>_dot`
/// velocities and inputs, every one bound).
pub fn linearize(
    eom: &EquationsOfMotion,
    env: &dyn Fn(&str) -> Option<f64>,
    options: &Options,
) -> Result<StateSpace, LinearizeError> {
    let names = eom.coordinate_names();
    let free = free_coordinates(&names, &options.freeze)?;
    let outputs = output_rows(eom, &free, options)?;
    let coords = eom.time_coordinates();
    let n = free.len();
    let inputs = eom.input_names();
    let m_in = inputs.len();

    // The element holding the state, then M, K and r with its terms added.
    let element = match eom.regions() {
        Some(regions) => Some(eom.element(regions, env)?),
        None => None,
    };
    let Equations {
        mass,
        stiffness,
        rhs,
        force,
    } = equations_on(eom, element);
    let eval = Evaluator {
        env,
        arithmetic: options.arithmetic,
    };
    let m_ff = DMatrix::from_fn(n, n, |i, j| (free[i], free[j]));
    let m_ff = m_ff.map(|(i, j)| mass[i][j].clone());
    let m_num = DMatrix::from_vec(
        n,
        n,
        m_ff.iter()
            .map(|e| eval.value(e))
            .collect::<Result<Vec<_>, _>>()?,
    );
    let chol = m_num
        .cholesky()
        .ok_or(LinearizeError::MassNotPositiveDefinite)?;
    let f_free = DVector::from_vec(
        free.iter()
            .map(|&i| eval.value(&force[i]))
            .collect::<Result<Vec<_>, _>>()?,
    );
    let qdd = chol.solve(&f_free);
    // The forces' sizes, for the equilibrium tolerance.
    let position = |name: &str| env(name).unwrap_or(0.0);
    let q_free = DVector::from_iterator(n, free.iter().map(|&i| position(&coords[i].position)));
    let r_free = DVector::from_vec(
        free.iter()
            .map(|&i| eval.value(&rhs[i]))
            .collect::<Result<Vec<_>, _>>()?,
    );
    let mut kq = DVector::zeros(n);
    for (k, &i) in free.iter().enumerate() {
        for (j, c) in coords.iter().enumerate() {
            kq[k] += Evaluator::value(&eval, &stiffness[i][j])? * position(&c.position);
        }
    }

    // The accelerations, frozen ones zero, bound for (dM/dq) q''.
    let mut acceleration = vec![0.0; names.len()];
    for (k, &i) in free.iter().enumerate() {
        acceleration[i] = qdd[k];
    }
    let with_acc = |name: &str| -> Option<f64> {
        coords
            .iter()
            .position(|c| &*c.acceleration == name)
            .map(|i| acceleration[i])
            .or_else(|| env(name))
    };
    let eval = Evaluator {
        env: &with_acc,
        arithmetic: options.arithmetic,
    };
    let derivatives = derivatives_on(eom, element, &stiffness, &free);
    let to_matrix =
        |rows: Vec<Vec<f64>>, cols: usize| DMatrix::from_fn(rows.len(), cols, |i, j| rows[i][j]);
    let aq = chol.solve(&to_matrix(eval.matrix(&derivatives.position)?, n));
    let av = chol.solve(&to_matrix(eval.matrix(&derivatives.velocity)?, n));
    let bu = chol.solve(&to_matrix(eval.matrix(&derivatives.input)?, m_in));
    let (a, b) = first_order(&aq, &av, &bu);

    let (c, d) = output_matrices(eom, &eval, &outputs, &free)?;
    let state = free
        .iter()
        .map(|&i| names[i].to_string())
        .chain(free.iter().map(|&i| format!("{}_dot", names[i])))
        .collect();
    Ok(StateSpace {
        state,
        inputs: inputs.iter().map(|s| s.to_string()).collect(),
        outputs: outputs.iter().map(|o| o.name(eom, &free)).collect(),
        frozen: (0..names.len())
            .filter(|i| !free.contains(i))
            .map(|i| names[i].to_string())
            .collect(),
        a,
        b,
        c,
        d,
        equilibrium_residual: qdd.norm(),
        equilibrium_tolerance: equilibrium_tolerance(
            chol.solve(&r_free).norm(),
            chol.solve(&kq).norm(),
            aq.norm(),
            q_free.norm(),
        ),
        accelerations: qdd.iter().copied().collect(),
    })
}

/// [`linearize`] through a model's evaluator, in `f64`: M, K, r and their derivatives from
/// `model` at the state (`q`, `qd`, `u` in model order), C and D of named outputs from their
/// exact derivatives evaluated at `env`. The same formulas, the same frozen coordinates and
/// outputs; what differs is only the arithmetic (see docs/linearize.md, Accuracy).
pub fn linearize_model(
    eom: &EquationsOfMotion,
    model: &dyn AtState,
    (q, qd, u): (&[f64], &[f64], &[f64]),
    env: &dyn Fn(&str) -> Option<f64>,
    options: &Options,
) -> Result<StateSpace, LinearizeError> {
    let names = eom.coordinate_names();
    let free = free_coordinates(&names, &options.freeze)?;
    let outputs = output_rows(eom, &free, options)?;
    let n = free.len();
    let inputs = eom.input_names();
    model.check_state(q)?;
    let values = model.values(q, qd, u)?;
    let q_all = DVector::from_column_slice(q);
    let force = &values.rhs - &values.stiffness * &q_all;
    let pick = |m: &DMatrix<f64>| DMatrix::from_fn(n, n, |i, j| m[(free[i], free[j])]);
    let chol = pick(&values.mass)
        .cholesky()
        .ok_or(LinearizeError::MassNotPositiveDefinite)?;
    let qdd = chol.solve(&DVector::from_fn(n, |i, _| force[free[i]]));
    let mut acceleration = vec![0.0; names.len()];
    for (k, &i) in free.iter().enumerate() {
        acceleration[i] = qdd[k];
    }
    let d = model.derivatives(q, qd, u, &acceleration)?.ok_or_else(|| {
        LinearizeError::NoDerivatives {
            model: eom.name.clone(),
        }
    })?;
    let tangent = &d.rhs_position - &values.stiffness - &d.mass_position;
    let aq = chol.solve(&pick(&tangent));
    let av = chol.solve(&pick(&d.rhs_velocity));
    let bu = chol.solve(&DMatrix::from_fn(n, inputs.len(), |i, k| {
        d.rhs_input[(free[i], k)]
    }));
    let (a, b) = first_order(&aq, &av, &bu);
    let eval = Evaluator {
        env,
        arithmetic: Arithmetic::Float,
    };
    let (c, d) = output_matrices(eom, &eval, &outputs, &free)?;
    let free_vector = |v: &DVector<f64>| DVector::from_fn(n, |i, _| v[free[i]]);
    let kq = &values.stiffness * &q_all;
    Ok(StateSpace {
        state: free
            .iter()
            .map(|&i| names[i].to_string())
            .chain(free.iter().map(|&i| format!("{}_dot", names[i])))
            .collect(),
        inputs: inputs.iter().map(|s| s.to_string()).collect(),
        outputs: outputs.iter().map(|o| o.name(eom, &free)).collect(),
        frozen: (0..names.len())
            .filter(|i| !free.contains(i))
            .map(|i| names[i].to_string())
            .collect(),
        a,
        b,
        c,
        d,
        equilibrium_residual: qdd.norm(),
        equilibrium_tolerance: equilibrium_tolerance(
            chol.solve(&free_vector(&values.rhs)).norm(),
            chol.solve(&free_vector(&kq)).norm(),
            aq.norm(),
            free_vector(&q_all).norm(),
        ),
        accelerations: qdd.iter().copied().collect(),
    })
}

/// One row of C and D.
enum OutputRow {
    /// The model's named output with this index.
    Named(usize),
    /// The free coordinate with this index among the free ones.
    Coordinate(usize),
}

impl OutputRow {
    fn name(&self, eom: &EquationsOfMotion, free: &[usize]) -> String {
        match self {
            OutputRow::Named(o) => eom.outputs[*o].0.name.name.clone(),
            OutputRow::Coordinate(k) => eom.coordinate_names()[free[*k]].to_string(),
        }
    }
}

fn output_rows(
    eom: &EquationsOfMotion,
    free: &[usize],
    options: &Options,
) -> Result<Vec<OutputRow>, LinearizeError> {
    let names = eom.coordinate_names();
    let named: Vec<&str> = eom
        .outputs
        .iter()
        .map(|(d, _)| d.name.name.as_str())
        .collect();
    let Some(chosen) = &options.outputs else {
        return Ok((0..named.len())
            .map(OutputRow::Named)
            .chain((0..free.len()).map(OutputRow::Coordinate))
            .collect());
    };
    chosen
        .iter()
        .map(|name| {
            if let Some(o) = named.iter().position(|n| n == name) {
                return Ok(OutputRow::Named(o));
            }
            match names.iter().position(|n| n == name) {
                Some(i) => match free.iter().position(|&f| f == i) {
                    Some(k) => Ok(OutputRow::Coordinate(k)),
                    None => Err(LinearizeError::FrozenOutput { name: name.clone() }),
                },
                None => {
                    let all: Vec<&str> = named.iter().chain(&names).copied().collect();
                    Err(LinearizeError::UnknownOutput {
                        name: name.clone(),
                        expected: listed(&all),
                    })
                }
            }
        })
        .collect()
}

impl StateSpace {
    /// Eigenvalues of A, sorted by magnitude, then imaginary part, then real part.
    pub fn poles(&self) -> Vec<Complex<f64>> {
        let mut p: Vec<Complex<f64>> = self.a.complex_eigenvalues().iter().copied().collect();
        sort_complex(&mut p);
        p
    }

    /// The index of an input by name.
    pub fn input_index(&self, name: &str) -> Option<usize> {
        self.inputs.iter().position(|n| n == name)
    }

    /// The index of an output by name.
    pub fn output_index(&self, name: &str) -> Option<usize> {
        self.outputs.iter().position(|n| n == name)
    }
}

/// Sorts by magnitude, then imaginary part, then real part (a conjugate pair: negative
/// imaginary part first).
pub fn sort_complex(v: &mut [Complex<f64>]) {
    v.sort_by(|x, y| {
        x.norm()
            .total_cmp(&y.norm())
            .then(x.im.total_cmp(&y.im))
            .then(x.re.total_cmp(&y.re))
    });
}
