//! Meaning of a parsed model: names resolved, local definitions evaluated, energies integrated,
//! every problem reported with its location.
//!
//! - this module: the [`Model`] it produces and the [`Context`] that evaluates expressions,
//!   resolving names;
//! - [`declare`]: the passes over a file's items (declarations first, so an expression may use
//!   a symbol declared anywhere) and the checks on energies, forces and outputs;
//! - [`value`]: values (scalars, vectors, matrices, piecewise on a mesh) and their algebra as
//!   pure functions;
//! - [`call`]: the built-in functions (`sin`, `rot`, `dot`, `dt`, `d`, `at`, `integral`);
//! - [`mesh`]: `space ... elements N` (one per beam), Hermite fields and per-element energy
//!   terms;
//! - [`element`]: one generic mesh element, for models of one field on one mesh;
//! - [`dissipation`]: the Rayleigh dissipation function of `dissipation = EXPR;`;
//! - [`shape`]: `shape` items, the geometry pictures of the arm draw;
//! - [`outline`]: the declarations of a model that does not check, for stub items.

mod budget;
mod call;
mod declare;
mod dissipation;
mod element;
mod mesh;
mod outline;
mod point;
mod shape;
mod value;

use std::collections::BTreeMap;

use crate::algebra::calculus::TimeCoordinate;
use crate::algebra::poly::Expr;
use crate::lang::ast::{Ast, AstKind, Pos, Span};
use crate::lang::diagnostic::{Diagnostic, Diagnostics};
use crate::lang::parse::{Declaration, ModelFile};

pub use budget::{Limits, MAX_DERIVATION_WORK, MAX_WORK};
pub use element::{
    local_names, ElementModel, ParticleTerms, ELEMENT_LENGTH, ELEMENT_START, PARTICLE_LOCAL,
};
pub(crate) use element::{ElementShapes, ShapeSource};
pub(crate) use point::{PointEnergy, PointSource};
pub use shape::{Shape, ShapePieces};
use value::{Checked, Value};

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
    /// The Rayleigh dissipation function `D(q, q')` of the `dissipation` items (zero without
    /// them); its generalized forces `-dD/dq'` act besides `forces`.
    pub dissipation: Expr,
    /// Named outputs.
    pub outputs: Vec<(Declaration, Expr)>,
    /// The geometry of the arm (`shape` items), for pictures.
    pub shapes: Vec<Shape>,
    /// Coordinates and the highest total degree in them kept in the equations.
    pub truncation: Option<(Vec<String>, i32)>,
    /// Energy terms that hold only while a coordinate lies in one element of the mesh (a
    /// particle at `x = u` on a multi-element beam), added to `kinetic` and `potential`.
    pub regions: Option<Regions>,
    /// The energy of one generic mesh element in its local coordinates, when the model's
    /// energy is a sum over elements (see [`ElementModel`]).
    pub element: Option<ElementModel>,
    /// What the analysis of the energies with the values at the particle kept as symbols
    /// reads (a model without a mesh whose energy may read a field at a coordinate).
    pub(crate) point: Option<PointSource>,
    /// The first energy item, where a derivation too large to make is reported.
    pub(crate) energy_span: Option<Span>,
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

    /// [`Model::from_source`] within other work limits than the defaults.
    pub fn from_source_within(text: &str, limits: Limits) -> Result<Model, Diagnostics> {
        let file = ModelFile::parse(text)?;
        Model::from_file_within(&file, limits)
    }

    /// Checks a parsed file, collecting every error.
    pub fn from_file(file: &ModelFile) -> Result<Model, Diagnostics> {
        Model::from_file_within(file, Limits::default())
    }

    /// [`Model::from_file`] within other work limits than the defaults.
    pub fn from_file_within(file: &ModelFile, limits: Limits) -> Result<Model, Diagnostics> {
        let mut cx = Context::default();
        cx.budget.limits = limits;
        let mut model = cx.build(file);
        if cx.errors.is_empty() {
            model.element = ElementModel::of(file, &model);
            if let Some(span) = model.energy_span {
                cx.check_derivation_work(&model, span);
            }
        }
        if cx.errors.is_empty() {
            model.point = PointSource::of(file, &model, limits);
            Ok(model)
        } else {
            Err(Diagnostics { items: cx.errors })
        }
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

/// The state of one analysis: what is declared and defined so far, and every error found.
#[derive(Default)]
struct Context {
    errors: Vec<Diagnostic>,
    symbols: BTreeMap<String, (SymbolKind, Span)>,
    lets: BTreeMap<String, Option<Value>>,
    later_lets: BTreeMap<String, Pos>,
    coordinates: Vec<TimeCoordinate>,
    /// The `space` variables in declaration order (one per beam).
    spaces: Vec<Space>,
    /// Elements declared on each `space` item, by space name (known in the first pass).
    elements: BTreeMap<String, i64>,
    /// The coordinates of each `field`, by field name.
    fields: BTreeMap<String, Vec<String>>,
    /// Set while analysing one generic element in place of the mesh.
    element: Option<element::ElementMode>,
    /// Set while analysing with the values at a particle kept as symbols.
    point: Option<crate::algebra::point::PointValues>,
    /// Set when only the energies are read (the particle's analysis): outputs and shapes are
    /// left out.
    energies_only: bool,
    /// The work done so far against the limit of one analysis.
    budget: budget::Budget,
}

/// One `space NAME in A..B [elements N];`: a beam's spatial variable and its mesh.
#[derive(Clone, Debug)]
struct Space {
    name: String,
    lower: Expr,
    upper: Expr,
    /// The mesh nodes, when it has `elements N`.
    mesh: Option<Vec<Expr>>,
}

impl Context {
    fn error(&mut self, span: Span, message: impl Into<String>) {
        self.errors.push(Diagnostic::new(span, message));
    }

    /// The value, or `None` with its diagnostic recorded.
    fn report<T>(&mut self, r: Checked<T>) -> Option<T> {
        r.map_err(|d| self.errors.push(d)).ok()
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

    /// The value of `ast`, within the limits of [`budget`].
    fn eval(&mut self, ast: &Ast) -> Option<Value> {
        if self.out_of_work() {
            return None;
        }
        let value = self.eval_node(ast)?;
        self.within_limits(value, ast.span)
    }

    fn eval_node(&mut self, ast: &Ast) -> Option<Value> {
        match &ast.kind {
            AstKind::Number(q) => Some(Value::Scalar(Expr::constant(q.clone()))),
            AstKind::Name(n) => self.name(n, ast.span),
            AstKind::Neg(a) => {
                let v = self.eval(a)?;
                self.report(value::negate(&v, ast.span))
            }
            AstKind::Binary(op, a, b) => {
                let (lhs, rhs) = (self.eval(a), self.eval(b));
                let (lhs, rhs) = (lhs?, rhs?);
                self.report(value::binary(*op, lhs, rhs, ast.span, b.span))
            }
            AstKind::Vector(items) => {
                let values: Vec<Option<Value>> = items.iter().map(|i| self.eval(i)).collect();
                let values = values.into_iter().collect::<Option<Vec<_>>>()?;
                self.report(value::vector(values, ast.span))
            }
            AstKind::Index(v, i) => {
                let vector = self.eval(v)?;
                let index = self.scalar(i)?;
                self.report(value::index(vector, &index, v.span, i.span))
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
            .filter(|k| crate::lang::spelling::edit_distance(k, n) <= 2)
            .map(|k| format!("`{k}`"))
            .collect();
        let notes = crate::lang::spelling::lookalikes(n);
        // A name typed with look-alike letters suggests the name it spells.
        let spelt = notes
            .as_ref()
            .map(|_| crate::lang::spelling::similar(n, &known))
            .unwrap_or_default();
        let hint = if let [same] = spelt.as_slice() {
            format!("did you mean `{same}`?")
        } else if close.is_empty() {
            let all: Vec<String> = known.iter().map(|k| format!("`{k}`")).collect();
            format!("defined: {}", all.join(", "))
        } else {
            format!("did you mean {}?", close.join(" or "))
        };
        let hint = match notes {
            Some(notes) => format!("{notes}; {hint}"),
            None => hint,
        };
        self.error(span, format!("unknown name `{n}`; {hint}"));
        None
    }
}
