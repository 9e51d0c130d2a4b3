//! `dissipation = EXPR;`: a Rayleigh dissipation function `D(q, q')` of the velocities, such as
//! joint viscous friction `1/2*b*theta_dot^2` or Kelvin-Voigt damping of a beam
//! `integral(1/2*c*d(dt(w), x, 2)^2, x)`. Its generalized forces `-dD/dq'` enter the
//! equations of motion; the power they take out of the system is `q' . dD/dq'`.

use crate::algebra::poly::Expr;
use crate::lang::ast::Ast;

use super::value::Value;
use super::{Context, SymbolKind};

impl Context {
    /// The dissipation function of one item, checked: a scalar of the state and parameters,
    /// every term of which holds a velocity.
    pub(super) fn dissipation(&mut self, e: &Ast) -> Option<Expr> {
        let value = match self.eval(e)? {
            Value::Scalar(v) => v,
            Value::Piecewise(p) => {
                self.error(e.span, format!("the dissipation function still depends on the element of `{}`: integrate it over the beam with `integral(..., {})`", p.var, p.var));
                return None;
            }
            other => {
                self.error(e.span, format!("expected a scalar, found {}", other.kind()));
                return None;
            }
        };
        if !self.check_no_space(&value, e.span, "the dissipation function") {
            return None;
        }
        let input = self
            .symbols
            .iter()
            .find(|(n, (k, _))| *k == SymbolKind::Input && value.depends_on(n))
            .map(|(n, _)| n.clone());
        if let Some(input) = input {
            self.error(e.span, format!("the dissipation function depends on the input `{input}`; inputs enter as generalized forces"));
            return None;
        }
        let velocities: std::collections::HashSet<&str> =
            self.coordinates.iter().map(|c| &*c.velocity).collect();
        let still = value.terms().find(|(m, _)| {
            !m.factors()
                .iter()
                .any(|(a, _)| velocities.contains(&**a.name()))
        });
        if let Some((m, c)) = still {
            let term = Expr::monomial(m.clone(), c.clone());
            self.error(e.span, format!("the dissipation function has the term `{term}` free of every velocity; a Rayleigh function depends on the velocities, e.g. `1/2*b*theta_dot^2`"));
            return None;
        }
        Some(value)
    }
}
