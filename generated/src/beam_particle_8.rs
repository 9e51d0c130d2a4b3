// @generated from model/beam_particle_8.flex by flexlink generate; do not edit.
// eval: 7 outputs, 24 temporaries, 5 adds, 17 multiplies, 0 divides, 2 calls
// mass_and_rhs: 4 outputs, 17 temporaries, 4 adds, 11 multiplies, 0 divides, 2 calls
// mass_matrix: 2 outputs, 2 temporaries, 0 adds, 2 multiplies, 0 divides, 0 calls
// eval_element: 50 outputs, 236 temporaries, 65 adds, 168 multiplies, 1 divides, 2 calls
// mass_and_rhs_element: 27 outputs, 146 temporaries, 39 adds, 105 multiplies, 0 divides, 2 calls
// mass_matrix_element: 21 outputs, 63 temporaries, 16 adds, 47 multiplies, 0 divides, 0 calls
// eval_particle: 50 outputs, 163 temporaries, 45 adds, 115 multiplies, 1 divides, 2 calls
// mass_and_rhs_particle: 27 outputs, 142 temporaries, 38 adds, 101 multiplies, 1 divides, 2 calls
// mass_matrix_particle: 21 outputs, 75 temporaries, 17 adds, 57 multiplies, 1 divides, 0 calls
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
/// The element's terms of `eval` on one element from `x_e` to `x_e + h_e`, added to `out` (236 operations: 65 adds, 168 multiplies, 1 divides, 2 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn eval_element(
    p: &Params,
    x_e: f64,
    h_e: f64,
    qe: &[f64; NE],
    qde: &[f64; NE],
    out: &mut ElementTerms,
) {
    let t0 = cos(qe[5]);
    let t1 = sin(qe[5]);
    let t2 = h_e * p.rho_a;
    let t3 = 0.37142857142857144 * t2;
    let t4 = h_e * h_e;
    let t5 = p.rho_a * t4;
    let t6 = 0.05238095238095238 * t5;
    let t7 = 0.12857142857142856 * t2;
    let t8 = -0.030952380952380953 * t5;
    let t9 = 3.3333333333333335 * x_e;
    let t10 = h_e + t9;
    let t11 = h_e * t10;
    let t12 = p.rho_a * t11;
    let t13 = 0.15 * t12;
    let t14 = h_e * t4;
    let t15 = p.rho_a * t14;
    let t16 = 0.009523809523809525 * t15;
    let t17 = 0.030952380952380953 * t5;
    let t18 = -0.007142857142857143 * t15;
    let t19 = 2.5 * x_e;
    let t20 = h_e + t19;
    let t21 = t4 * t20;
    let t22 = p.rho_a * t21;
    let t23 = 0.03333333333333333 * t22;
    let t24 = -0.05238095238095238 * t5;
    let t25 = 1.4285714285714286 * x_e;
    let t26 = h_e + t25;
    let t27 = h_e * t26;
    let t28 = p.rho_a * t27;
    let t29 = 0.35 * t28;
    let t30 = 1.6666666666666667 * x_e;
    let t31 = h_e + t30;
    let t32 = t4 * t31;
    let t33 = p.rho_a * t32;
    let t34 = -0.05 * t33;
    let t35 = 1.5 * qe[3];
    let t36 = qe[1] - t35;
    let t37 = qe[1] * t36;
    let t38 = qe[3] * qe[3];
    let t39 = t38 + 35.0;
    let t40 = t37 + t39;
    let t41 = h_e * t40;
    let t42 = 0.5909090909090909 * qe[3];
    let t43 = qe[1] - t42;
    let t44 = t43 * qe[0];
    let t45 = 1.6923076923076923 * qe[3];
    let t46 = qe[1] - t45;
    let t47 = t46 * qe[2];
    let t48 = 0.5909090909090909 * t47;
    let t49 = t44 + t48;
    let t50 = 0.10476190476190476 * t49;
    let t51 = x_e + t50;
    let t52 = 105.0 * t51;
    let t53 = t41 + t52;
    let t54 = h_e * t53;
    let t55 = x_e * x_e;
    let t56 = 0.6923076923076923 * qe[2];
    let t57 = qe[0] + t56;
    let t58 = qe[0] * t57;
    let t59 = qe[2] * qe[2];
    let t60 = t58 + t59;
    let t61 = 0.37142857142857144 * t60;
    let t62 = t55 + t61;
    let t63 = 105.0 * t62;
    let t64 = t54 + t63;
    let t65 = h_e * t64;
    let t66 = p.rho_a * t65;
    let t67 = 0.009523809523809525 * t66;
    let t68 = 1.0 / h_e;
    let t69 = p.ei * t68;
    let t70 = t68 * t68;
    let t71 = t69 * t70;
    let t72 = 12.0 * t71;
    let t73 = t68 * t69;
    let t74 = 6.0 * t73;
    let t75 = -12.0 * t71;
    let t76 = 4.0 * t69;
    let t77 = -6.0 * t73;
    let t78 = 2.0 * t69;
    let t79 = h_e * t43;
    let t80 = 0.34615384615384615 * qe[2];
    let t81 = qe[0] + t80;
    let t82 = 7.090909090909091 * t81;
    let t83 = t79 + t82;
    let t84 = qde[5] * qde[5];
    let t85 = t83 * t84;
    let t86 = t0 * p.g;
    let t87 = 9.545454545454545 * t86;
    let t88 = t85 - t87;
    let t89 = h_e * t88;
    let t90 = p.rho_a * t89;
    let t91 = 0.05238095238095238 * t90;
    let t92 = 0.75 * qe[3];
    let t93 = qe[1] - t92;
    let t94 = h_e * t93;
    let t95 = 0.5909090909090909 * qe[2];
    let t96 = qe[0] + t95;
    let t97 = 5.5 * t96;
    let t98 = t94 + t97;
    let t99 = t84 * t98;
    let t100 = 8.75 * t86;
    let t101 = t99 - t100;
    let t102 = t4 * t101;
    let t103 = p.rho_a * t102;
    let t104 = 0.009523809523809525 * t103;
    let t105 = h_e * t46;
    let t106 = 2.888888888888889 * qe[2];
    let t107 = qe[0] + t106;
    let t108 = 4.153846153846154 * t107;
    let t109 = t105 + t108;
    let t110 = t84 * t109;
    let t111 = 16.153846153846153 * t86;
    let t112 = t110 - t111;
    let t113 = h_e * t112;
    let t114 = p.rho_a * t113;
    let t115 = 0.030952380952380953 * t114;
    let t116 = 1.3333333333333333 * qe[3];
    let t117 = qe[1] - t116;
    let t118 = h_e * t117;
    let t119 = 1.6923076923076923 * qe[2];
    let t120 = qe[0] + t119;
    let t121 = 4.333333333333333 * t120;
    let t122 = t118 + t121;
    let t123 = t84 * t122;
    let t124 = 11.666666666666666 * t86;
    let t125 = t123 - t124;
    let t126 = t4 * t125;
    let t127 = p.rho_a * t126;
    let t128 = -0.007142857142857143 * t127;
    let t129 = t83 * qde[0];
    let t130 = t109 * qde[2];
    let t131 = t98 * qde[1];
    let t132 = t122 * qde[3];
    let t133 = 0.75 * t132;
    let t134 = t131 - t133;
    let t135 = h_e * t134;
    let t136 = 0.3076923076923077 * t135;
    let t137 = t130 + t136;
    let t138 = 0.5909090909090909 * t137;
    let t139 = t129 + t138;
    let t140 = qde[5] * t139;
    let t141 = qe[1] * t1;
    let t142 = qe[3] * t1;
    let t143 = 6.0 * t0;
    let t144 = t142 + t143;
    let t145 = t141 - t144;
    let t146 = h_e * t145;
    let t147 = x_e * t0;
    let t148 = qe[0] + qe[2];
    let t149 = t1 * t148;
    let t150 = 0.5 * t149;
    let t151 = t64 * qde[5];
    let t152 = t10 * qde[0];
    let t153 = t26 * qde[2];
    let t154 = t20 * qde[1];
    let t155 = t31 * qde[3];
    let t156 = 1.5 * t155;
    let t157 = t154 - t156;
    let t158 = h_e * t157;
    let t159 = 0.09523809523809523 * t158;
    let t160 = t153 + t159;
    let t161 = 2.3333333333333335 * t160;
    let t162 = t152 + t161;
    let t163 = 31.5 * t162;
    let t164 = t151 + t163;
    let t165 = qde[5] * t164;
    let t166 = 0.5909090909090909 * qde[3];
    let t167 = qde[1] - t166;
    let t168 = h_e * t167;
    let t169 = 0.4074074074074074 * t168;
    let t170 = qde[2] + t169;
    let t171 = 0.6923076923076923 * t170;
    let t172 = qde[0] + t171;
    let t173 = qde[0] * t172;
    let t174 = 1.6923076923076923 * qde[3];
    let t175 = qde[1] - t174;
    let t176 = h_e * t175;
    let t177 = 0.16666666666666666 * t176;
    let t178 = qde[2] + t177;
    let t179 = qde[2] * t178;
    let t180 = 1.5 * qde[3];
    let t181 = qde[1] - t180;
    let t182 = qde[1] * t181;
    let t183 = qde[3] * qde[3];
    let t184 = t182 + t183;
    let t185 = t4 * t184;
    let t186 = 0.02564102564102564 * t185;
    let t187 = t179 + t186;
    let t188 = t173 + t187;
    let t189 = 39.0 * t188;
    let t190 = t165 + t189;
    let t191 = h_e * t190;
    let t192 = p.rho_a * t191;
    let t193 = 0.004761904761904762 * t192;
    let t194 = qe[1] * t0;
    let t195 = qe[3] * t0;
    let t196 = 6.0 * t1;
    let t197 = t195 - t196;
    let t198 = t194 - t197;
    let t199 = h_e * t198;
    let t200 = x_e * t1;
    let t201 = t0 * t148;
    let t202 = 0.5 * t201;
    let t203 = t200 + t202;
    let t204 = qe[0] * t68;
    let t205 = qe[2] * t68;
    let t206 = qe[1] + qe[3];
    let t207 = t205 - t206;
    let t208 = t68 * t207;
    let t209 = qe[2] * t208;
    let t210 = qe[1] * t206;
    let t211 = t38 + t210;
    let t212 = 0.3333333333333333 * t211;
    let t213 = t209 + t212;
    let t214 = -0.10476190476190476 * t140;
    let t215 = 0.08333333333333333 * t146;
    let t216 = t150 - t147;
    let t217 = t215 + t216;
    let t218 = p.g * t217;
    let t219 = t214 + t218;
    let t220 = h_e * t219;
    let t221 = p.rho_a * t220;
    let t222 = 0.08333333333333333 * t199;
    let t223 = t203 + t222;
    let t224 = p.g * t223;
    let t225 = h_e * t224;
    let t226 = p.rho_a * t225;
    let t227 = 2.0 * t205;
    let t228 = t227 - t206;
    let t229 = t204 - t228;
    let t230 = t68 * t229;
    let t231 = qe[0] * t230;
    let t232 = t213 + t231;
    let t233 = t69 * t232;
    let t234 = 6.0 * t233;
    let t235 = t226 + t234;
    out.mass[0][0] += t3;
    out.mass[0][1] += t6;
    out.mass[1][0] += t6;
    out.mass[0][2] += t7;
    out.mass[2][0] += t7;
    out.mass[0][3] += t8;
    out.mass[3][0] += t8;
    out.mass[0][5] += t13;
    out.mass[5][0] += t13;
    out.mass[1][1] += t16;
    out.mass[1][2] += t17;
    out.mass[2][1] += t17;
    out.mass[1][3] += t18;
    out.mass[3][1] += t18;
    out.mass[1][5] += t23;
    out.mass[5][1] += t23;
    out.mass[2][2] += t3;
    out.mass[2][3] += t24;
    out.mass[3][2] += t24;
    out.mass[2][5] += t29;
    out.mass[5][2] += t29;
    out.mass[3][3] += t16;
    out.mass[3][5] += t34;
    out.mass[5][3] += t34;
    out.mass[5][5] += t67;
    out.stiffness[0][0] += t72;
    out.stiffness[0][1] += t74;
    out.stiffness[1][0] += t74;
    out.stiffness[0][2] += t75;
    out.stiffness[2][0] += t75;
    out.stiffness[0][3] += t74;
    out.stiffness[3][0] += t74;
    out.stiffness[1][1] += t76;
    out.stiffness[1][2] += t77;
    out.stiffness[2][1] += t77;
    out.stiffness[1][3] += t78;
    out.stiffness[3][1] += t78;
    out.stiffness[2][2] += t72;
    out.stiffness[2][3] += t77;
    out.stiffness[3][2] += t77;
    out.stiffness[3][3] += t76;
    out.rhs[0] += t91;
    out.rhs[1] += t104;
    out.rhs[2] += t115;
    out.rhs[3] += t128;
    out.rhs[5] += t221;
    out.kinetic += t193;
    out.potential += t235;
}
/// The element's terms of `mass_and_rhs` on one element from `x_e` to `x_e + h_e`, added to `out` (146 operations: 39 adds, 105 multiplies, 0 divides, 2 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn mass_and_rhs_element(
    p: &Params,
    x_e: f64,
    h_e: f64,
    qe: &[f64; NE],
    qde: &[f64; NE],
    out: &mut ElementTerms,
) {
    let t0 = cos(qe[5]);
    let t1 = sin(qe[5]);
    let t2 = h_e * p.rho_a;
    let t3 = 0.37142857142857144 * t2;
    let t4 = h_e * h_e;
    let t5 = p.rho_a * t4;
    let t6 = 0.05238095238095238 * t5;
    let t7 = 0.12857142857142856 * t2;
    let t8 = -0.030952380952380953 * t5;
    let t9 = 3.3333333333333335 * x_e;
    let t10 = h_e + t9;
    let t11 = h_e * t10;
    let t12 = p.rho_a * t11;
    let t13 = 0.15 * t12;
    let t14 = h_e * t4;
    let t15 = p.rho_a * t14;
    let t16 = 0.009523809523809525 * t15;
    let t17 = 0.030952380952380953 * t5;
    let t18 = -0.007142857142857143 * t15;
    let t19 = 2.5 * x_e;
    let t20 = h_e + t19;
    let t21 = t4 * t20;
    let t22 = p.rho_a * t21;
    let t23 = 0.03333333333333333 * t22;
    let t24 = -0.05238095238095238 * t5;
    let t25 = 1.4285714285714286 * x_e;
    let t26 = h_e + t25;
    let t27 = h_e * t26;
    let t28 = p.rho_a * t27;
    let t29 = 0.35 * t28;
    let t30 = 1.6666666666666667 * x_e;
    let t31 = h_e + t30;
    let t32 = t4 * t31;
    let t33 = p.rho_a * t32;
    let t34 = -0.05 * t33;
    let t35 = 1.5 * qe[3];
    let t36 = qe[1] - t35;
    let t37 = qe[1] * t36;
    let t38 = qe[3] * qe[3];
    let t39 = t38 + 35.0;
    let t40 = t37 + t39;
    let t41 = h_e * t40;
    let t42 = 0.5909090909090909 * qe[3];
    let t43 = qe[1] - t42;
    let t44 = t43 * qe[0];
    let t45 = 1.6923076923076923 * qe[3];
    let t46 = qe[1] - t45;
    let t47 = t46 * qe[2];
    let t48 = 0.5909090909090909 * t47;
    let t49 = t44 + t48;
    let t50 = 0.10476190476190476 * t49;
    let t51 = x_e + t50;
    let t52 = x_e * x_e;
    let t53 = 0.6923076923076923 * qe[2];
    let t54 = qe[0] + t53;
    let t55 = qe[0] * t54;
    let t56 = qe[2] * qe[2];
    let t57 = t55 + t56;
    let t58 = 0.37142857142857144 * t57;
    let t59 = t52 + t58;
    let t60 = h_e * t43;
    let t61 = 0.34615384615384615 * qe[2];
    let t62 = qe[0] + t61;
    let t63 = 7.090909090909091 * t62;
    let t64 = t60 + t63;
    let t65 = qde[5] * qde[5];
    let t66 = t64 * t65;
    let t67 = t0 * p.g;
    let t68 = 9.545454545454545 * t67;
    let t69 = t66 - t68;
    let t70 = h_e * t69;
    let t71 = p.rho_a * t70;
    let t72 = 0.05238095238095238 * t71;
    let t73 = 0.75 * qe[3];
    let t74 = qe[1] - t73;
    let t75 = h_e * t74;
    let t76 = 0.5909090909090909 * qe[2];
    let t77 = qe[0] + t76;
    let t78 = 5.5 * t77;
    let t79 = t75 + t78;
    let t80 = t65 * t79;
    let t81 = 8.75 * t67;
    let t82 = t80 - t81;
    let t83 = t4 * t82;
    let t84 = p.rho_a * t83;
    let t85 = 0.009523809523809525 * t84;
    let t86 = h_e * t46;
    let t87 = 2.888888888888889 * qe[2];
    let t88 = qe[0] + t87;
    let t89 = 4.153846153846154 * t88;
    let t90 = t86 + t89;
    let t91 = t65 * t90;
    let t92 = 16.153846153846153 * t67;
    let t93 = t91 - t92;
    let t94 = h_e * t93;
    let t95 = p.rho_a * t94;
    let t96 = 0.030952380952380953 * t95;
    let t97 = 1.3333333333333333 * qe[3];
    let t98 = qe[1] - t97;
    let t99 = h_e * t98;
    let t100 = 1.6923076923076923 * qe[2];
    let t101 = qe[0] + t100;
    let t102 = 4.333333333333333 * t101;
    let t103 = t99 + t102;
    let t104 = t65 * t103;
    let t105 = 11.666666666666666 * t67;
    let t106 = t104 - t105;
    let t107 = t4 * t106;
    let t108 = p.rho_a * t107;
    let t109 = -0.007142857142857143 * t108;
    let t110 = t64 * qde[0];
    let t111 = t90 * qde[2];
    let t112 = t79 * qde[1];
    let t113 = t103 * qde[3];
    let t114 = 0.75 * t113;
    let t115 = t112 - t114;
    let t116 = h_e * t115;
    let t117 = 0.3076923076923077 * t116;
    let t118 = t111 + t117;
    let t119 = 0.5909090909090909 * t118;
    let t120 = t110 + t119;
    let t121 = qde[5] * t120;
    let t122 = qe[1] * t1;
    let t123 = qe[3] * t1;
    let t124 = 6.0 * t0;
    let t125 = t123 + t124;
    let t126 = t122 - t125;
    let t127 = h_e * t126;
    let t128 = x_e * t0;
    let t129 = qe[0] + qe[2];
    let t130 = t1 * t129;
    let t131 = 0.5 * t130;
    let t132 = 0.009523809523809525 * t41;
    let t133 = t51 + t132;
    let t134 = h_e * t133;
    let t135 = t59 + t134;
    let t136 = h_e * t135;
    let t137 = p.rho_a * t136;
    let t138 = -0.10476190476190476 * t121;
    let t139 = 0.08333333333333333 * t127;
    let t140 = t131 - t128;
    let t141 = t139 + t140;
    let t142 = p.g * t141;
    let t143 = t138 + t142;
    let t144 = h_e * t143;
    let t145 = p.rho_a * t144;
    out.mass[0][0] += t3;
    out.mass[0][1] += t6;
    out.mass[1][0] += t6;
    out.mass[0][2] += t7;
    out.mass[2][0] += t7;
    out.mass[0][3] += t8;
    out.mass[3][0] += t8;
    out.mass[0][5] += t13;
    out.mass[5][0] += t13;
    out.mass[1][1] += t16;
    out.mass[1][2] += t17;
    out.mass[2][1] += t17;
    out.mass[1][3] += t18;
    out.mass[3][1] += t18;
    out.mass[1][5] += t23;
    out.mass[5][1] += t23;
    out.mass[2][2] += t3;
    out.mass[2][3] += t24;
    out.mass[3][2] += t24;
    out.mass[2][5] += t29;
    out.mass[5][2] += t29;
    out.mass[3][3] += t16;
    out.mass[3][5] += t34;
    out.mass[5][3] += t34;
    out.mass[5][5] += t137;
    out.rhs[0] += t72;
    out.rhs[1] += t85;
    out.rhs[2] += t96;
    out.rhs[3] += t109;
    out.rhs[5] += t145;
}
/// The element's terms of `mass_matrix` on one element from `x_e` to `x_e + h_e`, added to `out` (63 operations: 16 adds, 47 multiplies, 0 divides, 0 calls).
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
    let t43 = x_e * x_e;
    let t44 = 0.6923076923076923 * qe[2];
    let t45 = qe[0] + t44;
    let t46 = qe[0] * t45;
    let t47 = qe[2] * qe[2];
    let t48 = t46 + t47;
    let t49 = 0.37142857142857144 * t48;
    let t50 = t43 + t49;
    let t51 = 0.009523809523809525 * t39;
    let t52 = 0.5909090909090909 * qe[1];
    let t53 = t52 - qe[3];
    let t54 = qe[2] * t53;
    let t55 = t42 + t54;
    let t56 = 0.10476190476190476 * t55;
    let t57 = x_e + t56;
    let t58 = t51 + t57;
    let t59 = h_e * t58;
    let t60 = t50 + t59;
    let t61 = h_e * t60;
    let t62 = p.rho_a * t61;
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
    out.mass[5][5] += t62;
}
/// The particle's terms of `eval` on one element from `x_e` to `x_e + h_e`, added to `out` (163 operations: 45 adds, 115 multiplies, 1 divides, 2 calls).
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
    let t0 = cos(qe[5]);
    let t1 = sin(qe[5]);
    let t2 = s_e + 0.5;
    let t3 = 1.0 - s_e;
    let t4 = t2 * t3;
    let t5 = t3 * t4;
    let t6 = -2.0 * t5;
    let t7 = t3 * t3;
    let t8 = t7 * h_e;
    let t9 = s_e * t8;
    let t10 = -t9;
    let t11 = 1.5 - s_e;
    let t12 = s_e * s_e;
    let t13 = t11 * t12;
    let t14 = -2.0 * t13;
    let t15 = t3 * h_e;
    let t16 = t12 * t15;
    let t17 = t6 * qe[0];
    let t18 = t10 * qe[1];
    let t19 = t14 * qe[2];
    let t20 = t16 * qe[3];
    let t21 = t19 + t20;
    let t22 = t18 + t21;
    let t23 = t17 + t22;
    let t24 = 1.0 / h_e;
    let t25 = s_e * t24;
    let t26 = t3 * t25;
    let t27 = 6.0 * t26;
    let t28 = 0.3333333333333333 - s_e;
    let t29 = t3 * t28;
    let t30 = -3.0 * t29;
    let t31 = 0.6666666666666666 - s_e;
    let t32 = s_e * t31;
    let t33 = 3.0 * t32;
    let t34 = qe[0] - qe[2];
    let t35 = t27 * t34;
    let t36 = qe[1] * t30;
    let t37 = qe[3] * t33;
    let t38 = t36 + t37;
    let t39 = t35 + t38;
    let t40 = t6 * qde[0];
    let t41 = t10 * qde[1];
    let t42 = t14 * qde[2];
    let t43 = t16 * qde[3];
    let t44 = t42 + t43;
    let t45 = t41 + t44;
    let t46 = t40 + t45;
    let t47 = 2.0 * t25;
    let t48 = t47 - t24;
    let t49 = t24 * t48;
    let t50 = -6.0 * t49;
    let t51 = 1.5 * t25;
    let t52 = t51 - t24;
    let t53 = -4.0 * t52;
    let t54 = 3.0 * t25;
    let t55 = t54 - t24;
    let t56 = -2.0 * t55;
    let t57 = t34 * t50;
    let t58 = qe[1] * t53;
    let t59 = qe[3] * t56;
    let t60 = t58 + t59;
    let t61 = t57 + t60;
    let t62 = qde[0] - qde[2];
    let t63 = t27 * t62;
    let t64 = t30 * qde[1];
    let t65 = t33 * qde[3];
    let t66 = t64 + t65;
    let t67 = t63 + t66;
    let t68 = t6 * t6;
    let t69 = p.m * t68;
    let t70 = t10 * p.m;
    let t71 = t6 * t70;
    let t72 = t14 * p.m;
    let t73 = t6 * t72;
    let t74 = t16 * p.m;
    let t75 = t6 * t74;
    let t76 = t39 * p.m;
    let t77 = t6 * t76;
    let t78 = p.m * qe[4];
    let t79 = t6 * t78;
    let t80 = -t79;
    let t81 = t10 * t10;
    let t82 = p.m * t81;
    let t83 = t10 * t72;
    let t84 = t10 * t74;
    let t85 = t10 * t76;
    let t86 = t10 * t78;
    let t87 = -t86;
    let t88 = t14 * t14;
    let t89 = p.m * t88;
    let t90 = t14 * t74;
    let t91 = t14 * t76;
    let t92 = t14 * t78;
    let t93 = -t92;
    let t94 = t16 * t16;
    let t95 = p.m * t94;
    let t96 = t16 * t76;
    let t97 = t16 * t78;
    let t98 = -t97;
    let t99 = t39 * t39;
    let t100 = p.m * t99;
    let t101 = t39 * qe[4];
    let t102 = t23 * t23;
    let t103 = p.m * t102;
    let t104 = t61 * qde[4];
    let t105 = t67 - qde[5];
    let t106 = 2.0 * t105;
    let t107 = t104 + t106;
    let t108 = qde[4] * t107;
    let t109 = qde[5] * qde[5];
    let t110 = t23 * t109;
    let t111 = t0 * p.g;
    let t112 = t110 + t111;
    let t113 = t112 - t108;
    let t114 = p.m * t113;
    let t115 = t6 * t114;
    let t116 = t10 * t114;
    let t117 = t14 * t114;
    let t118 = t16 * t114;
    let t119 = 2.0 * t67;
    let t120 = t104 + t119;
    let t121 = qde[4] * t120;
    let t122 = t112 - t121;
    let t123 = t39 * t122;
    let t124 = t46 * qde[5];
    let t125 = 2.0 * t124;
    let t126 = t123 - t125;
    let t127 = p.m * t126;
    let t128 = qe[4] * t120;
    let t129 = t23 * qde[5];
    let t130 = t39 * t129;
    let t131 = p.g * t1;
    let t132 = t39 * qde[4];
    let t133 = qe[4] * qde[5];
    let t134 = t102 * qde[5];
    let t135 = t46 * qe[4];
    let t136 = 2.0 * t135;
    let t137 = t136 - t134;
    let t138 = qde[5] * t137;
    let t139 = t46 * t46;
    let t140 = t138 - t139;
    let t141 = t23 * t111;
    let t142 = p.m * t141;
    let t143 = -t142;
    let t144 = t23 - t101;
    let t145 = p.m * t144;
    let t146 = -2.0 * t130;
    let t147 = t128 + t146;
    let t148 = qde[4] * t147;
    let t149 = -2.0 * t124;
    let t150 = t149 - t131;
    let t151 = t23 * t150;
    let t152 = t148 + t151;
    let t153 = p.m * t152;
    let t154 = -0.5 * t140;
    let t155 = 0.5 * t132;
    let t156 = t46 - t133;
    let t157 = t155 + t156;
    let t158 = t39 * t157;
    let t159 = t129 + t158;
    let t160 = qde[4] * t159;
    let t161 = t154 + t160;
    let t162 = p.m * t161;
    out.mass[0][0] += t69;
    out.mass[0][1] += t71;
    out.mass[1][0] += t71;
    out.mass[0][2] += t73;
    out.mass[2][0] += t73;
    out.mass[0][3] += t75;
    out.mass[3][0] += t75;
    out.mass[0][4] += t77;
    out.mass[4][0] += t77;
    out.mass[0][5] += t80;
    out.mass[5][0] += t80;
    out.mass[1][1] += t82;
    out.mass[1][2] += t83;
    out.mass[2][1] += t83;
    out.mass[1][3] += t84;
    out.mass[3][1] += t84;
    out.mass[1][4] += t85;
    out.mass[4][1] += t85;
    out.mass[1][5] += t87;
    out.mass[5][1] += t87;
    out.mass[2][2] += t89;
    out.mass[2][3] += t90;
    out.mass[3][2] += t90;
    out.mass[2][4] += t91;
    out.mass[4][2] += t91;
    out.mass[2][5] += t93;
    out.mass[5][2] += t93;
    out.mass[3][3] += t95;
    out.mass[3][4] += t96;
    out.mass[4][3] += t96;
    out.mass[3][5] += t98;
    out.mass[5][3] += t98;
    out.mass[4][4] += t100;
    out.mass[4][5] += t145;
    out.mass[5][4] += t145;
    out.mass[5][5] += t103;
    out.rhs[0] += t115;
    out.rhs[1] += t116;
    out.rhs[2] += t117;
    out.rhs[3] += t118;
    out.rhs[4] += t127;
    out.rhs[5] += t153;
    out.kinetic += t162;
    out.potential += t143;
}
/// The particle's terms of `mass_and_rhs` on one element from `x_e` to `x_e + h_e`, added to `out` (142 operations: 38 adds, 101 multiplies, 1 divides, 2 calls).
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
    let t0 = cos(qe[5]);
    let t1 = sin(qe[5]);
    let t2 = s_e + 0.5;
    let t3 = 1.0 - s_e;
    let t4 = t2 * t3;
    let t5 = t3 * t4;
    let t6 = -2.0 * t5;
    let t7 = t3 * t3;
    let t8 = t7 * h_e;
    let t9 = s_e * t8;
    let t10 = -t9;
    let t11 = 1.5 - s_e;
    let t12 = s_e * s_e;
    let t13 = t11 * t12;
    let t14 = -2.0 * t13;
    let t15 = t3 * h_e;
    let t16 = t12 * t15;
    let t17 = t6 * qe[0];
    let t18 = t10 * qe[1];
    let t19 = t14 * qe[2];
    let t20 = t16 * qe[3];
    let t21 = t19 + t20;
    let t22 = t18 + t21;
    let t23 = t17 + t22;
    let t24 = 1.0 / h_e;
    let t25 = s_e * t24;
    let t26 = t3 * t25;
    let t27 = 6.0 * t26;
    let t28 = 0.3333333333333333 - s_e;
    let t29 = t3 * t28;
    let t30 = -3.0 * t29;
    let t31 = 0.6666666666666666 - s_e;
    let t32 = s_e * t31;
    let t33 = 3.0 * t32;
    let t34 = qe[0] - qe[2];
    let t35 = t27 * t34;
    let t36 = qe[1] * t30;
    let t37 = qe[3] * t33;
    let t38 = t36 + t37;
    let t39 = t35 + t38;
    let t40 = t6 * qde[0];
    let t41 = t10 * qde[1];
    let t42 = t14 * qde[2];
    let t43 = t16 * qde[3];
    let t44 = t42 + t43;
    let t45 = t41 + t44;
    let t46 = t40 + t45;
    let t47 = 2.0 * t25;
    let t48 = t47 - t24;
    let t49 = t24 * t48;
    let t50 = -6.0 * t49;
    let t51 = 1.5 * t25;
    let t52 = t51 - t24;
    let t53 = -4.0 * t52;
    let t54 = 3.0 * t25;
    let t55 = t54 - t24;
    let t56 = -2.0 * t55;
    let t57 = t34 * t50;
    let t58 = qe[1] * t53;
    let t59 = qe[3] * t56;
    let t60 = t58 + t59;
    let t61 = t57 + t60;
    let t62 = qde[0] - qde[2];
    let t63 = t27 * t62;
    let t64 = t30 * qde[1];
    let t65 = t33 * qde[3];
    let t66 = t64 + t65;
    let t67 = t63 + t66;
    let t68 = t6 * t6;
    let t69 = p.m * t68;
    let t70 = t10 * p.m;
    let t71 = t6 * t70;
    let t72 = t14 * p.m;
    let t73 = t6 * t72;
    let t74 = t16 * p.m;
    let t75 = t6 * t74;
    let t76 = t39 * p.m;
    let t77 = t6 * t76;
    let t78 = p.m * qe[4];
    let t79 = t6 * t78;
    let t80 = -t79;
    let t81 = t10 * t10;
    let t82 = p.m * t81;
    let t83 = t10 * t72;
    let t84 = t10 * t74;
    let t85 = t10 * t76;
    let t86 = t10 * t78;
    let t87 = -t86;
    let t88 = t14 * t14;
    let t89 = p.m * t88;
    let t90 = t14 * t74;
    let t91 = t14 * t76;
    let t92 = t14 * t78;
    let t93 = -t92;
    let t94 = t16 * t16;
    let t95 = p.m * t94;
    let t96 = t16 * t76;
    let t97 = t16 * t78;
    let t98 = -t97;
    let t99 = t39 * t39;
    let t100 = p.m * t99;
    let t101 = t39 * qe[4];
    let t102 = t23 * t23;
    let t103 = p.m * t102;
    let t104 = t61 * qde[4];
    let t105 = t67 - qde[5];
    let t106 = 2.0 * t105;
    let t107 = t104 + t106;
    let t108 = qde[4] * t107;
    let t109 = qde[5] * qde[5];
    let t110 = t23 * t109;
    let t111 = t0 * p.g;
    let t112 = t110 + t111;
    let t113 = t112 - t108;
    let t114 = p.m * t113;
    let t115 = t6 * t114;
    let t116 = t10 * t114;
    let t117 = t14 * t114;
    let t118 = t16 * t114;
    let t119 = 2.0 * t67;
    let t120 = t104 + t119;
    let t121 = qde[4] * t120;
    let t122 = t112 - t121;
    let t123 = t39 * t122;
    let t124 = t46 * qde[5];
    let t125 = 2.0 * t124;
    let t126 = t123 - t125;
    let t127 = p.m * t126;
    let t128 = qe[4] * t120;
    let t129 = t23 * qde[5];
    let t130 = t39 * t129;
    let t131 = p.g * t1;
    let t132 = t23 - t101;
    let t133 = p.m * t132;
    let t134 = -2.0 * t130;
    let t135 = t128 + t134;
    let t136 = qde[4] * t135;
    let t137 = -2.0 * t124;
    let t138 = t137 - t131;
    let t139 = t23 * t138;
    let t140 = t136 + t139;
    let t141 = p.m * t140;
    out.mass[0][0] += t69;
    out.mass[0][1] += t71;
    out.mass[1][0] += t71;
    out.mass[0][2] += t73;
    out.mass[2][0] += t73;
    out.mass[0][3] += t75;
    out.mass[3][0] += t75;
    out.mass[0][4] += t77;
    out.mass[4][0] += t77;
    out.mass[0][5] += t80;
    out.mass[5][0] += t80;
    out.mass[1][1] += t82;
    out.mass[1][2] += t83;
    out.mass[2][1] += t83;
    out.mass[1][3] += t84;
    out.mass[3][1] += t84;
    out.mass[1][4] += t85;
    out.mass[4][1] += t85;
    out.mass[1][5] += t87;
    out.mass[5][1] += t87;
    out.mass[2][2] += t89;
    out.mass[2][3] += t90;
    out.mass[3][2] += t90;
    out.mass[2][4] += t91;
    out.mass[4][2] += t91;
    out.mass[2][5] += t93;
    out.mass[5][2] += t93;
    out.mass[3][3] += t95;
    out.mass[3][4] += t96;
    out.mass[4][3] += t96;
    out.mass[3][5] += t98;
    out.mass[5][3] += t98;
    out.mass[4][4] += t100;
    out.mass[4][5] += t133;
    out.mass[5][4] += t133;
    out.mass[5][5] += t103;
    out.rhs[0] += t115;
    out.rhs[1] += t116;
    out.rhs[2] += t117;
    out.rhs[3] += t118;
    out.rhs[4] += t127;
    out.rhs[5] += t141;
}
/// The particle's terms of `mass_matrix` on one element from `x_e` to `x_e + h_e`, added to `out` (75 operations: 17 adds, 57 multiplies, 1 divides, 0 calls).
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
    let t71 = t21 * t21;
    let t72 = p.m * t71;
    let t73 = t21 - t70;
    let t74 = p.m * t73;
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
    out.mass[4][5] += t74;
    out.mass[5][4] += t74;
    out.mass[5][5] += t72;
}
/// The number of values of [`element_shared`].
pub const ELEMENT_SHARED: usize = 8;
/// The number of entries of the beam element's mass matrix that change with the
/// state (in its upper triangle).
pub const ELEMENT_MASS_CHANGES: usize = 1;
/// Those entries `(i, j)`, `i <= j`, in the order of [`ElementChange::mass`]: the
/// others are fixed by the parameters, `x_e` and `h_e`.
pub const ELEMENT_MASS_CHANGING: [(usize, usize); ELEMENT_MASS_CHANGES] = [(5, 5)];
/// What changes in one beam element from one state to the next: its right-hand
/// side and the entries of its mass matrix that are not fixed.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ElementChange {
    /// The element's right-hand side.
    pub rhs: [f64; NE],
    /// The entries of its mass matrix at [`ELEMENT_MASS_CHANGING`].
    pub mass: [f64; ELEMENT_MASS_CHANGES],
}
impl ElementChange {
    /// All zeros.
    pub const ZERO: ElementChange = ElementChange {
        rhs: [0.0; NE],
        mass: [0.0; ELEMENT_MASS_CHANGES],
    };
}
/// The values every element's `rhs_and_changing_mass_element` reads that depend only on the parameters and the coordinates all elements share (every element's `qe` holds the same values after the field's): computed once per state, written to `out` (9 operations: 0 adds, 7 multiplies, 0 divides, 2 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn element_shared(
    p: &Params,
    qe: &[f64; NE],
    qde: &[f64; NE],
    out: &mut [f64; ELEMENT_SHARED],
) {
    let t0 = cos(qe[5]);
    let t1 = sin(qe[5]);
    let t2 = qde[5] * qde[5];
    let t3 = t0 * p.g;
    let t4 = 9.545454545454545 * t3;
    let t5 = 8.75 * t3;
    let t6 = 16.153846153846153 * t3;
    let t7 = 11.666666666666666 * t3;
    let t8 = 6.0 * t0;
    out[0] = t0;
    out[1] = t1;
    out[2] = t2;
    out[3] = t4;
    out[4] = t5;
    out[5] = t6;
    out[6] = t7;
    out[7] = t8;
}
/// The beam element's right-hand side and the entries of its mass matrix that change with the state ([`ELEMENT_MASS_CHANGING`]) on one element from `x_e` to `x_e + h_e`, written to `out`; `shared` from [`element_shared`] at the same state (105 operations: 35 adds, 70 multiplies, 0 divides, 0 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn rhs_and_changing_mass_element(
    p: &Params,
    x_e: f64,
    h_e: f64,
    qe: &[f64; NE],
    qde: &[f64; NE],
    shared: &[f64; ELEMENT_SHARED],
    out: &mut ElementChange,
) {
    let t0 = 0.5909090909090909 * qe[3];
    let t1 = qe[1] - t0;
    let t2 = t1 * h_e;
    let t3 = 0.34615384615384615 * qe[2];
    let t4 = qe[0] + t3;
    let t5 = 7.090909090909091 * t4;
    let t6 = t2 + t5;
    let t7 = t6 * shared[2];
    let t8 = shared[3] - t7;
    let t9 = h_e * t8;
    let t10 = t9 * p.rho_a;
    let t11 = -0.05238095238095238 * t10;
    let t12 = 0.75 * qe[3];
    let t13 = qe[1] - t12;
    let t14 = h_e * t13;
    let t15 = 0.5909090909090909 * qe[2];
    let t16 = qe[0] + t15;
    let t17 = 5.5 * t16;
    let t18 = t14 + t17;
    let t19 = shared[2] * t18;
    let t20 = shared[4] - t19;
    let t21 = h_e * h_e;
    let t22 = t20 * t21;
    let t23 = p.rho_a * t22;
    let t24 = -0.009523809523809525 * t23;
    let t25 = 1.6923076923076923 * qe[3];
    let t26 = qe[1] - t25;
    let t27 = h_e * t26;
    let t28 = 2.888888888888889 * qe[2];
    let t29 = qe[0] + t28;
    let t30 = 4.153846153846154 * t29;
    let t31 = t27 + t30;
    let t32 = shared[2] * t31;
    let t33 = shared[5] - t32;
    let t34 = h_e * t33;
    let t35 = p.rho_a * t34;
    let t36 = -0.030952380952380953 * t35;
    let t37 = 1.3333333333333333 * qe[3];
    let t38 = qe[1] - t37;
    let t39 = h_e * t38;
    let t40 = 1.6923076923076923 * qe[2];
    let t41 = qe[0] + t40;
    let t42 = 4.333333333333333 * t41;
    let t43 = t39 + t42;
    let t44 = shared[2] * t43;
    let t45 = shared[6] - t44;
    let t46 = t21 * t45;
    let t47 = p.rho_a * t46;
    let t48 = 0.007142857142857143 * t47;
    let t49 = t6 * qde[0];
    let t50 = t31 * qde[2];
    let t51 = t18 * qde[1];
    let t52 = t43 * qde[3];
    let t53 = 0.75 * t52;
    let t54 = t51 - t53;
    let t55 = h_e * t54;
    let t56 = 0.3076923076923077 * t55;
    let t57 = t50 + t56;
    let t58 = 0.5909090909090909 * t57;
    let t59 = t49 + t58;
    let t60 = qde[5] * t59;
    let t61 = qe[1] * shared[1];
    let t62 = qe[3] * shared[1];
    let t63 = t62 + shared[7];
    let t64 = t63 - t61;
    let t65 = h_e * t64;
    let t66 = shared[0] * x_e;
    let t67 = qe[0] + qe[2];
    let t68 = shared[1] * t67;
    let t69 = 0.5 * t68;
    let t70 = 1.5 * qe[3];
    let t71 = qe[1] - t70;
    let t72 = qe[1] * t71;
    let t73 = qe[3] * qe[3];
    let t74 = t73 + 35.0;
    let t75 = t72 + t74;
    let t76 = h_e * t75;
    let t77 = t1 * qe[0];
    let t78 = qe[2] * t26;
    let t79 = 0.5909090909090909 * t78;
    let t80 = t77 + t79;
    let t81 = 0.10476190476190476 * t80;
    let t82 = x_e + t81;
    let t83 = x_e * x_e;
    let t84 = 0.6923076923076923 * qe[2];
    let t85 = qe[0] + t84;
    let t86 = qe[0] * t85;
    let t87 = qe[2] * qe[2];
    let t88 = t86 + t87;
    let t89 = 0.37142857142857144 * t88;
    let t90 = t83 + t89;
    let t91 = -0.10476190476190476 * t60;
    let t92 = -0.08333333333333333 * t65;
    let t93 = t69 - t66;
    let t94 = t92 + t93;
    let t95 = p.g * t94;
    let t96 = t91 + t95;
    let t97 = h_e * t96;
    let t98 = p.rho_a * t97;
    let t99 = 0.009523809523809525 * t76;
    let t100 = t82 + t99;
    let t101 = h_e * t100;
    let t102 = t90 + t101;
    let t103 = h_e * t102;
    let t104 = p.rho_a * t103;
    out.rhs[0] = t11;
    out.rhs[1] = t24;
    out.rhs[2] = t36;
    out.rhs[3] = t48;
    out.rhs[4] = 0.0;
    out.rhs[5] = t98;
    out.mass[0] = t104;
}
/// Evaluates M, K, r, T, V and the outputs at one state. Assembled over the mesh from one element kernel (236 operations: 65 adds, 168 multiplies, 1 divides, 2 calls per element, 163 operations: 45 adds, 115 multiplies, 1 divides, 2 calls for the particle on its element) and the terms outside the elements (24 operations: 5 adds, 17 multiplies, 0 divides, 2 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn eval(
    p: &Params,
    q: &[f64; N],
    qd: &[f64; N],
    inputs: &[f64; NU],
    out: &mut Output,
) {
    *out = Output::ZERO;
    let t0 = sin(q[THETA]);
    let t1 = cos(q[THETA]);
    let t2 = q[U] * q[U];
    let t3 = p.m * t2;
    let t4 = t0 * p.g;
    let t5 = qd[THETA] * qd[THETA];
    let t6 = q[U] * t5;
    let t7 = t6 - t4;
    let t8 = p.m * t7;
    let t9 = t8 + inputs[IN_F];
    let t10 = p.g * t1;
    let t11 = qd[THETA] * qd[U];
    let t12 = 2.0 * t11;
    let t13 = t10 + t12;
    let t14 = q[U] * t13;
    let t15 = p.m * t14;
    let t16 = inputs[IN_TAU] - t15;
    let t17 = t2 * t5;
    let t18 = qd[U] * qd[U];
    let t19 = t17 + t18;
    let t20 = p.m * t19;
    let t21 = 0.5 * t20;
    let t22 = q[U] * t4;
    let t23 = p.m * t22;
    out.mass[U][U] = p.m;
    out.mass[THETA][THETA] = t3;
    out.rhs[U] = t9;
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
/// Evaluates M(q) and r(q, q', inputs) alone, what a time step needs besides the constant K. Assembled over the mesh from one element kernel (146 operations: 39 adds, 105 multiplies, 0 divides, 2 calls per element, 142 operations: 38 adds, 101 multiplies, 1 divides, 2 calls for the particle on its element) and the terms outside the elements (17 operations: 4 adds, 11 multiplies, 0 divides, 2 calls).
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
    let t0 = sin(q[THETA]);
    let t1 = cos(q[THETA]);
    let t2 = q[U] * q[U];
    let t3 = p.m * t2;
    let t4 = t0 * p.g;
    let t5 = qd[THETA] * qd[THETA];
    let t6 = q[U] * t5;
    let t7 = t6 - t4;
    let t8 = p.m * t7;
    let t9 = t8 + inputs[IN_F];
    let t10 = p.g * t1;
    let t11 = qd[THETA] * qd[U];
    let t12 = 2.0 * t11;
    let t13 = t10 + t12;
    let t14 = q[U] * t13;
    let t15 = p.m * t14;
    let t16 = inputs[IN_TAU] - t15;
    mass[U][U] = p.m;
    mass[THETA][THETA] = t3;
    rhs[U] = t9;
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
/// Evaluates the mass matrix M(q) alone. Assembled over the mesh from one element kernel (63 operations: 16 adds, 47 multiplies, 0 divides, 0 calls per element, 75 operations: 17 adds, 57 multiplies, 1 divides, 0 calls for the particle on its element) and the terms outside the elements (2 operations: 0 adds, 2 multiplies, 0 divides, 0 calls).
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
/// The element's terms of `jacobians` on one element from `x_e` to `x_e + h_e`, added to `out` (173 operations: 36 adds, 135 multiplies, 0 divides, 2 calls).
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
    let t0 = sin(qe[5]);
    let t1 = cos(qe[5]);
    let t2 = qde[5] * qde[5];
    let t3 = t2 * h_e;
    let t4 = t3 * p.rho_a;
    let t5 = 0.37142857142857144 * t4;
    let t6 = h_e * h_e;
    let t7 = t2 * t6;
    let t8 = p.rho_a * t7;
    let t9 = 0.05238095238095238 * t8;
    let t10 = 0.12857142857142856 * t4;
    let t11 = -0.030952380952380953 * t8;
    let t12 = t0 * p.g;
    let t13 = h_e * t12;
    let t14 = p.rho_a * t13;
    let t15 = 0.5 * t14;
    let t16 = h_e * t6;
    let t17 = t2 * t16;
    let t18 = p.rho_a * t17;
    let t19 = 0.009523809523809525 * t18;
    let t20 = 0.030952380952380953 * t8;
    let t21 = -0.007142857142857143 * t18;
    let t22 = t6 * t12;
    let t23 = p.rho_a * t22;
    let t24 = 0.08333333333333333 * t23;
    let t25 = -0.05238095238095238 * t8;
    let t26 = -0.08333333333333333 * t23;
    let t27 = 0.5909090909090909 * qde[3];
    let t28 = qde[1] - t27;
    let t29 = h_e * t28;
    let t30 = 0.4074074074074074 * t29;
    let t31 = qde[2] + t30;
    let t32 = 0.34615384615384615 * t31;
    let t33 = qde[0] + t32;
    let t34 = qde[5] * t33;
    let t35 = 0.6730769230769231 * t12;
    let t36 = t34 - t35;
    let t37 = h_e * t36;
    let t38 = p.rho_a * t37;
    let t39 = -0.7428571428571429 * t38;
    let t40 = 0.75 * qde[3];
    let t41 = qde[1] - t40;
    let t42 = h_e * t41;
    let t43 = 0.3076923076923077 * t42;
    let t44 = qde[2] + t43;
    let t45 = 0.5909090909090909 * t44;
    let t46 = qde[0] + t45;
    let t47 = qde[5] * t46;
    let t48 = 0.7954545454545454 * t12;
    let t49 = t47 - t48;
    let t50 = t6 * t49;
    let t51 = p.rho_a * t50;
    let t52 = -0.10476190476190476 * t51;
    let t53 = 1.6923076923076923 * qde[3];
    let t54 = qde[1] - t53;
    let t55 = h_e * t54;
    let t56 = 0.08333333333333333 * t55;
    let t57 = qde[2] + t56;
    let t58 = 2.888888888888889 * t57;
    let t59 = qde[0] + t58;
    let t60 = qde[5] * t59;
    let t61 = 1.9444444444444444 * t12;
    let t62 = t60 - t61;
    let t63 = h_e * t62;
    let t64 = p.rho_a * t63;
    let t65 = -0.2571428571428571 * t64;
    let t66 = 1.3333333333333333 * qde[3];
    let t67 = qde[1] - t66;
    let t68 = h_e * t67;
    let t69 = 0.13636363636363635 * t68;
    let t70 = qde[2] + t69;
    let t71 = 1.6923076923076923 * t70;
    let t72 = qde[0] + t71;
    let t73 = qde[5] * t72;
    let t74 = 1.3461538461538463 * t12;
    let t75 = t73 - t74;
    let t76 = t6 * t75;
    let t77 = p.rho_a * t76;
    let t78 = 0.06190476190476191 * t77;
    let t79 = t1 * qe[1];
    let t80 = t1 * qe[3];
    let t81 = 6.0 * t0;
    let t82 = t81 - t80;
    let t83 = t79 + t82;
    let t84 = h_e * t83;
    let t85 = t0 * x_e;
    let t86 = qe[0] + qe[2];
    let t87 = t1 * t86;
    let t88 = 0.5 * t87;
    let t89 = t85 + t88;
    let t90 = 0.5909090909090909 * qe[3];
    let t91 = qe[1] - t90;
    let t92 = h_e * t91;
    let t93 = 0.34615384615384615 * qe[2];
    let t94 = qe[0] + t93;
    let t95 = 7.090909090909091 * t94;
    let t96 = t92 + t95;
    let t97 = qde[5] * t96;
    let t98 = h_e * t97;
    let t99 = p.rho_a * t98;
    let t100 = 0.10476190476190476 * t99;
    let t101 = 0.75 * qe[3];
    let t102 = qe[1] - t101;
    let t103 = h_e * t102;
    let t104 = 0.5909090909090909 * qe[2];
    let t105 = qe[0] + t104;
    let t106 = 5.5 * t105;
    let t107 = t103 + t106;
    let t108 = qde[5] * t107;
    let t109 = t6 * t108;
    let t110 = p.rho_a * t109;
    let t111 = 0.01904761904761905 * t110;
    let t112 = 1.6923076923076923 * qe[3];
    let t113 = qe[1] - t112;
    let t114 = h_e * t113;
    let t115 = 2.888888888888889 * qe[2];
    let t116 = qe[0] + t115;
    let t117 = 4.153846153846154 * t116;
    let t118 = t114 + t117;
    let t119 = qde[5] * t118;
    let t120 = h_e * t119;
    let t121 = p.rho_a * t120;
    let t122 = 0.06190476190476191 * t121;
    let t123 = 1.3333333333333333 * qe[3];
    let t124 = qe[1] - t123;
    let t125 = h_e * t124;
    let t126 = 1.6923076923076923 * qe[2];
    let t127 = qe[0] + t126;
    let t128 = 4.333333333333333 * t127;
    let t129 = t125 + t128;
    let t130 = qde[5] * t129;
    let t131 = t6 * t130;
    let t132 = p.rho_a * t131;
    let t133 = -0.014285714285714285 * t132;
    let t134 = -0.10476190476190476 * t99;
    let t135 = -0.01904761904761905 * t110;
    let t136 = -0.06190476190476191 * t121;
    let t137 = 0.014285714285714285 * t132;
    let t138 = qde[0] * t96;
    let t139 = qde[2] * t118;
    let t140 = qde[1] * t107;
    let t141 = qde[3] * t129;
    let t142 = 0.75 * t141;
    let t143 = t140 - t142;
    let t144 = h_e * t143;
    let t145 = 0.3076923076923077 * t144;
    let t146 = t139 + t145;
    let t147 = 0.5909090909090909 * t146;
    let t148 = t138 + t147;
    let t149 = h_e * t148;
    let t150 = p.rho_a * t149;
    let t151 = -0.10476190476190476 * t150;
    let t152 = t96 * qdde[5];
    let t153 = h_e * t152;
    let t154 = p.rho_a * t153;
    let t155 = 0.10476190476190476 * t154;
    let t156 = t107 * qdde[5];
    let t157 = t6 * t156;
    let t158 = p.rho_a * t157;
    let t159 = 0.01904761904761905 * t158;
    let t160 = t118 * qdde[5];
    let t161 = h_e * t160;
    let t162 = p.rho_a * t161;
    let t163 = 0.06190476190476191 * t162;
    let t164 = t129 * qdde[5];
    let t165 = t6 * t164;
    let t166 = p.rho_a * t165;
    let t167 = -0.014285714285714285 * t166;
    let t168 = 0.08333333333333333 * t84;
    let t169 = t89 + t168;
    let t170 = p.g * t169;
    let t171 = h_e * t170;
    let t172 = p.rho_a * t171;
    out.rhs_position[0][0] += t5;
    out.rhs_position[0][1] += t9;
    out.rhs_position[0][2] += t10;
    out.rhs_position[0][3] += t11;
    out.rhs_position[0][5] += t15;
    out.rhs_position[1][0] += t9;
    out.rhs_position[1][1] += t19;
    out.rhs_position[1][2] += t20;
    out.rhs_position[1][3] += t21;
    out.rhs_position[1][5] += t24;
    out.rhs_position[2][0] += t10;
    out.rhs_position[2][1] += t20;
    out.rhs_position[2][2] += t5;
    out.rhs_position[2][3] += t25;
    out.rhs_position[2][5] += t15;
    out.rhs_position[3][0] += t11;
    out.rhs_position[3][1] += t21;
    out.rhs_position[3][2] += t25;
    out.rhs_position[3][3] += t19;
    out.rhs_position[3][5] += t26;
    out.rhs_position[5][0] += t39;
    out.rhs_position[5][1] += t52;
    out.rhs_position[5][2] += t65;
    out.rhs_position[5][3] += t78;
    out.rhs_position[5][5] += t172;
    out.rhs_velocity[0][5] += t100;
    out.rhs_velocity[1][5] += t111;
    out.rhs_velocity[2][5] += t122;
    out.rhs_velocity[3][5] += t133;
    out.rhs_velocity[5][0] += t134;
    out.rhs_velocity[5][1] += t135;
    out.rhs_velocity[5][2] += t136;
    out.rhs_velocity[5][3] += t137;
    out.rhs_velocity[5][5] += t151;
    out.mass_position[5][0] += t155;
    out.mass_position[5][1] += t159;
    out.mass_position[5][2] += t163;
    out.mass_position[5][3] += t167;
}
/// The particle's terms of `jacobians` on one element from `x_e` to `x_e + h_e`, added to `out` (521 operations: 148 adds, 370 multiplies, 1 divides, 2 calls).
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
    let t0 = cos(qe[5]);
    let t1 = sin(qe[5]);
    let t2 = s_e + 0.5;
    let t3 = 1.0 - s_e;
    let t4 = t2 * t3;
    let t5 = t3 * t4;
    let t6 = -2.0 * t5;
    let t7 = t3 * t3;
    let t8 = t7 * h_e;
    let t9 = s_e * t8;
    let t10 = -t9;
    let t11 = 1.5 - s_e;
    let t12 = s_e * s_e;
    let t13 = t11 * t12;
    let t14 = -2.0 * t13;
    let t15 = t3 * h_e;
    let t16 = t12 * t15;
    let t17 = t6 * qe[0];
    let t18 = t10 * qe[1];
    let t19 = t14 * qe[2];
    let t20 = t16 * qe[3];
    let t21 = t19 + t20;
    let t22 = t18 + t21;
    let t23 = t17 + t22;
    let t24 = 1.0 / h_e;
    let t25 = t3 * t24;
    let t26 = s_e * t25;
    let t27 = 6.0 * t26;
    let t28 = 0.3333333333333333 - s_e;
    let t29 = t3 * t28;
    let t30 = -3.0 * t29;
    let t31 = 0.6666666666666666 - s_e;
    let t32 = s_e * t31;
    let t33 = 3.0 * t32;
    let t34 = qe[0] - qe[2];
    let t35 = t27 * t34;
    let t36 = qe[1] * t30;
    let t37 = qe[3] * t33;
    let t38 = t36 + t37;
    let t39 = t35 + t38;
    let t40 = t6 * qde[0];
    let t41 = t10 * qde[1];
    let t42 = t14 * qde[2];
    let t43 = t16 * qde[3];
    let t44 = t42 + t43;
    let t45 = t41 + t44;
    let t46 = t40 + t45;
    let t47 = 0.5 - s_e;
    let t48 = t24 * t24;
    let t49 = t47 * t48;
    let t50 = 12.0 * t49;
    let t51 = t24 * t31;
    let t52 = 6.0 * t51;
    let t53 = t24 * t28;
    let t54 = 6.0 * t53;
    let t55 = t34 * t50;
    let t56 = qe[1] * t52;
    let t57 = qe[3] * t54;
    let t58 = t56 + t57;
    let t59 = t55 + t58;
    let t60 = qde[0] - qde[2];
    let t61 = t27 * t60;
    let t62 = t30 * qde[1];
    let t63 = t33 * qde[3];
    let t64 = t62 + t63;
    let t65 = t61 + t64;
    let t66 = t50 * t60;
    let t67 = qde[1] * t52;
    let t68 = qde[3] * t54;
    let t69 = t67 + t68;
    let t70 = t66 + t69;
    let t71 = qde[4] * qde[4];
    let t72 = t50 * t71;
    let t73 = qde[5] * qde[5];
    let t74 = t6 * t73;
    let t75 = t74 - t72;
    let t76 = t75 * p.m;
    let t77 = t6 * t76;
    let t78 = t52 * t71;
    let t79 = t10 * t73;
    let t80 = t79 - t78;
    let t81 = p.m * t80;
    let t82 = t6 * t81;
    let t83 = t14 * t73;
    let t84 = t72 + t83;
    let t85 = p.m * t84;
    let t86 = t6 * t85;
    let t87 = t54 * t71;
    let t88 = t16 * t73;
    let t89 = t88 - t87;
    let t90 = p.m * t89;
    let t91 = t6 * t90;
    let t92 = t24 * t34;
    let t93 = qe[1] + qe[3];
    let t94 = 0.5 * t93;
    let t95 = t92 + t94;
    let t96 = t24 * qde[4];
    let t97 = t96 * t96;
    let t98 = t95 * t97;
    let t99 = t70 * qde[4];
    let t100 = t39 * t73;
    let t101 = 0.5 * t100;
    let t102 = t99 - t101;
    let t103 = 0.16666666666666666 * t102;
    let t104 = t98 - t103;
    let t105 = t6 * t104;
    let t106 = t59 * qde[4];
    let t107 = qde[5] - t65;
    let t108 = 2.0 * t107;
    let t109 = t106 - t108;
    let t110 = qde[4] * t109;
    let t111 = t23 * t73;
    let t112 = t0 * p.g;
    let t113 = t111 + t112;
    let t114 = t113 - t110;
    let t115 = t27 * t114;
    let t116 = 0.08333333333333333 * t115;
    let t117 = t105 + t116;
    let t118 = p.m * t117;
    let t119 = 12.0 * t118;
    let t120 = p.g * t1;
    let t121 = p.m * t120;
    let t122 = t6 * t121;
    let t123 = -t122;
    let t124 = t10 * t76;
    let t125 = t10 * t81;
    let t126 = t10 * t85;
    let t127 = t10 * t90;
    let t128 = t10 * t104;
    let t129 = t30 * t114;
    let t130 = t10 * t121;
    let t131 = -t130;
    let t132 = t14 * t76;
    let t133 = t14 * t81;
    let t134 = t14 * t85;
    let t135 = t14 * t90;
    let t136 = t14 * t104;
    let t137 = t136 - t116;
    let t138 = p.m * t137;
    let t139 = 12.0 * t138;
    let t140 = t14 * t121;
    let t141 = -t140;
    let t142 = t16 * t76;
    let t143 = t16 * t81;
    let t144 = t16 * t85;
    let t145 = t16 * t90;
    let t146 = t16 * t104;
    let t147 = t33 * t114;
    let t148 = t16 * t121;
    let t149 = -t148;
    let t150 = 2.0 * t65;
    let t151 = t106 + t150;
    let t152 = qde[4] * t151;
    let t153 = t152 - t113;
    let t154 = t27 * t153;
    let t155 = t39 * t75;
    let t156 = t155 - t154;
    let t157 = p.m * t156;
    let t158 = t30 * t153;
    let t159 = t39 * t80;
    let t160 = t159 - t158;
    let t161 = p.m * t160;
    let t162 = t39 * t84;
    let t163 = t154 + t162;
    let t164 = p.m * t163;
    let t165 = t33 * t153;
    let t166 = t39 * t89;
    let t167 = t166 - t165;
    let t168 = p.m * t167;
    let t169 = t39 * t104;
    let t170 = t59 * t153;
    let t171 = t65 * qde[5];
    let t172 = t39 * t120;
    let t173 = p.m * t172;
    let t174 = -t173;
    let t175 = t6 * t39;
    let t176 = t23 * t27;
    let t177 = t175 + t176;
    let t178 = qde[5] * t177;
    let t179 = qde[4] * qe[4];
    let t180 = t50 * t179;
    let t181 = 0.5 * t180;
    let t182 = t178 - t181;
    let t183 = qde[4] * t182;
    let t184 = t46 * qde[5];
    let t185 = 0.5 * t120;
    let t186 = t184 + t185;
    let t187 = t6 * t186;
    let t188 = t183 + t187;
    let t189 = p.m * t188;
    let t190 = -2.0 * t189;
    let t191 = t10 * t39;
    let t192 = t23 * t30;
    let t193 = t191 + t192;
    let t194 = qde[5] * t193;
    let t195 = t52 * t179;
    let t196 = 0.5 * t195;
    let t197 = t194 - t196;
    let t198 = qde[4] * t197;
    let t199 = t10 * t186;
    let t200 = t198 + t199;
    let t201 = p.m * t200;
    let t202 = -2.0 * t201;
    let t203 = t14 * t39;
    let t204 = t203 - t176;
    let t205 = qde[5] * t204;
    let t206 = t181 + t205;
    let t207 = qde[4] * t206;
    let t208 = t14 * t186;
    let t209 = t207 + t208;
    let t210 = p.m * t209;
    let t211 = -2.0 * t210;
    let t212 = t16 * t39;
    let t213 = t23 * t33;
    let t214 = t212 + t213;
    let t215 = qde[5] * t214;
    let t216 = t54 * t179;
    let t217 = 0.5 * t216;
    let t218 = t215 - t217;
    let t219 = qde[4] * t218;
    let t220 = t16 * t186;
    let t221 = t219 + t220;
    let t222 = p.m * t221;
    let t223 = -2.0 * t222;
    let t224 = t39 * t39;
    let t225 = t23 * t59;
    let t226 = t224 + t225;
    let t227 = qde[5] * t226;
    let t228 = t70 * qe[4];
    let t229 = t65 + t228;
    let t230 = t98 * qe[4];
    let t231 = t39 * t46;
    let t232 = t23 * t65;
    let t233 = t231 + t232;
    let t234 = qde[5] * t233;
    let t235 = 0.5 * t172;
    let t236 = t234 + t235;
    let t237 = t23 * t112;
    let t238 = p.m * t237;
    let t239 = -t238;
    let t240 = qde[4] * p.m;
    let t241 = t27 * t240;
    let t242 = t6 * t241;
    let t243 = -2.0 * t242;
    let t244 = t30 * t240;
    let t245 = t6 * t244;
    let t246 = -2.0 * t245;
    let t247 = 2.0 * t242;
    let t248 = t33 * t240;
    let t249 = t6 * t248;
    let t250 = -2.0 * t249;
    let t251 = t106 - t107;
    let t252 = p.m * t251;
    let t253 = t6 * t252;
    let t254 = -2.0 * t253;
    let t255 = t23 * qde[5];
    let t256 = qde[4] + t255;
    let t257 = p.m * t256;
    let t258 = t6 * t257;
    let t259 = 2.0 * t258;
    let t260 = t10 * t241;
    let t261 = -2.0 * t260;
    let t262 = t10 * t244;
    let t263 = -2.0 * t262;
    let t264 = 2.0 * t260;
    let t265 = t10 * t248;
    let t266 = -2.0 * t265;
    let t267 = t10 * t252;
    let t268 = -2.0 * t267;
    let t269 = t10 * t257;
    let t270 = 2.0 * t269;
    let t271 = t14 * t241;
    let t272 = -2.0 * t271;
    let t273 = t14 * t244;
    let t274 = -2.0 * t273;
    let t275 = 2.0 * t271;
    let t276 = t14 * t248;
    let t277 = -2.0 * t276;
    let t278 = t14 * t252;
    let t279 = -2.0 * t278;
    let t280 = t14 * t257;
    let t281 = 2.0 * t280;
    let t282 = t16 * t241;
    let t283 = -2.0 * t282;
    let t284 = t16 * t244;
    let t285 = -2.0 * t284;
    let t286 = 2.0 * t282;
    let t287 = t16 * t248;
    let t288 = -2.0 * t287;
    let t289 = t16 * t252;
    let t290 = -2.0 * t289;
    let t291 = t16 * t257;
    let t292 = 2.0 * t291;
    let t293 = t27 * t39;
    let t294 = qde[4] * t293;
    let t295 = t6 * qde[5];
    let t296 = t294 + t295;
    let t297 = p.m * t296;
    let t298 = -2.0 * t297;
    let t299 = t30 * t39;
    let t300 = qde[4] * t299;
    let t301 = t10 * qde[5];
    let t302 = t300 + t301;
    let t303 = p.m * t302;
    let t304 = -2.0 * t303;
    let t305 = t14 * qde[5];
    let t306 = t305 - t294;
    let t307 = p.m * t306;
    let t308 = -2.0 * t307;
    let t309 = t33 * t39;
    let t310 = qde[4] * t309;
    let t311 = t16 * qde[5];
    let t312 = t310 + t311;
    let t313 = p.m * t312;
    let t314 = -2.0 * t313;
    let t315 = t65 + t106;
    let t316 = t39 * t315;
    let t317 = p.m * t316;
    let t318 = -2.0 * t317;
    let t319 = t23 * t39;
    let t320 = qde[5] * t319;
    let t321 = t320 - t46;
    let t322 = p.m * t321;
    let t323 = 2.0 * t322;
    let t324 = t27 * qe[4];
    let t325 = qde[4] * t324;
    let t326 = t6 * t255;
    let t327 = t326 - t325;
    let t328 = p.m * t327;
    let t329 = -2.0 * t328;
    let t330 = t30 * qe[4];
    let t331 = qde[4] * t330;
    let t332 = t10 * t255;
    let t333 = t332 - t331;
    let t334 = p.m * t333;
    let t335 = -2.0 * t334;
    let t336 = t14 * t255;
    let t337 = t325 + t336;
    let t338 = p.m * t337;
    let t339 = -2.0 * t338;
    let t340 = t33 * qe[4];
    let t341 = qde[4] * t340;
    let t342 = t16 * t255;
    let t343 = t342 - t341;
    let t344 = p.m * t343;
    let t345 = -2.0 * t344;
    let t346 = qe[4] * t315;
    let t347 = t346 - t320;
    let t348 = p.m * t347;
    let t349 = 2.0 * t348;
    let t350 = t39 * qde[4];
    let t351 = t46 + t350;
    let t352 = t23 * t351;
    let t353 = p.m * t352;
    let t354 = -2.0 * t353;
    let t355 = p.m * qdde[4];
    let t356 = t27 * t355;
    let t357 = t6 * t356;
    let t358 = t30 * t355;
    let t359 = t6 * t358;
    let t360 = -t357;
    let t361 = t33 * t355;
    let t362 = t6 * t361;
    let t363 = t6 - t14;
    let t364 = t363 * qdde[2];
    let t365 = t39 * qdde[4];
    let t366 = t6 * qdde[0];
    let t367 = t10 * qdde[1];
    let t368 = t16 * qdde[3];
    let t369 = qe[4] * qdde[5];
    let t370 = t368 - t369;
    let t371 = t367 + t370;
    let t372 = 0.5 * t371;
    let t373 = t366 + t372;
    let t374 = 2.0 * t373;
    let t375 = t365 + t374;
    let t376 = t375 - t364;
    let t377 = t27 * t376;
    let t378 = t59 * qdde[4];
    let t379 = t30 * qdde[1];
    let t380 = t33 * qdde[3];
    let t381 = t380 - qdde[5];
    let t382 = t379 + t381;
    let t383 = t378 + t382;
    let t384 = t6 * t383;
    let t385 = t377 + t384;
    let t386 = p.m * t385;
    let t387 = t10 * t356;
    let t388 = t10 * t358;
    let t389 = -t387;
    let t390 = t10 * t361;
    let t391 = qdde[0] - qdde[2];
    let t392 = t27 * t391;
    let t393 = t14 * qdde[2];
    let t394 = t370 + t393;
    let t395 = t366 + t394;
    let t396 = t365 + t395;
    let t397 = t30 * t396;
    let t398 = t14 * t356;
    let t399 = t14 * t358;
    let t400 = -t398;
    let t401 = t14 * t361;
    let t402 = t363 * qdde[0];
    let t403 = t372 + t393;
    let t404 = t14 * t383;
    let t405 = t16 * t356;
    let t406 = t16 * t358;
    let t407 = -t405;
    let t408 = t16 * t361;
    let t409 = t367 - t369;
    let t410 = t393 + t409;
    let t411 = t366 + t410;
    let t412 = t365 + t411;
    let t413 = t33 * t412;
    let t414 = t371 + t393;
    let t415 = t366 + t414;
    let t416 = 0.5 * t415;
    let t417 = t365 + t416;
    let t418 = t27 * t417;
    let t419 = t6 * qdde[5];
    let t420 = t30 * t417;
    let t421 = t10 * qdde[5];
    let t422 = t14 * qdde[5];
    let t423 = t33 * t417;
    let t424 = t16 * qdde[5];
    let t425 = t59 * t417;
    let t426 = t379 + t380;
    let t427 = t392 + t426;
    let t428 = t39 * t427;
    let t429 = t6 - t324;
    let t430 = qdde[4] * t429;
    let t431 = t23 * qdde[5];
    let t432 = t6 * t431;
    let t433 = 2.0 * t432;
    let t434 = t430 + t433;
    let t435 = p.m * t434;
    let t436 = t10 - t330;
    let t437 = qdde[4] * t436;
    let t438 = t10 * t431;
    let t439 = 2.0 * t438;
    let t440 = t437 + t439;
    let t441 = p.m * t440;
    let t442 = t14 + t324;
    let t443 = qdde[4] * t442;
    let t444 = t14 * t431;
    let t445 = 2.0 * t444;
    let t446 = t443 + t445;
    let t447 = p.m * t446;
    let t448 = t16 - t340;
    let t449 = qdde[4] * t448;
    let t450 = t16 * t431;
    let t451 = 2.0 * t450;
    let t452 = t449 + t451;
    let t453 = p.m * t452;
    let t454 = t378 + t426;
    let t455 = t392 + t454;
    let t456 = qe[4] * t455;
    let t457 = t39 * t431;
    let t458 = 2.0 * t457;
    let t459 = 12.0 * t128;
    let t460 = t129 + t459;
    let t461 = p.m * t460;
    let t462 = 12.0 * t146;
    let t463 = t147 + t462;
    let t464 = p.m * t463;
    let t465 = 12.0 * t169;
    let t466 = -2.0 * t171;
    let t467 = t466 - t170;
    let t468 = t465 + t467;
    let t469 = p.m * t468;
    let t470 = 6.0 * t230;
    let t471 = t236 + t470;
    let t472 = 0.5 * t106;
    let t473 = t229 + t472;
    let t474 = t473 - t227;
    let t475 = qde[4] * t474;
    let t476 = t471 - t475;
    let t477 = p.m * t476;
    let t478 = -2.0 * t477;
    let t479 = 2.0 * t379;
    let t480 = t381 + t479;
    let t481 = t378 + t480;
    let t482 = t392 + t481;
    let t483 = t10 * t482;
    let t484 = t397 + t483;
    let t485 = p.m * t484;
    let t486 = -2.0 * t403;
    let t487 = t486 - t365;
    let t488 = t487 - t402;
    let t489 = t27 * t488;
    let t490 = t404 + t489;
    let t491 = p.m * t490;
    let t492 = 2.0 * t380;
    let t493 = t492 - qdde[5];
    let t494 = t379 + t493;
    let t495 = t378 + t494;
    let t496 = t392 + t495;
    let t497 = t16 * t496;
    let t498 = t413 + t497;
    let t499 = p.m * t498;
    let t500 = 2.0 * t418;
    let t501 = t419 + t500;
    let t502 = p.m * t501;
    let t503 = 2.0 * t420;
    let t504 = t421 + t503;
    let t505 = p.m * t504;
    let t506 = -2.0 * t418;
    let t507 = t422 + t506;
    let t508 = p.m * t507;
    let t509 = 2.0 * t423;
    let t510 = t424 + t509;
    let t511 = p.m * t510;
    let t512 = 2.0 * t425;
    let t513 = t428 + t512;
    let t514 = p.m * t513;
    let t515 = t458 - t368;
    let t516 = t515 - t367;
    let t517 = t516 - t393;
    let t518 = t517 - t366;
    let t519 = t518 - t456;
    let t520 = p.m * t519;
    out.rhs_position[0][0] += t77;
    out.rhs_position[0][1] += t82;
    out.rhs_position[0][2] += t86;
    out.rhs_position[0][3] += t91;
    out.rhs_position[0][4] += t119;
    out.rhs_position[0][5] += t123;
    out.rhs_position[1][0] += t124;
    out.rhs_position[1][1] += t125;
    out.rhs_position[1][2] += t126;
    out.rhs_position[1][3] += t127;
    out.rhs_position[1][4] += t461;
    out.rhs_position[1][5] += t131;
    out.rhs_position[2][0] += t132;
    out.rhs_position[2][1] += t133;
    out.rhs_position[2][2] += t134;
    out.rhs_position[2][3] += t135;
    out.rhs_position[2][4] += t139;
    out.rhs_position[2][5] += t141;
    out.rhs_position[3][0] += t142;
    out.rhs_position[3][1] += t143;
    out.rhs_position[3][2] += t144;
    out.rhs_position[3][3] += t145;
    out.rhs_position[3][4] += t464;
    out.rhs_position[3][5] += t149;
    out.rhs_position[4][0] += t157;
    out.rhs_position[4][1] += t161;
    out.rhs_position[4][2] += t164;
    out.rhs_position[4][3] += t168;
    out.rhs_position[4][4] += t469;
    out.rhs_position[4][5] += t174;
    out.rhs_position[5][0] += t190;
    out.rhs_position[5][1] += t202;
    out.rhs_position[5][2] += t211;
    out.rhs_position[5][3] += t223;
    out.rhs_position[5][4] += t478;
    out.rhs_position[5][5] += t239;
    out.rhs_velocity[0][0] += t243;
    out.rhs_velocity[0][1] += t246;
    out.rhs_velocity[0][2] += t247;
    out.rhs_velocity[0][3] += t250;
    out.rhs_velocity[0][4] += t254;
    out.rhs_velocity[0][5] += t259;
    out.rhs_velocity[1][0] += t261;
    out.rhs_velocity[1][1] += t263;
    out.rhs_velocity[1][2] += t264;
    out.rhs_velocity[1][3] += t266;
    out.rhs_velocity[1][4] += t268;
    out.rhs_velocity[1][5] += t270;
    out.rhs_velocity[2][0] += t272;
    out.rhs_velocity[2][1] += t274;
    out.rhs_velocity[2][2] += t275;
    out.rhs_velocity[2][3] += t277;
    out.rhs_velocity[2][4] += t279;
    out.rhs_velocity[2][5] += t281;
    out.rhs_velocity[3][0] += t283;
    out.rhs_velocity[3][1] += t285;
    out.rhs_velocity[3][2] += t286;
    out.rhs_velocity[3][3] += t288;
    out.rhs_velocity[3][4] += t290;
    out.rhs_velocity[3][5] += t292;
    out.rhs_velocity[4][0] += t298;
    out.rhs_velocity[4][1] += t304;
    out.rhs_velocity[4][2] += t308;
    out.rhs_velocity[4][3] += t314;
    out.rhs_velocity[4][4] += t318;
    out.rhs_velocity[4][5] += t323;
    out.rhs_velocity[5][0] += t329;
    out.rhs_velocity[5][1] += t335;
    out.rhs_velocity[5][2] += t339;
    out.rhs_velocity[5][3] += t345;
    out.rhs_velocity[5][4] += t349;
    out.rhs_velocity[5][5] += t354;
    out.mass_position[0][0] += t357;
    out.mass_position[0][1] += t359;
    out.mass_position[0][2] += t360;
    out.mass_position[0][3] += t362;
    out.mass_position[0][4] += t386;
    out.mass_position[1][0] += t387;
    out.mass_position[1][1] += t388;
    out.mass_position[1][2] += t389;
    out.mass_position[1][3] += t390;
    out.mass_position[1][4] += t485;
    out.mass_position[2][0] += t398;
    out.mass_position[2][1] += t399;
    out.mass_position[2][2] += t400;
    out.mass_position[2][3] += t401;
    out.mass_position[2][4] += t491;
    out.mass_position[3][0] += t405;
    out.mass_position[3][1] += t406;
    out.mass_position[3][2] += t407;
    out.mass_position[3][3] += t408;
    out.mass_position[3][4] += t499;
    out.mass_position[4][0] += t502;
    out.mass_position[4][1] += t505;
    out.mass_position[4][2] += t508;
    out.mass_position[4][3] += t511;
    out.mass_position[4][4] += t514;
    out.mass_position[5][0] += t435;
    out.mass_position[5][1] += t441;
    out.mass_position[5][2] += t447;
    out.mass_position[5][3] += t453;
    out.mass_position[5][4] += t520;
}
/// Evaluates the exact derivatives `dr/dq`, `dr/dq'`, `dr/du` and `(dM/dq) qdd` at one state and acceleration `qdd`, what Newton's method and linearization need. Assembled over the mesh from one element kernel (173 operations: 36 adds, 135 multiplies, 0 divides, 2 calls per element, 521 operations: 148 adds, 370 multiplies, 1 divides, 2 calls for the particle on its element) and the derivatives of the terms outside the elements (24 operations: 2 adds, 20 multiplies, 0 divides, 2 calls).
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
    let t0 = cos(q[THETA]);
    let t1 = sin(q[THETA]);
    let t2 = qd[THETA] * qd[THETA];
    let t3 = t2 * p.m;
    let t4 = t0 * p.g;
    let t5 = p.m * t4;
    let t6 = -t5;
    let t7 = qd[THETA] * qd[U];
    let t8 = t1 * q[U];
    let t9 = p.g * t8;
    let t10 = p.m * t9;
    let t11 = qd[THETA] * q[U];
    let t12 = p.m * t11;
    let t13 = 2.0 * t12;
    let t14 = -2.0 * t12;
    let t15 = qd[U] * q[U];
    let t16 = p.m * t15;
    let t17 = -2.0 * t16;
    let t18 = q[U] * qdd[THETA];
    let t19 = p.m * t18;
    let t20 = 2.0 * t19;
    let t21 = -2.0 * t7;
    let t22 = t21 - t4;
    let t23 = p.m * t22;
    out.rhs_position[U][U] = t3;
    out.rhs_position[U][THETA] = t6;
    out.rhs_position[THETA][U] = t23;
    out.rhs_position[THETA][THETA] = t10;
    out.rhs_velocity[U][THETA] = t13;
    out.rhs_velocity[THETA][U] = t14;
    out.rhs_velocity[THETA][THETA] = t17;
    out.rhs_input[U][IN_F] = 1.0;
    out.rhs_input[THETA][IN_TAU] = 1.0;
    out.mass_position[THETA][U] = t20;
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
/// The beam element's positions of `shapes` on one element from `x_e` to `x_e + h_e`, written to `out` (30 operations: 11 adds, 17 multiplies, 0 divides, 2 calls).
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
    let t1 = cos(qe[5]);
    let t2 = t0 * qe[0];
    let t3 = t1 * x_e;
    let t4 = t3 - t2;
    let t5 = qe[0] * t1;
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
    let t16 = t1 * t15;
    let t17 = t1 * t12;
    let t18 = t0 * t15;
    let t19 = x_e + h_e;
    let t20 = t1 * t19;
    let t21 = t0 * qe[2];
    let t22 = t20 - t21;
    let t23 = t0 * t19;
    let t24 = t1 * qe[2];
    let t25 = t23 + t24;
    let t26 = -0.125 * t13;
    let t27 = t16 + t26;
    let t28 = 0.125 * t17;
    let t29 = t18 + t28;
    out[0] += t4;
    out[1] += t7;
    out[2] += t27;
    out[3] += t29;
    out[4] += t22;
    out[5] += t25;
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
    let t0 = sin(qe[5]);
    let t1 = cos(qe[5]);
    let t2 = 2.0 - s_e;
    let t3 = t2 * qe[1];
    let t4 = 1.0 - s_e;
    let t5 = t4 * qe[3];
    let t6 = t3 + t5;
    let t7 = t6 * h_e;
    let t8 = 1.5 - s_e;
    let t9 = t8 * qe[0];
    let t10 = t8 * qe[2];
    let t11 = t10 - t9;
    let t12 = 2.0 * t11;
    let t13 = t12 - t7;
    let t14 = s_e * t13;
    let t15 = qe[1] * h_e;
    let t16 = t14 + t15;
    let t17 = s_e * t16;
    let t18 = qe[0] + t17;
    let t19 = t18 * t0;
    let t20 = t1 * qe[4];
    let t21 = t20 - t19;
    let t22 = t18 * t1;
    let t23 = t0 * qe[4];
    let t24 = t22 + t23;
    out[0] += t21;
    out[1] += t24;
}
/// Evaluates the positions of the `shape` items in the plane (`x` then `y` of each point, shape after shape), what pictures of the arm draw. Assembled over the mesh from one element's samples (30 operations: 11 adds, 17 multiplies, 0 divides, 2 calls), the particle's points on its element (25 operations: 10 adds, 13 multiplies, 0 divides, 2 calls) and the points outside the mesh (0 operations: 0 adds, 0 multiplies, 0 divides, 0 calls).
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
