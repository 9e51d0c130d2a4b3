//! Euler-Bernoulli modes of a uniform link: clamped at the hub and free at the tip (the
//! assumed modes), or attached to a hub of finite inertia `I_h` (the modes of the whole link).
//!
//! Both families are evaluated in an exponential basis, `e^{beta (x - l)}`, `e^{-beta x}`,
//! `cos`, `sin`, whose terms stay O(1) for every mode, so high modes lose no digits to the
//! `cosh - cos` cancellation of the textbook form.

use std::f64::consts::PI;

use nalgebra::{Matrix4, Vector4};

use super::quadrature::{gauss_legendre, integrate};
use super::{mode_count, non_negative, Link, LinkError};

/// `beta_k l` of the k-th (1-based) clamped-free mode: the k-th positive root of
/// `cos(bl) cosh(bl) = -1`, solved in the scaled form `cos(bl) + sech(bl) = 0`.
pub fn clamped_free_beta_l(k: usize) -> f64 {
    let kf = k.max(1) as f64;
    bisect(|x| x.cos() + sech(x), (kf - 1.0) * PI, kf * PI)
}

/// `beta_k l` of the k-th (1-based) pinned-free flexible mode: the k-th positive root of
/// `tan(bl) = tanh(bl)`, solved as `sin(bl) - tanh(bl) cos(bl) = 0`.
pub fn pinned_free_beta_l(k: usize) -> f64 {
    let kf = k.max(1) as f64;
    bisect(
        |x| x.sin() - x.tanh() * x.cos(),
        kf * PI,
        kf * PI + 0.5 * PI,
    )
}

fn sech(x: f64) -> f64 {
    let e = (-x.abs()).exp();
    2.0 * e / (1.0 + e * e)
}

/// Bisection to the last bit on a bracket with a sign change; the frequency equations have
/// O(1) slope at their roots, so the root is as accurate as the function values.
fn bisect(f: impl Fn(f64) -> f64, mut lo: f64, mut hi: f64) -> f64 {
    let mut flo = f(lo);
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if mid <= lo || mid >= hi {
            break;
        }
        let fm = f(mid);
        if fm == 0.0 {
            return mid;
        }
        if (fm < 0.0) == (flo < 0.0) {
            lo = mid;
            flo = fm;
        } else {
            hi = mid;
        }
    }
    0.5 * (lo + hi)
}

/// Evaluates `d^n/dx^n` of `P e^{beta(x-l)} + Q e^{-beta x} + R cos(beta x) + S sin(beta x)`.
fn basis_derivative(c: &Vector4<f64>, beta: f64, length: f64, x: f64, order: u32) -> f64 {
    let u = beta * x;
    let grow = (beta * (x - length)).exp();
    let decay = (-u).exp();
    let sign = if order % 2 == 0 { 1.0 } else { -1.0 };
    let (cn, sn) = match order % 4 {
        0 => (u.cos(), u.sin()),
        1 => (-u.sin(), u.cos()),
        2 => (-u.cos(), -u.sin()),
        _ => (u.sin(), -u.cos()),
    };
    beta.powi(order as i32) * (c[0] * grow + sign * c[1] * decay + c[2] * cn + c[3] * sn)
}

/// One clamped-free mode `phi_k(x) = (cosh bx - cos bx - s (sinh bx - sin bx)) / sqrt(l)`,
/// with `s = (cosh bl + cos bl) / (sinh bl + sin bl)`; normalised to `int phi^2 dx = 1`.
#[derive(Debug, Clone, PartialEq)]
pub struct ClampedFreeMode {
    /// 1-based mode number.
    pub index: usize,
    /// Dimensionless root `beta l`.
    pub beta_l: f64,
    /// Wave number `beta`, 1/m.
    pub beta: f64,
    length: f64,
    coeffs: Vector4<f64>,
}

impl ClampedFreeMode {
    /// The k-th mode of a link of the given length.
    pub fn new(index: usize, length: f64) -> Self {
        let bl = clamped_free_beta_l(index);
        let (s, c) = (bl.sin(), bl.cos());
        let e = (-bl).exp();
        // (1 - s) e^{bl}, from sinh - cosh = -e^{-bl}: no cancellation near s = 1.
        let p = 2.0 * (s - c - e) / (1.0 - e * e + 2.0 * s * e);
        let sig = 1.0 - p * e;
        let norm = 1.0 / length.sqrt();
        // cosh u - sig sinh u = ((1 - sig) e^u + (1 + sig) e^{-u}) / 2; trig part -cos u + sig sin u.
        let coeffs = Vector4::new(0.5 * p, 0.5 * (1.0 + sig), -1.0, sig) * norm;
        Self {
            index,
            beta_l: bl,
            beta: bl / length,
            length,
            coeffs,
        }
    }

    /// `phi_k(x)`, 1/sqrt(m).
    pub fn phi(&self, x: f64) -> f64 {
        self.derivative(x, 0)
    }

    /// `d^n phi_k / dx^n` at `x`.
    pub fn derivative(&self, x: f64, order: u32) -> f64 {
        basis_derivative(&self.coeffs, self.beta, self.length, x, order)
    }

    /// `omega_k = beta_k^2 sqrt(EI / rho A)`, rad/s.
    pub fn omega(&self, link: &Link) -> f64 {
        self.beta * self.beta * link.wave_coefficient()
    }

    /// `gamma_k = int_0^l x phi_k dx`; by parts with `phi = phi'''' / beta^4` and the free-end
    /// conditions this is exactly `phi_k''(0) / beta^4 = 2 / (beta^2 sqrt(l))`.
    pub fn gamma(&self) -> f64 {
        self.derivative(0.0, 2) / self.beta.powi(4)
    }
}

/// The first `count` clamped-free modes of a link of length `length`.
pub fn clamped_free_modes(length: f64, count: usize) -> Result<Vec<ClampedFreeMode>, LinkError> {
    super::positive("length", length)?;
    mode_count("count", count)?;
    Ok((1..=count)
        .map(|k| ClampedFreeMode::new(k, length))
        .collect())
}

/// One flexible mode of the link on a hub of inertia `I_h` that turns freely: `phi(0) = 0`,
/// `EI phi''(0) = -omega^2 I_h phi'(0)` (hub rotation driven by the root bending moment),
/// `phi''(l) = phi'''(l) = 0`. Normalised with the hub's share of the kinetic energy,
/// `int phi^2 dx + (I_h / rho_a) phi'(0)^2 = 1`, so its modal mass is `rho_a` like the
/// clamped-free modes; sign chosen with `phi'(0) < 0` (so `phi''(0) > 0`, as clamped-free).
#[derive(Debug, Clone, PartialEq)]
pub struct HubMode {
    /// 1-based flexible mode number (the rigid rotation at zero frequency is not counted).
    pub index: usize,
    /// Dimensionless root `beta l`.
    pub beta_l: f64,
    /// Wave number `beta`, 1/m.
    pub beta: f64,
    length: f64,
    coeffs: Vector4<f64>,
}

impl HubMode {
    /// `phi(x)`, 1/sqrt(m).
    pub fn phi(&self, x: f64) -> f64 {
        self.derivative(x, 0)
    }

    /// `d^n phi / dx^n` at `x`.
    pub fn derivative(&self, x: f64, order: u32) -> f64 {
        basis_derivative(&self.coeffs, self.beta, self.length, x, order)
    }

    /// `omega = beta^2 sqrt(EI / rho A)`, rad/s.
    pub fn omega(&self, link: &Link) -> f64 {
        self.beta * self.beta * link.wave_coefficient()
    }

    /// `int_0^l x phi dx = phi''(0) / beta^4` (by parts, free tip); orthogonality to the rigid
    /// rotation makes it equal to `-(I_h / rho_a) phi'(0)`.
    pub fn gamma(&self) -> f64 {
        self.derivative(0.0, 2) / self.beta.powi(4)
    }
}

/// Frequency equation of the link on a hub, scaled by `cosh(bl) (1 + eta bl^3)` to stay O(1):
/// `sin bl cosh bl - sinh bl cos bl + eta (bl)^3 (1 + cos bl cosh bl) = 0`,
/// `eta = I_h / (rho_a l^3)`. `eta -> inf` gives clamped-free, `eta = 0` pinned-free.
fn hub_equation(bl: f64, eta: f64) -> f64 {
    let m = eta * bl.powi(3);
    (bl.sin() - bl.tanh() * bl.cos() + m * (sech(bl) + bl.cos())) / (1.0 + m)
}

/// The first `count` flexible modes of the link on a hub of inertia `hub_inertia` (kg m^2).
///
/// The k-th root lies between the k-th clamped-free and the k-th pinned-free root; the bracket
/// is widened to the midpoints with the neighbouring roots, where the equation keeps its sign.
pub fn hub_modes(link: &Link, hub_inertia: f64, count: usize) -> Result<Vec<HubMode>, LinkError> {
    non_negative("hub_inertia", hub_inertia)?;
    mode_count("count", count)?;
    let l = link.length;
    let eta = hub_inertia / (link.rho_a * l.powi(3));
    let rule = gauss_legendre(20);
    let mut modes = Vec::with_capacity(count);
    for k in 1..=count {
        let lo = if k == 1 {
            0.5 * clamped_free_beta_l(1)
        } else {
            0.5 * (pinned_free_beta_l(k - 1) + clamped_free_beta_l(k))
        };
        let hi = 0.5 * (pinned_free_beta_l(k) + clamped_free_beta_l(k + 1));
        let f = |x: f64| hub_equation(x, eta);
        if (f(lo) < 0.0) == (f(hi) < 0.0) {
            return Err(LinkError::RootNotFound {
                equation: "hub",
                index: k,
            });
        }
        let bl = bisect(f, lo, hi);
        let beta = bl / l;
        let coeffs = hub_null_vector(bl, eta);
        let mut mode = HubMode {
            index: k,
            beta_l: bl,
            beta,
            length: l,
            coeffs,
        };
        let panels = 4 + 2 * k;
        let energy = integrate(&rule, 0.0, l, panels, |x| mode.phi(x).powi(2))
            + hub_inertia / link.rho_a * mode.derivative(0.0, 1).powi(2);
        let mut scale = 1.0 / energy.sqrt();
        if mode.derivative(0.0, 1) > 0.0 {
            scale = -scale;
        }
        mode.coeffs *= scale;
        modes.push(mode);
    }
    Ok(modes)
}

/// Coefficients `(P, Q, R, S)` solving the four boundary conditions at a root: the right
/// singular vector of the smallest singular value (rows are O(1) in this basis).
fn hub_null_vector(bl: f64, eta: f64) -> Vector4<f64> {
    let e = (-bl).exp();
    let m = eta * bl.powi(3);
    let w = 1.0 / (1.0 + m);
    let (s, c) = (bl.sin(), bl.cos());
    #[rustfmt::skip]
    let bc = Matrix4::new(
        // phi(0) = 0
        e, 1.0, 1.0, 0.0,
        // phi''(0)/b^2 + eta bl^3 phi'(0)/b = 0, scaled by 1/(1 + eta bl^3)
        e * (1.0 + m) * w, (1.0 - m) * w, -w, m * w,
        // phi''(l) = 0
        1.0, e, -c, -s,
        // phi'''(l) = 0
        1.0, -e, s, -c,
    );
    let svd = bc.svd(false, true);
    let v_t = svd.v_t.unwrap_or_else(Matrix4::identity);
    let mut best = 0;
    for i in 1..4 {
        if svd.singular_values[i] < svd.singular_values[best] {
            best = i;
        }
    }
    v_t.row(best).transpose()
}
