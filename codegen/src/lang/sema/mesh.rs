//! Meshes: `space x in a..b elements N`, Hermite beam fields on it, evaluation of a field at a
//! coordinate (which makes a term per element) or at a node, integrals element by element and
//! the per-element energy terms of the model.

use crate::algebra::calculus::TimeCoordinate;
use crate::algebra::poly::{AlgebraError, Expr};
use crate::algebra::rational::Rational;
use crate::lang::ast::{Ast, Span};
use crate::lang::parse::{Declaration, Interpolation, Named};

use super::value::{each_piece, fail, plain_add, Checked, Piecewise, Value};
use super::{Context, Model, Regions, Space, SymbolKind};

impl Context {
    /// `space x in lower..upper [elements N]`: a space variable and, with `N`, its mesh
    /// nodes; `elements` locates the `elements N` text. A model may have several (one per
    /// beam), each with its own mesh.
    pub(super) fn declare_space(
        &mut self,
        n: &Named,
        lower: &Ast,
        upper: &Ast,
        elements: Option<Span>,
    ) {
        if self.symbols.contains_key(&n.name) {
            self.declare(n, SymbolKind::Space); // reports the second declaration
            return;
        }
        self.declare(n, SymbolKind::Space);
        let bounds = (self.scalar(lower), self.scalar(upper));
        if let (Some(a), Some(b)) = bounds {
            let mut mesh = None;
            if let (Some(&count), Some(span)) = (self.elements.get(&n.name), elements) {
                let step = (&b - &a).scale(&Rational::new(1, count).unwrap_or(Rational::ONE));
                if step.reciprocal().is_err() {
                    self.error(span, format!("the element length `{step}` must be a monomial such as `l/8` (it divides the local coordinate)"));
                }
                let nodes = (0..=count)
                    .map(|k| &a + &step.scale(&Rational::integer(k)))
                    .collect();
                mesh = Some(nodes);
                if let Some(element) = &mut self.element {
                    // One generic element in place of the mesh: its nodes are symbols.
                    let (start, end) = element.bounds();
                    element.mesh = Some((a, step));
                    self.spaces.push(Space {
                        name: n.name.clone(),
                        lower: start.clone(),
                        upper: end.clone(),
                        mesh: Some(vec![start, end]),
                    });
                    return;
                }
            }
            self.spaces.push(Space {
                name: n.name.clone(),
                lower: a,
                upper: b,
                mesh,
            });
        }
    }

    /// The coordinates of `field w = hermite(x, q)`: deflection `q(2k-1)` and slope `q(2k)` of
    /// each free node `k` of the mesh of `x`.
    pub(super) fn declare_field(
        &mut self,
        w: &Named,
        kind: Interpolation,
        x: &Named,
        prefix: &Named,
        model: &mut Model,
    ) {
        let Some(&n) = self.elements.get(&x.name) else {
            self.error(
                w.span,
                format!(
                    "field `{}` needs a mesh: `space {} in a..b elements N;`",
                    w.name, x.name
                ),
            );
            return;
        };
        if kind == Interpolation::Linear {
            if self.element.is_some() {
                // The generic element has the four coordinates of a Hermite element: a model
                // with a linear field is derived whole (this message stays inside the
                // element analysis).
                self.error(w.span, "a linear field has no generic element");
                return;
            }
            let names: Vec<String> = (1..=n).map(|k| format!("{}{k}", prefix.name)).collect();
            for (k, name) in names.iter().enumerate() {
                let decl = Declaration {
                    name: Named {
                        name: name.clone(),
                        span: prefix.span,
                    },
                    unit: None,
                    doc: Some(format!("value of node {} of `{}`", k + 1, w.name)),
                };
                self.declare_coordinate(name, prefix.span);
                model.coordinates.push(decl);
            }
            self.fields.insert(w.name.clone(), names);
            self.later_lets
                .entry(w.name.clone())
                .or_insert(w.span.start);
            return;
        }
        if let Some(element) = &mut self.element {
            element.fields.push(prefix.name.clone());
            let names = super::element::local_names(&prefix.name);
            self.fields.insert(w.name.clone(), names.to_vec());
            for name in names {
                self.declare_coordinate(&name, prefix.span);
                model.coordinates.push(Declaration {
                    name: Named {
                        name,
                        span: prefix.span,
                    },
                    unit: None,
                    doc: None,
                });
            }
            self.later_lets
                .entry(w.name.clone())
                .or_insert(w.span.start);
            return;
        }
        let names: Vec<String> = (1..=2 * n).map(|k| format!("{}{k}", prefix.name)).collect();
        self.fields.insert(w.name.clone(), names);
        for k in 1..=2 * n {
            let name = format!("{}{k}", prefix.name);
            let what = if k % 2 == 1 { "deflection" } else { "slope" };
            let doc = format!("{what} of node {} of `{}`", (k + 1) / 2, w.name);
            let decl = Declaration {
                name: Named {
                    name: name.clone(),
                    span: prefix.span,
                },
                unit: Some(if k % 2 == 1 { "m" } else { "rad" }.to_string()),
                doc: Some(doc),
            };
            self.declare_coordinate(&name, prefix.span);
            model.coordinates.push(decl);
        }
        self.later_lets
            .entry(w.name.clone())
            .or_insert(w.span.start);
    }

    /// The space variable named `x`, or its diagnostic listing the declared ones.
    pub(super) fn space_named(&self, x: &str, span: Span) -> Checked<Space> {
        if let Some(s) = self.spaces.iter().find(|s| s.name == x) {
            return Ok(s.clone());
        }
        let declared: Vec<String> = self
            .spaces
            .iter()
            .map(|s| format!("`{}`", s.name))
            .collect();
        let declared = if declared.is_empty() {
            "none (`space x in a..b;`)".to_string()
        } else {
            declared.join(", ")
        };
        fail(
            span,
            format!("unknown space variable `{x}`; declared: {declared}"),
        )
    }

    /// `hermite(x, q)`: on element `e` with nodes `x_e`, `x_e + h` and `s = (x - x_e)/h`,
    /// `w = H1 w_e + h H2 s_e + H3 w_e+1 + h H4 s_e+1` with the cubic Hermite polynomials
    /// `H1 = 1 - 3s^2 + 2s^3`, `H2 = s - 2s^2 + s^3`, `H3 = 3s^2 - 2s^3`, `H4 = s^3 - s^2`; node 0
    /// is clamped (`w_0 = s_0 = 0`) and node `k` carries `q(2k-1)`, `q(2k)`.
    pub(super) fn hermite_field(&mut self, w: &Named, x: &Named, prefix: &Named) -> Option<Value> {
        let space = self.report(self.space_named(&x.name, x.span))?;
        // Without `elements N` the field's declaration already reported the missing mesh.
        let nodes = space.mesh?;
        let space = space.name;
        let xs = Expr::symbol(&space);
        let local = self
            .element
            .is_some()
            .then(|| super::element::local_names(&prefix.name));
        let node = |k: usize| -> (Expr, Expr) {
            if let Some(names) = &local {
                (Expr::symbol(&names[2 * k]), Expr::symbol(&names[2 * k + 1]))
            } else if k == 0 {
                (Expr::zero(), Expr::zero())
            } else {
                (
                    Expr::symbol(&format!("{}{}", prefix.name, 2 * k - 1)),
                    Expr::symbol(&format!("{}{}", prefix.name, 2 * k)),
                )
            }
        };
        let mut pieces = Vec::new();
        for e in 0..nodes.len() - 1 {
            let h = &nodes[e + 1] - &nodes[e];
            let local = match (&xs - &nodes[e]).div(&h) {
                Ok(s) => s,
                Err(err) => {
                    self.error(w.span, err.to_string());
                    return None;
                }
            };
            let p = |k: i32| local.pow(k).unwrap_or_default();
            let (s2, s3) = (p(2), p(3));
            let h1 = &(&Expr::int(1) - &s2.scale(&3.into())) + &s3.scale(&2.into());
            let h2 = &(&local - &s2.scale(&2.into())) + &s3;
            let h3 = &s2.scale(&3.into()) - &s3.scale(&2.into());
            let h4 = &s3 - &s2;
            let (w0, t0) = node(e);
            let (w1, t1) = node(e + 1);
            let value =
                &(&(&h1 * &w0) + &(&(&h * &h2) * &t0)) + &(&(&h3 * &w1) + &(&(&h * &h4) * &t1));
            pieces.push(Value::Scalar(value));
        }
        Some(Value::Piecewise(Box::new(Piecewise {
            var: space,
            breaks: nodes,
            base: Value::Scalar(Expr::zero()),
            pieces,
        })))
    }

    /// `linear(x, q)`: on element `e` with nodes `x_e`, `x_e + h` and `s = (x - x_e)/h`,
    /// `u = (1 - s) u_e + s u_e+1`; node 0 is clamped (`u_0 = 0`) and node `k` carries `q(k)`.
    pub(super) fn linear_field(&mut self, x: &Named, prefix: &Named) -> Option<Value> {
        let space = self.report(self.space_named(&x.name, x.span))?;
        let nodes = space.mesh?;
        let xs = Expr::symbol(&space.name);
        let node = |k: usize| match k {
            0 => Expr::zero(),
            k => Expr::symbol(&format!("{}{k}", prefix.name)),
        };
        let mut pieces = Vec::new();
        for e in 0..nodes.len() - 1 {
            let h = &nodes[e + 1] - &nodes[e];
            let local = match (&xs - &nodes[e]).div(&h) {
                Ok(s) => s,
                Err(err) => {
                    self.error(x.span, err.to_string());
                    return None;
                }
            };
            let value = &(&(&Expr::int(1) - &local) * &node(e)) + &(&local * &node(e + 1));
            pieces.push(Value::Scalar(value));
        }
        Some(Value::Piecewise(Box::new(Piecewise {
            var: space.name,
            breaks: nodes,
            base: Value::Scalar(Expr::zero()),
            pieces,
        })))
    }

    /// The energy as a plain part and, when it holds a particle on a mesh, per-element parts
    /// selected by a coordinate.
    #[allow(clippy::type_complexity)]
    pub(super) fn energy(
        &mut self,
        e: &Ast,
        which: &str,
    ) -> Option<(Expr, Option<(usize, Vec<Expr>, Vec<Expr>)>)> {
        let (base, pieces) = match self.eval(e)? {
            Value::Scalar(v) => (v, None),
            Value::Piecewise(p) => {
                let Value::Scalar(base) = p.base else {
                    self.error(e.span, format!("the {which} energy must be a scalar"));
                    return None;
                };
                let coordinate = self.coordinates.iter().position(|c| *c.position == *p.var);
                let Some(coordinate) = coordinate else {
                    self.error(e.span, format!("the {which} energy still depends on the element of `{}`: integrate it over the beam with `integral(...)`", p.var));
                    return None;
                };
                let mut pieces = Vec::new();
                for piece in p.pieces {
                    match piece {
                        Value::Scalar(v) => pieces.push(v),
                        _ => {
                            self.error(e.span, format!("the {which} energy must be a scalar"));
                            return None;
                        }
                    }
                }
                (base, Some((coordinate, p.breaks, pieces)))
            }
            other => {
                self.error(e.span, format!("expected a scalar, found {}", other.kind()));
                return None;
            }
        };
        let all: Vec<&Expr> = std::iter::once(&base)
            .chain(pieces.iter().flat_map(|(_, _, p)| p.iter()))
            .collect();
        for value in all {
            if !self.check_energy(value, e.span, which) {
                return None;
            }
        }
        Some((base, pieces))
    }

    pub(super) fn add_regions(
        &mut self,
        model: &mut Model,
        span: Span,
        coordinate: usize,
        breaks: Vec<Expr>,
        pieces: Vec<Expr>,
        kinetic: bool,
    ) {
        let n = pieces.len();
        let regions = model.regions.get_or_insert_with(|| Regions {
            coordinate,
            breaks: breaks.clone(),
            kinetic: vec![Expr::zero(); n],
            potential: vec![Expr::zero(); n],
        });
        if regions.coordinate != coordinate || regions.breaks != breaks {
            self.error(span, "all per-element energy terms must be selected by the same coordinate on the same mesh");
            return;
        }
        let target = if kinetic {
            &mut regions.kinetic
        } else {
            &mut regions.potential
        };
        for (t, p) in target.iter_mut().zip(&pieces) {
            *t += p;
        }
    }
}

/// `at(field, x, value)`: at a coordinate the result is piecewise in that coordinate (the
/// element holding it is chosen at run time); at a mesh node it is that node's element.
/// `at_coordinate` gives an expression's value at the coordinate (`e` with `p.var` replaced).
pub(super) fn at_piecewise(
    p: Piecewise,
    value: &Expr,
    coordinates: &[TimeCoordinate],
    span: Span,
    at_coordinate: &mut dyn FnMut(&Expr) -> Result<Expr, AlgebraError>,
) -> Checked<Value> {
    let subs = |v: &Value| v.map_at(span, &mut |e| e.subs(&p.var, value));
    if let Some(name) = value.as_symbol() {
        if coordinates.iter().any(|c| *c.position == **name) {
            let base = p.base.map_at(span, &mut *at_coordinate)?;
            let pieces = p
                .pieces
                .iter()
                .map(|piece| piece.map_at(span, &mut *at_coordinate))
                .collect::<Checked<Vec<_>>>()?;
            return Ok(Value::Piecewise(Box::new(Piecewise {
                var: name.to_string(),
                breaks: p.breaks,
                base,
                pieces,
            })));
        }
    }
    if let Some(k) = p.breaks.iter().position(|b| b == value) {
        let element = k.saturating_sub(1).min(p.pieces.len() - 1);
        let base = subs(&p.base)?;
        let piece = subs(&p.pieces[element])?;
        return plain_add(base, piece, span);
    }
    let nodes: Vec<String> = p.breaks.iter().map(|b| format!("`{b}`")).collect();
    fail(
        span,
        format!(
            "cannot tell which element holds `{} = {value}`: use a coordinate or a mesh node ({})",
            p.var,
            nodes.join(", ")
        ),
    )
}

/// The integral over `lo..hi` of a field on the mesh of `x`: the shared part over the whole
/// range, each element's part over its own nodes.
pub(super) fn integrate_mesh(
    p: &Piecewise,
    x: &str,
    lo: &Expr,
    hi: &Expr,
    span: Span,
) -> Checked<Value> {
    let mut total = p.base.map_at(span, &mut |e| e.integrate(x, lo, hi))?;
    let elements: Vec<usize> = (0..p.pieces.len()).collect();
    let parts = each_piece(&elements, &|&e| {
        let (a, b) = (&p.breaks[e], &p.breaks[e + 1]);
        p.pieces[e].map_at(span, &mut |f| f.integrate(x, a, b))
    })?;
    for part in parts {
        total = plain_add(total, part, span)?;
    }
    Ok(total)
}

/// `cumulative(f, x)` of a field on the mesh of `x` from `lo`: the shared part integrated from
/// `lo` to `x`; on element `k` the full integrals of the elements before it (each taken once)
/// plus the integral over `k` from its first node to `x`.
pub(super) fn cumulative_mesh(p: &Piecewise, x: &str, lo: &Expr, span: Span) -> Checked<Value> {
    let upper = Expr::symbol(x);
    let base = p.base.map_at(span, &mut |e| e.integrate(x, lo, &upper))?;
    let elements: Vec<usize> = (0..p.pieces.len()).collect();
    let whole = each_piece(&elements, &|&e| {
        let (a, b) = (&p.breaks[e], &p.breaks[e + 1]);
        p.pieces[e].map_at(span, &mut |f| f.integrate(x, a, b))
    })?;
    let partial = each_piece(&elements, &|&e| {
        p.pieces[e].map_at(span, &mut |f| f.integrate(x, &p.breaks[e], &upper))
    })?;
    let mut before: Option<Value> = None;
    let mut pieces = Vec::with_capacity(partial.len());
    for (part, full) in partial.into_iter().zip(whole) {
        pieces.push(match &before {
            Some(sum) => plain_add(sum.clone(), part, span)?,
            None => part,
        });
        before = Some(match before {
            Some(sum) => plain_add(sum, full, span)?,
            None => full,
        });
    }
    Ok(Value::Piecewise(Box::new(Piecewise {
        var: p.var.clone(),
        breaks: p.breaks.clone(),
        base,
        pieces,
    })))
}
