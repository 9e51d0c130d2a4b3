//! Prescribed (rheonomic) coordinates: some coordinates follow given functions of time, the
//! others move under the equations of motion, and the generalized force each prescribed
//! coordinate needs to follow its law is what the run measures.
//!
//! With `F = r - K q`, the equations `M q'' = F + Q` split into free coordinates `u` (no
//! extra force, `Q_u = 0`) and prescribed ones `p` (`q''_p` known, `Q_p` unknown):
//!
//! ```text
//! M_uu q''_u = F_u - M_up q''_p            the motion of the free coordinates
//! Q_p        = M_pu q''_u + M_pp q''_p - F_p  the force the law needs
//! ```
//!
//! [`Rheonomic`] wraps any [`SecondOrderSystem`] and presents the same dimension to the
//! integrators: every evaluation overwrites the prescribed entries of `q` and `q'` by the
//! law's exact values, and the mass matrix it hands out is `M` with the prescribed rows and
//! columns replaced by the identity and the force `(F_u - M_up q''_p, q''_p)`, so that any
//! method (explicit, implicit, with dense output) integrates the reduced system unchanged and
//! the prescribed coordinates' accelerations come out as the law's.

use crate::dynamics::{solve_mass, DynamicsError, SecondOrderSystem};
use crate::integrate::State;
use crate::linalg::{copy_matrix, Allocator, Const, DefaultAllocator, Dim, Matrix, Vector};
use crate::linalg::{ArrowShape, MassSolver};

/// The law of the prescribed coordinates: their values, velocities and accelerations at `t`,
/// in the order the coordinates were given. Must not allocate.
pub trait Motion {
    /// Writes `q_p(t)`, `q_p'(t)`, `q_p''(t)`.
    fn motion(&mut self, t: f64, q: &mut [f64], v: &mut [f64], a: &mut [f64]);
}

impl<F: FnMut(f64, &mut [f64], &mut [f64], &mut [f64])> Motion for F {
    fn motion(&mut self, t: f64, q: &mut [f64], v: &mut [f64], a: &mut [f64]) {
        self(t, q, v, a)
    }
}

/// A system whose coordinates `index` follow a [`Motion`]; see the module docs. With no
/// prescribed coordinate every call passes straight through to the wrapped system.
pub struct Rheonomic<S, P, D: Dim>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    inner: S,
    motion: P,
    index: Vec<usize>,
    /// The law at the last time asked for: values, velocities, accelerations.
    law: [Vec<f64>; 3],
    /// The generalized forces the law needs at the last [`Rheonomic::forces`] state.
    forces: Vec<f64>,
    /// The state with the law imposed, and a trial acceleration with it imposed.
    q: Vector<D>,
    qd: Vector<D>,
    x: Vector<D>,
    /// `M` and `F` of the wrapped system, their reduced forms, and a solution.
    /// Made on first use (only a run with prescribed coordinates reduces M).
    mass: Option<Matrix<D>>,
    force: Vector<D>,
    reduced: Option<Matrix<D>>,
    rhs: Vector<D>,
    solver: MassSolver<D>,
}

impl<S, P: Motion, D: Dim> Rheonomic<S, P, D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// Wraps `inner` of dimension `dim`, with coordinates `index` following `motion`; `shape`
    /// is the mass matrix's structure (replacing rows and columns by the identity keeps it).
    pub fn new(inner: S, motion: P, index: Vec<usize>, dim: D, shape: Option<ArrowShape>) -> Self {
        let zero = Vector::zeros_generic(dim, Const::<1>);
        let k = index.len();
        Rheonomic {
            inner,
            motion,
            law: [vec![0.0; k], vec![0.0; k], vec![0.0; k]],
            forces: vec![0.0; k],
            index,
            q: zero.clone(),
            qd: zero.clone(),
            x: zero.clone(),
            mass: None,
            force: zero.clone(),
            reduced: None,
            rhs: zero,
            solver: MassSolver::new(dim, shape.as_ref()),
        }
    }

    /// The wrapped system.
    pub fn inner(&mut self) -> &mut S {
        &mut self.inner
    }

    /// The prescribed coordinates, by index.
    pub fn prescribed(&self) -> &[usize] {
        &self.index
    }

    /// Overwrites the prescribed entries of a state by the law's values at its time.
    pub fn impose(&mut self, s: &mut State<D>) {
        if self.index.is_empty() {
            return;
        }
        self.eval_law(s.t);
        write_law(&self.index, &self.law, &mut s.q, &mut s.qd);
    }

    fn eval_law(&mut self, t: f64) {
        let [q, v, a] = &mut self.law;
        self.motion.motion(t, q, v, a);
    }

    /// The law at `t` into the scratch state (from `q`, `q'`).
    fn imposed(&mut self, t: f64, q: &Vector<D>, qd: &Vector<D>) {
        self.eval_law(t);
        self.q.copy_from(q);
        self.qd.copy_from(qd);
        write_law(&self.index, &self.law, &mut self.q, &mut self.qd);
    }
}

impl<S: SecondOrderSystem<D>, P: Motion, D: Dim> Rheonomic<S, P, D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    /// `M`, `F` at the imposed state into `mass`, `force`, and the reduced system into
    /// `reduced`, `rhs`.
    fn reduce(&mut self, t: f64, q: &Vector<D>, qd: &Vector<D>) -> Result<(), DynamicsError> {
        self.imposed(t, q, qd);
        let dim = D::from_usize(q.len());
        let mass = self
            .mass
            .get_or_insert_with(|| Matrix::zeros_generic(dim, dim));
        let reduced = self
            .reduced
            .get_or_insert_with(|| Matrix::zeros_generic(dim, dim));
        self.inner
            .mass_and_force(t, &self.q, &self.qd, mass, &mut self.force)?;
        copy_matrix(reduced, mass);
        self.rhs.copy_from(&self.force);
        let n = self.rhs.len();
        for (k, &p) in self.index.iter().enumerate() {
            let a = self.law[2][k];
            for i in 0..n {
                self.rhs[i] -= mass[(i, p)] * a;
            }
        }
        for (k, &p) in self.index.iter().enumerate() {
            for i in 0..n {
                reduced[(i, p)] = 0.0;
                reduced[(p, i)] = 0.0;
            }
            reduced[(p, p)] = 1.0;
            self.rhs[p] = self.law[2][k];
        }
        Ok(())
    }

    /// Solves the reduced system at the last [`Self::reduce`] into `rhs`.
    fn solve_reduced(&mut self, t: f64) -> Result<(), DynamicsError> {
        let Some(reduced) = &self.reduced else {
            return Ok(());
        };
        solve_mass(&mut self.solver, reduced, &mut self.rhs, t, || {
            self.inner.describe_state(&self.q, &self.qd)
        })?;
        if !self.rhs.iter().all(|x| x.is_finite()) {
            return Err(DynamicsError::NonFinite {
                what: "acceleration".into(),
                t,
                state: self.inner.describe_state(&self.q, &self.qd),
            });
        }
        Ok(())
    }

    /// The generalized forces `Q_p = M_pu q''_u + M_pp q''_p - F_p` the law needs at a state,
    /// one per prescribed coordinate (empty without any).
    pub fn forces(
        &mut self,
        t: f64,
        q: &Vector<D>,
        qd: &Vector<D>,
    ) -> Result<&[f64], DynamicsError> {
        if self.index.is_empty() {
            return Ok(&self.forces);
        }
        self.reduce(t, q, qd)?;
        self.solve_reduced(t)?;
        let n = self.rhs.len();
        let Some(mass) = &self.mass else {
            return Ok(&self.forces);
        };
        for (k, &p) in self.index.iter().enumerate() {
            let mut f = -self.force[p];
            for j in 0..n {
                f += mass[(p, j)] * self.rhs[j];
            }
            self.forces[k] = f;
        }
        Ok(&self.forces)
    }

    /// The power `Q_p . q'_p` the law's forces put in at a state (zero without any).
    pub fn force_power(
        &mut self,
        t: f64,
        q: &Vector<D>,
        qd: &Vector<D>,
    ) -> Result<f64, DynamicsError> {
        self.forces(t, q, qd)?;
        // The law's velocities at `t` (`reduce` evaluated it there).
        Ok(self
            .forces
            .iter()
            .zip(&self.law[1])
            .map(|(f, v)| f * v)
            .sum())
    }
}

impl<S: SecondOrderSystem<D>, P: Motion, D: Dim> SecondOrderSystem<D> for Rheonomic<S, P, D>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    fn mass_and_force(
        &mut self,
        t: f64,
        q: &Vector<D>,
        qd: &Vector<D>,
        mass: &mut Matrix<D>,
        force: &mut Vector<D>,
    ) -> Result<(), DynamicsError> {
        if self.index.is_empty() {
            return self.inner.mass_and_force(t, q, qd, mass, force);
        }
        self.reduce(t, q, qd)?;
        if let Some(reduced) = &self.reduced {
            copy_matrix(mass, reduced);
        }
        force.copy_from(&self.rhs);
        Ok(())
    }

    fn describe_state(&self, q: &Vector<D>, qd: &Vector<D>) -> String {
        self.inner.describe_state(q, qd)
    }

    fn element(&self, q: &Vector<D>) -> Option<usize> {
        self.inner.element(q)
    }

    fn residual(
        &mut self,
        t: f64,
        q: &Vector<D>,
        qd: &Vector<D>,
        x: &Vector<D>,
        out: &mut Vector<D>,
    ) -> Result<bool, DynamicsError> {
        if self.index.is_empty() {
            return self.inner.residual(t, q, qd, x, out);
        }
        Ok(false)
    }

    fn residual_scale(
        &mut self,
        t: f64,
        q: &Vector<D>,
        qd: &Vector<D>,
        x: &Vector<D>,
        out: &mut Vector<D>,
    ) -> Result<bool, DynamicsError> {
        if self.index.is_empty() {
            return self.inner.residual_scale(t, q, qd, x, out);
        }
        Ok(false)
    }

    fn newton_matrix_arrow(
        &mut self,
        t: f64,
        q: &Vector<D>,
        qd: &Vector<D>,
        x: &Vector<D>,
        c_q: f64,
        c_v: f64,
        out: &mut crate::linalg::ArrowLu,
    ) -> Result<bool, DynamicsError> {
        if self.index.is_empty() {
            return self.inner.newton_matrix_arrow(t, q, qd, x, c_q, c_v, out);
        }
        Ok(false)
    }

    fn newton_matrix(
        &mut self,
        t: f64,
        q: &Vector<D>,
        qd: &Vector<D>,
        x: &Vector<D>,
        c_q: f64,
        c_v: f64,
        out: &mut Matrix<D>,
    ) -> Result<bool, DynamicsError> {
        if self.index.is_empty() {
            return self.inner.newton_matrix(t, q, qd, x, c_q, c_v, out);
        }
        self.imposed(t, q, qd);
        self.x.copy_from(x);
        for (k, &p) in self.index.iter().enumerate() {
            self.x[p] = self.law[2][k];
        }
        if !self
            .inner
            .newton_matrix(t, &self.q, &self.qd, &self.x, c_q, c_v, out)?
        {
            return Ok(false);
        }
        // The residual's prescribed rows are `x_p - q''_p`, and no row depends on `x_p`.
        let n = x.len();
        for &p in &self.index {
            for i in 0..n {
                out[(i, p)] = 0.0;
                out[(p, i)] = 0.0;
            }
            out[(p, p)] = 1.0;
        }
        Ok(true)
    }

    fn acceleration(
        &mut self,
        t: f64,
        q: &Vector<D>,
        qd: &Vector<D>,
        out: &mut Vector<D>,
    ) -> Result<(), DynamicsError> {
        if self.index.is_empty() {
            return self.inner.acceleration(t, q, qd, out);
        }
        if !(q.iter().all(|x| x.is_finite()) && qd.iter().all(|x| x.is_finite())) {
            return Err(DynamicsError::NonFinite {
                what: "state".into(),
                t,
                state: self.inner.describe_state(q, qd),
            });
        }
        self.reduce(t, q, qd)?;
        self.solve_reduced(t)?;
        out.copy_from(&self.rhs);
        Ok(())
    }
}

/// The law's values and velocities (`law[0]`, `law[1]`, last evaluated) into the prescribed
/// entries `index` of a state.
fn write_law<D: Dim>(index: &[usize], law: &[Vec<f64>; 3], q: &mut Vector<D>, qd: &mut Vector<D>)
where
    DefaultAllocator: Allocator<D>,
{
    for (k, &i) in index.iter().enumerate() {
        q[i] = law[0][k];
        qd[i] = law[1][k];
    }
}
