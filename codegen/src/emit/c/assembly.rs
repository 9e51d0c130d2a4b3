//! The C form of the functions assembled over a mesh ([`crate::plan::assembly`]): zero the
//! outputs, the terms outside the elements, then a loop over the elements that gathers each
//! element's state, calls its kernels and scatters its terms through `element_dof`.

use crate::emit::c::header::zero_matrix;
use crate::emit::c::kernels::{output_params, read_params};
use crate::emit::c::syntax::{args, block, line, list, roots, CNames, Function, C};
use crate::plan::assembly::{Assembly, Scatter, Shape};
use crate::plan::functions::{Destination, Names};

/// The statements that zero the outputs of a destination, field by field; the derivatives'
/// `rhs_input` only where the model has inputs (the struct has no such field otherwise).
fn zero_outputs(destination: Destination, cn: &CNames, has_inputs: bool) -> Vec<C> {
    let n = cn.konst("N");
    let zero_vector = |v: &str, len: &str| {
        block(
            format!("for (int i = 0; i < {len}; i++)"),
            vec![line(format!("{v}[i] = 0.0;"))],
        )
    };
    match destination {
        Destination::Output => {
            let mut zero = vec![
                zero_matrix("out->mass", &n),
                zero_matrix("out->stiffness", &n),
                zero_vector("out->rhs", &n),
                line("out->kinetic = 0.0;"),
                line("out->potential = 0.0;"),
                line("out->dissipated_power = 0.0;"),
            ];
            if cn.has_outputs {
                zero.push(zero_vector("out->outputs", &cn.konst("NO")));
            }
            zero
        }
        Destination::MassAndRhs => vec![zero_matrix("mass", &n), zero_vector("rhs", &n)],
        Destination::Jacobians => {
            let mut zero = vec![
                zero_matrix("out->rhs_position", &n),
                zero_matrix("out->rhs_velocity", &n),
                zero_matrix("out->mass_position", &n),
            ];
            if has_inputs {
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
        _ => vec![zero_matrix("out", &n)],
    }
}

/// One of the element's `terms` added into the model's output through `element_dof`.
fn scatter(s: &Scatter, cn: &CNames) -> C {
    let (ne, dof) = (cn.konst("NE"), cn.item("element_dof"));
    let (into, from) = (cn.place(&s.into), s.from);
    match s.shape {
        Shape::Matrix => block(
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
                            vec![line(format!("{into}[gi][gj] += terms.{from}[i][j];"))],
                        ),
                    ],
                ),
            ],
        ),
        Shape::Vector => block(
            format!("for (int i = 0; i < {ne}; i++)"),
            vec![
                line(format!("const int gi = {dof}(e, i);")),
                block(
                    "if (gi >= 0)",
                    vec![line(format!("{into}[gi] += terms.{from}[i];"))],
                ),
            ],
        ),
        Shape::Scalar => line(format!("{into} += terms.{from};")),
    }
}

/// An assembled function after the parts of its terms outside the elements: zero the
/// outputs, those terms, then each element's (and the particle's on its element) scattered
/// to the model's coordinates.
pub(crate) fn assembled(
    a: &Assembly,
    names: &Names,
    cn: &CNames,
    selecting: Option<&str>,
) -> Vec<Function> {
    let mut params = read_params(a.reads, cn);
    let program = &a.rest;
    let (stmts, mut functions) = cn.program(
        program,
        &format!("{}_rest", a.name),
        &params,
        &args(&params),
    );
    params.extend(output_params(a.destination, cn));
    let mut body = Vec::new();
    if a.reads.count() > 3
        && program.parts.is_empty()
        && !roots(&program.statements).contains("inputs")
    {
        body.push(line("(void)inputs;"));
    }
    body.extend(zero_outputs(a.destination, cn, !names.inputs.is_empty()));
    body.extend(stmts);
    let elements = cn.konst("ELEMENTS");
    let ne = cn.konst("NE");
    body.push(line(format!("double nodes[{elements} + 1];")));
    body.push(line(format!("{}(p, nodes);", cn.item("mesh_nodes"))));
    body.push(line(format!(
        "const double h_e = {}(p);",
        cn.item("element_length")
    )));
    let state = cn.item("element_state");
    let qd = if a.configuration() { "NULL" } else { "qd" };
    let (mut each, args) = if a.derivatives {
        let each = vec![
            line(format!(
                "double qe[{ne}], qde[{ne}], qdde[{ne}], unused[{ne}];"
            )),
            line(format!("{state}(q, {qd}, e, qe, qde);")),
            line(format!("{state}(qdd, NULL, e, qdde, unused);")),
            line(format!("{} terms;", cn.item("element_jacobians"))),
            zero_matrix("terms.rhs_position", &ne),
            zero_matrix("terms.rhs_velocity", &ne),
            zero_matrix("terms.mass_position", &ne),
        ];
        (each, "p, nodes[e], h_e, qe, qde, qdde, &terms")
    } else {
        let each = vec![
            line(format!("double qe[{ne}], qde[{ne}];")),
            line(format!("{state}(q, {qd}, e, qe, qde);")),
            line(format!("{} terms;", cn.item("element_terms"))),
            zero_matrix("terms.mass", &ne),
            zero_matrix("terms.stiffness", &ne),
            block(
                format!("for (int i = 0; i < {ne}; i++)"),
                vec![line("terms.rhs[i] = 0.0;")],
            ),
            line("terms.kinetic = 0.0;"),
            line("terms.potential = 0.0;"),
        ];
        (each, "p, nodes[e], h_e, qe, qde, &terms")
    };
    each.push(line(format!("{}({args});", cn.item(&a.kernel("element")))));
    if let (true, Some(u)) = (a.particle, selecting) {
        each.push(block(
            format!("if (e == {}(nodes, q[{u}]))", cn.item("locate")),
            vec![line(format!("{}({args});", cn.item(&a.kernel("particle"))))],
        ));
    }
    each.extend(a.scatter.iter().map(|s| scatter(s, cn)));
    body.push(block(format!("for (int e = 0; e < {elements}; e++)"), each));
    functions.push(Function {
        doc: a.doc.clone(),
        signature: format!("void {}({})", cn.item(a.name), list(&params)),
        body,
        is_static: false,
    });
    functions
}
