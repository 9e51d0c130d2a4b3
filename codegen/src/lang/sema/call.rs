//! The built-in functions of the model language. To add one: a match arm in
//! [`Context::call`] with its arity message, the name in [`FUNCTIONS`], and a method (or a pure
//! function in [`super::value`]) that computes it; then document it in
//! `docs/model-language.md` and add a `model/fail/` case for its misuse.

use crate::algebra::calculus::Rates;
use crate::algebra::poly::Expr;
use crate::lang::ast::{Ast, Span};
use crate::lang::text::trig;

use super::mesh::{at_piecewise, cumulative_mesh, integrate_mesh};
use super::value::{algebra, cross, dot, Value};
use super::Context;

/// The names of the built-in functions, for the message on an unknown one.
const FUNCTIONS: &str =
    "sin, cos, rot, rot_x, rot_y, rot_z, dot, cross, dt, d, at, integral, cumulative";

impl Context {
    pub(super) fn call(&mut self, name: &str, args: &[Ast], span: Span) -> Option<Value> {
        let arity = |cx: &mut Context, expected: &str| {
            cx.error(
                span,
                format!(
                    "`{name}` takes {expected}, found {} argument(s)",
                    args.len()
                ),
            );
            None
        };
        match (name, args) {
            ("sin" | "cos", [a]) => {
                let inner = self.scalar(a)?;
                self.report(algebra(span, trig(name, &inner).map(Value::Scalar)))
            }
            ("rot", [a]) => self.rotation(a),
            ("rot_x" | "rot_y" | "rot_z", [a]) => self.rotation_about(name, a),
            ("cross", [a, b]) => {
                let (x, y) = (self.eval(a)?, self.eval(b)?);
                self.report(cross(x, y, span))
            }
            ("dot", [a, b]) => {
                let (x, y) = (self.eval(a)?, self.eval(b)?);
                self.report(dot(x, y, span))
            }
            ("dt", [a]) => {
                let v = self.eval(a)?;
                if !self.check_time_derivative(&v, span) {
                    return None;
                }
                let coords = self.coordinates.clone();
                if let Some(point) = &mut self.point {
                    // The values at a particle move with it: the chain rule through them.
                    let r = v.map_at(span, &mut |e| Ok(point.time_derivative(e, &coords)));
                    return self.report(r);
                }
                let rates = Rates::new(&coords);
                self.report(v.map_shared(span, &|e| Ok(e.time_derivative_by(&rates))))
            }
            ("d", [a, var]) | ("d", [a, var, _]) => self.derivative(a, var, args.get(2), span),
            ("d", _) => arity(self, "an expression, a symbol and an optional order"),
            ("at", [a, var, value]) => self.at(a, var, value, span),
            ("integral", [a]) => self.integral_over_space(a, None, span),
            ("integral", [a, x]) => self.integral_over_space(a, Some(x), span),
            ("integral", [a, var, lo, hi]) => {
                let v = self.eval(a)?;
                let var = self.symbol_arg(var, "integral")?;
                let (lo, hi) = (self.scalar(lo)?, self.scalar(hi)?);
                if matches!(&v, Value::Piecewise(p) if p.var == var) {
                    self.error(span, format!("integrate a field on the mesh of `{var}` with `integral(f, {var})` over the whole mesh"));
                    return None;
                }
                self.report(v.map_at(span, &mut |e| e.integrate(&var, &lo, &hi)))
            }
            ("cumulative", [a, x]) => self.cumulative(a, x, span),
            ("cumulative", _) => arity(self, "2 arguments: f and a space variable"),
            ("integral", _) => arity(
                self,
                "1 argument (over the one `space`), 2 (f and a space variable) or 4: f, x, a, b",
            ),
            ("sin" | "cos" | "rot" | "rot_x" | "rot_y" | "rot_z" | "dt", _) => {
                arity(self, "1 argument")
            }
            ("dot" | "cross", _) => arity(self, "2 arguments"),
            ("at", _) => arity(self, "3 arguments: an expression, a symbol and its value"),
            _ => {
                self.error(
                    span,
                    format!("unknown function `{name}`; known: {FUNCTIONS}"),
                );
                None
            }
        }
    }

    /// `rot(a)`, the 2-D rotation matrix `[[cos a, -sin a], [sin a, cos a]]`.
    fn rotation(&mut self, a: &Ast) -> Option<Value> {
        let inner = self.scalar(a)?;
        match Expr::sin_cos_of(&inner) {
            Ok((s, c)) => Some(Value::Matrix(vec![vec![c.clone(), -&s], vec![s, c]])),
            Err(e) => {
                self.error(a.span, e.to_string());
                None
            }
        }
    }

    /// `rot_x(a)`, `rot_y(a)`, `rot_z(a)`: the 3 x 3 rotation by `a` about that axis of a
    /// right-handed frame (`rot_z` is `rot` with the z axis kept).
    fn rotation_about(&mut self, name: &str, a: &Ast) -> Option<Value> {
        let inner = self.scalar(a)?;
        let (s, c) = match Expr::sin_cos_of(&inner) {
            Ok(pair) => pair,
            Err(e) => {
                self.error(a.span, e.to_string());
                return None;
            }
        };
        let (zero, one) = (Expr::zero(), Expr::int(1));
        let rows = match name {
            "rot_x" => [
                [one, zero.clone(), zero.clone()],
                [zero.clone(), c.clone(), -&s],
                [zero, s, c],
            ],
            "rot_y" => [
                [c.clone(), zero.clone(), s.clone()],
                [zero.clone(), one, zero.clone()],
                [-&s, zero, c],
            ],
            _ => [
                [c.clone(), -&s, zero.clone()],
                [s, c, zero.clone()],
                [zero.clone(), zero, one],
            ],
        };
        Some(Value::Matrix(rows.into_iter().map(Vec::from).collect()))
    }

    /// `d(a, var)` and `d(a, var, order)`, the partial derivative.
    fn derivative(&mut self, a: &Ast, var: &Ast, order: Option<&Ast>, span: Span) -> Option<Value> {
        let v = self.eval(a)?;
        let var = self.symbol_arg(var, "d")?;
        let order = match order {
            Some(ast) => {
                let n = self.scalar(ast)?;
                match n
                    .as_constant()
                    .and_then(|q| q.to_i64())
                    .filter(|k| (0..=16).contains(k))
                {
                    Some(k) => k,
                    None => {
                        self.error(
                            ast.span,
                            format!("derivative order `{n}` must be an integer from 0 to 16"),
                        );
                        return None;
                    }
                }
            }
            None => 1,
        };
        if let Some(point) = &mut self.point {
            let r = v.map_at(span, &mut |e| {
                Ok((0..order).fold(e.clone(), |acc, _| point.diff(&acc, &var)))
            });
            return self.report(r);
        }
        self.report(v.map_shared(span, &|e| {
            Ok((0..order).fold(e.clone(), |acc, _| acc.diff(&var)))
        }))
    }

    /// `at(a, var, value)`: `a` with `var` replaced by `value`, per element on a mesh.
    fn at(&mut self, a: &Ast, var: &Ast, value: &Ast, span: Span) -> Option<Value> {
        let v = self.eval(a)?;
        let var = self.symbol_arg(var, "at")?;
        let value_span = value.span;
        let value = self.scalar(value)?;
        // At a coordinate (a particle), the values there are kept as symbols when asked for.
        let moving = value
            .as_symbol()
            .filter(|n| self.coordinates.iter().any(|c| c.position == **n))
            .cloned();
        let coordinates = &self.coordinates;
        let point = self.point.as_mut().zip(moving).map(|(p, at)| {
            p.set_state(coordinates);
            (p, at)
        });
        let result = match (v, point) {
            (Value::Piecewise(p), point) if p.var == var => {
                let mut at: Box<dyn FnMut(&Expr) -> _> = match point {
                    Some((point, at)) => Box::new(move |e: &Expr| point.at(e, &var, &at)),
                    None => Box::new(|e: &Expr| e.subs(&var, &value)),
                };
                at_piecewise(*p, &value, coordinates, value_span, &mut *at)
            }
            (v, Some((point, at))) => v.map_at(span, &mut |e| point.at(e, &var, &at)),
            (v, None) => v.map_at(span, &mut |e| e.subs(&var, &value)),
        };
        self.report(result)
    }

    /// `integral(a, x)` over the range of the space variable `x`, element by element on its
    /// mesh; `integral(a)` over the model's one space.
    fn integral_over_space(&mut self, a: &Ast, x: Option<&Ast>, span: Span) -> Option<Value> {
        let space = match x {
            Some(x) => {
                let name = self.symbol_arg(x, "integral")?;
                self.report(self.space_named(&name, x.span))?
            }
            None => match self.spaces.as_slice() {
                [one] => one.clone(),
                [] => {
                    self.error(span, "`integral(f)` needs a `space NAME in A..B;` declaration (or write `integral(f, x, a, b)`)");
                    return None;
                }
                several => {
                    let names: Vec<String> =
                        several.iter().map(|s| format!("`{}`", s.name)).collect();
                    let first = &several[0].name;
                    self.error(span, format!("`integral(f)` is ambiguous: the model has the spaces {}; name one, e.g. `integral(f, {first})`", names.join(", ")));
                    return None;
                }
            },
        };
        let (x, lo, hi) = (space.name, space.lower, space.upper);
        let result = match self.eval(a)? {
            Value::Piecewise(p) if p.var == x => integrate_mesh(&p, &x, &lo, &hi, span),
            Value::Piecewise(p) if self.spaces.iter().any(|s| s.name == p.var) => {
                self.error(span, format!("the integrand is a field on the mesh of `{}`; integrate it with `integral(f, {})`", p.var, p.var));
                return None;
            }
            v => v.map_at(span, &mut |e| e.integrate(&x, &lo, &hi)),
        };
        let result = match &self.element {
            // Marks the terms of one element's integral, apart from the rest of the energy.
            Some(_) => {
                result.and_then(|v| v.map_at(span, &mut |e| Ok(e * &super::element::marker())))
            }
            None => result,
        };
        self.report(result)
    }

    /// `cumulative(a, x)`: the integral of `a` over the space of `x` from its lower end to `x`,
    /// element by element on its mesh (on element `k` the full integrals over the elements
    /// before it plus the partial one on `k`).
    fn cumulative(&mut self, a: &Ast, x: &Ast, span: Span) -> Option<Value> {
        let name = self.symbol_arg(x, "cumulative")?;
        let space = self.report(self.space_named(&name, x.span))?;
        if self.element.is_some() && space.mesh.is_some() {
            // One generic element does not see the elements before it: a model that reads
            // them is derived whole (this message stays inside the element analysis).
            self.error(span, "`cumulative` reads the elements before each one");
            return None;
        }
        let result = match self.eval(a)? {
            Value::Piecewise(p) if p.var == name => cumulative_mesh(&p, &name, &space.lower, span),
            Value::Piecewise(p) => {
                self.error(span, format!("the integrand is piecewise in `{}`, not on the mesh of `{name}`: `cumulative` integrates along a space", p.var));
                return None;
            }
            v => {
                let upper = Expr::symbol(&name);
                v.map_at(span, &mut |e| e.integrate(&name, &space.lower, &upper))
            }
        };
        self.report(result)
    }

    /// A function argument that must be a plain symbol, such as the variable of `d`.
    fn symbol_arg(&mut self, arg: &Ast, function: &str) -> Option<String> {
        let value = self.scalar(arg)?;
        match value.as_symbol() {
            Some(n) => Some(n.to_string()),
            None => {
                self.error(
                    arg.span,
                    format!("`{function}` needs a symbol here, found `{value}`"),
                );
                None
            }
        }
    }
}
