// @generated from model/beam_particle_seed.flex by flexlink generate; do not edit.
// eval: 29 outputs, 244 temporaries, 74 adds, 167 multiplies, 1 divides, 2 calls
// mass_and_rhs: 14 outputs, 171 temporaries, 55 adds, 113 multiplies, 1 divides, 2 calls
// mass_matrix: 10 outputs, 54 temporaries, 13 adds, 40 multiplies, 1 divides, 0 calls
// Kernels of the model `beam_particle_seed`.
//
// Rotating flexible beam carrying a sliding particle, with the kinematics of the seed's printed matrices.
//
// One cubic Hermite element clamped at the hub: `q1` is the tip deflection and `q2` the tip
// slope. The hub angle `theta` is measured from the horizontal and gravity points along the
// inertial -y axis. A beam point sits at `P(x) = R(theta) [x, w(x, t)]`; the particle of mass
// `m` sits at `P(u)` with `u` a free coordinate. As in the seed, its velocity omits the
// convective term `w'(u) u'`: it slides along the undeformed axis, `v_p = (dP/dt at fixed x)(u) + R [u', 0]`.

/// Parameters of the model `beam_particle_seed`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Params {
    /// Parameter `rho_a`: Beam mass per unit length, in `kg/m`.
    pub rho_a: f64,
    /// Parameter `ei`: Flexural rigidity E I, in `N m^2`.
    pub ei: f64,
    /// Parameter `l`: Beam length, in `m`.
    pub l: f64,
    /// Parameter `m`: Particle mass, in `kg`.
    pub m: f64,
    /// Parameter `g`: Gravitational acceleration, in `m/s^2`.
    pub g: f64,
}
impl Params {
    /// The parameters from values in [`PARAMETERS`] order.
    pub const fn from_array(values: [f64; NP]) -> Params {
        Params {
            rho_a: values[0],
            ei: values[1],
            l: values[2],
            m: values[3],
            g: values[4],
        }
    }
    /// The values in [`PARAMETERS`] order.
    pub const fn to_array(&self) -> [f64; NP] {
        [self.rho_a, self.ei, self.l, self.m, self.g]
    }
}
/// Number of coordinates: rows and columns of M and K, length of r.
pub const N: usize = 4;
/// Number of parameters.
pub const NP: usize = 5;
/// Number of inputs.
pub const NU: usize = 2;
/// Number of named outputs.
pub const NO: usize = 2;
/// Index of coordinate `q1`: Tip deflection, in `m`.
pub const Q1: usize = 0;
/// Index of coordinate `q2`: Tip slope, in `rad`.
pub const Q2: usize = 1;
/// Index of coordinate `u`: Particle position along the beam, from the hub, in `m`.
pub const U: usize = 2;
/// Index of coordinate `theta`: Hub angle from the horizontal, in `rad`.
pub const THETA: usize = 3;
/// Index of input `tau`: Hub torque, in `N m`. It acts on `theta`.
pub const IN_TAU: usize = 0;
/// Index of input `f`: Axial force between beam and particle, in `N`. It acts on `u`.
pub const IN_F: usize = 1;
/// Index of output `tip_deflection`: Tip deflection in the rotating frame, in `m`.
pub const OUT_TIP_DEFLECTION: usize = 0;
/// Index of output `particle_deflection`: Lateral deflection of the beam under the particle, in `m`.
pub const OUT_PARTICLE_DEFLECTION: usize = 1;
/// Number of mesh elements; one without a mesh.
pub const ELEMENTS: usize = 1;
/// The coordinate that selects the mesh element, if any.
pub const ELEMENT_COORDINATE: Option<usize> = None;
/// The model `beam_particle_seed` has no mesh: everything lies in its one element.
pub fn element_of(_p: &Params, _q: &[f64; N]) -> Option<usize> {
    Some(0)
}
/// The nodes of the one element without a mesh: the whole line.
pub fn mesh_nodes(_p: &Params) -> [f64; 2] {
    [f64::NEG_INFINITY, f64::INFINITY]
}
/// Coordinate names in index order; velocities are `<name>_dot`.
pub const COORDINATES: [&str; N] = ["q1", "q2", "u", "theta"];
/// Parameter names in [`Params::from_array`] order.
pub const PARAMETERS: [&str; NP] = ["rho_a", "ei", "l", "m", "g"];
/// Input names in index order.
pub const INPUTS: [&str; NU] = ["tau", "f"];
/// Output names in index order.
pub const OUTPUTS: [&str; NO] = ["tip_deflection", "particle_deflection"];
/// Units of the coordinates as the model declares them (`""` where it gives none).
pub const COORDINATE_UNITS: [&str; N] = ["m", "rad", "m", "rad"];
/// Units of the inputs.
pub const INPUT_UNITS: [&str; NU] = ["N m", "N"];
/// Units of the outputs.
pub const OUTPUT_UNITS: [&str; NO] = ["m", "m"];
/// Number of shape values [`shapes`] writes: `x` and `y` of every point of every
/// `shape` item.
pub const NS: usize = 36;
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
/// Evaluates M, K, r, T, V, the dissipated power and the outputs at one state, sharing every temporary (244 operations: 74 adds, 167 multiplies, 1 divides, 2 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn eval(
    p: &Params,
    q: &[f64; N],
    qd: &[f64; N],
    inputs: &[f64; NU],
    out: &mut Output,
) {
    let t0 = cos(q[THETA]);
    let t1 = sin(q[THETA]);
    let t2 = 1.0 / p.l;
    let t3 = q[U] * t2;
    let t4 = 1.5 - t3;
    let t5 = t3 * t3;
    let t6 = t4 * t5;
    let t7 = -2.0 * t6;
    let t8 = 1.0 - t3;
    let t9 = q[U] * t8;
    let t10 = t3 * t9;
    let t11 = t7 * q[Q1];
    let t12 = t10 * q[Q2];
    let t13 = t11 + t12;
    let t14 = t7 * qd[Q1];
    let t15 = t10 * qd[Q2];
    let t16 = q[U] * qd[THETA];
    let t17 = t16 - t15;
    let t18 = t14 - t17;
    let t19 = t13 * qd[THETA];
    let t20 = t2 * t8;
    let t21 = t3 * t20;
    let t22 = -6.0 * t21;
    let t23 = 0.6666666666666666 - t3;
    let t24 = t3 * t23;
    let t25 = 3.0 * t24;
    let t26 = qd[Q1] * t22;
    let t27 = qd[Q2] * t25;
    let t28 = t27 - qd[THETA];
    let t29 = t26 + t28;
    let t30 = t7 * qd[THETA];
    let t31 = t10 * qd[THETA];
    let t32 = q[Q1] * t22;
    let t33 = q[Q2] * t25;
    let t34 = t32 + t33;
    let t35 = qd[THETA] * t34;
    let t36 = t14 + t15;
    let t37 = qd[THETA] * t36;
    let t38 = t7 * t7;
    let t39 = p.m * t38;
    let t40 = p.l * p.rho_a;
    let t41 = 0.37142857142857144 * t40;
    let t42 = t39 + t41;
    let t43 = t10 * p.m;
    let t44 = t7 * t43;
    let t45 = p.l * p.l;
    let t46 = p.rho_a * t45;
    let t47 = 0.05238095238095238 * t46;
    let t48 = t44 - t47;
    let t49 = t7 * p.m;
    let t50 = q[U] * t49;
    let t51 = 0.35 * t46;
    let t52 = t51 - t50;
    let t53 = t10 * t10;
    let t54 = p.m * t53;
    let t55 = p.l * t45;
    let t56 = p.rho_a * t55;
    let t57 = 0.009523809523809525 * t56;
    let t58 = t54 + t57;
    let t59 = q[U] * t43;
    let t60 = t13 * p.m;
    let t61 = p.l * q[Q2];
    let t62 = 0.09090909090909091 * t61;
    let t63 = q[Q1] - t62;
    let t64 = q[Q2] * t63;
    let t65 = 3.1818181818181817 * p.l;
    let t66 = t64 - t65;
    let t67 = p.l * t66;
    let t68 = q[Q1] * q[Q1];
    let t69 = 3.5454545454545454 * t68;
    let t70 = t67 - t69;
    let t71 = p.l * t70;
    let t72 = p.rho_a * t71;
    let t73 = q[U] * q[U];
    let t74 = t13 * t13;
    let t75 = t73 + t74;
    let t76 = p.m * t75;
    let t77 = t2 * t2;
    let t78 = t2 * t77;
    let t79 = p.ei * t78;
    let t80 = 12.0 * t79;
    let t81 = p.ei * t77;
    let t82 = -6.0 * t81;
    let t83 = t2 * p.ei;
    let t84 = 4.0 * t83;
    let t85 = t7 * t29;
    let t86 = t18 * t22;
    let t87 = t86 - t30;
    let t88 = t85 + t87;
    let t89 = t88 * qd[U];
    let t90 = t0 * p.g;
    let t91 = t7 * t90;
    let t92 = t19 * t30;
    let t93 = t91 + t92;
    let t94 = t89 - t93;
    let t95 = p.m * t94;
    let t96 = 0.14102564102564102 * t61;
    let t97 = q[Q1] - t96;
    let t98 = qd[THETA] * qd[THETA];
    let t99 = t97 * t98;
    let t100 = 1.3461538461538463 * t90;
    let t101 = t99 - t100;
    let t102 = p.l * t101;
    let t103 = p.rho_a * t102;
    let t104 = 0.37142857142857144 * t103;
    let t105 = t104 - t95;
    let t106 = t10 * t29;
    let t107 = t18 * t25;
    let t108 = t10 * t90;
    let t109 = t19 * t31;
    let t110 = t108 + t109;
    let t111 = 0.18181818181818182 * t61;
    let t112 = q[Q1] - t111;
    let t113 = t98 * t112;
    let t114 = 1.5909090909090908 * t90;
    let t115 = t113 - t114;
    let t116 = t45 * t115;
    let t117 = p.rho_a * t116;
    let t118 = t34 * t0;
    let t119 = t118 - t1;
    let t120 = p.g * t119;
    let t121 = t18 * t29;
    let t122 = t19 * t35;
    let t123 = t122 - t37;
    let t124 = t121 + t123;
    let t125 = t120 + t124;
    let t126 = p.m * t125;
    let t127 = t126 + inputs[IN_F];
    let t128 = t19 + qd[U];
    let t129 = t34 * t128;
    let t130 = q[U] * t29;
    let t131 = t13 * t35;
    let t132 = t18 - t36;
    let t133 = t131 - t132;
    let t134 = t130 - t133;
    let t135 = t134 - t129;
    let t136 = qd[U] * t135;
    let t137 = p.g * t1;
    let t138 = t37 + t137;
    let t139 = t13 * t138;
    let t140 = q[U] * t90;
    let t141 = t19 * t36;
    let t142 = t140 + t141;
    let t143 = t139 + t142;
    let t144 = t136 - t143;
    let t145 = p.m * t144;
    let t146 = qd[Q2] * t112;
    let t147 = q[Q2] * qd[Q1];
    let t148 = t146 + t147;
    let t149 = qd[THETA] * t148;
    let t150 = q[Q2] * t1;
    let t151 = 6.0 * t0;
    let t152 = t150 + t151;
    let t153 = p.g * t152;
    let t154 = 0.7954545454545454 * t153;
    let t155 = t149 - t154;
    let t156 = p.l * t155;
    let t157 = qd[Q1] * qd[THETA];
    let t158 = 0.6730769230769231 * t137;
    let t159 = t157 - t158;
    let t160 = q[Q1] * t159;
    let t161 = 7.090909090909091 * t160;
    let t162 = t161 - t156;
    let t163 = p.l * t162;
    let t164 = p.rho_a * t163;
    let t165 = qd[THETA] * t66;
    let t166 = p.l * qd[Q2];
    let t167 = 0.14285714285714285 * t166;
    let t168 = qd[Q1] - t167;
    let t169 = 6.681818181818182 * t168;
    let t170 = t165 - t169;
    let t171 = qd[THETA] * t170;
    let t172 = 0.09090909090909091 * t166;
    let t173 = qd[Q1] - t172;
    let t174 = qd[Q2] * t173;
    let t175 = t171 + t174;
    let t176 = p.l * t175;
    let t177 = qd[Q1] * qd[Q1];
    let t178 = t68 * t98;
    let t179 = t177 + t178;
    let t180 = 3.5454545454545454 * t179;
    let t181 = t176 - t180;
    let t182 = p.l * t181;
    let t183 = p.rho_a * t182;
    let t184 = 2.0 * t19;
    let t185 = qd[U] + t184;
    let t186 = qd[U] * t185;
    let t187 = t18 * t18;
    let t188 = t19 * t19;
    let t189 = t187 + t188;
    let t190 = t186 + t189;
    let t191 = p.m * t190;
    let t192 = 9.545454545454545 * t191;
    let t193 = t183 - t192;
    let t194 = -0.05238095238095238 * t193;
    let t195 = q[Q2] * t0;
    let t196 = 6.0 * t1;
    let t197 = t195 - t196;
    let t198 = p.l * t197;
    let t199 = q[Q1] * t0;
    let t200 = 6.0 * t199;
    let t201 = t200 - t198;
    let t202 = p.l * t201;
    let t203 = p.rho_a * t202;
    let t204 = q[U] * t1;
    let t205 = t13 * t0;
    let t206 = t204 - t205;
    let t207 = p.m * t206;
    let t208 = t2 * q[Q1];
    let t209 = t208 - q[Q2];
    let t210 = t2 * t209;
    let t211 = q[Q1] * t210;
    let t212 = q[Q2] * q[Q2];
    let t213 = 0.3333333333333333 * t212;
    let t214 = t211 + t213;
    let t215 = p.ei * t214;
    let t216 = t2 * t215;
    let t217 = t4 * q[Q1];
    let t218 = q[U] * q[Q2];
    let t219 = 0.5 * t218;
    let t220 = t217 + t219;
    let t221 = t3 * t220;
    let t222 = t221 - t219;
    let t223 = t3 * t222;
    let t224 = 2.0 * t223;
    let t225 = -0.05 * t56;
    let t226 = t225 - t59;
    let t227 = -0.10476190476190476 * t72;
    let t228 = t76 + t227;
    let t229 = t31 - t107;
    let t230 = t229 - t106;
    let t231 = qd[U] * t230;
    let t232 = t110 + t231;
    let t233 = p.m * t232;
    let t234 = -0.05238095238095238 * t117;
    let t235 = t233 + t234;
    let t236 = 0.10476190476190476 * t164;
    let t237 = t236 - inputs[IN_TAU];
    let t238 = t145 - t237;
    let t239 = 0.08333333333333333 * t203;
    let t240 = t207 + t239;
    let t241 = p.g * t240;
    let t242 = 6.0 * t216;
    let t243 = t241 + t242;
    out.mass[Q1][Q1] = t42;
    out.mass[Q1][Q2] = t48;
    out.mass[Q2][Q1] = t48;
    out.mass[Q1][U] = 0.0;
    out.mass[U][Q1] = 0.0;
    out.mass[Q1][THETA] = t52;
    out.mass[THETA][Q1] = t52;
    out.mass[Q2][Q2] = t58;
    out.mass[Q2][U] = 0.0;
    out.mass[U][Q2] = 0.0;
    out.mass[Q2][THETA] = t226;
    out.mass[THETA][Q2] = t226;
    out.mass[U][U] = p.m;
    out.mass[U][THETA] = t60;
    out.mass[THETA][U] = t60;
    out.mass[THETA][THETA] = t228;
    out.stiffness[Q1][Q1] = t80;
    out.stiffness[Q1][Q2] = t82;
    out.stiffness[Q2][Q1] = t82;
    out.stiffness[Q1][U] = 0.0;
    out.stiffness[U][Q1] = 0.0;
    out.stiffness[Q1][THETA] = 0.0;
    out.stiffness[THETA][Q1] = 0.0;
    out.stiffness[Q2][Q2] = t84;
    out.stiffness[Q2][U] = 0.0;
    out.stiffness[U][Q2] = 0.0;
    out.stiffness[Q2][THETA] = 0.0;
    out.stiffness[THETA][Q2] = 0.0;
    out.stiffness[U][U] = 0.0;
    out.stiffness[U][THETA] = 0.0;
    out.stiffness[THETA][U] = 0.0;
    out.stiffness[THETA][THETA] = 0.0;
    out.rhs[Q1] = t105;
    out.rhs[Q2] = t235;
    out.rhs[U] = t127;
    out.rhs[THETA] = t238;
    out.kinetic = t194;
    out.potential = t243;
    out.dissipated_power = 0.0;
    out.outputs[OUT_TIP_DEFLECTION] = q[Q1];
    out.outputs[OUT_PARTICLE_DEFLECTION] = t224;
}
/// Evaluates M(q) and r(q, q', inputs) alone, what a time step needs besides the constant K (171 operations: 55 adds, 113 multiplies, 1 divides, 2 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn mass_and_rhs(
    p: &Params,
    q: &[f64; N],
    qd: &[f64; N],
    inputs: &[f64; NU],
    mass: &mut [[f64; N]; N],
    rhs: &mut [f64; N],
) {
    let t0 = cos(q[THETA]);
    let t1 = sin(q[THETA]);
    let t2 = 1.0 / p.l;
    let t3 = q[U] * t2;
    let t4 = 1.5 - t3;
    let t5 = t3 * t3;
    let t6 = t4 * t5;
    let t7 = -2.0 * t6;
    let t8 = 1.0 - t3;
    let t9 = q[U] * t8;
    let t10 = t3 * t9;
    let t11 = t7 * q[Q1];
    let t12 = t10 * q[Q2];
    let t13 = t11 + t12;
    let t14 = t7 * qd[Q1];
    let t15 = t10 * qd[Q2];
    let t16 = q[U] * qd[THETA];
    let t17 = t16 - t15;
    let t18 = t14 - t17;
    let t19 = t13 * qd[THETA];
    let t20 = t2 * t8;
    let t21 = t3 * t20;
    let t22 = -6.0 * t21;
    let t23 = 0.6666666666666666 - t3;
    let t24 = t3 * t23;
    let t25 = 3.0 * t24;
    let t26 = qd[Q1] * t22;
    let t27 = qd[Q2] * t25;
    let t28 = t27 - qd[THETA];
    let t29 = t26 + t28;
    let t30 = t7 * qd[THETA];
    let t31 = t10 * qd[THETA];
    let t32 = q[Q1] * t22;
    let t33 = q[Q2] * t25;
    let t34 = t32 + t33;
    let t35 = qd[THETA] * t34;
    let t36 = t14 + t15;
    let t37 = qd[THETA] * t36;
    let t38 = t7 * t7;
    let t39 = p.m * t38;
    let t40 = p.l * p.rho_a;
    let t41 = 0.37142857142857144 * t40;
    let t42 = t39 + t41;
    let t43 = t10 * p.m;
    let t44 = t7 * t43;
    let t45 = p.l * p.l;
    let t46 = p.rho_a * t45;
    let t47 = 0.05238095238095238 * t46;
    let t48 = t44 - t47;
    let t49 = t7 * p.m;
    let t50 = q[U] * t49;
    let t51 = 0.35 * t46;
    let t52 = t51 - t50;
    let t53 = t10 * t10;
    let t54 = p.m * t53;
    let t55 = p.l * t45;
    let t56 = p.rho_a * t55;
    let t57 = 0.009523809523809525 * t56;
    let t58 = t54 + t57;
    let t59 = q[U] * t43;
    let t60 = t13 * p.m;
    let t61 = p.l * q[Q2];
    let t62 = 0.09090909090909091 * t61;
    let t63 = q[Q1] - t62;
    let t64 = q[Q2] * t63;
    let t65 = 3.1818181818181817 * p.l;
    let t66 = t64 - t65;
    let t67 = p.l * t66;
    let t68 = q[Q1] * q[Q1];
    let t69 = 3.5454545454545454 * t68;
    let t70 = t67 - t69;
    let t71 = p.l * t70;
    let t72 = p.rho_a * t71;
    let t73 = q[U] * q[U];
    let t74 = t13 * t13;
    let t75 = t73 + t74;
    let t76 = p.m * t75;
    let t77 = t7 * t29;
    let t78 = t18 * t22;
    let t79 = t78 - t30;
    let t80 = t77 + t79;
    let t81 = t80 * qd[U];
    let t82 = t0 * p.g;
    let t83 = t7 * t82;
    let t84 = t19 * t30;
    let t85 = t83 + t84;
    let t86 = t81 - t85;
    let t87 = p.m * t86;
    let t88 = 0.14102564102564102 * t61;
    let t89 = q[Q1] - t88;
    let t90 = qd[THETA] * qd[THETA];
    let t91 = t89 * t90;
    let t92 = 1.3461538461538463 * t82;
    let t93 = t91 - t92;
    let t94 = p.l * t93;
    let t95 = p.rho_a * t94;
    let t96 = 0.37142857142857144 * t95;
    let t97 = t96 - t87;
    let t98 = t10 * t29;
    let t99 = t18 * t25;
    let t100 = t10 * t82;
    let t101 = t19 * t31;
    let t102 = t100 + t101;
    let t103 = 0.18181818181818182 * t61;
    let t104 = q[Q1] - t103;
    let t105 = t90 * t104;
    let t106 = 1.5909090909090908 * t82;
    let t107 = t105 - t106;
    let t108 = t45 * t107;
    let t109 = p.rho_a * t108;
    let t110 = t34 * t0;
    let t111 = t110 - t1;
    let t112 = p.g * t111;
    let t113 = t18 * t29;
    let t114 = t19 * t35;
    let t115 = t114 - t37;
    let t116 = t113 + t115;
    let t117 = t112 + t116;
    let t118 = p.m * t117;
    let t119 = t118 + inputs[IN_F];
    let t120 = t19 + qd[U];
    let t121 = t34 * t120;
    let t122 = q[U] * t29;
    let t123 = t13 * t35;
    let t124 = t18 - t36;
    let t125 = t123 - t124;
    let t126 = t122 - t125;
    let t127 = t126 - t121;
    let t128 = qd[U] * t127;
    let t129 = p.g * t1;
    let t130 = t37 + t129;
    let t131 = t13 * t130;
    let t132 = q[U] * t82;
    let t133 = t19 * t36;
    let t134 = t132 + t133;
    let t135 = t131 + t134;
    let t136 = t128 - t135;
    let t137 = p.m * t136;
    let t138 = qd[Q2] * t104;
    let t139 = q[Q2] * qd[Q1];
    let t140 = t138 + t139;
    let t141 = qd[THETA] * t140;
    let t142 = q[Q2] * t1;
    let t143 = 6.0 * t0;
    let t144 = t142 + t143;
    let t145 = p.g * t144;
    let t146 = 0.7954545454545454 * t145;
    let t147 = t141 - t146;
    let t148 = p.l * t147;
    let t149 = qd[Q1] * qd[THETA];
    let t150 = 0.6730769230769231 * t129;
    let t151 = t149 - t150;
    let t152 = q[Q1] * t151;
    let t153 = 7.090909090909091 * t152;
    let t154 = t153 - t148;
    let t155 = p.l * t154;
    let t156 = p.rho_a * t155;
    let t157 = -0.05 * t56;
    let t158 = t157 - t59;
    let t159 = -0.10476190476190476 * t72;
    let t160 = t76 + t159;
    let t161 = t31 - t99;
    let t162 = t161 - t98;
    let t163 = qd[U] * t162;
    let t164 = t102 + t163;
    let t165 = p.m * t164;
    let t166 = -0.05238095238095238 * t109;
    let t167 = t165 + t166;
    let t168 = 0.10476190476190476 * t156;
    let t169 = t168 - inputs[IN_TAU];
    let t170 = t137 - t169;
    mass[Q1][Q1] = t42;
    mass[Q1][Q2] = t48;
    mass[Q2][Q1] = t48;
    mass[Q1][U] = 0.0;
    mass[U][Q1] = 0.0;
    mass[Q1][THETA] = t52;
    mass[THETA][Q1] = t52;
    mass[Q2][Q2] = t58;
    mass[Q2][U] = 0.0;
    mass[U][Q2] = 0.0;
    mass[Q2][THETA] = t158;
    mass[THETA][Q2] = t158;
    mass[U][U] = p.m;
    mass[U][THETA] = t60;
    mass[THETA][U] = t60;
    mass[THETA][THETA] = t160;
    rhs[Q1] = t97;
    rhs[Q2] = t167;
    rhs[U] = t119;
    rhs[THETA] = t170;
}
/// Evaluates the mass matrix M(q) alone (54 operations: 13 adds, 40 multiplies, 1 divides, 0 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn mass_matrix(p: &Params, q: &[f64; N], out: &mut [[f64; N]; N]) {
    let t0 = q[U] / p.l;
    let t1 = 1.5 - t0;
    let t2 = t0 * t0;
    let t3 = t1 * t2;
    let t4 = -2.0 * t3;
    let t5 = 1.0 - t0;
    let t6 = q[U] * t5;
    let t7 = t0 * t6;
    let t8 = t4 * q[Q1];
    let t9 = t7 * q[Q2];
    let t10 = t8 + t9;
    let t11 = t4 * t4;
    let t12 = p.m * t11;
    let t13 = p.l * p.rho_a;
    let t14 = 0.37142857142857144 * t13;
    let t15 = t12 + t14;
    let t16 = t7 * p.m;
    let t17 = t4 * t16;
    let t18 = p.l * p.l;
    let t19 = p.rho_a * t18;
    let t20 = 0.05238095238095238 * t19;
    let t21 = t17 - t20;
    let t22 = t4 * p.m;
    let t23 = q[U] * t22;
    let t24 = 0.35 * t19;
    let t25 = t24 - t23;
    let t26 = t7 * t7;
    let t27 = p.m * t26;
    let t28 = p.l * t18;
    let t29 = p.rho_a * t28;
    let t30 = 0.009523809523809525 * t29;
    let t31 = t27 + t30;
    let t32 = q[U] * t16;
    let t33 = t10 * p.m;
    let t34 = p.l * q[Q2];
    let t35 = 0.09090909090909091 * t34;
    let t36 = q[Q1] - t35;
    let t37 = q[Q2] * t36;
    let t38 = 3.1818181818181817 * p.l;
    let t39 = t37 - t38;
    let t40 = p.l * t39;
    let t41 = q[Q1] * q[Q1];
    let t42 = 3.5454545454545454 * t41;
    let t43 = t40 - t42;
    let t44 = p.l * t43;
    let t45 = p.rho_a * t44;
    let t46 = q[U] * q[U];
    let t47 = t10 * t10;
    let t48 = t46 + t47;
    let t49 = p.m * t48;
    let t50 = -0.05 * t29;
    let t51 = t50 - t32;
    let t52 = -0.10476190476190476 * t45;
    let t53 = t49 + t52;
    out[Q1][Q1] = t15;
    out[Q1][Q2] = t21;
    out[Q2][Q1] = t21;
    out[Q1][U] = 0.0;
    out[U][Q1] = 0.0;
    out[Q1][THETA] = t25;
    out[THETA][Q1] = t25;
    out[Q2][Q2] = t31;
    out[Q2][U] = 0.0;
    out[U][Q2] = 0.0;
    out[Q2][THETA] = t51;
    out[THETA][Q2] = t51;
    out[U][U] = p.m;
    out[U][THETA] = t33;
    out[THETA][U] = t33;
    out[THETA][THETA] = t53;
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
    out[Q1] = 0.0;
    out[Q2] = 0.0;
    out[U] = inputs[IN_F];
    out[THETA] = inputs[IN_TAU];
}
/// Evaluates the power `q' . dD/dq'` the dissipation function `D` takes out of the system (zero without `dissipation` items), so that `d(T + V)/dt = Q . q' - P`.
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn dissipated_power(_p: &Params, _q: &[f64; N], _qd: &[f64; N], out: &mut f64) {
    *out = 0.0;
}
/// Evaluates the exact derivatives `dr/dq`, `dr/dq'`, `dr/du` and `(dM/dq) qdd` at one state and acceleration `qdd`, what Newton's method and linearization need (377 operations: 125 adds, 249 multiplies, 1 divides, 2 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn jacobians(
    p: &Params,
    q: &[f64; N],
    qd: &[f64; N],
    _inputs: &[f64; NU],
    qdd: &[f64; N],
    out: &mut Jacobians,
) {
    let t0 = cos(q[THETA]);
    let t1 = sin(q[THETA]);
    let t2 = 1.0 / p.l;
    let t3 = q[U] * t2;
    let t4 = 1.5 - t3;
    let t5 = t3 * t3;
    let t6 = t4 * t5;
    let t7 = -2.0 * t6;
    let t8 = 1.0 - t3;
    let t9 = q[U] * t8;
    let t10 = t3 * t9;
    let t11 = t7 * q[Q1];
    let t12 = t10 * q[Q2];
    let t13 = t11 + t12;
    let t14 = t7 * qd[Q1];
    let t15 = t10 * qd[Q2];
    let t16 = q[U] * qd[THETA];
    let t17 = t16 - t15;
    let t18 = t14 - t17;
    let t19 = t13 * qd[THETA];
    let t20 = t2 * t8;
    let t21 = t3 * t20;
    let t22 = -6.0 * t21;
    let t23 = 0.6666666666666666 - t3;
    let t24 = t3 * t23;
    let t25 = 3.0 * t24;
    let t26 = qd[Q1] * t22;
    let t27 = qd[Q2] * t25;
    let t28 = t27 - qd[THETA];
    let t29 = t26 + t28;
    let t30 = t7 * qd[THETA];
    let t31 = t10 * qd[THETA];
    let t32 = q[Q1] * t22;
    let t33 = q[Q2] * t25;
    let t34 = t32 + t33;
    let t35 = qd[THETA] * t34;
    let t36 = t14 + t15;
    let t37 = qd[THETA] * t36;
    let t38 = 0.5 - t3;
    let t39 = t2 * t2;
    let t40 = t38 * t39;
    let t41 = -12.0 * t40;
    let t42 = 0.3333333333333333 - t3;
    let t43 = t2 * t42;
    let t44 = 6.0 * t43;
    let t45 = qd[Q1] * t41;
    let t46 = qd[Q2] * t44;
    let t47 = t45 + t46;
    let t48 = qd[THETA] * t22;
    let t49 = qd[THETA] * t25;
    let t50 = q[Q1] * t41;
    let t51 = q[Q2] * t44;
    let t52 = t50 + t51;
    let t53 = qd[THETA] * t52;
    let t54 = t26 + t27;
    let t55 = qd[THETA] * t54;
    let t56 = p.l * p.rho_a;
    let t57 = qd[THETA] * qd[THETA];
    let t58 = t56 * t57;
    let t59 = t30 * t30;
    let t60 = t59 * p.m;
    let t61 = p.l * p.l;
    let t62 = p.rho_a * t61;
    let t63 = t57 * t62;
    let t64 = t30 * t31;
    let t65 = p.m * t64;
    let t66 = t7 * t47;
    let t67 = t22 * t29;
    let t68 = t18 * t41;
    let t69 = t0 * p.g;
    let t70 = t22 * t69;
    let t71 = t30 * t35;
    let t72 = t19 * t48;
    let t73 = t71 + t72;
    let t74 = t70 + t73;
    let t75 = t7 * p.m;
    let t76 = 0.5 * t56;
    let t77 = p.l * t61;
    let t78 = p.rho_a * t77;
    let t79 = t57 * t78;
    let t80 = t31 * t31;
    let t81 = p.m * t80;
    let t82 = t10 * t47;
    let t83 = t25 * t29;
    let t84 = t18 * t44;
    let t85 = t25 * t69;
    let t86 = t31 * t35;
    let t87 = t19 * t49;
    let t88 = t86 + t87;
    let t89 = t85 + t88;
    let t90 = t10 * p.m;
    let t91 = p.m * t74;
    let t92 = p.m * t89;
    let t93 = t18 * t47;
    let t94 = t35 * t35;
    let t95 = t19 * t53;
    let t96 = t29 * t29;
    let t97 = t52 * t0;
    let t98 = p.g * t97;
    let t99 = t98 - t55;
    let t100 = t96 + t99;
    let t101 = t95 + t100;
    let t102 = t94 + t101;
    let t103 = t93 + t102;
    let t104 = p.m * t103;
    let t105 = t34 * t1;
    let t106 = t0 + t105;
    let t107 = p.g * t106;
    let t108 = p.m * t107;
    let t109 = -t108;
    let t110 = t19 + qd[U];
    let t111 = t22 * t110;
    let t112 = t7 * t35;
    let t113 = t30 * t34;
    let t114 = t13 * t48;
    let t115 = t113 + t114;
    let t116 = t112 + t115;
    let t117 = t111 + t116;
    let t118 = qd[U] * t117;
    let t119 = p.g * t1;
    let t120 = t37 + t119;
    let t121 = t7 * t120;
    let t122 = t30 * t36;
    let t123 = t121 + t122;
    let t124 = t118 + t123;
    let t125 = p.m * t124;
    let t126 = p.l * qd[Q2];
    let t127 = 0.14102564102564102 * t126;
    let t128 = qd[Q1] - t127;
    let t129 = qd[THETA] * t128;
    let t130 = 0.6730769230769231 * t119;
    let t131 = t129 - t130;
    let t132 = p.l * t131;
    let t133 = p.rho_a * t132;
    let t134 = t25 * t110;
    let t135 = t10 * t35;
    let t136 = t31 * t34;
    let t137 = t13 * t49;
    let t138 = t136 + t137;
    let t139 = t135 + t138;
    let t140 = t134 + t139;
    let t141 = qd[U] * t140;
    let t142 = t10 * t120;
    let t143 = t31 * t36;
    let t144 = t142 + t143;
    let t145 = t141 + t144;
    let t146 = p.m * t145;
    let t147 = 0.18181818181818182 * t126;
    let t148 = qd[Q1] - t147;
    let t149 = qd[THETA] * t148;
    let t150 = 0.7954545454545454 * t119;
    let t151 = t149 - t150;
    let t152 = t61 * t151;
    let t153 = p.rho_a * t152;
    let t154 = 0.10476190476190476 * t153;
    let t155 = t154 - t146;
    let t156 = t52 * t110;
    let t157 = q[U] * t47;
    let t158 = t34 * t35;
    let t159 = t13 * t53;
    let t160 = t54 + t159;
    let t161 = 0.5 * t160;
    let t162 = t29 - t161;
    let t163 = t158 - t162;
    let t164 = 2.0 * t163;
    let t165 = t157 - t164;
    let t166 = t165 - t156;
    let t167 = qd[U] * t166;
    let t168 = t34 * t120;
    let t169 = t35 * t36;
    let t170 = t19 * t54;
    let t171 = t13 * t55;
    let t172 = t69 + t171;
    let t173 = t170 + t172;
    let t174 = t169 + t173;
    let t175 = t168 + t174;
    let t176 = t167 - t175;
    let t177 = p.m * t176;
    let t178 = q[Q2] * t0;
    let t179 = 6.0 * t1;
    let t180 = t178 - t179;
    let t181 = p.l * t180;
    let t182 = q[Q1] * t0;
    let t183 = 6.0 * t182;
    let t184 = t183 - t181;
    let t185 = p.l * t184;
    let t186 = p.rho_a * t185;
    let t187 = q[U] * t1;
    let t188 = t13 * t0;
    let t189 = t187 - t188;
    let t190 = p.m * t189;
    let t191 = p.m * qd[U];
    let t192 = t22 * t191;
    let t193 = t7 * t192;
    let t194 = -2.0 * t193;
    let t195 = t7 * t25;
    let t196 = t10 * t22;
    let t197 = t195 + t196;
    let t198 = qd[U] * t197;
    let t199 = p.m * t198;
    let t200 = -t199;
    let t201 = t7 * t29;
    let t202 = t18 * t22;
    let t203 = t202 - t30;
    let t204 = t201 + t203;
    let t205 = p.m * t204;
    let t206 = -t205;
    let t207 = q[U] * t22;
    let t208 = 2.0 * t7;
    let t209 = t207 + t208;
    let t210 = qd[U] * t209;
    let t211 = t7 * t19;
    let t212 = t13 * t30;
    let t213 = t211 + t212;
    let t214 = t210 + t213;
    let t215 = p.m * t214;
    let t216 = p.l * q[Q2];
    let t217 = 0.14102564102564102 * t216;
    let t218 = q[Q1] - t217;
    let t219 = p.l * t218;
    let t220 = p.rho_a * t219;
    let t221 = qd[THETA] * t220;
    let t222 = 0.7428571428571429 * t221;
    let t223 = t215 + t222;
    let t224 = t25 * t191;
    let t225 = t10 * t224;
    let t226 = -2.0 * t225;
    let t227 = t10 * t29;
    let t228 = t18 * t25;
    let t229 = t228 - t31;
    let t230 = t227 + t229;
    let t231 = p.m * t230;
    let t232 = -t231;
    let t233 = q[U] * t25;
    let t234 = 2.0 * t10;
    let t235 = t233 + t234;
    let t236 = qd[U] * t235;
    let t237 = t10 * t19;
    let t238 = t13 * t31;
    let t239 = t237 + t238;
    let t240 = t236 + t239;
    let t241 = p.m * t240;
    let t242 = 0.18181818181818182 * t216;
    let t243 = q[Q1] - t242;
    let t244 = t61 * t243;
    let t245 = p.rho_a * t244;
    let t246 = qd[THETA] * t245;
    let t247 = 0.10476190476190476 * t246;
    let t248 = t241 - t247;
    let t249 = q[U] * t29;
    let t250 = t13 * t35;
    let t251 = t19 * t34;
    let t252 = t251 - t36;
    let t253 = t18 - t252;
    let t254 = t250 - t253;
    let t255 = qd[U] * t207;
    let t256 = t255 - t213;
    let t257 = p.m * t256;
    let t258 = t257 - t222;
    let t259 = qd[U] * t233;
    let t260 = t259 - t239;
    let t261 = p.m * t260;
    let t262 = t247 + t261;
    let t263 = t18 - t36;
    let t264 = t250 - t263;
    let t265 = t249 - t264;
    let t266 = qd[Q2] * t243;
    let t267 = q[Q2] * qd[Q1];
    let t268 = t266 + t267;
    let t269 = p.l * t268;
    let t270 = q[Q1] * qd[Q1];
    let t271 = 7.090909090909091 * t270;
    let t272 = t271 - t269;
    let t273 = p.l * t272;
    let t274 = p.rho_a * t273;
    let t275 = t13 * t34;
    let t276 = q[U] + t275;
    let t277 = qd[U] * t276;
    let t278 = t13 * t36;
    let t279 = t277 + t278;
    let t280 = p.m * t279;
    let t281 = 19.09090909090909 * t280;
    let t282 = t274 + t281;
    let t283 = -0.10476190476190476 * t282;
    let t284 = t22 * qdd[Q1];
    let t285 = t25 * qdd[Q2];
    let t286 = t285 - qdd[THETA];
    let t287 = t10 * qdd[Q2];
    let t288 = q[U] * qdd[THETA];
    let t289 = t7 * qdd[Q1];
    let t290 = p.m * qdd[THETA];
    let t291 = t7 * t290;
    let t292 = t10 * t290;
    let t293 = t34 * qdd[THETA];
    let t294 = p.m * t293;
    let t295 = t13 * p.m;
    let t296 = t7 * t295;
    let t297 = 2.6923076923076925 * t296;
    let t298 = t220 + t297;
    let t299 = qdd[THETA] * t298;
    let t300 = p.m * qdd[U];
    let t301 = t7 * t300;
    let t302 = t10 * t295;
    let t303 = 19.09090909090909 * t302;
    let t304 = t245 - t303;
    let t305 = qdd[THETA] * t304;
    let t306 = t10 * t300;
    let t307 = 2.0 * qdd[THETA];
    let t308 = t13 * qdd[THETA];
    let t309 = t287 + t289;
    let t310 = 0.37142857142857144 * t58;
    let t311 = t60 + t310;
    let t312 = -0.05238095238095238 * t63;
    let t313 = t65 + t312;
    let t314 = -2.0 * t67;
    let t315 = t48 - t68;
    let t316 = t314 + t315;
    let t317 = t316 - t66;
    let t318 = qd[U] * t317;
    let t319 = t74 + t318;
    let t320 = p.m * t319;
    let t321 = t76 - t75;
    let t322 = t1 * t321;
    let t323 = p.g * t322;
    let t324 = 0.009523809523809525 * t79;
    let t325 = t81 + t324;
    let t326 = -2.0 * t83;
    let t327 = t49 - t84;
    let t328 = t326 + t327;
    let t329 = t328 - t82;
    let t330 = qd[U] * t329;
    let t331 = t89 + t330;
    let t332 = p.m * t331;
    let t333 = -0.08333333333333333 * t62;
    let t334 = t333 - t90;
    let t335 = t1 * t334;
    let t336 = p.g * t335;
    let t337 = -0.7428571428571429 * t133;
    let t338 = t337 - t125;
    let t339 = 0.08333333333333333 * t186;
    let t340 = t190 + t339;
    let t341 = p.g * t340;
    let t342 = t254 - t249;
    let t343 = p.m * t342;
    let t344 = -2.0 * qd[U];
    let t345 = t344 - t19;
    let t346 = t34 * t345;
    let t347 = t265 + t346;
    let t348 = p.m * t347;
    let t349 = t287 - t288;
    let t350 = t22 * t349;
    let t351 = 2.0 * t284;
    let t352 = t286 + t351;
    let t353 = t7 * t352;
    let t354 = t350 + t353;
    let t355 = p.m * t354;
    let t356 = t289 - t288;
    let t357 = t25 * t356;
    let t358 = 2.0 * t285;
    let t359 = t358 - qdd[THETA];
    let t360 = t284 + t359;
    let t361 = t10 * t360;
    let t362 = t357 + t361;
    let t363 = p.m * t362;
    let t364 = 0.7428571428571429 * t299;
    let t365 = t301 + t364;
    let t366 = -0.10476190476190476 * t305;
    let t367 = t306 + t366;
    let t368 = t307 - t285;
    let t369 = t368 - t284;
    let t370 = q[U] * t369;
    let t371 = 2.0 * t308;
    let t372 = qdd[U] + t371;
    let t373 = t34 * t372;
    let t374 = t373 - t309;
    let t375 = t370 + t374;
    let t376 = p.m * t375;
    out.rhs_position[Q1][Q1] = t311;
    out.rhs_position[Q1][Q2] = t313;
    out.rhs_position[Q1][U] = t320;
    out.rhs_position[Q1][THETA] = t323;
    out.rhs_position[Q2][Q1] = t313;
    out.rhs_position[Q2][Q2] = t325;
    out.rhs_position[Q2][U] = t332;
    out.rhs_position[Q2][THETA] = t336;
    out.rhs_position[U][Q1] = t91;
    out.rhs_position[U][Q2] = t92;
    out.rhs_position[U][U] = t104;
    out.rhs_position[U][THETA] = t109;
    out.rhs_position[THETA][Q1] = t338;
    out.rhs_position[THETA][Q2] = t155;
    out.rhs_position[THETA][U] = t177;
    out.rhs_position[THETA][THETA] = t341;
    out.rhs_velocity[Q1][Q1] = t194;
    out.rhs_velocity[Q1][Q2] = t200;
    out.rhs_velocity[Q1][U] = t206;
    out.rhs_velocity[Q1][THETA] = t223;
    out.rhs_velocity[Q2][Q1] = t200;
    out.rhs_velocity[Q2][Q2] = t226;
    out.rhs_velocity[Q2][U] = t232;
    out.rhs_velocity[Q2][THETA] = t248;
    out.rhs_velocity[U][Q1] = t205;
    out.rhs_velocity[U][Q2] = t231;
    out.rhs_velocity[U][U] = 0.0;
    out.rhs_velocity[U][THETA] = t343;
    out.rhs_velocity[THETA][Q1] = t258;
    out.rhs_velocity[THETA][Q2] = t262;
    out.rhs_velocity[THETA][U] = t348;
    out.rhs_velocity[THETA][THETA] = t283;
    out.rhs_input[Q1][IN_TAU] = 0.0;
    out.rhs_input[Q1][IN_F] = 0.0;
    out.rhs_input[Q2][IN_TAU] = 0.0;
    out.rhs_input[Q2][IN_F] = 0.0;
    out.rhs_input[U][IN_TAU] = 0.0;
    out.rhs_input[U][IN_F] = 1.0;
    out.rhs_input[THETA][IN_TAU] = 1.0;
    out.rhs_input[THETA][IN_F] = 0.0;
    out.mass_position[Q1][Q1] = 0.0;
    out.mass_position[Q1][Q2] = 0.0;
    out.mass_position[Q1][U] = t355;
    out.mass_position[Q1][THETA] = 0.0;
    out.mass_position[Q2][Q1] = 0.0;
    out.mass_position[Q2][Q2] = 0.0;
    out.mass_position[Q2][U] = t363;
    out.mass_position[Q2][THETA] = 0.0;
    out.mass_position[U][Q1] = t291;
    out.mass_position[U][Q2] = t292;
    out.mass_position[U][U] = t294;
    out.mass_position[U][THETA] = 0.0;
    out.mass_position[THETA][Q1] = t365;
    out.mass_position[THETA][Q2] = t367;
    out.mass_position[THETA][U] = t376;
    out.mass_position[THETA][THETA] = 0.0;
}
/// Evaluates the positions of the `shape` items in the plane (`x` then `y` of each point, shape after shape), what pictures of the arm draw.
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn shapes(p: &Params, q: &[f64; N], out: &mut [f64; NS]) {
    let t0 = sin(q[THETA]);
    let t1 = cos(q[THETA]);
    let t2 = t0 * p.l;
    let t3 = t2 * q[Q2];
    let t4 = t0 * q[Q1];
    let t5 = p.l * t1;
    let t6 = 5.565217391304348 * t5;
    let t7 = t6 - t4;
    let t8 = 3.066666666666667 * t7;
    let t9 = t3 + t8;
    let t10 = 0.003662109375 * t9;
    let t11 = q[Q2] * t5;
    let t12 = q[Q1] * t1;
    let t13 = 5.565217391304348 * t2;
    let t14 = t12 + t13;
    let t15 = 3.066666666666667 * t14;
    let t16 = t11 - t15;
    let t17 = -0.003662109375 * t16;
    let t18 = 2.909090909090909 * t5;
    let t19 = t18 - t4;
    let t20 = 3.142857142857143 * t19;
    let t21 = t3 + t20;
    let t22 = 0.013671875 * t21;
    let t23 = 2.909090909090909 * t2;
    let t24 = t12 + t23;
    let t25 = 3.142857142857143 * t24;
    let t26 = t11 - t25;
    let t27 = -0.013671875 * t26;
    let t28 = 2.0317460317460316 * t5;
    let t29 = t28 - t4;
    let t30 = 3.230769230769231 * t29;
    let t31 = t3 + t30;
    let t32 = 0.028564453125 * t31;
    let t33 = 2.0317460317460316 * t2;
    let t34 = t12 + t33;
    let t35 = 3.230769230769231 * t34;
    let t36 = t11 - t35;
    let t37 = -0.028564453125 * t36;
    let t38 = 1.6 * t5;
    let t39 = t38 - t4;
    let t40 = 3.3333333333333335 * t39;
    let t41 = t3 + t40;
    let t42 = 0.046875 * t41;
    let t43 = 1.6 * t2;
    let t44 = t12 + t43;
    let t45 = 3.3333333333333335 * t44;
    let t46 = t11 - t45;
    let t47 = -0.046875 * t46;
    let t48 = 1.3473684210526315 * t5;
    let t49 = t48 - t4;
    let t50 = 3.4545454545454546 * t49;
    let t51 = t3 + t50;
    let t52 = 0.067138671875 * t51;
    let t53 = 1.3473684210526315 * t2;
    let t54 = t12 + t53;
    let t55 = 3.4545454545454546 * t54;
    let t56 = t11 - t55;
    let t57 = -0.067138671875 * t56;
    let t58 = 1.1851851851851851 * t5;
    let t59 = t58 - t4;
    let t60 = 3.6 * t59;
    let t61 = t3 + t60;
    let t62 = 0.087890625 * t61;
    let t63 = 1.1851851851851851 * t2;
    let t64 = t12 + t63;
    let t65 = 3.6 * t64;
    let t66 = t11 - t65;
    let t67 = -0.087890625 * t66;
    let t68 = 1.0756302521008403 * t5;
    let t69 = t68 - t4;
    let t70 = 3.7777777777777777 * t69;
    let t71 = t3 + t70;
    let t72 = 0.107666015625 * t71;
    let t73 = 1.0756302521008403 * t2;
    let t74 = t12 + t73;
    let t75 = 3.7777777777777777 * t74;
    let t76 = t11 - t75;
    let t77 = -0.107666015625 * t76;
    let t78 = t5 - t4;
    let t79 = 4.0 * t78;
    let t80 = t3 + t79;
    let t81 = 0.125 * t80;
    let t82 = t2 + t12;
    let t83 = 4.0 * t82;
    let t84 = t11 - t83;
    let t85 = -0.125 * t84;
    let t86 = 0.9481481481481482 * t5;
    let t87 = t86 - t4;
    let t88 = 4.285714285714286 * t87;
    let t89 = t3 + t88;
    let t90 = 0.138427734375 * t89;
    let t91 = 0.9481481481481482 * t2;
    let t92 = t12 + t91;
    let t93 = 4.285714285714286 * t92;
    let t94 = t11 - t93;
    let t95 = -0.138427734375 * t94;
    let t96 = 0.9142857142857143 * t5;
    let t97 = t96 - t4;
    let t98 = 4.666666666666667 * t97;
    let t99 = t3 + t98;
    let t100 = 0.146484375 * t99;
    let t101 = 0.9142857142857143 * t2;
    let t102 = t12 + t101;
    let t103 = 4.666666666666667 * t102;
    let t104 = t11 - t103;
    let t105 = -0.146484375 * t104;
    let t106 = 0.8951048951048951 * t5;
    let t107 = t106 - t4;
    let t108 = 5.2 * t107;
    let t109 = t3 + t108;
    let t110 = 0.147705078125 * t109;
    let t111 = 0.8951048951048951 * t2;
    let t112 = t12 + t111;
    let t113 = 5.2 * t112;
    let t114 = t11 - t113;
    let t115 = -0.147705078125 * t114;
    let t116 = 0.8888888888888888 * t5;
    let t117 = t116 - t4;
    let t118 = 6.0 * t117;
    let t119 = t3 + t118;
    let t120 = 0.140625 * t119;
    let t121 = 0.8888888888888888 * t2;
    let t122 = t12 + t121;
    let t123 = 6.0 * t122;
    let t124 = t11 - t123;
    let t125 = -0.140625 * t124;
    let t126 = 7.333333333333333 * t107;
    let t127 = t3 + t126;
    let t128 = 0.123779296875 * t127;
    let t129 = 7.333333333333333 * t112;
    let t130 = t11 - t129;
    let t131 = -0.123779296875 * t130;
    let t132 = 10.0 * t97;
    let t133 = t3 + t132;
    let t134 = 0.095703125 * t133;
    let t135 = 10.0 * t102;
    let t136 = t11 - t135;
    let t137 = -0.095703125 * t136;
    let t138 = 18.0 * t87;
    let t139 = t3 + t138;
    let t140 = 0.054931640625 * t139;
    let t141 = 18.0 * t92;
    let t142 = t11 - t141;
    let t143 = -0.054931640625 * t142;
    let t144 = q[U] / p.l;
    let t145 = 1.0 - t144;
    let t146 = t144 * t145;
    let t147 = t0 * t146;
    let t148 = q[Q2] * t147;
    let t149 = t1 + t148;
    let t150 = q[U] * t149;
    let t151 = 1.5 - t144;
    let t152 = t144 * t144;
    let t153 = t151 * t152;
    let t154 = q[Q1] * t153;
    let t155 = t0 * t154;
    let t156 = 2.0 * t155;
    let t157 = t150 - t156;
    let t158 = t1 * t146;
    let t159 = q[Q2] * t158;
    let t160 = t159 - t0;
    let t161 = q[U] * t160;
    let t162 = t1 * t154;
    let t163 = 2.0 * t162;
    let t164 = t163 - t161;
    out[0] = 0.0;
    out[1] = 0.0;
    out[2] = t10;
    out[3] = t17;
    out[4] = t22;
    out[5] = t27;
    out[6] = t32;
    out[7] = t37;
    out[8] = t42;
    out[9] = t47;
    out[10] = t52;
    out[11] = t57;
    out[12] = t62;
    out[13] = t67;
    out[14] = t72;
    out[15] = t77;
    out[16] = t81;
    out[17] = t85;
    out[18] = t90;
    out[19] = t95;
    out[20] = t100;
    out[21] = t105;
    out[22] = t110;
    out[23] = t115;
    out[24] = t120;
    out[25] = t125;
    out[26] = t128;
    out[27] = t131;
    out[28] = t134;
    out[29] = t137;
    out[30] = t140;
    out[31] = t143;
    out[32] = t78;
    out[33] = t82;
    out[34] = t157;
    out[35] = t164;
}
/// The accelerations `qdd = M^-1 (r - K q)` at one state: M, r and a straight-line `L D L^T` solve for this model's size, skipping the 2 identically zero entries of M's upper triangle (223 operations: 72 adds, 144 multiplies, 5 divides, 2 calls, 4 entries of L). Returns the first pivot that is not positive, leaving `qdd` untouched, when M is not positive definite.
#[allow(
    clippy::approx_constant,
    clippy::excessive_precision,
    clippy::too_many_lines,
    clippy::neg_cmp_op_on_partial_ord
)]
pub fn accelerations(
    p: &Params,
    q: &[f64; N],
    qd: &[f64; N],
    inputs: &[f64; NU],
    qdd: &mut [f64; N],
) -> ::core::result::Result<(), ::flexlink_kernel_api::NotPositiveDefinite> {
    let t0 = cos(q[THETA]);
    let t1 = sin(q[THETA]);
    let t2 = 1.0 / p.l;
    let t3 = q[U] * t2;
    let t4 = 1.5 - t3;
    let t5 = t3 * t3;
    let t6 = t4 * t5;
    let t7 = -2.0 * t6;
    let t8 = 1.0 - t3;
    let t9 = q[U] * t8;
    let t10 = t3 * t9;
    let t11 = t7 * q[Q1];
    let t12 = t10 * q[Q2];
    let t13 = t11 + t12;
    let t14 = t7 * qd[Q1];
    let t15 = t10 * qd[Q2];
    let t16 = q[U] * qd[THETA];
    let t17 = t16 - t15;
    let t18 = t14 - t17;
    let t19 = t13 * qd[THETA];
    let t20 = t2 * t8;
    let t21 = t3 * t20;
    let t22 = -6.0 * t21;
    let t23 = 0.6666666666666666 - t3;
    let t24 = t3 * t23;
    let t25 = 3.0 * t24;
    let t26 = qd[Q1] * t22;
    let t27 = qd[Q2] * t25;
    let t28 = t27 - qd[THETA];
    let t29 = t26 + t28;
    let t30 = t7 * qd[THETA];
    let t31 = t10 * qd[THETA];
    let t32 = q[Q1] * t22;
    let t33 = q[Q2] * t25;
    let t34 = t32 + t33;
    let t35 = qd[THETA] * t34;
    let t36 = t14 + t15;
    let t37 = qd[THETA] * t36;
    let t38 = t7 * t7;
    let t39 = p.m * t38;
    let t40 = p.l * p.rho_a;
    let t41 = 0.37142857142857144 * t40;
    let t42 = t39 + t41;
    let t43 = t10 * p.m;
    let t44 = t7 * t43;
    let t45 = p.l * p.l;
    let t46 = p.rho_a * t45;
    let t47 = 0.05238095238095238 * t46;
    let t48 = t44 - t47;
    let t49 = t7 * p.m;
    let t50 = q[U] * t49;
    let t51 = 0.35 * t46;
    let t52 = t51 - t50;
    let t53 = t10 * t10;
    let t54 = p.m * t53;
    let t55 = p.l * t45;
    let t56 = p.rho_a * t55;
    let t57 = 0.009523809523809525 * t56;
    let t58 = t54 + t57;
    let t59 = q[U] * t43;
    let t60 = t13 * p.m;
    let t61 = p.l * q[Q2];
    let t62 = 0.09090909090909091 * t61;
    let t63 = q[Q1] - t62;
    let t64 = q[Q2] * t63;
    let t65 = 3.1818181818181817 * p.l;
    let t66 = t64 - t65;
    let t67 = p.l * t66;
    let t68 = q[Q1] * q[Q1];
    let t69 = 3.5454545454545454 * t68;
    let t70 = t67 - t69;
    let t71 = p.l * t70;
    let t72 = p.rho_a * t71;
    let t73 = q[U] * q[U];
    let t74 = t13 * t13;
    let t75 = t73 + t74;
    let t76 = p.m * t75;
    let t77 = t7 * t29;
    let t78 = t18 * t22;
    let t79 = t78 - t30;
    let t80 = t77 + t79;
    let t81 = t80 * qd[U];
    let t82 = t0 * p.g;
    let t83 = t7 * t82;
    let t84 = t19 * t30;
    let t85 = t83 + t84;
    let t86 = t81 - t85;
    let t87 = p.m * t86;
    let t88 = 0.14102564102564102 * t61;
    let t89 = q[Q1] - t88;
    let t90 = qd[THETA] * qd[THETA];
    let t91 = t89 * t90;
    let t92 = 1.3461538461538463 * t82;
    let t93 = t91 - t92;
    let t94 = p.l * t93;
    let t95 = p.rho_a * t94;
    let t96 = t2 * q[Q1];
    let t97 = 0.5 * q[Q2];
    let t98 = t96 - t97;
    let t99 = t98 * p.ei;
    let t100 = t2 * t2;
    let t101 = t99 * t100;
    let t102 = 32.30769230769231 * t101;
    let t103 = t95 - t102;
    let t104 = 0.37142857142857144 * t103;
    let t105 = t104 - t87;
    let t106 = t10 * t29;
    let t107 = t18 * t25;
    let t108 = t10 * t82;
    let t109 = t19 * t31;
    let t110 = t108 + t109;
    let t111 = 0.18181818181818182 * t61;
    let t112 = q[Q1] - t111;
    let t113 = t90 * t112;
    let t114 = 1.5909090909090908 * t82;
    let t115 = t113 - t114;
    let t116 = t45 * t115;
    let t117 = p.rho_a * t116;
    let t118 = 0.6666666666666666 * q[Q2];
    let t119 = t96 - t118;
    let t120 = p.ei * t119;
    let t121 = t2 * t120;
    let t122 = 114.54545454545455 * t121;
    let t123 = t117 - t122;
    let t124 = t34 * t0;
    let t125 = t124 - t1;
    let t126 = p.g * t125;
    let t127 = t18 * t29;
    let t128 = t19 * t35;
    let t129 = t128 - t37;
    let t130 = t127 + t129;
    let t131 = t126 + t130;
    let t132 = p.m * t131;
    let t133 = t132 + inputs[IN_F];
    let t134 = t19 + qd[U];
    let t135 = t34 * t134;
    let t136 = q[U] * t29;
    let t137 = t13 * t35;
    let t138 = t18 - t36;
    let t139 = t137 - t138;
    let t140 = t136 - t139;
    let t141 = t140 - t135;
    let t142 = qd[U] * t141;
    let t143 = p.g * t1;
    let t144 = t37 + t143;
    let t145 = t13 * t144;
    let t146 = q[U] * t82;
    let t147 = t19 * t36;
    let t148 = t146 + t147;
    let t149 = t145 + t148;
    let t150 = t142 - t149;
    let t151 = p.m * t150;
    let t152 = qd[Q2] * t112;
    let t153 = q[Q2] * qd[Q1];
    let t154 = t152 + t153;
    let t155 = qd[THETA] * t154;
    let t156 = q[Q2] * t1;
    let t157 = 6.0 * t0;
    let t158 = t156 + t157;
    let t159 = p.g * t158;
    let t160 = 0.7954545454545454 * t159;
    let t161 = t155 - t160;
    let t162 = p.l * t161;
    let t163 = qd[Q1] * qd[THETA];
    let t164 = 0.6730769230769231 * t143;
    let t165 = t163 - t164;
    let t166 = q[Q1] * t165;
    let t167 = 7.090909090909091 * t166;
    let t168 = t167 - t162;
    let t169 = p.l * t168;
    let t170 = p.rho_a * t169;
    let t171 = -0.05 * t56;
    let t172 = t171 - t59;
    let t173 = -0.10476190476190476 * t72;
    let t174 = t76 + t173;
    let t175 = t31 - t107;
    let t176 = t175 - t106;
    let t177 = qd[U] * t176;
    let t178 = t110 + t177;
    let t179 = p.m * t178;
    let t180 = -0.05238095238095238 * t123;
    let t181 = t179 + t180;
    let t182 = 0.10476190476190476 * t170;
    let t183 = t182 - inputs[IN_TAU];
    let t184 = t151 - t183;
    let t185 = 1.0 / t42;
    let t186 = t48 * t185;
    let t187 = t52 * t185;
    let t188 = t48 * t186;
    let t189 = t58 - t188;
    let t190 = 1.0 / t189;
    let t191 = t48 * t187;
    let t192 = t172 - t191;
    let t193 = t190 * t192;
    let t194 = 1.0 / p.m;
    let t195 = t60 * t194;
    let t196 = t52 * t187;
    let t197 = t174 - t196;
    let t198 = t192 * t193;
    let t199 = t197 - t198;
    let t200 = t60 * t195;
    let t201 = t199 - t200;
    let t202 = 1.0 / t201;
    let t203 = t105 * t186;
    let t204 = t181 - t203;
    let t205 = t105 * t187;
    let t206 = t184 - t205;
    let t207 = t193 * t204;
    let t208 = t206 - t207;
    let t209 = t133 * t195;
    let t210 = t208 - t209;
    let t211 = t202 * t210;
    let t212 = t133 * t194;
    let t213 = t195 * t211;
    let t214 = t212 - t213;
    let t215 = t190 * t204;
    let t216 = t193 * t211;
    let t217 = t215 - t216;
    let t218 = t105 * t185;
    let t219 = t186 * t217;
    let t220 = t218 - t219;
    let t221 = t187 * t211;
    let t222 = t220 - t221;
    if !(t42 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: Q1,
            value: t42,
        });
    }
    if !(t189 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: Q2,
            value: t189,
        });
    }
    if !(p.m > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: U,
            value: p.m,
        });
    }
    if !(t201 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: THETA,
            value: t201,
        });
    }
    qdd[Q1] = t222;
    qdd[Q2] = t217;
    qdd[U] = t214;
    qdd[THETA] = t211;
    ::core::result::Result::Ok(())
}
/// The model `beam_particle_seed` as a `flexlink_kernel_api::Kernel`, for `flexlink::Compiled`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Kernel;
impl ::flexlink_kernel_api::Kernel<N> for Kernel {
    type Params = Params;
    const NAME: &'static str = "beam_particle_seed";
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
            name: "beam",
            curve: true,
            points: 17,
            unit: "m",
        },
        ::flexlink_kernel_api::Shape {
            name: "payload",
            curve: false,
            points: 1,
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
