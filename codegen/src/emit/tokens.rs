//! Tokens and names shared by every emitted item: identifiers, the index constants, literals
//! and doc attributes.

use std::fmt::Write as _;

use proc_macro2::{Ident, Literal, Span, TokenStream};
use quote::quote;

use crate::lang::parse::Declaration;

/// A Rust identifier at the call site.
pub(crate) fn ident(name: &str) -> Ident {
    Ident::new(name, Span::call_site())
}

/// The index constant of a coordinate, e.g. `THETA`.
pub(crate) fn coordinate_const(name: &str) -> Ident {
    ident(&name.to_uppercase())
}

/// The index constant of an input, e.g. `IN_TAU`.
pub(crate) fn input_const(name: &str) -> Ident {
    ident(&format!("IN_{}", name.to_uppercase()))
}

/// The index constant of a named output, e.g. `OUT_TIP`.
pub(crate) fn output_const(name: &str) -> Ident {
    ident(&format!("OUT_{}", name.to_uppercase()))
}

/// An `f64` literal, its sign as a separate token as `quote!` needs it.
pub(crate) fn literal(v: f64) -> TokenStream {
    let lit = Literal::f64_unsuffixed(v.abs());
    if v.is_sign_negative() {
        quote!(-#lit)
    } else {
        quote!(#lit)
    }
}

/// A `#[doc]` attribute with a leading space, as `///` writes it.
pub(crate) fn doc(text: &str) -> TokenStream {
    let text = format!(" {text}");
    quote!(#[doc = #text])
}

/// The documentation sentence of a declaration: kind, name, doc text and unit.
pub(crate) fn describe(d: &Declaration, kind: &str) -> String {
    let mut s = format!("{kind} `{}`", d.name.name);
    if let Some(doc) = &d.doc {
        let doc = doc.split_whitespace().collect::<Vec<_>>().join(" ");
        let _ = write!(s, ": {}", doc.trim_end_matches('.'));
    }
    if let Some(unit) = &d.unit {
        let _ = write!(s, ", in `{unit}`");
    }
    s.push('.');
    s
}

/// An argument name, `_`-prefixed when the body does not read it.
pub(crate) fn argument(used: bool, name: &str) -> Ident {
    if used {
        ident(name)
    } else {
        ident(&format!("_{name}"))
    }
}
