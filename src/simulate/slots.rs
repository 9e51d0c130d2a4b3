//! The expression environment at one state (the slot array conditions and `[record]` columns
//! read) and the CSV row built from it.

use super::expr::Compiled;
use super::prescribed::System;
use super::work::Work;
use crate::dynamics::{DynamicsError, InputLaw};
use crate::integrate::State;
use crate::model::{Allocator, DefaultAllocator, Dim, Model};

/// The slot array of the expression environment at one state, and the row builder.
pub(super) struct Slots<'a> {
    pub(super) values: Vec<f64>,
    outputs: Vec<f64>,
    n: usize,
    params: &'a [f64],
    n_inputs: usize,
    n_forces: usize,
    n_outputs: usize,
    records: &'a [(String, Compiled)],
    /// `E(0)`.
    pub(super) e0: f64,
}

impl<'a> Slots<'a> {
    pub(super) fn new(
        n: usize,
        all: usize,
        params: &'a [f64],
        (n_inputs, n_forces, n_outputs): (usize, usize, usize),
        records: &'a [(String, Compiled)],
    ) -> Self {
        let mut values = vec![0.0; all];
        values[1 + 2 * n..1 + 2 * n + params.len()].copy_from_slice(params);
        Slots {
            values,
            outputs: vec![0.0; n_outputs],
            n,
            params,
            n_inputs,
            n_forces,
            n_outputs,
            records,
            e0: 0.0,
        }
    }

    pub(super) fn all(&self) -> usize {
        self.values.len()
    }

    /// Fills the slots at a state (its prescribed coordinates already imposed); `full` also
    /// evaluates the model for the derived slots.
    pub(super) fn fill<D: Dim, M: Model<D> + ?Sized, L: InputLaw<D>>(
        &mut self,
        sys: &mut System<'_, M, L, D>,
        s: &State<D>,
        full: bool,
    ) -> Result<(), DynamicsError>
    where
        DefaultAllocator: Allocator<D> + Allocator<D, D>,
    {
        let (n, all) = (self.n, self.all());
        let slots = &mut self.values;
        slots[0] = s.t;
        slots[1..1 + n].copy_from_slice(s.q.as_slice());
        slots[1 + n..1 + 2 * n].copy_from_slice(s.qd.as_slice());
        if full {
            let base = 1 + 2 * n + self.params.len();
            let ((kin, pot), inputs) = sys.inner().energies(s.t, &s.q, &s.qd)?;
            slots[base..base + self.n_inputs].copy_from_slice(inputs);
            let base = base + self.n_inputs;
            let forces = sys.forces(s.t, &s.q, &s.qd)?;
            slots[base..base + self.n_forces].copy_from_slice(forces);
            let base = base + self.n_forces;
            sys.inner()
                .model()
                .eval_outputs(&s.q, &s.qd, &mut self.outputs)
                .map_err(|source| DynamicsError::Eval { t: s.t, source })?;
            slots[base..base + self.n_outputs].copy_from_slice(&self.outputs);
            slots[all - 3] = kin;
            slots[all - 2] = pot;
            slots[all - 1] = kin + pot;
        }
        Ok(())
    }

    /// One CSV row at a state with the input and dissipated work done so far.
    pub(super) fn row<D: Dim, M: Model<D> + ?Sized, L: InputLaw<D>>(
        &mut self,
        sys: &mut System<'_, M, L, D>,
        s: &State<D>,
        work: Work,
    ) -> Result<Vec<f64>, DynamicsError>
    where
        DefaultAllocator: Allocator<D> + Allocator<D, D>,
    {
        self.fill(sys, s, true)?;
        let (n, all) = (self.n, self.all());
        let slots = &self.values;
        let base = 1 + 2 * n + self.params.len();
        let derived = self.n_inputs + self.n_forces + self.n_outputs;
        let mut row = Vec::with_capacity(2 * n + 7 + derived + self.records.len());
        row.extend_from_slice(&slots[..1 + 2 * n]);
        let energy = slots[all - 1];
        row.extend_from_slice(&[
            slots[all - 3],
            slots[all - 2],
            energy,
            work.input,
            work.dissipated,
            energy - self.e0 - work.input + work.dissipated,
        ]);
        row.extend_from_slice(&slots[base..base + derived]);
        row.extend(self.records.iter().map(|(_, f)| f(slots)));
        Ok(row)
    }
}
