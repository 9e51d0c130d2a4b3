// @generated from model/beam_particle.flex by flexlink generate; do not edit.
// eval: 28 outputs, 406 temporaries, 89 adds, 314 multiplies, 1 divides, 2 calls
// mass_and_rhs: 14 outputs, 327 temporaries, 72 adds, 252 multiplies, 1 divides, 2 calls
// mass_matrix: 10 outputs, 111 temporaries, 22 adds, 88 multiplies, 1 divides, 0 calls
//! Kernels of the model `beam_particle`.
//!
//! Rotating flexible beam carrying a sliding particle (exact kinematics).
//!
//! One cubic Hermite element clamped at the hub: `q1` is the tip deflection and `q2` the tip
//! slope. The hub angle `theta` is measured from the horizontal and gravity points along the
//! inertial -y axis. A beam point sits at `P(x) = R(theta) [x, w(x, t)]`; the particle of mass
//! `m` sits at `P(u)` with `u` a free coordinate, so its velocity includes the convective term
//! `w'(u) u'` of sliding along the deformed beam.

/// Parameters of the model `beam_particle`.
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
/// Evaluates M, K, r, T, V and the outputs at one state, sharing every temporary (406 operations: 89 adds, 314 multiplies, 1 divides, 2 calls).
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
    let t24 = t0 * t14;
    let t25 = t24 * q[Q1];
    let t26 = 1.5 * t1;
    let t27 = 1.0 - t26;
    let t28 = t3 * t27;
    let t29 = t28 * q[Q2];
    let t30 = 0.3333333333333333 * t29;
    let t31 = t25 + t30;
    let t32 = t15 * t31;
    let t33 = p.m * t32;
    let t34 = -18.0 * t33;
    let t35 = t3 * t5;
    let t36 = p.m * t35;
    let t37 = q[U] * t36;
    let t38 = 0.11666666666666667 * t20;
    let t39 = t37 + t38;
    let t40 = 3.0 * t39;
    let t41 = t13 * t13;
    let t42 = t5 * t41;
    let t43 = p.m * t42;
    let t44 = q[U] * q[U];
    let t45 = t43 * t44;
    let t46 = p.l * t19;
    let t47 = p.rho_a * t46;
    let t48 = 0.009523809523809525 * t47;
    let t49 = t45 + t48;
    let t50 = t13 * t27;
    let t51 = q[Q2] * t50;
    let t52 = q[U] * t51;
    let t53 = q[Q1] * t41;
    let t54 = t1 * t53;
    let t55 = 3.0 * t54;
    let t56 = t52 + t55;
    let t57 = t5 * t56;
    let t58 = p.m * t57;
    let t59 = -2.0 * t58;
    let t60 = t1 * t13;
    let t61 = p.m * t60;
    let t62 = t44 * t61;
    let t63 = 0.05 * t47;
    let t64 = t62 - t63;
    let t65 = t0 * t41;
    let t66 = q[Q1] * t65;
    let t67 = 0.6666666666666666 * t51;
    let t68 = t66 + t67;
    let t69 = t0 * t68;
    let t70 = t5 * t69;
    let t71 = q[Q1] * t70;
    let t72 = t27 * t27;
    let t73 = t5 * t72;
    let t74 = q[Q2] * q[Q2];
    let t75 = t73 * t74;
    let t76 = 4.0 * t75;
    let t77 = 1.0 + t76;
    let t78 = 36.0 * t71;
    let t79 = t77 + t78;
    let t80 = p.m * t79;
    let t81 = 2.0 * t1;
    let t82 = 1.0 - t81;
    let t83 = q[Q2] * t82;
    let t84 = q[U] * t83;
    let t85 = 1.3333333333333333 * t1;
    let t86 = 1.0 - t85;
    let t87 = q[Q1] * t86;
    let t88 = t1 * t87;
    let t89 = 3.0 * t88;
    let t90 = t84 - t89;
    let t91 = t1 * t90;
    let t92 = p.m * t91;
    let t93 = -t92;
    let t94 = t11 * q[Q1];
    let t95 = t22 * q[Q2];
    let t96 = 1.5 * t94;
    let t97 = t95 + t96;
    let t98 = q[Q1] * t97;
    let t99 = t42 * t74;
    let t100 = 1.0 + t99;
    let t101 = p.m * t100;
    let t102 = t44 * t101;
    let t103 = 0.02857142857142857 * t74;
    let t104 = 1.0 + t103;
    let t105 = t46 * t104;
    let t106 = p.rho_a * t105;
    let t107 = 0.3333333333333333 * t106;
    let t108 = t102 + t107;
    let t109 = 6.0 * t98;
    let t110 = t108 + t109;
    let t111 = t0 * t0;
    let t112 = t0 * t111;
    let t113 = p.ei * t112;
    let t114 = 12.0 * t113;
    let t115 = p.ei * t111;
    let t116 = -6.0 * t115;
    let t117 = t0 * p.ei;
    let t118 = 4.0 * t117;
    let t119 = t3 * t82;
    let t120 = t0 * t119;
    let t121 = q[Q1] * t120;
    let t122 = 3.0 * t1;
    let t123 = 1.0 - t122;
    let t124 = t3 * t123;
    let t125 = q[Q2] * t124;
    let t126 = 0.3333333333333333 * t125;
    let t127 = t121 - t126;
    let t128 = t0 * t127;
    let t129 = t128 * qd[U];
    let t130 = t1 * t24;
    let t131 = t130 * qd[Q1];
    let t132 = t1 * t28;
    let t133 = t132 * qd[Q2];
    let t134 = t3 * qd[THETA];
    let t135 = 0.5 * t134;
    let t136 = t133 - t135;
    let t137 = 0.3333333333333333 * t136;
    let t138 = t131 + t137;
    let t139 = 2.0 * t138;
    let t140 = t129 - t139;
    let t141 = t5 * t140;
    let t142 = p.m * t141;
    let t143 = qd[U] * t142;
    let t144 = 3.0 * t94;
    let t145 = t95 + t144;
    let t146 = qd[THETA] * qd[THETA];
    let t147 = t145 * t146;
    let t148 = 0.16666666666666666 * t9;
    let t149 = t36 + t148;
    let t150 = cos(q[THETA]);
    let t151 = t149 * t150;
    let t152 = t151 * p.g;
    let t153 = t147 - t152;
    let t154 = 0.16666666666666666 * t153;
    let t155 = t143 - t154;
    let t156 = -18.0 * t155;
    let t157 = t13 * t82;
    let t158 = t0 * t157;
    let t159 = q[Q1] * t158;
    let t160 = t13 * t123;
    let t161 = q[Q2] * t160;
    let t162 = 0.3333333333333333 * t161;
    let t163 = t159 - t162;
    let t164 = t1 * t163;
    let t165 = qd[U] * t164;
    let t166 = t42 * qd[Q1];
    let t167 = t1 * t50;
    let t168 = qd[Q2] * t167;
    let t169 = t13 * qd[THETA];
    let t170 = 2.0 * t168;
    let t171 = t169 - t170;
    let t172 = q[U] * t171;
    let t173 = 6.0 * t166;
    let t174 = t172 - t173;
    let t175 = 3.0 * t165;
    let t176 = t174 + t175;
    let t177 = t1 * t176;
    let t178 = p.m * t177;
    let t179 = qd[U] * t178;
    let t180 = q[Q2] * t41;
    let t181 = q[U] * t180;
    let t182 = t14 * q[Q1];
    let t183 = t1 * t182;
    let t184 = 3.0 * t183;
    let t185 = t181 + t184;
    let t186 = t5 * t185;
    let t187 = p.m * t186;
    let t188 = q[U] * t187;
    let t189 = p.l * q[Q2];
    let t190 = 5.5 * q[Q1];
    let t191 = t189 - t190;
    let t192 = t19 * t191;
    let t193 = p.rho_a * t192;
    let t194 = 0.009523809523809525 * t193;
    let t195 = t188 + t194;
    let t196 = t146 * t195;
    let t197 = q[U] * t61;
    let t198 = 0.08333333333333333 * t20;
    let t199 = t197 - t198;
    let t200 = t150 * t199;
    let t201 = p.g * t200;
    let t202 = t196 - t201;
    let t203 = 2.0 * t179;
    let t204 = t202 - t203;
    let t205 = 0.8 * t1;
    let t206 = 1.0 - t205;
    let t207 = t1 * t206;
    let t208 = 3.75 * t207;
    let t209 = 1.0 - t208;
    let t210 = q[Q2] * t209;
    let t211 = 0.6666666666666666 * t210;
    let t212 = t159 + t211;
    let t213 = t0 * t212;
    let t214 = q[Q1] * t213;
    let t215 = t27 * t123;
    let t216 = t74 * t215;
    let t217 = 0.1111111111111111 * t216;
    let t218 = t214 - t217;
    let t219 = t0 * t218;
    let t220 = qd[U] * t219;
    let t221 = 0.3333333333333333 * t51;
    let t222 = t66 + t221;
    let t223 = t0 * t222;
    let t224 = qd[Q1] * t223;
    let t225 = t0 * t50;
    let t226 = q[Q1] * t225;
    let t227 = q[Q2] * t72;
    let t228 = 0.3333333333333333 * t227;
    let t229 = t226 + t228;
    let t230 = qd[Q2] * t229;
    let t231 = 0.3333333333333333 * t230;
    let t232 = t224 + t231;
    let t233 = t1 * t232;
    let t234 = 2.0 * t233;
    let t235 = t220 - t234;
    let t236 = t1 * t235;
    let t237 = p.m * t236;
    let t238 = qd[U] * t237;
    let t239 = 0.75 * t1;
    let t240 = 1.0 - t239;
    let t241 = t86 * t240;
    let t242 = q[Q2] * t241;
    let t243 = 0.6666666666666666 * t242;
    let t244 = t25 + t243;
    let t245 = t15 * t244;
    let t246 = q[Q1] * t245;
    let t247 = t5 * t50;
    let t248 = t74 * t247;
    let t249 = 2.0 * t248;
    let t250 = 1.0 - t249;
    let t251 = q[U] * t250;
    let t252 = 0.05555555555555555 * t251;
    let t253 = t246 - t252;
    let t254 = qd[THETA] * t253;
    let t255 = t1 * t3;
    let t256 = qd[Q1] * t255;
    let t257 = t13 * qd[Q2];
    let t258 = q[U] * t257;
    let t259 = 3.0 * t256;
    let t260 = t258 + t259;
    let t261 = t1 * t260;
    let t262 = 9.0 * t254;
    let t263 = t261 - t262;
    let t264 = p.m * t263;
    let t265 = qd[THETA] * t264;
    let t266 = t13 * t150;
    let t267 = t0 * t266;
    let t268 = t1 * t267;
    let t269 = q[Q1] * t268;
    let t270 = t27 * t150;
    let t271 = t1 * t270;
    let t272 = q[Q2] * t271;
    let t273 = sin(q[THETA]);
    let t274 = 0.5 * t273;
    let t275 = t272 - t274;
    let t276 = 0.3333333333333333 * t275;
    let t277 = t269 + t276;
    let t278 = p.g * t277;
    let t279 = p.m * t278;
    let t280 = 0.16666666666666666 * inputs[IN_F];
    let t281 = t279 + t280;
    let t282 = 3.0 * t281;
    let t283 = t265 + t282;
    let t284 = 18.0 * t238;
    let t285 = t283 + t284;
    let t286 = 2.0 * t285;
    let t287 = p.m * t253;
    let t288 = qd[U] * t287;
    let t289 = qd[Q1] * t145;
    let t290 = qd[Q2] * t195;
    let t291 = 3.0 * t289;
    let t292 = t290 + t291;
    let t293 = 0.05555555555555555 * t292;
    let t294 = t288 - t293;
    let t295 = qd[THETA] * t294;
    let t296 = t0 * t82;
    let t297 = q[Q1] * t296;
    let t298 = q[Q2] * t123;
    let t299 = 0.3333333333333333 * t298;
    let t300 = t297 - t299;
    let t301 = qd[U] * t300;
    let t302 = t60 * qd[Q1];
    let t303 = t27 * qd[Q2];
    let t304 = q[U] * t303;
    let t305 = 0.3333333333333333 * t304;
    let t306 = t302 + t305;
    let t307 = 2.0 * t306;
    let t308 = t301 - t307;
    let t309 = t1 * t308;
    let t310 = p.m * t309;
    let t311 = qd[U] * t310;
    let t312 = t13 * t273;
    let t313 = t1 * t312;
    let t314 = q[Q2] * t313;
    let t315 = t314 - t150;
    let t316 = p.m * t315;
    let t317 = q[U] * t316;
    let t318 = t149 * t273;
    let t319 = q[Q1] * t318;
    let t320 = q[Q2] * t273;
    let t321 = 6.0 * t150;
    let t322 = t320 + t321;
    let t323 = t19 * t322;
    let t324 = p.rho_a * t323;
    let t325 = 0.027777777777777776 * t324;
    let t326 = t319 - t325;
    let t327 = 3.0 * t326;
    let t328 = t317 + t327;
    let t329 = p.g * t328;
    let t330 = inputs[IN_TAU] + t329;
    let t331 = 6.0 * t311;
    let t332 = t330 - t331;
    let t333 = 36.0 * t295;
    let t334 = t332 + t333;
    let t335 = t79 * qd[U];
    let t336 = t5 * t31;
    let t337 = qd[Q1] * t336;
    let t338 = t1 * t56;
    let t339 = qd[Q2] * t338;
    let t340 = t90 * qd[THETA];
    let t341 = 0.5 * t340;
    let t342 = t339 + t341;
    let t343 = 9.0 * t337;
    let t344 = t342 + t343;
    let t345 = t1 * t344;
    let t346 = 4.0 * t345;
    let t347 = t335 - t346;
    let t348 = p.m * t347;
    let t349 = qd[U] * t348;
    let t350 = t110 * qd[THETA];
    let t351 = t39 * qd[Q1];
    let t352 = t64 * qd[Q2];
    let t353 = 3.0 * t351;
    let t354 = t352 + t353;
    let t355 = 0.5 * t350;
    let t356 = t354 + t355;
    let t357 = qd[THETA] * t356;
    let t358 = t11 * qd[Q1];
    let t359 = t22 * qd[Q2];
    let t360 = 1.5 * t358;
    let t361 = t359 + t360;
    let t362 = qd[Q1] * t361;
    let t363 = qd[Q2] * qd[Q2];
    let t364 = t49 * t363;
    let t365 = 6.0 * t362;
    let t366 = t364 + t365;
    let t367 = 0.5 * t366;
    let t368 = t357 + t367;
    let t369 = 0.5 * t349;
    let t370 = t368 + t369;
    let t371 = q[Q1] * t113;
    let t372 = q[Q2] * t115;
    let t373 = 2.0 * t372;
    let t374 = t152 - t373;
    let t375 = 2.0 * t371;
    let t376 = t374 + t375;
    let t377 = q[Q1] * t376;
    let t378 = p.g * t266;
    let t379 = t1 * t378;
    let t380 = p.m * t379;
    let t381 = q[U] * t380;
    let t382 = q[Q2] * t117;
    let t383 = t150 * p.g;
    let t384 = t19 * t383;
    let t385 = p.rho_a * t384;
    let t386 = 24.0 * t382;
    let t387 = t385 - t386;
    let t388 = 0.08333333333333333 * t387;
    let t389 = t381 - t388;
    let t390 = q[Q2] * t389;
    let t391 = q[U] * p.m;
    let t392 = 0.5 * t20;
    let t393 = t391 + t392;
    let t394 = t273 * t393;
    let t395 = p.g * t394;
    let t396 = t390 + t395;
    let t397 = 3.0 * t377;
    let t398 = t396 + t397;
    let t399 = t13 * q[Q2];
    let t400 = q[U] * t399;
    let t401 = t3 * q[Q1];
    let t402 = t1 * t401;
    let t403 = 3.0 * t402;
    let t404 = t400 + t403;
    let t405 = t1 * t404;
    out.mass[Q1][Q1] = t12;
    out.mass[Q1][Q2] = t23;
    out.mass[Q2][Q1] = t23;
    out.mass[Q1][U] = t34;
    out.mass[U][Q1] = t34;
    out.mass[Q1][THETA] = t40;
    out.mass[THETA][Q1] = t40;
    out.mass[Q2][Q2] = t49;
    out.mass[Q2][U] = t59;
    out.mass[U][Q2] = t59;
    out.mass[Q2][THETA] = t64;
    out.mass[THETA][Q2] = t64;
    out.mass[U][U] = t80;
    out.mass[U][THETA] = t93;
    out.mass[THETA][U] = t93;
    out.mass[THETA][THETA] = t110;
    out.stiffness[Q1][Q1] = t114;
    out.stiffness[Q1][Q2] = t116;
    out.stiffness[Q2][Q1] = t116;
    out.stiffness[Q1][U] = 0.0;
    out.stiffness[U][Q1] = 0.0;
    out.stiffness[Q1][THETA] = 0.0;
    out.stiffness[THETA][Q1] = 0.0;
    out.stiffness[Q2][Q2] = t118;
    out.stiffness[Q2][U] = 0.0;
    out.stiffness[U][Q2] = 0.0;
    out.stiffness[Q2][THETA] = 0.0;
    out.stiffness[THETA][Q2] = 0.0;
    out.stiffness[U][U] = 0.0;
    out.stiffness[U][THETA] = 0.0;
    out.stiffness[THETA][U] = 0.0;
    out.stiffness[THETA][THETA] = 0.0;
    out.rhs[Q1] = t156;
    out.rhs[Q2] = t204;
    out.rhs[U] = t286;
    out.rhs[THETA] = t334;
    out.kinetic = t370;
    out.potential = t398;
    out.outputs[OUT_TIP_DEFLECTION] = q[Q1];
    out.outputs[OUT_PARTICLE_DEFLECTION] = t405;
}
/// Evaluates M(q) and r(q, q', inputs) alone, what a time step needs besides the constant K (327 operations: 72 adds, 252 multiplies, 1 divides, 2 calls).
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
    let t24 = t0 * t14;
    let t25 = t24 * q[Q1];
    let t26 = 1.5 * t1;
    let t27 = 1.0 - t26;
    let t28 = t3 * t27;
    let t29 = t28 * q[Q2];
    let t30 = 0.3333333333333333 * t29;
    let t31 = t25 + t30;
    let t32 = t15 * t31;
    let t33 = p.m * t32;
    let t34 = -18.0 * t33;
    let t35 = t3 * t5;
    let t36 = p.m * t35;
    let t37 = q[U] * t36;
    let t38 = 0.11666666666666667 * t20;
    let t39 = t37 + t38;
    let t40 = 3.0 * t39;
    let t41 = t13 * t13;
    let t42 = t5 * t41;
    let t43 = p.m * t42;
    let t44 = q[U] * q[U];
    let t45 = t43 * t44;
    let t46 = p.l * t19;
    let t47 = p.rho_a * t46;
    let t48 = 0.009523809523809525 * t47;
    let t49 = t45 + t48;
    let t50 = t13 * t27;
    let t51 = q[Q2] * t50;
    let t52 = q[U] * t51;
    let t53 = q[Q1] * t41;
    let t54 = t1 * t53;
    let t55 = 3.0 * t54;
    let t56 = t52 + t55;
    let t57 = t5 * t56;
    let t58 = p.m * t57;
    let t59 = -2.0 * t58;
    let t60 = t1 * t13;
    let t61 = p.m * t60;
    let t62 = t44 * t61;
    let t63 = 0.05 * t47;
    let t64 = t62 - t63;
    let t65 = t0 * t41;
    let t66 = q[Q1] * t65;
    let t67 = 0.6666666666666666 * t51;
    let t68 = t66 + t67;
    let t69 = t0 * t68;
    let t70 = t5 * t69;
    let t71 = q[Q1] * t70;
    let t72 = t27 * t27;
    let t73 = t5 * t72;
    let t74 = q[Q2] * q[Q2];
    let t75 = t73 * t74;
    let t76 = 4.0 * t75;
    let t77 = 1.0 + t76;
    let t78 = 36.0 * t71;
    let t79 = t77 + t78;
    let t80 = p.m * t79;
    let t81 = 2.0 * t1;
    let t82 = 1.0 - t81;
    let t83 = q[Q2] * t82;
    let t84 = q[U] * t83;
    let t85 = 1.3333333333333333 * t1;
    let t86 = 1.0 - t85;
    let t87 = q[Q1] * t86;
    let t88 = t1 * t87;
    let t89 = 3.0 * t88;
    let t90 = t84 - t89;
    let t91 = t1 * t90;
    let t92 = p.m * t91;
    let t93 = -t92;
    let t94 = t11 * q[Q1];
    let t95 = t22 * q[Q2];
    let t96 = 1.5 * t94;
    let t97 = t95 + t96;
    let t98 = q[Q1] * t97;
    let t99 = t42 * t74;
    let t100 = 1.0 + t99;
    let t101 = p.m * t100;
    let t102 = t44 * t101;
    let t103 = 0.02857142857142857 * t74;
    let t104 = 1.0 + t103;
    let t105 = t46 * t104;
    let t106 = p.rho_a * t105;
    let t107 = 0.3333333333333333 * t106;
    let t108 = t102 + t107;
    let t109 = 6.0 * t98;
    let t110 = t108 + t109;
    let t111 = t3 * t82;
    let t112 = t0 * t111;
    let t113 = q[Q1] * t112;
    let t114 = 3.0 * t1;
    let t115 = 1.0 - t114;
    let t116 = t3 * t115;
    let t117 = q[Q2] * t116;
    let t118 = 0.3333333333333333 * t117;
    let t119 = t113 - t118;
    let t120 = t0 * t119;
    let t121 = t120 * qd[U];
    let t122 = t1 * t24;
    let t123 = t122 * qd[Q1];
    let t124 = t1 * t28;
    let t125 = t124 * qd[Q2];
    let t126 = t3 * qd[THETA];
    let t127 = 0.5 * t126;
    let t128 = t125 - t127;
    let t129 = 0.3333333333333333 * t128;
    let t130 = t123 + t129;
    let t131 = 2.0 * t130;
    let t132 = t121 - t131;
    let t133 = t5 * t132;
    let t134 = p.m * t133;
    let t135 = qd[U] * t134;
    let t136 = 3.0 * t94;
    let t137 = t95 + t136;
    let t138 = qd[THETA] * qd[THETA];
    let t139 = t137 * t138;
    let t140 = 0.16666666666666666 * t9;
    let t141 = t36 + t140;
    let t142 = cos(q[THETA]);
    let t143 = t141 * t142;
    let t144 = t143 * p.g;
    let t145 = t139 - t144;
    let t146 = 0.16666666666666666 * t145;
    let t147 = t135 - t146;
    let t148 = -18.0 * t147;
    let t149 = t13 * t82;
    let t150 = t0 * t149;
    let t151 = q[Q1] * t150;
    let t152 = t13 * t115;
    let t153 = q[Q2] * t152;
    let t154 = 0.3333333333333333 * t153;
    let t155 = t151 - t154;
    let t156 = t1 * t155;
    let t157 = qd[U] * t156;
    let t158 = t42 * qd[Q1];
    let t159 = t1 * t50;
    let t160 = qd[Q2] * t159;
    let t161 = t13 * qd[THETA];
    let t162 = 2.0 * t160;
    let t163 = t161 - t162;
    let t164 = q[U] * t163;
    let t165 = 6.0 * t158;
    let t166 = t164 - t165;
    let t167 = 3.0 * t157;
    let t168 = t166 + t167;
    let t169 = t1 * t168;
    let t170 = p.m * t169;
    let t171 = qd[U] * t170;
    let t172 = q[Q2] * t41;
    let t173 = q[U] * t172;
    let t174 = t14 * q[Q1];
    let t175 = t1 * t174;
    let t176 = 3.0 * t175;
    let t177 = t173 + t176;
    let t178 = t5 * t177;
    let t179 = p.m * t178;
    let t180 = q[U] * t179;
    let t181 = p.l * q[Q2];
    let t182 = 5.5 * q[Q1];
    let t183 = t181 - t182;
    let t184 = t19 * t183;
    let t185 = p.rho_a * t184;
    let t186 = 0.009523809523809525 * t185;
    let t187 = t180 + t186;
    let t188 = t138 * t187;
    let t189 = q[U] * t61;
    let t190 = 0.08333333333333333 * t20;
    let t191 = t189 - t190;
    let t192 = t142 * t191;
    let t193 = p.g * t192;
    let t194 = t188 - t193;
    let t195 = 2.0 * t171;
    let t196 = t194 - t195;
    let t197 = 0.8 * t1;
    let t198 = 1.0 - t197;
    let t199 = t1 * t198;
    let t200 = 3.75 * t199;
    let t201 = 1.0 - t200;
    let t202 = q[Q2] * t201;
    let t203 = 0.6666666666666666 * t202;
    let t204 = t151 + t203;
    let t205 = t0 * t204;
    let t206 = q[Q1] * t205;
    let t207 = t27 * t115;
    let t208 = t74 * t207;
    let t209 = 0.1111111111111111 * t208;
    let t210 = t206 - t209;
    let t211 = t0 * t210;
    let t212 = qd[U] * t211;
    let t213 = 0.3333333333333333 * t51;
    let t214 = t66 + t213;
    let t215 = t0 * t214;
    let t216 = qd[Q1] * t215;
    let t217 = t0 * t50;
    let t218 = q[Q1] * t217;
    let t219 = q[Q2] * t72;
    let t220 = 0.3333333333333333 * t219;
    let t221 = t218 + t220;
    let t222 = qd[Q2] * t221;
    let t223 = 0.3333333333333333 * t222;
    let t224 = t216 + t223;
    let t225 = t1 * t224;
    let t226 = 2.0 * t225;
    let t227 = t212 - t226;
    let t228 = t1 * t227;
    let t229 = p.m * t228;
    let t230 = qd[U] * t229;
    let t231 = 0.75 * t1;
    let t232 = 1.0 - t231;
    let t233 = t86 * t232;
    let t234 = q[Q2] * t233;
    let t235 = 0.6666666666666666 * t234;
    let t236 = t25 + t235;
    let t237 = t15 * t236;
    let t238 = q[Q1] * t237;
    let t239 = t5 * t50;
    let t240 = t74 * t239;
    let t241 = 2.0 * t240;
    let t242 = 1.0 - t241;
    let t243 = q[U] * t242;
    let t244 = 0.05555555555555555 * t243;
    let t245 = t238 - t244;
    let t246 = qd[THETA] * t245;
    let t247 = t1 * t3;
    let t248 = qd[Q1] * t247;
    let t249 = t13 * qd[Q2];
    let t250 = q[U] * t249;
    let t251 = 3.0 * t248;
    let t252 = t250 + t251;
    let t253 = t1 * t252;
    let t254 = 9.0 * t246;
    let t255 = t253 - t254;
    let t256 = p.m * t255;
    let t257 = qd[THETA] * t256;
    let t258 = t13 * t142;
    let t259 = t0 * t258;
    let t260 = t1 * t259;
    let t261 = q[Q1] * t260;
    let t262 = t27 * t142;
    let t263 = t1 * t262;
    let t264 = q[Q2] * t263;
    let t265 = sin(q[THETA]);
    let t266 = 0.5 * t265;
    let t267 = t264 - t266;
    let t268 = 0.3333333333333333 * t267;
    let t269 = t261 + t268;
    let t270 = p.g * t269;
    let t271 = p.m * t270;
    let t272 = 0.16666666666666666 * inputs[IN_F];
    let t273 = t271 + t272;
    let t274 = 3.0 * t273;
    let t275 = t257 + t274;
    let t276 = 18.0 * t230;
    let t277 = t275 + t276;
    let t278 = 2.0 * t277;
    let t279 = p.m * t245;
    let t280 = qd[U] * t279;
    let t281 = qd[Q1] * t137;
    let t282 = qd[Q2] * t187;
    let t283 = 3.0 * t281;
    let t284 = t282 + t283;
    let t285 = 0.05555555555555555 * t284;
    let t286 = t280 - t285;
    let t287 = qd[THETA] * t286;
    let t288 = t0 * t82;
    let t289 = q[Q1] * t288;
    let t290 = q[Q2] * t115;
    let t291 = 0.3333333333333333 * t290;
    let t292 = t289 - t291;
    let t293 = qd[U] * t292;
    let t294 = t60 * qd[Q1];
    let t295 = t27 * qd[Q2];
    let t296 = q[U] * t295;
    let t297 = 0.3333333333333333 * t296;
    let t298 = t294 + t297;
    let t299 = 2.0 * t298;
    let t300 = t293 - t299;
    let t301 = t1 * t300;
    let t302 = p.m * t301;
    let t303 = qd[U] * t302;
    let t304 = t13 * t265;
    let t305 = t1 * t304;
    let t306 = q[Q2] * t305;
    let t307 = t306 - t142;
    let t308 = p.m * t307;
    let t309 = q[U] * t308;
    let t310 = t141 * t265;
    let t311 = q[Q1] * t310;
    let t312 = q[Q2] * t265;
    let t313 = 6.0 * t142;
    let t314 = t312 + t313;
    let t315 = t19 * t314;
    let t316 = p.rho_a * t315;
    let t317 = 0.027777777777777776 * t316;
    let t318 = t311 - t317;
    let t319 = 3.0 * t318;
    let t320 = t309 + t319;
    let t321 = p.g * t320;
    let t322 = inputs[IN_TAU] + t321;
    let t323 = 6.0 * t303;
    let t324 = t322 - t323;
    let t325 = 36.0 * t287;
    let t326 = t324 + t325;
    mass[Q1][Q1] = t12;
    mass[Q1][Q2] = t23;
    mass[Q2][Q1] = t23;
    mass[Q1][U] = t34;
    mass[U][Q1] = t34;
    mass[Q1][THETA] = t40;
    mass[THETA][Q1] = t40;
    mass[Q2][Q2] = t49;
    mass[Q2][U] = t59;
    mass[U][Q2] = t59;
    mass[Q2][THETA] = t64;
    mass[THETA][Q2] = t64;
    mass[U][U] = t80;
    mass[U][THETA] = t93;
    mass[THETA][U] = t93;
    mass[THETA][THETA] = t110;
    rhs[Q1] = t148;
    rhs[Q2] = t196;
    rhs[U] = t278;
    rhs[THETA] = t326;
}
/// Evaluates the mass matrix M(q) alone (111 operations: 22 adds, 88 multiplies, 1 divides, 0 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn mass_matrix(p: &Params, q: &[f64; N], out: &mut [[f64; N]; N]) {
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
    let t24 = t0 * t14;
    let t25 = t24 * q[Q1];
    let t26 = 1.5 * t1;
    let t27 = 1.0 - t26;
    let t28 = t3 * t27;
    let t29 = t28 * q[Q2];
    let t30 = 0.3333333333333333 * t29;
    let t31 = t25 + t30;
    let t32 = t15 * t31;
    let t33 = p.m * t32;
    let t34 = -18.0 * t33;
    let t35 = t3 * t5;
    let t36 = p.m * t35;
    let t37 = q[U] * t36;
    let t38 = 0.11666666666666667 * t20;
    let t39 = t37 + t38;
    let t40 = 3.0 * t39;
    let t41 = t13 * t13;
    let t42 = t5 * t41;
    let t43 = p.m * t42;
    let t44 = q[U] * q[U];
    let t45 = t43 * t44;
    let t46 = p.l * t19;
    let t47 = p.rho_a * t46;
    let t48 = 0.009523809523809525 * t47;
    let t49 = t45 + t48;
    let t50 = t13 * t27;
    let t51 = q[Q2] * t50;
    let t52 = q[U] * t51;
    let t53 = q[Q1] * t41;
    let t54 = t1 * t53;
    let t55 = 3.0 * t54;
    let t56 = t52 + t55;
    let t57 = t5 * t56;
    let t58 = p.m * t57;
    let t59 = -2.0 * t58;
    let t60 = t1 * t13;
    let t61 = p.m * t60;
    let t62 = t44 * t61;
    let t63 = 0.05 * t47;
    let t64 = t62 - t63;
    let t65 = t0 * t41;
    let t66 = q[Q1] * t65;
    let t67 = 0.6666666666666666 * t51;
    let t68 = t66 + t67;
    let t69 = t0 * t68;
    let t70 = t5 * t69;
    let t71 = q[Q1] * t70;
    let t72 = t27 * t27;
    let t73 = t5 * t72;
    let t74 = q[Q2] * q[Q2];
    let t75 = t73 * t74;
    let t76 = 4.0 * t75;
    let t77 = 1.0 + t76;
    let t78 = 36.0 * t71;
    let t79 = t77 + t78;
    let t80 = p.m * t79;
    let t81 = 2.0 * t1;
    let t82 = 1.0 - t81;
    let t83 = q[Q2] * t82;
    let t84 = q[U] * t83;
    let t85 = 1.3333333333333333 * t1;
    let t86 = 1.0 - t85;
    let t87 = q[Q1] * t86;
    let t88 = t1 * t87;
    let t89 = 3.0 * t88;
    let t90 = t84 - t89;
    let t91 = t1 * t90;
    let t92 = p.m * t91;
    let t93 = -t92;
    let t94 = t11 * q[Q1];
    let t95 = t22 * q[Q2];
    let t96 = 1.5 * t94;
    let t97 = t95 + t96;
    let t98 = q[Q1] * t97;
    let t99 = t42 * t74;
    let t100 = 1.0 + t99;
    let t101 = p.m * t100;
    let t102 = t44 * t101;
    let t103 = 0.02857142857142857 * t74;
    let t104 = 1.0 + t103;
    let t105 = t46 * t104;
    let t106 = p.rho_a * t105;
    let t107 = 0.3333333333333333 * t106;
    let t108 = t102 + t107;
    let t109 = 6.0 * t98;
    let t110 = t108 + t109;
    out[Q1][Q1] = t12;
    out[Q1][Q2] = t23;
    out[Q2][Q1] = t23;
    out[Q1][U] = t34;
    out[U][Q1] = t34;
    out[Q1][THETA] = t40;
    out[THETA][Q1] = t40;
    out[Q2][Q2] = t49;
    out[Q2][U] = t59;
    out[U][Q2] = t59;
    out[Q2][THETA] = t64;
    out[THETA][Q2] = t64;
    out[U][U] = t80;
    out[U][THETA] = t93;
    out[THETA][U] = t93;
    out[THETA][THETA] = t110;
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
