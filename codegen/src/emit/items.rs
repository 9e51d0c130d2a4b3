//! The items of a model's kernel module, composed from its parts: the model-level items
//! ([`crate::emit::module`]), the mesh items ([`crate::emit::mesh`]), one function per
//! [`crate::emit::functions::KernelFunction`] with its helpers, the fused accelerations
//! ([`crate::emit::accelerations`]), the `Kernel` type and its
//! trait impl ([`crate::emit::kernel_trait`]), and the `sin`/`cos` shims.
//!
//! The result is a token stream built with `quote!` (what the proc macro expands to);
//! [`crate::emit::workspace`] formats it into a file (what `generated/` holds). The kernels use
//! fixed-size arrays with constant indices only, never allocate, never panic and need nothing
//! but `core`; `sin`/`cos` go through private shims that call `libm` when the compiling crate
//! has a `libm` feature enabled, and the inherent `f64` methods otherwise (a crate without that
//! feature expands the macro inside `#[allow(unexpected_cfgs)]`).

use proc_macro2::TokenStream;
use quote::quote;

use crate::emit::accelerations::{accelerations_batch_function, accelerations_function};
use crate::emit::body::MAX_OPERATIONS_PER_FUNCTION;
use crate::emit::element::{element_functions, element_mesh_items};
use crate::emit::element_jacobian::{element_jacobian_functions, element_jacobians_struct};
use crate::emit::element_shapes::shape_functions;
use crate::emit::error::EmitError;
use crate::emit::functions::{emit_function, Emitted};
use crate::emit::jacobian::jacobians_struct;
use crate::emit::kernel_trait::{kernel_trait_items, mesh_kernel_items};
use crate::emit::mesh::{mesh_items, no_mesh_items, select};
use crate::emit::module::{check_names, module_items};
use crate::emit::prepared::{prepared_items, Split};
use crate::lower::element::MeshKernels;
use crate::lower::kernels::Kernels;
use crate::mechanics::EquationsOfMotion;
use crate::plan::assembly::assemblies;
use crate::plan::functions::{
    dissipated_power, kernel_functions, shapes, Destination, KernelFunction, Names, Reads,
};
use crate::plan::mesh::ElementMesh;

/// The items of a model's kernel module: what both the macro and `generated/` contain.
pub fn kernel_items(eom: &EquationsOfMotion) -> Result<TokenStream, EmitError> {
    kernel_items_split(eom, MAX_OPERATIONS_PER_FUNCTION)
}

/// [`kernel_items`] with functions split into parts of at most `max_operations` operations.
pub fn kernel_items_split(
    eom: &EquationsOfMotion,
    max_operations: usize,
) -> Result<TokenStream, EmitError> {
    let kernels = Kernels::new(eom)?;
    items(eom, &kernels, max_operations)
}

/// The items of a model's kernel module from kernels already built, every function split into
/// parts of at most `limit` operations.
pub(crate) fn items(
    eom: &EquationsOfMotion,
    kernels: &Kernels,
    limit: usize,
) -> Result<TokenStream, EmitError> {
    let limit = limit.max(1);
    check_names(eom)?;
    let names = Names::of(eom);
    if let Some(mesh) = &kernels.mesh {
        return element_items(eom, kernels, mesh, &names, limit);
    }
    let (mesh, select) = match &kernels.mass.elements {
        Some(el) => {
            let selecting = &names.coordinate(el.coordinate);
            let items = mesh_items(eom, el, &kernels.mass, limit, selecting)?;
            (items, Some(select(selecting)))
        }
        None => (no_mesh_items(eom), None),
    };
    let mut functions: Vec<Emitted> = kernel_functions(kernels)
        .iter()
        .map(|f| emit_function(f, &names, limit, select.as_ref()))
        .collect();
    if let Some(acc) = &kernels.accelerations {
        let split = Split::of(&acc.kernel);
        functions.push(prepared_items(&acc.kernel, &split, limit));
        functions.push(accelerations_function(acc, &split, &names, limit));
        functions.extend(accelerations_batch_function(acc, &split, &names, limit));
    }
    let module = module_items(eom, mesh);
    let jacobians = kernels.jacobians.as_ref().map(|_| jacobians_struct());
    let items = functions.iter().map(|f| &f.item);
    let helpers = functions.iter().flat_map(|f| &f.helpers);
    let shims = trig_shims(
        functions.iter().any(|f| f.uses_sin),
        functions.iter().any(|f| f.uses_cos),
    );
    let kernel = kernel_trait_items(eom, kernels);
    Ok(quote! {
        #module
        #jacobians
        #(#items)*
        #kernel
        #(#helpers)*
        #shims
    })
}

/// The items of a mesh model: element kernels and the assembly over the mesh.
fn element_items(
    eom: &EquationsOfMotion,
    kernels: &Kernels,
    mesh: &MeshKernels,
    names: &Names,
    limit: usize,
) -> Result<TokenStream, EmitError> {
    let el = &mesh.equations;
    let plan = ElementMesh::new(eom, el, mesh, limit)?;
    let (assembled, jacobians) = assemblies(&plan, mesh, names, limit);
    let consts = element_mesh_items(&plan, names);
    let mut functions = element_functions(&plan, mesh, &assembled, names, limit);
    functions.extend(element_jacobian_functions(
        &plan, mesh, &jacobians, names, limit,
    ));
    let jacobians = [jacobians_struct(), element_jacobians_struct()];
    let forces = KernelFunction {
        name: "generalized_forces",
        kernel: &kernels.forces,
        reads: Reads::State,
        destination: Destination::Forces,
        doc: "Evaluates the generalized forces Q of the inputs and `force` items (part of r)."
            .into(),
    };
    functions.push(emit_function(&forces, names, limit, None));
    let power = dissipated_power(&kernels.dissipation);
    functions.push(emit_function(&power, names, limit, None));
    match &mesh.shapes {
        // Element kernels for the shapes when every shape has an element form.
        Some(shapes) => functions.extend(shape_functions(el, shapes, names, limit)),
        None => {
            // Without element kernels for the shapes, `Kernels::new` built the whole mesh's.
            // A point at a coordinate (a particle) selects its element as the term-by-term
            // kernels do.
            if let Some(kernel) = &kernels.shapes {
                let selecting = kernel
                    .elements
                    .as_ref()
                    .map(|el| select(&names.coordinate(el.coordinate)));
                functions.push(emit_function(
                    &shapes(kernel),
                    names,
                    limit,
                    selecting.as_ref(),
                ));
            }
        }
    }
    let module = module_items(eom, consts);
    let kernel = kernel_trait_items(eom, kernels);
    let mesh_kernel = mesh_kernel_items(eom, el, mesh);
    let items = functions.iter().map(|f| &f.item);
    let helpers = functions.iter().flat_map(|f| &f.helpers);
    let shims = trig_shims(
        functions.iter().any(|f| f.uses_sin),
        functions.iter().any(|f| f.uses_cos),
    );
    Ok(quote! {
        #module
        #(#jacobians)*
        #(#items)*
        #kernel
        #mesh_kernel
        #(#helpers)*
        #shims
    })
}

/// Private `sin` and `cos` for the kernels that call them: through `libm` where the crate
/// enables it, else the inherent `f64` methods.
fn trig_shims(uses_sin: bool, uses_cos: bool) -> TokenStream {
    let sin_shim = uses_sin.then(|| {
        quote!(
            /// `sin` through `libm` where the crate enables it (for `no_std`), else `f64::sin`.
            #[cfg(feature = "libm")]
            #[inline(always)]
            fn sin(x: f64) -> f64 {
                ::libm::sin(x)
            }
            /// `sin` through `libm` where the crate enables it (for `no_std`), else `f64::sin`.
            #[cfg(not(feature = "libm"))]
            #[inline(always)]
            fn sin(x: f64) -> f64 {
                x.sin()
            }
        )
    });
    let cos_shim = uses_cos.then(|| {
        quote!(
            /// `cos` through `libm` where the crate enables it (for `no_std`), else `f64::cos`.
            #[cfg(feature = "libm")]
            #[inline(always)]
            fn cos(x: f64) -> f64 {
                ::libm::cos(x)
            }
            /// `cos` through `libm` where the crate enables it (for `no_std`), else `f64::cos`.
            #[cfg(not(feature = "libm"))]
            #[inline(always)]
            fn cos(x: f64) -> f64 {
                x.cos()
            }
        )
    });
    quote!(#sin_shim #cos_shim)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::emit::workspace::kernel_file;

    fn beam() -> EquationsOfMotion {
        let text = include_str!("../../../model/beam_particle.flex");
        EquationsOfMotion::from_source(text).expect("model derives")
    }

    /// Operations (`let` statements) of each function in the emitted items.
    fn operations_per_function(tokens: TokenStream) -> Vec<(String, usize)> {
        let file: syn::File = syn::parse2(tokens).expect("emitted code parses");
        file.items
            .iter()
            .filter_map(|item| match item {
                syn::Item::Fn(f) => Some((
                    f.sig.ident.to_string(),
                    f.block
                        .stmts
                        .iter()
                        .filter(|s| matches!(s, syn::Stmt::Local(_)))
                        .count(),
                )),
                _ => None,
            })
            .collect()
    }

    #[test]
    fn large_functions_are_split_into_parts_within_the_limit() {
        let eom = beam();
        let whole = operations_per_function(kernel_items(&eom).expect("emits"));
        assert!(whole.iter().all(|(name, _)| !name.contains("_part")));
        let split = operations_per_function(kernel_items_split(&eom, 60).expect("emits"));
        let parts: Vec<&(String, usize)> = split
            .iter()
            .filter(|(n, _)| n.starts_with("eval_part"))
            .collect();
        let eval_ops = whole
            .iter()
            .find(|(n, _)| n == "eval")
            .map_or(0, |(_, k)| *k);
        assert_eq!(parts.len(), eval_ops.div_ceil(60), "{split:?}");
        assert!(split.iter().all(|(_, k)| *k <= 60), "{split:?}");
        // Every operation is still emitted exactly once.
        assert_eq!(parts.iter().map(|(_, k)| k).sum::<usize>(), eval_ops);
    }

    #[test]
    fn element_functions_are_split_too_and_every_name_is_unique() {
        let text = include_str!("../../../tests/ui/mesh_model.flex");
        let eom = EquationsOfMotion::from_source(text).expect("model derives");
        let split = operations_per_function(kernel_items_split(&eom, 60).expect("emits"));
        assert!(split.iter().all(|(_, k)| *k <= 60), "{split:?}");
        for name in [
            "eval_particle_part0",
            "eval_element",
            "mass_matrix_particle",
        ] {
            assert!(
                split.iter().any(|(n, _)| n.starts_with(name)),
                "{name}: {split:?}"
            );
        }
        // `sin` and `cos` have one definition per `cfg`; every other name is unique.
        let mut names: Vec<&String> = split
            .iter()
            .map(|(n, _)| n)
            .filter(|n| *n != "sin" && *n != "cos")
            .collect();
        names.sort();
        let count = names.len();
        names.dedup();
        assert_eq!(names.len(), count);
        // One element kernel whatever the number of elements: no function per element.
        let whole = operations_per_function(kernel_items(&eom).expect("emits"));
        assert!(
            whole.iter().all(|(n, _)| !n.contains("_element0")),
            "{whole:?}"
        );
        let kernels = Kernels::new(&eom).expect("kernels build");
        let mesh = kernels.mesh.as_ref().expect("element kernels");
        let lets = whole
            .iter()
            .find(|(n, _)| n == "eval_element")
            .map(|(_, k)| *k);
        assert_eq!(lets, Some(mesh.element.fused.dag.temporaries()));
    }

    #[test]
    fn the_file_is_the_items_with_a_header() {
        let eom = beam();
        let file = kernel_file(&eom, "model/beam_particle.flex").expect("emits");
        let items: syn::File = syn::parse2(kernel_items(&eom).expect("emits")).expect("parses");
        assert!(file.starts_with(
            "// @generated from model/beam_particle.flex by flexlink generate; do not edit.\n"
        ));
        assert!(file.ends_with(&prettyplease::unparse(&items)));
    }
}
