//! The rotating beam with a sliding particle (`model/beam_particle_8.flex`) on any number of
//! elements, assembled at run time from the element kernels of the eight-element model: the
//! element kernels take `x_e` and `h_e` and do not depend on the number of elements. Shared by
//! `benches/mesh.rs` and the assembly test.

use flexlink::arrow::{ArrowLdl, ArrowMatrix, WindowLdl};
use flexlink::assembly::HermiteMesh;
use flexlink_kernels::beam_particle_8 as k;

/// `u`, `theta` after the field.
const OTHERS: usize = 2;

/// One right-hand side's workspace: M and r in arrow storage, the factors, the element
/// stiffness (constant, evaluated once).
pub struct MeshBeam {
    pub mesh: HermiteMesh,
    pub p: k::Params,
    pub mass: ArrowMatrix,
    pub rhs: Vec<f64>,
    pub ldl: ArrowLdl,
    /// The factors of the fixed part of M, when the beam element's mass changes with the state
    /// only in the corner (`k::ELEMENT_MASS_VARIES`): then only the corner and the particle's
    /// element change, and each right-hand side factors a separator of the element's rows and
    /// the border.
    pub window: Option<WindowLdl>,
    stiffness: Vec<Element>,
}

/// One element's matrix.
type Element = [[f64; k::NE]; k::NE];

impl MeshBeam {
    pub fn new(elements: usize, p: k::Params) -> MeshBeam {
        let mesh = HermiteMesh::field_first(elements, 0.0, p.l, OTHERS);
        let shape = mesh.shape();
        // K is constant: one element's stiffness per element, from the full element kernel.
        let stiffness = (0..elements)
            .map(|e| {
                let mut t = k::ElementTerms::ZERO;
                k::eval_element(
                    &p,
                    mesh.node(e),
                    mesh.step,
                    &[0.0; k::NE],
                    &[0.0; k::NE],
                    &mut t,
                );
                t.stiffness
            })
            .collect::<Vec<_>>();
        let field_only = stiffness
            .iter()
            .all(|k| (0..k::NE).all(|i| (0..k::NE).all(|j| (i < 4 && j < 4) || k[i][j] == 0.0)));
        assert!(
            field_only,
            "the beam's stiffness couples the field coordinates only"
        );
        let mut beam = MeshBeam {
            rhs: vec![0.0; mesh.dimension],
            mass: ArrowMatrix::new(&shape),
            ldl: ArrowLdl::new(&shape),
            window: None,
            mesh,
            p,
            stiffness,
        };
        beam.window = beam.fixed_part();
        beam
    }

    /// The factors of the beam elements' fixed mass (band and border rows), `None` when an
    /// entry outside the corner changes with the state.
    fn fixed_part(&mut self) -> Option<WindowLdl> {
        if !k::ELEMENT_MASS_CHANGING
            .iter()
            .all(|&(i, j)| i >= 4 && j >= 4)
        {
            return None;
        }
        self.mass.clear();
        let (mut qe, mut qde) = ([0.0; k::NE], [0.0; k::NE]);
        let zero = vec![0.0; self.mesh.dimension];
        for e in 0..self.mesh.elements {
            self.mesh.gather((&zero, &zero), e, &mut qe, &mut qde);
            let mut t = k::ElementTerms::ZERO;
            k::mass_matrix_element(
                &self.p,
                self.mesh.node(e),
                self.mesh.step,
                &qe,
                &qde,
                &mut t,
            );
            for row in &mut t.mass[4..] {
                row[4..].fill(0.0);
            }
            self.mesh
                .scatter(e, &t.mass, &t.rhs, &mut self.mass, &mut self.rhs);
        }
        WindowLdl::new(&self.mass, 4).ok()
    }

    /// The number of coordinates.
    pub fn dimension(&self) -> usize {
        self.mesh.dimension
    }

    /// The terms outside the elements (the particle's rigid motion along the axis), as in the
    /// emitted `mass_and_rhs` of the eight-element model: `M[u][u]`, `M[theta][theta]` and
    /// `r[u]`, `r[theta]`.
    fn outside_terms(
        p: &k::Params,
        q: &[f64],
        qd: &[f64],
        inputs: &[f64; 2],
    ) -> ([f64; 2], [f64; 2]) {
        let n = q.len();
        let (u, theta, ud, thd) = (q[n - 2], q[n - 1], qd[n - 2], qd[n - 1]);
        (
            [p.m, p.m * u * u],
            [
                p.m * (u * thd * thd - theta.sin() * p.g) + inputs[1],
                inputs[0] - p.m * u * (p.g * theta.cos() + 2.0 * thd * ud),
            ],
        )
    }

    /// `r -= K q` on one element (the stiffness couples the field coordinates only, the first
    /// four).
    #[inline]
    fn subtract_stiffness(stiffness: &Element, qe: &[f64; k::NE], rhs: &mut [f64; k::NE]) {
        for (r, row) in rhs.iter_mut().zip(stiffness).take(4) {
            *r -= row[..4].iter().zip(qe).map(|(a, b)| a * b).sum::<f64>();
        }
    }

    /// Assembles M and `F = r - K q` at a state (`inputs` = `[tau, f]`).
    pub fn assemble(&mut self, q: &[f64], qd: &[f64], inputs: &[f64; 2]) {
        let (p, n) = (&self.p, self.mesh.dimension);
        let (iu, it) = (n - 2, n - 1);
        self.mass.clear();
        self.rhs.iter_mut().for_each(|x| *x = 0.0);
        let ([m_uu, m_tt], [r_u, r_t]) = Self::outside_terms(&self.p, q, qd, inputs);
        self.mass.add(iu, iu, m_uu);
        self.mass.add(it, it, m_tt);
        (self.rhs[iu], self.rhs[it]) = (r_u, r_t);
        let holder = self.mesh.locate(q[iu]);
        let (mut qe, mut qde) = ([0.0; k::NE], [0.0; k::NE]);
        for e in 0..self.mesh.elements {
            self.mesh.gather((q, qd), e, &mut qe, &mut qde);
            let mut t = k::ElementTerms::ZERO;
            let x_e = self.mesh.node(e);
            k::mass_and_rhs_element(p, x_e, self.mesh.step, &qe, &qde, &mut t);
            if e == holder {
                k::mass_and_rhs_particle(p, x_e, self.mesh.step, &qe, &qde, &mut t);
            }
            Self::subtract_stiffness(&self.stiffness[e], &qe, &mut t.rhs);
            self.mesh
                .scatter(e, &t.mass, &t.rhs, &mut self.mass, &mut self.rhs);
        }
    }

    /// One right-hand side: the accelerations into `out` with the fixed part of M factored
    /// once when there is one ([`MeshBeam::window`]), by [`MeshBeam::assembled_accelerations`]
    /// otherwise; `false` when M is not positive definite.
    pub fn accelerations(
        &mut self,
        q: &[f64],
        qd: &[f64],
        inputs: &[f64; 2],
        out: &mut [f64],
    ) -> bool {
        let Some(window) = self.window.as_mut() else {
            return self.assembled_accelerations(q, qd, inputs, out);
        };
        let (p, n) = (&self.p, self.mesh.dimension);
        let (iu, it) = (n - 2, n - 1);
        let holder = self.mesh.locate(q[iu]);
        // The holder's field coordinates are band rows `2 e - 2 .. 2 e + 2` (from 0 at the
        // clamped node).
        let first = (2 * holder).saturating_sub(2);
        if window.begin(first..2 * holder + 2).is_err() {
            return false;
        }
        out.iter_mut().for_each(|x| *x = 0.0);
        let ([m_uu, m_tt], [r_u, r_t]) = Self::outside_terms(&self.p, q, qd, inputs);
        window.add_symmetric(iu, iu, m_uu);
        window.add_symmetric(it, it, m_tt);
        (out[iu], out[it]) = (r_u, r_t);
        let (mut qe, mut qde) = ([0.0; k::NE], [0.0; k::NE]);
        // What every element shares (the hub angle's sine and cosine, ...), once.
        self.mesh.gather((q, qd), 0, &mut qe, &mut qde);
        let mut shared = [0.0; k::ELEMENT_SHARED];
        k::element_shared(p, &qe, &qde, &mut shared);
        // The border's rows and corner summed over the elements, added once.
        let mut border_rhs = [0.0; 2];
        let mut corner = [[0.0; 2]; 2];
        let mut c = k::ElementChange::ZERO;
        for e in 0..self.mesh.elements {
            self.mesh.gather((q, qd), e, &mut qe, &mut qde);
            let x_e = self.mesh.node(e);
            k::rhs_and_changing_mass_element(p, x_e, self.mesh.step, &qe, &qde, &shared, &mut c);
            Self::subtract_stiffness(&self.stiffness[e], &qe, &mut c.rhs);
            // Local field coordinate `i` is model coordinate `2 e + i - 2`.
            let lo = if e == 0 { 2 } else { 0 };
            for (x, r) in out[2 * e + lo - 2..2 * e + 2].iter_mut().zip(&c.rhs[lo..4]) {
                *x += r;
            }
            border_rhs[0] += c.rhs[4];
            border_rhs[1] += c.rhs[5];
            // The beam's fixed entries are in the factors; its corner changes.
            for (&(i, j), v) in k::ELEMENT_MASS_CHANGING.iter().zip(&c.mass) {
                corner[j - 4][i - 4] += v; // `i <= j`: the lower triangle at (j, i)
            }
            if e == holder {
                let mut t = k::ElementTerms::ZERO;
                k::mass_and_rhs_particle(p, x_e, self.mesh.step, &qe, &qde, &mut t);
                for i in 0..k::NE {
                    let Some(g) = self.mesh.dof(e, i) else {
                        continue;
                    };
                    out[g] += t.rhs[i];
                    for j in 0..=i {
                        if let Some(h) = self.mesh.dof(e, j) {
                            window.add_symmetric(g, h, t.mass[i][j]);
                        }
                    }
                }
            }
        }
        out[iu] += border_rhs[0];
        out[it] += border_rhs[1];
        window.add_symmetric(iu, iu, corner[0][0]);
        window.add_symmetric(it, iu, corner[1][0]);
        window.add_symmetric(it, it, corner[1][1]);
        if !window.factor() {
            return false;
        }
        window.solve_in_place(out);
        true
    }

    /// One right-hand side: assemble M and F whole, factor, solve the accelerations into
    /// `out`; `false` when M is not positive definite.
    pub fn assembled_accelerations(
        &mut self,
        q: &[f64],
        qd: &[f64],
        inputs: &[f64; 2],
        out: &mut [f64],
    ) -> bool {
        self.assemble(q, qd, inputs);
        if !self.ldl.factor(&self.mass) {
            return false;
        }
        out.copy_from_slice(&self.rhs);
        self.ldl.solve_in_place(out);
        true
    }
}

/// A smooth state of the beam: a bent beam, the particle at `u`, the hub at `theta`.
pub fn state(n: usize, u: f64, theta: f64) -> (Vec<f64>, Vec<f64>) {
    let elements = (n - 2) / 2;
    let mut q = vec![0.0; n];
    let mut qd = vec![0.0; n];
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
