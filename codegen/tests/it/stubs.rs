//! Stub items of broken models: the public items of the real kernel module with bodies that
//! compute zeros, so that code using a broken model's kernels type-checks and the model's own
//! diagnostic is the only error.

use std::collections::BTreeMap;

use flexlink_codegen::{
    kernel_items, language::Declaration, printers::minimal_stub_items, printers::stub_items,
    EquationsOfMotion, Expr,
};
use quote::ToTokens;

fn read(relative: &str) -> String {
    let path = format!("{}/../{relative}", env!("CARGO_MANIFEST_DIR"));
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"))
}

/// The public interface of emitted items: each `pub` item by name, functions by their
/// signature without parameter names (a stub that reads nothing names them `_p`), structs with
/// their public fields, constants and impl blocks' public signatures in full, doc comments left
/// out.
fn interface(items: proc_macro2::TokenStream) -> BTreeMap<String, String> {
    let file: syn::File = syn::parse2(items).expect("emitted code parses");
    let public = |v: &syn::Visibility| matches!(v, syn::Visibility::Public(_));
    let no_docs = |attrs: &mut Vec<syn::Attribute>| attrs.retain(|a| !a.path().is_ident("doc"));
    let signature = |sig: &syn::Signature| {
        let inputs: Vec<String> = sig
            .inputs
            .iter()
            .map(|a| match a {
                syn::FnArg::Typed(t) => t.ty.to_token_stream().to_string(),
                syn::FnArg::Receiver(r) => r.to_token_stream().to_string(),
            })
            .collect();
        let output = sig.output.to_token_stream();
        format!("fn {}({}) {output}", sig.ident, inputs.join(", "))
    };
    let mut out = BTreeMap::new();
    for (k, item) in file.items.into_iter().enumerate() {
        match item {
            syn::Item::Fn(f) if public(&f.vis) => {
                out.insert(f.sig.ident.to_string(), signature(&f.sig));
            }
            syn::Item::Struct(mut s) if public(&s.vis) => {
                no_docs(&mut s.attrs);
                // Private fields are no interface: `Prepared` holds as many values as the
                // derivation finds, which a stub does not know.
                if let syn::Fields::Named(named) = &mut s.fields {
                    named.named = std::mem::take(&mut named.named)
                        .into_iter()
                        .filter(|f| public(&f.vis))
                        .collect();
                }
                s.fields.iter_mut().for_each(|f| no_docs(&mut f.attrs));
                out.insert(s.ident.to_string(), s.to_token_stream().to_string());
            }
            // How many values the element kernels share and which element mass entries change
            // with the state are known only after the derivation, which a stub does not have:
            // those constants' types are compared.
            syn::Item::Const(c)
                if public(&c.vis)
                    && [
                        "ELEMENT_SHARED",
                        "ELEMENT_MASS_CHANGES",
                        "ELEMENT_MASS_CHANGING",
                    ]
                    .contains(&c.ident.to_string().as_str()) =>
            {
                out.insert(c.ident.to_string(), c.ty.to_token_stream().to_string());
            }
            syn::Item::Const(mut c) if public(&c.vis) => {
                no_docs(&mut c.attrs);
                out.insert(c.ident.to_string(), c.to_token_stream().to_string());
            }
            syn::Item::Impl(i) => {
                let name = format!(
                    "impl {} for {} #{k}",
                    i.trait_
                        .as_ref()
                        .map_or(String::new(), |t| t.1.to_token_stream().to_string()),
                    i.self_ty.to_token_stream()
                );
                let members: Vec<String> = i
                    .items
                    .iter()
                    .map(|m| match m {
                        syn::ImplItem::Fn(f) => signature(&f.sig),
                        syn::ImplItem::Const(c) => {
                            format!("const {}: {}", c.ident, c.ty.to_token_stream())
                        }
                        syn::ImplItem::Type(t) => t.to_token_stream().to_string(),
                        other => other.to_token_stream().to_string(),
                    })
                    .collect();
                out.insert(name, members.join("; "));
            }
            _ => {}
        }
    }
    out
}

#[test]
fn the_stubs_of_a_model_have_exactly_its_public_items() {
    // Mesh models too: their element functions and mesh lookup come with the declarations.
    for model in [
        "model/beam_particle.flex",
        "model/flexible_link.flex",
        "tests/ui/mesh_model.flex",
    ] {
        let text = read(model);
        let eom = EquationsOfMotion::from_source(&text).expect("model derives");
        let real = interface(kernel_items(&eom).expect("emits"));
        let stub = interface(stub_items(&text));
        assert_eq!(stub, real, "{model}");
        assert!(
            real.contains_key("eval") && real.contains_key("Params"),
            "{real:?}"
        );
    }
}

#[test]
fn a_model_with_errors_keeps_every_declaration_in_its_stubs() {
    // `mass` is unknown and `thta` is not a coordinate: `tau` acts on nothing and is left out.
    let stub = interface(stub_items(&read("model/fail/unknown_names.flex")));
    assert!(stub["Params"].contains("pub l : f64"), "{stub:?}");
    assert_eq!(stub["N"], "pub const N : usize = 1 ;");
    assert_eq!(stub["THETA"], "pub const THETA : usize = 0 ;");
    assert_eq!(stub["NU"], "pub const NU : usize = 0 ;");
    // An output whose expression fails is declared all the same.
    let text = "model m; param k; coord y; output tip: \"m\" = at(y, x, 1); potential = 1/2*k*y^2;";
    assert!(EquationsOfMotion::from_source(text).is_err());
    let stub = interface(stub_items(text));
    assert_eq!(stub["OUT_TIP"], "pub const OUT_TIP : usize = 0 ;");
    assert_eq!(stub["NO"], "pub const NO : usize = 1 ;");
}

#[test]
fn items_that_do_not_parse_are_left_out_and_the_others_kept() {
    let text = "model arm;\nparam rho_a: \"kg/m\";\nparam ei;\ncoord theta;\n\
                kinetic = 1/2*rho_a*theta_dot^2 +;\nparam g h;\n";
    assert!(EquationsOfMotion::from_source(text).is_err());
    let stub = interface(stub_items(text));
    assert!(stub["Params"].contains("pub rho_a : f64"), "{stub:?}");
    assert!(stub["Params"].contains("pub ei : f64"), "{stub:?}");
    assert!(!stub["Params"].contains("pub g"), "{stub:?}");
    assert_eq!(stub["N"], "pub const N : usize = 1 ;");
}

#[test]
fn a_name_declared_twice_is_stubbed_once() {
    let text = "model m; param k; param k; coord y; coord y; input f -> y; input f -> y;\n\
                potential = 1/2*k*y^2;";
    assert!(EquationsOfMotion::from_source(text).is_err());
    let stub = interface(stub_items(text));
    assert_eq!(stub["Params"].matches("pub k").count(), 1, "{stub:?}");
    assert_eq!(stub["N"], "pub const N : usize = 1 ;");
    assert_eq!(stub["NU"], "pub const NU : usize = 1 ;");
}

#[test]
fn unreadable_text_gets_the_stubs_of_a_model_without_declarations() {
    let minimal = interface(minimal_stub_items());
    assert_eq!(minimal["N"], "pub const N : usize = 0 ;");
    assert!(minimal.contains_key("eval") && minimal.contains_key("Output"));
    // An unclosed bracket leaves not even tokens to read.
    let stub = interface(stub_items("model m; coord y; kinetic = (y_dot;"));
    assert_eq!(stub, minimal);
    assert_eq!(
        EquationsOfMotion::declarations_of("model m; coord y; kinetic = (y_dot;"),
        None
    );
}

#[test]
fn declarations_only_equations_are_zero_with_the_real_names() {
    let text = read("model/beam_particle.flex");
    let eom = EquationsOfMotion::from_source(&text).expect("model derives");
    let outline = EquationsOfMotion::declarations_of(&text).expect("declarations read");
    assert_eq!(outline.name, eom.name);
    assert_eq!(outline.doc, eom.doc);
    assert_eq!(outline.parameters, eom.parameters);
    assert_eq!(outline.coordinates, eom.coordinates);
    assert_eq!(outline.inputs, eom.inputs);
    let names = |o: &[(Declaration, Expr)]| o.iter().map(|(d, _)| d.clone()).collect::<Vec<_>>();
    assert_eq!(names(&outline.outputs), names(&eom.outputs));
    assert!(outline.outputs.iter().all(|(_, e)| e.is_zero()));
    assert!(outline.mass.iter().flatten().all(|e| e.is_zero()));
    assert!(outline.rhs.iter().all(|e| e.is_zero()));
    assert!(outline.kinetic.is_zero() && outline.potential.is_zero());
}
