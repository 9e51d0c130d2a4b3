// @generated from model/beam_particle_seed.flex by flexlink generate; do not edit.
// eval: 29 outputs, 302 temporaries, 71 adds, 228 multiplies, 1 divides, 2 calls
// mass_and_rhs: 14 outputs, 242 temporaries, 57 adds, 182 multiplies, 1 divides, 2 calls
// mass_matrix: 10 outputs, 69 temporaries, 15 adds, 53 multiplies, 1 divides, 0 calls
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
/// Evaluates M, K, r, T, V, the dissipated power and the outputs at one state, sharing every temporary (302 operations: 71 adds, 228 multiplies, 1 divides, 2 calls).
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
    let t3 = t2 * t2;
    let t4 = t1 * t1;
    let t5 = t4 * t4;
    let t6 = t3 * t5;
    let t7 = t6 * p.m;
    let t8 = p.l * p.rho_a;
    let t9 = 0.09285714285714286 * t8;
    let t10 = t7 + t9;
    let t11 = 4.0 * t10;
    let t12 = 1.0 - t1;
    let t13 = t2 * t12;
    let t14 = t1 * t4;
    let t15 = t13 * t14;
    let t16 = p.m * t15;
    let t17 = q[U] * t16;
    let t18 = p.l * p.l;
    let t19 = p.rho_a * t18;
    let t20 = 0.02619047619047619 * t19;
    let t21 = t17 + t20;
    let t22 = -2.0 * t21;
    let t23 = t2 * t4;
    let t24 = p.m * t23;
    let t25 = q[U] * t24;
    let t26 = 0.175 * t19;
    let t27 = t25 + t26;
    let t28 = 2.0 * t27;
    let t29 = t12 * t12;
    let t30 = t4 * t29;
    let t31 = p.m * t30;
    let t32 = q[U] * q[U];
    let t33 = t31 * t32;
    let t34 = p.l * t18;
    let t35 = p.rho_a * t34;
    let t36 = 0.009523809523809525 * t35;
    let t37 = t33 + t36;
    let t38 = t1 * t12;
    let t39 = p.m * t38;
    let t40 = t32 * t39;
    let t41 = 0.05 * t35;
    let t42 = t40 + t41;
    let t43 = -t42;
    let t44 = t12 * q[Q2];
    let t45 = q[U] * t44;
    let t46 = t2 * q[Q1];
    let t47 = t1 * t46;
    let t48 = 2.0 * t47;
    let t49 = t48 - t45;
    let t50 = t1 * t49;
    let t51 = p.m * t50;
    let t52 = -t51;
    let t53 = t10 * q[Q1];
    let t54 = t21 * q[Q2];
    let t55 = t54 - t53;
    let t56 = q[Q1] * t55;
    let t57 = q[Q2] * q[Q2];
    let t58 = t30 * t57;
    let t59 = 1.0 + t58;
    let t60 = p.m * t59;
    let t61 = t32 * t60;
    let t62 = t57 + 35.0;
    let t63 = t34 * t62;
    let t64 = p.rho_a * t63;
    let t65 = 0.009523809523809525 * t64;
    let t66 = t61 + t65;
    let t67 = 0.25 * t66;
    let t68 = t67 - t56;
    let t69 = 4.0 * t68;
    let t70 = t0 * t0;
    let t71 = t0 * t70;
    let t72 = t71 * p.ei;
    let t73 = 12.0 * t72;
    let t74 = t70 * p.ei;
    let t75 = -6.0 * t74;
    let t76 = t0 * p.ei;
    let t77 = 4.0 * t76;
    let t78 = 0.5 * t54;
    let t79 = t78 - t53;
    let t80 = t79 * qd[THETA];
    let t81 = 1.2 - t1;
    let t82 = t81 * qd[U];
    let t83 = t4 * t82;
    let t84 = p.m * t83;
    let t85 = 2.5 * t84;
    let t86 = t80 + t85;
    let t87 = qd[THETA] * t86;
    let t88 = t0 * t13;
    let t89 = t88 * qd[Q1];
    let t90 = 0.75 - t1;
    let t91 = 1.3333333333333333 - t1;
    let t92 = t90 * t91;
    let t93 = t92 * qd[Q2];
    let t94 = 0.5 * t93;
    let t95 = t94 - t89;
    let t96 = t14 * t95;
    let t97 = p.m * t96;
    let t98 = qd[U] * t97;
    let t99 = 0.25 * t8;
    let t100 = t24 + t99;
    let t101 = cos(q[THETA]);
    let t102 = t100 * t101;
    let t103 = t102 * p.g;
    let t104 = 0.08333333333333333 * t103;
    let t105 = t104 - t98;
    let t106 = 6.0 * t105;
    let t107 = t87 + t106;
    let t108 = -4.0 * t107;
    let t109 = t12 * t49;
    let t110 = t4 * t109;
    let t111 = p.m * t110;
    let t112 = q[U] * t111;
    let t113 = p.l * q[Q2];
    let t114 = 0.18181818181818182 * t113;
    let t115 = t114 - q[Q1];
    let t116 = t18 * t115;
    let t117 = p.rho_a * t116;
    let t118 = 0.05238095238095238 * t117;
    let t119 = t118 - t112;
    let t120 = qd[THETA] * t119;
    let t121 = 0.8 - t1;
    let t122 = qd[U] * t121;
    let t123 = q[U] * t122;
    let t124 = t1 * t123;
    let t125 = p.m * t124;
    let t126 = 5.0 * t125;
    let t127 = t120 + t126;
    let t128 = qd[THETA] * t127;
    let t129 = t1 * t92;
    let t130 = qd[Q1] * t129;
    let t131 = 0.6666666666666666 - t1;
    let t132 = t12 * t131;
    let t133 = qd[Q2] * t132;
    let t134 = q[U] * t133;
    let t135 = 0.5 * t134;
    let t136 = t130 - t135;
    let t137 = t4 * t136;
    let t138 = p.m * t137;
    let t139 = qd[U] * t138;
    let t140 = q[U] * t39;
    let t141 = 0.08333333333333333 * t19;
    let t142 = t140 + t141;
    let t143 = t101 * t142;
    let t144 = p.g * t143;
    let t145 = 0.08333333333333333 * t144;
    let t146 = t139 + t145;
    let t147 = 12.0 * t146;
    let t148 = t128 + t147;
    let t149 = q[Q1] * t88;
    let t150 = q[Q2] * t92;
    let t151 = t150 - t149;
    let t152 = t14 * t151;
    let t153 = q[Q1] * t152;
    let t154 = t4 * t132;
    let t155 = t57 * t154;
    let t156 = t155 + 0.3333333333333333;
    let t157 = q[U] * t156;
    let t158 = 0.25 * t157;
    let t159 = t158 - t153;
    let t160 = qd[THETA] * t159;
    let t161 = t1 * t81;
    let t162 = qd[Q1] * t161;
    let t163 = qd[Q2] * t121;
    let t164 = q[U] * t163;
    let t165 = 0.5 * t164;
    let t166 = t162 - t165;
    let t167 = t1 * t166;
    let t168 = 0.8333333333333334 * t167;
    let t169 = t160 + t168;
    let t170 = p.m * t169;
    let t171 = qd[THETA] * t170;
    let t172 = t93 - t89;
    let t173 = t14 * t172;
    let t174 = p.m * t173;
    let t175 = qd[Q1] * t174;
    let t176 = q[U] * t132;
    let t177 = t4 * t176;
    let t178 = p.m * t177;
    let t179 = qd[Q2] * qd[Q2];
    let t180 = t178 * t179;
    let t181 = t12 * t101;
    let t182 = t0 * t181;
    let t183 = t1 * t182;
    let t184 = q[Q1] * t183;
    let t185 = t101 * t131;
    let t186 = t1 * t185;
    let t187 = q[Q2] * t186;
    let t188 = sin(q[THETA]);
    let t189 = 0.3333333333333333 * t188;
    let t190 = t187 - t189;
    let t191 = 0.5 * t190;
    let t192 = t184 - t191;
    let t193 = p.g * t192;
    let t194 = p.m * t193;
    let t195 = 6.0 * t194;
    let t196 = t195 - inputs[IN_F];
    let t197 = 0.3333333333333333 * t196;
    let t198 = t197 - t180;
    let t199 = 0.25 * t198;
    let t200 = t175 + t199;
    let t201 = t200 - t171;
    let t202 = -12.0 * t201;
    let t203 = p.m * t159;
    let t204 = qd[U] * t203;
    let t205 = t79 * qd[Q1];
    let t206 = qd[Q2] * t119;
    let t207 = 0.25 * t206;
    let t208 = t207 - t205;
    let t209 = 0.3333333333333333 * t208;
    let t210 = t204 + t209;
    let t211 = qd[THETA] * t210;
    let t212 = t0 * t12;
    let t213 = q[Q1] * t212;
    let t214 = q[Q2] * t131;
    let t215 = 0.5 * t214;
    let t216 = t215 - t213;
    let t217 = qd[U] * t216;
    let t218 = t38 * qd[Q1];
    let t219 = qd[Q2] * t131;
    let t220 = q[U] * t219;
    let t221 = 0.5 * t220;
    let t222 = t218 - t221;
    let t223 = t217 + t222;
    let t224 = t1 * t223;
    let t225 = p.m * t224;
    let t226 = qd[U] * t225;
    let t227 = t12 * t188;
    let t228 = t1 * t227;
    let t229 = q[Q2] * t228;
    let t230 = t101 + t229;
    let t231 = p.m * t230;
    let t232 = q[U] * t231;
    let t233 = t100 * t188;
    let t234 = q[Q1] * t233;
    let t235 = q[Q2] * t188;
    let t236 = 6.0 * t101;
    let t237 = t235 + t236;
    let t238 = t18 * t237;
    let t239 = p.rho_a * t238;
    let t240 = 0.041666666666666664 * t239;
    let t241 = t234 - t240;
    let t242 = 2.0 * t241;
    let t243 = t232 - t242;
    let t244 = p.g * t243;
    let t245 = t244 - inputs[IN_TAU];
    let t246 = 0.16666666666666666 * t245;
    let t247 = t226 + t246;
    let t248 = 0.25 * t247;
    let t249 = t211 + t248;
    let t250 = -24.0 * t249;
    let t251 = t68 * qd[THETA];
    let t252 = t51 * qd[U];
    let t253 = t27 * qd[Q1];
    let t254 = t42 * qd[Q2];
    let t255 = 0.5 * t254;
    let t256 = t255 - t253;
    let t257 = 2.0 * t256;
    let t258 = t252 + t257;
    let t259 = 0.5 * t258;
    let t260 = t251 - t259;
    let t261 = qd[THETA] * t260;
    let t262 = t10 * qd[Q1];
    let t263 = t21 * qd[Q2];
    let t264 = t263 - t262;
    let t265 = qd[Q1] * t264;
    let t266 = t37 * t179;
    let t267 = qd[U] * qd[U];
    let t268 = p.m * t267;
    let t269 = t266 + t268;
    let t270 = 0.25 * t269;
    let t271 = t270 - t265;
    let t272 = t261 + t271;
    let t273 = 2.0 * t272;
    let t274 = q[Q1] * t72;
    let t275 = q[Q2] * t74;
    let t276 = 0.3333333333333333 * t103;
    let t277 = t276 - t275;
    let t278 = t274 + t277;
    let t279 = q[Q1] * t278;
    let t280 = p.g * t181;
    let t281 = t1 * t280;
    let t282 = p.m * t281;
    let t283 = q[U] * t282;
    let t284 = q[Q2] * t76;
    let t285 = t101 * p.g;
    let t286 = t18 * t285;
    let t287 = p.rho_a * t286;
    let t288 = 0.041666666666666664 * t287;
    let t289 = t288 - t284;
    let t290 = 2.0 * t289;
    let t291 = t283 + t290;
    let t292 = q[Q2] * t291;
    let t293 = q[U] * p.m;
    let t294 = 0.5 * t19;
    let t295 = t293 + t294;
    let t296 = t188 * t295;
    let t297 = p.g * t296;
    let t298 = t292 - t297;
    let t299 = 0.16666666666666666 * t298;
    let t300 = t299 - t279;
    let t301 = -6.0 * t300;
    out.mass[Q1][Q1] = t11;
    out.mass[Q1][Q2] = t22;
    out.mass[Q2][Q1] = t22;
    out.mass[Q1][U] = 0.0;
    out.mass[U][Q1] = 0.0;
    out.mass[Q1][THETA] = t28;
    out.mass[THETA][Q1] = t28;
    out.mass[Q2][Q2] = t37;
    out.mass[Q2][U] = 0.0;
    out.mass[U][Q2] = 0.0;
    out.mass[Q2][THETA] = t43;
    out.mass[THETA][Q2] = t43;
    out.mass[U][U] = p.m;
    out.mass[U][THETA] = t52;
    out.mass[THETA][U] = t52;
    out.mass[THETA][THETA] = t69;
    out.stiffness[Q1][Q1] = t73;
    out.stiffness[Q1][Q2] = t75;
    out.stiffness[Q2][Q1] = t75;
    out.stiffness[Q1][U] = 0.0;
    out.stiffness[U][Q1] = 0.0;
    out.stiffness[Q1][THETA] = 0.0;
    out.stiffness[THETA][Q1] = 0.0;
    out.stiffness[Q2][Q2] = t77;
    out.stiffness[Q2][U] = 0.0;
    out.stiffness[U][Q2] = 0.0;
    out.stiffness[Q2][THETA] = 0.0;
    out.stiffness[THETA][Q2] = 0.0;
    out.stiffness[U][U] = 0.0;
    out.stiffness[U][THETA] = 0.0;
    out.stiffness[THETA][U] = 0.0;
    out.stiffness[THETA][THETA] = 0.0;
    out.rhs[Q1] = t108;
    out.rhs[Q2] = t148;
    out.rhs[U] = t202;
    out.rhs[THETA] = t250;
    out.kinetic = t273;
    out.potential = t301;
    out.dissipated_power = 0.0;
    out.outputs[OUT_TIP_DEFLECTION] = q[Q1];
    out.outputs[OUT_PARTICLE_DEFLECTION] = t50;
}
/// Evaluates M(q) and r(q, q', inputs) alone, what a time step needs besides the constant K (242 operations: 57 adds, 182 multiplies, 1 divides, 2 calls).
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
    let t3 = t2 * t2;
    let t4 = t1 * t1;
    let t5 = t4 * t4;
    let t6 = t3 * t5;
    let t7 = t6 * p.m;
    let t8 = p.l * p.rho_a;
    let t9 = 0.09285714285714286 * t8;
    let t10 = t7 + t9;
    let t11 = 4.0 * t10;
    let t12 = 1.0 - t1;
    let t13 = t2 * t12;
    let t14 = t1 * t4;
    let t15 = t13 * t14;
    let t16 = p.m * t15;
    let t17 = q[U] * t16;
    let t18 = p.l * p.l;
    let t19 = p.rho_a * t18;
    let t20 = 0.02619047619047619 * t19;
    let t21 = t17 + t20;
    let t22 = -2.0 * t21;
    let t23 = t2 * t4;
    let t24 = p.m * t23;
    let t25 = q[U] * t24;
    let t26 = 0.175 * t19;
    let t27 = t25 + t26;
    let t28 = 2.0 * t27;
    let t29 = t12 * t12;
    let t30 = t4 * t29;
    let t31 = p.m * t30;
    let t32 = q[U] * q[U];
    let t33 = t31 * t32;
    let t34 = p.l * t18;
    let t35 = p.rho_a * t34;
    let t36 = 0.009523809523809525 * t35;
    let t37 = t33 + t36;
    let t38 = t1 * t12;
    let t39 = p.m * t38;
    let t40 = t32 * t39;
    let t41 = 0.05 * t35;
    let t42 = t40 + t41;
    let t43 = -t42;
    let t44 = t12 * q[Q2];
    let t45 = q[U] * t44;
    let t46 = t2 * q[Q1];
    let t47 = t1 * t46;
    let t48 = 2.0 * t47;
    let t49 = t48 - t45;
    let t50 = t1 * t49;
    let t51 = p.m * t50;
    let t52 = -t51;
    let t53 = t10 * q[Q1];
    let t54 = t21 * q[Q2];
    let t55 = t54 - t53;
    let t56 = q[Q1] * t55;
    let t57 = q[Q2] * q[Q2];
    let t58 = t30 * t57;
    let t59 = 1.0 + t58;
    let t60 = p.m * t59;
    let t61 = t32 * t60;
    let t62 = t57 + 35.0;
    let t63 = t34 * t62;
    let t64 = p.rho_a * t63;
    let t65 = 0.009523809523809525 * t64;
    let t66 = t61 + t65;
    let t67 = 0.25 * t66;
    let t68 = t67 - t56;
    let t69 = 4.0 * t68;
    let t70 = 0.5 * t54;
    let t71 = t70 - t53;
    let t72 = t71 * qd[THETA];
    let t73 = 1.2 - t1;
    let t74 = t73 * qd[U];
    let t75 = t4 * t74;
    let t76 = p.m * t75;
    let t77 = 2.5 * t76;
    let t78 = t72 + t77;
    let t79 = qd[THETA] * t78;
    let t80 = t0 * t13;
    let t81 = t80 * qd[Q1];
    let t82 = 0.75 - t1;
    let t83 = 1.3333333333333333 - t1;
    let t84 = t82 * t83;
    let t85 = t84 * qd[Q2];
    let t86 = 0.5 * t85;
    let t87 = t86 - t81;
    let t88 = t14 * t87;
    let t89 = p.m * t88;
    let t90 = qd[U] * t89;
    let t91 = 0.25 * t8;
    let t92 = t24 + t91;
    let t93 = cos(q[THETA]);
    let t94 = t92 * t93;
    let t95 = t94 * p.g;
    let t96 = 0.08333333333333333 * t95;
    let t97 = t96 - t90;
    let t98 = 6.0 * t97;
    let t99 = t79 + t98;
    let t100 = -4.0 * t99;
    let t101 = t12 * t49;
    let t102 = t4 * t101;
    let t103 = p.m * t102;
    let t104 = q[U] * t103;
    let t105 = p.l * q[Q2];
    let t106 = 0.18181818181818182 * t105;
    let t107 = t106 - q[Q1];
    let t108 = t18 * t107;
    let t109 = p.rho_a * t108;
    let t110 = 0.05238095238095238 * t109;
    let t111 = t110 - t104;
    let t112 = qd[THETA] * t111;
    let t113 = 0.8 - t1;
    let t114 = qd[U] * t113;
    let t115 = q[U] * t114;
    let t116 = t1 * t115;
    let t117 = p.m * t116;
    let t118 = 5.0 * t117;
    let t119 = t112 + t118;
    let t120 = qd[THETA] * t119;
    let t121 = t1 * t84;
    let t122 = qd[Q1] * t121;
    let t123 = 0.6666666666666666 - t1;
    let t124 = t12 * t123;
    let t125 = qd[Q2] * t124;
    let t126 = q[U] * t125;
    let t127 = 0.5 * t126;
    let t128 = t122 - t127;
    let t129 = t4 * t128;
    let t130 = p.m * t129;
    let t131 = qd[U] * t130;
    let t132 = q[U] * t39;
    let t133 = 0.08333333333333333 * t19;
    let t134 = t132 + t133;
    let t135 = t93 * t134;
    let t136 = p.g * t135;
    let t137 = 0.08333333333333333 * t136;
    let t138 = t131 + t137;
    let t139 = 12.0 * t138;
    let t140 = t120 + t139;
    let t141 = q[Q1] * t80;
    let t142 = q[Q2] * t84;
    let t143 = t142 - t141;
    let t144 = t14 * t143;
    let t145 = q[Q1] * t144;
    let t146 = t4 * t124;
    let t147 = t57 * t146;
    let t148 = t147 + 0.3333333333333333;
    let t149 = q[U] * t148;
    let t150 = 0.25 * t149;
    let t151 = t150 - t145;
    let t152 = qd[THETA] * t151;
    let t153 = t1 * t73;
    let t154 = qd[Q1] * t153;
    let t155 = qd[Q2] * t113;
    let t156 = q[U] * t155;
    let t157 = 0.5 * t156;
    let t158 = t154 - t157;
    let t159 = t1 * t158;
    let t160 = 0.8333333333333334 * t159;
    let t161 = t152 + t160;
    let t162 = p.m * t161;
    let t163 = qd[THETA] * t162;
    let t164 = t85 - t81;
    let t165 = t14 * t164;
    let t166 = p.m * t165;
    let t167 = qd[Q1] * t166;
    let t168 = q[U] * t124;
    let t169 = t4 * t168;
    let t170 = p.m * t169;
    let t171 = qd[Q2] * qd[Q2];
    let t172 = t170 * t171;
    let t173 = t0 * t12;
    let t174 = t93 * t173;
    let t175 = t1 * t174;
    let t176 = q[Q1] * t175;
    let t177 = t93 * t123;
    let t178 = t1 * t177;
    let t179 = q[Q2] * t178;
    let t180 = sin(q[THETA]);
    let t181 = 0.3333333333333333 * t180;
    let t182 = t179 - t181;
    let t183 = 0.5 * t182;
    let t184 = t176 - t183;
    let t185 = p.g * t184;
    let t186 = p.m * t185;
    let t187 = 6.0 * t186;
    let t188 = t187 - inputs[IN_F];
    let t189 = 0.3333333333333333 * t188;
    let t190 = t189 - t172;
    let t191 = 0.25 * t190;
    let t192 = t167 + t191;
    let t193 = t192 - t163;
    let t194 = -12.0 * t193;
    let t195 = p.m * t151;
    let t196 = qd[U] * t195;
    let t197 = t71 * qd[Q1];
    let t198 = qd[Q2] * t111;
    let t199 = 0.25 * t198;
    let t200 = t199 - t197;
    let t201 = 0.3333333333333333 * t200;
    let t202 = t196 + t201;
    let t203 = qd[THETA] * t202;
    let t204 = q[Q1] * t173;
    let t205 = q[Q2] * t123;
    let t206 = 0.5 * t205;
    let t207 = t206 - t204;
    let t208 = qd[U] * t207;
    let t209 = t38 * qd[Q1];
    let t210 = qd[Q2] * t123;
    let t211 = q[U] * t210;
    let t212 = 0.5 * t211;
    let t213 = t209 - t212;
    let t214 = t208 + t213;
    let t215 = t1 * t214;
    let t216 = p.m * t215;
    let t217 = qd[U] * t216;
    let t218 = t12 * t180;
    let t219 = t1 * t218;
    let t220 = q[Q2] * t219;
    let t221 = t93 + t220;
    let t222 = p.m * t221;
    let t223 = q[U] * t222;
    let t224 = t92 * t180;
    let t225 = q[Q1] * t224;
    let t226 = q[Q2] * t180;
    let t227 = 6.0 * t93;
    let t228 = t226 + t227;
    let t229 = t18 * t228;
    let t230 = p.rho_a * t229;
    let t231 = 0.041666666666666664 * t230;
    let t232 = t225 - t231;
    let t233 = 2.0 * t232;
    let t234 = t223 - t233;
    let t235 = p.g * t234;
    let t236 = t235 - inputs[IN_TAU];
    let t237 = 0.16666666666666666 * t236;
    let t238 = t217 + t237;
    let t239 = 0.25 * t238;
    let t240 = t203 + t239;
    let t241 = -24.0 * t240;
    mass[Q1][Q1] = t11;
    mass[Q1][Q2] = t22;
    mass[Q2][Q1] = t22;
    mass[Q1][U] = 0.0;
    mass[U][Q1] = 0.0;
    mass[Q1][THETA] = t28;
    mass[THETA][Q1] = t28;
    mass[Q2][Q2] = t37;
    mass[Q2][U] = 0.0;
    mass[U][Q2] = 0.0;
    mass[Q2][THETA] = t43;
    mass[THETA][Q2] = t43;
    mass[U][U] = p.m;
    mass[U][THETA] = t52;
    mass[THETA][U] = t52;
    mass[THETA][THETA] = t69;
    rhs[Q1] = t100;
    rhs[Q2] = t140;
    rhs[U] = t194;
    rhs[THETA] = t241;
}
/// Evaluates the mass matrix M(q) alone (69 operations: 15 adds, 53 multiplies, 1 divides, 0 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn mass_matrix(p: &Params, q: &[f64; N], out: &mut [[f64; N]; N]) {
    let t0 = q[U] / p.l;
    let t1 = 1.5 - t0;
    let t2 = t1 * t1;
    let t3 = t0 * t0;
    let t4 = t3 * t3;
    let t5 = t2 * t4;
    let t6 = t5 * p.m;
    let t7 = p.l * p.rho_a;
    let t8 = 0.09285714285714286 * t7;
    let t9 = t6 + t8;
    let t10 = 4.0 * t9;
    let t11 = 1.0 - t0;
    let t12 = t1 * t11;
    let t13 = t0 * t3;
    let t14 = t12 * t13;
    let t15 = p.m * t14;
    let t16 = q[U] * t15;
    let t17 = p.l * p.l;
    let t18 = p.rho_a * t17;
    let t19 = 0.02619047619047619 * t18;
    let t20 = t16 + t19;
    let t21 = -2.0 * t20;
    let t22 = t1 * t3;
    let t23 = p.m * t22;
    let t24 = q[U] * t23;
    let t25 = 0.175 * t18;
    let t26 = t24 + t25;
    let t27 = 2.0 * t26;
    let t28 = t11 * t11;
    let t29 = t3 * t28;
    let t30 = p.m * t29;
    let t31 = q[U] * q[U];
    let t32 = t30 * t31;
    let t33 = p.l * t17;
    let t34 = p.rho_a * t33;
    let t35 = 0.009523809523809525 * t34;
    let t36 = t32 + t35;
    let t37 = t0 * t11;
    let t38 = p.m * t37;
    let t39 = t31 * t38;
    let t40 = 0.05 * t34;
    let t41 = t39 + t40;
    let t42 = -t41;
    let t43 = t11 * q[Q2];
    let t44 = q[U] * t43;
    let t45 = t1 * q[Q1];
    let t46 = t0 * t45;
    let t47 = 2.0 * t46;
    let t48 = t47 - t44;
    let t49 = t0 * t48;
    let t50 = p.m * t49;
    let t51 = -t50;
    let t52 = t9 * q[Q1];
    let t53 = t20 * q[Q2];
    let t54 = t53 - t52;
    let t55 = q[Q1] * t54;
    let t56 = q[Q2] * q[Q2];
    let t57 = t29 * t56;
    let t58 = 1.0 + t57;
    let t59 = p.m * t58;
    let t60 = t31 * t59;
    let t61 = t56 + 35.0;
    let t62 = t33 * t61;
    let t63 = p.rho_a * t62;
    let t64 = 0.009523809523809525 * t63;
    let t65 = t60 + t64;
    let t66 = 0.25 * t65;
    let t67 = t66 - t55;
    let t68 = 4.0 * t67;
    out[Q1][Q1] = t10;
    out[Q1][Q2] = t21;
    out[Q2][Q1] = t21;
    out[Q1][U] = 0.0;
    out[U][Q1] = 0.0;
    out[Q1][THETA] = t27;
    out[THETA][Q1] = t27;
    out[Q2][Q2] = t36;
    out[Q2][U] = 0.0;
    out[U][Q2] = 0.0;
    out[Q2][THETA] = t42;
    out[THETA][Q2] = t42;
    out[U][U] = p.m;
    out[U][THETA] = t51;
    out[THETA][U] = t51;
    out[THETA][THETA] = t68;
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
/// Evaluates the exact derivatives `dr/dq`, `dr/dq'`, `dr/du` and `(dM/dq) qdd` at one state and acceleration `qdd`, what Newton's method and linearization need (482 operations: 98 adds, 381 multiplies, 1 divides, 2 calls).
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
    let t332 = t14 * q[Q2];
    let t333 = q[U] * t332;
    let t334 = t2 * q[Q1];
    let t335 = t1 * t334;
    let t336 = 2.0 * t335;
    let t337 = t336 - t333;
    let t338 = t14 * t337;
    let t339 = t4 * t338;
    let t340 = p.m * t339;
    let t341 = q[U] * t340;
    let t342 = p.l * q[Q2];
    let t343 = 0.18181818181818182 * t342;
    let t344 = t343 - q[Q1];
    let t345 = t20 * t344;
    let t346 = p.rho_a * t345;
    let t347 = 0.05238095238095238 * t346;
    let t348 = t347 - t341;
    let t349 = qd[THETA] * t348;
    let t350 = q[U] * t37;
    let t351 = t1 * t350;
    let t352 = p.m * t351;
    let t353 = 2.5 * t352;
    let t354 = t349 + t353;
    let t355 = 2.0 * t354;
    let t356 = 24.0 * t301;
    let t357 = -12.0 * t330;
    let t358 = t31 - t27;
    let t359 = t16 * t358;
    let t360 = q[Q1] * t359;
    let t361 = t4 * t85;
    let t362 = t145 * t361;
    let t363 = 0.3333333333333333 + t362;
    let t364 = q[U] * t363;
    let t365 = 0.25 * t364;
    let t366 = t365 - t360;
    let t367 = qd[THETA] * t366;
    let t368 = t1 * t294;
    let t369 = qd[Q1] * t368;
    let t370 = t36 * qd[Q2];
    let t371 = q[U] * t370;
    let t372 = 0.5 * t371;
    let t373 = t369 - t372;
    let t374 = t1 * t373;
    let t375 = 0.4166666666666667 * t374;
    let t376 = t367 + t375;
    let t377 = p.m * t376;
    let t378 = 24.0 * t377;
    let t379 = t14 * qd[U];
    let t380 = t4 * t379;
    let t381 = p.m * t380;
    let t382 = 0.75 * t381;
    let t383 = t307 - t382;
    let t384 = 8.0 * t383;
    let t385 = qd[U] * t84;
    let t386 = q[U] * t385;
    let t387 = t1 * t386;
    let t388 = p.m * t387;
    let t389 = 1.5 * t388;
    let t390 = t349 - t389;
    let t391 = -2.0 * t390;
    let t392 = q[Q1] * t207;
    let t393 = q[Q2] * t84;
    let t394 = 0.5 * t393;
    let t395 = t394 - t392;
    let t396 = qd[U] * t395;
    let t397 = qd[Q1] * t117;
    let t398 = qd[Q2] * t84;
    let t399 = q[U] * t398;
    let t400 = 0.5 * t399;
    let t401 = t397 - t400;
    let t402 = 0.5 * t401;
    let t403 = t396 + t402;
    let t404 = t1 * t403;
    let t405 = 0.5 * t404;
    let t406 = t367 + t405;
    let t407 = p.m * t406;
    let t408 = -24.0 * t407;
    let t409 = p.m * t366;
    let t410 = qd[U] * t409;
    let t411 = qd[Q1] * t306;
    let t412 = qd[Q2] * t348;
    let t413 = 0.25 * t412;
    let t414 = t413 - t411;
    let t415 = 0.3333333333333333 * t414;
    let t416 = t410 + t415;
    let t417 = -24.0 * t416;
    let t418 = t290 * qdd[Q1];
    let t419 = t292 * qdd[Q2];
    let t420 = 1.125 - t1;
    let t421 = t420 * qdd[THETA];
    let t422 = 0.6666666666666666 * t421;
    let t423 = t419 - t422;
    let t424 = 0.5 * t423;
    let t425 = t418 - t424;
    let t426 = t4 * t425;
    let t427 = p.m * t426;
    let t428 = 24.0 * t427;
    let t429 = t319 * qdd[Q1];
    let t430 = t321 * qdd[Q2];
    let t431 = t28 * qdd[THETA];
    let t432 = 0.6666666666666666 * t431;
    let t433 = t430 - t432;
    let t434 = q[U] * t433;
    let t435 = 0.5 * t434;
    let t436 = t435 - t429;
    let t437 = t1 * t436;
    let t438 = p.m * t437;
    let t439 = 12.0 * t438;
    let t440 = t2 * qdd[THETA];
    let t441 = t4 * t440;
    let t442 = p.m * t441;
    let t443 = -2.0 * t442;
    let t444 = t14 * qdd[THETA];
    let t445 = q[U] * t444;
    let t446 = t1 * t445;
    let t447 = p.m * t446;
    let t448 = t395 * qdd[THETA];
    let t449 = t1 * t448;
    let t450 = p.m * t449;
    let t451 = 6.0 * t450;
    let t452 = t306 * qdd[THETA];
    let t453 = t2 * qdd[U];
    let t454 = t4 * t453;
    let t455 = p.m * t454;
    let t456 = 0.25 * t455;
    let t457 = t452 + t456;
    let t458 = -8.0 * t457;
    let t459 = t348 * qdd[THETA];
    let t460 = t14 * qdd[U];
    let t461 = q[U] * t460;
    let t462 = t1 * t461;
    let t463 = p.m * t462;
    let t464 = 0.5 * t463;
    let t465 = t459 + t464;
    let t466 = 2.0 * t465;
    let t467 = t366 * qdd[THETA];
    let t468 = t395 * qdd[U];
    let t469 = t1 * t420;
    let t470 = qdd[Q1] * t469;
    let t471 = t28 * qdd[Q2];
    let t472 = q[U] * t471;
    let t473 = 0.5 * t472;
    let t474 = t470 - t473;
    let t475 = 1.3333333333333333 * t474;
    let t476 = t468 + t475;
    let t477 = t1 * t476;
    let t478 = 0.25 * t477;
    let t479 = t467 + t478;
    let t480 = p.m * t479;
    let t481 = 24.0 * t480;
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
    out.rhs_velocity[Q2][THETA] = t355;
    out.rhs_velocity[U][Q1] = t356;
    out.rhs_velocity[U][Q2] = t357;
    out.rhs_velocity[U][U] = 0.0;
    out.rhs_velocity[U][THETA] = t378;
    out.rhs_velocity[THETA][Q1] = t384;
    out.rhs_velocity[THETA][Q2] = t391;
    out.rhs_velocity[THETA][U] = t408;
    out.rhs_velocity[THETA][THETA] = t417;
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
    out.mass_position[Q1][U] = t428;
    out.mass_position[Q1][THETA] = 0.0;
    out.mass_position[Q2][Q1] = 0.0;
    out.mass_position[Q2][Q2] = 0.0;
    out.mass_position[Q2][U] = t439;
    out.mass_position[Q2][THETA] = 0.0;
    out.mass_position[U][Q1] = t443;
    out.mass_position[U][Q2] = t447;
    out.mass_position[U][U] = t451;
    out.mass_position[U][THETA] = 0.0;
    out.mass_position[THETA][Q1] = t458;
    out.mass_position[THETA][Q2] = t466;
    out.mass_position[THETA][U] = t481;
    out.mass_position[THETA][THETA] = 0.0;
}
/// The accelerations `qdd = M^-1 (r - K q)` at one state: M, r and a straight-line `L D L^T` solve for this model's size, skipping the 2 identically zero entries of M's upper triangle (302 operations: 74 adds, 221 multiplies, 5 divides, 2 calls, 4 entries of L). Returns the first pivot that is not positive, leaving `qdd` untouched, when M is not positive definite.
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
    let t3 = t2 * t2;
    let t4 = t1 * t1;
    let t5 = t4 * t4;
    let t6 = t3 * t5;
    let t7 = t6 * p.m;
    let t8 = p.l * p.rho_a;
    let t9 = 0.09285714285714286 * t8;
    let t10 = t7 + t9;
    let t11 = 4.0 * t10;
    let t12 = 1.0 - t1;
    let t13 = t2 * t12;
    let t14 = t1 * t4;
    let t15 = t13 * t14;
    let t16 = p.m * t15;
    let t17 = q[U] * t16;
    let t18 = p.l * p.l;
    let t19 = p.rho_a * t18;
    let t20 = 0.02619047619047619 * t19;
    let t21 = t17 + t20;
    let t22 = -2.0 * t21;
    let t23 = t2 * t4;
    let t24 = p.m * t23;
    let t25 = q[U] * t24;
    let t26 = 0.175 * t19;
    let t27 = t25 + t26;
    let t28 = 2.0 * t27;
    let t29 = t12 * t12;
    let t30 = t4 * t29;
    let t31 = p.m * t30;
    let t32 = q[U] * q[U];
    let t33 = t31 * t32;
    let t34 = p.l * t18;
    let t35 = p.rho_a * t34;
    let t36 = 0.009523809523809525 * t35;
    let t37 = t33 + t36;
    let t38 = t1 * t12;
    let t39 = p.m * t38;
    let t40 = t32 * t39;
    let t41 = 0.05 * t35;
    let t42 = t40 + t41;
    let t43 = -t42;
    let t44 = t12 * q[Q2];
    let t45 = q[U] * t44;
    let t46 = t2 * q[Q1];
    let t47 = t1 * t46;
    let t48 = 2.0 * t47;
    let t49 = t48 - t45;
    let t50 = t1 * t49;
    let t51 = p.m * t50;
    let t52 = -t51;
    let t53 = t10 * q[Q1];
    let t54 = t21 * q[Q2];
    let t55 = t54 - t53;
    let t56 = q[Q1] * t55;
    let t57 = q[Q2] * q[Q2];
    let t58 = t30 * t57;
    let t59 = 1.0 + t58;
    let t60 = p.m * t59;
    let t61 = t32 * t60;
    let t62 = t57 + 35.0;
    let t63 = t34 * t62;
    let t64 = p.rho_a * t63;
    let t65 = 0.009523809523809525 * t64;
    let t66 = t61 + t65;
    let t67 = 0.25 * t66;
    let t68 = t67 - t56;
    let t69 = 4.0 * t68;
    let t70 = 0.5 * t54;
    let t71 = t70 - t53;
    let t72 = t71 * qd[THETA];
    let t73 = 1.2 - t1;
    let t74 = t73 * qd[U];
    let t75 = t4 * t74;
    let t76 = p.m * t75;
    let t77 = 2.5 * t76;
    let t78 = t72 + t77;
    let t79 = qd[THETA] * t78;
    let t80 = t0 * t13;
    let t81 = t80 * qd[Q1];
    let t82 = 0.75 - t1;
    let t83 = 1.3333333333333333 - t1;
    let t84 = t82 * t83;
    let t85 = t84 * qd[Q2];
    let t86 = 0.5 * t85;
    let t87 = t86 - t81;
    let t88 = t14 * t87;
    let t89 = p.m * t88;
    let t90 = qd[U] * t89;
    let t91 = t0 * t0;
    let t92 = t0 * t91;
    let t93 = t92 * p.ei;
    let t94 = q[Q1] * t93;
    let t95 = t91 * p.ei;
    let t96 = q[Q2] * t95;
    let t97 = 0.25 * t8;
    let t98 = t24 + t97;
    let t99 = cos(q[THETA]);
    let t100 = t98 * t99;
    let t101 = t100 * p.g;
    let t102 = 0.3333333333333333 * t101;
    let t103 = t102 - t96;
    let t104 = 0.5 * t103;
    let t105 = t94 + t104;
    let t106 = 0.5 * t105;
    let t107 = t106 - t90;
    let t108 = 6.0 * t107;
    let t109 = t79 + t108;
    let t110 = -4.0 * t109;
    let t111 = t12 * t49;
    let t112 = t4 * t111;
    let t113 = p.m * t112;
    let t114 = q[U] * t113;
    let t115 = p.l * q[Q2];
    let t116 = 0.18181818181818182 * t115;
    let t117 = t116 - q[Q1];
    let t118 = t18 * t117;
    let t119 = p.rho_a * t118;
    let t120 = 0.05238095238095238 * t119;
    let t121 = t120 - t114;
    let t122 = qd[THETA] * t121;
    let t123 = 0.8 - t1;
    let t124 = qd[U] * t123;
    let t125 = q[U] * t124;
    let t126 = t1 * t125;
    let t127 = p.m * t126;
    let t128 = 5.0 * t127;
    let t129 = t122 + t128;
    let t130 = qd[THETA] * t129;
    let t131 = t1 * t84;
    let t132 = qd[Q1] * t131;
    let t133 = 0.6666666666666666 - t1;
    let t134 = t12 * t133;
    let t135 = qd[Q2] * t134;
    let t136 = q[U] * t135;
    let t137 = 0.5 * t136;
    let t138 = t132 - t137;
    let t139 = t4 * t138;
    let t140 = p.m * t139;
    let t141 = qd[U] * t140;
    let t142 = t12 * t99;
    let t143 = p.g * t142;
    let t144 = t1 * t143;
    let t145 = p.m * t144;
    let t146 = q[U] * t145;
    let t147 = q[Q1] * t95;
    let t148 = t0 * p.ei;
    let t149 = q[Q2] * t148;
    let t150 = t99 * p.g;
    let t151 = t18 * t150;
    let t152 = p.rho_a * t151;
    let t153 = 0.020833333333333332 * t152;
    let t154 = t153 - t149;
    let t155 = 0.6666666666666666 * t154;
    let t156 = t147 + t155;
    let t157 = 6.0 * t156;
    let t158 = t146 + t157;
    let t159 = 0.08333333333333333 * t158;
    let t160 = t141 + t159;
    let t161 = 12.0 * t160;
    let t162 = t130 + t161;
    let t163 = q[Q1] * t80;
    let t164 = q[Q2] * t84;
    let t165 = t164 - t163;
    let t166 = t14 * t165;
    let t167 = q[Q1] * t166;
    let t168 = t4 * t134;
    let t169 = t57 * t168;
    let t170 = 0.3333333333333333 + t169;
    let t171 = q[U] * t170;
    let t172 = 0.25 * t171;
    let t173 = t172 - t167;
    let t174 = qd[THETA] * t173;
    let t175 = t1 * t73;
    let t176 = qd[Q1] * t175;
    let t177 = qd[Q2] * t123;
    let t178 = q[U] * t177;
    let t179 = 0.5 * t178;
    let t180 = t176 - t179;
    let t181 = t1 * t180;
    let t182 = 0.8333333333333334 * t181;
    let t183 = t174 + t182;
    let t184 = p.m * t183;
    let t185 = qd[THETA] * t184;
    let t186 = t85 - t81;
    let t187 = t14 * t186;
    let t188 = p.m * t187;
    let t189 = qd[Q1] * t188;
    let t190 = q[U] * t134;
    let t191 = t4 * t190;
    let t192 = p.m * t191;
    let t193 = qd[Q2] * qd[Q2];
    let t194 = t192 * t193;
    let t195 = t0 * t142;
    let t196 = t1 * t195;
    let t197 = q[Q1] * t196;
    let t198 = t99 * t133;
    let t199 = t1 * t198;
    let t200 = q[Q2] * t199;
    let t201 = sin(q[THETA]);
    let t202 = 0.3333333333333333 * t201;
    let t203 = t200 - t202;
    let t204 = 0.5 * t203;
    let t205 = t197 - t204;
    let t206 = p.g * t205;
    let t207 = p.m * t206;
    let t208 = 6.0 * t207;
    let t209 = t208 - inputs[IN_F];
    let t210 = 0.3333333333333333 * t209;
    let t211 = t210 - t194;
    let t212 = 0.25 * t211;
    let t213 = t189 + t212;
    let t214 = t213 - t185;
    let t215 = -12.0 * t214;
    let t216 = p.m * t173;
    let t217 = qd[U] * t216;
    let t218 = t71 * qd[Q1];
    let t219 = qd[Q2] * t121;
    let t220 = 0.25 * t219;
    let t221 = t220 - t218;
    let t222 = 0.3333333333333333 * t221;
    let t223 = t217 + t222;
    let t224 = qd[THETA] * t223;
    let t225 = t0 * t12;
    let t226 = q[Q1] * t225;
    let t227 = q[Q2] * t133;
    let t228 = 0.5 * t227;
    let t229 = t228 - t226;
    let t230 = qd[U] * t229;
    let t231 = t38 * qd[Q1];
    let t232 = qd[Q2] * t133;
    let t233 = q[U] * t232;
    let t234 = 0.5 * t233;
    let t235 = t231 - t234;
    let t236 = t230 + t235;
    let t237 = t1 * t236;
    let t238 = p.m * t237;
    let t239 = qd[U] * t238;
    let t240 = t12 * t201;
    let t241 = t1 * t240;
    let t242 = q[Q2] * t241;
    let t243 = t99 + t242;
    let t244 = p.m * t243;
    let t245 = q[U] * t244;
    let t246 = t98 * t201;
    let t247 = q[Q1] * t246;
    let t248 = q[Q2] * t201;
    let t249 = 6.0 * t99;
    let t250 = t248 + t249;
    let t251 = t18 * t250;
    let t252 = p.rho_a * t251;
    let t253 = 0.041666666666666664 * t252;
    let t254 = t247 - t253;
    let t255 = 2.0 * t254;
    let t256 = t245 - t255;
    let t257 = p.g * t256;
    let t258 = t257 - inputs[IN_TAU];
    let t259 = 0.16666666666666666 * t258;
    let t260 = t239 + t259;
    let t261 = 0.25 * t260;
    let t262 = t224 + t261;
    let t263 = -24.0 * t262;
    let t264 = 1.0 / t11;
    let t265 = t22 * t264;
    let t266 = t28 * t264;
    let t267 = t22 * t265;
    let t268 = t37 - t267;
    let t269 = 1.0 / t268;
    let t270 = t22 * t266;
    let t271 = t43 - t270;
    let t272 = t269 * t271;
    let t273 = 1.0 / p.m;
    let t274 = t52 * t273;
    let t275 = t28 * t266;
    let t276 = t69 - t275;
    let t277 = t271 * t272;
    let t278 = t276 - t277;
    let t279 = t52 * t274;
    let t280 = t278 - t279;
    let t281 = 1.0 / t280;
    let t282 = t110 * t265;
    let t283 = t162 - t282;
    let t284 = t110 * t266;
    let t285 = t263 - t284;
    let t286 = t272 * t283;
    let t287 = t285 - t286;
    let t288 = t215 * t274;
    let t289 = t287 - t288;
    let t290 = t281 * t289;
    let t291 = t215 * t273;
    let t292 = t274 * t290;
    let t293 = t291 - t292;
    let t294 = t269 * t283;
    let t295 = t272 * t290;
    let t296 = t294 - t295;
    let t297 = t110 * t264;
    let t298 = t265 * t296;
    let t299 = t297 - t298;
    let t300 = t266 * t290;
    let t301 = t299 - t300;
    if !(t11 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: Q1,
            value: t11,
        });
    }
    if !(t268 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: Q2,
            value: t268,
        });
    }
    if !(p.m > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: U,
            value: p.m,
        });
    }
    if !(t280 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: THETA,
            value: t280,
        });
    }
    qdd[Q1] = t301;
    qdd[Q2] = t296;
    qdd[U] = t293;
    qdd[THETA] = t290;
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
