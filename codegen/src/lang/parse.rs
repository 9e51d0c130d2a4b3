//! The model file grammar, parsed with syn so the same text works from a file and in the macro.
//!
//! ```text
//! //! Rotating beam with a sliding particle.
//! model beam_particle;
//! /// Beam mass per unit length.
//! param rho_a: "kg/m";
//! coord theta: "rad";
//! input tau: "N m" -> theta;
//! space x in 0..l elements 4;
//! field w = hermite(x, q);
//! let w = (3*(x/l)^2 - 2*(x/l)^3) * q1;
//! kinetic = integral(1/2*rho_a*dot(dt(p), dt(p)));
//! potential = integral(1/2*ei*d(w, x, 2)^2, x);
//! dissipation = 1/2*b*theta_dot^2;
//! force theta = -c*theta_dot;
//! output tip: "m" = at(w, x, l);
//! shape beam = p over x;
//! shape payload = at(p, x, u);
//! truncate q1, q2 above 1;
//! ```
//! A syntax error skips to the next `;`, so one run reports every broken item.

use proc_macro2::TokenStream;
use syn::parse::{ParseStream, Parser};
use syn::{Attribute, Ident, LitInt, LitStr, Token};

use crate::lang::ast::{parse_expr, Ast, Pos, Span};
use crate::lang::diagnostic::{Diagnostic, Diagnostics};
use crate::lang::positions::with_source_positions;

/// A name with its location.
#[derive(Clone, Debug, PartialEq)]
pub struct Named {
    /// The name.
    pub name: String,
    /// Where it was written.
    pub span: Span,
}

/// A declaration of a parameter, coordinate or input.
#[derive(Clone, Debug, PartialEq)]
pub struct Declaration {
    /// Its name.
    pub name: Named,
    /// Its unit, documentation only.
    pub unit: Option<String>,
    /// The `///` comment above it.
    pub doc: Option<String>,
}

/// One `;`-terminated item of a model file.
#[derive(Clone, Debug, PartialEq)]
pub enum Item {
    /// `model NAME;`
    Model(Named),
    /// `param NAME: "unit";`
    Param(Declaration),
    /// `coord NAME: "unit";`
    Coord(Declaration),
    /// `input NAME: "unit" -> COORD;` a generalized force on one coordinate.
    Input(Declaration, Named),
    /// `space NAME in LOWER..UPPER [elements N];` the spatial variable integrals run over,
    /// optionally cut into `N` equal finite elements.
    Space(Named, Ast, Ast, Option<(i64, Span)>),
    /// `field W = hermite(X, Q);` a beam deflection field on the mesh of `X`, interpolated by
    /// cubic Hermite polynomials, clamped at the lower end; declares the coordinates
    /// `Q1, Q2, ..., Q2N` (deflection and slope of each free node, from the hub out).
    /// `field W = linear(X, Q);` the same with linear elements, continuous but not smooth
    /// (torsion, axial stretch): `Q1, ..., QN`, the value at each free node.
    Field(Named, Interpolation, Named, Named),
    /// `let NAME = EXPR;`
    Let(Named, Ast),
    /// `kinetic = EXPR;` (several add up)
    Kinetic(Ast),
    /// `potential = EXPR;` (several add up)
    Potential(Ast),
    /// `dissipation = EXPR;` a Rayleigh dissipation function `D(q, q')` whose generalized
    /// forces are `-dD/dq'` (several add up)
    Dissipation(Ast),
    /// `force COORD = EXPR;` a further generalized force (damping, a spring to ground)
    Force(Named, Ast),
    /// `output NAME: "unit" = EXPR;`
    Output(Declaration, Ast),
    /// `shape NAME = EXPR over X;` a curve in the plane parameterised by the space variable
    /// `X`, or `shape NAME = EXPR;` a point: the geometry pictures of the arm draw.
    Shape(Declaration, Ast, Option<Named>),
    /// `truncate A, B above K;` drop equation terms of total degree above K in A, B.
    Truncate(Vec<Named>, i32, Span),
}

/// How a `field` interpolates between the nodes of its mesh.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Interpolation {
    /// Cubic Hermite elements: deflection and slope at each node (a beam in bending).
    Hermite,
    /// Linear elements: the value at each node (torsion, axial stretch).
    Linear,
}

/// A parsed model file: its leading `//!` text and its items.
#[derive(Clone, Debug, PartialEq, Default)]
pub struct ModelFile {
    /// The file's `//!` documentation.
    pub doc: Option<String>,
    /// Items in source order.
    pub items: Vec<Item>,
}

impl ModelFile {
    /// Parses a model's text, collecting every syntax error.
    pub fn parse(text: &str) -> Result<ModelFile, Diagnostics> {
        match ModelFile::parse_recovering(text) {
            (Some(file), errors) if errors.is_empty() => Ok(file),
            (_, errors) => Err(Diagnostics { items: errors }),
        }
    }

    /// The items that parse and every syntax error; no file when the text is not even a
    /// sequence of tokens (an unclosed bracket or string). Positions are real ones inside the
    /// macro too ([`with_source_positions`]).
    pub(crate) fn parse_recovering(text: &str) -> (Option<ModelFile>, Vec<Diagnostic>) {
        with_source_positions(|| {
            let tokens = match text.parse::<TokenStream>() {
                Ok(tokens) => tokens,
                Err(e) => {
                    let message = format!("cannot read the text: {e}");
                    return (None, vec![Diagnostic::new(Span::of(e.span()), message)]);
                }
            };
            let mut errors = Vec::new();
            let parser = |input: ParseStream| parse_file(input, &mut errors);
            let file = match parser.parse2(tokens) {
                Ok(file) => Some(file),
                Err(e) => {
                    errors.push(Diagnostic::new(Span::of(e.span()), e.to_string()));
                    None
                }
            };
            for d in &mut errors {
                d.span = at_end_if_unplaced(d.span, text);
            }
            (file, errors)
        })
    }
}

/// syn reports "unexpected end of input" at an empty span before the first character; the
/// place to show is after the last one.
fn at_end_if_unplaced(span: Span, text: &str) -> Span {
    let unplaced = span.start == span.end && span.start.line <= 1 && span.start.column <= 1;
    let trimmed = text.trim_end();
    if !unplaced || trimmed.is_empty() {
        return span;
    }
    let line = trimmed.lines().count().max(1);
    let column = trimmed.lines().last().map_or(0, |l| l.chars().count()) + 1;
    let end = Pos { line, column };
    Span { start: end, end }
}

fn doc_of(attrs: &[Attribute]) -> Option<String> {
    let lines: Vec<String> = attrs
        .iter()
        .filter(|a| a.path().is_ident("doc"))
        .filter_map(|a| match &a.meta {
            syn::Meta::NameValue(nv) => match &nv.value {
                syn::Expr::Lit(syn::ExprLit {
                    lit: syn::Lit::Str(s),
                    ..
                }) => Some(s.value().trim().to_string()),
                _ => None,
            },
            _ => None,
        })
        .collect();
    if lines.is_empty() {
        None
    } else {
        Some(lines.join("\n"))
    }
}

fn parse_file(input: ParseStream, errors: &mut Vec<Diagnostic>) -> syn::Result<ModelFile> {
    let inner = Attribute::parse_inner(input)?;
    let mut file = ModelFile {
        doc: doc_of(&inner),
        items: Vec::new(),
    };
    while !input.is_empty() {
        match parse_item(input) {
            Ok(item) => file.items.push(item),
            Err(e) => {
                errors.push(Diagnostic::new(Span::of(e.span()), e.to_string()));
                skip_past_semicolon(input)?;
            }
        }
    }
    Ok(file)
}

fn skip_past_semicolon(input: ParseStream) -> syn::Result<()> {
    input.step(|cursor| {
        let mut rest = *cursor;
        while let Some((tt, next)) = rest.token_tree() {
            rest = next;
            if let proc_macro2::TokenTree::Punct(p) = &tt {
                if p.as_char() == ';' {
                    break;
                }
            }
        }
        Ok(((), rest))
    })
}

fn named(input: ParseStream) -> syn::Result<Named> {
    let ident: Ident = input.parse()?;
    Ok(Named {
        name: ident.to_string(),
        span: Span::of(ident.span()),
    })
}

fn declaration(input: ParseStream, attrs: &[Attribute]) -> syn::Result<Declaration> {
    let name = named(input)?;
    let unit = if input.peek(Token![:]) {
        input.parse::<Token![:]>()?;
        Some(input.parse::<LitStr>()?.value())
    } else {
        None
    };
    Ok(Declaration {
        name,
        unit,
        doc: doc_of(attrs),
    })
}

const KEYWORDS: &str = "`model`, `param`, `coord`, `input`, `space`, `field`, `let`, `kinetic`, `potential`, `dissipation`, `force`, `output`, `shape` or `truncate`";

fn parse_item(input: ParseStream) -> syn::Result<Item> {
    let attrs = Attribute::parse_outer(input)?;
    let item = if input.peek(Token![let]) {
        input.parse::<Token![let]>()?;
        let name = named(input)?;
        input.parse::<Token![=]>()?;
        Item::Let(name, parse_expr(input)?)
    } else {
        let keyword: Ident = input
            .parse()
            .map_err(|e| syn::Error::new(e.span(), format!("expected an item: {KEYWORDS}")))?;
        match keyword.to_string().as_str() {
            "model" => Item::Model(named(input)?),
            "param" => Item::Param(declaration(input, &attrs)?),
            "coord" => Item::Coord(declaration(input, &attrs)?),
            "input" => {
                let decl = declaration(input, &attrs)?;
                input.parse::<Token![->]>()?;
                Item::Input(decl, named(input)?)
            }
            "space" => {
                let name = named(input)?;
                input.parse::<Token![in]>()?;
                let lower = parse_expr(input)?;
                input.parse::<Token![..]>()?;
                let upper = parse_expr(input)?;
                let elements = if input.peek(Ident) {
                    let word: Ident = input.parse()?;
                    if word != "elements" {
                        return Err(syn::Error::new(word.span(), "expected `elements N` or `;`"));
                    }
                    let n: LitInt = input.parse()?;
                    Some((n.base10_parse()?, Span::of(n.span())))
                } else {
                    None
                };
                Item::Space(name, lower, upper, elements)
            }
            "field" => {
                let name = named(input)?;
                input.parse::<Token![=]>()?;
                let function = named(input)?;
                let interpolation =
                    match function.name.as_str() {
                        "hermite" => Interpolation::Hermite,
                        "linear" => Interpolation::Linear,
                        _ => return Err(syn::Error::new(
                            input.span(),
                            "expected `hermite(x, q)` or `linear(x, q)`: the field interpolations",
                        )),
                    };
                let content;
                syn::parenthesized!(content in input);
                let space = named(&content)?;
                content.parse::<Token![,]>()?;
                let coords = named(&content)?;
                if !content.is_empty() {
                    let message = format!(
                        "`{}` takes the space variable and a coordinate prefix",
                        function.name
                    );
                    return Err(content.error(message));
                }
                Item::Field(name, interpolation, space, coords)
            }
            "kinetic" | "potential" | "dissipation" => {
                input.parse::<Token![=]>()?;
                let value = parse_expr(input)?;
                match keyword.to_string().as_str() {
                    "kinetic" => Item::Kinetic(value),
                    "potential" => Item::Potential(value),
                    _ => Item::Dissipation(value),
                }
            }
            "force" => {
                let coord = named(input)?;
                input.parse::<Token![=]>()?;
                Item::Force(coord, parse_expr(input)?)
            }
            "output" => {
                let decl = declaration(input, &attrs)?;
                input.parse::<Token![=]>()?;
                Item::Output(decl, parse_expr(input)?)
            }
            "shape" => {
                let decl = declaration(input, &attrs)?;
                input.parse::<Token![=]>()?;
                let value = parse_expr(input)?;
                let over = if input.peek(Ident) {
                    let word: Ident = input.parse()?;
                    if word != "over" {
                        return Err(syn::Error::new(
                            word.span(),
                            "expected `over X` (a curve along the space variable `X`) or `;`",
                        ));
                    }
                    Some(named(input)?)
                } else {
                    None
                };
                Item::Shape(decl, value, over)
            }
            "truncate" => {
                let mut names = vec![named(input)?];
                while input.peek(Token![,]) {
                    input.parse::<Token![,]>()?;
                    names.push(named(input)?);
                }
                let above: Ident = input.parse()?;
                if above != "above" {
                    return Err(syn::Error::new(
                        above.span(),
                        "expected `above` and the highest order kept",
                    ));
                }
                let order: LitInt = input.parse()?;
                let span = Span::of(order.span());
                Item::Truncate(names, order.base10_parse()?, span)
            }
            other => {
                return Err(syn::Error::new(
                    keyword.span(),
                    format!("unknown item `{other}`; expected {KEYWORDS}"),
                ));
            }
        }
    };
    // A missing `;` is reported at the last token of the item it ends, not at whatever follows
    // (the next item, or a doc comment above it).
    let end = input.cursor().prev_span();
    input
        .parse::<Token![;]>()
        .map_err(|_| syn::Error::new(end, "expected `;` at the end of this item"))?;
    Ok(item)
}
