//! The work integrals of a run, from the dense output: the work the inputs do and the energy
//! the dissipation takes out, so that `E(t) - E(0) - input + dissipated` is the integrator's
//! energy balance error.

use crate::dynamics::Dynamics;
use crate::integrate::{State, Stepper};
use crate::model::Model;

/// Work integrals of a run: `int Q . q' dt` done by the inputs and `int P dt` taken out by
/// the dissipation.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(super) struct Work {
    /// `int Q . q' dt`.
    pub(super) input: f64,
    /// `int P dt`.
    pub(super) dissipated: f64,
}

impl std::ops::Add for Work {
    type Output = Work;
    fn add(self, o: Work) -> Work {
        Work {
            input: self.input + o.input,
            dissipated: self.dissipated + o.dissipated,
        }
    }
}

/// The input and dissipated powers at a state.
pub(super) fn powers<const N: usize, M: Model<N> + ?Sized, L: crate::dynamics::InputLaw<N>>(
    sys: &mut Dynamics<'_, M, L, N>,
    s: &State<N>,
) -> Work {
    Work {
        input: sys.input_power(s.t, &s.q, &s.qd),
        dissipated: sys.dissipated_power(&s.q, &s.qd),
    }
}

/// Simpson's rule for the input and dissipated work over `[a, b]` from the dense output.
pub(super) fn work_over<
    const N: usize,
    M: Model<N> + ?Sized,
    L: crate::dynamics::InputLaw<N>,
    I: Stepper<N>,
>(
    st: &I,
    sys: &mut Dynamics<'_, M, L, N>,
    a: f64,
    p_a: Work,
    b: f64,
) -> (Work, Work) {
    if b <= a {
        return (Work::default(), p_a);
    }
    let p_m = powers(sys, &st.interpolate(0.5 * (a + b)));
    let p_b = powers(sys, &st.interpolate(b));
    let simpson = |fa: f64, fm: f64, fb: f64| (b - a) / 6.0 * (fa + 4.0 * fm + fb);
    let w = Work {
        input: simpson(p_a.input, p_m.input, p_b.input),
        dissipated: simpson(p_a.dissipated, p_m.dissipated, p_b.dissipated),
    };
    (w, p_b)
}
