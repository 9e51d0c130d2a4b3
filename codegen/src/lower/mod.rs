//! Lowering: the outputs of a model as one straight-line program. Uses [`crate::algebra`] and
//! [`crate::mechanics`] (and, through them, the language's declarations).
//!
//! - [`dag`]: the plain IR, a flat list of nodes in topological order, with its interpreter and
//!   operation counts; it knows nothing of how it was built.
//! - [`cse`]: the pass that builds a DAG from polynomials, sharing common subexpressions and
//!   factoring (Horner, rational roots), trying several orders and keeping the cheapest.
//! - [`kernels`]: all kernels of a model in one value, whole-model or on a mesh.
//! - [`element_inputs`]: the inputs an element kernel reads.
//! - [`kernel`]: what each kernel of a model computes (M, K, r, energies, outputs, forces) as
//!   DAGs with the meaning of every input and output, per mesh element where there is one.
//! - [`accelerations`]: the fused accelerations, M and `r - K q` followed by a straight-line
//!   `L D L^T` solve over the structural nonzeros of M, lowered into the same DAG.
//! - [`reassociate`]: the chains of products and sums flattened, the pairs of operands several
//!   of them hold built once, and each rebuilt to combine the operands ready first.
//! - [`prepared`]: a program split at its values of the parameters alone, computed once per
//!   parameter set.
//! - [`element`]: the kernels of one generic mesh element and of the terms outside the elements.

pub(crate) mod accelerations;
pub(crate) mod cse;
pub(crate) mod dag;
pub(crate) mod element;
pub(crate) mod element_change;
pub(crate) mod element_inputs;
pub(crate) mod kernel;
pub(crate) mod kernels;
pub(crate) mod prepared;
pub(crate) mod reassociate;
