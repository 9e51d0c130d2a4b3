//! A program split at the values of its parameters alone: the operations that read no state
//! (`1 / l`, `rho_a l^2`, `EI / l^3`) move into a program of their own that runs once per
//! parameter set, and the rest reads their results as inputs. A time step then repeats none of
//! them; the fused accelerations of `beam_particle` lose 19 of 247 operations and the division
//! at the head of their longest path.
//!
//! The two programs perform exactly the operations of the one they come from, on the same
//! values, so their results are the same bit for bit.

use crate::lower::dag::{Dag, Node};

/// A program split at its values of the parameters alone.
#[derive(Clone, Debug, PartialEq)]
pub struct Prepared {
    /// Over the original inputs (reading parameters only); its outputs are the values the
    /// state program reads, in the order of the state program's extra inputs.
    pub prepare: Dag,
    /// Over the original inputs followed by one input per output of `prepare`; the original
    /// outputs in their order.
    pub state: Dag,
}

impl Prepared {
    /// How many values `prepare` hands over.
    pub fn values(&self) -> usize {
        self.prepare.outputs().len()
    }
}

/// Splits `dag`, whose input `k` is a parameter when `parameter[k]`, into the operations on
/// parameters alone and the rest. A value is handed over when an operation reading the state
/// reads it, or when it is an output itself; inputs and constants stay where they are read.
pub fn split_at_parameters(dag: &Dag, parameter: &[bool]) -> Prepared {
    let nodes = dag.nodes();
    let mut fixed = vec![false; nodes.len()];
    for (i, node) in nodes.iter().enumerate() {
        fixed[i] = match *node {
            Node::Input(k) => parameter.get(k).copied().unwrap_or(false),
            Node::Const(_) => true,
            _ => node.children().all(|c| fixed[c]),
        };
    }
    let handed = |i: usize| fixed[i] && nodes[i].is_operation();
    let mut handed_over = vec![false; nodes.len()];
    for (i, node) in nodes.iter().enumerate() {
        if !fixed[i] {
            for c in node.children() {
                handed_over[c] |= handed(c);
            }
        }
    }
    for &o in dag.outputs() {
        handed_over[o] |= handed(o);
    }
    let inputs = dag.input_len();
    let mut state_nodes = nodes.to_vec();
    let mut values = Vec::new();
    for (i, node) in state_nodes.iter_mut().enumerate() {
        if handed_over[i] {
            *node = Node::Input(inputs + values.len());
            values.push(i);
        }
    }
    let state = Dag::compact(state_nodes, dag.outputs().to_vec(), inputs + values.len());
    let prepare = Dag::compact(nodes.to_vec(), values, inputs);
    Prepared { prepare, state }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Inputs `l` (parameter), `q` (coordinate); outputs `q / l + l * l` and `2 l`.
    fn program() -> Dag {
        let nodes = vec![
            Node::Input(0),
            Node::Input(1),
            Node::Const(1.0),
            Node::Div(2, 0),
            Node::Mul(1, 3),
            Node::Mul(0, 0),
            Node::Add(4, 5),
            Node::Const(2.0),
            Node::Mul(7, 0),
        ];
        Dag::compact(nodes, vec![6, 8], 2)
    }

    fn eval(dag: &Dag, inputs: &[f64]) -> Vec<f64> {
        let mut scratch = vec![0.0; dag.scratch_len()];
        let mut out = vec![0.0; dag.outputs().len()];
        dag.eval(inputs, &mut scratch, &mut out)
            .expect("lengths fit");
        out
    }

    #[test]
    fn the_values_of_the_parameters_alone_are_computed_apart_and_the_results_kept() {
        let dag = program();
        let split = split_at_parameters(&dag, &[true, false]);
        // `1 / l`, `l * l` and `2 l` are handed over; the state program keeps `q * (1 / l)`
        // and the sum.
        assert_eq!(split.values(), 3);
        assert_eq!(split.prepare.op_count().total(), 3);
        assert_eq!(split.state.op_count().total(), 2);
        assert_eq!(split.state.op_count().divs, 0);
        for (l, q) in [(0.7, 0.3), (2.5, -1.25), (1e-3, 4.0)] {
            let values = eval(&split.prepare, &[l, q]);
            let mut inputs = vec![l, q];
            inputs.extend(&values);
            let split_out = eval(&split.state, &inputs);
            let whole = eval(&dag, &[l, q]);
            assert_eq!(
                split_out.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
                whole.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
            );
        }
    }

    #[test]
    fn a_program_of_the_state_alone_hands_over_nothing() {
        let dag = program();
        let split = split_at_parameters(&dag, &[false, false]);
        assert_eq!(split.values(), 0);
        assert_eq!(split.state, dag);
    }

    #[test]
    fn a_value_used_only_by_other_parameter_values_is_not_handed_over() {
        // `l * l` feeds only `(l * l) * q`'s parameter factor `l * l * 3`.
        let nodes = vec![
            Node::Input(0),
            Node::Input(1),
            Node::Mul(0, 0),
            Node::Const(3.0),
            Node::Mul(2, 3),
            Node::Mul(4, 1),
        ];
        let dag = Dag::compact(nodes, vec![5], 2);
        let split = split_at_parameters(&dag, &[true, false]);
        assert_eq!(split.values(), 1);
        assert_eq!(split.prepare.op_count().total(), 2);
        assert_eq!(split.state.op_count().total(), 1);
    }
}
