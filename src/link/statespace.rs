//! State space of the n-mode link with state `[q1, q1', q2, q2', ..]` (each coordinate next to
//! its rate), input `tau` and outputs hub angle, gauge strain, tip and reflected tip.

use nalgebra::{DMatrix, DVector};

use super::assumed::AssumedModes;
use super::modes::ClampedFreeMode;
use super::{finite, nonzero, positive, LinkError};

/// The outputs, in the row order of `C`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Output {
    /// Hub (motor) angle `q1`, rad.
    HubAngle,
    /// Surface strain `eps(a) = c w''(a)` at the gauge, positive for positive curvature.
    Strain,
    /// Tip position `y = l q1 + w(l)`, m (arc length along the rotation).
    Tip,
    /// Reflected tip `y_r = l q1 - w(l)`, m.
    ReflectedTip,
}

impl Output {
    /// All outputs in the row order of `C`.
    pub const ALL: [Output; 4] = [
        Output::HubAngle,
        Output::Strain,
        Output::Tip,
        Output::ReflectedTip,
    ];

    /// snake_case name used in JSON and tables.
    pub fn name(self) -> &'static str {
        match self {
            Output::HubAngle => "q1",
            Output::Strain => "strain",
            Output::Tip => "y",
            Output::ReflectedTip => "y_r",
        }
    }
}

/// `(A, B, C, D)` of the link and the data they were built from.
#[derive(Debug, Clone)]
pub struct LinkStateSpace {
    /// The mechanical model.
    pub model: AssumedModes,
    /// Gauge distance `a` from the clamp, m.
    pub gauge: f64,
    /// Distance `c` from the neutral axis to the gauged surface, m.
    pub surface: f64,
    /// `2(n+1) x 2(n+1)`.
    pub a: DMatrix<f64>,
    /// `2(n+1) x 1`.
    pub b: DMatrix<f64>,
    /// `4 x 2(n+1)`, rows in [`Output::ALL`] order.
    pub c: DMatrix<f64>,
    /// `4 x 1`, zero: all outputs are positions.
    pub d: DMatrix<f64>,
}

impl LinkStateSpace {
    /// Builds A, B, C, D for the model with a gauge at `gauge` on a surface `surface` from the
    /// neutral axis.
    pub fn new(model: AssumedModes, gauge: f64, surface: f64) -> Result<Self, LinkError> {
        finite("gauge", gauge)?;
        if !(0.0..=model.link.length).contains(&gauge) {
            return Err(LinkError::GaugeOutside {
                value: gauge,
                length: model.link.length,
            });
        }
        nonzero("c", surface)?;
        let n = model.mode_count() + 1;
        let minv_e1 = model.input_direction();
        // q'' = -M^{-1} K q + M^{-1} e1 tau, spread over the interleaved state.
        let acc = model.acceleration_matrix();
        let mut a = DMatrix::zeros(2 * n, 2 * n);
        let mut b = DMatrix::zeros(2 * n, 1);
        for i in 0..n {
            a[(2 * i, 2 * i + 1)] = 1.0;
            for j in 0..n {
                a[(2 * i + 1, 2 * j)] = acc[(i, j)];
            }
            b[(2 * i + 1, 0)] = minv_e1[i];
        }
        let mut c = DMatrix::zeros(4, 2 * n);
        for (row, out) in Output::ALL.iter().enumerate() {
            let v = output_vector(&model, *out, gauge, surface);
            for i in 0..n {
                c[(row, 2 * i)] = v[i];
            }
        }
        Ok(Self {
            model,
            gauge,
            surface,
            a,
            b,
            c,
            d: DMatrix::zeros(4, 1),
        })
    }

    /// The output as a combination of the coordinates `[q1, q2, ..]`.
    pub fn output_vector(&self, out: Output) -> DVector<f64> {
        output_vector(&self.model, out, self.gauge, self.surface)
    }

    /// Poles `(re, im)`: the double rigid pole at 0 and `+-i omega_j` of the exact model.
    pub fn poles(&self) -> Vec<(f64, f64)> {
        let mut p = vec![(0.0, 0.0), (0.0, 0.0)];
        for w in self.model.natural_frequencies() {
            p.push((0.0, w));
            p.push((0.0, -w));
        }
        p
    }
}

fn output_vector(model: &AssumedModes, out: Output, gauge: f64, surface: f64) -> DVector<f64> {
    let n = model.mode_count() + 1;
    let l = model.link.length;
    let mut v = DVector::zeros(n);
    match out {
        Output::HubAngle => v[0] = 1.0,
        Output::Strain => {
            for (k, m) in model.modes.iter().enumerate() {
                v[k + 1] = surface * m.derivative(gauge, 2);
            }
        }
        Output::Tip | Output::ReflectedTip => {
            let sign = if out == Output::Tip { 1.0 } else { -1.0 };
            v[0] = l;
            for (k, m) in model.modes.iter().enumerate() {
                v[k + 1] = sign * m.phi(l);
            }
        }
    }
    v
}

/// Tip position from the two measured signals under the one-mode assumption:
/// `y = l q1 + phi_1(l) eps(a) / (c phi_1''(a))`; exact only when the link moves in its first
/// clamped-free mode alone.
pub fn one_mode_tip(
    length: f64,
    hub_angle: f64,
    strain: f64,
    gauge: f64,
    surface: f64,
) -> Result<f64, LinkError> {
    positive("length", length)?;
    finite("q1", hub_angle)?;
    finite("strain", strain)?;
    finite("gauge", gauge)?;
    nonzero("c", surface)?;
    if !(0.0..length).contains(&gauge) {
        return Err(LinkError::GaugeOutside {
            value: gauge,
            length,
        });
    }
    let m = ClampedFreeMode::new(1, length);
    Ok(length * hub_angle + m.phi(length) * strain / (surface * m.derivative(gauge, 2)))
}
