//! Hand-written models with known physics, shared by the runtime's integration tests.
#![allow(dead_code)]

use flexlink::model::{Const, EvalError, Evaluation, Model, ModelError};
use nalgebra::{SMatrix, SVector};

fn names(list: &[&str]) -> Vec<String> {
    list.iter().map(|s| s.to_string()).collect()
}

fn set(model: &str, target: &mut [f64], values: &[f64]) -> Result<(), ModelError> {
    if values.len() != target.len() {
        return Err(ModelError::ParameterCount {
            model: model.into(),
            expected: target.len(),
            got: values.len(),
        });
    }
    target.copy_from_slice(values);
    Ok(())
}

/// A simple pendulum of mass `m` on a massless rod `l`, angle `phi` from the downward
/// vertical, driven by a torque `tau`: `m l^2 phi'' = -m g l sin(phi) + tau`.
pub struct Pendulum {
    pub names: [Vec<String>; 3],
    /// m, l, g
    pub p: [f64; 3],
}

impl Pendulum {
    pub fn new(m: f64, l: f64, g: f64) -> Self {
        Pendulum {
            names: [names(&["phi"]), names(&["m", "l", "g"]), names(&["tau"])],
            p: [m, l, g],
        }
    }
}

impl Model<Const<1>> for Pendulum {
    fn name(&self) -> &str {
        "pendulum"
    }
    fn coordinates(&self) -> &[String] {
        &self.names[0]
    }
    fn parameters(&self) -> &[String] {
        &self.names[1]
    }
    fn inputs(&self) -> &[String] {
        &self.names[2]
    }
    fn set_parameters(&mut self, values: &[f64]) -> Result<(), ModelError> {
        set("pendulum", &mut self.p, values)
    }
    fn eval(
        &self,
        q: &SVector<f64, 1>,
        qd: &SVector<f64, 1>,
        u: &[f64],
        out: &mut Evaluation<Const<1>>,
    ) -> Result<(), EvalError> {
        let [m, l, g] = self.p;
        out.mass[(0, 0)] = m * l * l;
        out.stiffness[(0, 0)] = 0.0;
        out.rhs[0] = -m * g * l * q[0].sin() + u[0];
        out.kinetic = 0.5 * m * l * l * qd[0] * qd[0];
        out.potential = -m * g * l * q[0].cos();
        Ok(())
    }
    fn generalized_forces(
        &self,
        _: &SVector<f64, 1>,
        _: &SVector<f64, 1>,
        u: &[f64],
        out: &mut SVector<f64, 1>,
    ) -> Result<(), EvalError> {
        out[0] = u[0];
        Ok(())
    }
}

/// A chain of two masses and two springs fixed at one end, pushed by `f` on the second mass:
/// linear, with eigenvalues of `(K, M)` in closed form.
pub struct Chain {
    pub names: [Vec<String>; 3],
    /// m1, m2, k1, k2
    pub p: [f64; 4],
}

impl Chain {
    pub fn new(m1: f64, m2: f64, k1: f64, k2: f64) -> Self {
        Chain {
            names: [
                names(&["x1", "x2"]),
                names(&["m1", "m2", "k1", "k2"]),
                names(&["f"]),
            ],
            p: [m1, m2, k1, k2],
        }
    }
    pub fn mass_stiffness(&self) -> (SMatrix<f64, 2, 2>, SMatrix<f64, 2, 2>) {
        let [m1, m2, k1, k2] = self.p;
        (
            SMatrix::<f64, 2, 2>::new(m1, 0.0, 0.0, m2),
            SMatrix::<f64, 2, 2>::new(k1 + k2, -k2, -k2, k2),
        )
    }
}

impl Model<Const<2>> for Chain {
    fn name(&self) -> &str {
        "chain"
    }
    fn coordinates(&self) -> &[String] {
        &self.names[0]
    }
    fn parameters(&self) -> &[String] {
        &self.names[1]
    }
    fn inputs(&self) -> &[String] {
        &self.names[2]
    }
    fn set_parameters(&mut self, values: &[f64]) -> Result<(), ModelError> {
        set("chain", &mut self.p, values)
    }
    fn eval(
        &self,
        q: &SVector<f64, 2>,
        qd: &SVector<f64, 2>,
        u: &[f64],
        out: &mut Evaluation<Const<2>>,
    ) -> Result<(), EvalError> {
        let (m, k) = self.mass_stiffness();
        out.mass = m;
        out.stiffness = k;
        out.rhs = SVector::<f64, 2>::new(0.0, u[0]);
        out.kinetic = 0.5 * (qd.transpose() * m * qd)[0];
        out.potential = 0.5 * (q.transpose() * k * q)[0];
        Ok(())
    }
    fn generalized_forces(
        &self,
        _: &SVector<f64, 2>,
        _: &SVector<f64, 2>,
        u: &[f64],
        out: &mut SVector<f64, 2>,
    ) -> Result<(), EvalError> {
        *out = SVector::<f64, 2>::new(0.0, u[0]);
        Ok(())
    }
}

/// A rigid bar of hub inertia `i` rotating in a horizontal plane, with a bead of mass `m`
/// sliding along it at radius `u`; torque `tau` on the hub, axial force `f` on the bead:
/// `(I + m u^2) theta'' + 2 m u u' theta' = tau`, `m u'' - m u theta'^2 = f`.
pub struct BeadBar {
    pub names: [Vec<String>; 4],
    /// i, m
    pub p: [f64; 2],
}

impl BeadBar {
    pub fn new(i: f64, m: f64) -> Self {
        BeadBar {
            names: [
                names(&["u", "theta"]),
                names(&["i", "m"]),
                names(&["tau", "f"]),
                names(&["x_bead", "y_bead"]),
            ],
            p: [i, m],
        }
    }
}

impl Model<Const<2>> for BeadBar {
    fn name(&self) -> &str {
        "bead_bar"
    }
    fn coordinates(&self) -> &[String] {
        &self.names[0]
    }
    fn parameters(&self) -> &[String] {
        &self.names[1]
    }
    fn inputs(&self) -> &[String] {
        &self.names[2]
    }
    fn outputs(&self) -> &[String] {
        &self.names[3]
    }
    fn set_parameters(&mut self, values: &[f64]) -> Result<(), ModelError> {
        set("bead_bar", &mut self.p, values)
    }
    fn eval(
        &self,
        q: &SVector<f64, 2>,
        qd: &SVector<f64, 2>,
        x: &[f64],
        out: &mut Evaluation<Const<2>>,
    ) -> Result<(), EvalError> {
        let [i, m] = self.p;
        let (u, ud, thd) = (q[0], qd[0], qd[1]);
        out.mass = SMatrix::<f64, 2, 2>::new(m, 0.0, 0.0, i + m * u * u);
        out.stiffness = SMatrix::zeros();
        out.rhs = SVector::<f64, 2>::new(m * u * thd * thd + x[1], -2.0 * m * u * ud * thd + x[0]);
        out.kinetic = 0.5 * m * ud * ud + 0.5 * (i + m * u * u) * thd * thd;
        out.potential = 0.0;
        Ok(())
    }
    fn generalized_forces(
        &self,
        _: &SVector<f64, 2>,
        _: &SVector<f64, 2>,
        x: &[f64],
        out: &mut SVector<f64, 2>,
    ) -> Result<(), EvalError> {
        *out = SVector::<f64, 2>::new(x[1], x[0]);
        Ok(())
    }
    fn eval_outputs(
        &self,
        q: &SVector<f64, 2>,
        _: &SVector<f64, 2>,
        out: &mut [f64],
    ) -> Result<(), EvalError> {
        out[0] = q[0] * q[1].cos();
        out[1] = q[0] * q[1].sin();
        Ok(())
    }
}

/// One cubic Hermite beam element clamped at `x = 0` (tip deflection `q1`, tip slope `q2`),
/// with the textbook consistent mass and stiffness matrices: the clamped beam of the seed at a
/// fixed hub angle.
pub struct Cantilever {
    pub names: [Vec<String>; 3],
    /// rho_a, ei, l
    pub p: [f64; 3],
}

impl Cantilever {
    pub fn new(rho_a: f64, ei: f64, l: f64) -> Self {
        Cantilever {
            names: [
                names(&["q1", "q2"]),
                names(&["rho_a", "ei", "l"]),
                names(&[]),
            ],
            p: [rho_a, ei, l],
        }
    }
    pub fn mass_stiffness(&self) -> (SMatrix<f64, 2, 2>, SMatrix<f64, 2, 2>) {
        let [rho_a, ei, l] = self.p;
        let m = SMatrix::<f64, 2, 2>::new(156.0, -22.0 * l, -22.0 * l, 4.0 * l * l)
            * (rho_a * l / 420.0);
        let k = SMatrix::<f64, 2, 2>::new(12.0, -6.0 * l, -6.0 * l, 4.0 * l * l) * (ei / l.powi(3));
        (m, k)
    }
}

impl Model<Const<2>> for Cantilever {
    fn name(&self) -> &str {
        "cantilever"
    }
    fn coordinates(&self) -> &[String] {
        &self.names[0]
    }
    fn parameters(&self) -> &[String] {
        &self.names[1]
    }
    fn inputs(&self) -> &[String] {
        &self.names[2]
    }
    fn set_parameters(&mut self, values: &[f64]) -> Result<(), ModelError> {
        set("cantilever", &mut self.p, values)
    }
    fn eval(
        &self,
        q: &SVector<f64, 2>,
        qd: &SVector<f64, 2>,
        _: &[f64],
        out: &mut Evaluation<Const<2>>,
    ) -> Result<(), EvalError> {
        let (m, k) = self.mass_stiffness();
        out.mass = m;
        out.stiffness = k;
        out.rhs = SVector::zeros();
        out.kinetic = 0.5 * (qd.transpose() * m * qd)[0];
        out.potential = 0.5 * (q.transpose() * k * q)[0];
        Ok(())
    }
    fn generalized_forces(
        &self,
        _: &SVector<f64, 2>,
        _: &SVector<f64, 2>,
        _: &[f64],
        out: &mut SVector<f64, 2>,
    ) -> Result<(), EvalError> {
        *out = SVector::zeros();
        Ok(())
    }
}

/// `x'' = 2 x^3`, whose solution from `x = 1, x' = 1` is `1 / (1 - t)`: it blows up at `t = 1`.
pub struct Blowup {
    pub names: [Vec<String>; 3],
}

impl Blowup {
    pub fn new() -> Self {
        Blowup {
            names: [names(&["x"]), names(&[]), names(&[])],
        }
    }
}

impl Model<Const<1>> for Blowup {
    fn name(&self) -> &str {
        "blowup"
    }
    fn coordinates(&self) -> &[String] {
        &self.names[0]
    }
    fn parameters(&self) -> &[String] {
        &self.names[1]
    }
    fn inputs(&self) -> &[String] {
        &self.names[2]
    }
    fn set_parameters(&mut self, _: &[f64]) -> Result<(), ModelError> {
        Ok(())
    }
    fn eval(
        &self,
        q: &SVector<f64, 1>,
        qd: &SVector<f64, 1>,
        _: &[f64],
        out: &mut Evaluation<Const<1>>,
    ) -> Result<(), EvalError> {
        out.mass[(0, 0)] = 1.0;
        out.rhs[0] = 2.0 * q[0].powi(3);
        out.kinetic = 0.5 * qd[0] * qd[0];
        out.potential = -0.5 * q[0].powi(4);
        Ok(())
    }
    fn generalized_forces(
        &self,
        _: &SVector<f64, 1>,
        _: &SVector<f64, 1>,
        _: &[f64],
        out: &mut SVector<f64, 1>,
    ) -> Result<(), EvalError> {
        out[0] = 0.0;
        Ok(())
    }
}

/// `N` equal masses `m` in a line joined by springs `k`, the first tied to a wall, the last
/// free: the lumped-mass picture of a many-element beam, stiff for large `N`. Its frequencies
/// are `w_j = 2 sqrt(k/m) sin((2j - 1) pi / (2 (2N + 1)))` with mode shapes
/// `phi_i = sin((2j - 1) pi i / (2N + 1))`, `i = 1..N`.
pub struct ChainN<const N: usize> {
    pub names: [Vec<String>; 3],
    /// m, k
    pub p: [f64; 2],
}

impl<const N: usize> ChainN<N> {
    pub fn new(m: f64, k: f64) -> Self {
        let coords = (1..=N).map(|i| format!("x{i}")).collect();
        ChainN {
            names: [coords, names(&["m", "k"]), names(&[])],
            p: [m, k],
        }
    }
    pub fn frequency(&self, j: usize) -> f64 {
        let [m, k] = self.p;
        2.0 * (k / m).sqrt()
            * ((2 * j - 1) as f64 * std::f64::consts::PI / (2 * (2 * N + 1)) as f64).sin()
    }
    pub fn mode(&self, j: usize) -> SVector<f64, N> {
        SVector::from_fn(|i, _| {
            ((2 * j - 1) as f64 * std::f64::consts::PI * (i + 1) as f64 / (2 * N + 1) as f64).sin()
        })
    }
    fn stiffness(&self) -> SMatrix<f64, N, N> {
        let k = self.p[1];
        SMatrix::from_fn(|i, j| {
            if i == j {
                if i + 1 == N {
                    k
                } else {
                    2.0 * k
                }
            } else if i.abs_diff(j) == 1 {
                -k
            } else {
                0.0
            }
        })
    }
}

impl<const N: usize> Model<Const<N>> for ChainN<N> {
    fn name(&self) -> &str {
        "chain_n"
    }
    fn coordinates(&self) -> &[String] {
        &self.names[0]
    }
    fn parameters(&self) -> &[String] {
        &self.names[1]
    }
    fn inputs(&self) -> &[String] {
        &self.names[2]
    }
    fn set_parameters(&mut self, values: &[f64]) -> Result<(), ModelError> {
        set("chain_n", &mut self.p, values)
    }
    fn eval(
        &self,
        q: &SVector<f64, N>,
        qd: &SVector<f64, N>,
        _: &[f64],
        out: &mut Evaluation<Const<N>>,
    ) -> Result<(), EvalError> {
        let m = self.p[0];
        out.mass = SMatrix::identity() * m;
        out.stiffness = self.stiffness();
        out.rhs = SVector::zeros();
        out.kinetic = 0.5 * m * qd.norm_squared();
        out.potential = 0.5 * (q.transpose() * out.stiffness * q)[0];
        Ok(())
    }
    fn generalized_forces(
        &self,
        _: &SVector<f64, N>,
        _: &SVector<f64, N>,
        _: &[f64],
        out: &mut SVector<f64, N>,
    ) -> Result<(), EvalError> {
        *out = SVector::zeros();
        Ok(())
    }
}
