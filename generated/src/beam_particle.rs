// @generated from model/beam_particle.flex by flexlink generate; do not edit.
// eval: 29 outputs, 232 temporaries, 70 adds, 159 multiplies, 1 divides, 2 calls
// mass_and_rhs: 14 outputs, 164 temporaries, 50 adds, 111 multiplies, 1 divides, 2 calls
// mass_matrix: 10 outputs, 66 temporaries, 17 adds, 48 multiplies, 1 divides, 0 calls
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
/// Evaluates M, K, r, T, V, the dissipated power and the outputs at one state, sharing every temporary (232 operations: 70 adds, 159 multiplies, 1 divides, 2 calls).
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
    let t5 = -2.0 * t3;
    let t6 = t3 * t4;
    let t7 = t5 * t6;
    let t8 = 1.0 - t3;
    let t9 = t3 * t8;
    let t10 = q[U] * t9;
    let t11 = q[Q1] * t7;
    let t12 = q[Q2] * t10;
    let t13 = t11 + t12;
    let t14 = -6.0 * t2;
    let t15 = t9 * t14;
    let t16 = 0.6666666666666666 - t3;
    let t17 = 3.0 * t3;
    let t18 = t16 * t17;
    let t19 = q[Q1] * t15;
    let t20 = q[Q2] * t18;
    let t21 = t19 + t20;
    let t22 = qd[Q1] * t7;
    let t23 = qd[Q2] * t10;
    let t24 = t22 + t23;
    let t25 = 0.5 - t3;
    let t26 = t2 * t2;
    let t27 = 0.3333333333333333 - t3;
    let t28 = -12.0 * q[Q1];
    let t29 = t26 * t28;
    let t30 = t25 * t29;
    let t31 = 6.0 * q[Q2];
    let t32 = t2 * t31;
    let t33 = t27 * t32;
    let t34 = t30 + t33;
    let t35 = qd[Q1] * t15;
    let t36 = qd[Q2] * t18;
    let t37 = t35 + t36;
    let t38 = p.m * t7;
    let t39 = t7 * t38;
    let t40 = p.l * p.rho_a;
    let t41 = 0.37142857142857144 * t40;
    let t42 = t39 + t41;
    let t43 = p.m * t10;
    let t44 = t7 * t43;
    let t45 = p.l * p.l;
    let t46 = p.rho_a * t45;
    let t47 = 0.05238095238095238 * t46;
    let t48 = t44 - t47;
    let t49 = p.m * t21;
    let t50 = t7 * t49;
    let t51 = q[U] * p.m;
    let t52 = t7 * t51;
    let t53 = 0.35 * t46;
    let t54 = t53 - t52;
    let t55 = t10 * t43;
    let t56 = p.l * t46;
    let t57 = 0.009523809523809525 * t56;
    let t58 = t55 + t57;
    let t59 = t10 * t49;
    let t60 = q[U] * t43;
    let t61 = t21 * t21;
    let t62 = 1.0 + t61;
    let t63 = p.m * t62;
    let t64 = q[U] * t21;
    let t65 = t64 - t13;
    let t66 = p.m * t65;
    let t67 = -t66;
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
    let t78 = t40 * t77;
    let t79 = q[U] * q[U];
    let t80 = t13 * t13;
    let t81 = t79 + t80;
    let t82 = 9.545454545454545 * p.m;
    let t83 = t81 * t82;
    let t84 = t83 - t78;
    let t85 = 0.10476190476190476 * t84;
    let t86 = p.ei * t2;
    let t87 = 12.0 * t26;
    let t88 = t86 * t87;
    let t89 = -6.0 * p.ei;
    let t90 = t26 * t89;
    let t91 = 4.0 * t86;
    let t92 = qd[U] * t34;
    let t93 = t37 - qd[THETA];
    let t94 = 2.0 * t93;
    let t95 = t92 + t94;
    let t96 = qd[U] * t95;
    let t97 = qd[THETA] * qd[THETA];
    let t98 = t13 * t97;
    let t99 = t0 * p.g;
    let t100 = t98 + t99;
    let t101 = t100 - t96;
    let t102 = p.m * t101;
    let t103 = t7 * t102;
    let t104 = 0.14102564102564102 * t68;
    let t105 = q[Q1] - t104;
    let t106 = t97 * t105;
    let t107 = 1.3461538461538463 * t99;
    let t108 = t106 - t107;
    let t109 = t41 * t108;
    let t110 = t103 + t109;
    let t111 = t10 * t102;
    let t112 = 0.18181818181818182 * t68;
    let t113 = q[Q1] - t112;
    let t114 = t97 * t113;
    let t115 = 1.5909090909090908 * t99;
    let t116 = t114 - t115;
    let t117 = t47 * t116;
    let t118 = t111 - t117;
    let t119 = 2.0 * t37;
    let t120 = t92 + t119;
    let t121 = qd[U] * t120;
    let t122 = t100 - t121;
    let t123 = t21 * t122;
    let t124 = q[U] * qd[THETA];
    let t125 = 2.0 * t24;
    let t126 = t124 - t125;
    let t127 = qd[THETA] * t126;
    let t128 = p.g * t1;
    let t129 = t127 - t128;
    let t130 = t123 + t129;
    let t131 = p.m * t130;
    let t132 = inputs[IN_F] + t131;
    let t133 = qd[Q2] * t113;
    let t134 = q[Q2] * qd[Q1];
    let t135 = t133 + t134;
    let t136 = p.l * t135;
    let t137 = q[Q1] * qd[Q1];
    let t138 = 7.090909090909091 * t137;
    let t139 = t138 - t136;
    let t140 = t40 * t139;
    let t141 = t13 * t21;
    let t142 = q[U] + t141;
    let t143 = qd[U] * t142;
    let t144 = t13 * t24;
    let t145 = t143 + t144;
    let t146 = 19.09090909090909 * p.m;
    let t147 = t145 * t146;
    let t148 = t140 + t147;
    let t149 = q[Q2] * t1;
    let t150 = 6.0 * t0;
    let t151 = t149 + t150;
    let t152 = p.l * t151;
    let t153 = 6.0 * t1;
    let t154 = q[Q1] * t153;
    let t155 = t154 - t152;
    let t156 = q[U] * t0;
    let t157 = t1 * t13;
    let t158 = t156 + t157;
    let t159 = p.m * t158;
    let t160 = t51 * t121;
    let t161 = qd[THETA] * t84;
    let t162 = qd[U] * t65;
    let t163 = q[U] * t24;
    let t164 = t162 + t163;
    let t165 = p.m * t164;
    let t166 = p.l * qd[Q2];
    let t167 = 0.14285714285714285 * t166;
    let t168 = qd[Q1] - t167;
    let t169 = t53 * t168;
    let t170 = t165 - t169;
    let t171 = 19.09090909090909 * t170;
    let t172 = t171 - t161;
    let t173 = qd[THETA] * t172;
    let t174 = qd[U] * t62;
    let t175 = t21 * t125;
    let t176 = t174 + t175;
    let t177 = qd[U] * t176;
    let t178 = t24 * t24;
    let t179 = t177 + t178;
    let t180 = q[Q2] * t0;
    let t181 = t180 - t153;
    let t182 = p.l * t181;
    let t183 = q[Q1] * t150;
    let t184 = t183 - t182;
    let t185 = q[U] * t1;
    let t186 = t0 * t13;
    let t187 = t185 - t186;
    let t188 = p.m * t187;
    let t189 = q[Q1] * t2;
    let t190 = t189 - q[Q2];
    let t191 = t189 * t190;
    let t192 = q[Q2] * q[Q2];
    let t193 = 0.3333333333333333 * t192;
    let t194 = t191 + t193;
    let t195 = q[Q1] * t4;
    let t196 = q[U] * q[Q2];
    let t197 = 0.5 * t196;
    let t198 = t195 + t197;
    let t199 = t3 * t198;
    let t200 = t199 - t197;
    let t201 = 2.0 * t3;
    let t202 = t200 * t201;
    let t203 = -0.05 * t56;
    let t204 = t203 - t60;
    let t205 = 0.08333333333333333 * t40;
    let t206 = t155 * t205;
    let t207 = t206 - t159;
    let t208 = p.g * t207;
    let t209 = -0.10476190476190476 * qd[THETA];
    let t210 = t148 * t209;
    let t211 = inputs[IN_TAU] + t160;
    let t212 = t208 + t211;
    let t213 = t210 + t212;
    let t214 = t82 * t179;
    let t215 = 3.5454545454545454 * qd[Q1];
    let t216 = t215 - t166;
    let t217 = qd[Q1] * t216;
    let t218 = qd[Q2] * qd[Q2];
    let t219 = 0.09090909090909091 * t45;
    let t220 = t218 * t219;
    let t221 = t217 + t220;
    let t222 = t40 * t221;
    let t223 = t214 + t222;
    let t224 = t173 - t223;
    let t225 = -0.05238095238095238 * t224;
    let t226 = t184 * t205;
    let t227 = t188 + t226;
    let t228 = p.g * t227;
    let t229 = 6.0 * t86;
    let t230 = t194 * t229;
    let t231 = t228 + t230;
    out.mass[Q1][Q1] = t42;
    out.mass[Q1][Q2] = t48;
    out.mass[Q2][Q1] = t48;
    out.mass[Q1][U] = t50;
    out.mass[U][Q1] = t50;
    out.mass[Q1][THETA] = t54;
    out.mass[THETA][Q1] = t54;
    out.mass[Q2][Q2] = t58;
    out.mass[Q2][U] = t59;
    out.mass[U][Q2] = t59;
    out.mass[Q2][THETA] = t204;
    out.mass[THETA][Q2] = t204;
    out.mass[U][U] = t63;
    out.mass[U][THETA] = t67;
    out.mass[THETA][U] = t67;
    out.mass[THETA][THETA] = t85;
    out.stiffness[Q1][Q1] = t88;
    out.stiffness[Q1][Q2] = t90;
    out.stiffness[Q2][Q1] = t90;
    out.stiffness[Q1][U] = 0.0;
    out.stiffness[U][Q1] = 0.0;
    out.stiffness[Q1][THETA] = 0.0;
    out.stiffness[THETA][Q1] = 0.0;
    out.stiffness[Q2][Q2] = t91;
    out.stiffness[Q2][U] = 0.0;
    out.stiffness[U][Q2] = 0.0;
    out.stiffness[Q2][THETA] = 0.0;
    out.stiffness[THETA][Q2] = 0.0;
    out.stiffness[U][U] = 0.0;
    out.stiffness[U][THETA] = 0.0;
    out.stiffness[THETA][U] = 0.0;
    out.stiffness[THETA][THETA] = 0.0;
    out.rhs[Q1] = t110;
    out.rhs[Q2] = t118;
    out.rhs[U] = t132;
    out.rhs[THETA] = t213;
    out.kinetic = t225;
    out.potential = t231;
    out.dissipated_power = 0.0;
    out.outputs[OUT_TIP_DEFLECTION] = q[Q1];
    out.outputs[OUT_PARTICLE_DEFLECTION] = t202;
}
/// Evaluates M(q) and r(q, q', inputs) alone, what a time step needs besides the constant K (164 operations: 50 adds, 111 multiplies, 1 divides, 2 calls).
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
    let t5 = -2.0 * t3;
    let t6 = t3 * t4;
    let t7 = t5 * t6;
    let t8 = 1.0 - t3;
    let t9 = t3 * t8;
    let t10 = q[U] * t9;
    let t11 = q[Q1] * t7;
    let t12 = q[Q2] * t10;
    let t13 = t11 + t12;
    let t14 = -6.0 * t2;
    let t15 = t9 * t14;
    let t16 = 0.6666666666666666 - t3;
    let t17 = 3.0 * t3;
    let t18 = t16 * t17;
    let t19 = q[Q1] * t15;
    let t20 = q[Q2] * t18;
    let t21 = t19 + t20;
    let t22 = qd[Q1] * t7;
    let t23 = qd[Q2] * t10;
    let t24 = t22 + t23;
    let t25 = 0.5 - t3;
    let t26 = 0.3333333333333333 - t3;
    let t27 = -12.0 * q[Q1];
    let t28 = t2 * t27;
    let t29 = t2 * t28;
    let t30 = t25 * t29;
    let t31 = 6.0 * q[Q2];
    let t32 = t2 * t31;
    let t33 = t26 * t32;
    let t34 = t30 + t33;
    let t35 = qd[Q1] * t15;
    let t36 = qd[Q2] * t18;
    let t37 = t35 + t36;
    let t38 = p.m * t7;
    let t39 = t7 * t38;
    let t40 = p.l * p.rho_a;
    let t41 = 0.37142857142857144 * t40;
    let t42 = t39 + t41;
    let t43 = p.m * t10;
    let t44 = t7 * t43;
    let t45 = p.l * p.l;
    let t46 = p.rho_a * t45;
    let t47 = 0.05238095238095238 * t46;
    let t48 = t44 - t47;
    let t49 = p.m * t21;
    let t50 = t7 * t49;
    let t51 = q[U] * p.m;
    let t52 = t7 * t51;
    let t53 = 0.35 * t46;
    let t54 = t53 - t52;
    let t55 = t10 * t43;
    let t56 = p.l * t46;
    let t57 = 0.009523809523809525 * t56;
    let t58 = t55 + t57;
    let t59 = t10 * t49;
    let t60 = q[U] * t43;
    let t61 = t21 * t21;
    let t62 = 1.0 + t61;
    let t63 = p.m * t62;
    let t64 = q[U] * t21;
    let t65 = p.l * q[Q2];
    let t66 = 0.09090909090909091 * t65;
    let t67 = q[Q1] - t66;
    let t68 = q[Q2] * t67;
    let t69 = 3.1818181818181817 * p.l;
    let t70 = t68 - t69;
    let t71 = p.l * t70;
    let t72 = q[Q1] * q[Q1];
    let t73 = 3.5454545454545454 * t72;
    let t74 = t71 - t73;
    let t75 = q[U] * q[U];
    let t76 = t13 * t13;
    let t77 = t75 + t76;
    let t78 = p.m * t77;
    let t79 = qd[U] * t34;
    let t80 = t37 - qd[THETA];
    let t81 = 2.0 * t80;
    let t82 = t79 + t81;
    let t83 = qd[U] * t82;
    let t84 = qd[THETA] * qd[THETA];
    let t85 = t13 * t84;
    let t86 = t0 * p.g;
    let t87 = t85 + t86;
    let t88 = t87 - t83;
    let t89 = p.m * t88;
    let t90 = t7 * t89;
    let t91 = 0.14102564102564102 * t65;
    let t92 = q[Q1] - t91;
    let t93 = t84 * t92;
    let t94 = 1.3461538461538463 * t86;
    let t95 = t93 - t94;
    let t96 = t41 * t95;
    let t97 = t90 + t96;
    let t98 = t10 * t89;
    let t99 = 0.18181818181818182 * t65;
    let t100 = q[Q1] - t99;
    let t101 = t84 * t100;
    let t102 = 1.5909090909090908 * t86;
    let t103 = t101 - t102;
    let t104 = t47 * t103;
    let t105 = t98 - t104;
    let t106 = 2.0 * t37;
    let t107 = t79 + t106;
    let t108 = qd[U] * t107;
    let t109 = t87 - t108;
    let t110 = t21 * t109;
    let t111 = q[U] * qd[THETA];
    let t112 = 2.0 * t24;
    let t113 = t111 - t112;
    let t114 = qd[THETA] * t113;
    let t115 = p.g * t1;
    let t116 = t114 - t115;
    let t117 = t110 + t116;
    let t118 = p.m * t117;
    let t119 = inputs[IN_F] + t118;
    let t120 = qd[Q2] * t100;
    let t121 = q[Q2] * qd[Q1];
    let t122 = t120 + t121;
    let t123 = p.l * t122;
    let t124 = q[Q1] * qd[Q1];
    let t125 = 7.090909090909091 * t124;
    let t126 = t125 - t123;
    let t127 = t40 * t126;
    let t128 = t13 * t21;
    let t129 = q[U] + t128;
    let t130 = qd[U] * t129;
    let t131 = t13 * t24;
    let t132 = t130 + t131;
    let t133 = 19.09090909090909 * p.m;
    let t134 = t132 * t133;
    let t135 = t127 + t134;
    let t136 = q[Q2] * t1;
    let t137 = 6.0 * t0;
    let t138 = t136 + t137;
    let t139 = p.l * t138;
    let t140 = 6.0 * q[Q1];
    let t141 = t1 * t140;
    let t142 = t141 - t139;
    let t143 = q[U] * t0;
    let t144 = t1 * t13;
    let t145 = t143 + t144;
    let t146 = p.m * t145;
    let t147 = t51 * t108;
    let t148 = -0.05 * t56;
    let t149 = t148 - t60;
    let t150 = t13 - t64;
    let t151 = p.m * t150;
    let t152 = -0.10476190476190476 * t40;
    let t153 = t74 * t152;
    let t154 = t78 + t153;
    let t155 = 0.08333333333333333 * t40;
    let t156 = t142 * t155;
    let t157 = t156 - t146;
    let t158 = p.g * t157;
    let t159 = -0.10476190476190476 * qd[THETA];
    let t160 = t135 * t159;
    let t161 = inputs[IN_TAU] + t147;
    let t162 = t158 + t161;
    let t163 = t160 + t162;
    mass[Q1][Q1] = t42;
    mass[Q1][Q2] = t48;
    mass[Q2][Q1] = t48;
    mass[Q1][U] = t50;
    mass[U][Q1] = t50;
    mass[Q1][THETA] = t54;
    mass[THETA][Q1] = t54;
    mass[Q2][Q2] = t58;
    mass[Q2][U] = t59;
    mass[U][Q2] = t59;
    mass[Q2][THETA] = t149;
    mass[THETA][Q2] = t149;
    mass[U][U] = t63;
    mass[U][THETA] = t151;
    mass[THETA][U] = t151;
    mass[THETA][THETA] = t154;
    rhs[Q1] = t97;
    rhs[Q2] = t105;
    rhs[U] = t119;
    rhs[THETA] = t163;
}
/// Evaluates the mass matrix M(q) alone (66 operations: 17 adds, 48 multiplies, 1 divides, 0 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn mass_matrix(p: &Params, q: &[f64; N], out: &mut [[f64; N]; N]) {
    let t0 = 1.0 / p.l;
    let t1 = q[U] * t0;
    let t2 = 1.5 - t1;
    let t3 = -2.0 * t1;
    let t4 = t1 * t2;
    let t5 = t3 * t4;
    let t6 = 1.0 - t1;
    let t7 = t1 * t6;
    let t8 = q[U] * t7;
    let t9 = q[Q1] * t5;
    let t10 = q[Q2] * t8;
    let t11 = t9 + t10;
    let t12 = 0.6666666666666666 - t1;
    let t13 = -6.0 * q[Q1];
    let t14 = t0 * t13;
    let t15 = t7 * t14;
    let t16 = 3.0 * q[Q2];
    let t17 = t1 * t16;
    let t18 = t12 * t17;
    let t19 = t15 + t18;
    let t20 = p.m * t5;
    let t21 = t5 * t20;
    let t22 = p.l * p.rho_a;
    let t23 = 0.37142857142857144 * t22;
    let t24 = t21 + t23;
    let t25 = p.m * t8;
    let t26 = t5 * t25;
    let t27 = p.l * p.l;
    let t28 = p.rho_a * t27;
    let t29 = 0.05238095238095238 * t28;
    let t30 = t26 - t29;
    let t31 = p.m * t19;
    let t32 = t5 * t31;
    let t33 = q[U] * p.m;
    let t34 = t5 * t33;
    let t35 = 0.35 * t28;
    let t36 = t35 - t34;
    let t37 = t8 * t25;
    let t38 = p.l * t28;
    let t39 = 0.009523809523809525 * t38;
    let t40 = t37 + t39;
    let t41 = t8 * t31;
    let t42 = q[U] * t25;
    let t43 = t19 * t19;
    let t44 = 1.0 + t43;
    let t45 = p.m * t44;
    let t46 = q[U] * t19;
    let t47 = p.l * q[Q2];
    let t48 = 0.28205128205128205 * t47;
    let t49 = q[Q1] - t48;
    let t50 = q[U] * t33;
    let t51 = p.m * t11;
    let t52 = t11 * t51;
    let t53 = 0.3333333333333333 * t38;
    let t54 = -0.05 * t38;
    let t55 = t54 - t42;
    let t56 = t11 - t46;
    let t57 = p.m * t56;
    let t58 = q[Q1] * t23;
    let t59 = t49 * t58;
    let t60 = q[Q2] * q[Q2];
    let t61 = t39 * t60;
    let t62 = t50 + t53;
    let t63 = t59 + t61;
    let t64 = t62 + t63;
    let t65 = t52 + t64;
    out[Q1][Q1] = t24;
    out[Q1][Q2] = t30;
    out[Q2][Q1] = t30;
    out[Q1][U] = t32;
    out[U][Q1] = t32;
    out[Q1][THETA] = t36;
    out[THETA][Q1] = t36;
    out[Q2][Q2] = t40;
    out[Q2][U] = t41;
    out[U][Q2] = t41;
    out[Q2][THETA] = t55;
    out[THETA][Q2] = t55;
    out[U][U] = t45;
    out[U][THETA] = t57;
    out[THETA][U] = t57;
    out[THETA][THETA] = t65;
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
/// Evaluates the exact derivatives `dr/dq`, `dr/dq'`, `dr/du` and `(dM/dq) qdd` at one state and acceleration `qdd`, what Newton's method and linearization need (388 operations: 118 adds, 267 multiplies, 1 divides, 2 calls).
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
    let t5 = -2.0 * t3;
    let t6 = t3 * t4;
    let t7 = t5 * t6;
    let t8 = 1.0 - t3;
    let t9 = t3 * t8;
    let t10 = q[U] * t9;
    let t11 = q[Q1] * t7;
    let t12 = q[Q2] * t10;
    let t13 = t11 + t12;
    let t14 = -6.0 * t2;
    let t15 = t9 * t14;
    let t16 = 0.6666666666666666 - t3;
    let t17 = 3.0 * t3;
    let t18 = t16 * t17;
    let t19 = q[Q1] * t15;
    let t20 = q[Q2] * t18;
    let t21 = t19 + t20;
    let t22 = qd[Q1] * t7;
    let t23 = qd[Q2] * t10;
    let t24 = t22 + t23;
    let t25 = 0.5 - t3;
    let t26 = t2 * t2;
    let t27 = -12.0 * t26;
    let t28 = t25 * t27;
    let t29 = 0.3333333333333333 - t3;
    let t30 = 6.0 * t2;
    let t31 = t29 * t30;
    let t32 = q[Q1] * t28;
    let t33 = q[Q2] * t31;
    let t34 = t32 + t33;
    let t35 = qd[Q1] * t15;
    let t36 = qd[Q2] * t18;
    let t37 = t35 + t36;
    let t38 = qd[Q1] * t28;
    let t39 = qd[Q2] * t31;
    let t40 = t38 + t39;
    let t41 = p.m * t7;
    let t42 = t7 * t41;
    let t43 = p.l * p.rho_a;
    let t44 = 0.37142857142857144 * t43;
    let t45 = t42 + t44;
    let t46 = qd[THETA] * qd[THETA];
    let t47 = t45 * t46;
    let t48 = qd[U] * qd[U];
    let t49 = p.m * t48;
    let t50 = t28 * t49;
    let t51 = t7 * t50;
    let t52 = t47 - t51;
    let t53 = t10 * t41;
    let t54 = p.l * p.l;
    let t55 = p.rho_a * t54;
    let t56 = 0.05238095238095238 * t55;
    let t57 = t53 - t56;
    let t58 = t46 * t57;
    let t59 = t31 * t49;
    let t60 = t7 * t59;
    let t61 = t58 - t60;
    let t62 = q[Q1] * t2;
    let t63 = 0.5 * q[Q2];
    let t64 = t62 - t63;
    let t65 = t26 * t64;
    let t66 = t15 * t34;
    let t67 = qd[THETA] * t15;
    let t68 = t7 * t40;
    let t69 = t15 * t37;
    let t70 = t68 - t67;
    let t71 = t69 + t70;
    let t72 = t7 * t21;
    let t73 = t13 * t15;
    let t74 = t72 + t73;
    let t75 = t46 * t74;
    let t76 = t0 * p.g;
    let t77 = t15 * t76;
    let t78 = t75 + t77;
    let t79 = 0.5 * t43;
    let t80 = t41 - t79;
    let t81 = p.g * t1;
    let t82 = t80 * t81;
    let t83 = -t82;
    let t84 = t10 * t50;
    let t85 = t58 - t84;
    let t86 = p.m * t10;
    let t87 = t10 * t86;
    let t88 = t43 * t54;
    let t89 = 0.009523809523809525 * t88;
    let t90 = t87 + t89;
    let t91 = t46 * t90;
    let t92 = t10 * t59;
    let t93 = t91 - t92;
    let t94 = t18 * t34;
    let t95 = qd[THETA] * t18;
    let t96 = t10 * t40;
    let t97 = t18 * t37;
    let t98 = t96 - t95;
    let t99 = t97 + t98;
    let t100 = t10 * t21;
    let t101 = t13 * t18;
    let t102 = t100 + t101;
    let t103 = t46 * t102;
    let t104 = t18 * t76;
    let t105 = t103 + t104;
    let t106 = 0.08333333333333333 * t55;
    let t107 = t86 + t106;
    let t108 = t81 * t107;
    let t109 = -t108;
    let t110 = t21 * t28;
    let t111 = t66 + t110;
    let t112 = qd[U] * t111;
    let t113 = 2.0 * t69;
    let t114 = t112 + t113;
    let t115 = qd[U] * t114;
    let t116 = t78 - t115;
    let t117 = p.m * t116;
    let t118 = t21 * t31;
    let t119 = t94 + t118;
    let t120 = qd[U] * t119;
    let t121 = 2.0 * t97;
    let t122 = t120 + t121;
    let t123 = qd[U] * t122;
    let t124 = t105 - t123;
    let t125 = p.m * t124;
    let t126 = t34 * t34;
    let t127 = t21 * t40;
    let t128 = t34 * t37;
    let t129 = t127 + t128;
    let t130 = t21 * t21;
    let t131 = t13 * t34;
    let t132 = 1.0 + t130;
    let t133 = t131 + t132;
    let t134 = qd[THETA] * t133;
    let t135 = 2.0 * t37;
    let t136 = t134 - t135;
    let t137 = qd[THETA] * t136;
    let t138 = t34 * t76;
    let t139 = t1 * t21;
    let t140 = t0 + t139;
    let t141 = p.g * t140;
    let t142 = p.m * t141;
    let t143 = -t142;
    let t144 = p.m * qd[U];
    let t145 = t74 * t144;
    let t146 = p.m * t24;
    let t147 = t7 * t146;
    let t148 = q[U] * t50;
    let t149 = t102 * t144;
    let t150 = t10 * t146;
    let t151 = q[U] * t59;
    let t152 = q[U] * t40;
    let t153 = t37 + t152;
    let t154 = t153 - t134;
    let t155 = t21 * t24;
    let t156 = t13 * t37;
    let t157 = t155 + t156;
    let t158 = q[Q2] * t0;
    let t159 = 6.0 * t1;
    let t160 = t158 - t159;
    let t161 = p.l * t160;
    let t162 = 6.0 * q[Q1];
    let t163 = t0 * t162;
    let t164 = t163 - t161;
    let t165 = q[U] * t1;
    let t166 = t0 * t13;
    let t167 = t165 - t166;
    let t168 = p.m * t167;
    let t169 = t15 * t144;
    let t170 = -2.0 * t7;
    let t171 = t169 * t170;
    let t172 = t18 * t144;
    let t173 = t170 * t172;
    let t174 = qd[U] * t34;
    let t175 = t37 + t174;
    let t176 = t175 - qd[THETA];
    let t177 = p.m * t176;
    let t178 = t170 * t177;
    let t179 = p.l * q[Q2];
    let t180 = 7.090909090909091 * q[Q1];
    let t181 = t180 - t179;
    let t182 = t43 * t181;
    let t183 = p.m * t13;
    let t184 = 19.09090909090909 * t7;
    let t185 = t183 * t184;
    let t186 = t182 + t185;
    let t187 = qd[THETA] * t186;
    let t188 = t144 * t184;
    let t189 = t187 + t188;
    let t190 = 0.10476190476190476 * t189;
    let t191 = -2.0 * t10;
    let t192 = t169 * t191;
    let t193 = t172 * t191;
    let t194 = t177 * t191;
    let t195 = 5.5 * q[Q1];
    let t196 = t195 - t179;
    let t197 = t55 * t196;
    let t198 = 105.0 * t10;
    let t199 = t183 * t198;
    let t200 = t197 - t199;
    let t201 = qd[THETA] * t200;
    let t202 = t144 * t198;
    let t203 = t201 - t202;
    let t204 = -0.01904761904761905 * t203;
    let t205 = t15 * t21;
    let t206 = qd[U] * t205;
    let t207 = qd[THETA] * t7;
    let t208 = t206 + t207;
    let t209 = -2.0 * p.m;
    let t210 = t208 * t209;
    let t211 = t18 * t21;
    let t212 = qd[U] * t211;
    let t213 = qd[THETA] * t10;
    let t214 = t212 + t213;
    let t215 = t209 * t214;
    let t216 = t21 * t209;
    let t217 = t175 * t216;
    let t218 = t13 * t21;
    let t219 = q[U] + t218;
    let t220 = qd[THETA] * t219;
    let t221 = t220 - t24;
    let t222 = 2.0 * p.m;
    let t223 = t221 * t222;
    let t224 = 19.09090909090909 * q[U];
    let t225 = t169 * t224;
    let t226 = t225 - t187;
    let t227 = 0.10476190476190476 * t226;
    let t228 = 105.0 * q[U];
    let t229 = t172 * t228;
    let t230 = t201 + t229;
    let t231 = 0.01904761904761905 * t230;
    let t232 = q[U] * t175;
    let t233 = t232 - t220;
    let t234 = t222 * t233;
    let t235 = qd[Q1] * t182;
    let t236 = qd[Q2] * t197;
    let t237 = qd[U] * t219;
    let t238 = t13 * t24;
    let t239 = t237 + t238;
    let t240 = 105.0 * p.m;
    let t241 = t239 * t240;
    let t242 = t241 - t236;
    let t243 = 0.18181818181818182 * t242;
    let t244 = t235 + t243;
    let t245 = -0.10476190476190476 * t244;
    let t246 = p.m * qdd[U];
    let t247 = t15 * t246;
    let t248 = t7 * t247;
    let t249 = t18 * t246;
    let t250 = t7 * t249;
    let t251 = t7 * t34;
    let t252 = t205 + t251;
    let t253 = qdd[U] * t252;
    let t254 = t7 * t18;
    let t255 = t10 * t15;
    let t256 = t254 + t255;
    let t257 = qdd[Q2] * t256;
    let t258 = q[U] * t15;
    let t259 = t7 + t258;
    let t260 = qdd[THETA] * t259;
    let t261 = 2.0 * t15;
    let t262 = qdd[Q1] * t7;
    let t263 = t261 * t262;
    let t264 = t10 * t247;
    let t265 = t10 * t249;
    let t266 = t10 * t34;
    let t267 = t211 + t266;
    let t268 = qdd[U] * t267;
    let t269 = qdd[Q1] * t256;
    let t270 = q[U] * t18;
    let t271 = t10 + t270;
    let t272 = qdd[THETA] * t271;
    let t273 = 2.0 * t18;
    let t274 = qdd[Q2] * t10;
    let t275 = t273 * t274;
    let t276 = t258 - t7;
    let t277 = qdd[THETA] * t276;
    let t278 = qdd[U] * t21;
    let t279 = t262 + t274;
    let t280 = 0.5 * t279;
    let t281 = t278 + t280;
    let t282 = t261 * t281;
    let t283 = t270 - t10;
    let t284 = qdd[THETA] * t283;
    let t285 = t273 * t281;
    let t286 = qdd[Q1] * t252;
    let t287 = qdd[Q2] * t267;
    let t288 = q[U] * qdd[THETA];
    let t289 = t246 * t276;
    let t290 = t246 * t283;
    let t291 = qdd[Q1] * t259;
    let t292 = qdd[Q2] * t271;
    let t293 = q[U] * qdd[U];
    let t294 = t34 * t293;
    let t295 = -12.0 * t65;
    let t296 = t7 * t295;
    let t297 = t296 - t66;
    let t298 = qd[U] * t297;
    let t299 = -2.0 * t71;
    let t300 = t298 + t299;
    let t301 = qd[U] * t300;
    let t302 = t78 + t301;
    let t303 = p.m * t302;
    let t304 = t10 * t295;
    let t305 = t304 - t94;
    let t306 = qd[U] * t305;
    let t307 = -2.0 * t99;
    let t308 = t306 + t307;
    let t309 = qd[U] * t308;
    let t310 = t105 + t309;
    let t311 = p.m * t310;
    let t312 = t21 * t295;
    let t313 = t312 - t126;
    let t314 = qd[U] * t313;
    let t315 = -2.0 * t129;
    let t316 = t314 + t315;
    let t317 = qd[U] * t316;
    let t318 = t138 + t317;
    let t319 = t137 + t318;
    let t320 = p.m * t319;
    let t321 = qd[Q1] * t44;
    let t322 = -0.05238095238095238 * t55;
    let t323 = qd[Q2] * t322;
    let t324 = t321 + t323;
    let t325 = t147 + t324;
    let t326 = t145 + t325;
    let t327 = -2.0 * qd[THETA];
    let t328 = t326 * t327;
    let t329 = t148 - t82;
    let t330 = t328 + t329;
    let t331 = qd[Q2] * t89;
    let t332 = qd[Q1] * t322;
    let t333 = t331 + t332;
    let t334 = t150 + t333;
    let t335 = t149 + t334;
    let t336 = t327 * t335;
    let t337 = t151 - t108;
    let t338 = t336 + t337;
    let t339 = 12.0 * q[Q1];
    let t340 = t3 * t339;
    let t341 = t26 * t340;
    let t342 = q[Q2] * t3;
    let t343 = t14 * t342;
    let t344 = t341 + t343;
    let t345 = t34 + t344;
    let t346 = qd[U] * t345;
    let t347 = 2.0 * t154;
    let t348 = t346 + t347;
    let t349 = qd[U] * t348;
    let t350 = t157 * t327;
    let t351 = t350 - t141;
    let t352 = t349 + t351;
    let t353 = p.m * t352;
    let t354 = 0.08333333333333333 * t43;
    let t355 = t164 * t354;
    let t356 = t168 + t355;
    let t357 = p.g * t356;
    let t358 = t257 + t263;
    let t359 = t358 - t260;
    let t360 = t253 + t359;
    let t361 = p.m * t360;
    let t362 = t275 - t272;
    let t363 = t269 + t362;
    let t364 = t268 + t363;
    let t365 = p.m * t364;
    let t366 = t282 - t277;
    let t367 = p.m * t366;
    let t368 = t285 - t284;
    let t369 = p.m * t368;
    let t370 = 2.0 * t278;
    let t371 = t370 - t288;
    let t372 = t34 * t371;
    let t373 = t286 + t287;
    let t374 = t372 + t373;
    let t375 = p.m * t374;
    let t376 = 0.10476190476190476 * qdd[THETA];
    let t377 = t186 * t376;
    let t378 = t377 - t289;
    let t379 = -0.01904761904761905 * qdd[THETA];
    let t380 = t200 * t379;
    let t381 = t380 - t290;
    let t382 = 2.0 * qdd[THETA];
    let t383 = t219 * t382;
    let t384 = t292 + t294;
    let t385 = t291 + t384;
    let t386 = t383 - t385;
    let t387 = p.m * t386;
    out.rhs_position[Q1][Q1] = t52;
    out.rhs_position[Q1][Q2] = t61;
    out.rhs_position[Q1][U] = t303;
    out.rhs_position[Q1][THETA] = t83;
    out.rhs_position[Q2][Q1] = t85;
    out.rhs_position[Q2][Q2] = t93;
    out.rhs_position[Q2][U] = t311;
    out.rhs_position[Q2][THETA] = t109;
    out.rhs_position[U][Q1] = t117;
    out.rhs_position[U][Q2] = t125;
    out.rhs_position[U][U] = t320;
    out.rhs_position[U][THETA] = t143;
    out.rhs_position[THETA][Q1] = t330;
    out.rhs_position[THETA][Q2] = t338;
    out.rhs_position[THETA][U] = t353;
    out.rhs_position[THETA][THETA] = t357;
    out.rhs_velocity[Q1][Q1] = t171;
    out.rhs_velocity[Q1][Q2] = t173;
    out.rhs_velocity[Q1][U] = t178;
    out.rhs_velocity[Q1][THETA] = t190;
    out.rhs_velocity[Q2][Q1] = t192;
    out.rhs_velocity[Q2][Q2] = t193;
    out.rhs_velocity[Q2][U] = t194;
    out.rhs_velocity[Q2][THETA] = t204;
    out.rhs_velocity[U][Q1] = t210;
    out.rhs_velocity[U][Q2] = t215;
    out.rhs_velocity[U][U] = t217;
    out.rhs_velocity[U][THETA] = t223;
    out.rhs_velocity[THETA][Q1] = t227;
    out.rhs_velocity[THETA][Q2] = t231;
    out.rhs_velocity[THETA][U] = t234;
    out.rhs_velocity[THETA][THETA] = t245;
    out.rhs_input[Q1][IN_TAU] = 0.0;
    out.rhs_input[Q1][IN_F] = 0.0;
    out.rhs_input[Q2][IN_TAU] = 0.0;
    out.rhs_input[Q2][IN_F] = 0.0;
    out.rhs_input[U][IN_TAU] = 0.0;
    out.rhs_input[U][IN_F] = 1.0;
    out.rhs_input[THETA][IN_TAU] = 1.0;
    out.rhs_input[THETA][IN_F] = 0.0;
    out.mass_position[Q1][Q1] = t248;
    out.mass_position[Q1][Q2] = t250;
    out.mass_position[Q1][U] = t361;
    out.mass_position[Q1][THETA] = 0.0;
    out.mass_position[Q2][Q1] = t264;
    out.mass_position[Q2][Q2] = t265;
    out.mass_position[Q2][U] = t365;
    out.mass_position[Q2][THETA] = 0.0;
    out.mass_position[U][Q1] = t367;
    out.mass_position[U][Q2] = t369;
    out.mass_position[U][U] = t375;
    out.mass_position[U][THETA] = 0.0;
    out.mass_position[THETA][Q1] = t378;
    out.mass_position[THETA][Q2] = t381;
    out.mass_position[THETA][U] = t387;
    out.mass_position[THETA][THETA] = 0.0;
}
/// Evaluates the positions of the `shape` items in the plane (`x` then `y` of each point, shape after shape), what pictures of the arm draw.
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn shapes(p: &Params, q: &[f64; N], out: &mut [f64; NS]) {
    let t0 = sin(q[THETA]);
    let t1 = cos(q[THETA]);
    let t2 = t0 * p.l;
    let t3 = q[Q2] * t2;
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
    let t147 = q[Q2] * t146;
    let t148 = t0 * t147;
    let t149 = t1 + t148;
    let t150 = q[U] * t149;
    let t151 = 1.5 - t144;
    let t152 = q[Q1] * t144;
    let t153 = t144 * t151;
    let t154 = t152 * t153;
    let t155 = 2.0 * t154;
    let t156 = t0 * t155;
    let t157 = t150 - t156;
    let t158 = t1 * t147;
    let t159 = t158 - t0;
    let t160 = q[U] * t159;
    let t161 = t1 * t155;
    let t162 = t161 - t160;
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
    out[35] = t162;
}
/// The accelerations `qdd = M^-1 (r - K q)` at one state: M, r and a straight-line `L D L^T` solve for this model's size, skipping the 0 identically zero entries of M's upper triangle (236 operations: 76 adds, 153 multiplies, 5 divides, 2 calls, 6 entries of L). Returns the first pivot that is not positive, leaving `qdd` untouched, when M is not positive definite.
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
    let t5 = -2.0 * t3;
    let t6 = t3 * t4;
    let t7 = t5 * t6;
    let t8 = 1.0 - t3;
    let t9 = t3 * t8;
    let t10 = q[U] * t9;
    let t11 = q[Q1] * t7;
    let t12 = q[Q2] * t10;
    let t13 = t11 + t12;
    let t14 = -6.0 * t2;
    let t15 = t9 * t14;
    let t16 = 0.6666666666666666 - t3;
    let t17 = 3.0 * t3;
    let t18 = t16 * t17;
    let t19 = q[Q1] * t15;
    let t20 = q[Q2] * t18;
    let t21 = t19 + t20;
    let t22 = qd[Q1] * t7;
    let t23 = qd[Q2] * t10;
    let t24 = t22 + t23;
    let t25 = 0.5 - t3;
    let t26 = t2 * t2;
    let t27 = 0.3333333333333333 - t3;
    let t28 = -12.0 * q[Q1];
    let t29 = t26 * t28;
    let t30 = t25 * t29;
    let t31 = 6.0 * q[Q2];
    let t32 = t2 * t31;
    let t33 = t27 * t32;
    let t34 = t30 + t33;
    let t35 = qd[Q1] * t15;
    let t36 = qd[Q2] * t18;
    let t37 = t35 + t36;
    let t38 = p.m * t7;
    let t39 = t7 * t38;
    let t40 = p.l * p.rho_a;
    let t41 = 0.37142857142857144 * t40;
    let t42 = t39 + t41;
    let t43 = p.m * t10;
    let t44 = t7 * t43;
    let t45 = p.l * t40;
    let t46 = 0.05238095238095238 * t45;
    let t47 = t44 - t46;
    let t48 = p.m * t21;
    let t49 = t7 * t48;
    let t50 = q[U] * p.m;
    let t51 = t7 * t50;
    let t52 = 0.35 * t45;
    let t53 = t52 - t51;
    let t54 = t10 * t43;
    let t55 = p.l * t45;
    let t56 = 0.009523809523809525 * t55;
    let t57 = t10 * t48;
    let t58 = q[U] * t43;
    let t59 = t21 * t21;
    let t60 = 1.0 + t59;
    let t61 = p.m * t60;
    let t62 = q[U] * t21;
    let t63 = p.l * q[Q2];
    let t64 = 0.09090909090909091 * t63;
    let t65 = q[Q1] - t64;
    let t66 = q[Q2] * t65;
    let t67 = 3.1818181818181817 * p.l;
    let t68 = t66 - t67;
    let t69 = p.l * t68;
    let t70 = q[Q1] * q[Q1];
    let t71 = 3.5454545454545454 * t70;
    let t72 = t69 - t71;
    let t73 = q[U] * q[U];
    let t74 = t13 * t13;
    let t75 = t73 + t74;
    let t76 = p.m * t75;
    let t77 = qd[U] * t34;
    let t78 = t37 - qd[THETA];
    let t79 = 2.0 * t78;
    let t80 = t77 + t79;
    let t81 = qd[U] * t80;
    let t82 = qd[THETA] * qd[THETA];
    let t83 = t13 * t82;
    let t84 = t0 * p.g;
    let t85 = t83 + t84;
    let t86 = t85 - t81;
    let t87 = p.m * t86;
    let t88 = t7 * t87;
    let t89 = 0.14102564102564102 * t63;
    let t90 = q[Q1] - t89;
    let t91 = t82 * t90;
    let t92 = 1.3461538461538463 * t84;
    let t93 = t91 - t92;
    let t94 = t40 * t93;
    let t95 = q[Q1] * t2;
    let t96 = 0.5 * q[Q2];
    let t97 = t95 - t96;
    let t98 = 32.30769230769231 * p.ei;
    let t99 = t26 * t98;
    let t100 = t97 * t99;
    let t101 = t100 - t94;
    let t102 = 0.37142857142857144 * t101;
    let t103 = t88 - t102;
    let t104 = t10 * t87;
    let t105 = 0.18181818181818182 * t63;
    let t106 = q[Q1] - t105;
    let t107 = t82 * t106;
    let t108 = 1.5909090909090908 * t84;
    let t109 = t107 - t108;
    let t110 = t45 * t109;
    let t111 = 0.6666666666666666 * q[Q2];
    let t112 = t95 - t111;
    let t113 = 114.54545454545455 * p.ei;
    let t114 = t2 * t113;
    let t115 = t112 * t114;
    let t116 = t115 - t110;
    let t117 = 0.05238095238095238 * t116;
    let t118 = 2.0 * t37;
    let t119 = t77 + t118;
    let t120 = qd[U] * t119;
    let t121 = t85 - t120;
    let t122 = t21 * t121;
    let t123 = q[U] * qd[THETA];
    let t124 = 2.0 * t24;
    let t125 = t123 - t124;
    let t126 = qd[THETA] * t125;
    let t127 = p.g * t1;
    let t128 = t126 - t127;
    let t129 = t122 + t128;
    let t130 = p.m * t129;
    let t131 = qd[Q2] * t106;
    let t132 = q[Q2] * qd[Q1];
    let t133 = t131 + t132;
    let t134 = p.l * t133;
    let t135 = q[Q1] * qd[Q1];
    let t136 = 7.090909090909091 * t135;
    let t137 = t136 - t134;
    let t138 = t40 * t137;
    let t139 = t13 * t21;
    let t140 = q[U] + t139;
    let t141 = qd[U] * t140;
    let t142 = t13 * t24;
    let t143 = t141 + t142;
    let t144 = 19.09090909090909 * p.m;
    let t145 = t143 * t144;
    let t146 = t138 + t145;
    let t147 = q[Q2] * t1;
    let t148 = 6.0 * t0;
    let t149 = t147 + t148;
    let t150 = p.l * t149;
    let t151 = 6.0 * q[Q1];
    let t152 = t1 * t151;
    let t153 = t152 - t150;
    let t154 = q[U] * t0;
    let t155 = t1 * t13;
    let t156 = t154 + t155;
    let t157 = p.m * t156;
    let t158 = t50 * t120;
    let t159 = -0.05 * t55;
    let t160 = t13 - t62;
    let t161 = p.m * t160;
    let t162 = -0.10476190476190476 * t40;
    let t163 = t72 * t162;
    let t164 = 0.08333333333333333 * t40;
    let t165 = t153 * t164;
    let t166 = t165 - t157;
    let t167 = p.g * t166;
    let t168 = -0.10476190476190476 * qd[THETA];
    let t169 = t146 * t168;
    let t170 = 1.0 / t42;
    let t171 = t47 * t170;
    let t172 = t49 * t170;
    let t173 = t53 * t170;
    let t174 = t47 * t171;
    let t175 = t54 + t56;
    let t176 = t175 - t174;
    let t177 = 1.0 / t176;
    let t178 = t47 * t172;
    let t179 = t57 - t178;
    let t180 = t177 * t179;
    let t181 = t47 * t173;
    let t182 = t159 - t58;
    let t183 = t182 - t181;
    let t184 = t177 * t183;
    let t185 = t49 * t172;
    let t186 = t179 * t180;
    let t187 = t61 - t185;
    let t188 = t187 - t186;
    let t189 = 1.0 / t188;
    let t190 = t49 * t173;
    let t191 = t179 * t184;
    let t192 = t161 - t190;
    let t193 = t192 - t191;
    let t194 = t189 * t193;
    let t195 = t53 * t173;
    let t196 = t183 * t184;
    let t197 = t193 * t194;
    let t198 = t76 + t163;
    let t199 = t198 - t195;
    let t200 = t199 - t196;
    let t201 = t200 - t197;
    let t202 = 1.0 / t201;
    let t203 = t103 * t171;
    let t204 = t104 + t117;
    let t205 = t204 - t203;
    let t206 = t103 * t172;
    let t207 = t180 * t205;
    let t208 = inputs[IN_F] + t130;
    let t209 = t208 - t206;
    let t210 = t209 - t207;
    let t211 = t103 * t173;
    let t212 = t184 * t205;
    let t213 = t194 * t210;
    let t214 = inputs[IN_TAU] + t158;
    let t215 = t167 + t214;
    let t216 = t169 + t215;
    let t217 = t216 - t211;
    let t218 = t217 - t212;
    let t219 = t218 - t213;
    let t220 = t202 * t219;
    let t221 = t189 * t210;
    let t222 = t194 * t220;
    let t223 = t221 - t222;
    let t224 = t177 * t205;
    let t225 = t180 * t223;
    let t226 = t184 * t220;
    let t227 = t224 - t226;
    let t228 = t227 - t225;
    let t229 = t103 * t170;
    let t230 = t171 * t228;
    let t231 = t172 * t223;
    let t232 = t173 * t220;
    let t233 = t229 - t232;
    let t234 = t233 - t231;
    let t235 = t234 - t230;
    if !(t42 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: Q1,
            value: t42,
        });
    }
    if !(t176 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: Q2,
            value: t176,
        });
    }
    if !(t188 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: U,
            value: t188,
        });
    }
    if !(t201 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: THETA,
            value: t201,
        });
    }
    qdd[Q1] = t235;
    qdd[Q2] = t228;
    qdd[U] = t223;
    qdd[THETA] = t220;
    ::core::result::Result::Ok(())
}
/// [`accelerations`] of `L` states at once, state `k` in lane `k` of every argument: the same program (236 operations: 76 adds, 153 multiplies, 5 divides, 2 calls) on arrays of `L` values the compiler vectorises, with the values that read no state computed once. Lane `k` of `qdd` is [`accelerations`] of state `k`, bit for bit. Every state's pivots are checked before `qdd` is written; the first state whose mass matrix is not positive definite is the failure value, `qdd` untouched.
#[allow(
    clippy::approx_constant,
    clippy::excessive_precision,
    clippy::too_many_lines,
    clippy::neg_cmp_op_on_partial_ord,
    clippy::useless_conversion
)]
pub fn accelerations_batch<const L: usize>(
    p: &Params,
    q: &[[f64; L]; N],
    qd: &[[f64; L]; N],
    inputs: &[[f64; L]; NU],
    qdd: &mut [[f64; L]; N],
) -> ::core::result::Result<(), ::flexlink_kernel_api::LaneNotPositiveDefinite> {
    #[inline(always)]
    fn sin<X: ::flexlink_kernel_api::Lane>(x: X) -> X {
        x.each(self::sin)
    }
    #[inline(always)]
    fn cos<X: ::flexlink_kernel_api::Lane>(x: X) -> X {
        x.each(self::cos)
    }
    let q = q.map(::flexlink_kernel_api::Lanes);
    let qd = qd.map(::flexlink_kernel_api::Lanes);
    let inputs = inputs.map(::flexlink_kernel_api::Lanes);
    let t0 = cos(q[THETA]);
    let t1 = sin(q[THETA]);
    let t2 = 1.0 / p.l;
    let t3 = q[U] * t2;
    let t4 = 1.5 - t3;
    let t5 = -2.0 * t3;
    let t6 = t3 * t4;
    let t7 = t5 * t6;
    let t8 = 1.0 - t3;
    let t9 = t3 * t8;
    let t10 = q[U] * t9;
    let t11 = q[Q1] * t7;
    let t12 = q[Q2] * t10;
    let t13 = t11 + t12;
    let t14 = -6.0 * t2;
    let t15 = t9 * t14;
    let t16 = 0.6666666666666666 - t3;
    let t17 = 3.0 * t3;
    let t18 = t16 * t17;
    let t19 = q[Q1] * t15;
    let t20 = q[Q2] * t18;
    let t21 = t19 + t20;
    let t22 = qd[Q1] * t7;
    let t23 = qd[Q2] * t10;
    let t24 = t22 + t23;
    let t25 = 0.5 - t3;
    let t26 = t2 * t2;
    let t27 = 0.3333333333333333 - t3;
    let t28 = -12.0 * q[Q1];
    let t29 = t26 * t28;
    let t30 = t25 * t29;
    let t31 = 6.0 * q[Q2];
    let t32 = t2 * t31;
    let t33 = t27 * t32;
    let t34 = t30 + t33;
    let t35 = qd[Q1] * t15;
    let t36 = qd[Q2] * t18;
    let t37 = t35 + t36;
    let t38 = p.m * t7;
    let t39 = t7 * t38;
    let t40 = p.l * p.rho_a;
    let t41 = 0.37142857142857144 * t40;
    let t42 = t39 + t41;
    let t43 = p.m * t10;
    let t44 = t7 * t43;
    let t45 = p.l * t40;
    let t46 = 0.05238095238095238 * t45;
    let t47 = t44 - t46;
    let t48 = p.m * t21;
    let t49 = t7 * t48;
    let t50 = q[U] * p.m;
    let t51 = t7 * t50;
    let t52 = 0.35 * t45;
    let t53 = t52 - t51;
    let t54 = t10 * t43;
    let t55 = p.l * t45;
    let t56 = 0.009523809523809525 * t55;
    let t57 = t10 * t48;
    let t58 = q[U] * t43;
    let t59 = t21 * t21;
    let t60 = 1.0 + t59;
    let t61 = p.m * t60;
    let t62 = q[U] * t21;
    let t63 = p.l * q[Q2];
    let t64 = 0.09090909090909091 * t63;
    let t65 = q[Q1] - t64;
    let t66 = q[Q2] * t65;
    let t67 = 3.1818181818181817 * p.l;
    let t68 = t66 - t67;
    let t69 = p.l * t68;
    let t70 = q[Q1] * q[Q1];
    let t71 = 3.5454545454545454 * t70;
    let t72 = t69 - t71;
    let t73 = q[U] * q[U];
    let t74 = t13 * t13;
    let t75 = t73 + t74;
    let t76 = p.m * t75;
    let t77 = qd[U] * t34;
    let t78 = t37 - qd[THETA];
    let t79 = 2.0 * t78;
    let t80 = t77 + t79;
    let t81 = qd[U] * t80;
    let t82 = qd[THETA] * qd[THETA];
    let t83 = t13 * t82;
    let t84 = t0 * p.g;
    let t85 = t83 + t84;
    let t86 = t85 - t81;
    let t87 = p.m * t86;
    let t88 = t7 * t87;
    let t89 = 0.14102564102564102 * t63;
    let t90 = q[Q1] - t89;
    let t91 = t82 * t90;
    let t92 = 1.3461538461538463 * t84;
    let t93 = t91 - t92;
    let t94 = t40 * t93;
    let t95 = q[Q1] * t2;
    let t96 = 0.5 * q[Q2];
    let t97 = t95 - t96;
    let t98 = 32.30769230769231 * p.ei;
    let t99 = t26 * t98;
    let t100 = t97 * t99;
    let t101 = t100 - t94;
    let t102 = 0.37142857142857144 * t101;
    let t103 = t88 - t102;
    let t104 = t10 * t87;
    let t105 = 0.18181818181818182 * t63;
    let t106 = q[Q1] - t105;
    let t107 = t82 * t106;
    let t108 = 1.5909090909090908 * t84;
    let t109 = t107 - t108;
    let t110 = t45 * t109;
    let t111 = 0.6666666666666666 * q[Q2];
    let t112 = t95 - t111;
    let t113 = 114.54545454545455 * p.ei;
    let t114 = t2 * t113;
    let t115 = t112 * t114;
    let t116 = t115 - t110;
    let t117 = 0.05238095238095238 * t116;
    let t118 = 2.0 * t37;
    let t119 = t77 + t118;
    let t120 = qd[U] * t119;
    let t121 = t85 - t120;
    let t122 = t21 * t121;
    let t123 = q[U] * qd[THETA];
    let t124 = 2.0 * t24;
    let t125 = t123 - t124;
    let t126 = qd[THETA] * t125;
    let t127 = p.g * t1;
    let t128 = t126 - t127;
    let t129 = t122 + t128;
    let t130 = p.m * t129;
    let t131 = qd[Q2] * t106;
    let t132 = q[Q2] * qd[Q1];
    let t133 = t131 + t132;
    let t134 = p.l * t133;
    let t135 = q[Q1] * qd[Q1];
    let t136 = 7.090909090909091 * t135;
    let t137 = t136 - t134;
    let t138 = t40 * t137;
    let t139 = t13 * t21;
    let t140 = q[U] + t139;
    let t141 = qd[U] * t140;
    let t142 = t13 * t24;
    let t143 = t141 + t142;
    let t144 = 19.09090909090909 * p.m;
    let t145 = t143 * t144;
    let t146 = t138 + t145;
    let t147 = q[Q2] * t1;
    let t148 = 6.0 * t0;
    let t149 = t147 + t148;
    let t150 = p.l * t149;
    let t151 = 6.0 * q[Q1];
    let t152 = t1 * t151;
    let t153 = t152 - t150;
    let t154 = q[U] * t0;
    let t155 = t1 * t13;
    let t156 = t154 + t155;
    let t157 = p.m * t156;
    let t158 = t50 * t120;
    let t159 = -0.05 * t55;
    let t160 = t13 - t62;
    let t161 = p.m * t160;
    let t162 = -0.10476190476190476 * t40;
    let t163 = t72 * t162;
    let t164 = 0.08333333333333333 * t40;
    let t165 = t153 * t164;
    let t166 = t165 - t157;
    let t167 = p.g * t166;
    let t168 = -0.10476190476190476 * qd[THETA];
    let t169 = t146 * t168;
    let t170 = 1.0 / t42;
    let t171 = t47 * t170;
    let t172 = t49 * t170;
    let t173 = t53 * t170;
    let t174 = t47 * t171;
    let t175 = t54 + t56;
    let t176 = t175 - t174;
    let t177 = 1.0 / t176;
    let t178 = t47 * t172;
    let t179 = t57 - t178;
    let t180 = t177 * t179;
    let t181 = t47 * t173;
    let t182 = t159 - t58;
    let t183 = t182 - t181;
    let t184 = t177 * t183;
    let t185 = t49 * t172;
    let t186 = t179 * t180;
    let t187 = t61 - t185;
    let t188 = t187 - t186;
    let t189 = 1.0 / t188;
    let t190 = t49 * t173;
    let t191 = t179 * t184;
    let t192 = t161 - t190;
    let t193 = t192 - t191;
    let t194 = t189 * t193;
    let t195 = t53 * t173;
    let t196 = t183 * t184;
    let t197 = t193 * t194;
    let t198 = t76 + t163;
    let t199 = t198 - t195;
    let t200 = t199 - t196;
    let t201 = t200 - t197;
    let t202 = 1.0 / t201;
    let t203 = t103 * t171;
    let t204 = t104 + t117;
    let t205 = t204 - t203;
    let t206 = t103 * t172;
    let t207 = t180 * t205;
    let t208 = inputs[IN_F] + t130;
    let t209 = t208 - t206;
    let t210 = t209 - t207;
    let t211 = t103 * t173;
    let t212 = t184 * t205;
    let t213 = t194 * t210;
    let t214 = inputs[IN_TAU] + t158;
    let t215 = t167 + t214;
    let t216 = t169 + t215;
    let t217 = t216 - t211;
    let t218 = t217 - t212;
    let t219 = t218 - t213;
    let t220 = t202 * t219;
    let t221 = t189 * t210;
    let t222 = t194 * t220;
    let t223 = t221 - t222;
    let t224 = t177 * t205;
    let t225 = t180 * t223;
    let t226 = t184 * t220;
    let t227 = t224 - t226;
    let t228 = t227 - t225;
    let t229 = t103 * t170;
    let t230 = t171 * t228;
    let t231 = t172 * t223;
    let t232 = t173 * t220;
    let t233 = t229 - t232;
    let t234 = t233 - t231;
    let t235 = t234 - t230;
    for lane in 0..L {
        let d = ::flexlink_kernel_api::Lanes::<L>::from(t42).0[lane];
        if !(d > 0.0) {
            return ::core::result::Result::Err(::flexlink_kernel_api::LaneNotPositiveDefinite {
                lane,
                error: ::flexlink_kernel_api::NotPositiveDefinite {
                    pivot: Q1,
                    value: d,
                },
            });
        }
        let d = ::flexlink_kernel_api::Lanes::<L>::from(t176).0[lane];
        if !(d > 0.0) {
            return ::core::result::Result::Err(::flexlink_kernel_api::LaneNotPositiveDefinite {
                lane,
                error: ::flexlink_kernel_api::NotPositiveDefinite {
                    pivot: Q2,
                    value: d,
                },
            });
        }
        let d = ::flexlink_kernel_api::Lanes::<L>::from(t188).0[lane];
        if !(d > 0.0) {
            return ::core::result::Result::Err(::flexlink_kernel_api::LaneNotPositiveDefinite {
                lane,
                error: ::flexlink_kernel_api::NotPositiveDefinite {
                    pivot: U,
                    value: d,
                },
            });
        }
        let d = ::flexlink_kernel_api::Lanes::<L>::from(t201).0[lane];
        if !(d > 0.0) {
            return ::core::result::Result::Err(::flexlink_kernel_api::LaneNotPositiveDefinite {
                lane,
                error: ::flexlink_kernel_api::NotPositiveDefinite {
                    pivot: THETA,
                    value: d,
                },
            });
        }
    }
    qdd[Q1] = ::flexlink_kernel_api::Lanes::<L>::from(t235).0;
    qdd[Q2] = ::flexlink_kernel_api::Lanes::<L>::from(t228).0;
    qdd[U] = ::flexlink_kernel_api::Lanes::<L>::from(t223).0;
    qdd[THETA] = ::flexlink_kernel_api::Lanes::<L>::from(t220).0;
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
