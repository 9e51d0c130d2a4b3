//! The fused accelerations `q'' = M^-1 (r - K q)` of a model as one straight-line program:
//! M (upper triangle) and `F = r - K q` share one CSE, then the square-root-free Cholesky
//! factorization `M = L D L^T` and the two triangular solves are appended as plain nodes,
//! unrolled for the model's size over the structural nonzeros of M only.
//!
//! An entry of M that is identically zero is never loaded or multiplied, and neither is any
//! entry of L it leaves zero (fill-in is tracked symbolically). The program's outputs are the
//! pivots `d_k` that need a run-time sign check, then the accelerations; the printers emit the
//! check (the first pivot that is not positive is the failure value) before writing `q''`.
//! A pivot that is identically zero or a constant that is not positive makes the solve fail
//! at every state ([`Accelerations::singular`]).

use crate::algebra::poly::Expr;
use crate::lower::cse;
use crate::lower::dag::{CseError, Dag, Node, NodeTable};
use crate::lower::kernel::{Kernel, Slot};
use crate::lower::reassociate;
use crate::mechanics::EquationsOfMotion;

/// The fused accelerations of a model without a mesh.
#[derive(Clone, Debug, PartialEq)]
pub struct Accelerations {
    /// The program over the state inputs; its slots are [`Slot::Pivot`] for each pivot that
    /// needs a run-time check, in factorization order, then [`Slot::Acceleration`] for every
    /// coordinate.
    pub kernel: Kernel,
    /// The first pivot that is identically zero or a non-positive constant, with its value:
    /// the solve fails there at every state (a coordinate that carries no inertia), and the
    /// program is empty.
    pub singular: Option<(usize, f64)>,
    /// Entries of the upper triangle of M that are identically zero, never loaded.
    pub zero_entries: usize,
    /// Entries of the strict lower triangle of L that are structurally nonzero, fill-in
    /// included.
    pub factor_entries: usize,
}

impl Accelerations {
    /// Lowers the fused accelerations of `eom`: one CSE over M and `r - K q`, then the
    /// factorization and solves over their structural nonzeros.
    pub fn new(eom: &EquationsOfMotion) -> Result<Accelerations, CseError> {
        Accelerations::lowered(eom, None)
    }

    /// [`Accelerations::new`] with the order of the factorization's updates chosen by the
    /// latency model (`None`) or given: latency first (`Some(true)`) or fewest operations.
    fn lowered(
        eom: &EquationsOfMotion,
        latency_first: Option<bool>,
    ) -> Result<Accelerations, CseError> {
        let n = eom.coordinates.len();
        let names = eom.coordinate_names();
        // M and r over the values at the particle when the model has them.
        let (mass, rhs, definitions) = match &eom.point {
            Some(p) => (&p.terms.mass, &p.terms.rhs, p.definitions()),
            None => (&eom.mass, &eom.rhs, Vec::new()),
        };
        let mut exprs: Vec<Expr> = Vec::with_capacity(n * (n + 3) / 2);
        for (i, row) in mass.iter().enumerate() {
            exprs.extend(row[i..].iter().cloned());
        }
        for (i, r) in rhs.iter().enumerate() {
            let mut f = r.clone();
            for (j, name) in names.iter().enumerate() {
                if !eom.stiffness[i][j].is_zero() {
                    f -= &(&eom.stiffness[i][j] * &Expr::symbol(name));
                }
            }
            exprs.push(f);
        }
        let inputs = Kernel::state_inputs(eom);
        let dag = cse::optimise_defined(&inputs, &definitions, &exprs)?;
        let zero = exprs.iter().map(Expr::is_zero).collect::<Vec<_>>();
        let (nodes, outputs, input_len) = dag.into_parts();
        // M in full, symmetric, and F: `None` where identically zero. Row `a` of the upper
        // triangle starts at `a (2n - a + 1) / 2`.
        let value: Vec<Option<usize>> = outputs
            .iter()
            .zip(&zero)
            .map(|(&o, &z)| (!z).then_some(o))
            .collect();
        let at = |i: usize, j: usize| {
            let (a, b) = (i.min(j), i.max(j));
            value[a * (2 * n - a + 1) / 2 + b - a]
        };
        let m: Vec<Vec<Option<usize>>> =
            (0..n).map(|i| (0..n).map(|j| at(i, j)).collect()).collect();
        let f = &value[n * (n + 1) / 2..];
        let zero_entries = zero.iter().take(n * (n + 1) / 2).filter(|z| **z).count();
        // Both orders of the updates; the one a core finishes first is kept, on a tie the
        // latency-first one (`beam_particle`: 241 operations against 230 and the same
        // modelled path, 58.6 against 61.1 ns a call, min of 40 rounds out of line).
        let lower = |first| lower_solve(Program::new(nodes.clone(), first), &m, f, input_len);
        let lowered = match latency_first {
            Some(first) => lower(first),
            None => {
                let [fewest, first] = [false, true].map(lower);
                if estimated_cycles(&first.dag) <= estimated_cycles(&fewest.dag) {
                    first
                } else {
                    fewest
                }
            }
        };
        Ok(Accelerations {
            kernel: Kernel {
                inputs,
                slots: lowered.slots,
                dag: lowered.dag,
                elements: None,
            },
            singular: lowered.singular,
            zero_entries,
            factor_entries: lowered.factor_entries,
        })
    }
}

/// The solve of one order lowered onto the DAG of M and F.
struct Lowered {
    slots: Vec<Slot>,
    dag: Dag,
    singular: Option<(usize, f64)>,
    factor_entries: usize,
}

/// Appends the solve of `m x = f` to `p` and compacts it into the accelerations' DAG.
fn lower_solve(
    mut p: Program,
    m: &[Vec<Option<usize>>],
    f: &[Option<usize>],
    input_len: usize,
) -> Lowered {
    let solved = p.solve(m, f);
    let (slots, outs, singular, factor_entries) = match solved {
        Solve::Singular { pivot, value } => (Vec::new(), Vec::new(), Some((pivot, value)), 0),
        Solve::Solved {
            pivots,
            x,
            factor_entries,
        } => {
            let mut slots: Vec<Slot> = pivots.iter().map(|(k, _)| Slot::Pivot(*k)).collect();
            let mut outs: Vec<usize> = pivots.iter().map(|(_, d)| *d).collect();
            for (i, xi) in x.into_iter().enumerate() {
                slots.push(Slot::Acceleration(i));
                outs.push(xi.unwrap_or_else(|| p.push(Node::Const(0.0))));
            }
            (slots, outs, None, factor_entries)
        }
    };
    // M and F are reassociated by the CSE. Updates built latency first are kept as built
    // (reassociating would read `L_ik w_jk` back); the others are reassociated with M and F.
    let dag = Dag::compact(p.table.into_nodes(), outs, input_len);
    Lowered {
        slots,
        dag: if p.latency_first {
            dag
        } else {
            reassociate::reassociate(dag)
        },
        singular,
        factor_entries,
    }
}

/// Operations a core issues per cycle at best (two multiply and two add pipes).
const ISSUE_WIDTH: usize = 4;

/// The cycles one call takes at the least: its critical path under the latency model of
/// [`reassociate`], or its operations at the full issue width where those take longer.
fn estimated_cycles(dag: &Dag) -> u32 {
    let ops = u32::try_from(dag.op_count().total().div_ceil(ISSUE_WIDTH)).unwrap_or(u32::MAX);
    reassociate::critical_path(dag).max(ops)
}

/// What the factorization of the structural pattern found.
enum Solve {
    /// Pivot `pivot` is identically zero or a constant that is not positive.
    Singular { pivot: usize, value: f64 },
    /// The nodes of the pivots to check and of the accelerations (`None`: identically zero).
    Solved {
        pivots: Vec<(usize, usize)>,
        x: Vec<Option<usize>>,
        factor_entries: usize,
    },
}

/// A term `a b s` of an update: two factors, either structurally zero, and a scale (a
/// pivot's inverse or one).
type Update = (Option<usize>, Option<usize>, usize);

/// Nodes being appended to a DAG, hash-consed against every node already there.
struct Program {
    table: NodeTable,
    /// Whether the factorization's updates are built as `(w_ik w_jk) / d_k`, two entries
    /// ready early before the pivot's inverse, rather than as `L_ik w_jk`, one operation
    /// fewer but waiting on the inverse twice.
    latency_first: bool,
    /// The node of the constant one.
    one: usize,
}

impl Program {
    fn new(nodes: Vec<Node>, latency_first: bool) -> Program {
        let mut table = NodeTable::new(nodes);
        let (one, _) = table.push(Node::Const(1.0));
        Program {
            table,
            latency_first,
            one,
        }
    }

    /// The node `n`, shared if it exists.
    fn push(&mut self, n: Node) -> usize {
        self.table.push(n).0
    }

    /// `base - sum a_k b_k s_k` over the products whose factors are both structurally
    /// nonzero, each `(a_k b_k) s_k` (`s_k` a pivot's inverse, ready last, or one);
    /// `None` when nothing is left.
    fn minus_products(
        &mut self,
        base: Option<usize>,
        products: impl Iterator<Item = Update>,
    ) -> Option<usize> {
        let mut acc = base;
        for (a, b, s) in products {
            let (Some(a), Some(b)) = (a, b) else {
                continue;
            };
            let mut ab = self.push(Node::Mul(a, b));
            if s != self.one {
                ab = self.push(Node::Mul(ab, s));
            }
            acc = Some(match acc {
                Some(x) => self.push(Node::Sub(x, ab)),
                None => self.push(Node::Neg(ab)),
            });
        }
        acc
    }

    /// The factors of the update of entry `(i, j)` by column `k`, `L_ik L_jk d_k`.
    fn update(
        &self,
        w: &[Vec<Option<usize>>],
        l: &[Vec<Option<usize>>],
        inv: &[usize],
        i: usize,
        j: usize,
        k: usize,
    ) -> Update {
        if self.latency_first {
            (w[i][k], w[j][k], inv[k])
        } else {
            (l[i][k], w[j][k], self.one)
        }
    }

    /// `M = L D L^T` (with `W = L D` kept to save the scaling), `L y = F`, `z = D^-1 y`,
    /// `L^T x = z`, over the structural nonzeros of `m` and `f`.
    fn solve(&mut self, m: &[Vec<Option<usize>>], f: &[Option<usize>]) -> Solve {
        let n = f.len();
        let one = self.one;
        // Strict lower triangles: `w[i][k] = L_ik d_k`, `l[i][k] = L_ik`.
        let mut w = vec![vec![None; n]; n];
        let mut l = vec![vec![None; n]; n];
        let mut inv = vec![one; n];
        let mut pivots = Vec::new();
        let mut factor_entries = 0;
        for j in 0..n {
            let terms: Vec<_> = (0..j).map(|k| self.update(&w, &l, &inv, j, j, k)).collect();
            let Some(d) = self.minus_products(m[j][j], terms.into_iter()) else {
                return Solve::Singular {
                    pivot: j,
                    value: 0.0,
                };
            };
            match self.table[d] {
                Node::Const(c) if c > 0.0 => {}
                Node::Const(c) => return Solve::Singular { pivot: j, value: c },
                _ => pivots.push((j, d)),
            }
            inv[j] = self.push(Node::Div(one, d));
            for i in j + 1..n {
                let terms: Vec<_> = (0..j).map(|k| self.update(&w, &l, &inv, i, j, k)).collect();
                let v = self.minus_products(m[i][j], terms.into_iter());
                w[i][j] = v;
                l[i][j] = v.map(|v| self.push(Node::Mul(v, inv[j])));
                factor_entries += usize::from(v.is_some());
            }
        }
        let mut y: Vec<Option<usize>> = vec![None; n];
        for i in 0..n {
            let terms: Vec<_> = (0..i).map(|k| (l[i][k], y[k], one)).collect();
            y[i] = self.minus_products(f[i], terms.into_iter());
        }
        let mut x: Vec<Option<usize>> = vec![None; n];
        for i in (0..n).rev() {
            let z = y[i].map(|y| self.push(Node::Mul(y, inv[i])));
            let terms: Vec<_> = (i + 1..n).map(|k| (l[k][i], x[k], one)).collect();
            x[i] = self.minus_products(z, terms.into_iter());
        }
        Solve::Solved {
            pivots,
            x,
            factor_entries,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Two carts on one spring, `x` heavy and `y` light, driven by `f` on `x`: M is diagonal.
    const CARTS: &str = "model carts; param m1; param m2; param k; coord x; coord y;
        input f -> x;
        kinetic = 1/2*m1*x_dot^2 + 1/2*m2*y_dot^2;
        potential = 1/2*k*(x - y)^2;";

    /// The same carts where `y` carries no inertia: M is singular at every state.
    const MASSLESS: &str = "model massless; param m1; param k; coord x; coord y;
        kinetic = 1/2*m1*x_dot^2;
        potential = 1/2*k*(x - y)^2;";

    #[test]
    fn a_diagonal_mass_matrix_needs_no_factor_entries_and_solves_exactly() {
        let eom = EquationsOfMotion::from_source(CARTS).expect("model derives");
        let acc = Accelerations::new(&eom).expect("lowers");
        assert_eq!((acc.zero_entries, acc.factor_entries), (1, 0));
        assert_eq!(acc.singular, None);
        assert_eq!(
            acc.kernel.slots,
            [
                Slot::Pivot(0),
                Slot::Pivot(1),
                Slot::Acceleration(0),
                Slot::Acceleration(1)
            ]
        );
        // Inputs: m1, m2, k, x, y, x_dot, y_dot, f.
        let x = [2.0, 0.5, 3.0, 0.25, -0.5, 1.0, 2.0, 4.0];
        let mut scratch = vec![0.0; acc.kernel.dag.scratch_len()];
        let mut out = [0.0; 4];
        acc.kernel
            .dag
            .eval(&x, &mut scratch, &mut out)
            .expect("lengths match");
        // x'' = (f - k (x - y)) / m1, y'' = k (x - y) / m2, exactly representable here.
        assert_eq!(out, [2.0, 0.5, (4.0 - 2.25) / 2.0, 2.25 / 0.5]);
        // Two pivots, each one division and one scaling: nothing else beyond M and F.
        let ops = acc.kernel.dag.op_count();
        assert_eq!(ops.divs, 2, "{ops}");
    }

    #[test]
    fn a_coordinate_without_inertia_is_singular_at_every_state() {
        let eom = EquationsOfMotion::from_source(MASSLESS).expect("model derives");
        let acc = Accelerations::new(&eom).expect("lowers");
        assert_eq!(acc.singular, Some((1, 0.0)));
        assert!(acc.kernel.slots.is_empty());
        assert_eq!(acc.kernel.dag.op_count().total(), 0);
    }

    /// Three coordinates coupled through constant inertia: M is dense, `L` has three entries.
    const COUPLED: &str = "model coupled; param a; param b; param c; coord x; coord y; coord z;
        input f -> x;
        kinetic = 1/2*a*x_dot^2 + b*x_dot*y_dot + 1/2*(a + c)*y_dot^2 + c*y_dot*z_dot
            + 1/2*(a + b)*z_dot^2 + b*x_dot*z_dot;
        potential = 1/2*c*(x - y)^2 + 1/2*a*z^2;";

    #[test]
    fn both_orders_of_the_updates_solve_alike_and_one_is_kept() {
        let eom = EquationsOfMotion::from_source(COUPLED).expect("model derives");
        let [fewest, first] =
            [false, true].map(|o| Accelerations::lowered(&eom, Some(o)).expect("lowers"));
        assert_eq!((fewest.factor_entries, first.factor_entries), (3, 3));
        let (fewest_ops, first_ops) = (
            fewest.kernel.dag.op_count().total(),
            first.kernel.dag.op_count().total(),
        );
        assert!(first_ops > fewest_ops, "{first_ops} against {fewest_ops}");
        let chosen = Accelerations::new(&eom).expect("lowers");
        assert!([fewest_ops, first_ops].contains(&chosen.kernel.dag.op_count().total()));
        // Inputs: a, b, c, x, y, z, x_dot, y_dot, z_dot, f.
        for x in [
            [2.0, 0.5, 1.5, 0.25, -0.5, 1.0, 2.0, -1.0, 0.5, 4.0],
            [3.0, -0.7, 0.9, -1.25, 0.5, 2.0, -0.3, 1.0, 0.0, -2.0],
        ] {
            let eval = |acc: &Accelerations| {
                let mut scratch = vec![0.0; acc.kernel.dag.scratch_len()];
                let mut out = vec![0.0; acc.kernel.slots.len()];
                acc.kernel
                    .dag
                    .eval(&x, &mut scratch, &mut out)
                    .expect("lengths match");
                out
            };
            let (u, v) = (eval(&fewest), eval(&first));
            for (p, q) in u.iter().zip(&v) {
                assert!(
                    (p - q).abs() <= 1e-13 * p.abs().max(1.0),
                    "{u:?} against {v:?}"
                );
            }
            // M q'' + K q = r by the mass matrix itself: the last three outputs are q''.
            let [a, b, c] = [x[0], x[1], x[2]];
            let m = [[a, b, b], [b, a + c, c], [b, c, a + b]];
            let qdd = &u[u.len() - 3..];
            let force = [x[9] - c * (x[3] - x[4]), c * (x[3] - x[4]), -a * x[5]];
            for (row, fi) in m.iter().zip(force) {
                let lhs: f64 = row.iter().zip(qdd).map(|(mij, a)| mij * a).sum();
                assert!(
                    (lhs - fi).abs() <= 1e-12 * fi.abs().max(1.0),
                    "{lhs} against {fi}"
                );
            }
        }
    }
}
