//! The Newton matrices of the step: the Jacobian blocks `M`, `K_t`, `C` and the real and complex
//! matrices formed from them, factored.

use super::{Radau, State};
use crate::dynamics::{DynamicsError, SecondOrderSystem};
use crate::model::{Allocator, DefaultAllocator, Dim, Matrix};

impl<D: Dim> Radau<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// The Jacobian blocks `M`, `K_t`, `C` at the current state: exact where the system has
    /// derivatives (two Newton matrices, `M + K_t` and `M - C`, less `M`), else by forward
    /// differences of `M(q) q'' - F` in `q` and of `F` in `q'`.
    pub(super) fn form_blocks<S: SecondOrderSystem<D>>(
        &mut self,
        sys: &mut S,
    ) -> Result<(), DynamicsError> {
        let State { t, q, qd } = &self.state;
        let (t, b, w) = (*t, &mut self.blocks, &mut self.work);
        sys.mass_and_force(t, q, qd, &mut b.mass, &mut w.f)?;
        self.stats.evaluations += 1;
        self.stats.jacobians += 1;
        if sys.newton_matrix(t, q, qd, &self.acc, 1.0, 0.0, &mut b.stiffness)? {
            sys.newton_matrix(t, q, qd, &self.acc, 0.0, 1.0, &mut b.damping)?;
            self.stats.evaluations += 2;
            let ms = b.mass.as_slice();
            for (k, m) in b.stiffness.as_mut_slice().iter_mut().zip(ms) {
                *k -= m;
            }
            for (c, m) in b.damping.as_mut_slice().iter_mut().zip(ms) {
                *c = m - *c;
            }
        } else {
            // Residual M(q) a - F at the start, then one column per perturbed coordinate.
            w.tmp.gemv(1.0, &b.mass, &self.acc, 0.0);
            w.tmp -= &w.f;
            let n = q.len();
            for velocity in [false, true] {
                for j in 0..n {
                    let base = if velocity { qd[j] } else { q[j] };
                    let delta = f64::EPSILON.sqrt() * base.abs().max(1e-5);
                    w.shifted.copy_from(if velocity { qd } else { q });
                    w.shifted[j] = base + delta;
                    if velocity {
                        sys.mass_and_force(t, q, &w.shifted, &mut w.m2, &mut w.f2)?;
                    } else {
                        sys.mass_and_force(t, &w.shifted, qd, &mut w.m2, &mut w.f2)?;
                    }
                    self.stats.evaluations += 1;
                    if velocity {
                        for i in 0..n {
                            b.damping[(i, j)] = (w.f2[i] - w.f[i]) / delta;
                        }
                    } else {
                        w.gq.gemv(1.0, &w.m2, &self.acc, 0.0);
                        for i in 0..n {
                            b.stiffness[(i, j)] = (w.gq[i] - w.f2[i] - w.tmp[i]) / delta;
                        }
                    }
                }
            }
        }
        self.fresh = true;
        self.have_blocks = true;
        self.factored = None;
        Ok(())
    }

    /// Forms and factors the real and complex Newton matrices for step `h`; `false` when one
    /// is singular.
    pub(super) fn factor(&mut self, h: f64) -> bool {
        let b = &self.blocks;
        let cr = h * self.tab.l_real;
        let (lr, li) = self.tab.l_complex;
        b.newton_matrix(cr * cr, cr, self.real.matrix());
        self.stats.factorizations += 2;
        let result = self.real.factor().and_then(|()| {
            self.complex
                .factor(&b.mass, &b.stiffness, &b.damping, (h * lr, h * li))
        });
        self.stats.dense_newton += u64::from(
            self.real.is_structured()
                && !(self.real.last_was_structured() && self.complex.last_was_structured()),
        );
        self.singular = result.err();
        self.factored = result.is_ok().then_some(h);
        result.is_ok()
    }
}

/// The Jacobian blocks at the start of a step: `M`, `K_t = (dM/dq) q'' - dr/dq + K` and
/// `C = dr/dq'`.
#[derive(Clone, Debug)]
pub(super) struct Blocks<D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    pub(super) mass: Matrix<D>,
    pub(super) stiffness: Matrix<D>,
    pub(super) damping: Matrix<D>,
}

impl<D: Dim> Blocks<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// Zero blocks of dimension `dim`.
    pub(super) fn zeros(dim: D) -> Self {
        let square = || Matrix::zeros_generic(dim, dim);
        Blocks {
            mass: square(),
            stiffness: square(),
            damping: square(),
        }
    }

    /// Newton's matrix of an implicit step, `M + c_q K_t - c_v C`, into `out`: HHT-alpha's
    /// with `c_q = (1 + alpha) beta h^2`, `c_v = (1 + alpha) gamma h`, the real one of Radau
    /// IIA with `c_q = (h / gamma)^2`, `c_v = h / gamma`.
    pub(super) fn newton_matrix(&self, c_q: f64, c_v: f64, out: &mut Matrix<D>) {
        let entries = self
            .mass
            .as_slice()
            .iter()
            .zip(self.stiffness.as_slice())
            .zip(self.damping.as_slice());
        for (((m, k), c), o) in entries.zip(out.as_mut_slice()) {
            *o = m + c_q * k - c_v * c;
        }
    }
}
