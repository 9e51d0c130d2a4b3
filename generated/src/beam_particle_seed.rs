// @generated from model/beam_particle_seed.flex by flexlink generate; do not edit.
// eval: 29 outputs, 249 temporaries, 76 adds, 170 multiplies, 1 divides, 2 calls
// mass_and_rhs: 14 outputs, 175 temporaries, 57 adds, 115 multiplies, 1 divides, 2 calls
// mass_matrix: 10 outputs, 56 temporaries, 14 adds, 41 multiplies, 1 divides, 0 calls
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
/// Evaluates M, K, r, T, V, the dissipated power and the outputs at one state, sharing every temporary (249 operations: 76 adds, 170 multiplies, 1 divides, 2 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn eval(
    p: &Params,
    q: &[f64; N],
    qd: &[f64; N],
    inputs: &[f64; NU],
    out: &mut Output,
) {
    let t0 = 1.0 / p.l;
    let t1 = q[U] * t0;
    let t2 = 1.5 - t1;
    let t3 = t1 * t1;
    let t4 = t2 * t3;
    let t5 = -2.0 * t4;
    let t6 = 1.0 - t1;
    let t7 = q[U] * t6;
    let t8 = t1 * t7;
    let t9 = t5 * q[Q1];
    let t10 = t8 * q[Q2];
    let t11 = t9 + t10;
    let t12 = t5 * qd[Q1];
    let t13 = t8 * qd[Q2];
    let t14 = q[U] * qd[THETA];
    let t15 = t14 - t13;
    let t16 = t12 - t15;
    let t17 = t11 * qd[THETA];
    let t18 = t0 * t6;
    let t19 = t1 * t18;
    let t20 = -6.0 * t19;
    let t21 = 0.6666666666666666 - t1;
    let t22 = t1 * t21;
    let t23 = 3.0 * t22;
    let t24 = qd[Q1] * t20;
    let t25 = qd[Q2] * t23;
    let t26 = t25 - qd[THETA];
    let t27 = t24 + t26;
    let t28 = t5 * qd[THETA];
    let t29 = t8 * qd[THETA];
    let t30 = q[Q1] * t20;
    let t31 = q[Q2] * t23;
    let t32 = t30 + t31;
    let t33 = qd[THETA] * t32;
    let t34 = t12 + t13;
    let t35 = qd[THETA] * t34;
    let t36 = t5 * t5;
    let t37 = p.m * t36;
    let t38 = p.l * p.rho_a;
    let t39 = 0.37142857142857144 * t38;
    let t40 = t37 + t39;
    let t41 = t8 * p.m;
    let t42 = t5 * t41;
    let t43 = p.l * p.l;
    let t44 = p.rho_a * t43;
    let t45 = 0.05238095238095238 * t44;
    let t46 = t42 - t45;
    let t47 = t5 * p.m;
    let t48 = q[U] * t47;
    let t49 = 0.35 * t44;
    let t50 = t49 - t48;
    let t51 = t8 * t8;
    let t52 = p.m * t51;
    let t53 = p.l * t43;
    let t54 = p.rho_a * t53;
    let t55 = 0.009523809523809525 * t54;
    let t56 = t52 + t55;
    let t57 = q[U] * t41;
    let t58 = 0.05 * t54;
    let t59 = t57 + t58;
    let t60 = -t59;
    let t61 = t11 * p.m;
    let t62 = p.l * q[Q2];
    let t63 = 0.09090909090909091 * t62;
    let t64 = q[Q1] - t63;
    let t65 = q[Q2] * t64;
    let t66 = 3.1818181818181817 * p.l;
    let t67 = t65 - t66;
    let t68 = p.l * t67;
    let t69 = q[Q1] * q[Q1];
    let t70 = 3.5454545454545454 * t69;
    let t71 = t68 - t70;
    let t72 = p.l * t71;
    let t73 = p.rho_a * t72;
    let t74 = q[U] * q[U];
    let t75 = t11 * t11;
    let t76 = t74 + t75;
    let t77 = p.m * t76;
    let t78 = 9.545454545454545 * t77;
    let t79 = t78 - t73;
    let t80 = 0.10476190476190476 * t79;
    let t81 = t0 * t0;
    let t82 = t0 * t81;
    let t83 = p.ei * t82;
    let t84 = 12.0 * t83;
    let t85 = p.ei * t81;
    let t86 = -6.0 * t85;
    let t87 = t0 * p.ei;
    let t88 = 4.0 * t87;
    let t89 = t5 * t27;
    let t90 = t16 * t20;
    let t91 = t90 - t28;
    let t92 = t89 + t91;
    let t93 = t92 * qd[U];
    let t94 = cos(q[THETA]);
    let t95 = t94 * p.g;
    let t96 = t5 * t95;
    let t97 = t17 * t28;
    let t98 = t96 + t97;
    let t99 = t93 - t98;
    let t100 = p.m * t99;
    let t101 = 0.14102564102564102 * t62;
    let t102 = q[Q1] - t101;
    let t103 = qd[THETA] * qd[THETA];
    let t104 = t102 * t103;
    let t105 = 1.3461538461538463 * t95;
    let t106 = t104 - t105;
    let t107 = p.l * t106;
    let t108 = p.rho_a * t107;
    let t109 = 0.37142857142857144 * t108;
    let t110 = t109 - t100;
    let t111 = t8 * t27;
    let t112 = t16 * t23;
    let t113 = t112 - t29;
    let t114 = t111 + t113;
    let t115 = qd[U] * t114;
    let t116 = t8 * t95;
    let t117 = t17 * t29;
    let t118 = t116 + t117;
    let t119 = t115 - t118;
    let t120 = p.m * t119;
    let t121 = 0.18181818181818182 * t62;
    let t122 = q[Q1] - t121;
    let t123 = t103 * t122;
    let t124 = 1.5909090909090908 * t95;
    let t125 = t123 - t124;
    let t126 = t43 * t125;
    let t127 = p.rho_a * t126;
    let t128 = 0.05238095238095238 * t127;
    let t129 = t120 + t128;
    let t130 = -t129;
    let t131 = t32 * t94;
    let t132 = sin(q[THETA]);
    let t133 = t131 - t132;
    let t134 = p.g * t133;
    let t135 = t16 * t27;
    let t136 = t17 * t33;
    let t137 = t136 - t35;
    let t138 = t135 + t137;
    let t139 = t134 + t138;
    let t140 = p.m * t139;
    let t141 = t140 + inputs[IN_F];
    let t142 = t17 + qd[U];
    let t143 = t32 * t142;
    let t144 = q[U] * t27;
    let t145 = t11 * t33;
    let t146 = t16 - t34;
    let t147 = t145 - t146;
    let t148 = t144 - t147;
    let t149 = t148 - t143;
    let t150 = qd[U] * t149;
    let t151 = p.g * t132;
    let t152 = t35 + t151;
    let t153 = t11 * t152;
    let t154 = q[U] * t95;
    let t155 = t17 * t34;
    let t156 = t154 + t155;
    let t157 = t153 + t156;
    let t158 = t150 - t157;
    let t159 = p.m * t158;
    let t160 = qd[Q2] * t122;
    let t161 = q[Q2] * qd[Q1];
    let t162 = t160 + t161;
    let t163 = qd[THETA] * t162;
    let t164 = q[Q2] * t132;
    let t165 = 6.0 * t94;
    let t166 = t164 + t165;
    let t167 = p.g * t166;
    let t168 = 0.7954545454545454 * t167;
    let t169 = t163 - t168;
    let t170 = p.l * t169;
    let t171 = qd[Q1] * qd[THETA];
    let t172 = 0.6730769230769231 * t151;
    let t173 = t171 - t172;
    let t174 = q[Q1] * t173;
    let t175 = 7.090909090909091 * t174;
    let t176 = t175 - t170;
    let t177 = p.l * t176;
    let t178 = p.rho_a * t177;
    let t179 = 9.545454545454545 * inputs[IN_TAU];
    let t180 = t178 - t179;
    let t181 = 0.10476190476190476 * t180;
    let t182 = t159 - t181;
    let t183 = qd[THETA] * t67;
    let t184 = p.l * qd[Q2];
    let t185 = 0.14285714285714285 * t184;
    let t186 = qd[Q1] - t185;
    let t187 = 6.681818181818182 * t186;
    let t188 = t183 - t187;
    let t189 = qd[THETA] * t188;
    let t190 = 0.09090909090909091 * t184;
    let t191 = qd[Q1] - t190;
    let t192 = qd[Q2] * t191;
    let t193 = t189 + t192;
    let t194 = p.l * t193;
    let t195 = qd[Q1] * qd[Q1];
    let t196 = t69 * t103;
    let t197 = t195 + t196;
    let t198 = 3.5454545454545454 * t197;
    let t199 = t194 - t198;
    let t200 = p.l * t199;
    let t201 = p.rho_a * t200;
    let t202 = 2.0 * t17;
    let t203 = qd[U] + t202;
    let t204 = qd[U] * t203;
    let t205 = t16 * t16;
    let t206 = t17 * t17;
    let t207 = t205 + t206;
    let t208 = t204 + t207;
    let t209 = p.m * t208;
    let t210 = 9.545454545454545 * t209;
    let t211 = t201 - t210;
    let t212 = -0.05238095238095238 * t211;
    let t213 = q[Q2] * t94;
    let t214 = 6.0 * t132;
    let t215 = t213 - t214;
    let t216 = p.l * t215;
    let t217 = q[Q1] * t94;
    let t218 = 6.0 * t217;
    let t219 = t218 - t216;
    let t220 = p.l * t219;
    let t221 = p.rho_a * t220;
    let t222 = q[U] * t132;
    let t223 = t11 * t94;
    let t224 = t222 - t223;
    let t225 = p.m * t224;
    let t226 = 12.0 * t225;
    let t227 = t221 + t226;
    let t228 = p.g * t227;
    let t229 = t0 * q[Q1];
    let t230 = t229 - q[Q2];
    let t231 = t0 * t230;
    let t232 = q[Q1] * t231;
    let t233 = q[Q2] * q[Q2];
    let t234 = 0.3333333333333333 * t233;
    let t235 = t232 + t234;
    let t236 = p.ei * t235;
    let t237 = t0 * t236;
    let t238 = 72.0 * t237;
    let t239 = t228 + t238;
    let t240 = 0.08333333333333333 * t239;
    let t241 = t2 * q[Q1];
    let t242 = q[U] * q[Q2];
    let t243 = 0.5 * t242;
    let t244 = t241 + t243;
    let t245 = t1 * t244;
    let t246 = t245 - t243;
    let t247 = t1 * t246;
    let t248 = 2.0 * t247;
    out.mass[Q1][Q1] = t40;
    out.mass[Q1][Q2] = t46;
    out.mass[Q2][Q1] = t46;
    out.mass[Q1][U] = 0.0;
    out.mass[U][Q1] = 0.0;
    out.mass[Q1][THETA] = t50;
    out.mass[THETA][Q1] = t50;
    out.mass[Q2][Q2] = t56;
    out.mass[Q2][U] = 0.0;
    out.mass[U][Q2] = 0.0;
    out.mass[Q2][THETA] = t60;
    out.mass[THETA][Q2] = t60;
    out.mass[U][U] = p.m;
    out.mass[U][THETA] = t61;
    out.mass[THETA][U] = t61;
    out.mass[THETA][THETA] = t80;
    out.stiffness[Q1][Q1] = t84;
    out.stiffness[Q1][Q2] = t86;
    out.stiffness[Q2][Q1] = t86;
    out.stiffness[Q1][U] = 0.0;
    out.stiffness[U][Q1] = 0.0;
    out.stiffness[Q1][THETA] = 0.0;
    out.stiffness[THETA][Q1] = 0.0;
    out.stiffness[Q2][Q2] = t88;
    out.stiffness[Q2][U] = 0.0;
    out.stiffness[U][Q2] = 0.0;
    out.stiffness[Q2][THETA] = 0.0;
    out.stiffness[THETA][Q2] = 0.0;
    out.stiffness[U][U] = 0.0;
    out.stiffness[U][THETA] = 0.0;
    out.stiffness[THETA][U] = 0.0;
    out.stiffness[THETA][THETA] = 0.0;
    out.rhs[Q1] = t110;
    out.rhs[Q2] = t130;
    out.rhs[U] = t141;
    out.rhs[THETA] = t182;
    out.kinetic = t212;
    out.potential = t240;
    out.dissipated_power = 0.0;
    out.outputs[OUT_TIP_DEFLECTION] = q[Q1];
    out.outputs[OUT_PARTICLE_DEFLECTION] = t248;
}
/// Evaluates M(q) and r(q, q', inputs) alone, what a time step needs besides the constant K (175 operations: 57 adds, 115 multiplies, 1 divides, 2 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn mass_and_rhs(
    p: &Params,
    q: &[f64; N],
    qd: &[f64; N],
    inputs: &[f64; NU],
    mass: &mut [[f64; N]; N],
    rhs: &mut [f64; N],
) {
    let t0 = 1.0 / p.l;
    let t1 = q[U] * t0;
    let t2 = 1.5 - t1;
    let t3 = t1 * t1;
    let t4 = t2 * t3;
    let t5 = -2.0 * t4;
    let t6 = 1.0 - t1;
    let t7 = q[U] * t6;
    let t8 = t1 * t7;
    let t9 = t5 * q[Q1];
    let t10 = t8 * q[Q2];
    let t11 = t9 + t10;
    let t12 = t5 * qd[Q1];
    let t13 = t8 * qd[Q2];
    let t14 = q[U] * qd[THETA];
    let t15 = t14 - t13;
    let t16 = t12 - t15;
    let t17 = t11 * qd[THETA];
    let t18 = t0 * t6;
    let t19 = t1 * t18;
    let t20 = -6.0 * t19;
    let t21 = 0.6666666666666666 - t1;
    let t22 = t1 * t21;
    let t23 = 3.0 * t22;
    let t24 = qd[Q1] * t20;
    let t25 = qd[Q2] * t23;
    let t26 = t25 - qd[THETA];
    let t27 = t24 + t26;
    let t28 = t5 * qd[THETA];
    let t29 = t8 * qd[THETA];
    let t30 = q[Q1] * t20;
    let t31 = q[Q2] * t23;
    let t32 = t30 + t31;
    let t33 = qd[THETA] * t32;
    let t34 = t12 + t13;
    let t35 = qd[THETA] * t34;
    let t36 = t5 * t5;
    let t37 = p.m * t36;
    let t38 = p.l * p.rho_a;
    let t39 = 0.37142857142857144 * t38;
    let t40 = t37 + t39;
    let t41 = t8 * p.m;
    let t42 = t5 * t41;
    let t43 = p.l * p.l;
    let t44 = p.rho_a * t43;
    let t45 = 0.05238095238095238 * t44;
    let t46 = t42 - t45;
    let t47 = t5 * p.m;
    let t48 = q[U] * t47;
    let t49 = 0.35 * t44;
    let t50 = t49 - t48;
    let t51 = t8 * t8;
    let t52 = p.m * t51;
    let t53 = p.l * t43;
    let t54 = p.rho_a * t53;
    let t55 = 0.009523809523809525 * t54;
    let t56 = t52 + t55;
    let t57 = q[U] * t41;
    let t58 = 0.05 * t54;
    let t59 = t57 + t58;
    let t60 = -t59;
    let t61 = t11 * p.m;
    let t62 = p.l * q[Q2];
    let t63 = 0.09090909090909091 * t62;
    let t64 = q[Q1] - t63;
    let t65 = q[Q2] * t64;
    let t66 = 3.1818181818181817 * p.l;
    let t67 = t65 - t66;
    let t68 = p.l * t67;
    let t69 = q[Q1] * q[Q1];
    let t70 = 3.5454545454545454 * t69;
    let t71 = t68 - t70;
    let t72 = p.l * t71;
    let t73 = p.rho_a * t72;
    let t74 = q[U] * q[U];
    let t75 = t11 * t11;
    let t76 = t74 + t75;
    let t77 = p.m * t76;
    let t78 = 9.545454545454545 * t77;
    let t79 = t78 - t73;
    let t80 = 0.10476190476190476 * t79;
    let t81 = t5 * t27;
    let t82 = t16 * t20;
    let t83 = t82 - t28;
    let t84 = t81 + t83;
    let t85 = t84 * qd[U];
    let t86 = cos(q[THETA]);
    let t87 = t86 * p.g;
    let t88 = t5 * t87;
    let t89 = t17 * t28;
    let t90 = t88 + t89;
    let t91 = t85 - t90;
    let t92 = p.m * t91;
    let t93 = 0.14102564102564102 * t62;
    let t94 = q[Q1] - t93;
    let t95 = qd[THETA] * qd[THETA];
    let t96 = t94 * t95;
    let t97 = 1.3461538461538463 * t87;
    let t98 = t96 - t97;
    let t99 = p.l * t98;
    let t100 = p.rho_a * t99;
    let t101 = 0.37142857142857144 * t100;
    let t102 = t101 - t92;
    let t103 = t8 * t27;
    let t104 = t16 * t23;
    let t105 = t104 - t29;
    let t106 = t103 + t105;
    let t107 = qd[U] * t106;
    let t108 = t8 * t87;
    let t109 = t17 * t29;
    let t110 = t108 + t109;
    let t111 = t107 - t110;
    let t112 = p.m * t111;
    let t113 = 0.18181818181818182 * t62;
    let t114 = q[Q1] - t113;
    let t115 = t95 * t114;
    let t116 = 1.5909090909090908 * t87;
    let t117 = t115 - t116;
    let t118 = t43 * t117;
    let t119 = p.rho_a * t118;
    let t120 = 0.05238095238095238 * t119;
    let t121 = t112 + t120;
    let t122 = -t121;
    let t123 = t32 * t86;
    let t124 = sin(q[THETA]);
    let t125 = t123 - t124;
    let t126 = p.g * t125;
    let t127 = t16 * t27;
    let t128 = t17 * t33;
    let t129 = t128 - t35;
    let t130 = t127 + t129;
    let t131 = t126 + t130;
    let t132 = p.m * t131;
    let t133 = t132 + inputs[IN_F];
    let t134 = t17 + qd[U];
    let t135 = t32 * t134;
    let t136 = q[U] * t27;
    let t137 = t11 * t33;
    let t138 = t16 - t34;
    let t139 = t137 - t138;
    let t140 = t136 - t139;
    let t141 = t140 - t135;
    let t142 = qd[U] * t141;
    let t143 = p.g * t124;
    let t144 = t35 + t143;
    let t145 = t11 * t144;
    let t146 = q[U] * t87;
    let t147 = t17 * t34;
    let t148 = t146 + t147;
    let t149 = t145 + t148;
    let t150 = t142 - t149;
    let t151 = p.m * t150;
    let t152 = qd[Q2] * t114;
    let t153 = q[Q2] * qd[Q1];
    let t154 = t152 + t153;
    let t155 = qd[THETA] * t154;
    let t156 = q[Q2] * t124;
    let t157 = 6.0 * t86;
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
    let t171 = 9.545454545454545 * inputs[IN_TAU];
    let t172 = t170 - t171;
    let t173 = 0.10476190476190476 * t172;
    let t174 = t151 - t173;
    mass[Q1][Q1] = t40;
    mass[Q1][Q2] = t46;
    mass[Q2][Q1] = t46;
    mass[Q1][U] = 0.0;
    mass[U][Q1] = 0.0;
    mass[Q1][THETA] = t50;
    mass[THETA][Q1] = t50;
    mass[Q2][Q2] = t56;
    mass[Q2][U] = 0.0;
    mass[U][Q2] = 0.0;
    mass[Q2][THETA] = t60;
    mass[THETA][Q2] = t60;
    mass[U][U] = p.m;
    mass[U][THETA] = t61;
    mass[THETA][U] = t61;
    mass[THETA][THETA] = t80;
    rhs[Q1] = t102;
    rhs[Q2] = t122;
    rhs[U] = t133;
    rhs[THETA] = t174;
}
/// Evaluates the mass matrix M(q) alone (56 operations: 14 adds, 41 multiplies, 1 divides, 0 calls).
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
    let t33 = 0.05 * t29;
    let t34 = t32 + t33;
    let t35 = -t34;
    let t36 = t10 * p.m;
    let t37 = p.l * q[Q2];
    let t38 = 0.09090909090909091 * t37;
    let t39 = q[Q1] - t38;
    let t40 = q[Q2] * t39;
    let t41 = 3.1818181818181817 * p.l;
    let t42 = t40 - t41;
    let t43 = p.l * t42;
    let t44 = q[Q1] * q[Q1];
    let t45 = 3.5454545454545454 * t44;
    let t46 = t43 - t45;
    let t47 = p.l * t46;
    let t48 = p.rho_a * t47;
    let t49 = q[U] * q[U];
    let t50 = t10 * t10;
    let t51 = t49 + t50;
    let t52 = p.m * t51;
    let t53 = 9.545454545454545 * t52;
    let t54 = t53 - t48;
    let t55 = 0.10476190476190476 * t54;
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
    out[Q2][THETA] = t35;
    out[THETA][Q2] = t35;
    out[U][U] = p.m;
    out[U][THETA] = t36;
    out[THETA][U] = t36;
    out[THETA][THETA] = t55;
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
/// Evaluates the exact derivatives `dr/dq`, `dr/dq'`, `dr/du` and `(dM/dq) qdd` at one state and acceleration `qdd`, what Newton's method and linearization need (481 operations: 98 adds, 380 multiplies, 1 divides, 2 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn jacobians(
    p: &Params,
    q: &[f64; N],
    qd: &[f64; N],
    _inputs: &[f64; NU],
    qdd: &[f64; N],
    out: &mut Jacobians,
) {
    let t0 = 1.0 / p.l;
    let t1 = q[U] * t0;
    let t2 = 1.5 - t1;
    let t3 = t2 * t2;
    let t4 = t1 * t1;
    let t5 = t4 * t4;
    let t6 = t3 * t5;
    let t7 = t6 * p.m;
    let t8 = p.l * p.rho_a;
    let t9 = 0.09285714285714286 * t8;
    let t10 = t7 + t9;
    let t11 = qd[THETA] * qd[THETA];
    let t12 = t10 * t11;
    let t13 = 4.0 * t12;
    let t14 = 1.0 - t1;
    let t15 = t2 * t14;
    let t16 = t1 * t4;
    let t17 = t15 * t16;
    let t18 = p.m * t17;
    let t19 = q[U] * t18;
    let t20 = p.l * p.l;
    let t21 = p.rho_a * t20;
    let t22 = 0.02619047619047619 * t21;
    let t23 = t19 + t22;
    let t24 = t11 * t23;
    let t25 = -2.0 * t24;
    let t26 = t0 * t15;
    let t27 = t26 * q[Q1];
    let t28 = 0.75 - t1;
    let t29 = 1.3333333333333333 - t1;
    let t30 = t28 * t29;
    let t31 = t30 * q[Q2];
    let t32 = 0.5 * t31;
    let t33 = t32 - t27;
    let t34 = t4 * t33;
    let t35 = qd[THETA] * t34;
    let t36 = 0.8 - t1;
    let t37 = t36 * qd[U];
    let t38 = t0 * t37;
    let t39 = 1.25 * t38;
    let t40 = t35 + t39;
    let t41 = qd[THETA] * t40;
    let t42 = 2.0 - t1;
    let t43 = t1 * t42;
    let t44 = 0.9 - t43;
    let t45 = t0 * t44;
    let t46 = t45 * qd[Q1];
    let t47 = 1.6666666666666667 - t1;
    let t48 = t1 * t47;
    let t49 = 0.6 - t48;
    let t50 = t49 * qd[Q2];
    let t51 = 0.5 * t50;
    let t52 = t51 - t46;
    let t53 = t1 * t52;
    let t54 = qd[U] * t53;
    let t55 = cos(q[THETA]);
    let t56 = t14 * t55;
    let t57 = t56 * p.g;
    let t58 = 0.05 * t57;
    let t59 = t58 - t54;
    let t60 = t0 * t59;
    let t61 = 5.0 * t60;
    let t62 = t41 + t61;
    let t63 = t1 * t62;
    let t64 = p.m * t63;
    let t65 = -24.0 * t64;
    let t66 = t2 * t4;
    let t67 = p.m * t66;
    let t68 = 0.25 * t8;
    let t69 = t67 + t68;
    let t70 = sin(q[THETA]);
    let t71 = t69 * t70;
    let t72 = p.g * t71;
    let t73 = 2.0 * t72;
    let t74 = t14 * t14;
    let t75 = t4 * t74;
    let t76 = p.m * t75;
    let t77 = q[U] * q[U];
    let t78 = t76 * t77;
    let t79 = p.l * t20;
    let t80 = p.rho_a * t79;
    let t81 = 0.009523809523809525 * t80;
    let t82 = t78 + t81;
    let t83 = t11 * t82;
    let t84 = 0.6666666666666666 - t1;
    let t85 = t14 * t84;
    let t86 = q[Q2] * t85;
    let t87 = q[U] * t86;
    let t88 = q[Q1] * t30;
    let t89 = t1 * t88;
    let t90 = 2.0 * t89;
    let t91 = t90 - t87;
    let t92 = t1 * t91;
    let t93 = qd[THETA] * t92;
    let t94 = 0.5333333333333333 - t1;
    let t95 = qd[U] * t94;
    let t96 = 2.5 * t95;
    let t97 = t96 - t93;
    let t98 = qd[THETA] * t97;
    let t99 = t0 * t49;
    let t100 = qd[Q1] * t99;
    let t101 = t1 * t29;
    let t102 = 0.4 - t101;
    let t103 = qd[Q2] * t102;
    let t104 = 0.5 * t103;
    let t105 = t104 - t100;
    let t106 = t1 * t105;
    let t107 = qd[U] * t106;
    let t108 = t55 * t84;
    let t109 = p.g * t108;
    let t110 = 0.05 * t109;
    let t111 = t110 - t107;
    let t112 = 10.0 * t111;
    let t113 = t98 + t112;
    let t114 = t1 * t113;
    let t115 = p.m * t114;
    let t116 = 6.0 * t115;
    let t117 = t1 * t14;
    let t118 = p.m * t117;
    let t119 = q[U] * t118;
    let t120 = 0.08333333333333333 * t21;
    let t121 = t119 + t120;
    let t122 = t70 * t121;
    let t123 = p.g * t122;
    let t124 = -t123;
    let t125 = t11 * t34;
    let t126 = t0 * t57;
    let t127 = 0.25 * t126;
    let t128 = t125 + t127;
    let t129 = t1 * t128;
    let t130 = p.m * t129;
    let t131 = -24.0 * t130;
    let t132 = t11 * t92;
    let t133 = 0.5 * t109;
    let t134 = t133 - t132;
    let t135 = t1 * t134;
    let t136 = p.m * t135;
    let t137 = 6.0 * t136;
    let t138 = q[Q1] * t45;
    let t139 = q[Q2] * t49;
    let t140 = t139 - t138;
    let t141 = t0 * t140;
    let t142 = t4 * t141;
    let t143 = q[Q1] * t142;
    let t144 = t4 * t102;
    let t145 = q[Q2] * q[Q2];
    let t146 = t144 * t145;
    let t147 = t146 + 0.06666666666666667;
    let t148 = 0.25 * t147;
    let t149 = t148 - t143;
    let t150 = qd[THETA] * t149;
    let t151 = t0 * t36;
    let t152 = qd[Q1] * t151;
    let t153 = qd[Q2] * t94;
    let t154 = 0.5 * t153;
    let t155 = t154 - t152;
    let t156 = t1 * t155;
    let t157 = 0.5 * t156;
    let t158 = t150 - t157;
    let t159 = qd[THETA] * t158;
    let t160 = t50 - t46;
    let t161 = t0 * t160;
    let t162 = t4 * t161;
    let t163 = qd[Q1] * t162;
    let t164 = qd[Q2] * qd[Q2];
    let t165 = t144 * t164;
    let t166 = 0.5 - t1;
    let t167 = t0 * t166;
    let t168 = q[Q1] * t167;
    let t169 = 0.3333333333333333 - t1;
    let t170 = q[Q2] * t169;
    let t171 = 0.5 * t170;
    let t172 = t171 - t168;
    let t173 = t55 * t172;
    let t174 = p.g * t173;
    let t175 = t0 * t174;
    let t176 = 0.8 * t175;
    let t177 = t165 + t176;
    let t178 = 0.25 * t177;
    let t179 = t163 - t178;
    let t180 = t159 - t179;
    let t181 = p.m * t180;
    let t182 = 60.0 * t181;
    let t183 = t14 * t70;
    let t184 = t0 * t183;
    let t185 = t1 * t184;
    let t186 = q[Q1] * t185;
    let t187 = t70 * t84;
    let t188 = t1 * t187;
    let t189 = q[Q2] * t188;
    let t190 = 0.3333333333333333 * t55;
    let t191 = t189 + t190;
    let t192 = 0.5 * t191;
    let t193 = t186 - t192;
    let t194 = p.g * t193;
    let t195 = p.m * t194;
    let t196 = 6.0 * t195;
    let t197 = t16 * t33;
    let t198 = p.m * t197;
    let t199 = qd[U] * t198;
    let t200 = t10 * qd[Q1];
    let t201 = t23 * qd[Q2];
    let t202 = 0.5 * t201;
    let t203 = t202 - t200;
    let t204 = 0.16666666666666666 * t203;
    let t205 = t199 + t204;
    let t206 = qd[THETA] * t205;
    let t207 = t0 * t14;
    let t208 = t1 * t207;
    let t209 = p.m * t208;
    let t210 = qd[U] * qd[U];
    let t211 = t209 * t210;
    let t212 = 0.3333333333333333 * t72;
    let t213 = t211 + t212;
    let t214 = 0.125 * t213;
    let t215 = t206 + t214;
    let t216 = 48.0 * t215;
    let t217 = t4 * t91;
    let t218 = p.m * t217;
    let t219 = qd[U] * t218;
    let t220 = t23 * qd[Q1];
    let t221 = qd[Q2] * t82;
    let t222 = 0.5 * t221;
    let t223 = t222 - t220;
    let t224 = 0.3333333333333333 * t223;
    let t225 = t224 - t219;
    let t226 = qd[THETA] * t225;
    let t227 = t1 * t84;
    let t228 = p.m * t227;
    let t229 = t210 * t228;
    let t230 = 0.3333333333333333 * t123;
    let t231 = t229 + t230;
    let t232 = 0.25 * t231;
    let t233 = t226 + t232;
    let t234 = -12.0 * t233;
    let t235 = qd[U] * t149;
    let t236 = t1 * t33;
    let t237 = qd[Q1] * t236;
    let t238 = qd[Q2] * t91;
    let t239 = 0.25 * t238;
    let t240 = t237 + t239;
    let t241 = t4 * t240;
    let t242 = 0.4 * t241;
    let t243 = t235 - t242;
    let t244 = qd[THETA] * t243;
    let t245 = t0 * t172;
    let t246 = qd[U] * t245;
    let t247 = t0 * t84;
    let t248 = qd[Q1] * t247;
    let t249 = 0.4444444444444444 - t1;
    let t250 = qd[Q2] * t249;
    let t251 = 0.5 * t250;
    let t252 = t251 - t248;
    let t253 = t1 * t252;
    let t254 = 1.5 * t253;
    let t255 = t246 - t254;
    let t256 = qd[U] * t255;
    let t257 = 0.5 * t194;
    let t258 = t257 - t256;
    let t259 = 0.1 * t258;
    let t260 = t244 - t259;
    let t261 = p.m * t260;
    let t262 = -120.0 * t261;
    let t263 = t1 * t56;
    let t264 = q[Q2] * t263;
    let t265 = t264 - t70;
    let t266 = p.m * t265;
    let t267 = q[U] * t266;
    let t268 = t55 * t69;
    let t269 = q[Q1] * t268;
    let t270 = q[Q2] * t55;
    let t271 = 6.0 * t70;
    let t272 = t270 - t271;
    let t273 = t20 * t272;
    let t274 = p.rho_a * t273;
    let t275 = 0.041666666666666664 * t274;
    let t276 = t269 - t275;
    let t277 = 2.0 * t276;
    let t278 = t267 - t277;
    let t279 = p.g * t278;
    let t280 = -t279;
    let t281 = t15 * qd[U];
    let t282 = t0 * t281;
    let t283 = t16 * t282;
    let t284 = p.m * t283;
    let t285 = -24.0 * t284;
    let t286 = t30 * qd[U];
    let t287 = t16 * t286;
    let t288 = p.m * t287;
    let t289 = 12.0 * t288;
    let t290 = t1 * t26;
    let t291 = qd[Q1] * t290;
    let t292 = t1 * t30;
    let t293 = qd[Q2] * t292;
    let t294 = 1.2 - t1;
    let t295 = qd[THETA] * t294;
    let t296 = 0.8333333333333334 * t295;
    let t297 = t296 - t293;
    let t298 = 0.5 * t297;
    let t299 = t291 + t298;
    let t300 = t4 * t299;
    let t301 = p.m * t300;
    let t302 = -24.0 * t301;
    let t303 = t10 * q[Q1];
    let t304 = t23 * q[Q2];
    let t305 = 0.5 * t304;
    let t306 = t305 - t303;
    let t307 = qd[THETA] * t306;
    let t308 = qd[U] * t294;
    let t309 = t4 * t308;
    let t310 = p.m * t309;
    let t311 = 1.25 * t310;
    let t312 = t307 + t311;
    let t313 = -8.0 * t312;
    let t314 = qd[U] * t85;
    let t315 = q[U] * t314;
    let t316 = t4 * t315;
    let t317 = p.m * t316;
    let t318 = -6.0 * t317;
    let t319 = t4 * t30;
    let t320 = qd[Q1] * t319;
    let t321 = t1 * t85;
    let t322 = qd[Q2] * t321;
    let t323 = qd[THETA] * t36;
    let t324 = 0.8333333333333334 * t323;
    let t325 = t324 - t322;
    let t326 = q[U] * t325;
    let t327 = 0.5 * t326;
    let t328 = t320 + t327;
    let t329 = t1 * t328;
    let t330 = p.m * t329;
    let t331 = 12.0 * t330;
    let t332 = q[Q2] * t74;
    let t333 = q[U] * t332;
    let t334 = t15 * q[Q1];
    let t335 = t1 * t334;
    let t336 = 2.0 * t335;
    let t337 = t336 - t333;
    let t338 = t4 * t337;
    let t339 = p.m * t338;
    let t340 = q[U] * t339;
    let t341 = p.l * q[Q2];
    let t342 = 0.18181818181818182 * t341;
    let t343 = t342 - q[Q1];
    let t344 = t20 * t343;
    let t345 = p.rho_a * t344;
    let t346 = 0.05238095238095238 * t345;
    let t347 = t346 - t340;
    let t348 = qd[THETA] * t347;
    let t349 = q[U] * t37;
    let t350 = t1 * t349;
    let t351 = p.m * t350;
    let t352 = 2.5 * t351;
    let t353 = t348 + t352;
    let t354 = 2.0 * t353;
    let t355 = 24.0 * t301;
    let t356 = -12.0 * t330;
    let t357 = t31 - t27;
    let t358 = t16 * t357;
    let t359 = q[Q1] * t358;
    let t360 = t4 * t85;
    let t361 = t145 * t360;
    let t362 = 0.3333333333333333 + t361;
    let t363 = q[U] * t362;
    let t364 = 0.25 * t363;
    let t365 = t364 - t359;
    let t366 = qd[THETA] * t365;
    let t367 = t1 * t294;
    let t368 = qd[Q1] * t367;
    let t369 = t36 * qd[Q2];
    let t370 = q[U] * t369;
    let t371 = 0.5 * t370;
    let t372 = t368 - t371;
    let t373 = t1 * t372;
    let t374 = 0.4166666666666667 * t373;
    let t375 = t366 + t374;
    let t376 = p.m * t375;
    let t377 = 24.0 * t376;
    let t378 = t14 * qd[U];
    let t379 = t4 * t378;
    let t380 = p.m * t379;
    let t381 = 0.75 * t380;
    let t382 = t307 - t381;
    let t383 = 8.0 * t382;
    let t384 = qd[U] * t84;
    let t385 = q[U] * t384;
    let t386 = t1 * t385;
    let t387 = p.m * t386;
    let t388 = 1.5 * t387;
    let t389 = t348 - t388;
    let t390 = -2.0 * t389;
    let t391 = q[Q1] * t207;
    let t392 = q[Q2] * t84;
    let t393 = 0.5 * t392;
    let t394 = t393 - t391;
    let t395 = qd[U] * t394;
    let t396 = qd[Q1] * t117;
    let t397 = qd[Q2] * t84;
    let t398 = q[U] * t397;
    let t399 = 0.5 * t398;
    let t400 = t396 - t399;
    let t401 = 0.5 * t400;
    let t402 = t395 + t401;
    let t403 = t1 * t402;
    let t404 = 0.5 * t403;
    let t405 = t366 + t404;
    let t406 = p.m * t405;
    let t407 = -24.0 * t406;
    let t408 = p.m * t365;
    let t409 = qd[U] * t408;
    let t410 = qd[Q1] * t306;
    let t411 = qd[Q2] * t347;
    let t412 = 0.25 * t411;
    let t413 = t412 - t410;
    let t414 = 0.3333333333333333 * t413;
    let t415 = t409 + t414;
    let t416 = -24.0 * t415;
    let t417 = t290 * qdd[Q1];
    let t418 = t292 * qdd[Q2];
    let t419 = 1.125 - t1;
    let t420 = t419 * qdd[THETA];
    let t421 = 0.6666666666666666 * t420;
    let t422 = t418 - t421;
    let t423 = 0.5 * t422;
    let t424 = t417 - t423;
    let t425 = t4 * t424;
    let t426 = p.m * t425;
    let t427 = 24.0 * t426;
    let t428 = t319 * qdd[Q1];
    let t429 = t321 * qdd[Q2];
    let t430 = t28 * qdd[THETA];
    let t431 = 0.6666666666666666 * t430;
    let t432 = t429 - t431;
    let t433 = q[U] * t432;
    let t434 = 0.5 * t433;
    let t435 = t434 - t428;
    let t436 = t1 * t435;
    let t437 = p.m * t436;
    let t438 = 12.0 * t437;
    let t439 = t2 * qdd[THETA];
    let t440 = t4 * t439;
    let t441 = p.m * t440;
    let t442 = -2.0 * t441;
    let t443 = t14 * qdd[THETA];
    let t444 = q[U] * t443;
    let t445 = t1 * t444;
    let t446 = p.m * t445;
    let t447 = t394 * qdd[THETA];
    let t448 = t1 * t447;
    let t449 = p.m * t448;
    let t450 = 6.0 * t449;
    let t451 = t306 * qdd[THETA];
    let t452 = t2 * qdd[U];
    let t453 = t4 * t452;
    let t454 = p.m * t453;
    let t455 = 0.25 * t454;
    let t456 = t451 + t455;
    let t457 = -8.0 * t456;
    let t458 = t347 * qdd[THETA];
    let t459 = t14 * qdd[U];
    let t460 = q[U] * t459;
    let t461 = t1 * t460;
    let t462 = p.m * t461;
    let t463 = 0.5 * t462;
    let t464 = t458 + t463;
    let t465 = 2.0 * t464;
    let t466 = t365 * qdd[THETA];
    let t467 = t394 * qdd[U];
    let t468 = t1 * t419;
    let t469 = qdd[Q1] * t468;
    let t470 = t28 * qdd[Q2];
    let t471 = q[U] * t470;
    let t472 = 0.5 * t471;
    let t473 = t469 - t472;
    let t474 = 1.3333333333333333 * t473;
    let t475 = t467 + t474;
    let t476 = t1 * t475;
    let t477 = 0.25 * t476;
    let t478 = t466 + t477;
    let t479 = p.m * t478;
    let t480 = 24.0 * t479;
    out.rhs_position[Q1][Q1] = t13;
    out.rhs_position[Q1][Q2] = t25;
    out.rhs_position[Q1][U] = t65;
    out.rhs_position[Q1][THETA] = t73;
    out.rhs_position[Q2][Q1] = t25;
    out.rhs_position[Q2][Q2] = t83;
    out.rhs_position[Q2][U] = t116;
    out.rhs_position[Q2][THETA] = t124;
    out.rhs_position[U][Q1] = t131;
    out.rhs_position[U][Q2] = t137;
    out.rhs_position[U][U] = t182;
    out.rhs_position[U][THETA] = t196;
    out.rhs_position[THETA][Q1] = t216;
    out.rhs_position[THETA][Q2] = t234;
    out.rhs_position[THETA][U] = t262;
    out.rhs_position[THETA][THETA] = t280;
    out.rhs_velocity[Q1][Q1] = t285;
    out.rhs_velocity[Q1][Q2] = t289;
    out.rhs_velocity[Q1][U] = t302;
    out.rhs_velocity[Q1][THETA] = t313;
    out.rhs_velocity[Q2][Q1] = t289;
    out.rhs_velocity[Q2][Q2] = t318;
    out.rhs_velocity[Q2][U] = t331;
    out.rhs_velocity[Q2][THETA] = t354;
    out.rhs_velocity[U][Q1] = t355;
    out.rhs_velocity[U][Q2] = t356;
    out.rhs_velocity[U][U] = 0.0;
    out.rhs_velocity[U][THETA] = t377;
    out.rhs_velocity[THETA][Q1] = t383;
    out.rhs_velocity[THETA][Q2] = t390;
    out.rhs_velocity[THETA][U] = t407;
    out.rhs_velocity[THETA][THETA] = t416;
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
    out.mass_position[Q1][U] = t427;
    out.mass_position[Q1][THETA] = 0.0;
    out.mass_position[Q2][Q1] = 0.0;
    out.mass_position[Q2][Q2] = 0.0;
    out.mass_position[Q2][U] = t438;
    out.mass_position[Q2][THETA] = 0.0;
    out.mass_position[U][Q1] = t442;
    out.mass_position[U][Q2] = t446;
    out.mass_position[U][U] = t450;
    out.mass_position[U][THETA] = 0.0;
    out.mass_position[THETA][Q1] = t457;
    out.mass_position[THETA][Q2] = t465;
    out.mass_position[THETA][U] = t480;
    out.mass_position[THETA][THETA] = 0.0;
}
/// Evaluates the positions of the `shape` items in the plane (`x` then `y` of each point, shape after shape), what pictures of the arm draw.
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn shapes(p: &Params, q: &[f64; N], out: &mut [f64; NS]) {
    let t0 = sin(q[THETA]);
    let t1 = t0 * p.l;
    let t2 = t1 * q[Q2];
    let t3 = t0 * q[Q1];
    let t4 = cos(q[THETA]);
    let t5 = p.l * t4;
    let t6 = 5.565217391304348 * t5;
    let t7 = t6 - t3;
    let t8 = 3.066666666666667 * t7;
    let t9 = t2 + t8;
    let t10 = 0.003662109375 * t9;
    let t11 = q[Q2] * t5;
    let t12 = q[Q1] * t4;
    let t13 = 5.565217391304348 * t1;
    let t14 = t12 + t13;
    let t15 = 3.066666666666667 * t14;
    let t16 = t11 - t15;
    let t17 = -0.003662109375 * t16;
    let t18 = 2.909090909090909 * t5;
    let t19 = t18 - t3;
    let t20 = 3.142857142857143 * t19;
    let t21 = t2 + t20;
    let t22 = 0.013671875 * t21;
    let t23 = 2.909090909090909 * t1;
    let t24 = t12 + t23;
    let t25 = 3.142857142857143 * t24;
    let t26 = t11 - t25;
    let t27 = -0.013671875 * t26;
    let t28 = 2.0317460317460316 * t5;
    let t29 = t28 - t3;
    let t30 = 3.230769230769231 * t29;
    let t31 = t2 + t30;
    let t32 = 0.028564453125 * t31;
    let t33 = 2.0317460317460316 * t1;
    let t34 = t12 + t33;
    let t35 = 3.230769230769231 * t34;
    let t36 = t11 - t35;
    let t37 = -0.028564453125 * t36;
    let t38 = 1.6 * t5;
    let t39 = t38 - t3;
    let t40 = 3.3333333333333335 * t39;
    let t41 = t2 + t40;
    let t42 = 0.046875 * t41;
    let t43 = 1.6 * t1;
    let t44 = t12 + t43;
    let t45 = 3.3333333333333335 * t44;
    let t46 = t11 - t45;
    let t47 = -0.046875 * t46;
    let t48 = 1.3473684210526315 * t5;
    let t49 = t48 - t3;
    let t50 = 3.4545454545454546 * t49;
    let t51 = t2 + t50;
    let t52 = 0.067138671875 * t51;
    let t53 = 1.3473684210526315 * t1;
    let t54 = t12 + t53;
    let t55 = 3.4545454545454546 * t54;
    let t56 = t11 - t55;
    let t57 = -0.067138671875 * t56;
    let t58 = 1.1851851851851851 * t5;
    let t59 = t58 - t3;
    let t60 = 3.6 * t59;
    let t61 = t2 + t60;
    let t62 = 0.087890625 * t61;
    let t63 = 1.1851851851851851 * t1;
    let t64 = t12 + t63;
    let t65 = 3.6 * t64;
    let t66 = t11 - t65;
    let t67 = -0.087890625 * t66;
    let t68 = 1.0756302521008403 * t5;
    let t69 = t68 - t3;
    let t70 = 3.7777777777777777 * t69;
    let t71 = t2 + t70;
    let t72 = 0.107666015625 * t71;
    let t73 = 1.0756302521008403 * t1;
    let t74 = t12 + t73;
    let t75 = 3.7777777777777777 * t74;
    let t76 = t11 - t75;
    let t77 = -0.107666015625 * t76;
    let t78 = t5 - t3;
    let t79 = 4.0 * t78;
    let t80 = t2 + t79;
    let t81 = 0.125 * t80;
    let t82 = t1 + t12;
    let t83 = 4.0 * t82;
    let t84 = t11 - t83;
    let t85 = -0.125 * t84;
    let t86 = 0.9481481481481482 * t5;
    let t87 = t86 - t3;
    let t88 = 4.285714285714286 * t87;
    let t89 = t2 + t88;
    let t90 = 0.138427734375 * t89;
    let t91 = 0.9481481481481482 * t1;
    let t92 = t12 + t91;
    let t93 = 4.285714285714286 * t92;
    let t94 = t11 - t93;
    let t95 = -0.138427734375 * t94;
    let t96 = 0.9142857142857143 * t5;
    let t97 = t96 - t3;
    let t98 = 4.666666666666667 * t97;
    let t99 = t2 + t98;
    let t100 = 0.146484375 * t99;
    let t101 = 0.9142857142857143 * t1;
    let t102 = t12 + t101;
    let t103 = 4.666666666666667 * t102;
    let t104 = t11 - t103;
    let t105 = -0.146484375 * t104;
    let t106 = 0.8951048951048951 * t5;
    let t107 = t106 - t3;
    let t108 = 5.2 * t107;
    let t109 = t2 + t108;
    let t110 = 0.147705078125 * t109;
    let t111 = 0.8951048951048951 * t1;
    let t112 = t12 + t111;
    let t113 = 5.2 * t112;
    let t114 = t11 - t113;
    let t115 = -0.147705078125 * t114;
    let t116 = 0.8888888888888888 * t5;
    let t117 = t116 - t3;
    let t118 = 6.0 * t117;
    let t119 = t2 + t118;
    let t120 = 0.140625 * t119;
    let t121 = 0.8888888888888888 * t1;
    let t122 = t12 + t121;
    let t123 = 6.0 * t122;
    let t124 = t11 - t123;
    let t125 = -0.140625 * t124;
    let t126 = 7.333333333333333 * t107;
    let t127 = t2 + t126;
    let t128 = 0.123779296875 * t127;
    let t129 = 7.333333333333333 * t112;
    let t130 = t11 - t129;
    let t131 = -0.123779296875 * t130;
    let t132 = 10.0 * t97;
    let t133 = t2 + t132;
    let t134 = 0.095703125 * t133;
    let t135 = 10.0 * t102;
    let t136 = t11 - t135;
    let t137 = -0.095703125 * t136;
    let t138 = 18.0 * t87;
    let t139 = t2 + t138;
    let t140 = 0.054931640625 * t139;
    let t141 = 18.0 * t92;
    let t142 = t11 - t141;
    let t143 = -0.054931640625 * t142;
    let t144 = q[U] / p.l;
    let t145 = 1.0 - t144;
    let t146 = t144 * t145;
    let t147 = t0 * t146;
    let t148 = q[Q2] * t147;
    let t149 = t4 + t148;
    let t150 = q[U] * t149;
    let t151 = 1.5 - t144;
    let t152 = t144 * t144;
    let t153 = t151 * t152;
    let t154 = q[Q1] * t153;
    let t155 = t0 * t154;
    let t156 = 2.0 * t155;
    let t157 = t150 - t156;
    let t158 = t4 * t146;
    let t159 = q[Q2] * t158;
    let t160 = t159 - t0;
    let t161 = q[U] * t160;
    let t162 = t4 * t154;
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
/// The accelerations `qdd = M^-1 (r - K q)` at one state: M, r and a straight-line `L D L^T` solve for this model's size, skipping the 2 identically zero entries of M's upper triangle (227 operations: 74 adds, 146 multiplies, 5 divides, 2 calls, 4 entries of L). Returns the first pivot that is not positive, leaving `qdd` untouched, when M is not positive definite.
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
    let t0 = 1.0 / p.l;
    let t1 = q[U] * t0;
    let t2 = 1.5 - t1;
    let t3 = t1 * t1;
    let t4 = t2 * t3;
    let t5 = -2.0 * t4;
    let t6 = 1.0 - t1;
    let t7 = q[U] * t6;
    let t8 = t1 * t7;
    let t9 = t5 * q[Q1];
    let t10 = t8 * q[Q2];
    let t11 = t9 + t10;
    let t12 = t5 * qd[Q1];
    let t13 = t8 * qd[Q2];
    let t14 = q[U] * qd[THETA];
    let t15 = t14 - t13;
    let t16 = t12 - t15;
    let t17 = t11 * qd[THETA];
    let t18 = t0 * t6;
    let t19 = t1 * t18;
    let t20 = -6.0 * t19;
    let t21 = 0.6666666666666666 - t1;
    let t22 = t1 * t21;
    let t23 = 3.0 * t22;
    let t24 = qd[Q1] * t20;
    let t25 = qd[Q2] * t23;
    let t26 = t25 - qd[THETA];
    let t27 = t24 + t26;
    let t28 = t5 * qd[THETA];
    let t29 = t8 * qd[THETA];
    let t30 = q[Q1] * t20;
    let t31 = q[Q2] * t23;
    let t32 = t30 + t31;
    let t33 = qd[THETA] * t32;
    let t34 = t12 + t13;
    let t35 = qd[THETA] * t34;
    let t36 = t5 * t5;
    let t37 = p.m * t36;
    let t38 = p.l * p.rho_a;
    let t39 = 0.37142857142857144 * t38;
    let t40 = t37 + t39;
    let t41 = t8 * p.m;
    let t42 = t5 * t41;
    let t43 = p.l * p.l;
    let t44 = p.rho_a * t43;
    let t45 = 0.05238095238095238 * t44;
    let t46 = t42 - t45;
    let t47 = t5 * p.m;
    let t48 = q[U] * t47;
    let t49 = 0.35 * t44;
    let t50 = t49 - t48;
    let t51 = t8 * t8;
    let t52 = p.m * t51;
    let t53 = p.l * t43;
    let t54 = p.rho_a * t53;
    let t55 = 0.009523809523809525 * t54;
    let t56 = t52 + t55;
    let t57 = q[U] * t41;
    let t58 = 0.05 * t54;
    let t59 = t57 + t58;
    let t60 = -t59;
    let t61 = t11 * p.m;
    let t62 = p.l * q[Q2];
    let t63 = 0.09090909090909091 * t62;
    let t64 = q[Q1] - t63;
    let t65 = q[Q2] * t64;
    let t66 = 3.1818181818181817 * p.l;
    let t67 = t65 - t66;
    let t68 = p.l * t67;
    let t69 = q[Q1] * q[Q1];
    let t70 = 3.5454545454545454 * t69;
    let t71 = t68 - t70;
    let t72 = p.l * t71;
    let t73 = p.rho_a * t72;
    let t74 = q[U] * q[U];
    let t75 = t11 * t11;
    let t76 = t74 + t75;
    let t77 = p.m * t76;
    let t78 = 9.545454545454545 * t77;
    let t79 = t78 - t73;
    let t80 = 0.10476190476190476 * t79;
    let t81 = t5 * t27;
    let t82 = t16 * t20;
    let t83 = t82 - t28;
    let t84 = t81 + t83;
    let t85 = t84 * qd[U];
    let t86 = cos(q[THETA]);
    let t87 = t86 * p.g;
    let t88 = t5 * t87;
    let t89 = t17 * t28;
    let t90 = t88 + t89;
    let t91 = t85 - t90;
    let t92 = p.m * t91;
    let t93 = 0.14102564102564102 * t62;
    let t94 = q[Q1] - t93;
    let t95 = qd[THETA] * qd[THETA];
    let t96 = t94 * t95;
    let t97 = 1.3461538461538463 * t87;
    let t98 = t96 - t97;
    let t99 = p.l * t98;
    let t100 = p.rho_a * t99;
    let t101 = t0 * q[Q1];
    let t102 = 0.5 * q[Q2];
    let t103 = t101 - t102;
    let t104 = t103 * p.ei;
    let t105 = t0 * t0;
    let t106 = t104 * t105;
    let t107 = 32.30769230769231 * t106;
    let t108 = t100 - t107;
    let t109 = 0.37142857142857144 * t108;
    let t110 = t109 - t92;
    let t111 = t8 * t27;
    let t112 = t16 * t23;
    let t113 = t112 - t29;
    let t114 = t111 + t113;
    let t115 = qd[U] * t114;
    let t116 = t8 * t87;
    let t117 = t17 * t29;
    let t118 = t116 + t117;
    let t119 = t115 - t118;
    let t120 = p.m * t119;
    let t121 = 0.18181818181818182 * t62;
    let t122 = q[Q1] - t121;
    let t123 = t95 * t122;
    let t124 = 1.5909090909090908 * t87;
    let t125 = t123 - t124;
    let t126 = t43 * t125;
    let t127 = p.rho_a * t126;
    let t128 = 0.6666666666666666 * q[Q2];
    let t129 = t101 - t128;
    let t130 = p.ei * t129;
    let t131 = t0 * t130;
    let t132 = 114.54545454545455 * t131;
    let t133 = t127 - t132;
    let t134 = 0.05238095238095238 * t133;
    let t135 = t120 + t134;
    let t136 = -t135;
    let t137 = t32 * t86;
    let t138 = sin(q[THETA]);
    let t139 = t137 - t138;
    let t140 = p.g * t139;
    let t141 = t16 * t27;
    let t142 = t17 * t33;
    let t143 = t142 - t35;
    let t144 = t141 + t143;
    let t145 = t140 + t144;
    let t146 = p.m * t145;
    let t147 = t146 + inputs[IN_F];
    let t148 = t17 + qd[U];
    let t149 = t32 * t148;
    let t150 = q[U] * t27;
    let t151 = t11 * t33;
    let t152 = t16 - t34;
    let t153 = t151 - t152;
    let t154 = t150 - t153;
    let t155 = t154 - t149;
    let t156 = qd[U] * t155;
    let t157 = p.g * t138;
    let t158 = t35 + t157;
    let t159 = t11 * t158;
    let t160 = q[U] * t87;
    let t161 = t17 * t34;
    let t162 = t160 + t161;
    let t163 = t159 + t162;
    let t164 = t156 - t163;
    let t165 = p.m * t164;
    let t166 = qd[Q2] * t122;
    let t167 = q[Q2] * qd[Q1];
    let t168 = t166 + t167;
    let t169 = qd[THETA] * t168;
    let t170 = q[Q2] * t138;
    let t171 = 6.0 * t86;
    let t172 = t170 + t171;
    let t173 = p.g * t172;
    let t174 = 0.7954545454545454 * t173;
    let t175 = t169 - t174;
    let t176 = p.l * t175;
    let t177 = qd[Q1] * qd[THETA];
    let t178 = 0.6730769230769231 * t157;
    let t179 = t177 - t178;
    let t180 = q[Q1] * t179;
    let t181 = 7.090909090909091 * t180;
    let t182 = t181 - t176;
    let t183 = p.l * t182;
    let t184 = p.rho_a * t183;
    let t185 = 9.545454545454545 * inputs[IN_TAU];
    let t186 = t184 - t185;
    let t187 = 0.10476190476190476 * t186;
    let t188 = t165 - t187;
    let t189 = 1.0 / t40;
    let t190 = t46 * t189;
    let t191 = t50 * t189;
    let t192 = t46 * t190;
    let t193 = t56 - t192;
    let t194 = 1.0 / t193;
    let t195 = t46 * t191;
    let t196 = t60 - t195;
    let t197 = t194 * t196;
    let t198 = 1.0 / p.m;
    let t199 = t61 * t198;
    let t200 = t50 * t191;
    let t201 = t80 - t200;
    let t202 = t196 * t197;
    let t203 = t201 - t202;
    let t204 = t61 * t199;
    let t205 = t203 - t204;
    let t206 = 1.0 / t205;
    let t207 = t110 * t190;
    let t208 = t136 - t207;
    let t209 = t110 * t191;
    let t210 = t188 - t209;
    let t211 = t197 * t208;
    let t212 = t210 - t211;
    let t213 = t147 * t199;
    let t214 = t212 - t213;
    let t215 = t206 * t214;
    let t216 = t147 * t198;
    let t217 = t199 * t215;
    let t218 = t216 - t217;
    let t219 = t194 * t208;
    let t220 = t197 * t215;
    let t221 = t219 - t220;
    let t222 = t110 * t189;
    let t223 = t190 * t221;
    let t224 = t222 - t223;
    let t225 = t191 * t215;
    let t226 = t224 - t225;
    if !(t40 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: Q1,
            value: t40,
        });
    }
    if !(t193 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: Q2,
            value: t193,
        });
    }
    if !(p.m > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: U,
            value: p.m,
        });
    }
    if !(t205 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: THETA,
            value: t205,
        });
    }
    qdd[Q1] = t226;
    qdd[Q2] = t221;
    qdd[U] = t218;
    qdd[THETA] = t215;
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
