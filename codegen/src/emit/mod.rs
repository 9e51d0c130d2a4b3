//! Emission: printers of the function plan ([`crate::plan`]) as Rust (token streams built with `quote!`, files
//! formatted by prettyplease) and as C99. The top layer; uses [`crate::lower`], [`crate::mechanics`] and the
//! language's declarations for documentation.
//!
//! - [`body`]: the Rust printer of a program.
//! - [`c`]: the C99 printer of the same programs: a header and a source file per model.
//! - [`error`]: why a model could not be emitted.
//! - [`tokens`]: identifiers, index constants, literals and doc attributes.
//! - [`functions`]: the kernel functions described as data, and their emitter.
//! - [`accelerations`]: the fused accelerations, the solve's pivot checks and `q''` writes.
//! - [`prepared`]: the `Prepared` struct, the fused kernel's values of the parameters alone.
//! - [`module`]: `Params`, index constants, name arrays, the `Output` struct.
//! - [`mesh`]: element count, mesh nodes and the emitted element lookup.
//! - [`element_jacobian`]: the exact Jacobians of a mesh model from element kernels.
//! - [`kernel_trait`]: the `Kernel` type and its impl of `flexlink_kernel_api::Kernel`.
//! - [`items`]: every item of a model's kernel module, composed from the above.
//! - [`workspace`]: the files `flexlink generate` writes.
//! - [`source`]: a model file named as the user wrote it, to kernel items, a file or the
//!   macro's expansion, diagnostics rendered against that name.
//! - [`stub`]: the items of a model with errors, declarations only, so one mistake is one error.

pub(crate) mod accelerations;
pub(crate) mod body;
pub(crate) mod c;
pub(crate) mod element;
pub(crate) mod element_change;
pub(crate) mod element_jacobian;
pub(crate) mod element_shapes;
pub(crate) mod error;
pub(crate) mod functions;
pub(crate) mod items;
pub(crate) mod jacobian;
pub(crate) mod kernel_trait;
pub(crate) mod mesh;
pub(crate) mod module;
pub(crate) mod prepared;
pub(crate) mod source;
pub(crate) mod stub;
pub(crate) mod tokens;
pub(crate) mod workspace;
