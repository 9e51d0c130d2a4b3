//! One generic mesh element: the model analysed again with the mesh of its `space` replaced by
//! a single element from `x_e` to `x_e + h_e` whose four node coordinates are free, so that
//! the energy of every element is one expression in `x_e`, `h_e` and the element's own
//! coordinates (the finite-element practice of one kernel per element type).
//!
//! The analysis marks what `integral(f)` contributes; that part is the element's and the rest
//! of the energy (a hub inertia, say) is kept apart, written over the model's coordinates. The
//! energy of whatever sits at a coordinate on the mesh (a particle at `x = u`) on the element
//! holding it is kept apart too. Summing the element's energy over the mesh with its node
//! coordinates substituted gives back the model's energy exactly.

use crate::algebra::point::PointValues;
use crate::algebra::poly::Expr;
use crate::lang::parse::{Item, ModelFile};

use super::{Context, Model};

/// The symbol of the element's first node.
pub const ELEMENT_START: &str = "x_e";
/// The symbol of the element's length.
pub const ELEMENT_LENGTH: &str = "h_e";
/// The symbol of the particle's local coordinate on the element holding it,
/// `s_e = (u - x_e) / h_e` in [0, 1]: the particle's terms are written in it, so that the shape
/// functions at the particle are polynomials in one bounded variable instead of expansions in
/// `u` and `x_e`.
pub const PARTICLE_LOCAL: &str = "s_e";
/// The symbol that marks the terms of an element integral while analysing.
const MARKER: &str = "__element";

/// The four local coordinates of a field with coordinate prefix `prefix` on one element:
/// deflection and slope of its first node, then of its second.
pub fn local_names(prefix: &str) -> [String; 4] {
    [1, 2, 3, 4].map(|k| format!("{prefix}_e{k}"))
}

/// The marker symbol multiplying every element integral during the element analysis.
pub(super) fn marker() -> Expr {
    Expr::symbol(MARKER)
}

/// What [`Context`] records while analysing the generic element.
#[derive(Clone, Debug, Default)]
pub(super) struct ElementMode {
    /// The first node and the element length of the real mesh.
    pub(super) mesh: Option<(Expr, Expr)>,
    /// The coordinate prefixes of the fields declared on the element.
    pub(super) fields: Vec<String>,
    /// Set when a `shape` item does not analyse on the generic element.
    pub(super) shapes_failed: bool,
}

impl ElementMode {
    /// The generic element's nodes, `x_e` and `x_e + h_e`.
    pub(super) fn bounds(&self) -> (Expr, Expr) {
        let start = Expr::symbol(ELEMENT_START);
        let end = &start + &Expr::symbol(ELEMENT_LENGTH);
        (start, end)
    }
}

/// The energy of a selecting coordinate's terms (a particle) on the element that holds it.
#[derive(Clone, Debug, PartialEq)]
pub struct ParticleTerms {
    /// Index of the selecting coordinate among the element's coordinates.
    pub coordinate: usize,
    /// Its kinetic energy on the element.
    pub kinetic: Expr,
    /// Its potential energy on the element.
    pub potential: Expr,
    /// The same energies with the values at the particle kept as symbols.
    pub(crate) point: Option<super::PointEnergy>,
}

/// Where one `shape` item's positions come from on a mesh.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum ShapeSource {
    /// A curve along the beam: `segments` samples on each element after its first node.
    Curve,
    /// A point at the particle, on the element that holds it.
    Particle,
    /// A point outside the mesh, over the model's coordinates.
    Rest,
}

/// The `shape` items of a mesh model in element form: the samples of one generic element,
/// the particle's points on its element and the points outside the mesh.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct ElementShapes {
    /// Samples of a curve on each element after its first node (the first element has one
    /// more, at the hub): curve point `e * segments + k` is sample `k` of element `e`.
    pub segments: usize,
    /// Each shape's source, in the model's order.
    pub sources: Vec<ShapeSource>,
    /// Samples `k = 0..=segments` of every curve on the generic element, curve after curve.
    pub element: Vec<[Expr; 2]>,
    /// The particle's points on its element, over `x_e`, `h_e`, the particle's coordinate and
    /// the element's coordinates.
    pub particle: Vec<[Expr; 2]>,
    /// The points outside the mesh, over the model's coordinates.
    pub rest: Vec<[Expr; 2]>,
}

impl ElementShapes {
    /// The element form of the generic element's `shapes` (checked against the model's), or
    /// `None` when a shape is none of the three kinds.
    fn of(
        failed: bool,
        shapes: &[super::Shape],
        model: &Model,
        elements: usize,
        element_symbols: &[&str],
        values: Option<&PointValues>,
    ) -> Option<ElementShapes> {
        let segments = super::shape::segments_per_element(elements as i64) as usize;
        // Element kernels draw in the plane; a shape in space is drawn from the whole model.
        let expand = |p: &[Expr]| -> Option<[Expr; 2]> {
            let [x, y] = p else { return None };
            match values {
                Some(v) => Some([v.expand(x).ok()?, v.expand(y).ok()?]),
                None => Some([x.clone(), y.clone()]),
            }
        };
        let mut out = ElementShapes {
            segments,
            sources: Vec::new(),
            element: Vec::new(),
            particle: Vec::new(),
            rest: Vec::new(),
        };
        if failed || shapes.len() != model.shapes.len() {
            return None;
        }
        for (local, whole) in shapes.iter().zip(&model.shapes) {
            let source = match (&local.over, &local.pieces) {
                (Some(_), None) if local.points.len() == segments + 1 => {
                    if whole.points.len() != 1 + elements * segments {
                        return None;
                    }
                    for p in &local.points {
                        out.element.push(expand(p)?);
                    }
                    ShapeSource::Curve
                }
                (None, Some(pieces)) if pieces.points.len() == 1 && local.points.len() == 1 => {
                    let piece = pieces.points[0].first()?;
                    let base = &local.points[0];
                    if base.len() != 2 || piece.len() != 2 {
                        return None;
                    }
                    let sum = [&base[0] + &piece[0], &base[1] + &piece[1]];
                    out.particle.push(expand(&sum)?);
                    ShapeSource::Particle
                }
                (None, None) if local.points.len() == 1 => {
                    let p = expand(&local.points[0])?;
                    let local_free = p
                        .iter()
                        .all(|c| element_symbols.iter().all(|s| !c.depends_on(s)));
                    if !local_free {
                        return None;
                    }
                    out.rest.push(p);
                    ShapeSource::Rest
                }
                _ => return None,
            };
            out.sources.push(source);
        }
        Some(out)
    }
}

/// A mesh model as one generic element plus the terms outside the elements.
///
/// On element `e` the model's energy holds `kinetic` and `potential` with `x_e = lower + e
/// step`, `h_e = step` and the element's four local coordinates replaced by those of nodes `e`
/// and `e + 1` (zero at the clamped node 0); the model's energy is their sum over the elements
/// plus `rest_kinetic` and `rest_potential`, plus the particle's terms on its element.
#[derive(Clone, Debug, PartialEq)]
pub struct ElementModel {
    /// The coordinate prefix of the field (`q` for `q1`, `q2`, ...).
    pub field: String,
    /// The element's coordinates: its four local ones first, then the model's coordinates
    /// that are not the field's, in declaration order.
    pub coordinates: Vec<String>,
    /// For each element coordinate after the four local ones, its index in the model.
    pub global: Vec<usize>,
    /// Index in the model of the field's first coordinate; the field's coordinates follow it.
    pub field_start: usize,
    /// The number of elements.
    pub elements: usize,
    /// The first node of the mesh.
    pub lower: Expr,
    /// The element length.
    pub step: Expr,
    /// One element's kinetic energy, over `x_e`, `h_e` and the element's coordinates.
    pub kinetic: Expr,
    /// One element's potential energy.
    pub potential: Expr,
    /// The particle's terms on the element that holds it.
    pub particle: Option<ParticleTerms>,
    /// Kinetic energy outside every element integral, over the model's coordinates.
    pub rest_kinetic: Expr,
    /// Potential energy outside every element integral.
    pub rest_potential: Expr,
    /// The `shape` items in element form, when each is a curve along the beam, a point at
    /// the particle or a point outside the mesh.
    pub(crate) shapes: Option<ElementShapes>,
}

impl ElementModel {
    /// The element form of a checked model, or `None` when the model has no mesh (or several)
    /// or its
    /// energy is not a sum of element terms (one field on one mesh, integrals entering
    /// linearly, nothing else reading the field's coordinates).
    pub(super) fn of(file: &ModelFile, model: &Model) -> Option<ElementModel> {
        let with_point = model.truncation.is_none();
        ElementModel::analyse(file, model, with_point).or_else(|| {
            with_point
                .then(|| ElementModel::analyse(file, model, false))
                .flatten()
        })
    }

    /// [`ElementModel::of`], with the particle's values kept as symbols when `with_point`
    /// (`None` when anything but the particle's terms reads them).
    fn analyse(file: &ModelFile, model: &Model, with_point: bool) -> Option<ElementModel> {
        // One mesh only: an arm of several meshed links is derived whole.
        let meshes = file
            .items
            .iter()
            .filter(|i| matches!(i, Item::Space(_, _, _, Some(_))))
            .count();
        if meshes != 1 {
            return None;
        }
        let mut cx = Context {
            element: Some(ElementMode::default()),
            point: with_point.then(PointValues::default),
            ..Context::default()
        };
        let local = cx.build(file);
        let mode = cx.element.take()?;
        let values = cx.point.take().filter(|v| !v.is_unused());
        if !cx.errors.is_empty() || mode.fields.len() != 1 {
            return None;
        }
        let (lower, step) = mode.mesh?;
        let field = mode.fields[0].clone();
        let names = local_names(&field);
        let model_names: Vec<&str> = model
            .coordinates
            .iter()
            .map(|d| d.name.name.as_str())
            .collect();
        let field_start = model_names.iter().position(|n| *n == format!("{field}1"))?;
        let elements = model.regions_or_field_len(&field)? / 2;
        let mut coordinates: Vec<String> = names.to_vec();
        let mut global = Vec::new();
        for d in &local.coordinates {
            if !names.contains(&d.name.name) {
                global.push(model_names.iter().position(|n| *n == d.name.name)?);
                coordinates.push(d.name.name.clone());
            }
        }
        let split = |e: &Expr| -> Option<(Expr, Expr)> {
            let degree_ok = e.terms().all(|(m, _)| m.degree_in(MARKER) <= 1);
            degree_ok.then(|| (e.coefficient(MARKER, 1), e.coefficient(MARKER, 0)))
        };
        let (kinetic, rest_kinetic) = split(&local.kinetic)?;
        let (potential, rest_potential) = split(&local.potential)?;
        let element_symbols: Vec<&str> = names
            .iter()
            .map(String::as_str)
            .chain([ELEMENT_START, ELEMENT_LENGTH])
            .collect();
        let rest_is_global = [&rest_kinetic, &rest_potential]
            .iter()
            .all(|e| element_symbols.iter().all(|s| !e.depends_on(s)));
        if !rest_is_global {
            return None;
        }
        if let Some(values) = &values {
            let beam = [&kinetic, &potential, &rest_kinetic, &rest_potential];
            if beam.iter().any(|e| values.reads_any(e)) {
                return None;
            }
        }
        let values_for_shapes = values.clone();
        let particle = match &local.regions {
            None => None,
            Some(r) => {
                let name = &local.coordinates.get(r.coordinate)?.name.name;
                let unmarked = |e: &Expr| e.terms().all(|(m, _)| !m.mentions(MARKER));
                if r.kinetic.len() != 1 || !unmarked(&r.kinetic[0]) || !unmarked(&r.potential[0]) {
                    return None;
                }
                let (kinetic, potential) = (&r.kinetic[0], &r.potential[0]);
                let point = values.map(|values| super::PointEnergy {
                    kinetic: kinetic.clone(),
                    potential: potential.clone(),
                    values,
                });
                let expand = |e: &Expr| match &point {
                    Some(p) => p.values.expand(e).ok(),
                    None => Some(e.clone()),
                };
                Some(ParticleTerms {
                    coordinate: coordinates.iter().position(|c| c == name)?,
                    kinetic: expand(kinetic)?,
                    potential: expand(potential)?,
                    point,
                })
            }
        };
        let shapes = ElementShapes::of(
            mode.shapes_failed,
            &local.shapes,
            model,
            elements,
            &element_symbols,
            values_for_shapes.as_ref(),
        );
        Some(ElementModel {
            shapes,
            field,
            coordinates,
            global,
            field_start,
            elements,
            lower,
            step,
            kinetic,
            potential,
            particle,
            rest_kinetic,
            rest_potential,
        })
    }
}

impl Model {
    /// How many coordinates the field with prefix `field` declares, when they are consecutive.
    fn regions_or_field_len(&self, field: &str) -> Option<usize> {
        let start = self
            .coordinates
            .iter()
            .position(|d| d.name.name == format!("{field}1"))?;
        let mut count = 0;
        while self
            .coordinates
            .get(start + count)
            .is_some_and(|d| d.name.name == format!("{field}{}", count + 1))
        {
            count += 1;
        }
        (count % 2 == 0 && count > 0).then_some(count)
    }
}
