//! [`AssembledMesh`]: the runtime of every mesh model. It assembles the element kernels of an
//! [`ElementSource`] over the mesh straight into arrow storage, owns the factorization, and
//! gives the integrators what they need in O(N) time and memory: the accelerations, the
//! residual `M x - (r - K q)` of an implicit step, and Newton's matrix with its exact
//! derivatives in arrow form. Dense matrices are formed only when asked for
//! ([`AssembledMesh::eval_dense`], [`AssembledMesh::jacobians_dense`]: eigen, linearization).

use std::cell::RefCell;

use flexlink_codegen::{ir::Block, ir::Slot};

use super::source::{ElementSource, ElementState, LocalTerms, RestState, Terms};
use super::HermiteMesh;
use crate::linalg::{ArrowLdl, ArrowLu, ArrowMatrix, ArrowShape, WindowLdl};
use crate::model::EvalError;

mod dense;
mod product;
mod window;

use product::ProductChoice;

/// Buffers of one evaluation, sized once.
#[derive(Clone, Debug)]
struct Work {
    local: LocalTerms,
    qe: Vec<f64>,
    qde: Vec<f64>,
    qdde: Vec<f64>,
    /// One element's part of `M x`.
    ye: Vec<f64>,
    mass: ArrowMatrix,
    ldl: ArrowLdl,
    /// The constant K at the current parameters, once evaluated.
    stiffness: Option<ArrowMatrix>,
    /// `r`, then `F = r - K q`.
    force: Vec<f64>,
    /// `-K q` (compensated) or `|K| |q|` alone, for the scale of the residual's rounding.
    product_terms: Vec<f64>,
    /// `dr/du` of the last Newton matrix, column-major (`k * n + i`).
    rhs_input: Vec<f64>,
    /// The state K was last evaluated at (zeros).
    zeros: Vec<f64>,
    /// The factors of the fixed part of M, once made for the current parameters (`Some(None)`
    /// when the source has no kernels of the changing part, or they do not fit).
    window: Option<Option<Window>>,
    /// Which product `K q` the residual takes.
    product: ProductChoice,
}

/// Which product of `K q` the residual of [`AssembledMesh::residual`] takes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum StiffnessProduct {
    /// [`ArrowMatrix::mul_sub`].
    Plain,
    /// [`ArrowMatrix::mul_sub_compensated`].
    Compensated,
}

/// The fixed part of M factored once, for a right-hand side that factors only the
/// separator of the particle's element and the border ([`WindowLdl`]).
#[derive(Clone, Debug)]
struct Window {
    ldl: WindowLdl,
    /// The fixed entries of the border's corner summed over the elements, `(i, j, v)` in
    /// model indices: [`WindowLdl::begin`] leaves the corner to each right-hand side.
    corner: Vec<(usize, usize, f64)>,
    /// The changing entries (model indices) and their sums over the elements.
    changing: Vec<(usize, usize)>,
    sums: Vec<f64>,
    /// The elements' right-hand side on the coordinates after the field, summed.
    border_rhs: Vec<f64>,
    /// Local values of one element's changing part, and the shared values.
    changes: Vec<f64>,
    shared: Vec<f64>,
}

/// A mesh model's element kernels assembled over its mesh in arrow storage.
#[derive(Clone, Debug)]
pub struct AssembledMesh<S> {
    source: S,
    layout: HermiteMesh,
    inputs: usize,
    /// The model index of the selecting coordinate.
    selecting: Option<usize>,
    /// Why the nodes could not be placed at the current parameters.
    nodes_error: Option<EvalError>,
    work: RefCell<Work>,
}

/// Where the selecting coordinate lies on the mesh.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Holder {
    /// The element holding it (the lower one at a shared node, the end ones outside).
    pub element: usize,
    /// Whether it lies on the mesh.
    pub inside: bool,
    /// Its model index and value.
    pub coordinate: (usize, f64),
    /// The first and last node.
    pub ends: (f64, f64),
}

/// Whether an assembly pass adds the particle's terms on the element that holds it (the
/// fixed part of M is the beam's alone).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Particle {
    On,
    Off,
}

impl<S: ElementSource> AssembledMesh<S> {
    /// The assembly of `source` over `elements` elements whose field starts at model index
    /// `field_start`, the element coordinates after the field's four being the model's
    /// `others`, among `dimension` coordinates and `inputs` inputs.
    pub fn new(
        source: S,
        elements: usize,
        field_start: usize,
        others: Vec<usize>,
        dimension: usize,
        inputs: usize,
    ) -> AssembledMesh<S> {
        let ne = source.local_len();
        let layout = HermiteMesh {
            elements,
            lower: f64::NAN,
            step: f64::NAN,
            field_start,
            others,
            dimension,
        };
        let shape = layout.shape();
        let selecting = source.selecting().and_then(|c| layout.dof(0, c));
        let work = Work {
            local: LocalTerms::new(ne),
            qe: vec![0.0; ne],
            qde: vec![0.0; ne],
            qdde: vec![0.0; ne],
            ye: vec![0.0; ne],
            mass: ArrowMatrix::new(&shape),
            ldl: ArrowLdl::new(&shape),
            stiffness: None,
            force: vec![0.0; dimension],
            product_terms: vec![0.0; dimension],
            rhs_input: vec![0.0; dimension * inputs],
            zeros: vec![0.0; dimension.max(inputs)],
            window: None,
            product: ProductChoice::new(dimension),
        };
        let mut mesh = AssembledMesh {
            source,
            layout,
            inputs,
            selecting,
            nodes_error: None,
            work: RefCell::new(work),
        };
        mesh.place_nodes();
        mesh
    }

    /// The element source.
    pub fn source(&self) -> &S {
        &self.source
    }

    /// The element source, to change how it evaluates (not what: the assembly's layout and
    /// factors stay valid).
    pub(crate) fn source_mut(&mut self) -> &mut S {
        &mut self.source
    }

    /// The mesh and where element coordinates go.
    pub fn layout(&self) -> &HermiteMesh {
        &self.layout
    }

    /// The arrow pattern of M, K and Newton's matrix.
    pub fn shape(&self) -> ArrowShape {
        self.layout.shape()
    }

    /// The model index of the coordinate that selects the particle's element.
    pub fn selecting(&self) -> Option<usize> {
        self.selecting
    }

    /// Sets the parameters: the source's, the nodes, and K evaluated anew when next needed.
    pub fn set_parameters(&mut self, values: &[f64]) {
        self.source.set_parameters(values);
        let w = self.work.get_mut();
        w.stiffness = None;
        w.window = None;
        w.product.compensated = true;
        w.product.c_q = 0.0;
        self.place_nodes();
    }

    /// Newton's tolerances on the displacements, `atol + rtol |q_i|`, which decide where `K q`
    /// needs the compensated product ([`ProductChoice`]); until they are set it always is.
    pub fn set_newton_tolerance(&self, atol: f64, rtol: f64) {
        let mut w = self.work.borrow_mut();
        w.product.tolerance =
            (atol >= 0.0 && rtol >= 0.0 && atol + rtol > 0.0).then_some((atol, rtol));
        w.product.compensated = true;
    }

    /// Which product of `K q` the residual takes now.
    pub fn stiffness_product(&self) -> StiffnessProduct {
        if self.work.borrow().product.compensated {
            StiffnessProduct::Compensated
        } else {
            StiffnessProduct::Plain
        }
    }

    fn place_nodes(&mut self) {
        match self.source.span() {
            Ok((lower, span)) => {
                self.layout.lower = lower;
                self.layout.step = span / self.layout.elements as f64;
                self.nodes_error = None;
            }
            Err(e) => self.nodes_error = Some(e),
        }
    }

    fn check_nodes(&self) -> Result<(), EvalError> {
        match &self.nodes_error {
            Some(e) => Err(e.clone()),
            None => Ok(()),
        }
    }

    /// Where the selecting coordinate lies at `q`; `None` for a mesh without a particle.
    pub fn holder(&self, q: &[f64]) -> Result<Option<Holder>, EvalError> {
        self.check_nodes()?;
        let Some((g, x)) = self.selecting.and_then(|g| q.get(g).map(|x| (g, *x))) else {
            return Ok(None);
        };
        let mesh = &self.layout;
        let ends = (mesh.node(0), mesh.node(mesh.elements));
        Ok(Some(Holder {
            element: mesh.locate(x),
            inside: x >= ends.0 && x <= ends.1,
            coordinate: (g, x),
            ends,
        }))
    }

    /// Runs `what` on every element (and, with [`Particle::On`], the particle's on its
    /// element) at the model state and hands each element's terms to `add`.
    fn each_element(
        &self,
        w: &mut Work,
        (what, particle): (Terms, Particle),
        (q, qd, qdd): (&[f64], &[f64], Option<&[f64]>),
        add: &mut dyn FnMut(&mut Work, usize),
    ) -> Result<(), EvalError> {
        let holder = match particle {
            Particle::On => self.holder(q)?.map(|h| h.element),
            Particle::Off => None,
        };
        let mesh = &self.layout;
        for e in 0..mesh.elements {
            mesh.gather_slice(q, e, &mut w.qe);
            mesh.gather_slice(qd, e, &mut w.qde);
            if let Some(qdd) = qdd {
                mesh.gather_slice(qdd, e, &mut w.qdde);
            }
            let Work {
                local,
                qe,
                qde,
                qdde,
                ..
            } = &mut *w;
            let at = ElementState {
                x_e: mesh.node(e),
                h_e: mesh.step,
                q: qe,
                qd: qde,
                qdd: qdde,
            };
            self.source.element(what, &at, local)?;
            if holder == Some(e) {
                self.source.particle(what, &at, local)?;
            }
            add(w, e);
        }
        Ok(())
    }

    /// The constant K at the current parameters into `w.stiffness`, evaluated once.
    fn ensure_stiffness(&self, w: &mut Work) -> Result<(), EvalError> {
        if w.stiffness.is_some() {
            return Ok(());
        }
        let mut k = ArrowMatrix::new(&self.layout.shape());
        let zeros = std::mem::take(&mut w.zeros);
        let n = self.layout.dimension;
        let (z, u) = (&zeros[..n], &zeros[..self.inputs]);
        let result = self
            .source
            .rest(
                Terms::Full,
                RestState {
                    q: z,
                    qd: z,
                    inputs: u,
                    qdd: z,
                },
                &mut |slot, v| {
                    if let Slot::Stiffness(i, j) = slot {
                        k.add_symmetric(i, j, v);
                    }
                },
            )
            .and_then(|()| {
                let mesh = &self.layout;
                self.each_element(w, (Terms::Full, Particle::On), (z, z, None), &mut |w, e| {
                    let ne = w.local.rhs.len();
                    for i in 0..ne {
                        let Some(gi) = mesh.dof(e, i) else { continue };
                        for j in 0..=i {
                            if let Some(gj) = mesh.dof(e, j) {
                                k.add_symmetric(gi, gj, w.local.stiffness[i * ne + j]);
                            }
                        }
                    }
                })
            });
        w.zeros = zeros;
        result?;
        w.stiffness = Some(k);
        Ok(())
    }

    /// M into `w.mass` and r into `w.force` at a state.
    fn assemble(
        &self,
        w: &mut Work,
        q: &[f64],
        qd: &[f64],
        inputs: &[f64],
    ) -> Result<(), EvalError> {
        w.mass.clear();
        w.force.fill(0.0);
        {
            let Work { mass, force, .. } = &mut *w;
            self.source.rest(
                Terms::MassRhs,
                RestState {
                    q,
                    qd,
                    inputs,
                    qdd: q,
                },
                &mut |slot, v| match slot {
                    Slot::Mass(i, j) => mass.add_symmetric(i, j, v),
                    Slot::Rhs(i) => force[i] += v,
                    _ => {}
                },
            )?;
        }
        let mesh = &self.layout;
        self.each_element(
            w,
            (Terms::MassRhs, Particle::On),
            (q, qd, None),
            &mut |w, e| {
                let Work {
                    local, mass, force, ..
                } = w;
                mesh.scatter(e, &local.mass, &local.rhs, mass, force);
            },
        )
    }

    /// `F = r - K q` in `w.force`, after [`AssembledMesh::assemble`]. `K q` is compensated
    /// ([`ArrowMatrix::mul_sub_compensated`]) where its terms cancel so far that a plain
    /// product's rounding would be the floor below which Newton's increments of an implicit
    /// step cannot shrink ([`ProductChoice`]).
    fn subtract_stiffness(&self, w: &mut Work, q: &[f64]) -> Result<(), EvalError> {
        self.ensure_stiffness(w)?;
        let Work {
            stiffness,
            force,
            product,
            ..
        } = w;
        match stiffness {
            Some(k) if product.compensated => k.mul_sub_compensated(q, force),
            Some(k) => k.mul_sub(q, force),
            None => {}
        }
        Ok(())
    }

    /// The accelerations `M^-1 (r - K q)` into `out`, M assembled and factored in arrow
    /// storage (by the factors of its fixed part where the source has kernels of the
    /// changing part); [`EvalError::NotPositiveDefinite`] when it is not positive definite.
    pub fn accelerations(
        &self,
        q: &[f64],
        qd: &[f64],
        inputs: &[f64],
        out: &mut [f64],
    ) -> Result<(), EvalError> {
        {
            let mut guard = self.work.borrow_mut();
            let w = &mut *guard;
            self.ensure_stiffness(w)?;
            self.ensure_window(w)?;
            if self.window_accelerations(w, (q, qd, inputs), out)? {
                return Ok(());
            }
        }
        self.assembled_accelerations(q, qd, inputs, out)
    }

    /// [`AssembledMesh::accelerations`] with M assembled whole and factored in arrow storage
    /// (what runs when the fixed part cannot be kept: the interpreter, a term outside the
    /// elements on the field).
    pub fn assembled_accelerations(
        &self,
        q: &[f64],
        qd: &[f64],
        inputs: &[f64],
        out: &mut [f64],
    ) -> Result<(), EvalError> {
        let mut guard = self.work.borrow_mut();
        let w = &mut *guard;
        self.assemble(w, q, qd, inputs)?;
        self.subtract_stiffness(w, q)?;
        w.ldl
            .factor(&w.mass)
            .map_err(|e| EvalError::NotPositiveDefinite {
                pivot: e.pivot,
                value: e.value,
            })?;
        out.copy_from_slice(&w.force);
        w.ldl.solve_in_place(out);
        Ok(())
    }

    /// Whether M is positive definite at a state (assembled and factored).
    pub fn mass_is_positive(
        &self,
        q: &[f64],
        qd: &[f64],
        inputs: &[f64],
    ) -> Result<bool, EvalError> {
        let mut guard = self.work.borrow_mut();
        let w = &mut *guard;
        self.assemble(w, q, qd, inputs)?;
        Ok(w.ldl.factor(&w.mass).is_ok())
    }

    /// The residual `M(q) x - (r - K q)` of an implicit step at the trial acceleration `x`
    /// into `out`, without forming either matrix: `M x` is summed element by element, each
    /// element's matrix times its part of `x` (what an iteration of Newton needs of `M`).
    pub fn residual(
        &self,
        q: &[f64],
        qd: &[f64],
        inputs: &[f64],
        x: &[f64],
        out: &mut [f64],
    ) -> Result<(), EvalError> {
        let mut guard = self.work.borrow_mut();
        let w = &mut *guard;
        out.fill(0.0);
        w.force.fill(0.0);
        {
            let force = &mut w.force;
            self.source.rest(
                Terms::MassRhs,
                RestState {
                    q,
                    qd,
                    inputs,
                    qdd: q,
                },
                // One entry of each symmetric pair, as `ArrowMatrix::add_symmetric` takes them.
                &mut |slot, v| match slot {
                    Slot::Mass(i, j) => {
                        out[i] += v * x[j];
                        if i != j {
                            out[j] += v * x[i];
                        }
                    }
                    Slot::Rhs(i) => force[i] += v,
                    _ => {}
                },
            )?;
        }
        let mesh = &self.layout;
        self.each_element(
            w,
            (Terms::MassRhs, Particle::On),
            (q, qd, None),
            &mut |w, e| {
                let Work {
                    local,
                    qdde: xe,
                    ye,
                    force,
                    ..
                } = w;
                let ne = local.rhs.len();
                mesh.gather_slice(x, e, xe);
                // The element's matrix by its lower triangle, as `HermiteMesh::scatter` reads it.
                // Row `i` of the lower triangle gives entry `i` (a dot product) and adds its
                // mirror to the entries before it, in slices without bound checks inside.
                ye.fill(0.0);
                for (i, row) in local.mass.chunks_exact(ne).enumerate() {
                    let (before, rest) = ye.split_at_mut(i);
                    let (xb, xi) = (&xe[..i], xe[i]);
                    let mut sum = 0.0;
                    for ((y, &m), &x) in before.iter_mut().zip(&row[..i]).zip(xb) {
                        sum += m * x;
                        *y += m * xi;
                    }
                    rest[0] += sum + row[i] * xi;
                }
                for (i, (&y, &r)) in ye.iter().zip(&local.rhs).enumerate() {
                    if let Some(g) = mesh.dof(e, i) {
                        out[g] += y;
                        force[g] += r;
                    }
                }
            },
        )?;
        self.subtract_stiffness(w, q)?;
        for (o, f) in out.iter_mut().zip(&w.force) {
            *o -= f;
        }
        Ok(())
    }

    /// The scale of the rounding errors of [`AssembledMesh::residual`] at the same point,
    /// `|M| |x| + |r| + |K q|` row by row where `K q` is compensated (its terms' size
    /// `|K| |q|` does not enter), `|M| |x| + |r| + |K| |q|` where it is plain: the residual
    /// cannot be smaller than about `eps` times this.
    pub fn residual_scale(
        &self,
        q: &[f64],
        qd: &[f64],
        inputs: &[f64],
        x: &[f64],
        out: &mut [f64],
    ) -> Result<(), EvalError> {
        let mut guard = self.work.borrow_mut();
        let w = &mut *guard;
        self.assemble(w, q, qd, inputs)?;
        self.ensure_stiffness(w)?;
        w.product_terms.fill(0.0);
        match &w.stiffness {
            Some(k) if w.product.compensated => k.mul_sub_compensated(q, &mut w.product_terms),
            Some(k) => k.abs_mul_add(q, &mut w.product_terms),
            None => {}
        }
        for ((o, f), kq) in out.iter_mut().zip(&w.force).zip(&w.product_terms) {
            *o = f.abs() + kq.abs();
        }
        w.mass.abs_mul_add(x, out);
        Ok(())
    }

    /// Newton's matrix `M + c_q ((dM/dq) x - dr/dq + K) - c_v dr/dq'` of an implicit step at
    /// the trial acceleration `x`, built in `out` (cleared first) from the exact element
    /// derivatives; `dr/du` is kept for [`AssembledMesh::rhs_input`].
    #[allow(clippy::too_many_arguments)]
    pub fn newton_matrix(
        &self,
        q: &[f64],
        qd: &[f64],
        inputs: &[f64],
        x: &[f64],
        (c_q, c_v): (f64, f64),
        out: &mut ArrowLu,
    ) -> Result<(), EvalError> {
        let mut guard = self.work.borrow_mut();
        let w = &mut *guard;
        self.assemble(w, q, qd, inputs)?;
        self.ensure_stiffness(w)?;
        out.clear();
        w.mass.for_each_entry(|i, j, v| out.add(i, j, v));
        if let Some(k) = &w.stiffness {
            k.for_each_entry(|i, j, v| out.add(i, j, c_q * v));
        }
        let n = self.layout.dimension;
        w.rhs_input.fill(0.0);
        {
            let rhs_input = &mut w.rhs_input;
            self.source.rest(
                Terms::Jacobians,
                RestState {
                    q,
                    qd,
                    inputs,
                    qdd: x,
                },
                &mut |slot, v| {
                    if let Slot::Derivative(block, i, j) = slot {
                        match block {
                            Block::RhsPosition => out.add(i, j, -c_q * v),
                            Block::RhsVelocity => out.add(i, j, -c_v * v),
                            Block::MassPosition => out.add(i, j, c_q * v),
                            Block::RhsInput => {
                                if let Some(d) = rhs_input.get_mut(j * n + i) {
                                    *d += v;
                                }
                            }
                        }
                    }
                },
            )?;
        }
        let mesh = &self.layout;
        self.each_element(
            w,
            (Terms::Jacobians, Particle::On),
            (q, qd, Some(x)),
            &mut |w, e| {
                let l = &w.local;
                let ne = l.rhs.len();
                for i in 0..ne {
                    let Some(gi) = mesh.dof(e, i) else { continue };
                    for j in 0..ne {
                        if let Some(gj) = mesh.dof(e, j) {
                            let k = i * ne + j;
                            let v = c_q * (l.mass_position[k] - l.rhs_position[k])
                                - c_v * l.rhs_velocity[k];
                            out.add(gi, gj, v);
                        }
                    }
                }
            },
        )?;
        w.product.choose(w.stiffness.as_ref(), q, c_q, out);
        Ok(())
    }

    /// `dr/du` of the last [`AssembledMesh::newton_matrix`], column-major (`k * n + i`).
    pub fn rhs_input(&self) -> std::cell::Ref<'_, [f64]> {
        std::cell::Ref::map(self.work.borrow(), |w| w.rhs_input.as_slice())
    }

    /// The kinetic and potential energy at a state, in O(N).
    pub fn energies(&self, q: &[f64], qd: &[f64]) -> Result<(f64, f64), EvalError> {
        let mut guard = self.work.borrow_mut();
        let w = &mut *guard;
        let zeros = std::mem::take(&mut w.zeros);
        let (mut kinetic, mut potential) = (0.0, 0.0);
        let result = self
            .source
            .rest(
                Terms::Full,
                RestState {
                    q,
                    qd,
                    inputs: &zeros[..self.inputs],
                    qdd: q,
                },
                &mut |slot, v| match slot {
                    Slot::Kinetic => kinetic += v,
                    Slot::Potential => potential += v,
                    _ => {}
                },
            )
            .and_then(|()| {
                self.each_element(
                    w,
                    (Terms::Full, Particle::On),
                    (q, qd, None),
                    &mut |w, _| {
                        kinetic += w.local.kinetic;
                        potential += w.local.potential;
                    },
                )
            });
        w.zeros = zeros;
        result.map(|()| (kinetic, potential))
    }
}
