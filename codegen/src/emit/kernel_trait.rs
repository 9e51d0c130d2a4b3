//! The module's one type for the runtime: `pub struct Kernel;` and its impl of
//! `::flexlink_kernel_api::Kernel<N>`, which forwards every trait function to the module's
//! function of the same name, so that one generic adapter (`flexlink::Compiled`) runs any
//! generated module: checked in, expanded by `model!` or written by `flexlink generate`.
//!
//! The impl names the module's own items unqualified and everything else by its full path
//! (`::flexlink_kernel_api::...`, `::core::...`): a crate using the module needs
//! `flexlink-kernel-api` as a dependency and nothing else in scope. Slices are checked for
//! length by the API crate's helpers, so the impl cannot panic.

use proc_macro2::TokenStream;
use quote::quote;

use crate::emit::tokens::{coordinate_const, doc};
use crate::lower::kernels::Kernels;
use crate::mechanics::EquationsOfMotion;

/// `pub struct Kernel;` and `impl ::flexlink_kernel_api::Kernel<N> for Kernel`.
pub(crate) fn kernel_trait_items(eom: &EquationsOfMotion, kernels: &Kernels) -> TokenStream {
    let name = &eom.name;
    let jacobians = jacobians_forwarder(kernels);
    let shapes = shape_items(eom);
    let accelerations = accelerations_forwarder(kernels);
    let prepared_type = match kernels.accelerations {
        Some(_) => quote!(
            type Prepared = Prepared;
        ),
        None => quote!(
            type Prepared = ();
        ),
    };
    let structure = mass_structure(eom);
    let struct_doc = doc(&format!(
        "The model `{name}` as a `flexlink_kernel_api::Kernel`, for `flexlink::Compiled`."
    ));
    quote! {
        #struct_doc
        #[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
        pub struct Kernel;

        impl ::flexlink_kernel_api::Kernel<N> for Kernel {
            type Params = Params;
            #prepared_type
            const NAME: &'static str = #name;
            const COORDINATES: [&'static str; N] = COORDINATES;
            const PARAMETERS: &'static [&'static str] = &PARAMETERS;
            const INPUTS: &'static [&'static str] = &INPUTS;
            const OUTPUTS: &'static [&'static str] = &OUTPUTS;
            const ELEMENT_COORDINATE: ::core::option::Option<usize> = ELEMENT_COORDINATE;
            const COORDINATE_UNITS: [&'static str; N] = COORDINATE_UNITS;
            const INPUT_UNITS: &'static [&'static str] = &INPUT_UNITS;
            const OUTPUT_UNITS: &'static [&'static str] = &OUTPUT_UNITS;
            const SHAPES: &'static [::flexlink_kernel_api::Shape] = &[#(#shapes),*];
            #structure

            fn params_from_slice(values: &[f64]) -> ::core::option::Option<Params> {
                match <[f64; NP] as ::core::convert::TryFrom<&[f64]>>::try_from(values) {
                    ::core::result::Result::Ok(values) => {
                        ::core::option::Option::Some(Params::from_array(values))
                    }
                    ::core::result::Result::Err(_) => ::core::option::Option::None,
                }
            }

            fn eval(
                p: &Params,
                q: &[f64; N],
                qd: &[f64; N],
                inputs: &[f64],
                out: &mut ::flexlink_kernel_api::Evaluation<N>,
            ) -> ::core::result::Result<(), ::flexlink_kernel_api::KernelError> {
                let inputs = ::flexlink_kernel_api::inputs::<NU>(inputs)?;
                let mut o = Output::ZERO;
                eval(p, q, qd, inputs, &mut o);
                out.mass = o.mass;
                out.stiffness = o.stiffness;
                out.rhs = o.rhs;
                out.kinetic = o.kinetic;
                out.potential = o.potential;
                ::core::result::Result::Ok(())
            }

            fn mass_and_rhs(
                p: &Params,
                q: &[f64; N],
                qd: &[f64; N],
                inputs: &[f64],
                mass: &mut [[f64; N]; N],
                rhs: &mut [f64; N],
            ) -> ::core::result::Result<(), ::flexlink_kernel_api::KernelError> {
                let inputs = ::flexlink_kernel_api::inputs::<NU>(inputs)?;
                mass_and_rhs(p, q, qd, inputs, mass, rhs);
                ::core::result::Result::Ok(())
            }

            fn generalized_forces(
                p: &Params,
                q: &[f64; N],
                qd: &[f64; N],
                inputs: &[f64],
                out: &mut [f64; N],
            ) -> ::core::result::Result<(), ::flexlink_kernel_api::KernelError> {
                let inputs = ::flexlink_kernel_api::inputs::<NU>(inputs)?;
                generalized_forces(p, q, qd, inputs, out);
                ::core::result::Result::Ok(())
            }

            fn outputs(
                p: &Params,
                q: &[f64; N],
                qd: &[f64; N],
                out: &mut [f64],
            ) -> ::core::result::Result<(), ::flexlink_kernel_api::KernelError> {
                let out = ::flexlink_kernel_api::outputs::<NO>(out)?;
                let mut o = Output::ZERO;
                eval(p, q, qd, &[0.0; NU], &mut o);
                *out = o.outputs;
                ::core::result::Result::Ok(())
            }

            fn shapes(
                p: &Params,
                q: &[f64; N],
                out: &mut [f64],
            ) -> ::core::result::Result<(), ::flexlink_kernel_api::KernelError> {
                let out = ::flexlink_kernel_api::outputs::<NS>(out)?;
                shapes(p, q, out);
                ::core::result::Result::Ok(())
            }

            fn dissipated_power(p: &Params, q: &[f64; N], qd: &[f64; N]) -> f64 {
                let mut power = 0.0;
                dissipated_power(p, q, qd, &mut power);
                power
            }

            fn element_of(p: &Params, q: &[f64; N]) -> ::core::option::Option<usize> {
                element_of(p, q)
            }

            fn mesh_bounds(p: &Params) -> (f64, f64) {
                let nodes = mesh_nodes(p);
                (nodes[0], nodes[ELEMENTS])
            }

            #accelerations

            #jacobians
        }
    }
}

/// `const MASS_STRUCTURE` of a mesh model: the field's coordinates (`FIELD_START`, two per
/// node) are the banded block, of half-bandwidth 3 (an element's four field coordinates span
/// two neighbouring nodes), and every other coordinate borders it. Nothing for a model without
/// a mesh, which keeps the trait's default `None`.
fn mass_structure(eom: &EquationsOfMotion) -> Option<TokenStream> {
    let el = eom.elements()?;
    let band = el.field_start..el.field_start + 2 * el.elements;
    let border = eom
        .coordinate_names()
        .iter()
        .enumerate()
        .filter(|(i, _)| !band.contains(i))
        .map(|(_, name)| coordinate_const(name))
        .collect::<Vec<_>>();
    Some(quote! {
        const MASS_STRUCTURE: ::core::option::Option<::flexlink_kernel_api::ArrowStructure> =
            ::core::option::Option::Some(::flexlink_kernel_api::ArrowStructure {
                band_start: FIELD_START,
                band_len: 2 * ELEMENTS,
                bandwidth: 3,
                border: &[#(#border),*],
            });
    })
}

/// The trait's `jacobians` forwarding to the module's exact Jacobians, where the module
/// emits them (every model; on a mesh assembled from element kernels).
fn jacobians_forwarder(kernels: &Kernels) -> Option<TokenStream> {
    kernels.jacobians.as_ref().map(|_| {
        quote! {
            fn jacobians(
                p: &Params,
                q: &[f64; N],
                qd: &[f64; N],
                inputs: &[f64],
                qdd: &[f64; N],
                out: &mut ::flexlink_kernel_api::Jacobians<N>,
                rhs_input: &mut [f64],
            ) -> ::core::result::Result<bool, ::flexlink_kernel_api::KernelError> {
                let inputs = ::flexlink_kernel_api::inputs::<NU>(inputs)?;
                if rhs_input.len() != N * NU {
                    return ::core::result::Result::Err(
                        ::flexlink_kernel_api::KernelError::OutputLength {
                            expected: N * NU,
                            got: rhs_input.len(),
                        },
                    );
                }
                let mut j = Jacobians::ZERO;
                jacobians(p, q, qd, inputs, qdd, &mut j);
                out.rhs_position = j.rhs_position;
                out.rhs_velocity = j.rhs_velocity;
                out.mass_position = j.mass_position;
                for (i, row) in j.rhs_input.iter().enumerate() {
                    for (c, v) in row.iter().enumerate() {
                        rhs_input[c * N + i] = *v;
                    }
                }
                ::core::result::Result::Ok(true)
            }
        }
    })
}

/// The `Shape` descriptions of the model's `shape` items, for the trait's `SHAPES`.
fn shape_items(eom: &EquationsOfMotion) -> Vec<TokenStream> {
    eom.shapes
        .iter()
        .map(|s| {
            let name = &s.declaration.name.name;
            let curve = s.over.is_some();
            let points = proc_macro2::Literal::usize_unsuffixed(s.points.len());
            let dimension = proc_macro2::Literal::usize_unsuffixed(s.dimension);
            let unit = s.declaration.unit.clone().unwrap_or_default();
            quote!(::flexlink_kernel_api::Shape {
                name: #name,
                curve: #curve,
                points: #points,
                dimension: #dimension,
                unit: #unit,
            })
        })
        .collect()
}

/// The trait's `prepare`, `accelerations_prepared` and `accelerations` forwarding to the fused
/// kernel, where the module emits it (every model without a mesh); mesh models prepare nothing,
/// keep the trait's defaults and their runtime solves with the arrow structure.
fn accelerations_forwarder(kernels: &Kernels) -> TokenStream {
    let Some(_) = &kernels.accelerations else {
        return quote! {
            fn prepare(_: &Params) {}
        };
    };
    quote! {
            fn prepare(p: &Params) -> Prepared {
                Prepared::new(p)
            }

            fn accelerations_prepared(
                prepared: &Prepared,
                q: &[f64; N],
                qd: &[f64; N],
                inputs: &[f64],
                qdd: &mut [f64; N],
            ) -> ::core::result::Result<bool, ::flexlink_kernel_api::KernelError> {
                let inputs = ::flexlink_kernel_api::inputs::<NU>(inputs)?;
                accelerations_prepared(prepared, q, qd, inputs, qdd)?;
                ::core::result::Result::Ok(true)
            }

            fn accelerations(
                p: &Params,
                q: &[f64; N],
                qd: &[f64; N],
                inputs: &[f64],
                qdd: &mut [f64; N],
            ) -> ::core::result::Result<bool, ::flexlink_kernel_api::KernelError> {
                let inputs = ::flexlink_kernel_api::inputs::<NU>(inputs)?;
                accelerations(p, q, qd, inputs, qdd)?;
                ::core::result::Result::Ok(true)
            }
    }
}

/// `impl ::flexlink_kernel_api::MeshKernel<N, NE> for Kernel` of a mesh model: the element
/// kernels, the particle's, the terms outside the elements and the layout as data, for a
/// runtime that assembles them itself over a mesh of any size.
pub(crate) fn mesh_kernel_items(
    eom: &EquationsOfMotion,
    el: &crate::mechanics::ElementEquations,
    mesh: &crate::lower::element::MeshKernels,
) -> TokenStream {
    let selecting = match el.particle.as_ref().map(|(c, _)| *c) {
        Some(c) => quote!(::core::option::Option::Some(#c)),
        None => quote!(::core::option::Option::None),
    };
    let reads_field = rest_reads_field(eom, el, mesh);
    let particle = match (&mesh.particle, &el.particle) {
        (Some(_), Some(_)) => quote! {
            fn eval_particle(
                p: &Params,
                x_e: f64,
                h_e: f64,
                qe: &[f64; NE],
                qde: &[f64; NE],
                out: &mut ::flexlink_kernel_api::ElementTerms<NE>,
            ) {
                let mut t = ElementTerms::ZERO;
                eval_particle(p, x_e, h_e, qe, qde, &mut t);
                add_terms(&t, out);
            }

            fn mass_and_rhs_particle(
                p: &Params,
                x_e: f64,
                h_e: f64,
                qe: &[f64; NE],
                qde: &[f64; NE],
                out: &mut ::flexlink_kernel_api::ElementTerms<NE>,
            ) {
                let mut t = ElementTerms::ZERO;
                mass_and_rhs_particle(p, x_e, h_e, qe, qde, &mut t);
                add_terms(&t, out);
            }

            fn jacobians_particle(
                p: &Params,
                x_e: f64,
                h_e: f64,
                (qe, qde, qdde): (&[f64; NE], &[f64; NE], &[f64; NE]),
                out: &mut ::flexlink_kernel_api::ElementJacobians<NE>,
            ) {
                let mut t = ElementJacobians::ZERO;
                t.rhs_position = out.rhs_position;
                t.rhs_velocity = out.rhs_velocity;
                t.mass_position = out.mass_position;
                jacobians_particle(p, x_e, h_e, qe, qde, qdde, &mut t);
                out.rhs_position = t.rhs_position;
                out.rhs_velocity = t.rhs_velocity;
                out.mass_position = t.mass_position;
            }
        },
        _ => TokenStream::new(),
    };
    quote! {
        /// Adds one element's terms in the module's form to the interface's.
        fn add_terms(t: &ElementTerms, out: &mut ::flexlink_kernel_api::ElementTerms<NE>) {
            for i in 0..NE {
                for j in 0..NE {
                    out.mass[i][j] += t.mass[i][j];
                    out.stiffness[i][j] += t.stiffness[i][j];
                }
                out.rhs[i] += t.rhs[i];
            }
            out.kinetic += t.kinetic;
            out.potential += t.potential;
        }

        impl ::flexlink_kernel_api::MeshKernel<N, NE> for Kernel {
            const LAYOUT: ::flexlink_kernel_api::MeshLayout = ::flexlink_kernel_api::MeshLayout {
                elements: ELEMENTS,
                field_start: FIELD_START,
                others: &ELEMENT_OTHERS,
                selecting: #selecting,
            };
            const REST_READS_FIELD: bool = #reads_field;
            const ELEMENT_MASS_CHANGING: &'static [(usize, usize)] = &ELEMENT_MASS_CHANGING;
            const ELEMENT_SHARED: usize = ELEMENT_SHARED;

            fn element_shared(p: &Params, qe: &[f64; NE], qde: &[f64; NE], out: &mut [f64]) {
                let mut o = [0.0; ELEMENT_SHARED];
                element_shared(p, qe, qde, &mut o);
                for (a, b) in out.iter_mut().zip(&o) {
                    *a = *b;
                }
            }

            fn rhs_and_changing_mass_element(
                p: &Params,
                x_e: f64,
                h_e: f64,
                (qe, qde): (&[f64; NE], &[f64; NE]),
                shared: &[f64],
                rhs: &mut [f64; NE],
                mass: &mut [f64],
            ) {
                let mut s = [0.0; ELEMENT_SHARED];
                for (a, b) in s.iter_mut().zip(shared) {
                    *a = *b;
                }
                let mut c = ElementChange::ZERO;
                rhs_and_changing_mass_element(p, x_e, h_e, qe, qde, &s, &mut c);
                *rhs = c.rhs;
                for (a, b) in mass.iter_mut().zip(&c.mass) {
                    *a = *b;
                }
            }

            fn mesh_span(p: &Params) -> (f64, f64) {
                let nodes = mesh_nodes(p);
                (nodes[0], nodes[ELEMENTS] - nodes[0])
            }

            fn eval_element(
                p: &Params,
                x_e: f64,
                h_e: f64,
                qe: &[f64; NE],
                qde: &[f64; NE],
                out: &mut ::flexlink_kernel_api::ElementTerms<NE>,
            ) {
                let mut t = ElementTerms::ZERO;
                eval_element(p, x_e, h_e, qe, qde, &mut t);
                out.mass = t.mass;
                out.stiffness = t.stiffness;
                out.rhs = t.rhs;
                out.kinetic = t.kinetic;
                out.potential = t.potential;
            }

            fn mass_and_rhs_element(
                p: &Params,
                x_e: f64,
                h_e: f64,
                qe: &[f64; NE],
                qde: &[f64; NE],
                out: &mut ::flexlink_kernel_api::ElementTerms<NE>,
            ) {
                let mut t = ElementTerms::ZERO;
                mass_and_rhs_element(p, x_e, h_e, qe, qde, &mut t);
                out.mass = t.mass;
                out.rhs = t.rhs;
            }

            fn jacobians_element(
                p: &Params,
                x_e: f64,
                h_e: f64,
                (qe, qde, qdde): (&[f64; NE], &[f64; NE], &[f64; NE]),
                out: &mut ::flexlink_kernel_api::ElementJacobians<NE>,
            ) {
                let mut t = ElementJacobians::ZERO;
                jacobians_element(p, x_e, h_e, qe, qde, qdde, &mut t);
                out.rhs_position = t.rhs_position;
                out.rhs_velocity = t.rhs_velocity;
                out.mass_position = t.mass_position;
            }

            #particle

            fn eval_rest(
                p: &Params,
                q: &[f64; N],
                qd: &[f64; N],
                inputs: &[f64],
                out: &mut ::flexlink_kernel_api::Evaluation<N>,
            ) -> ::core::result::Result<(), ::flexlink_kernel_api::KernelError> {
                let inputs = ::flexlink_kernel_api::inputs::<NU>(inputs)?;
                let mut o = Output::ZERO;
                eval_rest(p, q, qd, inputs, &mut o);
                out.mass = o.mass;
                out.stiffness = o.stiffness;
                out.rhs = o.rhs;
                out.kinetic = o.kinetic;
                out.potential = o.potential;
                ::core::result::Result::Ok(())
            }

            fn mass_and_rhs_rest(
                p: &Params,
                q: &[f64; N],
                qd: &[f64; N],
                inputs: &[f64],
                mass: &mut [[f64; N]; N],
                rhs: &mut [f64; N],
            ) -> ::core::result::Result<(), ::flexlink_kernel_api::KernelError> {
                let inputs = ::flexlink_kernel_api::inputs::<NU>(inputs)?;
                mass_and_rhs_rest(p, q, qd, inputs, mass, rhs);
                ::core::result::Result::Ok(())
            }

            fn jacobians_rest(
                p: &Params,
                (q, qd, qdd): (&[f64; N], &[f64; N], &[f64; N]),
                inputs: &[f64],
                out: &mut ::flexlink_kernel_api::Jacobians<N>,
                rhs_input: &mut [f64],
            ) -> ::core::result::Result<(), ::flexlink_kernel_api::KernelError> {
                let inputs = ::flexlink_kernel_api::inputs::<NU>(inputs)?;
                let rhs_input = ::flexlink_kernel_api::outputs::<{ N * NU }>(rhs_input)?;
                let mut j = Jacobians::ZERO;
                jacobians_rest(p, q, qd, inputs, qdd, &mut j);
                out.rhs_position = j.rhs_position;
                out.rhs_velocity = j.rhs_velocity;
                out.mass_position = j.mass_position;
                for (i, row) in j.rhs_input.iter().enumerate() {
                    for (c, v) in row.iter().enumerate() {
                        rhs_input[c * N + i] = *v;
                    }
                }
                ::core::result::Result::Ok(())
            }
        }
    }
}

/// Whether the terms outside the elements read or write a field coordinate (its value,
/// velocity or acceleration, or an entry of its row): then the element kernels assemble only
/// over the mesh they were generated for.
fn rest_reads_field(
    eom: &EquationsOfMotion,
    el: &crate::mechanics::ElementEquations,
    mesh: &crate::lower::element::MeshKernels,
) -> bool {
    use crate::lower::dag::{InputClass, Node};
    use crate::lower::kernel::Slot;
    let field = el.field_start..el.field_start + 2 * el.elements;
    let names = eom.coordinate_names();
    let is_field = |name: &str| {
        names[field.clone()]
            .iter()
            .any(|c| AsRef::<str>::as_ref(c) == name)
    };
    // The fused kernel's reads are those of M and r (`rest[1]`) and of the named outputs,
    // which the runtime drops off the kernel's own mesh; its writes count.
    let kernels = mesh
        .rest
        .iter()
        .chain(std::iter::once(&mesh.rest_jacobians));
    kernels.into_iter().enumerate().any(|(index, k)| {
        let reads = index != 0
            && k.dag.nodes().iter().any(|n| match n {
                Node::Input(i) => {
                    let (name, class) = &k.inputs[*i];
                    let base = match class {
                        InputClass::Coordinate => Some(name.as_str()),
                        InputClass::Velocity => name.strip_suffix("_dot"),
                        InputClass::Acceleration => name.strip_suffix("_ddot"),
                        _ => None,
                    };
                    base.is_some_and(is_field)
                }
                _ => false,
            });
        let writes = k.slots.iter().any(|s| match *s {
            Slot::Derivative(crate::lower::kernel::Block::RhsInput, i, _) | Slot::Rhs(i) => {
                field.contains(&i)
            }
            Slot::Mass(i, j) | Slot::Stiffness(i, j) | Slot::Derivative(_, i, j) => {
                field.contains(&i) || field.contains(&j)
            }
            _ => false,
        });
        reads || writes
    })
}
