// @generated from model/flexible_link.flex by flexlink generate; do not edit.
// eval: 21 outputs, 38 temporaries, 9 adds, 29 multiplies, 0 divides, 0 calls
// mass_and_rhs: 9 outputs, 7 temporaries, 1 adds, 6 multiplies, 0 divides, 0 calls
// mass_matrix: 6 outputs, 7 temporaries, 1 adds, 6 multiplies, 0 divides, 0 calls
// Kernels of the model `flexible_link`.
//
// Motor-driven single flexible link, assumed modes (the seed's middle section), with two
// flexible modes: `q1` is the hub angle and `q2`, `q3` the amplitudes of the first two
// clamped-free modes `phi_k`, normalised so that `int_0^l phi_k^2 dx = 1`.
//
// The Lagrangian is the seed's
// `L = 1/2 (I_h + I_b) q1'^2 + rho_a/2 sum q_k'^2 + rho_a q1' sum gamma_k q_k' - rho_a/2 sum omega_k^2 q_k^2`
// with `gamma_k = int_0^l x phi_k dx`; `flexlink modes --length L --ei EI --rho-a RA --json`
// prints `omega`, `gamma` and `phi_tip` for each mode. For another number of modes, copy this
// file and add or remove a coordinate `qk` with its parameters `omega_k`, `gamma_k`, `phik_tip`.

/// Parameters of the model `flexible_link`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Params {
    /// Parameter `i_h`: Hub inertia of the motor, in `kg m^2`.
    pub i_h: f64,
    /// Parameter `rho_a`: Beam mass per unit length, in `kg/m`.
    pub rho_a: f64,
    /// Parameter `l`: Beam length, in `m`.
    pub l: f64,
    /// Parameter `omega2`: Natural frequency of the first clamped-free mode, in `rad/s`.
    pub omega2: f64,
    /// Parameter `omega3`: Natural frequency of the second clamped-free mode, in `rad/s`.
    pub omega3: f64,
    /// Parameter `gamma2`: `int_0^l x phi_2 dx` of the normalised first mode, in `m^(3/2)`.
    pub gamma2: f64,
    /// Parameter `gamma3`: `int_0^l x phi_3 dx` of the normalised second mode, in `m^(3/2)`.
    pub gamma3: f64,
    /// Parameter `phi2_tip`: `phi_2(l)`, the first mode's tip value, in `m^(-1/2)`.
    pub phi2_tip: f64,
    /// Parameter `phi3_tip`: `phi_3(l)`, the second mode's tip value, in `m^(-1/2)`.
    pub phi3_tip: f64,
}
impl Params {
    /// The parameters from values in [`PARAMETERS`] order.
    pub const fn from_array(values: [f64; NP]) -> Params {
        Params {
            i_h: values[0],
            rho_a: values[1],
            l: values[2],
            omega2: values[3],
            omega3: values[4],
            gamma2: values[5],
            gamma3: values[6],
            phi2_tip: values[7],
            phi3_tip: values[8],
        }
    }
    /// The values in [`PARAMETERS`] order.
    pub const fn to_array(&self) -> [f64; NP] {
        [
            self.i_h,
            self.rho_a,
            self.l,
            self.omega2,
            self.omega3,
            self.gamma2,
            self.gamma3,
            self.phi2_tip,
            self.phi3_tip,
        ]
    }
}
/// Number of coordinates: rows and columns of M and K, length of r.
pub const N: usize = 3;
/// Number of parameters.
pub const NP: usize = 9;
/// Number of inputs.
pub const NU: usize = 1;
/// Number of named outputs.
pub const NO: usize = 3;
/// Index of coordinate `q1`: Hub (motor) angle, in `rad`.
pub const Q1: usize = 0;
/// Index of coordinate `q2`: First flexible mode amplitude, in `m^(1/2)`.
pub const Q2: usize = 1;
/// Index of coordinate `q3`: Second flexible mode amplitude, in `m^(1/2)`.
pub const Q3: usize = 2;
/// Index of input `tau`: Motor torque, in `N m`. It acts on `q1`.
pub const IN_TAU: usize = 0;
/// Index of output `tip_deflection`: Tip deflection `w(l)` relative to the rotating frame, in `m`.
pub const OUT_TIP_DEFLECTION: usize = 0;
/// Index of output `tip_position`: Tip position `y = l q1 + w(l)`, in `m`.
pub const OUT_TIP_POSITION: usize = 1;
/// Index of output `reflected_tip`: Reflected tip output `y_r = l q1 - w(l)`, in `m`.
pub const OUT_REFLECTED_TIP: usize = 2;
/// Number of mesh elements; one without a mesh.
pub const ELEMENTS: usize = 1;
/// The coordinate that selects the mesh element, if any.
pub const ELEMENT_COORDINATE: Option<usize> = None;
/// The model `flexible_link` has no mesh: everything lies in its one element.
pub fn element_of(_p: &Params, _q: &[f64; N]) -> Option<usize> {
    Some(0)
}
/// The nodes of the one element without a mesh: the whole line.
pub fn mesh_nodes(_p: &Params) -> [f64; 2] {
    [f64::NEG_INFINITY, f64::INFINITY]
}
/// Coordinate names in index order; velocities are `<name>_dot`.
pub const COORDINATES: [&str; N] = ["q1", "q2", "q3"];
/// Parameter names in [`Params::from_array`] order.
pub const PARAMETERS: [&str; NP] = [
    "i_h",
    "rho_a",
    "l",
    "omega2",
    "omega3",
    "gamma2",
    "gamma3",
    "phi2_tip",
    "phi3_tip",
];
/// Input names in index order.
pub const INPUTS: [&str; NU] = ["tau"];
/// Output names in index order.
pub const OUTPUTS: [&str; NO] = ["tip_deflection", "tip_position", "reflected_tip"];
/// Units of the coordinates as the model declares them (`""` where it gives none).
pub const COORDINATE_UNITS: [&str; N] = ["rad", "m^(1/2)", "m^(1/2)"];
/// Units of the inputs.
pub const INPUT_UNITS: [&str; NU] = ["N m"];
/// Units of the outputs.
pub const OUTPUT_UNITS: [&str; NO] = ["m", "m", "m"];
/// Number of shape values [`shapes`] writes: `x` and `y` of every point of every
/// `shape` item.
pub const NS: usize = 34;
/// Everything [`eval`] computes; matrices and vectors are indexed by the coordinate
/// constants, `outputs` by the `OUT_` constants.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Output {
    /// Mass matrix M(q), symmetric.
    pub mass: [[f64; N]; N],
    /// Constant stiffness K.
    pub stiffness: [[f64; N]; N],
    /// Right-hand side r(q, q', inputs) of M q'' + K q = r.
    pub rhs: [f64; N],
    /// Kinetic energy T.
    pub kinetic: f64,
    /// Potential energy V.
    pub potential: f64,
    /// Power `q' . dD/dq'` taken out by the dissipation function D.
    pub dissipated_power: f64,
    /// The named outputs.
    pub outputs: [f64; NO],
}
impl Output {
    /// All zeros, a buffer to evaluate into.
    pub const ZERO: Output = Output {
        mass: [[0.0; N]; N],
        stiffness: [[0.0; N]; N],
        rhs: [0.0; N],
        kinetic: 0.0,
        potential: 0.0,
        dissipated_power: 0.0,
        outputs: [0.0; NO],
    };
}
impl Default for Output {
    fn default() -> Output {
        Output::ZERO
    }
}
/// The exact derivatives [`jacobians`] computes at one state and acceleration `qdd`;
/// rows are equations, columns coordinates (or inputs), all indexed by the constants.
///
/// With `f = M^-1 (r - K q)`: `df/dq = M^-1 (rhs_position - K - mass_position)`,
/// `df/dq' = M^-1 rhs_velocity`, `df/du = M^-1 rhs_input`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Jacobians {
    /// `dr_i/dq_j`.
    pub rhs_position: [[f64; N]; N],
    /// `dr_i/dq'_j`.
    pub rhs_velocity: [[f64; N]; N],
    /// `dr_i/du_k`.
    pub rhs_input: [[f64; NU]; N],
    /// `sum_k dM_ik/dq_j qdd_k`.
    pub mass_position: [[f64; N]; N],
}
impl Jacobians {
    /// All zeros, a buffer to evaluate into.
    pub const ZERO: Jacobians = Jacobians {
        rhs_position: [[0.0; N]; N],
        rhs_velocity: [[0.0; N]; N],
        rhs_input: [[0.0; NU]; N],
        mass_position: [[0.0; N]; N],
    };
}
impl Default for Jacobians {
    fn default() -> Jacobians {
        Jacobians::ZERO
    }
}
/// Evaluates M, K, r, T, V, the dissipated power and the outputs at one state, sharing every temporary (38 operations: 9 adds, 29 multiplies, 0 divides, 0 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn eval(
    p: &Params,
    q: &[f64; N],
    qd: &[f64; N],
    inputs: &[f64; NU],
    out: &mut Output,
) {
    let t0 = p.l * p.l;
    let t1 = p.l * p.rho_a;
    let t2 = 0.3333333333333333 * t0;
    let t3 = t1 * t2;
    let t4 = p.i_h + t3;
    out.mass[Q1][Q1] = t4;
    let t5 = p.rho_a * p.gamma2;
    out.mass[Q1][Q2] = t5;
    out.mass[Q2][Q1] = t5;
    let t6 = p.rho_a * p.gamma3;
    out.mass[Q1][Q3] = t6;
    out.mass[Q3][Q1] = t6;
    let t7 = p.omega2 * p.omega2;
    let t8 = p.rho_a * t7;
    out.stiffness[Q2][Q2] = t8;
    let t9 = p.omega3 * p.omega3;
    let t10 = p.rho_a * t9;
    out.stiffness[Q3][Q3] = t10;
    let t11 = qd[Q1] * t4;
    let t12 = p.gamma2 * qd[Q2];
    let t13 = p.gamma3 * qd[Q3];
    let t14 = t12 + t13;
    let t15 = 2.0 * p.rho_a;
    let t16 = t14 * t15;
    let t17 = t11 + t16;
    let t18 = qd[Q1] * t17;
    let t19 = qd[Q2] * qd[Q2];
    let t20 = qd[Q3] * qd[Q3];
    let t21 = t19 + t20;
    let t22 = p.rho_a * t21;
    let t23 = t18 + t22;
    let t24 = 0.5 * t23;
    out.kinetic = t24;
    let t25 = q[Q2] * q[Q2];
    let t26 = t7 * t25;
    let t27 = q[Q3] * q[Q3];
    let t28 = t9 * t27;
    let t29 = t26 + t28;
    let t30 = 0.5 * p.rho_a;
    let t31 = t29 * t30;
    out.potential = t31;
    let t32 = q[Q2] * p.phi2_tip;
    let t33 = q[Q3] * p.phi3_tip;
    let t34 = t32 + t33;
    out.outputs[OUT_TIP_DEFLECTION] = t34;
    let t35 = p.l * q[Q1];
    let t36 = t34 + t35;
    out.outputs[OUT_TIP_POSITION] = t36;
    let t37 = t35 - t34;
    out.outputs[OUT_REFLECTED_TIP] = t37;
    out.mass[Q2][Q2] = p.rho_a;
    out.mass[Q2][Q3] = 0.0;
    out.mass[Q3][Q2] = 0.0;
    out.mass[Q3][Q3] = p.rho_a;
    out.stiffness[Q1][Q1] = 0.0;
    out.stiffness[Q1][Q2] = 0.0;
    out.stiffness[Q2][Q1] = 0.0;
    out.stiffness[Q1][Q3] = 0.0;
    out.stiffness[Q3][Q1] = 0.0;
    out.stiffness[Q2][Q3] = 0.0;
    out.stiffness[Q3][Q2] = 0.0;
    out.rhs[Q1] = inputs[IN_TAU];
    out.rhs[Q2] = 0.0;
    out.rhs[Q3] = 0.0;
    out.dissipated_power = 0.0;
}
/// Evaluates M(q) and r(q, q', inputs) alone, what a time step needs besides the constant K (7 operations: 1 adds, 6 multiplies, 0 divides, 0 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
#[inline]
pub fn mass_and_rhs(
    p: &Params,
    _q: &[f64; N],
    _qd: &[f64; N],
    inputs: &[f64; NU],
    mass: &mut [[f64; N]; N],
    rhs: &mut [f64; N],
) {
    let t0 = p.l * p.l;
    let t1 = p.l * p.rho_a;
    let t2 = 0.3333333333333333 * t0;
    let t3 = t1 * t2;
    let t4 = p.i_h + t3;
    mass[Q1][Q1] = t4;
    let t5 = p.rho_a * p.gamma2;
    mass[Q1][Q2] = t5;
    mass[Q2][Q1] = t5;
    let t6 = p.rho_a * p.gamma3;
    mass[Q1][Q3] = t6;
    mass[Q3][Q1] = t6;
    mass[Q2][Q2] = p.rho_a;
    mass[Q2][Q3] = 0.0;
    mass[Q3][Q2] = 0.0;
    mass[Q3][Q3] = p.rho_a;
    rhs[Q1] = inputs[IN_TAU];
    rhs[Q2] = 0.0;
    rhs[Q3] = 0.0;
}
/// Evaluates the mass matrix M(q) alone (7 operations: 1 adds, 6 multiplies, 0 divides, 0 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn mass_matrix(p: &Params, _q: &[f64; N], out: &mut [[f64; N]; N]) {
    let t0 = p.l * p.l;
    let t1 = p.l * p.rho_a;
    let t2 = 0.3333333333333333 * t0;
    let t3 = t1 * t2;
    let t4 = p.i_h + t3;
    out[Q1][Q1] = t4;
    let t5 = p.rho_a * p.gamma2;
    out[Q1][Q2] = t5;
    out[Q2][Q1] = t5;
    let t6 = p.rho_a * p.gamma3;
    out[Q1][Q3] = t6;
    out[Q3][Q1] = t6;
    out[Q2][Q2] = p.rho_a;
    out[Q2][Q3] = 0.0;
    out[Q3][Q2] = 0.0;
    out[Q3][Q3] = p.rho_a;
}
/// Evaluates the generalized forces Q of the inputs and `force` items (part of r).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn generalized_forces(
    _p: &Params,
    _q: &[f64; N],
    _qd: &[f64; N],
    inputs: &[f64; NU],
    out: &mut [f64; N],
) {
    out[Q1] = inputs[IN_TAU];
    out[Q2] = 0.0;
    out[Q3] = 0.0;
}
/// Evaluates the power `q' . dD/dq'` the dissipation function `D` takes out of the system (zero without `dissipation` items), so that `d(T + V)/dt = Q . q' - P`.
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn dissipated_power(_p: &Params, _q: &[f64; N], _qd: &[f64; N], out: &mut f64) {
    *out = 0.0;
}
/// Evaluates the exact derivatives `dr/dq`, `dr/dq'`, `dr/du` and `(dM/dq) qdd` at one state and acceleration `qdd`, what Newton's method and linearization need (0 operations: 0 adds, 0 multiplies, 0 divides, 0 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn jacobians(
    _p: &Params,
    _q: &[f64; N],
    _qd: &[f64; N],
    _inputs: &[f64; NU],
    _qdd: &[f64; N],
    out: &mut Jacobians,
) {
    out.rhs_position[Q1][Q1] = 0.0;
    out.rhs_position[Q1][Q2] = 0.0;
    out.rhs_position[Q1][Q3] = 0.0;
    out.rhs_position[Q2][Q1] = 0.0;
    out.rhs_position[Q2][Q2] = 0.0;
    out.rhs_position[Q2][Q3] = 0.0;
    out.rhs_position[Q3][Q1] = 0.0;
    out.rhs_position[Q3][Q2] = 0.0;
    out.rhs_position[Q3][Q3] = 0.0;
    out.rhs_velocity[Q1][Q1] = 0.0;
    out.rhs_velocity[Q1][Q2] = 0.0;
    out.rhs_velocity[Q1][Q3] = 0.0;
    out.rhs_velocity[Q2][Q1] = 0.0;
    out.rhs_velocity[Q2][Q2] = 0.0;
    out.rhs_velocity[Q2][Q3] = 0.0;
    out.rhs_velocity[Q3][Q1] = 0.0;
    out.rhs_velocity[Q3][Q2] = 0.0;
    out.rhs_velocity[Q3][Q3] = 0.0;
    out.rhs_input[Q1][IN_TAU] = 1.0;
    out.rhs_input[Q2][IN_TAU] = 0.0;
    out.rhs_input[Q3][IN_TAU] = 0.0;
    out.mass_position[Q1][Q1] = 0.0;
    out.mass_position[Q1][Q2] = 0.0;
    out.mass_position[Q1][Q3] = 0.0;
    out.mass_position[Q2][Q1] = 0.0;
    out.mass_position[Q2][Q2] = 0.0;
    out.mass_position[Q2][Q3] = 0.0;
    out.mass_position[Q3][Q1] = 0.0;
    out.mass_position[Q3][Q2] = 0.0;
    out.mass_position[Q3][Q3] = 0.0;
}
/// Evaluates the positions of the `shape` items (`x`, `y` and, for a shape in space, `z` of each point, shape after shape), what pictures of the arm draw.
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn shapes(p: &Params, q: &[f64; N], out: &mut [f64; NS]) {
    let t0 = cos(q[Q1]);
    let t1 = sin(q[Q1]);
    let t2 = t0 * p.l;
    let t3 = q[Q2] * p.phi2_tip;
    let t4 = q[Q3] * p.phi3_tip;
    let t5 = t3 + t4;
    let t6 = t1 * t5;
    let t7 = 0.091796875 * t6;
    let t8 = t2 - t7;
    let t9 = 0.0625 * t8;
    out[2] = t9;
    let t10 = p.l * t1;
    let t11 = t0 * t5;
    let t12 = 0.091796875 * t11;
    let t13 = t10 + t12;
    let t14 = 0.0625 * t13;
    out[3] = t14;
    let t15 = 0.1796875 * t6;
    let t16 = t2 - t15;
    let t17 = 0.125 * t16;
    out[4] = t17;
    let t18 = 0.1796875 * t11;
    let t19 = t10 + t18;
    let t20 = 0.125 * t19;
    out[5] = t20;
    let t21 = 0.263671875 * t6;
    let t22 = t2 - t21;
    let t23 = 0.1875 * t22;
    out[6] = t23;
    let t24 = 0.263671875 * t11;
    let t25 = t10 + t24;
    let t26 = 0.1875 * t25;
    out[7] = t26;
    let t27 = 0.34375 * t6;
    let t28 = t2 - t27;
    let t29 = 0.25 * t28;
    out[8] = t29;
    let t30 = 0.34375 * t11;
    let t31 = t10 + t30;
    let t32 = 0.25 * t31;
    out[9] = t32;
    let t33 = 0.419921875 * t6;
    let t34 = t2 - t33;
    let t35 = 0.3125 * t34;
    out[10] = t35;
    let t36 = 0.419921875 * t11;
    let t37 = t10 + t36;
    let t38 = 0.3125 * t37;
    out[11] = t38;
    let t39 = 0.4921875 * t6;
    let t40 = t2 - t39;
    let t41 = 0.375 * t40;
    out[12] = t41;
    let t42 = 0.4921875 * t11;
    let t43 = t10 + t42;
    let t44 = 0.375 * t43;
    out[13] = t44;
    let t45 = 0.560546875 * t6;
    let t46 = t2 - t45;
    let t47 = 0.4375 * t46;
    out[14] = t47;
    let t48 = 0.560546875 * t11;
    let t49 = t10 + t48;
    let t50 = 0.4375 * t49;
    out[15] = t50;
    let t51 = 0.625 * t6;
    let t52 = t2 - t51;
    let t53 = 0.5 * t52;
    out[16] = t53;
    let t54 = 0.625 * t11;
    let t55 = t10 + t54;
    let t56 = 0.5 * t55;
    out[17] = t56;
    let t57 = 0.685546875 * t6;
    let t58 = t2 - t57;
    let t59 = 0.5625 * t58;
    out[18] = t59;
    let t60 = 0.685546875 * t11;
    let t61 = t10 + t60;
    let t62 = 0.5625 * t61;
    out[19] = t62;
    let t63 = 0.7421875 * t6;
    let t64 = t2 - t63;
    let t65 = 0.625 * t64;
    out[20] = t65;
    let t66 = 0.7421875 * t11;
    let t67 = t10 + t66;
    let t68 = 0.625 * t67;
    out[21] = t68;
    let t69 = 0.794921875 * t6;
    let t70 = t2 - t69;
    let t71 = 0.6875 * t70;
    out[22] = t71;
    let t72 = 0.794921875 * t11;
    let t73 = t10 + t72;
    let t74 = 0.6875 * t73;
    out[23] = t74;
    let t75 = 0.84375 * t6;
    let t76 = t2 - t75;
    let t77 = 0.75 * t76;
    out[24] = t77;
    let t78 = 0.84375 * t11;
    let t79 = t10 + t78;
    let t80 = 0.75 * t79;
    out[25] = t80;
    let t81 = 0.888671875 * t6;
    let t82 = t2 - t81;
    let t83 = 0.8125 * t82;
    out[26] = t83;
    let t84 = 0.888671875 * t11;
    let t85 = t10 + t84;
    let t86 = 0.8125 * t85;
    out[27] = t86;
    let t87 = 0.9296875 * t6;
    let t88 = t2 - t87;
    let t89 = 0.875 * t88;
    out[28] = t89;
    let t90 = 0.9296875 * t11;
    let t91 = t10 + t90;
    let t92 = 0.875 * t91;
    out[29] = t92;
    let t93 = 0.966796875 * t6;
    let t94 = t2 - t93;
    let t95 = 0.9375 * t94;
    out[30] = t95;
    let t96 = 0.966796875 * t11;
    let t97 = t10 + t96;
    let t98 = 0.9375 * t97;
    out[31] = t98;
    let t99 = t2 - t6;
    out[32] = t99;
    let t100 = t10 + t11;
    out[33] = t100;
    out[0] = 0.0;
    out[1] = 0.0;
}
/// The parameters with the 12 values of the parameters alone that [`accelerations_prepared`] reads (22 operations: 4 adds, 16 multiplies, 2 divides, 0 calls), computed once per parameter set by [`Prepared::new`] so that a time step repeats none of them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Prepared {
    params: Params,
    values: [f64; 12],
}
impl Prepared {
    /// The prepared values of the parameters `p`.
    #[allow(
        clippy::approx_constant,
        clippy::excessive_precision,
        clippy::too_many_lines
    )]
    #[inline]
    pub fn new(p: &Params) -> Prepared {
        let t0 = p.l * p.l;
        let t1 = p.l * p.rho_a;
        let t2 = 0.3333333333333333 * t0;
        let t3 = t1 * t2;
        let t4 = p.i_h + t3;
        let t5 = p.rho_a * p.gamma2;
        let t6 = p.rho_a * p.gamma3;
        let t7 = p.omega2 * p.omega2;
        let t8 = p.omega3 * p.omega3;
        let t9 = p.rho_a * t4;
        let t10 = t5 * t5;
        let t11 = t9 - t10;
        let t12 = p.rho_a * t6;
        let t13 = t5 * t6;
        let t14 = -t13;
        let t15 = p.rho_a * t11;
        let t16 = t6 * t12;
        let t17 = t15 - t16;
        let t18 = 1.0 / t11;
        let t19 = 1.0 / t17;
        let t20 = t12 * t18;
        let t21 = t14 * t18;
        Prepared {
            params: *p,
            values: [t4, t5, t7, t8, t11, t12, t14, t17, t18, t19, t20, t21],
        }
    }
    /// The parameters the values were computed from.
    pub fn params(&self) -> &Params {
        &self.params
    }
}
/// [`accelerations`] with the values of the parameters alone read from `prepared` (24 operations: 8 adds, 16 multiplies, 0 divides, 0 calls; the other 22 run in [`Prepared::new`]).
#[allow(
    clippy::approx_constant,
    clippy::excessive_precision,
    clippy::too_many_lines,
    clippy::neg_cmp_op_on_partial_ord
)]
#[inline]
pub fn accelerations_prepared(
    prepared: &Prepared,
    q: &[f64; N],
    _qd: &[f64; N],
    inputs: &[f64; NU],
    qdd: &mut [f64; N],
) -> ::core::result::Result<(), ::flexlink_kernel_api::NotPositiveDefinite> {
    let p = &prepared.params;
    let c = &prepared.values;
    let t0 = p.rho_a * q[Q2];
    let t1 = t0 * c[2];
    let t2 = -t1;
    let t3 = p.rho_a * q[Q3];
    let t4 = t3 * c[3];
    let t5 = -t4;
    let t6 = t5 * c[4];
    let t7 = inputs[IN_TAU] * c[5];
    let t8 = t6 - t7;
    let t9 = t2 * c[6];
    let t10 = t8 - t9;
    let t11 = t10 * c[9];
    let t12 = p.rho_a * inputs[IN_TAU];
    let t13 = c[1] * t2;
    let t14 = t12 - t13;
    let t15 = c[0] * t2;
    let t16 = inputs[IN_TAU] * c[1];
    let t17 = t15 - t16;
    let t18 = c[8] * t14;
    let t19 = c[8] * t17;
    let t20 = t11 * c[10];
    let t21 = t18 - t20;
    let t22 = t11 * c[11];
    let t23 = t19 - t22;
    if !(c[0] > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: Q1,
            value: c[0],
        });
    }
    if !(c[4] > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: Q2,
            value: c[4] / c[0],
        });
    }
    if !(c[7] > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: Q3,
            value: c[7] / c[4],
        });
    }
    qdd[Q1] = t21;
    qdd[Q2] = t23;
    qdd[Q3] = t11;
    ::core::result::Result::Ok(())
}
/// The accelerations `qdd = M^-1 (r - K q)` at one state: M, r and a straight-line block `L D L^T` (2x2 pivot blocks, adjugate form) solve for this model's size, skipping the 1 identically zero entries of M's upper triangle (46 operations: 12 adds, 32 multiplies, 2 divides, 0 calls, 2 entries of L). Returns the first pivot that is not positive, leaving `qdd` untouched, when M is not positive definite. The same as [`accelerations_prepared`] of [`Prepared::new`]`(p)`, bit for bit; a caller that keeps the parameters fixed prepares them once.
#[inline]
pub fn accelerations(
    p: &Params,
    q: &[f64; N],
    qd: &[f64; N],
    inputs: &[f64; NU],
    qdd: &mut [f64; N],
) -> ::core::result::Result<(), ::flexlink_kernel_api::NotPositiveDefinite> {
    accelerations_prepared(&Prepared::new(p), q, qd, inputs, qdd)
}
/// [`accelerations_batch`] with the values of the parameters alone read from `prepared`.
#[allow(
    clippy::approx_constant,
    clippy::excessive_precision,
    clippy::too_many_lines,
    clippy::neg_cmp_op_on_partial_ord,
    clippy::useless_conversion
)]
pub fn accelerations_batch_prepared<const L: usize>(
    prepared: &Prepared,
    q: &[[f64; L]; N],
    _qd: &[[f64; L]; N],
    inputs: &[[f64; L]; NU],
    qdd: &mut [[f64; L]; N],
) -> ::core::result::Result<(), ::flexlink_kernel_api::LaneNotPositiveDefinite> {
    let p = &prepared.params;
    let c = &prepared.values;
    let q = q.map(::flexlink_kernel_api::Lanes);
    let inputs = inputs.map(::flexlink_kernel_api::Lanes);
    let t0 = p.rho_a * q[Q2];
    let t1 = t0 * c[2];
    let t2 = -t1;
    let t3 = p.rho_a * q[Q3];
    let t4 = t3 * c[3];
    let t5 = -t4;
    let t6 = t5 * c[4];
    let t7 = inputs[IN_TAU] * c[5];
    let t8 = t6 - t7;
    let t9 = t2 * c[6];
    let t10 = t8 - t9;
    let t11 = t10 * c[9];
    let t12 = p.rho_a * inputs[IN_TAU];
    let t13 = c[1] * t2;
    let t14 = t12 - t13;
    let t15 = c[0] * t2;
    let t16 = inputs[IN_TAU] * c[1];
    let t17 = t15 - t16;
    let t18 = c[8] * t14;
    let t19 = c[8] * t17;
    let t20 = t11 * c[10];
    let t21 = t18 - t20;
    let t22 = t11 * c[11];
    let t23 = t19 - t22;
    for lane in 0..L {
        let d = ::flexlink_kernel_api::Lanes::<L>::from(c[0]).0[lane];
        if !(d > 0.0) {
            return ::core::result::Result::Err(::flexlink_kernel_api::LaneNotPositiveDefinite {
                lane,
                error: ::flexlink_kernel_api::NotPositiveDefinite {
                    pivot: Q1,
                    value: d,
                },
            });
        }
        let d = ::flexlink_kernel_api::Lanes::<L>::from(c[4]).0[lane];
        if !(d > 0.0) {
            return ::core::result::Result::Err(::flexlink_kernel_api::LaneNotPositiveDefinite {
                lane,
                error: ::flexlink_kernel_api::NotPositiveDefinite {
                    pivot: Q2,
                    value: d / ::flexlink_kernel_api::Lanes::<L>::from(c[0]).0[lane],
                },
            });
        }
        let d = ::flexlink_kernel_api::Lanes::<L>::from(c[7]).0[lane];
        if !(d > 0.0) {
            return ::core::result::Result::Err(::flexlink_kernel_api::LaneNotPositiveDefinite {
                lane,
                error: ::flexlink_kernel_api::NotPositiveDefinite {
                    pivot: Q3,
                    value: d / ::flexlink_kernel_api::Lanes::<L>::from(c[4]).0[lane],
                },
            });
        }
    }
    qdd[Q1] = ::flexlink_kernel_api::Lanes::<L>::from(t21).0;
    qdd[Q2] = ::flexlink_kernel_api::Lanes::<L>::from(t23).0;
    qdd[Q3] = ::flexlink_kernel_api::Lanes::<L>::from(t11).0;
    ::core::result::Result::Ok(())
}
/// [`accelerations`] of `L` states at once, state `k` in lane `k` of every argument: the same program (46 operations: 12 adds, 32 multiplies, 2 divides, 0 calls) on arrays of `L` values the compiler vectorises, with the values that read no state computed once. Lane `k` of `qdd` is [`accelerations`] of state `k`, bit for bit. Every state's pivots are checked before `qdd` is written; the first state whose mass matrix is not positive definite is the failure value, `qdd` untouched.
pub fn accelerations_batch<const L: usize>(
    p: &Params,
    q: &[[f64; L]; N],
    qd: &[[f64; L]; N],
    inputs: &[[f64; L]; NU],
    qdd: &mut [[f64; L]; N],
) -> ::core::result::Result<(), ::flexlink_kernel_api::LaneNotPositiveDefinite> {
    accelerations_batch_prepared(&Prepared::new(p), q, qd, inputs, qdd)
}
/// The model `flexible_link` as a `flexlink_kernel_api::Kernel`, for `flexlink::Compiled`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Kernel;
impl ::flexlink_kernel_api::Kernel<N> for Kernel {
    type Params = Params;
    type Prepared = Prepared;
    const NAME: &'static str = "flexible_link";
    const COORDINATES: [&'static str; N] = COORDINATES;
    const PARAMETERS: &'static [&'static str] = &PARAMETERS;
    const INPUTS: &'static [&'static str] = &INPUTS;
    const OUTPUTS: &'static [&'static str] = &OUTPUTS;
    const ELEMENT_COORDINATE: ::core::option::Option<usize> = ELEMENT_COORDINATE;
    const COORDINATE_UNITS: [&'static str; N] = COORDINATE_UNITS;
    const INPUT_UNITS: &'static [&'static str] = &INPUT_UNITS;
    const OUTPUT_UNITS: &'static [&'static str] = &OUTPUT_UNITS;
    const SHAPES: &'static [::flexlink_kernel_api::Shape] = &[
        ::flexlink_kernel_api::Shape {
            name: "link",
            curve: true,
            points: 17,
            dimension: 2,
            unit: "m",
        },
    ];
    fn params_from_slice(values: &[f64]) -> ::core::option::Option<Params> {
        match <[f64; NP] as ::core::convert::TryFrom<&[f64]>>::try_from(values) {
            ::core::result::Result::Ok(values) => {
                ::core::option::Option::Some(Params::from_array(values))
            }
            ::core::result::Result::Err(_) => ::core::option::Option::None,
        }
    }
    fn eval(
        p: &Params,
        q: &[f64; N],
        qd: &[f64; N],
        inputs: &[f64],
        out: &mut ::flexlink_kernel_api::Evaluation<N>,
    ) -> ::core::result::Result<(), ::flexlink_kernel_api::KernelError> {
        let inputs = ::flexlink_kernel_api::inputs::<NU>(inputs)?;
        let mut o = Output::ZERO;
        eval(p, q, qd, inputs, &mut o);
        out.mass = o.mass;
        out.stiffness = o.stiffness;
        out.rhs = o.rhs;
        out.kinetic = o.kinetic;
        out.potential = o.potential;
        ::core::result::Result::Ok(())
    }
    fn mass_and_rhs(
        p: &Params,
        q: &[f64; N],
        qd: &[f64; N],
        inputs: &[f64],
        mass: &mut [[f64; N]; N],
        rhs: &mut [f64; N],
    ) -> ::core::result::Result<(), ::flexlink_kernel_api::KernelError> {
        let inputs = ::flexlink_kernel_api::inputs::<NU>(inputs)?;
        mass_and_rhs(p, q, qd, inputs, mass, rhs);
        ::core::result::Result::Ok(())
    }
    fn generalized_forces(
        p: &Params,
        q: &[f64; N],
        qd: &[f64; N],
        inputs: &[f64],
        out: &mut [f64; N],
    ) -> ::core::result::Result<(), ::flexlink_kernel_api::KernelError> {
        let inputs = ::flexlink_kernel_api::inputs::<NU>(inputs)?;
        generalized_forces(p, q, qd, inputs, out);
        ::core::result::Result::Ok(())
    }
    fn outputs(
        p: &Params,
        q: &[f64; N],
        qd: &[f64; N],
        out: &mut [f64],
    ) -> ::core::result::Result<(), ::flexlink_kernel_api::KernelError> {
        let out = ::flexlink_kernel_api::outputs::<NO>(out)?;
        let mut o = Output::ZERO;
        eval(p, q, qd, &[0.0; NU], &mut o);
        *out = o.outputs;
        ::core::result::Result::Ok(())
    }
    fn shapes(
        p: &Params,
        q: &[f64; N],
        out: &mut [f64],
    ) -> ::core::result::Result<(), ::flexlink_kernel_api::KernelError> {
        let out = ::flexlink_kernel_api::outputs::<NS>(out)?;
        shapes(p, q, out);
        ::core::result::Result::Ok(())
    }
    fn dissipated_power(p: &Params, q: &[f64; N], qd: &[f64; N]) -> f64 {
        let mut power = 0.0;
        dissipated_power(p, q, qd, &mut power);
        power
    }
    fn element_of(p: &Params, q: &[f64; N]) -> ::core::option::Option<usize> {
        element_of(p, q)
    }
    fn mesh_bounds(p: &Params) -> (f64, f64) {
        let nodes = mesh_nodes(p);
        (nodes[0], nodes[ELEMENTS])
    }
    fn prepare(p: &Params) -> Prepared {
        Prepared::new(p)
    }
    fn accelerations_prepared(
        prepared: &Prepared,
        q: &[f64; N],
        qd: &[f64; N],
        inputs: &[f64],
        qdd: &mut [f64; N],
    ) -> ::core::result::Result<bool, ::flexlink_kernel_api::KernelError> {
        let inputs = ::flexlink_kernel_api::inputs::<NU>(inputs)?;
        accelerations_prepared(prepared, q, qd, inputs, qdd)?;
        ::core::result::Result::Ok(true)
    }
    fn accelerations(
        p: &Params,
        q: &[f64; N],
        qd: &[f64; N],
        inputs: &[f64],
        qdd: &mut [f64; N],
    ) -> ::core::result::Result<bool, ::flexlink_kernel_api::KernelError> {
        let inputs = ::flexlink_kernel_api::inputs::<NU>(inputs)?;
        accelerations(p, q, qd, inputs, qdd)?;
        ::core::result::Result::Ok(true)
    }
    fn jacobians(
        p: &Params,
        q: &[f64; N],
        qd: &[f64; N],
        inputs: &[f64],
        qdd: &[f64; N],
        out: &mut ::flexlink_kernel_api::Jacobians<N>,
        rhs_input: &mut [f64],
    ) -> ::core::result::Result<bool, ::flexlink_kernel_api::KernelError> {
        let inputs = ::flexlink_kernel_api::inputs::<NU>(inputs)?;
        if rhs_input.len() != N * NU {
            return ::core::result::Result::Err(::flexlink_kernel_api::KernelError::OutputLength {
                expected: N * NU,
                got: rhs_input.len(),
            });
        }
        let mut j = Jacobians::ZERO;
        jacobians(p, q, qd, inputs, qdd, &mut j);
        out.rhs_position = j.rhs_position;
        out.rhs_velocity = j.rhs_velocity;
        out.mass_position = j.mass_position;
        for (i, row) in j.rhs_input.iter().enumerate() {
            for (c, v) in row.iter().enumerate() {
                rhs_input[c * N + i] = *v;
            }
        }
        ::core::result::Result::Ok(true)
    }
}
/// `sin` through `libm` where the crate enables it (for `no_std`), else `f64::sin`.
#[cfg(feature = "libm")]
#[inline(always)]
fn sin(x: f64) -> f64 {
    ::libm::sin(x)
}
/// `sin` through `libm` where the crate enables it (for `no_std`), else `f64::sin`.
#[cfg(not(feature = "libm"))]
#[inline(always)]
fn sin(x: f64) -> f64 {
    x.sin()
}
/// `cos` through `libm` where the crate enables it (for `no_std`), else `f64::cos`.
#[cfg(feature = "libm")]
#[inline(always)]
fn cos(x: f64) -> f64 {
    ::libm::cos(x)
}
/// `cos` through `libm` where the crate enables it (for `no_std`), else `f64::cos`.
#[cfg(not(feature = "libm"))]
#[inline(always)]
fn cos(x: f64) -> f64 {
    x.cos()
}
