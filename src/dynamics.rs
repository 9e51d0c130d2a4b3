//! From a [`Model`] and an input law to the second-order system `q'' = M^-1 (r - K q)` the
//! integrators advance.
//!
//! `M` is factored by Cholesky at every evaluation (never inverted): it is what tells a
//! physically broken state (a mass matrix that lost definiteness) from a merely stiff one.

use std::fmt::Write as _;

use nalgebra::{SMatrix, SVector};

use crate::model::{Evaluation, Model};

/// Why the right-hand side could not be evaluated.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum DynamicsError {
    /// Cholesky of `M` failed; usually a truncated model driven far outside its validity, or a
    /// parameter such as a mass set to zero.
    #[error("mass matrix is not positive definite at t = {t}: {state}")]
    NotPositiveDefinite {
        /// Time of the failure.
        t: f64,
        /// The state, as `name = value` pairs.
        state: String,
    },
    /// A coordinate, velocity or acceleration became NaN or infinite; usually an unstable run or
    /// an input expression that divides by zero.
    #[error("non-finite {what} at t = {t}: {state}")]
    NonFinite {
        /// What was not finite (`state`, `acceleration`, `input `f``).
        what: String,
        /// Time of the failure.
        t: f64,
        /// The state, as `name = value` pairs.
        state: String,
    },
}

/// A second-order system `M(t, q, q') q'' = F(t, q, q')` as the integrators see it.
pub trait SecondOrderSystem<const N: usize> {
    /// Evaluates the mass matrix and the force `F` (for models: `r - K q`).
    fn mass_and_force(
        &mut self,
        t: f64,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        mass: &mut SMatrix<f64, N, N>,
        force: &mut SVector<f64, N>,
    ) -> Result<(), DynamicsError>;

    /// Formats a state for error messages (only called on failure, so it may allocate).
    fn describe_state(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> String {
        let mut s = String::new();
        for i in 0..N {
            let _ = write!(s, "q[{i}] = {:e}, ", q[i]);
        }
        for i in 0..N {
            let sep = if i + 1 < N { ", " } else { "" };
            let _ = write!(s, "qd[{i}] = {:e}{sep}", qd[i]);
        }
        s
    }

    /// The acceleration `q'' = M^-1 F`, solved by Cholesky; fails on a non-finite state or
    /// acceleration and on a mass matrix that is not positive definite.
    fn acceleration(
        &mut self,
        t: f64,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
    ) -> Result<SVector<f64, N>, DynamicsError> {
        if !(q.iter().all(|x| x.is_finite()) && qd.iter().all(|x| x.is_finite())) {
            return Err(DynamicsError::NonFinite {
                what: "state".into(),
                t,
                state: self.describe_state(q, qd),
            });
        }
        let mut mass = SMatrix::<f64, N, N>::zeros();
        let mut force = SVector::<f64, N>::zeros();
        self.mass_and_force(t, q, qd, &mut mass, &mut force)?;
        let Some(qdd) = cholesky_solve(&mass, &force) else {
            return Err(DynamicsError::NotPositiveDefinite {
                t,
                state: self.describe_state(q, qd),
            });
        };
        if !qdd.iter().all(|x| x.is_finite()) {
            return Err(DynamicsError::NonFinite {
                what: "acceleration".into(),
                t,
                state: self.describe_state(q, qd),
            });
        }
        Ok(qdd)
    }
}

/// An input law: fills the model's inputs (in [`Model::inputs`] order) from time and state.
pub trait InputLaw<const N: usize> {
    /// Writes the input values into `out`; must not allocate.
    fn inputs(&mut self, t: f64, q: &SVector<f64, N>, qd: &SVector<f64, N>, out: &mut [f64]);
}

impl<const N: usize, F> InputLaw<N> for F
where
    F: FnMut(f64, &SVector<f64, N>, &SVector<f64, N>, &mut [f64]),
{
    fn inputs(&mut self, t: f64, q: &SVector<f64, N>, qd: &SVector<f64, N>, out: &mut [f64]) {
        self(t, q, qd, out)
    }
}

/// No inputs at all (every input held at zero).
#[derive(Clone, Copy, Debug, Default)]
pub struct ZeroInputs;

impl<const N: usize> InputLaw<N> for ZeroInputs {
    fn inputs(&mut self, _: f64, _: &SVector<f64, N>, _: &SVector<f64, N>, out: &mut [f64]) {
        out.iter_mut().for_each(|x| *x = 0.0);
    }
}

/// A model driven by an input law, as a [`SecondOrderSystem`].
pub struct Dynamics<'m, M: ?Sized, L, const N: usize> {
    model: &'m M,
    law: L,
    eval: Evaluation<N>,
    inputs: Vec<f64>,
    forces: SVector<f64, N>,
    evaluations: u64,
}

impl<'m, M: Model<N> + ?Sized, L: InputLaw<N>, const N: usize> Dynamics<'m, M, L, N> {
    /// Wraps a configured model and its input law (allocates the input buffer once, here).
    pub fn new(model: &'m M, law: L) -> Self {
        Dynamics {
            model,
            law,
            eval: Evaluation::zeros(),
            inputs: vec![0.0; model.inputs().len()],
            forces: SVector::zeros(),
            evaluations: 0,
        }
    }

    /// The model.
    pub fn model(&self) -> &'m M {
        self.model
    }

    /// How many times the model's `eval` ran (right-hand-side evaluations).
    pub fn evaluations(&self) -> u64 {
        self.evaluations
    }

    /// Evaluates the model at a state with the input law applied; returns the evaluation and
    /// the input values used.
    pub fn evaluate(
        &mut self,
        t: f64,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
    ) -> (&Evaluation<N>, &[f64]) {
        self.law.inputs(t, q, qd, &mut self.inputs);
        self.model.eval(q, qd, &self.inputs, &mut self.eval);
        self.evaluations += 1;
        (&self.eval, &self.inputs)
    }

    /// Input power `Q . q'` at a state, from the model's generalized input forces.
    pub fn input_power(&mut self, t: f64, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> f64 {
        self.law.inputs(t, q, qd, &mut self.inputs);
        self.model
            .generalized_forces(q, qd, &self.inputs, &mut self.forces);
        self.forces.dot(qd)
    }

    /// The power the model's dissipation takes out at a state.
    pub fn dissipated_power(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> f64 {
        self.model.dissipated_power(q, qd)
    }

    /// The current input values for a state (into the internal buffer).
    pub fn inputs_at(&mut self, t: f64, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> &[f64] {
        self.law.inputs(t, q, qd, &mut self.inputs);
        &self.inputs
    }
}

impl<M: Model<N> + ?Sized, L: InputLaw<N>, const N: usize> SecondOrderSystem<N>
    for Dynamics<'_, M, L, N>
{
    fn mass_and_force(
        &mut self,
        t: f64,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        mass: &mut SMatrix<f64, N, N>,
        force: &mut SVector<f64, N>,
    ) -> Result<(), DynamicsError> {
        self.law.inputs(t, q, qd, &mut self.inputs);
        if let Some(i) = self.inputs.iter().position(|x| !x.is_finite()) {
            let name = self.model.inputs().get(i).map_or("?", |s| s.as_str());
            return Err(DynamicsError::NonFinite {
                what: format!("input `{name}`"),
                t,
                state: self.describe_state(q, qd),
            });
        }
        self.model
            .eval_dynamics(q, qd, &self.inputs, &mut self.eval);
        self.evaluations += 1;
        *mass = self.eval.mass;
        *force = self.eval.rhs - self.eval.stiffness * q;
        Ok(())
    }

    fn describe_state(&self, q: &SVector<f64, N>, qd: &SVector<f64, N>) -> String {
        describe_named(self.model.coordinates(), q, qd)
    }
}

/// Formats `q1 = .., u = .., q1_dot = ..` from coordinate names (for error messages).
pub fn describe_named<const N: usize>(
    names: &[String],
    q: &SVector<f64, N>,
    qd: &SVector<f64, N>,
) -> String {
    let name = |i: usize| names.get(i).cloned().unwrap_or_else(|| format!("q[{i}]"));
    let mut parts = Vec::with_capacity(2 * N);
    for i in 0..N {
        parts.push(format!("{} = {}", name(i), q[i]));
    }
    for i in 0..N {
        parts.push(format!("{}_dot = {}", name(i), qd[i]));
    }
    parts.join(", ")
}

/// Solves `M x = b` for symmetric positive definite `M` by the square-root-free Cholesky
/// factorisation `M = L D L^T` (reading the lower triangle); `None` when a pivot of `D` is not
/// positive (or not finite), which is exactly when `M` is not positive definite. Plain loops
/// over the static size, which the compiler unrolls; no square roots on the critical path,
/// since this runs in every stage of every step.
pub fn cholesky_solve<const N: usize>(
    m: &SMatrix<f64, N, N>,
    b: &SVector<f64, N>,
) -> Option<SVector<f64, N>> {
    // l[i][k] for k < i holds L; ld[i][k] = L_ik d_k.
    let mut l = [[0.0f64; N]; N];
    let mut ld = [[0.0f64; N]; N];
    let mut inv_d = [0.0f64; N];
    for j in 0..N {
        let mut d = m[(j, j)];
        for k in 0..j {
            d -= l[j][k] * ld[j][k];
        }
        // `d > 0` is false for NaN too.
        if !(d > 0.0 && d.is_finite()) {
            return None;
        }
        inv_d[j] = 1.0 / d;
        for i in j + 1..N {
            let mut v = m[(i, j)];
            for k in 0..j {
                v -= l[i][k] * ld[j][k];
            }
            ld[i][j] = v;
            l[i][j] = v * inv_d[j];
        }
    }
    let mut y = [0.0f64; N];
    for i in 0..N {
        let mut v = b[i];
        for k in 0..i {
            v -= l[i][k] * y[k];
        }
        y[i] = v;
    }
    let mut x = SVector::<f64, N>::zeros();
    for i in (0..N).rev() {
        let mut v = y[i] * inv_d[i];
        for k in i + 1..N {
            v -= l[k][i] * x[k];
        }
        x[i] = v;
    }
    Some(x)
}

#[cfg(test)]
mod tests {
    use super::*;
    use nalgebra::{Cholesky, Matrix4, Vector4};

    #[test]
    fn cholesky_solve_agrees_with_nalgebra_and_rejects_indefinite_matrices() {
        // Deterministic pseudo-random SPD matrices A^T A + 0.1 I.
        let mut seed = 12345u64;
        let mut next = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5
        };
        for _ in 0..50 {
            let a = Matrix4::from_fn(|_, _| next());
            let m = a.transpose() * a + Matrix4::identity() * 0.1;
            let b = Vector4::from_fn(|_, _| next());
            let x = cholesky_solve(&m, &b).unwrap();
            let y = Cholesky::new(m).unwrap().solve(&b);
            assert!((x - y).amax() < 1e-12 * (1.0 + y.amax()), "{x} vs {y}");
            assert!((m * x - b).amax() < 1e-12);
        }
        let indefinite = Matrix4::from_diagonal(&Vector4::new(1.0, 2.0, -1e-9, 3.0));
        assert!(cholesky_solve(&indefinite, &Vector4::zeros()).is_none());
        assert!(cholesky_solve(&Matrix4::zeros(), &Vector4::zeros()).is_none());
        let nan = Matrix4::from_diagonal(&Vector4::new(1.0, f64::NAN, 1.0, 1.0));
        assert!(cholesky_solve(&nan, &Vector4::zeros()).is_none());
    }
}
