//! Real line and column numbers for text parsed inside a procedural macro.
//!
//! Inside a proc macro, proc_macro2 hands out the compiler's spans, and tokens parsed from a
//! string there all sit at the macro's call site: a diagnostic would point at the macro, not at
//! the offending text of the model file. proc_macro2's own implementation (the one every
//! program outside a macro uses) records where each token of the string is, so parsing a model
//! runs under it; the tokens never leave the parser, only plain [`crate::lang::ast::Span`]s do.

/// Runs `f` with proc_macro2's own implementation, whose spans have real positions, and
/// returns to the compiler's (where there is one) afterwards, even if `f` panics.
///
/// Nothing `f` creates may be mixed with tokens made outside it: the two implementations do not
/// combine. Everything the parser returns is plain data.
pub(crate) fn with_source_positions<T>(f: impl FnOnce() -> T) -> T {
    /// Undoes the switch when dropped.
    struct Restore;
    impl Drop for Restore {
        fn drop(&mut self) {
            proc_macro2::fallback::unforce();
        }
    }
    proc_macro2::fallback::force();
    let _restore = Restore;
    f()
}
