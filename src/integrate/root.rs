//! The root finder events share: the Illinois variant of regula falsi on a bracket where a
//! condition is false at one end and true at the other, safeguarded by bisection so that a
//! condition whose function jumps (a `sign`, a mesh node) still converges.

/// Narrows `[lo, hi]`, where the condition does not hold at `lo` (value `g_lo`) and holds at
/// `hi` (value `g_hi`), until it is at most `tol` wide, and returns the end where it holds:
/// the first time the condition is known to hold. `f(t)` returns the value of the root
/// function at `t` and whether the condition holds there.
pub fn locate<E>(
    mut f: impl FnMut(f64) -> Result<(f64, bool), E>,
    (lo, g_lo): (f64, f64),
    (hi, g_hi): (f64, f64),
    tol: f64,
) -> Result<f64, E> {
    let (mut a, mut fa, mut b, mut fb) = (lo, g_lo, hi, g_hi);
    // Which end moved last (-1: a, 1: b), the bracket width before the last update and
    // whether that update was a secant step.
    let mut side = 0;
    let mut previous = (f64::INFINITY, false);
    for _ in 0..200 {
        let width = b - a;
        if width <= tol {
            break;
        }
        let secant = b - fb * (b - a) / (fb - fa);
        // Bisect when the secant point is unusable or a secant step did not halve the bracket;
        // a secant point at an end is nudged inside by half the tolerance, which usually
        // brackets the root at once.
        let stalled = previous.1 && width > 0.5 * previous.0;
        let use_secant = secant.is_finite() && !stalled;
        let t = if use_secant {
            secant.clamp(a + 0.5 * tol, b - 0.5 * tol)
        } else {
            0.5 * (a + b)
        };
        previous = (width, use_secant);
        let (g, holds) = f(t)?;
        if holds {
            b = t;
            fb = g;
            if side == 1 {
                fa *= 0.5;
            }
            side = 1;
        } else {
            a = t;
            fa = g;
            if side == -1 {
                fb *= 0.5;
            }
            side = -1;
        }
    }
    Ok(b)
}

/// The tolerance events are located to at time `t`: a few units in the last place.
pub fn time_tolerance(t: f64) -> f64 {
    8.0 * f64::EPSILON * t.abs().max(1.0)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn find(g: impl Fn(f64) -> f64, lo: f64, hi: f64) -> (f64, u32) {
        let mut calls = 0;
        let t = locate::<()>(
            |t| {
                calls += 1;
                Ok((g(t), g(t) > 0.0))
            },
            (lo, g(lo)),
            (hi, g(hi)),
            time_tolerance(hi),
        )
        .unwrap();
        (t, calls)
    }

    #[test]
    fn smooth_roots_converge_fast_and_to_the_true_side() {
        let (t, calls) = find(|t| t * t - 2.0, 0.0, 3.0);
        assert!((t - 2f64.sqrt()).abs() < 1e-14 && t * t - 2.0 > 0.0, "{t}");
        // Bisection alone would take about 54.
        assert!(calls <= 25, "{calls} calls");
        let (t, _) = find(|t| (t - 0.3).sin().powi(3), 0.0, 1.0);
        assert!((t - 0.3).abs() < 1e-6, "{t}");
    }

    #[test]
    fn jumps_converge_by_bisection() {
        let (t, calls) = find(|t| if t > 0.7 { 1.0 } else { -1e9 }, 0.0, 1.0);
        assert!((t - 0.7).abs() < 1e-14, "{t}");
        assert!(calls < 120, "{calls} calls");
    }
}
