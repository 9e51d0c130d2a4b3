// @generated from model/beam_particle.flex by flexlink generate; do not edit.
// eval: 29 outputs, 261 temporaries, 71 adds, 187 multiplies, 1 divides, 2 calls
// mass_and_rhs: 14 outputs, 181 temporaries, 52 adds, 126 multiplies, 1 divides, 2 calls
// mass_matrix: 10 outputs, 75 temporaries, 19 adds, 55 multiplies, 1 divides, 0 calls
// Kernels of the model `beam_particle`.
//
// Rotating flexible beam carrying a sliding particle (exact kinematics).
//
// One cubic Hermite element clamped at the hub: `q1` is the tip deflection and `q2` the tip
// slope. The hub angle `theta` is measured from the horizontal and gravity points along the
// inertial -y axis. A beam point sits at `P(x) = R(theta) [x, w(x, t)]`; the particle of mass
// `m` sits at `P(u)` with `u` a free coordinate, so its velocity includes the convective term
// `w'(u) u'` of sliding along the deformed beam.

/// Parameters of the model `beam_particle`.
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
/// The model `beam_particle` has no mesh: everything lies in its one element.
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
/// Evaluates M, K, r, T, V, the dissipated power and the outputs at one state, sharing every temporary (261 operations: 71 adds, 187 multiplies, 1 divides, 2 calls).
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
    let t12 = t0 * t6;
    let t13 = t1 * t12;
    let t14 = -6.0 * t13;
    let t15 = 0.6666666666666666 - t1;
    let t16 = t1 * t15;
    let t17 = 3.0 * t16;
    let t18 = q[Q1] * t14;
    let t19 = q[Q2] * t17;
    let t20 = t18 + t19;
    let t21 = t5 * qd[Q1];
    let t22 = t8 * qd[Q2];
    let t23 = t21 + t22;
    let t24 = 0.5 - t1;
    let t25 = t0 * t0;
    let t26 = t24 * t25;
    let t27 = -12.0 * t26;
    let t28 = 0.3333333333333333 - t1;
    let t29 = t0 * t28;
    let t30 = 6.0 * t29;
    let t31 = q[Q1] * t27;
    let t32 = q[Q2] * t30;
    let t33 = t31 + t32;
    let t34 = t14 * qd[Q1];
    let t35 = t17 * qd[Q2];
    let t36 = t34 + t35;
    let t37 = t5 * t5;
    let t38 = p.m * t37;
    let t39 = p.l * p.rho_a;
    let t40 = 0.37142857142857144 * t39;
    let t41 = t38 + t40;
    let t42 = t8 * p.m;
    let t43 = t5 * t42;
    let t44 = p.l * p.l;
    let t45 = p.rho_a * t44;
    let t46 = 0.05238095238095238 * t45;
    let t47 = t43 - t46;
    let t48 = t20 * p.m;
    let t49 = t5 * t48;
    let t50 = t5 * p.m;
    let t51 = q[U] * t50;
    let t52 = 0.35 * t45;
    let t53 = t52 - t51;
    let t54 = t8 * t8;
    let t55 = p.m * t54;
    let t56 = p.l * t44;
    let t57 = p.rho_a * t56;
    let t58 = 0.009523809523809525 * t57;
    let t59 = t55 + t58;
    let t60 = t8 * t48;
    let t61 = q[U] * t42;
    let t62 = 0.05 * t57;
    let t63 = t61 + t62;
    let t64 = -t63;
    let t65 = t20 * t20;
    let t66 = 1.0 + t65;
    let t67 = p.m * t66;
    let t68 = q[U] * t20;
    let t69 = t68 - t11;
    let t70 = p.m * t69;
    let t71 = -t70;
    let t72 = p.l * q[Q2];
    let t73 = 0.09090909090909091 * t72;
    let t74 = q[Q1] - t73;
    let t75 = q[Q2] * t74;
    let t76 = 3.1818181818181817 * p.l;
    let t77 = t75 - t76;
    let t78 = p.l * t77;
    let t79 = q[Q1] * q[Q1];
    let t80 = 3.5454545454545454 * t79;
    let t81 = t78 - t80;
    let t82 = p.l * t81;
    let t83 = p.rho_a * t82;
    let t84 = q[U] * q[U];
    let t85 = t11 * t11;
    let t86 = t84 + t85;
    let t87 = p.m * t86;
    let t88 = 9.545454545454545 * t87;
    let t89 = t88 - t83;
    let t90 = 0.10476190476190476 * t89;
    let t91 = t0 * t25;
    let t92 = p.ei * t91;
    let t93 = 12.0 * t92;
    let t94 = t25 * p.ei;
    let t95 = -6.0 * t94;
    let t96 = t0 * p.ei;
    let t97 = 4.0 * t96;
    let t98 = t33 * qd[U];
    let t99 = t36 - qd[THETA];
    let t100 = 2.0 * t99;
    let t101 = t98 + t100;
    let t102 = qd[U] * t101;
    let t103 = qd[THETA] * qd[THETA];
    let t104 = t11 * t103;
    let t105 = cos(q[THETA]);
    let t106 = t105 * p.g;
    let t107 = t104 + t106;
    let t108 = t107 - t102;
    let t109 = p.m * t108;
    let t110 = t5 * t109;
    let t111 = 0.14102564102564102 * t72;
    let t112 = q[Q1] - t111;
    let t113 = t103 * t112;
    let t114 = 1.3461538461538463 * t106;
    let t115 = t113 - t114;
    let t116 = p.l * t115;
    let t117 = p.rho_a * t116;
    let t118 = 0.37142857142857144 * t117;
    let t119 = t110 + t118;
    let t120 = t8 * t109;
    let t121 = 0.18181818181818182 * t72;
    let t122 = q[Q1] - t121;
    let t123 = t103 * t122;
    let t124 = 1.5909090909090908 * t106;
    let t125 = t123 - t124;
    let t126 = t44 * t125;
    let t127 = p.rho_a * t126;
    let t128 = 0.05238095238095238 * t127;
    let t129 = t120 - t128;
    let t130 = 2.0 * t36;
    let t131 = t98 + t130;
    let t132 = qd[U] * t131;
    let t133 = t107 - t132;
    let t134 = t20 * t133;
    let t135 = q[U] * qd[THETA];
    let t136 = 2.0 * t23;
    let t137 = t135 - t136;
    let t138 = qd[THETA] * t137;
    let t139 = sin(q[THETA]);
    let t140 = p.g * t139;
    let t141 = t138 - t140;
    let t142 = t134 + t141;
    let t143 = p.m * t142;
    let t144 = t143 + inputs[IN_F];
    let t145 = qd[Q2] * t122;
    let t146 = q[Q2] * qd[Q1];
    let t147 = t145 + t146;
    let t148 = p.l * t147;
    let t149 = q[Q1] * qd[Q1];
    let t150 = 7.090909090909091 * t149;
    let t151 = t150 - t148;
    let t152 = p.l * t151;
    let t153 = p.rho_a * t152;
    let t154 = t11 * t20;
    let t155 = q[U] + t154;
    let t156 = qd[U] * t155;
    let t157 = t11 * t23;
    let t158 = t156 + t157;
    let t159 = p.m * t158;
    let t160 = 19.09090909090909 * t159;
    let t161 = t153 + t160;
    let t162 = qd[THETA] * t161;
    let t163 = q[Q2] * t139;
    let t164 = 6.0 * t105;
    let t165 = t163 + t164;
    let t166 = p.l * t165;
    let t167 = q[Q1] * t139;
    let t168 = 6.0 * t167;
    let t169 = t168 - t166;
    let t170 = p.l * t169;
    let t171 = p.rho_a * t170;
    let t172 = q[U] * t105;
    let t173 = t11 * t139;
    let t174 = t172 + t173;
    let t175 = p.m * t174;
    let t176 = 12.0 * t175;
    let t177 = t176 - t171;
    let t178 = p.g * t177;
    let t179 = p.m * t131;
    let t180 = q[U] * t179;
    let t181 = qd[U] * t180;
    let t182 = t181 + inputs[IN_TAU];
    let t183 = 12.0 * t182;
    let t184 = t183 - t178;
    let t185 = 0.7954545454545454 * t184;
    let t186 = t185 - t162;
    let t187 = 0.10476190476190476 * t186;
    let t188 = t89 * qd[THETA];
    let t189 = t69 * qd[U];
    let t190 = q[U] * t23;
    let t191 = t189 + t190;
    let t192 = p.m * t191;
    let t193 = p.l * qd[Q2];
    let t194 = 0.14285714285714285 * t193;
    let t195 = qd[Q1] - t194;
    let t196 = t44 * t195;
    let t197 = p.rho_a * t196;
    let t198 = 0.35 * t197;
    let t199 = t192 - t198;
    let t200 = 19.09090909090909 * t199;
    let t201 = t200 - t188;
    let t202 = qd[THETA] * t201;
    let t203 = t66 * qd[U];
    let t204 = t20 * t23;
    let t205 = 2.0 * t204;
    let t206 = t203 + t205;
    let t207 = qd[U] * t206;
    let t208 = t23 * t23;
    let t209 = t207 + t208;
    let t210 = p.m * t209;
    let t211 = 0.28205128205128205 * t193;
    let t212 = qd[Q1] - t211;
    let t213 = qd[Q1] * t212;
    let t214 = qd[Q2] * qd[Q2];
    let t215 = t44 * t214;
    let t216 = 0.02564102564102564 * t215;
    let t217 = t213 + t216;
    let t218 = p.l * t217;
    let t219 = p.rho_a * t218;
    let t220 = 0.37142857142857144 * t219;
    let t221 = t210 + t220;
    let t222 = 9.545454545454545 * t221;
    let t223 = t202 - t222;
    let t224 = -0.05238095238095238 * t223;
    let t225 = q[Q2] * t105;
    let t226 = 6.0 * t139;
    let t227 = t225 - t226;
    let t228 = p.l * t227;
    let t229 = q[Q1] * t105;
    let t230 = 6.0 * t229;
    let t231 = t230 - t228;
    let t232 = p.l * t231;
    let t233 = p.rho_a * t232;
    let t234 = q[U] * t139;
    let t235 = t11 * t105;
    let t236 = t234 - t235;
    let t237 = p.m * t236;
    let t238 = 12.0 * t237;
    let t239 = t233 + t238;
    let t240 = p.g * t239;
    let t241 = t0 * q[Q1];
    let t242 = t241 - q[Q2];
    let t243 = t0 * t242;
    let t244 = q[Q1] * t243;
    let t245 = q[Q2] * q[Q2];
    let t246 = 0.3333333333333333 * t245;
    let t247 = t244 + t246;
    let t248 = p.ei * t247;
    let t249 = t0 * t248;
    let t250 = 72.0 * t249;
    let t251 = t240 + t250;
    let t252 = 0.08333333333333333 * t251;
    let t253 = t2 * q[Q1];
    let t254 = q[U] * q[Q2];
    let t255 = 0.5 * t254;
    let t256 = t253 + t255;
    let t257 = t1 * t256;
    let t258 = t257 - t255;
    let t259 = t1 * t258;
    let t260 = 2.0 * t259;
    out.mass[Q1][Q1] = t41;
    out.mass[Q1][Q2] = t47;
    out.mass[Q2][Q1] = t47;
    out.mass[Q1][U] = t49;
    out.mass[U][Q1] = t49;
    out.mass[Q1][THETA] = t53;
    out.mass[THETA][Q1] = t53;
    out.mass[Q2][Q2] = t59;
    out.mass[Q2][U] = t60;
    out.mass[U][Q2] = t60;
    out.mass[Q2][THETA] = t64;
    out.mass[THETA][Q2] = t64;
    out.mass[U][U] = t67;
    out.mass[U][THETA] = t71;
    out.mass[THETA][U] = t71;
    out.mass[THETA][THETA] = t90;
    out.stiffness[Q1][Q1] = t93;
    out.stiffness[Q1][Q2] = t95;
    out.stiffness[Q2][Q1] = t95;
    out.stiffness[Q1][U] = 0.0;
    out.stiffness[U][Q1] = 0.0;
    out.stiffness[Q1][THETA] = 0.0;
    out.stiffness[THETA][Q1] = 0.0;
    out.stiffness[Q2][Q2] = t97;
    out.stiffness[Q2][U] = 0.0;
    out.stiffness[U][Q2] = 0.0;
    out.stiffness[Q2][THETA] = 0.0;
    out.stiffness[THETA][Q2] = 0.0;
    out.stiffness[U][U] = 0.0;
    out.stiffness[U][THETA] = 0.0;
    out.stiffness[THETA][U] = 0.0;
    out.stiffness[THETA][THETA] = 0.0;
    out.rhs[Q1] = t119;
    out.rhs[Q2] = t129;
    out.rhs[U] = t144;
    out.rhs[THETA] = t187;
    out.kinetic = t224;
    out.potential = t252;
    out.dissipated_power = 0.0;
    out.outputs[OUT_TIP_DEFLECTION] = q[Q1];
    out.outputs[OUT_PARTICLE_DEFLECTION] = t260;
}
/// Evaluates M(q) and r(q, q', inputs) alone, what a time step needs besides the constant K (181 operations: 52 adds, 126 multiplies, 1 divides, 2 calls).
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
    let t12 = t0 * t6;
    let t13 = t1 * t12;
    let t14 = -6.0 * t13;
    let t15 = 0.6666666666666666 - t1;
    let t16 = t1 * t15;
    let t17 = 3.0 * t16;
    let t18 = q[Q1] * t14;
    let t19 = q[Q2] * t17;
    let t20 = t18 + t19;
    let t21 = t5 * qd[Q1];
    let t22 = t8 * qd[Q2];
    let t23 = t21 + t22;
    let t24 = 0.5 - t1;
    let t25 = t0 * t0;
    let t26 = t24 * t25;
    let t27 = -12.0 * t26;
    let t28 = 0.3333333333333333 - t1;
    let t29 = t0 * t28;
    let t30 = 6.0 * t29;
    let t31 = q[Q1] * t27;
    let t32 = q[Q2] * t30;
    let t33 = t31 + t32;
    let t34 = t14 * qd[Q1];
    let t35 = t17 * qd[Q2];
    let t36 = t34 + t35;
    let t37 = t5 * t5;
    let t38 = p.m * t37;
    let t39 = p.l * p.rho_a;
    let t40 = 0.37142857142857144 * t39;
    let t41 = t38 + t40;
    let t42 = t8 * p.m;
    let t43 = t5 * t42;
    let t44 = p.l * p.l;
    let t45 = p.rho_a * t44;
    let t46 = 0.05238095238095238 * t45;
    let t47 = t43 - t46;
    let t48 = t20 * p.m;
    let t49 = t5 * t48;
    let t50 = t5 * p.m;
    let t51 = q[U] * t50;
    let t52 = 0.35 * t45;
    let t53 = t52 - t51;
    let t54 = t8 * t8;
    let t55 = p.m * t54;
    let t56 = p.l * t44;
    let t57 = p.rho_a * t56;
    let t58 = 0.009523809523809525 * t57;
    let t59 = t55 + t58;
    let t60 = t8 * t48;
    let t61 = q[U] * t42;
    let t62 = 0.05 * t57;
    let t63 = t61 + t62;
    let t64 = -t63;
    let t65 = t20 * t20;
    let t66 = 1.0 + t65;
    let t67 = p.m * t66;
    let t68 = q[U] * t20;
    let t69 = t68 - t11;
    let t70 = p.m * t69;
    let t71 = -t70;
    let t72 = p.l * q[Q2];
    let t73 = 0.09090909090909091 * t72;
    let t74 = q[Q1] - t73;
    let t75 = q[Q2] * t74;
    let t76 = 3.1818181818181817 * p.l;
    let t77 = t75 - t76;
    let t78 = p.l * t77;
    let t79 = q[Q1] * q[Q1];
    let t80 = 3.5454545454545454 * t79;
    let t81 = t78 - t80;
    let t82 = p.l * t81;
    let t83 = p.rho_a * t82;
    let t84 = q[U] * q[U];
    let t85 = t11 * t11;
    let t86 = t84 + t85;
    let t87 = p.m * t86;
    let t88 = 9.545454545454545 * t87;
    let t89 = t88 - t83;
    let t90 = 0.10476190476190476 * t89;
    let t91 = t33 * qd[U];
    let t92 = t36 - qd[THETA];
    let t93 = 2.0 * t92;
    let t94 = t91 + t93;
    let t95 = qd[U] * t94;
    let t96 = qd[THETA] * qd[THETA];
    let t97 = t11 * t96;
    let t98 = cos(q[THETA]);
    let t99 = t98 * p.g;
    let t100 = t97 + t99;
    let t101 = t100 - t95;
    let t102 = p.m * t101;
    let t103 = t5 * t102;
    let t104 = 0.14102564102564102 * t72;
    let t105 = q[Q1] - t104;
    let t106 = t96 * t105;
    let t107 = 1.3461538461538463 * t99;
    let t108 = t106 - t107;
    let t109 = p.l * t108;
    let t110 = p.rho_a * t109;
    let t111 = 0.37142857142857144 * t110;
    let t112 = t103 + t111;
    let t113 = t8 * t102;
    let t114 = 0.18181818181818182 * t72;
    let t115 = q[Q1] - t114;
    let t116 = t96 * t115;
    let t117 = 1.5909090909090908 * t99;
    let t118 = t116 - t117;
    let t119 = t44 * t118;
    let t120 = p.rho_a * t119;
    let t121 = 0.05238095238095238 * t120;
    let t122 = t113 - t121;
    let t123 = 2.0 * t36;
    let t124 = t91 + t123;
    let t125 = qd[U] * t124;
    let t126 = t100 - t125;
    let t127 = t20 * t126;
    let t128 = q[U] * qd[THETA];
    let t129 = 2.0 * t23;
    let t130 = t128 - t129;
    let t131 = qd[THETA] * t130;
    let t132 = sin(q[THETA]);
    let t133 = p.g * t132;
    let t134 = t131 - t133;
    let t135 = t127 + t134;
    let t136 = p.m * t135;
    let t137 = t136 + inputs[IN_F];
    let t138 = qd[Q2] * t115;
    let t139 = q[Q2] * qd[Q1];
    let t140 = t138 + t139;
    let t141 = p.l * t140;
    let t142 = q[Q1] * qd[Q1];
    let t143 = 7.090909090909091 * t142;
    let t144 = t143 - t141;
    let t145 = p.l * t144;
    let t146 = p.rho_a * t145;
    let t147 = t11 * t20;
    let t148 = q[U] + t147;
    let t149 = qd[U] * t148;
    let t150 = t11 * t23;
    let t151 = t149 + t150;
    let t152 = p.m * t151;
    let t153 = 19.09090909090909 * t152;
    let t154 = t146 + t153;
    let t155 = qd[THETA] * t154;
    let t156 = q[Q2] * t132;
    let t157 = 6.0 * t98;
    let t158 = t156 + t157;
    let t159 = p.l * t158;
    let t160 = q[Q1] * t132;
    let t161 = 6.0 * t160;
    let t162 = t161 - t159;
    let t163 = p.l * t162;
    let t164 = p.rho_a * t163;
    let t165 = q[U] * t98;
    let t166 = t11 * t132;
    let t167 = t165 + t166;
    let t168 = p.m * t167;
    let t169 = 12.0 * t168;
    let t170 = t169 - t164;
    let t171 = p.g * t170;
    let t172 = p.m * t124;
    let t173 = q[U] * t172;
    let t174 = qd[U] * t173;
    let t175 = t174 + inputs[IN_TAU];
    let t176 = 12.0 * t175;
    let t177 = t176 - t171;
    let t178 = 0.7954545454545454 * t177;
    let t179 = t178 - t155;
    let t180 = 0.10476190476190476 * t179;
    mass[Q1][Q1] = t41;
    mass[Q1][Q2] = t47;
    mass[Q2][Q1] = t47;
    mass[Q1][U] = t49;
    mass[U][Q1] = t49;
    mass[Q1][THETA] = t53;
    mass[THETA][Q1] = t53;
    mass[Q2][Q2] = t59;
    mass[Q2][U] = t60;
    mass[U][Q2] = t60;
    mass[Q2][THETA] = t64;
    mass[THETA][Q2] = t64;
    mass[U][U] = t67;
    mass[U][THETA] = t71;
    mass[THETA][U] = t71;
    mass[THETA][THETA] = t90;
    rhs[Q1] = t112;
    rhs[Q2] = t122;
    rhs[U] = t137;
    rhs[THETA] = t180;
}
/// Evaluates the mass matrix M(q) alone (75 operations: 19 adds, 55 multiplies, 1 divides, 0 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn mass_matrix(p: &Params, q: &[f64; N], out: &mut [[f64; N]; N]) {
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
    let t12 = t0 * t6;
    let t13 = t1 * t12;
    let t14 = -6.0 * t13;
    let t15 = 0.6666666666666666 - t1;
    let t16 = t1 * t15;
    let t17 = 3.0 * t16;
    let t18 = q[Q1] * t14;
    let t19 = q[Q2] * t17;
    let t20 = t18 + t19;
    let t21 = t5 * t5;
    let t22 = p.m * t21;
    let t23 = p.l * p.rho_a;
    let t24 = 0.37142857142857144 * t23;
    let t25 = t22 + t24;
    let t26 = t8 * p.m;
    let t27 = t5 * t26;
    let t28 = p.l * p.l;
    let t29 = p.rho_a * t28;
    let t30 = 0.05238095238095238 * t29;
    let t31 = t27 - t30;
    let t32 = t20 * p.m;
    let t33 = t5 * t32;
    let t34 = t5 * p.m;
    let t35 = q[U] * t34;
    let t36 = 0.35 * t29;
    let t37 = t36 - t35;
    let t38 = t8 * t8;
    let t39 = p.m * t38;
    let t40 = p.l * t28;
    let t41 = p.rho_a * t40;
    let t42 = 0.009523809523809525 * t41;
    let t43 = t39 + t42;
    let t44 = t8 * t32;
    let t45 = q[U] * t26;
    let t46 = 0.05 * t41;
    let t47 = t45 + t46;
    let t48 = -t47;
    let t49 = t20 * t20;
    let t50 = 1.0 + t49;
    let t51 = p.m * t50;
    let t52 = q[U] * t20;
    let t53 = t52 - t11;
    let t54 = p.m * t53;
    let t55 = -t54;
    let t56 = p.l * q[Q2];
    let t57 = 0.09090909090909091 * t56;
    let t58 = q[Q1] - t57;
    let t59 = q[Q2] * t58;
    let t60 = 3.1818181818181817 * p.l;
    let t61 = t59 - t60;
    let t62 = p.l * t61;
    let t63 = q[Q1] * q[Q1];
    let t64 = 3.5454545454545454 * t63;
    let t65 = t62 - t64;
    let t66 = p.l * t65;
    let t67 = p.rho_a * t66;
    let t68 = q[U] * q[U];
    let t69 = t11 * t11;
    let t70 = t68 + t69;
    let t71 = p.m * t70;
    let t72 = 9.545454545454545 * t71;
    let t73 = t72 - t67;
    let t74 = 0.10476190476190476 * t73;
    out[Q1][Q1] = t25;
    out[Q1][Q2] = t31;
    out[Q2][Q1] = t31;
    out[Q1][U] = t33;
    out[U][Q1] = t33;
    out[Q1][THETA] = t37;
    out[THETA][Q1] = t37;
    out[Q2][Q2] = t43;
    out[Q2][U] = t44;
    out[U][Q2] = t44;
    out[Q2][THETA] = t48;
    out[THETA][Q2] = t48;
    out[U][U] = t51;
    out[U][THETA] = t55;
    out[THETA][U] = t55;
    out[THETA][THETA] = t74;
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
/// Evaluates the exact derivatives `dr/dq`, `dr/dq'`, `dr/du` and `(dM/dq) qdd` at one state and acceleration `qdd`, what Newton's method and linearization need (705 operations: 149 adds, 553 multiplies, 1 divides, 2 calls).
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
    let t13 = 0.5 - t1;
    let t14 = t2 * t13;
    let t15 = qd[U] * qd[U];
    let t16 = t14 * t15;
    let t17 = t0 * t0;
    let t18 = t16 * t17;
    let t19 = t4 * t18;
    let t20 = p.m * t19;
    let t21 = 6.0 * t20;
    let t22 = t12 - t21;
    let t23 = 4.0 * t22;
    let t24 = 1.0 - t1;
    let t25 = t2 * t24;
    let t26 = t1 * t4;
    let t27 = t25 * t26;
    let t28 = p.m * t27;
    let t29 = q[U] * t28;
    let t30 = p.l * p.l;
    let t31 = p.rho_a * t30;
    let t32 = 0.02619047619047619 * t31;
    let t33 = t29 + t32;
    let t34 = t11 * t33;
    let t35 = 0.3333333333333333 - t1;
    let t36 = t2 * t35;
    let t37 = t15 * t36;
    let t38 = t0 * t37;
    let t39 = t4 * t38;
    let t40 = p.m * t39;
    let t41 = 6.0 * t40;
    let t42 = t34 - t41;
    let t43 = -2.0 * t42;
    let t44 = t1 * t2;
    let t45 = 0.375 - t44;
    let t46 = t0 * t45;
    let t47 = t46 * q[Q1];
    let t48 = 1.375 - t1;
    let t49 = t1 * t48;
    let t50 = 0.25 - t49;
    let t51 = t50 * q[Q2];
    let t52 = 0.5 * t51;
    let t53 = t52 - t47;
    let t54 = t0 * t53;
    let t55 = qd[U] * t54;
    let t56 = 2.0 - t1;
    let t57 = t1 * t56;
    let t58 = 0.9 - t57;
    let t59 = t0 * t58;
    let t60 = t1 * t59;
    let t61 = t60 * qd[Q1];
    let t62 = 1.7333333333333334 - t1;
    let t63 = t1 * t62;
    let t64 = 0.6 - t63;
    let t65 = t1 * t64;
    let t66 = t65 * qd[Q2];
    let t67 = qd[THETA] * t24;
    let t68 = 0.2 * t67;
    let t69 = t68 - t66;
    let t70 = 0.5 * t69;
    let t71 = t61 + t70;
    let t72 = 1.25 * t71;
    let t73 = t72 - t55;
    let t74 = t0 * t73;
    let t75 = qd[U] * t74;
    let t76 = t0 * t25;
    let t77 = q[Q1] * t76;
    let t78 = 0.75 - t1;
    let t79 = 1.3333333333333333 - t1;
    let t80 = t78 * t79;
    let t81 = q[Q2] * t80;
    let t82 = 0.5 * t81;
    let t83 = t82 - t77;
    let t84 = t4 * t83;
    let t85 = t11 * t84;
    let t86 = cos(q[THETA]);
    let t87 = t24 * t86;
    let t88 = t87 * p.g;
    let t89 = t0 * t88;
    let t90 = 0.25 * t89;
    let t91 = t85 + t90;
    let t92 = 0.25 * t91;
    let t93 = t75 + t92;
    let t94 = t1 * t93;
    let t95 = p.m * t94;
    let t96 = -96.0 * t95;
    let t97 = t2 * t4;
    let t98 = p.m * t97;
    let t99 = 0.25 * t8;
    let t100 = t98 + t99;
    let t101 = sin(q[THETA]);
    let t102 = t100 * t101;
    let t103 = p.g * t102;
    let t104 = 2.0 * t103;
    let t105 = t13 * t24;
    let t106 = t15 * t105;
    let t107 = t0 * t106;
    let t108 = t4 * t107;
    let t109 = p.m * t108;
    let t110 = 6.0 * t109;
    let t111 = t34 - t110;
    let t112 = -2.0 * t111;
    let t113 = t24 * t24;
    let t114 = t4 * t113;
    let t115 = p.m * t114;
    let t116 = q[U] * q[U];
    let t117 = t115 * t116;
    let t118 = p.l * t30;
    let t119 = p.rho_a * t118;
    let t120 = 0.009523809523809525 * t119;
    let t121 = t117 + t120;
    let t122 = t11 * t121;
    let t123 = t24 * t35;
    let t124 = t15 * t123;
    let t125 = t4 * t124;
    let t126 = p.m * t125;
    let t127 = 6.0 * t126;
    let t128 = t122 - t127;
    let t129 = 1.125 - t1;
    let t130 = t1 * t129;
    let t131 = 0.25 - t130;
    let t132 = t0 * t131;
    let t133 = q[Q1] * t132;
    let t134 = t1 * t24;
    let t135 = 0.16666666666666666 - t134;
    let t136 = q[Q2] * t135;
    let t137 = 0.5 * t136;
    let t138 = t137 - t133;
    let t139 = t0 * t138;
    let t140 = qd[U] * t139;
    let t141 = 0.6 - t1;
    let t142 = t24 * t141;
    let t143 = t0 * t142;
    let t144 = t1 * t143;
    let t145 = qd[Q1] * t144;
    let t146 = t1 * t79;
    let t147 = 0.4 - t146;
    let t148 = t1 * t147;
    let t149 = qd[Q2] * t148;
    let t150 = 0.6666666666666666 - t1;
    let t151 = qd[THETA] * t150;
    let t152 = 0.2 * t151;
    let t153 = t152 - t149;
    let t154 = 0.5 * t153;
    let t155 = t145 + t154;
    let t156 = 1.25 * t155;
    let t157 = t156 - t140;
    let t158 = qd[U] * t157;
    let t159 = t24 * t150;
    let t160 = q[Q2] * t159;
    let t161 = q[U] * t160;
    let t162 = q[Q1] * t80;
    let t163 = t1 * t162;
    let t164 = 2.0 * t163;
    let t165 = t164 - t161;
    let t166 = t1 * t165;
    let t167 = t11 * t166;
    let t168 = t86 * t150;
    let t169 = p.g * t168;
    let t170 = 0.5 * t169;
    let t171 = t170 - t167;
    let t172 = 0.125 * t171;
    let t173 = t158 + t172;
    let t174 = t1 * t173;
    let t175 = p.m * t174;
    let t176 = 48.0 * t175;
    let t177 = p.m * t134;
    let t178 = q[U] * t177;
    let t179 = 0.08333333333333333 * t31;
    let t180 = t178 + t179;
    let t181 = t101 * t180;
    let t182 = p.g * t181;
    let t183 = -t182;
    let t184 = t0 * t105;
    let t185 = q[Q1] * t184;
    let t186 = 1.25 - t1;
    let t187 = t1 * t186;
    let t188 = 0.3333333333333333 - t187;
    let t189 = q[Q2] * t188;
    let t190 = 0.5 * t189;
    let t191 = t190 - t185;
    let t192 = t0 * t191;
    let t193 = qd[U] * t192;
    let t194 = t0 * t113;
    let t195 = qd[Q1] * t194;
    let t196 = qd[Q2] * t159;
    let t197 = 0.5 * t196;
    let t198 = t197 - t195;
    let t199 = t1 * t198;
    let t200 = 0.5 * t199;
    let t201 = t193 + t200;
    let t202 = t0 * t201;
    let t203 = qd[U] * t202;
    let t204 = 0.16666666666666666 * t91;
    let t205 = t203 - t204;
    let t206 = t1 * t205;
    let t207 = p.m * t206;
    let t208 = 144.0 * t207;
    let t209 = t0 * t188;
    let t210 = q[Q1] * t209;
    let t211 = t35 * t150;
    let t212 = q[Q2] * t211;
    let t213 = 0.5 * t212;
    let t214 = t213 - t210;
    let t215 = t0 * t214;
    let t216 = qd[U] * t215;
    let t217 = t0 * t159;
    let t218 = qd[Q1] * t217;
    let t219 = t150 * t150;
    let t220 = qd[Q2] * t219;
    let t221 = 0.5 * t220;
    let t222 = t221 - t218;
    let t223 = t1 * t222;
    let t224 = 0.5 * t223;
    let t225 = t216 + t224;
    let t226 = qd[U] * t225;
    let t227 = 0.08333333333333333 * t171;
    let t228 = t227 - t226;
    let t229 = t1 * t228;
    let t230 = p.m * t229;
    let t231 = 72.0 * t230;
    let t232 = t0 * t135;
    let t233 = q[Q1] * t232;
    let t234 = 0.16666666666666666 - t1;
    let t235 = t150 * t234;
    let t236 = q[Q2] * t235;
    let t237 = t236 - t233;
    let t238 = t0 * t237;
    let t239 = q[Q1] * t238;
    let t240 = t1 * t150;
    let t241 = 0.07407407407407407 - t240;
    let t242 = q[Q2] * q[Q2];
    let t243 = t241 * t242;
    let t244 = 0.25 * t243;
    let t245 = t244 - t239;
    let t246 = t0 * t245;
    let t247 = qd[U] * t246;
    let t248 = qd[Q1] * t192;
    let t249 = qd[Q2] * t214;
    let t250 = 0.5 * t249;
    let t251 = t250 - t248;
    let t252 = t1 * t251;
    let t253 = 1.3333333333333333 * t252;
    let t254 = t247 + t253;
    let t255 = t0 * t254;
    let t256 = qd[U] * t255;
    let t257 = q[Q1] * t59;
    let t258 = 1.6666666666666667 - t1;
    let t259 = t1 * t258;
    let t260 = 0.6 - t259;
    let t261 = q[Q2] * t260;
    let t262 = t261 - t257;
    let t263 = t0 * t262;
    let t264 = t4 * t263;
    let t265 = q[Q1] * t264;
    let t266 = t4 * t147;
    let t267 = t242 * t266;
    let t268 = t267 + 0.06666666666666667;
    let t269 = 0.25 * t268;
    let t270 = t269 - t265;
    let t271 = qd[THETA] * t270;
    let t272 = t0 * t24;
    let t273 = qd[Q1] * t272;
    let t274 = qd[Q2] * t150;
    let t275 = 0.5 * t274;
    let t276 = t275 - t273;
    let t277 = t1 * t276;
    let t278 = 0.2 * t277;
    let t279 = t271 - t278;
    let t280 = qd[THETA] * t279;
    let t281 = t0 * t13;
    let t282 = q[Q1] * t281;
    let t283 = t35 * q[Q2];
    let t284 = 0.5 * t283;
    let t285 = t284 - t282;
    let t286 = t86 * t285;
    let t287 = p.g * t286;
    let t288 = t0 * t287;
    let t289 = 0.2 * t288;
    let t290 = t280 + t289;
    let t291 = 0.2777777777777778 * t290;
    let t292 = t291 - t256;
    let t293 = p.m * t292;
    let t294 = 216.0 * t293;
    let t295 = t24 * t101;
    let t296 = t0 * t295;
    let t297 = t1 * t296;
    let t298 = q[Q1] * t297;
    let t299 = t101 * t150;
    let t300 = t1 * t299;
    let t301 = q[Q2] * t300;
    let t302 = 0.3333333333333333 * t86;
    let t303 = t301 + t302;
    let t304 = 0.5 * t303;
    let t305 = t298 - t304;
    let t306 = p.g * t305;
    let t307 = p.m * t306;
    let t308 = 6.0 * t307;
    let t309 = t26 * t83;
    let t310 = p.m * t309;
    let t311 = qd[U] * t310;
    let t312 = t10 * qd[Q1];
    let t313 = t33 * qd[Q2];
    let t314 = 0.5 * t313;
    let t315 = t314 - t312;
    let t316 = 0.16666666666666666 * t315;
    let t317 = t311 + t316;
    let t318 = qd[THETA] * t317;
    let t319 = t1 * t281;
    let t320 = p.m * t319;
    let t321 = t15 * t320;
    let t322 = 0.16666666666666666 * t103;
    let t323 = t321 - t322;
    let t324 = 0.25 * t323;
    let t325 = t324 - t318;
    let t326 = -48.0 * t325;
    let t327 = t4 * t165;
    let t328 = p.m * t327;
    let t329 = qd[U] * t328;
    let t330 = t33 * qd[Q1];
    let t331 = qd[Q2] * t121;
    let t332 = 0.5 * t331;
    let t333 = t332 - t330;
    let t334 = 0.3333333333333333 * t333;
    let t335 = t334 - t329;
    let t336 = qd[THETA] * t335;
    let t337 = t1 * t35;
    let t338 = p.m * t337;
    let t339 = t15 * t338;
    let t340 = 0.16666666666666666 * t182;
    let t341 = t339 - t340;
    let t342 = 0.5 * t341;
    let t343 = t336 - t342;
    let t344 = -12.0 * t343;
    let t345 = qd[U] * t270;
    let t346 = t1 * t83;
    let t347 = qd[Q1] * t346;
    let t348 = qd[Q2] * t165;
    let t349 = 0.25 * t348;
    let t350 = t347 + t349;
    let t351 = t4 * t350;
    let t352 = 0.4 * t351;
    let t353 = t352 - t345;
    let t354 = qd[THETA] * t353;
    let t355 = 0.25 - t1;
    let t356 = t0 * t355;
    let t357 = q[Q1] * t356;
    let t358 = q[Q2] * t234;
    let t359 = 0.5 * t358;
    let t360 = t359 - t357;
    let t361 = t0 * t360;
    let t362 = qd[U] * t361;
    let t363 = t0 * t150;
    let t364 = qd[Q1] * t363;
    let t365 = 0.4444444444444444 - t1;
    let t366 = qd[Q2] * t365;
    let t367 = 0.5 * t366;
    let t368 = t367 - t364;
    let t369 = t1 * t368;
    let t370 = 1.5 * t369;
    let t371 = t362 + t370;
    let t372 = qd[U] * t371;
    let t373 = 0.25 * t306;
    let t374 = t372 + t373;
    let t375 = 0.2 * t374;
    let t376 = t354 + t375;
    let t377 = p.m * t376;
    let t378 = 120.0 * t377;
    let t379 = t1 * t87;
    let t380 = q[Q2] * t379;
    let t381 = t380 - t101;
    let t382 = p.m * t381;
    let t383 = q[U] * t382;
    let t384 = t86 * t100;
    let t385 = q[Q1] * t384;
    let t386 = q[Q2] * t86;
    let t387 = 6.0 * t101;
    let t388 = t386 - t387;
    let t389 = t30 * t388;
    let t390 = p.rho_a * t389;
    let t391 = 0.041666666666666664 * t390;
    let t392 = t385 - t391;
    let t393 = 2.0 * t392;
    let t394 = t383 - t393;
    let t395 = p.g * t394;
    let t396 = -t395;
    let t397 = qd[U] * t25;
    let t398 = t0 * t397;
    let t399 = t26 * t398;
    let t400 = p.m * t399;
    let t401 = -24.0 * t400;
    let t402 = t2 * t150;
    let t403 = qd[U] * t402;
    let t404 = t26 * t403;
    let t405 = p.m * t404;
    let t406 = 12.0 * t405;
    let t407 = t0 * t14;
    let t408 = q[Q1] * t407;
    let t409 = t36 * q[Q2];
    let t410 = 0.5 * t409;
    let t411 = t410 - t408;
    let t412 = t0 * t411;
    let t413 = qd[U] * t412;
    let t414 = t1 * t76;
    let t415 = qd[Q1] * t414;
    let t416 = t1 * t402;
    let t417 = qd[Q2] * t416;
    let t418 = t2 * qd[THETA];
    let t419 = 0.3333333333333333 * t418;
    let t420 = t419 - t417;
    let t421 = 0.5 * t420;
    let t422 = t415 + t421;
    let t423 = 0.5 * t422;
    let t424 = t423 - t413;
    let t425 = t4 * t424;
    let t426 = p.m * t425;
    let t427 = -48.0 * t426;
    let t428 = t10 * q[Q1];
    let t429 = t33 * q[Q2];
    let t430 = 0.5 * t429;
    let t431 = t430 - t428;
    let t432 = qd[THETA] * t431;
    let t433 = t2 * qd[U];
    let t434 = t4 * t433;
    let t435 = p.m * t434;
    let t436 = 0.5 * t435;
    let t437 = t432 + t436;
    let t438 = -8.0 * t437;
    let t439 = qd[U] * t113;
    let t440 = t26 * t439;
    let t441 = p.m * t440;
    let t442 = 12.0 * t441;
    let t443 = q[U] * t159;
    let t444 = qd[U] * t443;
    let t445 = t4 * t444;
    let t446 = p.m * t445;
    let t447 = -6.0 * t446;
    let t448 = q[Q2] * t123;
    let t449 = 0.5 * t448;
    let t450 = t449 - t185;
    let t451 = t1 * t450;
    let t452 = qd[U] * t451;
    let t453 = qd[Q1] * t114;
    let t454 = t1 * t159;
    let t455 = qd[Q2] * t454;
    let t456 = 0.3333333333333333 * t67;
    let t457 = t456 - t455;
    let t458 = q[U] * t457;
    let t459 = 0.5 * t458;
    let t460 = t453 + t459;
    let t461 = 0.5 * t460;
    let t462 = t452 - t461;
    let t463 = t1 * t462;
    let t464 = p.m * t463;
    let t465 = -24.0 * t464;
    let t466 = q[Q2] * t113;
    let t467 = q[U] * t466;
    let t468 = t25 * q[Q1];
    let t469 = t1 * t468;
    let t470 = 2.0 * t469;
    let t471 = t470 - t467;
    let t472 = t4 * t471;
    let t473 = p.m * t472;
    let t474 = q[U] * t473;
    let t475 = p.l * q[Q2];
    let t476 = 0.18181818181818182 * t475;
    let t477 = t476 - q[Q1];
    let t478 = t30 * t477;
    let t479 = p.rho_a * t478;
    let t480 = 0.05238095238095238 * t479;
    let t481 = t480 - t474;
    let t482 = qd[THETA] * t481;
    let t483 = q[U] * t24;
    let t484 = qd[U] * t483;
    let t485 = t1 * t484;
    let t486 = p.m * t485;
    let t487 = t482 + t486;
    let t488 = 2.0 * t487;
    let t489 = q[Q1] * t194;
    let t490 = 0.5 * t160;
    let t491 = t490 - t489;
    let t492 = t0 * t491;
    let t493 = qd[U] * t492;
    let t494 = 0.05555555555555555 * t418;
    let t495 = t493 + t494;
    let t496 = t4 * t495;
    let t497 = p.m * t496;
    let t498 = 72.0 * t497;
    let t499 = q[Q1] * t217;
    let t500 = q[Q2] * t219;
    let t501 = 0.5 * t500;
    let t502 = t501 - t499;
    let t503 = t1 * t502;
    let t504 = qd[U] * t503;
    let t505 = qd[THETA] * t483;
    let t506 = 0.05555555555555555 * t505;
    let t507 = t504 + t506;
    let t508 = t1 * t507;
    let t509 = p.m * t508;
    let t510 = -36.0 * t509;
    let t511 = t189 - t185;
    let t512 = t0 * t511;
    let t513 = q[Q1] * t512;
    let t514 = t211 * t242;
    let t515 = 0.25 * t514;
    let t516 = t515 - t513;
    let t517 = t0 * t516;
    let t518 = qd[U] * t517;
    let t519 = qd[Q1] * t492;
    let t520 = qd[Q2] * t502;
    let t521 = 0.5 * t520;
    let t522 = t521 - t519;
    let t523 = t1 * t522;
    let t524 = 0.5 * t523;
    let t525 = t518 + t524;
    let t526 = t1 * t525;
    let t527 = p.m * t526;
    let t528 = -144.0 * t527;
    let t529 = t81 - t77;
    let t530 = t26 * t529;
    let t531 = q[Q1] * t530;
    let t532 = t4 * t159;
    let t533 = t242 * t532;
    let t534 = 0.3333333333333333 + t533;
    let t535 = q[U] * t534;
    let t536 = 0.25 * t535;
    let t537 = t536 - t531;
    let t538 = qd[THETA] * t537;
    let t539 = t44 * qd[Q1];
    let t540 = t24 * qd[Q2];
    let t541 = q[U] * t540;
    let t542 = 0.5 * t541;
    let t543 = t539 - t542;
    let t544 = t1 * t543;
    let t545 = 0.16666666666666666 * t544;
    let t546 = t538 + t545;
    let t547 = p.m * t546;
    let t548 = 24.0 * t547;
    let t549 = qd[U] * t24;
    let t550 = t4 * t549;
    let t551 = p.m * t550;
    let t552 = 1.5 * t551;
    let t553 = t432 - t552;
    let t554 = 8.0 * t553;
    let t555 = q[U] * t150;
    let t556 = qd[U] * t555;
    let t557 = t1 * t556;
    let t558 = p.m * t557;
    let t559 = 3.0 * t558;
    let t560 = t482 - t559;
    let t561 = -2.0 * t560;
    let t562 = qd[U] * t285;
    let t563 = qd[Q1] * t134;
    let t564 = q[U] * t274;
    let t565 = 0.5 * t564;
    let t566 = t563 - t565;
    let t567 = 0.5 * t566;
    let t568 = t562 - t567;
    let t569 = t1 * t568;
    let t570 = t538 - t569;
    let t571 = p.m * t570;
    let t572 = -24.0 * t571;
    let t573 = p.m * t537;
    let t574 = qd[U] * t573;
    let t575 = qd[Q1] * t431;
    let t576 = qd[Q2] * t481;
    let t577 = 0.25 * t576;
    let t578 = t577 - t575;
    let t579 = 0.3333333333333333 * t578;
    let t580 = t574 + t579;
    let t581 = -24.0 * t580;
    let t582 = t25 * qdd[U];
    let t583 = t0 * t582;
    let t584 = t26 * t583;
    let t585 = p.m * t584;
    let t586 = 12.0 * t585;
    let t587 = t402 * qdd[U];
    let t588 = t26 * t587;
    let t589 = p.m * t588;
    let t590 = -6.0 * t589;
    let t591 = q[Q2] * t64;
    let t592 = 0.5 * t591;
    let t593 = t592 - t257;
    let t594 = t0 * t593;
    let t595 = qdd[U] * t594;
    let t596 = t414 * qdd[Q1];
    let t597 = t1 * t80;
    let t598 = t597 * qdd[Q2];
    let t599 = t129 * qdd[THETA];
    let t600 = 0.6666666666666666 * t599;
    let t601 = t598 - t600;
    let t602 = 0.5 * t601;
    let t603 = t596 - t602;
    let t604 = 0.4 * t603;
    let t605 = t604 - t595;
    let t606 = t4 * t605;
    let t607 = p.m * t606;
    let t608 = 60.0 * t607;
    let t609 = t113 * qdd[U];
    let t610 = t26 * t609;
    let t611 = p.m * t610;
    let t612 = -6.0 * t611;
    let t613 = t159 * qdd[U];
    let t614 = q[U] * t613;
    let t615 = t4 * t614;
    let t616 = p.m * t615;
    let t617 = 3.0 * t616;
    let t618 = q[Q1] * t143;
    let t619 = q[Q2] * t147;
    let t620 = 0.5 * t619;
    let t621 = t620 - t618;
    let t622 = t1 * t621;
    let t623 = qdd[U] * t622;
    let t624 = t4 * t80;
    let t625 = qdd[Q1] * t624;
    let t626 = t454 * qdd[Q2];
    let t627 = t78 * qdd[THETA];
    let t628 = 0.6666666666666666 * t627;
    let t629 = t626 - t628;
    let t630 = q[U] * t629;
    let t631 = 0.5 * t630;
    let t632 = t631 - t625;
    let t633 = 0.4 * t632;
    let t634 = t623 + t633;
    let t635 = t1 * t634;
    let t636 = p.m * t635;
    let t637 = 30.0 * t636;
    let t638 = t492 * qdd[U];
    let t639 = t1 * t113;
    let t640 = qdd[Q2] * t639;
    let t641 = t640 - t628;
    let t642 = 0.5 * t641;
    let t643 = t596 - t642;
    let t644 = 0.16666666666666666 * t643;
    let t645 = t644 - t638;
    let t646 = t4 * t645;
    let t647 = p.m * t646;
    let t648 = 72.0 * t647;
    let t649 = t503 * qdd[U];
    let t650 = t4 * t402;
    let t651 = qdd[Q1] * t650;
    let t652 = t13 * qdd[THETA];
    let t653 = 0.6666666666666666 * t652;
    let t654 = t626 - t653;
    let t655 = q[U] * t654;
    let t656 = 0.5 * t655;
    let t657 = t656 - t651;
    let t658 = 0.16666666666666666 * t657;
    let t659 = t649 + t658;
    let t660 = t1 * t659;
    let t661 = p.m * t660;
    let t662 = 36.0 * t661;
    let t663 = t517 * qdd[U];
    let t664 = t1 * t594;
    let t665 = qdd[Q1] * t664;
    let t666 = qdd[Q2] * t622;
    let t667 = t285 * qdd[THETA];
    let t668 = 0.4 * t667;
    let t669 = t668 - t666;
    let t670 = 0.5 * t669;
    let t671 = t665 + t670;
    let t672 = 0.4166666666666667 * t671;
    let t673 = t672 - t663;
    let t674 = t1 * t673;
    let t675 = p.m * t674;
    let t676 = -144.0 * t675;
    let t677 = t431 * qdd[THETA];
    let t678 = t78 * qdd[U];
    let t679 = t4 * t678;
    let t680 = p.m * t679;
    let t681 = 0.5 * t680;
    let t682 = t681 - t677;
    let t683 = 8.0 * t682;
    let t684 = t481 * qdd[THETA];
    let t685 = t13 * qdd[U];
    let t686 = q[U] * t685;
    let t687 = t1 * t686;
    let t688 = p.m * t687;
    let t689 = t688 - t684;
    let t690 = -2.0 * t689;
    let t691 = t537 * qdd[THETA];
    let t692 = t285 * qdd[U];
    let t693 = t130 * qdd[Q1];
    let t694 = t78 * qdd[Q2];
    let t695 = q[U] * t694;
    let t696 = 0.5 * t695;
    let t697 = t693 - t696;
    let t698 = 0.6666666666666666 * t697;
    let t699 = t692 - t698;
    let t700 = t1 * t699;
    let t701 = 0.5 * t700;
    let t702 = t691 - t701;
    let t703 = p.m * t702;
    let t704 = 24.0 * t703;
    out.rhs_position[Q1][Q1] = t23;
    out.rhs_position[Q1][Q2] = t43;
    out.rhs_position[Q1][U] = t96;
    out.rhs_position[Q1][THETA] = t104;
    out.rhs_position[Q2][Q1] = t112;
    out.rhs_position[Q2][Q2] = t128;
    out.rhs_position[Q2][U] = t176;
    out.rhs_position[Q2][THETA] = t183;
    out.rhs_position[U][Q1] = t208;
    out.rhs_position[U][Q2] = t231;
    out.rhs_position[U][U] = t294;
    out.rhs_position[U][THETA] = t308;
    out.rhs_position[THETA][Q1] = t326;
    out.rhs_position[THETA][Q2] = t344;
    out.rhs_position[THETA][U] = t378;
    out.rhs_position[THETA][THETA] = t396;
    out.rhs_velocity[Q1][Q1] = t401;
    out.rhs_velocity[Q1][Q2] = t406;
    out.rhs_velocity[Q1][U] = t427;
    out.rhs_velocity[Q1][THETA] = t438;
    out.rhs_velocity[Q2][Q1] = t442;
    out.rhs_velocity[Q2][Q2] = t447;
    out.rhs_velocity[Q2][U] = t465;
    out.rhs_velocity[Q2][THETA] = t488;
    out.rhs_velocity[U][Q1] = t498;
    out.rhs_velocity[U][Q2] = t510;
    out.rhs_velocity[U][U] = t528;
    out.rhs_velocity[U][THETA] = t548;
    out.rhs_velocity[THETA][Q1] = t554;
    out.rhs_velocity[THETA][Q2] = t561;
    out.rhs_velocity[THETA][U] = t572;
    out.rhs_velocity[THETA][THETA] = t581;
    out.rhs_input[Q1][IN_TAU] = 0.0;
    out.rhs_input[Q1][IN_F] = 0.0;
    out.rhs_input[Q2][IN_TAU] = 0.0;
    out.rhs_input[Q2][IN_F] = 0.0;
    out.rhs_input[U][IN_TAU] = 0.0;
    out.rhs_input[U][IN_F] = 1.0;
    out.rhs_input[THETA][IN_TAU] = 1.0;
    out.rhs_input[THETA][IN_F] = 0.0;
    out.mass_position[Q1][Q1] = t586;
    out.mass_position[Q1][Q2] = t590;
    out.mass_position[Q1][U] = t608;
    out.mass_position[Q1][THETA] = 0.0;
    out.mass_position[Q2][Q1] = t612;
    out.mass_position[Q2][Q2] = t617;
    out.mass_position[Q2][U] = t637;
    out.mass_position[Q2][THETA] = 0.0;
    out.mass_position[U][Q1] = t648;
    out.mass_position[U][Q2] = t662;
    out.mass_position[U][U] = t676;
    out.mass_position[U][THETA] = 0.0;
    out.mass_position[THETA][Q1] = t683;
    out.mass_position[THETA][Q2] = t690;
    out.mass_position[THETA][U] = t704;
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
/// The accelerations `qdd = M^-1 (r - K q)` at one state: M, r and a straight-line `L D L^T` solve for this model's size, skipping the 0 identically zero entries of M's upper triangle (252 operations: 78 adds, 167 multiplies, 5 divides, 2 calls, 6 entries of L). Returns the first pivot that is not positive, leaving `qdd` untouched, when M is not positive definite.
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
    let t12 = t0 * t6;
    let t13 = t1 * t12;
    let t14 = -6.0 * t13;
    let t15 = 0.6666666666666666 - t1;
    let t16 = t1 * t15;
    let t17 = 3.0 * t16;
    let t18 = q[Q1] * t14;
    let t19 = q[Q2] * t17;
    let t20 = t18 + t19;
    let t21 = t5 * qd[Q1];
    let t22 = t8 * qd[Q2];
    let t23 = t21 + t22;
    let t24 = 0.5 - t1;
    let t25 = t0 * t0;
    let t26 = t24 * t25;
    let t27 = -12.0 * t26;
    let t28 = 0.3333333333333333 - t1;
    let t29 = t0 * t28;
    let t30 = 6.0 * t29;
    let t31 = q[Q1] * t27;
    let t32 = q[Q2] * t30;
    let t33 = t31 + t32;
    let t34 = t14 * qd[Q1];
    let t35 = t17 * qd[Q2];
    let t36 = t34 + t35;
    let t37 = t5 * t5;
    let t38 = p.m * t37;
    let t39 = p.l * p.rho_a;
    let t40 = 0.37142857142857144 * t39;
    let t41 = t38 + t40;
    let t42 = t8 * p.m;
    let t43 = t5 * t42;
    let t44 = p.l * p.l;
    let t45 = p.rho_a * t44;
    let t46 = 0.05238095238095238 * t45;
    let t47 = t43 - t46;
    let t48 = t20 * p.m;
    let t49 = t5 * t48;
    let t50 = t5 * p.m;
    let t51 = q[U] * t50;
    let t52 = 0.35 * t45;
    let t53 = t52 - t51;
    let t54 = t8 * t8;
    let t55 = p.m * t54;
    let t56 = p.l * t44;
    let t57 = p.rho_a * t56;
    let t58 = 0.009523809523809525 * t57;
    let t59 = t55 + t58;
    let t60 = t8 * t48;
    let t61 = q[U] * t42;
    let t62 = 0.05 * t57;
    let t63 = t61 + t62;
    let t64 = -t63;
    let t65 = t20 * t20;
    let t66 = 1.0 + t65;
    let t67 = p.m * t66;
    let t68 = q[U] * t20;
    let t69 = t68 - t11;
    let t70 = p.m * t69;
    let t71 = -t70;
    let t72 = p.l * q[Q2];
    let t73 = 0.09090909090909091 * t72;
    let t74 = q[Q1] - t73;
    let t75 = q[Q2] * t74;
    let t76 = 3.1818181818181817 * p.l;
    let t77 = t75 - t76;
    let t78 = p.l * t77;
    let t79 = q[Q1] * q[Q1];
    let t80 = 3.5454545454545454 * t79;
    let t81 = t78 - t80;
    let t82 = p.l * t81;
    let t83 = p.rho_a * t82;
    let t84 = q[U] * q[U];
    let t85 = t11 * t11;
    let t86 = t84 + t85;
    let t87 = p.m * t86;
    let t88 = 9.545454545454545 * t87;
    let t89 = t88 - t83;
    let t90 = 0.10476190476190476 * t89;
    let t91 = t33 * qd[U];
    let t92 = t36 - qd[THETA];
    let t93 = 2.0 * t92;
    let t94 = t91 + t93;
    let t95 = qd[U] * t94;
    let t96 = qd[THETA] * qd[THETA];
    let t97 = t11 * t96;
    let t98 = cos(q[THETA]);
    let t99 = t98 * p.g;
    let t100 = t97 + t99;
    let t101 = t100 - t95;
    let t102 = p.m * t101;
    let t103 = t5 * t102;
    let t104 = 0.14102564102564102 * t72;
    let t105 = q[Q1] - t104;
    let t106 = t96 * t105;
    let t107 = 1.3461538461538463 * t99;
    let t108 = t106 - t107;
    let t109 = p.l * t108;
    let t110 = p.rho_a * t109;
    let t111 = t0 * q[Q1];
    let t112 = 0.5 * q[Q2];
    let t113 = t111 - t112;
    let t114 = t113 * p.ei;
    let t115 = t25 * t114;
    let t116 = 32.30769230769231 * t115;
    let t117 = t116 - t110;
    let t118 = 0.37142857142857144 * t117;
    let t119 = t103 - t118;
    let t120 = t8 * t102;
    let t121 = 0.18181818181818182 * t72;
    let t122 = q[Q1] - t121;
    let t123 = t96 * t122;
    let t124 = 1.5909090909090908 * t99;
    let t125 = t123 - t124;
    let t126 = t44 * t125;
    let t127 = p.rho_a * t126;
    let t128 = 0.6666666666666666 * q[Q2];
    let t129 = t111 - t128;
    let t130 = p.ei * t129;
    let t131 = t0 * t130;
    let t132 = 114.54545454545455 * t131;
    let t133 = t132 - t127;
    let t134 = 0.05238095238095238 * t133;
    let t135 = t120 + t134;
    let t136 = 2.0 * t36;
    let t137 = t91 + t136;
    let t138 = qd[U] * t137;
    let t139 = t100 - t138;
    let t140 = t20 * t139;
    let t141 = q[U] * qd[THETA];
    let t142 = 2.0 * t23;
    let t143 = t141 - t142;
    let t144 = qd[THETA] * t143;
    let t145 = sin(q[THETA]);
    let t146 = p.g * t145;
    let t147 = t144 - t146;
    let t148 = t140 + t147;
    let t149 = p.m * t148;
    let t150 = t149 + inputs[IN_F];
    let t151 = qd[Q2] * t122;
    let t152 = q[Q2] * qd[Q1];
    let t153 = t151 + t152;
    let t154 = p.l * t153;
    let t155 = q[Q1] * qd[Q1];
    let t156 = 7.090909090909091 * t155;
    let t157 = t156 - t154;
    let t158 = p.l * t157;
    let t159 = p.rho_a * t158;
    let t160 = t11 * t20;
    let t161 = q[U] + t160;
    let t162 = qd[U] * t161;
    let t163 = t11 * t23;
    let t164 = t162 + t163;
    let t165 = p.m * t164;
    let t166 = 19.09090909090909 * t165;
    let t167 = t159 + t166;
    let t168 = qd[THETA] * t167;
    let t169 = q[Q2] * t145;
    let t170 = 6.0 * t98;
    let t171 = t169 + t170;
    let t172 = p.l * t171;
    let t173 = q[Q1] * t145;
    let t174 = 6.0 * t173;
    let t175 = t174 - t172;
    let t176 = p.l * t175;
    let t177 = p.rho_a * t176;
    let t178 = q[U] * t98;
    let t179 = t11 * t145;
    let t180 = t178 + t179;
    let t181 = p.m * t180;
    let t182 = 12.0 * t181;
    let t183 = t182 - t177;
    let t184 = p.g * t183;
    let t185 = p.m * t137;
    let t186 = q[U] * t185;
    let t187 = qd[U] * t186;
    let t188 = t187 + inputs[IN_TAU];
    let t189 = 12.0 * t188;
    let t190 = t189 - t184;
    let t191 = 0.7954545454545454 * t190;
    let t192 = t191 - t168;
    let t193 = 0.10476190476190476 * t192;
    let t194 = 1.0 / t41;
    let t195 = t47 * t194;
    let t196 = t49 * t194;
    let t197 = t53 * t194;
    let t198 = t47 * t195;
    let t199 = t59 - t198;
    let t200 = 1.0 / t199;
    let t201 = t47 * t196;
    let t202 = t60 - t201;
    let t203 = t200 * t202;
    let t204 = t47 * t197;
    let t205 = t64 - t204;
    let t206 = t200 * t205;
    let t207 = t49 * t196;
    let t208 = t67 - t207;
    let t209 = t202 * t203;
    let t210 = t208 - t209;
    let t211 = 1.0 / t210;
    let t212 = t49 * t197;
    let t213 = t71 - t212;
    let t214 = t202 * t206;
    let t215 = t213 - t214;
    let t216 = t211 * t215;
    let t217 = t53 * t197;
    let t218 = t90 - t217;
    let t219 = t205 * t206;
    let t220 = t218 - t219;
    let t221 = t215 * t216;
    let t222 = t220 - t221;
    let t223 = 1.0 / t222;
    let t224 = t119 * t195;
    let t225 = t135 - t224;
    let t226 = t119 * t196;
    let t227 = t150 - t226;
    let t228 = t203 * t225;
    let t229 = t227 - t228;
    let t230 = t119 * t197;
    let t231 = t193 - t230;
    let t232 = t206 * t225;
    let t233 = t231 - t232;
    let t234 = t216 * t229;
    let t235 = t233 - t234;
    let t236 = t223 * t235;
    let t237 = t211 * t229;
    let t238 = t216 * t236;
    let t239 = t237 - t238;
    let t240 = t200 * t225;
    let t241 = t203 * t239;
    let t242 = t240 - t241;
    let t243 = t206 * t236;
    let t244 = t242 - t243;
    let t245 = t119 * t194;
    let t246 = t195 * t244;
    let t247 = t245 - t246;
    let t248 = t196 * t239;
    let t249 = t247 - t248;
    let t250 = t197 * t236;
    let t251 = t249 - t250;
    if !(t41 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: Q1,
            value: t41,
        });
    }
    if !(t199 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: Q2,
            value: t199,
        });
    }
    if !(t210 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: U,
            value: t210,
        });
    }
    if !(t222 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: THETA,
            value: t222,
        });
    }
    qdd[Q1] = t251;
    qdd[Q2] = t244;
    qdd[U] = t239;
    qdd[THETA] = t236;
    ::core::result::Result::Ok(())
}
/// The model `beam_particle` as a `flexlink_kernel_api::Kernel`, for `flexlink::Compiled`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Kernel;
impl ::flexlink_kernel_api::Kernel<N> for Kernel {
    type Params = Params;
    const NAME: &'static str = "beam_particle";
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
