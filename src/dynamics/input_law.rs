//! Input laws: the model's inputs as functions of time and state.

use crate::linalg::{Allocator, DefaultAllocator, Dim, Vector};

/// An input law: fills the model's inputs (in [`Model::inputs`] order) from time and state.
pub trait InputLaw<D: Dim>
where
    DefaultAllocator: Allocator<D>,
{
    /// Writes the input values into `out`; must not allocate.
    fn inputs(&mut self, t: f64, q: &Vector<D>, qd: &Vector<D>, out: &mut [f64]);
}

impl<D: Dim, F> InputLaw<D> for F
where
    DefaultAllocator: Allocator<D>,
    F: FnMut(f64, &Vector<D>, &Vector<D>, &mut [f64]),
{
    fn inputs(&mut self, t: f64, q: &Vector<D>, qd: &Vector<D>, out: &mut [f64]) {
        self(t, q, qd, out)
    }
}

/// No inputs at all (every input held at zero).
#[derive(Clone, Copy, Debug, Default)]
pub struct ZeroInputs;

impl<D: Dim> InputLaw<D> for ZeroInputs
where
    DefaultAllocator: Allocator<D>,
{
    fn inputs(&mut self, _: f64, _: &Vector<D>, _: &Vector<D>, out: &mut [f64]) {
        out.iter_mut().for_each(|x| *x = 0.0);
    }
}
