// @generated from model/beam_particle.flex by flexlink generate; do not edit.
// eval: 29 outputs, 256 temporaries, 70 adds, 183 multiplies, 1 divides, 2 calls
// mass_and_rhs: 14 outputs, 176 temporaries, 50 adds, 123 multiplies, 1 divides, 2 calls
// mass_matrix: 10 outputs, 72 temporaries, 17 adds, 54 multiplies, 1 divides, 0 calls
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
/// Evaluates M, K, r, T, V, the dissipated power and the outputs at one state, sharing every temporary (256 operations: 70 adds, 183 multiplies, 1 divides, 2 calls).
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
    let t14 = t2 * t8;
    let t15 = t3 * t14;
    let t16 = -6.0 * t15;
    let t17 = 0.6666666666666666 - t3;
    let t18 = t3 * t17;
    let t19 = 3.0 * t18;
    let t20 = q[Q1] * t16;
    let t21 = q[Q2] * t19;
    let t22 = t20 + t21;
    let t23 = t7 * qd[Q1];
    let t24 = t10 * qd[Q2];
    let t25 = t23 + t24;
    let t26 = 0.5 - t3;
    let t27 = t2 * t2;
    let t28 = t26 * t27;
    let t29 = -12.0 * t28;
    let t30 = 0.3333333333333333 - t3;
    let t31 = t2 * t30;
    let t32 = 6.0 * t31;
    let t33 = q[Q1] * t29;
    let t34 = q[Q2] * t32;
    let t35 = t33 + t34;
    let t36 = t16 * qd[Q1];
    let t37 = t19 * qd[Q2];
    let t38 = t36 + t37;
    let t39 = t7 * t7;
    let t40 = p.m * t39;
    let t41 = p.l * p.rho_a;
    let t42 = 0.37142857142857144 * t41;
    let t43 = t40 + t42;
    let t44 = t10 * p.m;
    let t45 = t7 * t44;
    let t46 = p.l * p.l;
    let t47 = p.rho_a * t46;
    let t48 = 0.05238095238095238 * t47;
    let t49 = t45 - t48;
    let t50 = t22 * p.m;
    let t51 = t7 * t50;
    let t52 = t7 * p.m;
    let t53 = q[U] * t52;
    let t54 = 0.35 * t47;
    let t55 = t54 - t53;
    let t56 = t10 * t10;
    let t57 = p.m * t56;
    let t58 = p.l * t46;
    let t59 = p.rho_a * t58;
    let t60 = 0.009523809523809525 * t59;
    let t61 = t57 + t60;
    let t62 = t10 * t50;
    let t63 = q[U] * t44;
    let t64 = t22 * t22;
    let t65 = 1.0 + t64;
    let t66 = p.m * t65;
    let t67 = q[U] * t22;
    let t68 = t67 - t13;
    let t69 = p.m * t68;
    let t70 = -t69;
    let t71 = p.l * q[Q2];
    let t72 = 0.09090909090909091 * t71;
    let t73 = q[Q1] - t72;
    let t74 = q[Q2] * t73;
    let t75 = 3.1818181818181817 * p.l;
    let t76 = t74 - t75;
    let t77 = p.l * t76;
    let t78 = q[Q1] * q[Q1];
    let t79 = 3.5454545454545454 * t78;
    let t80 = t77 - t79;
    let t81 = p.l * t80;
    let t82 = p.rho_a * t81;
    let t83 = q[U] * q[U];
    let t84 = t13 * t13;
    let t85 = t83 + t84;
    let t86 = p.m * t85;
    let t87 = 9.545454545454545 * t86;
    let t88 = t87 - t82;
    let t89 = 0.10476190476190476 * t88;
    let t90 = t2 * t27;
    let t91 = p.ei * t90;
    let t92 = 12.0 * t91;
    let t93 = t27 * p.ei;
    let t94 = -6.0 * t93;
    let t95 = t2 * p.ei;
    let t96 = 4.0 * t95;
    let t97 = t35 * qd[U];
    let t98 = t38 - qd[THETA];
    let t99 = 2.0 * t98;
    let t100 = t97 + t99;
    let t101 = qd[U] * t100;
    let t102 = qd[THETA] * qd[THETA];
    let t103 = t13 * t102;
    let t104 = t0 * p.g;
    let t105 = t103 + t104;
    let t106 = t105 - t101;
    let t107 = p.m * t106;
    let t108 = t7 * t107;
    let t109 = 0.14102564102564102 * t71;
    let t110 = q[Q1] - t109;
    let t111 = t102 * t110;
    let t112 = 1.3461538461538463 * t104;
    let t113 = t111 - t112;
    let t114 = p.l * t113;
    let t115 = p.rho_a * t114;
    let t116 = 0.37142857142857144 * t115;
    let t117 = t108 + t116;
    let t118 = t10 * t107;
    let t119 = 0.18181818181818182 * t71;
    let t120 = q[Q1] - t119;
    let t121 = t102 * t120;
    let t122 = 1.5909090909090908 * t104;
    let t123 = t121 - t122;
    let t124 = t46 * t123;
    let t125 = p.rho_a * t124;
    let t126 = 0.05238095238095238 * t125;
    let t127 = t118 - t126;
    let t128 = 2.0 * t38;
    let t129 = t97 + t128;
    let t130 = qd[U] * t129;
    let t131 = t105 - t130;
    let t132 = t22 * t131;
    let t133 = q[U] * qd[THETA];
    let t134 = 2.0 * t25;
    let t135 = t133 - t134;
    let t136 = qd[THETA] * t135;
    let t137 = p.g * t1;
    let t138 = t136 - t137;
    let t139 = t132 + t138;
    let t140 = p.m * t139;
    let t141 = t140 + inputs[IN_F];
    let t142 = qd[Q2] * t120;
    let t143 = q[Q2] * qd[Q1];
    let t144 = t142 + t143;
    let t145 = p.l * t144;
    let t146 = q[Q1] * qd[Q1];
    let t147 = 7.090909090909091 * t146;
    let t148 = t147 - t145;
    let t149 = p.l * t148;
    let t150 = p.rho_a * t149;
    let t151 = t13 * t22;
    let t152 = q[U] + t151;
    let t153 = qd[U] * t152;
    let t154 = t13 * t25;
    let t155 = t153 + t154;
    let t156 = p.m * t155;
    let t157 = 19.09090909090909 * t156;
    let t158 = t150 + t157;
    let t159 = qd[THETA] * t158;
    let t160 = q[Q2] * t1;
    let t161 = 6.0 * t0;
    let t162 = t160 + t161;
    let t163 = p.l * t162;
    let t164 = q[Q1] * t1;
    let t165 = 6.0 * t164;
    let t166 = t165 - t163;
    let t167 = p.l * t166;
    let t168 = p.rho_a * t167;
    let t169 = q[U] * t0;
    let t170 = t13 * t1;
    let t171 = t169 + t170;
    let t172 = p.m * t171;
    let t173 = p.m * t129;
    let t174 = q[U] * t173;
    let t175 = qd[U] * t174;
    let t176 = t175 + inputs[IN_TAU];
    let t177 = t88 * qd[THETA];
    let t178 = t68 * qd[U];
    let t179 = q[U] * t25;
    let t180 = t178 + t179;
    let t181 = p.m * t180;
    let t182 = p.l * qd[Q2];
    let t183 = 0.14285714285714285 * t182;
    let t184 = qd[Q1] - t183;
    let t185 = t46 * t184;
    let t186 = p.rho_a * t185;
    let t187 = 0.35 * t186;
    let t188 = t181 - t187;
    let t189 = 19.09090909090909 * t188;
    let t190 = t189 - t177;
    let t191 = qd[THETA] * t190;
    let t192 = t65 * qd[U];
    let t193 = t22 * t25;
    let t194 = 2.0 * t193;
    let t195 = t192 + t194;
    let t196 = qd[U] * t195;
    let t197 = t25 * t25;
    let t198 = t196 + t197;
    let t199 = p.m * t198;
    let t200 = qd[Q2] * qd[Q2];
    let t201 = t46 * t200;
    let t202 = q[Q2] * t0;
    let t203 = 6.0 * t1;
    let t204 = t202 - t203;
    let t205 = p.l * t204;
    let t206 = q[Q1] * t0;
    let t207 = 6.0 * t206;
    let t208 = t207 - t205;
    let t209 = p.l * t208;
    let t210 = p.rho_a * t209;
    let t211 = q[U] * t1;
    let t212 = t13 * t0;
    let t213 = t211 - t212;
    let t214 = p.m * t213;
    let t215 = t2 * q[Q1];
    let t216 = t215 - q[Q2];
    let t217 = t2 * t216;
    let t218 = q[Q1] * t217;
    let t219 = q[Q2] * q[Q2];
    let t220 = 0.3333333333333333 * t219;
    let t221 = t218 + t220;
    let t222 = p.ei * t221;
    let t223 = t2 * t222;
    let t224 = t4 * q[Q1];
    let t225 = q[U] * q[Q2];
    let t226 = 0.5 * t225;
    let t227 = t224 + t226;
    let t228 = t3 * t227;
    let t229 = t228 - t226;
    let t230 = t3 * t229;
    let t231 = 2.0 * t230;
    let t232 = -0.05 * t59;
    let t233 = t232 - t63;
    let t234 = 0.08333333333333333 * t168;
    let t235 = t234 - t172;
    let t236 = p.g * t235;
    let t237 = t176 + t236;
    let t238 = -0.10476190476190476 * t159;
    let t239 = t237 + t238;
    let t240 = 9.545454545454545 * t199;
    let t241 = 3.5454545454545454 * qd[Q1];
    let t242 = t241 - t182;
    let t243 = qd[Q1] * t242;
    let t244 = 0.09090909090909091 * t201;
    let t245 = t243 + t244;
    let t246 = p.l * t245;
    let t247 = p.rho_a * t246;
    let t248 = t240 + t247;
    let t249 = t191 - t248;
    let t250 = -0.05238095238095238 * t249;
    let t251 = 0.08333333333333333 * t210;
    let t252 = t214 + t251;
    let t253 = p.g * t252;
    let t254 = 6.0 * t223;
    let t255 = t253 + t254;
    out.mass[Q1][Q1] = t43;
    out.mass[Q1][Q2] = t49;
    out.mass[Q2][Q1] = t49;
    out.mass[Q1][U] = t51;
    out.mass[U][Q1] = t51;
    out.mass[Q1][THETA] = t55;
    out.mass[THETA][Q1] = t55;
    out.mass[Q2][Q2] = t61;
    out.mass[Q2][U] = t62;
    out.mass[U][Q2] = t62;
    out.mass[Q2][THETA] = t233;
    out.mass[THETA][Q2] = t233;
    out.mass[U][U] = t66;
    out.mass[U][THETA] = t70;
    out.mass[THETA][U] = t70;
    out.mass[THETA][THETA] = t89;
    out.stiffness[Q1][Q1] = t92;
    out.stiffness[Q1][Q2] = t94;
    out.stiffness[Q2][Q1] = t94;
    out.stiffness[Q1][U] = 0.0;
    out.stiffness[U][Q1] = 0.0;
    out.stiffness[Q1][THETA] = 0.0;
    out.stiffness[THETA][Q1] = 0.0;
    out.stiffness[Q2][Q2] = t96;
    out.stiffness[Q2][U] = 0.0;
    out.stiffness[U][Q2] = 0.0;
    out.stiffness[Q2][THETA] = 0.0;
    out.stiffness[THETA][Q2] = 0.0;
    out.stiffness[U][U] = 0.0;
    out.stiffness[U][THETA] = 0.0;
    out.stiffness[THETA][U] = 0.0;
    out.stiffness[THETA][THETA] = 0.0;
    out.rhs[Q1] = t117;
    out.rhs[Q2] = t127;
    out.rhs[U] = t141;
    out.rhs[THETA] = t239;
    out.kinetic = t250;
    out.potential = t255;
    out.dissipated_power = 0.0;
    out.outputs[OUT_TIP_DEFLECTION] = q[Q1];
    out.outputs[OUT_PARTICLE_DEFLECTION] = t231;
}
/// Evaluates M(q) and r(q, q', inputs) alone, what a time step needs besides the constant K (176 operations: 50 adds, 123 multiplies, 1 divides, 2 calls).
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
    let t14 = t2 * t8;
    let t15 = t3 * t14;
    let t16 = -6.0 * t15;
    let t17 = 0.6666666666666666 - t3;
    let t18 = t3 * t17;
    let t19 = 3.0 * t18;
    let t20 = q[Q1] * t16;
    let t21 = q[Q2] * t19;
    let t22 = t20 + t21;
    let t23 = t7 * qd[Q1];
    let t24 = t10 * qd[Q2];
    let t25 = t23 + t24;
    let t26 = 0.5 - t3;
    let t27 = t2 * t2;
    let t28 = t26 * t27;
    let t29 = -12.0 * t28;
    let t30 = 0.3333333333333333 - t3;
    let t31 = t2 * t30;
    let t32 = 6.0 * t31;
    let t33 = q[Q1] * t29;
    let t34 = q[Q2] * t32;
    let t35 = t33 + t34;
    let t36 = t16 * qd[Q1];
    let t37 = t19 * qd[Q2];
    let t38 = t36 + t37;
    let t39 = t7 * t7;
    let t40 = p.m * t39;
    let t41 = p.l * p.rho_a;
    let t42 = 0.37142857142857144 * t41;
    let t43 = t40 + t42;
    let t44 = t10 * p.m;
    let t45 = t7 * t44;
    let t46 = p.l * p.l;
    let t47 = p.rho_a * t46;
    let t48 = 0.05238095238095238 * t47;
    let t49 = t45 - t48;
    let t50 = t22 * p.m;
    let t51 = t7 * t50;
    let t52 = t7 * p.m;
    let t53 = q[U] * t52;
    let t54 = 0.35 * t47;
    let t55 = t54 - t53;
    let t56 = t10 * t10;
    let t57 = p.m * t56;
    let t58 = p.l * t46;
    let t59 = p.rho_a * t58;
    let t60 = 0.009523809523809525 * t59;
    let t61 = t57 + t60;
    let t62 = t10 * t50;
    let t63 = q[U] * t44;
    let t64 = t22 * t22;
    let t65 = 1.0 + t64;
    let t66 = p.m * t65;
    let t67 = q[U] * t22;
    let t68 = p.l * q[Q2];
    let t69 = 0.09090909090909091 * t68;
    let t70 = q[Q1] - t69;
    let t71 = q[Q2] * t70;
    let t72 = 3.1818181818181817 * p.l;
    let t73 = t71 - t72;
    let t74 = p.l * t73;
    let t75 = q[Q1] * q[Q1];
    let t76 = 3.5454545454545454 * t75;
    let t77 = t74 - t76;
    let t78 = p.l * t77;
    let t79 = p.rho_a * t78;
    let t80 = q[U] * q[U];
    let t81 = t13 * t13;
    let t82 = t80 + t81;
    let t83 = p.m * t82;
    let t84 = t35 * qd[U];
    let t85 = t38 - qd[THETA];
    let t86 = 2.0 * t85;
    let t87 = t84 + t86;
    let t88 = qd[U] * t87;
    let t89 = qd[THETA] * qd[THETA];
    let t90 = t13 * t89;
    let t91 = t0 * p.g;
    let t92 = t90 + t91;
    let t93 = t92 - t88;
    let t94 = p.m * t93;
    let t95 = t7 * t94;
    let t96 = 0.14102564102564102 * t68;
    let t97 = q[Q1] - t96;
    let t98 = t89 * t97;
    let t99 = 1.3461538461538463 * t91;
    let t100 = t98 - t99;
    let t101 = p.l * t100;
    let t102 = p.rho_a * t101;
    let t103 = 0.37142857142857144 * t102;
    let t104 = t95 + t103;
    let t105 = t10 * t94;
    let t106 = 0.18181818181818182 * t68;
    let t107 = q[Q1] - t106;
    let t108 = t89 * t107;
    let t109 = 1.5909090909090908 * t91;
    let t110 = t108 - t109;
    let t111 = t46 * t110;
    let t112 = p.rho_a * t111;
    let t113 = 0.05238095238095238 * t112;
    let t114 = t105 - t113;
    let t115 = 2.0 * t38;
    let t116 = t84 + t115;
    let t117 = qd[U] * t116;
    let t118 = t92 - t117;
    let t119 = t22 * t118;
    let t120 = q[U] * qd[THETA];
    let t121 = 2.0 * t25;
    let t122 = t120 - t121;
    let t123 = qd[THETA] * t122;
    let t124 = p.g * t1;
    let t125 = t123 - t124;
    let t126 = t119 + t125;
    let t127 = p.m * t126;
    let t128 = t127 + inputs[IN_F];
    let t129 = qd[Q2] * t107;
    let t130 = q[Q2] * qd[Q1];
    let t131 = t129 + t130;
    let t132 = p.l * t131;
    let t133 = q[Q1] * qd[Q1];
    let t134 = 7.090909090909091 * t133;
    let t135 = t134 - t132;
    let t136 = p.l * t135;
    let t137 = p.rho_a * t136;
    let t138 = t13 * t22;
    let t139 = q[U] + t138;
    let t140 = qd[U] * t139;
    let t141 = t13 * t25;
    let t142 = t140 + t141;
    let t143 = p.m * t142;
    let t144 = 19.09090909090909 * t143;
    let t145 = t137 + t144;
    let t146 = qd[THETA] * t145;
    let t147 = q[Q2] * t1;
    let t148 = 6.0 * t0;
    let t149 = t147 + t148;
    let t150 = p.l * t149;
    let t151 = q[Q1] * t1;
    let t152 = 6.0 * t151;
    let t153 = t152 - t150;
    let t154 = p.l * t153;
    let t155 = p.rho_a * t154;
    let t156 = q[U] * t0;
    let t157 = t13 * t1;
    let t158 = t156 + t157;
    let t159 = p.m * t158;
    let t160 = p.m * t116;
    let t161 = q[U] * t160;
    let t162 = qd[U] * t161;
    let t163 = t162 + inputs[IN_TAU];
    let t164 = -0.05 * t59;
    let t165 = t164 - t63;
    let t166 = t13 - t67;
    let t167 = p.m * t166;
    let t168 = -0.10476190476190476 * t79;
    let t169 = t83 + t168;
    let t170 = 0.08333333333333333 * t155;
    let t171 = t170 - t159;
    let t172 = p.g * t171;
    let t173 = t163 + t172;
    let t174 = -0.10476190476190476 * t146;
    let t175 = t173 + t174;
    mass[Q1][Q1] = t43;
    mass[Q1][Q2] = t49;
    mass[Q2][Q1] = t49;
    mass[Q1][U] = t51;
    mass[U][Q1] = t51;
    mass[Q1][THETA] = t55;
    mass[THETA][Q1] = t55;
    mass[Q2][Q2] = t61;
    mass[Q2][U] = t62;
    mass[U][Q2] = t62;
    mass[Q2][THETA] = t165;
    mass[THETA][Q2] = t165;
    mass[U][U] = t66;
    mass[U][THETA] = t167;
    mass[THETA][U] = t167;
    mass[THETA][THETA] = t169;
    rhs[Q1] = t104;
    rhs[Q2] = t114;
    rhs[U] = t128;
    rhs[THETA] = t175;
}
/// Evaluates the mass matrix M(q) alone (72 operations: 17 adds, 54 multiplies, 1 divides, 0 calls).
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
    let t46 = t20 * t20;
    let t47 = 1.0 + t46;
    let t48 = p.m * t47;
    let t49 = q[U] * t20;
    let t50 = p.l * q[Q2];
    let t51 = 0.09090909090909091 * t50;
    let t52 = q[Q1] - t51;
    let t53 = q[Q2] * t52;
    let t54 = 3.1818181818181817 * p.l;
    let t55 = t53 - t54;
    let t56 = p.l * t55;
    let t57 = q[Q1] * q[Q1];
    let t58 = 3.5454545454545454 * t57;
    let t59 = t56 - t58;
    let t60 = p.l * t59;
    let t61 = p.rho_a * t60;
    let t62 = q[U] * q[U];
    let t63 = t11 * t11;
    let t64 = t62 + t63;
    let t65 = p.m * t64;
    let t66 = -0.05 * t41;
    let t67 = t66 - t45;
    let t68 = t11 - t49;
    let t69 = p.m * t68;
    let t70 = -0.10476190476190476 * t61;
    let t71 = t65 + t70;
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
    out[Q2][THETA] = t67;
    out[THETA][Q2] = t67;
    out[U][U] = t48;
    out[U][THETA] = t69;
    out[THETA][U] = t69;
    out[THETA][THETA] = t71;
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
/// Evaluates the exact derivatives `dr/dq`, `dr/dq'`, `dr/du` and `(dM/dq) qdd` at one state and acceleration `qdd`, what Newton's method and linearization need (427 operations: 119 adds, 305 multiplies, 1 divides, 2 calls).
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
    let t14 = t2 * t8;
    let t15 = t3 * t14;
    let t16 = -6.0 * t15;
    let t17 = 0.6666666666666666 - t3;
    let t18 = t3 * t17;
    let t19 = 3.0 * t18;
    let t20 = q[Q1] * t16;
    let t21 = q[Q2] * t19;
    let t22 = t20 + t21;
    let t23 = t7 * qd[Q1];
    let t24 = t10 * qd[Q2];
    let t25 = t23 + t24;
    let t26 = 0.5 - t3;
    let t27 = t2 * t2;
    let t28 = t26 * t27;
    let t29 = -12.0 * t28;
    let t30 = 0.3333333333333333 - t3;
    let t31 = t2 * t30;
    let t32 = 6.0 * t31;
    let t33 = q[Q1] * t29;
    let t34 = q[Q2] * t32;
    let t35 = t33 + t34;
    let t36 = t16 * qd[Q1];
    let t37 = t19 * qd[Q2];
    let t38 = t36 + t37;
    let t39 = qd[Q1] * t29;
    let t40 = qd[Q2] * t32;
    let t41 = t39 + t40;
    let t42 = t7 * t7;
    let t43 = t42 * p.m;
    let t44 = p.l * p.rho_a;
    let t45 = 0.37142857142857144 * t44;
    let t46 = t43 + t45;
    let t47 = qd[THETA] * qd[THETA];
    let t48 = t46 * t47;
    let t49 = qd[U] * qd[U];
    let t50 = p.m * t49;
    let t51 = t29 * t50;
    let t52 = t7 * t51;
    let t53 = t48 - t52;
    let t54 = t7 * t10;
    let t55 = p.m * t54;
    let t56 = p.l * p.l;
    let t57 = p.rho_a * t56;
    let t58 = 0.05238095238095238 * t57;
    let t59 = t55 - t58;
    let t60 = t47 * t59;
    let t61 = t32 * t50;
    let t62 = t7 * t61;
    let t63 = t60 - t62;
    let t64 = t2 * q[Q1];
    let t65 = 0.5 * q[Q2];
    let t66 = t64 - t65;
    let t67 = t27 * t66;
    let t68 = t7 * t67;
    let t69 = t16 * t35;
    let t70 = t16 * qd[THETA];
    let t71 = t7 * t41;
    let t72 = t16 * t38;
    let t73 = t71 + t72;
    let t74 = t73 - t70;
    let t75 = t7 * t22;
    let t76 = t13 * t16;
    let t77 = t75 + t76;
    let t78 = t47 * t77;
    let t79 = t0 * p.g;
    let t80 = t16 * t79;
    let t81 = t78 + t80;
    let t82 = t7 * p.m;
    let t83 = 0.5 * t44;
    let t84 = t82 - t83;
    let t85 = t84 * t1;
    let t86 = p.g * t85;
    let t87 = -t86;
    let t88 = t10 * t51;
    let t89 = t60 - t88;
    let t90 = t10 * t10;
    let t91 = p.m * t90;
    let t92 = p.l * t56;
    let t93 = p.rho_a * t92;
    let t94 = 0.009523809523809525 * t93;
    let t95 = t91 + t94;
    let t96 = t47 * t95;
    let t97 = t10 * t61;
    let t98 = t96 - t97;
    let t99 = t10 * t67;
    let t100 = t19 * t35;
    let t101 = t19 * qd[THETA];
    let t102 = t10 * t41;
    let t103 = t19 * t38;
    let t104 = t102 + t103;
    let t105 = t104 - t101;
    let t106 = t10 * t22;
    let t107 = t13 * t19;
    let t108 = t106 + t107;
    let t109 = t47 * t108;
    let t110 = t19 * t79;
    let t111 = t109 + t110;
    let t112 = t10 * p.m;
    let t113 = 0.08333333333333333 * t57;
    let t114 = t112 + t113;
    let t115 = t1 * t114;
    let t116 = p.g * t115;
    let t117 = -t116;
    let t118 = t22 * t29;
    let t119 = t69 + t118;
    let t120 = qd[U] * t119;
    let t121 = 2.0 * t72;
    let t122 = t120 + t121;
    let t123 = qd[U] * t122;
    let t124 = t81 - t123;
    let t125 = p.m * t124;
    let t126 = t22 * t32;
    let t127 = t100 + t126;
    let t128 = qd[U] * t127;
    let t129 = 2.0 * t103;
    let t130 = t128 + t129;
    let t131 = qd[U] * t130;
    let t132 = t111 - t131;
    let t133 = p.m * t132;
    let t134 = t22 * t67;
    let t135 = t35 * t35;
    let t136 = t22 * t41;
    let t137 = t35 * t38;
    let t138 = t136 + t137;
    let t139 = t22 * t22;
    let t140 = t13 * t35;
    let t141 = 1.0 + t140;
    let t142 = t139 + t141;
    let t143 = qd[THETA] * t142;
    let t144 = 2.0 * t38;
    let t145 = t143 - t144;
    let t146 = qd[THETA] * t145;
    let t147 = t35 * t79;
    let t148 = t146 + t147;
    let t149 = t22 * t1;
    let t150 = t0 + t149;
    let t151 = p.g * t150;
    let t152 = p.m * t151;
    let t153 = -t152;
    let t154 = p.m * t77;
    let t155 = qd[U] * t154;
    let t156 = qd[Q1] * t44;
    let t157 = qd[Q2] * t57;
    let t158 = t25 * p.m;
    let t159 = t7 * t158;
    let t160 = t29 * p.m;
    let t161 = q[U] * t160;
    let t162 = t49 * t161;
    let t163 = t162 - t86;
    let t164 = p.m * t108;
    let t165 = qd[U] * t164;
    let t166 = qd[Q1] * t57;
    let t167 = qd[Q2] * t93;
    let t168 = t10 * t158;
    let t169 = t32 * p.m;
    let t170 = q[U] * t169;
    let t171 = t49 * t170;
    let t172 = t171 - t116;
    let t173 = t3 * t27;
    let t174 = q[Q1] * t173;
    let t175 = t2 * t3;
    let t176 = q[Q2] * t175;
    let t177 = q[U] * t41;
    let t178 = t38 + t177;
    let t179 = t178 - t143;
    let t180 = t22 * t25;
    let t181 = t13 * t38;
    let t182 = t180 + t181;
    let t183 = qd[THETA] * t182;
    let t184 = q[Q2] * t0;
    let t185 = 6.0 * t1;
    let t186 = t184 - t185;
    let t187 = p.l * t186;
    let t188 = q[Q1] * t0;
    let t189 = 6.0 * t188;
    let t190 = t189 - t187;
    let t191 = p.l * t190;
    let t192 = p.rho_a * t191;
    let t193 = q[U] * t1;
    let t194 = t13 * t0;
    let t195 = t193 - t194;
    let t196 = p.m * t195;
    let t197 = p.m * qd[U];
    let t198 = t16 * t197;
    let t199 = t7 * t198;
    let t200 = -2.0 * t199;
    let t201 = t19 * t197;
    let t202 = t7 * t201;
    let t203 = -2.0 * t202;
    let t204 = t35 * qd[U];
    let t205 = qd[THETA] - t38;
    let t206 = t204 - t205;
    let t207 = p.m * t206;
    let t208 = t7 * t207;
    let t209 = -2.0 * t208;
    let t210 = p.l * q[Q2];
    let t211 = 7.090909090909091 * q[Q1];
    let t212 = t211 - t210;
    let t213 = p.l * t212;
    let t214 = p.rho_a * t213;
    let t215 = t13 * p.m;
    let t216 = t7 * t215;
    let t217 = 19.09090909090909 * t216;
    let t218 = t214 + t217;
    let t219 = qd[THETA] * t218;
    let t220 = t7 * t197;
    let t221 = 19.09090909090909 * t220;
    let t222 = t219 + t221;
    let t223 = 0.10476190476190476 * t222;
    let t224 = t10 * t198;
    let t225 = -2.0 * t224;
    let t226 = t10 * t201;
    let t227 = -2.0 * t226;
    let t228 = t10 * t207;
    let t229 = -2.0 * t228;
    let t230 = 5.5 * q[Q1];
    let t231 = t230 - t210;
    let t232 = t56 * t231;
    let t233 = p.rho_a * t232;
    let t234 = t10 * t215;
    let t235 = 105.0 * t234;
    let t236 = t233 - t235;
    let t237 = qd[THETA] * t236;
    let t238 = t10 * t197;
    let t239 = 105.0 * t238;
    let t240 = t237 - t239;
    let t241 = -0.01904761904761905 * t240;
    let t242 = t16 * t22;
    let t243 = qd[U] * t242;
    let t244 = t7 * qd[THETA];
    let t245 = t243 + t244;
    let t246 = p.m * t245;
    let t247 = -2.0 * t246;
    let t248 = t19 * t22;
    let t249 = qd[U] * t248;
    let t250 = t10 * qd[THETA];
    let t251 = t249 + t250;
    let t252 = p.m * t251;
    let t253 = -2.0 * t252;
    let t254 = t38 + t204;
    let t255 = t22 * t254;
    let t256 = p.m * t255;
    let t257 = -2.0 * t256;
    let t258 = t13 * t22;
    let t259 = q[U] + t258;
    let t260 = qd[THETA] * t259;
    let t261 = t260 - t25;
    let t262 = p.m * t261;
    let t263 = 2.0 * t262;
    let t264 = q[U] * t198;
    let t265 = 19.09090909090909 * t264;
    let t266 = t265 - t219;
    let t267 = 0.10476190476190476 * t266;
    let t268 = q[U] * t201;
    let t269 = 105.0 * t268;
    let t270 = t237 + t269;
    let t271 = 0.01904761904761905 * t270;
    let t272 = q[U] * t254;
    let t273 = t272 - t260;
    let t274 = p.m * t273;
    let t275 = 2.0 * t274;
    let t276 = qd[Q1] * t214;
    let t277 = qd[Q2] * t233;
    let t278 = qd[U] * t259;
    let t279 = t13 * t25;
    let t280 = t278 + t279;
    let t281 = p.m * t280;
    let t282 = 105.0 * t281;
    let t283 = t282 - t277;
    let t284 = 0.18181818181818182 * t283;
    let t285 = t276 + t284;
    let t286 = -0.10476190476190476 * t285;
    let t287 = p.m * qdd[U];
    let t288 = t16 * t287;
    let t289 = t7 * t288;
    let t290 = t19 * t287;
    let t291 = t7 * t290;
    let t292 = t7 * t35;
    let t293 = t242 + t292;
    let t294 = qdd[U] * t293;
    let t295 = t7 * t19;
    let t296 = t10 * t16;
    let t297 = t295 + t296;
    let t298 = t297 * qdd[Q2];
    let t299 = q[U] * t16;
    let t300 = t7 + t299;
    let t301 = t300 * qdd[THETA];
    let t302 = t16 * qdd[Q1];
    let t303 = t7 * t302;
    let t304 = 2.0 * t303;
    let t305 = t10 * t288;
    let t306 = t10 * t290;
    let t307 = t10 * t35;
    let t308 = t248 + t307;
    let t309 = qdd[U] * t308;
    let t310 = t297 * qdd[Q1];
    let t311 = q[U] * t19;
    let t312 = t10 + t311;
    let t313 = qdd[THETA] * t312;
    let t314 = t19 * qdd[Q2];
    let t315 = t10 * t314;
    let t316 = 2.0 * t315;
    let t317 = t299 - t7;
    let t318 = qdd[THETA] * t317;
    let t319 = t22 * qdd[U];
    let t320 = t7 * qdd[Q1];
    let t321 = t10 * qdd[Q2];
    let t322 = t320 + t321;
    let t323 = 0.5 * t322;
    let t324 = t319 + t323;
    let t325 = t16 * t324;
    let t326 = 2.0 * t325;
    let t327 = t311 - t10;
    let t328 = qdd[THETA] * t327;
    let t329 = t19 * t324;
    let t330 = 2.0 * t329;
    let t331 = t293 * qdd[Q1];
    let t332 = qdd[Q2] * t308;
    let t333 = q[U] * qdd[THETA];
    let t334 = t218 * qdd[THETA];
    let t335 = qdd[U] * t317;
    let t336 = p.m * t335;
    let t337 = t236 * qdd[THETA];
    let t338 = qdd[U] * t327;
    let t339 = p.m * t338;
    let t340 = t300 * qdd[Q1];
    let t341 = qdd[Q2] * t312;
    let t342 = t259 * qdd[THETA];
    let t343 = t35 * qdd[U];
    let t344 = q[U] * t343;
    let t345 = -12.0 * t68;
    let t346 = t345 - t69;
    let t347 = qd[U] * t346;
    let t348 = -2.0 * t74;
    let t349 = t347 + t348;
    let t350 = qd[U] * t349;
    let t351 = t81 + t350;
    let t352 = p.m * t351;
    let t353 = -12.0 * t99;
    let t354 = t353 - t100;
    let t355 = qd[U] * t354;
    let t356 = -2.0 * t105;
    let t357 = t355 + t356;
    let t358 = qd[U] * t357;
    let t359 = t111 + t358;
    let t360 = p.m * t359;
    let t361 = -12.0 * t134;
    let t362 = t361 - t135;
    let t363 = qd[U] * t362;
    let t364 = -2.0 * t138;
    let t365 = t363 + t364;
    let t366 = qd[U] * t365;
    let t367 = t148 + t366;
    let t368 = p.m * t367;
    let t369 = 0.37142857142857144 * t156;
    let t370 = -0.05238095238095238 * t157;
    let t371 = t159 + t370;
    let t372 = t369 + t371;
    let t373 = t155 + t372;
    let t374 = qd[THETA] * t373;
    let t375 = -2.0 * t374;
    let t376 = t163 + t375;
    let t377 = 0.009523809523809525 * t167;
    let t378 = t168 + t377;
    let t379 = -0.05238095238095238 * t166;
    let t380 = t378 + t379;
    let t381 = t165 + t380;
    let t382 = qd[THETA] * t381;
    let t383 = -2.0 * t382;
    let t384 = t172 + t383;
    let t385 = 12.0 * t174;
    let t386 = -6.0 * t176;
    let t387 = t35 + t386;
    let t388 = t385 + t387;
    let t389 = qd[U] * t388;
    let t390 = 2.0 * t179;
    let t391 = t389 + t390;
    let t392 = qd[U] * t391;
    let t393 = -2.0 * t183;
    let t394 = t393 - t151;
    let t395 = t392 + t394;
    let t396 = p.m * t395;
    let t397 = 0.08333333333333333 * t192;
    let t398 = t196 + t397;
    let t399 = p.g * t398;
    let t400 = t304 - t301;
    let t401 = t298 + t400;
    let t402 = t294 + t401;
    let t403 = p.m * t402;
    let t404 = t316 - t313;
    let t405 = t310 + t404;
    let t406 = t309 + t405;
    let t407 = p.m * t406;
    let t408 = t326 - t318;
    let t409 = p.m * t408;
    let t410 = t330 - t328;
    let t411 = p.m * t410;
    let t412 = 2.0 * t319;
    let t413 = t412 - t333;
    let t414 = t35 * t413;
    let t415 = t332 + t414;
    let t416 = t331 + t415;
    let t417 = p.m * t416;
    let t418 = 0.10476190476190476 * t334;
    let t419 = t418 - t336;
    let t420 = -0.01904761904761905 * t337;
    let t421 = t420 - t339;
    let t422 = 2.0 * t342;
    let t423 = t422 - t344;
    let t424 = t423 - t341;
    let t425 = t424 - t340;
    let t426 = p.m * t425;
    out.rhs_position[Q1][Q1] = t53;
    out.rhs_position[Q1][Q2] = t63;
    out.rhs_position[Q1][U] = t352;
    out.rhs_position[Q1][THETA] = t87;
    out.rhs_position[Q2][Q1] = t89;
    out.rhs_position[Q2][Q2] = t98;
    out.rhs_position[Q2][U] = t360;
    out.rhs_position[Q2][THETA] = t117;
    out.rhs_position[U][Q1] = t125;
    out.rhs_position[U][Q2] = t133;
    out.rhs_position[U][U] = t368;
    out.rhs_position[U][THETA] = t153;
    out.rhs_position[THETA][Q1] = t376;
    out.rhs_position[THETA][Q2] = t384;
    out.rhs_position[THETA][U] = t396;
    out.rhs_position[THETA][THETA] = t399;
    out.rhs_velocity[Q1][Q1] = t200;
    out.rhs_velocity[Q1][Q2] = t203;
    out.rhs_velocity[Q1][U] = t209;
    out.rhs_velocity[Q1][THETA] = t223;
    out.rhs_velocity[Q2][Q1] = t225;
    out.rhs_velocity[Q2][Q2] = t227;
    out.rhs_velocity[Q2][U] = t229;
    out.rhs_velocity[Q2][THETA] = t241;
    out.rhs_velocity[U][Q1] = t247;
    out.rhs_velocity[U][Q2] = t253;
    out.rhs_velocity[U][U] = t257;
    out.rhs_velocity[U][THETA] = t263;
    out.rhs_velocity[THETA][Q1] = t267;
    out.rhs_velocity[THETA][Q2] = t271;
    out.rhs_velocity[THETA][U] = t275;
    out.rhs_velocity[THETA][THETA] = t286;
    out.rhs_input[Q1][IN_TAU] = 0.0;
    out.rhs_input[Q1][IN_F] = 0.0;
    out.rhs_input[Q2][IN_TAU] = 0.0;
    out.rhs_input[Q2][IN_F] = 0.0;
    out.rhs_input[U][IN_TAU] = 0.0;
    out.rhs_input[U][IN_F] = 1.0;
    out.rhs_input[THETA][IN_TAU] = 1.0;
    out.rhs_input[THETA][IN_F] = 0.0;
    out.mass_position[Q1][Q1] = t289;
    out.mass_position[Q1][Q2] = t291;
    out.mass_position[Q1][U] = t403;
    out.mass_position[Q1][THETA] = 0.0;
    out.mass_position[Q2][Q1] = t305;
    out.mass_position[Q2][Q2] = t306;
    out.mass_position[Q2][U] = t407;
    out.mass_position[Q2][THETA] = 0.0;
    out.mass_position[U][Q1] = t409;
    out.mass_position[U][Q2] = t411;
    out.mass_position[U][U] = t417;
    out.mass_position[U][THETA] = 0.0;
    out.mass_position[THETA][Q1] = t419;
    out.mass_position[THETA][Q2] = t421;
    out.mass_position[THETA][U] = t426;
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
/// The accelerations `qdd = M^-1 (r - K q)` at one state: M, r and a straight-line `L D L^T` solve for this model's size, skipping the 0 identically zero entries of M's upper triangle (247 operations: 76 adds, 164 multiplies, 5 divides, 2 calls, 6 entries of L). Returns the first pivot that is not positive, leaving `qdd` untouched, when M is not positive definite.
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
    let t14 = t2 * t8;
    let t15 = t3 * t14;
    let t16 = -6.0 * t15;
    let t17 = 0.6666666666666666 - t3;
    let t18 = t3 * t17;
    let t19 = 3.0 * t18;
    let t20 = q[Q1] * t16;
    let t21 = q[Q2] * t19;
    let t22 = t20 + t21;
    let t23 = t7 * qd[Q1];
    let t24 = t10 * qd[Q2];
    let t25 = t23 + t24;
    let t26 = 0.5 - t3;
    let t27 = t2 * t2;
    let t28 = t26 * t27;
    let t29 = -12.0 * t28;
    let t30 = 0.3333333333333333 - t3;
    let t31 = t2 * t30;
    let t32 = 6.0 * t31;
    let t33 = q[Q1] * t29;
    let t34 = q[Q2] * t32;
    let t35 = t33 + t34;
    let t36 = t16 * qd[Q1];
    let t37 = t19 * qd[Q2];
    let t38 = t36 + t37;
    let t39 = t7 * t7;
    let t40 = p.m * t39;
    let t41 = p.l * p.rho_a;
    let t42 = 0.37142857142857144 * t41;
    let t43 = t40 + t42;
    let t44 = t10 * p.m;
    let t45 = t7 * t44;
    let t46 = p.l * p.l;
    let t47 = p.rho_a * t46;
    let t48 = 0.05238095238095238 * t47;
    let t49 = t45 - t48;
    let t50 = t22 * p.m;
    let t51 = t7 * t50;
    let t52 = t7 * p.m;
    let t53 = q[U] * t52;
    let t54 = 0.35 * t47;
    let t55 = t54 - t53;
    let t56 = t10 * t10;
    let t57 = p.m * t56;
    let t58 = p.l * t46;
    let t59 = p.rho_a * t58;
    let t60 = 0.009523809523809525 * t59;
    let t61 = t57 + t60;
    let t62 = t10 * t50;
    let t63 = q[U] * t44;
    let t64 = t22 * t22;
    let t65 = 1.0 + t64;
    let t66 = p.m * t65;
    let t67 = q[U] * t22;
    let t68 = p.l * q[Q2];
    let t69 = 0.09090909090909091 * t68;
    let t70 = q[Q1] - t69;
    let t71 = q[Q2] * t70;
    let t72 = 3.1818181818181817 * p.l;
    let t73 = t71 - t72;
    let t74 = p.l * t73;
    let t75 = q[Q1] * q[Q1];
    let t76 = 3.5454545454545454 * t75;
    let t77 = t74 - t76;
    let t78 = p.l * t77;
    let t79 = p.rho_a * t78;
    let t80 = q[U] * q[U];
    let t81 = t13 * t13;
    let t82 = t80 + t81;
    let t83 = p.m * t82;
    let t84 = t35 * qd[U];
    let t85 = t38 - qd[THETA];
    let t86 = 2.0 * t85;
    let t87 = t84 + t86;
    let t88 = qd[U] * t87;
    let t89 = qd[THETA] * qd[THETA];
    let t90 = t13 * t89;
    let t91 = t0 * p.g;
    let t92 = t90 + t91;
    let t93 = t92 - t88;
    let t94 = p.m * t93;
    let t95 = t7 * t94;
    let t96 = 0.14102564102564102 * t68;
    let t97 = q[Q1] - t96;
    let t98 = t89 * t97;
    let t99 = 1.3461538461538463 * t91;
    let t100 = t98 - t99;
    let t101 = p.l * t100;
    let t102 = p.rho_a * t101;
    let t103 = t2 * q[Q1];
    let t104 = 0.5 * q[Q2];
    let t105 = t103 - t104;
    let t106 = t105 * p.ei;
    let t107 = t27 * t106;
    let t108 = 32.30769230769231 * t107;
    let t109 = t108 - t102;
    let t110 = 0.37142857142857144 * t109;
    let t111 = t95 - t110;
    let t112 = t10 * t94;
    let t113 = 0.18181818181818182 * t68;
    let t114 = q[Q1] - t113;
    let t115 = t89 * t114;
    let t116 = 1.5909090909090908 * t91;
    let t117 = t115 - t116;
    let t118 = t46 * t117;
    let t119 = p.rho_a * t118;
    let t120 = 0.6666666666666666 * q[Q2];
    let t121 = t103 - t120;
    let t122 = p.ei * t121;
    let t123 = t2 * t122;
    let t124 = 114.54545454545455 * t123;
    let t125 = t124 - t119;
    let t126 = 0.05238095238095238 * t125;
    let t127 = t112 + t126;
    let t128 = 2.0 * t38;
    let t129 = t84 + t128;
    let t130 = qd[U] * t129;
    let t131 = t92 - t130;
    let t132 = t22 * t131;
    let t133 = q[U] * qd[THETA];
    let t134 = 2.0 * t25;
    let t135 = t133 - t134;
    let t136 = qd[THETA] * t135;
    let t137 = p.g * t1;
    let t138 = t136 - t137;
    let t139 = t132 + t138;
    let t140 = p.m * t139;
    let t141 = t140 + inputs[IN_F];
    let t142 = qd[Q2] * t114;
    let t143 = q[Q2] * qd[Q1];
    let t144 = t142 + t143;
    let t145 = p.l * t144;
    let t146 = q[Q1] * qd[Q1];
    let t147 = 7.090909090909091 * t146;
    let t148 = t147 - t145;
    let t149 = p.l * t148;
    let t150 = p.rho_a * t149;
    let t151 = t13 * t22;
    let t152 = q[U] + t151;
    let t153 = qd[U] * t152;
    let t154 = t13 * t25;
    let t155 = t153 + t154;
    let t156 = p.m * t155;
    let t157 = 19.09090909090909 * t156;
    let t158 = t150 + t157;
    let t159 = qd[THETA] * t158;
    let t160 = q[Q2] * t1;
    let t161 = 6.0 * t0;
    let t162 = t160 + t161;
    let t163 = p.l * t162;
    let t164 = q[Q1] * t1;
    let t165 = 6.0 * t164;
    let t166 = t165 - t163;
    let t167 = p.l * t166;
    let t168 = p.rho_a * t167;
    let t169 = q[U] * t0;
    let t170 = t13 * t1;
    let t171 = t169 + t170;
    let t172 = p.m * t171;
    let t173 = p.m * t129;
    let t174 = q[U] * t173;
    let t175 = qd[U] * t174;
    let t176 = t175 + inputs[IN_TAU];
    let t177 = -0.05 * t59;
    let t178 = t177 - t63;
    let t179 = t13 - t67;
    let t180 = p.m * t179;
    let t181 = -0.10476190476190476 * t79;
    let t182 = t83 + t181;
    let t183 = 0.08333333333333333 * t168;
    let t184 = t183 - t172;
    let t185 = p.g * t184;
    let t186 = t176 + t185;
    let t187 = -0.10476190476190476 * t159;
    let t188 = t186 + t187;
    let t189 = 1.0 / t43;
    let t190 = t49 * t189;
    let t191 = t51 * t189;
    let t192 = t55 * t189;
    let t193 = t49 * t190;
    let t194 = t61 - t193;
    let t195 = 1.0 / t194;
    let t196 = t49 * t191;
    let t197 = t62 - t196;
    let t198 = t195 * t197;
    let t199 = t49 * t192;
    let t200 = t178 - t199;
    let t201 = t195 * t200;
    let t202 = t51 * t191;
    let t203 = t66 - t202;
    let t204 = t197 * t198;
    let t205 = t203 - t204;
    let t206 = 1.0 / t205;
    let t207 = t51 * t192;
    let t208 = t180 - t207;
    let t209 = t197 * t201;
    let t210 = t208 - t209;
    let t211 = t206 * t210;
    let t212 = t55 * t192;
    let t213 = t182 - t212;
    let t214 = t200 * t201;
    let t215 = t213 - t214;
    let t216 = t210 * t211;
    let t217 = t215 - t216;
    let t218 = 1.0 / t217;
    let t219 = t111 * t190;
    let t220 = t127 - t219;
    let t221 = t111 * t191;
    let t222 = t141 - t221;
    let t223 = t198 * t220;
    let t224 = t222 - t223;
    let t225 = t111 * t192;
    let t226 = t188 - t225;
    let t227 = t201 * t220;
    let t228 = t226 - t227;
    let t229 = t211 * t224;
    let t230 = t228 - t229;
    let t231 = t218 * t230;
    let t232 = t206 * t224;
    let t233 = t211 * t231;
    let t234 = t232 - t233;
    let t235 = t195 * t220;
    let t236 = t198 * t234;
    let t237 = t235 - t236;
    let t238 = t201 * t231;
    let t239 = t237 - t238;
    let t240 = t111 * t189;
    let t241 = t190 * t239;
    let t242 = t240 - t241;
    let t243 = t191 * t234;
    let t244 = t242 - t243;
    let t245 = t192 * t231;
    let t246 = t244 - t245;
    if !(t43 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: Q1,
            value: t43,
        });
    }
    if !(t194 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: Q2,
            value: t194,
        });
    }
    if !(t205 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: U,
            value: t205,
        });
    }
    if !(t217 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: THETA,
            value: t217,
        });
    }
    qdd[Q1] = t246;
    qdd[Q2] = t239;
    qdd[U] = t234;
    qdd[THETA] = t231;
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
