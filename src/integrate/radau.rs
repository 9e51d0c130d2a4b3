//! Radau IIA of three stages (order 5, stiffly accurate, L-stable) for `M(q) q'' = F(t, q, q')`,
//! after Hairer and Wanner's RADAU5 (Solving ODEs II, IV.8), written for the second-order form.
//!
//! Applied to `y = (q, q')`, `y' = (q', M^-1 F)`, the stages are `V_i = v0 + h sum_j a_ij X_j`
//! and `Q_i = q0 + c_i h v0 + h^2 sum_j (A^2)_ij X_j`, so the stage accelerations `X_i` are the
//! only unknowns, and the residuals are the equations of motion at the stages,
//! `R_i = M(Q_i) X_i - F(t0 + c_i h, Q_i, V_i)`. The simplified Newton iteration takes the
//! Jacobian at the step's start, `I (x) M + h^2 A^2 (x) K_t - h A (x) C`, with
//! `K_t = (dM/dq) q'' - dr/dq + K` and `C = dr/dq'`; the transformation that diagonalises `A`
//! splits it into one real and one complex `n x n` system,
//!
//! ```text
//! M + (h l)^2 K_t - (h l) C,     l = 1/gamma (real) and 1/(alpha + i beta)
//! ```
//!
//! (`gamma`, `alpha +- i beta` the eigenvalues of `A^-1`): Newton's matrix of HHT-alpha's step
//! with other coefficients, so the real one is factored in the arrow pattern on a mesh. The
//! blocks `M`, `K_t`, `C` are kept across steps while Newton converges quickly; only the
//! factorisations follow the step size.
//!
//! The error estimate is RADAU5's, `(I - h gamma0 J)^-1 (gamma0 h f(y0) + sum e_i Z_i)`, on
//! `q` and `q'`, solved with the real factors (the `q'` block eliminated); the step follows
//! Gustafsson's predictive controller, and the dense output is the collocation polynomial.

use super::newton::{ComplexLu, NewtonSolver, Singular};
use super::{min_step, IntegrateError, State, Stats, Stepper};
use crate::arrow::ArrowShape;
use crate::dynamics::{DynamicsError, SecondOrderSystem};
use crate::model::{Allocator, Const, DefaultAllocator, Dim, Matrix, Vector};

/// Most Newton iterations of one step.
const MAX_ITERATIONS: u32 = 7;
/// Safety factor and bounds of the step ratio (RADAU5's `FACL`, `FACR`).
const SAFETY: f64 = 0.9;
const SHRINK_MAX: f64 = 5.0;
const GROW_MAX: f64 = 8.0;
/// The contraction rate below which the Jacobian blocks are kept for the next step (RADAU5's
/// `THET`, raised from 0.001 because a model's exact Jacobians cost many evaluations).
const KEEP_JACOBIAN: f64 = 0.1;
/// Step ratios in `[1, KEEP_STEP]` keep the step, and with it the factorisations.
const KEEP_STEP: f64 = 1.2;

/// The method's coefficients: nodes, `A`, `A^2`, the transformation `T` that takes `A` to
/// `diag(l1, [[p, s], [-s, p]])`, its inverse, and the error weights.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Tableau {
    pub(crate) c: [f64; 3],
    pub(crate) a: [[f64; 3]; 3],
    pub(crate) a2: [[f64; 3]; 3],
    pub(crate) t: [[f64; 3]; 3],
    pub(crate) ti: [[f64; 3]; 3],
    /// The real eigenvalue of `A` (`1 / gamma`).
    pub(crate) l_real: f64,
    /// The complex eigenvalue of `A` acting on `W2 + i W3`.
    pub(crate) l_complex: (f64, f64),
    /// RADAU5's `DD1..DD3`: `sum d_i Z_i / h` is the embedded formula's part.
    pub(crate) d: [f64; 3],
}

impl Tableau {
    // RADAU5's transformation, digits as published.
    #[allow(clippy::excessive_precision)]
    pub(crate) fn new() -> Tableau {
        let s6 = 6f64.sqrt();
        let a = [
            [
                (88.0 - 7.0 * s6) / 360.0,
                (296.0 - 169.0 * s6) / 1800.0,
                (-2.0 + 3.0 * s6) / 225.0,
            ],
            [
                (296.0 + 169.0 * s6) / 1800.0,
                (88.0 + 7.0 * s6) / 360.0,
                (-2.0 - 3.0 * s6) / 225.0,
            ],
            [(16.0 - s6) / 36.0, (16.0 + s6) / 36.0, 1.0 / 9.0],
        ];
        // RADAU5's transformation (T^-1 A^-1 T = [[gamma, 0, 0], [0, alpha, -beta],
        // [0, beta, alpha]]).
        let t = [
            [
                9.123_239_487_089_294_279_2e-2,
                -0.141_255_295_020_954_208_43,
                -3.002_919_410_514_742_449_2e-2,
            ],
            [
                0.241_717_932_707_107_018_96,
                0.204_129_352_293_799_931_99,
                0.382_942_112_757_261_937_79,
            ],
            [0.966_048_182_615_092_936_19, 1.0, 0.0],
        ];
        let ti = [
            [
                4.325_579_890_063_155_351,
                0.339_199_251_815_809_869_54,
                0.541_770_539_935_874_871_19,
            ],
            [
                -4.178_718_591_551_904_727_3,
                -0.327_682_820_761_062_387_08,
                0.476_623_554_500_550_451_96,
            ],
            [
                -0.502_872_634_945_786_875_95,
                2.571_926_949_855_605_429_2,
                -0.596_039_204_828_224_924_97,
            ],
        ];
        let mul = |x: &[[f64; 3]; 3], y: &[[f64; 3]; 3]| {
            let mut z = [[0.0; 3]; 3];
            for (i, row) in z.iter_mut().enumerate() {
                for (j, v) in row.iter_mut().enumerate() {
                    *v = (0..3).map(|k| x[i][k] * y[k][j]).sum();
                }
            }
            z
        };
        let b = mul(&mul(&ti, &a), &t);
        Tableau {
            c: [(4.0 - s6) / 10.0, (4.0 + s6) / 10.0, 1.0],
            a2: mul(&a, &a),
            a,
            t,
            ti,
            l_real: b[0][0],
            l_complex: (b[1][1], b[2][1]),
            d: [
                -(13.0 + 7.0 * s6) / 3.0,
                (-13.0 + 7.0 * s6) / 3.0,
                -1.0 / 3.0,
            ],
        }
    }

    /// `T^-1 A T`, which the transformation makes block diagonal (for tests).
    #[cfg(test)]
    pub(crate) fn transformed(&self) -> [[f64; 3]; 3] {
        let mut z = [[0.0; 3]; 3];
        for (i, row) in z.iter_mut().enumerate() {
            for (j, v) in row.iter_mut().enumerate() {
                for k in 0..3 {
                    for l in 0..3 {
                        *v += self.ti[i][k] * self.a[k][l] * self.t[l][j];
                    }
                }
            }
        }
        z
    }
}

/// Three vectors, one per stage.
type Stages<D> = [Vector<D>; 3];

/// Buffers of one step, sized once.
#[derive(Clone, Debug)]
struct Work<D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// Stage accelerations (the unknowns), coordinates, velocities, residuals.
    x: Stages<D>,
    q: Stages<D>,
    v: Stages<D>,
    r: Stages<D>,
    /// Transformed right-hand sides and increments.
    w: Stages<D>,
    /// Mass matrix and force at a stage.
    m: Matrix<D>,
    f: Vector<D>,
    /// The error estimate's vectors.
    gq: Vector<D>,
    gv: Vector<D>,
    eq: Vector<D>,
    ev: Vector<D>,
    tmp: Vector<D>,
    /// Finite differences of the Jacobian blocks.
    shifted: Vector<D>,
    m2: Matrix<D>,
    f2: Vector<D>,
}

/// The Jacobian blocks at the start of a step.
#[derive(Clone, Debug)]
struct Blocks<D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    mass: Matrix<D>,
    stiffness: Matrix<D>,
    damping: Matrix<D>,
}

/// Three-stage Radau IIA with simplified Newton iterations, error control and dense output.
#[derive(Clone, Debug)]
pub struct Radau<D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    tab: Tableau,
    state: State<D>,
    prev: State<D>,
    /// The acceleration at the current state.
    acc: Vector<D>,
    started: bool,
    h: f64,
    h_max: f64,
    /// RADAU5's transformed tolerances (`0.1 rtol^(2/3)`), and Newton's tolerance in their
    /// norm.
    rtol: f64,
    atol: f64,
    newton_tol: f64,
    blocks: Blocks<D>,
    /// Whether the blocks were formed at the current state.
    fresh: bool,
    /// Whether any blocks are held.
    have_blocks: bool,
    real: NewtonSolver<D>,
    complex: ComplexLu<D>,
    /// The step the factors are for (`None`: none valid).
    factored: Option<f64>,
    singular: Option<Singular>,
    /// Newton's contraction-rate factor `theta / (1 - theta)`, carried between steps.
    eta: f64,
    theta: f64,
    /// The last accepted step and its error, for Gustafsson's controller.
    h_accepted: f64,
    err_accepted: f64,
    first: bool,
    rejected: bool,
    /// The collocation polynomials of the last accepted step, in Newton form over the nodes
    /// `0, c1, c2, 1` of `s = (t - t0) / h`.
    poly_q: [Vector<D>; 4],
    poly_v: [Vector<D>; 4],
    /// Whether the polynomials hold a step (the predictor extrapolates them).
    has_poly: bool,
    /// Fixed step, no error control ([`Radau::fixed`]).
    fixed: Option<f64>,
    work: Work<D>,
    stats: Stats,
}

impl<D: Dim> Radau<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// Starts at `state` with tolerances `rtol`, `atol` on `q` and `q'`, and the first step `h0`
    /// (`None`: a thousandth of the tolerance-scaled guess `rtol^(1/4)`).
    pub fn new(
        state: State<D>,
        rtol: f64,
        atol: f64,
        h0: Option<f64>,
    ) -> Result<Self, IntegrateError> {
        for (name, value) in [("rtol", rtol), ("atol", atol)] {
            if !(value.is_finite() && value > 0.0) {
                return Err(IntegrateError::InvalidSetting {
                    name,
                    value,
                    rule: "must be positive and finite",
                });
            }
        }
        let h = h0.unwrap_or(1e-6);
        if !(h.is_finite() && h > 0.0) {
            return Err(IntegrateError::InvalidSetting {
                name: "step",
                value: h,
                rule: "must be positive and finite",
            });
        }
        // RADAU5 measures its (third-order) estimate against 0.1 rtol^(2/3), which makes the
        // global error come out near `rtol`.
        let rtol_t = 0.1 * rtol.powf(2.0 / 3.0);
        let atol_t = atol * rtol_t / rtol;
        let newton_tol = (10.0 * f64::EPSILON / rtol_t).max(0.03f64.min(rtol_t.sqrt()));
        let dim = state.dimension();
        let zero = Vector::zeros_generic(dim, Const::<1>);
        let stages = || std::array::from_fn(|_| zero.clone());
        let square = || Matrix::zeros_generic(dim, dim);
        Ok(Radau {
            tab: Tableau::new(),
            prev: state.clone(),
            state,
            acc: zero.clone(),
            started: false,
            h,
            h_max: f64::INFINITY,
            rtol: rtol_t,
            atol: atol_t,
            newton_tol,
            blocks: Blocks {
                mass: square(),
                stiffness: square(),
                damping: square(),
            },
            fresh: false,
            have_blocks: false,
            real: NewtonSolver::new(dim, None),
            complex: ComplexLu::new(dim),
            factored: None,
            singular: None,
            eta: 1.0,
            theta: 1.0,
            h_accepted: h,
            err_accepted: 1e-2,
            first: true,
            rejected: false,
            poly_q: std::array::from_fn(|_| zero.clone()),
            poly_v: std::array::from_fn(|_| zero.clone()),
            has_poly: false,
            fixed: None,
            work: Work {
                x: stages(),
                q: stages(),
                v: stages(),
                r: stages(),
                w: stages(),
                m: square(),
                f: zero.clone(),
                gq: zero.clone(),
                gv: zero.clone(),
                eq: zero.clone(),
                ev: zero.clone(),
                tmp: zero.clone(),
                shifted: zero.clone(),
                m2: square(),
                f2: zero,
            },
            stats: Stats::default(),
        })
    }

    /// A fixed step `h` without error control (to measure the order), Newton converged to
    /// near round-off.
    pub fn fixed(state: State<D>, h: f64) -> Result<Self, IntegrateError> {
        let mut radau = Radau::new(state, 1e-14, 1e-14, Some(h))?;
        radau.rtol = 1e-12;
        radau.atol = 1e-12;
        radau.newton_tol = 1e-2;
        radau.fixed = Some(h);
        Ok(radau)
    }

    /// Caps the step at `h_max` (ignored unless positive).
    pub fn with_max_step(mut self, h_max: f64) -> Self {
        if h_max > 0.0 {
            self.h_max = h_max;
            self.h = self.h.min(h_max);
        }
        self
    }

    /// Factors the real Newton matrix in the arrow pattern `shape` of the model's mass matrix
    /// when it holds (see [`crate::arrow::ArrowLu`]); `None` keeps the dense factorisation.
    pub fn with_structure(mut self, shape: Option<ArrowShape>) -> Self {
        self.real = NewtonSolver::new(self.state.dimension(), shape.as_ref());
        self.factored = None;
        self
    }

    /// The step size the next step will try.
    pub fn step_size(&self) -> f64 {
        self.h
    }

    /// The Jacobian blocks `M`, `K_t`, `C` at the current state: exact where the system has
    /// derivatives (two Newton matrices, `M + K_t` and `M - C`, less `M`), else by forward
    /// differences of `M(q) q'' - F` in `q` and of `F` in `q'`.
    fn form_blocks<S: SecondOrderSystem<D>>(&mut self, sys: &mut S) -> Result<(), DynamicsError> {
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
    fn factor(&mut self, h: f64) -> bool {
        let b = &self.blocks;
        let cr = h * self.tab.l_real;
        let (lr, li) = self.tab.l_complex;
        let (mr, mi) = (h * lr, h * li);
        // mu^2 and the complex matrix M + mu^2 K_t - mu C.
        let (m2r, m2i) = (mr * mr - mi * mi, 2.0 * mr * mi);
        let entries = b
            .mass
            .as_slice()
            .iter()
            .zip(b.stiffness.as_slice())
            .zip(b.damping.as_slice());
        let real = self.real.matrix().as_mut_slice();
        let (cre, cim) = (
            self.complex.re.as_mut_slice(),
            self.complex.im.as_mut_slice(),
        );
        for ((((m, k), c), o), (zr, zi)) in entries
            .zip(real.iter_mut())
            .zip(cre.iter_mut().zip(cim.iter_mut()))
        {
            *o = m + cr * cr * k - cr * c;
            *zr = m + m2r * k - mr * c;
            *zi = m2i * k - mi * c;
        }
        self.stats.factorizations += 2;
        let result = self.real.factor().and_then(|()| self.complex.factor());
        self.singular = result.err();
        self.factored = result.is_ok().then_some(h);
        result.is_ok()
    }

    /// The stage coordinates and velocities of the stage accelerations in `work.x`.
    fn stages(&mut self, h: f64) {
        let (tab, w) = (&self.tab, &mut self.work);
        let State { q, qd, .. } = &self.state;
        for i in 0..3 {
            let (ci, a, a2) = (tab.c[i], tab.a[i], tab.a2[i]);
            let (qi, vi) = (&mut w.q[i], &mut w.v[i]);
            for k in 0..q.len() {
                let (x0, x1, x2) = (w.x[0][k], w.x[1][k], w.x[2][k]);
                vi[k] = qd[k] + h * (a[0] * x0 + a[1] * x1 + a[2] * x2);
                qi[k] = q[k] + ci * h * qd[k] + h * h * (a2[0] * x0 + a2[1] * x1 + a2[2] * x2);
            }
        }
    }

    /// The predictor: the stage accelerations from the last step's collocation polynomial,
    /// extrapolated (the start's acceleration before any step).
    #[allow(clippy::needless_range_loop)] // one index across the polynomial's four vectors
    fn predict(&mut self, h: f64) {
        let w = &mut self.work;
        if !self.has_poly || self.first {
            for x in &mut w.x {
                x.copy_from(&self.acc);
            }
            return;
        }
        let h_old = self.state.t - self.prev.t;
        let c = self.tab.c;
        for i in 0..3 {
            let s = 1.0 + c[i] * h / h_old;
            let d = &self.poly_v;
            for k in 0..w.x[i].len() {
                let u2 = d[2][k] + (s - c[1]) * d[3][k];
                let u1 = d[1][k] + (s - c[0]) * u2;
                let du1 = u2 + (s - c[0]) * d[3][k];
                w.x[i][k] = (u1 + s * du1) / h_old;
            }
        }
    }

    /// The weighted root mean square of `(dq, dv)` against the tolerances at the start.
    fn norm(&self, dq: &Vector<D>, dv: &Vector<D>) -> f64 {
        let State { q, qd, .. } = &self.state;
        let mut sum = 0.0;
        for k in 0..q.len() {
            let sq = self.atol + self.rtol * q[k].abs();
            let sv = self.atol + self.rtol * qd[k].abs();
            sum += (dq[k] / sq).powi(2) + (dv[k] / sv).powi(2);
        }
        (sum / (2 * q.len()).max(1) as f64).sqrt()
    }

    /// Simplified Newton iterations for step `h` from the predictor. `Ok(Ok(n))`: converged in
    /// `n` iterations; `Ok(Err(ratio))`: not converging, retry with the step times `ratio`.
    fn solve<S: SecondOrderSystem<D>>(
        &mut self,
        sys: &mut S,
        h: f64,
    ) -> Result<Result<u32, f64>, DynamicsError> {
        self.predict(h);
        let t0 = self.state.t;
        self.eta = self.eta.max(f64::EPSILON).powf(0.8);
        let (mut previous, mut rate_old) = (1.0, 1.0);
        for iteration in 0..MAX_ITERATIONS {
            self.stats.newton_iterations += 1;
            self.stages(h);
            let w = &mut self.work;
            for i in 0..3 {
                let t = t0 + self.tab.c[i] * h;
                sys.mass_and_force(t, &w.q[i], &w.v[i], &mut w.m, &mut w.f)?;
                w.r[i].gemv(1.0, &w.m, &w.x[i], 0.0);
                w.r[i] -= &w.f;
            }
            self.stats.evaluations += 3;
            // Transformed: W = -(T^-1 (x) I) R, then the block solves, then dX = (T (x) I) W.
            let ti = self.tab.ti;
            for k in 0..w.r[0].len() {
                let (r0, r1, r2) = (w.r[0][k], w.r[1][k], w.r[2][k]);
                for (j, row) in ti.iter().enumerate() {
                    w.w[j][k] = -(row[0] * r0 + row[1] * r1 + row[2] * r2);
                }
            }
            self.real.solve_in_place(&mut w.w[0]);
            let [_, w1, w2] = &mut w.w;
            self.complex.solve_in_place(w1, w2);
            let t = self.tab.t;
            // The increments of the accelerations into `r`, and of the last stage's state.
            for k in 0..w.r[0].len() {
                let (y0, y1, y2) = (w.w[0][k], w.w[1][k], w.w[2][k]);
                for (i, row) in t.iter().enumerate() {
                    w.r[i][k] = row[0] * y0 + row[1] * y1 + row[2] * y2;
                }
            }
            for k in 0..w.r[0].len() {
                let (d0, d1, d2) = (w.r[0][k], w.r[1][k], w.r[2][k]);
                let (a, a2) = (self.tab.a[2], self.tab.a2[2]);
                w.eq[k] = h * h * (a2[0] * d0 + a2[1] * d1 + a2[2] * d2);
                w.ev[k] = h * (a[0] * d0 + a[1] * d1 + a[2] * d2);
            }
            let size = self.norm(&self.work.eq, &self.work.ev);
            if !size.is_finite() {
                return Ok(Err(0.5));
            }
            if iteration >= 1 {
                let rate = size / previous;
                self.theta = if iteration == 1 {
                    rate
                } else {
                    (rate * rate_old).sqrt()
                };
                rate_old = rate;
                if self.theta < 0.99 {
                    self.eta = self.theta / (1.0 - self.theta);
                    let left = (MAX_ITERATIONS - 1 - iteration) as i32;
                    let expected = self.eta * size * self.theta.powi(left) / self.newton_tol;
                    if expected >= 1.0 {
                        let q = expected.clamp(1e-4, 20.0);
                        return Ok(Err(0.8 * q.powf(-1.0 / (4.0 + left as f64))));
                    }
                } else {
                    return Ok(Err(0.5));
                }
            }
            previous = size.max(f64::EPSILON);
            let w = &mut self.work;
            for i in 0..3 {
                w.x[i] += &w.r[i];
            }
            if self.eta * size <= self.newton_tol {
                // The stages of the converged accelerations (the last increment included).
                self.stages(h);
                return Ok(Ok(iteration + 1));
            }
        }
        Ok(Err(0.5))
    }

    /// RADAU5's error estimate of the converged step `h` (stages in `work`), in the norm of
    /// the tolerances; `refine` evaluates `f` once more at the estimate, as RADAU5 does on the
    /// first step and after a rejection, to tame the estimate on stiff components.
    fn error<S: SecondOrderSystem<D>>(
        &mut self,
        sys: &mut S,
        h: f64,
        refine: bool,
    ) -> Result<f64, DynamicsError> {
        // g = f(y0) + sum d_i Z_i / h, split into its q and q' parts.
        self.embedded(h, false);
        self.filter();
        let mut err = self.norm(&self.work.eq, &self.work.ev);
        if refine && err >= 1.0 {
            let (State { t, q, qd }, w) = (&self.state, &mut self.work);
            w.shifted.copy_from(q);
            w.shifted += &w.eq;
            w.f2.copy_from(qd);
            w.f2 += &w.ev;
            sys.acceleration(*t, &w.shifted, &w.f2, &mut w.tmp)?;
            self.stats.evaluations += 1;
            self.embedded(h, true);
            self.filter();
            err = self.norm(&self.work.eq, &self.work.ev);
        }
        Ok(err)
    }

    /// `g = f(y) + sum d_i Z_i / h` into `work.gq`, `work.gv`, with `f(y)` at the start, or
    /// (`shifted`) the velocity in `work.f2` and the acceleration in `work.tmp`.
    fn embedded(&mut self, h: f64, shifted: bool) {
        let d = self.tab.d;
        let (State { q, qd, .. }, w) = (&self.state, &mut self.work);
        for k in 0..q.len() {
            let zq = [w.q[0][k] - q[k], w.q[1][k] - q[k], w.q[2][k] - q[k]];
            let zv = [w.v[0][k] - qd[k], w.v[1][k] - qd[k], w.v[2][k] - qd[k]];
            let (fq, fv) = if shifted {
                (w.f2[k], w.tmp[k])
            } else {
                (qd[k], self.acc[k])
            };
            w.gq[k] = fq + (d[0] * zq[0] + d[1] * zq[1] + d[2] * zq[2]) / h;
            w.gv[k] = fv + (d[0] * zv[0] + d[1] * zv[1] + d[2] * zv[2]) / h;
        }
    }

    /// `(eq, ev) = (fac I - J)^-1 (gq, gv)` with `fac = gamma / h` and `J` the first-order
    /// Jacobian `[[0, I], [M^-1 (-K_t), M^-1 C]]`: `E1 eq = M (gv / fac + gq) / fac -
    /// C gq / fac^2` with the real Newton matrix `E1 = M + K_t / fac^2 - C / fac`, then
    /// `ev = fac eq - gq`.
    fn filter(&mut self) {
        let (w, b) = (&mut self.work, &self.blocks);
        let fac = 1.0 / (self.factored.unwrap_or(0.0) * self.tab.l_real);
        w.tmp.copy_from(&w.gv);
        w.tmp /= fac;
        w.tmp += &w.gq;
        w.eq.gemv(1.0 / fac, &b.mass, &w.tmp, 0.0);
        w.eq.gemv(-1.0 / (fac * fac), &b.damping, &w.gq, 1.0);
        self.real.solve_in_place(&mut w.eq);
        for k in 0..w.eq.len() {
            w.ev[k] = fac * w.eq[k] - w.gq[k];
        }
    }

    /// The collocation polynomials of the accepted step (stages in `work`) in Newton form.
    fn store_polynomials(&mut self) {
        let c = [0.0, self.tab.c[0], self.tab.c[1], 1.0];
        let w = &self.work;
        for (poly, start, stage) in [
            (&mut self.poly_q, &self.state.q, &w.q),
            (&mut self.poly_v, &self.state.qd, &w.v),
        ] {
            for k in 0..start.len() {
                let mut y = [start[k], stage[0][k], stage[1][k], stage[2][k]];
                // Divided differences in place.
                for level in 1..4 {
                    for i in (level..4).rev() {
                        y[i] = (y[i] - y[i - 1]) / (c[i] - c[i - level]);
                    }
                }
                for (p, v) in poly.iter_mut().zip(y) {
                    p[k] = v;
                }
            }
        }
        self.has_poly = true;
    }
}

impl<D: Dim> Stepper<D> for Radau<D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    fn state(&self) -> &State<D> {
        &self.state
    }

    fn step<S: SecondOrderSystem<D>>(
        &mut self,
        sys: &mut S,
        t_max: f64,
    ) -> Result<(), IntegrateError> {
        let t = self.state.t;
        if !self.started {
            let State { q, qd, .. } = &self.state;
            sys.acceleration(t, q, qd, &mut self.acc)?;
            self.stats.evaluations += 1;
            self.started = true;
        }
        loop {
            let mut h = self.h.min(self.h_max);
            // A remainder below a millionth of a step joins this step instead of trailing it.
            if t + h > t_max || t_max - (t + h) < min_step(t_max).max(1e-6 * h) {
                h = t_max - t;
            }
            if h < min_step(t) {
                if let Some(Singular { coordinate, value }) = self.singular {
                    return Err(IntegrateError::SingularNewtonMatrix {
                        t,
                        coordinate,
                        value,
                    });
                }
                return Err(IntegrateError::StepUnderflow {
                    t,
                    h,
                    h_min: min_step(t),
                });
            }
            if !self.have_blocks {
                self.form_blocks(sys)?;
            }
            if self.factored != Some(h) && !self.factor(h) {
                self.stats.rejected += 1;
                self.rejected = true;
                self.h = 0.5 * h;
                if !self.fresh {
                    self.form_blocks(sys)?;
                }
                continue;
            }
            let iterations = match self.solve(sys, h)? {
                Ok(n) => n,
                Err(ratio) => {
                    self.stats.rejected += 1;
                    self.rejected = true;
                    self.h = h * ratio;
                    if ratio <= 0.5 && !self.fresh {
                        self.form_blocks(sys)?;
                    }
                    continue;
                }
            };
            let err = match self.fixed {
                Some(_) => 0.0,
                None => self.error(sys, h, self.first || self.rejected)?,
            };
            let fac = SAFETY.min(
                SAFETY * (1.0 + 2.0 * MAX_ITERATIONS as f64)
                    / (iterations as f64 + 2.0 * MAX_ITERATIONS as f64),
            );
            let mut quot = (err.powf(0.25) / fac).clamp(1.0 / GROW_MAX, SHRINK_MAX);
            if !err.is_finite() || err >= 1.0 {
                self.stats.rejected += 1;
                self.h = if self.first || !err.is_finite() {
                    0.1 * h
                } else {
                    h / quot
                };
                self.rejected = true;
                if !self.fresh {
                    self.form_blocks(sys)?;
                }
                continue;
            }
            // Accepted.
            if !self.first {
                let gus =
                    (self.h_accepted / h) * (err * err / self.err_accepted).powf(0.25) / SAFETY;
                quot = quot.max(gus.clamp(1.0 / GROW_MAX, SHRINK_MAX));
            }
            self.h_accepted = h;
            self.err_accepted = err.max(1e-2);
            let mut h_new = (h / quot).min(self.h_max);
            if self.rejected {
                h_new = h_new.min(h);
            }
            self.first = false;
            self.rejected = false;
            let t1 = if h == t_max - t { t_max } else { t + h };
            self.store_polynomials();
            std::mem::swap(&mut self.prev, &mut self.state);
            self.state.t = t1;
            self.state.q.copy_from(&self.work.q[2]);
            self.state.qd.copy_from(&self.work.v[2]);
            // Stiffly accurate: the last stage is the end of the step, and its acceleration
            // the equation of motion's there.
            self.acc.copy_from(&self.work.x[2]);
            self.stats.accepted += 1;
            self.singular = None;
            self.fresh = false;
            if self.theta > KEEP_JACOBIAN {
                self.have_blocks = false;
            }
            let ratio = h_new / h;
            self.h = if let Some(fixed) = self.fixed {
                fixed
            } else if self.theta <= KEEP_JACOBIAN && (1.0..=KEEP_STEP).contains(&ratio) {
                h
            } else {
                h_new
            };
            return Ok(());
        }
    }

    fn interpolate_into(&self, t: f64, out: &mut State<D>) {
        let h = self.state.t - self.prev.t;
        if h <= 0.0 || !self.has_poly {
            out.copy_from(&self.state);
            return;
        }
        let s = (t - self.prev.t) / h;
        let c = self.tab.c;
        out.t = t;
        for (poly, dst) in [(&self.poly_q, &mut out.q), (&self.poly_v, &mut out.qd)] {
            for k in 0..dst.len() {
                let u2 = poly[2][k] + (s - c[1]) * poly[3][k];
                let u1 = poly[1][k] + (s - c[0]) * u2;
                dst[k] = poly[0][k] + s * u1;
            }
        }
    }

    fn previous_time(&self) -> f64 {
        self.prev.t
    }

    fn stats(&self) -> Stats {
        self.stats
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_transformation_splits_a_into_a_real_and_a_complex_eigenvalue() {
        let tab = Tableau::new();
        let b = tab.transformed();
        let off = [
            b[0][1],
            b[0][2],
            b[1][0],
            b[2][0],
            b[1][1] - b[2][2],
            b[1][2] + b[2][1],
        ];
        assert!(off.iter().all(|x| x.abs() < 1e-14), "T^-1 A T = {b:?}");
        // The eigenvalues of A^-1: gamma = 3.6378..., alpha +- i beta = 2.6811 +- 3.0504 i.
        let gamma = 1.0 / tab.l_real;
        let (lr, li) = tab.l_complex;
        let d = lr * lr + li * li;
        assert!(
            (gamma - 3.637_834_252_744_496).abs() < 1e-13,
            "gamma {gamma}"
        );
        assert!(
            (lr / d - 2.681_082_873_627_752).abs() < 1e-13,
            "alpha {}",
            lr / d
        );
        assert!(
            ((li / d).abs() - 3.050_430_199_247_411).abs() < 1e-13,
            "beta {}",
            li / d
        );
        // Row sums of A are the nodes; A^2's are c^2 / 2 (the stages' q' and q).
        for i in 0..3 {
            let s: f64 = tab.a[i].iter().sum();
            let s2: f64 = tab.a2[i].iter().sum();
            assert!((s - tab.c[i]).abs() < 1e-15);
            assert!((s2 - tab.c[i] * tab.c[i] / 2.0).abs() < 1e-15);
        }
    }
}
