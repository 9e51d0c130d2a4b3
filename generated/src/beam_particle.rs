// @generated from model/beam_particle.flex by flexlink generate; do not edit.
// eval: 29 outputs, 368 temporaries, 83 adds, 282 multiplies, 1 divides, 2 calls
// mass_and_rhs: 14 outputs, 297 temporaries, 67 adds, 227 multiplies, 1 divides, 2 calls
// mass_matrix: 10 outputs, 104 temporaries, 22 adds, 81 multiplies, 1 divides, 0 calls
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
/// Evaluates M, K, r, T, V, the dissipated power and the outputs at one state, sharing every temporary (368 operations: 83 adds, 282 multiplies, 1 divides, 2 calls).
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
    let t23 = t0 * t12;
    let t24 = t23 * q[Q1];
    let t25 = 0.6666666666666666 - t1;
    let t26 = t25 * q[Q2];
    let t27 = 0.5 * t26;
    let t28 = t27 - t24;
    let t29 = t2 * t28;
    let t30 = t14 * t29;
    let t31 = p.m * t30;
    let t32 = -12.0 * t31;
    let t33 = t2 * t4;
    let t34 = p.m * t33;
    let t35 = q[U] * t34;
    let t36 = 0.175 * t19;
    let t37 = t35 + t36;
    let t38 = 2.0 * t37;
    let t39 = t12 * t12;
    let t40 = t4 * t39;
    let t41 = p.m * t40;
    let t42 = q[U] * q[U];
    let t43 = t41 * t42;
    let t44 = p.l * t18;
    let t45 = p.rho_a * t44;
    let t46 = 0.009523809523809525 * t45;
    let t47 = t43 + t46;
    let t48 = q[U] * t26;
    let t49 = t12 * q[Q1];
    let t50 = t1 * t49;
    let t51 = 2.0 * t50;
    let t52 = t51 - t48;
    let t53 = t12 * t52;
    let t54 = t4 * t53;
    let t55 = p.m * t54;
    let t56 = -3.0 * t55;
    let t57 = t1 * t12;
    let t58 = p.m * t57;
    let t59 = t42 * t58;
    let t60 = 0.05 * t45;
    let t61 = t59 + t60;
    let t62 = -t61;
    let t63 = t26 - t24;
    let t64 = t12 * t63;
    let t65 = t0 * t64;
    let t66 = t4 * t65;
    let t67 = q[Q1] * t66;
    let t68 = t25 * t25;
    let t69 = t4 * t68;
    let t70 = q[Q2] * q[Q2];
    let t71 = t69 * t70;
    let t72 = t71 + 0.1111111111111111;
    let t73 = 0.25 * t72;
    let t74 = t73 - t67;
    let t75 = p.m * t74;
    let t76 = 36.0 * t75;
    let t77 = 0.5 - t1;
    let t78 = q[Q2] * t77;
    let t79 = q[U] * t78;
    let t80 = 0.75 - t1;
    let t81 = q[Q1] * t80;
    let t82 = t1 * t81;
    let t83 = 2.0 * t82;
    let t84 = t83 - t79;
    let t85 = t1 * t84;
    let t86 = p.m * t85;
    let t87 = 2.0 * t86;
    let t88 = t10 * q[Q1];
    let t89 = t21 * q[Q2];
    let t90 = t89 - t88;
    let t91 = q[Q1] * t90;
    let t92 = t40 * t70;
    let t93 = 1.0 + t92;
    let t94 = p.m * t93;
    let t95 = t42 * t94;
    let t96 = t70 + 35.0;
    let t97 = t44 * t96;
    let t98 = p.rho_a * t97;
    let t99 = 0.009523809523809525 * t98;
    let t100 = t95 + t99;
    let t101 = 0.25 * t100;
    let t102 = t101 - t91;
    let t103 = 4.0 * t102;
    let t104 = t0 * t0;
    let t105 = t0 * t104;
    let t106 = p.ei * t105;
    let t107 = 12.0 * t106;
    let t108 = p.ei * t104;
    let t109 = -6.0 * t108;
    let t110 = t0 * p.ei;
    let t111 = 4.0 * t110;
    let t112 = t0 * t77;
    let t113 = q[Q1] * t112;
    let t114 = 0.3333333333333333 - t1;
    let t115 = q[Q2] * t114;
    let t116 = 0.5 * t115;
    let t117 = t116 - t113;
    let t118 = t0 * t117;
    let t119 = t118 * qd[U];
    let t120 = t1 * t23;
    let t121 = t120 * qd[Q1];
    let t122 = t1 * t25;
    let t123 = t122 * qd[Q2];
    let t124 = 0.3333333333333333 * qd[THETA];
    let t125 = t123 - t124;
    let t126 = 0.5 * t125;
    let t127 = t121 - t126;
    let t128 = t127 - t119;
    let t129 = t2 * t128;
    let t130 = t4 * t129;
    let t131 = p.m * t130;
    let t132 = qd[U] * t131;
    let t133 = 0.5 * t89;
    let t134 = t133 - t88;
    let t135 = qd[THETA] * qd[THETA];
    let t136 = t134 * t135;
    let t137 = 0.25 * t8;
    let t138 = t34 + t137;
    let t139 = cos(q[THETA]);
    let t140 = t138 * t139;
    let t141 = t140 * p.g;
    let t142 = 0.5 * t141;
    let t143 = t136 + t142;
    let t144 = 0.16666666666666666 * t143;
    let t145 = t132 + t144;
    let t146 = -24.0 * t145;
    let t147 = t1 * t117;
    let t148 = qd[U] * t147;
    let t149 = t4 * t12;
    let t150 = qd[Q1] * t149;
    let t151 = q[U] * t125;
    let t152 = 0.5 * t151;
    let t153 = t152 - t150;
    let t154 = t148 + t153;
    let t155 = t12 * t154;
    let t156 = t1 * t155;
    let t157 = p.m * t156;
    let t158 = qd[U] * t157;
    let t159 = t12 * q[Q2];
    let t160 = q[U] * t159;
    let t161 = t2 * q[Q1];
    let t162 = t1 * t161;
    let t163 = 2.0 * t162;
    let t164 = t163 - t160;
    let t165 = t12 * t164;
    let t166 = t4 * t165;
    let t167 = p.m * t166;
    let t168 = q[U] * t167;
    let t169 = p.l * q[Q2];
    let t170 = 0.18181818181818182 * t169;
    let t171 = t170 - q[Q1];
    let t172 = t18 * t171;
    let t173 = p.rho_a * t172;
    let t174 = 0.05238095238095238 * t173;
    let t175 = t174 - t168;
    let t176 = t135 * t175;
    let t177 = q[U] * t58;
    let t178 = 0.08333333333333333 * t19;
    let t179 = t177 + t178;
    let t180 = t139 * t179;
    let t181 = p.g * t180;
    let t182 = t176 + t181;
    let t183 = 0.08333333333333333 * t182;
    let t184 = t183 - t158;
    let t185 = 12.0 * t184;
    let t186 = t12 * t77;
    let t187 = t0 * t186;
    let t188 = q[Q1] * t187;
    let t189 = 1.25 - t1;
    let t190 = t1 * t189;
    let t191 = 0.3333333333333333 - t190;
    let t192 = q[Q2] * t191;
    let t193 = t192 - t188;
    let t194 = t0 * t193;
    let t195 = q[Q1] * t194;
    let t196 = t25 * t114;
    let t197 = t70 * t196;
    let t198 = 0.25 * t197;
    let t199 = t198 - t195;
    let t200 = t0 * t199;
    let t201 = qd[U] * t200;
    let t202 = t12 * t28;
    let t203 = t0 * t202;
    let t204 = qd[Q1] * t203;
    let t205 = t25 * t28;
    let t206 = qd[Q2] * t205;
    let t207 = 0.5 * t206;
    let t208 = t207 - t204;
    let t209 = t1 * t208;
    let t210 = t201 + t209;
    let t211 = t1 * t210;
    let t212 = p.m * t211;
    let t213 = qd[U] * t212;
    let t214 = t0 * t13;
    let t215 = q[Q1] * t214;
    let t216 = 1.3333333333333333 - t1;
    let t217 = t80 * t216;
    let t218 = q[Q2] * t217;
    let t219 = t218 - t215;
    let t220 = t14 * t219;
    let t221 = q[Q1] * t220;
    let t222 = t12 * t25;
    let t223 = t4 * t222;
    let t224 = t70 * t223;
    let t225 = 0.3333333333333333 + t224;
    let t226 = q[U] * t225;
    let t227 = 0.25 * t226;
    let t228 = t227 - t221;
    let t229 = qd[THETA] * t228;
    let t230 = t1 * t2;
    let t231 = qd[Q1] * t230;
    let t232 = t12 * qd[Q2];
    let t233 = q[U] * t232;
    let t234 = 0.5 * t233;
    let t235 = t231 - t234;
    let t236 = t1 * t235;
    let t237 = 0.3333333333333333 * t236;
    let t238 = t229 + t237;
    let t239 = p.m * t238;
    let t240 = qd[THETA] * t239;
    let t241 = t12 * t139;
    let t242 = t0 * t241;
    let t243 = t1 * t242;
    let t244 = q[Q1] * t243;
    let t245 = t25 * t139;
    let t246 = t1 * t245;
    let t247 = q[Q2] * t246;
    let t248 = sin(q[THETA]);
    let t249 = 0.3333333333333333 * t248;
    let t250 = t247 - t249;
    let t251 = 0.5 * t250;
    let t252 = t244 - t251;
    let t253 = p.g * t252;
    let t254 = p.m * t253;
    let t255 = 6.0 * t254;
    let t256 = t255 - inputs[IN_F];
    let t257 = 0.08333333333333333 * t256;
    let t258 = t257 - t240;
    let t259 = 0.16666666666666666 * t258;
    let t260 = t213 + t259;
    let t261 = -72.0 * t260;
    let t262 = p.m * t228;
    let t263 = qd[U] * t262;
    let t264 = qd[Q1] * t134;
    let t265 = qd[Q2] * t175;
    let t266 = 0.25 * t265;
    let t267 = t266 - t264;
    let t268 = 0.3333333333333333 * t267;
    let t269 = t263 + t268;
    let t270 = qd[THETA] * t269;
    let t271 = t117 * qd[U];
    let t272 = t57 * qd[Q1];
    let t273 = t25 * qd[Q2];
    let t274 = q[U] * t273;
    let t275 = 0.5 * t274;
    let t276 = t272 - t275;
    let t277 = t276 - t271;
    let t278 = t1 * t277;
    let t279 = p.m * t278;
    let t280 = qd[U] * t279;
    let t281 = t12 * t248;
    let t282 = t1 * t281;
    let t283 = q[Q2] * t282;
    let t284 = t139 + t283;
    let t285 = p.m * t284;
    let t286 = q[U] * t285;
    let t287 = t138 * t248;
    let t288 = q[Q1] * t287;
    let t289 = q[Q2] * t248;
    let t290 = 6.0 * t139;
    let t291 = t289 + t290;
    let t292 = t18 * t291;
    let t293 = p.rho_a * t292;
    let t294 = 0.041666666666666664 * t293;
    let t295 = t288 - t294;
    let t296 = 2.0 * t295;
    let t297 = t286 - t296;
    let t298 = p.g * t297;
    let t299 = t298 - inputs[IN_TAU];
    let t300 = 0.08333333333333333 * t299;
    let t301 = t280 + t300;
    let t302 = 0.5 * t301;
    let t303 = t270 + t302;
    let t304 = -24.0 * t303;
    let t305 = t74 * qd[U];
    let t306 = t4 * t29;
    let t307 = qd[Q1] * t306;
    let t308 = t1 * t53;
    let t309 = qd[Q2] * t308;
    let t310 = t84 * qd[THETA];
    let t311 = 0.6666666666666666 * t310;
    let t312 = t311 - t309;
    let t313 = 0.25 * t312;
    let t314 = t313 - t307;
    let t315 = t1 * t314;
    let t316 = 0.6666666666666666 * t315;
    let t317 = t305 + t316;
    let t318 = p.m * t317;
    let t319 = qd[U] * t318;
    let t320 = t102 * qd[THETA];
    let t321 = t37 * qd[Q1];
    let t322 = t61 * qd[Q2];
    let t323 = 0.5 * t322;
    let t324 = t323 - t321;
    let t325 = t324 - t320;
    let t326 = qd[THETA] * t325;
    let t327 = t10 * qd[Q1];
    let t328 = t21 * qd[Q2];
    let t329 = t328 - t327;
    let t330 = qd[Q1] * t329;
    let t331 = qd[Q2] * qd[Q2];
    let t332 = t47 * t331;
    let t333 = 0.25 * t332;
    let t334 = t333 - t330;
    let t335 = t326 - t334;
    let t336 = 0.1111111111111111 * t335;
    let t337 = t336 - t319;
    let t338 = -18.0 * t337;
    let t339 = q[Q1] * t106;
    let t340 = q[Q2] * t108;
    let t341 = 0.3333333333333333 * t141;
    let t342 = t341 - t340;
    let t343 = t339 + t342;
    let t344 = q[Q1] * t343;
    let t345 = p.g * t241;
    let t346 = t1 * t345;
    let t347 = p.m * t346;
    let t348 = q[U] * t347;
    let t349 = q[Q2] * t110;
    let t350 = t139 * p.g;
    let t351 = t18 * t350;
    let t352 = p.rho_a * t351;
    let t353 = 0.041666666666666664 * t352;
    let t354 = t353 - t349;
    let t355 = 2.0 * t354;
    let t356 = t348 + t355;
    let t357 = q[Q2] * t356;
    let t358 = q[U] * p.m;
    let t359 = 0.5 * t19;
    let t360 = t358 + t359;
    let t361 = t248 * t360;
    let t362 = p.g * t361;
    let t363 = t357 - t362;
    let t364 = 0.16666666666666666 * t363;
    let t365 = t364 - t344;
    let t366 = -6.0 * t365;
    let t367 = t1 * t164;
    out.mass[Q1][Q1] = t11;
    out.mass[Q1][Q2] = t22;
    out.mass[Q2][Q1] = t22;
    out.mass[Q1][U] = t32;
    out.mass[U][Q1] = t32;
    out.mass[Q1][THETA] = t38;
    out.mass[THETA][Q1] = t38;
    out.mass[Q2][Q2] = t47;
    out.mass[Q2][U] = t56;
    out.mass[U][Q2] = t56;
    out.mass[Q2][THETA] = t62;
    out.mass[THETA][Q2] = t62;
    out.mass[U][U] = t76;
    out.mass[U][THETA] = t87;
    out.mass[THETA][U] = t87;
    out.mass[THETA][THETA] = t103;
    out.stiffness[Q1][Q1] = t107;
    out.stiffness[Q1][Q2] = t109;
    out.stiffness[Q2][Q1] = t109;
    out.stiffness[Q1][U] = 0.0;
    out.stiffness[U][Q1] = 0.0;
    out.stiffness[Q1][THETA] = 0.0;
    out.stiffness[THETA][Q1] = 0.0;
    out.stiffness[Q2][Q2] = t111;
    out.stiffness[Q2][U] = 0.0;
    out.stiffness[U][Q2] = 0.0;
    out.stiffness[Q2][THETA] = 0.0;
    out.stiffness[THETA][Q2] = 0.0;
    out.stiffness[U][U] = 0.0;
    out.stiffness[U][THETA] = 0.0;
    out.stiffness[THETA][U] = 0.0;
    out.stiffness[THETA][THETA] = 0.0;
    out.rhs[Q1] = t146;
    out.rhs[Q2] = t185;
    out.rhs[U] = t261;
    out.rhs[THETA] = t304;
    out.kinetic = t338;
    out.potential = t366;
    out.dissipated_power = 0.0;
    out.outputs[OUT_TIP_DEFLECTION] = q[Q1];
    out.outputs[OUT_PARTICLE_DEFLECTION] = t367;
}
/// Evaluates M(q) and r(q, q', inputs) alone, what a time step needs besides the constant K (297 operations: 67 adds, 227 multiplies, 1 divides, 2 calls).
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
    let t23 = t0 * t12;
    let t24 = t23 * q[Q1];
    let t25 = 0.6666666666666666 - t1;
    let t26 = t25 * q[Q2];
    let t27 = 0.5 * t26;
    let t28 = t27 - t24;
    let t29 = t2 * t28;
    let t30 = t14 * t29;
    let t31 = p.m * t30;
    let t32 = -12.0 * t31;
    let t33 = t2 * t4;
    let t34 = p.m * t33;
    let t35 = q[U] * t34;
    let t36 = 0.175 * t19;
    let t37 = t35 + t36;
    let t38 = 2.0 * t37;
    let t39 = t12 * t12;
    let t40 = t4 * t39;
    let t41 = p.m * t40;
    let t42 = q[U] * q[U];
    let t43 = t41 * t42;
    let t44 = p.l * t18;
    let t45 = p.rho_a * t44;
    let t46 = 0.009523809523809525 * t45;
    let t47 = t43 + t46;
    let t48 = q[U] * t26;
    let t49 = t12 * q[Q1];
    let t50 = t1 * t49;
    let t51 = 2.0 * t50;
    let t52 = t51 - t48;
    let t53 = t12 * t52;
    let t54 = t4 * t53;
    let t55 = p.m * t54;
    let t56 = -3.0 * t55;
    let t57 = t1 * t12;
    let t58 = p.m * t57;
    let t59 = t42 * t58;
    let t60 = 0.05 * t45;
    let t61 = t59 + t60;
    let t62 = -t61;
    let t63 = t26 - t24;
    let t64 = t12 * t63;
    let t65 = t0 * t64;
    let t66 = t4 * t65;
    let t67 = q[Q1] * t66;
    let t68 = t25 * t25;
    let t69 = t4 * t68;
    let t70 = q[Q2] * q[Q2];
    let t71 = t69 * t70;
    let t72 = t71 + 0.1111111111111111;
    let t73 = 0.25 * t72;
    let t74 = t73 - t67;
    let t75 = p.m * t74;
    let t76 = 36.0 * t75;
    let t77 = 0.5 - t1;
    let t78 = q[Q2] * t77;
    let t79 = q[U] * t78;
    let t80 = 0.75 - t1;
    let t81 = q[Q1] * t80;
    let t82 = t1 * t81;
    let t83 = 2.0 * t82;
    let t84 = t83 - t79;
    let t85 = t1 * t84;
    let t86 = p.m * t85;
    let t87 = 2.0 * t86;
    let t88 = t10 * q[Q1];
    let t89 = t21 * q[Q2];
    let t90 = t89 - t88;
    let t91 = q[Q1] * t90;
    let t92 = t40 * t70;
    let t93 = 1.0 + t92;
    let t94 = p.m * t93;
    let t95 = t42 * t94;
    let t96 = t70 + 35.0;
    let t97 = t44 * t96;
    let t98 = p.rho_a * t97;
    let t99 = 0.009523809523809525 * t98;
    let t100 = t95 + t99;
    let t101 = 0.25 * t100;
    let t102 = t101 - t91;
    let t103 = 4.0 * t102;
    let t104 = t0 * t77;
    let t105 = q[Q1] * t104;
    let t106 = 0.3333333333333333 - t1;
    let t107 = q[Q2] * t106;
    let t108 = 0.5 * t107;
    let t109 = t108 - t105;
    let t110 = t0 * t109;
    let t111 = t110 * qd[U];
    let t112 = t1 * t23;
    let t113 = t112 * qd[Q1];
    let t114 = t1 * t25;
    let t115 = t114 * qd[Q2];
    let t116 = 0.3333333333333333 * qd[THETA];
    let t117 = t115 - t116;
    let t118 = 0.5 * t117;
    let t119 = t113 - t118;
    let t120 = t119 - t111;
    let t121 = t2 * t120;
    let t122 = t4 * t121;
    let t123 = p.m * t122;
    let t124 = qd[U] * t123;
    let t125 = 0.5 * t89;
    let t126 = t125 - t88;
    let t127 = qd[THETA] * qd[THETA];
    let t128 = t126 * t127;
    let t129 = 0.25 * t8;
    let t130 = t34 + t129;
    let t131 = cos(q[THETA]);
    let t132 = t130 * t131;
    let t133 = t132 * p.g;
    let t134 = 0.5 * t133;
    let t135 = t128 + t134;
    let t136 = 0.16666666666666666 * t135;
    let t137 = t124 + t136;
    let t138 = -24.0 * t137;
    let t139 = t1 * t109;
    let t140 = qd[U] * t139;
    let t141 = t4 * t12;
    let t142 = qd[Q1] * t141;
    let t143 = q[U] * t117;
    let t144 = 0.5 * t143;
    let t145 = t144 - t142;
    let t146 = t140 + t145;
    let t147 = t12 * t146;
    let t148 = t1 * t147;
    let t149 = p.m * t148;
    let t150 = qd[U] * t149;
    let t151 = t12 * q[Q2];
    let t152 = q[U] * t151;
    let t153 = t2 * q[Q1];
    let t154 = t1 * t153;
    let t155 = 2.0 * t154;
    let t156 = t155 - t152;
    let t157 = t12 * t156;
    let t158 = t4 * t157;
    let t159 = p.m * t158;
    let t160 = q[U] * t159;
    let t161 = p.l * q[Q2];
    let t162 = 0.18181818181818182 * t161;
    let t163 = t162 - q[Q1];
    let t164 = t18 * t163;
    let t165 = p.rho_a * t164;
    let t166 = 0.05238095238095238 * t165;
    let t167 = t166 - t160;
    let t168 = t127 * t167;
    let t169 = q[U] * t58;
    let t170 = 0.08333333333333333 * t19;
    let t171 = t169 + t170;
    let t172 = t131 * t171;
    let t173 = p.g * t172;
    let t174 = t168 + t173;
    let t175 = 0.08333333333333333 * t174;
    let t176 = t175 - t150;
    let t177 = 12.0 * t176;
    let t178 = t12 * t77;
    let t179 = t0 * t178;
    let t180 = q[Q1] * t179;
    let t181 = 1.25 - t1;
    let t182 = t1 * t181;
    let t183 = 0.3333333333333333 - t182;
    let t184 = q[Q2] * t183;
    let t185 = t184 - t180;
    let t186 = t0 * t185;
    let t187 = q[Q1] * t186;
    let t188 = t25 * t106;
    let t189 = t70 * t188;
    let t190 = 0.25 * t189;
    let t191 = t190 - t187;
    let t192 = t0 * t191;
    let t193 = qd[U] * t192;
    let t194 = t12 * t28;
    let t195 = t0 * t194;
    let t196 = qd[Q1] * t195;
    let t197 = t25 * t28;
    let t198 = qd[Q2] * t197;
    let t199 = 0.5 * t198;
    let t200 = t199 - t196;
    let t201 = t1 * t200;
    let t202 = t193 + t201;
    let t203 = t1 * t202;
    let t204 = p.m * t203;
    let t205 = qd[U] * t204;
    let t206 = t0 * t13;
    let t207 = q[Q1] * t206;
    let t208 = 1.3333333333333333 - t1;
    let t209 = t80 * t208;
    let t210 = q[Q2] * t209;
    let t211 = t210 - t207;
    let t212 = t14 * t211;
    let t213 = q[Q1] * t212;
    let t214 = t12 * t25;
    let t215 = t4 * t214;
    let t216 = t70 * t215;
    let t217 = 0.3333333333333333 + t216;
    let t218 = q[U] * t217;
    let t219 = 0.25 * t218;
    let t220 = t219 - t213;
    let t221 = qd[THETA] * t220;
    let t222 = t1 * t2;
    let t223 = qd[Q1] * t222;
    let t224 = t12 * qd[Q2];
    let t225 = q[U] * t224;
    let t226 = 0.5 * t225;
    let t227 = t223 - t226;
    let t228 = t1 * t227;
    let t229 = 0.3333333333333333 * t228;
    let t230 = t221 + t229;
    let t231 = p.m * t230;
    let t232 = qd[THETA] * t231;
    let t233 = t12 * t131;
    let t234 = t0 * t233;
    let t235 = t1 * t234;
    let t236 = q[Q1] * t235;
    let t237 = t25 * t131;
    let t238 = t1 * t237;
    let t239 = q[Q2] * t238;
    let t240 = sin(q[THETA]);
    let t241 = 0.3333333333333333 * t240;
    let t242 = t239 - t241;
    let t243 = 0.5 * t242;
    let t244 = t236 - t243;
    let t245 = p.g * t244;
    let t246 = p.m * t245;
    let t247 = 6.0 * t246;
    let t248 = t247 - inputs[IN_F];
    let t249 = 0.08333333333333333 * t248;
    let t250 = t249 - t232;
    let t251 = 0.16666666666666666 * t250;
    let t252 = t205 + t251;
    let t253 = -72.0 * t252;
    let t254 = p.m * t220;
    let t255 = qd[U] * t254;
    let t256 = qd[Q1] * t126;
    let t257 = qd[Q2] * t167;
    let t258 = 0.25 * t257;
    let t259 = t258 - t256;
    let t260 = 0.3333333333333333 * t259;
    let t261 = t255 + t260;
    let t262 = qd[THETA] * t261;
    let t263 = t109 * qd[U];
    let t264 = t57 * qd[Q1];
    let t265 = t25 * qd[Q2];
    let t266 = q[U] * t265;
    let t267 = 0.5 * t266;
    let t268 = t264 - t267;
    let t269 = t268 - t263;
    let t270 = t1 * t269;
    let t271 = p.m * t270;
    let t272 = qd[U] * t271;
    let t273 = t12 * t240;
    let t274 = t1 * t273;
    let t275 = q[Q2] * t274;
    let t276 = t131 + t275;
    let t277 = p.m * t276;
    let t278 = q[U] * t277;
    let t279 = t130 * t240;
    let t280 = q[Q1] * t279;
    let t281 = q[Q2] * t240;
    let t282 = 6.0 * t131;
    let t283 = t281 + t282;
    let t284 = t18 * t283;
    let t285 = p.rho_a * t284;
    let t286 = 0.041666666666666664 * t285;
    let t287 = t280 - t286;
    let t288 = 2.0 * t287;
    let t289 = t278 - t288;
    let t290 = p.g * t289;
    let t291 = t290 - inputs[IN_TAU];
    let t292 = 0.08333333333333333 * t291;
    let t293 = t272 + t292;
    let t294 = 0.5 * t293;
    let t295 = t262 + t294;
    let t296 = -24.0 * t295;
    mass[Q1][Q1] = t11;
    mass[Q1][Q2] = t22;
    mass[Q2][Q1] = t22;
    mass[Q1][U] = t32;
    mass[U][Q1] = t32;
    mass[Q1][THETA] = t38;
    mass[THETA][Q1] = t38;
    mass[Q2][Q2] = t47;
    mass[Q2][U] = t56;
    mass[U][Q2] = t56;
    mass[Q2][THETA] = t62;
    mass[THETA][Q2] = t62;
    mass[U][U] = t76;
    mass[U][THETA] = t87;
    mass[THETA][U] = t87;
    mass[THETA][THETA] = t103;
    rhs[Q1] = t138;
    rhs[Q2] = t177;
    rhs[U] = t253;
    rhs[THETA] = t296;
}
/// Evaluates the mass matrix M(q) alone (104 operations: 22 adds, 81 multiplies, 1 divides, 0 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn mass_matrix(p: &Params, q: &[f64; N], out: &mut [[f64; N]; N]) {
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
    let t23 = t0 * t12;
    let t24 = t23 * q[Q1];
    let t25 = 0.6666666666666666 - t1;
    let t26 = t25 * q[Q2];
    let t27 = 0.5 * t26;
    let t28 = t27 - t24;
    let t29 = t2 * t28;
    let t30 = t14 * t29;
    let t31 = p.m * t30;
    let t32 = -12.0 * t31;
    let t33 = t2 * t4;
    let t34 = p.m * t33;
    let t35 = q[U] * t34;
    let t36 = 0.175 * t19;
    let t37 = t35 + t36;
    let t38 = 2.0 * t37;
    let t39 = t12 * t12;
    let t40 = t4 * t39;
    let t41 = p.m * t40;
    let t42 = q[U] * q[U];
    let t43 = t41 * t42;
    let t44 = p.l * t18;
    let t45 = p.rho_a * t44;
    let t46 = 0.009523809523809525 * t45;
    let t47 = t43 + t46;
    let t48 = q[U] * t26;
    let t49 = t12 * q[Q1];
    let t50 = t1 * t49;
    let t51 = 2.0 * t50;
    let t52 = t51 - t48;
    let t53 = t12 * t52;
    let t54 = t4 * t53;
    let t55 = p.m * t54;
    let t56 = -3.0 * t55;
    let t57 = t1 * t12;
    let t58 = p.m * t57;
    let t59 = t42 * t58;
    let t60 = 0.05 * t45;
    let t61 = t59 + t60;
    let t62 = -t61;
    let t63 = t26 - t24;
    let t64 = t12 * t63;
    let t65 = t0 * t64;
    let t66 = t4 * t65;
    let t67 = q[Q1] * t66;
    let t68 = t25 * t25;
    let t69 = t4 * t68;
    let t70 = q[Q2] * q[Q2];
    let t71 = t69 * t70;
    let t72 = t71 + 0.1111111111111111;
    let t73 = 0.25 * t72;
    let t74 = t73 - t67;
    let t75 = p.m * t74;
    let t76 = 36.0 * t75;
    let t77 = 0.5 - t1;
    let t78 = q[Q2] * t77;
    let t79 = q[U] * t78;
    let t80 = 0.75 - t1;
    let t81 = q[Q1] * t80;
    let t82 = t1 * t81;
    let t83 = 2.0 * t82;
    let t84 = t83 - t79;
    let t85 = t1 * t84;
    let t86 = p.m * t85;
    let t87 = 2.0 * t86;
    let t88 = t10 * q[Q1];
    let t89 = t21 * q[Q2];
    let t90 = t89 - t88;
    let t91 = q[Q1] * t90;
    let t92 = t40 * t70;
    let t93 = 1.0 + t92;
    let t94 = p.m * t93;
    let t95 = t42 * t94;
    let t96 = t70 + 35.0;
    let t97 = t44 * t96;
    let t98 = p.rho_a * t97;
    let t99 = 0.009523809523809525 * t98;
    let t100 = t95 + t99;
    let t101 = 0.25 * t100;
    let t102 = t101 - t91;
    let t103 = 4.0 * t102;
    out[Q1][Q1] = t11;
    out[Q1][Q2] = t22;
    out[Q2][Q1] = t22;
    out[Q1][U] = t32;
    out[U][Q1] = t32;
    out[Q1][THETA] = t38;
    out[THETA][Q1] = t38;
    out[Q2][Q2] = t47;
    out[Q2][U] = t56;
    out[U][Q2] = t56;
    out[Q2][THETA] = t62;
    out[THETA][Q2] = t62;
    out[U][U] = t76;
    out[U][THETA] = t87;
    out[THETA][U] = t87;
    out[THETA][THETA] = t103;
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
/// Evaluates the exact derivatives `dr/dq`, `dr/dq'`, `dr/du` and `(dM/dq) qdd` at one state and acceleration `qdd`, what Newton's method and linearization need (688 operations: 143 adds, 542 multiplies, 1 divides, 2 calls).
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
    let t194 = t0 * t24;
    let t195 = qd[Q1] * t194;
    let t196 = qd[Q2] * t150;
    let t197 = 0.5 * t196;
    let t198 = t197 - t195;
    let t199 = t24 * t198;
    let t200 = t1 * t199;
    let t201 = 0.5 * t200;
    let t202 = t193 + t201;
    let t203 = t0 * t202;
    let t204 = qd[U] * t203;
    let t205 = 0.16666666666666666 * t91;
    let t206 = t204 - t205;
    let t207 = t1 * t206;
    let t208 = p.m * t207;
    let t209 = 144.0 * t208;
    let t210 = t0 * t188;
    let t211 = q[Q1] * t210;
    let t212 = t35 * t150;
    let t213 = q[Q2] * t212;
    let t214 = 0.5 * t213;
    let t215 = t214 - t211;
    let t216 = t0 * t215;
    let t217 = qd[U] * t216;
    let t218 = t150 * t198;
    let t219 = t1 * t218;
    let t220 = 0.5 * t219;
    let t221 = t217 + t220;
    let t222 = qd[U] * t221;
    let t223 = 0.08333333333333333 * t171;
    let t224 = t223 - t222;
    let t225 = t1 * t224;
    let t226 = p.m * t225;
    let t227 = 72.0 * t226;
    let t228 = t0 * t135;
    let t229 = q[Q1] * t228;
    let t230 = 0.16666666666666666 - t1;
    let t231 = t150 * t230;
    let t232 = q[Q2] * t231;
    let t233 = t232 - t229;
    let t234 = t0 * t233;
    let t235 = q[Q1] * t234;
    let t236 = t1 * t150;
    let t237 = 0.07407407407407407 - t236;
    let t238 = q[Q2] * q[Q2];
    let t239 = t237 * t238;
    let t240 = 0.25 * t239;
    let t241 = t240 - t235;
    let t242 = t0 * t241;
    let t243 = qd[U] * t242;
    let t244 = qd[Q1] * t192;
    let t245 = qd[Q2] * t215;
    let t246 = 0.5 * t245;
    let t247 = t246 - t244;
    let t248 = t1 * t247;
    let t249 = 1.3333333333333333 * t248;
    let t250 = t243 + t249;
    let t251 = t0 * t250;
    let t252 = qd[U] * t251;
    let t253 = q[Q1] * t59;
    let t254 = 1.6666666666666667 - t1;
    let t255 = t1 * t254;
    let t256 = 0.6 - t255;
    let t257 = q[Q2] * t256;
    let t258 = t257 - t253;
    let t259 = t0 * t258;
    let t260 = t4 * t259;
    let t261 = q[Q1] * t260;
    let t262 = t4 * t147;
    let t263 = t238 * t262;
    let t264 = t263 + 0.06666666666666667;
    let t265 = 0.25 * t264;
    let t266 = t265 - t261;
    let t267 = qd[THETA] * t266;
    let t268 = t1 * t198;
    let t269 = 0.2 * t268;
    let t270 = t267 - t269;
    let t271 = qd[THETA] * t270;
    let t272 = t0 * t13;
    let t273 = q[Q1] * t272;
    let t274 = t35 * q[Q2];
    let t275 = 0.5 * t274;
    let t276 = t275 - t273;
    let t277 = t86 * t276;
    let t278 = p.g * t277;
    let t279 = t0 * t278;
    let t280 = 0.2 * t279;
    let t281 = t271 + t280;
    let t282 = 0.2777777777777778 * t281;
    let t283 = t282 - t252;
    let t284 = p.m * t283;
    let t285 = 216.0 * t284;
    let t286 = t24 * t101;
    let t287 = t0 * t286;
    let t288 = t1 * t287;
    let t289 = q[Q1] * t288;
    let t290 = t101 * t150;
    let t291 = t1 * t290;
    let t292 = q[Q2] * t291;
    let t293 = 0.3333333333333333 * t86;
    let t294 = t292 + t293;
    let t295 = 0.5 * t294;
    let t296 = t289 - t295;
    let t297 = p.g * t296;
    let t298 = p.m * t297;
    let t299 = 6.0 * t298;
    let t300 = t26 * t83;
    let t301 = p.m * t300;
    let t302 = qd[U] * t301;
    let t303 = t10 * qd[Q1];
    let t304 = t33 * qd[Q2];
    let t305 = 0.5 * t304;
    let t306 = t305 - t303;
    let t307 = 0.16666666666666666 * t306;
    let t308 = t302 + t307;
    let t309 = qd[THETA] * t308;
    let t310 = t1 * t272;
    let t311 = p.m * t310;
    let t312 = t15 * t311;
    let t313 = 0.16666666666666666 * t103;
    let t314 = t312 - t313;
    let t315 = 0.25 * t314;
    let t316 = t315 - t309;
    let t317 = -48.0 * t316;
    let t318 = t4 * t165;
    let t319 = p.m * t318;
    let t320 = qd[U] * t319;
    let t321 = t33 * qd[Q1];
    let t322 = qd[Q2] * t121;
    let t323 = 0.5 * t322;
    let t324 = t323 - t321;
    let t325 = 0.3333333333333333 * t324;
    let t326 = t325 - t320;
    let t327 = qd[THETA] * t326;
    let t328 = t1 * t35;
    let t329 = p.m * t328;
    let t330 = t15 * t329;
    let t331 = 0.16666666666666666 * t182;
    let t332 = t330 - t331;
    let t333 = 0.5 * t332;
    let t334 = t327 - t333;
    let t335 = -12.0 * t334;
    let t336 = qd[U] * t266;
    let t337 = t1 * t83;
    let t338 = qd[Q1] * t337;
    let t339 = qd[Q2] * t165;
    let t340 = 0.25 * t339;
    let t341 = t338 + t340;
    let t342 = t4 * t341;
    let t343 = 0.4 * t342;
    let t344 = t343 - t336;
    let t345 = qd[THETA] * t344;
    let t346 = 0.25 - t1;
    let t347 = t0 * t346;
    let t348 = q[Q1] * t347;
    let t349 = q[Q2] * t230;
    let t350 = 0.5 * t349;
    let t351 = t350 - t348;
    let t352 = t0 * t351;
    let t353 = qd[U] * t352;
    let t354 = t0 * t150;
    let t355 = qd[Q1] * t354;
    let t356 = 0.4444444444444444 - t1;
    let t357 = qd[Q2] * t356;
    let t358 = 0.5 * t357;
    let t359 = t358 - t355;
    let t360 = t1 * t359;
    let t361 = 1.5 * t360;
    let t362 = t353 + t361;
    let t363 = qd[U] * t362;
    let t364 = 0.25 * t297;
    let t365 = t363 + t364;
    let t366 = 0.2 * t365;
    let t367 = t345 + t366;
    let t368 = p.m * t367;
    let t369 = 120.0 * t368;
    let t370 = t1 * t87;
    let t371 = q[Q2] * t370;
    let t372 = t371 - t101;
    let t373 = p.m * t372;
    let t374 = q[U] * t373;
    let t375 = t86 * t100;
    let t376 = q[Q1] * t375;
    let t377 = q[Q2] * t86;
    let t378 = 6.0 * t101;
    let t379 = t377 - t378;
    let t380 = t30 * t379;
    let t381 = p.rho_a * t380;
    let t382 = 0.041666666666666664 * t381;
    let t383 = t376 - t382;
    let t384 = 2.0 * t383;
    let t385 = t374 - t384;
    let t386 = p.g * t385;
    let t387 = -t386;
    let t388 = qd[U] * t25;
    let t389 = t0 * t388;
    let t390 = t26 * t389;
    let t391 = p.m * t390;
    let t392 = -24.0 * t391;
    let t393 = t2 * t150;
    let t394 = qd[U] * t393;
    let t395 = t26 * t394;
    let t396 = p.m * t395;
    let t397 = 12.0 * t396;
    let t398 = t0 * t276;
    let t399 = qd[U] * t398;
    let t400 = t1 * t194;
    let t401 = qd[Q1] * t400;
    let t402 = qd[Q2] * t236;
    let t403 = 0.3333333333333333 * qd[THETA];
    let t404 = t403 - t402;
    let t405 = 0.5 * t404;
    let t406 = t401 + t405;
    let t407 = 0.5 * t406;
    let t408 = t407 - t399;
    let t409 = t2 * t408;
    let t410 = t4 * t409;
    let t411 = p.m * t410;
    let t412 = -48.0 * t411;
    let t413 = t10 * q[Q1];
    let t414 = t33 * q[Q2];
    let t415 = 0.5 * t414;
    let t416 = t415 - t413;
    let t417 = qd[THETA] * t416;
    let t418 = t2 * qd[U];
    let t419 = t4 * t418;
    let t420 = p.m * t419;
    let t421 = 0.5 * t420;
    let t422 = t417 + t421;
    let t423 = -8.0 * t422;
    let t424 = qd[U] * t113;
    let t425 = t26 * t424;
    let t426 = p.m * t425;
    let t427 = 12.0 * t426;
    let t428 = q[U] * t159;
    let t429 = qd[U] * t428;
    let t430 = t4 * t429;
    let t431 = p.m * t430;
    let t432 = -6.0 * t431;
    let t433 = t1 * t276;
    let t434 = qd[U] * t433;
    let t435 = t4 * t24;
    let t436 = qd[Q1] * t435;
    let t437 = q[U] * t404;
    let t438 = 0.5 * t437;
    let t439 = t436 + t438;
    let t440 = 0.5 * t439;
    let t441 = t440 - t434;
    let t442 = t24 * t441;
    let t443 = t1 * t442;
    let t444 = p.m * t443;
    let t445 = 24.0 * t444;
    let t446 = t24 * q[Q2];
    let t447 = q[U] * t446;
    let t448 = t2 * q[Q1];
    let t449 = t1 * t448;
    let t450 = 2.0 * t449;
    let t451 = t450 - t447;
    let t452 = t24 * t451;
    let t453 = t4 * t452;
    let t454 = p.m * t453;
    let t455 = q[U] * t454;
    let t456 = p.l * q[Q2];
    let t457 = 0.18181818181818182 * t456;
    let t458 = t457 - q[Q1];
    let t459 = t30 * t458;
    let t460 = p.rho_a * t459;
    let t461 = 0.05238095238095238 * t460;
    let t462 = t461 - t455;
    let t463 = qd[THETA] * t462;
    let t464 = q[U] * t24;
    let t465 = qd[U] * t464;
    let t466 = t1 * t465;
    let t467 = p.m * t466;
    let t468 = t463 + t467;
    let t469 = 2.0 * t468;
    let t470 = q[Q1] * t194;
    let t471 = q[Q2] * t150;
    let t472 = 0.5 * t471;
    let t473 = t472 - t470;
    let t474 = t24 * t473;
    let t475 = t0 * t474;
    let t476 = qd[U] * t475;
    let t477 = t2 * qd[THETA];
    let t478 = 0.05555555555555555 * t477;
    let t479 = t476 + t478;
    let t480 = t4 * t479;
    let t481 = p.m * t480;
    let t482 = 72.0 * t481;
    let t483 = t150 * t473;
    let t484 = t1 * t483;
    let t485 = qd[U] * t484;
    let t486 = qd[THETA] * t464;
    let t487 = 0.05555555555555555 * t486;
    let t488 = t485 + t487;
    let t489 = t1 * t488;
    let t490 = p.m * t489;
    let t491 = -36.0 * t490;
    let t492 = t189 - t185;
    let t493 = t0 * t492;
    let t494 = q[Q1] * t493;
    let t495 = t212 * t238;
    let t496 = 0.25 * t495;
    let t497 = t496 - t494;
    let t498 = t0 * t497;
    let t499 = qd[U] * t498;
    let t500 = qd[Q1] * t475;
    let t501 = qd[Q2] * t483;
    let t502 = 0.5 * t501;
    let t503 = t502 - t500;
    let t504 = t1 * t503;
    let t505 = 0.5 * t504;
    let t506 = t499 + t505;
    let t507 = t1 * t506;
    let t508 = p.m * t507;
    let t509 = -144.0 * t508;
    let t510 = t81 - t77;
    let t511 = t26 * t510;
    let t512 = q[Q1] * t511;
    let t513 = t4 * t159;
    let t514 = t238 * t513;
    let t515 = 0.3333333333333333 + t514;
    let t516 = q[U] * t515;
    let t517 = 0.25 * t516;
    let t518 = t517 - t512;
    let t519 = qd[THETA] * t518;
    let t520 = t44 * qd[Q1];
    let t521 = t24 * qd[Q2];
    let t522 = q[U] * t521;
    let t523 = 0.5 * t522;
    let t524 = t520 - t523;
    let t525 = t1 * t524;
    let t526 = 0.16666666666666666 * t525;
    let t527 = t519 + t526;
    let t528 = p.m * t527;
    let t529 = 24.0 * t528;
    let t530 = qd[U] * t24;
    let t531 = t4 * t530;
    let t532 = p.m * t531;
    let t533 = 1.5 * t532;
    let t534 = t417 - t533;
    let t535 = 8.0 * t534;
    let t536 = q[U] * t150;
    let t537 = qd[U] * t536;
    let t538 = t1 * t537;
    let t539 = p.m * t538;
    let t540 = 3.0 * t539;
    let t541 = t463 - t540;
    let t542 = -2.0 * t541;
    let t543 = qd[U] * t276;
    let t544 = qd[Q1] * t134;
    let t545 = q[U] * t196;
    let t546 = 0.5 * t545;
    let t547 = t544 - t546;
    let t548 = 0.5 * t547;
    let t549 = t543 - t548;
    let t550 = t1 * t549;
    let t551 = t519 - t550;
    let t552 = p.m * t551;
    let t553 = -24.0 * t552;
    let t554 = p.m * t518;
    let t555 = qd[U] * t554;
    let t556 = qd[Q1] * t416;
    let t557 = qd[Q2] * t462;
    let t558 = 0.25 * t557;
    let t559 = t558 - t556;
    let t560 = 0.3333333333333333 * t559;
    let t561 = t555 + t560;
    let t562 = -24.0 * t561;
    let t563 = t25 * qdd[U];
    let t564 = t0 * t563;
    let t565 = t26 * t564;
    let t566 = p.m * t565;
    let t567 = 12.0 * t566;
    let t568 = t393 * qdd[U];
    let t569 = t26 * t568;
    let t570 = p.m * t569;
    let t571 = -6.0 * t570;
    let t572 = q[Q2] * t64;
    let t573 = 0.5 * t572;
    let t574 = t573 - t253;
    let t575 = t0 * t574;
    let t576 = qdd[U] * t575;
    let t577 = t1 * t76;
    let t578 = t577 * qdd[Q1];
    let t579 = t1 * t80;
    let t580 = t579 * qdd[Q2];
    let t581 = t129 * qdd[THETA];
    let t582 = 0.6666666666666666 * t581;
    let t583 = t580 - t582;
    let t584 = 0.5 * t583;
    let t585 = t578 - t584;
    let t586 = 0.4 * t585;
    let t587 = t586 - t576;
    let t588 = t4 * t587;
    let t589 = p.m * t588;
    let t590 = 60.0 * t589;
    let t591 = t113 * qdd[U];
    let t592 = t26 * t591;
    let t593 = p.m * t592;
    let t594 = -6.0 * t593;
    let t595 = t159 * qdd[U];
    let t596 = q[U] * t595;
    let t597 = t4 * t596;
    let t598 = p.m * t597;
    let t599 = 3.0 * t598;
    let t600 = q[Q1] * t143;
    let t601 = q[Q2] * t147;
    let t602 = 0.5 * t601;
    let t603 = t602 - t600;
    let t604 = t1 * t603;
    let t605 = qdd[U] * t604;
    let t606 = t4 * t80;
    let t607 = qdd[Q1] * t606;
    let t608 = t1 * t159;
    let t609 = qdd[Q2] * t608;
    let t610 = t78 * qdd[THETA];
    let t611 = 0.6666666666666666 * t610;
    let t612 = t609 - t611;
    let t613 = q[U] * t612;
    let t614 = 0.5 * t613;
    let t615 = t614 - t607;
    let t616 = 0.4 * t615;
    let t617 = t605 + t616;
    let t618 = t1 * t617;
    let t619 = p.m * t618;
    let t620 = 30.0 * t619;
    let t621 = t475 * qdd[U];
    let t622 = t1 * t113;
    let t623 = qdd[Q2] * t622;
    let t624 = t623 - t611;
    let t625 = 0.5 * t624;
    let t626 = t578 - t625;
    let t627 = 0.16666666666666666 * t626;
    let t628 = t627 - t621;
    let t629 = t4 * t628;
    let t630 = p.m * t629;
    let t631 = 72.0 * t630;
    let t632 = t484 * qdd[U];
    let t633 = t4 * t393;
    let t634 = qdd[Q1] * t633;
    let t635 = t13 * qdd[THETA];
    let t636 = 0.6666666666666666 * t635;
    let t637 = t609 - t636;
    let t638 = q[U] * t637;
    let t639 = 0.5 * t638;
    let t640 = t639 - t634;
    let t641 = 0.16666666666666666 * t640;
    let t642 = t632 + t641;
    let t643 = t1 * t642;
    let t644 = p.m * t643;
    let t645 = 36.0 * t644;
    let t646 = t498 * qdd[U];
    let t647 = t1 * t575;
    let t648 = qdd[Q1] * t647;
    let t649 = qdd[Q2] * t604;
    let t650 = t276 * qdd[THETA];
    let t651 = 0.4 * t650;
    let t652 = t651 - t649;
    let t653 = 0.5 * t652;
    let t654 = t648 + t653;
    let t655 = 0.4166666666666667 * t654;
    let t656 = t655 - t646;
    let t657 = t1 * t656;
    let t658 = p.m * t657;
    let t659 = -144.0 * t658;
    let t660 = t416 * qdd[THETA];
    let t661 = t78 * qdd[U];
    let t662 = t4 * t661;
    let t663 = p.m * t662;
    let t664 = 0.5 * t663;
    let t665 = t664 - t660;
    let t666 = 8.0 * t665;
    let t667 = t462 * qdd[THETA];
    let t668 = t13 * qdd[U];
    let t669 = q[U] * t668;
    let t670 = t1 * t669;
    let t671 = p.m * t670;
    let t672 = t671 - t667;
    let t673 = -2.0 * t672;
    let t674 = t518 * qdd[THETA];
    let t675 = t276 * qdd[U];
    let t676 = t130 * qdd[Q1];
    let t677 = t78 * qdd[Q2];
    let t678 = q[U] * t677;
    let t679 = 0.5 * t678;
    let t680 = t676 - t679;
    let t681 = 0.6666666666666666 * t680;
    let t682 = t675 - t681;
    let t683 = t1 * t682;
    let t684 = 0.5 * t683;
    let t685 = t674 - t684;
    let t686 = p.m * t685;
    let t687 = 24.0 * t686;
    out.rhs_position[Q1][Q1] = t23;
    out.rhs_position[Q1][Q2] = t43;
    out.rhs_position[Q1][U] = t96;
    out.rhs_position[Q1][THETA] = t104;
    out.rhs_position[Q2][Q1] = t112;
    out.rhs_position[Q2][Q2] = t128;
    out.rhs_position[Q2][U] = t176;
    out.rhs_position[Q2][THETA] = t183;
    out.rhs_position[U][Q1] = t209;
    out.rhs_position[U][Q2] = t227;
    out.rhs_position[U][U] = t285;
    out.rhs_position[U][THETA] = t299;
    out.rhs_position[THETA][Q1] = t317;
    out.rhs_position[THETA][Q2] = t335;
    out.rhs_position[THETA][U] = t369;
    out.rhs_position[THETA][THETA] = t387;
    out.rhs_velocity[Q1][Q1] = t392;
    out.rhs_velocity[Q1][Q2] = t397;
    out.rhs_velocity[Q1][U] = t412;
    out.rhs_velocity[Q1][THETA] = t423;
    out.rhs_velocity[Q2][Q1] = t427;
    out.rhs_velocity[Q2][Q2] = t432;
    out.rhs_velocity[Q2][U] = t445;
    out.rhs_velocity[Q2][THETA] = t469;
    out.rhs_velocity[U][Q1] = t482;
    out.rhs_velocity[U][Q2] = t491;
    out.rhs_velocity[U][U] = t509;
    out.rhs_velocity[U][THETA] = t529;
    out.rhs_velocity[THETA][Q1] = t535;
    out.rhs_velocity[THETA][Q2] = t542;
    out.rhs_velocity[THETA][U] = t553;
    out.rhs_velocity[THETA][THETA] = t562;
    out.rhs_input[Q1][IN_TAU] = 0.0;
    out.rhs_input[Q1][IN_F] = 0.0;
    out.rhs_input[Q2][IN_TAU] = 0.0;
    out.rhs_input[Q2][IN_F] = 0.0;
    out.rhs_input[U][IN_TAU] = 0.0;
    out.rhs_input[U][IN_F] = 1.0;
    out.rhs_input[THETA][IN_TAU] = 1.0;
    out.rhs_input[THETA][IN_F] = 0.0;
    out.mass_position[Q1][Q1] = t567;
    out.mass_position[Q1][Q2] = t571;
    out.mass_position[Q1][U] = t590;
    out.mass_position[Q1][THETA] = 0.0;
    out.mass_position[Q2][Q1] = t594;
    out.mass_position[Q2][Q2] = t599;
    out.mass_position[Q2][U] = t620;
    out.mass_position[Q2][THETA] = 0.0;
    out.mass_position[U][Q1] = t631;
    out.mass_position[U][Q2] = t645;
    out.mass_position[U][U] = t659;
    out.mass_position[U][THETA] = 0.0;
    out.mass_position[THETA][Q1] = t666;
    out.mass_position[THETA][Q2] = t673;
    out.mass_position[THETA][U] = t687;
    out.mass_position[THETA][THETA] = 0.0;
}
/// The accelerations `qdd = M^-1 (r - K q)` at one state: M, r and a straight-line `L D L^T` solve for this model's size, skipping the 0 identically zero entries of M's upper triangle (376 operations: 93 adds, 276 multiplies, 5 divides, 2 calls, 6 entries of L). Returns the first pivot that is not positive, leaving `qdd` untouched, when M is not positive definite.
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
    let t23 = t0 * t12;
    let t24 = t23 * q[Q1];
    let t25 = 0.6666666666666666 - t1;
    let t26 = t25 * q[Q2];
    let t27 = 0.5 * t26;
    let t28 = t27 - t24;
    let t29 = t2 * t28;
    let t30 = t14 * t29;
    let t31 = p.m * t30;
    let t32 = -12.0 * t31;
    let t33 = t2 * t4;
    let t34 = p.m * t33;
    let t35 = q[U] * t34;
    let t36 = 0.175 * t19;
    let t37 = t35 + t36;
    let t38 = 2.0 * t37;
    let t39 = t12 * t12;
    let t40 = t4 * t39;
    let t41 = p.m * t40;
    let t42 = q[U] * q[U];
    let t43 = t41 * t42;
    let t44 = p.l * t18;
    let t45 = p.rho_a * t44;
    let t46 = 0.009523809523809525 * t45;
    let t47 = t43 + t46;
    let t48 = q[U] * t26;
    let t49 = t12 * q[Q1];
    let t50 = t1 * t49;
    let t51 = 2.0 * t50;
    let t52 = t51 - t48;
    let t53 = t12 * t52;
    let t54 = t4 * t53;
    let t55 = p.m * t54;
    let t56 = -3.0 * t55;
    let t57 = t1 * t12;
    let t58 = p.m * t57;
    let t59 = t42 * t58;
    let t60 = 0.05 * t45;
    let t61 = t59 + t60;
    let t62 = -t61;
    let t63 = t26 - t24;
    let t64 = t12 * t63;
    let t65 = t0 * t64;
    let t66 = t4 * t65;
    let t67 = q[Q1] * t66;
    let t68 = t25 * t25;
    let t69 = t4 * t68;
    let t70 = q[Q2] * q[Q2];
    let t71 = t69 * t70;
    let t72 = t71 + 0.1111111111111111;
    let t73 = 0.25 * t72;
    let t74 = t73 - t67;
    let t75 = p.m * t74;
    let t76 = 36.0 * t75;
    let t77 = 0.5 - t1;
    let t78 = q[Q2] * t77;
    let t79 = q[U] * t78;
    let t80 = 0.75 - t1;
    let t81 = q[Q1] * t80;
    let t82 = t1 * t81;
    let t83 = 2.0 * t82;
    let t84 = t83 - t79;
    let t85 = t1 * t84;
    let t86 = p.m * t85;
    let t87 = 2.0 * t86;
    let t88 = t10 * q[Q1];
    let t89 = t21 * q[Q2];
    let t90 = t89 - t88;
    let t91 = q[Q1] * t90;
    let t92 = t40 * t70;
    let t93 = 1.0 + t92;
    let t94 = p.m * t93;
    let t95 = t42 * t94;
    let t96 = t70 + 35.0;
    let t97 = t44 * t96;
    let t98 = p.rho_a * t97;
    let t99 = 0.009523809523809525 * t98;
    let t100 = t95 + t99;
    let t101 = 0.25 * t100;
    let t102 = t101 - t91;
    let t103 = 4.0 * t102;
    let t104 = t0 * t77;
    let t105 = q[Q1] * t104;
    let t106 = 0.3333333333333333 - t1;
    let t107 = q[Q2] * t106;
    let t108 = 0.5 * t107;
    let t109 = t108 - t105;
    let t110 = t0 * t109;
    let t111 = t110 * qd[U];
    let t112 = t1 * t23;
    let t113 = t112 * qd[Q1];
    let t114 = t1 * t25;
    let t115 = t114 * qd[Q2];
    let t116 = 0.3333333333333333 * qd[THETA];
    let t117 = t115 - t116;
    let t118 = 0.5 * t117;
    let t119 = t113 - t118;
    let t120 = t119 - t111;
    let t121 = t2 * t120;
    let t122 = t4 * t121;
    let t123 = p.m * t122;
    let t124 = qd[U] * t123;
    let t125 = 0.5 * t89;
    let t126 = t125 - t88;
    let t127 = qd[THETA] * qd[THETA];
    let t128 = t126 * t127;
    let t129 = t0 * t0;
    let t130 = t0 * t129;
    let t131 = p.ei * t130;
    let t132 = q[Q1] * t131;
    let t133 = p.ei * t129;
    let t134 = q[Q2] * t133;
    let t135 = 0.25 * t8;
    let t136 = t34 + t135;
    let t137 = cos(q[THETA]);
    let t138 = t136 * t137;
    let t139 = t138 * p.g;
    let t140 = 0.3333333333333333 * t139;
    let t141 = t140 - t134;
    let t142 = 0.5 * t141;
    let t143 = t132 + t142;
    let t144 = 3.0 * t143;
    let t145 = t128 + t144;
    let t146 = 0.16666666666666666 * t145;
    let t147 = t124 + t146;
    let t148 = -24.0 * t147;
    let t149 = t1 * t109;
    let t150 = qd[U] * t149;
    let t151 = t4 * t12;
    let t152 = qd[Q1] * t151;
    let t153 = q[U] * t117;
    let t154 = 0.5 * t153;
    let t155 = t154 - t152;
    let t156 = t150 + t155;
    let t157 = t12 * t156;
    let t158 = t1 * t157;
    let t159 = p.m * t158;
    let t160 = qd[U] * t159;
    let t161 = t12 * q[Q2];
    let t162 = q[U] * t161;
    let t163 = t2 * q[Q1];
    let t164 = t1 * t163;
    let t165 = 2.0 * t164;
    let t166 = t165 - t162;
    let t167 = t12 * t166;
    let t168 = t4 * t167;
    let t169 = p.m * t168;
    let t170 = q[U] * t169;
    let t171 = p.l * q[Q2];
    let t172 = 0.18181818181818182 * t171;
    let t173 = t172 - q[Q1];
    let t174 = t18 * t173;
    let t175 = p.rho_a * t174;
    let t176 = 0.05238095238095238 * t175;
    let t177 = t176 - t170;
    let t178 = t127 * t177;
    let t179 = t12 * t137;
    let t180 = p.g * t179;
    let t181 = t1 * t180;
    let t182 = p.m * t181;
    let t183 = q[U] * t182;
    let t184 = q[Q1] * t133;
    let t185 = t0 * p.ei;
    let t186 = q[Q2] * t185;
    let t187 = t137 * p.g;
    let t188 = t18 * t187;
    let t189 = p.rho_a * t188;
    let t190 = 0.020833333333333332 * t189;
    let t191 = t190 - t186;
    let t192 = 0.6666666666666666 * t191;
    let t193 = t184 + t192;
    let t194 = 6.0 * t193;
    let t195 = t183 + t194;
    let t196 = t178 + t195;
    let t197 = 0.08333333333333333 * t196;
    let t198 = t197 - t160;
    let t199 = 12.0 * t198;
    let t200 = t12 * t77;
    let t201 = t0 * t200;
    let t202 = q[Q1] * t201;
    let t203 = 1.25 - t1;
    let t204 = t1 * t203;
    let t205 = 0.3333333333333333 - t204;
    let t206 = q[Q2] * t205;
    let t207 = t206 - t202;
    let t208 = t0 * t207;
    let t209 = q[Q1] * t208;
    let t210 = t25 * t106;
    let t211 = t70 * t210;
    let t212 = 0.25 * t211;
    let t213 = t212 - t209;
    let t214 = t0 * t213;
    let t215 = qd[U] * t214;
    let t216 = t12 * t28;
    let t217 = t0 * t216;
    let t218 = qd[Q1] * t217;
    let t219 = t25 * t28;
    let t220 = qd[Q2] * t219;
    let t221 = 0.5 * t220;
    let t222 = t221 - t218;
    let t223 = t1 * t222;
    let t224 = t215 + t223;
    let t225 = t1 * t224;
    let t226 = p.m * t225;
    let t227 = qd[U] * t226;
    let t228 = t0 * t13;
    let t229 = q[Q1] * t228;
    let t230 = 1.3333333333333333 - t1;
    let t231 = t80 * t230;
    let t232 = q[Q2] * t231;
    let t233 = t232 - t229;
    let t234 = t14 * t233;
    let t235 = q[Q1] * t234;
    let t236 = t12 * t25;
    let t237 = t4 * t236;
    let t238 = t70 * t237;
    let t239 = 0.3333333333333333 + t238;
    let t240 = q[U] * t239;
    let t241 = 0.25 * t240;
    let t242 = t241 - t235;
    let t243 = qd[THETA] * t242;
    let t244 = t1 * t2;
    let t245 = qd[Q1] * t244;
    let t246 = t12 * qd[Q2];
    let t247 = q[U] * t246;
    let t248 = 0.5 * t247;
    let t249 = t245 - t248;
    let t250 = t1 * t249;
    let t251 = 0.3333333333333333 * t250;
    let t252 = t243 + t251;
    let t253 = p.m * t252;
    let t254 = qd[THETA] * t253;
    let t255 = t0 * t179;
    let t256 = t1 * t255;
    let t257 = q[Q1] * t256;
    let t258 = t25 * t137;
    let t259 = t1 * t258;
    let t260 = q[Q2] * t259;
    let t261 = sin(q[THETA]);
    let t262 = 0.3333333333333333 * t261;
    let t263 = t260 - t262;
    let t264 = 0.5 * t263;
    let t265 = t257 - t264;
    let t266 = p.g * t265;
    let t267 = p.m * t266;
    let t268 = 6.0 * t267;
    let t269 = t268 - inputs[IN_F];
    let t270 = 0.08333333333333333 * t269;
    let t271 = t270 - t254;
    let t272 = 0.16666666666666666 * t271;
    let t273 = t227 + t272;
    let t274 = -72.0 * t273;
    let t275 = p.m * t242;
    let t276 = qd[U] * t275;
    let t277 = qd[Q1] * t126;
    let t278 = qd[Q2] * t177;
    let t279 = 0.25 * t278;
    let t280 = t279 - t277;
    let t281 = 0.3333333333333333 * t280;
    let t282 = t276 + t281;
    let t283 = qd[THETA] * t282;
    let t284 = t109 * qd[U];
    let t285 = t57 * qd[Q1];
    let t286 = t25 * qd[Q2];
    let t287 = q[U] * t286;
    let t288 = 0.5 * t287;
    let t289 = t285 - t288;
    let t290 = t289 - t284;
    let t291 = t1 * t290;
    let t292 = p.m * t291;
    let t293 = qd[U] * t292;
    let t294 = t12 * t261;
    let t295 = t1 * t294;
    let t296 = q[Q2] * t295;
    let t297 = t137 + t296;
    let t298 = p.m * t297;
    let t299 = q[U] * t298;
    let t300 = t136 * t261;
    let t301 = q[Q1] * t300;
    let t302 = q[Q2] * t261;
    let t303 = 6.0 * t137;
    let t304 = t302 + t303;
    let t305 = t18 * t304;
    let t306 = p.rho_a * t305;
    let t307 = 0.041666666666666664 * t306;
    let t308 = t301 - t307;
    let t309 = 2.0 * t308;
    let t310 = t299 - t309;
    let t311 = p.g * t310;
    let t312 = t311 - inputs[IN_TAU];
    let t313 = 0.08333333333333333 * t312;
    let t314 = t293 + t313;
    let t315 = 0.5 * t314;
    let t316 = t283 + t315;
    let t317 = -24.0 * t316;
    let t318 = 1.0 / t11;
    let t319 = t22 * t318;
    let t320 = t32 * t318;
    let t321 = t38 * t318;
    let t322 = t22 * t319;
    let t323 = t47 - t322;
    let t324 = 1.0 / t323;
    let t325 = t22 * t320;
    let t326 = t56 - t325;
    let t327 = t324 * t326;
    let t328 = t22 * t321;
    let t329 = t62 - t328;
    let t330 = t324 * t329;
    let t331 = t32 * t320;
    let t332 = t76 - t331;
    let t333 = t326 * t327;
    let t334 = t332 - t333;
    let t335 = 1.0 / t334;
    let t336 = t32 * t321;
    let t337 = t87 - t336;
    let t338 = t326 * t330;
    let t339 = t337 - t338;
    let t340 = t335 * t339;
    let t341 = t38 * t321;
    let t342 = t103 - t341;
    let t343 = t329 * t330;
    let t344 = t342 - t343;
    let t345 = t339 * t340;
    let t346 = t344 - t345;
    let t347 = 1.0 / t346;
    let t348 = t148 * t319;
    let t349 = t199 - t348;
    let t350 = t148 * t320;
    let t351 = t274 - t350;
    let t352 = t327 * t349;
    let t353 = t351 - t352;
    let t354 = t148 * t321;
    let t355 = t317 - t354;
    let t356 = t330 * t349;
    let t357 = t355 - t356;
    let t358 = t340 * t353;
    let t359 = t357 - t358;
    let t360 = t347 * t359;
    let t361 = t335 * t353;
    let t362 = t340 * t360;
    let t363 = t361 - t362;
    let t364 = t324 * t349;
    let t365 = t327 * t363;
    let t366 = t364 - t365;
    let t367 = t330 * t360;
    let t368 = t366 - t367;
    let t369 = t148 * t318;
    let t370 = t319 * t368;
    let t371 = t369 - t370;
    let t372 = t320 * t363;
    let t373 = t371 - t372;
    let t374 = t321 * t360;
    let t375 = t373 - t374;
    if !(t11 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: Q1,
            value: t11,
        });
    }
    if !(t323 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: Q2,
            value: t323,
        });
    }
    if !(t334 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: U,
            value: t334,
        });
    }
    if !(t346 > 0.0) {
        return ::core::result::Result::Err(::flexlink_kernel_api::NotPositiveDefinite {
            pivot: THETA,
            value: t346,
        });
    }
    qdd[Q1] = t375;
    qdd[Q2] = t368;
    qdd[U] = t363;
    qdd[THETA] = t360;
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
