//! The equations linearised about one state, for modal analysis and state space.

use crate::algebra::poly::{AlgebraError, Expr};

use super::jacobian::float_matrix;
use super::EquationsOfMotion;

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
    /// Linearises `M q'' + K q - r = 0` about the state in `env`, exactly: `dr/dq` and `dr/dq'`
    /// are the exact Jacobian blocks ([`EquationsOfMotion::rhs_jacobian_block`], with the
    /// element that holds the state added on a mesh), evaluated at the state.
    pub fn linearize(
        &self,
        env: &dyn Fn(&str) -> Option<f64>,
    ) -> Result<Linearization, AlgebraError> {
        let coords = self.time_coordinates();
        let n = coords.len();
        let element = match self.regions() {
            Some(regions) => Some(self.element(regions, env)?),
            None => None,
        };
        let piece = element.and_then(|e| self.regions().map(|r| &r.pieces[e]));
        let sum = |a: &Expr, b: Option<&Expr>| -> Result<f64, AlgebraError> {
            Ok(a.eval(env)? + b.map(|b| b.eval(env)).transpose()?.unwrap_or(0.0))
        };
        // dr/dq and dr/dq' from the exact Jacobian blocks, the element's added to the base's.
        let tangent = |e: Option<usize>| -> Result<[Vec<Vec<f64>>; 2], AlgebraError> {
            match self.rhs_jacobian_block(e) {
                None => Ok([vec![vec![0.0; n]; n], vec![vec![0.0; n]; n]]),
                Some(block) => Ok([
                    float_matrix(&block.rhs_position, env)?,
                    float_matrix(&block.rhs_velocity, env)?,
                ]),
            }
        };
        let [dr_dq, dr_dv] = tangent(None)?;
        let [extra_dq, extra_dv] = match element {
            Some(e) => tangent(Some(e))?,
            None => [vec![vec![0.0; n]; n], vec![vec![0.0; n]; n]],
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
                out.stiffness[i][j] = k - (dr_dq[i][j] + extra_dq[i][j]);
                out.damping[i][j] = -(dr_dv[i][j] + extra_dv[i][j]);
                let q = env(&c.position).ok_or_else(|| AlgebraError::Unbound {
                    name: c.position.to_string(),
                })?;
                residual -= k * q;
            }
            out.residual[i] = residual;
        }
        Ok(out)
    }
}
