//! Small oscillations of any derived model about a configuration: the generalized eigenproblem
//! `K_t phi = omega^2 M phi` of the linearised equations, with chosen coordinates held fixed.

use flexlink_codegen::{AlgebraError, EquationsOfMotion, Linearization};
use nalgebra::{DMatrix, DVector, SymmetricEigen};

use crate::evaluator::at_state::AtState;

/// One natural mode.
#[derive(Clone, Debug, PartialEq)]
pub struct Mode {
    /// `omega^2`; negative for an unstable direction.
    pub eigenvalue: f64,
    /// Mode shape over the free coordinates, largest component `+1`.
    pub shape: Vec<f64>,
}

impl Mode {
    /// Whether the direction oscillates (`omega^2 >= 0`) rather than grows.
    pub fn is_stable(&self) -> bool {
        self.eigenvalue >= 0.0
    }

    /// Angular frequency `sqrt(omega^2)` in rad/s; `None` for an unstable direction, which has
    /// no frequency.
    pub fn omega(&self) -> Option<f64> {
        self.is_stable().then(|| self.eigenvalue.sqrt())
    }

    /// Frequency in Hz; `None` for an unstable direction.
    pub fn frequency_hz(&self) -> Option<f64> {
        self.omega().map(|w| w / std::f64::consts::TAU)
    }

    /// Growth rate `sigma = sqrt(-omega^2)` in 1/s of an unstable direction, which moves as
    /// `e^(sigma t)`; `None` for a stable one.
    pub fn growth_rate(&self) -> Option<f64> {
        (!self.is_stable()).then(|| (-self.eigenvalue).sqrt())
    }
}

/// Natural modes about one configuration.
#[derive(Clone, Debug, PartialEq)]
pub struct Oscillations {
    /// Coordinates that move, in model order.
    pub free: Vec<String>,
    /// Coordinates held at their values.
    pub frozen: Vec<String>,
    /// Modes by increasing eigenvalue.
    pub modes: Vec<Mode>,
    /// `|r - K q|` over the free coordinates: zero at an equilibrium (or a steady motion).
    pub equilibrium_residual: f64,
    /// `|K_t - K_t^T| / |K_t|`: the symmetric part is analysed; non-zero away from equilibria.
    pub asymmetry: f64,
    /// `|C|` of the tangent damping `-dr/dq'` over the free coordinates, which the undamped
    /// eigenproblem leaves out (gyroscopic coupling under rotation, dissipation).
    pub damping_norm: f64,
}

/// Why the eigenproblem could not be set up.
#[derive(Debug, thiserror::Error)]
pub enum EigenError {
    /// `--freeze` named something that is not a coordinate.
    #[error("cannot freeze `{name}`: not a coordinate; coordinates: {expected}")]
    UnknownCoordinate {
        /// The name given.
        name: String,
        /// The model's coordinates.
        expected: String,
    },
    /// Every coordinate was frozen.
    #[error("every coordinate is frozen: nothing can oscillate")]
    NothingFree,
    /// The mass matrix over the free coordinates is singular or indefinite.
    #[error(
        "the mass matrix over the free coordinates is not positive definite at this configuration"
    )]
    MassNotPositiveDefinite,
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

/// Natural modes of `eom` about the state in `env` (velocities included, e.g. a steady hub
/// rotation), with the coordinates in `freeze` held fixed.
pub fn small_oscillations(
    eom: &EquationsOfMotion,
    env: &dyn Fn(&str) -> Option<f64>,
    freeze: &[String],
) -> Result<Oscillations, EigenError> {
    let free = free_coordinates(eom, freeze)?;
    modes(eom, &eom.linearize(env)?, &free, freeze)
}

/// [`small_oscillations`] through a model's evaluator, in `f64`: M, K, r and the derivatives
/// of r from `model` at the state (`q`, `qd`, `u` in model order).
pub fn small_oscillations_model(
    eom: &EquationsOfMotion,
    model: &dyn AtState,
    (q, qd, u): (&[f64], &[f64], &[f64]),
    freeze: &[String],
) -> Result<Oscillations, EigenError> {
    let free = free_coordinates(eom, freeze)?;
    let n = q.len();
    model.check_state(q)?;
    let values = model.values(q, qd, u)?;
    // The tangent stiffness as `eom.linearize` takes it: without `(dM/dq) q''`.
    let d =
        model
            .derivatives(q, qd, u, &vec![0.0; n])?
            .ok_or_else(|| EigenError::NoDerivatives {
                model: eom.name.clone(),
            })?;
    let rows = |m: &DMatrix<f64>| -> Vec<Vec<f64>> {
        (0..n)
            .map(|i| (0..n).map(|j| m[(i, j)]).collect())
            .collect()
    };
    let residual = &values.rhs - &values.stiffness * DVector::from_column_slice(q);
    let lin = Linearization {
        mass: rows(&values.mass),
        stiffness: rows(&(&values.stiffness - &d.rhs_position)),
        damping: rows(&(-&d.rhs_velocity)),
        residual: residual.iter().copied().collect(),
    };
    modes(eom, &lin, &free, freeze)
}

/// The coordinates not in `freeze`, every name checked.
fn free_coordinates(eom: &EquationsOfMotion, freeze: &[String]) -> Result<Vec<usize>, EigenError> {
    let names: Vec<String> = eom
        .coordinate_names()
        .iter()
        .map(|s| s.to_string())
        .collect();
    for f in freeze {
        if !names.contains(f) {
            let expected = names
                .iter()
                .map(|n| format!("`{n}`"))
                .collect::<Vec<_>>()
                .join(", ");
            return Err(EigenError::UnknownCoordinate {
                name: f.clone(),
                expected,
            });
        }
    }
    let free: Vec<usize> = (0..names.len())
        .filter(|i| !freeze.contains(&names[*i]))
        .collect();
    if free.is_empty() {
        return Err(EigenError::NothingFree);
    }
    Ok(free)
}

/// The modes of a linearization over the free coordinates.
fn modes(
    eom: &EquationsOfMotion,
    lin: &Linearization,
    free: &[usize],
    freeze: &[String],
) -> Result<Oscillations, EigenError> {
    let names: Vec<String> = eom
        .coordinate_names()
        .iter()
        .map(|s| s.to_string())
        .collect();
    let n = free.len();
    let pick = |m: &Vec<Vec<f64>>| DMatrix::from_fn(n, n, |i, j| m[free[i]][free[j]]);
    let (mass, stiffness, damping) = (pick(&lin.mass), pick(&lin.stiffness), pick(&lin.damping));
    let residual = free
        .iter()
        .map(|&i| lin.residual[i].powi(2))
        .sum::<f64>()
        .sqrt();
    let asymmetry =
        (&stiffness - stiffness.transpose()).norm() / stiffness.norm().max(f64::MIN_POSITIVE);
    let chol = mass
        .clone()
        .cholesky()
        .ok_or(EigenError::MassNotPositiveDefinite)?;
    let l_inv = chol
        .l()
        .try_inverse()
        .ok_or(EigenError::MassNotPositiveDefinite)?;
    let symmetric = (&stiffness + stiffness.transpose()) * 0.5;
    let a = &l_inv * symmetric * l_inv.transpose();
    let a = (&a + a.transpose()) * 0.5;
    let eig = SymmetricEigen::new(a);
    let mut order: Vec<usize> = (0..n).collect();
    order.sort_by(|&i, &j| eig.eigenvalues[i].total_cmp(&eig.eigenvalues[j]));
    let back = l_inv.transpose();
    let modes = order
        .into_iter()
        .map(|k| {
            let lambda = eig.eigenvalues[k];
            let phi = &back * eig.eigenvectors.column(k);
            let peak = phi
                .iter()
                .copied()
                .fold(0.0f64, |m, x| if x.abs() > m.abs() { x } else { m });
            let shape = phi
                .iter()
                .map(|x| if peak != 0.0 { x / peak } else { *x })
                .collect();
            Mode {
                eigenvalue: lambda,
                shape,
            }
        })
        .collect();
    Ok(Oscillations {
        free: free.iter().map(|&i| names[i].clone()).collect(),
        frozen: freeze.to_vec(),
        modes,
        equilibrium_residual: residual,
        asymmetry,
        damping_norm: damping.norm(),
    })
}
