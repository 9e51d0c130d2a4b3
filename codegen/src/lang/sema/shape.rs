//! `shape NAME = EXPR over X;` and `shape NAME = EXPR;`: the geometry of the arm in the
//! inertial plane or in space, what pictures of the arm draw. A curve is sampled at fixed values of its
//! space variable (evenly within each mesh element, the nodes included), a point is one
//! position; each sample is an exact expression of the parameters and coordinates, evaluated
//! like an output.

use crate::algebra::poly::Expr;
use crate::algebra::rational::Rational;
use crate::lang::ast::{Ast, Span};
use crate::lang::parse::{Declaration, Named};

use super::value::{fail, plain_add, Checked, Piecewise, Value};
use super::{Context, Model, SymbolKind};

/// Samples of a curve over its whole space (split evenly between the mesh elements), so that
/// a beam of one cubic element is drawn as smoothly as one of eight.
const CURVE_SEGMENTS: i64 = 16;

/// The geometry of one `shape` item as exact positions in the plane or in space.
#[derive(Clone, Debug, PartialEq)]
pub struct Shape {
    /// Its name and `///` documentation.
    pub declaration: Declaration,
    /// The space variable of a curve; `None` for a point.
    pub over: Option<String>,
    /// The components of each position: 2 in the plane (`[x, y]`), 3 in space (`[x, y, z]`).
    pub dimension: usize,
    /// The positions, each of `dimension` components, along a curve from the lower end of its
    /// space to the upper.
    pub points: Vec<Vec<Expr>>,
    /// Terms added to the positions while a coordinate lies in one mesh element (a particle at
    /// `u` on a beam of several elements).
    pub pieces: Option<ShapePieces>,
}

/// The element-dependent part of a [`Shape`].
#[derive(Clone, Debug, PartialEq)]
pub struct ShapePieces {
    /// The coordinate whose element selects the terms.
    pub coordinate: String,
    /// The mesh nodes, increasing.
    pub breaks: Vec<Expr>,
    /// `points[e][k]` is added to position `k` on element `e`.
    pub points: Vec<Vec<Vec<Expr>>>,
}

impl Shape {
    /// The same declaration with every position zero, for stub items.
    pub(crate) fn zeroed(&self) -> Shape {
        let zero = |p: &Vec<Vec<Expr>>| vec![vec![Expr::zero(); self.dimension]; p.len()];
        Shape {
            declaration: self.declaration.clone(),
            over: self.over.clone(),
            dimension: self.dimension,
            points: zero(&self.points),
            pieces: None,
        }
    }
}

impl Context {
    /// One `shape` item: its positions, checked to depend on the parameters and coordinates
    /// only.
    pub(super) fn shape(
        &mut self,
        d: &Declaration,
        e: &Ast,
        over: Option<&Named>,
    ) -> Option<Shape> {
        let value = self.eval(e)?;
        let shape = match over {
            Some(x) => {
                let space = self.report(self.space_named(&x.name, x.span))?;
                let (lo, hi) = (space.lower, space.upper);
                // The generic element is sampled as each element of the real mesh is.
                let elements = self
                    .element
                    .as_ref()
                    .and_then(|_| self.elements.get(&x.name).copied());
                self.report(curve(value, &x.name, (&lo, &hi), elements, e.span))?
            }
            None => self.report(point(value, e.span))?,
        };
        let (points, pieces) = shape;
        let dimension = points.first().map_or(2, Vec::len);
        if points
            .iter()
            .chain(pieces.iter().flat_map(|s| s.points.iter().flatten()))
            .any(|p| p.len() != dimension)
        {
            self.error(
                e.span,
                "a shape's positions are all in the plane or all in space",
            );
            return None;
        }
        for p in points
            .iter()
            .chain(pieces.iter().flat_map(|s| s.points.iter().flatten()))
        {
            for c in p {
                let space = self.spaces.iter().find(|s| c.depends_on(&s.name));
                if let (None, Some(x)) = (over, space.map(|s| s.name.clone())) {
                    let name = &d.name.name;
                    self.error(e.span, format!("a point still depends on `{x}`: draw a curve with `shape {name} = ... over {x};` or evaluate it with `at(..., {x}, value)`"));
                    return None;
                }
                if !self.check_no_space(c, e.span, "a shape")
                    || !self.check_configuration(c, e.span)
                {
                    return None;
                }
            }
        }
        Some(Shape {
            declaration: d.clone(),
            over: over.map(|x| x.name.clone()),
            dimension,
            points,
            pieces,
        })
    }

    /// Whether a position depends on the configuration only: no velocity, no input.
    fn check_configuration(&mut self, value: &Expr, span: Span) -> bool {
        // The position's own names looked up, not every symbol's searched in it: a mesh has
        // thousands of symbols and a curve a sample per element.
        let moving = value
            .names()
            .into_iter()
            .filter(|n| {
                matches!(
                    self.symbols.get(*n),
                    Some((SymbolKind::Velocity | SymbolKind::Input, _))
                )
            })
            .min();
        if let Some(name) = moving {
            let name = name.to_string();
            self.error(span, format!("a shape depends on `{name}`: a position depends on the parameters and coordinates only"));
            return false;
        }
        true
    }

    /// Checks, once every energy is known, that a shape which depends on the element holding
    /// a coordinate uses the mesh the energies select by.
    pub(super) fn check_shape_pieces(&mut self, model: &Model, spans: &[Span]) {
        for (shape, span) in model.shapes.iter().zip(spans) {
            let Some(p) = &shape.pieces else { continue };
            let coordinate = model
                .regions
                .as_ref()
                .and_then(|r| model.coordinates.get(r.coordinate).map(|c| (c, &r.breaks)));
            match coordinate {
                Some((c, breaks)) if c.name.name == p.coordinate && *breaks == p.breaks => {}
                _ => self.error(*span, format!("the shape `{}` depends on the mesh element that holds `{}`, but the energies do not: evaluate it at a mesh node", shape.declaration.name.name, p.coordinate)),
            }
        }
    }
}

type Sampled = (Vec<Vec<Expr>>, Option<ShapePieces>);

/// What a shape must be, for diagnostics.
const POSITION: &str = "a shape is a position in the plane, `[x, y]`, or in space, `[x, y, z]`";

/// The position of a vector value (2 or 3 components), or the diagnostic of another kind of
/// value.
fn position(v: Value, span: Span) -> Checked<Vec<Expr>> {
    match v {
        Value::Vector(c) if c.len() == 2 || c.len() == 3 => Ok(c),
        Value::Vector(c) => fail(
            span,
            format!("{POSITION}; found a vector of {} components", c.len()),
        ),
        other => fail(span, format!("{POSITION}; found {}", other.kind())),
    }
}

/// A point shape: one position, piecewise when it sits at a coordinate on a mesh.
fn point(value: Value, span: Span) -> Checked<Sampled> {
    match value {
        Value::Piecewise(p) => {
            let Piecewise {
                var,
                breaks,
                base,
                pieces,
            } = *p;
            let base = position(base, span)?;
            let pieces = pieces
                .into_iter()
                .map(|v| position(v, span).map(|p| vec![p]))
                .collect::<Checked<Vec<_>>>()?;
            Ok((
                vec![base],
                Some(ShapePieces {
                    coordinate: var,
                    breaks,
                    points: pieces,
                }),
            ))
        }
        v => Ok((vec![position(v, span)?], None)),
    }
}

/// The segments a curve has on each element of a mesh of `elements`: sixteen over the whole
/// mesh, at least two per element.
pub(crate) fn segments_per_element(elements: i64) -> i64 {
    ((CURVE_SEGMENTS + elements - 1) / elements.max(1)).max(2)
}

/// A curve over `x` from `lo` to `hi`: positions at evenly spaced values of `x`, per element
/// on a mesh (of `elements` when given: the generic element stands for them).
fn curve(
    value: Value,
    x: &str,
    (lo, hi): (&Expr, &Expr),
    elements: Option<i64>,
    span: Span,
) -> Checked<Sampled> {
    let at = |v: &Value, at: &Expr| v.map_at(span, &mut |e| e.subs(x, at));
    let mut points = Vec::new();
    match value {
        Value::Piecewise(p) if p.var == x => {
            let segments = segments_per_element(elements.unwrap_or(p.pieces.len() as i64));
            for (e, piece) in p.pieces.iter().enumerate() {
                let (a, b) = (&p.breaks[e], &p.breaks[e + 1]);
                for k in i64::from(e > 0)..=segments {
                    let xk = between(a, b, k, segments);
                    let value = plain_add(at(&p.base, &xk)?, at(piece, &xk)?, span)?;
                    points.push(position(value, span)?);
                }
            }
        }
        Value::Piecewise(p) => {
            return fail(
                span,
                format!(
                    "a curve over `{x}` cannot depend on the mesh element that holds `{}`",
                    p.var
                ),
            )
        }
        v => {
            for k in 0..=CURVE_SEGMENTS {
                points.push(position(
                    at(&v, &between(lo, hi, k, CURVE_SEGMENTS))?,
                    span,
                )?);
            }
        }
    }
    Ok((points, None))
}

/// `a + (b - a) k / n`, exactly.
fn between(a: &Expr, b: &Expr, k: i64, n: i64) -> Expr {
    let fraction = Rational::new(k, n).unwrap_or(Rational::ONE);
    a + &(b - a).scale(&fraction)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn model(text: &str) -> Model {
        Model::from_source(text).unwrap_or_else(|d| panic!("{}", d.render("model", text)))
    }

    /// `R(theta) [a, b]` exactly.
    fn rotated(theta: &str, a: &Expr, b: &Expr) -> Vec<Expr> {
        let (s, c) = Expr::sin_cos_of(&Expr::symbol(theta)).unwrap();
        vec![&(&c * a) - &(&s * b), &(&s * a) + &(&c * b)]
    }

    #[test]
    fn the_beam_runs_from_the_hub_to_the_rotated_tip_deflection_exactly() {
        let m = model(include_str!("../../../../model/beam_particle.flex"));
        let names: Vec<&str> = m
            .shapes
            .iter()
            .map(|s| s.declaration.name.name.as_str())
            .collect();
        assert_eq!(names, ["beam", "payload"]);
        let beam = &m.shapes[0];
        assert_eq!(beam.over.as_deref(), Some("x"));
        assert_eq!(beam.points.len(), 17);
        assert_eq!(beam.declaration.unit.as_deref(), Some("m"));
        assert_eq!(beam.points[0], [Expr::zero(), Expr::zero()]);
        assert_eq!(beam.dimension, 2);
        let output = |n: &str| {
            m.outputs
                .iter()
                .find(|(d, _)| d.name.name == n)
                .map(|(_, e)| e.clone())
                .unwrap()
        };
        let tip = rotated("theta", &Expr::symbol("l"), &output("tip_deflection"));
        assert_eq!(beam.points[16], tip);
        // The payload is the beam point at `u`, its lateral offset the output under it.
        let payload = &m.shapes[1];
        assert!(payload.over.is_none() && payload.pieces.is_none());
        let under = rotated("theta", &Expr::symbol("u"), &output("particle_deflection"));
        assert_eq!(payload.points, [under]);
    }

    #[test]
    fn a_mesh_is_sampled_per_element_and_a_particle_on_it_per_element() {
        let m = model(include_str!("../../../../model/beam_particle_8.flex"));
        let beam = &m.shapes[0];
        // Two segments in each of eight elements, nodes shared.
        assert_eq!(beam.points.len(), 17);
        let tip = rotated("theta", &Expr::symbol("l"), &m.outputs[0].1);
        assert_eq!(beam.points[16], tip);
        let pieces = m.shapes[1]
            .pieces
            .as_ref()
            .expect("the particle depends on its element");
        assert_eq!(pieces.coordinate, "u");
        assert_eq!(pieces.points.len(), 8);
        let regions = m.regions.as_ref().unwrap();
        assert_eq!(pieces.breaks, regions.breaks);
    }

    #[test]
    fn a_shape_at_a_coordinate_the_energies_do_not_select_by_is_refused() {
        let text = "model m;\nparam l;\ncoord theta;\ncoord s;\nspace x in 0..l elements 2;\n\
                    field w = hermite(x, q);\nlet p = rot(theta) * [x, w];\n\
                    kinetic = integral(dot(dt(p), dt(p)));\npotential = integral(d(w, x, 2)^2);\n\
                    shape bead = at(p, x, s);\n";
        let e = Model::from_source(text).unwrap_err().render("m.flex", text);
        assert!(
            e.contains("the shape `bead` depends on the mesh element that holds `s`"),
            "{e}"
        );
    }
}
