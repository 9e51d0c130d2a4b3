//! The C form of the fused `accelerations` ([`crate::emit::accelerations`]): the same lowered
//! program of M, `r - K q` and the straight-line `L D L^T` solve (plain or in 2x2 blocks), one
//! sign check per pivot in factorization order, then the writes of `q''`. C has no `Result`:
//! the function returns 0, or 1 + the coordinate index of the first pivot that is not positive
//! (NaN included), leaving `qdd` untouched. As in Rust, the operations on parameters alone run
//! in `NAME_prepare` ([`crate::lower::prepared`]), `NAME_accelerations_prepared` reads them, and
//! `NAME_accelerations` is the two in one.

use std::collections::BTreeSet;

use crate::emit::accelerations::solve_name;
use crate::emit::c::header::record;
use crate::emit::c::kernels::read_params;
use crate::emit::c::syntax::{block, line, list, roots, unused, CNames, Function, Param, RESTRICT};
use crate::emit::prepared::Split;
use crate::emit::tokens::coordinate_const;
use crate::lower::accelerations::Accelerations;
use crate::lower::dag::Dag;
use crate::lower::kernel::{Kernel, Slot};
use crate::plan::functions::{dag_program, Names, Reads};
use crate::plan::program::Operand;

/// The typedef of `NAME_prepared` (for the header), and `NAME_prepare(p, out)`,
/// `int NAME_accelerations_prepared(c, q, qd, inputs, qdd)` with the parts it calls and
/// `int NAME_accelerations(p, q, qd, inputs, qdd)`, the two in one.
pub(crate) fn accelerations_function(
    acc: &Accelerations,
    names: &Names,
    cn: &CNames,
    limit: usize,
) -> (Vec<Function>, String) {
    // C returns no pivot value, so the scales the value needs are not computed.
    let (nodes, outputs, inputs) = acc.kernel.dag.clone().into_parts();
    let (slots, outputs): (Vec<Slot>, Vec<usize>) = acc
        .kernel
        .slots
        .iter()
        .zip(outputs)
        .filter(|(slot, _)| !matches!(slot, Slot::PivotScale(_)))
        .map(|(slot, node)| (*slot, node))
        .unzip();
    let kernel = &Kernel {
        inputs: acc.kernel.inputs.clone(),
        slots,
        dag: Dag::compact(nodes, outputs, inputs),
        elements: acc.kernel.elements.clone(),
    };
    let split = Split::of(kernel);
    let values = split.prepared.values();
    let mut functions = prepare_function(kernel, &split, cn, limit);
    functions.extend(prepared_function(acc, kernel, &split, names, cn, limit));
    let mut params = read_params(Reads::State, cn);
    params.push(Param::new("qdd", format!("double *{RESTRICT} qdd")));
    functions.push(Function {
        doc: format!(
            "The accelerations `qdd = M^-1 (r - K q)` at one state: M, r and a straight-line \
             {} solve for this model's size, skipping the {} identically zero entries of \
             M's upper triangle ({}, {} entries of L). Returns 0, or 1 + the index of the first \
             pivot that is not positive (NaN included), leaving `qdd` untouched, when M is not \
             positive definite. The same as `{}` of `{}(p)`; a caller that keeps the \
             parameters fixed prepares them once.",
            solve_name(acc.form),
            acc.zero_entries,
            kernel.dag.op_count(),
            acc.factor_entries,
            cn.item("accelerations_prepared"),
            cn.item("prepare"),
        ),
        signature: format!("int {}({})", cn.item("accelerations"), list(&params)),
        body: vec![
            line(format!("{} c;", cn.item("prepared"))),
            line(format!("{}(p, &c);", cn.item("prepare"))),
            line(format!(
                "return {}(&c, q, qd, inputs, qdd);",
                cn.item("accelerations_prepared")
            )),
        ],
        is_static: false,
    });
    let mut typedef = String::new();
    record(
        &mut typedef,
        &format!(
            "The parameters with the {values} values of the parameters alone that `{}` reads \
             ({}), from `{}`.",
            cn.item("accelerations_prepared"),
            split.prepared.prepare.op_count(),
            cn.item("prepare")
        ),
        &cn.item("prepared"),
        &[
            (
                format!("{} params", cn.item("params")),
                "The parameters the values were computed from.".into(),
            ),
            (
                // C99 has no array of length zero.
                format!("double values[{}]", values.max(1)),
                "The values, in the order the kernel reads them.".into(),
            ),
        ],
    );
    (functions, typedef)
}

/// `void NAME_prepare(p, out)`: the prepared values of the parameters `p`.
fn prepare_function(kernel: &Kernel, split: &Split, cn: &CNames, limit: usize) -> Vec<Function> {
    let program = dag_program(kernel, &split.prepared.prepare, limit);
    // `p` alone.
    let reads = read_params(Reads::Configuration, cn)[..1].to_vec();
    let (mut body, mut functions) = cn.program(&program, "prepare", &reads, "p");
    body.push(line("out->params = *p;"));
    for (k, &o) in split.prepared.prepare.outputs().iter().enumerate() {
        body.push(line(format!(
            "out->values[{k}] = {};",
            cn.operand(&program.operands[o])
        )));
    }
    let mut params = reads;
    params.push(Param::new(
        "out",
        format!("{} *{RESTRICT} out", cn.item("prepared")),
    ));
    // The parts of a large preparation are static helpers defined before it.
    functions.push(Function {
        doc: format!(
            "The values of the parameters alone that `{}` reads, into `out` ({}).",
            cn.item("accelerations_prepared"),
            split.prepared.prepare.op_count()
        ),
        signature: format!("void {}({})", cn.item("prepare"), list(&params)),
        body,
        is_static: false,
    });
    functions
}

/// `int NAME_accelerations_prepared(c, q, qd, inputs, qdd)` and the parts it calls.
fn prepared_function(
    acc: &Accelerations,
    kernel: &Kernel,
    split: &Split,
    names: &Names,
    cn: &CNames,
    limit: usize,
) -> Vec<Function> {
    let program = split.state_program(kernel, limit);
    let state = read_params(Reads::State, cn);
    let prepared = Param::new("c", format!("const {} *{RESTRICT} c", cn.item("prepared")));
    // The parts take the parameters and the prepared values apart.
    let mut reads = vec![state[0].clone(), prepared.clone()];
    reads.extend(state[1..].iter().cloned());
    let mut params = vec![prepared];
    params.extend(state[1..].iter().cloned());
    params.push(Param::new("qdd", format!("double *{RESTRICT} qdd")));
    let (stmts, mut functions) = cn.program(
        &program,
        "accelerations_prepared",
        &reads,
        "p, c, q, qd, inputs",
    );
    let coordinate = |k: usize| cn.konst(&coordinate_const(&names.coordinates[k]).to_string());
    let mut used: BTreeSet<&str> = roots(&program.statements);
    let mut checks = Vec::new();
    let mut writes = Vec::new();
    for (slot, &node) in kernel.slots.iter().zip(split.prepared.state.outputs()) {
        let operand = &program.operands[node];
        if let Operand::Place(p) = operand {
            used.insert(p.root);
        }
        let value = cn.operand(operand);
        match *slot {
            Slot::Pivot(k) => checks.push(block(
                format!("if (!({value} > 0.0))"),
                vec![line(format!("return 1 + {};", coordinate(k)))],
            )),
            Slot::Acceleration(i) => {
                writes.push(line(format!("qdd[{}] = {value};", coordinate(i))))
            }
            _ => {}
        }
    }
    if let Some((k, _)) = acc.singular {
        checks.push(line(format!("return 1 + {};", coordinate(k))));
        writes.clear();
    } else {
        used.insert("qdd");
        writes.push(line("return 0;"));
    }
    let mut body = Vec::new();
    if used.contains("p") || !program.parts.is_empty() {
        used.insert("c");
        body.push(line(format!(
            "const {} *{RESTRICT} p = &c->params;",
            cn.item("params")
        )));
    }
    if program.parts.is_empty() {
        body.extend(unused(&params, &used));
    }
    body.extend(stmts);
    body.extend(checks);
    body.extend(writes);
    functions.push(Function {
        doc: format!(
            "`{}` with the values of the parameters alone read from `c` ({}; the other {} run \
             in `{}`).",
            cn.item("accelerations"),
            split.prepared.state.op_count(),
            split.prepared.prepare.op_count().total(),
            cn.item("prepare")
        ),
        signature: format!(
            "int {}({})",
            cn.item("accelerations_prepared"),
            list(&params)
        ),
        body,
        is_static: false,
    });
    functions
}
