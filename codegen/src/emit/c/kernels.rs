//! The C kernel functions of a model: the same [`KernelFunction`] list and the same programs as
//! the Rust module, printed as C; on a mesh of piecewise terms the per-element functions and
//! the `switch` on the element that holds the state.

use crate::emit::c::syntax::{
    args, block, line, list, roots, unused, CNames, Function, Param, RESTRICT,
};
use crate::emit::error::EmitError;
use crate::emit::tokens::coordinate_const;
use crate::lower::kernel::{ElementKernels, Kernel};
use crate::plan::functions::{
    dag_program, function_program, Destination, KernelFunction, Names, Reads, ARGUMENTS,
};
use crate::plan::program::{Index, Place};

/// The C parameters a kernel function reads before its outputs.
pub(crate) fn read_params(reads: Reads, cn: &CNames) -> Vec<Param> {
    ARGUMENTS[..reads.count()]
        .iter()
        .map(|&name| {
            let decl = if name == "p" {
                format!("const {} *{RESTRICT} p", cn.item("params"))
            } else {
                format!("const double *{RESTRICT} {name}")
            };
            Param::new(name, decl)
        })
        .collect()
}

/// The C output parameters of a destination.
pub(crate) fn output_params(destination: Destination, cn: &CNames) -> Vec<Param> {
    let n = cn.konst("N");
    let matrix = |name: &'static str| Param::new(name, format!("double (*{RESTRICT} {name})[{n}]"));
    let vector = |name: &'static str| Param::new(name, format!("double *{RESTRICT} {name}"));
    let record = |ty: &str| Param::new("out", format!("{} *{RESTRICT} out", cn.item(ty)));
    match destination {
        Destination::Output => vec![record("output")],
        Destination::MassAndRhs => vec![matrix("mass"), vector("rhs")],
        Destination::Mass => vec![matrix("out")],
        Destination::Forces | Destination::Power | Destination::Shapes => vec![vector("out")],
        Destination::Jacobians => vec![record("derivatives")],
    }
}

/// One public kernel function with the static functions it calls, defined before it.
pub(crate) fn kernel_function(
    f: &KernelFunction<'_>,
    names: &Names,
    cn: &CNames,
    limit: usize,
) -> (Function, Vec<Function>) {
    let mut params = read_params(f.reads, cn);
    params.extend(output_params(f.destination, cn));
    let (program, _) = function_program(f, &f.kernel.dag, limit, names, false);
    let (stmts, mut helpers) = cn.program(
        &program,
        f.name,
        &params[..f.reads.count()],
        &args(&params[..f.reads.count()]),
    );
    let mut body = Vec::new();
    let pieces = f.kernel.elements.as_ref();
    if program.parts.is_empty() && pieces.is_none() {
        body.extend(unused(&params, &roots(&program.statements)));
    }
    body.extend(stmts);
    if let Some(el) = pieces {
        let call_args = args(&params);
        let mut cases = Vec::new();
        for (e, piece) in el.pieces.iter().enumerate() {
            let name = format!("{}_element{e}", f.name);
            let (program, _) = function_program(f, piece, limit, names, true);
            let reads = &params[..f.reads.count()];
            let (stmts, parts) = cn.program(&program, &name, reads, &args(reads));
            helpers.extend(parts);
            let mut piece_body = Vec::new();
            if program.parts.is_empty() {
                piece_body.extend(unused(&params, &roots(&program.statements)));
            }
            piece_body.extend(stmts);
            helpers.push(Function {
                doc: format!(
                    "The terms of element {e} alone, added to the shared ones ({}).",
                    piece.op_count()
                ),
                signature: format!("void {}({})", cn.item(&name), list(&params)),
                body: piece_body,
                is_static: true,
            });
            let label = if e + 1 == el.pieces.len() {
                "default:".to_string()
            } else {
                format!("case {e}:")
            };
            cases.push(line(label));
            cases.push(line(format!("    {}({call_args});", cn.item(&name))));
            cases.push(line("    break;"));
        }
        let selecting = cn.konst(&coordinate_const(&names.coordinates[el.coordinate]).to_string());
        body.push(line(format!("double nodes[{} + 1];", cn.konst("ELEMENTS"))));
        body.push(line(format!("{}(p, nodes);", cn.item("mesh_nodes"))));
        body.push(block(
            format!("switch ({}(nodes, q[{selecting}]))", cn.item("locate")),
            cases,
        ));
    }
    let function = Function {
        doc: f.doc.clone(),
        signature: format!("void {}({})", cn.item(f.name), list(&params)),
        body,
        is_static: false,
    };
    (function, helpers)
}

/// The mesh functions of a model with piecewise terms: `mesh_nodes`, the private `locate` and
/// `element_of`, the C form of [`crate::mechanics::mesh::locate`].
pub(crate) fn piecewise_mesh(
    el: &ElementKernels,
    kernel: &Kernel,
    names: &Names,
    cn: &CNames,
    limit: usize,
    model: &str,
) -> Result<Vec<Function>, EmitError> {
    let mut program = dag_program(kernel, &el.nodes, limit);
    if program.reads[1..].iter().any(|r| *r) {
        return Err(EmitError::MovingMesh {
            model: model.to_string(),
        });
    }
    program.write_outputs(
        &el.nodes,
        &mut |k| vec![Place::at("nodes", vec![Index::Literal(k)])],
        false,
    );
    let params = [Param::new(
        "p",
        format!("const {} *{RESTRICT} p", cn.item("params")),
    )];
    let (stmts, mut functions) = cn.program(&program, "mesh_nodes", &params, "p");
    let mut body = Vec::new();
    if program.parts.is_empty() && !program.reads[0] {
        body.push(line("(void)p;"));
    }
    body.extend(stmts);
    functions.push(Function {
        doc: "The mesh nodes, increasing: element `e` spans `nodes[e] ..= nodes[e + 1]`.".into(),
        signature: format!(
            "void {}(const {} *{RESTRICT} p, double *{RESTRICT} nodes)",
            cn.item("mesh_nodes"),
            cn.item("params")
        ),
        body,
        is_static: false,
    });
    let selecting = cn.konst(&coordinate_const(&names.coordinates[el.coordinate]).to_string());
    functions.extend(locate_functions(cn, &selecting));
    Ok(functions)
}

/// `locate` (private) and `element_of`: the element of the selecting coordinate, the lower one
/// at a shared node, the end elements outside the mesh; `element_of` is -1 outside.
pub(crate) fn locate_functions(cn: &CNames, selecting: &str) -> Vec<Function> {
    let elements = cn.konst("ELEMENTS");
    vec![
        Function {
            doc: "The element of `x` by the nodes it passes; the end elements outside the mesh."
                .into(),
            signature: format!(
                "int {}(const double *{RESTRICT} nodes, double x)",
                cn.item("locate")
            ),
            body: vec![
                line("int e = 0;"),
                block(
                    format!("while (e + 1 < {elements} && x > nodes[e + 1])"),
                    vec![line("e += 1;")],
                ),
                line("return e;"),
            ],
            is_static: true,
        },
        Function {
            doc: "The element that holds the selecting coordinate (the lower one at a shared \
                  node), or -1 outside the mesh, where the kernels extrapolate with the end \
                  element."
                .into(),
            signature: format!(
                "int {}(const {} *{RESTRICT} p, const double *{RESTRICT} q)",
                cn.item("element_of"),
                cn.item("params")
            ),
            body: vec![
                line(format!("double nodes[{elements} + 1];")),
                line(format!("{}(p, nodes);", cn.item("mesh_nodes"))),
                line(format!("const double x = q[{selecting}];")),
                block(
                    format!("if (x >= nodes[0] && x <= nodes[{elements}])"),
                    vec![line(format!("return {}(nodes, x);", cn.item("locate")))],
                ),
                line("return -1;"),
            ],
            is_static: false,
        },
    ]
}

/// `mesh_nodes` and `element_of` of a model without a mesh: one element, the whole line.
pub(crate) fn no_mesh(cn: &CNames, model: &str) -> Vec<Function> {
    vec![
        Function {
            doc: format!("The model `{model}` has no mesh: everything lies in its one element."),
            signature: format!(
                "int {}(const {} *{RESTRICT} p, const double *{RESTRICT} q)",
                cn.item("element_of"),
                cn.item("params")
            ),
            body: vec![line("(void)p;"), line("(void)q;"), line("return 0;")],
            is_static: false,
        },
        Function {
            doc: "The nodes of the one element without a mesh: the whole line.".into(),
            signature: format!(
                "void {}(const {} *{RESTRICT} p, double *{RESTRICT} nodes)",
                cn.item("mesh_nodes"),
                cn.item("params")
            ),
            body: vec![
                line("(void)p;"),
                line("nodes[0] = -INFINITY;"),
                line("nodes[1] = INFINITY;"),
            ],
            is_static: false,
        },
    ]
}
