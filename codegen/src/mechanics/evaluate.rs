//! The equations evaluated at one state, by one algorithm over any [`Scalar`]: `f64` for speed,
//! exact [`Rational`]s where expanded terms cancel.

use crate::algebra::poly::{AlgebraError, Expr};
use crate::algebra::rational::Rational;

use super::EquationsOfMotion;

/// A number the equations can be evaluated in.
pub(crate) trait Scalar: Clone + PartialOrd {
    /// The value of `e` with the symbol values from `env`.
    fn eval(e: &Expr, env: &dyn Fn(&str) -> Option<Self>) -> Result<Self, AlgebraError>;
    /// `self + other`.
    fn plus(&self, other: &Self) -> Self;
    /// The nearest `f64`, for error messages.
    fn to_f64(&self) -> f64;
}

impl Scalar for f64 {
    fn eval(e: &Expr, env: &dyn Fn(&str) -> Option<f64>) -> Result<f64, AlgebraError> {
        e.eval(env)
    }
    fn plus(&self, other: &f64) -> f64 {
        self + other
    }
    fn to_f64(&self) -> f64 {
        *self
    }
}

impl Scalar for Rational {
    fn eval(e: &Expr, env: &dyn Fn(&str) -> Option<Rational>) -> Result<Rational, AlgebraError> {
        e.eval_exact(env)
    }
    fn plus(&self, other: &Rational) -> Rational {
        self + other
    }
    fn to_f64(&self) -> f64 {
        Rational::to_f64(self)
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

/// Every expression of the equations at one state, in any scalar.
struct Values<T> {
    mass: Vec<Vec<T>>,
    stiffness: Vec<Vec<T>>,
    rhs: Vec<T>,
    kinetic: T,
    potential: T,
    outputs: Vec<T>,
}

impl EquationsOfMotion {
    /// Evaluates every expression with the symbol values from `env` (parameters, coordinates,
    /// `<coord>_dot` velocities and inputs); an unbound symbol is an error naming it.
    pub fn evaluate(
        &self,
        env: &dyn Fn(&str) -> Option<f64>,
    ) -> Result<NumericEquations, AlgebraError> {
        let v = self.values(env, true)?;
        Ok(NumericEquations {
            mass: v.mass,
            stiffness: v.stiffness,
            rhs: v.rhs,
            kinetic: v.kinetic,
            potential: v.potential,
            outputs: v.outputs,
        })
    }

    /// Evaluates M, K, r, T and V with exact rational arithmetic: inputs given as `f64` are
    /// taken at their exact binary values, so the results are exact up to the rounding of
    /// sin and cos, however much the expanded terms cancel.
    pub fn evaluate_exact(
        &self,
        env: &dyn Fn(&str) -> Option<Rational>,
    ) -> Result<ExactEquations, AlgebraError> {
        let v = self.values(env, false)?;
        Ok(ExactEquations {
            mass: v.mass,
            stiffness: v.stiffness,
            rhs: v.rhs,
            kinetic: v.kinetic,
            potential: v.potential,
        })
    }

    /// The shared terms, the named outputs when asked for, then on a mesh the terms of the
    /// element holding the state added on.
    fn values<T: Scalar>(
        &self,
        env: &dyn Fn(&str) -> Option<T>,
        outputs: bool,
    ) -> Result<Values<T>, AlgebraError> {
        let scalar = |e: &Expr| T::eval(e, env);
        let vector =
            |v: &[Expr]| -> Result<Vec<T>, AlgebraError> { v.iter().map(scalar).collect() };
        let matrix = |m: &[Vec<Expr>]| -> Result<Vec<Vec<T>>, AlgebraError> {
            m.iter().map(|row| vector(row)).collect()
        };
        let mut out = Values {
            mass: matrix(&self.mass)?,
            stiffness: matrix(&self.stiffness)?,
            rhs: vector(&self.rhs)?,
            kinetic: scalar(&self.kinetic)?,
            potential: scalar(&self.potential)?,
            outputs: Vec::new(),
        };
        if outputs {
            out.outputs = self
                .outputs
                .iter()
                .map(|(_, e)| scalar(e))
                .collect::<Result<_, _>>()?;
        }
        if let Some(regions) = self.regions() {
            let piece = &regions.pieces[self.element_of(regions, env)?];
            let add = |a: &mut [T], b: Vec<T>| {
                for (x, y) in a.iter_mut().zip(b) {
                    *x = x.plus(&y);
                }
            };
            for (row, extra) in out.mass.iter_mut().zip(matrix(&piece.mass)?) {
                add(row, extra);
            }
            for (row, extra) in out.stiffness.iter_mut().zip(matrix(&piece.stiffness)?) {
                add(row, extra);
            }
            add(&mut out.rhs, vector(&piece.rhs)?);
            out.kinetic = out.kinetic.plus(&scalar(&piece.kinetic)?);
            out.potential = out.potential.plus(&scalar(&piece.potential)?);
        }
        Ok(out)
    }
}
