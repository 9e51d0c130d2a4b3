// @generated from model/beam_particle_seed.flex by flexlink generate; do not edit.
// eval: 28 outputs, 318 temporaries, 73 adds, 242 multiplies, 1 divides, 2 calls
// mass_and_rhs: 14 outputs, 257 temporaries, 58 adds, 196 multiplies, 1 divides, 2 calls
// mass_matrix: 10 outputs, 70 temporaries, 14 adds, 55 multiplies, 1 divides, 0 calls
//! Kernels of the model `beam_particle_seed`.
//!
//! Rotating flexible beam carrying a sliding particle, with the kinematics of the seed's printed matrices.
//!
//! One cubic Hermite element clamped at the hub: `q1` is the tip deflection and `q2` the tip
//! slope. The hub angle `theta` is measured from the horizontal and gravity points along the
//! inertial -y axis. A beam point sits at `P(x) = R(theta) [x, w(x, t)]`; the particle of mass
//! `m` sits at `P(u)` with `u` a free coordinate. As in the seed, its velocity omits the
//! convective term `w'(u) u'`: it slides along the undeformed axis, `v_p = (dP/dt at fixed x)(u) + R [u', 0]`.

/// Parameters of the model `beam_particle_seed`.
#[derive(Clone, Copy, Debug, Default, PartialEq)]
pub struct Params {
    /// Parameter `rho_a`: Beam mass per unit length [kg/m].
    pub rho_a: f64,
    /// Parameter `ei`: Flexural rigidity E I [N m^2].
    pub ei: f64,
    /// Parameter `l`: Beam length [m].
    pub l: f64,
    /// Parameter `m`: Particle mass [kg].
    pub m: f64,
    /// Parameter `g`: Gravitational acceleration [m/s^2].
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
/// Index of coordinate `q1`: Tip deflection [m].
pub const Q1: usize = 0;
/// Index of coordinate `q2`: Tip slope [rad].
pub const Q2: usize = 1;
/// Index of coordinate `u`: Particle position along the beam, from the hub [m].
pub const U: usize = 2;
/// Index of coordinate `theta`: Hub angle from the horizontal [rad].
pub const THETA: usize = 3;
/// Index of input `tau`: Hub torque [N m]. It acts on `theta`.
pub const IN_TAU: usize = 0;
/// Index of input `f`: Axial force between beam and particle [N]. It acts on `u`.
pub const IN_F: usize = 1;
/// Index of output `tip_deflection`: Tip deflection in the rotating frame [m].
pub const OUT_TIP_DEFLECTION: usize = 0;
/// Index of output `particle_deflection`: Lateral deflection of the beam under the particle [m].
pub const OUT_PARTICLE_DEFLECTION: usize = 1;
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
        outputs: [0.0; NO],
    };
}
impl Default for Output {
    fn default() -> Output {
        Output::ZERO
    }
}
/// Evaluates M, K, r, T, V and the outputs at one state, sharing every temporary (318 operations: 73 adds, 242 multiplies, 1 divides, 2 calls).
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
    let t2 = 0.6666666666666666 * t1;
    let t3 = 1.0 - t2;
    let t4 = t3 * t3;
    let t5 = t1 * t1;
    let t6 = t5 * t5;
    let t7 = t4 * t6;
    let t8 = t7 * p.m;
    let t9 = p.l * p.rho_a;
    let t10 = 0.04126984126984127 * t9;
    let t11 = t8 + t10;
    let t12 = 9.0 * t11;
    let t13 = t1 - 1.0;
    let t14 = t3 * t13;
    let t15 = t1 * t5;
    let t16 = t14 * t15;
    let t17 = p.m * t16;
    let t18 = q[U] * t17;
    let t19 = p.l * p.l;
    let t20 = p.rho_a * t19;
    let t21 = 0.01746031746031746 * t20;
    let t22 = t18 - t21;
    let t23 = 3.0 * t22;
    let t24 = t3 * t5;
    let t25 = p.m * t24;
    let t26 = q[U] * t25;
    let t27 = 0.11666666666666667 * t20;
    let t28 = t26 + t27;
    let t29 = 3.0 * t28;
    let t30 = t13 * t13;
    let t31 = t5 * t30;
    let t32 = p.m * t31;
    let t33 = q[U] * q[U];
    let t34 = t32 * t33;
    let t35 = p.l * t19;
    let t36 = p.rho_a * t35;
    let t37 = 0.009523809523809525 * t36;
    let t38 = t34 + t37;
    let t39 = t1 * t13;
    let t40 = p.m * t39;
    let t41 = t33 * t40;
    let t42 = 0.05 * t36;
    let t43 = t41 - t42;
    let t44 = t13 * q[Q2];
    let t45 = q[U] * t44;
    let t46 = t3 * q[Q1];
    let t47 = t1 * t46;
    let t48 = 3.0 * t47;
    let t49 = t45 + t48;
    let t50 = t1 * t49;
    let t51 = p.m * t50;
    let t52 = -t51;
    let t53 = t11 * q[Q1];
    let t54 = t22 * q[Q2];
    let t55 = 1.5 * t53;
    let t56 = t54 + t55;
    let t57 = q[Q1] * t56;
    let t58 = q[Q2] * q[Q2];
    let t59 = t31 * t58;
    let t60 = 1.0 + t59;
    let t61 = p.m * t60;
    let t62 = t33 * t61;
    let t63 = 0.02857142857142857 * t58;
    let t64 = 1.0 + t63;
    let t65 = t35 * t64;
    let t66 = p.rho_a * t65;
    let t67 = 0.3333333333333333 * t66;
    let t68 = t62 + t67;
    let t69 = 6.0 * t57;
    let t70 = t68 + t69;
    let t71 = t0 * t0;
    let t72 = t0 * t71;
    let t73 = t72 * p.ei;
    let t74 = 12.0 * t73;
    let t75 = t71 * p.ei;
    let t76 = -6.0 * t75;
    let t77 = t0 * p.ei;
    let t78 = 4.0 * t77;
    let t79 = 3.0 * t53;
    let t80 = t54 + t79;
    let t81 = t80 * qd[THETA];
    let t82 = 0.8333333333333334 * t1;
    let t83 = 1.0 - t82;
    let t84 = t83 * qd[U];
    let t85 = t5 * t84;
    let t86 = p.m * t85;
    let t87 = 0.25 * t81;
    let t88 = t86 - t87;
    let t89 = qd[THETA] * t88;
    let t90 = t0 * t14;
    let t91 = t90 * qd[Q1];
    let t92 = 1.3333333333333333 * t1;
    let t93 = 1.0 - t92;
    let t94 = 0.75 * t1;
    let t95 = 1.0 - t94;
    let t96 = t93 * t95;
    let t97 = t96 * qd[Q2];
    let t98 = 0.3333333333333333 * t97;
    let t99 = t91 + t98;
    let t100 = t15 * t99;
    let t101 = p.m * t100;
    let t102 = qd[U] * t101;
    let t103 = 0.16666666666666666 * t9;
    let t104 = t25 + t103;
    let t105 = cos(q[THETA]);
    let t106 = t104 * t105;
    let t107 = t106 * p.g;
    let t108 = 12.0 * t102;
    let t109 = t107 - t108;
    let t110 = 4.0 * t89;
    let t111 = t109 + t110;
    let t112 = -3.0 * t111;
    let t113 = t30 * q[Q2];
    let t114 = q[U] * t113;
    let t115 = t14 * q[Q1];
    let t116 = t1 * t115;
    let t117 = 3.0 * t116;
    let t118 = t114 + t117;
    let t119 = t5 * t118;
    let t120 = p.m * t119;
    let t121 = q[U] * t120;
    let t122 = p.l * q[Q2];
    let t123 = 5.5 * q[Q1];
    let t124 = t122 - t123;
    let t125 = t19 * t124;
    let t126 = p.rho_a * t125;
    let t127 = 0.009523809523809525 * t126;
    let t128 = t121 + t127;
    let t129 = qd[THETA] * t128;
    let t130 = 1.25 * t1;
    let t131 = 1.0 - t130;
    let t132 = qd[U] * t131;
    let t133 = q[U] * t132;
    let t134 = t1 * t133;
    let t135 = p.m * t134;
    let t136 = 0.25 * t129;
    let t137 = t135 + t136;
    let t138 = qd[THETA] * t137;
    let t139 = t1 * t96;
    let t140 = qd[Q1] * t139;
    let t141 = 1.5 * t1;
    let t142 = 1.0 - t141;
    let t143 = t13 * t142;
    let t144 = qd[Q2] * t143;
    let t145 = q[U] * t144;
    let t146 = 0.3333333333333333 * t145;
    let t147 = t140 + t146;
    let t148 = t5 * t147;
    let t149 = p.m * t148;
    let t150 = qd[U] * t149;
    let t151 = q[U] * t40;
    let t152 = 0.08333333333333333 * t20;
    let t153 = t151 - t152;
    let t154 = t105 * t153;
    let t155 = p.g * t154;
    let t156 = 12.0 * t150;
    let t157 = t155 - t156;
    let t158 = 4.0 * t138;
    let t159 = t157 - t158;
    let t160 = -t159;
    let t161 = q[Q1] * t90;
    let t162 = q[Q2] * t96;
    let t163 = 0.6666666666666666 * t162;
    let t164 = t161 + t163;
    let t165 = t15 * t164;
    let t166 = q[Q1] * t165;
    let t167 = t5 * t143;
    let t168 = t58 * t167;
    let t169 = 2.0 * t168;
    let t170 = 1.0 - t169;
    let t171 = q[U] * t170;
    let t172 = 0.05555555555555555 * t171;
    let t173 = t166 - t172;
    let t174 = qd[THETA] * t173;
    let t175 = t1 * t83;
    let t176 = qd[Q1] * t175;
    let t177 = qd[Q2] * t131;
    let t178 = q[U] * t177;
    let t179 = 0.3333333333333333 * t178;
    let t180 = t176 - t179;
    let t181 = t1 * t180;
    let t182 = 0.6666666666666666 * t181;
    let t183 = t174 - t182;
    let t184 = p.m * t183;
    let t185 = qd[THETA] * t184;
    let t186 = 0.6666666666666666 * t97;
    let t187 = t91 + t186;
    let t188 = t15 * t187;
    let t189 = p.m * t188;
    let t190 = qd[Q1] * t189;
    let t191 = q[U] * t143;
    let t192 = t5 * t191;
    let t193 = p.m * t192;
    let t194 = qd[Q2] * qd[Q2];
    let t195 = t193 * t194;
    let t196 = t13 * t105;
    let t197 = t0 * t196;
    let t198 = t1 * t197;
    let t199 = q[Q1] * t198;
    let t200 = t105 * t142;
    let t201 = t1 * t200;
    let t202 = q[Q2] * t201;
    let t203 = sin(q[THETA]);
    let t204 = 0.5 * t203;
    let t205 = t202 - t204;
    let t206 = 0.3333333333333333 * t205;
    let t207 = t199 + t206;
    let t208 = p.g * t207;
    let t209 = p.m * t208;
    let t210 = 0.16666666666666666 * inputs[IN_F];
    let t211 = t209 + t210;
    let t212 = 0.3333333333333333 * t195;
    let t213 = t211 - t212;
    let t214 = 3.0 * t190;
    let t215 = t213 - t214;
    let t216 = 0.3333333333333333 * t215;
    let t217 = t185 - t216;
    let t218 = -18.0 * t217;
    let t219 = p.m * t173;
    let t220 = qd[U] * t219;
    let t221 = t80 * qd[Q1];
    let t222 = qd[Q2] * t128;
    let t223 = 3.0 * t221;
    let t224 = t222 + t223;
    let t225 = 0.05555555555555555 * t224;
    let t226 = t220 - t225;
    let t227 = qd[THETA] * t226;
    let t228 = t0 * t13;
    let t229 = q[Q1] * t228;
    let t230 = q[Q2] * t142;
    let t231 = 0.3333333333333333 * t230;
    let t232 = t229 + t231;
    let t233 = qd[U] * t232;
    let t234 = t39 * qd[Q1];
    let t235 = qd[Q2] * t142;
    let t236 = q[U] * t235;
    let t237 = 0.3333333333333333 * t236;
    let t238 = t234 + t237;
    let t239 = t233 - t238;
    let t240 = t1 * t239;
    let t241 = p.m * t240;
    let t242 = qd[U] * t241;
    let t243 = t13 * t203;
    let t244 = t1 * t243;
    let t245 = q[Q2] * t244;
    let t246 = t245 - t105;
    let t247 = p.m * t246;
    let t248 = q[U] * t247;
    let t249 = t104 * t203;
    let t250 = q[Q1] * t249;
    let t251 = q[Q2] * t203;
    let t252 = 6.0 * t105;
    let t253 = t251 + t252;
    let t254 = t19 * t253;
    let t255 = p.rho_a * t254;
    let t256 = 0.027777777777777776 * t255;
    let t257 = t250 - t256;
    let t258 = 3.0 * t257;
    let t259 = t248 + t258;
    let t260 = p.g * t259;
    let t261 = inputs[IN_TAU] + t260;
    let t262 = 6.0 * t242;
    let t263 = t261 - t262;
    let t264 = 36.0 * t227;
    let t265 = t263 + t264;
    let t266 = t70 * qd[THETA];
    let t267 = t51 * qd[U];
    let t268 = t28 * qd[Q1];
    let t269 = t43 * qd[Q2];
    let t270 = 3.0 * t268;
    let t271 = t269 + t270;
    let t272 = t267 - t271;
    let t273 = 0.5 * t266;
    let t274 = t272 - t273;
    let t275 = qd[THETA] * t274;
    let t276 = t11 * qd[Q1];
    let t277 = t22 * qd[Q2];
    let t278 = 1.5 * t276;
    let t279 = t277 + t278;
    let t280 = qd[Q1] * t279;
    let t281 = t38 * t194;
    let t282 = qd[U] * qd[U];
    let t283 = p.m * t282;
    let t284 = t281 + t283;
    let t285 = 6.0 * t280;
    let t286 = t284 + t285;
    let t287 = 0.5 * t286;
    let t288 = t275 - t287;
    let t289 = -t288;
    let t290 = q[Q1] * t73;
    let t291 = q[Q2] * t75;
    let t292 = 2.0 * t291;
    let t293 = t107 - t292;
    let t294 = 2.0 * t290;
    let t295 = t293 + t294;
    let t296 = q[Q1] * t295;
    let t297 = p.g * t196;
    let t298 = t1 * t297;
    let t299 = p.m * t298;
    let t300 = q[U] * t299;
    let t301 = q[Q2] * t77;
    let t302 = t105 * p.g;
    let t303 = t19 * t302;
    let t304 = p.rho_a * t303;
    let t305 = 24.0 * t301;
    let t306 = t304 - t305;
    let t307 = 0.08333333333333333 * t306;
    let t308 = t300 - t307;
    let t309 = q[Q2] * t308;
    let t310 = q[U] * p.m;
    let t311 = 0.5 * t20;
    let t312 = t310 + t311;
    let t313 = t203 * t312;
    let t314 = p.g * t313;
    let t315 = t309 + t314;
    let t316 = 3.0 * t296;
    let t317 = t315 + t316;
    out.mass[Q1][Q1] = t12;
    out.mass[Q1][Q2] = t23;
    out.mass[Q2][Q1] = t23;
    out.mass[Q1][U] = 0.0;
    out.mass[U][Q1] = 0.0;
    out.mass[Q1][THETA] = t29;
    out.mass[THETA][Q1] = t29;
    out.mass[Q2][Q2] = t38;
    out.mass[Q2][U] = 0.0;
    out.mass[U][Q2] = 0.0;
    out.mass[Q2][THETA] = t43;
    out.mass[THETA][Q2] = t43;
    out.mass[U][U] = p.m;
    out.mass[U][THETA] = t52;
    out.mass[THETA][U] = t52;
    out.mass[THETA][THETA] = t70;
    out.stiffness[Q1][Q1] = t74;
    out.stiffness[Q1][Q2] = t76;
    out.stiffness[Q2][Q1] = t76;
    out.stiffness[Q1][U] = 0.0;
    out.stiffness[U][Q1] = 0.0;
    out.stiffness[Q1][THETA] = 0.0;
    out.stiffness[THETA][Q1] = 0.0;
    out.stiffness[Q2][Q2] = t78;
    out.stiffness[Q2][U] = 0.0;
    out.stiffness[U][Q2] = 0.0;
    out.stiffness[Q2][THETA] = 0.0;
    out.stiffness[THETA][Q2] = 0.0;
    out.stiffness[U][U] = 0.0;
    out.stiffness[U][THETA] = 0.0;
    out.stiffness[THETA][U] = 0.0;
    out.stiffness[THETA][THETA] = 0.0;
    out.rhs[Q1] = t112;
    out.rhs[Q2] = t160;
    out.rhs[U] = t218;
    out.rhs[THETA] = t265;
    out.kinetic = t289;
    out.potential = t317;
    out.outputs[OUT_TIP_DEFLECTION] = q[Q1];
    out.outputs[OUT_PARTICLE_DEFLECTION] = t50;
}
/// Evaluates M(q) and r(q, q', inputs) alone, what a time step needs besides the constant K (257 operations: 58 adds, 196 multiplies, 1 divides, 2 calls).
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
    let t2 = 0.6666666666666666 * t1;
    let t3 = 1.0 - t2;
    let t4 = t3 * t3;
    let t5 = t1 * t1;
    let t6 = t5 * t5;
    let t7 = t4 * t6;
    let t8 = t7 * p.m;
    let t9 = p.l * p.rho_a;
    let t10 = 0.04126984126984127 * t9;
    let t11 = t8 + t10;
    let t12 = 9.0 * t11;
    let t13 = t1 - 1.0;
    let t14 = t3 * t13;
    let t15 = t1 * t5;
    let t16 = t14 * t15;
    let t17 = p.m * t16;
    let t18 = q[U] * t17;
    let t19 = p.l * p.l;
    let t20 = p.rho_a * t19;
    let t21 = 0.01746031746031746 * t20;
    let t22 = t18 - t21;
    let t23 = 3.0 * t22;
    let t24 = t3 * t5;
    let t25 = p.m * t24;
    let t26 = q[U] * t25;
    let t27 = 0.11666666666666667 * t20;
    let t28 = t26 + t27;
    let t29 = 3.0 * t28;
    let t30 = t13 * t13;
    let t31 = t5 * t30;
    let t32 = p.m * t31;
    let t33 = q[U] * q[U];
    let t34 = t32 * t33;
    let t35 = p.l * t19;
    let t36 = p.rho_a * t35;
    let t37 = 0.009523809523809525 * t36;
    let t38 = t34 + t37;
    let t39 = t1 * t13;
    let t40 = p.m * t39;
    let t41 = t33 * t40;
    let t42 = 0.05 * t36;
    let t43 = t41 - t42;
    let t44 = t13 * q[Q2];
    let t45 = q[U] * t44;
    let t46 = t3 * q[Q1];
    let t47 = t1 * t46;
    let t48 = 3.0 * t47;
    let t49 = t45 + t48;
    let t50 = t1 * t49;
    let t51 = p.m * t50;
    let t52 = -t51;
    let t53 = t11 * q[Q1];
    let t54 = t22 * q[Q2];
    let t55 = 1.5 * t53;
    let t56 = t54 + t55;
    let t57 = q[Q1] * t56;
    let t58 = q[Q2] * q[Q2];
    let t59 = t31 * t58;
    let t60 = 1.0 + t59;
    let t61 = p.m * t60;
    let t62 = t33 * t61;
    let t63 = 0.02857142857142857 * t58;
    let t64 = 1.0 + t63;
    let t65 = t35 * t64;
    let t66 = p.rho_a * t65;
    let t67 = 0.3333333333333333 * t66;
    let t68 = t62 + t67;
    let t69 = 6.0 * t57;
    let t70 = t68 + t69;
    let t71 = 3.0 * t53;
    let t72 = t54 + t71;
    let t73 = t72 * qd[THETA];
    let t74 = 0.8333333333333334 * t1;
    let t75 = 1.0 - t74;
    let t76 = t75 * qd[U];
    let t77 = t5 * t76;
    let t78 = p.m * t77;
    let t79 = 0.25 * t73;
    let t80 = t78 - t79;
    let t81 = qd[THETA] * t80;
    let t82 = t0 * t14;
    let t83 = t82 * qd[Q1];
    let t84 = 1.3333333333333333 * t1;
    let t85 = 1.0 - t84;
    let t86 = 0.75 * t1;
    let t87 = 1.0 - t86;
    let t88 = t85 * t87;
    let t89 = t88 * qd[Q2];
    let t90 = 0.3333333333333333 * t89;
    let t91 = t83 + t90;
    let t92 = t15 * t91;
    let t93 = p.m * t92;
    let t94 = qd[U] * t93;
    let t95 = 0.16666666666666666 * t9;
    let t96 = t25 + t95;
    let t97 = cos(q[THETA]);
    let t98 = t96 * t97;
    let t99 = t98 * p.g;
    let t100 = 12.0 * t94;
    let t101 = t99 - t100;
    let t102 = 4.0 * t81;
    let t103 = t101 + t102;
    let t104 = -3.0 * t103;
    let t105 = t30 * q[Q2];
    let t106 = q[U] * t105;
    let t107 = t14 * q[Q1];
    let t108 = t1 * t107;
    let t109 = 3.0 * t108;
    let t110 = t106 + t109;
    let t111 = t5 * t110;
    let t112 = p.m * t111;
    let t113 = q[U] * t112;
    let t114 = p.l * q[Q2];
    let t115 = 5.5 * q[Q1];
    let t116 = t114 - t115;
    let t117 = t19 * t116;
    let t118 = p.rho_a * t117;
    let t119 = 0.009523809523809525 * t118;
    let t120 = t113 + t119;
    let t121 = qd[THETA] * t120;
    let t122 = 1.25 * t1;
    let t123 = 1.0 - t122;
    let t124 = qd[U] * t123;
    let t125 = q[U] * t124;
    let t126 = t1 * t125;
    let t127 = p.m * t126;
    let t128 = 0.25 * t121;
    let t129 = t127 + t128;
    let t130 = qd[THETA] * t129;
    let t131 = t1 * t88;
    let t132 = qd[Q1] * t131;
    let t133 = 1.5 * t1;
    let t134 = 1.0 - t133;
    let t135 = t13 * t134;
    let t136 = qd[Q2] * t135;
    let t137 = q[U] * t136;
    let t138 = 0.3333333333333333 * t137;
    let t139 = t132 + t138;
    let t140 = t5 * t139;
    let t141 = p.m * t140;
    let t142 = qd[U] * t141;
    let t143 = q[U] * t40;
    let t144 = 0.08333333333333333 * t20;
    let t145 = t143 - t144;
    let t146 = t97 * t145;
    let t147 = p.g * t146;
    let t148 = 12.0 * t142;
    let t149 = t147 - t148;
    let t150 = 4.0 * t130;
    let t151 = t149 - t150;
    let t152 = -t151;
    let t153 = q[Q1] * t82;
    let t154 = q[Q2] * t88;
    let t155 = 0.6666666666666666 * t154;
    let t156 = t153 + t155;
    let t157 = t15 * t156;
    let t158 = q[Q1] * t157;
    let t159 = t5 * t135;
    let t160 = t58 * t159;
    let t161 = 2.0 * t160;
    let t162 = 1.0 - t161;
    let t163 = q[U] * t162;
    let t164 = 0.05555555555555555 * t163;
    let t165 = t158 - t164;
    let t166 = qd[THETA] * t165;
    let t167 = t1 * t75;
    let t168 = qd[Q1] * t167;
    let t169 = qd[Q2] * t123;
    let t170 = q[U] * t169;
    let t171 = 0.3333333333333333 * t170;
    let t172 = t168 - t171;
    let t173 = t1 * t172;
    let t174 = 0.6666666666666666 * t173;
    let t175 = t166 - t174;
    let t176 = p.m * t175;
    let t177 = qd[THETA] * t176;
    let t178 = 0.6666666666666666 * t89;
    let t179 = t83 + t178;
    let t180 = t15 * t179;
    let t181 = p.m * t180;
    let t182 = qd[Q1] * t181;
    let t183 = q[U] * t135;
    let t184 = t5 * t183;
    let t185 = p.m * t184;
    let t186 = qd[Q2] * qd[Q2];
    let t187 = t185 * t186;
    let t188 = t0 * t13;
    let t189 = t97 * t188;
    let t190 = t1 * t189;
    let t191 = q[Q1] * t190;
    let t192 = t97 * t134;
    let t193 = t1 * t192;
    let t194 = q[Q2] * t193;
    let t195 = sin(q[THETA]);
    let t196 = 0.5 * t195;
    let t197 = t194 - t196;
    let t198 = 0.3333333333333333 * t197;
    let t199 = t191 + t198;
    let t200 = p.g * t199;
    let t201 = p.m * t200;
    let t202 = 0.16666666666666666 * inputs[IN_F];
    let t203 = t201 + t202;
    let t204 = 0.3333333333333333 * t187;
    let t205 = t203 - t204;
    let t206 = 3.0 * t182;
    let t207 = t205 - t206;
    let t208 = 0.3333333333333333 * t207;
    let t209 = t177 - t208;
    let t210 = -18.0 * t209;
    let t211 = p.m * t165;
    let t212 = qd[U] * t211;
    let t213 = t72 * qd[Q1];
    let t214 = qd[Q2] * t120;
    let t215 = 3.0 * t213;
    let t216 = t214 + t215;
    let t217 = 0.05555555555555555 * t216;
    let t218 = t212 - t217;
    let t219 = qd[THETA] * t218;
    let t220 = q[Q1] * t188;
    let t221 = q[Q2] * t134;
    let t222 = 0.3333333333333333 * t221;
    let t223 = t220 + t222;
    let t224 = qd[U] * t223;
    let t225 = t39 * qd[Q1];
    let t226 = qd[Q2] * t134;
    let t227 = q[U] * t226;
    let t228 = 0.3333333333333333 * t227;
    let t229 = t225 + t228;
    let t230 = t224 - t229;
    let t231 = t1 * t230;
    let t232 = p.m * t231;
    let t233 = qd[U] * t232;
    let t234 = t13 * t195;
    let t235 = t1 * t234;
    let t236 = q[Q2] * t235;
    let t237 = t236 - t97;
    let t238 = p.m * t237;
    let t239 = q[U] * t238;
    let t240 = t96 * t195;
    let t241 = q[Q1] * t240;
    let t242 = q[Q2] * t195;
    let t243 = 6.0 * t97;
    let t244 = t242 + t243;
    let t245 = t19 * t244;
    let t246 = p.rho_a * t245;
    let t247 = 0.027777777777777776 * t246;
    let t248 = t241 - t247;
    let t249 = 3.0 * t248;
    let t250 = t239 + t249;
    let t251 = p.g * t250;
    let t252 = inputs[IN_TAU] + t251;
    let t253 = 6.0 * t233;
    let t254 = t252 - t253;
    let t255 = 36.0 * t219;
    let t256 = t254 + t255;
    mass[Q1][Q1] = t12;
    mass[Q1][Q2] = t23;
    mass[Q2][Q1] = t23;
    mass[Q1][U] = 0.0;
    mass[U][Q1] = 0.0;
    mass[Q1][THETA] = t29;
    mass[THETA][Q1] = t29;
    mass[Q2][Q2] = t38;
    mass[Q2][U] = 0.0;
    mass[U][Q2] = 0.0;
    mass[Q2][THETA] = t43;
    mass[THETA][Q2] = t43;
    mass[U][U] = p.m;
    mass[U][THETA] = t52;
    mass[THETA][U] = t52;
    mass[THETA][THETA] = t70;
    rhs[Q1] = t104;
    rhs[Q2] = t152;
    rhs[U] = t210;
    rhs[THETA] = t256;
}
/// Evaluates the mass matrix M(q) alone (70 operations: 14 adds, 55 multiplies, 1 divides, 0 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn mass_matrix(p: &Params, q: &[f64; N], out: &mut [[f64; N]; N]) {
    let t0 = q[U] / p.l;
    let t1 = 0.6666666666666666 * t0;
    let t2 = 1.0 - t1;
    let t3 = t2 * t2;
    let t4 = t0 * t0;
    let t5 = t4 * t4;
    let t6 = t3 * t5;
    let t7 = t6 * p.m;
    let t8 = p.l * p.rho_a;
    let t9 = 0.04126984126984127 * t8;
    let t10 = t7 + t9;
    let t11 = 9.0 * t10;
    let t12 = t0 - 1.0;
    let t13 = t2 * t12;
    let t14 = t0 * t4;
    let t15 = t13 * t14;
    let t16 = p.m * t15;
    let t17 = q[U] * t16;
    let t18 = p.l * p.l;
    let t19 = p.rho_a * t18;
    let t20 = 0.01746031746031746 * t19;
    let t21 = t17 - t20;
    let t22 = 3.0 * t21;
    let t23 = t2 * t4;
    let t24 = p.m * t23;
    let t25 = q[U] * t24;
    let t26 = 0.11666666666666667 * t19;
    let t27 = t25 + t26;
    let t28 = 3.0 * t27;
    let t29 = t12 * t12;
    let t30 = t4 * t29;
    let t31 = p.m * t30;
    let t32 = q[U] * q[U];
    let t33 = t31 * t32;
    let t34 = p.l * t18;
    let t35 = p.rho_a * t34;
    let t36 = 0.009523809523809525 * t35;
    let t37 = t33 + t36;
    let t38 = t0 * t12;
    let t39 = p.m * t38;
    let t40 = t32 * t39;
    let t41 = 0.05 * t35;
    let t42 = t40 - t41;
    let t43 = t12 * q[Q2];
    let t44 = q[U] * t43;
    let t45 = t2 * q[Q1];
    let t46 = t0 * t45;
    let t47 = 3.0 * t46;
    let t48 = t44 + t47;
    let t49 = t0 * t48;
    let t50 = p.m * t49;
    let t51 = -t50;
    let t52 = t10 * q[Q1];
    let t53 = t21 * q[Q2];
    let t54 = 1.5 * t52;
    let t55 = t53 + t54;
    let t56 = q[Q1] * t55;
    let t57 = q[Q2] * q[Q2];
    let t58 = t30 * t57;
    let t59 = 1.0 + t58;
    let t60 = p.m * t59;
    let t61 = t32 * t60;
    let t62 = 0.02857142857142857 * t57;
    let t63 = 1.0 + t62;
    let t64 = t34 * t63;
    let t65 = p.rho_a * t64;
    let t66 = 0.3333333333333333 * t65;
    let t67 = t61 + t66;
    let t68 = 6.0 * t56;
    let t69 = t67 + t68;
    out[Q1][Q1] = t11;
    out[Q1][Q2] = t22;
    out[Q2][Q1] = t22;
    out[Q1][U] = 0.0;
    out[U][Q1] = 0.0;
    out[Q1][THETA] = t28;
    out[THETA][Q1] = t28;
    out[Q2][Q2] = t37;
    out[Q2][U] = 0.0;
    out[U][Q2] = 0.0;
    out[Q2][THETA] = t42;
    out[THETA][Q2] = t42;
    out[U][U] = p.m;
    out[U][THETA] = t51;
    out[THETA][U] = t51;
    out[THETA][THETA] = t69;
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
