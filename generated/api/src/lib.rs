//! The interface between emitted dynamics kernels and the runtime that integrates them.
//!
//! Every generated module implements [`Kernel`] once (`pub struct Kernel;` plus
//! `impl ::flexlink_kernel_api::Kernel<N> for Kernel`), so a single generic adapter
//! (`flexlink::Compiled`) turns any of them into a runtime model: the checked-in kernels,
//! those expanded by `model!` in a user's crate, or those written by `flexlink generate`.
//!
//! The crate depends on `core` only and allocates nothing, like the kernels themselves.
#![no_std]
#![forbid(unsafe_code)]

use core::fmt;

mod lanes;
mod mesh;
pub use lanes::{Lane, LaneNotPositiveDefinite, Lanes};
pub use mesh::{ElementJacobians, ElementTerms, MeshKernel, MeshLayout};

/// Everything one full evaluation of a kernel produces, for `M(q) q'' + K q = r(q, q', u)`.
///
/// Matrices are row-major (`mass[i][j]` is row `i`, column `j`) and indexed by the kernel's
/// coordinate order; both are symmetric.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Evaluation<const N: usize> {
    /// Mass matrix `M(q)`.
    pub mass: [[f64; N]; N],
    /// Constant elastic stiffness `K`.
    pub stiffness: [[f64; N]; N],
    /// Right-hand side `r(q, q', inputs)`, including the generalized input forces.
    pub rhs: [f64; N],
    /// Kinetic energy `T`.
    pub kinetic: f64,
    /// Potential energy `V` (elastic plus gravity).
    pub potential: f64,
}

impl<const N: usize> Evaluation<N> {
    /// All zeros, a buffer to evaluate into.
    pub const ZERO: Evaluation<N> = Evaluation {
        mass: [[0.0; N]; N],
        stiffness: [[0.0; N]; N],
        rhs: [0.0; N],
        kinetic: 0.0,
        potential: 0.0,
    };
}

impl<const N: usize> Default for Evaluation<N> {
    fn default() -> Self {
        Self::ZERO
    }
}

/// The exact derivatives of `r` and of `M(q) qdd` at one state and acceleration, from a
/// kernel's [`Kernel::jacobians`]; row-major (`rhs_position[i][j]` is `dr_i/dq_j`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Jacobians<const N: usize> {
    /// `dr_i/dq_j`.
    pub rhs_position: [[f64; N]; N],
    /// `dr_i/dq'_j`.
    pub rhs_velocity: [[f64; N]; N],
    /// `sum_k dM_ik/dq_j qdd_k`.
    pub mass_position: [[f64; N]; N],
}

impl<const N: usize> Jacobians<N> {
    /// All zeros, a buffer to evaluate into.
    pub const ZERO: Jacobians<N> = Jacobians {
        rhs_position: [[0.0; N]; N],
        rhs_velocity: [[0.0; N]; N],
        mass_position: [[0.0; N]; N],
    };
}

impl<const N: usize> Default for Jacobians<N> {
    fn default() -> Self {
        Self::ZERO
    }
}

/// One `shape` item of a model: a curve (a beam, sampled from its hub end out) or a point (a
/// payload), whose positions [`Kernel::shapes`] writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Shape {
    /// Its name in the model, e.g. `beam`.
    pub name: &'static str,
    /// Whether it is a curve (`over` a space variable) or a point.
    pub curve: bool,
    /// How many positions it has (one for a point).
    pub points: usize,
    /// The components of each position: 2 in the plane (`x`, `y`), 3 in space (`x`, `y`, `z`).
    pub dimension: usize,
    /// The unit of its coordinates, as the model declares it (`""` where none).
    pub unit: &'static str,
}

/// Where the nonzeros of a mesh model's mass matrix lie: an arrow matrix whose field block is
/// banded and whose other coordinates border it with dense rows and columns.
///
/// ```text
///     [ B   C^T ]      B: the field's coordinates band_start .. band_start + band_len,
///     [ C   E   ]         zero outside |i - j| <= bandwidth; C, E: the border's rows.
/// ```
///
/// Cubic Hermite elements couple a node (deflection and slope) to its neighbours only, so the
/// field block has half-bandwidth 3; the coordinates outside the field (a hub angle, a
/// particle) couple to every node. Where every term of the model is an element's (over one
/// element's field coordinates and the border) or the border's alone, `K`, the derivatives of
/// `r` and Newton's matrix of an implicit step have the same pattern. The runtime factors such
/// a matrix in O(N) instead of O(N^3) (and checks the pattern, falling back to a dense
/// factorisation when an entry outside it is not zero); [`Kernel::MASS_STRUCTURE`] is `None`
/// for a model without a mesh.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ArrowStructure {
    /// The model index of the field's first coordinate, where the banded block starts.
    pub band_start: usize,
    /// The number of field coordinates (two per node of the mesh), the banded block's size.
    pub band_len: usize,
    /// The half-bandwidth of the banded block: entry `(i, j)` of the block is zero for
    /// `|i - j| > bandwidth`.
    pub bandwidth: usize,
    /// The coordinates that border the band (every coordinate outside it), in model order.
    pub border: &'static [usize],
}

impl ArrowStructure {
    /// Whether the structure describes a matrix of `n` coordinates: the band inside it and the
    /// border exactly the coordinates outside the band, increasing.
    pub fn fits(&self, n: usize) -> bool {
        let band = self.band_start..self.band_start.saturating_add(self.band_len);
        let mut outside = (0..n).filter(|i| !band.contains(i));
        band.end <= n
            && self.border.iter().all(|b| outside.next() == Some(*b))
            && outside.next().is_none()
    }
}

/// A pivot of the factorization `M = L D L^T` that is not positive: the mass matrix is not
/// positive definite at the state (a truncated model driven far outside its validity, a mass
/// parameter set to zero) or holds NaN. What the fused accelerations return instead of
/// panicking.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct NotPositiveDefinite {
    /// The index of the first pivot that is not positive, a coordinate index.
    pub pivot: usize,
    /// Its value: zero or negative, or NaN.
    pub value: f64,
}

impl fmt::Display for NotPositiveDefinite {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "the mass matrix is not positive definite: pivot {} is {}",
            self.pivot, self.value
        )
    }
}

impl core::error::Error for NotPositiveDefinite {}

/// Why a kernel call was refused: a slice of the wrong length, or (from
/// [`Kernel::accelerations`] alone) a mass matrix that is not positive definite.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum KernelError {
    /// The input slice does not have one value per input; usually a caller that sized its
    /// buffer for another model.
    InputLength {
        /// The number of inputs the kernel declares.
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// The output slice does not have one entry per named output.
    OutputLength {
        /// The number of outputs the kernel declares.
        expected: usize,
        /// The length given.
        got: usize,
    },
    /// The fused solve met a pivot of `M` that is not positive.
    NotPositiveDefinite(NotPositiveDefinite),
}

impl From<NotPositiveDefinite> for KernelError {
    fn from(e: NotPositiveDefinite) -> Self {
        KernelError::NotPositiveDefinite(e)
    }
}

impl fmt::Display for KernelError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            KernelError::InputLength { expected, got } => {
                write!(f, "the kernel takes {expected} input(s), got {got}")
            }
            KernelError::OutputLength { expected, got } => {
                write!(f, "the kernel has {expected} output(s), got room for {got}")
            }
            KernelError::NotPositiveDefinite(e) => e.fmt(f),
        }
    }
}

impl core::error::Error for KernelError {}

/// The input slice as the fixed array a kernel takes, or [`KernelError::InputLength`].
pub fn inputs<const NU: usize>(inputs: &[f64]) -> Result<&[f64; NU], KernelError> {
    inputs.try_into().map_err(|_| KernelError::InputLength {
        expected: NU,
        got: inputs.len(),
    })
}

/// The output slice as the fixed array a kernel fills, or [`KernelError::OutputLength`].
pub fn outputs<const NO: usize>(outputs: &mut [f64]) -> Result<&mut [f64; NO], KernelError> {
    let got = outputs.len();
    outputs
        .try_into()
        .map_err(|_| KernelError::OutputLength { expected: NO, got })
}

/// A generated kernel of a model with `N` coordinates: its names, its parameters and the
/// straight-line functions the runtime calls in every step.
///
/// Every function is allocation-free and panic-free; the failures are a slice of the wrong
/// length and, for [`Kernel::accelerations`], a mass matrix that is not positive definite,
/// reported as [`KernelError`].
pub trait Kernel<const N: usize> {
    /// The parameter struct (one `f64` per entry of [`Kernel::PARAMETERS`]).
    type Params: Clone + fmt::Debug;
    /// The parameters with the values of the parameters alone that
    /// [`Kernel::accelerations_prepared`] reads (`1 / l`, `EI / l^3`), from [`Kernel::prepare`]:
    /// a caller that keeps the parameters fixed computes them once, not in every time step.
    /// `()` for a kernel without a fused `accelerations`.
    type Prepared: Clone + fmt::Debug;

    /// The model's name, e.g. `beam_particle`.
    const NAME: &'static str;
    /// Coordinate names in state order; velocities are `<name>_dot`.
    const COORDINATES: [&'static str; N];
    /// Parameter names, in the order [`Kernel::params_from_slice`] reads them.
    const PARAMETERS: &'static [&'static str];
    /// Input names, in the order the `inputs` slices hold them.
    const INPUTS: &'static [&'static str];
    /// Names of the extra outputs, in the order [`Kernel::outputs`] writes them.
    const OUTPUTS: &'static [&'static str];
    /// Units of the coordinates, as the model declares them (`""` where it gives none).
    const COORDINATE_UNITS: [&'static str; N] = [""; N];
    /// Units of the inputs, in [`Kernel::INPUTS`] order.
    const INPUT_UNITS: &'static [&'static str] = &[];
    /// Units of the outputs, in [`Kernel::OUTPUTS`] order.
    const OUTPUT_UNITS: &'static [&'static str] = &[];
    /// The model's `shape` items, in the order [`Kernel::shapes`] writes them; none by
    /// default.
    const SHAPES: &'static [Shape] = &[];
    /// On a mesh, where the banded block of the mass matrix lies and which coordinates border
    /// it ([`ArrowStructure`]), so that the runtime factors it in O(N); `None` (the default)
    /// for a model without a mesh, whose mass matrix is factored densely.
    const MASS_STRUCTURE: Option<ArrowStructure> = None;
    /// On a mesh, the coordinate that selects the element whose terms apply (a particle's
    /// position along the beam); `None` without a mesh.
    const ELEMENT_COORDINATE: Option<usize>;

    /// The parameters from values in [`Kernel::PARAMETERS`] order; `None` on a wrong length.
    fn params_from_slice(values: &[f64]) -> Option<Self::Params>;

    /// Evaluates `M`, `K`, `r` and the energies at one state.
    fn eval(
        p: &Self::Params,
        q: &[f64; N],
        qd: &[f64; N],
        inputs: &[f64],
        out: &mut Evaluation<N>,
    ) -> Result<(), KernelError>;

    /// `M` and `r` alone, what a time step needs besides the constant `K` (row-major,
    /// symmetric `mass`).
    fn mass_and_rhs(
        p: &Self::Params,
        q: &[f64; N],
        qd: &[f64; N],
        inputs: &[f64],
        mass: &mut [[f64; N]; N],
        rhs: &mut [f64; N],
    ) -> Result<(), KernelError>;

    /// The generalized forces `Q` of the inputs (the part of `r` they contribute).
    fn generalized_forces(
        p: &Self::Params,
        q: &[f64; N],
        qd: &[f64; N],
        inputs: &[f64],
        out: &mut [f64; N],
    ) -> Result<(), KernelError>;

    /// The power `q' . dD/dq'` the model's dissipation function takes out at a state; zero for
    /// a model without `dissipation` items (the default).
    fn dissipated_power(p: &Self::Params, q: &[f64; N], qd: &[f64; N]) -> f64 {
        let _ = (p, q, qd);
        0.0
    }

    /// The named outputs at one state (inputs held at zero), into a slice of
    /// [`Kernel::OUTPUTS`]`.len()` entries.
    fn outputs(
        p: &Self::Params,
        q: &[f64; N],
        qd: &[f64; N],
        out: &mut [f64],
    ) -> Result<(), KernelError>;

    /// The positions of every shape at one configuration: `x`, `y` (and `z` in space) of each
    /// point, shape after shape ([`Kernel::SHAPES`]), into a slice of their
    /// [`Shape::dimension`] times their number of points, summed.
    fn shapes(p: &Self::Params, q: &[f64; N], out: &mut [f64]) -> Result<(), KernelError> {
        let _ = (p, q);
        outputs::<0>(out).map(|_| ())
    }

    /// The mesh element that holds [`Kernel::ELEMENT_COORDINATE`], or `None` outside the
    /// mesh (where the kernels extrapolate with the end element); `Some(0)` without a mesh.
    fn element_of(p: &Self::Params, q: &[f64; N]) -> Option<usize>;

    /// The first and last mesh node, the interval the selecting coordinate must stay in.
    fn mesh_bounds(p: &Self::Params) -> (f64, f64);

    /// The accelerations `qdd = M^-1 (r - K q)` at one state from the fused kernel: `M`, `r`
    /// and a straight-line `L D L^T` solve for the model's size and the zeros of its `M`.
    /// `Ok(false)`, leaving `qdd` untouched, for a kernel without one (the default, and mesh
    /// models of element kernels, whose runtime assembles `M` and uses its arrow structure);
    /// [`KernelError::NotPositiveDefinite`] on a pivot that is not positive, `qdd` untouched.
    fn accelerations(
        p: &Self::Params,
        q: &[f64; N],
        qd: &[f64; N],
        inputs: &[f64],
        qdd: &mut [f64; N],
    ) -> Result<bool, KernelError> {
        let _ = (p, q, qd, inputs, qdd);
        Ok(false)
    }

    /// The prepared values of the parameters `p`, for [`Kernel::accelerations_prepared`].
    fn prepare(p: &Self::Params) -> Self::Prepared;

    /// [`Kernel::accelerations`] at the parameters `prepared` was made from, bit for bit the
    /// same result, without recomputing the values of the parameters alone; `Ok(false)`,
    /// leaving `qdd` untouched, for a kernel without a fused `accelerations` (the default).
    fn accelerations_prepared(
        prepared: &Self::Prepared,
        q: &[f64; N],
        qd: &[f64; N],
        inputs: &[f64],
        qdd: &mut [f64; N],
    ) -> Result<bool, KernelError> {
        let _ = (prepared, q, qd, inputs, qdd);
        Ok(false)
    }

    /// The exact derivatives at one state and acceleration `qdd` into `out`, and `dr/du` into
    /// `rhs_input` (`N * INPUTS.len()` entries, column-major: entry `k * N + i` is
    /// `dr_i/du_k`); `Ok(false)`, leaving both untouched, for a kernel without them (the
    /// default), whose users fall back to finite differences.
    fn jacobians(
        p: &Self::Params,
        q: &[f64; N],
        qd: &[f64; N],
        inputs: &[f64],
        qdd: &[f64; N],
        out: &mut Jacobians<N>,
        rhs_input: &mut [f64],
    ) -> Result<bool, KernelError> {
        let _ = (p, q, qd, inputs, qdd, out, rhs_input);
        Ok(false)
    }
}
