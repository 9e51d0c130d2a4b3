//! Hand-written mass matrix and right-hand side of the rotating beam with a moving particle
//! (exact kinematics), the "careful engineer" baseline for the benchmarks.
//!
//! Origin: written by hand from the equations derived in `derive.py`, not printed by a
//! program. It uses d'Alembert's form rather than the Lagrangian one, which makes it a third
//! independent route to the same equations: for every body point, with the acceleration
//! `a = c + (terms in qdd)` written in the rotating frame, `r_i = Q_i - dV/dq_i + (K q)_i -
//! sum(mass * c . dP/dq_i)`. The beam integrals over the cubic Hermite element are the usual
//! consistent-mass numbers; the particle enters through its shape functions at `s = u / l`,
//! each a short Horner polynomial. Checked against `tests/data/beam_particle_reference.json`.
//!
//! Layout: `p = [rho_a, ei, l, m, g]`, `q = [q1, q2, u, theta]`, `qd` likewise,
//! `inputs = [tau, f]`. Equations `M qdd + K q = r` with the elastic stiffness `K` constant
//! (`ei / l^3 * [[12, -6 l], [-6 l, 4 l^2]]` on `q1, q2`), so it is not computed here.

/// Fills the full symmetric `m` (upper triangle computed, mirrored) and `r`. `#[inline]` as
/// the generated `mass_and_rhs` is, so that the benchmarks give both the same chance of being
/// inlined into the calling loop.
#[inline]
pub fn mass_and_rhs(
    p: &[f64; 5],
    q: &[f64; 4],
    qd: &[f64; 4],
    inputs: &[f64; 2],
    m: &mut [[f64; 4]; 4],
    r: &mut [f64; 4],
) {
    let [rho_a, _ei, l, mass, g] = *p;
    let [q1, q2, u, theta] = *q;
    let [qd1, qd2, ud, thetad] = *qd;
    let [tau, f] = *inputs;
    let (sin_t, cos_t) = theta.sin_cos();

    // Shape functions and their x-derivatives at the particle, Horner in s = u / l.
    let inv_l = 1.0 / l;
    let s = u * inv_l;
    let s2 = s * s;
    let n1 = s2 * (3.0 - 2.0 * s);
    let n2 = l * s2 * (s - 1.0);
    let n1x = 6.0 * inv_l * s * (1.0 - s);
    let n2x = s * (3.0 * s - 2.0);
    let n1xx = 6.0 * inv_l * inv_l * (1.0 - 2.0 * s);
    let n2xx = inv_l * (6.0 * s - 2.0);

    // Deflection at the particle and its slope, curvature and rates.
    let w = n1 * q1 + n2 * q2;
    let wx = n1x * q1 + n2x * q2;
    let wxx = n1xx * q1 + n2xx * q2;
    let wt = n1 * qd1 + n2 * qd2;
    let wxt = n1x * qd1 + n2x * qd2;

    // Beam consistent mass on (q1, q2) divided by rho_a: l/210 [[78, -11 l], [-11 l, 2 l^2]].
    let l2 = l * l;
    let e11 = l * (13.0 / 35.0);
    let e12 = l2 * (-11.0 / 210.0);
    let e22 = l2 * l * (1.0 / 105.0);
    let eq1 = e11 * q1 + e12 * q2; // (E q)_1
    let eq2 = e12 * q1 + e22 * q2; // (E q)_2
    let qeq = q1 * eq1 + q2 * eq2; // q^T E q = int w^2 dx
    let qeqd = qd1 * eq1 + qd2 * eq2; // q^T E qd = int w w_t dx

    // Mass matrix: beam part plus m (Ja^T Ja + Jb^T Jb), Ja = (0, 0, 1, -w),
    // Jb = (n1, n2, wx, u) the particle's axial and lateral velocity Jacobians.
    let mn1 = mass * n1;
    let mn2 = mass * n2;
    m[0][0] = rho_a * e11 + mn1 * n1;
    m[0][1] = rho_a * e12 + mn1 * n2;
    m[0][2] = mn1 * wx;
    m[0][3] = rho_a * l2 * (7.0 / 20.0) + mn1 * u;
    m[1][1] = rho_a * e22 + mn2 * n2;
    m[1][2] = mn2 * wx;
    m[1][3] = rho_a * l2 * l * (-1.0 / 20.0) + mn2 * u;
    m[2][2] = mass * (1.0 + wx * wx);
    m[2][3] = mass * (u * wx - w);
    m[3][3] = rho_a * (l2 * l * (1.0 / 3.0) + qeq) + mass * (u * u + w * w);
    m[1][0] = m[0][1];
    m[2][0] = m[0][2];
    m[3][0] = m[0][3];
    m[2][1] = m[1][2];
    m[3][1] = m[1][3];
    m[3][2] = m[2][3];

    // Velocity-dependent particle acceleration in the rotating frame (no qdd terms):
    // relative, Coriolis and centripetal parts of d^2/dt^2 of the point (u, w(u)).
    let thetad2 = thetad * thetad;
    let cx = -2.0 * thetad * (wt + wx * ud) - thetad2 * u;
    let cy = ud * (2.0 * wxt + wxx * ud + 2.0 * thetad) - thetad2 * w;
    let mcy = mass * cy;
    let mg = mass * g;
    let rho_g = rho_a * g;

    r[0] = rho_a * thetad2 * eq1 - mn1 * (cy + g * cos_t) - rho_g * cos_t * l * 0.5;
    r[1] = rho_a * thetad2 * eq2 - mn2 * (cy + g * cos_t) + rho_g * cos_t * l2 * (1.0 / 12.0);
    r[2] = f - mass * cx - wx * mcy - mg * (sin_t + cos_t * wx);
    r[3] = tau - 2.0 * rho_a * thetad * qeqd + mass * w * cx
        - u * mcy
        - mg * (cos_t * u - sin_t * w)
        - rho_g * (cos_t * l2 * 0.5 - sin_t * (0.5 * l * q1 - l2 * (1.0 / 12.0) * q2));
}
