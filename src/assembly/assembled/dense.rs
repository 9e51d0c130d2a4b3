//! Dense matrices of a mesh model, formed only on request (eigen, linearization, bode, the
//! dense fallbacks): the time steps never call these.

use flexlink_codegen::{ir::Block, ir::Slot};

use super::super::source::{ElementSource, RestState, Terms};
use super::{AssembledMesh, Particle};
use crate::model::{Allocator, DefaultAllocator, Dim, EvalError, Evaluation, Jacobians};

impl<S: ElementSource> AssembledMesh<S> {
    /// M, K, r and the energies densely into `out` (eigen, linearization, tests).
    pub fn eval_dense<D: Dim>(
        &self,
        q: &[f64],
        qd: &[f64],
        inputs: &[f64],
        out: &mut Evaluation<D>,
    ) -> Result<(), EvalError>
    where
        DefaultAllocator: Allocator<D> + Allocator<D, D>,
    {
        out.mass.fill(0.0);
        out.stiffness.fill(0.0);
        out.rhs.fill(0.0);
        out.kinetic = 0.0;
        out.potential = 0.0;
        let mut guard = self.work.borrow_mut();
        let w = &mut *guard;
        self.source.rest(
            Terms::Full,
            RestState {
                q,
                qd,
                inputs,
                qdd: q,
            },
            &mut |slot, v| match slot {
                Slot::Mass(i, j) => symmetric(&mut out.mass, i, j, v),
                Slot::Stiffness(i, j) => symmetric(&mut out.stiffness, i, j, v),
                Slot::Rhs(i) => out.rhs[i] += v,
                Slot::Kinetic => out.kinetic += v,
                Slot::Potential => out.potential += v,
                _ => {}
            },
        )?;
        let mesh = &self.layout;
        self.each_element(
            w,
            (Terms::Full, Particle::On),
            (q, qd, None),
            &mut |w, e| {
                let l = &w.local;
                let ne = l.rhs.len();
                for i in 0..ne {
                    let Some(gi) = mesh.dof(e, i) else { continue };
                    out.rhs[gi] += l.rhs[i];
                    for j in 0..ne {
                        if let Some(gj) = mesh.dof(e, j) {
                            out.mass[(gi, gj)] += l.mass[i * ne + j];
                            out.stiffness[(gi, gj)] += l.stiffness[i * ne + j];
                        }
                    }
                }
                out.kinetic += l.kinetic;
                out.potential += l.potential;
            },
        )
    }

    /// The exact derivatives densely into `out` (linearization, tests).
    pub fn jacobians_dense<D: Dim>(
        &self,
        q: &[f64],
        qd: &[f64],
        inputs: &[f64],
        qdd: &[f64],
        out: &mut Jacobians<D>,
    ) -> Result<(), EvalError>
    where
        DefaultAllocator: Allocator<D> + Allocator<D, D>,
    {
        out.rhs_position.fill(0.0);
        out.rhs_velocity.fill(0.0);
        out.mass_position.fill(0.0);
        out.rhs_input.fill(0.0);
        let n = self.layout.dimension;
        let mut guard = self.work.borrow_mut();
        let w = &mut *guard;
        self.source.rest(
            Terms::Jacobians,
            RestState { q, qd, inputs, qdd },
            &mut |slot, v| {
                if let Slot::Derivative(block, i, j) = slot {
                    match block {
                        Block::RhsPosition => out.rhs_position[(i, j)] += v,
                        Block::RhsVelocity => out.rhs_velocity[(i, j)] += v,
                        Block::MassPosition => out.mass_position[(i, j)] += v,
                        Block::RhsInput => {
                            if let Some(d) = out.rhs_input.get_mut(j * n + i) {
                                *d += v;
                            }
                        }
                    }
                }
            },
        )?;
        let mesh = &self.layout;
        self.each_element(
            w,
            (Terms::Jacobians, Particle::On),
            (q, qd, Some(qdd)),
            &mut |w, e| {
                let l = &w.local;
                let ne = l.rhs.len();
                for i in 0..ne {
                    let Some(gi) = mesh.dof(e, i) else { continue };
                    for j in 0..ne {
                        if let Some(gj) = mesh.dof(e, j) {
                            let k = i * ne + j;
                            out.rhs_position[(gi, gj)] += l.rhs_position[k];
                            out.rhs_velocity[(gi, gj)] += l.rhs_velocity[k];
                            out.mass_position[(gi, gj)] += l.mass_position[k];
                        }
                    }
                }
            },
        )
    }
}

/// Adds `v` at `(i, j)` and its mirror (once on the diagonal).
fn symmetric<D: Dim>(m: &mut crate::model::Matrix<D>, i: usize, j: usize, v: f64)
where
    DefaultAllocator: Allocator<D, D>,
{
    m[(i, j)] += v;
    if i != j {
        m[(j, i)] += v;
    }
}
