//! The `shapes` function of a mesh model from element kernels: one element's samples of every
//! curve, the particle's points on its element and the points outside the mesh, assembled into
//! the model's vector of positions by a loop over the elements, so that its size does not
//! depend on the number of elements.

use proc_macro2::{Literal, TokenStream};
use quote::quote;

use crate::emit::body::{body, Parts};
use crate::emit::element::element_kernel;
use crate::emit::functions::{lints, Emitted};
use crate::emit::tokens::doc;
use crate::lower::element::ShapeKernels;
use crate::mechanics::ElementEquations;
use crate::plan::element::rest_program;
use crate::plan::element::{ElementKernel, ElementSignature};
use crate::plan::functions::{Destination, Names};

/// `shapes_element`, `shapes_particle` (with a particle) and the assembled `shapes`.
pub(crate) fn shape_functions(
    el: &ElementEquations,
    kernels: &ShapeKernels,
    names: &Names,
    limit: usize,
) -> Vec<Emitted> {
    let layout = &kernels.layout;
    let at = el.particle.as_ref().map_or(0, |(c, _)| *c);
    let element_len = kernels.element.slots.len();
    let mut out = vec![element_kernel(&ElementKernel::new(
        &kernels.element,
        ElementSignature::Shapes(element_len),
        "shapes_element",
        "beam element",
        at,
        limit,
    ))];
    let [curves, particles, _] = ShapeKernels::offsets(layout, el.elements);
    let lit = |v: usize| Literal::usize_unsuffixed(v);
    let per_curve = lit(2 * (layout.segments + 1));
    let segments = lit(layout.segments);
    let curve_offsets = curves.iter().map(|&o| lit(o));
    let curve_count = lit(curves.len());
    let element_len = lit(element_len);
    let particle = match (&kernels.particle, &el.particle) {
        (Some(kernel), Some((c, _))) => {
            let len = kernel.slots.len();
            out.push(element_kernel(&ElementKernel::new(
                kernel,
                ElementSignature::Shapes(len),
                "shapes_particle",
                "particle",
                at,
                limit,
            )));
            let u = names.coordinate(el.dof(0, *c).unwrap_or(0));
            let offsets = particles.iter().map(|&o| lit(o));
            let count = lit(particles.len());
            let len = lit(len);
            quote! {
                let e = locate(&nodes, q[#u]);
                let (qe, qde) = element_state(q, &[0.0; N], e);
                let mut t = [0.0; #len];
                shapes_particle(p, nodes[e], h_e, &qe, &qde, &mut t);
                let offsets: [usize; #count] = [#(#offsets),*];
                for (j, &o) in offsets.iter().enumerate() {
                    out[o] = t[2 * j];
                    out[o + 1] = t[2 * j + 1];
                }
            }
        }
        _ => TokenStream::new(),
    };
    let parts = Parts {
        name: "shapes_rest".into(),
        params: quote!(p: &Params, q: &[f64; N]),
        args: quote!(p, q),
    };
    let rest = body(
        &rest_program(&kernels.rest, Destination::Shapes, names, limit),
        &parts,
    );
    let stmts = &rest.statements;
    let lints = lints();
    let doc = doc(&format!(
        "Evaluates the positions of the `shape` items in the plane (`x` then `y` of each point, \
         shape after shape), what pictures of the arm draw. Assembled over the mesh from one \
         element's samples ({}), the particle's points on its element ({}) and the points \
         outside the mesh ({}).",
        kernels.element.dag.op_count(),
        kernels
            .particle
            .as_ref()
            .map_or_else(|| "none".to_string(), |k| k.dag.op_count().to_string()),
        kernels.rest.dag.op_count()
    ));
    out.push(Emitted {
        item: quote! {
            #doc
            #lints
            pub fn shapes(p: &Params, q: &[f64; N], out: &mut [f64; NS]) {
                *out = [0.0; NS];
                #(#stmts)*
                let nodes = mesh_nodes(p);
                let h_e = element_length(p);
                // Curve `c` holds sample `k` of element `e` as its point `e * segments + k`;
                // the nodes between elements are written once, by the element before them.
                let curves: [usize; #curve_count] = [#(#curve_offsets),*];
                for (e, &x_e) in nodes[..ELEMENTS].iter().enumerate() {
                    let (qe, qde) = element_state(q, &[0.0; N], e);
                    let mut t = [0.0; #element_len];
                    shapes_element(p, x_e, h_e, &qe, &qde, &mut t);
                    for (c, &o) in curves.iter().enumerate() {
                        for k in usize::from(e > 0)..=#segments {
                            let i = o + 2 * (e * #segments + k);
                            let j = c * #per_curve + 2 * k;
                            out[i] = t[j];
                            out[i + 1] = t[j + 1];
                        }
                    }
                }
                #particle
            }
        },
        helpers: rest.helpers,
        uses_sin: rest.uses_sin,
        uses_cos: rest.uses_cos,
    });
    out
}
