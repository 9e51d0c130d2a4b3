//! The interpreter's exact Jacobians: the program of `dr/dq`, `dr/dq'`, `dr/du` and
//! `(dM/dq) q''` ([`flexlink_codegen::ir::Kernel::jacobians`]) run by the DAG interpreter, with its
//! buffers allocated once.

use std::cell::RefCell;

use flexlink_codegen::{
    ir::Block, ir::CseError, ir::Kernel as Program, ir::Slot, EquationsOfMotion,
};

use crate::model::{Allocator, DefaultAllocator, Dim, EvalError, Jacobians, Vector};

/// The Jacobian program of one model and its buffers.
#[derive(Clone, Debug)]
pub(crate) struct InterpretedJacobians {
    program: Program,
    buffers: RefCell<(Vec<f64>, Vec<f64>, Vec<f64>)>,
}

impl InterpretedJacobians {
    /// Lowers the exact derivatives of `eom` to a DAG.
    pub(crate) fn new(eom: &EquationsOfMotion) -> Result<Self, CseError> {
        let program = Program::jacobians(eom)?;
        let buffers = (
            vec![0.0; program.inputs.len()],
            vec![0.0; program.scratch_len()],
            vec![0.0; program.slots.len()],
        );
        Ok(InterpretedJacobians {
            program,
            buffers: RefCell::new(buffers),
        })
    }

    /// Evaluates the derivatives at parameters `params`, the state, `inputs` (length checked
    /// by the caller) and the accelerations `qdd`.
    pub(crate) fn eval<D: Dim>(
        &self,
        params: &[f64],
        q: &Vector<D>,
        qd: &Vector<D>,
        inputs: &[f64],
        qdd: &Vector<D>,
        out: &mut Jacobians<D>,
    ) -> Result<(), EvalError>
    where
        DefaultAllocator: Allocator<D> + Allocator<D, D>,
    {
        let mut guard = self.buffers.borrow_mut();
        let (x, scratch, values) = &mut *guard;
        let all = params
            .iter()
            .chain(q.iter())
            .chain(qd.iter())
            .chain(inputs.iter())
            .chain(qdd.iter());
        for (slot, v) in x.iter_mut().zip(all) {
            *slot = *v;
        }
        self.program.eval(x, scratch, values)?;
        let n = q.len();
        for (slot, v) in self.program.slots.iter().zip(values.iter()) {
            if let Slot::Derivative(block, i, j) = *slot {
                match block {
                    Block::RhsPosition => out.rhs_position[(i, j)] = *v,
                    Block::RhsVelocity => out.rhs_velocity[(i, j)] = *v,
                    Block::MassPosition => out.mass_position[(i, j)] = *v,
                    Block::RhsInput => {
                        if let Some(e) = out.rhs_input.get_mut(j * n + i) {
                            *e = *v;
                        }
                    }
                }
            }
        }
        Ok(())
    }
}
