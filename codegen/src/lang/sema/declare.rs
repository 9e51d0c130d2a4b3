//! The passes over a model file's items: sizes first, then declarations (so an expression may
//! use a symbol declared anywhere in the file), then inputs and the spaces, then definitions,
//! energies, dissipation, forces, outputs, shapes and truncation; and the checks on what each item may depend on.

use crate::algebra::poly::Expr;
use crate::lang::ast::Span;
use crate::lang::parse::{Interpolation, Item, ModelFile, Named};

use super::{Context, Model, SymbolKind, TimeCoordinate};

/// The largest mesh a model may declare.
const MAX_ELEMENTS: i64 = 4096;

impl Context {
    pub(super) fn build(&mut self, file: &ModelFile) -> Model {
        let mut model = Model {
            name: String::new(),
            doc: file.doc.clone(),
            parameters: Vec::new(),
            coordinates: Vec::new(),
            inputs: Vec::new(),
            kinetic: Expr::zero(),
            potential: Expr::zero(),
            forces: Vec::new(),
            dissipation: Expr::zero(),
            outputs: Vec::new(),
            shapes: Vec::new(),
            truncation: None,
            regions: None,
            element: None,
            point: None,
            energy_span: None,
        };
        // The mesh sizes decide how many coordinates there are: a size out of range is
        // reported alone, before anything that depends on it.
        if !self.count_elements(file) {
            return model;
        }
        self.declare_items(file, &mut model);
        if model.name.is_empty() {
            self.error(Span::file_start(), "missing `model NAME;`");
        }
        if model.coordinates.is_empty() {
            self.error(
                Span::file_start(),
                "the model declares no coordinates (`coord NAME;`)",
            );
        }
        model.forces = vec![Expr::zero(); model.coordinates.len()];
        self.declare_inputs_and_space(file, &mut model);
        let mut shape_spans = Vec::new();
        for item in &file.items {
            self.define(item, &mut model);
            if let Item::Shape(d, _, _) = item {
                if model.shapes.len() > shape_spans.len() {
                    shape_spans.push(d.name.span);
                }
            }
        }
        self.check_shape_pieces(&model, &shape_spans);
        let energy = file.items.iter().find_map(|item| match item {
            Item::Kinetic(e) | Item::Potential(e) | Item::Dissipation(e) => Some(e.span),
            _ => None,
        });
        model.energy_span = energy;
        model
    }

    /// The mesh size of each `space ... elements N`, needed before fields declare coordinates;
    /// false when one is out of range.
    fn count_elements(&mut self, file: &ModelFile) -> bool {
        let before = self.errors.len();
        for item in &file.items {
            if let Item::Space(x, _, _, Some((n, span))) = item {
                if (1..=MAX_ELEMENTS).contains(n) {
                    self.elements.entry(x.name.clone()).or_insert(*n);
                } else {
                    self.error(
                        *span,
                        format!("`elements {n}`: a mesh has 1 to {MAX_ELEMENTS} elements"),
                    );
                }
            }
        }
        self.errors.len() == before
    }

    /// The model's name, parameters and coordinates (those of fields too), and the names of
    /// local definitions so that a use before one is reported as such.
    fn declare_items(&mut self, file: &ModelFile, model: &mut Model) {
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
                    self.declare_coordinate(&d.name.name, d.name.span);
                    model.coordinates.push(d.clone());
                }
                Item::Field(w, kind, x, prefix) => self.declare_field(w, *kind, x, prefix, model),
                Item::Let(n, _) => {
                    self.later_lets
                        .entry(n.name.clone())
                        .or_insert(n.span.start);
                }
                _ => {}
            }
        }
    }

    /// A coordinate and its velocity `<name>_dot`.
    pub(super) fn declare_coordinate(&mut self, name: &str, span: Span) {
        let position = Named {
            name: name.to_string(),
            span,
        };
        self.declare(&position, SymbolKind::Coordinate);
        let velocity = Named {
            name: format!("{name}_dot"),
            span,
        };
        self.declare(&velocity, SymbolKind::Velocity);
        self.coordinates.push(TimeCoordinate::named(name));
    }

    /// Inputs with the coordinate each acts on, and the space variable with its mesh.
    fn declare_inputs_and_space(&mut self, file: &ModelFile, model: &mut Model) {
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
                    self.declare_space(n, lower, upper, elements.as_ref().map(|(_, s)| *s));
                }
                _ => {}
            }
        }
    }

    /// One item's definitions: fields and `let`s, energies, forces, outputs, truncation.
    fn define(&mut self, item: &Item, model: &mut Model) {
        match item {
            Item::Field(w, kind, x, prefix) => {
                self.later_lets.remove(&w.name);
                let field = match kind {
                    Interpolation::Hermite => self.hermite_field(w, x, prefix),
                    Interpolation::Linear => self.linear_field(x, prefix),
                };
                self.lets.insert(w.name.clone(), field);
            }
            Item::Let(n, value) => {
                if self.symbols.contains_key(&n.name) || self.lets.contains_key(&n.name) {
                    self.error(n.span, format!("`{}` is already defined", n.name));
                    return;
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
                        self.add_regions(model, e.span, coordinate, breaks, pieces, kinetic);
                    }
                }
            }
            Item::Dissipation(e) => {
                if let Some(d) = self.dissipation(e) {
                    model.dissipation += &d;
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
            Item::Output(..) | Item::Shape(..) if self.energies_only => {}
            Item::Output(..) if self.element.is_some() => {}
            Item::Output(d, e) => {
                if let Some(value) = self.scalar(e) {
                    self.check_no_space(&value, e.span, "an output");
                    model.outputs.push((d.clone(), value));
                }
            }
            Item::Shape(d, e, over) if self.element.is_some() => {
                // On the generic element a shape is kept when it analyses; one that does not
                // (a point at a node of the real mesh) leaves the shapes to the whole model.
                let before = self.errors.len();
                let shape = self.shape(d, e, over.as_ref());
                match (shape, self.errors.len() == before) {
                    (Some(shape), true) => model.shapes.push(shape),
                    _ => {
                        self.errors.truncate(before);
                        if let Some(mode) = &mut self.element {
                            mode.shapes_failed = true;
                        }
                    }
                }
            }
            Item::Shape(d, e, over) => {
                if let Some(shape) = self.shape(d, e, over.as_ref()) {
                    model.shapes.push(shape);
                }
            }
            Item::Truncate(names, order, span) => {
                let mut small = Vec::new();
                for n in names {
                    match self.truncated_names(n) {
                        Some(names) => small.extend(names),
                        None => self.unknown_truncated(n),
                    }
                }
                if *order < 0 {
                    self.error(*span, "the truncation order must be 0 or more");
                }
                model.truncation = Some((small, *order));
            }
            _ => {}
        }
    }

    pub(super) fn declare(&mut self, name: &Named, kind: SymbolKind) {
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

    /// The symbols a name in `truncate` stands for: a coordinate or a velocity itself; a
    /// field every one of its coordinates and their velocities (a deflection and its rate are
    /// small of the same order).
    fn truncated_names(&self, n: &Named) -> Option<Vec<String>> {
        if let Some(coordinates) = self.fields.get(&n.name) {
            let velocities = coordinates.iter().map(|c| format!("{c}_dot"));
            return Some(coordinates.iter().cloned().chain(velocities).collect());
        }
        let known = self
            .coordinates
            .iter()
            .any(|c| *c.position == *n.name || *c.velocity == *n.name);
        known.then(|| vec![n.name.clone()])
    }

    fn unknown_truncated(&mut self, n: &Named) {
        let coordinates = self.coordinates.iter().map(|c| format!("`{}`", c.position));
        let fields = self.fields.keys().map(|f| format!("`{f}`"));
        let declared: Vec<String> = coordinates.chain(fields).collect();
        self.error(
            n.span,
            format!(
                "`truncate` takes coordinates, their velocities and fields; `{}` is none of them; declared: {}",
                n.name,
                declared.join(", ")
            ),
        );
    }

    pub(super) fn coordinate_index(&self, n: &Named) -> Option<usize> {
        self.coordinates.iter().position(|c| *c.position == *n.name)
    }

    fn unknown_coordinate(&mut self, n: &Named) {
        let declared: Vec<String> = self
            .coordinates
            .iter()
            .map(|c| format!("`{}`", c.position))
            .collect();
        let notes = crate::lang::spelling::lookalikes(&n.name)
            .map(|notes| format!("{notes}; "))
            .unwrap_or_default();
        self.error(
            n.span,
            format!(
                "unknown coordinate `{}`; {notes}declared: {}",
                n.name,
                declared.join(", ")
            ),
        );
    }

    pub(super) fn check_no_space(&mut self, value: &Expr, span: Span, what: &str) -> bool {
        let space = self.spaces.iter().find(|s| value.depends_on(&s.name));
        if let Some(x) = space.map(|s| s.name.clone()) {
            self.error(span, format!("{what} still depends on `{x}`: integrate it over the beam with `integral(..., {x})` or evaluate it with `at(..., {x}, value)`"));
            return false;
        }
        true
    }

    pub(super) fn check_energy(&mut self, value: &Expr, span: Span, which: &str) -> bool {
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
            let names = value.names();
            if let Some(v) = self
                .coordinates
                .iter()
                .find(|c| names.contains(&*c.velocity))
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
}
