//! Dormand-Prince 5(4): an explicit embedded Runge-Kutta pair with PI step-size control and
//! fourth-order dense output, after Hairer, Norsett and Wanner (Solving ODEs I, II.4-II.6).

use nalgebra::SVector;

use super::{min_step, IntegrateError, State, Stats, Stepper};
use crate::dynamics::SecondOrderSystem;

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
type Pair<const N: usize> = (SVector<f64, N>, SVector<f64, N>);

/// Adaptive Dormand-Prince 5(4) on `(q, q')` with relative and absolute tolerances.
#[derive(Clone, Debug)]
pub struct Dopri5<const N: usize> {
    rtol: f64,
    atol: f64,
    h: f64,
    h_max: f64,
    state: State<N>,
    prev: State<N>,
    /// Stage 1 of the next step (FSAL: the last stage of the previous one).
    k1: Option<Pair<N>>,
    /// Dense-output coefficients of the last accepted step.
    cont: [Pair<N>; 5],
    err_old: f64,
    last_rejected: bool,
    fixed: bool,
    stats: Stats,
}

impl<const N: usize> Dopri5<N> {
    /// Starts at `state` with tolerances `rtol`, `atol` (positive); the first step is chosen
    /// automatically unless `h0` is given.
    pub fn new(
        state: State<N>,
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
        let zero = (SVector::zeros(), SVector::zeros());
        Ok(Dopri5 {
            rtol,
            atol,
            h: h0.unwrap_or(0.0),
            h_max: f64::INFINITY,
            state,
            prev: state,
            k1: None,
            cont: [zero; 5],
            err_old: 1e-4,
            last_rejected: false,
            fixed: false,
            stats: Stats::default(),
        })
    }

    /// The same method with a fixed step and no error control, to measure its order.
    pub fn fixed(state: State<N>, h: f64) -> Result<Self, IntegrateError> {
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

    fn eval<S: SecondOrderSystem<N>>(
        &mut self,
        sys: &mut S,
        t: f64,
        y: &Pair<N>,
    ) -> Result<Pair<N>, IntegrateError> {
        self.stats.evaluations += 1;
        let a = sys.acceleration(t, &y.0, &y.1)?;
        Ok((y.1, a))
    }

    fn weight(&self, y0: f64, y1: f64) -> f64 {
        self.atol + self.rtol * y0.abs().max(y1.abs())
    }

    /// Hairer's starting step: balances the first and an estimated second derivative.
    fn initial_step<S: SecondOrderSystem<N>>(
        &mut self,
        sys: &mut S,
        k1: &Pair<N>,
        t_max: f64,
    ) -> Result<f64, IntegrateError> {
        let State { t, q, qd } = self.state;
        let mut dnf = 0.0;
        let mut dny = 0.0;
        for i in 0..N {
            let (sq, sv) = (self.weight(q[i], q[i]), self.weight(qd[i], qd[i]));
            dnf += (k1.0[i] / sq).powi(2) + (k1.1[i] / sv).powi(2);
            dny += (q[i] / sq).powi(2) + (qd[i] / sv).powi(2);
        }
        let n2 = (2 * N) as f64;
        let (dnf, dny) = ((dnf / n2).sqrt(), (dny / n2).sqrt());
        let span = (t_max - t).abs();
        let mut h = if dnf <= 1e-10 || dny <= 1e-10 {
            1e-6
        } else {
            0.01 * dny / dnf
        };
        h = h.min(self.h_max).min(span);
        let y1 = (q + k1.0 * h, qd + k1.1 * h);
        let k2 = self.eval(sys, t + h, &y1)?;
        let mut der2 = 0.0;
        for i in 0..N {
            let (sq, sv) = (self.weight(q[i], q[i]), self.weight(qd[i], qd[i]));
            der2 += ((k2.0[i] - k1.0[i]) / sq).powi(2) + ((k2.1[i] - k1.1[i]) / sv).powi(2);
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

impl<const N: usize> Stepper<N> for Dopri5<N> {
    fn state(&self) -> &State<N> {
        &self.state
    }

    fn step<S: SecondOrderSystem<N>>(
        &mut self,
        sys: &mut S,
        t_max: f64,
    ) -> Result<(), IntegrateError> {
        let State { t, q, qd } = self.state;
        let y = (q, qd);
        let k1 = match self.k1 {
            Some(k) => k,
            None => {
                let k = self.eval(sys, t, &y)?;
                self.k1 = Some(k);
                k
            }
        };
        if self.h <= 0.0 {
            self.h = self.initial_step(sys, &k1, t_max)?;
        }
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
            let comb = |ks: &[(&Pair<N>, f64)]| -> Pair<N> {
                let mut out = y;
                for (k, a) in ks {
                    out.0 += k.0 * (a * h);
                    out.1 += k.1 * (a * h);
                }
                out
            };
            let k2 = self.eval(sys, t + C2 * h, &comb(&[(&k1, A21)]))?;
            let k3 = self.eval(sys, t + C3 * h, &comb(&[(&k1, A31), (&k2, A32)]))?;
            let k4 = self.eval(
                sys,
                t + C4 * h,
                &comb(&[(&k1, A41), (&k2, A42), (&k3, A43)]),
            )?;
            let k5 = self.eval(
                sys,
                t + C5 * h,
                &comb(&[(&k1, A51), (&k2, A52), (&k3, A53), (&k4, A54)]),
            )?;
            let k6 = self.eval(
                sys,
                t + h,
                &comb(&[(&k1, A61), (&k2, A62), (&k3, A63), (&k4, A64), (&k5, A65)]),
            )?;
            let y1 = comb(&[(&k1, A71), (&k3, A73), (&k4, A74), (&k5, A75), (&k6, A76)]);
            let t_new = if last { t_max } else { t + h };
            let k7 = self.eval(sys, t_new, &y1)?;
            let mut err = 0.0;
            for part in 0..2 {
                let sel = |p: &Pair<N>| if part == 0 { p.0 } else { p.1 };
                let e = (sel(&k1) * E1
                    + sel(&k3) * E3
                    + sel(&k4) * E4
                    + sel(&k5) * E5
                    + sel(&k6) * E6
                    + sel(&k7) * E7)
                    * h;
                let (a, b) = (sel(&y), sel(&y1));
                for i in 0..N {
                    err += (e[i] / self.weight(a[i], b[i])).powi(2);
                }
            }
            let err = if self.fixed {
                0.0
            } else {
                (err / (2 * N) as f64).sqrt()
            };
            if !err.is_finite() {
                self.stats.rejected += 1;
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
                let ydiff = (y1.0 - y.0, y1.1 - y.1);
                let bspl = (k1.0 * h - ydiff.0, k1.1 * h - ydiff.1);
                let r4 = (ydiff.0 - k7.0 * h - bspl.0, ydiff.1 - k7.1 * h - bspl.1);
                let dense = |s: fn(&Pair<N>) -> SVector<f64, N>| {
                    (s(&k1) * D1
                        + s(&k3) * D3
                        + s(&k4) * D4
                        + s(&k5) * D5
                        + s(&k6) * D6
                        + s(&k7) * D7)
                        * h
                };
                let r5 = (dense(|p| p.0), dense(|p| p.1));
                self.cont = [y, ydiff, bspl, r4, r5];
                self.prev = self.state;
                self.state = State::new(t_new, y1.0, y1.1);
                self.k1 = Some(k7);
                // Keep the controller's step even when the last one was clipped to t_max.
                if !last && !self.fixed {
                    self.h = h_new;
                }
                return Ok(());
            }
            self.stats.rejected += 1;
            self.h = h / (1.0 / FAC_MIN).min(fac11 / SAFETY);
            self.last_rejected = true;
        }
    }

    fn interpolate(&self, t: f64) -> State<N> {
        let h = self.state.t - self.prev.t;
        if h <= 0.0 {
            return self.state;
        }
        let s = (t - self.prev.t) / h;
        let s1 = 1.0 - s;
        let [r1, r2, r3, r4, r5] = &self.cont;
        let q = r1.0 + (r2.0 + (r3.0 + (r4.0 + r5.0 * s1) * s) * s1) * s;
        let qd = r1.1 + (r2.1 + (r3.1 + (r4.1 + r5.1 * s1) * s) * s1) * s;
        State::new(t, q, qd)
    }

    fn previous_time(&self) -> f64 {
        self.prev.t
    }

    fn stats(&self) -> Stats {
        self.stats
    }
}
