//! Dormand-Prince 5(4): an explicit embedded Runge-Kutta pair with PI step-size control and
//! fourth-order dense output, after Hairer, Norsett and Wanner (Solving ODEs I, II.4-II.6).

use super::{min_step, IntegrateError, State, Stats, Stepper};
use crate::dynamics::SecondOrderSystem;
use crate::model::{Allocator, Const, DefaultAllocator, Dim, Vector};

const C2: f64 = 1.0 / 5.0;
const C3: f64 = 3.0 / 10.0;
const C4: f64 = 4.0 / 5.0;
const C5: f64 = 8.0 / 9.0;
const A21: f64 = 1.0 / 5.0;
const A31: f64 = 3.0 / 40.0;
const A32: f64 = 9.0 / 40.0;
const A41: f64 = 44.0 / 45.0;
const A42: f64 = -56.0 / 15.0;
const A43: f64 = 32.0 / 9.0;
const A51: f64 = 19372.0 / 6561.0;
const A52: f64 = -25360.0 / 2187.0;
const A53: f64 = 64448.0 / 6561.0;
const A54: f64 = -212.0 / 729.0;
const A61: f64 = 9017.0 / 3168.0;
const A62: f64 = -355.0 / 33.0;
const A63: f64 = 46732.0 / 5247.0;
const A64: f64 = 49.0 / 176.0;
const A65: f64 = -5103.0 / 18656.0;
const A71: f64 = 35.0 / 384.0;
const A73: f64 = 500.0 / 1113.0;
const A74: f64 = 125.0 / 192.0;
const A75: f64 = -2187.0 / 6784.0;
const A76: f64 = 11.0 / 84.0;
// Fifth-order weights minus fourth-order weights: the local error estimate.
const E1: f64 = 71.0 / 57600.0;
const E3: f64 = -71.0 / 16695.0;
const E4: f64 = 71.0 / 1920.0;
const E5: f64 = -17253.0 / 339200.0;
const E6: f64 = 22.0 / 525.0;
const E7: f64 = -1.0 / 40.0;
// Dense output (Hairer's CONTD5).
const D1: f64 = -12715105075.0 / 11282082432.0;
const D3: f64 = 87487479700.0 / 32700410799.0;
const D4: f64 = -10690763975.0 / 1880347072.0;
const D5: f64 = 701980252875.0 / 199316789632.0;
const D6: f64 = -1453857185.0 / 822651844.0;
const D7: f64 = 69997945.0 / 29380423.0;

/// Step-control constants: safety factor, step ratio bounds and the PI exponents
/// (`beta = 0.04`, Hairer's recommendation for this pair).
const SAFETY: f64 = 0.9;
const FAC_MIN: f64 = 0.2;
const FAC_MAX: f64 = 10.0;
const BETA: f64 = 0.04;
const EXPO1: f64 = 0.2 - BETA * 0.75;

/// A pair of vectors `(q, q')`, or a stage `(q', q'')`.
#[derive(Clone, Debug)]
struct Pair<D: Dim>
where
    DefaultAllocator: Allocator<D>,
{
    q: Vector<D>,
    v: Vector<D>,
}

impl<D: Dim> Pair<D>
where
    DefaultAllocator: Allocator<D>,
{
    fn zeros(dim: D) -> Self {
        let z = Vector::zeros_generic(dim, Const::<1>);
        Pair { q: z.clone(), v: z }
    }
}

/// The seven stages `k1..k7` (`k[0]` is the first), a stage state and the new state.
#[derive(Clone, Debug)]
struct Work<D: Dim>
where
    DefaultAllocator: Allocator<D>,
{
    k: [Pair<D>; 7],
    y: Pair<D>,
    y1: Pair<D>,
}

/// The stage `k` at `(t, y)`: `(y.v, q''(t, y))`.
fn stage<D: Dim, S: SecondOrderSystem<D>>(
    sys: &mut S,
    stats: &mut Stats,
    t: f64,
    y: &Pair<D>,
    k: &mut Pair<D>,
) -> Result<(), IntegrateError>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    stats.evaluations += 1;
    k.q.copy_from(&y.v);
    sys.acceleration(t, &y.q, &y.v, &mut k.v)?;
    Ok(())
}

/// `out = y0 + h sum a_j k_j`, accumulated in the order given.
fn combine<D: Dim>(out: &mut Pair<D>, y0: &State<D>, h: f64, ks: &[(&Pair<D>, f64)])
where
    DefaultAllocator: Allocator<D>,
{
    out.q.copy_from(&y0.q);
    out.v.copy_from(&y0.qd);
    for (k, a) in ks {
        out.q.axpy(a * h, &k.q, 1.0);
        out.v.axpy(a * h, &k.v, 1.0);
    }
}

/// Adaptive Dormand-Prince 5(4) on `(q, q')` with relative and absolute tolerances.
#[derive(Clone, Debug)]
pub struct Dopri5<D: Dim>
where
    DefaultAllocator: Allocator<D>,
{
    rtol: f64,
    atol: f64,
    h: f64,
    h_max: f64,
    state: State<D>,
    prev: State<D>,
    /// Whether `work.k[0]` holds stage 1 of the next step (FSAL: the last stage of the
    /// previous one).
    have_k1: bool,
    /// Dense-output coefficients of the last accepted step.
    cont: [Pair<D>; 5],
    work: Work<D>,
    err_old: f64,
    last_rejected: bool,
    fixed: bool,
    stats: Stats,
}

impl<D: Dim> Dopri5<D>
where
    DefaultAllocator: Allocator<D>,
{
    /// Starts at `state` with tolerances `rtol`, `atol` (positive); the first step is chosen
    /// automatically unless `h0` is given.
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
        if let Some(h) = h0 {
            if !(h.is_finite() && h > 0.0) {
                return Err(IntegrateError::InvalidSetting {
                    name: "step",
                    value: h,
                    rule: "must be positive and finite",
                });
            }
        }
        let dim = state.dimension();
        let zero = Pair::zeros(dim);
        Ok(Dopri5 {
            rtol,
            atol,
            h: h0.unwrap_or(0.0),
            h_max: f64::INFINITY,
            prev: state.clone(),
            state,
            have_k1: false,
            cont: std::array::from_fn(|_| zero.clone()),
            work: Work {
                k: std::array::from_fn(|_| zero.clone()),
                y: zero.clone(),
                y1: zero,
            },
            err_old: 1e-4,
            last_rejected: false,
            fixed: false,
            stats: Stats::default(),
        })
    }

    /// The same method with a fixed step and no error control, to measure its order.
    pub fn fixed(state: State<D>, h: f64) -> Result<Self, IntegrateError> {
        let mut d = Self::new(state, 1.0, 1.0, Some(h))?;
        d.fixed = true;
        Ok(d)
    }

    /// Caps the step size (e.g. to resolve inputs with short features).
    pub fn with_max_step(mut self, h_max: f64) -> Self {
        if h_max > 0.0 {
            self.h_max = h_max;
        }
        self
    }

    /// The step size the next step will try.
    pub fn step_size(&self) -> f64 {
        self.h
    }

    /// Hairer's starting step: balances the first and an estimated second derivative (uses
    /// `work.k[1]` and `work.y` as scratch; `work.k[0]` holds stage 1).
    fn initial_step<S: SecondOrderSystem<D>>(
        &mut self,
        sys: &mut S,
        t_max: f64,
    ) -> Result<f64, IntegrateError>
    where
        DefaultAllocator: Allocator<D, D>,
    {
        let (atol, rtol) = (self.atol, self.rtol);
        let weight = |y0: f64, y1: f64| atol + rtol * y0.abs().max(y1.abs());
        let State { t, q, qd } = &self.state;
        let t = *t;
        let n = q.len();
        let k1 = &self.work.k[0];
        let mut dnf = 0.0;
        let mut dny = 0.0;
        for i in 0..n {
            let (sq, sv) = (weight(q[i], q[i]), weight(qd[i], qd[i]));
            dnf += (k1.q[i] / sq).powi(2) + (k1.v[i] / sv).powi(2);
            dny += (q[i] / sq).powi(2) + (qd[i] / sv).powi(2);
        }
        let n2 = (2 * n) as f64;
        let (dnf, dny) = ((dnf / n2).sqrt(), (dny / n2).sqrt());
        let span = (t_max - t).abs();
        let mut h = if dnf <= 1e-10 || dny <= 1e-10 {
            1e-6
        } else {
            0.01 * dny / dnf
        };
        h = h.min(self.h_max).min(span);
        combine(&mut self.work.y, &self.state, h, &[(&self.work.k[0], 1.0)]);
        let [k1, k2, ..] = &mut self.work.k;
        stage(sys, &mut self.stats, t + h, &self.work.y, k2)?;
        let State { q, qd, .. } = &self.state;
        let mut der2 = 0.0;
        for i in 0..n {
            let (sq, sv) = (weight(q[i], q[i]), weight(qd[i], qd[i]));
            der2 += ((k2.q[i] - k1.q[i]) / sq).powi(2) + ((k2.v[i] - k1.v[i]) / sv).powi(2);
        }
        let der2 = (der2 / n2).sqrt() / h;
        let der12 = der2.max(dnf);
        let h1 = if der12 <= 1e-15 {
            (h * 1e-3).max(1e-6)
        } else {
            (0.01 / der12).powf(0.2)
        };
        Ok((100.0 * h).min(h1).min(self.h_max).min(span))
    }
}

impl<D: Dim> Stepper<D> for Dopri5<D>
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
        if !self.have_k1 {
            let Work { k, y, .. } = &mut self.work;
            y.q.copy_from(&self.state.q);
            y.v.copy_from(&self.state.qd);
            stage(sys, &mut self.stats, t, y, &mut k[0])?;
            self.have_k1 = true;
        }
        if self.h <= 0.0 {
            self.h = self.initial_step(sys, t_max)?;
        }
        let n = self.state.q.len();
        loop {
            let mut h = self.h.min(self.h_max);
            let mut last = false;
            if t + h >= t_max || t_max - (t + h) < min_step(t_max) {
                h = t_max - t;
                last = true;
            }
            if h < min_step(t) {
                return Err(IntegrateError::StepUnderflow {
                    t,
                    h,
                    h_min: min_step(t),
                });
            }
            let y0 = &self.state;
            let Work { k, y, y1 } = &mut self.work;
            let stats = &mut self.stats;
            let [k1, k2, k3, k4, k5, k6, k7] = k;
            combine(y, y0, h, &[(k1, A21)]);
            stage(sys, stats, t + C2 * h, y, k2)?;
            combine(y, y0, h, &[(k1, A31), (k2, A32)]);
            stage(sys, stats, t + C3 * h, y, k3)?;
            combine(y, y0, h, &[(k1, A41), (k2, A42), (k3, A43)]);
            stage(sys, stats, t + C4 * h, y, k4)?;
            combine(y, y0, h, &[(k1, A51), (k2, A52), (k3, A53), (k4, A54)]);
            stage(sys, stats, t + C5 * h, y, k5)?;
            combine(
                y,
                y0,
                h,
                &[(k1, A61), (k2, A62), (k3, A63), (k4, A64), (k5, A65)],
            );
            stage(sys, stats, t + h, y, k6)?;
            combine(
                y1,
                y0,
                h,
                &[(k1, A71), (k3, A73), (k4, A74), (k5, A75), (k6, A76)],
            );
            let t_new = if last { t_max } else { t + h };
            stage(sys, stats, t_new, y1, k7)?;
            let mut err = 0.0;
            for part in 0..2 {
                let sel = |p: &Pair<D>, i: usize| if part == 0 { p.q[i] } else { p.v[i] };
                let (a, b) = if part == 0 {
                    (&y0.q, &y1.q)
                } else {
                    (&y0.qd, &y1.v)
                };
                for i in 0..n {
                    let e = (sel(k1, i) * E1
                        + sel(k3, i) * E3
                        + sel(k4, i) * E4
                        + sel(k5, i) * E5
                        + sel(k6, i) * E6
                        + sel(k7, i) * E7)
                        * h;
                    err += (e / (self.atol + self.rtol * a[i].abs().max(b[i].abs()))).powi(2);
                }
            }
            let err = if self.fixed {
                0.0
            } else {
                (err / (2 * n) as f64).sqrt()
            };
            if !err.is_finite() {
                self.stats.rejected += 1;
                self.stats.rejections.error += 1;
                self.h = h * FAC_MIN;
                self.last_rejected = true;
                continue;
            }
            let fac11 = err.powf(EXPO1);
            if err <= 1.0 {
                // PI controller: the previous error damps the change.
                let fac = fac11 / self.err_old.powf(BETA);
                let fac = (fac / SAFETY).clamp(1.0 / FAC_MAX, 1.0 / FAC_MIN);
                let mut h_new = h / fac;
                if self.last_rejected {
                    h_new = h_new.min(h);
                }
                self.err_old = err.max(1e-4);
                self.last_rejected = false;
                self.stats.accepted += 1;
                // Dense output: y, ydiff, bspl, r4, r5 for q and q'.
                let [r1, r2, r3, r4, r5] = &mut self.cont;
                for part in 0..2 {
                    let sel = |p: &Pair<D>, i: usize| if part == 0 { p.q[i] } else { p.v[i] };
                    let (y0p, y1p) = if part == 0 {
                        (&y0.q, &y1.q)
                    } else {
                        (&y0.qd, &y1.v)
                    };
                    for i in 0..n {
                        let ydiff = y1p[i] - y0p[i];
                        let bspl = sel(k1, i) * h - ydiff;
                        let c4 = ydiff - sel(k7, i) * h - bspl;
                        let c5 = (sel(k1, i) * D1
                            + sel(k3, i) * D3
                            + sel(k4, i) * D4
                            + sel(k5, i) * D5
                            + sel(k6, i) * D6
                            + sel(k7, i) * D7)
                            * h;
                        let vals = [y0p[i], ydiff, bspl, c4, c5];
                        for (r, x) in [&mut *r1, &mut *r2, &mut *r3, &mut *r4, &mut *r5]
                            .into_iter()
                            .zip(vals)
                        {
                            if part == 0 {
                                r.q[i] = x;
                            } else {
                                r.v[i] = x;
                            }
                        }
                    }
                }
                std::mem::swap(&mut self.prev, &mut self.state);
                self.state.t = t_new;
                self.state.q.copy_from(&y1.q);
                self.state.qd.copy_from(&y1.v);
                // FSAL: the last stage is the first of the next step.
                std::mem::swap(k1, k7);
                // Keep the controller's step even when the last one was clipped to t_max.
                if !last && !self.fixed {
                    self.h = h_new;
                }
                return Ok(());
            }
            self.stats.rejected += 1;
            self.stats.rejections.error += 1;
            self.h = h / (1.0 / FAC_MIN).min(fac11 / SAFETY);
            self.last_rejected = true;
        }
    }

    fn interpolate_into(&self, t: f64, out: &mut State<D>) {
        let h = self.state.t - self.prev.t;
        if h <= 0.0 {
            out.copy_from(&self.state);
            return;
        }
        let s = (t - self.prev.t) / h;
        let s1 = 1.0 - s;
        let [r1, r2, r3, r4, r5] = &self.cont;
        out.t = t;
        for i in 0..out.q.len() {
            out.q[i] = r1.q[i] + (r2.q[i] + (r3.q[i] + (r4.q[i] + r5.q[i] * s1) * s) * s1) * s;
            out.qd[i] = r1.v[i] + (r2.v[i] + (r3.v[i] + (r4.v[i] + r5.v[i] * s1) * s) * s1) * s;
        }
    }

    fn previous_time(&self) -> f64 {
        self.prev.t
    }

    fn stats(&self) -> Stats {
        self.stats
    }
}
