//! The C form of one element kernel: its parameters (`p`, `x_e`, `h_e`, `qe`, `qde`, `qdde`
//! for the derivatives, `out`), the binding of the particle's `s_e` and the program of
//! [`crate::plan::element::ElementKernel`]; shared by the kernels of the terms and of the
//! exact derivatives.

use crate::emit::c::syntax::{line, list, roots, unused, CNames, Function, Param, RESTRICT};
use crate::plan::element::{ElementKernel, ElementSignature};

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

/// One element kernel adding its terms to `out`, after its parts; the kernel of `jacobians`
/// also reads `qdde`.
pub(crate) fn element_kernel(plan: &ElementKernel, cn: &CNames) -> Vec<Function> {
    let (program, name, at) = (&plan.program, plan.name.as_str(), plan.at);
    let jacobians = matches!(plan.signature, ElementSignature::Jacobians);
    let params = element_params(cn, jacobians);
    let (reads, args) = if jacobians {
        (6, "p, x_e, h_e, qe, qde, qdde")
    } else {
        (5, "p, x_e, h_e, qe, qde")
    };
    let (stmts, mut functions) = cn.program(program, name, &params[..reads], args);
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
        doc: plan.doc.clone(),
        signature: format!("void {}({})", cn.item(name), list(&params)),
        body,
        is_static: false,
    });
    functions
}
