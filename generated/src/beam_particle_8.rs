// @generated from model/beam_particle_8.flex by flexlink generate; do not edit.
// eval: 7 outputs, 24 temporaries, 5 adds, 17 multiplies, 0 divides, 2 calls
// mass_and_rhs: 4 outputs, 17 temporaries, 4 adds, 11 multiplies, 0 divides, 2 calls
// mass_matrix: 2 outputs, 2 temporaries, 0 adds, 2 multiplies, 0 divides, 0 calls
// eval_element: 50 outputs, 239 temporaries, 65 adds, 171 multiplies, 1 divides, 2 calls
// mass_and_rhs_element: 27 outputs, 148 temporaries, 38 adds, 108 multiplies, 0 divides, 2 calls
// mass_matrix_element: 21 outputs, 66 temporaries, 16 adds, 50 multiplies, 0 divides, 0 calls
// eval_particle: 50 outputs, 167 temporaries, 47 adds, 117 multiplies, 1 divides, 2 calls
// mass_and_rhs_particle: 27 outputs, 145 temporaries, 40 adds, 102 multiplies, 1 divides, 2 calls
// mass_matrix_particle: 21 outputs, 76 temporaries, 18 adds, 57 multiplies, 1 divides, 0 calls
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
/// Units of the coordinates as the model declares them (`""` where it gives none).
pub const COORDINATE_UNITS: [&str; N] = [
    "m",
    "rad",
    "m",
    "rad",
    "m",
    "rad",
    "m",
    "rad",
    "m",
    "rad",
    "m",
    "rad",
    "m",
    "rad",
    "m",
    "rad",
    "m",
    "rad",
];
/// Units of the inputs.
pub const INPUT_UNITS: [&str; NU] = ["N m", "N"];
/// Units of the outputs.
pub const OUTPUT_UNITS: [&str; NO] = ["m"];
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
/// One element's exact derivatives in its own coordinates: rows are element equations,
/// columns element coordinates ([`element_dof`] maps both to the model's).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ElementJacobians {
    /// `dr_i/dq_j` of the element's terms.
    pub rhs_position: [[f64; NE]; NE],
    /// `dr_i/dq'_j` of the element's terms.
    pub rhs_velocity: [[f64; NE]; NE],
    /// `sum_k dM_ik/dq_j qdd_k` of the element's terms.
    pub mass_position: [[f64; NE]; NE],
}
impl ElementJacobians {
    /// All zeros, a buffer to add the derivatives of one element into.
    pub const ZERO: ElementJacobians = ElementJacobians {
        rhs_position: [[0.0; NE]; NE],
        rhs_velocity: [[0.0; NE]; NE],
        mass_position: [[0.0; NE]; NE],
    };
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
/// The particle's terms of `eval` on one element from `x_e` to `x_e + h_e`, added to `out` (167 operations: 47 adds, 117 multiplies, 1 divides, 2 calls).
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
    let t1 = 1.0 - s_e;
    let t2 = t0 * t1;
    let t3 = t1 * t2;
    let t4 = -2.0 * t3;
    let t5 = t1 * t1;
    let t6 = t5 * h_e;
    let t7 = s_e * t6;
    let t8 = -t7;
    let t9 = 1.5 - s_e;
    let t10 = s_e * s_e;
    let t11 = t9 * t10;
    let t12 = -2.0 * t11;
    let t13 = t1 * h_e;
    let t14 = t10 * t13;
    let t15 = t4 * qe[0];
    let t16 = t8 * qe[1];
    let t17 = t12 * qe[2];
    let t18 = t14 * qe[3];
    let t19 = t17 + t18;
    let t20 = t16 + t19;
    let t21 = t15 + t20;
    let t22 = 1.0 / h_e;
    let t23 = s_e * t22;
    let t24 = t1 * t23;
    let t25 = 6.0 * t24;
    let t26 = 0.3333333333333333 - s_e;
    let t27 = t1 * t26;
    let t28 = -3.0 * t27;
    let t29 = 0.6666666666666666 - s_e;
    let t30 = s_e * t29;
    let t31 = 3.0 * t30;
    let t32 = qe[0] - qe[2];
    let t33 = t25 * t32;
    let t34 = qe[1] * t28;
    let t35 = qe[3] * t31;
    let t36 = t34 + t35;
    let t37 = t33 + t36;
    let t38 = t4 * qde[0];
    let t39 = t8 * qde[1];
    let t40 = t12 * qde[2];
    let t41 = t14 * qde[3];
    let t42 = t40 + t41;
    let t43 = t39 + t42;
    let t44 = t38 + t43;
    let t45 = 2.0 * t23;
    let t46 = t45 - t22;
    let t47 = t22 * t46;
    let t48 = -6.0 * t47;
    let t49 = 1.5 * t23;
    let t50 = t49 - t22;
    let t51 = -4.0 * t50;
    let t52 = 3.0 * t23;
    let t53 = t52 - t22;
    let t54 = -2.0 * t53;
    let t55 = t32 * t48;
    let t56 = qe[1] * t51;
    let t57 = qe[3] * t54;
    let t58 = t56 + t57;
    let t59 = t55 + t58;
    let t60 = qde[0] - qde[2];
    let t61 = t25 * t60;
    let t62 = t28 * qde[1];
    let t63 = t31 * qde[3];
    let t64 = t62 + t63;
    let t65 = t61 + t64;
    let t66 = t4 * t4;
    let t67 = p.m * t66;
    let t68 = t8 * p.m;
    let t69 = t4 * t68;
    let t70 = t12 * p.m;
    let t71 = t4 * t70;
    let t72 = t14 * p.m;
    let t73 = t4 * t72;
    let t74 = t37 * p.m;
    let t75 = t4 * t74;
    let t76 = p.m * qe[4];
    let t77 = t4 * t76;
    let t78 = -t77;
    let t79 = t8 * t8;
    let t80 = p.m * t79;
    let t81 = t8 * t70;
    let t82 = t8 * t72;
    let t83 = t8 * t74;
    let t84 = t8 * t76;
    let t85 = -t84;
    let t86 = t12 * t12;
    let t87 = p.m * t86;
    let t88 = t12 * t72;
    let t89 = t12 * t74;
    let t90 = t12 * t76;
    let t91 = -t90;
    let t92 = t14 * t14;
    let t93 = p.m * t92;
    let t94 = t14 * t74;
    let t95 = t14 * t76;
    let t96 = -t95;
    let t97 = t37 * t37;
    let t98 = p.m * t97;
    let t99 = t37 * qe[4];
    let t100 = t99 - t21;
    let t101 = p.m * t100;
    let t102 = -t101;
    let t103 = t21 * t21;
    let t104 = p.m * t103;
    let t105 = t59 * qde[4];
    let t106 = t65 - qde[5];
    let t107 = 2.0 * t106;
    let t108 = t105 + t107;
    let t109 = qde[4] * t108;
    let t110 = qde[5] * qde[5];
    let t111 = t21 * t110;
    let t112 = cos(qe[5]);
    let t113 = t112 * p.g;
    let t114 = t111 + t113;
    let t115 = t114 - t109;
    let t116 = p.m * t115;
    let t117 = t4 * t116;
    let t118 = t8 * t116;
    let t119 = t12 * t116;
    let t120 = t14 * t116;
    let t121 = 2.0 * t65;
    let t122 = t105 + t121;
    let t123 = qde[4] * t122;
    let t124 = t114 - t123;
    let t125 = t37 * t124;
    let t126 = t44 * qde[5];
    let t127 = 2.0 * t126;
    let t128 = t125 - t127;
    let t129 = p.m * t128;
    let t130 = qe[4] * t122;
    let t131 = t21 * qde[5];
    let t132 = t37 * t131;
    let t133 = 2.0 * t132;
    let t134 = t133 - t130;
    let t135 = qde[4] * t134;
    let t136 = sin(qe[5]);
    let t137 = p.g * t136;
    let t138 = 0.5 * t137;
    let t139 = t126 + t138;
    let t140 = t21 * t139;
    let t141 = 2.0 * t140;
    let t142 = t135 + t141;
    let t143 = p.m * t142;
    let t144 = -t143;
    let t145 = t37 * qde[4];
    let t146 = qe[4] * qde[5];
    let t147 = t146 - t44;
    let t148 = 2.0 * t147;
    let t149 = t145 - t148;
    let t150 = t37 * t149;
    let t151 = 2.0 * t131;
    let t152 = t150 + t151;
    let t153 = qde[4] * t152;
    let t154 = t103 * qde[5];
    let t155 = t44 * qe[4];
    let t156 = 2.0 * t155;
    let t157 = t156 - t154;
    let t158 = qde[5] * t157;
    let t159 = t44 * t44;
    let t160 = t158 - t159;
    let t161 = t160 - t153;
    let t162 = p.m * t161;
    let t163 = -0.5 * t162;
    let t164 = t21 * t113;
    let t165 = p.m * t164;
    let t166 = -t165;
    out.mass[0][0] += t67;
    out.mass[0][1] += t69;
    out.mass[1][0] += t69;
    out.mass[0][2] += t71;
    out.mass[2][0] += t71;
    out.mass[0][3] += t73;
    out.mass[3][0] += t73;
    out.mass[0][4] += t75;
    out.mass[4][0] += t75;
    out.mass[0][5] += t78;
    out.mass[5][0] += t78;
    out.mass[1][1] += t80;
    out.mass[1][2] += t81;
    out.mass[2][1] += t81;
    out.mass[1][3] += t82;
    out.mass[3][1] += t82;
    out.mass[1][4] += t83;
    out.mass[4][1] += t83;
    out.mass[1][5] += t85;
    out.mass[5][1] += t85;
    out.mass[2][2] += t87;
    out.mass[2][3] += t88;
    out.mass[3][2] += t88;
    out.mass[2][4] += t89;
    out.mass[4][2] += t89;
    out.mass[2][5] += t91;
    out.mass[5][2] += t91;
    out.mass[3][3] += t93;
    out.mass[3][4] += t94;
    out.mass[4][3] += t94;
    out.mass[3][5] += t96;
    out.mass[5][3] += t96;
    out.mass[4][4] += t98;
    out.mass[4][5] += t102;
    out.mass[5][4] += t102;
    out.mass[5][5] += t104;
    out.rhs[0] += t117;
    out.rhs[1] += t118;
    out.rhs[2] += t119;
    out.rhs[3] += t120;
    out.rhs[4] += t129;
    out.rhs[5] += t144;
    out.kinetic += t163;
    out.potential += t166;
}
/// The particle's terms of `mass_and_rhs` on one element from `x_e` to `x_e + h_e`, added to `out` (145 operations: 40 adds, 102 multiplies, 1 divides, 2 calls).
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
    let t1 = 1.0 - s_e;
    let t2 = t0 * t1;
    let t3 = t1 * t2;
    let t4 = -2.0 * t3;
    let t5 = t1 * t1;
    let t6 = t5 * h_e;
    let t7 = s_e * t6;
    let t8 = -t7;
    let t9 = 1.5 - s_e;
    let t10 = s_e * s_e;
    let t11 = t9 * t10;
    let t12 = -2.0 * t11;
    let t13 = t1 * h_e;
    let t14 = t10 * t13;
    let t15 = t4 * qe[0];
    let t16 = t8 * qe[1];
    let t17 = t12 * qe[2];
    let t18 = t14 * qe[3];
    let t19 = t17 + t18;
    let t20 = t16 + t19;
    let t21 = t15 + t20;
    let t22 = 1.0 / h_e;
    let t23 = s_e * t22;
    let t24 = t1 * t23;
    let t25 = 6.0 * t24;
    let t26 = 0.3333333333333333 - s_e;
    let t27 = t1 * t26;
    let t28 = -3.0 * t27;
    let t29 = 0.6666666666666666 - s_e;
    let t30 = s_e * t29;
    let t31 = 3.0 * t30;
    let t32 = qe[0] - qe[2];
    let t33 = t25 * t32;
    let t34 = qe[1] * t28;
    let t35 = qe[3] * t31;
    let t36 = t34 + t35;
    let t37 = t33 + t36;
    let t38 = t4 * qde[0];
    let t39 = t8 * qde[1];
    let t40 = t12 * qde[2];
    let t41 = t14 * qde[3];
    let t42 = t40 + t41;
    let t43 = t39 + t42;
    let t44 = t38 + t43;
    let t45 = 2.0 * t23;
    let t46 = t45 - t22;
    let t47 = t22 * t46;
    let t48 = -6.0 * t47;
    let t49 = 1.5 * t23;
    let t50 = t49 - t22;
    let t51 = -4.0 * t50;
    let t52 = 3.0 * t23;
    let t53 = t52 - t22;
    let t54 = -2.0 * t53;
    let t55 = t32 * t48;
    let t56 = qe[1] * t51;
    let t57 = qe[3] * t54;
    let t58 = t56 + t57;
    let t59 = t55 + t58;
    let t60 = qde[0] - qde[2];
    let t61 = t25 * t60;
    let t62 = t28 * qde[1];
    let t63 = t31 * qde[3];
    let t64 = t62 + t63;
    let t65 = t61 + t64;
    let t66 = t4 * t4;
    let t67 = p.m * t66;
    let t68 = t8 * p.m;
    let t69 = t4 * t68;
    let t70 = t12 * p.m;
    let t71 = t4 * t70;
    let t72 = t14 * p.m;
    let t73 = t4 * t72;
    let t74 = t37 * p.m;
    let t75 = t4 * t74;
    let t76 = p.m * qe[4];
    let t77 = t4 * t76;
    let t78 = -t77;
    let t79 = t8 * t8;
    let t80 = p.m * t79;
    let t81 = t8 * t70;
    let t82 = t8 * t72;
    let t83 = t8 * t74;
    let t84 = t8 * t76;
    let t85 = -t84;
    let t86 = t12 * t12;
    let t87 = p.m * t86;
    let t88 = t12 * t72;
    let t89 = t12 * t74;
    let t90 = t12 * t76;
    let t91 = -t90;
    let t92 = t14 * t14;
    let t93 = p.m * t92;
    let t94 = t14 * t74;
    let t95 = t14 * t76;
    let t96 = -t95;
    let t97 = t37 * t37;
    let t98 = p.m * t97;
    let t99 = t37 * qe[4];
    let t100 = t99 - t21;
    let t101 = p.m * t100;
    let t102 = -t101;
    let t103 = t21 * t21;
    let t104 = p.m * t103;
    let t105 = t59 * qde[4];
    let t106 = t65 - qde[5];
    let t107 = 2.0 * t106;
    let t108 = t105 + t107;
    let t109 = qde[4] * t108;
    let t110 = qde[5] * qde[5];
    let t111 = t21 * t110;
    let t112 = cos(qe[5]);
    let t113 = t112 * p.g;
    let t114 = t111 + t113;
    let t115 = t114 - t109;
    let t116 = p.m * t115;
    let t117 = t4 * t116;
    let t118 = t8 * t116;
    let t119 = t12 * t116;
    let t120 = t14 * t116;
    let t121 = 2.0 * t65;
    let t122 = t105 + t121;
    let t123 = qde[4] * t122;
    let t124 = t114 - t123;
    let t125 = t37 * t124;
    let t126 = t44 * qde[5];
    let t127 = 2.0 * t126;
    let t128 = t125 - t127;
    let t129 = p.m * t128;
    let t130 = qe[4] * t122;
    let t131 = t21 * qde[5];
    let t132 = t37 * t131;
    let t133 = 2.0 * t132;
    let t134 = t133 - t130;
    let t135 = qde[4] * t134;
    let t136 = sin(qe[5]);
    let t137 = p.g * t136;
    let t138 = 0.5 * t137;
    let t139 = t126 + t138;
    let t140 = t21 * t139;
    let t141 = 2.0 * t140;
    let t142 = t135 + t141;
    let t143 = p.m * t142;
    let t144 = -t143;
    out.mass[0][0] += t67;
    out.mass[0][1] += t69;
    out.mass[1][0] += t69;
    out.mass[0][2] += t71;
    out.mass[2][0] += t71;
    out.mass[0][3] += t73;
    out.mass[3][0] += t73;
    out.mass[0][4] += t75;
    out.mass[4][0] += t75;
    out.mass[0][5] += t78;
    out.mass[5][0] += t78;
    out.mass[1][1] += t80;
    out.mass[1][2] += t81;
    out.mass[2][1] += t81;
    out.mass[1][3] += t82;
    out.mass[3][1] += t82;
    out.mass[1][4] += t83;
    out.mass[4][1] += t83;
    out.mass[1][5] += t85;
    out.mass[5][1] += t85;
    out.mass[2][2] += t87;
    out.mass[2][3] += t88;
    out.mass[3][2] += t88;
    out.mass[2][4] += t89;
    out.mass[4][2] += t89;
    out.mass[2][5] += t91;
    out.mass[5][2] += t91;
    out.mass[3][3] += t93;
    out.mass[3][4] += t94;
    out.mass[4][3] += t94;
    out.mass[3][5] += t96;
    out.mass[5][3] += t96;
    out.mass[4][4] += t98;
    out.mass[4][5] += t102;
    out.mass[5][4] += t102;
    out.mass[5][5] += t104;
    out.rhs[0] += t117;
    out.rhs[1] += t118;
    out.rhs[2] += t119;
    out.rhs[3] += t120;
    out.rhs[4] += t129;
    out.rhs[5] += t144;
}
/// The particle's terms of `mass_matrix` on one element from `x_e` to `x_e + h_e`, added to `out` (76 operations: 18 adds, 57 multiplies, 1 divides, 0 calls).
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
    let t1 = 1.0 - s_e;
    let t2 = t0 * t1;
    let t3 = t1 * t2;
    let t4 = -2.0 * t3;
    let t5 = t1 * t1;
    let t6 = t5 * h_e;
    let t7 = s_e * t6;
    let t8 = -t7;
    let t9 = 1.5 - s_e;
    let t10 = s_e * s_e;
    let t11 = t9 * t10;
    let t12 = -2.0 * t11;
    let t13 = t1 * h_e;
    let t14 = t10 * t13;
    let t15 = t4 * qe[0];
    let t16 = t8 * qe[1];
    let t17 = t12 * qe[2];
    let t18 = t14 * qe[3];
    let t19 = t17 + t18;
    let t20 = t16 + t19;
    let t21 = t15 + t20;
    let t22 = s_e / h_e;
    let t23 = t1 * t22;
    let t24 = 6.0 * t23;
    let t25 = 0.3333333333333333 - s_e;
    let t26 = t1 * t25;
    let t27 = -3.0 * t26;
    let t28 = 0.6666666666666666 - s_e;
    let t29 = s_e * t28;
    let t30 = 3.0 * t29;
    let t31 = qe[0] - qe[2];
    let t32 = t24 * t31;
    let t33 = qe[1] * t27;
    let t34 = qe[3] * t30;
    let t35 = t33 + t34;
    let t36 = t32 + t35;
    let t37 = t4 * t4;
    let t38 = p.m * t37;
    let t39 = t8 * p.m;
    let t40 = t4 * t39;
    let t41 = t12 * p.m;
    let t42 = t4 * t41;
    let t43 = t14 * p.m;
    let t44 = t4 * t43;
    let t45 = t36 * p.m;
    let t46 = t4 * t45;
    let t47 = p.m * qe[4];
    let t48 = t4 * t47;
    let t49 = -t48;
    let t50 = t8 * t8;
    let t51 = p.m * t50;
    let t52 = t8 * t41;
    let t53 = t8 * t43;
    let t54 = t8 * t45;
    let t55 = t8 * t47;
    let t56 = -t55;
    let t57 = t12 * t12;
    let t58 = p.m * t57;
    let t59 = t12 * t43;
    let t60 = t12 * t45;
    let t61 = t12 * t47;
    let t62 = -t61;
    let t63 = t14 * t14;
    let t64 = p.m * t63;
    let t65 = t14 * t45;
    let t66 = t14 * t47;
    let t67 = -t66;
    let t68 = t36 * t36;
    let t69 = p.m * t68;
    let t70 = t36 * qe[4];
    let t71 = t70 - t21;
    let t72 = p.m * t71;
    let t73 = -t72;
    let t74 = t21 * t21;
    let t75 = p.m * t74;
    out.mass[0][0] += t38;
    out.mass[0][1] += t40;
    out.mass[1][0] += t40;
    out.mass[0][2] += t42;
    out.mass[2][0] += t42;
    out.mass[0][3] += t44;
    out.mass[3][0] += t44;
    out.mass[0][4] += t46;
    out.mass[4][0] += t46;
    out.mass[0][5] += t49;
    out.mass[5][0] += t49;
    out.mass[1][1] += t51;
    out.mass[1][2] += t52;
    out.mass[2][1] += t52;
    out.mass[1][3] += t53;
    out.mass[3][1] += t53;
    out.mass[1][4] += t54;
    out.mass[4][1] += t54;
    out.mass[1][5] += t56;
    out.mass[5][1] += t56;
    out.mass[2][2] += t58;
    out.mass[2][3] += t59;
    out.mass[3][2] += t59;
    out.mass[2][4] += t60;
    out.mass[4][2] += t60;
    out.mass[2][5] += t62;
    out.mass[5][2] += t62;
    out.mass[3][3] += t64;
    out.mass[3][4] += t65;
    out.mass[4][3] += t65;
    out.mass[3][5] += t67;
    out.mass[5][3] += t67;
    out.mass[4][4] += t69;
    out.mass[4][5] += t73;
    out.mass[5][4] += t73;
    out.mass[5][5] += t75;
}
/// Evaluates M, K, r, T, V and the outputs at one state. Assembled over the mesh from one element kernel (239 operations: 65 adds, 171 multiplies, 1 divides, 2 calls per element, 167 operations: 47 adds, 117 multiplies, 1 divides, 2 calls for the particle on its element) and the terms outside the elements (24 operations: 5 adds, 17 multiplies, 0 divides, 2 calls).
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
    let t16 = inputs[IN_TAU] - t15;
    let t17 = t0 * t4;
    let t18 = qd[U] * qd[U];
    let t19 = t17 + t18;
    let t20 = p.m * t19;
    let t21 = 0.5 * t20;
    let t22 = q[U] * t3;
    let t23 = p.m * t22;
    out.mass[U][U] = p.m;
    out.mass[THETA][THETA] = t1;
    out.rhs[U] = t8;
    out.rhs[THETA] = t16;
    out.kinetic = t21;
    out.potential = t23;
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
/// Evaluates M(q) and r(q, q', inputs) alone, what a time step needs besides the constant K. Assembled over the mesh from one element kernel (148 operations: 38 adds, 108 multiplies, 0 divides, 2 calls per element, 145 operations: 40 adds, 102 multiplies, 1 divides, 2 calls for the particle on its element) and the terms outside the elements (17 operations: 4 adds, 11 multiplies, 0 divides, 2 calls).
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
    let t16 = inputs[IN_TAU] - t15;
    mass[U][U] = p.m;
    mass[THETA][THETA] = t1;
    rhs[U] = t8;
    rhs[THETA] = t16;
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
/// Evaluates the mass matrix M(q) alone. Assembled over the mesh from one element kernel (66 operations: 16 adds, 50 multiplies, 0 divides, 0 calls per element, 76 operations: 18 adds, 57 multiplies, 1 divides, 0 calls for the particle on its element) and the terms outside the elements (2 operations: 0 adds, 2 multiplies, 0 divides, 0 calls).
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
/// The element's terms of `jacobians` on one element from `x_e` to `x_e + h_e`, added to `out` (174 operations: 36 adds, 136 multiplies, 0 divides, 2 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn jacobians_element(
    p: &Params,
    x_e: f64,
    h_e: f64,
    qe: &[f64; NE],
    qde: &[f64; NE],
    qdde: &[f64; NE],
    out: &mut ElementJacobians,
) {
    let t0 = qde[5] * qde[5];
    let t1 = t0 * h_e;
    let t2 = t1 * p.rho_a;
    let t3 = 0.37142857142857144 * t2;
    let t4 = h_e * h_e;
    let t5 = t0 * t4;
    let t6 = p.rho_a * t5;
    let t7 = 0.05238095238095238 * t6;
    let t8 = 0.12857142857142856 * t2;
    let t9 = -0.030952380952380953 * t6;
    let t10 = sin(qe[5]);
    let t11 = t10 * p.g;
    let t12 = h_e * t11;
    let t13 = p.rho_a * t12;
    let t14 = 0.5 * t13;
    let t15 = h_e * t4;
    let t16 = t0 * t15;
    let t17 = p.rho_a * t16;
    let t18 = 0.009523809523809525 * t17;
    let t19 = 0.030952380952380953 * t6;
    let t20 = -0.007142857142857143 * t17;
    let t21 = t4 * t11;
    let t22 = p.rho_a * t21;
    let t23 = 0.08333333333333333 * t22;
    let t24 = -0.05238095238095238 * t6;
    let t25 = -0.08333333333333333 * t22;
    let t26 = 0.5909090909090909 * qde[3];
    let t27 = qde[1] - t26;
    let t28 = h_e * t27;
    let t29 = 0.4074074074074074 * t28;
    let t30 = qde[2] + t29;
    let t31 = 0.34615384615384615 * t30;
    let t32 = qde[0] + t31;
    let t33 = qde[5] * t32;
    let t34 = 0.6730769230769231 * t11;
    let t35 = t33 - t34;
    let t36 = h_e * t35;
    let t37 = p.rho_a * t36;
    let t38 = -0.7428571428571429 * t37;
    let t39 = 0.75 * qde[3];
    let t40 = qde[1] - t39;
    let t41 = h_e * t40;
    let t42 = 0.3076923076923077 * t41;
    let t43 = qde[2] + t42;
    let t44 = 0.5909090909090909 * t43;
    let t45 = qde[0] + t44;
    let t46 = qde[5] * t45;
    let t47 = 0.7954545454545454 * t11;
    let t48 = t46 - t47;
    let t49 = t4 * t48;
    let t50 = p.rho_a * t49;
    let t51 = -0.10476190476190476 * t50;
    let t52 = 1.6923076923076923 * qde[3];
    let t53 = qde[1] - t52;
    let t54 = h_e * t53;
    let t55 = 0.08333333333333333 * t54;
    let t56 = qde[2] + t55;
    let t57 = 2.888888888888889 * t56;
    let t58 = qde[0] + t57;
    let t59 = qde[5] * t58;
    let t60 = 1.9444444444444444 * t11;
    let t61 = t59 - t60;
    let t62 = h_e * t61;
    let t63 = p.rho_a * t62;
    let t64 = -0.2571428571428571 * t63;
    let t65 = 1.3333333333333333 * qde[3];
    let t66 = qde[1] - t65;
    let t67 = h_e * t66;
    let t68 = 0.13636363636363635 * t67;
    let t69 = qde[2] + t68;
    let t70 = 1.6923076923076923 * t69;
    let t71 = qde[0] + t70;
    let t72 = qde[5] * t71;
    let t73 = 1.3461538461538463 * t11;
    let t74 = t72 - t73;
    let t75 = t4 * t74;
    let t76 = p.rho_a * t75;
    let t77 = 0.06190476190476191 * t76;
    let t78 = cos(qe[5]);
    let t79 = t78 * qe[1];
    let t80 = t78 * qe[3];
    let t81 = 6.0 * t10;
    let t82 = t81 - t80;
    let t83 = t79 + t82;
    let t84 = h_e * t83;
    let t85 = t10 * x_e;
    let t86 = qe[0] + qe[2];
    let t87 = t78 * t86;
    let t88 = 0.5 * t87;
    let t89 = t85 + t88;
    let t90 = 12.0 * t89;
    let t91 = t84 + t90;
    let t92 = p.g * t91;
    let t93 = h_e * t92;
    let t94 = p.rho_a * t93;
    let t95 = 0.08333333333333333 * t94;
    let t96 = 0.5909090909090909 * qe[3];
    let t97 = qe[1] - t96;
    let t98 = h_e * t97;
    let t99 = 0.34615384615384615 * qe[2];
    let t100 = qe[0] + t99;
    let t101 = 7.090909090909091 * t100;
    let t102 = t98 + t101;
    let t103 = qde[5] * t102;
    let t104 = h_e * t103;
    let t105 = p.rho_a * t104;
    let t106 = 0.10476190476190476 * t105;
    let t107 = 0.75 * qe[3];
    let t108 = qe[1] - t107;
    let t109 = h_e * t108;
    let t110 = 0.5909090909090909 * qe[2];
    let t111 = qe[0] + t110;
    let t112 = 5.5 * t111;
    let t113 = t109 + t112;
    let t114 = qde[5] * t113;
    let t115 = t4 * t114;
    let t116 = p.rho_a * t115;
    let t117 = 0.01904761904761905 * t116;
    let t118 = 1.6923076923076923 * qe[3];
    let t119 = qe[1] - t118;
    let t120 = h_e * t119;
    let t121 = 2.888888888888889 * qe[2];
    let t122 = qe[0] + t121;
    let t123 = 4.153846153846154 * t122;
    let t124 = t120 + t123;
    let t125 = qde[5] * t124;
    let t126 = h_e * t125;
    let t127 = p.rho_a * t126;
    let t128 = 0.06190476190476191 * t127;
    let t129 = 1.3333333333333333 * qe[3];
    let t130 = qe[1] - t129;
    let t131 = h_e * t130;
    let t132 = 1.6923076923076923 * qe[2];
    let t133 = qe[0] + t132;
    let t134 = 4.333333333333333 * t133;
    let t135 = t131 + t134;
    let t136 = qde[5] * t135;
    let t137 = t4 * t136;
    let t138 = p.rho_a * t137;
    let t139 = -0.014285714285714285 * t138;
    let t140 = -0.10476190476190476 * t105;
    let t141 = -0.01904761904761905 * t116;
    let t142 = -0.06190476190476191 * t127;
    let t143 = 0.014285714285714285 * t138;
    let t144 = qde[0] * t102;
    let t145 = qde[2] * t124;
    let t146 = qde[1] * t113;
    let t147 = qde[3] * t135;
    let t148 = 0.75 * t147;
    let t149 = t146 - t148;
    let t150 = h_e * t149;
    let t151 = 0.3076923076923077 * t150;
    let t152 = t145 + t151;
    let t153 = 0.5909090909090909 * t152;
    let t154 = t144 + t153;
    let t155 = h_e * t154;
    let t156 = p.rho_a * t155;
    let t157 = -0.10476190476190476 * t156;
    let t158 = t102 * qdde[5];
    let t159 = h_e * t158;
    let t160 = p.rho_a * t159;
    let t161 = 0.10476190476190476 * t160;
    let t162 = t113 * qdde[5];
    let t163 = t4 * t162;
    let t164 = p.rho_a * t163;
    let t165 = 0.01904761904761905 * t164;
    let t166 = t124 * qdde[5];
    let t167 = h_e * t166;
    let t168 = p.rho_a * t167;
    let t169 = 0.06190476190476191 * t168;
    let t170 = t135 * qdde[5];
    let t171 = t4 * t170;
    let t172 = p.rho_a * t171;
    let t173 = -0.014285714285714285 * t172;
    out.rhs_position[0][0] += t3;
    out.rhs_position[0][1] += t7;
    out.rhs_position[0][2] += t8;
    out.rhs_position[0][3] += t9;
    out.rhs_position[0][5] += t14;
    out.rhs_position[1][0] += t7;
    out.rhs_position[1][1] += t18;
    out.rhs_position[1][2] += t19;
    out.rhs_position[1][3] += t20;
    out.rhs_position[1][5] += t23;
    out.rhs_position[2][0] += t8;
    out.rhs_position[2][1] += t19;
    out.rhs_position[2][2] += t3;
    out.rhs_position[2][3] += t24;
    out.rhs_position[2][5] += t14;
    out.rhs_position[3][0] += t9;
    out.rhs_position[3][1] += t20;
    out.rhs_position[3][2] += t24;
    out.rhs_position[3][3] += t18;
    out.rhs_position[3][5] += t25;
    out.rhs_position[5][0] += t38;
    out.rhs_position[5][1] += t51;
    out.rhs_position[5][2] += t64;
    out.rhs_position[5][3] += t77;
    out.rhs_position[5][5] += t95;
    out.rhs_velocity[0][5] += t106;
    out.rhs_velocity[1][5] += t117;
    out.rhs_velocity[2][5] += t128;
    out.rhs_velocity[3][5] += t139;
    out.rhs_velocity[5][0] += t140;
    out.rhs_velocity[5][1] += t141;
    out.rhs_velocity[5][2] += t142;
    out.rhs_velocity[5][3] += t143;
    out.rhs_velocity[5][5] += t157;
    out.mass_position[5][0] += t161;
    out.mass_position[5][1] += t165;
    out.mass_position[5][2] += t169;
    out.mass_position[5][3] += t173;
}
/// The particle's terms of `jacobians` on one element from `x_e` to `x_e + h_e`, added to `out` (1736 operations: 435 adds, 1298 multiplies, 1 divides, 2 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn jacobians_particle(
    p: &Params,
    x_e: f64,
    h_e: f64,
    qe: &[f64; NE],
    qde: &[f64; NE],
    qdde: &[f64; NE],
    out: &mut ElementJacobians,
) {
    let s_e = (qe[4] - x_e) / h_e;
    let t0 = s_e + 0.5;
    let t1 = t0 * t0;
    let t2 = 1.0 - s_e;
    let t3 = t1 * t2;
    let t4 = t2 * t3;
    let t5 = t2 * t4;
    let t6 = t2 * t5;
    let t7 = qde[5] * qde[5];
    let t8 = t6 * t7;
    let t9 = 2.0 - s_e;
    let t10 = 1.0 / h_e;
    let t11 = s_e * t10;
    let t12 = t11 * t11;
    let t13 = t9 * t12;
    let t14 = s_e * t13;
    let t15 = 2.0 * t11;
    let t16 = t10 - t15;
    let t17 = t10 * t16;
    let t18 = 3.0 * t12;
    let t19 = t18 - t17;
    let t20 = 0.25 * t19;
    let t21 = t20 - t14;
    let t22 = qde[4] * qde[4];
    let t23 = t21 * t22;
    let t24 = 6.0 * t23;
    let t25 = t24 - t8;
    let t26 = t25 * p.m;
    let t27 = -4.0 * t26;
    let t28 = t0 * t2;
    let t29 = t2 * t28;
    let t30 = t2 * t29;
    let t31 = t2 * t30;
    let t32 = h_e * t31;
    let t33 = s_e * t32;
    let t34 = t7 * t33;
    let t35 = 0.6666666666666666 - s_e;
    let t36 = 1.5 - s_e;
    let t37 = t35 * t36;
    let t38 = t11 * t37;
    let t39 = s_e * t38;
    let t40 = 1.5 * t11;
    let t41 = t10 - t40;
    let t42 = 0.3333333333333333 * t41;
    let t43 = t42 - t39;
    let t44 = t22 * t43;
    let t45 = 6.0 * t44;
    let t46 = t34 + t45;
    let t47 = p.m * t46;
    let t48 = 2.0 * t47;
    let t49 = t29 * t36;
    let t50 = t7 * t49;
    let t51 = s_e * s_e;
    let t52 = t50 * t51;
    let t53 = 0.16666666666666666 * t52;
    let t54 = t23 + t53;
    let t55 = p.m * t54;
    let t56 = 24.0 * t55;
    let t57 = 0.3333333333333333 - s_e;
    let t58 = t36 * t57;
    let t59 = t11 * t58;
    let t60 = s_e * t59;
    let t61 = 3.0 * t11;
    let t62 = t10 - t61;
    let t63 = 0.16666666666666666 * t62;
    let t64 = t63 - t60;
    let t65 = t22 * t64;
    let t66 = h_e * t30;
    let t67 = t7 * t66;
    let t68 = t51 * t67;
    let t69 = 0.16666666666666666 * t68;
    let t70 = t65 - t69;
    let t71 = p.m * t70;
    let t72 = 12.0 * t71;
    let t73 = t10 + t61;
    let t74 = t10 * t73;
    let t75 = 12.0 * t12;
    let t76 = t74 - t75;
    let t77 = t10 * t76;
    let t78 = t11 * t12;
    let t79 = 8.0 * t78;
    let t80 = t77 + t79;
    let t81 = t80 * qe[0];
    let t82 = t80 * qe[2];
    let t83 = s_e * t12;
    let t84 = 4.0 * t11;
    let t85 = t10 + t84;
    let t86 = t10 * t85;
    let t87 = 13.0 * t12;
    let t88 = t86 - t87;
    let t89 = 0.125 * t88;
    let t90 = t83 + t89;
    let t91 = t90 * qe[1];
    let t92 = t10 + t15;
    let t93 = t10 * t92;
    let t94 = 11.0 * t12;
    let t95 = t93 - t94;
    let t96 = 0.125 * t95;
    let t97 = t83 + t96;
    let t98 = t97 * qe[3];
    let t99 = t91 + t98;
    let t100 = 4.0 * t99;
    let t101 = t100 - t82;
    let t102 = t81 + t101;
    let t103 = qde[4] * t102;
    let t104 = 9.0 * t12;
    let t105 = t104 - t17;
    let t106 = 0.1 * t105;
    let t107 = t106 - t14;
    let t108 = t107 * qde[0];
    let t109 = t107 * qde[2];
    let t110 = 1.7333333333333334 - s_e;
    let t111 = s_e * t110;
    let t112 = 0.6 - t111;
    let t113 = t11 * t112;
    let t114 = s_e * t113;
    let t115 = 0.06666666666666667 * t62;
    let t116 = t115 - t114;
    let t117 = t116 * qde[3];
    let t118 = 2.2666666666666666 - s_e;
    let t119 = s_e * t118;
    let t120 = 1.4 - t119;
    let t121 = t11 * t120;
    let t122 = s_e * t121;
    let t123 = 0.13333333333333333 * t10;
    let t124 = t123 - t122;
    let t125 = t124 * qde[1];
    let t126 = t2 * qde[5];
    let t127 = t11 * t126;
    let t128 = 0.2 * t127;
    let t129 = t125 + t128;
    let t130 = t117 + t129;
    let t131 = 0.5 * t130;
    let t132 = t109 + t131;
    let t133 = t108 - t132;
    let t134 = 10.0 * t133;
    let t135 = t103 + t134;
    let t136 = qde[4] * t135;
    let t137 = s_e + 0.3333333333333333;
    let t138 = 0.25 - s_e;
    let t139 = t137 * t138;
    let t140 = t2 * t139;
    let t141 = t2 * t140;
    let t142 = t2 * t141;
    let t143 = qe[1] * t142;
    let t144 = t11 * t30;
    let t145 = qe[0] * t144;
    let t146 = 0.5 - s_e;
    let t147 = t2 * t146;
    let t148 = s_e * t2;
    let t149 = 0.5 + t148;
    let t150 = t147 * t149;
    let t151 = t11 * t150;
    let t152 = qe[2] * t151;
    let t153 = t2 * t2;
    let t154 = 0.08333333333333333 - s_e;
    let t155 = s_e * t154;
    let t156 = 0.16666666666666666 + t155;
    let t157 = t153 * t156;
    let t158 = qe[3] * t157;
    let t159 = s_e * t158;
    let t160 = 0.5 * t159;
    let t161 = t160 - t152;
    let t162 = t145 + t161;
    let t163 = 2.0 * t162;
    let t164 = t143 - t163;
    let t165 = t7 * t164;
    let t166 = cos(qe[5]);
    let t167 = t2 * t166;
    let t168 = t167 * p.g;
    let t169 = t11 * t168;
    let t170 = 0.5 * t169;
    let t171 = t165 + t170;
    let t172 = t136 - t171;
    let t173 = p.m * t172;
    let t174 = -12.0 * t173;
    let t175 = sin(qe[5]);
    let t176 = t29 * t175;
    let t177 = p.g * t176;
    let t178 = p.m * t177;
    let t179 = 2.0 * t178;
    let t180 = t2 * t147;
    let t181 = t11 * t180;
    let t182 = t22 * t181;
    let t183 = 6.0 * t182;
    let t184 = t34 + t183;
    let t185 = p.m * t184;
    let t186 = 2.0 * t185;
    let t187 = t2 * t153;
    let t188 = t2 * t187;
    let t189 = h_e * h_e;
    let t190 = t188 * t189;
    let t191 = s_e * t190;
    let t192 = t7 * t191;
    let t193 = t2 * t35;
    let t194 = t2 * t193;
    let t195 = t22 * t194;
    let t196 = 6.0 * t195;
    let t197 = t192 + t196;
    let t198 = s_e * t197;
    let t199 = p.m * t198;
    let t200 = t36 * t153;
    let t201 = h_e * t200;
    let t202 = t7 * t201;
    let t203 = s_e * t51;
    let t204 = t202 * t203;
    let t205 = 0.16666666666666666 * t204;
    let t206 = t182 - t205;
    let t207 = p.m * t206;
    let t208 = -12.0 * t207;
    let t209 = t2 * t57;
    let t210 = t2 * t209;
    let t211 = t22 * t210;
    let t212 = t187 * t189;
    let t213 = t7 * t212;
    let t214 = t51 * t213;
    let t215 = 0.16666666666666666 * t214;
    let t216 = t211 - t215;
    let t217 = s_e * t216;
    let t218 = p.m * t217;
    let t219 = 6.0 * t218;
    let t220 = 8.0 * t11;
    let t221 = t10 - t220;
    let t222 = t10 * t221;
    let t223 = 15.0 * t12;
    let t224 = t222 + t223;
    let t225 = 0.125 * t224;
    let t226 = t83 - t225;
    let t227 = qe[0] * t226;
    let t228 = qe[2] * t226;
    let t229 = t9 * t11;
    let t230 = s_e * t229;
    let t231 = 7.0 * t11;
    let t232 = t10 - t231;
    let t233 = 0.16666666666666666 * t232;
    let t234 = t230 + t233;
    let t235 = qe[1] * t234;
    let t236 = 1.75 - s_e;
    let t237 = t11 * t236;
    let t238 = s_e * t237;
    let t239 = 10.0 * t11;
    let t240 = t10 - t239;
    let t241 = 0.08333333333333333 * t240;
    let t242 = t238 + t241;
    let t243 = qe[3] * t242;
    let t244 = t235 + t243;
    let t245 = 0.5 * t244;
    let t246 = t228 + t245;
    let t247 = t227 - t246;
    let t248 = qde[4] * t247;
    let t249 = s_e * t35;
    let t250 = 0.06666666666666667 - t249;
    let t251 = t153 * t250;
    let t252 = qde[1] * t251;
    let t253 = 0.4 - s_e;
    let t254 = t2 * t253;
    let t255 = t2 * t254;
    let t256 = t11 * t255;
    let t257 = qde[0] * t256;
    let t258 = qde[2] * t256;
    let t259 = 0.8 - s_e;
    let t260 = t57 * t259;
    let t261 = t2 * t260;
    let t262 = s_e * t261;
    let t263 = qde[3] * t262;
    let t264 = qde[5] * t209;
    let t265 = 0.2 * t264;
    let t266 = t263 - t265;
    let t267 = 0.5 * t266;
    let t268 = t267 - t258;
    let t269 = t257 + t268;
    let t270 = 2.0 * t269;
    let t271 = t252 - t270;
    let t272 = 0.625 * t271;
    let t273 = t248 + t272;
    let t274 = qde[4] * t273;
    let t275 = qe[0] * t142;
    let t276 = t2 * t210;
    let t277 = h_e * t276;
    let t278 = qe[1] * t277;
    let t279 = 1.9166666666666667 - s_e;
    let t280 = s_e * t279;
    let t281 = 0.75 - t280;
    let t282 = t2 * t281;
    let t283 = qe[2] * t282;
    let t284 = qe[3] * t180;
    let t285 = h_e * t284;
    let t286 = 0.5 * t285;
    let t287 = t283 - t286;
    let t288 = s_e * t287;
    let t289 = 2.0 * t288;
    let t290 = t278 + t289;
    let t291 = s_e * t290;
    let t292 = 0.5 * t291;
    let t293 = t275 + t292;
    let t294 = t7 * t293;
    let t295 = t166 * t209;
    let t296 = p.g * t295;
    let t297 = 0.25 * t296;
    let t298 = t294 - t297;
    let t299 = 0.25 * t298;
    let t300 = t274 - t299;
    let t301 = p.m * t300;
    let t302 = -48.0 * t301;
    let t303 = t153 * t175;
    let t304 = p.g * t303;
    let t305 = h_e * t304;
    let t306 = s_e * t305;
    let t307 = p.m * t306;
    let t308 = t49 * t51;
    let t309 = t7 * t308;
    let t310 = t36 * t146;
    let t311 = t12 * t310;
    let t312 = t22 * t311;
    let t313 = 6.0 * t312;
    let t314 = t309 + t313;
    let t315 = p.m * t314;
    let t316 = 4.0 * t315;
    let t317 = t51 * t201;
    let t318 = t7 * t317;
    let t319 = t22 * t38;
    let t320 = 6.0 * t319;
    let t321 = t318 + t320;
    let t322 = s_e * t321;
    let t323 = p.m * t322;
    let t324 = 2.0 * t323;
    let t325 = t36 * t36;
    let t326 = t7 * t325;
    let t327 = s_e * t203;
    let t328 = t326 * t327;
    let t329 = 0.16666666666666666 * t328;
    let t330 = t312 - t329;
    let t331 = p.m * t330;
    let t332 = -24.0 * t331;
    let t333 = t22 * t59;
    let t334 = t2 * t36;
    let t335 = h_e * t334;
    let t336 = t7 * t335;
    let t337 = t203 * t336;
    let t338 = 0.16666666666666666 * t337;
    let t339 = t333 - t338;
    let t340 = s_e * t339;
    let t341 = p.m * t340;
    let t342 = 12.0 * t341;
    let t343 = t10 - t84;
    let t344 = t10 * t343;
    let t345 = 2.6666666666666665 * t12;
    let t346 = t344 + t345;
    let t347 = qe[0] * t346;
    let t348 = qe[2] * t346;
    let t349 = s_e * t11;
    let t350 = 3.25 * t11;
    let t351 = t10 - t350;
    let t352 = 0.5 * t351;
    let t353 = t349 + t352;
    let t354 = qe[1] * t353;
    let t355 = 5.5 * t11;
    let t356 = t10 - t355;
    let t357 = 0.25 * t356;
    let t358 = t349 + t357;
    let t359 = qe[3] * t358;
    let t360 = t354 + t359;
    let t361 = 1.3333333333333333 * t360;
    let t362 = t361 - t348;
    let t363 = t347 + t362;
    let t364 = qde[4] * t363;
    let t365 = s_e * t120;
    let t366 = 0.2 - t365;
    let t367 = qde[1] * t366;
    let t368 = s_e * t9;
    let t369 = 0.9 - t368;
    let t370 = t11 * t369;
    let t371 = qde[0] * t370;
    let t372 = qde[2] * t370;
    let t373 = s_e * t112;
    let t374 = qde[3] * t373;
    let t375 = 0.2 * t126;
    let t376 = t374 - t375;
    let t377 = 0.5 * t376;
    let t378 = t377 - t372;
    let t379 = t371 + t378;
    let t380 = 2.0 * t379;
    let t381 = t367 - t380;
    let t382 = 1.6666666666666667 * t381;
    let t383 = t382 - t364;
    let t384 = t11 * t383;
    let t385 = qde[4] * t384;
    let t386 = qe[0] * t151;
    let t387 = qe[1] * t282;
    let t388 = t11 * t334;
    let t389 = qe[2] * t388;
    let t390 = 0.75 - s_e;
    let t391 = 1.3333333333333333 - s_e;
    let t392 = t390 * t391;
    let t393 = qe[3] * t392;
    let t394 = s_e * t393;
    let t395 = 0.5 * t394;
    let t396 = t395 - t389;
    let t397 = 2.0 * t396;
    let t398 = t397 - t387;
    let t399 = t51 * t398;
    let t400 = 0.5 * t399;
    let t401 = t400 - t386;
    let t402 = t7 * t401;
    let t403 = 0.25 * t169;
    let t404 = t402 + t403;
    let t405 = 0.6666666666666666 * t404;
    let t406 = t385 + t405;
    let t407 = p.m * t406;
    let t408 = -36.0 * t407;
    let t409 = t36 * t175;
    let t410 = p.g * t409;
    let t411 = t51 * t410;
    let t412 = p.m * t411;
    let t413 = 2.0 * t412;
    let t414 = s_e * t66;
    let t415 = t7 * t414;
    let t416 = t11 * t147;
    let t417 = t22 * t416;
    let t418 = 6.0 * t417;
    let t419 = t415 + t418;
    let t420 = s_e * t419;
    let t421 = p.m * t420;
    let t422 = -2.0 * t421;
    let t423 = s_e * t212;
    let t424 = t7 * t423;
    let t425 = t22 * t193;
    let t426 = 6.0 * t425;
    let t427 = t424 + t426;
    let t428 = t51 * t427;
    let t429 = p.m * t428;
    let t430 = -t429;
    let t431 = t417 - t338;
    let t432 = s_e * t431;
    let t433 = p.m * t432;
    let t434 = 12.0 * t433;
    let t435 = t22 * t209;
    let t436 = t153 * t189;
    let t437 = t7 * t436;
    let t438 = t51 * t437;
    let t439 = 0.16666666666666666 * t438;
    let t440 = t435 - t439;
    let t441 = t51 * t440;
    let t442 = p.m * t441;
    let t443 = -6.0 * t442;
    let t444 = 4.5 * t11;
    let t445 = t10 - t444;
    let t446 = 0.25 * t445;
    let t447 = t349 + t446;
    let t448 = qe[0] * t447;
    let t449 = qe[2] * t447;
    let t450 = 1.25 - s_e;
    let t451 = s_e * t450;
    let t452 = 0.3333333333333333 - t451;
    let t453 = qe[1] * t452;
    let t454 = 0.16666666666666666 - t148;
    let t455 = qe[3] * t454;
    let t456 = t453 + t455;
    let t457 = 0.5 * t456;
    let t458 = t449 - t457;
    let t459 = t448 - t458;
    let t460 = t11 * t459;
    let t461 = qde[4] * t460;
    let t462 = 0.2 - s_e;
    let t463 = t35 * t462;
    let t464 = t2 * t463;
    let t465 = qde[1] * t464;
    let t466 = 0.6 - s_e;
    let t467 = t2 * t466;
    let t468 = t11 * t467;
    let t469 = qde[0] * t468;
    let t470 = qde[2] * t468;
    let t471 = s_e * t391;
    let t472 = 0.4 - t471;
    let t473 = s_e * t472;
    let t474 = qde[3] * t473;
    let t475 = qde[5] * t35;
    let t476 = 0.2 * t475;
    let t477 = t474 - t476;
    let t478 = 0.5 * t477;
    let t479 = t478 - t470;
    let t480 = t469 + t479;
    let t481 = 2.0 * t480;
    let t482 = t465 - t481;
    let t483 = s_e * t482;
    let t484 = 0.625 * t483;
    let t485 = t461 - t484;
    let t486 = qde[4] * t485;
    let t487 = qe[0] * t157;
    let t488 = h_e * t180;
    let t489 = qe[1] * t488;
    let t490 = qe[2] * t392;
    let t491 = qe[3] * t193;
    let t492 = h_e * t491;
    let t493 = 0.5 * t492;
    let t494 = t490 - t493;
    let t495 = s_e * t494;
    let t496 = 2.0 * t495;
    let t497 = t489 + t496;
    let t498 = s_e * t497;
    let t499 = 0.5 * t498;
    let t500 = t487 + t499;
    let t501 = t7 * t500;
    let t502 = t35 * t166;
    let t503 = p.g * t502;
    let t504 = 0.25 * t503;
    let t505 = t501 - t504;
    let t506 = s_e * t505;
    let t507 = 0.25 * t506;
    let t508 = t486 + t507;
    let t509 = p.m * t508;
    let t510 = -48.0 * t509;
    let t511 = t2 * t175;
    let t512 = p.g * t511;
    let t513 = h_e * t512;
    let t514 = t51 * t513;
    let t515 = p.m * t514;
    let t516 = -t515;
    let t517 = t10 * t240;
    let t518 = 21.0 * t12;
    let t519 = t517 + t518;
    let t520 = 0.08333333333333333 * t519;
    let t521 = t83 - t520;
    let t522 = qe[1] * t521;
    let t523 = t10 * t62;
    let t524 = 2.0 * t12;
    let t525 = t523 + t524;
    let t526 = qe[0] * t525;
    let t527 = qe[2] * t525;
    let t528 = 3.75 * t11;
    let t529 = t10 - t528;
    let t530 = 0.3333333333333333 * t529;
    let t531 = t349 + t530;
    let t532 = qe[3] * t531;
    let t533 = t532 - t527;
    let t534 = t526 + t533;
    let t535 = t11 * t534;
    let t536 = t522 + t535;
    let t537 = qde[4] * t536;
    let t538 = qde[1] * t210;
    let t539 = t11 * t153;
    let t540 = qde[0] * t539;
    let t541 = qde[2] * t539;
    let t542 = qde[3] * t193;
    let t543 = s_e * t542;
    let t544 = 0.5 * t543;
    let t545 = t544 - t541;
    let t546 = t540 + t545;
    let t547 = 2.0 * t546;
    let t548 = t538 - t547;
    let t549 = t11 * t548;
    let t550 = 0.5 * t549;
    let t551 = t537 - t550;
    let t552 = qde[4] * t551;
    let t553 = 0.16666666666666666 * t171;
    let t554 = t552 - t553;
    let t555 = p.m * t554;
    let t556 = -72.0 * t555;
    let t557 = qe[0] * t521;
    let t558 = qe[2] * t521;
    let t559 = 0.2222222222222222 * t356;
    let t560 = t230 + t559;
    let t561 = qe[1] * t560;
    let t562 = t11 * t36;
    let t563 = s_e * t562;
    let t564 = 11.0 * t11;
    let t565 = t10 - t564;
    let t566 = 0.05555555555555555 * t565;
    let t567 = t563 + t566;
    let t568 = qe[3] * t567;
    let t569 = t561 + t568;
    let t570 = 0.5 * t569;
    let t571 = t558 + t570;
    let t572 = t557 - t571;
    let t573 = qde[4] * t572;
    let t574 = t57 * t57;
    let t575 = t2 * t574;
    let t576 = t2 * t575;
    let t577 = qde[1] * t576;
    let t578 = t11 * t210;
    let t579 = qde[0] * t578;
    let t580 = qde[2] * t578;
    let t581 = t35 * t57;
    let t582 = t2 * t581;
    let t583 = qde[3] * t582;
    let t584 = s_e * t583;
    let t585 = 0.5 * t584;
    let t586 = t585 - t580;
    let t587 = t579 + t586;
    let t588 = 2.0 * t587;
    let t589 = t577 - t588;
    let t590 = 0.25 * t589;
    let t591 = t573 + t590;
    let t592 = qde[4] * t591;
    let t593 = 0.16666666666666666 * t298;
    let t594 = t592 - t593;
    let t595 = p.m * t594;
    let t596 = -72.0 * t595;
    let t597 = 0.3333333333333333 * t404;
    let t598 = t552 - t597;
    let t599 = p.m * t598;
    let t600 = 72.0 * t599;
    let t601 = qe[1] * t567;
    let t602 = qe[0] * t531;
    let t603 = qe[2] * t531;
    let t604 = qe[3] * t581;
    let t605 = 0.5 * t604;
    let t606 = t603 - t605;
    let t607 = t602 - t606;
    let t608 = t11 * t607;
    let t609 = 2.0 * t608;
    let t610 = t609 - t601;
    let t611 = qde[4] * t610;
    let t612 = qde[1] * t582;
    let t613 = t11 * t193;
    let t614 = qde[0] * t613;
    let t615 = qde[2] * t613;
    let t616 = t35 * t35;
    let t617 = qde[3] * t616;
    let t618 = s_e * t617;
    let t619 = 0.5 * t618;
    let t620 = t619 - t615;
    let t621 = t614 + t620;
    let t622 = 2.0 * t621;
    let t623 = t612 - t622;
    let t624 = s_e * t623;
    let t625 = 0.5 * t624;
    let t626 = t611 - t625;
    let t627 = qde[4] * t626;
    let t628 = 0.3333333333333333 * t506;
    let t629 = t627 + t628;
    let t630 = p.m * t629;
    let t631 = -36.0 * t630;
    let t632 = 6.0 * t11;
    let t633 = t10 - t632;
    let t634 = t10 * t633;
    let t635 = 6.0 * t12;
    let t636 = t634 + t635;
    let t637 = t10 * t636;
    let t638 = qe[0] * t637;
    let t639 = qe[2] * t637;
    let t640 = 4.2 * t11;
    let t641 = t10 - t640;
    let t642 = t10 * t641;
    let t643 = 3.6 * t12;
    let t644 = t642 + t643;
    let t645 = qe[1] * t644;
    let t646 = 7.5 * t11;
    let t647 = t10 - t646;
    let t648 = t10 * t647;
    let t649 = t104 + t648;
    let t650 = qe[3] * t649;
    let t651 = 0.4 * t650;
    let t652 = t645 + t651;
    let t653 = 0.8333333333333334 * t652;
    let t654 = t639 - t653;
    let t655 = 2.0 * t654;
    let t656 = t655 - t638;
    let t657 = t10 * t656;
    let t658 = qe[0] * t657;
    let t659 = 1.6666666666666667 * t652;
    let t660 = t639 - t659;
    let t661 = t10 * t660;
    let t662 = qe[2] * t661;
    let t663 = 3.272727272727273 * t11;
    let t664 = t10 - t663;
    let t665 = t10 * t664;
    let t666 = 2.4545454545454546 * t12;
    let t667 = t665 + t666;
    let t668 = qe[1] * t667;
    let t669 = 4.909090909090909 * t11;
    let t670 = t10 - t669;
    let t671 = t10 * t670;
    let t672 = 4.909090909090909 * t12;
    let t673 = t671 + t672;
    let t674 = qe[3] * t673;
    let t675 = t668 + t674;
    let t676 = qe[1] * t675;
    let t677 = 9.0 * t11;
    let t678 = t10 - t677;
    let t679 = t10 * t678;
    let t680 = 13.5 * t12;
    let t681 = t679 + t680;
    let t682 = qe[3] * qe[3];
    let t683 = t681 * t682;
    let t684 = 0.18181818181818182 * t683;
    let t685 = t676 + t684;
    let t686 = 0.6111111111111112 * t685;
    let t687 = t662 + t686;
    let t688 = t658 - t687;
    let t689 = qde[4] * t688;
    let t690 = qde[1] * t572;
    let t691 = qde[0] * t536;
    let t692 = qde[2] * t536;
    let t693 = qde[3] * t610;
    let t694 = 0.5 * t693;
    let t695 = t694 - t692;
    let t696 = t691 + t695;
    let t697 = t690 + t696;
    let t698 = 4.0 * t697;
    let t699 = t689 - t698;
    let t700 = qde[4] * t699;
    let t701 = qe[0] * t107;
    let t702 = 18.0 * t12;
    let t703 = t702 - t17;
    let t704 = 0.05 * t703;
    let t705 = t704 - t14;
    let t706 = qe[2] * t705;
    let t707 = 2.3333333333333335 - s_e;
    let t708 = s_e * t707;
    let t709 = 1.6 - t708;
    let t710 = t11 * t709;
    let t711 = s_e * t710;
    let t712 = 0.06666666666666667 * t73;
    let t713 = t712 - t711;
    let t714 = qe[1] * t713;
    let t715 = 1.6666666666666667 - s_e;
    let t716 = s_e * t715;
    let t717 = 0.6 - t716;
    let t718 = t11 * t717;
    let t719 = s_e * t718;
    let t720 = 0.03333333333333333 * t62;
    let t721 = t720 - t719;
    let t722 = qe[3] * t721;
    let t723 = t714 + t722;
    let t724 = 0.5 * t723;
    let t725 = t706 + t724;
    let t726 = 2.0 * t725;
    let t727 = t701 - t726;
    let t728 = qe[0] * t727;
    let t729 = qe[1] * t251;
    let t730 = s_e * t709;
    let t731 = 0.3 - t730;
    let t732 = t11 * t731;
    let t733 = qe[2] * t732;
    let t734 = 0.2 - t148;
    let t735 = t2 * t734;
    let t736 = qe[3] * t735;
    let t737 = s_e * t736;
    let t738 = 0.5 * t737;
    let t739 = t738 - t733;
    let t740 = 4.0 * t739;
    let t741 = t740 - t729;
    let t742 = qe[1] * t741;
    let t743 = qe[2] * t370;
    let t744 = qe[3] * t717;
    let t745 = s_e * t744;
    let t746 = t745 - t743;
    let t747 = t11 * t746;
    let t748 = qe[2] * t747;
    let t749 = t472 * t682;
    let t750 = t51 * t749;
    let t751 = 0.25 * t750;
    let t752 = t748 - t751;
    let t753 = 4.0 * t752;
    let t754 = t742 + t753;
    let t755 = 0.25 * t754;
    let t756 = t755 - t728;
    let t757 = qde[5] * t756;
    let t758 = qde[1] * t209;
    let t759 = t2 * t11;
    let t760 = qde[0] * t759;
    let t761 = qde[2] * t759;
    let t762 = t35 * qde[3];
    let t763 = s_e * t762;
    let t764 = 0.5 * t763;
    let t765 = t764 - t761;
    let t766 = t760 + t765;
    let t767 = 2.0 * t766;
    let t768 = t758 - t767;
    let t769 = 0.1 * t768;
    let t770 = t757 - t769;
    let t771 = qde[5] * t770;
    let t772 = t17 * qe[0];
    let t773 = t17 * qe[2];
    let t774 = t41 * qe[1];
    let t775 = t62 * qe[3];
    let t776 = 0.5 * t775;
    let t777 = t774 + t776;
    let t778 = 0.6666666666666666 * t777;
    let t779 = t778 - t773;
    let t780 = t772 + t779;
    let t781 = t166 * t780;
    let t782 = p.g * t781;
    let t783 = 0.1 * t782;
    let t784 = t771 - t783;
    let t785 = 1.6666666666666667 * t784;
    let t786 = t785 - t700;
    let t787 = p.m * t786;
    let t788 = -36.0 * t787;
    let t789 = qe[1] * t209;
    let t790 = qe[0] * t759;
    let t791 = qe[2] * t759;
    let t792 = t35 * qe[3];
    let t793 = s_e * t792;
    let t794 = 0.5 * t793;
    let t795 = t794 - t791;
    let t796 = t790 + t795;
    let t797 = 2.0 * t796;
    let t798 = t789 - t797;
    let t799 = t175 * t798;
    let t800 = p.g * t799;
    let t801 = p.m * t800;
    let t802 = 3.0 * t801;
    let t803 = qde[4] * t164;
    let t804 = t6 * qde[0];
    let t805 = t32 * qde[1];
    let t806 = t49 * qde[2];
    let t807 = t30 * qde[3];
    let t808 = h_e * t807;
    let t809 = 0.5 * t808;
    let t810 = t806 - t809;
    let t811 = s_e * t810;
    let t812 = 2.0 * t811;
    let t813 = t805 + t812;
    let t814 = s_e * t813;
    let t815 = 0.5 * t814;
    let t816 = t804 + t815;
    let t817 = 0.3333333333333333 * t816;
    let t818 = t803 + t817;
    let t819 = qde[5] * t818;
    let t820 = t16 * qe[4];
    let t821 = t10 * t820;
    let t822 = t22 * t821;
    let t823 = 0.3333333333333333 * t177;
    let t824 = t822 + t823;
    let t825 = 0.25 * t824;
    let t826 = t819 - t825;
    let t827 = p.m * t826;
    let t828 = -24.0 * t827;
    let t829 = qde[4] * t293;
    let t830 = t31 * qde[0];
    let t831 = h_e * t188;
    let t832 = qde[1] * t831;
    let t833 = qde[2] * t200;
    let t834 = qde[3] * t187;
    let t835 = h_e * t834;
    let t836 = 0.5 * t835;
    let t837 = t833 - t836;
    let t838 = s_e * t837;
    let t839 = 2.0 * t838;
    let t840 = t832 + t839;
    let t841 = s_e * t840;
    let t842 = 0.5 * t841;
    let t843 = t830 + t842;
    let t844 = h_e * t843;
    let t845 = s_e * t844;
    let t846 = 0.16666666666666666 * t845;
    let t847 = t829 + t846;
    let t848 = qde[5] * t847;
    let t849 = t41 * qe[4];
    let t850 = t22 * t849;
    let t851 = 0.25 * t306;
    let t852 = t850 + t851;
    let t853 = 0.16666666666666666 * t852;
    let t854 = t853 - t848;
    let t855 = p.m * t854;
    let t856 = 24.0 * t855;
    let t857 = qde[4] * t401;
    let t858 = t49 * qde[0];
    let t859 = qde[1] * t201;
    let t860 = qde[2] * t325;
    let t861 = qde[3] * t334;
    let t862 = h_e * t861;
    let t863 = 0.5 * t862;
    let t864 = t860 - t863;
    let t865 = s_e * t864;
    let t866 = 2.0 * t865;
    let t867 = t859 + t866;
    let t868 = s_e * t867;
    let t869 = 0.5 * t868;
    let t870 = t858 + t869;
    let t871 = t51 * t870;
    let t872 = 0.16666666666666666 * t871;
    let t873 = t857 - t872;
    let t874 = qde[5] * t873;
    let t875 = 0.3333333333333333 * t411;
    let t876 = t875 - t822;
    let t877 = 0.125 * t876;
    let t878 = t874 + t877;
    let t879 = p.m * t878;
    let t880 = 48.0 * t879;
    let t881 = qde[4] * t500;
    let t882 = t30 * qde[0];
    let t883 = h_e * t187;
    let t884 = qde[1] * t883;
    let t885 = qde[2] * t334;
    let t886 = qde[3] * t153;
    let t887 = h_e * t886;
    let t888 = 0.5 * t887;
    let t889 = t885 - t888;
    let t890 = s_e * t889;
    let t891 = 2.0 * t890;
    let t892 = t884 + t891;
    let t893 = s_e * t892;
    let t894 = 0.5 * t893;
    let t895 = t882 + t894;
    let t896 = h_e * t895;
    let t897 = s_e * t896;
    let t898 = 0.16666666666666666 * t897;
    let t899 = t881 + t898;
    let t900 = s_e * t899;
    let t901 = qde[5] * t900;
    let t902 = t62 * qe[4];
    let t903 = t22 * t902;
    let t904 = 0.5 * t514;
    let t905 = t903 - t904;
    let t906 = 0.08333333333333333 * t905;
    let t907 = t901 + t906;
    let t908 = p.m * t907;
    let t909 = 24.0 * t908;
    let t910 = qde[4] * t756;
    let t911 = qde[0] * t164;
    let t912 = qde[1] * t293;
    let t913 = qde[2] * t401;
    let t914 = qde[3] * t500;
    let t915 = s_e * t914;
    let t916 = 0.5 * t915;
    let t917 = t913 + t916;
    let t918 = 2.0 * t917;
    let t919 = t918 - t912;
    let t920 = t911 - t919;
    let t921 = 0.2 * t920;
    let t922 = t910 - t921;
    let t923 = qde[5] * t922;
    let t924 = t10 * qe[0];
    let t925 = t10 * qe[2];
    let t926 = qe[1] + qe[3];
    let t927 = 0.5 * t926;
    let t928 = t925 - t927;
    let t929 = t924 - t928;
    let t930 = t10 * t10;
    let t931 = t929 * t930;
    let t932 = qe[4] * t931;
    let t933 = 0.5 * t780;
    let t934 = t932 - t933;
    let t935 = qde[4] * t934;
    let t936 = 0.75 * t209;
    let t937 = t936 - t849;
    let t938 = qde[1] * t937;
    let t939 = t17 * qe[4];
    let t940 = t759 + t939;
    let t941 = qde[0] * t940;
    let t942 = qde[2] * t940;
    let t943 = 1.5 * t249;
    let t944 = t902 + t943;
    let t945 = qde[3] * t944;
    let t946 = 0.3333333333333333 * t945;
    let t947 = t946 - t942;
    let t948 = t941 + t947;
    let t949 = 1.5 * t948;
    let t950 = t938 - t949;
    let t951 = 0.6666666666666666 * t950;
    let t952 = t935 + t951;
    let t953 = qde[4] * t952;
    let t954 = 0.25 * t800;
    let t955 = t953 - t954;
    let t956 = 0.1 * t955;
    let t957 = t923 - t956;
    let t958 = p.m * t957;
    let t959 = 120.0 * t958;
    let t960 = t29 * qe[0];
    let t961 = h_e * t153;
    let t962 = qe[1] * t961;
    let t963 = t36 * qe[2];
    let t964 = t2 * qe[3];
    let t965 = h_e * t964;
    let t966 = 0.5 * t965;
    let t967 = t963 - t966;
    let t968 = s_e * t967;
    let t969 = 2.0 * t968;
    let t970 = t962 + t969;
    let t971 = s_e * t970;
    let t972 = 0.5 * t971;
    let t973 = t960 + t972;
    let t974 = t166 * t973;
    let t975 = p.g * t974;
    let t976 = p.m * t975;
    let t977 = 2.0 * t976;
    let t978 = qde[4] * t144;
    let t979 = p.m * t978;
    let t980 = 24.0 * t979;
    let t981 = t0 * t57;
    let t982 = t2 * t981;
    let t983 = t2 * t982;
    let t984 = t2 * t983;
    let t985 = qde[4] * t984;
    let t986 = p.m * t985;
    let t987 = -12.0 * t986;
    let t988 = -24.0 * t979;
    let t989 = t0 * t35;
    let t990 = t2 * t989;
    let t991 = t2 * t990;
    let t992 = s_e * t991;
    let t993 = qde[4] * t992;
    let t994 = p.m * t993;
    let t995 = 12.0 * t994;
    let t996 = t21 * qe[0];
    let t997 = t21 * qe[2];
    let t998 = t43 * qe[1];
    let t999 = t64 * qe[3];
    let t1000 = t998 + t999;
    let t1001 = 0.5 * t1000;
    let t1002 = t997 + t1001;
    let t1003 = t996 - t1002;
    let t1004 = qde[4] * t1003;
    let t1005 = qde[0] * t144;
    let t1006 = qde[2] * t144;
    let t1007 = qde[1] * t984;
    let t1008 = qde[3] * t992;
    let t1009 = qde[5] * t29;
    let t1010 = 0.3333333333333333 * t1009;
    let t1011 = t1008 - t1010;
    let t1012 = t1011 - t1007;
    let t1013 = 0.5 * t1012;
    let t1014 = t1013 - t1006;
    let t1015 = t1005 + t1014;
    let t1016 = 0.5 * t1015;
    let t1017 = t1004 - t1016;
    let t1018 = p.m * t1017;
    let t1019 = -48.0 * t1018;
    let t1020 = t6 * qe[0];
    let t1021 = t32 * qe[1];
    let t1022 = t49 * qe[2];
    let t1023 = t30 * qe[3];
    let t1024 = h_e * t1023;
    let t1025 = 0.5 * t1024;
    let t1026 = t1022 - t1025;
    let t1027 = s_e * t1026;
    let t1028 = 2.0 * t1027;
    let t1029 = t1021 + t1028;
    let t1030 = s_e * t1029;
    let t1031 = 0.5 * t1030;
    let t1032 = t1020 + t1031;
    let t1033 = qde[5] * t1032;
    let t1034 = qde[4] * t29;
    let t1035 = 0.5 * t1034;
    let t1036 = t1035 - t1033;
    let t1037 = p.m * t1036;
    let t1038 = -8.0 * t1037;
    let t1039 = t51 * t187;
    let t1040 = qde[4] * t1039;
    let t1041 = p.m * t1040;
    let t1042 = 12.0 * t1041;
    let t1043 = s_e * t277;
    let t1044 = qde[4] * t1043;
    let t1045 = p.m * t1044;
    let t1046 = -6.0 * t1045;
    let t1047 = -12.0 * t1041;
    let t1048 = h_e * t194;
    let t1049 = t51 * t1048;
    let t1050 = qde[4] * t1049;
    let t1051 = p.m * t1050;
    let t1052 = 6.0 * t1051;
    let t1053 = qe[0] * t181;
    let t1054 = qe[2] * t181;
    let t1055 = qe[1] * t194;
    let t1056 = qe[3] * t210;
    let t1057 = t1055 + t1056;
    let t1058 = s_e * t1057;
    let t1059 = 0.5 * t1058;
    let t1060 = t1059 - t1054;
    let t1061 = t1053 + t1060;
    let t1062 = qde[4] * t1061;
    let t1063 = qde[1] * t277;
    let t1064 = s_e * t187;
    let t1065 = qde[0] * t1064;
    let t1066 = qde[2] * t1064;
    let t1067 = s_e * t194;
    let t1068 = qde[3] * t1067;
    let t1069 = qde[5] * t153;
    let t1070 = 0.3333333333333333 * t1069;
    let t1071 = t1068 - t1070;
    let t1072 = h_e * t1071;
    let t1073 = 0.5 * t1072;
    let t1074 = t1073 - t1066;
    let t1075 = t1065 + t1074;
    let t1076 = 2.0 * t1075;
    let t1077 = t1076 - t1063;
    let t1078 = s_e * t1077;
    let t1079 = 0.25 * t1078;
    let t1080 = t1062 + t1079;
    let t1081 = p.m * t1080;
    let t1082 = 24.0 * t1081;
    let t1083 = t31 * qe[0];
    let t1084 = qe[1] * t831;
    let t1085 = qe[2] * t200;
    let t1086 = qe[3] * t187;
    let t1087 = h_e * t1086;
    let t1088 = 0.5 * t1087;
    let t1089 = t1085 - t1088;
    let t1090 = s_e * t1089;
    let t1091 = 2.0 * t1090;
    let t1092 = t1084 + t1091;
    let t1093 = s_e * t1092;
    let t1094 = 0.5 * t1093;
    let t1095 = t1083 + t1094;
    let t1096 = qde[5] * t1095;
    let t1097 = qde[4] * t153;
    let t1098 = 0.5 * t1097;
    let t1099 = t1098 - t1096;
    let t1100 = h_e * t1099;
    let t1101 = s_e * t1100;
    let t1102 = p.m * t1101;
    let t1103 = -4.0 * t1102;
    let t1104 = t51 * t334;
    let t1105 = t11 * t1104;
    let t1106 = qde[4] * t1105;
    let t1107 = p.m * t1106;
    let t1108 = 24.0 * t1107;
    let t1109 = t36 * t209;
    let t1110 = t51 * t1109;
    let t1111 = qde[4] * t1110;
    let t1112 = p.m * t1111;
    let t1113 = -12.0 * t1112;
    let t1114 = -24.0 * t1107;
    let t1115 = t37 * t203;
    let t1116 = qde[4] * t1115;
    let t1117 = p.m * t1116;
    let t1118 = 12.0 * t1117;
    let t1119 = t11 * t310;
    let t1120 = qe[0] * t1119;
    let t1121 = qe[2] * t1119;
    let t1122 = t37 * qe[1];
    let t1123 = t58 * qe[3];
    let t1124 = t1122 + t1123;
    let t1125 = s_e * t1124;
    let t1126 = 0.5 * t1125;
    let t1127 = t1126 - t1121;
    let t1128 = t1120 + t1127;
    let t1129 = t11 * t1128;
    let t1130 = qde[4] * t1129;
    let t1131 = qde[1] * t1109;
    let t1132 = qde[0] * t388;
    let t1133 = qde[2] * t388;
    let t1134 = s_e * t37;
    let t1135 = qde[3] * t1134;
    let t1136 = qde[5] * t36;
    let t1137 = 0.3333333333333333 * t1136;
    let t1138 = t1135 - t1137;
    let t1139 = 0.5 * t1138;
    let t1140 = t1139 - t1133;
    let t1141 = t1132 + t1140;
    let t1142 = 2.0 * t1141;
    let t1143 = t1131 - t1142;
    let t1144 = t51 * t1143;
    let t1145 = 0.25 * t1144;
    let t1146 = t1130 - t1145;
    let t1147 = p.m * t1146;
    let t1148 = 48.0 * t1147;
    let t1149 = t49 * qe[0];
    let t1150 = qe[1] * t201;
    let t1151 = qe[2] * t325;
    let t1152 = qe[3] * t334;
    let t1153 = h_e * t1152;
    let t1154 = 0.5 * t1153;
    let t1155 = t1151 - t1154;
    let t1156 = s_e * t1155;
    let t1157 = 2.0 * t1156;
    let t1158 = t1150 + t1157;
    let t1159 = s_e * t1158;
    let t1160 = 0.5 * t1159;
    let t1161 = t1149 + t1160;
    let t1162 = qde[5] * t1161;
    let t1163 = qde[4] * t36;
    let t1164 = 0.5 * t1163;
    let t1165 = t1164 - t1162;
    let t1166 = t51 * t1165;
    let t1167 = p.m * t1166;
    let t1168 = -8.0 * t1167;
    let t1169 = t153 * t203;
    let t1170 = qde[4] * t1169;
    let t1171 = p.m * t1170;
    let t1172 = -12.0 * t1171;
    let t1173 = h_e * t210;
    let t1174 = t51 * t1173;
    let t1175 = qde[4] * t1174;
    let t1176 = p.m * t1175;
    let t1177 = 6.0 * t1176;
    let t1178 = 12.0 * t1171;
    let t1179 = h_e * t193;
    let t1180 = t203 * t1179;
    let t1181 = qde[4] * t1180;
    let t1182 = p.m * t1181;
    let t1183 = -6.0 * t1182;
    let t1184 = qe[0] * t416;
    let t1185 = qe[2] * t416;
    let t1186 = qe[1] * t193;
    let t1187 = qe[3] * t209;
    let t1188 = t1186 + t1187;
    let t1189 = s_e * t1188;
    let t1190 = 0.5 * t1189;
    let t1191 = t1190 - t1185;
    let t1192 = t1184 + t1191;
    let t1193 = qde[4] * t1192;
    let t1194 = qde[1] * t1173;
    let t1195 = s_e * t153;
    let t1196 = qde[0] * t1195;
    let t1197 = qde[2] * t1195;
    let t1198 = s_e * t193;
    let t1199 = qde[3] * t1198;
    let t1200 = 0.3333333333333333 * t126;
    let t1201 = t1199 - t1200;
    let t1202 = h_e * t1201;
    let t1203 = 0.5 * t1202;
    let t1204 = t1203 - t1197;
    let t1205 = t1196 + t1204;
    let t1206 = 2.0 * t1205;
    let t1207 = t1206 - t1194;
    let t1208 = s_e * t1207;
    let t1209 = 0.25 * t1208;
    let t1210 = t1193 + t1209;
    let t1211 = s_e * t1210;
    let t1212 = p.m * t1211;
    let t1213 = -24.0 * t1212;
    let t1214 = t30 * qe[0];
    let t1215 = qe[1] * t883;
    let t1216 = qe[2] * t334;
    let t1217 = qe[3] * t153;
    let t1218 = h_e * t1217;
    let t1219 = 0.5 * t1218;
    let t1220 = t1216 - t1219;
    let t1221 = s_e * t1220;
    let t1222 = 2.0 * t1221;
    let t1223 = t1215 + t1222;
    let t1224 = s_e * t1223;
    let t1225 = 0.5 * t1224;
    let t1226 = t1214 + t1225;
    let t1227 = qde[5] * t1226;
    let t1228 = t2 * qde[4];
    let t1229 = 0.5 * t1228;
    let t1230 = t1229 - t1227;
    let t1231 = h_e * t1230;
    let t1232 = t51 * t1231;
    let t1233 = p.m * t1232;
    let t1234 = 4.0 * t1233;
    let t1235 = qe[1] * t210;
    let t1236 = qe[0] * t539;
    let t1237 = qe[2] * t539;
    let t1238 = s_e * t491;
    let t1239 = 0.5 * t1238;
    let t1240 = t1239 - t1237;
    let t1241 = t1236 + t1240;
    let t1242 = 2.0 * t1241;
    let t1243 = t1235 - t1242;
    let t1244 = t11 * t1243;
    let t1245 = qde[4] * t1244;
    let t1246 = 0.1111111111111111 * t1009;
    let t1247 = t1245 + t1246;
    let t1248 = p.m * t1247;
    let t1249 = 36.0 * t1248;
    let t1250 = qe[1] * t576;
    let t1251 = qe[0] * t578;
    let t1252 = qe[2] * t578;
    let t1253 = qe[3] * t582;
    let t1254 = s_e * t1253;
    let t1255 = 0.5 * t1254;
    let t1256 = t1255 - t1252;
    let t1257 = t1251 + t1256;
    let t1258 = 2.0 * t1257;
    let t1259 = t1250 - t1258;
    let t1260 = qde[4] * t1259;
    let t1261 = qde[5] * t961;
    let t1262 = s_e * t1261;
    let t1263 = 0.1111111111111111 * t1262;
    let t1264 = t1260 - t1263;
    let t1265 = p.m * t1264;
    let t1266 = -18.0 * t1265;
    let t1267 = t51 * t1136;
    let t1268 = 0.1111111111111111 * t1267;
    let t1269 = t1268 - t1245;
    let t1270 = p.m * t1269;
    let t1271 = 36.0 * t1270;
    let t1272 = qe[1] * t582;
    let t1273 = qe[0] * t613;
    let t1274 = qe[2] * t613;
    let t1275 = qe[3] * t616;
    let t1276 = s_e * t1275;
    let t1277 = 0.5 * t1276;
    let t1278 = t1277 - t1274;
    let t1279 = t1273 + t1278;
    let t1280 = 2.0 * t1279;
    let t1281 = t1272 - t1280;
    let t1282 = qde[4] * t1281;
    let t1283 = t2 * h_e;
    let t1284 = qde[5] * t1283;
    let t1285 = s_e * t1284;
    let t1286 = 0.1111111111111111 * t1285;
    let t1287 = t1282 - t1286;
    let t1288 = s_e * t1287;
    let t1289 = p.m * t1288;
    let t1290 = 18.0 * t1289;
    let t1291 = 2.0 * t568;
    let t1292 = t561 + t1291;
    let t1293 = 0.25 * t1292;
    let t1294 = t558 + t1293;
    let t1295 = t557 - t1294;
    let t1296 = qe[1] * t1295;
    let t1297 = 2.0 * t533;
    let t1298 = t526 + t1297;
    let t1299 = qe[0] * t1298;
    let t1300 = 2.0 * t532;
    let t1301 = t1300 - t527;
    let t1302 = qe[2] * t1301;
    let t1303 = t581 * t682;
    let t1304 = 0.5 * t1303;
    let t1305 = t1302 - t1304;
    let t1306 = t1299 - t1305;
    let t1307 = t11 * t1306;
    let t1308 = 0.5 * t1307;
    let t1309 = t1296 + t1308;
    let t1310 = qde[4] * t1309;
    let t1311 = qde[1] * t1259;
    let t1312 = qde[0] * t1244;
    let t1313 = qde[2] * t1244;
    let t1314 = qde[3] * t1281;
    let t1315 = s_e * t1314;
    let t1316 = 0.5 * t1315;
    let t1317 = t1313 - t1316;
    let t1318 = t1317 - t1312;
    let t1319 = 2.0 * t1318;
    let t1320 = t1311 + t1319;
    let t1321 = 0.125 * t1320;
    let t1322 = t1310 + t1321;
    let t1323 = p.m * t1322;
    let t1324 = -144.0 * t1323;
    let t1325 = 2.0 * t161;
    let t1326 = t145 + t1325;
    let t1327 = t143 - t1326;
    let t1328 = qe[0] * t1327;
    let t1329 = 4.0 * t288;
    let t1330 = t278 + t1329;
    let t1331 = qe[1] * t1330;
    let t1332 = t394 - t389;
    let t1333 = qe[2] * t1332;
    let t1334 = t193 * t682;
    let t1335 = h_e * t1334;
    let t1336 = s_e * t1335;
    let t1337 = 0.25 * t1336;
    let t1338 = t1333 - t1337;
    let t1339 = s_e * t1338;
    let t1340 = 4.0 * t1339;
    let t1341 = t1331 - t1340;
    let t1342 = s_e * t1341;
    let t1343 = 0.25 * t1342;
    let t1344 = t1328 + t1343;
    let t1345 = qde[5] * t1344;
    let t1346 = t29 * qde[0];
    let t1347 = qde[1] * t961;
    let t1348 = t36 * qde[2];
    let t1349 = t2 * qde[3];
    let t1350 = h_e * t1349;
    let t1351 = 0.5 * t1350;
    let t1352 = t1348 - t1351;
    let t1353 = s_e * t1352;
    let t1354 = 2.0 * t1353;
    let t1355 = t1347 + t1354;
    let t1356 = s_e * t1355;
    let t1357 = 0.5 * t1356;
    let t1358 = t1346 + t1357;
    let t1359 = 0.16666666666666666 * t1358;
    let t1360 = t1345 + t1359;
    let t1361 = p.m * t1360;
    let t1362 = 24.0 * t1361;
    let t1363 = t2 * qe[4];
    let t1364 = t11 * t1363;
    let t1365 = qde[4] * t1364;
    let t1366 = 1.5 * t1365;
    let t1367 = t1033 - t1366;
    let t1368 = p.m * t1367;
    let t1369 = -8.0 * t1368;
    let t1370 = h_e * t1095;
    let t1371 = s_e * t1370;
    let t1372 = qde[5] * t1371;
    let t1373 = t209 * qe[4];
    let t1374 = qde[4] * t1373;
    let t1375 = 1.5 * t1374;
    let t1376 = t1372 + t1375;
    let t1377 = p.m * t1376;
    let t1378 = -4.0 * t1377;
    let t1379 = t51 * t1161;
    let t1380 = qde[5] * t1379;
    let t1381 = t1366 + t1380;
    let t1382 = p.m * t1381;
    let t1383 = -8.0 * t1382;
    let t1384 = h_e * t1226;
    let t1385 = s_e * t1384;
    let t1386 = qde[5] * t1385;
    let t1387 = t35 * qe[4];
    let t1388 = qde[4] * t1387;
    let t1389 = 1.5 * t1388;
    let t1390 = t1386 + t1389;
    let t1391 = s_e * t1390;
    let t1392 = p.m * t1391;
    let t1393 = 4.0 * t1392;
    let t1394 = qde[4] * t780;
    let t1395 = 0.5 * t768;
    let t1396 = t1395 - t1394;
    let t1397 = qe[4] * t1396;
    let t1398 = 0.5 * t1397;
    let t1399 = t1345 + t1398;
    let t1400 = p.m * t1399;
    let t1401 = -24.0 * t1400;
    let t1402 = qde[4] * t1344;
    let t1403 = qde[0] * t1032;
    let t1404 = qde[1] * t1370;
    let t1405 = qde[2] * t1161;
    let t1406 = qde[3] * t1226;
    let t1407 = h_e * t1406;
    let t1408 = 0.5 * t1407;
    let t1409 = t1405 - t1408;
    let t1410 = s_e * t1409;
    let t1411 = 2.0 * t1410;
    let t1412 = t1404 + t1411;
    let t1413 = s_e * t1412;
    let t1414 = 0.5 * t1413;
    let t1415 = t1403 + t1414;
    let t1416 = 0.3333333333333333 * t1415;
    let t1417 = t1402 + t1416;
    let t1418 = p.m * t1417;
    let t1419 = -24.0 * t1418;
    let t1420 = t30 * qdde[4];
    let t1421 = t11 * t1420;
    let t1422 = p.m * t1421;
    let t1423 = -12.0 * t1422;
    let t1424 = t984 * qdde[4];
    let t1425 = p.m * t1424;
    let t1426 = 6.0 * t1425;
    let t1427 = 12.0 * t1422;
    let t1428 = t991 * qdde[4];
    let t1429 = s_e * t1428;
    let t1430 = p.m * t1429;
    let t1431 = -6.0 * t1430;
    let t1432 = qe[2] * t107;
    let t1433 = qe[3] * t116;
    let t1434 = qe[1] * t124;
    let t1435 = t1433 + t1434;
    let t1436 = 0.5 * t1435;
    let t1437 = t1432 + t1436;
    let t1438 = t701 - t1437;
    let t1439 = qdde[4] * t1438;
    let t1440 = t142 * qdde[1];
    let t1441 = t144 * qdde[0];
    let t1442 = t151 * qdde[2];
    let t1443 = t759 * qe[4];
    let t1444 = 0.3333333333333333 * t29;
    let t1445 = t1444 - t1443;
    let t1446 = t1445 * qdde[5];
    let t1447 = t157 * qdde[3];
    let t1448 = s_e * t1447;
    let t1449 = 2.0 * t1448;
    let t1450 = t1446 - t1449;
    let t1451 = 0.25 * t1450;
    let t1452 = t1442 + t1451;
    let t1453 = t1452 - t1441;
    let t1454 = 2.0 * t1453;
    let t1455 = t1440 + t1454;
    let t1456 = 0.2 * t1455;
    let t1457 = t1439 + t1456;
    let t1458 = p.m * t1457;
    let t1459 = 60.0 * t1458;
    let t1460 = t187 * qdde[4];
    let t1461 = t51 * t1460;
    let t1462 = p.m * t1461;
    let t1463 = -6.0 * t1462;
    let t1464 = t276 * qdde[4];
    let t1465 = h_e * t1464;
    let t1466 = s_e * t1465;
    let t1467 = p.m * t1466;
    let t1468 = 3.0 * t1467;
    let t1469 = 6.0 * t1462;
    let t1470 = t194 * qdde[4];
    let t1471 = h_e * t1470;
    let t1472 = t51 * t1471;
    let t1473 = p.m * t1472;
    let t1474 = -3.0 * t1473;
    let t1475 = qe[0] * t256;
    let t1476 = qe[2] * t256;
    let t1477 = qe[3] * t261;
    let t1478 = s_e * t1477;
    let t1479 = 0.5 * t1478;
    let t1480 = t1479 - t1476;
    let t1481 = t1475 + t1480;
    let t1482 = 2.0 * t1481;
    let t1483 = t729 - t1482;
    let t1484 = qdde[4] * t1483;
    let t1485 = t142 * qdde[0];
    let t1486 = s_e * t961;
    let t1487 = 0.3333333333333333 * t1486;
    let t1488 = t1373 + t1487;
    let t1489 = qdde[5] * t1488;
    let t1490 = t277 * qdde[1];
    let t1491 = t282 * qdde[2];
    let t1492 = t180 * qdde[3];
    let t1493 = h_e * t1492;
    let t1494 = 0.5 * t1493;
    let t1495 = t1491 - t1494;
    let t1496 = s_e * t1495;
    let t1497 = 2.0 * t1496;
    let t1498 = t1490 + t1497;
    let t1499 = s_e * t1498;
    let t1500 = 2.0 * t1499;
    let t1501 = t1489 + t1500;
    let t1502 = 0.25 * t1501;
    let t1503 = t1485 + t1502;
    let t1504 = 0.8 * t1503;
    let t1505 = t1484 + t1504;
    let t1506 = p.m * t1505;
    let t1507 = 15.0 * t1506;
    let t1508 = t334 * qdde[4];
    let t1509 = t51 * t1508;
    let t1510 = t11 * t1509;
    let t1511 = p.m * t1510;
    let t1512 = -12.0 * t1511;
    let t1513 = t1109 * qdde[4];
    let t1514 = t51 * t1513;
    let t1515 = p.m * t1514;
    let t1516 = 6.0 * t1515;
    let t1517 = 12.0 * t1511;
    let t1518 = t37 * qdde[4];
    let t1519 = t203 * t1518;
    let t1520 = p.m * t1519;
    let t1521 = -6.0 * t1520;
    let t1522 = qe[1] * t366;
    let t1523 = qe[0] * t370;
    let t1524 = qe[3] * t112;
    let t1525 = s_e * t1524;
    let t1526 = 0.5 * t1525;
    let t1527 = t1526 - t743;
    let t1528 = t1523 + t1527;
    let t1529 = 2.0 * t1528;
    let t1530 = t1522 - t1529;
    let t1531 = t11 * t1530;
    let t1532 = qdde[4] * t1531;
    let t1533 = t151 * qdde[0];
    let t1534 = t36 * t51;
    let t1535 = 0.3333333333333333 * t1534;
    let t1536 = t1443 + t1535;
    let t1537 = qdde[5] * t1536;
    let t1538 = t282 * qdde[1];
    let t1539 = t388 * qdde[2];
    let t1540 = t392 * qdde[3];
    let t1541 = s_e * t1540;
    let t1542 = 0.5 * t1541;
    let t1543 = t1542 - t1539;
    let t1544 = 2.0 * t1543;
    let t1545 = t1544 - t1538;
    let t1546 = t51 * t1545;
    let t1547 = 2.0 * t1546;
    let t1548 = t1547 - t1537;
    let t1549 = 0.25 * t1548;
    let t1550 = t1549 - t1533;
    let t1551 = 0.8 * t1550;
    let t1552 = t1551 - t1532;
    let t1553 = p.m * t1552;
    let t1554 = -30.0 * t1553;
    let t1555 = t153 * qdde[4];
    let t1556 = t203 * t1555;
    let t1557 = p.m * t1556;
    let t1558 = 6.0 * t1557;
    let t1559 = t210 * qdde[4];
    let t1560 = h_e * t1559;
    let t1561 = t51 * t1560;
    let t1562 = p.m * t1561;
    let t1563 = -3.0 * t1562;
    let t1564 = -6.0 * t1557;
    let t1565 = t193 * qdde[4];
    let t1566 = h_e * t1565;
    let t1567 = t203 * t1566;
    let t1568 = p.m * t1567;
    let t1569 = 3.0 * t1568;
    let t1570 = qe[1] * t464;
    let t1571 = qe[0] * t468;
    let t1572 = qe[2] * t468;
    let t1573 = qe[3] * t472;
    let t1574 = s_e * t1573;
    let t1575 = 0.5 * t1574;
    let t1576 = t1575 - t1572;
    let t1577 = t1571 + t1576;
    let t1578 = 2.0 * t1577;
    let t1579 = t1570 - t1578;
    let t1580 = qdde[4] * t1579;
    let t1581 = t157 * qdde[0];
    let t1582 = s_e * t1283;
    let t1583 = 0.3333333333333333 * t1582;
    let t1584 = t1387 + t1583;
    let t1585 = qdde[5] * t1584;
    let t1586 = t488 * qdde[1];
    let t1587 = t392 * qdde[2];
    let t1588 = t193 * qdde[3];
    let t1589 = h_e * t1588;
    let t1590 = 0.5 * t1589;
    let t1591 = t1587 - t1590;
    let t1592 = s_e * t1591;
    let t1593 = 2.0 * t1592;
    let t1594 = t1586 + t1593;
    let t1595 = s_e * t1594;
    let t1596 = 2.0 * t1595;
    let t1597 = t1585 + t1596;
    let t1598 = 0.25 * t1597;
    let t1599 = t1581 + t1598;
    let t1600 = 0.8 * t1599;
    let t1601 = t1580 + t1600;
    let t1602 = s_e * t1601;
    let t1603 = p.m * t1602;
    let t1604 = -15.0 * t1603;
    let t1605 = t1244 * qdde[4];
    let t1606 = t1443 + t1444;
    let t1607 = qdde[5] * t1606;
    let t1608 = t187 * qdde[1];
    let t1609 = t153 * qdde[3];
    let t1610 = s_e * t1609;
    let t1611 = 0.5 * t1610;
    let t1612 = t1611 - t1539;
    let t1613 = 2.0 * t1612;
    let t1614 = t1613 - t1608;
    let t1615 = t51 * t1614;
    let t1616 = t1615 - t1607;
    let t1617 = 0.5 * t1616;
    let t1618 = t1617 - t1441;
    let t1619 = 0.3333333333333333 * t1618;
    let t1620 = t1619 - t1605;
    let t1621 = p.m * t1620;
    let t1622 = 36.0 * t1621;
    let t1623 = t1259 * qdde[4];
    let t1624 = t1487 - t1373;
    let t1625 = qdde[5] * t1624;
    let t1626 = t984 * qdde[0];
    let t1627 = t1109 * qdde[2];
    let t1628 = t210 * qdde[3];
    let t1629 = h_e * t1628;
    let t1630 = 0.5 * t1629;
    let t1631 = t1627 - t1630;
    let t1632 = s_e * t1631;
    let t1633 = 2.0 * t1632;
    let t1634 = t1490 + t1633;
    let t1635 = s_e * t1634;
    let t1636 = 0.5 * t1635;
    let t1637 = t1626 + t1636;
    let t1638 = 2.0 * t1637;
    let t1639 = t1625 - t1638;
    let t1640 = 0.16666666666666666 * t1639;
    let t1641 = t1623 - t1640;
    let t1642 = p.m * t1641;
    let t1643 = 18.0 * t1642;
    let t1644 = t1535 - t1443;
    let t1645 = qdde[5] * t1644;
    let t1646 = t1615 + t1645;
    let t1647 = 0.5 * t1646;
    let t1648 = t1647 - t1441;
    let t1649 = 0.3333333333333333 * t1648;
    let t1650 = t1649 - t1605;
    let t1651 = p.m * t1650;
    let t1652 = -36.0 * t1651;
    let t1653 = t1281 * qdde[4];
    let t1654 = t991 * qdde[0];
    let t1655 = t1583 - t1387;
    let t1656 = qdde[5] * t1655;
    let t1657 = t1048 * qdde[1];
    let t1658 = t37 * qdde[2];
    let t1659 = t1658 - t1590;
    let t1660 = s_e * t1659;
    let t1661 = 2.0 * t1660;
    let t1662 = t1657 + t1661;
    let t1663 = s_e * t1662;
    let t1664 = t1656 - t1663;
    let t1665 = 0.5 * t1664;
    let t1666 = t1665 - t1654;
    let t1667 = 0.3333333333333333 * t1666;
    let t1668 = t1653 - t1667;
    let t1669 = s_e * t1668;
    let t1670 = p.m * t1669;
    let t1671 = -18.0 * t1670;
    let t1672 = t1309 * qdde[4];
    let t1673 = t1438 * qdde[0];
    let t1674 = qdde[1] * t1483;
    let t1675 = qdde[2] * t1531;
    let t1676 = s_e * t1579;
    let t1677 = qdde[3] * t1676;
    let t1678 = t780 * qdde[5];
    let t1679 = qe[4] * t1678;
    let t1680 = 0.4 * t1679;
    let t1681 = t1677 + t1680;
    let t1682 = 0.5 * t1681;
    let t1683 = t1675 - t1682;
    let t1684 = 2.0 * t1683;
    let t1685 = t1674 + t1684;
    let t1686 = 0.25 * t1685;
    let t1687 = t1673 + t1686;
    let t1688 = 0.4166666666666667 * t1687;
    let t1689 = t1672 + t1688;
    let t1690 = p.m * t1689;
    let t1691 = 144.0 * t1690;
    let t1692 = t1032 * qdde[5];
    let t1693 = qdde[4] * t1606;
    let t1694 = 0.75 * t1693;
    let t1695 = t1692 - t1694;
    let t1696 = p.m * t1695;
    let t1697 = 8.0 * t1696;
    let t1698 = t1371 * qdde[5];
    let t1699 = qdde[4] * t1624;
    let t1700 = 0.75 * t1699;
    let t1701 = t1698 - t1700;
    let t1702 = p.m * t1701;
    let t1703 = 4.0 * t1702;
    let t1704 = t1379 * qdde[5];
    let t1705 = qdde[4] * t1644;
    let t1706 = 0.75 * t1705;
    let t1707 = t1706 - t1704;
    let t1708 = p.m * t1707;
    let t1709 = -8.0 * t1708;
    let t1710 = t1385 * qdde[5];
    let t1711 = qdde[4] * t1655;
    let t1712 = 0.75 * t1711;
    let t1713 = t1710 - t1712;
    let t1714 = s_e * t1713;
    let t1715 = p.m * t1714;
    let t1716 = -4.0 * t1715;
    let t1717 = t1344 * qdde[5];
    let t1718 = t780 * qe[4];
    let t1719 = qdde[4] * t1718;
    let t1720 = qdde[1] * t1488;
    let t1721 = qdde[0] * t1445;
    let t1722 = qdde[2] * t1536;
    let t1723 = qdde[3] * t1584;
    let t1724 = s_e * t1723;
    let t1725 = 0.5 * t1724;
    let t1726 = t1725 - t1722;
    let t1727 = t1721 - t1726;
    let t1728 = 2.0 * t1727;
    let t1729 = t1720 + t1728;
    let t1730 = 0.5 * t1729;
    let t1731 = t1730 - t1719;
    let t1732 = 0.25 * t1731;
    let t1733 = t1717 + t1732;
    let t1734 = p.m * t1733;
    let t1735 = 24.0 * t1734;
    out.rhs_position[0][0] += t27;
    out.rhs_position[0][1] += t48;
    out.rhs_position[0][2] += t56;
    out.rhs_position[0][3] += t72;
    out.rhs_position[0][4] += t174;
    out.rhs_position[0][5] += t179;
    out.rhs_position[1][0] += t186;
    out.rhs_position[1][1] += t199;
    out.rhs_position[1][2] += t208;
    out.rhs_position[1][3] += t219;
    out.rhs_position[1][4] += t302;
    out.rhs_position[1][5] += t307;
    out.rhs_position[2][0] += t316;
    out.rhs_position[2][1] += t324;
    out.rhs_position[2][2] += t332;
    out.rhs_position[2][3] += t342;
    out.rhs_position[2][4] += t408;
    out.rhs_position[2][5] += t413;
    out.rhs_position[3][0] += t422;
    out.rhs_position[3][1] += t430;
    out.rhs_position[3][2] += t434;
    out.rhs_position[3][3] += t443;
    out.rhs_position[3][4] += t510;
    out.rhs_position[3][5] += t516;
    out.rhs_position[4][0] += t556;
    out.rhs_position[4][1] += t596;
    out.rhs_position[4][2] += t600;
    out.rhs_position[4][3] += t631;
    out.rhs_position[4][4] += t788;
    out.rhs_position[4][5] += t802;
    out.rhs_position[5][0] += t828;
    out.rhs_position[5][1] += t856;
    out.rhs_position[5][2] += t880;
    out.rhs_position[5][3] += t909;
    out.rhs_position[5][4] += t959;
    out.rhs_position[5][5] += t977;
    out.rhs_velocity[0][0] += t980;
    out.rhs_velocity[0][1] += t987;
    out.rhs_velocity[0][2] += t988;
    out.rhs_velocity[0][3] += t995;
    out.rhs_velocity[0][4] += t1019;
    out.rhs_velocity[0][5] += t1038;
    out.rhs_velocity[1][0] += t1042;
    out.rhs_velocity[1][1] += t1046;
    out.rhs_velocity[1][2] += t1047;
    out.rhs_velocity[1][3] += t1052;
    out.rhs_velocity[1][4] += t1082;
    out.rhs_velocity[1][5] += t1103;
    out.rhs_velocity[2][0] += t1108;
    out.rhs_velocity[2][1] += t1113;
    out.rhs_velocity[2][2] += t1114;
    out.rhs_velocity[2][3] += t1118;
    out.rhs_velocity[2][4] += t1148;
    out.rhs_velocity[2][5] += t1168;
    out.rhs_velocity[3][0] += t1172;
    out.rhs_velocity[3][1] += t1177;
    out.rhs_velocity[3][2] += t1178;
    out.rhs_velocity[3][3] += t1183;
    out.rhs_velocity[3][4] += t1213;
    out.rhs_velocity[3][5] += t1234;
    out.rhs_velocity[4][0] += t1249;
    out.rhs_velocity[4][1] += t1266;
    out.rhs_velocity[4][2] += t1271;
    out.rhs_velocity[4][3] += t1290;
    out.rhs_velocity[4][4] += t1324;
    out.rhs_velocity[4][5] += t1362;
    out.rhs_velocity[5][0] += t1369;
    out.rhs_velocity[5][1] += t1378;
    out.rhs_velocity[5][2] += t1383;
    out.rhs_velocity[5][3] += t1393;
    out.rhs_velocity[5][4] += t1401;
    out.rhs_velocity[5][5] += t1419;
    out.mass_position[0][0] += t1423;
    out.mass_position[0][1] += t1426;
    out.mass_position[0][2] += t1427;
    out.mass_position[0][3] += t1431;
    out.mass_position[0][4] += t1459;
    out.mass_position[1][0] += t1463;
    out.mass_position[1][1] += t1468;
    out.mass_position[1][2] += t1469;
    out.mass_position[1][3] += t1474;
    out.mass_position[1][4] += t1507;
    out.mass_position[2][0] += t1512;
    out.mass_position[2][1] += t1516;
    out.mass_position[2][2] += t1517;
    out.mass_position[2][3] += t1521;
    out.mass_position[2][4] += t1554;
    out.mass_position[3][0] += t1558;
    out.mass_position[3][1] += t1563;
    out.mass_position[3][2] += t1564;
    out.mass_position[3][3] += t1569;
    out.mass_position[3][4] += t1604;
    out.mass_position[4][0] += t1622;
    out.mass_position[4][1] += t1643;
    out.mass_position[4][2] += t1652;
    out.mass_position[4][3] += t1671;
    out.mass_position[4][4] += t1691;
    out.mass_position[5][0] += t1697;
    out.mass_position[5][1] += t1703;
    out.mass_position[5][2] += t1709;
    out.mass_position[5][3] += t1716;
    out.mass_position[5][4] += t1735;
}
/// Evaluates the exact derivatives `dr/dq`, `dr/dq'`, `dr/du` and `(dM/dq) qdd` at one state and acceleration `qdd`, what Newton's method and linearization need. Assembled over the mesh from one element kernel (174 operations: 36 adds, 136 multiplies, 0 divides, 2 calls per element, 1736 operations: 435 adds, 1298 multiplies, 1 divides, 2 calls for the particle on its element) and the derivatives of the terms outside the elements (25 operations: 2 adds, 21 multiplies, 0 divides, 2 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn jacobians(
    p: &Params,
    q: &[f64; N],
    qd: &[f64; N],
    _inputs: &[f64; NU],
    qdd: &[f64; N],
    out: &mut Jacobians,
) {
    *out = Jacobians::ZERO;
    let t0 = qd[THETA] * qd[THETA];
    let t1 = t0 * p.m;
    let t2 = cos(q[THETA]);
    let t3 = t2 * p.g;
    let t4 = p.m * t3;
    let t5 = -t4;
    let t6 = qd[THETA] * qd[U];
    let t7 = 0.5 * t3;
    let t8 = t6 + t7;
    let t9 = p.m * t8;
    let t10 = -2.0 * t9;
    let t11 = sin(q[THETA]);
    let t12 = t11 * q[U];
    let t13 = p.g * t12;
    let t14 = p.m * t13;
    let t15 = qd[THETA] * q[U];
    let t16 = p.m * t15;
    let t17 = 2.0 * t16;
    let t18 = -2.0 * t16;
    let t19 = qd[U] * q[U];
    let t20 = p.m * t19;
    let t21 = -2.0 * t20;
    let t22 = q[U] * qdd[THETA];
    let t23 = p.m * t22;
    let t24 = 2.0 * t23;
    out.rhs_position[U][U] = t1;
    out.rhs_position[U][THETA] = t5;
    out.rhs_position[THETA][U] = t10;
    out.rhs_position[THETA][THETA] = t14;
    out.rhs_velocity[U][THETA] = t17;
    out.rhs_velocity[THETA][U] = t18;
    out.rhs_velocity[THETA][THETA] = t21;
    out.rhs_input[U][IN_F] = 1.0;
    out.rhs_input[THETA][IN_TAU] = 1.0;
    out.mass_position[THETA][U] = t24;
    let nodes = mesh_nodes(p);
    let h_e = element_length(p);
    for e in 0..ELEMENTS {
        let (qe, qde) = element_state(q, qd, e);
        let (qdde, _) = element_state(qdd, qdd, e);
        let mut t = ElementJacobians::ZERO;
        jacobians_element(p, nodes[e], h_e, &qe, &qde, &qdde, &mut t);
        if e == locate(&nodes, q[U]) {
            jacobians_particle(p, nodes[e], h_e, &qe, &qde, &qdde, &mut t);
        }
        for i in 0..NE {
            let Some(gi) = element_dof(e, i) else { continue };
            for j in 0..NE {
                if let Some(gj) = element_dof(e, j) {
                    out.rhs_position[gi][gj] += t.rhs_position[i][j];
                }
            }
        }
        for i in 0..NE {
            let Some(gi) = element_dof(e, i) else { continue };
            for j in 0..NE {
                if let Some(gj) = element_dof(e, j) {
                    out.rhs_velocity[gi][gj] += t.rhs_velocity[i][j];
                }
            }
        }
        for i in 0..NE {
            let Some(gi) = element_dof(e, i) else { continue };
            for j in 0..NE {
                if let Some(gj) = element_dof(e, j) {
                    out.mass_position[gi][gj] += t.mass_position[i][j];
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
    out[Q1] = 0.0;
    out[Q2] = 0.0;
    out[Q3] = 0.0;
    out[Q4] = 0.0;
    out[Q5] = 0.0;
    out[Q6] = 0.0;
    out[Q7] = 0.0;
    out[Q8] = 0.0;
    out[Q9] = 0.0;
    out[Q10] = 0.0;
    out[Q11] = 0.0;
    out[Q12] = 0.0;
    out[Q13] = 0.0;
    out[Q14] = 0.0;
    out[Q15] = 0.0;
    out[Q16] = 0.0;
    out[U] = inputs[IN_F];
    out[THETA] = inputs[IN_TAU];
}
/// Evaluates the power `q' . dD/dq'` the dissipation function `D` takes out of the system (zero without `dissipation` items), so that `d(T + V)/dt = Q . q' - P`.
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn dissipated_power(_p: &Params, _q: &[f64; N], _qd: &[f64; N], out: &mut f64) {
    *out = 0.0;
}
/// The beam element's positions of `shapes` on one element from `x_e` to `x_e + h_e`, written to `out` (32 operations: 11 adds, 19 multiplies, 0 divides, 2 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn shapes_element(
    _p: &Params,
    x_e: f64,
    h_e: f64,
    qe: &[f64; NE],
    _qde: &[f64; NE],
    out: &mut [f64; 6],
) {
    let t0 = sin(qe[5]);
    let t1 = t0 * qe[0];
    let t2 = cos(qe[5]);
    let t3 = t2 * x_e;
    let t4 = t3 - t1;
    let t5 = qe[0] * t2;
    let t6 = t0 * x_e;
    let t7 = t5 + t6;
    let t8 = qe[1] - qe[3];
    let t9 = t8 * h_e;
    let t10 = qe[0] + qe[2];
    let t11 = 4.0 * t10;
    let t12 = t9 + t11;
    let t13 = t0 * t12;
    let t14 = 0.5 * h_e;
    let t15 = x_e + t14;
    let t16 = t2 * t15;
    let t17 = 8.0 * t16;
    let t18 = t13 - t17;
    let t19 = -0.125 * t18;
    let t20 = t2 * t12;
    let t21 = t0 * t15;
    let t22 = 8.0 * t21;
    let t23 = t20 + t22;
    let t24 = 0.125 * t23;
    let t25 = x_e + h_e;
    let t26 = t2 * t25;
    let t27 = t0 * qe[2];
    let t28 = t26 - t27;
    let t29 = t0 * t25;
    let t30 = t2 * qe[2];
    let t31 = t29 + t30;
    out[0] += t4;
    out[1] += t7;
    out[2] += t19;
    out[3] += t24;
    out[4] += t28;
    out[5] += t31;
}
/// The particle's positions of `shapes` on one element from `x_e` to `x_e + h_e`, written to `out` (25 operations: 10 adds, 13 multiplies, 0 divides, 2 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn shapes_particle(
    _p: &Params,
    x_e: f64,
    h_e: f64,
    qe: &[f64; NE],
    _qde: &[f64; NE],
    out: &mut [f64; 2],
) {
    let s_e = (qe[4] - x_e) / h_e;
    let t0 = 2.0 - s_e;
    let t1 = t0 * qe[1];
    let t2 = 1.0 - s_e;
    let t3 = t2 * qe[3];
    let t4 = t1 + t3;
    let t5 = t4 * h_e;
    let t6 = 1.5 - s_e;
    let t7 = t6 * qe[0];
    let t8 = t6 * qe[2];
    let t9 = t8 - t7;
    let t10 = 2.0 * t9;
    let t11 = t10 - t5;
    let t12 = s_e * t11;
    let t13 = qe[1] * h_e;
    let t14 = t12 + t13;
    let t15 = s_e * t14;
    let t16 = qe[0] + t15;
    let t17 = sin(qe[5]);
    let t18 = t16 * t17;
    let t19 = cos(qe[5]);
    let t20 = t19 * qe[4];
    let t21 = t20 - t18;
    let t22 = t16 * t19;
    let t23 = t17 * qe[4];
    let t24 = t22 + t23;
    out[0] += t21;
    out[1] += t24;
}
/// Evaluates the positions of the `shape` items in the plane (`x` then `y` of each point, shape after shape), what pictures of the arm draw. Assembled over the mesh from one element's samples (32 operations: 11 adds, 19 multiplies, 0 divides, 2 calls), the particle's points on its element (25 operations: 10 adds, 13 multiplies, 0 divides, 2 calls) and the points outside the mesh (0 operations: 0 adds, 0 multiplies, 0 divides, 0 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn shapes(p: &Params, q: &[f64; N], out: &mut [f64; NS]) {
    *out = [0.0; NS];
    let nodes = mesh_nodes(p);
    let h_e = element_length(p);
    let curves: [usize; 1] = [0];
    for (e, &x_e) in nodes[..ELEMENTS].iter().enumerate() {
        let (qe, qde) = element_state(q, &[0.0; N], e);
        let mut t = [0.0; 6];
        shapes_element(p, x_e, h_e, &qe, &qde, &mut t);
        for (c, &o) in curves.iter().enumerate() {
            for k in usize::from(e > 0)..=2 {
                let i = o + 2 * (e * 2 + k);
                let j = c * 6 + 2 * k;
                out[i] = t[j];
                out[i + 1] = t[j + 1];
            }
        }
    }
    let e = locate(&nodes, q[U]);
    let (qe, qde) = element_state(q, &[0.0; N], e);
    let mut t = [0.0; 2];
    shapes_particle(p, nodes[e], h_e, &qe, &qde, &mut t);
    let offsets: [usize; 1] = [34];
    for (j, &o) in offsets.iter().enumerate() {
        out[o] = t[2 * j];
        out[o + 1] = t[2 * j + 1];
    }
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
    const MASS_STRUCTURE: ::core::option::Option<
        ::flexlink_kernel_api::ArrowStructure,
    > = ::core::option::Option::Some(::flexlink_kernel_api::ArrowStructure {
        band_start: FIELD_START,
        band_len: 2 * ELEMENTS,
        bandwidth: 3,
        border: &[U, THETA],
    });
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
