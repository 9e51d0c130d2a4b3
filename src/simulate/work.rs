//! The work integrals of a run, from the dense output: the work the inputs and the forces of
//! prescribed motion do and the energy the dissipation takes out, so that
//! `E(t) - E(0) - input + dissipated` is the integrator's energy balance error.

use super::prescribed::System;
use crate::dynamics::{DynamicsError, InputLaw};
use crate::integrate::{State, Stepper};
use crate::model::{Allocator, DefaultAllocator, Dim, Model};

/// Work integrals (or powers) of a run: `int Q . q' dt` done by the inputs and `int P dt`
/// taken out by the dissipation.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub(super) struct Work {
    /// `int Q . q' dt` (or the power `Q . q'`), with the forces of prescribed motion in `Q`.
    pub(super) input: f64,
    /// `int P dt` (or the power `P`).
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

impl std::ops::AddAssign for Work {
    fn add_assign(&mut self, o: Work) {
        *self = *self + o;
    }
}

/// The input and dissipated powers at a state (its prescribed coordinates imposed): the
/// input power counts the forces prescribed motion needs, `Q_p q'_p`.
pub(super) fn powers<D: Dim, M: Model<D> + ?Sized, L: InputLaw<D>>(
    sys: &mut System<'_, M, L, D>,
    s: &State<D>,
) -> Result<Work, DynamicsError>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    let input = sys.inner().input_power(s.t, &s.q, &s.qd)? + sys.force_power(s.t, &s.q, &s.qd)?;
    let dissipated = sys.inner().dissipated_power(s.t, &s.q, &s.qd)?;
    Ok(Work { input, dissipated })
}

/// Simpson's rule for the input and dissipated work over `[a, b]` from the dense output;
/// `p_a` holds the powers at `a`. Returns the work and the powers at `b`.
pub(super) fn work_over<D: Dim, M: Model<D> + ?Sized, L: InputLaw<D>, I: Stepper<D>>(
    st: &I,
    sys: &mut System<'_, M, L, D>,
    scratch: &mut State<D>,
    a: f64,
    p_a: Work,
    b: f64,
) -> Result<(Work, Work), DynamicsError>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    if b <= a {
        return Ok((Work::default(), p_a));
    }
    st.interpolate_into(0.5 * (a + b), scratch);
    sys.impose(scratch);
    let p_m = powers(sys, scratch)?;
    st.interpolate_into(b, scratch);
    sys.impose(scratch);
    let p_b = powers(sys, scratch)?;
    let simpson = |fa: f64, fm: f64, fb: f64| (b - a) / 6.0 * (fa + 4.0 * fm + fb);
    let w = Work {
        input: simpson(p_a.input, p_m.input, p_b.input),
        dissipated: simpson(p_a.dissipated, p_m.dissipated, p_b.dissipated),
    };
    Ok((w, p_b))
}
