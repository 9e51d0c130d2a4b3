//! `flexlink_macros::model!("model/x.flex")`: the kernels of a model file, expanded in place.
//!
//! A thin shim over `flexlink_codegen::kernel_items`, the same function `flexlink generate` uses,
//! so the expansion and the checked-in `generated/` module are the same code. The path is
//! relative to the calling crate's `CARGO_MANIFEST_DIR`; the file is also `include_bytes!`-ed so
//! cargo rebuilds when it changes. A model error becomes one `compile_error!` at the literal,
//! next to stub items, so that the mistake is reported once instead of cascading.
#![forbid(unsafe_code)]

use std::path::PathBuf;

use proc_macro::TokenStream;
use proc_macro2::TokenStream as TokenStream2;
use quote::quote;
use syn::{parse_macro_input, LitStr};

/// Expands to the kernel items of the model file at the given path (relative to the crate).
#[proc_macro]
pub fn model(input: TokenStream) -> TokenStream {
    let lit = parse_macro_input!(input as LitStr);
    expand(&lit).into()
}

fn expand(lit: &LitStr) -> TokenStream2 {
    let relative = lit.value();
    let Ok(dir) = std::env::var("CARGO_MANIFEST_DIR") else {
        return failure(
            lit,
            "`CARGO_MANIFEST_DIR` is not set; build with cargo",
            None,
        );
    };
    let path = PathBuf::from(dir).join(&relative);
    let text = match std::fs::read_to_string(&path) {
        Ok(text) => text,
        Err(e) => {
            let message = format!("cannot read model `{relative}`: {e}");
            return failure(lit, &message, None);
        }
    };
    let absolute = path.to_string_lossy().into_owned();
    let eom = match flexlink_codegen::EquationsOfMotion::from_source(&text) {
        Ok(eom) => eom,
        Err(d) => return failure(lit, &d.render(&relative, &text), Some(&absolute)),
    };
    match flexlink_codegen::kernel_items(&eom) {
        Ok(items) => quote! {
            const _: &[u8] = include_bytes!(#absolute);
            #items
        },
        Err(e) => failure(lit, &e.to_string(), Some(&absolute)),
    }
}

/// `compile_error!` at the literal plus stubs of the public items, still depending on the file.
fn failure(lit: &LitStr, message: &str, file: Option<&str>) -> TokenStream2 {
    let error = syn::Error::new(lit.span(), message).to_compile_error();
    let dependency = file.map(|f| {
        quote!(
            const _: &[u8] = include_bytes!(#f);
        )
    });
    quote! {
        #error
        #dependency
        /// Stub: the model did not compile.
        #[derive(Clone, Copy, Debug, Default, PartialEq)]
        pub struct Params {}
        /// Stub: the model did not compile.
        #[derive(Clone, Copy, Debug, Default, PartialEq)]
        pub struct Output {}
        /// Stub: the model did not compile.
        pub const N: usize = 0;
        /// Stub: the model did not compile.
        pub const NP: usize = 0;
        /// Stub: the model did not compile.
        pub const NU: usize = 0;
        /// Stub: the model did not compile.
        pub const NO: usize = 0;
        /// Stub: the model did not compile.
        pub const COORDINATES: [&str; 0] = [];
        /// Stub: the model did not compile.
        pub const PARAMETERS: [&str; 0] = [];
        /// Stub: the model did not compile.
        pub const INPUTS: [&str; 0] = [];
        /// Stub: the model did not compile.
        pub const OUTPUTS: [&str; 0] = [];
    }
}
