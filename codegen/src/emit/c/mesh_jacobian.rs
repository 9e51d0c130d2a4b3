//! The C form of a mesh model's exact Jacobians: the element kernels of the derivatives (the
//! same programs as the Rust module's `jacobians_element` and `jacobians_particle`) and
//! `jacobians` assembling them over the mesh, as in [`crate::emit::element_jacobian`].

use crate::emit::c::header::{record, zero_matrix};
use crate::emit::c::kernels::{output_params, read_params};
use crate::emit::c::mesh::element_kernel;
use crate::emit::c::syntax::{args, block, line, list, roots, CNames, Function, C};
use crate::emit::element::rest_program;
use crate::emit::functions::{Destination, Names, Reads};
use crate::lower::element::MeshKernels;
use crate::mechanics::ElementEquations;

/// The `element_jacobians` type.
pub(crate) fn element_jacobians_type(out: &mut String, cn: &CNames) {
    let ne = cn.konst("NE");
    let field = |name: &str, doc: &str| (format!("double {name}[{ne}][{ne}]"), doc.to_string());
    record(
        out,
        "One element's exact derivatives in its own coordinates: rows are element equations, \
         columns element coordinates (`element_dof` maps both to the model's).",
        &cn.item("element_jacobians"),
        &[
            field("rhs_position", "`dr_i/dq_j` of the element's terms."),
            field("rhs_velocity", "`dr_i/dq'_j` of the element's terms."),
            field(
                "mass_position",
                "`sum_k dM_ik/dq_j qdd_k` of the element's terms.",
            ),
        ],
    );
}

/// `jacobians_element`, `jacobians_particle` and the assembled `jacobians`.
pub(crate) fn jacobian_functions(
    el: &ElementEquations,
    kernels: &MeshKernels,
    names: &Names,
    cn: &CNames,
    limit: usize,
    selecting: Option<&str>,
) -> Vec<Function> {
    let at = el.particle.as_ref().map_or(0, |(c, _)| *c);
    let mut functions = Vec::new();
    let sets = [
        ("element", Some(&kernels.element)),
        ("particle", kernels.particle.as_ref()),
    ];
    for (what, set) in sets {
        let Some(set) = set else { continue };
        functions.extend(element_kernel(
            &set.jacobians,
            "jacobians",
            &format!("jacobians_{what}"),
            what,
            at,
            cn,
            limit,
        ));
    }
    let rest = &kernels.rest_jacobians;
    let mut params = read_params(Reads::StateAndAcceleration, cn);
    let program = rest_program(rest, Destination::Jacobians, names, limit);
    let (stmts, helpers) = cn.program(&program, "jacobians_rest", &params, &args(&params));
    functions.extend(helpers);
    params.extend(output_params(Destination::Jacobians, cn));
    let (ne, dof) = (cn.konst("NE"), cn.item("element_dof"));
    let mut body = Vec::new();
    if program.parts.is_empty() && !roots(&program.statements).contains("inputs") {
        body.push(line("(void)inputs;"));
    }
    body.extend(zero_derivatives(cn, names.inputs.is_empty()));
    body.extend(stmts);
    let elements = cn.konst("ELEMENTS");
    body.push(line(format!("double nodes[{elements} + 1];")));
    body.push(line(format!("{}(p, nodes);", cn.item("mesh_nodes"))));
    body.push(line(format!(
        "const double h_e = {}(p);",
        cn.item("element_length")
    )));
    let state = cn.item("element_state");
    let terms = cn.item("element_jacobians");
    let mut each = vec![
        line(format!(
            "double qe[{ne}], qde[{ne}], qdde[{ne}], unused[{ne}];"
        )),
        line(format!("{state}(q, qd, e, qe, qde);")),
        line(format!("{state}(qdd, NULL, e, qdde, unused);")),
        line(format!("{terms} terms;")),
        zero_matrix("terms.rhs_position", &ne),
        zero_matrix("terms.rhs_velocity", &ne),
        zero_matrix("terms.mass_position", &ne),
        line(format!(
            "{}(p, nodes[e], h_e, qe, qde, qdde, &terms);",
            cn.item("jacobians_element")
        )),
    ];
    if let (Some(_), Some(u)) = (&kernels.particle, selecting) {
        each.push(block(
            format!("if (e == {}(nodes, q[{u}]))", cn.item("locate")),
            vec![line(format!(
                "{}(p, nodes[e], h_e, qe, qde, qdde, &terms);",
                cn.item("jacobians_particle")
            ))],
        ));
    }
    for m in ["rhs_position", "rhs_velocity", "mass_position"] {
        each.push(block(
            format!("for (int i = 0; i < {ne}; i++)"),
            vec![
                line(format!("const int gi = {dof}(e, i);")),
                block("if (gi < 0)", vec![line("continue;")]),
                block(
                    format!("for (int j = 0; j < {ne}; j++)"),
                    vec![
                        line(format!("const int gj = {dof}(e, j);")),
                        block(
                            "if (gj >= 0)",
                            vec![line(format!("out->{m}[gi][gj] += terms.{m}[i][j];"))],
                        ),
                    ],
                ),
            ],
        ));
    }
    body.push(block(format!("for (int e = 0; e < {elements}; e++)"), each));
    functions.push(Function {
        doc: format!(
            "Evaluates the exact derivatives `dr/dq`, `dr/dq'`, `dr/du` and `(dM/dq) qdd` at one \
             state and acceleration `qdd`, what Newton's method and linearization need. \
             Assembled over the mesh from one element kernel ({} per element, {} for the \
             particle on its element) and the derivatives of the terms outside the elements \
             ({}).",
            kernels.element.jacobians.dag.op_count(),
            kernels
                .particle
                .as_ref()
                .map(|s| s.jacobians.dag.op_count().to_string())
                .unwrap_or_else(|| "none".into()),
            rest.dag.op_count()
        ),
        signature: format!("void {}({})", cn.item("jacobians"), list(&params)),
        body,
        is_static: false,
    });
    functions
}

/// The statements that zero every block of `out`, `rhs_input` only where the model has
/// inputs (the struct has no such field otherwise).
fn zero_derivatives(cn: &CNames, no_inputs: bool) -> Vec<C> {
    let n = cn.konst("N");
    let mut zero = vec![
        zero_matrix("out->rhs_position", &n),
        zero_matrix("out->rhs_velocity", &n),
        zero_matrix("out->mass_position", &n),
    ];
    if !no_inputs {
        zero.push(block(
            format!("for (int i = 0; i < {n}; i++)"),
            vec![block(
                format!("for (int k = 0; k < {}; k++)", cn.konst("NU")),
                vec![line("out->rhs_input[i][k] = 0.0;")],
            )],
        ));
    }
    zero
}
