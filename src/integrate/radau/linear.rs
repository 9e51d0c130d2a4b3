//! The Newton matrices of the step: the Jacobian blocks `M`, `K_t`, `C` and the real and complex
//! matrices formed from them, factored.
//!
//! On a mesh the blocks are built by the system straight into the arrow pattern of `M`
//! ([`SecondOrderSystem::newton_matrix_arrow`] with three pairs of coefficients), so no `N x N`
//! matrix is formed anywhere in a step; without that path they are dense.

use super::{Radau, State};
use crate::dynamics::{DynamicsError, SecondOrderSystem};
use crate::linalg::{ArrowLu, ArrowShape};
use crate::linalg::{NewtonSolver, Singular};
use crate::model::{Allocator, DefaultAllocator, Dim, Matrix, Vector};

impl<D: Dim> Radau<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// The Jacobian blocks `M`, `K_t`, `C` at the current state: in the arrow pattern where the
    /// system builds Newton's matrix there (`M + K_t`, `M - C` and `M`), else exact and dense
    /// (two Newton matrices less `M`), else by forward differences of `M(q) q'' - F` in `q` and
    /// of `F` in `q'`; and the coordinates' frequencies that bound their velocities' rounding.
    pub(super) fn form_blocks<S: SecondOrderSystem<D>>(
        &mut self,
        sys: &mut S,
    ) -> Result<(), DynamicsError> {
        self.build_blocks(sys)?;
        self.blocks.frequencies(&mut self.frequency);
        Ok(())
    }

    fn build_blocks<S: SecondOrderSystem<D>>(&mut self, sys: &mut S) -> Result<(), DynamicsError> {
        self.stats.jacobians += 1;
        self.fresh = true;
        self.have_blocks = true;
        self.factored = None;
        let State { t, q, qd } = &self.state;
        let t = *t;
        if let Some([m, k, c]) = &mut self.blocks.arrow {
            if sys.newton_matrix_arrow(t, q, qd, &self.acc, 1.0, 0.0, k)?
                && sys.newton_matrix_arrow(t, q, qd, &self.acc, 0.0, 1.0, c)?
                && sys.newton_matrix_arrow(t, q, qd, &self.acc, 0.0, 0.0, m)?
            {
                self.stats.evaluations += 3;
                k.combine(1.0, m, -1.0);
                c.combine(-1.0, m, 1.0);
                self.blocks.in_arrow = true;
                return Ok(());
            }
        }
        self.blocks.in_arrow = false;
        let dim = self.state.dimension();
        let b = self
            .blocks
            .dense
            .get_or_insert_with(|| DenseBlocks::zeros(dim));
        let w = &mut self.work;
        sys.mass_and_force(t, q, qd, &mut b.mass, &mut w.f)?;
        self.stats.evaluations += 1;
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
            return Ok(());
        }
        // Residual M(q) a - F at the start, then one column per perturbed coordinate.
        let m2 = w.m2.get_or_insert_with(|| Matrix::zeros_generic(dim, dim));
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
                    sys.mass_and_force(t, q, &w.shifted, m2, &mut w.f2)?;
                } else {
                    sys.mass_and_force(t, &w.shifted, qd, m2, &mut w.f2)?;
                }
                self.stats.evaluations += 1;
                if velocity {
                    for i in 0..n {
                        b.damping[(i, j)] = (w.f2[i] - w.f[i]) / delta;
                    }
                } else {
                    w.gq.gemv(1.0, m2, &self.acc, 0.0);
                    for i in 0..n {
                        b.stiffness[(i, j)] = (w.gq[i] - w.f2[i] - w.tmp[i]) / delta;
                    }
                }
            }
        }
        Ok(())
    }

    /// Forms and factors the real and complex Newton matrices for step `h`; `false` when one
    /// is singular.
    pub(super) fn factor(&mut self, h: f64) -> bool {
        let b = &self.blocks;
        let cr = h * self.tab.l_real;
        let (lr, li) = self.tab.l_complex;
        self.stats.factorizations += 2;
        let result = b.factor_real(cr * cr, cr, &mut self.real).and_then(|()| {
            let mu = (h * lr, h * li);
            match (&b.arrow, &b.dense) {
                (Some([m, k, c]), _) if b.in_arrow => self.complex.factor_arrow(m, k, c, mu),
                (_, Some(d)) => self.complex.factor(&d.mass, &d.stiffness, &d.damping, mu),
                _ => Err(Singular {
                    coordinate: 0,
                    value: f64::NAN,
                }),
            }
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

/// The dense Jacobian blocks.
#[derive(Clone, Debug)]
pub(super) struct DenseBlocks<D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    pub(super) mass: Matrix<D>,
    pub(super) stiffness: Matrix<D>,
    pub(super) damping: Matrix<D>,
}

impl<D: Dim> DenseBlocks<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    fn zeros(dim: D) -> Self {
        let square = || Matrix::zeros_generic(dim, dim);
        DenseBlocks {
            mass: square(),
            stiffness: square(),
            damping: square(),
        }
    }
}

/// The Jacobian blocks at the start of a step: `M`, `K_t = (dM/dq) q'' - dr/dq + K` and
/// `C = dr/dq'`, in the arrow pattern (a mesh) or dense.
#[derive(Clone, Debug)]
pub(super) struct Blocks<D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// `[M, K_t, C]` in the arrow pattern, when the model reports one.
    pub(super) arrow: Option<[ArrowLu; 3]>,
    /// The dense blocks, made on first use (a mesh model's never are).
    pub(super) dense: Option<DenseBlocks<D>>,
    /// Whether the current blocks are the arrow ones.
    pub(super) in_arrow: bool,
}

impl<D: Dim> Blocks<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// Blocks of dimension `dim`, in the arrow pattern `shape` when it fits.
    pub(super) fn new(dim: D, shape: Option<&ArrowShape>) -> Self {
        Blocks {
            arrow: shape
                .filter(|s| s.dimension == dim.value() && s.is_valid())
                .map(|s| std::array::from_fn(|_| ArrowLu::new(s))),
            dense: None,
            in_arrow: false,
        }
    }

    /// `out = a M x + c C y`, what the error estimate's right-hand side needs.
    pub(super) fn mass_damping(
        &self,
        (a, x): (f64, &Vector<D>),
        (c, y): (f64, &Vector<D>),
        out: &mut Vector<D>,
    ) {
        match (&self.arrow, &self.dense) {
            (Some([m, _, d]), _) if self.in_arrow => {
                out.fill(0.0);
                let o = out.as_mut_slice();
                m.for_each_entry(|i, j, v| o[i] += a * v * x[j]);
                d.for_each_entry(|i, j, v| o[i] += c * v * y[j]);
            }
            (_, Some(b)) => {
                out.gemv(a, &b.mass, x, 0.0);
                out.gemv(c, &b.damping, y, 1.0);
            }
            _ => out.fill(0.0),
        }
    }

    /// Each coordinate's own frequency `sqrt(|K_t,kk| / M_kk)` into `out` (zero where the
    /// mass's diagonal is not positive): the rate at which a rounding of the coordinate turns
    /// into an error of its velocity. On a mesh the largest is within a small factor of the
    /// mesh's top frequency (a consistent mass matrix puts it above the diagonal's estimate).
    pub(super) fn frequencies(&self, out: &mut Vector<D>) {
        let ratio = |k: f64, m: f64| if m > 0.0 { (k.abs() / m).sqrt() } else { 0.0 };
        match (&self.arrow, &self.dense) {
            (Some([m, k, _]), _) if self.in_arrow => {
                out.fill(0.0);
                let o = out.as_mut_slice();
                k.for_each_entry(|i, j, v| {
                    if i == j {
                        o[i] += v;
                    }
                });
                m.for_each_entry(|i, j, v| {
                    if i == j {
                        o[i] = ratio(o[i], v);
                    }
                });
            }
            (_, Some(b)) => {
                for i in 0..out.len() {
                    out[i] = ratio(b.stiffness[(i, i)], b.mass[(i, i)]);
                }
            }
            _ => out.fill(0.0),
        }
    }

    /// Newton's matrix of an implicit step, `M + c_q K_t - c_v C` (the real one of Radau IIA
    /// with `c_q = (h / gamma)^2`, `c_v = h / gamma`), formed and factored in `solver`: in the
    /// arrow pattern when the blocks are there and the pattern's elimination takes it, else
    /// densely with partial pivoting.
    pub(super) fn factor_real(
        &self,
        c_q: f64,
        c_v: f64,
        solver: &mut NewtonSolver<D>,
    ) -> Result<(), Singular> {
        if let (Some([m, k, c]), true) = (&self.arrow, self.in_arrow) {
            if let Some(arrow) = solver.structured_mut() {
                arrow.combine(0.0, m, 1.0);
                arrow.combine(1.0, k, c_q);
                arrow.combine(1.0, c, -c_v);
                if solver.factor_arrow().is_ok() {
                    return Ok(());
                }
            }
            let out = solver.matrix();
            out.fill(0.0);
            m.for_each_entry(|i, j, v| out[(i, j)] += v);
            k.for_each_entry(|i, j, v| out[(i, j)] += c_q * v);
            c.for_each_entry(|i, j, v| out[(i, j)] -= c_v * v);
            return solver.factor_formed();
        }
        let Some(b) = &self.dense else {
            return Err(Singular {
                coordinate: 0,
                value: f64::NAN,
            });
        };
        let entries = b
            .mass
            .as_slice()
            .iter()
            .zip(b.stiffness.as_slice())
            .zip(b.damping.as_slice());
        for (((m, k), c), o) in entries.zip(solver.matrix().as_mut_slice()) {
            *o = m + c_q * k - c_v * c;
        }
        solver.factor_formed()
    }
}
