//! Events located inside steps: every `stop_when` and `record_when` condition is a root
//! function (`lhs - rhs`, signed so that it holds where positive) sampled on each accepted
//! step's dense output; a sample where it newly holds brackets the crossing, which the shared
//! root finder ([`crate::integrate::root`]) narrows to a few units in the last place of `t`.
//! A condition that becomes true and false again inside one step is found as long as it holds
//! at one of the samples, so for less than `1 / EVENT_SAMPLES` of a step it can still be missed.

use super::expr::CompiledCondition;
use crate::integrate::root::{locate, time_tolerance};

/// Samples of each condition per step (the step's end included).
pub const EVENT_SAMPLES: usize = 8;

/// One condition watched during a run.
pub(super) struct Watch {
    /// The condition as written (`u > l`).
    pub(super) text: String,
    /// Compiled over the slot array.
    pub(super) condition: CompiledCondition,
    /// Whether it reads more than `t`, the state and the parameters (then every sample
    /// evaluates the model).
    pub(super) derived: bool,
    /// `stop_when` (ends the run) or `record_when` (logged, the run goes on).
    pub(super) stops: bool,
}

/// A watch's root-function value and truth at a time on the dense output.
pub(super) type Probe<'a, E> = dyn FnMut(f64, &Watch) -> Result<(f64, bool), E> + 'a;

/// The crossings of one step `[a, b]` into `found` as `(t, watch)`, in time order. `last`
/// holds each watch's value and truth at `a` and is left at `b`; `eval(t, watch)` evaluates a
/// watch on the dense output. A stopping watch reports its first crossing only. The samples
/// run in time order with every watch at each, so that a caller may evaluate the dense
/// output once per sample for all of them.
pub(super) fn scan<E>(
    watches: &[Watch],
    last: &mut [(f64, bool)],
    (a, b): (f64, f64),
    found: &mut Vec<(f64, usize)>,
    eval: &mut Probe<'_, E>,
) -> Result<(), E> {
    found.clear();
    let mut before = a;
    for k in 1..=EVENT_SAMPLES {
        let t = if k == EVENT_SAMPLES {
            b
        } else {
            a + (b - a) * k as f64 / EVENT_SAMPLES as f64
        };
        for (w, watch) in watches.iter().enumerate() {
            if watch.stops && found.iter().any(|&(_, v)| v == w) {
                continue;
            }
            let (g, holds) = eval(t, watch)?;
            let (g0, held) = last[w];
            if holds && !held {
                let at = locate(|s| eval(s, watch), (before, g0), (t, g), time_tolerance(t))?;
                found.push((at, w));
            }
            last[w] = (g, holds);
        }
        before = t;
    }
    found.sort_by(|x, y| x.0.total_cmp(&y.0));
    Ok(())
}
