//! Euler-Lagrange equations in the seed's form `M(q) q'' + K q = r(q, q', inputs)`.
//!
//! With `p_i = dT/dq'_i`: `M_ij = dp_i/dq'_j` (the Hessian of T in the velocities, symmetric by
//! construction); `K_ij` is the part of `d^2 V / dq_i dq_j` free of every coordinate (the elastic
//! stiffness); and `r_i = Q_i - sum_k dp_i/dq_k q'_k + dT/dq_i - dV/dq_i + sum_j K_ij q_j` is the
//! rest, so that `d/dt p_i - dT/dq_i + dV/dq_i = Q_i` holds exactly.

use crate::algebra::calculus::TimeCoordinate;
use crate::algebra::poly::{Expr, Monomial};

use super::PieceEquations;

/// The Euler-Lagrange terms of one Lagrangian `T - V` with generalized forces `Q`.
pub(super) fn lagrange(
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
    let depends_on_state = |m: &Monomial| {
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
