// @generated from model/beam_particle_seed.flex by flexlink generate; do not edit.
// eval: 28 outputs, 307 temporaries, 72 adds, 232 multiplies, 1 divides, 2 calls
// mass_and_rhs: 14 outputs, 247 temporaries, 58 adds, 186 multiplies, 1 divides, 2 calls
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
/// Evaluates M, K, r, T, V and the outputs at one state, sharing every temporary (307 operations: 72 adds, 232 multiplies, 1 divides, 2 calls).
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
    let t109 = t29 * q[Q2];
    let t110 = q[U] * t109;
    let t111 = t13 * q[Q1];
    let t112 = t1 * t111;
    let t113 = 2.0 * t112;
    let t114 = t113 - t110;
    let t115 = t4 * t114;
    let t116 = p.m * t115;
    let t117 = q[U] * t116;
    let t118 = p.l * q[Q2];
    let t119 = 0.18181818181818182 * t118;
    let t120 = t119 - q[Q1];
    let t121 = t18 * t120;
    let t122 = p.rho_a * t121;
    let t123 = 0.05238095238095238 * t122;
    let t124 = t123 - t117;
    let t125 = qd[THETA] * t124;
    let t126 = 0.8 - t1;
    let t127 = qd[U] * t126;
    let t128 = q[U] * t127;
    let t129 = t1 * t128;
    let t130 = p.m * t129;
    let t131 = 5.0 * t130;
    let t132 = t125 + t131;
    let t133 = qd[THETA] * t132;
    let t134 = t1 * t92;
    let t135 = qd[Q1] * t134;
    let t136 = 0.6666666666666666 - t1;
    let t137 = t12 * t136;
    let t138 = qd[Q2] * t137;
    let t139 = q[U] * t138;
    let t140 = 0.5 * t139;
    let t141 = t135 - t140;
    let t142 = t4 * t141;
    let t143 = p.m * t142;
    let t144 = qd[U] * t143;
    let t145 = q[U] * t39;
    let t146 = 0.08333333333333333 * t19;
    let t147 = t145 + t146;
    let t148 = t101 * t147;
    let t149 = p.g * t148;
    let t150 = 0.08333333333333333 * t149;
    let t151 = t144 + t150;
    let t152 = 12.0 * t151;
    let t153 = t133 + t152;
    let t154 = q[Q1] * t88;
    let t155 = q[Q2] * t92;
    let t156 = t155 - t154;
    let t157 = t14 * t156;
    let t158 = q[Q1] * t157;
    let t159 = t4 * t137;
    let t160 = t57 * t159;
    let t161 = t160 + 0.3333333333333333;
    let t162 = q[U] * t161;
    let t163 = 0.25 * t162;
    let t164 = t163 - t158;
    let t165 = qd[THETA] * t164;
    let t166 = t1 * t81;
    let t167 = qd[Q1] * t166;
    let t168 = qd[Q2] * t126;
    let t169 = q[U] * t168;
    let t170 = 0.5 * t169;
    let t171 = t167 - t170;
    let t172 = t1 * t171;
    let t173 = 0.8333333333333334 * t172;
    let t174 = t165 + t173;
    let t175 = p.m * t174;
    let t176 = qd[THETA] * t175;
    let t177 = t93 - t89;
    let t178 = t14 * t177;
    let t179 = p.m * t178;
    let t180 = qd[Q1] * t179;
    let t181 = q[U] * t137;
    let t182 = t4 * t181;
    let t183 = p.m * t182;
    let t184 = qd[Q2] * qd[Q2];
    let t185 = t183 * t184;
    let t186 = t12 * t101;
    let t187 = t0 * t186;
    let t188 = t1 * t187;
    let t189 = q[Q1] * t188;
    let t190 = t101 * t136;
    let t191 = t1 * t190;
    let t192 = q[Q2] * t191;
    let t193 = sin(q[THETA]);
    let t194 = 0.3333333333333333 * t193;
    let t195 = t192 - t194;
    let t196 = 0.5 * t195;
    let t197 = t189 - t196;
    let t198 = p.g * t197;
    let t199 = p.m * t198;
    let t200 = 6.0 * t199;
    let t201 = t200 - inputs[IN_F];
    let t202 = 0.3333333333333333 * t201;
    let t203 = t202 - t185;
    let t204 = 0.25 * t203;
    let t205 = t180 + t204;
    let t206 = t205 - t176;
    let t207 = -12.0 * t206;
    let t208 = p.m * t164;
    let t209 = qd[U] * t208;
    let t210 = t79 * qd[Q1];
    let t211 = qd[Q2] * t124;
    let t212 = 0.25 * t211;
    let t213 = t212 - t210;
    let t214 = 0.3333333333333333 * t213;
    let t215 = t209 + t214;
    let t216 = qd[THETA] * t215;
    let t217 = t0 * t12;
    let t218 = q[Q1] * t217;
    let t219 = q[Q2] * t136;
    let t220 = 0.5 * t219;
    let t221 = t220 - t218;
    let t222 = qd[U] * t221;
    let t223 = t38 * qd[Q1];
    let t224 = qd[Q2] * t136;
    let t225 = q[U] * t224;
    let t226 = 0.5 * t225;
    let t227 = t223 - t226;
    let t228 = t222 + t227;
    let t229 = t1 * t228;
    let t230 = p.m * t229;
    let t231 = qd[U] * t230;
    let t232 = t12 * t193;
    let t233 = t1 * t232;
    let t234 = q[Q2] * t233;
    let t235 = t101 + t234;
    let t236 = p.m * t235;
    let t237 = q[U] * t236;
    let t238 = t100 * t193;
    let t239 = q[Q1] * t238;
    let t240 = q[Q2] * t193;
    let t241 = 6.0 * t101;
    let t242 = t240 + t241;
    let t243 = t18 * t242;
    let t244 = p.rho_a * t243;
    let t245 = 0.041666666666666664 * t244;
    let t246 = t239 - t245;
    let t247 = 2.0 * t246;
    let t248 = t237 - t247;
    let t249 = p.g * t248;
    let t250 = t249 - inputs[IN_TAU];
    let t251 = 0.16666666666666666 * t250;
    let t252 = t231 + t251;
    let t253 = 0.25 * t252;
    let t254 = t216 + t253;
    let t255 = -24.0 * t254;
    let t256 = t68 * qd[THETA];
    let t257 = t51 * qd[U];
    let t258 = t27 * qd[Q1];
    let t259 = t42 * qd[Q2];
    let t260 = 0.5 * t259;
    let t261 = t260 - t258;
    let t262 = 2.0 * t261;
    let t263 = t257 + t262;
    let t264 = 0.5 * t263;
    let t265 = t256 - t264;
    let t266 = qd[THETA] * t265;
    let t267 = t10 * qd[Q1];
    let t268 = t21 * qd[Q2];
    let t269 = t268 - t267;
    let t270 = qd[Q1] * t269;
    let t271 = t37 * t184;
    let t272 = qd[U] * qd[U];
    let t273 = p.m * t272;
    let t274 = t271 + t273;
    let t275 = 0.25 * t274;
    let t276 = t275 - t270;
    let t277 = t266 + t276;
    let t278 = 2.0 * t277;
    let t279 = q[Q1] * t72;
    let t280 = q[Q2] * t74;
    let t281 = 0.3333333333333333 * t103;
    let t282 = t281 - t280;
    let t283 = t279 + t282;
    let t284 = q[Q1] * t283;
    let t285 = p.g * t186;
    let t286 = t1 * t285;
    let t287 = p.m * t286;
    let t288 = q[U] * t287;
    let t289 = q[Q2] * t76;
    let t290 = t101 * p.g;
    let t291 = t18 * t290;
    let t292 = p.rho_a * t291;
    let t293 = 0.041666666666666664 * t292;
    let t294 = t293 - t289;
    let t295 = 2.0 * t294;
    let t296 = t288 + t295;
    let t297 = q[Q2] * t296;
    let t298 = q[U] * p.m;
    let t299 = 0.5 * t19;
    let t300 = t298 + t299;
    let t301 = t193 * t300;
    let t302 = p.g * t301;
    let t303 = t297 - t302;
    let t304 = 0.16666666666666666 * t303;
    let t305 = t304 - t284;
    let t306 = -6.0 * t305;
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
    out.rhs[Q2] = t153;
    out.rhs[U] = t207;
    out.rhs[THETA] = t255;
    out.kinetic = t278;
    out.potential = t306;
    out.outputs[OUT_TIP_DEFLECTION] = q[Q1];
    out.outputs[OUT_PARTICLE_DEFLECTION] = t50;
}
/// Evaluates M(q) and r(q, q', inputs) alone, what a time step needs besides the constant K (247 operations: 58 adds, 186 multiplies, 1 divides, 2 calls).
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
    let t101 = t29 * q[Q2];
    let t102 = q[U] * t101;
    let t103 = t13 * q[Q1];
    let t104 = t1 * t103;
    let t105 = 2.0 * t104;
    let t106 = t105 - t102;
    let t107 = t4 * t106;
    let t108 = p.m * t107;
    let t109 = q[U] * t108;
    let t110 = p.l * q[Q2];
    let t111 = 0.18181818181818182 * t110;
    let t112 = t111 - q[Q1];
    let t113 = t18 * t112;
    let t114 = p.rho_a * t113;
    let t115 = 0.05238095238095238 * t114;
    let t116 = t115 - t109;
    let t117 = qd[THETA] * t116;
    let t118 = 0.8 - t1;
    let t119 = qd[U] * t118;
    let t120 = q[U] * t119;
    let t121 = t1 * t120;
    let t122 = p.m * t121;
    let t123 = 5.0 * t122;
    let t124 = t117 + t123;
    let t125 = qd[THETA] * t124;
    let t126 = t1 * t84;
    let t127 = qd[Q1] * t126;
    let t128 = 0.6666666666666666 - t1;
    let t129 = t12 * t128;
    let t130 = qd[Q2] * t129;
    let t131 = q[U] * t130;
    let t132 = 0.5 * t131;
    let t133 = t127 - t132;
    let t134 = t4 * t133;
    let t135 = p.m * t134;
    let t136 = qd[U] * t135;
    let t137 = q[U] * t39;
    let t138 = 0.08333333333333333 * t19;
    let t139 = t137 + t138;
    let t140 = t93 * t139;
    let t141 = p.g * t140;
    let t142 = 0.08333333333333333 * t141;
    let t143 = t136 + t142;
    let t144 = 12.0 * t143;
    let t145 = t125 + t144;
    let t146 = q[Q1] * t80;
    let t147 = q[Q2] * t84;
    let t148 = t147 - t146;
    let t149 = t14 * t148;
    let t150 = q[Q1] * t149;
    let t151 = t4 * t129;
    let t152 = t57 * t151;
    let t153 = t152 + 0.3333333333333333;
    let t154 = q[U] * t153;
    let t155 = 0.25 * t154;
    let t156 = t155 - t150;
    let t157 = qd[THETA] * t156;
    let t158 = t1 * t73;
    let t159 = qd[Q1] * t158;
    let t160 = qd[Q2] * t118;
    let t161 = q[U] * t160;
    let t162 = 0.5 * t161;
    let t163 = t159 - t162;
    let t164 = t1 * t163;
    let t165 = 0.8333333333333334 * t164;
    let t166 = t157 + t165;
    let t167 = p.m * t166;
    let t168 = qd[THETA] * t167;
    let t169 = t85 - t81;
    let t170 = t14 * t169;
    let t171 = p.m * t170;
    let t172 = qd[Q1] * t171;
    let t173 = q[U] * t129;
    let t174 = t4 * t173;
    let t175 = p.m * t174;
    let t176 = qd[Q2] * qd[Q2];
    let t177 = t175 * t176;
    let t178 = t0 * t12;
    let t179 = t93 * t178;
    let t180 = t1 * t179;
    let t181 = q[Q1] * t180;
    let t182 = t93 * t128;
    let t183 = t1 * t182;
    let t184 = q[Q2] * t183;
    let t185 = sin(q[THETA]);
    let t186 = 0.3333333333333333 * t185;
    let t187 = t184 - t186;
    let t188 = 0.5 * t187;
    let t189 = t181 - t188;
    let t190 = p.g * t189;
    let t191 = p.m * t190;
    let t192 = 6.0 * t191;
    let t193 = t192 - inputs[IN_F];
    let t194 = 0.3333333333333333 * t193;
    let t195 = t194 - t177;
    let t196 = 0.25 * t195;
    let t197 = t172 + t196;
    let t198 = t197 - t168;
    let t199 = -12.0 * t198;
    let t200 = p.m * t156;
    let t201 = qd[U] * t200;
    let t202 = t71 * qd[Q1];
    let t203 = qd[Q2] * t116;
    let t204 = 0.25 * t203;
    let t205 = t204 - t202;
    let t206 = 0.3333333333333333 * t205;
    let t207 = t201 + t206;
    let t208 = qd[THETA] * t207;
    let t209 = q[Q1] * t178;
    let t210 = q[Q2] * t128;
    let t211 = 0.5 * t210;
    let t212 = t211 - t209;
    let t213 = qd[U] * t212;
    let t214 = t38 * qd[Q1];
    let t215 = qd[Q2] * t128;
    let t216 = q[U] * t215;
    let t217 = 0.5 * t216;
    let t218 = t214 - t217;
    let t219 = t213 + t218;
    let t220 = t1 * t219;
    let t221 = p.m * t220;
    let t222 = qd[U] * t221;
    let t223 = t12 * t185;
    let t224 = t1 * t223;
    let t225 = q[Q2] * t224;
    let t226 = t93 + t225;
    let t227 = p.m * t226;
    let t228 = q[U] * t227;
    let t229 = t92 * t185;
    let t230 = q[Q1] * t229;
    let t231 = q[Q2] * t185;
    let t232 = 6.0 * t93;
    let t233 = t231 + t232;
    let t234 = t18 * t233;
    let t235 = p.rho_a * t234;
    let t236 = 0.041666666666666664 * t235;
    let t237 = t230 - t236;
    let t238 = 2.0 * t237;
    let t239 = t228 - t238;
    let t240 = p.g * t239;
    let t241 = t240 - inputs[IN_TAU];
    let t242 = 0.16666666666666666 * t241;
    let t243 = t222 + t242;
    let t244 = 0.25 * t243;
    let t245 = t208 + t244;
    let t246 = -24.0 * t245;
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
    rhs[Q2] = t145;
    rhs[U] = t199;
    rhs[THETA] = t246;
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
    fn element_of(p: &Params, q: &[f64; N]) -> ::core::option::Option<usize> {
        element_of(p, q)
    }
    fn mesh_bounds(p: &Params) -> (f64, f64) {
        let nodes = mesh_nodes(p);
        (nodes[0], nodes[ELEMENTS])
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
