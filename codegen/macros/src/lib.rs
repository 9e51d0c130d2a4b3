//! `flexlink_macros::model!("model/x.flex")`: the kernels of a model file, expanded in place.
//!
//! A thin shim over `flexlink_codegen::expand_model`, which emits with the same function as
//! `flexlink generate`, so the expansion and the checked-in `generated/` module are the same
//! code. The path is relative to the calling crate's `CARGO_MANIFEST_DIR`; the file is also
//! `include_bytes!`-ed so cargo rebuilds when it changes. A model error becomes one
//! `compile_error!` at the literal, with the text `flexlink derive` prints for the same file,
//! next to stub items matching the model's declarations, so that the mistake is reported once
//! instead of cascading.
//!
//! The expansion implements `flexlink_kernel_api::Kernel` for its `Kernel` type (naming it
//! `::flexlink_kernel_api::...`), so a crate using `model!` needs `flexlink-kernel-api` among
//! its dependencies; `flexlink::Compiled::from_kernel(arm::Kernel, params)` then runs it.
#![forbid(unsafe_code)]

use std::path::PathBuf;

use proc_macro::TokenStream;
use proc_macro2::TokenStream as TokenStream2;
use quote::quote;
use syn::parse::{Parse, ParseStream};
use syn::{parse_macro_input, Ident, LitInt, LitStr, Token};

/// Expands to the kernel items of the model file at the given path (relative to the crate):
/// `model!("model/x.flex")`, or `model!("model/x.flex", max_operations = 500)` to split every
/// function into parts of at most that many operations.
#[proc_macro]
pub fn model(input: TokenStream) -> TokenStream {
    let args = parse_macro_input!(input as Args);
    expand(&args.path, args.max_operations).into()
}

/// The macro's arguments.
struct Args {
    path: LitStr,
    max_operations: usize,
}

impl Parse for Args {
    fn parse(input: ParseStream) -> syn::Result<Args> {
        let path: LitStr = input.parse()?;
        let mut max_operations = flexlink_codegen::printers::MAX_OPERATIONS_PER_FUNCTION;
        if input.parse::<Option<Token![,]>>()?.is_some() && !input.is_empty() {
            let key: Ident = input.parse()?;
            if key != "max_operations" {
                return Err(syn::Error::new(
                    key.span(),
                    format!("unknown argument `{key}`; expected `max_operations`"),
                ));
            }
            input.parse::<Token![=]>()?;
            let value: LitInt = input.parse()?;
            max_operations = value.base10_parse()?;
            if max_operations == 0 {
                return Err(syn::Error::new(
                    value.span(),
                    "`max_operations` must be at least 1",
                ));
            }
            let _ = input.parse::<Option<Token![,]>>()?;
        }
        Ok(Args {
            path,
            max_operations,
        })
    }
}

/// The expansion for the path literal: the kernel items and the file dependency, or one
/// `compile_error!` at the literal with the message `flexlink derive` prints for the same file,
/// next to stub items that keep code using the module from failing too.
fn expand(lit: &LitStr, max_operations: usize) -> TokenStream2 {
    let relative = lit.value();
    let Ok(dir) = std::env::var("CARGO_MANIFEST_DIR") else {
        let message = "`CARGO_MANIFEST_DIR` is not set; build with cargo";
        return failure(
            lit,
            message,
            None,
            flexlink_codegen::printers::minimal_stub_items(),
        );
    };
    let path = PathBuf::from(dir).join(&relative);
    let text = match std::fs::read_to_string(&path) {
        Ok(text) => text,
        Err(e) => {
            let message = format!("cannot read model `{relative}`: {e}");
            return failure(
                lit,
                &message,
                None,
                flexlink_codegen::printers::minimal_stub_items(),
            );
        }
    };
    let absolute = path.to_string_lossy().into_owned();
    let expansion = flexlink_codegen::expand_model(&relative, &text, max_operations);
    match &expansion.error {
        None => {
            let items = &expansion.items;
            let warning = expansion.warning.as_deref().map(|w| warning(lit, w));
            quote! {
                const _: &[u8] = include_bytes!(#absolute);
                #warning
                #items
            }
        }
        Some(message) => failure(lit, message, Some(&absolute), expansion.items),
    }
}

/// A model warning as a compiler warning at the literal: stable macros cannot emit warnings,
/// but the use of a deprecated item can, and its note carries the rendered text.
fn warning(lit: &LitStr, text: &str) -> TokenStream2 {
    let note = format!("the model derives with a warning:\n{text}");
    quote::quote_spanned! {lit.span()=>
        const _: () = {
            #[deprecated(note = #note)]
            const MODEL_WARNING: () = ();
            MODEL_WARNING
        };
    }
}

/// `compile_error!` at the literal, the dependency on the file (when it exists) and the stubs.
fn failure(lit: &LitStr, message: &str, file: Option<&str>, stubs: TokenStream2) -> TokenStream2 {
    let error = syn::Error::new(lit.span(), message).to_compile_error();
    let dependency = file.map(|f| {
        quote!(
            const _: &[u8] = include_bytes!(#f);
        )
    });
    quote! {
        #error
        #dependency
        #stubs
    }
}

#[cfg(test)]
mod tests {
    use proc_macro2::TokenTree;

    use super::*;

    fn expand_path(path: &str) -> TokenStream2 {
        let lit = LitStr::new(path, proc_macro2::Span::call_site());
        expand(
            &lit,
            flexlink_codegen::printers::MAX_OPERATIONS_PER_FUNCTION,
        )
    }

    /// The messages of every `compile_error!` in an expansion.
    fn compile_errors(tokens: TokenStream2) -> Vec<String> {
        let trees: Vec<TokenTree> = tokens.into_iter().collect();
        let mut messages = Vec::new();
        for (i, tree) in trees.iter().enumerate() {
            if let (TokenTree::Ident(name), Some(TokenTree::Group(args))) = (tree, trees.get(i + 2))
            {
                if name == "compile_error" {
                    let lit: LitStr = syn::parse2(args.stream()).expect("a string argument");
                    messages.push(lit.value());
                }
            }
        }
        messages
    }

    /// The directory of the failing models as this crate names it.
    const FAIL: &str = "../../model/fail";

    #[test]
    fn every_failing_model_reports_what_the_command_line_reports() {
        let dir = format!("{}/{FAIL}", env!("CARGO_MANIFEST_DIR"));
        let mut stems: Vec<String> = std::fs::read_dir(&dir)
            .expect("model/fail exists")
            .filter_map(|e| e.ok().map(|e| e.path()))
            .filter(|p| p.extension().is_some_and(|x| x == "flex"))
            .filter_map(|p| Some(p.file_stem()?.to_str()?.to_string()))
            .collect();
        stems.sort();
        assert!(stems.len() >= 5, "{stems:?}");
        for stem in stems {
            let out = expand_path(&format!("{FAIL}/{stem}.flex"));
            let messages = compile_errors(out.clone());
            // The committed rendering of `flexlink derive model/fail/<stem>.flex`, with the
            // path as this crate writes it.
            let stderr = std::fs::read_to_string(format!("{dir}/{stem}.stderr"))
                .unwrap_or_else(|e| panic!("{stem}.stderr: {e}"));
            let expected = stderr.replace("model/fail/", &format!("{FAIL}/"));
            if !expected.contains(": error: ") {
                // A model that derives with warnings expands to its kernels and a
                // deprecation warning carrying the same text.
                assert!(messages.is_empty(), "{stem}: {messages:?}");
                let text = out.to_string();
                assert!(text.contains("deprecated"), "{stem}");
                assert!(text.contains("fn mass_and_rhs"), "{stem}");
                let warning = flexlink_codegen::expand_model(
                    &format!("{FAIL}/{stem}.flex"),
                    &std::fs::read_to_string(format!("{dir}/{stem}.flex")).expect("model"),
                    flexlink_codegen::printers::MAX_OPERATIONS_PER_FUNCTION,
                )
                .warning;
                assert_eq!(warning.map(|w| format!("{w}\n")), Some(expected), "{stem}");
                continue;
            }
            assert_eq!(messages.len(), 1, "{stem}: {messages:?}");
            assert_eq!(format!("{}\n", messages[0]), expected, "{stem}");
            assert!(out.to_string().contains("include_bytes"), "{stem}");
        }
    }

    #[test]
    fn a_model_error_comes_with_stubs_of_its_declarations() {
        let path = "../../tests/ui/broken_model.flex";
        let out = expand_path(path);
        let text = out.to_string();
        assert_eq!(compile_errors(out).len(), 1, "{text}");
        assert!(
            text.contains("../../tests/ui/broken_model.flex:7:17:"),
            "{text}"
        );
        assert!(text.contains("thta_dot"), "{text}");
        assert!(text.contains("include_bytes"), "{text}");
        let source = std::fs::read_to_string(format!("{}/{path}", env!("CARGO_MANIFEST_DIR")))
            .expect("the model exists");
        assert!(text.ends_with(&flexlink_codegen::printers::stub_items(&source).to_string()));
        assert!(text.contains("pub m : f64"), "{text}");
        assert!(text.contains("pub const THETA : usize = 0"), "{text}");
        assert!(text.contains("pub const N : usize = 1"), "{text}");
    }

    #[test]
    fn a_missing_file_is_one_error_with_the_minimal_stubs_and_no_dependency() {
        let out = expand_path("model/no_such_model.flex");
        let text = out.to_string();
        let messages = compile_errors(out);
        assert_eq!(messages.len(), 1, "{text}");
        assert!(
            messages[0].starts_with("cannot read model `model/no_such_model.flex`: "),
            "{messages:?}"
        );
        assert!(!text.contains("include_bytes"), "{text}");
        assert!(text.ends_with(&flexlink_codegen::printers::minimal_stub_items().to_string()));
    }

    #[test]
    fn a_good_model_expands_to_the_kernel_items_and_its_file_dependency() {
        let out = expand_path("../../model/beam_particle.flex").to_string();
        assert!(!out.contains("compile_error"), "{out}");
        assert!(out.contains("include_bytes"));
        assert!(out.contains("pub fn eval"));
        assert!(out.contains("pub fn mass_matrix"));
    }

    #[test]
    fn a_mesh_model_expands_to_what_generate_writes_with_element_kernels() {
        let relative = "../../tests/ui/mesh_model.flex";
        let out = expand_path(relative).to_string();
        let path = format!("{}/{relative}", env!("CARGO_MANIFEST_DIR"));
        let text = std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{path}: {e}"));
        let eom = flexlink_codegen::EquationsOfMotion::from_source(&text)
            .unwrap_or_else(|d| panic!("{}", d.render(relative, &text)));
        let items = flexlink_codegen::kernel_items(&eom).unwrap_or_else(|e| panic!("{e}"));
        assert!(out.ends_with(&items.to_string()), "{out}");
        for f in [
            "eval_element",
            "mass_and_rhs_element",
            "mass_matrix_element",
            "eval_particle",
        ] {
            assert!(out.contains(&format!("fn {f}")), "{f} missing");
        }
        // One element kernel for the whole mesh, not one function per element.
        assert!(!out.contains("fn eval_element1"), "{out}");
        assert!(out.contains("pub fn element_of"));
    }
}
