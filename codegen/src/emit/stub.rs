//! Stub items for a model with errors: the items its kernel module would have, with bodies that
//! compute zeros, so that code using them still type-checks and the model's own diagnostic is
//! the only error a user sees (thiserror's `fallback.rs` does the same for its derive).
//!
//! The stubs go through the ordinary emitter ([`kernel_items`]) with the model's
//! declarations-only equations ([`EquationsOfMotion::declarations_of`]), so they have exactly
//! the real `Params` fields, constants, names, `Output` and function signatures, and follow
//! every change of the emitter without a second list of items.

use proc_macro2::TokenStream;

use crate::emit::items::kernel_items;
use crate::mechanics::EquationsOfMotion;

/// The stub kernel items of a model's text that fails to derive: its declarations as far as
/// they can be read, else [`minimal_stub_items`].
pub fn stub_items(text: &str) -> TokenStream {
    EquationsOfMotion::declarations_of(text)
        .and_then(|eom| kernel_items(&eom).ok())
        .unwrap_or_else(minimal_stub_items)
}

/// The stub kernel items when not even the declarations can be read (an unreadable file, an
/// unclosed bracket): those of a model that declares nothing, `N = 0`.
pub fn minimal_stub_items() -> TokenStream {
    EquationsOfMotion::declarations_of("")
        .and_then(|eom| kernel_items(&eom).ok())
        .unwrap_or_default()
}
