//! Kernels: the DAGs of a model's outputs (M, K, r, energies, named outputs, forces) together
//! with what each input and output means, and their interpreter. The constructors, which
//! read the equations, are [`constructors`].

mod constructors;

pub(crate) use constructors::{block_expr, derivative_slots, piece_expr};

use crate::lower::dag::{CseError, Dag, InputClass};
use crate::mechanics::mesh::locate;

/// Where one output of a [`Kernel`] goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Slot {
    /// `M[i][j]`, upper triangle only (`i <= j`); the lower one is its mirror.
    Mass(usize, usize),
    /// `K[i][j]`, upper triangle only.
    Stiffness(usize, usize),
    /// `r[i]`.
    Rhs(usize),
    /// Kinetic energy.
    Kinetic,
    /// Potential energy.
    Potential,
    /// The named output at this index.
    Output(usize),
    /// The generalized force `Q[i]` of the inputs and `force` items.
    Force(usize),
    /// The power `q' . dD/dq'` the dissipation function takes out of the system.
    DissipatedPower,
    /// Entry `(i, j)` of one block of the exact derivatives (all entries, not a triangle).
    Derivative(Block, usize, usize),
    /// Entry `k` of the positions of every `shape` item, `x` then `y` of each point, shape
    /// after shape.
    Shape(usize),
    /// Pivot `d_k` of the fused solve's `M = L D L^T` (it must be positive), or a positive
    /// multiple `v_k = s_k d_k` of it when a [`Slot::PivotScale`] follows.
    Pivot(usize),
    /// The scale `s_k > 0` of the value checked for pivot `k`: `d_k = v_k / s_k`.
    PivotScale(usize),
    /// The acceleration `q''_i` of the fused solve.
    Acceleration(usize),
}

/// The blocks of the exact derivatives a [`Slot::Derivative`] belongs to
/// ([`crate::mechanics::jacobian::JacobianBlock`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Block {
    /// `dr_i/dq_j`.
    RhsPosition,
    /// `dr_i/dq'_j`.
    RhsVelocity,
    /// `dr_i/du_k`.
    RhsInput,
    /// `sum_k dM_ik/dq_j q_k''`.
    MassPosition,
}

/// A DAG together with what its inputs and outputs mean.
#[derive(Clone, Debug, PartialEq)]
pub struct Kernel {
    /// Input names and classes, in input-vector order.
    pub inputs: Vec<(String, InputClass)>,
    /// The meaning of each DAG output.
    pub slots: Vec<Slot>,
    /// The program of the terms every element shares (the whole model without a mesh).
    pub dag: Dag,
    /// The per-element terms of a model on a mesh, added to the outputs of `dag`.
    pub elements: Option<ElementKernels>,
}

/// The element-dependent part of a [`Kernel`]: the beam is derived once, and only the terms of
/// whatever sits at a coordinate on the mesh (a particle at `u`) differ per element.
#[derive(Clone, Debug, PartialEq)]
pub struct ElementKernels {
    /// Index of the selecting coordinate among the model's coordinates.
    pub coordinate: usize,
    /// Index of that coordinate in the kernel's input vector.
    pub input: usize,
    /// The `N + 1` mesh nodes over the kernel's inputs, increasing.
    pub nodes: Dag,
    /// One program per element; its output `k` adds to the base output `first + k`.
    pub pieces: Vec<Dag>,
    /// The first base output the pieces add to: the shapes before the first one that depends
    /// on the element (a beam's samples before the particle) have no outputs in the pieces,
    /// which would otherwise hold `N` zeros each on `N` elements.
    pub first: usize,
}

impl Kernel {
    /// The scratch length [`Kernel::eval`] needs: the largest program plus, on a mesh, room
    /// for one element's outputs.
    pub fn scratch_len(&self) -> usize {
        let base = self.dag.scratch_len();
        match &self.elements {
            None => base,
            Some(el) => el
                .pieces
                .iter()
                .map(|d| d.scratch_len() + self.slots.len())
                .chain([el.nodes.scratch_len() + el.nodes.outputs().len(), base])
                .max()
                .unwrap_or(base),
        }
    }

    /// The element holding the state in `inputs` (the lower one at a shared node, the end one
    /// outside the mesh) and whether it lies on the mesh; `(0, true)` without a mesh.
    pub fn element(&self, inputs: &[f64], scratch: &mut [f64]) -> Result<(usize, bool), CseError> {
        let Some(el) = &self.elements else {
            return Ok((0, true));
        };
        let n = el.nodes.outputs().len();
        let (s, nodes) = split_tail(scratch, n, self.scratch_len())?;
        el.nodes.eval(inputs, s, nodes)?;
        let x = inputs.get(el.input).copied().unwrap_or(f64::NAN);
        Ok(locate(nodes, &x))
    }

    /// Interprets the kernel without allocating: the shared terms plus those of the element
    /// holding the state, as [`Kernel::element`] selects it; returns that selection.
    pub fn eval(
        &self,
        inputs: &[f64],
        scratch: &mut [f64],
        out: &mut [f64],
    ) -> Result<(usize, bool), CseError> {
        if scratch.len() < self.scratch_len() {
            return Err(CseError::BufferLength {
                buffer: "scratch",
                expected: self.scratch_len(),
                got: scratch.len(),
            });
        }
        self.dag.eval(inputs, scratch, out)?;
        let Some(el) = &self.elements else {
            return Ok((0, true));
        };
        let (e, inside) = self.element(inputs, scratch)?;
        let (s, extra) = split_tail(scratch, out.len(), self.scratch_len())?;
        if let Some(piece) = el.pieces.get(e) {
            let extra = &mut extra[..piece.outputs().len()];
            piece.eval(inputs, s, extra)?;
            for (o, x) in out.iter_mut().skip(el.first).zip(extra.iter()) {
                *o += *x;
            }
        }
        Ok((e, inside))
    }
}

/// Splits the last `n` entries off `scratch`, checking its length first.
fn split_tail(
    scratch: &mut [f64],
    n: usize,
    expected: usize,
) -> Result<(&mut [f64], &mut [f64]), CseError> {
    if scratch.len() < expected || scratch.len() < n {
        return Err(CseError::BufferLength {
            buffer: "scratch",
            expected,
            got: scratch.len(),
        });
    }
    let at = scratch.len() - n;
    Ok(scratch.split_at_mut(at))
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::algebra::poly::Expr;
    use crate::lower::cse;

    #[test]
    fn wrong_buffer_lengths_are_errors() {
        let inputs = vec![("x".to_string(), InputClass::Coordinate)];
        let dag = cse::optimise(&inputs, &[Expr::symbol("x")]).expect("dag builds");
        let err = dag.eval(&[], &mut [0.0; 4], &mut [0.0]).unwrap_err();
        assert!(matches!(
            err,
            CseError::BufferLength {
                buffer: "inputs",
                ..
            }
        ));
        let err = cse::optimise(&inputs, &[Expr::symbol("y")]).unwrap_err();
        assert_eq!(err.to_string(), "symbol `y` is not an input of the kernel");
    }
}
