// @generated from model/beam_particle.flex by flexlink generate; do not edit.
// eval: 29 outputs, 225 temporaries, 69 adds, 153 multiplies, 1 divides, 2 calls
// mass_and_rhs: 14 outputs, 158 temporaries, 48 adds, 107 multiplies, 1 divides, 2 calls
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
/// Evaluates M, K, r, T, V, the dissipated power and the outputs at one state, sharing every temporary (225 operations: 69 adds, 153 multiplies, 1 divides, 2 calls).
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
    out.mass[Q1][Q1] = t42;
    let t43 = p.m * t10;
    let t44 = t7 * t43;
    let t45 = p.l * p.l;
    let t46 = p.rho_a * t45;
    let t47 = 0.05238095238095238 * t46;
    let t48 = t44 - t47;
    out.mass[Q1][Q2] = t48;
    out.mass[Q2][Q1] = t48;
    let t49 = p.m * t21;
    let t50 = t7 * t49;
    out.mass[Q1][U] = t50;
    out.mass[U][Q1] = t50;
    let t51 = q[U] * p.m;
    let t52 = t7 * t51;
    let t53 = 0.35 * t46;
    let t54 = t53 - t52;
    out.mass[Q1][THETA] = t54;
    out.mass[THETA][Q1] = t54;
    let t55 = t10 * t43;
    let t56 = p.l * t46;
    let t57 = 0.009523809523809525 * t56;
    let t58 = t55 + t57;
    out.mass[Q2][Q2] = t58;
    let t59 = t10 * t49;
    out.mass[Q2][U] = t59;
    out.mass[U][Q2] = t59;
    let t60 = q[U] * t43;
    let t61 = t21 * t21;
    let t62 = 1.0 + t61;
    let t63 = p.m * t62;
    out.mass[U][U] = t63;
    let t64 = q[U] * t21;
    let t65 = t64 - t13;
    let t66 = p.m * t65;
    let t67 = -t66;
    out.mass[U][THETA] = t67;
    out.mass[THETA][U] = t67;
    let t68 = q[U] * t51;
    let t69 = p.l * q[Q2];
    let t70 = 0.14102564102564102 * t69;
    let t71 = q[Q1] - t70;
    let t72 = 0.18181818181818182 * t69;
    let t73 = q[Q1] - t72;
    let t74 = p.m * t13;
    let t75 = t13 * t74;
    let t76 = 0.3333333333333333 * t56;
    let t77 = q[Q1] * t41;
    let t78 = t71 * t77;
    let t79 = q[Q2] * t47;
    let t80 = t73 * t79;
    let t81 = t68 + t76;
    let t82 = t78 - t80;
    let t83 = t81 + t82;
    let t84 = t75 + t83;
    out.mass[THETA][THETA] = t84;
    let t85 = p.ei * t2;
    let t86 = 12.0 * t26;
    let t87 = t85 * t86;
    out.stiffness[Q1][Q1] = t87;
    let t88 = -6.0 * p.ei;
    let t89 = t26 * t88;
    out.stiffness[Q1][Q2] = t89;
    out.stiffness[Q2][Q1] = t89;
    let t90 = 4.0 * t85;
    out.stiffness[Q2][Q2] = t90;
    let t91 = qd[U] * t34;
    let t92 = t37 - qd[THETA];
    let t93 = 2.0 * t92;
    let t94 = t91 + t93;
    let t95 = qd[U] * t94;
    let t96 = qd[THETA] * qd[THETA];
    let t97 = t13 * t96;
    let t98 = t0 * p.g;
    let t99 = t97 + t98;
    let t100 = t99 - t95;
    let t101 = p.m * t100;
    let t102 = t7 * t101;
    let t103 = t71 * t96;
    let t104 = 1.3461538461538463 * t98;
    let t105 = t103 - t104;
    let t106 = t41 * t105;
    let t107 = t102 + t106;
    out.rhs[Q1] = t107;
    let t108 = t10 * t101;
    let t109 = t73 * t96;
    let t110 = 1.5909090909090908 * t98;
    let t111 = t109 - t110;
    let t112 = t47 * t111;
    let t113 = t108 - t112;
    out.rhs[Q2] = t113;
    let t114 = 2.0 * t37;
    let t115 = t91 + t114;
    let t116 = qd[U] * t115;
    let t117 = t99 - t116;
    let t118 = t21 * t117;
    let t119 = q[U] * qd[THETA];
    let t120 = 2.0 * t24;
    let t121 = t119 - t120;
    let t122 = qd[THETA] * t121;
    let t123 = p.g * t1;
    let t124 = t122 - t123;
    let t125 = t118 + t124;
    let t126 = p.m * t125;
    let t127 = inputs[IN_F] + t126;
    out.rhs[U] = t127;
    let t128 = qd[Q1] * t71;
    let t129 = p.l * qd[Q2];
    let t130 = 0.14102564102564102 * t129;
    let t131 = t73 * t130;
    let t132 = t128 - t131;
    let t133 = t40 * t132;
    let t134 = t13 * t21;
    let t135 = q[U] + t134;
    let t136 = qd[U] * t135;
    let t137 = t13 * t24;
    let t138 = t136 + t137;
    let t139 = 2.6923076923076925 * p.m;
    let t140 = t138 * t139;
    let t141 = t133 + t140;
    let t142 = q[Q2] * t1;
    let t143 = 6.0 * t0;
    let t144 = t142 + t143;
    let t145 = p.l * t144;
    let t146 = 6.0 * t1;
    let t147 = q[Q1] * t146;
    let t148 = t147 - t145;
    let t149 = q[U] * t0;
    let t150 = t1 * t13;
    let t151 = t149 + t150;
    let t152 = p.m * t151;
    let t153 = t51 * t116;
    let t154 = qd[THETA] * t84;
    let t155 = qd[U] * t65;
    let t156 = q[U] * t24;
    let t157 = t155 + t156;
    let t158 = p.m * t157;
    let t159 = 0.14285714285714285 * t129;
    let t160 = qd[Q1] - t159;
    let t161 = t53 * t160;
    let t162 = t158 - t161;
    let t163 = 2.0 * t162;
    let t164 = t163 - t154;
    let t165 = qd[THETA] * t164;
    let t166 = qd[U] * t62;
    let t167 = t21 * t120;
    let t168 = t166 + t167;
    let t169 = qd[U] * t168;
    let t170 = t24 * t24;
    let t171 = t169 + t170;
    let t172 = p.m * t171;
    let t173 = 0.28205128205128205 * t129;
    let t174 = qd[Q1] - t173;
    let t175 = qd[Q1] * t174;
    let t176 = qd[Q2] * qd[Q2];
    let t177 = 0.02564102564102564 * t45;
    let t178 = t176 * t177;
    let t179 = t175 + t178;
    let t180 = t41 * t179;
    let t181 = t172 + t180;
    let t182 = t165 - t181;
    let t183 = -0.5 * t182;
    out.kinetic = t183;
    let t184 = q[Q2] * t0;
    let t185 = t184 - t146;
    let t186 = p.l * t185;
    let t187 = q[Q1] * t143;
    let t188 = t187 - t186;
    let t189 = q[U] * t1;
    let t190 = t0 * t13;
    let t191 = t189 - t190;
    let t192 = p.m * t191;
    let t193 = q[Q1] * t2;
    let t194 = 0.5 * q[Q2];
    let t195 = t193 - t194;
    let t196 = t193 * t195;
    let t197 = 0.6666666666666666 * q[Q2];
    let t198 = t193 - t197;
    let t199 = t194 * t198;
    let t200 = t199 - t196;
    let t201 = q[Q1] * t4;
    let t202 = q[U] * t194;
    let t203 = t201 + t202;
    let t204 = t3 * t203;
    let t205 = t204 - t202;
    let t206 = 2.0 * t3;
    let t207 = t205 * t206;
    out.outputs[OUT_PARTICLE_DEFLECTION] = t207;
    let t208 = -0.05 * t56;
    let t209 = t208 - t60;
    out.mass[Q2][THETA] = t209;
    out.mass[THETA][Q2] = t209;
    let t210 = 0.08333333333333333 * t40;
    let t211 = t148 * t210;
    let t212 = t211 - t152;
    let t213 = p.g * t212;
    let t214 = -0.7428571428571429 * qd[THETA];
    let t215 = t141 * t214;
    let t216 = inputs[IN_TAU] + t153;
    let t217 = t213 + t216;
    let t218 = t215 + t217;
    out.rhs[THETA] = t218;
    let t219 = t188 * t210;
    let t220 = t192 + t219;
    let t221 = p.g * t220;
    let t222 = -6.0 * t85;
    let t223 = t200 * t222;
    let t224 = t221 + t223;
    out.potential = t224;
    out.stiffness[Q1][U] = 0.0;
    out.stiffness[U][Q1] = 0.0;
    out.stiffness[Q1][THETA] = 0.0;
    out.stiffness[THETA][Q1] = 0.0;
    out.stiffness[Q2][U] = 0.0;
    out.stiffness[U][Q2] = 0.0;
    out.stiffness[Q2][THETA] = 0.0;
    out.stiffness[THETA][Q2] = 0.0;
    out.stiffness[U][U] = 0.0;
    out.stiffness[U][THETA] = 0.0;
    out.stiffness[THETA][U] = 0.0;
    out.stiffness[THETA][THETA] = 0.0;
    out.dissipated_power = 0.0;
    out.outputs[OUT_TIP_DEFLECTION] = q[Q1];
}
/// Evaluates M(q) and r(q, q', inputs) alone, what a time step needs besides the constant K (158 operations: 48 adds, 107 multiplies, 1 divides, 2 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
#[inline]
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
    mass[Q1][Q1] = t42;
    let t43 = p.m * t10;
    let t44 = t7 * t43;
    let t45 = p.l * p.l;
    let t46 = p.rho_a * t45;
    let t47 = 0.05238095238095238 * t46;
    let t48 = t44 - t47;
    mass[Q1][Q2] = t48;
    mass[Q2][Q1] = t48;
    let t49 = p.m * t21;
    let t50 = t7 * t49;
    mass[Q1][U] = t50;
    mass[U][Q1] = t50;
    let t51 = q[U] * p.m;
    let t52 = t7 * t51;
    let t53 = 0.35 * t46;
    let t54 = t53 - t52;
    mass[Q1][THETA] = t54;
    mass[THETA][Q1] = t54;
    let t55 = t10 * t43;
    let t56 = p.l * t46;
    let t57 = 0.009523809523809525 * t56;
    let t58 = t55 + t57;
    mass[Q2][Q2] = t58;
    let t59 = t10 * t49;
    mass[Q2][U] = t59;
    mass[U][Q2] = t59;
    let t60 = q[U] * t43;
    let t61 = t21 * t21;
    let t62 = 1.0 + t61;
    let t63 = p.m * t62;
    mass[U][U] = t63;
    let t64 = q[U] * t21;
    let t65 = q[U] * t51;
    let t66 = p.l * q[Q2];
    let t67 = 0.14102564102564102 * t66;
    let t68 = q[Q1] - t67;
    let t69 = 0.18181818181818182 * t66;
    let t70 = q[Q1] - t69;
    let t71 = p.m * t13;
    let t72 = t13 * t71;
    let t73 = 0.3333333333333333 * t56;
    let t74 = q[Q1] * t41;
    let t75 = t68 * t74;
    let t76 = q[Q2] * t47;
    let t77 = t70 * t76;
    let t78 = t65 + t73;
    let t79 = t75 - t77;
    let t80 = t78 + t79;
    let t81 = t72 + t80;
    mass[THETA][THETA] = t81;
    let t82 = qd[U] * t34;
    let t83 = t37 - qd[THETA];
    let t84 = 2.0 * t83;
    let t85 = t82 + t84;
    let t86 = qd[U] * t85;
    let t87 = qd[THETA] * qd[THETA];
    let t88 = t13 * t87;
    let t89 = t0 * p.g;
    let t90 = t88 + t89;
    let t91 = t90 - t86;
    let t92 = p.m * t91;
    let t93 = t7 * t92;
    let t94 = t68 * t87;
    let t95 = 1.3461538461538463 * t89;
    let t96 = t94 - t95;
    let t97 = t41 * t96;
    let t98 = t93 + t97;
    rhs[Q1] = t98;
    let t99 = t10 * t92;
    let t100 = t70 * t87;
    let t101 = 1.5909090909090908 * t89;
    let t102 = t100 - t101;
    let t103 = t47 * t102;
    let t104 = t99 - t103;
    rhs[Q2] = t104;
    let t105 = 2.0 * t37;
    let t106 = t82 + t105;
    let t107 = qd[U] * t106;
    let t108 = t90 - t107;
    let t109 = t21 * t108;
    let t110 = q[U] * qd[THETA];
    let t111 = 2.0 * t24;
    let t112 = t110 - t111;
    let t113 = qd[THETA] * t112;
    let t114 = p.g * t1;
    let t115 = t113 - t114;
    let t116 = t109 + t115;
    let t117 = p.m * t116;
    let t118 = inputs[IN_F] + t117;
    rhs[U] = t118;
    let t119 = qd[Q1] * t68;
    let t120 = p.l * qd[Q2];
    let t121 = 0.14102564102564102 * t120;
    let t122 = t70 * t121;
    let t123 = t119 - t122;
    let t124 = t40 * t123;
    let t125 = t13 * t21;
    let t126 = q[U] + t125;
    let t127 = qd[U] * t126;
    let t128 = t13 * t24;
    let t129 = t127 + t128;
    let t130 = 2.6923076923076925 * p.m;
    let t131 = t129 * t130;
    let t132 = t124 + t131;
    let t133 = q[Q2] * t1;
    let t134 = 6.0 * t0;
    let t135 = t133 + t134;
    let t136 = p.l * t135;
    let t137 = 6.0 * q[Q1];
    let t138 = t1 * t137;
    let t139 = t138 - t136;
    let t140 = q[U] * t0;
    let t141 = t1 * t13;
    let t142 = t140 + t141;
    let t143 = p.m * t142;
    let t144 = t51 * t107;
    let t145 = -0.05 * t56;
    let t146 = t145 - t60;
    mass[Q2][THETA] = t146;
    mass[THETA][Q2] = t146;
    let t147 = t13 - t64;
    let t148 = p.m * t147;
    mass[U][THETA] = t148;
    mass[THETA][U] = t148;
    let t149 = 0.08333333333333333 * t40;
    let t150 = t139 * t149;
    let t151 = t150 - t143;
    let t152 = p.g * t151;
    let t153 = -0.7428571428571429 * qd[THETA];
    let t154 = t132 * t153;
    let t155 = inputs[IN_TAU] + t144;
    let t156 = t152 + t155;
    let t157 = t154 + t156;
    rhs[THETA] = t157;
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
    out[Q1][Q1] = t24;
    let t25 = p.m * t8;
    let t26 = t5 * t25;
    let t27 = p.l * p.l;
    let t28 = p.rho_a * t27;
    let t29 = 0.05238095238095238 * t28;
    let t30 = t26 - t29;
    out[Q1][Q2] = t30;
    out[Q2][Q1] = t30;
    let t31 = p.m * t19;
    let t32 = t5 * t31;
    out[Q1][U] = t32;
    out[U][Q1] = t32;
    let t33 = q[U] * p.m;
    let t34 = t5 * t33;
    let t35 = 0.35 * t28;
    let t36 = t35 - t34;
    out[Q1][THETA] = t36;
    out[THETA][Q1] = t36;
    let t37 = t8 * t25;
    let t38 = p.l * t28;
    let t39 = 0.009523809523809525 * t38;
    let t40 = t37 + t39;
    out[Q2][Q2] = t40;
    let t41 = t8 * t31;
    out[Q2][U] = t41;
    out[U][Q2] = t41;
    let t42 = q[U] * t25;
    let t43 = t19 * t19;
    let t44 = 1.0 + t43;
    let t45 = p.m * t44;
    out[U][U] = t45;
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
    out[Q2][THETA] = t55;
    out[THETA][Q2] = t55;
    let t56 = t11 - t46;
    let t57 = p.m * t56;
    out[U][THETA] = t57;
    out[THETA][U] = t57;
    let t58 = q[Q1] * t23;
    let t59 = t49 * t58;
    let t60 = q[Q2] * q[Q2];
    let t61 = t39 * t60;
    let t62 = t50 + t53;
    let t63 = t59 + t61;
    let t64 = t62 + t63;
    let t65 = t52 + t64;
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
/// Evaluates the exact derivatives `dr/dq`, `dr/dq'`, `dr/du` and `(dM/dq) qdd` at one state and acceleration `qdd`, what Newton's method and linearization need (385 operations: 118 adds, 264 multiplies, 1 divides, 2 calls).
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
    let t9 = q[U] * t3;
    let t10 = t8 * t9;
    let t11 = q[Q1] * t7;
    let t12 = q[Q2] * t10;
    let t13 = t11 + t12;
    let t14 = t2 * t3;
    let t15 = -6.0 * t8;
    let t16 = t14 * t15;
    let t17 = 0.6666666666666666 - t3;
    let t18 = 3.0 * t3;
    let t19 = t17 * t18;
    let t20 = q[Q1] * t16;
    let t21 = q[Q2] * t19;
    let t22 = t20 + t21;
    let t23 = qd[Q1] * t7;
    let t24 = qd[Q2] * t10;
    let t25 = t23 + t24;
    let t26 = 0.5 - t3;
    let t27 = t2 * t2;
    let t28 = -12.0 * t27;
    let t29 = t26 * t28;
    let t30 = 0.3333333333333333 - t3;
    let t31 = 6.0 * t2;
    let t32 = t30 * t31;
    let t33 = q[Q1] * t29;
    let t34 = q[Q2] * t32;
    let t35 = t33 + t34;
    let t36 = qd[Q1] * t16;
    let t37 = qd[Q2] * t19;
    let t38 = t36 + t37;
    let t39 = qd[Q1] * t29;
    let t40 = qd[Q2] * t32;
    let t41 = t39 + t40;
    let t42 = p.m * t7;
    let t43 = t7 * t42;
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
    out.rhs_position[Q1][Q1] = t53;
    let t54 = p.m * t10;
    let t55 = t7 * t54;
    let t56 = p.l * p.l;
    let t57 = p.rho_a * t56;
    let t58 = 0.05238095238095238 * t57;
    let t59 = t55 - t58;
    let t60 = t47 * t59;
    let t61 = t32 * t50;
    let t62 = t7 * t61;
    let t63 = t60 - t62;
    out.rhs_position[Q1][Q2] = t63;
    let t64 = q[Q1] * t2;
    let t65 = 0.5 * q[Q2];
    let t66 = t64 - t65;
    let t67 = t27 * t66;
    let t68 = t16 * t35;
    let t69 = qd[THETA] - t38;
    let t70 = t16 * t69;
    let t71 = t7 * t41;
    let t72 = t71 - t70;
    let t73 = t7 * t22;
    let t74 = t13 * t16;
    let t75 = t73 + t74;
    let t76 = t47 * t75;
    let t77 = t0 * p.g;
    let t78 = t16 * t77;
    let t79 = 0.5 * t44;
    let t80 = t10 * t51;
    let t81 = t60 - t80;
    out.rhs_position[Q2][Q1] = t81;
    let t82 = t10 * t54;
    let t83 = 0.009523809523809525 * t44;
    let t84 = t56 * t83;
    let t85 = t82 + t84;
    let t86 = t47 * t85;
    let t87 = t10 * t61;
    let t88 = t86 - t87;
    out.rhs_position[Q2][Q2] = t88;
    let t89 = t19 * t35;
    let t90 = t19 * t69;
    let t91 = t10 * t41;
    let t92 = t91 - t90;
    let t93 = t10 * t22;
    let t94 = t13 * t19;
    let t95 = t93 + t94;
    let t96 = t47 * t95;
    let t97 = t19 * t77;
    let t98 = qd[U] * t35;
    let t99 = 2.0 * t38;
    let t100 = t98 + t99;
    let t101 = qd[U] * t100;
    let t102 = t13 * t47;
    let t103 = t77 + t102;
    let t104 = t101 - t103;
    let t105 = t16 * t104;
    let t106 = t29 * t49;
    let t107 = t7 * t47;
    let t108 = t107 - t106;
    let t109 = t22 * t108;
    let t110 = t109 - t105;
    let t111 = p.m * t110;
    out.rhs_position[U][Q1] = t111;
    let t112 = t19 * t104;
    let t113 = t32 * t49;
    let t114 = t10 * t47;
    let t115 = t114 - t113;
    let t116 = t22 * t115;
    let t117 = t116 - t112;
    let t118 = p.m * t117;
    out.rhs_position[U][Q2] = t118;
    let t119 = t35 * t35;
    let t120 = t22 * t41;
    let t121 = t35 * t38;
    let t122 = t120 + t121;
    let t123 = t22 * t22;
    let t124 = t13 * t35;
    let t125 = 1.0 + t123;
    let t126 = t124 + t125;
    let t127 = qd[THETA] * t126;
    let t128 = t127 - t99;
    let t129 = qd[THETA] * t128;
    let t130 = t35 * t77;
    let t131 = t1 * t22;
    let t132 = t0 + t131;
    let t133 = p.g * t132;
    let t134 = p.m * t133;
    let t135 = -t134;
    out.rhs_position[U][THETA] = t135;
    let t136 = qd[U] * t75;
    let t137 = t7 * t25;
    let t138 = t136 + t137;
    let t139 = p.m * t138;
    let t140 = p.l * qd[Q2];
    let t141 = 0.14102564102564102 * t140;
    let t142 = qd[Q1] - t141;
    let t143 = t45 * t142;
    let t144 = t139 + t143;
    let t145 = q[U] * t106;
    let t146 = p.g * t1;
    let t147 = t7 * t146;
    let t148 = t145 - t147;
    let t149 = p.m * t148;
    let t150 = t79 * t146;
    let t151 = qd[U] * t95;
    let t152 = t10 * t25;
    let t153 = t151 + t152;
    let t154 = p.m * t153;
    let t155 = 0.18181818181818182 * t140;
    let t156 = qd[Q1] - t155;
    let t157 = t58 * t156;
    let t158 = t154 - t157;
    let t159 = q[U] * t113;
    let t160 = t10 * t146;
    let t161 = t159 - t160;
    let t162 = p.m * t161;
    let t163 = 0.08333333333333333 * t57;
    let t164 = t146 * t163;
    let t165 = q[U] * t41;
    let t166 = t38 + t165;
    let t167 = t166 - t127;
    let t168 = t22 * t25;
    let t169 = t13 * t38;
    let t170 = t168 + t169;
    let t171 = q[Q2] * t0;
    let t172 = 6.0 * t1;
    let t173 = t171 - t172;
    let t174 = p.l * t173;
    let t175 = 6.0 * q[Q1];
    let t176 = t0 * t175;
    let t177 = t176 - t174;
    let t178 = q[U] * t1;
    let t179 = t0 * t13;
    let t180 = t178 - t179;
    let t181 = p.m * t180;
    let t182 = p.m * qd[U];
    let t183 = t16 * t182;
    let t184 = -2.0 * t7;
    let t185 = t183 * t184;
    out.rhs_velocity[Q1][Q1] = t185;
    let t186 = t19 * t182;
    let t187 = t184 * t186;
    out.rhs_velocity[Q1][Q2] = t187;
    let t188 = t98 - t69;
    let t189 = p.m * t188;
    let t190 = t184 * t189;
    out.rhs_velocity[Q1][U] = t190;
    let t191 = p.l * q[Q2];
    let t192 = 0.14102564102564102 * t191;
    let t193 = q[Q1] - t192;
    let t194 = t44 * t193;
    let t195 = p.m * t13;
    let t196 = 2.6923076923076925 * t7;
    let t197 = t195 * t196;
    let t198 = t194 + t197;
    let t199 = qd[THETA] * t198;
    let t200 = t182 * t196;
    let t201 = t199 + t200;
    let t202 = 0.7428571428571429 * t201;
    out.rhs_velocity[Q1][THETA] = t202;
    let t203 = -2.0 * t10;
    let t204 = t183 * t203;
    out.rhs_velocity[Q2][Q1] = t204;
    let t205 = t186 * t203;
    out.rhs_velocity[Q2][Q2] = t205;
    let t206 = t189 * t203;
    out.rhs_velocity[Q2][U] = t206;
    let t207 = 0.18181818181818182 * t191;
    let t208 = q[Q1] - t207;
    let t209 = t57 * t208;
    let t210 = 19.09090909090909 * t10;
    let t211 = t195 * t210;
    let t212 = t209 - t211;
    let t213 = qd[THETA] * t212;
    let t214 = t182 * t210;
    let t215 = t213 - t214;
    let t216 = -0.10476190476190476 * t215;
    out.rhs_velocity[Q2][THETA] = t216;
    let t217 = qd[U] * t22;
    let t218 = t16 * t217;
    let t219 = qd[THETA] * t7;
    let t220 = t218 + t219;
    let t221 = -2.0 * p.m;
    let t222 = t220 * t221;
    out.rhs_velocity[U][Q1] = t222;
    let t223 = t19 * t217;
    let t224 = qd[THETA] * t10;
    let t225 = t223 + t224;
    let t226 = t221 * t225;
    out.rhs_velocity[U][Q2] = t226;
    let t227 = t38 + t98;
    let t228 = t22 * t221;
    let t229 = t227 * t228;
    out.rhs_velocity[U][U] = t229;
    let t230 = t13 * t22;
    let t231 = q[U] + t230;
    let t232 = qd[THETA] * t231;
    let t233 = t232 - t25;
    let t234 = 2.0 * p.m;
    let t235 = t233 * t234;
    out.rhs_velocity[U][THETA] = t235;
    let t236 = 2.6923076923076925 * q[U];
    let t237 = t183 * t236;
    let t238 = t237 - t199;
    let t239 = 0.7428571428571429 * t238;
    out.rhs_velocity[THETA][Q1] = t239;
    let t240 = 19.09090909090909 * q[U];
    let t241 = t186 * t240;
    let t242 = t213 + t241;
    let t243 = 0.10476190476190476 * t242;
    out.rhs_velocity[THETA][Q2] = t243;
    let t244 = q[U] * t188;
    let t245 = qd[THETA] * t230;
    let t246 = t244 - t245;
    let t247 = t234 * t246;
    out.rhs_velocity[THETA][U] = t247;
    let t248 = qd[Q1] * t193;
    let t249 = t141 * t208;
    let t250 = t248 - t249;
    let t251 = t44 * t250;
    let t252 = qd[U] * t231;
    let t253 = t13 * t25;
    let t254 = t252 + t253;
    let t255 = 2.6923076923076925 * p.m;
    let t256 = t254 * t255;
    let t257 = t251 + t256;
    let t258 = -0.7428571428571429 * t257;
    out.rhs_velocity[THETA][THETA] = t258;
    let t259 = p.m * qdd[U];
    let t260 = t16 * t259;
    let t261 = t7 * t260;
    out.mass_position[Q1][Q1] = t261;
    let t262 = t19 * t259;
    let t263 = t7 * t262;
    out.mass_position[Q1][Q2] = t263;
    let t264 = qdd[U] * t35;
    let t265 = qdd[Q1] * t16;
    let t266 = qdd[Q2] * t19;
    let t267 = qdd[U] * t22;
    let t268 = qdd[Q2] * t10;
    let t269 = q[U] * qdd[THETA];
    let t270 = t269 - t268;
    let t271 = t10 * t260;
    out.mass_position[Q2][Q1] = t271;
    let t272 = t10 * t262;
    out.mass_position[Q2][Q2] = t272;
    let t273 = qdd[Q1] * t7;
    let t274 = t270 - t273;
    let t275 = 0.5 * t274;
    let t276 = t275 - t267;
    let t277 = qdd[THETA] * t7;
    let t278 = qdd[THETA] * t10;
    let t279 = t265 + t266;
    let t280 = t22 * t279;
    let t281 = q[U] * t16;
    let t282 = q[U] * t19;
    let t283 = 2.0 * qdd[THETA];
    let t284 = t230 * t283;
    let t285 = -12.0 * t67;
    let t286 = t7 * t285;
    let t287 = t286 - t68;
    let t288 = qd[U] * t287;
    let t289 = -2.0 * t72;
    let t290 = t288 + t289;
    let t291 = qd[U] * t290;
    let t292 = t76 + t78;
    let t293 = t291 + t292;
    let t294 = p.m * t293;
    out.rhs_position[Q1][U] = t294;
    let t295 = t79 - t42;
    let t296 = t146 * t295;
    out.rhs_position[Q1][THETA] = t296;
    let t297 = t10 * t285;
    let t298 = t297 - t89;
    let t299 = qd[U] * t298;
    let t300 = -2.0 * t92;
    let t301 = t299 + t300;
    let t302 = qd[U] * t301;
    let t303 = t96 + t97;
    let t304 = t302 + t303;
    let t305 = p.m * t304;
    out.rhs_position[Q2][U] = t305;
    let t306 = -0.08333333333333333 * t57;
    let t307 = t306 - t54;
    let t308 = t146 * t307;
    out.rhs_position[Q2][THETA] = t308;
    let t309 = t22 * t285;
    let t310 = t309 - t119;
    let t311 = qd[U] * t310;
    let t312 = -2.0 * t122;
    let t313 = t311 + t312;
    let t314 = qd[U] * t313;
    let t315 = t130 + t314;
    let t316 = t129 + t315;
    let t317 = p.m * t316;
    out.rhs_position[U][U] = t317;
    let t318 = -2.0 * qd[THETA];
    let t319 = t144 * t318;
    let t320 = t149 + t150;
    let t321 = t319 + t320;
    out.rhs_position[THETA][Q1] = t321;
    let t322 = t158 * t318;
    let t323 = t162 - t164;
    let t324 = t322 + t323;
    out.rhs_position[THETA][Q2] = t324;
    let t325 = 12.0 * t14;
    let t326 = t66 * t325;
    let t327 = t35 + t326;
    let t328 = qd[U] * t327;
    let t329 = 2.0 * t167;
    let t330 = t328 + t329;
    let t331 = qd[U] * t330;
    let t332 = t170 * t318;
    let t333 = t332 - t133;
    let t334 = t331 + t333;
    let t335 = p.m * t334;
    out.rhs_position[THETA][U] = t335;
    let t336 = 0.08333333333333333 * t44;
    let t337 = t177 * t336;
    let t338 = t181 + t337;
    let t339 = p.g * t338;
    out.rhs_position[THETA][THETA] = t339;
    let t340 = t267 - t270;
    let t341 = t16 * t340;
    let t342 = 2.0 * t265;
    let t343 = qdd[THETA] - t264;
    let t344 = t266 + t342;
    let t345 = t344 - t343;
    let t346 = t7 * t345;
    let t347 = t341 + t346;
    let t348 = p.m * t347;
    out.mass_position[Q1][U] = t348;
    let t349 = t273 - t269;
    let t350 = t267 + t349;
    let t351 = t19 * t350;
    let t352 = 2.0 * t266;
    let t353 = t265 + t352;
    let t354 = t353 - t343;
    let t355 = t10 * t354;
    let t356 = t351 + t355;
    let t357 = p.m * t356;
    out.mass_position[Q2][U] = t357;
    let t358 = -2.0 * t276;
    let t359 = t16 * t358;
    let t360 = t277 + t359;
    let t361 = p.m * t360;
    out.mass_position[U][Q1] = t361;
    let t362 = t19 * t358;
    let t363 = t278 + t362;
    let t364 = p.m * t363;
    out.mass_position[U][Q2] = t364;
    let t365 = t35 * t358;
    let t366 = t280 + t365;
    let t367 = p.m * t366;
    out.mass_position[U][U] = t367;
    let t368 = t7 - t281;
    let t369 = t259 * t368;
    let t370 = 0.7428571428571429 * qdd[THETA];
    let t371 = t198 * t370;
    let t372 = t369 + t371;
    out.mass_position[THETA][Q1] = t372;
    let t373 = -0.10476190476190476 * qdd[THETA];
    let t374 = t212 * t373;
    let t375 = t10 - t282;
    let t376 = t259 * t375;
    let t377 = t374 + t376;
    out.mass_position[THETA][Q2] = t377;
    let t378 = t283 - t264;
    let t379 = t378 - t279;
    let t380 = q[U] * t379;
    let t381 = t268 + t273;
    let t382 = t284 - t381;
    let t383 = t380 + t382;
    let t384 = p.m * t383;
    out.mass_position[THETA][U] = t384;
    out.rhs_input[Q1][IN_TAU] = 0.0;
    out.rhs_input[Q1][IN_F] = 0.0;
    out.rhs_input[Q2][IN_TAU] = 0.0;
    out.rhs_input[Q2][IN_F] = 0.0;
    out.rhs_input[U][IN_TAU] = 0.0;
    out.rhs_input[U][IN_F] = 1.0;
    out.rhs_input[THETA][IN_TAU] = 1.0;
    out.rhs_input[THETA][IN_F] = 0.0;
    out.mass_position[Q1][THETA] = 0.0;
    out.mass_position[Q2][THETA] = 0.0;
    out.mass_position[U][THETA] = 0.0;
    out.mass_position[THETA][THETA] = 0.0;
}
/// Evaluates the positions of the `shape` items (`x`, `y` and, for a shape in space, `z` of each point, shape after shape), what pictures of the arm draw.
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
    out[2] = t10;
    let t11 = q[Q2] * t5;
    let t12 = q[Q1] * t1;
    let t13 = 5.565217391304348 * t2;
    let t14 = t12 + t13;
    let t15 = 3.066666666666667 * t14;
    let t16 = t11 - t15;
    let t17 = -0.003662109375 * t16;
    out[3] = t17;
    let t18 = 2.909090909090909 * t5;
    let t19 = t18 - t4;
    let t20 = 3.142857142857143 * t19;
    let t21 = t3 + t20;
    let t22 = 0.013671875 * t21;
    out[4] = t22;
    let t23 = 2.909090909090909 * t2;
    let t24 = t12 + t23;
    let t25 = 3.142857142857143 * t24;
    let t26 = t11 - t25;
    let t27 = -0.013671875 * t26;
    out[5] = t27;
    let t28 = 2.0317460317460316 * t5;
    let t29 = t28 - t4;
    let t30 = 3.230769230769231 * t29;
    let t31 = t3 + t30;
    let t32 = 0.028564453125 * t31;
    out[6] = t32;
    let t33 = 2.0317460317460316 * t2;
    let t34 = t12 + t33;
    let t35 = 3.230769230769231 * t34;
    let t36 = t11 - t35;
    let t37 = -0.028564453125 * t36;
    out[7] = t37;
    let t38 = 1.6 * t5;
    let t39 = t38 - t4;
    let t40 = 3.3333333333333335 * t39;
    let t41 = t3 + t40;
    let t42 = 0.046875 * t41;
    out[8] = t42;
    let t43 = 1.6 * t2;
    let t44 = t12 + t43;
    let t45 = 3.3333333333333335 * t44;
    let t46 = t11 - t45;
    let t47 = -0.046875 * t46;
    out[9] = t47;
    let t48 = 1.3473684210526315 * t5;
    let t49 = t48 - t4;
    let t50 = 3.4545454545454546 * t49;
    let t51 = t3 + t50;
    let t52 = 0.067138671875 * t51;
    out[10] = t52;
    let t53 = 1.3473684210526315 * t2;
    let t54 = t12 + t53;
    let t55 = 3.4545454545454546 * t54;
    let t56 = t11 - t55;
    let t57 = -0.067138671875 * t56;
    out[11] = t57;
    let t58 = 1.1851851851851851 * t5;
    let t59 = t58 - t4;
    let t60 = 3.6 * t59;
    let t61 = t3 + t60;
    let t62 = 0.087890625 * t61;
    out[12] = t62;
    let t63 = 1.1851851851851851 * t2;
    let t64 = t12 + t63;
    let t65 = 3.6 * t64;
    let t66 = t11 - t65;
    let t67 = -0.087890625 * t66;
    out[13] = t67;
    let t68 = 1.0756302521008403 * t5;
    let t69 = t68 - t4;
    let t70 = 3.7777777777777777 * t69;
    let t71 = t3 + t70;
    let t72 = 0.107666015625 * t71;
    out[14] = t72;
    let t73 = 1.0756302521008403 * t2;
    let t74 = t12 + t73;
    let t75 = 3.7777777777777777 * t74;
    let t76 = t11 - t75;
    let t77 = -0.107666015625 * t76;
    out[15] = t77;
    let t78 = t5 - t4;
    out[32] = t78;
    let t79 = 4.0 * t78;
    let t80 = t3 + t79;
    let t81 = 0.125 * t80;
    out[16] = t81;
    let t82 = t2 + t12;
    out[33] = t82;
    let t83 = 4.0 * t82;
    let t84 = t11 - t83;
    let t85 = -0.125 * t84;
    out[17] = t85;
    let t86 = 0.9481481481481482 * t5;
    let t87 = t86 - t4;
    let t88 = 4.285714285714286 * t87;
    let t89 = t3 + t88;
    let t90 = 0.138427734375 * t89;
    out[18] = t90;
    let t91 = 0.9481481481481482 * t2;
    let t92 = t12 + t91;
    let t93 = 4.285714285714286 * t92;
    let t94 = t11 - t93;
    let t95 = -0.138427734375 * t94;
    out[19] = t95;
    let t96 = 0.9142857142857143 * t5;
    let t97 = t96 - t4;
    let t98 = 4.666666666666667 * t97;
    let t99 = t3 + t98;
    let t100 = 0.146484375 * t99;
    out[20] = t100;
    let t101 = 0.9142857142857143 * t2;
    let t102 = t12 + t101;
    let t103 = 4.666666666666667 * t102;
    let t104 = t11 - t103;
    let t105 = -0.146484375 * t104;
    out[21] = t105;
    let t106 = 0.8951048951048951 * t5;
    let t107 = t106 - t4;
    let t108 = 5.2 * t107;
    let t109 = t3 + t108;
    let t110 = 0.147705078125 * t109;
    out[22] = t110;
    let t111 = 0.8951048951048951 * t2;
    let t112 = t12 + t111;
    let t113 = 5.2 * t112;
    let t114 = t11 - t113;
    let t115 = -0.147705078125 * t114;
    out[23] = t115;
    let t116 = 0.8888888888888888 * t5;
    let t117 = t116 - t4;
    let t118 = 6.0 * t117;
    let t119 = t3 + t118;
    let t120 = 0.140625 * t119;
    out[24] = t120;
    let t121 = 0.8888888888888888 * t2;
    let t122 = t12 + t121;
    let t123 = 6.0 * t122;
    let t124 = t11 - t123;
    let t125 = -0.140625 * t124;
    out[25] = t125;
    let t126 = 7.333333333333333 * t107;
    let t127 = t3 + t126;
    let t128 = 0.123779296875 * t127;
    out[26] = t128;
    let t129 = 7.333333333333333 * t112;
    let t130 = t11 - t129;
    let t131 = -0.123779296875 * t130;
    out[27] = t131;
    let t132 = 10.0 * t97;
    let t133 = t3 + t132;
    let t134 = 0.095703125 * t133;
    out[28] = t134;
    let t135 = 10.0 * t102;
    let t136 = t11 - t135;
    let t137 = -0.095703125 * t136;
    out[29] = t137;
    let t138 = 18.0 * t87;
    let t139 = t3 + t138;
    let t140 = 0.054931640625 * t139;
    out[30] = t140;
    let t141 = 18.0 * t92;
    let t142 = t11 - t141;
    let t143 = -0.054931640625 * t142;
    out[31] = t143;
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
    out[34] = t157;
    let t158 = t1 * t147;
    let t159 = t158 - t0;
    let t160 = q[U] * t159;
    let t161 = t1 * t155;
    let t162 = t161 - t160;
    out[35] = t162;
    out[0] = 0.0;
    out[1] = 0.0;
}
/// The parameters with the 15 values of the parameters alone that [`accelerations_prepared`] reads (19 operations: 0 adds, 18 multiplies, 1 divides, 0 calls), computed once per parameter set by [`Prepared::new`] so that a time step repeats none of them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Prepared {
    params: Params,
    values: [f64; 15],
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
        let t0 = 1.0 / p.l;
        let t1 = -6.0 * t0;
        let t2 = t0 * t0;
        let t3 = p.l * p.rho_a;
        let t4 = 0.37142857142857144 * t3;
        let t5 = p.l * p.l;
        let t6 = p.rho_a * t5;
        let t7 = 0.05238095238095238 * t6;
        let t8 = 0.35 * t6;
        let t9 = p.l * t6;
        let t10 = 0.009523809523809525 * t9;
        let t11 = 0.3333333333333333 * t9;
        let t12 = 32.30769230769231 * p.ei;
        let t13 = t2 * t12;
        let t14 = 114.54545454545455 * p.ei;
        let t15 = t0 * t14;
        let t16 = 2.6923076923076925 * p.m;
        let t17 = -0.05 * t9;
        let t18 = 0.08333333333333333 * t3;
        Prepared {
            params: *p,
            values: [t0, t1, t2, t3, t4, t6, t7, t8, t10, t11, t13, t15, t16, t17, t18],
        }
    }
    /// The parameters the values were computed from.
    pub fn params(&self) -> &Params {
        &self.params
    }
}
/// [`accelerations`] with the values of the parameters alone read from `prepared` (228 operations: 76 adds, 148 multiplies, 2 divides, 2 calls; the other 19 run in [`Prepared::new`]).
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
    qd: &[f64; N],
    inputs: &[f64; NU],
    qdd: &mut [f64; N],
) -> ::core::result::Result<(), ::flexlink_kernel_api::NotPositiveDefinite> {
    let p = &prepared.params;
    let c = &prepared.values;
    let t0 = cos(q[THETA]);
    let t1 = sin(q[THETA]);
    let t2 = q[U] * c[0];
    let t3 = 1.5 - t2;
    let t4 = -2.0 * t2;
    let t5 = t2 * t3;
    let t6 = t4 * t5;
    let t7 = 1.0 - t2;
    let t8 = t2 * t7;
    let t9 = q[U] * t8;
    let t10 = q[Q1] * t6;
    let t11 = q[Q2] * t9;
    let t12 = t10 + t11;
    let t13 = t8 * c[1];
    let t14 = 0.6666666666666666 - t2;
    let t15 = 3.0 * t2;
    let t16 = t14 * t15;
    let t17 = q[Q1] * t13;
    let t18 = q[Q2] * t16;
    let t19 = t17 + t18;
    let t20 = qd[Q1] * t6;
    let t21 = qd[Q2] * t9;
    let t22 = t20 + t21;
    let t23 = 0.5 - t2;
    let t24 = 0.3333333333333333 - t2;
    let t25 = -12.0 * q[Q1];
    let t26 = c[2] * t25;
    let t27 = t23 * t26;
    let t28 = 6.0 * q[Q2];
    let t29 = c[0] * t28;
    let t30 = t24 * t29;
    let t31 = t27 + t30;
    let t32 = qd[Q1] * t13;
    let t33 = qd[Q2] * t16;
    let t34 = t32 + t33;
    let t35 = p.m * t6;
    let t36 = t6 * t35;
    let t37 = t36 + c[4];
    let t38 = p.m * t9;
    let t39 = t6 * t38;
    let t40 = t39 - c[6];
    let t41 = p.m * t19;
    let t42 = t6 * t41;
    let t43 = q[U] * p.m;
    let t44 = t6 * t43;
    let t45 = c[7] - t44;
    let t46 = t9 * t38;
    let t47 = t46 + c[8];
    let t48 = t9 * t41;
    let t49 = q[U] * t38;
    let t50 = t19 * t19;
    let t51 = 1.0 + t50;
    let t52 = p.m * t51;
    let t53 = q[U] * t19;
    let t54 = q[U] * t43;
    let t55 = p.l * q[Q2];
    let t56 = 0.14102564102564102 * t55;
    let t57 = q[Q1] - t56;
    let t58 = 0.18181818181818182 * t55;
    let t59 = q[Q1] - t58;
    let t60 = p.m * t12;
    let t61 = t12 * t60;
    let t62 = q[Q1] * c[4];
    let t63 = t57 * t62;
    let t64 = q[Q2] * c[6];
    let t65 = t59 * t64;
    let t66 = t54 + c[9];
    let t67 = t63 - t65;
    let t68 = t66 + t67;
    let t69 = t61 + t68;
    let t70 = qd[U] * t31;
    let t71 = t34 - qd[THETA];
    let t72 = 2.0 * t71;
    let t73 = t70 + t72;
    let t74 = qd[U] * t73;
    let t75 = qd[THETA] * qd[THETA];
    let t76 = t12 * t75;
    let t77 = t0 * p.g;
    let t78 = t76 + t77;
    let t79 = t78 - t74;
    let t80 = p.m * t79;
    let t81 = t6 * t80;
    let t82 = t57 * t75;
    let t83 = 1.3461538461538463 * t77;
    let t84 = t82 - t83;
    let t85 = c[3] * t84;
    let t86 = q[Q1] * c[0];
    let t87 = 0.5 * q[Q2];
    let t88 = t86 - t87;
    let t89 = t88 * c[10];
    let t90 = t89 - t85;
    let t91 = 0.37142857142857144 * t90;
    let t92 = t81 - t91;
    let t93 = t9 * t80;
    let t94 = t59 * t75;
    let t95 = 1.5909090909090908 * t77;
    let t96 = t94 - t95;
    let t97 = c[5] * t96;
    let t98 = 0.6666666666666666 * q[Q2];
    let t99 = t86 - t98;
    let t100 = t99 * c[11];
    let t101 = t100 - t97;
    let t102 = 0.05238095238095238 * t101;
    let t103 = t93 + t102;
    let t104 = 2.0 * t34;
    let t105 = t70 + t104;
    let t106 = qd[U] * t105;
    let t107 = t78 - t106;
    let t108 = t19 * t107;
    let t109 = q[U] * qd[THETA];
    let t110 = 2.0 * t22;
    let t111 = t109 - t110;
    let t112 = qd[THETA] * t111;
    let t113 = p.g * t1;
    let t114 = t112 - t113;
    let t115 = t108 + t114;
    let t116 = p.m * t115;
    let t117 = inputs[IN_F] + t116;
    let t118 = qd[Q1] * t57;
    let t119 = p.l * qd[Q2];
    let t120 = 0.14102564102564102 * t119;
    let t121 = t59 * t120;
    let t122 = t118 - t121;
    let t123 = c[3] * t122;
    let t124 = t12 * t19;
    let t125 = q[U] + t124;
    let t126 = qd[U] * t125;
    let t127 = t12 * t22;
    let t128 = t126 + t127;
    let t129 = t128 * c[12];
    let t130 = t123 + t129;
    let t131 = q[Q2] * t1;
    let t132 = 6.0 * t0;
    let t133 = t131 + t132;
    let t134 = p.l * t133;
    let t135 = 6.0 * q[Q1];
    let t136 = t1 * t135;
    let t137 = t136 - t134;
    let t138 = q[U] * t0;
    let t139 = t1 * t12;
    let t140 = t138 + t139;
    let t141 = p.m * t140;
    let t142 = t43 * t106;
    let t143 = c[13] - t49;
    let t144 = t12 - t53;
    let t145 = p.m * t144;
    let t146 = t137 * c[14];
    let t147 = t146 - t141;
    let t148 = p.g * t147;
    let t149 = -0.7428571428571429 * qd[THETA];
    let t150 = t130 * t149;
    let t151 = inputs[IN_TAU] + t142;
    let t152 = t148 + t151;
    let t153 = t150 + t152;
    let t154 = t37 * t47;
    let t155 = t40 * t40;
    let t156 = t154 - t155;
    let t157 = t42 * t47;
    let t158 = t40 * t48;
    let t159 = t157 - t158;
    let t160 = t45 * t47;
    let t161 = t40 * t143;
    let t162 = t160 - t161;
    let t163 = t37 * t48;
    let t164 = t40 * t42;
    let t165 = t163 - t164;
    let t166 = t37 * t143;
    let t167 = t40 * t45;
    let t168 = t166 - t167;
    let t169 = t52 * t156;
    let t170 = t42 * t159;
    let t171 = t169 - t170;
    let t172 = t48 * t165;
    let t173 = t171 - t172;
    let t174 = t145 * t156;
    let t175 = t42 * t162;
    let t176 = t174 - t175;
    let t177 = t48 * t168;
    let t178 = t176 - t177;
    let t179 = t69 * t156;
    let t180 = t45 * t162;
    let t181 = t179 - t180;
    let t182 = t143 * t168;
    let t183 = t181 - t182;
    let t184 = t117 * t156;
    let t185 = t92 * t159;
    let t186 = t184 - t185;
    let t187 = t103 * t165;
    let t188 = t186 - t187;
    let t189 = t153 * t156;
    let t190 = t92 * t162;
    let t191 = t189 - t190;
    let t192 = t103 * t168;
    let t193 = t191 - t192;
    let t194 = t173 * t183;
    let t195 = t178 * t178;
    let t196 = t194 - t195;
    let t197 = t156 * t173;
    let t198 = 1.0 / t156;
    let t199 = 1.0 / t196;
    let t200 = t183 * t188;
    let t201 = t178 * t193;
    let t202 = t200 - t201;
    let t203 = t173 * t193;
    let t204 = t178 * t188;
    let t205 = t203 - t204;
    let t206 = t199 * t202;
    let t207 = t199 * t205;
    let t208 = t47 * t92;
    let t209 = t40 * t103;
    let t210 = t208 - t209;
    let t211 = t37 * t103;
    let t212 = t40 * t92;
    let t213 = t211 - t212;
    let t214 = t198 * t210;
    let t215 = t198 * t213;
    let t216 = t159 * t198;
    let t217 = t162 * t198;
    let t218 = t165 * t198;
    let t219 = t168 * t198;
    let t220 = t206 * t216;
    let t221 = t214 - t220;
    let t222 = t207 * t217;
    let t223 = t221 - t222;
    let t224 = t206 * t218;
    let t225 = t215 - t224;
    let t226 = t207 * t219;
    let t227 = t225 - t226;
    if !(t37 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: Q1,
            value: t37,
        });
    }
    if !(t156 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: Q2,
            value: t156 / t37,
        });
    }
    if !(t173 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: U,
            value: t173 / t156,
        });
    }
    if !(t196 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: THETA,
            value: t196 / t197,
        });
    }
    qdd[Q1] = t223;
    qdd[Q2] = t227;
    qdd[U] = t206;
    qdd[THETA] = t207;
    ::core::result::Result::Ok(())
}
/// The accelerations `qdd = M^-1 (r - K q)` at one state: M, r and a straight-line block `L D L^T` (2x2 pivot blocks, adjugate form) solve for this model's size, skipping the 0 identically zero entries of M's upper triangle (247 operations: 76 adds, 166 multiplies, 3 divides, 2 calls, 4 entries of L). Returns the first pivot that is not positive, leaving `qdd` untouched, when M is not positive definite. The same as [`accelerations_prepared`] of [`Prepared::new`]`(p)`, bit for bit; a caller that keeps the parameters fixed prepares them once.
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
    qd: &[[f64; L]; N],
    inputs: &[[f64; L]; NU],
    qdd: &mut [[f64; L]; N],
) -> ::core::result::Result<(), ::flexlink_kernel_api::LaneNotPositiveDefinite> {
    let p = &prepared.params;
    let c = &prepared.values;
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
    let t2 = q[U] * c[0];
    let t3 = 1.5 - t2;
    let t4 = -2.0 * t2;
    let t5 = t2 * t3;
    let t6 = t4 * t5;
    let t7 = 1.0 - t2;
    let t8 = t2 * t7;
    let t9 = q[U] * t8;
    let t10 = q[Q1] * t6;
    let t11 = q[Q2] * t9;
    let t12 = t10 + t11;
    let t13 = t8 * c[1];
    let t14 = 0.6666666666666666 - t2;
    let t15 = 3.0 * t2;
    let t16 = t14 * t15;
    let t17 = q[Q1] * t13;
    let t18 = q[Q2] * t16;
    let t19 = t17 + t18;
    let t20 = qd[Q1] * t6;
    let t21 = qd[Q2] * t9;
    let t22 = t20 + t21;
    let t23 = 0.5 - t2;
    let t24 = 0.3333333333333333 - t2;
    let t25 = -12.0 * q[Q1];
    let t26 = c[2] * t25;
    let t27 = t23 * t26;
    let t28 = 6.0 * q[Q2];
    let t29 = c[0] * t28;
    let t30 = t24 * t29;
    let t31 = t27 + t30;
    let t32 = qd[Q1] * t13;
    let t33 = qd[Q2] * t16;
    let t34 = t32 + t33;
    let t35 = p.m * t6;
    let t36 = t6 * t35;
    let t37 = t36 + c[4];
    let t38 = p.m * t9;
    let t39 = t6 * t38;
    let t40 = t39 - c[6];
    let t41 = p.m * t19;
    let t42 = t6 * t41;
    let t43 = q[U] * p.m;
    let t44 = t6 * t43;
    let t45 = c[7] - t44;
    let t46 = t9 * t38;
    let t47 = t46 + c[8];
    let t48 = t9 * t41;
    let t49 = q[U] * t38;
    let t50 = t19 * t19;
    let t51 = 1.0 + t50;
    let t52 = p.m * t51;
    let t53 = q[U] * t19;
    let t54 = q[U] * t43;
    let t55 = p.l * q[Q2];
    let t56 = 0.14102564102564102 * t55;
    let t57 = q[Q1] - t56;
    let t58 = 0.18181818181818182 * t55;
    let t59 = q[Q1] - t58;
    let t60 = p.m * t12;
    let t61 = t12 * t60;
    let t62 = q[Q1] * c[4];
    let t63 = t57 * t62;
    let t64 = q[Q2] * c[6];
    let t65 = t59 * t64;
    let t66 = t54 + c[9];
    let t67 = t63 - t65;
    let t68 = t66 + t67;
    let t69 = t61 + t68;
    let t70 = qd[U] * t31;
    let t71 = t34 - qd[THETA];
    let t72 = 2.0 * t71;
    let t73 = t70 + t72;
    let t74 = qd[U] * t73;
    let t75 = qd[THETA] * qd[THETA];
    let t76 = t12 * t75;
    let t77 = t0 * p.g;
    let t78 = t76 + t77;
    let t79 = t78 - t74;
    let t80 = p.m * t79;
    let t81 = t6 * t80;
    let t82 = t57 * t75;
    let t83 = 1.3461538461538463 * t77;
    let t84 = t82 - t83;
    let t85 = c[3] * t84;
    let t86 = q[Q1] * c[0];
    let t87 = 0.5 * q[Q2];
    let t88 = t86 - t87;
    let t89 = t88 * c[10];
    let t90 = t89 - t85;
    let t91 = 0.37142857142857144 * t90;
    let t92 = t81 - t91;
    let t93 = t9 * t80;
    let t94 = t59 * t75;
    let t95 = 1.5909090909090908 * t77;
    let t96 = t94 - t95;
    let t97 = c[5] * t96;
    let t98 = 0.6666666666666666 * q[Q2];
    let t99 = t86 - t98;
    let t100 = t99 * c[11];
    let t101 = t100 - t97;
    let t102 = 0.05238095238095238 * t101;
    let t103 = t93 + t102;
    let t104 = 2.0 * t34;
    let t105 = t70 + t104;
    let t106 = qd[U] * t105;
    let t107 = t78 - t106;
    let t108 = t19 * t107;
    let t109 = q[U] * qd[THETA];
    let t110 = 2.0 * t22;
    let t111 = t109 - t110;
    let t112 = qd[THETA] * t111;
    let t113 = p.g * t1;
    let t114 = t112 - t113;
    let t115 = t108 + t114;
    let t116 = p.m * t115;
    let t117 = inputs[IN_F] + t116;
    let t118 = qd[Q1] * t57;
    let t119 = p.l * qd[Q2];
    let t120 = 0.14102564102564102 * t119;
    let t121 = t59 * t120;
    let t122 = t118 - t121;
    let t123 = c[3] * t122;
    let t124 = t12 * t19;
    let t125 = q[U] + t124;
    let t126 = qd[U] * t125;
    let t127 = t12 * t22;
    let t128 = t126 + t127;
    let t129 = t128 * c[12];
    let t130 = t123 + t129;
    let t131 = q[Q2] * t1;
    let t132 = 6.0 * t0;
    let t133 = t131 + t132;
    let t134 = p.l * t133;
    let t135 = 6.0 * q[Q1];
    let t136 = t1 * t135;
    let t137 = t136 - t134;
    let t138 = q[U] * t0;
    let t139 = t1 * t12;
    let t140 = t138 + t139;
    let t141 = p.m * t140;
    let t142 = t43 * t106;
    let t143 = c[13] - t49;
    let t144 = t12 - t53;
    let t145 = p.m * t144;
    let t146 = t137 * c[14];
    let t147 = t146 - t141;
    let t148 = p.g * t147;
    let t149 = -0.7428571428571429 * qd[THETA];
    let t150 = t130 * t149;
    let t151 = inputs[IN_TAU] + t142;
    let t152 = t148 + t151;
    let t153 = t150 + t152;
    let t154 = t37 * t47;
    let t155 = t40 * t40;
    let t156 = t154 - t155;
    let t157 = t42 * t47;
    let t158 = t40 * t48;
    let t159 = t157 - t158;
    let t160 = t45 * t47;
    let t161 = t40 * t143;
    let t162 = t160 - t161;
    let t163 = t37 * t48;
    let t164 = t40 * t42;
    let t165 = t163 - t164;
    let t166 = t37 * t143;
    let t167 = t40 * t45;
    let t168 = t166 - t167;
    let t169 = t52 * t156;
    let t170 = t42 * t159;
    let t171 = t169 - t170;
    let t172 = t48 * t165;
    let t173 = t171 - t172;
    let t174 = t145 * t156;
    let t175 = t42 * t162;
    let t176 = t174 - t175;
    let t177 = t48 * t168;
    let t178 = t176 - t177;
    let t179 = t69 * t156;
    let t180 = t45 * t162;
    let t181 = t179 - t180;
    let t182 = t143 * t168;
    let t183 = t181 - t182;
    let t184 = t117 * t156;
    let t185 = t92 * t159;
    let t186 = t184 - t185;
    let t187 = t103 * t165;
    let t188 = t186 - t187;
    let t189 = t153 * t156;
    let t190 = t92 * t162;
    let t191 = t189 - t190;
    let t192 = t103 * t168;
    let t193 = t191 - t192;
    let t194 = t173 * t183;
    let t195 = t178 * t178;
    let t196 = t194 - t195;
    let t197 = t156 * t173;
    let t198 = 1.0 / t156;
    let t199 = 1.0 / t196;
    let t200 = t183 * t188;
    let t201 = t178 * t193;
    let t202 = t200 - t201;
    let t203 = t173 * t193;
    let t204 = t178 * t188;
    let t205 = t203 - t204;
    let t206 = t199 * t202;
    let t207 = t199 * t205;
    let t208 = t47 * t92;
    let t209 = t40 * t103;
    let t210 = t208 - t209;
    let t211 = t37 * t103;
    let t212 = t40 * t92;
    let t213 = t211 - t212;
    let t214 = t198 * t210;
    let t215 = t198 * t213;
    let t216 = t159 * t198;
    let t217 = t162 * t198;
    let t218 = t165 * t198;
    let t219 = t168 * t198;
    let t220 = t206 * t216;
    let t221 = t214 - t220;
    let t222 = t207 * t217;
    let t223 = t221 - t222;
    let t224 = t206 * t218;
    let t225 = t215 - t224;
    let t226 = t207 * t219;
    let t227 = t225 - t226;
    for lane in 0..L {
        let d = ::flexlink_kernel_api::Lanes::<L>::from(t37).0[lane];
        if !(d > 0.0) {
            return ::core::result::Result::Err(::flexlink_kernel_api::LaneNotPositiveDefinite {
                lane,
                error: ::flexlink_kernel_api::NotPositiveDefinite {
                    pivot: Q1,
                    value: d,
                },
            });
        }
        let d = ::flexlink_kernel_api::Lanes::<L>::from(t156).0[lane];
        if !(d > 0.0) {
            return ::core::result::Result::Err(::flexlink_kernel_api::LaneNotPositiveDefinite {
                lane,
                error: ::flexlink_kernel_api::NotPositiveDefinite {
                    pivot: Q2,
                    value: d / ::flexlink_kernel_api::Lanes::<L>::from(t37).0[lane],
                },
            });
        }
        let d = ::flexlink_kernel_api::Lanes::<L>::from(t173).0[lane];
        if !(d > 0.0) {
            return ::core::result::Result::Err(::flexlink_kernel_api::LaneNotPositiveDefinite {
                lane,
                error: ::flexlink_kernel_api::NotPositiveDefinite {
                    pivot: U,
                    value: d / ::flexlink_kernel_api::Lanes::<L>::from(t156).0[lane],
                },
            });
        }
        let d = ::flexlink_kernel_api::Lanes::<L>::from(t196).0[lane];
        if !(d > 0.0) {
            return ::core::result::Result::Err(::flexlink_kernel_api::LaneNotPositiveDefinite {
                lane,
                error: ::flexlink_kernel_api::NotPositiveDefinite {
                    pivot: THETA,
                    value: d / ::flexlink_kernel_api::Lanes::<L>::from(t197).0[lane],
                },
            });
        }
    }
    qdd[Q1] = ::flexlink_kernel_api::Lanes::<L>::from(t223).0;
    qdd[Q2] = ::flexlink_kernel_api::Lanes::<L>::from(t227).0;
    qdd[U] = ::flexlink_kernel_api::Lanes::<L>::from(t206).0;
    qdd[THETA] = ::flexlink_kernel_api::Lanes::<L>::from(t207).0;
    ::core::result::Result::Ok(())
}
/// [`accelerations`] of `L` states at once, state `k` in lane `k` of every argument: the same program (247 operations: 76 adds, 166 multiplies, 3 divides, 2 calls) on arrays of `L` values the compiler vectorises, with the values that read no state computed once. Lane `k` of `qdd` is [`accelerations`] of state `k`, bit for bit. Every state's pivots are checked before `qdd` is written; the first state whose mass matrix is not positive definite is the failure value, `qdd` untouched.
pub fn accelerations_batch<const L: usize>(
    p: &Params,
    q: &[[f64; L]; N],
    qd: &[[f64; L]; N],
    inputs: &[[f64; L]; NU],
    qdd: &mut [[f64; L]; N],
) -> ::core::result::Result<(), ::flexlink_kernel_api::LaneNotPositiveDefinite> {
    accelerations_batch_prepared(&Prepared::new(p), q, qd, inputs, qdd)
}
/// The model `beam_particle` as a `flexlink_kernel_api::Kernel`, for `flexlink::Compiled`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Kernel;
impl ::flexlink_kernel_api::Kernel<N> for Kernel {
    type Params = Params;
    type Prepared = Prepared;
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
            dimension: 2,
            unit: "m",
        },
        ::flexlink_kernel_api::Shape {
            name: "payload",
            curve: false,
            points: 1,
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
