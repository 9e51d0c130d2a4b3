//! The C form of a mesh model's kernels: the element kernels (one per kind, whatever the
//! number of elements, from the same programs as the Rust module) and the assembly loops over
//! the mesh around them, as in [`crate::emit::element`].

use crate::emit::c::assembly::assembled;
use crate::emit::c::element_kernel::element_kernel;
use crate::emit::c::header::record;
use crate::emit::c::kernels::locate_functions;
use crate::emit::c::mesh_jacobian::{element_jacobians_type, jacobian_functions};
use crate::emit::c::syntax::{block, line, CNames, Function, Param, C, RESTRICT};
use crate::emit::error::EmitError;
use crate::emit::tokens::coordinate_const;
use crate::lower::element::MeshKernels;
use crate::mechanics::{ElementEquations, EquationsOfMotion};
use crate::plan::assembly::{assemblies, set_kernel};
use crate::plan::element::{ElementKernel, ElementSignature, ASSEMBLED};
use crate::plan::functions::Names;
use crate::plan::mesh::ElementMesh;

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
    let mesh = ElementMesh::new(eom, el, kernels, limit)?;
    let k = |name: &str| cn.konst(name);
    let coordinate = |g: usize| k(&coordinate_const(&names.coordinates[g]).to_string());
    let selecting = mesh.selecting.map(coordinate);
    let others: Vec<String> = mesh.others.iter().map(|g| coordinate(*g)).collect();
    let macros =
        vec![
        ("ELEMENTS".into(), "Number of mesh elements.".into(), mesh.elements.to_string()),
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
            mesh.ne.to_string(),
        ),
        (
            "FIELD_START".into(),
            "The model index of the field's first coordinate; node `k` (from 1) has its \
             deflection at `FIELD_START + 2 (k - 1)` and its slope next to it."
                .into(),
            coordinate(mesh.field_start),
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
    let mut functions = geometry(&mesh, cn, &others);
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
    let at = mesh.at;
    let sets = [
        ("element", Some(&kernels.element)),
        ("particle", kernels.particle.as_ref()),
    ];
    for (what, set) in sets {
        let Some(set) = set else { continue };
        for (name, kind, _) in ASSEMBLED {
            let plan = ElementKernel::new(
                set_kernel(set, kind),
                ElementSignature::Terms(name),
                &format!("{name}_{what}"),
                what,
                at,
                limit,
            );
            functions.extend(element_kernel(&plan, cn));
        }
    }
    let (terms, jacobians) = assemblies(&mesh, kernels, names, limit);
    for a in &terms {
        functions.extend(assembled(a, names, cn, selecting.as_deref()));
    }
    element_jacobians_type(&mut types, cn);
    functions.extend(jacobian_functions(
        &mesh,
        kernels,
        &jacobians,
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
fn geometry(mesh: &ElementMesh, cn: &CNames, others: &[String]) -> Vec<Function> {
    let program = &mesh.nodes;
    let params = [Param::new(
        "p",
        format!("const {} *{RESTRICT} p", cn.item("params")),
    )];
    let (stmts, mut functions) = cn.program(program, "mesh_nodes", &params, "p");
    let mut prelude = Vec::new();
    if program.parts.is_empty() && !program.reads[0] {
        prelude.push(line("(void)p;"));
    }
    prelude.extend(stmts);
    let lower = cn.operand(&mesh.lower);
    let span = cn.operand(&mesh.span);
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
                    format!("if (i < {})", mesh.dof.local),
                    vec![
                        line(format!("const int node = {};", cn.int_expr(&mesh.dof.node))),
                        line(format!(
                            "return node == 0 ? -1 : {};",
                            cn.int_expr(&mesh.dof.field)
                        )),
                    ],
                ),
                block(
                    format!("switch ({})", cn.int_expr(&mesh.dof.other)),
                    others_cases,
                ),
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
    functions
}
