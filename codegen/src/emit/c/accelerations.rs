//! The C form of the fused `accelerations` ([`crate::emit::accelerations`]): the same lowered
//! program of M, `r - K q` and the straight-line `L D L^T` solve (plain or in 2x2 blocks), one
//! sign check per pivot in factorization order, then the writes of `q''`. C has no `Result`: the function returns 0, or
//! 1 + the coordinate index of the first pivot that is not positive (NaN included), leaving
//! `qdd` untouched.

use std::collections::BTreeSet;

use crate::emit::accelerations::solve_name;
use crate::emit::c::kernels::read_params;
use crate::emit::c::syntax::{block, line, list, roots, unused, CNames, Function, Param, RESTRICT};
use crate::emit::functions::{dag_program, Names, Reads};
use crate::emit::program::Operand;
use crate::emit::tokens::coordinate_const;
use crate::lower::accelerations::Accelerations;
use crate::lower::dag::Dag;
use crate::lower::kernel::{Kernel, Slot};

/// `int NAME_accelerations(p, q, qd, inputs, qdd)` and the parts it calls.
pub(crate) fn accelerations_function(
    acc: &Accelerations,
    names: &Names,
    cn: &CNames,
    limit: usize,
) -> Vec<Function> {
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
    let program = dag_program(kernel, &kernel.dag, limit);
    let mut params = read_params(Reads::State, cn);
    let reads = params.clone();
    params.push(Param::new("qdd", format!("double *{RESTRICT} qdd")));
    let (stmts, mut functions) = cn.program(&program, "accelerations", &reads, "p, q, qd, inputs");
    let coordinate = |k: usize| cn.konst(&coordinate_const(&names.coordinates[k]).to_string());
    let mut used: BTreeSet<&str> = roots(&program.statements);
    let mut checks = Vec::new();
    let mut writes = Vec::new();
    for (slot, &node) in kernel.slots.iter().zip(kernel.dag.outputs()) {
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
    if program.parts.is_empty() {
        body.extend(unused(&params, &used));
    }
    body.extend(stmts);
    body.extend(checks);
    body.extend(writes);
    functions.push(Function {
        doc: format!(
            "The accelerations `qdd = M^-1 (r - K q)` at one state: M, r and a straight-line \
             {} solve for this model's size, skipping the {} identically zero entries of \
             M's upper triangle ({}, {} entries of L). Returns 0, or 1 + the index of the first \
             pivot that is not positive (NaN included), leaving `qdd` untouched, when M is not \
             positive definite.",
            solve_name(acc.form),
            acc.zero_entries,
            kernel.dag.op_count(),
            acc.factor_entries
        ),
        signature: format!("int {}({})", cn.item("accelerations"), list(&params)),
        body,
        is_static: false,
    });
    functions
}
