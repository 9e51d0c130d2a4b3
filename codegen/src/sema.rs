//! Meaning of a parsed model: names resolved, local definitions evaluated, energies integrated,
//! every problem reported with its location.

use std::collections::BTreeMap;

use crate::ast::{Ast, AstKind, BinOp, Pos, Span};
use crate::calculus::TimeCoordinate;
use crate::diagnostic::{Diagnostic, Diagnostics};
use crate::parse::{Declaration, Item, ModelFile, Named};
use crate::poly::{AlgebraError, Expr};
use crate::text::{integer_exponent, trig};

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
}

impl Value {
    fn kind(&self) -> &'static str {
        match self {
            Value::Scalar(_) => "a scalar",
            Value::Vector(_) => "a vector",
            Value::Matrix(_) => "a matrix",
        }
    }

    fn map(
        &self,
        f: &mut dyn FnMut(&Expr) -> Result<Expr, AlgebraError>,
    ) -> Result<Value, AlgebraError> {
        Ok(match self {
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
}

const FUNCTIONS: &str = "sin, cos, rot, dot, dt, d, at, integral";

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
        };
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
                Item::Space(n, lower, upper) => {
                    if self.space.is_some() {
                        self.error(n.span, "a model has one `space` variable");
                        continue;
                    }
                    self.declare(n, SymbolKind::Space);
                    let bounds = (self.scalar(lower), self.scalar(upper));
                    if let (Some(a), Some(b)) = bounds {
                        self.space = Some((n.name.clone(), a, b));
                    }
                }
                _ => {}
            }
        }
        for item in &file.items {
            match item {
                Item::Let(n, value) => {
                    if self.symbols.contains_key(&n.name) || self.lets.contains_key(&n.name) {
                        self.error(n.span, format!("`{}` is already defined", n.name));
                        continue;
                    }
                    self.later_lets.remove(&n.name);
                    let v = self.eval(value);
                    self.lets.insert(n.name.clone(), v);
                }
                Item::Kinetic(e) => {
                    if let Some(t) = self.energy(e, "kinetic") {
                        model.kinetic += &t;
                    }
                }
                Item::Potential(e) => {
                    if let Some(v) = self.energy(e, "potential") {
                        model.potential += &v;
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

    fn energy(&mut self, e: &Ast, which: &str) -> Option<Expr> {
        let value = self.scalar(e)?;
        if !self.check_no_space(&value, e.span, &format!("the {which} energy")) {
            return None;
        }
        let inputs: Vec<String> = self
            .symbols
            .iter()
            .filter(|(_, (k, _))| *k == SymbolKind::Input)
            .map(|(n, _)| n.clone())
            .collect();
        if let Some(input) = inputs.iter().find(|i| value.depends_on(i)) {
            self.error(e.span, format!("the {which} energy depends on the input `{input}`; inputs enter as generalized forces"));
            return None;
        }
        if which == "potential" {
            if let Some(v) = self
                .coordinates
                .iter()
                .find(|c| value.depends_on(&c.velocity))
            {
                let v = v.velocity.clone();
                self.error(
                    e.span,
                    format!("the potential energy depends on the velocity `{v}`"),
                );
                return None;
            }
        }
        Some(value)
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
                let values: Vec<Option<Expr>> = items.iter().map(|i| self.scalar(i)).collect();
                values
                    .into_iter()
                    .collect::<Option<Vec<_>>>()
                    .map(Value::Vector)
            }
            AstKind::Index(v, i) => {
                let vector = self.eval(v)?;
                let index = self.scalar(i)?;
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

    fn binary(
        &mut self,
        op: BinOp,
        lhs: Value,
        rhs: Value,
        ast: &Ast,
        rhs_span: Span,
    ) -> Option<Value> {
        use Value::*;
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
            ("dot", [a, b]) => match (self.eval(a)?, self.eval(b)?) {
                (Value::Vector(x), Value::Vector(y)) if x.len() == y.len() => {
                    Some(Value::Scalar(x.iter().zip(&y).map(|(p, q)| p * q).sum()))
                }
                (x, y) => {
                    self.error(
                        span,
                        format!(
                            "`dot` takes two vectors of the same length, found {} and {}",
                            x.kind(),
                            y.kind()
                        ),
                    );
                    None
                }
            },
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
            ("at", [a, var, value]) => {
                let v = self.eval(a)?;
                let var = self.symbol_arg(var, "at")?;
                let value = self.scalar(value)?;
                self.algebra(span, v.map(&mut |e| e.subs(&var, &value)))
            }
            ("integral", [a]) => {
                let Some((x, lo, hi)) = self.space.clone() else {
                    self.error(span, "`integral(f)` needs a `space NAME in A..B;` declaration (or write `integral(f, x, a, b)`)");
                    return None;
                };
                let v = self.eval(a)?;
                self.algebra(span, v.map(&mut |e| e.integrate(&x, &lo, &hi)))
            }
            ("integral", [a, var, lo, hi]) => {
                let v = self.eval(a)?;
                let var = self.symbol_arg(var, "integral")?;
                let (lo, hi) = (self.scalar(lo)?, self.scalar(hi)?);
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
