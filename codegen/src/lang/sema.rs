//! Meaning of a parsed model: names resolved, local definitions evaluated, energies integrated,
//! every problem reported with its location.

use std::collections::BTreeMap;

use crate::algebra::calculus::TimeCoordinate;
use crate::algebra::poly::{AlgebraError, Expr};
use crate::lang::ast::{Ast, AstKind, BinOp, Pos, Span};
use crate::lang::diagnostic::{Diagnostic, Diagnostics};
use crate::lang::parse::{Declaration, Item, ModelFile, Named};
use crate::lang::text::{integer_exponent, trig};

/// A model with its energies and forces in exact form, ready for the Euler-Lagrange derivation.
#[derive(Clone, Debug, PartialEq)]
pub struct Model {
    /// The name after `model`.
    pub name: String,
    /// The file's `//!` documentation.
    pub doc: Option<String>,
    /// Parameters in declaration order.
    pub parameters: Vec<Declaration>,
    /// Generalized coordinates in declaration order.
    pub coordinates: Vec<Declaration>,
    /// Inputs, each with the index of the coordinate its generalized force acts on.
    pub inputs: Vec<(Declaration, usize)>,
    /// Kinetic energy T(q, q').
    pub kinetic: Expr,
    /// Potential energy V(q).
    pub potential: Expr,
    /// Generalized force on each coordinate (inputs and `force` items).
    pub forces: Vec<Expr>,
    /// Named outputs.
    pub outputs: Vec<(Declaration, Expr)>,
    /// Coordinates and the highest total degree in them kept in the equations.
    pub truncation: Option<(Vec<String>, i32)>,
    /// Energy terms that hold only while a coordinate lies in one element of the mesh (a
    /// particle at `x = u` on a multi-element beam), added to `kinetic` and `potential`.
    pub regions: Option<Regions>,
}

/// Energies that depend on which mesh element holds a coordinate.
///
/// While `breaks[e] <= q[coordinate] <= breaks[e + 1]`, the model's energies are
/// `kinetic + pieces_kinetic[e]` and `potential + pieces_potential[e]`.
#[derive(Clone, Debug, PartialEq)]
pub struct Regions {
    /// Index of the coordinate that selects the element (e.g. the particle position `u`).
    pub coordinate: usize,
    /// The mesh nodes, `N + 1` of them, increasing.
    pub breaks: Vec<Expr>,
    /// Kinetic energy added in each element.
    pub kinetic: Vec<Expr>,
    /// Potential energy added in each element.
    pub potential: Vec<Expr>,
}

impl Model {
    /// The time coordinates with their `_dot` and `_ddot` symbols.
    pub fn time_coordinates(&self) -> Vec<TimeCoordinate> {
        self.coordinates
            .iter()
            .map(|c| TimeCoordinate::named(&c.name.name))
            .collect()
    }

    /// Parses and checks a model's text.
    pub fn from_source(text: &str) -> Result<Model, Diagnostics> {
        let file = ModelFile::parse(text)?;
        Model::from_file(&file)
    }

    /// Checks a parsed file, collecting every error.
    pub fn from_file(file: &ModelFile) -> Result<Model, Diagnostics> {
        let mut cx = Context::default();
        let model = cx.build(file);
        if cx.errors.is_empty() {
            Ok(model)
        } else {
            Err(Diagnostics { items: cx.errors })
        }
    }
}

/// The value of an expression in the model language.
#[derive(Clone, Debug, PartialEq)]
enum Value {
    Scalar(Expr),
    Vector(Vec<Expr>),
    Matrix(Vec<Vec<Expr>>),
    /// `base + pieces[e]` on element `e` of a mesh in `var`; base and pieces are never
    /// piecewise themselves. Keeping the common part in `base` keeps a beam's energy out of the
    /// per-element copies when a particle term is added to it.
    Piecewise(Box<Piecewise>),
}

#[derive(Clone, Debug, PartialEq)]
struct Piecewise {
    var: String,
    breaks: Vec<Expr>,
    base: Value,
    pieces: Vec<Value>,
}

impl Piecewise {
    fn same_mesh(&self, other: &Piecewise) -> bool {
        self.var == other.var && self.breaks == other.breaks
    }
}

impl Value {
    fn kind(&self) -> &'static str {
        match self {
            Value::Scalar(_) => "a scalar",
            Value::Vector(_) => "a vector",
            Value::Matrix(_) => "a matrix",
            Value::Piecewise(p) => match p.base {
                Value::Scalar(_) => "a piecewise scalar",
                Value::Vector(_) => "a piecewise vector",
                _ => "a piecewise matrix",
            },
        }
    }

    fn map(
        &self,
        f: &mut dyn FnMut(&Expr) -> Result<Expr, AlgebraError>,
    ) -> Result<Value, AlgebraError> {
        Ok(match self {
            Value::Piecewise(p) => Value::Piecewise(Box::new(Piecewise {
                var: p.var.clone(),
                breaks: p.breaks.clone(),
                base: p.base.map(f)?,
                pieces: p
                    .pieces
                    .iter()
                    .map(|v| v.map(f))
                    .collect::<Result<_, _>>()?,
            })),
            Value::Scalar(e) => Value::Scalar(f(e)?),
            Value::Vector(v) => Value::Vector(v.iter().map(&mut *f).collect::<Result<_, _>>()?),
            Value::Matrix(m) => Value::Matrix(
                m.iter()
                    .map(|row| row.iter().map(&mut *f).collect::<Result<_, _>>())
                    .collect::<Result<_, _>>()?,
            ),
        })
    }
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum SymbolKind {
    Parameter,
    Coordinate,
    Velocity,
    Input,
    Space,
}

#[derive(Default)]
struct Context {
    errors: Vec<Diagnostic>,
    symbols: BTreeMap<String, (SymbolKind, Span)>,
    lets: BTreeMap<String, Option<Value>>,
    later_lets: BTreeMap<String, Pos>,
    coordinates: Vec<TimeCoordinate>,
    space: Option<(String, Expr, Expr)>,
    /// Mesh nodes of the space variable, when it has `elements N`.
    mesh: Option<Vec<Expr>>,
    /// Elements declared on the space item (known in the first pass).
    elements: Option<i64>,
}

const FUNCTIONS: &str = "sin, cos, rot, dot, dt, d, at, integral";

/// The largest mesh a model may declare.
const MAX_ELEMENTS: i64 = 256;

impl Context {
    fn error(&mut self, span: Span, message: impl Into<String>) {
        self.errors.push(Diagnostic::new(span, message));
    }

    fn declare(&mut self, name: &Named, kind: SymbolKind) {
        if let Some((_, previous)) = self.symbols.get(&name.name) {
            let line = previous.start.line;
            self.error(
                name.span,
                format!("`{}` is declared twice (first on line {line})", name.name),
            );
            return;
        }
        self.symbols.insert(name.name.clone(), (kind, name.span));
    }

    fn build(&mut self, file: &ModelFile) -> Model {
        let mut model = Model {
            name: String::new(),
            doc: file.doc.clone(),
            parameters: Vec::new(),
            coordinates: Vec::new(),
            inputs: Vec::new(),
            kinetic: Expr::zero(),
            potential: Expr::zero(),
            forces: Vec::new(),
            outputs: Vec::new(),
            truncation: None,
            regions: None,
        };
        for item in &file.items {
            if let Item::Space(_, _, _, Some((n, span))) = item {
                if (1..=MAX_ELEMENTS).contains(n) {
                    self.elements = Some(*n);
                } else {
                    self.error(
                        *span,
                        format!("`elements {n}`: a mesh has 1 to {MAX_ELEMENTS} elements"),
                    );
                }
            }
        }
        // Declarations first, so expressions may use any declared symbol wherever it is written.
        for item in &file.items {
            match item {
                Item::Model(n) if model.name.is_empty() => model.name = n.name.clone(),
                Item::Model(n) => self.error(
                    n.span,
                    format!("a file declares one model; `{}` is a second", n.name),
                ),
                Item::Param(d) => {
                    self.declare(&d.name, SymbolKind::Parameter);
                    model.parameters.push(d.clone());
                }
                Item::Coord(d) => {
                    self.declare(&d.name, SymbolKind::Coordinate);
                    let velocity = Named {
                        name: format!("{}_dot", d.name.name),
                        span: d.name.span,
                    };
                    self.declare(&velocity, SymbolKind::Velocity);
                    self.coordinates.push(TimeCoordinate::named(&d.name.name));
                    model.coordinates.push(d.clone());
                }
                Item::Field(w, _, prefix) => {
                    let n = match self.elements {
                        Some(n) => n,
                        None => {
                            self.error(
                                w.span,
                                format!(
                                    "field `{}` needs a mesh: `space x in a..b elements N;`",
                                    w.name
                                ),
                            );
                            continue;
                        }
                    };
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
                        self.declare(&decl.name, SymbolKind::Coordinate);
                        let velocity = Named {
                            name: format!("{name}_dot"),
                            span: prefix.span,
                        };
                        self.declare(&velocity, SymbolKind::Velocity);
                        self.coordinates.push(TimeCoordinate::named(&name));
                        model.coordinates.push(decl);
                    }
                    self.later_lets
                        .entry(w.name.clone())
                        .or_insert(w.span.start);
                }
                Item::Let(n, _) => {
                    self.later_lets
                        .entry(n.name.clone())
                        .or_insert(n.span.start);
                }
                _ => {}
            }
        }
        if model.name.is_empty() {
            self.error(Span::default(), "missing `model NAME;`");
        }
        if model.coordinates.is_empty() {
            self.error(
                Span::default(),
                "the model declares no coordinates (`coord NAME;`)",
            );
        }
        model.forces = vec![Expr::zero(); model.coordinates.len()];
        for item in &file.items {
            match item {
                Item::Input(d, on) => {
                    self.declare(&d.name, SymbolKind::Input);
                    match self.coordinate_index(on) {
                        Some(i) => {
                            model.forces[i] += &Expr::symbol(&d.name.name);
                            model.inputs.push((d.clone(), i));
                        }
                        None => self.unknown_coordinate(on),
                    }
                }
                Item::Space(n, lower, upper, elements) => {
                    if self.space.is_some() {
                        self.error(n.span, "a model has one `space` variable");
                        continue;
                    }
                    self.declare(n, SymbolKind::Space);
                    let bounds = (self.scalar(lower), self.scalar(upper));
                    if let (Some(a), Some(b)) = bounds {
                        if let (Some(count), Some((_, span))) = (self.elements, elements) {
                            let step = (&b - &a).scale(
                                &crate::algebra::rational::Rational::new(1, count)
                                    .unwrap_or(crate::algebra::rational::Rational::ONE),
                            );
                            if step.reciprocal().is_err() {
                                self.error(*span, format!("the element length `{step}` must be a monomial such as `l/8` (it divides the local coordinate)"));
                            }
                            let nodes = (0..=count)
                                .map(|k| {
                                    &a + &step
                                        .scale(&crate::algebra::rational::Rational::integer(k))
                                })
                                .collect();
                            self.mesh = Some(nodes);
                        }
                        self.space = Some((n.name.clone(), a, b));
                    }
                }
                _ => {}
            }
        }
        for item in &file.items {
            match item {
                Item::Field(w, x, prefix) => {
                    self.later_lets.remove(&w.name);
                    let field = self.hermite_field(w, x, prefix);
                    self.lets.insert(w.name.clone(), field);
                }
                Item::Let(n, value) => {
                    if self.symbols.contains_key(&n.name) || self.lets.contains_key(&n.name) {
                        self.error(n.span, format!("`{}` is already defined", n.name));
                        continue;
                    }
                    self.later_lets.remove(&n.name);
                    let v = self.eval(value);
                    self.lets.insert(n.name.clone(), v);
                }
                Item::Kinetic(e) | Item::Potential(e) => {
                    let kinetic = matches!(item, Item::Kinetic(_));
                    let which = if kinetic { "kinetic" } else { "potential" };
                    if let Some((base, pieces)) = self.energy(e, which) {
                        if kinetic {
                            model.kinetic += &base;
                        } else {
                            model.potential += &base;
                        }
                        if let Some((coordinate, breaks, pieces)) = pieces {
                            self.add_regions(
                                &mut model, e.span, coordinate, breaks, pieces, kinetic,
                            );
                        }
                    }
                }
                Item::Force(on, e) => {
                    let value = self.scalar(e);
                    match (self.coordinate_index(on), value) {
                        (Some(i), Some(f)) => model.forces[i] += &f,
                        (None, _) => self.unknown_coordinate(on),
                        _ => {}
                    }
                }
                Item::Output(d, e) => {
                    if let Some(value) = self.scalar(e) {
                        self.check_no_space(&value, e.span, "an output");
                        model.outputs.push((d.clone(), value));
                    }
                }
                Item::Truncate(names, order, span) => {
                    for n in names {
                        if self.coordinate_index(n).is_none() {
                            self.unknown_coordinate(n);
                        }
                    }
                    if *order < 0 {
                        self.error(*span, "the truncation order must be 0 or more");
                    }
                    model.truncation =
                        Some((names.iter().map(|n| n.name.clone()).collect(), *order));
                }
                _ => {}
            }
        }
        model
    }

    fn coordinate_index(&self, n: &Named) -> Option<usize> {
        self.coordinates.iter().position(|c| *c.position == *n.name)
    }

    fn unknown_coordinate(&mut self, n: &Named) {
        let declared: Vec<String> = self
            .coordinates
            .iter()
            .map(|c| format!("`{}`", c.position))
            .collect();
        self.error(
            n.span,
            format!(
                "unknown coordinate `{}`; declared: {}",
                n.name,
                declared.join(", ")
            ),
        );
    }

    fn check_no_space(&mut self, value: &Expr, span: Span, what: &str) -> bool {
        if let Some((x, _, _)) = &self.space {
            if value.depends_on(x) {
                let x = x.clone();
                self.error(span, format!("{what} still depends on `{x}`: integrate it over the beam with `integral(...)` or evaluate it with `at(..., {x}, value)`"));
                return false;
            }
        }
        true
    }

    /// The energy as a plain part and, when it holds a particle on a mesh, per-element parts
    /// selected by a coordinate.
    #[allow(clippy::type_complexity)]
    fn energy(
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

    fn check_energy(&mut self, value: &Expr, span: Span, which: &str) -> bool {
        if !self.check_no_space(value, span, &format!("the {which} energy")) {
            return false;
        }
        let inputs: Vec<String> = self
            .symbols
            .iter()
            .filter(|(_, (k, _))| *k == SymbolKind::Input)
            .map(|(n, _)| n.clone())
            .collect();
        if let Some(input) = inputs.iter().find(|i| value.depends_on(i)) {
            self.error(span, format!("the {which} energy depends on the input `{input}`; inputs enter as generalized forces"));
            return false;
        }
        if which == "potential" {
            if let Some(v) = self
                .coordinates
                .iter()
                .find(|c| value.depends_on(&c.velocity))
            {
                let v = v.velocity.clone();
                self.error(
                    span,
                    format!("the potential energy depends on the velocity `{v}`"),
                );
                return false;
            }
        }
        true
    }

    fn add_regions(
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

    /// `hermite(x, q)`: on element `e` with nodes `x_e`, `x_e + h` and `s = (x - x_e)/h`,
    /// `w = H1 w_e + h H2 s_e + H3 w_e+1 + h H4 s_e+1` with the cubic Hermite polynomials
    /// `H1 = 1 - 3s^2 + 2s^3`, `H2 = s - 2s^2 + s^3`, `H3 = 3s^2 - 2s^3`, `H4 = s^3 - s^2`; node 0
    /// is clamped (`w_0 = s_0 = 0`) and node `k` carries `q(2k-1)`, `q(2k)`.
    fn hermite_field(&mut self, w: &Named, x: &Named, prefix: &Named) -> Option<Value> {
        let Some((space, _, _)) = self.space.clone() else {
            self.error(
                x.span,
                format!(
                    "field `{}` needs `space {} in a..b elements N;`",
                    w.name, x.name
                ),
            );
            return None;
        };
        if space != x.name {
            self.error(
                x.span,
                format!("unknown space variable `{}`; declared: `{space}`", x.name),
            );
            return None;
        }
        let nodes = self.mesh.clone()?;
        let xs = Expr::symbol(&space);
        let node = |k: usize| -> (Expr, Expr) {
            if k == 0 {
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

    fn scalar(&mut self, ast: &Ast) -> Option<Expr> {
        match self.eval(ast)? {
            Value::Scalar(e) => Some(e),
            other => {
                self.error(
                    ast.span,
                    format!("expected a scalar, found {}", other.kind()),
                );
                None
            }
        }
    }

    fn algebra(&mut self, span: Span, r: Result<Value, AlgebraError>) -> Option<Value> {
        r.map_err(|e| self.error(span, e.to_string())).ok()
    }

    fn eval(&mut self, ast: &Ast) -> Option<Value> {
        match &ast.kind {
            AstKind::Number(q) => Some(Value::Scalar(Expr::constant(q.clone()))),
            AstKind::Name(n) => self.name(n, ast.span),
            AstKind::Neg(a) => {
                let v = self.eval(a)?;
                self.algebra(ast.span, v.map(&mut |e| Ok(-e)))
            }
            AstKind::Binary(op, a, b) => {
                let (lhs, rhs) = (self.eval(a), self.eval(b));
                let (lhs, rhs) = (lhs?, rhs?);
                self.binary(*op, lhs, rhs, ast, b.span)
            }
            AstKind::Vector(items) => {
                let values: Vec<Option<Value>> = items.iter().map(|i| self.eval(i)).collect();
                let values = values.into_iter().collect::<Option<Vec<_>>>()?;
                self.vector(values, ast.span)
            }
            AstKind::Index(v, i) => {
                let vector = self.eval(v)?;
                let index = self.scalar(i)?;
                if let Value::Piecewise(p) = vector {
                    let k = index.as_constant().and_then(|q| q.to_i64());
                    let pick = |v: &Value| match (v, k) {
                        (Value::Vector(items), Some(k)) if k >= 0 && (k as usize) < items.len() => {
                            Some(Value::Scalar(items[k as usize].clone()))
                        }
                        _ => None,
                    };
                    let base = pick(&p.base);
                    let pieces: Option<Vec<Value>> = p.pieces.iter().map(pick).collect();
                    return match (base, pieces) {
                        (Some(base), Some(pieces)) => {
                            Some(Value::Piecewise(Box::new(Piecewise { base, pieces, ..*p })))
                        }
                        _ => {
                            self.error(
                                i.span,
                                format!(
                                    "index `{index}` does not select a component of {}",
                                    p.base.kind()
                                ),
                            );
                            None
                        }
                    };
                }
                let k = index.as_constant().and_then(|q| q.to_i64());
                match (vector, k) {
                    (Value::Vector(items), Some(k)) if k >= 0 && (k as usize) < items.len() => {
                        Some(Value::Scalar(items[k as usize].clone()))
                    }
                    (Value::Vector(items), _) => {
                        self.error(i.span, format!("index `{index}` out of range: the vector has {} components, counted from 0", items.len()));
                        None
                    }
                    (other, _) => {
                        self.error(
                            v.span,
                            format!("only vectors can be indexed, found {}", other.kind()),
                        );
                        None
                    }
                }
            }
            AstKind::Call(name, args) => self.call(name, args, ast.span),
        }
    }

    fn name(&mut self, n: &str, span: Span) -> Option<Value> {
        if self.symbols.contains_key(n) {
            return Some(Value::Scalar(Expr::symbol(n)));
        }
        match self.lets.get(n) {
            Some(Some(v)) => return Some(v.clone()),
            Some(None) => return None, // its definition already failed and was reported
            None => {}
        }
        if let Some(pos) = self.later_lets.get(n) {
            let line = pos.line;
            self.error(
                span,
                format!("`{n}` is used before its definition on line {line}"),
            );
            return None;
        }
        let known: Vec<&str> = self
            .symbols
            .keys()
            .chain(self.lets.keys())
            .map(|s| s.as_str())
            .collect();
        let close: Vec<String> = known
            .iter()
            .filter(|k| edit_distance(k, n) <= 2)
            .map(|k| format!("`{k}`"))
            .collect();
        let hint = if close.is_empty() {
            let all: Vec<String> = known.iter().map(|k| format!("`{k}`")).collect();
            format!("defined: {}", all.join(", "))
        } else {
            format!("did you mean {}?", close.join(" or "))
        };
        self.error(span, format!("unknown name `{n}`; {hint}"));
        None
    }

    /// A vector literal; components that are fields on a mesh make the vector piecewise.
    fn vector(&mut self, values: Vec<Value>, span: Span) -> Option<Value> {
        let mesh = values.iter().find_map(|v| match v {
            Value::Piecewise(p) => Some((p.var.clone(), p.breaks.clone(), p.pieces.len())),
            _ => None,
        });
        let scalar = |cx: &mut Context, v: &Value| match v {
            Value::Scalar(e) => Some(e.clone()),
            other => {
                cx.error(
                    span,
                    format!("vector components must be scalars, found {}", other.kind()),
                );
                None
            }
        };
        let Some((var, breaks, n)) = mesh else {
            let items: Option<Vec<Expr>> = values.iter().map(|v| scalar(self, v)).collect();
            return items.map(Value::Vector);
        };
        let mut base = Vec::new();
        let mut pieces = vec![Vec::new(); n];
        for v in &values {
            match v {
                Value::Piecewise(p) if p.var == var && p.breaks == breaks => {
                    base.push(scalar(self, &p.base)?);
                    for (e, piece) in p.pieces.iter().enumerate() {
                        pieces[e].push(scalar(self, piece)?);
                    }
                }
                Value::Piecewise(_) => {
                    self.error(span, "vector components are piecewise on different meshes");
                    return None;
                }
                plain => {
                    base.push(scalar(self, plain)?);
                    pieces.iter_mut().for_each(|p| p.push(Expr::zero()));
                }
            }
        }
        Some(Value::Piecewise(Box::new(Piecewise {
            var,
            breaks,
            base: Value::Vector(base),
            pieces: pieces.into_iter().map(Value::Vector).collect(),
        })))
    }

    /// A bilinear operation (product, dot product) where an operand is piecewise:
    /// `(a + p_e)(b + q_e) = ab + (a q_e + p_e b + p_e q_e)`.
    fn bilinear(
        &mut self,
        lhs: Value,
        rhs: Value,
        span: Span,
        f: &mut dyn FnMut(&mut Context, Value, Value) -> Option<Value>,
    ) -> Option<Value> {
        let add = |cx: &mut Context, a: Value, b: Value| cx.plain_add(a, b, span);
        match (lhs, rhs) {
            (Value::Piecewise(p), Value::Piecewise(q)) => {
                if !p.same_mesh(&q) {
                    self.error(
                        span,
                        format!(
                            "cannot combine values piecewise in `{}` and in `{}`",
                            p.var, q.var
                        ),
                    );
                    return None;
                }
                let base = f(self, p.base.clone(), q.base.clone())?;
                let mut pieces = Vec::new();
                for (pe, qe) in p.pieces.iter().zip(&q.pieces) {
                    let a = f(self, p.base.clone(), qe.clone())?;
                    let b = f(self, pe.clone(), q.base.clone())?;
                    let c = f(self, pe.clone(), qe.clone())?;
                    let ab = add(self, a, b)?;
                    pieces.push(add(self, ab, c)?);
                }
                Some(Value::Piecewise(Box::new(Piecewise { base, pieces, ..*p })))
            }
            (Value::Piecewise(p), b) => {
                let base = f(self, p.base.clone(), b.clone())?;
                let pieces = p
                    .pieces
                    .iter()
                    .map(|pe| f(self, pe.clone(), b.clone()))
                    .collect::<Option<Vec<_>>>()?;
                Some(Value::Piecewise(Box::new(Piecewise { base, pieces, ..*p })))
            }
            (a, Value::Piecewise(q)) => {
                let base = f(self, a.clone(), q.base.clone())?;
                let pieces = q
                    .pieces
                    .iter()
                    .map(|qe| f(self, a.clone(), qe.clone()))
                    .collect::<Option<Vec<_>>>()?;
                Some(Value::Piecewise(Box::new(Piecewise { base, pieces, ..*q })))
            }
            (a, b) => f(self, a, b),
        }
    }

    fn plain_add(&mut self, a: Value, b: Value, span: Span) -> Option<Value> {
        let ast = Ast {
            kind: AstKind::Number(crate::algebra::rational::Rational::ZERO),
            span,
        };
        self.binary(BinOp::Add, a, b, &ast, span)
    }

    fn binary_piecewise(
        &mut self,
        op: BinOp,
        lhs: Value,
        rhs: Value,
        ast: &Ast,
        rhs_span: Span,
    ) -> Option<Value> {
        match op {
            BinOp::Mul => self.bilinear(lhs, rhs, ast.span, &mut |cx, a, b| {
                cx.binary(BinOp::Mul, a, b, ast, rhs_span)
            }),
            BinOp::Add | BinOp::Sub => {
                let sign = |cx: &mut Context, v: Value| {
                    if op == BinOp::Sub {
                        cx.algebra(ast.span, v.map(&mut |e| Ok(-e)))
                    } else {
                        Some(v)
                    }
                };
                match (lhs, rhs) {
                    (Value::Piecewise(p), Value::Piecewise(q)) if p.same_mesh(&q) => {
                        let base =
                            self.binary(op, p.base.clone(), q.base.clone(), ast, rhs_span)?;
                        let mut pieces = Vec::new();
                        for (pe, qe) in p.pieces.iter().zip(&q.pieces) {
                            pieces.push(self.binary(op, pe.clone(), qe.clone(), ast, rhs_span)?);
                        }
                        Some(Value::Piecewise(Box::new(Piecewise { base, pieces, ..*p })))
                    }
                    (Value::Piecewise(p), Value::Piecewise(q)) => {
                        self.error(
                            ast.span,
                            format!(
                                "cannot combine values piecewise in `{}` and in `{}`",
                                p.var, q.var
                            ),
                        );
                        None
                    }
                    (Value::Piecewise(p), b) => {
                        let base = self.binary(op, p.base.clone(), b, ast, rhs_span)?;
                        Some(Value::Piecewise(Box::new(Piecewise { base, ..*p })))
                    }
                    (a, Value::Piecewise(q)) => {
                        let base = self.binary(op, a, q.base.clone(), ast, rhs_span)?;
                        let pieces = q
                            .pieces
                            .iter()
                            .map(|qe| sign(self, qe.clone()))
                            .collect::<Option<Vec<_>>>()?;
                        Some(Value::Piecewise(Box::new(Piecewise { base, pieces, ..*q })))
                    }
                    (a, b) => self.binary(op, a, b, ast, rhs_span),
                }
            }
            BinOp::Div => match (lhs, rhs) {
                (Value::Piecewise(p), d @ Value::Scalar(_)) => {
                    let base = self.binary(op, p.base.clone(), d.clone(), ast, rhs_span)?;
                    let pieces = p
                        .pieces
                        .iter()
                        .map(|pe| self.binary(op, pe.clone(), d.clone(), ast, rhs_span))
                        .collect::<Option<Vec<_>>>()?;
                    Some(Value::Piecewise(Box::new(Piecewise { base, pieces, ..*p })))
                }
                _ => {
                    self.error(
                        rhs_span,
                        "cannot divide by a piecewise value (a field on the mesh)",
                    );
                    None
                }
            },
            BinOp::Pow => {
                let n = match &rhs {
                    Value::Scalar(e) => e
                        .as_constant()
                        .and_then(|q| q.to_i64())
                        .filter(|n| (0..=16).contains(n)),
                    _ => None,
                };
                let Some(n) = n else {
                    self.error(
                        rhs_span,
                        "a piecewise value can only be raised to a constant power from 0 to 16",
                    );
                    return None;
                };
                let mut result = Value::Scalar(Expr::int(1));
                for _ in 0..n {
                    result = self.bilinear(result, lhs.clone(), ast.span, &mut |cx, a, b| {
                        cx.binary(BinOp::Mul, a, b, ast, rhs_span)
                    })?;
                }
                Some(result)
            }
        }
    }

    fn binary(
        &mut self,
        op: BinOp,
        lhs: Value,
        rhs: Value,
        ast: &Ast,
        rhs_span: Span,
    ) -> Option<Value> {
        use Value::*;
        if matches!(lhs, Piecewise(_)) || matches!(rhs, Piecewise(_)) {
            return self.binary_piecewise(op, lhs, rhs, ast, rhs_span);
        }
        let mismatch = |cx: &mut Context, l: &Value, r: &Value| {
            let symbol = match op {
                BinOp::Add => "+",
                BinOp::Sub => "-",
                BinOp::Mul => "*",
                BinOp::Div => "/",
                BinOp::Pow => "^",
            };
            cx.error(
                ast.span,
                format!("cannot apply `{symbol}` to {} and {}", l.kind(), r.kind()),
            );
            None
        };
        match (op, &lhs, &rhs) {
            (BinOp::Add | BinOp::Sub, Scalar(a), Scalar(b)) => {
                Some(Scalar(if op == BinOp::Add { a + b } else { a - b }))
            }
            (BinOp::Add | BinOp::Sub, Vector(a), Vector(b)) if a.len() == b.len() => Some(Vector(
                a.iter()
                    .zip(b)
                    .map(|(x, y)| if op == BinOp::Add { x + y } else { x - y })
                    .collect(),
            )),
            (BinOp::Mul, Scalar(s), other) | (BinOp::Mul, other, Scalar(s)) => {
                self.algebra(ast.span, other.map(&mut |e| Ok(s * e)))
            }
            (BinOp::Mul, Matrix(m), Vector(v)) if m.iter().all(|row| row.len() == v.len()) => {
                Some(Vector(
                    m.iter()
                        .map(|row| row.iter().zip(v).map(|(a, b)| a * b).sum())
                        .collect(),
                ))
            }
            (BinOp::Mul, Matrix(a), Matrix(b)) if a.iter().all(|row| row.len() == b.len()) => {
                let cols = b.first().map_or(0, |r| r.len());
                Some(Matrix(
                    a.iter()
                        .map(|row| {
                            (0..cols)
                                .map(|j| row.iter().zip(b).map(|(x, brow)| x * &brow[j]).sum())
                                .collect()
                        })
                        .collect(),
                ))
            }
            (BinOp::Div, other, Scalar(d)) => {
                let inverse = match d.reciprocal() {
                    Ok(i) => i,
                    Err(e) => {
                        self.error(rhs_span, e.to_string());
                        return None;
                    }
                };
                self.algebra(ast.span, other.map(&mut |e| Ok(e * &inverse)))
            }
            (BinOp::Pow, Scalar(base), Scalar(exp)) => {
                let n = match integer_exponent(exp) {
                    Ok(n) => n,
                    Err(e) => {
                        self.error(rhs_span, e.to_string());
                        return None;
                    }
                };
                self.algebra(ast.span, base.pow(n).map(Scalar))
            }
            _ => mismatch(self, &lhs, &rhs),
        }
    }

    /// `at(field, x, value)`: at a coordinate the result is piecewise in that coordinate (the
    /// element holding it is chosen at run time); at a mesh node it is that node's element.
    fn at_piecewise(&mut self, p: Piecewise, value: &Expr, span: Span) -> Option<Value> {
        let subs =
            |cx: &mut Context, v: &Value| cx.algebra(span, v.map(&mut |e| e.subs(&p.var, value)));
        if let Some(name) = value.as_symbol() {
            if self.coordinates.iter().any(|c| *c.position == **name) {
                let base = subs(self, &p.base)?;
                let pieces = p
                    .pieces
                    .iter()
                    .map(|v| subs(self, v))
                    .collect::<Option<Vec<_>>>()?;
                return Some(Value::Piecewise(Box::new(Piecewise {
                    var: name.to_string(),
                    breaks: p.breaks,
                    base,
                    pieces,
                })));
            }
        }
        if let Some(k) = p.breaks.iter().position(|b| b == value) {
            let element = k.saturating_sub(1).min(p.pieces.len() - 1);
            let base = subs(self, &p.base)?;
            let piece = subs(self, &p.pieces[element])?;
            return self.plain_add(base, piece, span);
        }
        let nodes: Vec<String> = p.breaks.iter().map(|b| format!("`{b}`")).collect();
        self.error(span, format!("cannot tell which element holds `{} = {value}`: use a coordinate or a mesh node ({})", p.var, nodes.join(", ")));
        None
    }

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

    fn call(&mut self, name: &str, args: &[Ast], span: Span) -> Option<Value> {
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
                self.algebra(span, trig(name, &inner).map(Value::Scalar))
            }
            ("rot", [a]) => {
                let inner = self.scalar(a)?;
                let (c, s) = (trig("cos", &inner), trig("sin", &inner));
                match (c, s) {
                    (Ok(c), Ok(s)) => Some(Value::Matrix(vec![vec![c.clone(), -&s], vec![s, c]])),
                    (Err(e), _) | (_, Err(e)) => {
                        self.error(a.span, e.to_string());
                        None
                    }
                }
            }
            ("dot", [a, b]) => {
                let (x, y) = (self.eval(a)?, self.eval(b)?);
                self.bilinear(x, y, span, &mut |cx, x, y| match (x, y) {
                    (Value::Vector(x), Value::Vector(y)) if x.len() == y.len() => {
                        Some(Value::Scalar(x.iter().zip(&y).map(|(p, q)| p * q).sum()))
                    }
                    (x, y) => {
                        cx.error(
                            span,
                            format!(
                                "`dot` takes two vectors of the same length, found {} and {}",
                                x.kind(),
                                y.kind()
                            ),
                        );
                        None
                    }
                })
            }
            ("dt", [a]) => {
                let v = self.eval(a)?;
                let coords = self.coordinates.clone();
                self.algebra(span, v.map(&mut |e| Ok(e.time_derivative(&coords))))
            }
            ("d", [a, var]) | ("d", [a, var, _]) => {
                let v = self.eval(a)?;
                let var = self.symbol_arg(var, "d")?;
                let order = match args.get(2) {
                    Some(n) => {
                        let n = self.scalar(n)?;
                        match n
                            .as_constant()
                            .and_then(|q| q.to_i64())
                            .filter(|k| (0..=16).contains(k))
                        {
                            Some(k) => k,
                            None => {
                                self.error(
                                    args[2].span,
                                    format!(
                                        "derivative order `{n}` must be an integer from 0 to 16"
                                    ),
                                );
                                return None;
                            }
                        }
                    }
                    None => 1,
                };
                self.algebra(
                    span,
                    v.map(&mut |e| Ok((0..order).fold(e.clone(), |acc, _| acc.diff(&var)))),
                )
            }
            ("d", _) => arity(self, "an expression, a symbol and an optional order"),
            ("at", [a, var, _]) => {
                let v = self.eval(a)?;
                let var = self.symbol_arg(var, "at")?;
                let value_span = args[2].span;
                let value = self.scalar(&args[2])?;
                match v {
                    Value::Piecewise(p) if p.var == var => {
                        self.at_piecewise(*p, &value, value_span)
                    }
                    v => self.algebra(span, v.map(&mut |e| e.subs(&var, &value))),
                }
            }
            ("integral", [a]) => {
                let Some((x, lo, hi)) = self.space.clone() else {
                    self.error(span, "`integral(f)` needs a `space NAME in A..B;` declaration (or write `integral(f, x, a, b)`)");
                    return None;
                };
                match self.eval(a)? {
                    // Element by element: the mesh's pieces over their own nodes.
                    Value::Piecewise(p) if p.var == x => {
                        let mut total =
                            self.algebra(span, p.base.map(&mut |e| e.integrate(&x, &lo, &hi)))?;
                        for (e, piece) in p.pieces.iter().enumerate() {
                            let (a, b) = (&p.breaks[e], &p.breaks[e + 1]);
                            let part =
                                self.algebra(span, piece.map(&mut |f| f.integrate(&x, a, b)))?;
                            total = self.plain_add(total, part, span)?;
                        }
                        Some(total)
                    }
                    v => self.algebra(span, v.map(&mut |e| e.integrate(&x, &lo, &hi))),
                }
            }
            ("integral", [a, var, lo, hi]) => {
                let v = self.eval(a)?;
                let var = self.symbol_arg(var, "integral")?;
                let (lo, hi) = (self.scalar(lo)?, self.scalar(hi)?);
                if matches!(&v, Value::Piecewise(p) if p.var == var) {
                    self.error(span, format!("integrate a field on the mesh of `{var}` with `integral(f)` over the whole mesh"));
                    return None;
                }
                self.algebra(span, v.map(&mut |e| e.integrate(&var, &lo, &hi)))
            }
            ("integral", _) => arity(self, "1 argument (over the `space` range) or 4: f, x, a, b"),
            ("sin" | "cos" | "rot" | "dt", _) => arity(self, "1 argument"),
            ("dot", _) => arity(self, "2 arguments"),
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
}

/// Levenshtein distance, for "did you mean" hints.
fn edit_distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut previous = row[0];
        row[0] = i + 1;
        for (j, cb) in b.iter().enumerate() {
            let substitution = previous + usize::from(ca != *cb);
            previous = row[j + 1];
            row[j + 1] = substitution.min(row[j] + 1).min(previous + 1);
        }
    }
    row[b.len()]
}
