// @generated from model/beam_particle_seed.flex by flexlink generate; do not edit.
// eval: 29 outputs, 228 temporaries, 73 adds, 152 multiplies, 1 divides, 2 calls
// mass_and_rhs: 14 outputs, 157 temporaries, 53 adds, 101 multiplies, 1 divides, 2 calls
// mass_matrix: 10 outputs, 48 temporaries, 13 adds, 34 multiplies, 1 divides, 0 calls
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
/// Evaluates M, K, r, T, V, the dissipated power and the outputs at one state, sharing every temporary (228 operations: 73 adds, 152 multiplies, 1 divides, 2 calls).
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
    let t14 = qd[Q1] * t7;
    let t15 = qd[Q2] * t10;
    let t16 = q[U] * qd[THETA];
    let t17 = t14 + t15;
    let t18 = t17 - t16;
    let t19 = qd[THETA] * t13;
    let t20 = -6.0 * t2;
    let t21 = t9 * t20;
    let t22 = 0.6666666666666666 - t3;
    let t23 = 3.0 * t3;
    let t24 = t22 * t23;
    let t25 = qd[Q1] * t21;
    let t26 = qd[Q2] * t24;
    let t27 = t26 - qd[THETA];
    let t28 = t25 + t27;
    let t29 = qd[THETA] * t7;
    let t30 = qd[THETA] * t10;
    let t31 = q[Q1] * t21;
    let t32 = q[Q2] * t24;
    let t33 = t31 + t32;
    let t34 = qd[THETA] * t33;
    let t35 = qd[THETA] * t17;
    let t36 = p.m * t7;
    let t37 = t7 * t36;
    let t38 = p.l * p.rho_a;
    let t39 = 0.37142857142857144 * t38;
    let t40 = t37 + t39;
    out.mass[Q1][Q1] = t40;
    let t41 = p.m * t10;
    let t42 = t7 * t41;
    let t43 = p.l * p.l;
    let t44 = p.rho_a * t43;
    let t45 = 0.05238095238095238 * t44;
    let t46 = t42 - t45;
    out.mass[Q1][Q2] = t46;
    out.mass[Q2][Q1] = t46;
    let t47 = q[U] * t36;
    let t48 = 0.35 * t44;
    let t49 = t48 - t47;
    out.mass[Q1][THETA] = t49;
    out.mass[THETA][Q1] = t49;
    let t50 = t10 * t41;
    let t51 = p.l * t44;
    let t52 = 0.009523809523809525 * t51;
    let t53 = t50 + t52;
    out.mass[Q2][Q2] = t53;
    let t54 = q[U] * t41;
    let t55 = p.m * t13;
    out.mass[U][THETA] = t55;
    out.mass[THETA][U] = t55;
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
    let t66 = q[U] * q[U];
    let t67 = t13 * t13;
    let t68 = t66 + t67;
    let t69 = p.m * t68;
    let t70 = t2 * t2;
    let t71 = p.ei * t2;
    let t72 = 12.0 * t70;
    let t73 = t71 * t72;
    out.stiffness[Q1][Q1] = t73;
    let t74 = -6.0 * p.ei;
    let t75 = t70 * t74;
    out.stiffness[Q1][Q2] = t75;
    out.stiffness[Q2][Q1] = t75;
    let t76 = 4.0 * t71;
    out.stiffness[Q2][Q2] = t76;
    let t77 = t7 * t28;
    let t78 = t18 * t21;
    let t79 = t77 - t29;
    let t80 = t78 + t79;
    let t81 = qd[U] * t80;
    let t82 = t0 * p.g;
    let t83 = t7 * t82;
    let t84 = t19 * t29;
    let t85 = t83 + t84;
    let t86 = t81 - t85;
    let t87 = p.m * t86;
    let t88 = 0.14102564102564102 * t56;
    let t89 = q[Q1] - t88;
    let t90 = qd[THETA] * qd[THETA];
    let t91 = t89 * t90;
    let t92 = 1.3461538461538463 * t82;
    let t93 = t91 - t92;
    let t94 = t39 * t93;
    let t95 = t94 - t87;
    out.rhs[Q1] = t95;
    let t96 = t10 * t28;
    let t97 = t18 * t24;
    let t98 = t10 * t82;
    let t99 = t19 * t30;
    let t100 = 0.18181818181818182 * t56;
    let t101 = q[Q1] - t100;
    let t102 = t90 * t101;
    let t103 = 1.5909090909090908 * t82;
    let t104 = t102 - t103;
    let t105 = t0 * t33;
    let t106 = t105 - t1;
    let t107 = p.g * t106;
    let t108 = t18 * t28;
    let t109 = t19 * t34;
    let t110 = t108 - t35;
    let t111 = t107 + t109;
    let t112 = t110 + t111;
    let t113 = p.m * t112;
    let t114 = inputs[IN_F] + t113;
    out.rhs[U] = t114;
    let t115 = qd[U] + t19;
    let t116 = t33 * t115;
    let t117 = q[U] * t28;
    let t118 = t13 * t34;
    let t119 = t18 - t17;
    let t120 = t117 - t118;
    let t121 = t119 - t116;
    let t122 = t120 + t121;
    let t123 = qd[U] * t122;
    let t124 = p.g * t1;
    let t125 = t35 + t124;
    let t126 = t13 * t125;
    let t127 = q[U] * t82;
    let t128 = t17 * t19;
    let t129 = t127 + t128;
    let t130 = t126 + t129;
    let t131 = t123 - t130;
    let t132 = p.m * t131;
    let t133 = qd[Q2] * t101;
    let t134 = q[Q2] * qd[Q1];
    let t135 = t133 + t134;
    let t136 = qd[THETA] * t135;
    let t137 = q[Q2] * t1;
    let t138 = 6.0 * t0;
    let t139 = t137 + t138;
    let t140 = 0.7954545454545454 * p.g;
    let t141 = t139 * t140;
    let t142 = t136 - t141;
    let t143 = p.l * t142;
    let t144 = qd[Q1] * qd[THETA];
    let t145 = 0.6730769230769231 * t124;
    let t146 = t144 - t145;
    let t147 = 7.090909090909091 * q[Q1];
    let t148 = t146 * t147;
    let t149 = t148 - t143;
    let t150 = qd[THETA] * t61;
    let t151 = p.l * qd[Q2];
    let t152 = 0.14285714285714285 * t151;
    let t153 = qd[Q1] - t152;
    let t154 = 6.681818181818182 * t153;
    let t155 = t150 - t154;
    let t156 = qd[THETA] * t155;
    let t157 = 0.09090909090909091 * t151;
    let t158 = qd[Q1] - t157;
    let t159 = qd[Q2] * t158;
    let t160 = t156 + t159;
    let t161 = p.l * t160;
    let t162 = qd[Q1] * qd[Q1];
    let t163 = t63 * t90;
    let t164 = t162 + t163;
    let t165 = 3.5454545454545454 * t164;
    let t166 = t161 - t165;
    let t167 = t38 * t166;
    let t168 = 2.0 * t19;
    let t169 = qd[U] + t168;
    let t170 = qd[U] * t169;
    let t171 = t18 * t18;
    let t172 = t19 * t19;
    let t173 = t171 + t172;
    let t174 = t170 + t173;
    let t175 = 9.545454545454545 * p.m;
    let t176 = t174 * t175;
    let t177 = t167 - t176;
    let t178 = -0.05238095238095238 * t177;
    out.kinetic = t178;
    let t179 = q[Q2] * t0;
    let t180 = 6.0 * t1;
    let t181 = t179 - t180;
    let t182 = p.l * t181;
    let t183 = q[Q1] * t138;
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
    out.outputs[OUT_PARTICLE_DEFLECTION] = t202;
    let t203 = -0.05 * t51;
    let t204 = t203 - t54;
    out.mass[Q2][THETA] = t204;
    out.mass[THETA][Q2] = t204;
    let t205 = -0.10476190476190476 * t38;
    let t206 = t65 * t205;
    let t207 = t69 + t206;
    out.mass[THETA][THETA] = t207;
    let t208 = t30 - t96;
    let t209 = t208 - t97;
    let t210 = qd[U] * t209;
    let t211 = t98 + t99;
    let t212 = t210 + t211;
    let t213 = p.m * t212;
    let t214 = -0.05238095238095238 * t44;
    let t215 = t104 * t214;
    let t216 = t213 + t215;
    out.rhs[Q2] = t216;
    let t217 = 0.10476190476190476 * t38;
    let t218 = t149 * t217;
    let t219 = inputs[IN_TAU] - t218;
    let t220 = t132 + t219;
    out.rhs[THETA] = t220;
    let t221 = 0.08333333333333333 * t38;
    let t222 = t184 * t221;
    let t223 = t188 + t222;
    let t224 = p.g * t223;
    let t225 = 6.0 * t71;
    let t226 = t194 * t225;
    let t227 = t224 + t226;
    out.potential = t227;
    out.mass[Q1][U] = 0.0;
    out.mass[U][Q1] = 0.0;
    out.mass[Q2][U] = 0.0;
    out.mass[U][Q2] = 0.0;
    out.mass[U][U] = p.m;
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
/// Evaluates M(q) and r(q, q', inputs) alone, what a time step needs besides the constant K (157 operations: 53 adds, 101 multiplies, 1 divides, 2 calls).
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
    let t14 = qd[Q1] * t7;
    let t15 = qd[Q2] * t10;
    let t16 = q[U] * qd[THETA];
    let t17 = t14 + t15;
    let t18 = t17 - t16;
    let t19 = qd[THETA] * t13;
    let t20 = -6.0 * t2;
    let t21 = t9 * t20;
    let t22 = 0.6666666666666666 - t3;
    let t23 = 3.0 * t3;
    let t24 = t22 * t23;
    let t25 = qd[Q1] * t21;
    let t26 = qd[Q2] * t24;
    let t27 = t26 - qd[THETA];
    let t28 = t25 + t27;
    let t29 = qd[THETA] * t7;
    let t30 = qd[THETA] * t10;
    let t31 = q[Q1] * t21;
    let t32 = q[Q2] * t24;
    let t33 = t31 + t32;
    let t34 = qd[THETA] * t33;
    let t35 = qd[THETA] * t17;
    let t36 = p.m * t7;
    let t37 = t7 * t36;
    let t38 = p.l * p.rho_a;
    let t39 = 0.37142857142857144 * t38;
    let t40 = t37 + t39;
    mass[Q1][Q1] = t40;
    let t41 = p.m * t10;
    let t42 = t7 * t41;
    let t43 = p.l * p.l;
    let t44 = p.rho_a * t43;
    let t45 = 0.05238095238095238 * t44;
    let t46 = t42 - t45;
    mass[Q1][Q2] = t46;
    mass[Q2][Q1] = t46;
    let t47 = q[U] * p.m;
    let t48 = t7 * t47;
    let t49 = 0.35 * t44;
    let t50 = t49 - t48;
    mass[Q1][THETA] = t50;
    mass[THETA][Q1] = t50;
    let t51 = t10 * t41;
    let t52 = p.l * t44;
    let t53 = 0.009523809523809525 * t52;
    let t54 = t51 + t53;
    mass[Q2][Q2] = t54;
    let t55 = q[U] * t41;
    let t56 = p.m * t13;
    mass[U][THETA] = t56;
    mass[THETA][U] = t56;
    let t57 = q[U] * t47;
    let t58 = p.l * q[Q2];
    let t59 = 0.14102564102564102 * t58;
    let t60 = q[Q1] - t59;
    let t61 = 0.18181818181818182 * t58;
    let t62 = q[Q1] - t61;
    let t63 = t13 * t56;
    let t64 = 0.3333333333333333 * t52;
    let t65 = q[Q1] * t39;
    let t66 = t60 * t65;
    let t67 = q[Q2] * t45;
    let t68 = t62 * t67;
    let t69 = t57 + t64;
    let t70 = t66 - t68;
    let t71 = t69 + t70;
    let t72 = t63 + t71;
    mass[THETA][THETA] = t72;
    let t73 = t7 * t28;
    let t74 = t18 * t21;
    let t75 = t73 - t29;
    let t76 = t74 + t75;
    let t77 = qd[U] * t76;
    let t78 = t0 * p.g;
    let t79 = t7 * t78;
    let t80 = t19 * t29;
    let t81 = t79 + t80;
    let t82 = t77 - t81;
    let t83 = p.m * t82;
    let t84 = qd[THETA] * qd[THETA];
    let t85 = t60 * t84;
    let t86 = 1.3461538461538463 * t78;
    let t87 = t85 - t86;
    let t88 = t39 * t87;
    let t89 = t88 - t83;
    rhs[Q1] = t89;
    let t90 = t10 * t28;
    let t91 = t18 * t24;
    let t92 = t10 * t78;
    let t93 = t19 * t30;
    let t94 = t62 * t84;
    let t95 = 1.5909090909090908 * t78;
    let t96 = t94 - t95;
    let t97 = t0 * t33;
    let t98 = t97 - t1;
    let t99 = p.g * t98;
    let t100 = t18 * t28;
    let t101 = t19 * t34;
    let t102 = t100 - t35;
    let t103 = t99 + t101;
    let t104 = t102 + t103;
    let t105 = p.m * t104;
    let t106 = inputs[IN_F] + t105;
    rhs[U] = t106;
    let t107 = qd[U] + t19;
    let t108 = t33 * t107;
    let t109 = q[U] * t28;
    let t110 = t13 * t34;
    let t111 = t18 - t17;
    let t112 = t109 - t110;
    let t113 = t111 - t108;
    let t114 = t112 + t113;
    let t115 = qd[U] * t114;
    let t116 = p.g * t1;
    let t117 = t35 + t116;
    let t118 = t13 * t117;
    let t119 = q[U] * t78;
    let t120 = t17 * t19;
    let t121 = t119 + t120;
    let t122 = t118 + t121;
    let t123 = t115 - t122;
    let t124 = p.m * t123;
    let t125 = qd[Q2] * t62;
    let t126 = q[Q2] * qd[Q1];
    let t127 = t125 + t126;
    let t128 = qd[THETA] * t127;
    let t129 = q[Q2] * t1;
    let t130 = 6.0 * t0;
    let t131 = t129 + t130;
    let t132 = 0.7954545454545454 * p.g;
    let t133 = t131 * t132;
    let t134 = t128 - t133;
    let t135 = p.l * t134;
    let t136 = qd[Q1] * qd[THETA];
    let t137 = 0.6730769230769231 * t116;
    let t138 = t136 - t137;
    let t139 = 7.090909090909091 * q[Q1];
    let t140 = t138 * t139;
    let t141 = t140 - t135;
    let t142 = -0.05 * t52;
    let t143 = t142 - t55;
    mass[Q2][THETA] = t143;
    mass[THETA][Q2] = t143;
    let t144 = t30 - t90;
    let t145 = t144 - t91;
    let t146 = qd[U] * t145;
    let t147 = t92 + t93;
    let t148 = t146 + t147;
    let t149 = p.m * t148;
    let t150 = -0.05238095238095238 * t44;
    let t151 = t96 * t150;
    let t152 = t149 + t151;
    rhs[Q2] = t152;
    let t153 = 0.10476190476190476 * t38;
    let t154 = t141 * t153;
    let t155 = inputs[IN_TAU] - t154;
    let t156 = t124 + t155;
    rhs[THETA] = t156;
    mass[Q1][U] = 0.0;
    mass[U][Q1] = 0.0;
    mass[Q2][U] = 0.0;
    mass[U][Q2] = 0.0;
    mass[U][U] = p.m;
}
/// Evaluates the mass matrix M(q) alone (48 operations: 13 adds, 34 multiplies, 1 divides, 0 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn mass_matrix(p: &Params, q: &[f64; N], out: &mut [[f64; N]; N]) {
    let t0 = q[U] / p.l;
    let t1 = 1.5 - t0;
    let t2 = -2.0 * t0;
    let t3 = t0 * t1;
    let t4 = t2 * t3;
    let t5 = 1.0 - t0;
    let t6 = q[U] * t0;
    let t7 = t5 * t6;
    let t8 = q[Q1] * t4;
    let t9 = q[Q2] * t7;
    let t10 = t8 + t9;
    let t11 = p.m * t4;
    let t12 = t4 * t11;
    let t13 = p.l * p.rho_a;
    let t14 = 0.37142857142857144 * t13;
    let t15 = t12 + t14;
    out[Q1][Q1] = t15;
    let t16 = p.m * t7;
    let t17 = t4 * t16;
    let t18 = p.l * p.l;
    let t19 = p.rho_a * t18;
    let t20 = 0.05238095238095238 * t19;
    let t21 = t17 - t20;
    out[Q1][Q2] = t21;
    out[Q2][Q1] = t21;
    let t22 = q[U] * p.m;
    let t23 = t4 * t22;
    let t24 = 0.35 * t19;
    let t25 = t24 - t23;
    out[Q1][THETA] = t25;
    out[THETA][Q1] = t25;
    let t26 = t7 * t16;
    let t27 = p.l * t19;
    let t28 = 0.009523809523809525 * t27;
    let t29 = t26 + t28;
    out[Q2][Q2] = t29;
    let t30 = q[U] * t16;
    let t31 = p.m * t10;
    out[U][THETA] = t31;
    out[THETA][U] = t31;
    let t32 = p.l * q[Q2];
    let t33 = 0.28205128205128205 * t32;
    let t34 = q[Q1] - t33;
    let t35 = q[U] * t22;
    let t36 = t10 * t31;
    let t37 = 0.3333333333333333 * t27;
    let t38 = -0.05 * t27;
    let t39 = t38 - t30;
    out[Q2][THETA] = t39;
    out[THETA][Q2] = t39;
    let t40 = q[Q1] * t14;
    let t41 = t34 * t40;
    let t42 = q[Q2] * q[Q2];
    let t43 = t28 * t42;
    let t44 = t35 + t37;
    let t45 = t41 + t43;
    let t46 = t44 + t45;
    let t47 = t36 + t46;
    out[THETA][THETA] = t47;
    out[Q1][U] = 0.0;
    out[U][Q1] = 0.0;
    out[Q2][U] = 0.0;
    out[U][Q2] = 0.0;
    out[U][U] = p.m;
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
/// Evaluates the exact derivatives `dr/dq`, `dr/dq'`, `dr/du` and `(dM/dq) qdd` at one state and acceleration `qdd`, what Newton's method and linearization need (351 operations: 120 adds, 228 multiplies, 1 divides, 2 calls).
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
    let t14 = qd[Q1] * t7;
    let t15 = qd[Q2] * t10;
    let t16 = q[U] * qd[THETA];
    let t17 = t14 + t15;
    let t18 = t17 - t16;
    let t19 = qd[THETA] * t13;
    let t20 = -6.0 * t2;
    let t21 = t9 * t20;
    let t22 = 0.6666666666666666 - t3;
    let t23 = 3.0 * t3;
    let t24 = t22 * t23;
    let t25 = qd[Q1] * t21;
    let t26 = qd[Q2] * t24;
    let t27 = t25 + t26;
    let t28 = t27 - qd[THETA];
    let t29 = qd[THETA] * t7;
    let t30 = qd[THETA] * t10;
    let t31 = q[Q1] * t21;
    let t32 = q[Q2] * t24;
    let t33 = t31 + t32;
    let t34 = qd[THETA] * t33;
    let t35 = qd[THETA] * t17;
    let t36 = 0.5 - t3;
    let t37 = -12.0 * t2;
    let t38 = t2 * t37;
    let t39 = t36 * t38;
    let t40 = 0.3333333333333333 - t3;
    let t41 = 6.0 * t2;
    let t42 = t40 * t41;
    let t43 = qd[Q1] * t39;
    let t44 = qd[Q2] * t42;
    let t45 = t43 + t44;
    let t46 = qd[THETA] * t21;
    let t47 = qd[THETA] * t24;
    let t48 = q[Q1] * t39;
    let t49 = q[Q2] * t42;
    let t50 = t48 + t49;
    let t51 = qd[THETA] * t50;
    let t52 = qd[THETA] * t27;
    let t53 = p.l * p.rho_a;
    let t54 = qd[THETA] * qd[THETA];
    let t55 = p.m * t29;
    let t56 = t29 * t55;
    let t57 = p.l * p.l;
    let t58 = p.rho_a * t57;
    let t59 = t30 * t55;
    let t60 = t7 * t45;
    let t61 = t18 * t39;
    let t62 = t0 * p.g;
    let t63 = t21 * t62;
    let t64 = t29 * t34;
    let t65 = t19 * t46;
    let t66 = t63 + t64;
    let t67 = t65 + t66;
    let t68 = p.m * t7;
    let t69 = 0.5 * t53;
    let t70 = p.m * t30;
    let t71 = t30 * t70;
    let t72 = t10 * t45;
    let t73 = t18 * t42;
    let t74 = t24 * t62;
    let t75 = t30 * t34;
    let t76 = t19 * t47;
    let t77 = t74 + t75;
    let t78 = t76 + t77;
    let t79 = p.m * t10;
    let t80 = p.m * t67;
    out.rhs_position[U][Q1] = t80;
    let t81 = p.m * t78;
    out.rhs_position[U][Q2] = t81;
    let t82 = t18 * t45;
    let t83 = t34 * t34;
    let t84 = t19 * t51;
    let t85 = t28 * t28;
    let t86 = t50 * t62;
    let t87 = t86 - t52;
    let t88 = t82 + t83;
    let t89 = t84 + t85;
    let t90 = t87 + t88;
    let t91 = t89 + t90;
    let t92 = p.m * t91;
    out.rhs_position[U][U] = t92;
    let t93 = t1 * t33;
    let t94 = t0 + t93;
    let t95 = p.m * p.g;
    let t96 = t94 * t95;
    let t97 = -t96;
    out.rhs_position[U][THETA] = t97;
    let t98 = qd[U] + t19;
    let t99 = t21 * t98;
    let t100 = t7 * t34;
    let t101 = t29 * t33;
    let t102 = t13 * t46;
    let t103 = t101 + t102;
    let t104 = t100 + t103;
    let t105 = t99 + t104;
    let t106 = qd[U] * t105;
    let t107 = p.g * t1;
    let t108 = t35 + t107;
    let t109 = t7 * t108;
    let t110 = t17 * t29;
    let t111 = t109 + t110;
    let t112 = t106 + t111;
    let t113 = p.m * t112;
    let t114 = p.l * qd[Q2];
    let t115 = 0.14102564102564102 * t114;
    let t116 = qd[Q1] - t115;
    let t117 = qd[THETA] * t116;
    let t118 = 0.6730769230769231 * t107;
    let t119 = t117 - t118;
    let t120 = t24 * t98;
    let t121 = t10 * t34;
    let t122 = t30 * t33;
    let t123 = t13 * t47;
    let t124 = t122 + t123;
    let t125 = t121 + t124;
    let t126 = t120 + t125;
    let t127 = qd[U] * t126;
    let t128 = t10 * t108;
    let t129 = t17 * t30;
    let t130 = t128 + t129;
    let t131 = t127 + t130;
    let t132 = p.m * t131;
    let t133 = 0.18181818181818182 * t114;
    let t134 = qd[Q1] - t133;
    let t135 = qd[THETA] * t134;
    let t136 = 0.7954545454545454 * t107;
    let t137 = t135 - t136;
    let t138 = 0.10476190476190476 * t58;
    let t139 = t137 * t138;
    let t140 = t139 - t132;
    out.rhs_position[THETA][Q2] = t140;
    let t141 = t50 * t98;
    let t142 = q[U] * t45;
    let t143 = t33 * t34;
    let t144 = t13 * t51;
    let t145 = t27 + t144;
    let t146 = 0.5 * t145;
    let t147 = t143 - t28;
    let t148 = t146 + t147;
    let t149 = 2.0 * t148;
    let t150 = t142 - t141;
    let t151 = t150 - t149;
    let t152 = qd[U] * t151;
    let t153 = t33 * t108;
    let t154 = t17 * t34;
    let t155 = t19 * t27;
    let t156 = t13 * t52;
    let t157 = t62 + t154;
    let t158 = t155 + t156;
    let t159 = t153 + t157;
    let t160 = t158 + t159;
    let t161 = t152 - t160;
    let t162 = p.m * t161;
    out.rhs_position[THETA][U] = t162;
    let t163 = q[Q2] * t0;
    let t164 = 6.0 * t1;
    let t165 = t163 - t164;
    let t166 = p.l * t165;
    let t167 = 6.0 * q[Q1];
    let t168 = t0 * t167;
    let t169 = t168 - t166;
    let t170 = q[U] * t1;
    let t171 = t0 * t13;
    let t172 = t170 - t171;
    let t173 = p.m * t172;
    let t174 = p.m * qd[U];
    let t175 = -2.0 * t21;
    let t176 = t7 * t174;
    let t177 = t175 * t176;
    out.rhs_velocity[Q1][Q1] = t177;
    let t178 = t7 * t24;
    let t179 = t10 * t21;
    let t180 = t178 + t179;
    let t181 = t174 * t180;
    let t182 = -t181;
    out.rhs_velocity[Q1][Q2] = t182;
    out.rhs_velocity[Q2][Q1] = t182;
    let t183 = t7 * t28;
    let t184 = t18 * t21;
    let t185 = t183 - t29;
    let t186 = t184 + t185;
    let t187 = p.m * t186;
    out.rhs_velocity[U][Q1] = t187;
    let t188 = -t187;
    out.rhs_velocity[Q1][U] = t188;
    let t189 = q[U] * t21;
    let t190 = 2.0 * t7;
    let t191 = t189 + t190;
    let t192 = qd[U] * t191;
    let t193 = t7 * t19;
    let t194 = t13 * t29;
    let t195 = t193 + t194;
    let t196 = t192 + t195;
    let t197 = p.m * t196;
    let t198 = p.l * q[Q2];
    let t199 = 0.14102564102564102 * t198;
    let t200 = q[Q1] - t199;
    let t201 = t53 * t200;
    let t202 = 0.7428571428571429 * qd[THETA];
    let t203 = t201 * t202;
    let t204 = t197 + t203;
    out.rhs_velocity[Q1][THETA] = t204;
    let t205 = -2.0 * t24;
    let t206 = t10 * t174;
    let t207 = t205 * t206;
    out.rhs_velocity[Q2][Q2] = t207;
    let t208 = t10 * t28;
    let t209 = t18 * t24;
    let t210 = t208 - t30;
    let t211 = t209 + t210;
    let t212 = p.m * t211;
    out.rhs_velocity[U][Q2] = t212;
    let t213 = -t212;
    out.rhs_velocity[Q2][U] = t213;
    let t214 = q[U] * t24;
    let t215 = 2.0 * t10;
    let t216 = t214 + t215;
    let t217 = qd[U] * t216;
    let t218 = t10 * t19;
    let t219 = t13 * t30;
    let t220 = t218 + t219;
    let t221 = t217 + t220;
    let t222 = p.m * t221;
    let t223 = 0.18181818181818182 * t198;
    let t224 = q[Q1] - t223;
    let t225 = t58 * t224;
    let t226 = 0.10476190476190476 * qd[THETA];
    let t227 = t225 * t226;
    let t228 = t222 - t227;
    out.rhs_velocity[Q2][THETA] = t228;
    let t229 = q[U] * t28;
    let t230 = t13 * t34;
    let t231 = t19 * t33;
    let t232 = qd[U] * t189;
    let t233 = t232 - t195;
    let t234 = p.m * t233;
    let t235 = t234 - t203;
    out.rhs_velocity[THETA][Q1] = t235;
    let t236 = qd[U] * t214;
    let t237 = t236 - t220;
    let t238 = p.m * t237;
    let t239 = t227 + t238;
    out.rhs_velocity[THETA][Q2] = t239;
    let t240 = qd[Q1] * t200;
    let t241 = t115 * t224;
    let t242 = t240 - t241;
    let t243 = t53 * t242;
    let t244 = t13 * t33;
    let t245 = q[U] + t244;
    let t246 = qd[U] * t245;
    let t247 = t13 * t17;
    let t248 = t246 + t247;
    let t249 = 2.6923076923076925 * p.m;
    let t250 = t248 * t249;
    let t251 = t243 + t250;
    let t252 = -0.7428571428571429 * t251;
    out.rhs_velocity[THETA][THETA] = t252;
    let t253 = qdd[Q1] * t21;
    let t254 = qdd[Q2] * t24;
    let t255 = qdd[Q2] * t10;
    let t256 = q[U] * qdd[THETA];
    let t257 = qdd[Q1] * t7;
    let t258 = p.m * qdd[THETA];
    let t259 = t7 * t258;
    out.mass_position[U][Q1] = t259;
    let t260 = t10 * t258;
    out.mass_position[U][Q2] = t260;
    let t261 = t33 * t258;
    out.mass_position[U][U] = t261;
    let t262 = p.m * t13;
    let t263 = 2.6923076923076925 * t7;
    let t264 = t262 * t263;
    let t265 = t201 + t264;
    let t266 = p.m * qdd[U];
    let t267 = t7 * t266;
    let t268 = 19.09090909090909 * t10;
    let t269 = t262 * t268;
    let t270 = t225 - t269;
    let t271 = t10 * t266;
    let t272 = 2.0 * qdd[THETA];
    let t273 = t53 * t54;
    let t274 = 0.37142857142857144 * t273;
    let t275 = t56 + t274;
    out.rhs_position[Q1][Q1] = t275;
    let t276 = -0.05238095238095238 * t54;
    let t277 = t58 * t276;
    let t278 = t59 + t277;
    out.rhs_position[Q1][Q2] = t278;
    out.rhs_position[Q2][Q1] = t278;
    let t279 = t28 * t175;
    let t280 = t46 - t60;
    let t281 = t280 - t61;
    let t282 = t279 + t281;
    let t283 = qd[U] * t282;
    let t284 = t67 + t283;
    let t285 = p.m * t284;
    out.rhs_position[Q1][U] = t285;
    let t286 = t69 - t68;
    let t287 = t107 * t286;
    out.rhs_position[Q1][THETA] = t287;
    let t288 = 0.009523809523809525 * t57;
    let t289 = t273 * t288;
    let t290 = t71 + t289;
    out.rhs_position[Q2][Q2] = t290;
    let t291 = t28 * t205;
    let t292 = t47 - t72;
    let t293 = t292 - t73;
    let t294 = t291 + t293;
    let t295 = qd[U] * t294;
    let t296 = t78 + t295;
    let t297 = p.m * t296;
    out.rhs_position[Q2][U] = t297;
    let t298 = -0.08333333333333333 * t58;
    let t299 = t298 - t79;
    let t300 = t107 * t299;
    out.rhs_position[Q2][THETA] = t300;
    let t301 = -0.7428571428571429 * t53;
    let t302 = t119 * t301;
    let t303 = t302 - t113;
    out.rhs_position[THETA][Q1] = t303;
    let t304 = 0.08333333333333333 * t53;
    let t305 = t169 * t304;
    let t306 = t173 + t305;
    let t307 = p.g * t306;
    out.rhs_position[THETA][THETA] = t307;
    let t308 = t18 + t229;
    let t309 = t230 - t308;
    let t310 = t231 - t17;
    let t311 = t309 + t310;
    let t312 = p.m * t311;
    out.rhs_velocity[U][THETA] = t312;
    let t313 = -2.0 * qd[U];
    let t314 = t313 - t19;
    let t315 = t33 * t314;
    let t316 = t315 - t17;
    let t317 = t316 - t309;
    let t318 = p.m * t317;
    out.rhs_velocity[THETA][U] = t318;
    let t319 = t255 - t256;
    let t320 = t21 * t319;
    let t321 = 2.0 * t253;
    let t322 = t254 - qdd[THETA];
    let t323 = t321 + t322;
    let t324 = t7 * t323;
    let t325 = t320 + t324;
    let t326 = p.m * t325;
    out.mass_position[Q1][U] = t326;
    let t327 = t257 - t256;
    let t328 = t24 * t327;
    let t329 = 2.0 * t254;
    let t330 = t253 - qdd[THETA];
    let t331 = t329 + t330;
    let t332 = t10 * t331;
    let t333 = t328 + t332;
    let t334 = p.m * t333;
    out.mass_position[Q2][U] = t334;
    let t335 = 0.7428571428571429 * qdd[THETA];
    let t336 = t265 * t335;
    let t337 = t267 + t336;
    out.mass_position[THETA][Q1] = t337;
    let t338 = -0.10476190476190476 * qdd[THETA];
    let t339 = t270 * t338;
    let t340 = t271 + t339;
    out.mass_position[THETA][Q2] = t340;
    let t341 = t272 - t254;
    let t342 = t341 - t253;
    let t343 = q[U] * t342;
    let t344 = t13 * t272;
    let t345 = qdd[U] + t344;
    let t346 = t33 * t345;
    let t347 = t255 + t257;
    let t348 = t343 - t347;
    let t349 = t346 + t348;
    let t350 = p.m * t349;
    out.mass_position[THETA][U] = t350;
    out.rhs_velocity[U][U] = 0.0;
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
    out.mass_position[Q1][THETA] = 0.0;
    out.mass_position[Q2][Q1] = 0.0;
    out.mass_position[Q2][Q2] = 0.0;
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
/// The parameters with the 14 values of the parameters alone that [`accelerations_prepared`] reads (18 operations: 0 adds, 17 multiplies, 1 divides, 0 calls), computed once per parameter set by [`Prepared::new`] so that a time step repeats none of them.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Prepared {
    params: Params,
    values: [f64; 14],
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
        let t2 = p.l * p.rho_a;
        let t3 = 0.37142857142857144 * t2;
        let t4 = p.l * p.l;
        let t5 = p.rho_a * t4;
        let t6 = 0.05238095238095238 * t5;
        let t7 = 0.35 * t5;
        let t8 = p.l * t5;
        let t9 = 0.009523809523809525 * t8;
        let t10 = 0.3333333333333333 * t8;
        let t11 = p.ei * t0;
        let t12 = 32.30769230769231 * t0;
        let t13 = t11 * t12;
        let t14 = 114.54545454545455 * t11;
        let t15 = 0.7954545454545454 * p.g;
        let t16 = -0.05 * t8;
        let t17 = 0.10476190476190476 * t2;
        Prepared {
            params: *p,
            values: [t0, t1, t2, t3, t5, t6, t7, t9, t10, t13, t14, t15, t16, t17],
        }
    }
    /// The parameters the values were computed from.
    pub fn params(&self) -> &Params {
        &self.params
    }
}
/// [`accelerations`] with the values of the parameters alone read from `prepared` (203 operations: 71 adds, 128 multiplies, 2 divides, 2 calls; the other 18 run in [`Prepared::new`]).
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
    let t13 = qd[Q1] * t6;
    let t14 = qd[Q2] * t9;
    let t15 = q[U] * qd[THETA];
    let t16 = t13 + t14;
    let t17 = t16 - t15;
    let t18 = qd[THETA] * t12;
    let t19 = t8 * c[1];
    let t20 = 0.6666666666666666 - t2;
    let t21 = 3.0 * t2;
    let t22 = t20 * t21;
    let t23 = qd[Q1] * t19;
    let t24 = qd[Q2] * t22;
    let t25 = t24 - qd[THETA];
    let t26 = t23 + t25;
    let t27 = qd[THETA] * t6;
    let t28 = qd[THETA] * t9;
    let t29 = q[Q1] * t19;
    let t30 = q[Q2] * t22;
    let t31 = t29 + t30;
    let t32 = qd[THETA] * t31;
    let t33 = qd[THETA] * t16;
    let t34 = p.m * t6;
    let t35 = t6 * t34;
    let t36 = t35 + c[3];
    let t37 = p.m * t9;
    let t38 = t6 * t37;
    let t39 = t38 - c[5];
    let t40 = q[U] * p.m;
    let t41 = t6 * t40;
    let t42 = c[6] - t41;
    let t43 = t9 * t37;
    let t44 = t43 + c[7];
    let t45 = q[U] * t37;
    let t46 = p.m * t12;
    let t47 = q[U] * t40;
    let t48 = p.l * q[Q2];
    let t49 = 0.14102564102564102 * t48;
    let t50 = q[Q1] - t49;
    let t51 = 0.18181818181818182 * t48;
    let t52 = q[Q1] - t51;
    let t53 = t12 * t46;
    let t54 = q[Q1] * c[3];
    let t55 = t50 * t54;
    let t56 = q[Q2] * c[5];
    let t57 = t52 * t56;
    let t58 = t47 + c[8];
    let t59 = t55 - t57;
    let t60 = t58 + t59;
    let t61 = t53 + t60;
    let t62 = t6 * t26;
    let t63 = t17 * t19;
    let t64 = t62 - t27;
    let t65 = t63 + t64;
    let t66 = qd[U] * t65;
    let t67 = t0 * p.g;
    let t68 = t6 * t67;
    let t69 = t18 * t27;
    let t70 = t68 + t69;
    let t71 = t66 - t70;
    let t72 = p.m * t71;
    let t73 = qd[THETA] * qd[THETA];
    let t74 = t50 * t73;
    let t75 = 1.3461538461538463 * t67;
    let t76 = t74 - t75;
    let t77 = c[2] * t76;
    let t78 = q[Q1] * c[0];
    let t79 = 0.5 * q[Q2];
    let t80 = t78 - t79;
    let t81 = t80 * c[9];
    let t82 = t77 - t81;
    let t83 = 0.37142857142857144 * t82;
    let t84 = t83 - t72;
    let t85 = t9 * t26;
    let t86 = t17 * t22;
    let t87 = t9 * t67;
    let t88 = t18 * t28;
    let t89 = t52 * t73;
    let t90 = 1.5909090909090908 * t67;
    let t91 = t89 - t90;
    let t92 = c[4] * t91;
    let t93 = 0.6666666666666666 * q[Q2];
    let t94 = t78 - t93;
    let t95 = t94 * c[10];
    let t96 = t92 - t95;
    let t97 = t0 * t31;
    let t98 = t97 - t1;
    let t99 = p.g * t98;
    let t100 = t17 * t26;
    let t101 = t18 * t32;
    let t102 = t100 - t33;
    let t103 = t99 + t101;
    let t104 = t102 + t103;
    let t105 = p.m * t104;
    let t106 = inputs[IN_F] + t105;
    let t107 = qd[U] + t18;
    let t108 = t31 * t107;
    let t109 = q[U] * t26;
    let t110 = t12 * t32;
    let t111 = t17 - t16;
    let t112 = t109 - t110;
    let t113 = t111 - t108;
    let t114 = t112 + t113;
    let t115 = qd[U] * t114;
    let t116 = p.g * t1;
    let t117 = t33 + t116;
    let t118 = t12 * t117;
    let t119 = q[U] * t67;
    let t120 = t16 * t18;
    let t121 = t119 + t120;
    let t122 = t118 + t121;
    let t123 = t115 - t122;
    let t124 = p.m * t123;
    let t125 = qd[Q2] * t52;
    let t126 = q[Q2] * qd[Q1];
    let t127 = t125 + t126;
    let t128 = qd[THETA] * t127;
    let t129 = q[Q2] * t1;
    let t130 = 6.0 * t0;
    let t131 = t129 + t130;
    let t132 = t131 * c[11];
    let t133 = t128 - t132;
    let t134 = p.l * t133;
    let t135 = qd[Q1] * qd[THETA];
    let t136 = 0.6730769230769231 * t116;
    let t137 = t135 - t136;
    let t138 = 7.090909090909091 * q[Q1];
    let t139 = t137 * t138;
    let t140 = t139 - t134;
    let t141 = c[12] - t45;
    let t142 = t28 - t85;
    let t143 = t142 - t86;
    let t144 = qd[U] * t143;
    let t145 = t87 + t88;
    let t146 = t144 + t145;
    let t147 = p.m * t146;
    let t148 = -0.05238095238095238 * t96;
    let t149 = t147 + t148;
    let t150 = t140 * c[13];
    let t151 = inputs[IN_TAU] - t150;
    let t152 = t124 + t151;
    let t153 = t36 * t44;
    let t154 = t39 * t39;
    let t155 = t153 - t154;
    let t156 = t42 * t44;
    let t157 = t39 * t141;
    let t158 = t156 - t157;
    let t159 = t36 * t141;
    let t160 = t39 * t42;
    let t161 = t159 - t160;
    let t162 = p.m * t155;
    let t163 = t46 * t155;
    let t164 = t61 * t155;
    let t165 = t42 * t158;
    let t166 = t164 - t165;
    let t167 = t141 * t161;
    let t168 = t166 - t167;
    let t169 = t106 * t155;
    let t170 = t152 * t155;
    let t171 = t84 * t158;
    let t172 = t170 - t171;
    let t173 = t149 * t161;
    let t174 = t172 - t173;
    let t175 = t162 * t168;
    let t176 = t163 * t163;
    let t177 = t175 - t176;
    let t178 = t155 * t162;
    let t179 = 1.0 / t155;
    let t180 = 1.0 / t177;
    let t181 = t168 * t169;
    let t182 = t163 * t174;
    let t183 = t181 - t182;
    let t184 = t162 * t174;
    let t185 = t163 * t169;
    let t186 = t184 - t185;
    let t187 = t180 * t183;
    let t188 = t180 * t186;
    let t189 = t44 * t84;
    let t190 = t39 * t149;
    let t191 = t189 - t190;
    let t192 = t36 * t149;
    let t193 = t39 * t84;
    let t194 = t192 - t193;
    let t195 = t179 * t191;
    let t196 = t179 * t194;
    let t197 = t158 * t179;
    let t198 = t161 * t179;
    let t199 = t188 * t197;
    let t200 = t195 - t199;
    let t201 = t188 * t198;
    let t202 = t196 - t201;
    if !(t36 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: Q1,
            value: t36,
        });
    }
    if !(t155 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: Q2,
            value: t155 / t36,
        });
    }
    if !(t162 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: U,
            value: t162 / t155,
        });
    }
    if !(t177 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: THETA,
            value: t177 / t178,
        });
    }
    qdd[Q1] = t200;
    qdd[Q2] = t202;
    qdd[U] = t187;
    qdd[THETA] = t188;
    ::core::result::Result::Ok(())
}
/// The accelerations `qdd = M^-1 (r - K q)` at one state: M, r and a straight-line block `L D L^T` (2x2 pivot blocks, adjugate form) solve for this model's size, skipping the 2 identically zero entries of M's upper triangle (221 operations: 71 adds, 145 multiplies, 3 divides, 2 calls, 2 entries of L). Returns the first pivot that is not positive, leaving `qdd` untouched, when M is not positive definite. The same as [`accelerations_prepared`] of [`Prepared::new`]`(p)`, bit for bit; a caller that keeps the parameters fixed prepares them once.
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
    let t13 = qd[Q1] * t6;
    let t14 = qd[Q2] * t9;
    let t15 = q[U] * qd[THETA];
    let t16 = t13 + t14;
    let t17 = t16 - t15;
    let t18 = qd[THETA] * t12;
    let t19 = t8 * c[1];
    let t20 = 0.6666666666666666 - t2;
    let t21 = 3.0 * t2;
    let t22 = t20 * t21;
    let t23 = qd[Q1] * t19;
    let t24 = qd[Q2] * t22;
    let t25 = t24 - qd[THETA];
    let t26 = t23 + t25;
    let t27 = qd[THETA] * t6;
    let t28 = qd[THETA] * t9;
    let t29 = q[Q1] * t19;
    let t30 = q[Q2] * t22;
    let t31 = t29 + t30;
    let t32 = qd[THETA] * t31;
    let t33 = qd[THETA] * t16;
    let t34 = p.m * t6;
    let t35 = t6 * t34;
    let t36 = t35 + c[3];
    let t37 = p.m * t9;
    let t38 = t6 * t37;
    let t39 = t38 - c[5];
    let t40 = q[U] * p.m;
    let t41 = t6 * t40;
    let t42 = c[6] - t41;
    let t43 = t9 * t37;
    let t44 = t43 + c[7];
    let t45 = q[U] * t37;
    let t46 = p.m * t12;
    let t47 = q[U] * t40;
    let t48 = p.l * q[Q2];
    let t49 = 0.14102564102564102 * t48;
    let t50 = q[Q1] - t49;
    let t51 = 0.18181818181818182 * t48;
    let t52 = q[Q1] - t51;
    let t53 = t12 * t46;
    let t54 = q[Q1] * c[3];
    let t55 = t50 * t54;
    let t56 = q[Q2] * c[5];
    let t57 = t52 * t56;
    let t58 = t47 + c[8];
    let t59 = t55 - t57;
    let t60 = t58 + t59;
    let t61 = t53 + t60;
    let t62 = t6 * t26;
    let t63 = t17 * t19;
    let t64 = t62 - t27;
    let t65 = t63 + t64;
    let t66 = qd[U] * t65;
    let t67 = t0 * p.g;
    let t68 = t6 * t67;
    let t69 = t18 * t27;
    let t70 = t68 + t69;
    let t71 = t66 - t70;
    let t72 = p.m * t71;
    let t73 = qd[THETA] * qd[THETA];
    let t74 = t50 * t73;
    let t75 = 1.3461538461538463 * t67;
    let t76 = t74 - t75;
    let t77 = c[2] * t76;
    let t78 = q[Q1] * c[0];
    let t79 = 0.5 * q[Q2];
    let t80 = t78 - t79;
    let t81 = t80 * c[9];
    let t82 = t77 - t81;
    let t83 = 0.37142857142857144 * t82;
    let t84 = t83 - t72;
    let t85 = t9 * t26;
    let t86 = t17 * t22;
    let t87 = t9 * t67;
    let t88 = t18 * t28;
    let t89 = t52 * t73;
    let t90 = 1.5909090909090908 * t67;
    let t91 = t89 - t90;
    let t92 = c[4] * t91;
    let t93 = 0.6666666666666666 * q[Q2];
    let t94 = t78 - t93;
    let t95 = t94 * c[10];
    let t96 = t92 - t95;
    let t97 = t0 * t31;
    let t98 = t97 - t1;
    let t99 = p.g * t98;
    let t100 = t17 * t26;
    let t101 = t18 * t32;
    let t102 = t100 - t33;
    let t103 = t99 + t101;
    let t104 = t102 + t103;
    let t105 = p.m * t104;
    let t106 = inputs[IN_F] + t105;
    let t107 = qd[U] + t18;
    let t108 = t31 * t107;
    let t109 = q[U] * t26;
    let t110 = t12 * t32;
    let t111 = t17 - t16;
    let t112 = t109 - t110;
    let t113 = t111 - t108;
    let t114 = t112 + t113;
    let t115 = qd[U] * t114;
    let t116 = p.g * t1;
    let t117 = t33 + t116;
    let t118 = t12 * t117;
    let t119 = q[U] * t67;
    let t120 = t16 * t18;
    let t121 = t119 + t120;
    let t122 = t118 + t121;
    let t123 = t115 - t122;
    let t124 = p.m * t123;
    let t125 = qd[Q2] * t52;
    let t126 = q[Q2] * qd[Q1];
    let t127 = t125 + t126;
    let t128 = qd[THETA] * t127;
    let t129 = q[Q2] * t1;
    let t130 = 6.0 * t0;
    let t131 = t129 + t130;
    let t132 = t131 * c[11];
    let t133 = t128 - t132;
    let t134 = p.l * t133;
    let t135 = qd[Q1] * qd[THETA];
    let t136 = 0.6730769230769231 * t116;
    let t137 = t135 - t136;
    let t138 = 7.090909090909091 * q[Q1];
    let t139 = t137 * t138;
    let t140 = t139 - t134;
    let t141 = c[12] - t45;
    let t142 = t28 - t85;
    let t143 = t142 - t86;
    let t144 = qd[U] * t143;
    let t145 = t87 + t88;
    let t146 = t144 + t145;
    let t147 = p.m * t146;
    let t148 = -0.05238095238095238 * t96;
    let t149 = t147 + t148;
    let t150 = t140 * c[13];
    let t151 = inputs[IN_TAU] - t150;
    let t152 = t124 + t151;
    let t153 = t36 * t44;
    let t154 = t39 * t39;
    let t155 = t153 - t154;
    let t156 = t42 * t44;
    let t157 = t39 * t141;
    let t158 = t156 - t157;
    let t159 = t36 * t141;
    let t160 = t39 * t42;
    let t161 = t159 - t160;
    let t162 = p.m * t155;
    let t163 = t46 * t155;
    let t164 = t61 * t155;
    let t165 = t42 * t158;
    let t166 = t164 - t165;
    let t167 = t141 * t161;
    let t168 = t166 - t167;
    let t169 = t106 * t155;
    let t170 = t152 * t155;
    let t171 = t84 * t158;
    let t172 = t170 - t171;
    let t173 = t149 * t161;
    let t174 = t172 - t173;
    let t175 = t162 * t168;
    let t176 = t163 * t163;
    let t177 = t175 - t176;
    let t178 = t155 * t162;
    let t179 = 1.0 / t155;
    let t180 = 1.0 / t177;
    let t181 = t168 * t169;
    let t182 = t163 * t174;
    let t183 = t181 - t182;
    let t184 = t162 * t174;
    let t185 = t163 * t169;
    let t186 = t184 - t185;
    let t187 = t180 * t183;
    let t188 = t180 * t186;
    let t189 = t44 * t84;
    let t190 = t39 * t149;
    let t191 = t189 - t190;
    let t192 = t36 * t149;
    let t193 = t39 * t84;
    let t194 = t192 - t193;
    let t195 = t179 * t191;
    let t196 = t179 * t194;
    let t197 = t158 * t179;
    let t198 = t161 * t179;
    let t199 = t188 * t197;
    let t200 = t195 - t199;
    let t201 = t188 * t198;
    let t202 = t196 - t201;
    for lane in 0..L {
        let d = ::flexlink_kernel_api::Lanes::<L>::from(t36).0[lane];
        if !(d > 0.0) {
            return ::core::result::Result::Err(::flexlink_kernel_api::LaneNotPositiveDefinite {
                lane,
                error: ::flexlink_kernel_api::NotPositiveDefinite {
                    pivot: Q1,
                    value: d,
                },
            });
        }
        let d = ::flexlink_kernel_api::Lanes::<L>::from(t155).0[lane];
        if !(d > 0.0) {
            return ::core::result::Result::Err(::flexlink_kernel_api::LaneNotPositiveDefinite {
                lane,
                error: ::flexlink_kernel_api::NotPositiveDefinite {
                    pivot: Q2,
                    value: d / ::flexlink_kernel_api::Lanes::<L>::from(t36).0[lane],
                },
            });
        }
        let d = ::flexlink_kernel_api::Lanes::<L>::from(t162).0[lane];
        if !(d > 0.0) {
            return ::core::result::Result::Err(::flexlink_kernel_api::LaneNotPositiveDefinite {
                lane,
                error: ::flexlink_kernel_api::NotPositiveDefinite {
                    pivot: U,
                    value: d / ::flexlink_kernel_api::Lanes::<L>::from(t155).0[lane],
                },
            });
        }
        let d = ::flexlink_kernel_api::Lanes::<L>::from(t177).0[lane];
        if !(d > 0.0) {
            return ::core::result::Result::Err(::flexlink_kernel_api::LaneNotPositiveDefinite {
                lane,
                error: ::flexlink_kernel_api::NotPositiveDefinite {
                    pivot: THETA,
                    value: d / ::flexlink_kernel_api::Lanes::<L>::from(t178).0[lane],
                },
            });
        }
    }
    qdd[Q1] = ::flexlink_kernel_api::Lanes::<L>::from(t200).0;
    qdd[Q2] = ::flexlink_kernel_api::Lanes::<L>::from(t202).0;
    qdd[U] = ::flexlink_kernel_api::Lanes::<L>::from(t187).0;
    qdd[THETA] = ::flexlink_kernel_api::Lanes::<L>::from(t188).0;
    ::core::result::Result::Ok(())
}
/// [`accelerations`] of `L` states at once, state `k` in lane `k` of every argument: the same program (221 operations: 71 adds, 145 multiplies, 3 divides, 2 calls) on arrays of `L` values the compiler vectorises, with the values that read no state computed once. Lane `k` of `qdd` is [`accelerations`] of state `k`, bit for bit. Every state's pivots are checked before `qdd` is written; the first state whose mass matrix is not positive definite is the failure value, `qdd` untouched.
pub fn accelerations_batch<const L: usize>(
    p: &Params,
    q: &[[f64; L]; N],
    qd: &[[f64; L]; N],
    inputs: &[[f64; L]; NU],
    qdd: &mut [[f64; L]; N],
) -> ::core::result::Result<(), ::flexlink_kernel_api::LaneNotPositiveDefinite> {
    accelerations_batch_prepared(&Prepared::new(p), q, qd, inputs, qdd)
}
/// The model `beam_particle_seed` as a `flexlink_kernel_api::Kernel`, for `flexlink::Compiled`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Kernel;
impl ::flexlink_kernel_api::Kernel<N> for Kernel {
    type Params = Params;
    type Prepared = Prepared;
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
