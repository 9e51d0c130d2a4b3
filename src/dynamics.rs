//! From a [`Model`] and an input law to the second-order system `q'' = M^-1 (r - K q)` the
//! integrators advance.
//!
//! `M` is factored by Cholesky at every evaluation (never inverted): it is what tells a
//! physically broken state (a mass matrix that lost definiteness) from a merely stiff one.

use std::fmt::Write as _;

use nalgebra::{Cholesky, SMatrix, SVector};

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
        let Some(chol) = Cholesky::new(mass) else {
            return Err(DynamicsError::NotPositiveDefinite {
                t,
                state: self.describe_state(q, qd),
            });
        };
        let qdd = chol.solve(&force);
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
        self.model.eval(q, qd, &self.inputs, &mut self.eval);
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
