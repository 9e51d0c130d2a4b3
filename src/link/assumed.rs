//! The assumed-modes model of the motor-driven link with `n` clamped-free modes.
//!
//! From `L = 1/2 (I_h + I_b) q1'^2 + rho_a/2 sum q_k'^2 + rho_a q1' sum gamma_k q_k'
//! - rho_a/2 sum omega_k^2 q_k^2` the Euler-Lagrange equations are `M q'' + K q = e1 tau` with
//! `M = [[I_h + I_b, rho_a gamma^T], [rho_a gamma, rho_a I]]`, `K = diag(0, rho_a omega_k^2)`.
//! Eliminating `q_k''` gives the exact finite-n closed form with denominator
//! `I_h + I_b - rho_a sum gamma_k^2`, which tends to `I_h` only as `n -> inf`
//! (`sum gamma_k^2 -> l^3/3` by completeness); the seed's closed form uses `I_h` for every n.

use nalgebra::{DMatrix, DVector};

use super::modes::{clamped_free_modes, ClampedFreeMode};
use super::{count_up_to, non_negative, Link, LinkError, MAX_MODEL_MODES};

/// Mass, stiffness and input of the n-mode model; coordinates `[q1, q2, .., q_{n+1}]` with
/// `q1` the hub angle and `q_{k+1}` the k-th clamped-free modal coordinate.
#[derive(Debug, Clone)]
pub struct AssumedModes {
    /// The link.
    pub link: Link,
    /// Hub inertia `I_h`, kg m^2.
    pub hub_inertia: f64,
    /// The clamped-free modes used as assumed modes.
    pub modes: Vec<ClampedFreeMode>,
    /// `[[I_h + I_b, rho_a gamma^T], [rho_a gamma, rho_a I]]`.
    pub mass: DMatrix<f64>,
    /// `diag(0, rho_a omega_k^2)`.
    pub stiffness: DMatrix<f64>,
}

impl AssumedModes {
    /// Builds the model with `n` flexible modes.
    pub fn new(link: &Link, hub_inertia: f64, n: usize) -> Result<Self, LinkError> {
        non_negative("hub_inertia", hub_inertia)?;
        count_up_to("modes", n, MAX_MODEL_MODES)?;
        let modes = clamped_free_modes(link.length, n)?;
        let mut model = Self {
            link: *link,
            hub_inertia,
            modes,
            mass: DMatrix::zeros(n + 1, n + 1),
            stiffness: DMatrix::zeros(n + 1, n + 1),
        };
        model.fill(hub_inertia);
        Ok(model)
    }

    fn fill(&mut self, hub_inertia: f64) {
        let ra = self.link.rho_a;
        self.hub_inertia = hub_inertia;
        self.mass[(0, 0)] = hub_inertia + self.link.beam_inertia();
        for (k, mode) in self.modes.iter().enumerate() {
            let g = ra * mode.gamma();
            self.mass[(0, k + 1)] = g;
            self.mass[(k + 1, 0)] = g;
            self.mass[(k + 1, k + 1)] = ra;
            self.stiffness[(k + 1, k + 1)] = ra * mode.omega(&self.link).powi(2);
        }
    }

    /// The same model with another hub inertia (modes and beam terms are unchanged).
    pub fn with_hub_inertia(&self, hub_inertia: f64) -> Result<Self, LinkError> {
        non_negative("hub_inertia", hub_inertia)?;
        let mut other = self.clone();
        other.fill(hub_inertia);
        Ok(other)
    }

    /// Number of flexible modes `n`.
    pub fn mode_count(&self) -> usize {
        self.modes.len()
    }

    /// `gamma_k` of each mode.
    pub fn gammas(&self) -> Vec<f64> {
        self.modes.iter().map(ClampedFreeMode::gamma).collect()
    }

    /// `omega_k` (clamped-free) of each mode, rad/s.
    pub fn clamped_frequencies(&self) -> Vec<f64> {
        self.modes.iter().map(|m| m.omega(&self.link)).collect()
    }

    /// The exact finite-n denominator `I_h + I_b - rho_a sum gamma_k^2` (the Schur complement
    /// of the mass matrix: the inertia the torque sees with the modal coordinates free).
    pub fn effective_inertia(&self) -> f64 {
        let s: f64 = self.gammas().iter().map(|g| g * g).sum();
        self.hub_inertia + self.link.beam_inertia() - self.link.rho_a * s
    }

    /// Accelerations `q'' = M^{-1} (e1 tau - K q)` in closed form:
    /// `q1'' = (tau + rho_a sum omega_k^2 gamma_k q_k) / D`, `q_k'' = -gamma_k q1'' - omega_k^2 q_k`
    /// with `D` the effective inertia (exact) or `I_h` (the seed's form).
    pub fn accelerations(&self, q: &[f64], tau: f64, seed_denominator: bool) -> Vec<f64> {
        let d = if seed_denominator {
            self.hub_inertia
        } else {
            self.effective_inertia()
        };
        let mut num = tau;
        for (k, mode) in self.modes.iter().enumerate() {
            let w = mode.omega(&self.link);
            num += self.link.rho_a * w * w * mode.gamma() * q.get(k + 1).copied().unwrap_or(0.0);
        }
        let q1dd = num / d;
        let mut out = vec![q1dd];
        for (k, mode) in self.modes.iter().enumerate() {
            let w = mode.omega(&self.link);
            out.push(-mode.gamma() * q1dd - w * w * q.get(k + 1).copied().unwrap_or(0.0));
        }
        out
    }

    /// `-M^{-1} K`: the accelerations per unit displacement of each coordinate, column by
    /// column from the exact closed form (the hub column is zero: a rigid rotation).
    pub fn acceleration_matrix(&self) -> DMatrix<f64> {
        let n = self.mode_count() + 1;
        let mut acc = DMatrix::zeros(n, n);
        let mut q = vec![0.0; n];
        for j in 1..n {
            q[j] = 1.0;
            acc.set_column(j, &DVector::from_vec(self.accelerations(&q, 0.0, false)));
            q[j] = 0.0;
        }
        acc
    }

    /// `M^{-1} e1`: the accelerations per unit torque, `[1, -gamma_1, ..] / D`.
    pub fn input_direction(&self) -> DVector<f64> {
        let d = self.effective_inertia();
        let mut v = DVector::zeros(self.mode_count() + 1);
        v[0] = 1.0 / d;
        for (k, g) in self.gammas().iter().enumerate() {
            v[k + 1] = -g / d;
        }
        v
    }

    /// Nonzero natural frequencies (rad/s, ascending) of the exact n-mode model: the square
    /// roots of the generalized eigenvalues of `(K, M)` without the rigid rotation.
    pub fn natural_frequencies(&self) -> Vec<f64> {
        generalized_frequencies(&self.mass, &self.stiffness)
    }

    /// Natural frequencies of the seed's closed form, i.e. of the model whose hub entry is
    /// `I_h + rho_a sum gamma_k^2` so that its Schur complement is `I_h`.
    pub fn seed_frequencies(&self) -> Vec<f64> {
        let mut m = self.mass.clone();
        let s: f64 = self.gammas().iter().map(|g| g * g).sum();
        m[(0, 0)] = self.hub_inertia + self.link.rho_a * s;
        generalized_frequencies(&m, &self.stiffness)
    }
}

/// Square roots of the positive eigenvalues of `K v = lambda M v` (ascending), dropping the
/// one rigid eigenvalue; symmetric reduction through the Cholesky factor of `M`.
pub(crate) fn generalized_frequencies(mass: &DMatrix<f64>, stiffness: &DMatrix<f64>) -> Vec<f64> {
    let Some(chol) = mass.clone().cholesky() else {
        return Vec::new();
    };
    let l = chol.l();
    let Some(linv) = l.clone().try_inverse() else {
        return Vec::new();
    };
    let s = &linv * stiffness * linv.transpose();
    let s = (&s + s.transpose()) * 0.5;
    let mut ev: Vec<f64> = s.symmetric_eigenvalues().iter().copied().collect();
    ev.sort_by(f64::total_cmp);
    ev.into_iter().skip(1).map(|x| x.max(0.0).sqrt()).collect()
}
