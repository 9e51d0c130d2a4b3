//! Solving the mass-matrix system exactly.

use crate::algebra::rational::Rational;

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
