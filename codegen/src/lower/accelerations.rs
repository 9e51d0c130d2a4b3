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
    /// How the solve is built.
    pub form: SolveForm,
}

/// How the fused solve is built; all give `M^-1 F` and fail on the same states.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SolveForm {
    /// Block `L D L^T` with 2x2 pivot blocks in adjugate form, for two to four coordinates:
    /// two reciprocals, neither waiting on the other.
    Blocks,
    /// `L D L^T` with the updates `(w_ik w_jk) / d_k`: two entries ready early, then the
    /// pivot's inverse once.
    LatencyFirst,
    /// `L D L^T` with the updates `L_ik w_jk`: one operation fewer each, reassociated with M
    /// and F.
    Fewest,
}

impl SolveForm {
    /// Every form; on a tie of the latency model the later is kept.
    pub const ALL: [SolveForm; 3] = [
        SolveForm::Fewest,
        SolveForm::LatencyFirst,
        SolveForm::Blocks,
    ];
}

impl Accelerations {
    /// Lowers the fused accelerations of `eom`: one CSE over M and `r - K q`, then the
    /// factorization and solves over their structural nonzeros.
    pub fn new(eom: &EquationsOfMotion) -> Result<Accelerations, CseError> {
        Accelerations::lowered(eom, None)
    }

    /// [`Accelerations::new`] with the form of the solve chosen by the latency model (`None`)
    /// or given.
    fn lowered(
        eom: &EquationsOfMotion,
        form: Option<SolveForm>,
    ) -> Result<Accelerations, CseError> {
        let n = eom.coordinates.len();
        let names = eom.coordinate_names();
        // M and r over the values at the particle when the model has them.
        let (mass, rhs, definitions) = match eom.point() {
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
        // Every form that applies; the one a core finishes first is kept, on a tie the later in
        // `SolveForm::ALL` (`beam_particle`: the latency-first updates took 241 operations
        // against 230 with the same modelled path, 58.6 against 61.1 ns a call, min of 40
        // rounds out of line; the blocks take three divisions off the path).
        let ldl = |form| {
            let mut p = Program::new(nodes.clone(), form);
            let solved = p.solve(&m, f);
            lower_solve(p, solved, input_len)
        };
        let build = |form| match form {
            SolveForm::Blocks => {
                let mut p = Program::new(nodes.clone(), form);
                let solved = p.solve_in_blocks(&m, f)?;
                Some(lower_solve(p, solved, input_len))
            }
            SolveForm::LatencyFirst | SolveForm::Fewest => Some(ldl(form)),
        };
        let given;
        let forms: &[SolveForm] = match form {
            Some(form) => {
                given = [form];
                &given
            }
            None => &SolveForm::ALL,
        };
        let mut kept: Option<Lowered> = None;
        for candidate in forms.iter().filter_map(|&form| build(form)) {
            let cycles = estimated_cycles(&candidate.dag);
            if kept
                .as_ref()
                .is_none_or(|k| cycles <= estimated_cycles(&k.dag))
            {
                kept = Some(candidate);
            }
        }
        // `L D L^T` applies to every size: only blocks asked for may not.
        let lowered = kept.unwrap_or_else(|| ldl(SolveForm::Fewest));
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
            form: lowered.form,
        })
    }
}

/// The solve of one form lowered onto the DAG of M and F.
struct Lowered {
    slots: Vec<Slot>,
    dag: Dag,
    singular: Option<(usize, f64)>,
    factor_entries: usize,
    form: SolveForm,
}

/// Compacts the solve `solved`, appended to `p` in `p`'s form, into the accelerations' DAG.
fn lower_solve(mut p: Program, solved: Solve, input_len: usize) -> Lowered {
    let form = p.form;
    let (slots, outs, singular, factor_entries) = match solved {
        Solve::Singular { pivot, value } => (Vec::new(), Vec::new(), Some((pivot, value)), 0),
        Solve::Solved {
            pivots,
            x,
            factor_entries,
        } => {
            let (mut slots, mut outs) = (Vec::new(), Vec::new());
            for pivot in pivots {
                slots.push(Slot::Pivot(pivot.k));
                outs.push(pivot.value);
                if let Some(scale) = pivot.scale {
                    slots.push(Slot::PivotScale(pivot.k));
                    outs.push(scale);
                }
            }
            for (i, xi) in x.into_iter().enumerate() {
                slots.push(Slot::Acceleration(i));
                outs.push(xi.unwrap_or_else(|| p.push(Node::Const(0.0))));
            }
            (slots, outs, None, factor_entries)
        }
    };
    // M and F are reassociated by the CSE. The fewest-operations updates are reassociated with
    // them; the other forms are kept as built (reassociating would undo what they are for).
    let dag = Dag::compact(p.table.into_nodes(), outs, input_len);
    Lowered {
        slots,
        dag: if form == SolveForm::Fewest {
            reassociate::reassociate(dag)
        } else {
            dag
        },
        singular,
        factor_entries,
        form,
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
    /// The pivots to check and the nodes of the accelerations (`None`: identically zero).
    Solved {
        pivots: Vec<Pivot>,
        x: Vec<Option<usize>>,
        factor_entries: usize,
    },
}

/// A pivot to check at run time: coordinate `k`, the node whose sign is the pivot's, and the
/// positive scale it carries, if any (`d_k = value / scale`).
#[derive(Clone, Copy)]
struct Pivot {
    k: usize,
    value: usize,
    scale: Option<usize>,
}

/// A term `a b s` of an update: two factors, either structurally zero, and a scale (a
/// pivot's inverse or one).
type Update = (Option<usize>, Option<usize>, usize);

/// Nodes being appended to a DAG, hash-consed against every node already there.
struct Program {
    table: NodeTable,
    /// The form of the solve being built.
    form: SolveForm,
    /// The node of the constant one.
    one: usize,
}

impl Program {
    fn new(nodes: Vec<Node>, form: SolveForm) -> Program {
        let mut table = NodeTable::new(nodes);
        let (one, _) = table.push(Node::Const(1.0));
        Program { table, form, one }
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
        if self.form == SolveForm::LatencyFirst {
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
                _ => pivots.push(Pivot {
                    k: j,
                    value: d,
                    scale: None,
                }),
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

    /// `a b`, `None` when either factor is structurally zero.
    fn mul(&mut self, a: Option<usize>, b: Option<usize>) -> Option<usize> {
        Some(self.push(Node::Mul(a?, b?)))
    }

    /// `a b - c d`, over the structural nonzeros.
    fn cross(
        &mut self,
        (a, b): (Option<usize>, Option<usize>),
        (c, d): (Option<usize>, Option<usize>),
    ) -> Option<usize> {
        let ab = self.mul(a, b);
        self.minus_products(ab, [(c, d, self.one)].into_iter())
    }

    /// The block `L D L^T` of `m x = f` with 2x2 pivot blocks, for two to four coordinates: `A`
    /// the leading 2x2 block, `B` beside it, `C` the rest. Each block's inverse is its adjugate
    /// over its determinant, and the Schur complement is kept times `det A`,
    /// `S' = det(A) C - B^T P` with `P = adj(A) B`, so that
    /// `x_C = adj(S') (det(A) f_C - P^T f_A) / det S'` and `x_A = (adj(A) f_A - P x_C) / det A`:
    /// two reciprocals that do not wait on each other, where `L D L^T` has one per coordinate
    /// in a row. The checks are the signs of the leading principal minors (Sylvester):
    /// `a_00`, `det A = a_00 d_1`, `s'_00 = det(A) d_2` and `det S' = det(A) s'_00 d_3`.
    /// `None` for other sizes, or where a leading minor is identically zero or a constant (the
    /// `L D L^T` then decides).
    fn solve_in_blocks(&mut self, m: &[Vec<Option<usize>>], f: &[Option<usize>]) -> Option<Solve> {
        let n = f.len();
        if !(2..=4).contains(&n) {
            return None;
        }
        let (a00, a01, a11) = (m[0][0], m[0][1], m[1][1]);
        let det_a = self.cross((a00, a11), (a01, a01));
        // Column `j` of `P = adj(A) B` belongs to coordinate `2 + j`.
        let rest: Vec<usize> = (2..n).collect();
        let p0: Vec<_> = rest
            .iter()
            .map(|&j| self.cross((a11, m[0][j]), (a01, m[1][j])))
            .collect();
        let p1: Vec<_> = rest
            .iter()
            .map(|&j| self.cross((a00, m[1][j]), (a01, m[0][j])))
            .collect();
        let c = rest.len();
        let mut s = vec![vec![None; c]; c];
        for i in 0..c {
            for j in i..c {
                let base = self.mul(det_a, m[2 + i][2 + j]);
                let terms = [
                    (m[0][2 + i], p0[j], self.one),
                    (m[1][2 + i], p1[j], self.one),
                ];
                s[i][j] = self.minus_products(base, terms.into_iter());
                s[j][i] = s[i][j];
            }
        }
        let g: Vec<_> = (0..c)
            .map(|j| {
                let base = self.mul(det_a, f[2 + j]);
                let terms = [(p0[j], f[0], self.one), (p1[j], f[1], self.one)];
                self.minus_products(base, terms.into_iter())
            })
            .collect();
        let det_s = match c {
            0 => None,
            1 => s[0][0],
            _ => self.cross((s[0][0], s[1][1]), (s[0][1], s[0][1])),
        };
        let mut minors = vec![(0, a00, None), (1, det_a, a00)];
        if c > 0 {
            minors.push((2, s[0][0], det_a));
        }
        if c > 1 {
            let scale = self.mul(det_a, s[0][0]);
            minors.push((3, det_s, scale));
        }
        let mut pivots = Vec::new();
        for (k, value, scale) in minors {
            match self.table[value?] {
                Node::Const(v) if v > 0.0 => {}
                Node::Const(_) => return None,
                _ => pivots.push(Pivot {
                    k,
                    value: value?,
                    scale: if k == 0 { None } else { Some(scale?) },
                }),
            }
        }
        let inv_a = self.push(Node::Div(self.one, det_a?));
        let scaled =
            |p: &mut Self, v: Option<usize>, by: usize| v.map(|v| p.push(Node::Mul(v, by)));
        let mut x = vec![None; n];
        if let Some(det_s) = det_s {
            let inv_s = self.push(Node::Div(self.one, det_s));
            if c == 1 {
                x[2] = scaled(self, g[0], inv_s);
            } else {
                let x2 = self.cross((s[1][1], g[0]), (s[0][1], g[1]));
                let x3 = self.cross((s[0][0], g[1]), (s[0][1], g[0]));
                x[2] = scaled(self, x2, inv_s);
                x[3] = scaled(self, x3, inv_s);
            }
        }
        let u0 = self.cross((a11, f[0]), (a01, f[1]));
        let u1 = self.cross((a00, f[1]), (a01, f[0]));
        let (u0, u1) = (scaled(self, u0, inv_a), scaled(self, u1, inv_a));
        let e0: Vec<_> = p0.iter().map(|&v| scaled(self, v, inv_a)).collect();
        let e1: Vec<_> = p1.iter().map(|&v| scaled(self, v, inv_a)).collect();
        let factor_entries = e0.iter().chain(&e1).filter(|e| e.is_some()).count();
        let one = self.one;
        let t0: Vec<_> = (0..c).map(|j| (e0[j], x[2 + j], one)).collect();
        let t1: Vec<_> = (0..c).map(|j| (e1[j], x[2 + j], one)).collect();
        x[0] = self.minus_products(u0, t0.into_iter());
        x[1] = self.minus_products(u1, t1.into_iter());
        Some(Solve::Solved {
            pivots,
            x,
            factor_entries,
        })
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
    fn two_coordinates_in_one_block_solve_exactly_and_check_the_leading_minors() {
        let eom = EquationsOfMotion::from_source(CARTS).expect("model derives");
        let blocks = Accelerations::lowered(&eom, Some(SolveForm::Blocks)).expect("lowers");
        assert_eq!(blocks.form, SolveForm::Blocks);
        // `m1`, then `det A = m1 m2` with its scale `m1`.
        assert_eq!(
            blocks.kernel.slots,
            [
                Slot::Pivot(0),
                Slot::Pivot(1),
                Slot::PivotScale(1),
                Slot::Acceleration(0),
                Slot::Acceleration(1)
            ]
        );
        let x = [2.0, 0.5, 3.0, 0.25, -0.5, 1.0, 2.0, 4.0];
        let (pivots, qdd) = pivots_and_accelerations(&blocks, &x);
        assert_eq!(pivots, [(0, 2.0), (1, 0.5)]);
        assert_eq!(qdd, [(4.0 - 2.25) / 2.0, 2.25 / 0.5]);
        // One division, of `det A`.
        assert_eq!(blocks.kernel.dag.op_count().divs, 1);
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

    /// The pivots `d_k` (a checked value over its scale where it has one) and the accelerations
    /// a lowered solve gives at the inputs `x`.
    fn pivots_and_accelerations(acc: &Accelerations, x: &[f64]) -> (Vec<(usize, f64)>, Vec<f64>) {
        let mut scratch = vec![0.0; acc.kernel.dag.scratch_len()];
        let mut out = vec![0.0; acc.kernel.slots.len()];
        acc.kernel
            .dag
            .eval(x, &mut scratch, &mut out)
            .expect("lengths match");
        let (mut pivots, mut qdd): (Vec<(usize, f64)>, _) = (Vec::new(), Vec::new());
        for (slot, v) in acc.kernel.slots.iter().zip(out) {
            match *slot {
                Slot::Pivot(k) => pivots.push((k, v)),
                Slot::PivotScale(_) => pivots.last_mut().expect("after its pivot").1 /= v,
                Slot::Acceleration(_) => qdd.push(v),
                _ => {}
            }
        }
        (pivots, qdd)
    }

    #[test]
    fn every_form_of_the_solve_solves_alike_and_one_is_kept() {
        let eom = EquationsOfMotion::from_source(COUPLED).expect("model derives");
        let forms = SolveForm::ALL.map(|o| Accelerations::lowered(&eom, Some(o)).expect("lowers"));
        assert_eq!(forms.each_ref().map(|a| a.form), SolveForm::ALL);
        let [fewest, first, blocks] = &forms;
        // `L` below the diagonal: three entries, or the two of `A^-1 B` beside the 2x2 block.
        assert_eq!(forms.each_ref().map(|a| a.factor_entries), [3, 3, 2]);
        let ops = forms.each_ref().map(|a| a.kernel.dag.op_count());
        assert!(
            ops[1].total() > ops[0].total(),
            "{} against {}",
            ops[1],
            ops[0]
        );
        assert_eq!(ops.map(|o| o.divs), [3, 3, 2]);
        let chosen = Accelerations::new(&eom).expect("lowers");
        assert!(forms.contains(&chosen));
        assert!(estimated_cycles(&blocks.kernel.dag) < estimated_cycles(&first.kernel.dag));
        // Inputs: a, b, c, x, y, z, x_dot, y_dot, z_dot, f.
        for x in [
            [2.0, 0.5, 1.5, 0.25, -0.5, 1.0, 2.0, -1.0, 0.5, 4.0],
            [3.0, -0.7, 0.9, -1.25, 0.5, 2.0, -0.3, 1.0, 0.0, -2.0],
        ] {
            let (pivots, qdd) = pivots_and_accelerations(fewest, &x);
            for other in [first, blocks] {
                let (p, v) = pivots_and_accelerations(other, &x);
                let close = |a: f64, b: f64| (a - b).abs() <= 1e-13 * a.abs().max(1.0);
                assert!(
                    qdd.iter().zip(&v).all(|(a, b)| close(*a, *b)),
                    "{qdd:?} against {v:?}"
                );
                assert!(
                    pivots.len() == p.len()
                        && pivots
                            .iter()
                            .zip(&p)
                            .all(|(a, b)| a.0 == b.0 && close(a.1, b.1)),
                    "{pivots:?} against {p:?}"
                );
            }
            // M q'' + K q = r by the mass matrix itself.
            let [a, b, c] = [x[0], x[1], x[2]];
            let m = [[a, b, b], [b, a + c, c], [b, c, a + b]];
            let force = [x[9] - c * (x[3] - x[4]), c * (x[3] - x[4]), -a * x[5]];
            for (row, fi) in m.iter().zip(force) {
                let lhs: f64 = row.iter().zip(&qdd).map(|(mij, a)| mij * a).sum();
                assert!(
                    (lhs - fi).abs() <= 1e-12 * fi.abs().max(1.0),
                    "{lhs} against {fi}"
                );
            }
        }
    }

    #[test]
    fn the_blocks_fail_at_the_pivot_and_with_the_value_of_the_factorization() {
        let eom = EquationsOfMotion::from_source(COUPLED).expect("model derives");
        let [fewest, blocks] = [SolveForm::Fewest, SolveForm::Blocks]
            .map(|o| Accelerations::lowered(&eom, Some(o)).expect("lowers"));
        // M = [[a, b, b], [b, a + c, c], [b, c, a + b]]: indefinite at the first, second and
        // third pivot in turn (`d_1 = a + c - b^2/a`, `d_2 = a + b - b^2/a - (c - b^2/a)^2/d_1`).
        for (abc, failing) in [
            ([-1.0, 0.5, 1.0], 0),
            ([1.0, 2.0, 1.5], 1),
            ([1.0, 0.9, 3.0], 2),
        ] {
            let mut x = [0.3; 10];
            x[..3].copy_from_slice(&abc);
            let first_failure = |acc: &Accelerations| {
                pivots_and_accelerations(acc, &x)
                    .0
                    .into_iter()
                    .find(|(_, d)| d.is_nan() || *d <= 0.0)
            };
            let (k, d) = first_failure(&fewest).expect("M is indefinite");
            assert_eq!(k, failing, "{abc:?}");
            let (kb, db) = first_failure(&blocks).expect("M is indefinite");
            assert_eq!(kb, k, "{abc:?}");
            assert!((d - db).abs() <= 1e-13 * d.abs(), "{d} against {db}");
        }
    }
}
