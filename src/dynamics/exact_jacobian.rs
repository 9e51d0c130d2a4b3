//! What a [`Dynamics`](super::Dynamics) needs to form Newton's matrix exactly: the model's
//! derivatives and the buffers of the input law's, all sized once. An input law that reads the
//! state adds `-dr/du (c_q du/dq + c_v du/dq')` to Newton's matrix
//! ([`crate::integrate::newton_matrix()`]), its own derivatives by forward differences.

use super::input_law::InputLaw;
use crate::linalg::{Allocator, Const, DefaultAllocator, Dim, Vector};
use crate::model::Jacobians;

/// What a [`crate::dynamics::Dynamics`] needs to form Newton's matrix exactly: the model's
/// derivatives and the buffers of the input law's, all sized once.
#[derive(Clone, Debug)]
pub(crate) struct ExactJacobian<D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// Whether to use them (off when asked, or once the model says it has none).
    pub(crate) enabled: bool,
    /// The model's dense derivatives at the last state, made on first use (a mesh model
    /// builds Newton's matrix in arrow storage instead).
    pub(crate) jacobians: Option<Jacobians<D>>,
    /// `dr/du` of an arrow Newton matrix, column-major (`k * n + i`).
    pub(crate) rhs_input: Vec<f64>,
    /// A perturbed coordinate or velocity vector.
    shifted: Vector<D>,
    /// The inputs at the perturbed state.
    inputs: Vec<f64>,
    /// `du/dq_j` or `du/dq'_j` for one `j`.
    slope: Vec<f64>,
    /// The rows of `r` an input moves (where `dr/du` is not zero).
    rows: Vec<usize>,
}

impl<D: Dim> ExactJacobian<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// Buffers for `dim` coordinates and `inputs` inputs.
    pub(crate) fn new(dim: D, inputs: usize) -> Self {
        ExactJacobian {
            enabled: true,
            jacobians: None,
            rhs_input: vec![0.0; dim.value() * inputs],
            shifted: Vector::zeros_generic(dim, Const::<1>),
            inputs: vec![0.0; inputs],
            slope: vec![0.0; inputs],
            rows: Vec::with_capacity(dim.value()),
        }
    }

    /// Adds `-dr/du (c_q du/dq + c_v du/dq')` through `add(i, j, v)`, the part of Newton's
    /// matrix an input law that reads the state contributes; the law's own derivatives by
    /// forward differences (it is cheap next to the model), `dr/du` exact: the dense
    /// [`Jacobians::rhs_input`] when `from` is [`InputBlock::Dense`], else the arrow path's
    /// [`ExactJacobian::rhs_input`] (column-major both). `u0` are the inputs at `(t, q, q')`
    /// (none: nothing to add); only the rows an input moves are visited.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn add_input_law<L: InputLaw<D>>(
        &mut self,
        law: &mut L,
        (t, q, qd): (f64, &Vector<D>, &Vector<D>),
        u0: &[f64],
        (c_q, c_v): (f64, f64),
        from: InputBlock,
        add: &mut dyn FnMut(usize, usize, f64),
    ) {
        let ExactJacobian {
            jacobians,
            rhs_input,
            shifted,
            inputs,
            slope,
            rows,
            ..
        } = self;
        let rhs_input: &[f64] = match (from, jacobians) {
            (InputBlock::Arrow, _) => rhs_input,
            (InputBlock::Dense, Some(j)) => &j.rhs_input,
            (InputBlock::Dense, None) => return,
        };
        if u0.is_empty() {
            return;
        }
        let n = q.len();
        rows.clear();
        for i in 0..n {
            if (0..u0.len()).any(|k| rhs_input[k * n + i] != 0.0) {
                rows.push(i);
            }
        }
        if rows.is_empty() {
            return;
        }
        for (velocity, c) in [(false, c_q), (true, c_v)] {
            for j in 0..n {
                let base = if velocity { qd[j] } else { q[j] };
                let delta = f64::EPSILON.sqrt() * base.abs().max(1.0);
                shifted.copy_from(if velocity { qd } else { q });
                shifted[j] = base + delta;
                if velocity {
                    law.inputs(t, q, shifted, inputs);
                } else {
                    law.inputs(t, shifted, qd, inputs);
                }
                let mut any = false;
                for ((s, u), u0) in slope.iter_mut().zip(inputs.iter()).zip(u0) {
                    *s = (u - u0) / delta;
                    any |= *s != 0.0;
                }
                if !any {
                    continue;
                }
                for &i in rows.iter() {
                    let mut v = 0.0;
                    for (k, s) in slope.iter().enumerate() {
                        v += rhs_input[k * n + i] * s;
                    }
                    add(i, j, -c * v);
                }
            }
        }
    }
}

/// Which `dr/du` [`ExactJacobian::add_input_law`] reads.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum InputBlock {
    /// The model's dense [`Jacobians`].
    Dense,
    /// The buffer the arrow path fills ([`ExactJacobian::rhs_input`]).
    Arrow,
}
