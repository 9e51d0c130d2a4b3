//! A smooth state of the re-meshed `beam_particle_8` model, shared by the mesh tests and the
//! mesh benchmark so that they evaluate the same point.

use nalgebra::DVector;

/// A smooth state of the beam: a bent beam, the particle at `u`, the hub at `theta`.
pub fn state(n: usize, u: f64, theta: f64) -> (DVector<f64>, DVector<f64>) {
    let elements = (n - 2) / 2;
    let mut q = DVector::zeros(n);
    let mut qd = DVector::zeros(n);
    for k in 0..elements {
        let x = (k + 1) as f64 / elements as f64;
        q[2 * k] = 0.02 * x * x;
        q[2 * k + 1] = 0.04 * x;
        qd[2 * k] = -0.1 * x * x;
        qd[2 * k + 1] = -0.2 * x;
    }
    q[n - 2] = u;
    q[n - 1] = theta;
    qd[n - 2] = 0.3;
    qd[n - 1] = 0.7;
    (q, qd)
}
