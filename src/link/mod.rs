//! The single flexible link: Euler-Bernoulli modes, the assumed-modes equations for n modes,
//! state space with hub, strain and tip outputs, their zeros, and strain-gauge estimation.
//!
//! Units are SI throughout. Mode shapes are normalised so that `int_0^l phi_k^2 dx = 1`, which
//! makes the modal mass of every clamped-free mode equal to `rho_a` (mass per length) and gives
//! `phi` the unit `m^-1/2` and the modal coordinates `q_k` the unit `m^3/2`.

mod assumed;
mod estimate;
mod modes;
mod quadrature;
mod statespace;
mod zeros;

pub use assumed::AssumedModes;
pub use estimate::{estimate_modes, strain_matrix, StrainEstimate};
pub use modes::{
    clamped_free_beta_l, clamped_free_modes, hub_modes, pinned_free_beta_l, ClampedFreeMode,
    HubMode,
};
pub use quadrature::{gauss_legendre, integrate};
pub use statespace::{one_mode_tip, LinkStateSpace, Output};
pub use zeros::{
    interlacing_modes, passivity_thresholds, position_output_zeros, siso_zeros, ZeroSet,
};

/// Geometry and material of a uniform link: what every modal quantity depends on.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Link {
    /// Length `l` from the clamp (hub) to the free tip, m.
    pub length: f64,
    /// Flexural rigidity `EI`, N m^2.
    pub ei: f64,
    /// Mass per unit length `rho A`, kg/m.
    pub rho_a: f64,
}

impl Link {
    /// Checks that all three parameters are positive and finite.
    pub fn new(length: f64, ei: f64, rho_a: f64) -> Result<Self, LinkError> {
        positive("length", length)?;
        positive("ei", ei)?;
        positive("rho_a", rho_a)?;
        Ok(Self { length, ei, rho_a })
    }

    /// Rigid-body inertia of the beam about the hub axis, `I_b = rho_a l^3 / 3`.
    pub fn beam_inertia(&self) -> f64 {
        self.rho_a * self.length.powi(3) / 3.0
    }

    /// `sqrt(EI / rho A)`: turns `beta^2` into the angular frequency `omega`.
    pub fn wave_coefficient(&self) -> f64 {
        (self.ei / self.rho_a).sqrt()
    }
}

/// Everything that can go wrong building or evaluating a link model from user input.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum LinkError {
    /// A length, stiffness, density or inertia was zero, negative, NaN or infinite.
    #[error("`{name}` must be positive and finite, got {value}")]
    NotPositive {
        /// The parameter.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A parameter that may be zero (hub inertia, noise) was negative or not finite.
    #[error("`{name}` must be non-negative and finite, got {value}")]
    Negative {
        /// The parameter.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A signed coefficient (the gauge's distance from the neutral axis) was zero or not finite.
    #[error("`{name}` must be nonzero and finite, got {value}")]
    Zero {
        /// The parameter.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A measured value or coefficient was NaN or infinite.
    #[error("`{name}` must be finite, got {value}")]
    NotFinite {
        /// The parameter.
        name: &'static str,
        /// The value given.
        value: f64,
    },
    /// A mode or gauge count outside the supported range.
    #[error("`{name}` must be between {min} and {max}, got {value}")]
    Count {
        /// The parameter.
        name: &'static str,
        /// The smallest allowed.
        min: usize,
        /// The largest allowed.
        max: usize,
        /// The value given.
        value: usize,
    },
    /// A strain gauge placed beyond the ends of the link.
    #[error("gauge position `{value}` lies outside the link [0, {length}]")]
    GaugeOutside {
        /// The value given.
        value: f64,
        /// The link length.
        length: f64,
    },
    /// The strain list and the gauge list differ in length.
    #[error("`strains` has {strains} values but `gauges` has {gauges}: give one strain per gauge")]
    StrainCount {
        /// How many strains were given.
        strains: usize,
        /// How many gauges were given.
        gauges: usize,
    },
    /// Fewer gauges than modes: the modal coordinates are not determined.
    #[error(
        "{missing} gauge(s) missing: {modes} modes need at least {modes} gauges, got {gauges}"
    )]
    GaugesMissing {
        /// How many gauges are missing.
        missing: usize,
        /// How many modes are estimated.
        modes: usize,
        /// How many gauges were given.
        gauges: usize,
    },
    /// Enough gauges, but placed so that some mode combination produces no strain
    /// (e.g. two gauges at the same point, or a gauge at the free tip).
    #[error(
        "gauge positions do not determine the modes: the strain matrix has rank {rank} < {modes}"
    )]
    RankDeficient {
        /// The rank found.
        rank: usize,
        /// How many modes are estimated.
        modes: usize,
    },
    /// Root bracketing failed; indicates parameters far outside the physical range.
    #[error("no root of the `{equation}` frequency equation for mode {index}")]
    RootNotFound {
        /// Which frequency equation.
        equation: &'static str,
        /// The mode number.
        index: usize,
    },
    /// The output has no influence from the input at any order (identically zero transfer).
    #[error("output `{output}` does not respond to the torque: its transfer function is zero")]
    ZeroTransfer {
        /// The output.
        output: &'static str,
    },
}

pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, LinkError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(LinkError::NotPositive { name, value })
    }
}

pub(crate) fn non_negative(name: &'static str, value: f64) -> Result<f64, LinkError> {
    if value.is_finite() && value >= 0.0 {
        Ok(value)
    } else {
        Err(LinkError::Negative { name, value })
    }
}

pub(crate) fn nonzero(name: &'static str, value: f64) -> Result<f64, LinkError> {
    if value.is_finite() && value != 0.0 {
        Ok(value)
    } else {
        Err(LinkError::Zero { name, value })
    }
}

pub(crate) fn finite(name: &'static str, value: f64) -> Result<f64, LinkError> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(LinkError::NotFinite { name, value })
    }
}

/// Largest mode count accepted: far beyond what an Euler-Bernoulli model is valid for.
pub const MAX_MODES: usize = 1000;

/// Largest mode count of the dynamic model: its analysis (zeros, passivity bisection) costs
/// `O(n^4)`, and the clamped-free basis has long converged by then.
pub const MAX_MODEL_MODES: usize = 100;

pub(crate) fn mode_count(name: &'static str, value: usize) -> Result<usize, LinkError> {
    count_up_to(name, value, MAX_MODES)
}

pub(crate) fn count_up_to(
    name: &'static str,
    value: usize,
    max: usize,
) -> Result<usize, LinkError> {
    if (1..=max).contains(&value) {
        Ok(value)
    } else {
        Err(LinkError::Count {
            name,
            min: 1,
            max,
            value,
        })
    }
}
