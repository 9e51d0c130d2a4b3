// @generated from model/beam_particle_8.flex by flexlink generate; do not edit.
// eval: 7 outputs, 25 temporaries, 6 adds, 17 multiplies, 0 divides, 2 calls
// mass_and_rhs: 4 outputs, 18 temporaries, 5 adds, 11 multiplies, 0 divides, 2 calls
// mass_matrix: 2 outputs, 2 temporaries, 0 adds, 2 multiplies, 0 divides, 0 calls
// eval_element: 50 outputs, 239 temporaries, 65 adds, 171 multiplies, 1 divides, 2 calls
// mass_and_rhs_element: 27 outputs, 148 temporaries, 38 adds, 108 multiplies, 0 divides, 2 calls
// mass_matrix_element: 21 outputs, 66 temporaries, 16 adds, 50 multiplies, 0 divides, 0 calls
// eval_particle: 50 outputs, 570 temporaries, 132 adds, 435 multiplies, 1 divides, 2 calls
// mass_and_rhs_particle: 27 outputs, 514 temporaries, 118 adds, 393 multiplies, 1 divides, 2 calls
// mass_matrix_particle: 21 outputs, 186 temporaries, 29 adds, 156 multiplies, 1 divides, 0 calls
// Kernels of the model `beam_particle_8`.
//
// Rotating flexible beam of eight cubic Hermite elements carrying a sliding particle (exact
// kinematics).
//
// The beam is clamped at the hub; `q(2k-1)` and `q(2k)` are the deflection and slope of node
// `k`, counted from the hub, so `q15` is the tip deflection. The hub angle `theta` is measured
// from the horizontal and gravity points along the inertial -y axis. A beam point sits at
// `P(x) = R(theta) [x, w(x, t)]`; the particle of mass `m` sits at `P(u)` with `u` a free
// coordinate, so its velocity includes the convective term `w'(u) u'` of sliding along the
// deformed beam. Its terms depend on the element that holds `u`; `u` must stay in `[0, l]`.

/// Parameters of the model `beam_particle_8`.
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
pub const N: usize = 18;
/// Number of parameters.
pub const NP: usize = 5;
/// Number of inputs.
pub const NU: usize = 2;
/// Number of named outputs.
pub const NO: usize = 1;
/// Index of coordinate `q1`: deflection of node 1 of `w`, in `m`.
pub const Q1: usize = 0;
/// Index of coordinate `q2`: slope of node 1 of `w`, in `rad`.
pub const Q2: usize = 1;
/// Index of coordinate `q3`: deflection of node 2 of `w`, in `m`.
pub const Q3: usize = 2;
/// Index of coordinate `q4`: slope of node 2 of `w`, in `rad`.
pub const Q4: usize = 3;
/// Index of coordinate `q5`: deflection of node 3 of `w`, in `m`.
pub const Q5: usize = 4;
/// Index of coordinate `q6`: slope of node 3 of `w`, in `rad`.
pub const Q6: usize = 5;
/// Index of coordinate `q7`: deflection of node 4 of `w`, in `m`.
pub const Q7: usize = 6;
/// Index of coordinate `q8`: slope of node 4 of `w`, in `rad`.
pub const Q8: usize = 7;
/// Index of coordinate `q9`: deflection of node 5 of `w`, in `m`.
pub const Q9: usize = 8;
/// Index of coordinate `q10`: slope of node 5 of `w`, in `rad`.
pub const Q10: usize = 9;
/// Index of coordinate `q11`: deflection of node 6 of `w`, in `m`.
pub const Q11: usize = 10;
/// Index of coordinate `q12`: slope of node 6 of `w`, in `rad`.
pub const Q12: usize = 11;
/// Index of coordinate `q13`: deflection of node 7 of `w`, in `m`.
pub const Q13: usize = 12;
/// Index of coordinate `q14`: slope of node 7 of `w`, in `rad`.
pub const Q14: usize = 13;
/// Index of coordinate `q15`: deflection of node 8 of `w`, in `m`.
pub const Q15: usize = 14;
/// Index of coordinate `q16`: slope of node 8 of `w`, in `rad`.
pub const Q16: usize = 15;
/// Index of coordinate `u`: Particle position along the beam, from the hub, in `m`.
pub const U: usize = 16;
/// Index of coordinate `theta`: Hub angle from the horizontal, in `rad`.
pub const THETA: usize = 17;
/// Index of input `tau`: Hub torque, in `N m`. It acts on `theta`.
pub const IN_TAU: usize = 0;
/// Index of input `f`: Axial force between beam and particle, in `N`. It acts on `u`.
pub const IN_F: usize = 1;
/// Index of output `tip_deflection`: Tip deflection in the rotating frame, in `m`.
pub const OUT_TIP_DEFLECTION: usize = 0;
/// Number of mesh elements.
pub const ELEMENTS: usize = 8;
/// The coordinate that selects the mesh element whose particle terms apply.
pub const ELEMENT_COORDINATE: Option<usize> = Some(U);
/// Coordinates of one element: deflection and slope of its two nodes, then the
/// model's coordinates that are not the field's ([`ELEMENT_OTHERS`]).
pub const NE: usize = 6;
/// The model index of the field's first coordinate; node `k` (from 1) has its
/// deflection at `FIELD_START + 2 (k - 1)` and its slope next to it.
pub const FIELD_START: usize = Q1;
/// The model indices of the element coordinates after the four of the field.
pub const ELEMENT_OTHERS: [usize; 2] = [U, THETA];
/// The mesh nodes, increasing: element `e` spans `nodes[e] ..= nodes[e + 1]`.
#[allow(clippy::approx_constant, clippy::excessive_precision)]
pub fn mesh_nodes(p: &Params) -> [f64; ELEMENTS + 1] {
    let (lower, span) = (0.0, p.l);
    let mut nodes = [0.0; ELEMENTS + 1];
    for (k, x) in nodes.iter_mut().enumerate() {
        *x = lower + (k as f64 / ELEMENTS as f64) * span;
    }
    nodes
}
/// The element length.
#[allow(clippy::approx_constant, clippy::excessive_precision)]
pub fn element_length(p: &Params) -> f64 {
    (1.0 / ELEMENTS as f64) * p.l
}
/// The model coordinate of coordinate `i` of element `e`; `None` at the clamped node 0.
pub const fn element_dof(e: usize, i: usize) -> Option<usize> {
    if i < 4 {
        let node = e + i / 2;
        if node == 0 { None } else { Some(FIELD_START + 2 * (node - 1) + i % 2) }
    } else if i - 4 < ELEMENT_OTHERS.len() {
        Some(ELEMENT_OTHERS[i - 4])
    } else {
        None
    }
}
/// The coordinates and velocities of element `e` (zero at the clamped node).
pub fn element_state(q: &[f64; N], qd: &[f64; N], e: usize) -> ([f64; NE], [f64; NE]) {
    let (mut qe, mut qde) = ([0.0; NE], [0.0; NE]);
    for i in 0..NE {
        if let Some(g) = element_dof(e, i) {
            qe[i] = q[g];
            qde[i] = qd[g];
        }
    }
    (qe, qde)
}
/// One element's terms in its own coordinates.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ElementTerms {
    /// Element mass matrix, symmetric.
    pub mass: [[f64; NE]; NE],
    /// Element stiffness.
    pub stiffness: [[f64; NE]; NE],
    /// Element right-hand side.
    pub rhs: [f64; NE],
    /// Element kinetic energy.
    pub kinetic: f64,
    /// Element potential energy.
    pub potential: f64,
}
impl ElementTerms {
    /// All zeros, a buffer to add the terms of one element into.
    pub const ZERO: ElementTerms = ElementTerms {
        mass: [[0.0; NE]; NE],
        stiffness: [[0.0; NE]; NE],
        rhs: [0.0; NE],
        kinetic: 0.0,
        potential: 0.0,
    };
}
/// The element that holds the selecting coordinate (the lower one at a shared node), or
/// `None` outside the mesh, where the kernels extrapolate with the end element.
pub fn element_of(p: &Params, q: &[f64; N]) -> Option<usize> {
    let nodes = mesh_nodes(p);
    let x = q[U];
    if x >= nodes[0] && x <= nodes[ELEMENTS] { Some(locate(&nodes, x)) } else { None }
}
/// The element of `x` by the nodes it passes; the end elements outside the mesh.
fn locate(nodes: &[f64; ELEMENTS + 1], x: f64) -> usize {
    nodes[1..ELEMENTS].iter().take_while(|b| x > **b).count()
}
/// Coordinate names in index order; velocities are `<name>_dot`.
pub const COORDINATES: [&str; N] = [
    "q1",
    "q2",
    "q3",
    "q4",
    "q5",
    "q6",
    "q7",
    "q8",
    "q9",
    "q10",
    "q11",
    "q12",
    "q13",
    "q14",
    "q15",
    "q16",
    "u",
    "theta",
];
/// Parameter names in [`Params::from_array`] order.
pub const PARAMETERS: [&str; NP] = ["rho_a", "ei", "l", "m", "g"];
/// Input names in index order.
pub const INPUTS: [&str; NU] = ["tau", "f"];
/// Output names in index order.
pub const OUTPUTS: [&str; NO] = ["tip_deflection"];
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
/// The element's terms of `eval` on one element from `x_e` to `x_e + h_e`, added to `out` (239 operations: 65 adds, 171 multiplies, 1 divides, 2 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn eval_element(
    p: &Params,
    x_e: f64,
    h_e: f64,
    qe: &[f64; NE],
    qde: &[f64; NE],
    out: &mut ElementTerms,
) {
    let t0 = h_e * p.rho_a;
    let t1 = 0.37142857142857144 * t0;
    let t2 = h_e * h_e;
    let t3 = p.rho_a * t2;
    let t4 = 0.05238095238095238 * t3;
    let t5 = 0.12857142857142856 * t0;
    let t6 = -0.030952380952380953 * t3;
    let t7 = 3.3333333333333335 * x_e;
    let t8 = h_e + t7;
    let t9 = h_e * t8;
    let t10 = p.rho_a * t9;
    let t11 = 0.15 * t10;
    let t12 = h_e * t2;
    let t13 = p.rho_a * t12;
    let t14 = 0.009523809523809525 * t13;
    let t15 = 0.030952380952380953 * t3;
    let t16 = -0.007142857142857143 * t13;
    let t17 = 2.5 * x_e;
    let t18 = h_e + t17;
    let t19 = t2 * t18;
    let t20 = p.rho_a * t19;
    let t21 = 0.03333333333333333 * t20;
    let t22 = -0.05238095238095238 * t3;
    let t23 = 1.4285714285714286 * x_e;
    let t24 = h_e + t23;
    let t25 = h_e * t24;
    let t26 = p.rho_a * t25;
    let t27 = 0.35 * t26;
    let t28 = 1.6666666666666667 * x_e;
    let t29 = h_e + t28;
    let t30 = t2 * t29;
    let t31 = p.rho_a * t30;
    let t32 = -0.05 * t31;
    let t33 = 1.5 * qe[3];
    let t34 = qe[1] - t33;
    let t35 = qe[1] * t34;
    let t36 = qe[3] * qe[3];
    let t37 = t36 + 35.0;
    let t38 = t35 + t37;
    let t39 = h_e * t38;
    let t40 = 0.5909090909090909 * qe[3];
    let t41 = qe[1] - t40;
    let t42 = t41 * qe[0];
    let t43 = 1.6923076923076923 * qe[3];
    let t44 = qe[1] - t43;
    let t45 = t44 * qe[2];
    let t46 = 0.5909090909090909 * t45;
    let t47 = t42 + t46;
    let t48 = 0.10476190476190476 * t47;
    let t49 = x_e + t48;
    let t50 = 105.0 * t49;
    let t51 = t39 + t50;
    let t52 = h_e * t51;
    let t53 = x_e * x_e;
    let t54 = 0.6923076923076923 * qe[2];
    let t55 = qe[0] + t54;
    let t56 = qe[0] * t55;
    let t57 = qe[2] * qe[2];
    let t58 = t56 + t57;
    let t59 = 0.37142857142857144 * t58;
    let t60 = t53 + t59;
    let t61 = 105.0 * t60;
    let t62 = t52 + t61;
    let t63 = h_e * t62;
    let t64 = p.rho_a * t63;
    let t65 = 0.009523809523809525 * t64;
    let t66 = 1.0 / h_e;
    let t67 = p.ei * t66;
    let t68 = t66 * t66;
    let t69 = t67 * t68;
    let t70 = 12.0 * t69;
    let t71 = t66 * t67;
    let t72 = 6.0 * t71;
    let t73 = -12.0 * t69;
    let t74 = 4.0 * t67;
    let t75 = -6.0 * t71;
    let t76 = 2.0 * t67;
    let t77 = h_e * t41;
    let t78 = 0.34615384615384615 * qe[2];
    let t79 = qe[0] + t78;
    let t80 = 7.090909090909091 * t79;
    let t81 = t77 + t80;
    let t82 = qde[5] * qde[5];
    let t83 = t81 * t82;
    let t84 = cos(qe[5]);
    let t85 = t84 * p.g;
    let t86 = 9.545454545454545 * t85;
    let t87 = t83 - t86;
    let t88 = h_e * t87;
    let t89 = p.rho_a * t88;
    let t90 = 0.05238095238095238 * t89;
    let t91 = 0.75 * qe[3];
    let t92 = qe[1] - t91;
    let t93 = h_e * t92;
    let t94 = 0.5909090909090909 * qe[2];
    let t95 = qe[0] + t94;
    let t96 = 5.5 * t95;
    let t97 = t93 + t96;
    let t98 = t82 * t97;
    let t99 = 8.75 * t85;
    let t100 = t98 - t99;
    let t101 = t2 * t100;
    let t102 = p.rho_a * t101;
    let t103 = 0.009523809523809525 * t102;
    let t104 = h_e * t44;
    let t105 = 2.888888888888889 * qe[2];
    let t106 = qe[0] + t105;
    let t107 = 4.153846153846154 * t106;
    let t108 = t104 + t107;
    let t109 = t82 * t108;
    let t110 = 16.153846153846153 * t85;
    let t111 = t109 - t110;
    let t112 = h_e * t111;
    let t113 = p.rho_a * t112;
    let t114 = 0.030952380952380953 * t113;
    let t115 = 1.3333333333333333 * qe[3];
    let t116 = qe[1] - t115;
    let t117 = h_e * t116;
    let t118 = 1.6923076923076923 * qe[2];
    let t119 = qe[0] + t118;
    let t120 = 4.333333333333333 * t119;
    let t121 = t117 + t120;
    let t122 = t82 * t121;
    let t123 = 11.666666666666666 * t85;
    let t124 = t122 - t123;
    let t125 = t2 * t124;
    let t126 = p.rho_a * t125;
    let t127 = -0.007142857142857143 * t126;
    let t128 = t81 * qde[0];
    let t129 = t108 * qde[2];
    let t130 = t97 * qde[1];
    let t131 = t121 * qde[3];
    let t132 = 0.75 * t131;
    let t133 = t130 - t132;
    let t134 = h_e * t133;
    let t135 = 0.3076923076923077 * t134;
    let t136 = t129 + t135;
    let t137 = 0.5909090909090909 * t136;
    let t138 = t128 + t137;
    let t139 = qde[5] * t138;
    let t140 = sin(qe[5]);
    let t141 = qe[1] * t140;
    let t142 = qe[3] * t140;
    let t143 = 6.0 * t84;
    let t144 = t142 + t143;
    let t145 = t141 - t144;
    let t146 = h_e * t145;
    let t147 = x_e * t84;
    let t148 = qe[0] + qe[2];
    let t149 = t140 * t148;
    let t150 = 0.5 * t149;
    let t151 = t147 - t150;
    let t152 = 12.0 * t151;
    let t153 = t146 - t152;
    let t154 = p.g * t153;
    let t155 = 0.7954545454545454 * t154;
    let t156 = t139 - t155;
    let t157 = h_e * t156;
    let t158 = p.rho_a * t157;
    let t159 = -0.10476190476190476 * t158;
    let t160 = t62 * qde[5];
    let t161 = t8 * qde[0];
    let t162 = t24 * qde[2];
    let t163 = t18 * qde[1];
    let t164 = t29 * qde[3];
    let t165 = 1.5 * t164;
    let t166 = t163 - t165;
    let t167 = h_e * t166;
    let t168 = 0.09523809523809523 * t167;
    let t169 = t162 + t168;
    let t170 = 2.3333333333333335 * t169;
    let t171 = t161 + t170;
    let t172 = 31.5 * t171;
    let t173 = t160 + t172;
    let t174 = qde[5] * t173;
    let t175 = 0.5909090909090909 * qde[3];
    let t176 = qde[1] - t175;
    let t177 = h_e * t176;
    let t178 = 0.4074074074074074 * t177;
    let t179 = qde[2] + t178;
    let t180 = 0.6923076923076923 * t179;
    let t181 = qde[0] + t180;
    let t182 = qde[0] * t181;
    let t183 = 1.6923076923076923 * qde[3];
    let t184 = qde[1] - t183;
    let t185 = h_e * t184;
    let t186 = 0.16666666666666666 * t185;
    let t187 = qde[2] + t186;
    let t188 = qde[2] * t187;
    let t189 = 1.5 * qde[3];
    let t190 = qde[1] - t189;
    let t191 = qde[1] * t190;
    let t192 = qde[3] * qde[3];
    let t193 = t191 + t192;
    let t194 = t2 * t193;
    let t195 = 0.02564102564102564 * t194;
    let t196 = t188 + t195;
    let t197 = t182 + t196;
    let t198 = 39.0 * t197;
    let t199 = t174 + t198;
    let t200 = h_e * t199;
    let t201 = p.rho_a * t200;
    let t202 = 0.004761904761904762 * t201;
    let t203 = qe[1] * t84;
    let t204 = qe[3] * t84;
    let t205 = 6.0 * t140;
    let t206 = t204 - t205;
    let t207 = t203 - t206;
    let t208 = h_e * t207;
    let t209 = x_e * t140;
    let t210 = t84 * t148;
    let t211 = 0.5 * t210;
    let t212 = t209 + t211;
    let t213 = 12.0 * t212;
    let t214 = t208 + t213;
    let t215 = p.g * t214;
    let t216 = h_e * t215;
    let t217 = p.rho_a * t216;
    let t218 = qe[0] * t66;
    let t219 = qe[2] * t66;
    let t220 = qe[1] + qe[3];
    let t221 = 0.5 * t220;
    let t222 = t219 - t221;
    let t223 = 2.0 * t222;
    let t224 = t218 - t223;
    let t225 = t66 * t224;
    let t226 = qe[0] * t225;
    let t227 = t219 - t220;
    let t228 = t66 * t227;
    let t229 = qe[2] * t228;
    let t230 = qe[1] * t220;
    let t231 = t36 + t230;
    let t232 = 0.3333333333333333 * t231;
    let t233 = t229 + t232;
    let t234 = t226 + t233;
    let t235 = t67 * t234;
    let t236 = 72.0 * t235;
    let t237 = t217 + t236;
    let t238 = 0.08333333333333333 * t237;
    out.mass[0][0] += t1;
    out.mass[0][1] += t4;
    out.mass[1][0] += t4;
    out.mass[0][2] += t5;
    out.mass[2][0] += t5;
    out.mass[0][3] += t6;
    out.mass[3][0] += t6;
    out.mass[0][5] += t11;
    out.mass[5][0] += t11;
    out.mass[1][1] += t14;
    out.mass[1][2] += t15;
    out.mass[2][1] += t15;
    out.mass[1][3] += t16;
    out.mass[3][1] += t16;
    out.mass[1][5] += t21;
    out.mass[5][1] += t21;
    out.mass[2][2] += t1;
    out.mass[2][3] += t22;
    out.mass[3][2] += t22;
    out.mass[2][5] += t27;
    out.mass[5][2] += t27;
    out.mass[3][3] += t14;
    out.mass[3][5] += t32;
    out.mass[5][3] += t32;
    out.mass[5][5] += t65;
    out.stiffness[0][0] += t70;
    out.stiffness[0][1] += t72;
    out.stiffness[1][0] += t72;
    out.stiffness[0][2] += t73;
    out.stiffness[2][0] += t73;
    out.stiffness[0][3] += t72;
    out.stiffness[3][0] += t72;
    out.stiffness[1][1] += t74;
    out.stiffness[1][2] += t75;
    out.stiffness[2][1] += t75;
    out.stiffness[1][3] += t76;
    out.stiffness[3][1] += t76;
    out.stiffness[2][2] += t70;
    out.stiffness[2][3] += t75;
    out.stiffness[3][2] += t75;
    out.stiffness[3][3] += t74;
    out.rhs[0] += t90;
    out.rhs[1] += t103;
    out.rhs[2] += t114;
    out.rhs[3] += t127;
    out.rhs[5] += t159;
    out.kinetic += t202;
    out.potential += t238;
}
/// The element's terms of `mass_and_rhs` on one element from `x_e` to `x_e + h_e`, added to `out` (148 operations: 38 adds, 108 multiplies, 0 divides, 2 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn mass_and_rhs_element(
    p: &Params,
    x_e: f64,
    h_e: f64,
    qe: &[f64; NE],
    qde: &[f64; NE],
    out: &mut ElementTerms,
) {
    let t0 = h_e * p.rho_a;
    let t1 = 0.37142857142857144 * t0;
    let t2 = h_e * h_e;
    let t3 = p.rho_a * t2;
    let t4 = 0.05238095238095238 * t3;
    let t5 = 0.12857142857142856 * t0;
    let t6 = -0.030952380952380953 * t3;
    let t7 = 3.3333333333333335 * x_e;
    let t8 = h_e + t7;
    let t9 = h_e * t8;
    let t10 = p.rho_a * t9;
    let t11 = 0.15 * t10;
    let t12 = h_e * t2;
    let t13 = p.rho_a * t12;
    let t14 = 0.009523809523809525 * t13;
    let t15 = 0.030952380952380953 * t3;
    let t16 = -0.007142857142857143 * t13;
    let t17 = 2.5 * x_e;
    let t18 = h_e + t17;
    let t19 = t2 * t18;
    let t20 = p.rho_a * t19;
    let t21 = 0.03333333333333333 * t20;
    let t22 = -0.05238095238095238 * t3;
    let t23 = 1.4285714285714286 * x_e;
    let t24 = h_e + t23;
    let t25 = h_e * t24;
    let t26 = p.rho_a * t25;
    let t27 = 0.35 * t26;
    let t28 = 1.6666666666666667 * x_e;
    let t29 = h_e + t28;
    let t30 = t2 * t29;
    let t31 = p.rho_a * t30;
    let t32 = -0.05 * t31;
    let t33 = 0.5909090909090909 * qe[3];
    let t34 = qe[1] - t33;
    let t35 = h_e * t34;
    let t36 = 0.4074074074074074 * t35;
    let t37 = qe[2] + t36;
    let t38 = 0.6923076923076923 * t37;
    let t39 = qe[0] + t38;
    let t40 = qe[0] * t39;
    let t41 = 1.6923076923076923 * qe[3];
    let t42 = qe[1] - t41;
    let t43 = h_e * t42;
    let t44 = 0.16666666666666666 * t43;
    let t45 = qe[2] + t44;
    let t46 = qe[2] * t45;
    let t47 = 1.5 * qe[3];
    let t48 = qe[1] - t47;
    let t49 = t2 * t48;
    let t50 = qe[1] * t49;
    let t51 = qe[3] * qe[3];
    let t52 = t2 * t51;
    let t53 = 3.0 * x_e;
    let t54 = h_e + t53;
    let t55 = h_e * t54;
    let t56 = x_e * x_e;
    let t57 = 3.0 * t56;
    let t58 = t55 + t57;
    let t59 = 35.0 * t58;
    let t60 = t52 + t59;
    let t61 = t50 + t60;
    let t62 = 0.02564102564102564 * t61;
    let t63 = t46 + t62;
    let t64 = t40 + t63;
    let t65 = h_e * t64;
    let t66 = p.rho_a * t65;
    let t67 = 0.37142857142857144 * t66;
    let t68 = 0.34615384615384615 * t37;
    let t69 = qe[0] + t68;
    let t70 = qde[5] * qde[5];
    let t71 = t69 * t70;
    let t72 = cos(qe[5]);
    let t73 = t72 * p.g;
    let t74 = 1.3461538461538463 * t73;
    let t75 = t71 - t74;
    let t76 = h_e * t75;
    let t77 = p.rho_a * t76;
    let t78 = 0.37142857142857144 * t77;
    let t79 = 0.75 * qe[3];
    let t80 = qe[1] - t79;
    let t81 = h_e * t80;
    let t82 = 0.3076923076923077 * t81;
    let t83 = qe[2] + t82;
    let t84 = 0.5909090909090909 * t83;
    let t85 = qe[0] + t84;
    let t86 = t70 * t85;
    let t87 = 1.5909090909090908 * t73;
    let t88 = t86 - t87;
    let t89 = t2 * t88;
    let t90 = p.rho_a * t89;
    let t91 = 0.05238095238095238 * t90;
    let t92 = 0.08333333333333333 * t43;
    let t93 = qe[2] + t92;
    let t94 = 2.888888888888889 * t93;
    let t95 = qe[0] + t94;
    let t96 = t70 * t95;
    let t97 = 3.888888888888889 * t73;
    let t98 = t96 - t97;
    let t99 = h_e * t98;
    let t100 = p.rho_a * t99;
    let t101 = 0.12857142857142856 * t100;
    let t102 = 1.3333333333333333 * qe[3];
    let t103 = qe[1] - t102;
    let t104 = h_e * t103;
    let t105 = 0.13636363636363635 * t104;
    let t106 = qe[2] + t105;
    let t107 = 1.6923076923076923 * t106;
    let t108 = qe[0] + t107;
    let t109 = t70 * t108;
    let t110 = 2.6923076923076925 * t73;
    let t111 = t109 - t110;
    let t112 = t2 * t111;
    let t113 = p.rho_a * t112;
    let t114 = -0.030952380952380953 * t113;
    let t115 = t69 * qde[0];
    let t116 = t95 * qde[2];
    let t117 = t85 * qde[1];
    let t118 = t108 * qde[3];
    let t119 = 0.5909090909090909 * t118;
    let t120 = t117 - t119;
    let t121 = h_e * t120;
    let t122 = 0.4074074074074074 * t121;
    let t123 = t116 + t122;
    let t124 = 0.34615384615384615 * t123;
    let t125 = t115 + t124;
    let t126 = qde[5] * t125;
    let t127 = sin(qe[5]);
    let t128 = qe[0] * t127;
    let t129 = qe[2] * t127;
    let t130 = h_e * t127;
    let t131 = qe[1] * t130;
    let t132 = qe[3] * t130;
    let t133 = 2.0 * x_e;
    let t134 = h_e + t133;
    let t135 = t72 * t134;
    let t136 = 6.0 * t135;
    let t137 = t132 + t136;
    let t138 = t131 - t137;
    let t139 = 0.16666666666666666 * t138;
    let t140 = t129 + t139;
    let t141 = t128 + t140;
    let t142 = p.g * t141;
    let t143 = 0.6730769230769231 * t142;
    let t144 = t126 - t143;
    let t145 = h_e * t144;
    let t146 = p.rho_a * t145;
    let t147 = -0.7428571428571429 * t146;
    out.mass[0][0] += t1;
    out.mass[0][1] += t4;
    out.mass[1][0] += t4;
    out.mass[0][2] += t5;
    out.mass[2][0] += t5;
    out.mass[0][3] += t6;
    out.mass[3][0] += t6;
    out.mass[0][5] += t11;
    out.mass[5][0] += t11;
    out.mass[1][1] += t14;
    out.mass[1][2] += t15;
    out.mass[2][1] += t15;
    out.mass[1][3] += t16;
    out.mass[3][1] += t16;
    out.mass[1][5] += t21;
    out.mass[5][1] += t21;
    out.mass[2][2] += t1;
    out.mass[2][3] += t22;
    out.mass[3][2] += t22;
    out.mass[2][5] += t27;
    out.mass[5][2] += t27;
    out.mass[3][3] += t14;
    out.mass[3][5] += t32;
    out.mass[5][3] += t32;
    out.mass[5][5] += t67;
    out.rhs[0] += t78;
    out.rhs[1] += t91;
    out.rhs[2] += t101;
    out.rhs[3] += t114;
    out.rhs[5] += t147;
}
/// The element's terms of `mass_matrix` on one element from `x_e` to `x_e + h_e`, added to `out` (66 operations: 16 adds, 50 multiplies, 0 divides, 0 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn mass_matrix_element(
    p: &Params,
    x_e: f64,
    h_e: f64,
    qe: &[f64; NE],
    _qde: &[f64; NE],
    out: &mut ElementTerms,
) {
    let t0 = h_e * p.rho_a;
    let t1 = 0.37142857142857144 * t0;
    let t2 = h_e * h_e;
    let t3 = p.rho_a * t2;
    let t4 = 0.05238095238095238 * t3;
    let t5 = 0.12857142857142856 * t0;
    let t6 = -0.030952380952380953 * t3;
    let t7 = 3.3333333333333335 * x_e;
    let t8 = h_e + t7;
    let t9 = h_e * t8;
    let t10 = p.rho_a * t9;
    let t11 = 0.15 * t10;
    let t12 = h_e * t2;
    let t13 = p.rho_a * t12;
    let t14 = 0.009523809523809525 * t13;
    let t15 = 0.030952380952380953 * t3;
    let t16 = -0.007142857142857143 * t13;
    let t17 = 2.5 * x_e;
    let t18 = h_e + t17;
    let t19 = t2 * t18;
    let t20 = p.rho_a * t19;
    let t21 = 0.03333333333333333 * t20;
    let t22 = -0.05238095238095238 * t3;
    let t23 = 1.4285714285714286 * x_e;
    let t24 = h_e + t23;
    let t25 = h_e * t24;
    let t26 = p.rho_a * t25;
    let t27 = 0.35 * t26;
    let t28 = 1.6666666666666667 * x_e;
    let t29 = h_e + t28;
    let t30 = t2 * t29;
    let t31 = p.rho_a * t30;
    let t32 = -0.05 * t31;
    let t33 = 1.5 * qe[3];
    let t34 = qe[1] - t33;
    let t35 = qe[1] * t34;
    let t36 = qe[3] * qe[3];
    let t37 = t36 + 35.0;
    let t38 = t35 + t37;
    let t39 = h_e * t38;
    let t40 = 0.5909090909090909 * qe[3];
    let t41 = qe[1] - t40;
    let t42 = t41 * qe[0];
    let t43 = 1.6923076923076923 * qe[3];
    let t44 = qe[1] - t43;
    let t45 = t44 * qe[2];
    let t46 = 0.5909090909090909 * t45;
    let t47 = t42 + t46;
    let t48 = 0.10476190476190476 * t47;
    let t49 = x_e + t48;
    let t50 = 105.0 * t49;
    let t51 = t39 + t50;
    let t52 = h_e * t51;
    let t53 = x_e * x_e;
    let t54 = 0.6923076923076923 * qe[2];
    let t55 = qe[0] + t54;
    let t56 = qe[0] * t55;
    let t57 = qe[2] * qe[2];
    let t58 = t56 + t57;
    let t59 = 0.37142857142857144 * t58;
    let t60 = t53 + t59;
    let t61 = 105.0 * t60;
    let t62 = t52 + t61;
    let t63 = h_e * t62;
    let t64 = p.rho_a * t63;
    let t65 = 0.009523809523809525 * t64;
    out.mass[0][0] += t1;
    out.mass[0][1] += t4;
    out.mass[1][0] += t4;
    out.mass[0][2] += t5;
    out.mass[2][0] += t5;
    out.mass[0][3] += t6;
    out.mass[3][0] += t6;
    out.mass[0][5] += t11;
    out.mass[5][0] += t11;
    out.mass[1][1] += t14;
    out.mass[1][2] += t15;
    out.mass[2][1] += t15;
    out.mass[1][3] += t16;
    out.mass[3][1] += t16;
    out.mass[1][5] += t21;
    out.mass[5][1] += t21;
    out.mass[2][2] += t1;
    out.mass[2][3] += t22;
    out.mass[3][2] += t22;
    out.mass[2][5] += t27;
    out.mass[5][2] += t27;
    out.mass[3][3] += t14;
    out.mass[3][5] += t32;
    out.mass[5][3] += t32;
    out.mass[5][5] += t65;
}
/// The particle's terms of `eval` on one element from `x_e` to `x_e + h_e`, added to `out` (570 operations: 132 adds, 435 multiplies, 1 divides, 2 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn eval_particle(
    p: &Params,
    x_e: f64,
    h_e: f64,
    qe: &[f64; NE],
    qde: &[f64; NE],
    out: &mut ElementTerms,
) {
    let s_e = (qe[4] - x_e) / h_e;
    let t0 = s_e + 0.5;
    let t1 = t0 * t0;
    let t2 = 1.0 - s_e;
    let t3 = t1 * t2;
    let t4 = t2 * t3;
    let t5 = t2 * t4;
    let t6 = t2 * t5;
    let t7 = t6 * p.m;
    let t8 = 4.0 * t7;
    let t9 = t0 * t2;
    let t10 = t2 * t9;
    let t11 = t2 * t10;
    let t12 = t2 * t11;
    let t13 = t12 * h_e;
    let t14 = s_e * t13;
    let t15 = p.m * t14;
    let t16 = 2.0 * t15;
    let t17 = 1.5 - s_e;
    let t18 = t10 * t17;
    let t19 = s_e * s_e;
    let t20 = t18 * t19;
    let t21 = p.m * t20;
    let t22 = 4.0 * t21;
    let t23 = t11 * h_e;
    let t24 = t19 * t23;
    let t25 = p.m * t24;
    let t26 = -2.0 * t25;
    let t27 = 0.3333333333333333 - s_e;
    let t28 = t2 * t27;
    let t29 = t28 * qe[1];
    let t30 = 1.0 / h_e;
    let t31 = s_e * t30;
    let t32 = t2 * t31;
    let t33 = t32 * qe[0];
    let t34 = t32 * qe[2];
    let t35 = 0.6666666666666666 - s_e;
    let t36 = t35 * qe[3];
    let t37 = s_e * t36;
    let t38 = 0.5 * t37;
    let t39 = t38 - t34;
    let t40 = t33 + t39;
    let t41 = 2.0 * t40;
    let t42 = t29 - t41;
    let t43 = t0 * t42;
    let t44 = t2 * t43;
    let t45 = t2 * t44;
    let t46 = p.m * t45;
    let t47 = 6.0 * t46;
    let t48 = t10 * qe[4];
    let t49 = p.m * t48;
    let t50 = 2.0 * t49;
    let t51 = t2 * t2;
    let t52 = t2 * t51;
    let t53 = t2 * t52;
    let t54 = h_e * h_e;
    let t55 = t53 * t54;
    let t56 = t19 * t55;
    let t57 = p.m * t56;
    let t58 = t17 * t51;
    let t59 = h_e * t58;
    let t60 = s_e * t19;
    let t61 = t59 * t60;
    let t62 = p.m * t61;
    let t63 = 2.0 * t62;
    let t64 = t52 * t54;
    let t65 = t60 * t64;
    let t66 = p.m * t65;
    let t67 = -t66;
    let t68 = h_e * t28;
    let t69 = qe[1] * t68;
    let t70 = t2 * qe[0];
    let t71 = t2 * qe[2];
    let t72 = h_e * t36;
    let t73 = 0.5 * t72;
    let t74 = t71 - t73;
    let t75 = t74 - t70;
    let t76 = s_e * t75;
    let t77 = 2.0 * t76;
    let t78 = t69 + t77;
    let t79 = t2 * t78;
    let t80 = t2 * t79;
    let t81 = s_e * t80;
    let t82 = p.m * t81;
    let t83 = 3.0 * t82;
    let t84 = qe[4] * t51;
    let t85 = h_e * t84;
    let t86 = s_e * t85;
    let t87 = p.m * t86;
    let t88 = t17 * t17;
    let t89 = s_e * t60;
    let t90 = t88 * t89;
    let t91 = p.m * t90;
    let t92 = 4.0 * t91;
    let t93 = t2 * t17;
    let t94 = h_e * t93;
    let t95 = t89 * t94;
    let t96 = p.m * t95;
    let t97 = -2.0 * t96;
    let t98 = t17 * t42;
    let t99 = t19 * t98;
    let t100 = p.m * t99;
    let t101 = 6.0 * t100;
    let t102 = t17 * qe[4];
    let t103 = t19 * t102;
    let t104 = p.m * t103;
    let t105 = 2.0 * t104;
    let t106 = t51 * t54;
    let t107 = t89 * t106;
    let t108 = p.m * t107;
    let t109 = t19 * t79;
    let t110 = p.m * t109;
    let t111 = -3.0 * t110;
    let t112 = t2 * qe[4];
    let t113 = h_e * t112;
    let t114 = t19 * t113;
    let t115 = p.m * t114;
    let t116 = -t115;
    let t117 = 4.0 * t40;
    let t118 = t29 - t117;
    let t119 = t27 * t118;
    let t120 = t2 * t119;
    let t121 = qe[1] * t120;
    let t122 = 2.0 * t39;
    let t123 = t33 + t122;
    let t124 = t2 * t123;
    let t125 = t31 * t124;
    let t126 = qe[0] * t125;
    let t127 = t37 - t34;
    let t128 = t2 * t127;
    let t129 = t31 * t128;
    let t130 = qe[2] * t129;
    let t131 = t35 * t35;
    let t132 = qe[3] * qe[3];
    let t133 = t131 * t132;
    let t134 = t19 * t133;
    let t135 = 0.25 * t134;
    let t136 = t130 - t135;
    let t137 = t126 - t136;
    let t138 = 4.0 * t137;
    let t139 = t121 + t138;
    let t140 = p.m * t139;
    let t141 = 9.0 * t140;
    let t142 = t42 * qe[4];
    let t143 = t10 * qe[0];
    let t144 = h_e * t51;
    let t145 = qe[1] * t144;
    let t146 = t17 * qe[2];
    let t147 = t2 * qe[3];
    let t148 = h_e * t147;
    let t149 = 0.5 * t148;
    let t150 = t146 - t149;
    let t151 = s_e * t150;
    let t152 = 2.0 * t151;
    let t153 = t145 + t152;
    let t154 = s_e * t153;
    let t155 = 0.5 * t154;
    let t156 = t143 + t155;
    let t157 = 0.6666666666666666 * t156;
    let t158 = t157 - t142;
    let t159 = p.m * t158;
    let t160 = -3.0 * t159;
    let t161 = t143 + t154;
    let t162 = t0 * t161;
    let t163 = t2 * t162;
    let t164 = t2 * t163;
    let t165 = qe[0] * t164;
    let t166 = 4.0 * t151;
    let t167 = t145 + t166;
    let t168 = t2 * t167;
    let t169 = t2 * t168;
    let t170 = h_e * t169;
    let t171 = qe[1] * t170;
    let t172 = t146 - t148;
    let t173 = t17 * t172;
    let t174 = qe[2] * t173;
    let t175 = t51 * t132;
    let t176 = t54 * t175;
    let t177 = 0.25 * t176;
    let t178 = t174 + t177;
    let t179 = t19 * t178;
    let t180 = 4.0 * t179;
    let t181 = t171 + t180;
    let t182 = t19 * t181;
    let t183 = 0.25 * t182;
    let t184 = t165 + t183;
    let t185 = p.m * t184;
    let t186 = 4.0 * t185;
    let t187 = 2.0 - s_e;
    let t188 = t31 * t31;
    let t189 = t187 * t188;
    let t190 = s_e * t189;
    let t191 = 2.0 * t31;
    let t192 = t191 - t30;
    let t193 = t30 * t192;
    let t194 = 3.0 * t188;
    let t195 = t193 + t194;
    let t196 = 0.25 * t195;
    let t197 = t190 - t196;
    let t198 = qe[0] * t197;
    let t199 = qe[2] * t197;
    let t200 = t17 * t35;
    let t201 = t31 * t200;
    let t202 = s_e * t201;
    let t203 = 1.5 * t31;
    let t204 = t203 - t30;
    let t205 = 0.3333333333333333 * t204;
    let t206 = t202 + t205;
    let t207 = qe[1] * t206;
    let t208 = t17 * t27;
    let t209 = t31 * t208;
    let t210 = s_e * t209;
    let t211 = 3.0 * t31;
    let t212 = t211 - t30;
    let t213 = 0.16666666666666666 * t212;
    let t214 = t210 + t213;
    let t215 = qe[3] * t214;
    let t216 = t207 + t215;
    let t217 = 0.5 * t216;
    let t218 = t199 + t217;
    let t219 = t198 - t218;
    let t220 = t219 * qde[4];
    let t221 = t28 * qde[1];
    let t222 = t32 * qde[0];
    let t223 = t32 * qde[2];
    let t224 = s_e * t35;
    let t225 = t224 * qde[3];
    let t226 = 0.3333333333333333 * qde[5];
    let t227 = t225 - t226;
    let t228 = 0.5 * t227;
    let t229 = t228 - t223;
    let t230 = t222 + t229;
    let t231 = 2.0 * t230;
    let t232 = t221 - t231;
    let t233 = t0 * t232;
    let t234 = t2 * t233;
    let t235 = t2 * t234;
    let t236 = 0.5 * t235;
    let t237 = t220 - t236;
    let t238 = qde[4] * t237;
    let t239 = qde[5] * qde[5];
    let t240 = t156 * t239;
    let t241 = cos(qe[5]);
    let t242 = t241 * p.g;
    let t243 = 0.5 * t242;
    let t244 = t240 - t243;
    let t245 = t0 * t244;
    let t246 = t2 * t245;
    let t247 = t2 * t246;
    let t248 = 0.16666666666666666 * t247;
    let t249 = t238 + t248;
    let t250 = p.m * t249;
    let t251 = 24.0 * t250;
    let t252 = 0.5 - s_e;
    let t253 = t31 * t252;
    let t254 = qe[0] * t253;
    let t255 = qe[2] * t253;
    let t256 = qe[1] * t35;
    let t257 = t27 * qe[3];
    let t258 = t256 + t257;
    let t259 = s_e * t258;
    let t260 = 0.5 * t259;
    let t261 = t260 - t255;
    let t262 = t254 + t261;
    let t263 = qde[4] * t262;
    let t264 = t68 * qde[1];
    let t265 = s_e * t2;
    let t266 = qde[0] * t265;
    let t267 = qde[2] * t265;
    let t268 = h_e * t227;
    let t269 = 0.5 * t268;
    let t270 = t269 - t267;
    let t271 = t266 + t270;
    let t272 = 2.0 * t271;
    let t273 = t272 - t264;
    let t274 = s_e * t273;
    let t275 = 0.5 * t274;
    let t276 = t263 + t275;
    let t277 = qde[4] * t276;
    let t278 = h_e * t244;
    let t279 = s_e * t278;
    let t280 = 0.16666666666666666 * t279;
    let t281 = t277 + t280;
    let t282 = t2 * t281;
    let t283 = t2 * t282;
    let t284 = p.m * t283;
    let t285 = 12.0 * t284;
    let t286 = t31 * t262;
    let t287 = qde[4] * t286;
    let t288 = t19 * t232;
    let t289 = 0.5 * t288;
    let t290 = t289 - t287;
    let t291 = qde[4] * t290;
    let t292 = t19 * t244;
    let t293 = 0.16666666666666666 * t292;
    let t294 = t291 - t293;
    let t295 = t17 * t294;
    let t296 = p.m * t295;
    let t297 = -24.0 * t296;
    let t298 = s_e * t282;
    let t299 = p.m * t298;
    let t300 = -12.0 * t299;
    let t301 = s_e * t188;
    let t302 = 10.0 * t31;
    let t303 = t302 - t30;
    let t304 = t30 * t303;
    let t305 = 21.0 * t188;
    let t306 = t304 - t305;
    let t307 = 0.08333333333333333 * t306;
    let t308 = t301 + t307;
    let t309 = qe[0] * t308;
    let t310 = qe[2] * t308;
    let t311 = t31 * t187;
    let t312 = s_e * t311;
    let t313 = 5.5 * t31;
    let t314 = t313 - t30;
    let t315 = 0.2222222222222222 * t314;
    let t316 = t312 - t315;
    let t317 = qe[1] * t316;
    let t318 = t17 * t31;
    let t319 = s_e * t318;
    let t320 = 11.0 * t31;
    let t321 = t320 - t30;
    let t322 = 0.05555555555555555 * t321;
    let t323 = t319 - t322;
    let t324 = qe[3] * t323;
    let t325 = 2.0 * t324;
    let t326 = t317 + t325;
    let t327 = 0.25 * t326;
    let t328 = t310 + t327;
    let t329 = t309 - t328;
    let t330 = qe[1] * t329;
    let t331 = t30 * t212;
    let t332 = 2.0 * t188;
    let t333 = t331 - t332;
    let t334 = qe[0] * t333;
    let t335 = qe[2] * t333;
    let t336 = s_e * t31;
    let t337 = 3.75 * t31;
    let t338 = t337 - t30;
    let t339 = 0.3333333333333333 * t338;
    let t340 = t336 - t339;
    let t341 = qe[3] * t340;
    let t342 = t335 + t341;
    let t343 = 2.0 * t342;
    let t344 = t343 - t334;
    let t345 = qe[0] * t344;
    let t346 = 2.0 * t341;
    let t347 = t335 + t346;
    let t348 = qe[2] * t347;
    let t349 = t27 * t35;
    let t350 = t132 * t349;
    let t351 = 0.5 * t350;
    let t352 = t348 - t351;
    let t353 = t345 - t352;
    let t354 = t31 * t353;
    let t355 = 0.5 * t354;
    let t356 = t330 + t355;
    let t357 = qde[4] * t356;
    let t358 = t27 * t42;
    let t359 = t2 * t358;
    let t360 = qde[1] * t359;
    let t361 = t2 * t42;
    let t362 = t31 * t361;
    let t363 = qde[0] * t362;
    let t364 = qde[2] * t362;
    let t365 = t35 * t42;
    let t366 = qde[3] * t365;
    let t367 = s_e * t366;
    let t368 = 0.5 * t367;
    let t369 = t364 - t368;
    let t370 = t369 - t363;
    let t371 = 2.0 * t370;
    let t372 = t360 + t371;
    let t373 = 0.25 * t372;
    let t374 = t357 + t373;
    let t375 = qde[4] * t374;
    let t376 = s_e + 0.3333333333333333;
    let t377 = 0.25 - s_e;
    let t378 = t376 * t377;
    let t379 = t2 * t378;
    let t380 = t2 * t379;
    let t381 = qe[1] * t380;
    let t382 = 0.08333333333333333 - s_e;
    let t383 = s_e * t382;
    let t384 = 0.16666666666666666 + t383;
    let t385 = t2 * t384;
    let t386 = s_e * t385;
    let t387 = qe[3] * t386;
    let t388 = 0.5 + t265;
    let t389 = t252 * t388;
    let t390 = qe[2] * t389;
    let t391 = 2.0 * t390;
    let t392 = t391 - t143;
    let t393 = t31 * t392;
    let t394 = t387 - t393;
    let t395 = t394 - t381;
    let t396 = t2 * t395;
    let t397 = qe[0] * t396;
    let t398 = t2 * t28;
    let t399 = h_e * t398;
    let t400 = qe[1] * t399;
    let t401 = 1.9166666666666667 - s_e;
    let t402 = s_e * t401;
    let t403 = 0.75 - t402;
    let t404 = qe[2] * t403;
    let t405 = t2 * t252;
    let t406 = qe[3] * t405;
    let t407 = h_e * t406;
    let t408 = 0.5 * t407;
    let t409 = t404 - t408;
    let t410 = s_e * t409;
    let t411 = 4.0 * t410;
    let t412 = t400 + t411;
    let t413 = t2 * t412;
    let t414 = qe[1] * t413;
    let t415 = t31 * t93;
    let t416 = qe[2] * t415;
    let t417 = 0.75 - s_e;
    let t418 = 1.3333333333333333 - s_e;
    let t419 = t417 * t418;
    let t420 = qe[3] * t419;
    let t421 = s_e * t420;
    let t422 = t421 - t416;
    let t423 = qe[2] * t422;
    let t424 = t2 * t35;
    let t425 = t132 * t424;
    let t426 = h_e * t425;
    let t427 = s_e * t426;
    let t428 = 0.25 * t427;
    let t429 = t428 - t423;
    let t430 = s_e * t429;
    let t431 = 4.0 * t430;
    let t432 = t414 + t431;
    let t433 = s_e * t432;
    let t434 = 0.25 * t433;
    let t435 = t434 - t397;
    let t436 = qde[5] * t435;
    let t437 = t10 * qde[0];
    let t438 = t144 * qde[1];
    let t439 = t17 * qde[2];
    let t440 = t2 * qde[3];
    let t441 = h_e * t440;
    let t442 = 0.5 * t441;
    let t443 = t439 - t442;
    let t444 = s_e * t443;
    let t445 = 2.0 * t444;
    let t446 = t438 + t445;
    let t447 = s_e * t446;
    let t448 = 0.5 * t447;
    let t449 = t437 + t448;
    let t450 = 0.3333333333333333 * t449;
    let t451 = t436 + t450;
    let t452 = qde[5] * t451;
    let t453 = t42 * t241;
    let t454 = p.g * t453;
    let t455 = 0.25 * t454;
    let t456 = t452 - t455;
    let t457 = 0.16666666666666666 * t456;
    let t458 = t457 - t375;
    let t459 = p.m * t458;
    let t460 = 72.0 * t459;
    let t461 = qde[4] * t435;
    let t462 = t0 * t156;
    let t463 = t2 * t462;
    let t464 = t2 * t463;
    let t465 = qde[0] * t464;
    let t466 = t2 * t156;
    let t467 = t2 * t466;
    let t468 = h_e * t467;
    let t469 = qde[1] * t468;
    let t470 = t17 * t156;
    let t471 = qde[2] * t470;
    let t472 = qde[3] * t466;
    let t473 = h_e * t472;
    let t474 = 0.5 * t473;
    let t475 = t471 - t474;
    let t476 = s_e * t475;
    let t477 = 2.0 * t476;
    let t478 = t469 + t477;
    let t479 = s_e * t478;
    let t480 = 0.5 * t479;
    let t481 = t465 + t480;
    let t482 = 0.3333333333333333 * t481;
    let t483 = t461 + t482;
    let t484 = qde[5] * t483;
    let t485 = qe[0] * t193;
    let t486 = qe[2] * t193;
    let t487 = qe[1] * t204;
    let t488 = qe[3] * t212;
    let t489 = 0.5 * t488;
    let t490 = t487 + t489;
    let t491 = 0.6666666666666666 * t490;
    let t492 = t486 - t491;
    let t493 = t485 - t492;
    let t494 = qde[4] * t493;
    let t495 = t35 * qde[3];
    let t496 = s_e * t495;
    let t497 = 0.5 * t496;
    let t498 = t497 - t223;
    let t499 = t222 + t498;
    let t500 = 2.0 * t499;
    let t501 = t221 - t500;
    let t502 = t494 + t501;
    let t503 = qe[4] * t502;
    let t504 = qde[4] * t503;
    let t505 = sin(qe[5]);
    let t506 = t156 * t505;
    let t507 = p.g * t506;
    let t508 = 0.3333333333333333 * t507;
    let t509 = t508 - t504;
    let t510 = 0.25 * t509;
    let t511 = t484 - t510;
    let t512 = p.m * t511;
    let t513 = -24.0 * t512;
    let t514 = t139 * qde[4];
    let t515 = t45 * qde[0];
    let t516 = t158 * qde[5];
    let t517 = t80 * qde[1];
    let t518 = t98 * qde[2];
    let t519 = t79 * qde[3];
    let t520 = 0.5 * t519;
    let t521 = t518 - t520;
    let t522 = s_e * t521;
    let t523 = 2.0 * t522;
    let t524 = t517 + t523;
    let t525 = s_e * t524;
    let t526 = t516 - t525;
    let t527 = 0.5 * t526;
    let t528 = t527 - t515;
    let t529 = 1.3333333333333333 * t528;
    let t530 = t529 - t514;
    let t531 = qde[4] * t530;
    let t532 = t184 * qde[5];
    let t533 = qe[4] * t449;
    let t534 = t532 + t533;
    let t535 = qde[5] * t534;
    let t536 = t437 + t447;
    let t537 = t0 * t536;
    let t538 = t2 * t537;
    let t539 = t2 * t538;
    let t540 = qde[0] * t539;
    let t541 = 4.0 * t444;
    let t542 = t438 + t541;
    let t543 = t2 * t542;
    let t544 = t2 * t543;
    let t545 = h_e * t544;
    let t546 = qde[1] * t545;
    let t547 = t439 - t441;
    let t548 = t17 * t547;
    let t549 = qde[2] * t548;
    let t550 = qde[3] * qde[3];
    let t551 = t51 * t550;
    let t552 = t54 * t551;
    let t553 = 0.25 * t552;
    let t554 = t549 + t553;
    let t555 = t19 * t554;
    let t556 = 4.0 * t555;
    let t557 = t546 + t556;
    let t558 = t19 * t557;
    let t559 = 0.25 * t558;
    let t560 = t540 + t559;
    let t561 = t535 + t560;
    let t562 = 0.4444444444444444 * t561;
    let t563 = t562 - t531;
    let t564 = p.m * t563;
    let t565 = 4.5 * t564;
    let t566 = t156 * t241;
    let t567 = p.g * t566;
    let t568 = p.m * t567;
    let t569 = 2.0 * t568;
    out.mass[0][0] += t8;
    out.mass[0][1] += t16;
    out.mass[1][0] += t16;
    out.mass[0][2] += t22;
    out.mass[2][0] += t22;
    out.mass[0][3] += t26;
    out.mass[3][0] += t26;
    out.mass[0][4] += t47;
    out.mass[4][0] += t47;
    out.mass[0][5] += t50;
    out.mass[5][0] += t50;
    out.mass[1][1] += t57;
    out.mass[1][2] += t63;
    out.mass[2][1] += t63;
    out.mass[1][3] += t67;
    out.mass[3][1] += t67;
    out.mass[1][4] += t83;
    out.mass[4][1] += t83;
    out.mass[1][5] += t87;
    out.mass[5][1] += t87;
    out.mass[2][2] += t92;
    out.mass[2][3] += t97;
    out.mass[3][2] += t97;
    out.mass[2][4] += t101;
    out.mass[4][2] += t101;
    out.mass[2][5] += t105;
    out.mass[5][2] += t105;
    out.mass[3][3] += t108;
    out.mass[3][4] += t111;
    out.mass[4][3] += t111;
    out.mass[3][5] += t116;
    out.mass[5][3] += t116;
    out.mass[4][4] += t141;
    out.mass[4][5] += t160;
    out.mass[5][4] += t160;
    out.mass[5][5] += t186;
    out.rhs[0] += t251;
    out.rhs[1] += t285;
    out.rhs[2] += t297;
    out.rhs[3] += t300;
    out.rhs[4] += t460;
    out.rhs[5] += t513;
    out.kinetic += t565;
    out.potential += t569;
}
/// The particle's terms of `mass_and_rhs` on one element from `x_e` to `x_e + h_e`, added to `out` (514 operations: 118 adds, 393 multiplies, 1 divides, 2 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn mass_and_rhs_particle(
    p: &Params,
    x_e: f64,
    h_e: f64,
    qe: &[f64; NE],
    qde: &[f64; NE],
    out: &mut ElementTerms,
) {
    let s_e = (qe[4] - x_e) / h_e;
    let t0 = s_e + 0.5;
    let t1 = t0 * t0;
    let t2 = 1.0 - s_e;
    let t3 = t1 * t2;
    let t4 = t2 * t3;
    let t5 = t2 * t4;
    let t6 = t2 * t5;
    let t7 = t6 * p.m;
    let t8 = 4.0 * t7;
    let t9 = t0 * t2;
    let t10 = t2 * t9;
    let t11 = t2 * t10;
    let t12 = t2 * t11;
    let t13 = t12 * h_e;
    let t14 = s_e * t13;
    let t15 = p.m * t14;
    let t16 = 2.0 * t15;
    let t17 = 1.5 - s_e;
    let t18 = t10 * t17;
    let t19 = s_e * s_e;
    let t20 = t18 * t19;
    let t21 = p.m * t20;
    let t22 = 4.0 * t21;
    let t23 = t11 * h_e;
    let t24 = t19 * t23;
    let t25 = p.m * t24;
    let t26 = -2.0 * t25;
    let t27 = 0.3333333333333333 - s_e;
    let t28 = t2 * t27;
    let t29 = t28 * qe[1];
    let t30 = 1.0 / h_e;
    let t31 = s_e * t30;
    let t32 = t2 * t31;
    let t33 = t32 * qe[0];
    let t34 = t32 * qe[2];
    let t35 = 0.6666666666666666 - s_e;
    let t36 = t35 * qe[3];
    let t37 = s_e * t36;
    let t38 = 0.5 * t37;
    let t39 = t38 - t34;
    let t40 = t33 + t39;
    let t41 = 2.0 * t40;
    let t42 = t29 - t41;
    let t43 = t0 * t42;
    let t44 = t2 * t43;
    let t45 = t2 * t44;
    let t46 = p.m * t45;
    let t47 = 6.0 * t46;
    let t48 = t10 * qe[4];
    let t49 = p.m * t48;
    let t50 = 2.0 * t49;
    let t51 = t2 * t2;
    let t52 = t2 * t51;
    let t53 = t2 * t52;
    let t54 = h_e * h_e;
    let t55 = t53 * t54;
    let t56 = t19 * t55;
    let t57 = p.m * t56;
    let t58 = t17 * t51;
    let t59 = h_e * t58;
    let t60 = s_e * t19;
    let t61 = t59 * t60;
    let t62 = p.m * t61;
    let t63 = 2.0 * t62;
    let t64 = t52 * t54;
    let t65 = t60 * t64;
    let t66 = p.m * t65;
    let t67 = -t66;
    let t68 = h_e * t28;
    let t69 = qe[1] * t68;
    let t70 = t2 * qe[0];
    let t71 = t2 * qe[2];
    let t72 = h_e * t36;
    let t73 = 0.5 * t72;
    let t74 = t71 - t73;
    let t75 = t74 - t70;
    let t76 = s_e * t75;
    let t77 = 2.0 * t76;
    let t78 = t69 + t77;
    let t79 = t2 * t78;
    let t80 = t2 * t79;
    let t81 = s_e * t80;
    let t82 = p.m * t81;
    let t83 = 3.0 * t82;
    let t84 = qe[4] * t51;
    let t85 = h_e * t84;
    let t86 = s_e * t85;
    let t87 = p.m * t86;
    let t88 = t17 * t17;
    let t89 = s_e * t60;
    let t90 = t88 * t89;
    let t91 = p.m * t90;
    let t92 = 4.0 * t91;
    let t93 = t2 * t17;
    let t94 = h_e * t93;
    let t95 = t89 * t94;
    let t96 = p.m * t95;
    let t97 = -2.0 * t96;
    let t98 = t17 * t42;
    let t99 = t19 * t98;
    let t100 = p.m * t99;
    let t101 = 6.0 * t100;
    let t102 = t17 * qe[4];
    let t103 = t19 * t102;
    let t104 = p.m * t103;
    let t105 = 2.0 * t104;
    let t106 = t51 * t54;
    let t107 = t89 * t106;
    let t108 = p.m * t107;
    let t109 = t19 * t79;
    let t110 = p.m * t109;
    let t111 = -3.0 * t110;
    let t112 = t2 * qe[4];
    let t113 = h_e * t112;
    let t114 = t19 * t113;
    let t115 = p.m * t114;
    let t116 = -t115;
    let t117 = 4.0 * t40;
    let t118 = t29 - t117;
    let t119 = t27 * t118;
    let t120 = t2 * t119;
    let t121 = qe[1] * t120;
    let t122 = 2.0 * t39;
    let t123 = t33 + t122;
    let t124 = t2 * t123;
    let t125 = t31 * t124;
    let t126 = qe[0] * t125;
    let t127 = t37 - t34;
    let t128 = t2 * t127;
    let t129 = t31 * t128;
    let t130 = qe[2] * t129;
    let t131 = t35 * t35;
    let t132 = qe[3] * qe[3];
    let t133 = t131 * t132;
    let t134 = t19 * t133;
    let t135 = 0.25 * t134;
    let t136 = t130 - t135;
    let t137 = t126 - t136;
    let t138 = 4.0 * t137;
    let t139 = t121 + t138;
    let t140 = p.m * t139;
    let t141 = 9.0 * t140;
    let t142 = t42 * qe[4];
    let t143 = t10 * qe[0];
    let t144 = h_e * t51;
    let t145 = qe[1] * t144;
    let t146 = t17 * qe[2];
    let t147 = t2 * qe[3];
    let t148 = h_e * t147;
    let t149 = 0.5 * t148;
    let t150 = t146 - t149;
    let t151 = s_e * t150;
    let t152 = 2.0 * t151;
    let t153 = t145 + t152;
    let t154 = s_e * t153;
    let t155 = 0.5 * t154;
    let t156 = t143 + t155;
    let t157 = 0.6666666666666666 * t156;
    let t158 = t157 - t142;
    let t159 = p.m * t158;
    let t160 = -3.0 * t159;
    let t161 = t143 + t154;
    let t162 = t0 * t161;
    let t163 = t2 * t162;
    let t164 = t2 * t163;
    let t165 = qe[0] * t164;
    let t166 = 4.0 * t151;
    let t167 = t145 + t166;
    let t168 = t2 * t167;
    let t169 = t2 * t168;
    let t170 = h_e * t169;
    let t171 = qe[1] * t170;
    let t172 = t146 - t148;
    let t173 = t17 * t172;
    let t174 = qe[2] * t173;
    let t175 = t51 * t132;
    let t176 = t54 * t175;
    let t177 = 0.25 * t176;
    let t178 = t174 + t177;
    let t179 = t19 * t178;
    let t180 = 4.0 * t179;
    let t181 = t171 + t180;
    let t182 = t19 * t181;
    let t183 = 0.25 * t182;
    let t184 = t165 + t183;
    let t185 = p.m * t184;
    let t186 = 4.0 * t185;
    let t187 = 2.0 - s_e;
    let t188 = t31 * t31;
    let t189 = t187 * t188;
    let t190 = s_e * t189;
    let t191 = 2.0 * t31;
    let t192 = t191 - t30;
    let t193 = t30 * t192;
    let t194 = 3.0 * t188;
    let t195 = t193 + t194;
    let t196 = 0.25 * t195;
    let t197 = t190 - t196;
    let t198 = qe[0] * t197;
    let t199 = qe[2] * t197;
    let t200 = t17 * t35;
    let t201 = t31 * t200;
    let t202 = s_e * t201;
    let t203 = 1.5 * t31;
    let t204 = t203 - t30;
    let t205 = 0.3333333333333333 * t204;
    let t206 = t202 + t205;
    let t207 = qe[1] * t206;
    let t208 = t17 * t27;
    let t209 = t31 * t208;
    let t210 = s_e * t209;
    let t211 = 3.0 * t31;
    let t212 = t211 - t30;
    let t213 = 0.16666666666666666 * t212;
    let t214 = t210 + t213;
    let t215 = qe[3] * t214;
    let t216 = t207 + t215;
    let t217 = 0.5 * t216;
    let t218 = t199 + t217;
    let t219 = t198 - t218;
    let t220 = t219 * qde[4];
    let t221 = t28 * qde[1];
    let t222 = t32 * qde[0];
    let t223 = t32 * qde[2];
    let t224 = s_e * t35;
    let t225 = t224 * qde[3];
    let t226 = 0.3333333333333333 * qde[5];
    let t227 = t225 - t226;
    let t228 = 0.5 * t227;
    let t229 = t228 - t223;
    let t230 = t222 + t229;
    let t231 = 2.0 * t230;
    let t232 = t221 - t231;
    let t233 = t0 * t232;
    let t234 = t2 * t233;
    let t235 = t2 * t234;
    let t236 = 0.5 * t235;
    let t237 = t220 - t236;
    let t238 = qde[4] * t237;
    let t239 = qde[5] * qde[5];
    let t240 = t156 * t239;
    let t241 = cos(qe[5]);
    let t242 = t241 * p.g;
    let t243 = 0.5 * t242;
    let t244 = t240 - t243;
    let t245 = t0 * t244;
    let t246 = t2 * t245;
    let t247 = t2 * t246;
    let t248 = 0.16666666666666666 * t247;
    let t249 = t238 + t248;
    let t250 = p.m * t249;
    let t251 = 24.0 * t250;
    let t252 = 0.5 - s_e;
    let t253 = t31 * t252;
    let t254 = qe[0] * t253;
    let t255 = qe[2] * t253;
    let t256 = qe[1] * t35;
    let t257 = t27 * qe[3];
    let t258 = t256 + t257;
    let t259 = s_e * t258;
    let t260 = 0.5 * t259;
    let t261 = t260 - t255;
    let t262 = t254 + t261;
    let t263 = qde[4] * t262;
    let t264 = t68 * qde[1];
    let t265 = s_e * t2;
    let t266 = qde[0] * t265;
    let t267 = qde[2] * t265;
    let t268 = h_e * t227;
    let t269 = 0.5 * t268;
    let t270 = t269 - t267;
    let t271 = t266 + t270;
    let t272 = 2.0 * t271;
    let t273 = t272 - t264;
    let t274 = s_e * t273;
    let t275 = 0.5 * t274;
    let t276 = t263 + t275;
    let t277 = qde[4] * t276;
    let t278 = h_e * t244;
    let t279 = s_e * t278;
    let t280 = 0.16666666666666666 * t279;
    let t281 = t277 + t280;
    let t282 = t2 * t281;
    let t283 = t2 * t282;
    let t284 = p.m * t283;
    let t285 = 12.0 * t284;
    let t286 = t31 * t262;
    let t287 = qde[4] * t286;
    let t288 = t19 * t232;
    let t289 = 0.5 * t288;
    let t290 = t289 - t287;
    let t291 = qde[4] * t290;
    let t292 = t19 * t244;
    let t293 = 0.16666666666666666 * t292;
    let t294 = t291 - t293;
    let t295 = t17 * t294;
    let t296 = p.m * t295;
    let t297 = -24.0 * t296;
    let t298 = s_e * t282;
    let t299 = p.m * t298;
    let t300 = -12.0 * t299;
    let t301 = s_e * t188;
    let t302 = 10.0 * t31;
    let t303 = t302 - t30;
    let t304 = t30 * t303;
    let t305 = 21.0 * t188;
    let t306 = t304 - t305;
    let t307 = 0.08333333333333333 * t306;
    let t308 = t301 + t307;
    let t309 = qe[0] * t308;
    let t310 = qe[2] * t308;
    let t311 = t31 * t187;
    let t312 = s_e * t311;
    let t313 = 5.5 * t31;
    let t314 = t313 - t30;
    let t315 = 0.2222222222222222 * t314;
    let t316 = t312 - t315;
    let t317 = qe[1] * t316;
    let t318 = t17 * t31;
    let t319 = s_e * t318;
    let t320 = 11.0 * t31;
    let t321 = t320 - t30;
    let t322 = 0.05555555555555555 * t321;
    let t323 = t319 - t322;
    let t324 = qe[3] * t323;
    let t325 = 2.0 * t324;
    let t326 = t317 + t325;
    let t327 = 0.25 * t326;
    let t328 = t310 + t327;
    let t329 = t309 - t328;
    let t330 = qe[1] * t329;
    let t331 = t30 * t212;
    let t332 = 2.0 * t188;
    let t333 = t331 - t332;
    let t334 = qe[0] * t333;
    let t335 = qe[2] * t333;
    let t336 = s_e * t31;
    let t337 = 3.75 * t31;
    let t338 = t337 - t30;
    let t339 = 0.3333333333333333 * t338;
    let t340 = t336 - t339;
    let t341 = qe[3] * t340;
    let t342 = t335 + t341;
    let t343 = 2.0 * t342;
    let t344 = t343 - t334;
    let t345 = qe[0] * t344;
    let t346 = 2.0 * t341;
    let t347 = t335 + t346;
    let t348 = qe[2] * t347;
    let t349 = t27 * t35;
    let t350 = t132 * t349;
    let t351 = 0.5 * t350;
    let t352 = t348 - t351;
    let t353 = t345 - t352;
    let t354 = t31 * t353;
    let t355 = 0.5 * t354;
    let t356 = t330 + t355;
    let t357 = qde[4] * t356;
    let t358 = t27 * t42;
    let t359 = t2 * t358;
    let t360 = qde[1] * t359;
    let t361 = t2 * t42;
    let t362 = t31 * t361;
    let t363 = qde[0] * t362;
    let t364 = qde[2] * t362;
    let t365 = t35 * t42;
    let t366 = qde[3] * t365;
    let t367 = s_e * t366;
    let t368 = 0.5 * t367;
    let t369 = t364 - t368;
    let t370 = t369 - t363;
    let t371 = 2.0 * t370;
    let t372 = t360 + t371;
    let t373 = 0.25 * t372;
    let t374 = t357 + t373;
    let t375 = qde[4] * t374;
    let t376 = s_e + 0.3333333333333333;
    let t377 = 0.25 - s_e;
    let t378 = t376 * t377;
    let t379 = t2 * t378;
    let t380 = t2 * t379;
    let t381 = qe[1] * t380;
    let t382 = 0.08333333333333333 - s_e;
    let t383 = s_e * t382;
    let t384 = 0.16666666666666666 + t383;
    let t385 = t2 * t384;
    let t386 = s_e * t385;
    let t387 = qe[3] * t386;
    let t388 = 0.5 + t265;
    let t389 = t252 * t388;
    let t390 = qe[2] * t389;
    let t391 = 2.0 * t390;
    let t392 = t391 - t143;
    let t393 = t31 * t392;
    let t394 = t387 - t393;
    let t395 = t394 - t381;
    let t396 = t2 * t395;
    let t397 = qe[0] * t396;
    let t398 = t2 * t28;
    let t399 = h_e * t398;
    let t400 = qe[1] * t399;
    let t401 = 1.9166666666666667 - s_e;
    let t402 = s_e * t401;
    let t403 = 0.75 - t402;
    let t404 = qe[2] * t403;
    let t405 = t2 * t252;
    let t406 = qe[3] * t405;
    let t407 = h_e * t406;
    let t408 = 0.5 * t407;
    let t409 = t404 - t408;
    let t410 = s_e * t409;
    let t411 = 4.0 * t410;
    let t412 = t400 + t411;
    let t413 = t2 * t412;
    let t414 = qe[1] * t413;
    let t415 = t31 * t93;
    let t416 = qe[2] * t415;
    let t417 = 0.75 - s_e;
    let t418 = 1.3333333333333333 - s_e;
    let t419 = t417 * t418;
    let t420 = qe[3] * t419;
    let t421 = s_e * t420;
    let t422 = t421 - t416;
    let t423 = qe[2] * t422;
    let t424 = t2 * t35;
    let t425 = t132 * t424;
    let t426 = h_e * t425;
    let t427 = s_e * t426;
    let t428 = 0.25 * t427;
    let t429 = t428 - t423;
    let t430 = s_e * t429;
    let t431 = 4.0 * t430;
    let t432 = t414 + t431;
    let t433 = s_e * t432;
    let t434 = 0.25 * t433;
    let t435 = t434 - t397;
    let t436 = qde[5] * t435;
    let t437 = t10 * qde[0];
    let t438 = t144 * qde[1];
    let t439 = t17 * qde[2];
    let t440 = t2 * qde[3];
    let t441 = h_e * t440;
    let t442 = 0.5 * t441;
    let t443 = t439 - t442;
    let t444 = s_e * t443;
    let t445 = 2.0 * t444;
    let t446 = t438 + t445;
    let t447 = s_e * t446;
    let t448 = 0.5 * t447;
    let t449 = t437 + t448;
    let t450 = 0.3333333333333333 * t449;
    let t451 = t436 + t450;
    let t452 = qde[5] * t451;
    let t453 = t42 * t241;
    let t454 = p.g * t453;
    let t455 = 0.25 * t454;
    let t456 = t452 - t455;
    let t457 = 0.16666666666666666 * t456;
    let t458 = t457 - t375;
    let t459 = p.m * t458;
    let t460 = 72.0 * t459;
    let t461 = qde[4] * t435;
    let t462 = t0 * t156;
    let t463 = t2 * t462;
    let t464 = t2 * t463;
    let t465 = qde[0] * t464;
    let t466 = t2 * t156;
    let t467 = t2 * t466;
    let t468 = h_e * t467;
    let t469 = qde[1] * t468;
    let t470 = t17 * t156;
    let t471 = qde[2] * t470;
    let t472 = qde[3] * t466;
    let t473 = h_e * t472;
    let t474 = 0.5 * t473;
    let t475 = t471 - t474;
    let t476 = s_e * t475;
    let t477 = 2.0 * t476;
    let t478 = t469 + t477;
    let t479 = s_e * t478;
    let t480 = 0.5 * t479;
    let t481 = t465 + t480;
    let t482 = 0.3333333333333333 * t481;
    let t483 = t461 + t482;
    let t484 = qde[5] * t483;
    let t485 = qe[0] * t193;
    let t486 = qe[2] * t193;
    let t487 = qe[1] * t204;
    let t488 = qe[3] * t212;
    let t489 = 0.5 * t488;
    let t490 = t487 + t489;
    let t491 = 0.6666666666666666 * t490;
    let t492 = t486 - t491;
    let t493 = t485 - t492;
    let t494 = qde[4] * t493;
    let t495 = t35 * qde[3];
    let t496 = s_e * t495;
    let t497 = 0.5 * t496;
    let t498 = t497 - t223;
    let t499 = t222 + t498;
    let t500 = 2.0 * t499;
    let t501 = t221 - t500;
    let t502 = t494 + t501;
    let t503 = qe[4] * t502;
    let t504 = qde[4] * t503;
    let t505 = sin(qe[5]);
    let t506 = t156 * t505;
    let t507 = p.g * t506;
    let t508 = 0.3333333333333333 * t507;
    let t509 = t508 - t504;
    let t510 = 0.25 * t509;
    let t511 = t484 - t510;
    let t512 = p.m * t511;
    let t513 = -24.0 * t512;
    out.mass[0][0] += t8;
    out.mass[0][1] += t16;
    out.mass[1][0] += t16;
    out.mass[0][2] += t22;
    out.mass[2][0] += t22;
    out.mass[0][3] += t26;
    out.mass[3][0] += t26;
    out.mass[0][4] += t47;
    out.mass[4][0] += t47;
    out.mass[0][5] += t50;
    out.mass[5][0] += t50;
    out.mass[1][1] += t57;
    out.mass[1][2] += t63;
    out.mass[2][1] += t63;
    out.mass[1][3] += t67;
    out.mass[3][1] += t67;
    out.mass[1][4] += t83;
    out.mass[4][1] += t83;
    out.mass[1][5] += t87;
    out.mass[5][1] += t87;
    out.mass[2][2] += t92;
    out.mass[2][3] += t97;
    out.mass[3][2] += t97;
    out.mass[2][4] += t101;
    out.mass[4][2] += t101;
    out.mass[2][5] += t105;
    out.mass[5][2] += t105;
    out.mass[3][3] += t108;
    out.mass[3][4] += t111;
    out.mass[4][3] += t111;
    out.mass[3][5] += t116;
    out.mass[5][3] += t116;
    out.mass[4][4] += t141;
    out.mass[4][5] += t160;
    out.mass[5][4] += t160;
    out.mass[5][5] += t186;
    out.rhs[0] += t251;
    out.rhs[1] += t285;
    out.rhs[2] += t297;
    out.rhs[3] += t300;
    out.rhs[4] += t460;
    out.rhs[5] += t513;
}
/// The particle's terms of `mass_matrix` on one element from `x_e` to `x_e + h_e`, added to `out` (186 operations: 29 adds, 156 multiplies, 1 divides, 0 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn mass_matrix_particle(
    p: &Params,
    x_e: f64,
    h_e: f64,
    qe: &[f64; NE],
    _qde: &[f64; NE],
    out: &mut ElementTerms,
) {
    let s_e = (qe[4] - x_e) / h_e;
    let t0 = s_e + 0.5;
    let t1 = t0 * t0;
    let t2 = 1.0 - s_e;
    let t3 = t1 * t2;
    let t4 = t2 * t3;
    let t5 = t2 * t4;
    let t6 = t2 * t5;
    let t7 = t6 * p.m;
    let t8 = 4.0 * t7;
    let t9 = t0 * t2;
    let t10 = t2 * t9;
    let t11 = t2 * t10;
    let t12 = t2 * t11;
    let t13 = t12 * h_e;
    let t14 = s_e * t13;
    let t15 = p.m * t14;
    let t16 = 2.0 * t15;
    let t17 = 1.5 - s_e;
    let t18 = t10 * t17;
    let t19 = s_e * s_e;
    let t20 = t18 * t19;
    let t21 = p.m * t20;
    let t22 = 4.0 * t21;
    let t23 = t11 * h_e;
    let t24 = t19 * t23;
    let t25 = p.m * t24;
    let t26 = -2.0 * t25;
    let t27 = 0.3333333333333333 - s_e;
    let t28 = t2 * t27;
    let t29 = t28 * qe[1];
    let t30 = s_e / h_e;
    let t31 = t2 * t30;
    let t32 = t31 * qe[0];
    let t33 = t31 * qe[2];
    let t34 = 0.6666666666666666 - s_e;
    let t35 = t34 * qe[3];
    let t36 = s_e * t35;
    let t37 = 0.5 * t36;
    let t38 = t37 - t33;
    let t39 = t32 + t38;
    let t40 = 2.0 * t39;
    let t41 = t29 - t40;
    let t42 = t0 * t41;
    let t43 = t2 * t42;
    let t44 = t2 * t43;
    let t45 = p.m * t44;
    let t46 = 6.0 * t45;
    let t47 = t10 * qe[4];
    let t48 = p.m * t47;
    let t49 = 2.0 * t48;
    let t50 = t2 * t2;
    let t51 = t2 * t50;
    let t52 = t2 * t51;
    let t53 = h_e * h_e;
    let t54 = t52 * t53;
    let t55 = t19 * t54;
    let t56 = p.m * t55;
    let t57 = t17 * t50;
    let t58 = h_e * t57;
    let t59 = s_e * t19;
    let t60 = t58 * t59;
    let t61 = p.m * t60;
    let t62 = 2.0 * t61;
    let t63 = t51 * t53;
    let t64 = t59 * t63;
    let t65 = p.m * t64;
    let t66 = -t65;
    let t67 = h_e * t28;
    let t68 = qe[1] * t67;
    let t69 = t2 * qe[0];
    let t70 = t2 * qe[2];
    let t71 = h_e * t35;
    let t72 = 0.5 * t71;
    let t73 = t70 - t72;
    let t74 = t73 - t69;
    let t75 = s_e * t74;
    let t76 = 2.0 * t75;
    let t77 = t68 + t76;
    let t78 = t2 * t77;
    let t79 = t2 * t78;
    let t80 = s_e * t79;
    let t81 = p.m * t80;
    let t82 = 3.0 * t81;
    let t83 = qe[4] * t50;
    let t84 = h_e * t83;
    let t85 = s_e * t84;
    let t86 = p.m * t85;
    let t87 = t17 * t17;
    let t88 = s_e * t59;
    let t89 = t87 * t88;
    let t90 = p.m * t89;
    let t91 = 4.0 * t90;
    let t92 = t2 * t17;
    let t93 = h_e * t92;
    let t94 = t88 * t93;
    let t95 = p.m * t94;
    let t96 = -2.0 * t95;
    let t97 = t17 * t41;
    let t98 = t19 * t97;
    let t99 = p.m * t98;
    let t100 = 6.0 * t99;
    let t101 = t17 * qe[4];
    let t102 = t19 * t101;
    let t103 = p.m * t102;
    let t104 = 2.0 * t103;
    let t105 = t50 * t53;
    let t106 = t88 * t105;
    let t107 = p.m * t106;
    let t108 = t19 * t78;
    let t109 = p.m * t108;
    let t110 = -3.0 * t109;
    let t111 = t2 * qe[4];
    let t112 = h_e * t111;
    let t113 = t19 * t112;
    let t114 = p.m * t113;
    let t115 = -t114;
    let t116 = 4.0 * t39;
    let t117 = t29 - t116;
    let t118 = t27 * t117;
    let t119 = t2 * t118;
    let t120 = qe[1] * t119;
    let t121 = 2.0 * t38;
    let t122 = t32 + t121;
    let t123 = t2 * t122;
    let t124 = t30 * t123;
    let t125 = qe[0] * t124;
    let t126 = t36 - t33;
    let t127 = t2 * t126;
    let t128 = t30 * t127;
    let t129 = qe[2] * t128;
    let t130 = t34 * t34;
    let t131 = qe[3] * qe[3];
    let t132 = t130 * t131;
    let t133 = t19 * t132;
    let t134 = 0.25 * t133;
    let t135 = t129 - t134;
    let t136 = t125 - t135;
    let t137 = 4.0 * t136;
    let t138 = t120 + t137;
    let t139 = p.m * t138;
    let t140 = 9.0 * t139;
    let t141 = t41 * qe[4];
    let t142 = t10 * qe[0];
    let t143 = h_e * t50;
    let t144 = qe[1] * t143;
    let t145 = t17 * qe[2];
    let t146 = t2 * qe[3];
    let t147 = h_e * t146;
    let t148 = 0.5 * t147;
    let t149 = t145 - t148;
    let t150 = s_e * t149;
    let t151 = 2.0 * t150;
    let t152 = t144 + t151;
    let t153 = s_e * t152;
    let t154 = 0.5 * t153;
    let t155 = t142 + t154;
    let t156 = 0.6666666666666666 * t155;
    let t157 = t156 - t141;
    let t158 = p.m * t157;
    let t159 = -3.0 * t158;
    let t160 = t142 + t153;
    let t161 = t0 * t160;
    let t162 = t2 * t161;
    let t163 = t2 * t162;
    let t164 = qe[0] * t163;
    let t165 = 4.0 * t150;
    let t166 = t144 + t165;
    let t167 = t2 * t166;
    let t168 = t2 * t167;
    let t169 = h_e * t168;
    let t170 = qe[1] * t169;
    let t171 = t145 - t147;
    let t172 = t17 * t171;
    let t173 = qe[2] * t172;
    let t174 = t50 * t131;
    let t175 = t53 * t174;
    let t176 = 0.25 * t175;
    let t177 = t173 + t176;
    let t178 = t19 * t177;
    let t179 = 4.0 * t178;
    let t180 = t170 + t179;
    let t181 = t19 * t180;
    let t182 = 0.25 * t181;
    let t183 = t164 + t182;
    let t184 = p.m * t183;
    let t185 = 4.0 * t184;
    out.mass[0][0] += t8;
    out.mass[0][1] += t16;
    out.mass[1][0] += t16;
    out.mass[0][2] += t22;
    out.mass[2][0] += t22;
    out.mass[0][3] += t26;
    out.mass[3][0] += t26;
    out.mass[0][4] += t46;
    out.mass[4][0] += t46;
    out.mass[0][5] += t49;
    out.mass[5][0] += t49;
    out.mass[1][1] += t56;
    out.mass[1][2] += t62;
    out.mass[2][1] += t62;
    out.mass[1][3] += t66;
    out.mass[3][1] += t66;
    out.mass[1][4] += t82;
    out.mass[4][1] += t82;
    out.mass[1][5] += t86;
    out.mass[5][1] += t86;
    out.mass[2][2] += t91;
    out.mass[2][3] += t96;
    out.mass[3][2] += t96;
    out.mass[2][4] += t100;
    out.mass[4][2] += t100;
    out.mass[2][5] += t104;
    out.mass[5][2] += t104;
    out.mass[3][3] += t107;
    out.mass[3][4] += t110;
    out.mass[4][3] += t110;
    out.mass[3][5] += t115;
    out.mass[5][3] += t115;
    out.mass[4][4] += t140;
    out.mass[4][5] += t159;
    out.mass[5][4] += t159;
    out.mass[5][5] += t185;
}
/// Evaluates M, K, r, T, V and the outputs at one state. Assembled over the mesh from one element kernel (239 operations: 65 adds, 171 multiplies, 1 divides, 2 calls per element, 570 operations: 132 adds, 435 multiplies, 1 divides, 2 calls for the particle on its element) and the terms outside the elements (25 operations: 6 adds, 17 multiplies, 0 divides, 2 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn eval(
    p: &Params,
    q: &[f64; N],
    qd: &[f64; N],
    inputs: &[f64; NU],
    out: &mut Output,
) {
    *out = Output::ZERO;
    let t0 = q[U] * q[U];
    let t1 = p.m * t0;
    let t2 = sin(q[THETA]);
    let t3 = t2 * p.g;
    let t4 = qd[THETA] * qd[THETA];
    let t5 = q[U] * t4;
    let t6 = t5 - t3;
    let t7 = p.m * t6;
    let t8 = t7 + inputs[IN_F];
    let t9 = cos(q[THETA]);
    let t10 = p.g * t9;
    let t11 = qd[THETA] * qd[U];
    let t12 = 2.0 * t11;
    let t13 = t10 + t12;
    let t14 = q[U] * t13;
    let t15 = p.m * t14;
    let t16 = t15 - inputs[IN_TAU];
    let t17 = -t16;
    let t18 = t0 * t4;
    let t19 = qd[U] * qd[U];
    let t20 = t18 + t19;
    let t21 = p.m * t20;
    let t22 = 0.5 * t21;
    let t23 = q[U] * t3;
    let t24 = p.m * t23;
    out.mass[U][U] = p.m;
    out.mass[THETA][THETA] = t1;
    out.rhs[U] = t8;
    out.rhs[THETA] = t17;
    out.kinetic = t22;
    out.potential = t24;
    out.outputs[OUT_TIP_DEFLECTION] = q[Q15];
    let nodes = mesh_nodes(p);
    let h_e = element_length(p);
    for e in 0..ELEMENTS {
        let (qe, qde) = element_state(q, qd, e);
        let mut t = ElementTerms::ZERO;
        eval_element(p, nodes[e], h_e, &qe, &qde, &mut t);
        if e == locate(&nodes, q[U]) {
            eval_particle(p, nodes[e], h_e, &qe, &qde, &mut t);
        }
        for i in 0..NE {
            let Some(gi) = element_dof(e, i) else { continue };
            for j in 0..NE {
                if let Some(gj) = element_dof(e, j) {
                    out.mass[gi][gj] += t.mass[i][j];
                }
            }
        }
        for i in 0..NE {
            let Some(gi) = element_dof(e, i) else { continue };
            for j in 0..NE {
                if let Some(gj) = element_dof(e, j) {
                    out.stiffness[gi][gj] += t.stiffness[i][j];
                }
            }
        }
        for i in 0..NE {
            if let Some(gi) = element_dof(e, i) {
                out.rhs[gi] += t.rhs[i];
            }
        }
        out.kinetic += t.kinetic;
        out.potential += t.potential;
    }
}
/// Evaluates M(q) and r(q, q', inputs) alone, what a time step needs besides the constant K. Assembled over the mesh from one element kernel (148 operations: 38 adds, 108 multiplies, 0 divides, 2 calls per element, 514 operations: 118 adds, 393 multiplies, 1 divides, 2 calls for the particle on its element) and the terms outside the elements (18 operations: 5 adds, 11 multiplies, 0 divides, 2 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn mass_and_rhs(
    p: &Params,
    q: &[f64; N],
    qd: &[f64; N],
    inputs: &[f64; NU],
    mass: &mut [[f64; N]; N],
    rhs: &mut [f64; N],
) {
    *mass = [[0.0; N]; N];
    *rhs = [0.0; N];
    let t0 = q[U] * q[U];
    let t1 = p.m * t0;
    let t2 = sin(q[THETA]);
    let t3 = t2 * p.g;
    let t4 = qd[THETA] * qd[THETA];
    let t5 = q[U] * t4;
    let t6 = t5 - t3;
    let t7 = p.m * t6;
    let t8 = t7 + inputs[IN_F];
    let t9 = cos(q[THETA]);
    let t10 = p.g * t9;
    let t11 = qd[THETA] * qd[U];
    let t12 = 2.0 * t11;
    let t13 = t10 + t12;
    let t14 = q[U] * t13;
    let t15 = p.m * t14;
    let t16 = t15 - inputs[IN_TAU];
    let t17 = -t16;
    mass[U][U] = p.m;
    mass[THETA][THETA] = t1;
    rhs[U] = t8;
    rhs[THETA] = t17;
    let nodes = mesh_nodes(p);
    let h_e = element_length(p);
    for e in 0..ELEMENTS {
        let (qe, qde) = element_state(q, qd, e);
        let mut t = ElementTerms::ZERO;
        mass_and_rhs_element(p, nodes[e], h_e, &qe, &qde, &mut t);
        if e == locate(&nodes, q[U]) {
            mass_and_rhs_particle(p, nodes[e], h_e, &qe, &qde, &mut t);
        }
        for i in 0..NE {
            let Some(gi) = element_dof(e, i) else { continue };
            for j in 0..NE {
                if let Some(gj) = element_dof(e, j) {
                    mass[gi][gj] += t.mass[i][j];
                }
            }
        }
        for i in 0..NE {
            if let Some(gi) = element_dof(e, i) {
                rhs[gi] += t.rhs[i];
            }
        }
    }
}
/// Evaluates the mass matrix M(q) alone. Assembled over the mesh from one element kernel (66 operations: 16 adds, 50 multiplies, 0 divides, 0 calls per element, 186 operations: 29 adds, 156 multiplies, 1 divides, 0 calls for the particle on its element) and the terms outside the elements (2 operations: 0 adds, 2 multiplies, 0 divides, 0 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn mass_matrix(p: &Params, q: &[f64; N], out: &mut [[f64; N]; N]) {
    *out = [[0.0; N]; N];
    let t0 = q[U] * q[U];
    let t1 = p.m * t0;
    out[U][U] = p.m;
    out[THETA][THETA] = t1;
    let nodes = mesh_nodes(p);
    let h_e = element_length(p);
    for e in 0..ELEMENTS {
        let (qe, qde) = element_state(q, &[0.0; N], e);
        let mut t = ElementTerms::ZERO;
        mass_matrix_element(p, nodes[e], h_e, &qe, &qde, &mut t);
        if e == locate(&nodes, q[U]) {
            mass_matrix_particle(p, nodes[e], h_e, &qe, &qde, &mut t);
        }
        for i in 0..NE {
            let Some(gi) = element_dof(e, i) else { continue };
            for j in 0..NE {
                if let Some(gj) = element_dof(e, j) {
                    out[gi][gj] += t.mass[i][j];
                }
            }
        }
    }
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
    out[U] = inputs[IN_F];
    out[THETA] = inputs[IN_TAU];
}
/// Evaluates the power `q' . dD/dq'` the dissipation function `D` takes out of the system (zero without `dissipation` items), so that `d(T + V)/dt = Q . q' - P`.
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn dissipated_power(_p: &Params, _q: &[f64; N], _qd: &[f64; N], out: &mut f64) {
    *out = 0.0;
}
/// The model `beam_particle_8` as a `flexlink_kernel_api::Kernel`, for `flexlink::Compiled`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Kernel;
impl ::flexlink_kernel_api::Kernel<N> for Kernel {
    type Params = Params;
    const NAME: &'static str = "beam_particle_8";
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
