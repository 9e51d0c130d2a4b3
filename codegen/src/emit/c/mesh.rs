//! The C form of a mesh model's kernels: the element kernels (one per kind, whatever the
//! number of elements, from the same programs as the Rust module) and the assembly loops over
//! the mesh around them, as in [`crate::emit::element`].

use crate::emit::c::header::{record, zero_matrix};
use crate::emit::c::kernels::{locate_functions, output_params, read_params};
use crate::emit::c::mesh_jacobian::{element_jacobians_type, jacobian_functions};
use crate::emit::c::syntax::{
    args, block, line, list, roots, unused, CNames, Function, Param, C, RESTRICT,
};
use crate::emit::element::{element_program, rest_program};
use crate::emit::error::EmitError;
use crate::emit::functions::{dag_program, Destination, Names, Reads};
use crate::emit::tokens::coordinate_const;
use crate::lower::cse;
use crate::lower::element::MeshKernels;
use crate::lower::kernel::Kernel;
use crate::mechanics::{ElementEquations, EquationsOfMotion};

/// The three assembled functions: name, kernel index in [`MeshKernels::rest`], destination.
const ASSEMBLED: [(&str, usize, Destination); 3] = [
    ("eval", 0, Destination::Output),
    ("mass_and_rhs", 1, Destination::MassAndRhs),
    ("mass_matrix", 2, Destination::Mass),
];

/// What a mesh model adds to the header and the source.
pub(crate) struct MeshC {
    /// Macros: name without prefix, doc, value.
    pub(crate) macros: Vec<(String, String, String)>,
    /// The `element_terms` type.
    pub(crate) types: String,
    /// Every function, each defined after the ones it calls.
    pub(crate) functions: Vec<Function>,
}

/// The C items of a model with element kernels.
pub(crate) fn mesh_model(
    eom: &EquationsOfMotion,
    el: &ElementEquations,
    kernels: &MeshKernels,
    names: &Names,
    cn: &CNames,
    limit: usize,
) -> Result<MeshC, EmitError> {
    let k = |name: &str| cn.konst(name);
    let coordinate = |g: usize| k(&coordinate_const(&names.coordinates[g]).to_string());
    let selecting = el
        .particle
        .as_ref()
        .and_then(|(c, _)| el.dof(0, *c))
        .map(coordinate);
    let others: Vec<String> = el.global.iter().map(|g| coordinate(*g)).collect();
    let macros =
        vec![
        ("ELEMENTS".into(), "Number of mesh elements.".into(), el.elements.to_string()),
        (
            "ELEMENT_COORDINATE".into(),
            "The coordinate that selects the mesh element whose particle terms apply; -1 for \
             none."
                .into(),
            selecting.clone().unwrap_or_else(|| "(-1)".into()),
        ),
        (
            "NE".into(),
            "Coordinates of one element: deflection and slope of its two nodes, then the model's \
             coordinates that are not the field's."
                .into(),
            el.coordinates.len().to_string(),
        ),
        (
            "FIELD_START".into(),
            "The model index of the field's first coordinate; node `k` (from 1) has its \
             deflection at `FIELD_START + 2 (k - 1)` and its slope next to it."
                .into(),
            coordinate(el.field_start),
        ),
    ];
    let ne = k("NE");
    let mut types = String::new();
    record(
        &mut types,
        "One element's terms in its own coordinates.",
        &cn.item("element_terms"),
        &[
            (
                format!("double mass[{ne}][{ne}]"),
                "Element mass matrix, symmetric.".into(),
            ),
            (
                format!("double stiffness[{ne}][{ne}]"),
                "Element stiffness.".into(),
            ),
            (
                format!("double rhs[{ne}]"),
                "Element right-hand side.".into(),
            ),
            ("double kinetic".into(), "Element kinetic energy.".into()),
            (
                "double potential".into(),
                "Element potential energy.".into(),
            ),
        ],
    );
    let mut functions = geometry(eom, el, cn, limit, &others)?;
    match &selecting {
        Some(s) => functions.extend(locate_functions(cn, s)),
        None => functions.push(Function {
            doc: "Nothing selects an element: every element's terms apply.".into(),
            signature: format!(
                "int {}(const {} *{RESTRICT} p, const double *{RESTRICT} q)",
                cn.item("element_of"),
                cn.item("params")
            ),
            body: vec![line("(void)p;"), line("(void)q;"), line("return 0;")],
            is_static: false,
        }),
    }
    let at = el.particle.as_ref().map_or(0, |(c, _)| *c);
    let sets = [
        ("element", Some(&kernels.element)),
        ("particle", kernels.particle.as_ref()),
    ];
    for (what, set) in sets {
        let Some(set) = set else { continue };
        for (name, kind, _) in ASSEMBLED {
            functions.extend(element_kernel(
                [&set.fused, &set.mass_rhs, &set.mass][kind],
                name,
                &format!("{name}_{what}"),
                what,
                at,
                cn,
                limit,
            ));
        }
    }
    for (name, kind, destination) in ASSEMBLED {
        functions.extend(assembled(
            kernels,
            names,
            cn,
            limit,
            name,
            kind,
            destination,
            selecting.as_deref(),
        ));
    }
    element_jacobians_type(&mut types, cn);
    functions.extend(jacobian_functions(
        el,
        kernels,
        names,
        cn,
        limit,
        selecting.as_deref(),
    ));
    Ok(MeshC {
        macros,
        types,
        functions,
    })
}

/// `mesh_nodes`, `element_length`, `element_dof` and `element_state`.
fn geometry(
    eom: &EquationsOfMotion,
    el: &ElementEquations,
    cn: &CNames,
    limit: usize,
    others: &[String],
) -> Result<Vec<Function>, EmitError> {
    let inputs = Kernel::state_inputs(eom);
    let span = el.step.scale(&crate::algebra::rational::Rational::integer(
        el.elements as i64,
    ));
    let dag = cse::optimise(&inputs, &[el.lower.clone(), span])?;
    let kernel = Kernel {
        inputs,
        slots: Vec::new(),
        dag: dag.clone(),
        elements: None,
    };
    let program = dag_program(&kernel, &dag, limit);
    if program.reads[1..].iter().any(|r| *r) {
        return Err(EmitError::MovingMesh {
            model: eom.name.clone(),
        });
    }
    let params = [Param::new(
        "p",
        format!("const {} *{RESTRICT} p", cn.item("params")),
    )];
    let (stmts, mut functions) = cn.program(&program, "mesh_nodes", &params, "p");
    let mut prelude = Vec::new();
    if program.parts.is_empty() && !program.reads[0] {
        prelude.push(line("(void)p;"));
    }
    prelude.extend(stmts);
    let lower = cn.operand(&program.operands[dag.outputs()[0]]);
    let span = cn.operand(&program.operands[dag.outputs()[1]]);
    let elements = cn.konst("ELEMENTS");
    let mut nodes = prelude.clone();
    nodes.push(line(format!("const double lower = {lower};")));
    nodes.push(line(format!("const double span = {span};")));
    nodes.push(block(
        format!("for (int k = 0; k <= {elements}; k++)"),
        vec![line(format!(
            "nodes[k] = lower + ((double)k / (double){elements}) * span;"
        ))],
    ));
    let mut length = prelude;
    length.push(line(format!("return (1.0 / (double){elements}) * {span};")));
    let mut others_cases: Vec<C> = Vec::new();
    for (i, g) in others.iter().enumerate() {
        others_cases.push(line(format!("case {i}:")));
        others_cases.push(line(format!("    return {g};")));
    }
    others_cases.push(line("default:"));
    others_cases.push(line("    return -1;"));
    let params_ty = cn.item("params");
    functions.extend([
        Function {
            doc: "The mesh nodes, increasing: element `e` spans `nodes[e] ..= nodes[e + 1]`."
                .into(),
            signature: format!(
                "void {}(const {params_ty} *{RESTRICT} p, double *{RESTRICT} nodes)",
                cn.item("mesh_nodes")
            ),
            body: nodes,
            is_static: false,
        },
        Function {
            doc: "The element length.".into(),
            signature: format!(
                "double {}(const {params_ty} *{RESTRICT} p)",
                cn.item("element_length")
            ),
            body: length,
            is_static: false,
        },
        Function {
            doc: "The model coordinate of coordinate `i` of element `e`; -1 at the clamped node 0."
                .into(),
            signature: format!("int {}(int e, int i)", cn.item("element_dof")),
            body: vec![
                block(
                    "if (i < 4)",
                    vec![
                        line("const int node = e + i / 2;"),
                        line(format!(
                            "return node == 0 ? -1 : {} + 2 * (node - 1) + i % 2;",
                            cn.konst("FIELD_START")
                        )),
                    ],
                ),
                block("switch (i - 4)", others_cases),
            ],
            is_static: false,
        },
        Function {
            doc: "The coordinates and velocities of element `e` (zero at the clamped node, and \
                  zero velocities when `qd` is NULL)."
                .into(),
            signature: format!(
                "void {}(const double *{RESTRICT} q, const double *{RESTRICT} qd, int e, double \
                 *{RESTRICT} qe, double *{RESTRICT} qde)",
                cn.item("element_state")
            ),
            body: vec![block(
                format!("for (int i = 0; i < {}; i++)", cn.konst("NE")),
                vec![
                    line(format!("const int g = {}(e, i);", cn.item("element_dof"))),
                    line("qe[i] = g < 0 ? 0.0 : q[g];"),
                    line("qde[i] = g < 0 || qd == NULL ? 0.0 : qd[g];"),
                ],
            )],
            is_static: false,
        },
    ]);
    Ok(functions)
}

/// The parameters of an element kernel; with `jacobians`, `qdde` before the element's
/// `element_jacobians` output instead of `element_terms`.
fn element_params(cn: &CNames, jacobians: bool) -> Vec<Param> {
    let mut params = vec![
        Param::new("p", format!("const {} *{RESTRICT} p", cn.item("params"))),
        Param::new("x_e", "double x_e".into()),
        Param::new("h_e", "double h_e".into()),
        Param::new("qe", format!("const double *{RESTRICT} qe")),
        Param::new("qde", format!("const double *{RESTRICT} qde")),
    ];
    let out = if jacobians {
        params.push(Param::new("qdde", format!("const double *{RESTRICT} qdde")));
        "element_jacobians"
    } else {
        "element_terms"
    };
    params.push(Param::new(
        "out",
        format!("{} *{RESTRICT} out", cn.item(out)),
    ));
    params
}

/// One element kernel computing the terms of `of` (an assembled function's name), adding
/// them to `out`, after its parts; `at` is the element coordinate of the particle (what
/// `s_e` is computed from). The kernel of `jacobians` also reads `qdde`.
pub(crate) fn element_kernel(
    kernel: &Kernel,
    of: &str,
    name: &str,
    what: &str,
    at: usize,
    cn: &CNames,
    limit: usize,
) -> Vec<Function> {
    let program = element_program(kernel, limit);
    let jacobians = of == "jacobians";
    let params = element_params(cn, jacobians);
    let (reads, args) = if jacobians {
        (6, "p, x_e, h_e, qe, qde, qdde")
    } else {
        (5, "p, x_e, h_e, qe, qde")
    };
    let (stmts, mut functions) = cn.program(&program, name, &params[..reads], args);
    // The particle's local coordinate on its element, as the Rust kernel binds it, in every
    // function that reads it (a part has the kernel's arguments, not its locals).
    let local = line(format!("const double s_e = (qe[{at}] - x_e) / h_e;"));
    for (part, f) in program.parts.iter().zip(functions.iter_mut()) {
        if roots(part).contains("s_e") {
            f.body.insert(0, local.clone());
        }
    }
    let mut used = roots(&program.statements);
    let mut body = Vec::new();
    if used.contains("s_e") {
        used.extend(["x_e", "h_e", "qe"]);
        body.push(local);
    }
    if program.parts.is_empty() {
        body.splice(0..0, unused(&params, &used));
    }
    body.extend(stmts);
    functions.push(Function {
        doc: format!(
            "The {what}'s terms of `{of}` on one element from `x_e` to `x_e + h_e`, added to `out` \
             ({}).",
            kernel.dag.op_count()
        ),
        signature: format!("void {}({})", cn.item(name), list(&params)),
        body,
        is_static: false,
    });
    functions
}

/// The loops that zero a destination and that scatter one element's `terms` into it.
fn zero_and_scatter(destination: Destination, cn: &CNames) -> (Vec<C>, Vec<C>) {
    let (n, ne, dof) = (cn.konst("N"), cn.konst("NE"), cn.item("element_dof"));
    let matrix = |m: &str, from: &str| {
        block(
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
                            vec![line(format!("{m}[gi][gj] += {from}[i][j];"))],
                        ),
                    ],
                ),
            ],
        )
    };
    let vector = |v: &str, from: &str| {
        block(
            format!("for (int i = 0; i < {ne}; i++)"),
            vec![
                line(format!("const int gi = {dof}(e, i);")),
                block("if (gi >= 0)", vec![line(format!("{v}[gi] += {from}[i];"))]),
            ],
        )
    };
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
            (
                zero,
                vec![
                    matrix("out->mass", "terms.mass"),
                    matrix("out->stiffness", "terms.stiffness"),
                    vector("out->rhs", "terms.rhs"),
                    line("out->kinetic += terms.kinetic;"),
                    line("out->potential += terms.potential;"),
                ],
            )
        }
        Destination::MassAndRhs => (
            vec![zero_matrix("mass", &n), zero_vector("rhs", &n)],
            vec![matrix("mass", "terms.mass"), vector("rhs", "terms.rhs")],
        ),
        _ => (
            vec![zero_matrix("out", &n)],
            vec![matrix("out", "terms.mass")],
        ),
    }
}

/// An assembled function: zero the outputs, the terms outside the elements, then each
/// element's (and the particle's on its element) scattered to the model's coordinates.
#[allow(clippy::too_many_arguments)]
fn assembled(
    kernels: &MeshKernels,
    names: &Names,
    cn: &CNames,
    limit: usize,
    name: &str,
    kind: usize,
    destination: Destination,
    selecting: Option<&str>,
) -> Vec<Function> {
    let rest = &kernels.rest[kind];
    let configuration = destination == Destination::Mass;
    let reads = if configuration {
        Reads::Configuration
    } else {
        Reads::State
    };
    let mut params = read_params(reads, cn);
    let program = rest_program(rest, destination, names, limit);
    let (stmts, mut functions) =
        cn.program(&program, &format!("{name}_rest"), &params, &args(&params));
    params.extend(output_params(destination, cn));
    let (zero, scatter) = zero_and_scatter(destination, cn);
    let mut body = Vec::new();
    if !configuration && program.parts.is_empty() && !roots(&program.statements).contains("inputs")
    {
        body.push(line("(void)inputs;"));
    }
    body.extend(zero);
    body.extend(stmts);
    let elements = cn.konst("ELEMENTS");
    let ne = cn.konst("NE");
    body.push(line(format!("double nodes[{elements} + 1];")));
    body.push(line(format!("{}(p, nodes);", cn.item("mesh_nodes"))));
    body.push(line(format!(
        "const double h_e = {}(p);",
        cn.item("element_length")
    )));
    let qd = if configuration { "NULL" } else { "qd" };
    let mut each = vec![
        line(format!("double qe[{ne}], qde[{ne}];")),
        line(format!(
            "{}(q, {qd}, e, qe, qde);",
            cn.item("element_state")
        )),
        line(format!("{} terms;", cn.item("element_terms"))),
        zero_matrix("terms.mass", &ne),
        zero_matrix("terms.stiffness", &ne),
        block(
            format!("for (int i = 0; i < {ne}; i++)"),
            vec![line("terms.rhs[i] = 0.0;")],
        ),
        line("terms.kinetic = 0.0;"),
        line("terms.potential = 0.0;"),
        line(format!(
            "{}(p, nodes[e], h_e, qe, qde, &terms);",
            cn.item(&format!("{name}_element"))
        )),
    ];
    if let (Some(_), Some(u)) = (&kernels.particle, selecting) {
        each.push(block(
            format!("if (e == {}(nodes, q[{u}]))", cn.item("locate")),
            vec![line(format!(
                "{}(p, nodes[e], h_e, qe, qde, &terms);",
                cn.item(&format!("{name}_particle"))
            ))],
        ));
    }
    each.extend(scatter);
    body.push(block(format!("for (int e = 0; e < {elements}; e++)"), each));
    let what = match destination {
        Destination::Output => "Evaluates M, K, r, T, V and the outputs at one state.",
        Destination::MassAndRhs => {
            "Evaluates M(q) and r(q, q', inputs) alone, what a time step needs besides the constant K."
        }
        _ => "Evaluates the mass matrix M(q) alone.",
    };
    let element_ops = [
        &kernels.element.fused,
        &kernels.element.mass_rhs,
        &kernels.element.mass,
    ][kind]
        .dag
        .op_count();
    let particle_ops = kernels
        .particle
        .as_ref()
        .map(|s| {
            [&s.fused, &s.mass_rhs, &s.mass][kind]
                .dag
                .op_count()
                .to_string()
        })
        .unwrap_or_else(|| "none".into());
    functions.push(Function {
        doc: format!(
            "{what} Assembled over the mesh from one element kernel ({element_ops} per element, \
             {particle_ops} for the particle on its element) and the terms outside the elements \
             ({}).",
            rest.dag.op_count()
        ),
        signature: format!("void {}({})", cn.item(name), list(&params)),
        body,
        is_static: false,
    });
    functions
}
