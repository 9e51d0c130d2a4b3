//! Frequency response `G(jw) = C (jw I - A)^-1 B + D` of one input/output pair of a linear
//! model, its transmission zeros, and the Bode plot.
//!
//! The phase is unwrapped with the help of the poles and zeros: the sum of the angles
//! `arg(jw - z) - arg(jw - p)` is continuous in `w` on its own once a root on the imaginary axis
//! is read as lying just to its left (the limit of light damping: the phase falls by 180
//! degrees across a pole on the axis and rises by 180 across a zero), so each computed phase
//! is moved by the multiple of 360 degrees that brings it nearest to that sum. Without this,
//! an undamped model, whose `G(jw)` is real, would jump by +-180 at random.

use std::path::Path;

use nalgebra::{Complex, DMatrix, DVector};
use plotters::prelude::*;

use super::{sort_complex, StateSpace};

/// Why a frequency response could not be computed.
#[derive(Debug, thiserror::Error)]
pub enum FrequencyError {
    /// The frequency range is empty, negative or not finite.
    #[error(
        "the frequency range must satisfy 0 < from < to (finite), got from = {from}, to = {to}"
    )]
    Range {
        /// Lower end, rad/s.
        from: f64,
        /// Upper end, rad/s.
        to: f64,
    },
    /// Fewer than two grid points.
    #[error("--points must be at least 2, got {points}")]
    Points {
        /// The number asked for.
        points: usize,
    },
    /// `jw` is an eigenvalue of A: the response is infinite there.
    #[error("omega = {omega} rad/s is a pole of the model (jw I - A is singular); choose a grid that avoids it")]
    AtPole {
        /// The frequency.
        omega: f64,
    },
    /// The chosen input does not reach the chosen output at all.
    #[error("the transfer function from `{input}` to `{output}` is identically zero")]
    ZeroTransfer {
        /// The input.
        input: String,
        /// The output.
        output: String,
    },
    /// Writing the plot failed.
    #[error("cannot draw `{path}`: {message}")]
    Plot {
        /// The file.
        path: String,
        /// What went wrong.
        message: String,
    },
}

/// Magnitude and phase of one channel over a frequency grid, with its poles and zeros.
#[derive(Clone, Debug, PartialEq)]
pub struct Bode {
    /// The input's name.
    pub input: String,
    /// The output's name.
    pub output: String,
    /// Angular frequencies, rad/s, increasing.
    pub omega: Vec<f64>,
    /// `G(jw)` at each frequency.
    pub response: Vec<Complex<f64>>,
    /// `20 log10 |G(jw)|`.
    pub magnitude_db: Vec<f64>,
    /// `arg G(jw)` in degrees, unwrapped.
    pub phase_deg: Vec<f64>,
    /// Transmission zeros of the channel.
    pub zeros: Vec<Complex<f64>>,
    /// Poles (eigenvalues of A).
    pub poles: Vec<Complex<f64>>,
}

/// `points` frequencies spaced evenly in `log w` from `from` to `to`, both included.
pub fn log_grid(from: f64, to: f64, points: usize) -> Result<Vec<f64>, FrequencyError> {
    if !(from.is_finite() && to.is_finite() && from > 0.0 && to > from) {
        return Err(FrequencyError::Range { from, to });
    }
    if points < 2 {
        return Err(FrequencyError::Points { points });
    }
    let (a, b) = (from.ln(), to.ln());
    Ok((0..points)
        .map(|k| match k {
            0 => from,
            k if k + 1 == points => to,
            k => (a + (b - a) * k as f64 / (points - 1) as f64).exp(),
        })
        .collect())
}

fn channel(ss: &StateSpace, input: usize, output: usize) -> (DVector<f64>, DVector<f64>, f64) {
    (
        ss.b.column(input).into_owned(),
        ss.c.row(output).transpose(),
        ss.d[(output, input)],
    )
}

/// `G(jw)` of input `input` to output `output` (indices into `ss.inputs`, `ss.outputs`).
pub fn response(
    ss: &StateSpace,
    input: usize,
    output: usize,
    omega: &[f64],
) -> Result<Vec<Complex<f64>>, FrequencyError> {
    let (b, c, d) = channel(ss, input, output);
    let n = ss.a.nrows();
    let a = ss.a.map(|x| Complex::new(x, 0.0));
    let bc = b.map(|x| Complex::new(x, 0.0));
    omega
        .iter()
        .map(|&w| {
            let mut m = -&a;
            for i in 0..n {
                m[(i, i)] += Complex::new(0.0, w);
            }
            let x = m
                .lu()
                .solve(&bc)
                .filter(|x| x.iter().all(|v| v.re.is_finite() && v.im.is_finite()))
                .ok_or(FrequencyError::AtPole { omega: w })?;
            Ok(c.iter()
                .zip(x.iter())
                .map(|(ci, xi)| xi * *ci)
                .sum::<Complex<f64>>()
                + d)
        })
        .collect()
}

/// Transmission zeros of one channel: the finite generalized eigenvalues of the Rosenbrock
/// pencil `[[A - sI, B], [C, D]]`. With `D != 0` they are the eigenvalues of `A - B C / D`;
/// with `D = 0` those of the zero dynamics of relative degree `r` (see
/// [`crate::link::siso_zeros`]). `None` for an identically zero transfer function.
pub fn transmission_zeros(
    ss: &StateSpace,
    input: usize,
    output: usize,
) -> Option<Vec<Complex<f64>>> {
    let (b, c, d) = channel(ss, input, output);
    let scale = ss.a.norm().max(1.0) * b.norm().max(f64::MIN_POSITIVE);
    let mut zeros: Vec<Complex<f64>> = if d != 0.0 && d.abs() * scale > 1e-14 * c.norm() * b.norm()
    {
        let reduced: DMatrix<f64> = &ss.a - &b * c.transpose() / d;
        reduced.complex_eigenvalues().iter().copied().collect()
    } else {
        crate::link::siso_zeros(&ss.a, &b, &c)?
    };
    sort_complex(&mut zeros);
    Some(zeros)
}

/// The angle of `jw - root` in degrees on the branch that is continuous in `w`, a root on the
/// imaginary axis (`|re| <= 1e-9 |root|`) read as lying just to its left.
fn continuous_angle(w: f64, root: Complex<f64>) -> f64 {
    let on_axis = root.re.abs() <= 1e-9 * root.norm();
    let y = w - root.im;
    let angle = if on_axis || root.re < 0.0 {
        y.atan2(if on_axis { 0.0 } else { -root.re })
    } else {
        // Right half plane: -90 at w = -inf, through -180 at w = im, to -270.
        -std::f64::consts::PI - y.atan2(root.re)
    };
    angle.to_degrees()
}

fn wrap(deg: f64) -> f64 {
    let x = (deg + 180.0).rem_euclid(360.0) - 180.0;
    if x == -180.0 {
        180.0
    } else {
        x
    }
}

/// The unwrapped phase of `g` over `omega` (degrees), guided by the poles and zeros.
pub fn unwrapped_phase(
    omega: &[f64],
    g: &[Complex<f64>],
    poles: &[Complex<f64>],
    zeros: &[Complex<f64>],
) -> Vec<f64> {
    let guide = |w: f64| -> f64 {
        zeros.iter().map(|z| continuous_angle(w, *z)).sum::<f64>()
            - poles.iter().map(|p| continuous_angle(w, *p)).sum::<f64>()
    };
    let principal: Vec<f64> = g.iter().map(|x| x.im.atan2(x.re).to_degrees()).collect();
    let Some((&first, &w0)) = principal.first().zip(omega.first()) else {
        return Vec::new();
    };
    // The gain's sign: the guide and the computed phase differ by 0 or 180 degrees.
    let mut offset = wrap(first - guide(w0));
    if offset.abs() > 90.0 {
        offset = -180.0;
    } else {
        offset = 0.0;
    }
    let mut phase: Vec<f64> = omega
        .iter()
        .zip(&principal)
        .map(|(&w, &p)| {
            let target = guide(w) + offset;
            p + 360.0 * ((target - p) / 360.0).round()
        })
        .collect();
    // One whole-curve shift by a multiple of 360 puts the first point in (-270, 90]: a double
    // integrator starts at -180, a static gain at 0.
    let start = phase[0];
    let shift = 360.0 * ((start - 90.0) / 360.0).ceil();
    if shift != 0.0 {
        phase.iter_mut().for_each(|p| *p -= shift);
    }
    phase
}

/// The Bode data of one channel on a logarithmic grid.
pub fn bode(
    ss: &StateSpace,
    input: usize,
    output: usize,
    omega: Vec<f64>,
) -> Result<Bode, FrequencyError> {
    let zeros =
        transmission_zeros(ss, input, output).ok_or_else(|| FrequencyError::ZeroTransfer {
            input: ss.inputs[input].clone(),
            output: ss.outputs[output].clone(),
        })?;
    let poles = ss.poles();
    let g = response(ss, input, output, &omega)?;
    let magnitude_db = g.iter().map(|x| 20.0 * x.norm().log10()).collect();
    let phase_deg = unwrapped_phase(&omega, &g, &poles, &zeros);
    Ok(Bode {
        input: ss.inputs[input].clone(),
        output: ss.outputs[output].clone(),
        omega,
        response: g,
        magnitude_db,
        phase_deg,
        zeros,
        poles,
    })
}

/// A frequency tick as people write it: `0.1`, `2`, `100`, `1.5e4`.
fn tick(w: f64) -> String {
    if (1e-3..1e5).contains(&w.abs()) {
        let s = format!("{w:.4}");
        s.trim_end_matches('0').trim_end_matches('.').to_string()
    } else {
        format!("{w:.2e}")
    }
}

fn range(values: &[f64], step: f64) -> (f64, f64) {
    let (lo, hi) = values
        .iter()
        .filter(|x| x.is_finite())
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(lo, hi), &x| {
            (lo.min(x), hi.max(x))
        });
    if !(lo.is_finite() && hi.is_finite()) {
        return (-step, step);
    }
    let lo = (lo / step).floor() * step;
    let hi = (hi / step).ceil() * step;
    if hi > lo {
        (lo, hi)
    } else {
        (lo - step, hi + step)
    }
}

/// Writes a two-panel Bode plot (magnitude in dB, phase in degrees, over a logarithmic
/// frequency axis) as SVG.
pub fn write_svg(bode: &Bode, model: &str, path: &Path) -> Result<(), FrequencyError> {
    let err = |e: &dyn std::fmt::Display| FrequencyError::Plot {
        path: path.display().to_string(),
        message: e.to_string(),
    };
    let (Some(&w0), Some(&w1)) = (bode.omega.first(), bode.omega.last()) else {
        return Ok(());
    };
    crate::simulate::register_font();
    let root = SVGBackend::new(path, (900, 640)).into_drawing_area();
    root.fill(&WHITE).map_err(|x| err(&x))?;
    let title = format!("{model}: {} -> {} (Bode)", bode.input, bode.output);
    let root = root
        .titled(&title, ("sans-serif", 20))
        .map_err(|x| err(&x))?;
    let panels = root.split_evenly((2, 1));
    let blue = RGBColor(31, 119, 180);
    let red = RGBColor(214, 39, 40);
    let grey = RGBColor(235, 235, 235);
    let series = [
        ("magnitude [dB]", &bode.magnitude_db, 20.0, blue),
        ("phase [deg]", &bode.phase_deg, 90.0, red),
    ];
    for (k, ((label, values, step, color), area)) in series.iter().zip(panels.iter()).enumerate() {
        let (lo, hi) = range(values, *step);
        let mut chart = ChartBuilder::on(area)
            .margin(10)
            .x_label_area_size(40)
            .y_label_area_size(70)
            .build_cartesian_2d((w0..w1).log_scale(), lo..hi)
            .map_err(|x| err(&x))?;
        chart
            .configure_mesh()
            .x_desc(if k == 1 { "omega [rad/s]" } else { "" })
            .y_desc(*label)
            .x_label_formatter(&|w| tick(*w))
            .light_line_style(grey)
            .draw()
            .map_err(|x| err(&x))?;
        // Split the line where the value is not finite (a grid point on a zero).
        let mut segment: Vec<(f64, f64)> = Vec::new();
        let mut segments = Vec::new();
        for (&w, &v) in bode.omega.iter().zip(values.iter()) {
            if v.is_finite() {
                segment.push((w, v));
            } else if !segment.is_empty() {
                segments.push(std::mem::take(&mut segment));
            }
        }
        segments.push(segment);
        for s in segments {
            chart
                .draw_series(LineSeries::new(s, ShapeStyle::from(color).stroke_width(2)))
                .map_err(|x| err(&x))?;
        }
    }
    root.present().map_err(|x| err(&x))?;
    Ok(())
}
