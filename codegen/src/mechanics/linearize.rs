//! The equations linearised about one state, for modal analysis and state space.

use crate::algebra::poly::{AlgebraError, Expr};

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
    /// Linearises `M q'' + K q - r = 0` about the state in `env`, exactly: the derivatives of r
    /// are taken symbolically, then evaluated (with the element that holds the state, on a mesh).
    pub fn linearize(
        &self,
        env: &dyn Fn(&str) -> Option<f64>,
    ) -> Result<Linearization, AlgebraError> {
        let coords = self.time_coordinates();
        let n = coords.len();
        let piece = match &self.regions {
            Some(regions) => Some(&regions.pieces[self.element(regions, env)?]),
            None => None,
        };
        let sum = |a: &Expr, b: Option<&Expr>| -> Result<f64, AlgebraError> {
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
