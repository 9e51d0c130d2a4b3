//! Euler-Lagrange equations in the seed's form `M(q) q'' + K q = r(q, q', inputs)`.
//!
//! With `p_i = dT/dq'_i`: `M_ij = dp_i/dq'_j` (the Hessian of T in the velocities, symmetric by
//! construction); `K_ij` is the part of `d^2 V / dq_i dq_j` free of every coordinate (the elastic
//! stiffness); and `r_i = Q_i - sum_k dp_i/dq_k q'_k + dT/dq_i - dV/dq_i + sum_j K_ij q_j` is the
//! rest, so that `d/dt p_i - dT/dq_i + dV/dq_i = Q_i` holds exactly.

use crate::algebra::calculus::TimeCoordinate;
use crate::algebra::poly::{Expr, Monomial, NameSet};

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
    let (whole_kinetic, whole_potential) = (kinetic, potential);
    // Each derivative the equations take lowers the degree in the truncated symbols by at most
    // one, and M and r take at most two, so the energy terms of degree above `order + 2` in
    // them cannot reach a kept term: dropped before deriving (the quartic terms of a
    // foreshortened beam are most of its energy).
    let early = truncation.map(|(names, order)| {
        let small: Vec<&str> = names.iter().map(|s| s.as_str()).collect();
        let order = order.saturating_add(2);
        (
            kinetic.truncate(&small, order),
            potential.truncate(&small, order),
        )
    });
    let (kinetic, potential) = match &early {
        Some((t, v)) => (t, v),
        None => (kinetic, potential),
    };
    // A coordinate the Lagrangian does not mention has zero rows and columns: a particle's
    // terms on one element touch six of a mesh's hundreds of coordinates, so the work stays
    // proportional to the coordinates involved instead of their square.
    let mut mentioned = kinetic.names();
    mentioned.extend(potential.names());
    let active: Vec<usize> = (0..n)
        .filter(|&i| {
            mentioned.contains(&*coords[i].position) || mentioned.contains(&*coords[i].velocity)
        })
        .collect();
    let velocities: Vec<&str> = active.iter().map(|&i| &*coords[i].velocity).collect();
    let positions: Vec<&str> = active.iter().map(|&i| &*coords[i].position).collect();
    // Every derivative of one expression is taken in one pass over its terms (`gradient`),
    // and only by the coordinates involved: the others are zero.
    let scatter = |values: Vec<Expr>| {
        let mut all = vec![Expr::zero(); n];
        for (&i, v) in active.iter().zip(values) {
            all[i] = v;
        }
        all
    };
    let momenta = scatter(kinetic.gradient(&velocities));
    // The symbols of each momentum and gradient: a derivative by one they do not mention is
    // zero and is not taken (on a mesh each row mentions a few neighbours of hundreds).
    let momentum_symbols: Vec<_> = momenta.iter().map(Expr::names).collect();
    let mut mass = vec![vec![Expr::zero(); n]; n];
    for (a, &i) in active.iter().enumerate() {
        let columns: Vec<usize> = active[a..]
            .iter()
            .copied()
            .filter(|&j| momentum_symbols[i].contains(&*coords[j].velocity))
            .collect();
        let names: Vec<&str> = columns.iter().map(|&j| &*coords[j].velocity).collect();
        for (&j, mij) in columns.iter().zip(momenta[i].gradient(&names)) {
            mass[j][i] = mij.clone();
            mass[i][j] = mij;
        }
    }
    let gradient = scatter(potential.gradient(&positions));
    let gradient_symbols: Vec<_> = gradient.iter().map(Expr::names).collect();
    let state: std::collections::HashSet<&str> = coords
        .iter()
        .flat_map(|c| [&*c.position, &*c.velocity])
        .collect();
    let depends_on_state =
        |m: &Monomial| m.factors().iter().any(|(a, _)| state.contains(&**a.name()));
    let mentioned_positions = |symbols: &NameSet| -> Vec<usize> {
        active
            .iter()
            .copied()
            .filter(|&j| symbols.contains(&*coords[j].position))
            .collect()
    };
    let mut stiffness = vec![vec![Expr::zero(); n]; n];
    for &i in &active {
        let columns = mentioned_positions(&gradient_symbols[i]);
        let names: Vec<&str> = columns.iter().map(|&j| &*coords[j].position).collect();
        for (&j, kij) in columns.iter().zip(gradient[i].gradient(&names)) {
            stiffness[i][j] = kij.filter_terms(|m| !depends_on_state(m));
        }
    }
    let kinetic_gradient = kinetic.gradient(&positions);
    let mut rhs: Vec<Expr> = forces.to_vec();
    for (&i, dt_dqi) in active.iter().zip(&kinetic_gradient) {
        let r = &mut rhs[i];
        let columns = mentioned_positions(&momentum_symbols[i]);
        let names: Vec<&str> = columns.iter().map(|&k| &*coords[k].position).collect();
        for (&k, dp) in columns.iter().zip(momenta[i].gradient(&names)) {
            *r -= &(&dp * &Expr::symbol(&coords[k].velocity));
        }
        *r += dt_dqi;
        *r -= &gradient[i];
        for &j in &active {
            if !stiffness[i][j].is_zero() {
                *r += &(&stiffness[i][j] * &Expr::symbol(&coords[j].position));
            }
        }
    }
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
        kinetic: whole_kinetic.clone(),
        potential: whole_potential.clone(),
    }
}
