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
/// The particle's terms of `jacobians` on one element from `x_e` to `x_e + h_e`, added to `out` (1695 operations: 434 adds, 1258 multiplies, 1 divides, 2 calls).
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
    let t3 = t2 * t2;
    let t4 = 1.0 - s_e;
    let t5 = t3 * t4;
    let t6 = t4 * t5;
    let t7 = t4 * t6;
    let t8 = t4 * t7;
    let t9 = qde[5] * qde[5];
    let t10 = t8 * t9;
    let t11 = 2.0 - s_e;
    let t12 = 1.0 / h_e;
    let t13 = s_e * t12;
    let t14 = t13 * t13;
    let t15 = t11 * t14;
    let t16 = s_e * t15;
    let t17 = 2.0 * t13;
    let t18 = t12 - t17;
    let t19 = t12 * t18;
    let t20 = 3.0 * t14;
    let t21 = t20 - t19;
    let t22 = 0.25 * t21;
    let t23 = t22 - t16;
    let t24 = qde[4] * qde[4];
    let t25 = t23 * t24;
    let t26 = 6.0 * t25;
    let t27 = t26 - t10;
    let t28 = t27 * p.m;
    let t29 = -4.0 * t28;
    let t30 = t2 * t4;
    let t31 = t4 * t30;
    let t32 = t4 * t31;
    let t33 = t4 * t32;
    let t34 = h_e * t33;
    let t35 = s_e * t34;
    let t36 = t9 * t35;
    let t37 = 0.6666666666666666 - s_e;
    let t38 = 1.5 - s_e;
    let t39 = t37 * t38;
    let t40 = t13 * t39;
    let t41 = s_e * t40;
    let t42 = 1.5 * t13;
    let t43 = t12 - t42;
    let t44 = 0.3333333333333333 * t43;
    let t45 = t44 - t41;
    let t46 = t24 * t45;
    let t47 = 6.0 * t46;
    let t48 = t36 + t47;
    let t49 = p.m * t48;
    let t50 = 2.0 * t49;
    let t51 = t31 * t38;
    let t52 = t9 * t51;
    let t53 = s_e * s_e;
    let t54 = t52 * t53;
    let t55 = 0.16666666666666666 * t54;
    let t56 = t25 + t55;
    let t57 = p.m * t56;
    let t58 = 24.0 * t57;
    let t59 = 0.3333333333333333 - s_e;
    let t60 = t38 * t59;
    let t61 = t13 * t60;
    let t62 = s_e * t61;
    let t63 = 3.0 * t13;
    let t64 = t12 - t63;
    let t65 = 0.16666666666666666 * t64;
    let t66 = t65 - t62;
    let t67 = t24 * t66;
    let t68 = h_e * t32;
    let t69 = t9 * t68;
    let t70 = t53 * t69;
    let t71 = 0.16666666666666666 * t70;
    let t72 = t67 - t71;
    let t73 = p.m * t72;
    let t74 = 12.0 * t73;
    let t75 = t12 + t63;
    let t76 = t12 * t75;
    let t77 = 12.0 * t14;
    let t78 = t76 - t77;
    let t79 = t12 * t78;
    let t80 = t13 * t14;
    let t81 = 8.0 * t80;
    let t82 = t79 + t81;
    let t83 = t82 * qe[0];
    let t84 = t82 * qe[2];
    let t85 = s_e * t14;
    let t86 = 4.0 * t13;
    let t87 = t12 + t86;
    let t88 = t12 * t87;
    let t89 = 13.0 * t14;
    let t90 = t88 - t89;
    let t91 = 0.125 * t90;
    let t92 = t85 + t91;
    let t93 = t92 * qe[1];
    let t94 = t12 + t17;
    let t95 = t12 * t94;
    let t96 = 11.0 * t14;
    let t97 = t95 - t96;
    let t98 = 0.125 * t97;
    let t99 = t85 + t98;
    let t100 = t99 * qe[3];
    let t101 = t93 + t100;
    let t102 = 4.0 * t101;
    let t103 = t102 - t84;
    let t104 = t83 + t103;
    let t105 = qde[4] * t104;
    let t106 = 9.0 * t14;
    let t107 = t106 - t19;
    let t108 = 0.1 * t107;
    let t109 = t108 - t16;
    let t110 = t109 * qde[0];
    let t111 = t109 * qde[2];
    let t112 = 1.7333333333333334 - s_e;
    let t113 = s_e * t112;
    let t114 = 0.6 - t113;
    let t115 = t13 * t114;
    let t116 = s_e * t115;
    let t117 = 0.06666666666666667 * t64;
    let t118 = t117 - t116;
    let t119 = t118 * qde[3];
    let t120 = 2.2666666666666666 - s_e;
    let t121 = s_e * t120;
    let t122 = 1.4 - t121;
    let t123 = t13 * t122;
    let t124 = s_e * t123;
    let t125 = 0.13333333333333333 * t12;
    let t126 = t125 - t124;
    let t127 = t126 * qde[1];
    let t128 = t4 * qde[5];
    let t129 = t13 * t128;
    let t130 = 0.2 * t129;
    let t131 = t127 + t130;
    let t132 = t119 + t131;
    let t133 = 0.5 * t132;
    let t134 = t111 + t133;
    let t135 = t110 - t134;
    let t136 = 10.0 * t135;
    let t137 = t105 + t136;
    let t138 = qde[4] * t137;
    let t139 = s_e + 0.3333333333333333;
    let t140 = 0.25 - s_e;
    let t141 = t139 * t140;
    let t142 = t4 * t141;
    let t143 = t4 * t142;
    let t144 = t4 * t143;
    let t145 = qe[1] * t144;
    let t146 = t13 * t32;
    let t147 = qe[0] * t146;
    let t148 = 0.5 - s_e;
    let t149 = t4 * t148;
    let t150 = s_e * t4;
    let t151 = 0.5 + t150;
    let t152 = t149 * t151;
    let t153 = t13 * t152;
    let t154 = qe[2] * t153;
    let t155 = t4 * t4;
    let t156 = 0.08333333333333333 - s_e;
    let t157 = s_e * t156;
    let t158 = 0.16666666666666666 + t157;
    let t159 = t155 * t158;
    let t160 = qe[3] * t159;
    let t161 = s_e * t160;
    let t162 = 0.5 * t161;
    let t163 = t162 - t154;
    let t164 = t147 + t163;
    let t165 = 2.0 * t164;
    let t166 = t145 - t165;
    let t167 = t9 * t166;
    let t168 = t4 * t0;
    let t169 = t168 * p.g;
    let t170 = t13 * t169;
    let t171 = 0.5 * t170;
    let t172 = t167 + t171;
    let t173 = t138 - t172;
    let t174 = p.m * t173;
    let t175 = -12.0 * t174;
    let t176 = t31 * t1;
    let t177 = p.g * t176;
    let t178 = p.m * t177;
    let t179 = 2.0 * t178;
    let t180 = t4 * t149;
    let t181 = t13 * t180;
    let t182 = t24 * t181;
    let t183 = 6.0 * t182;
    let t184 = t36 + t183;
    let t185 = p.m * t184;
    let t186 = 2.0 * t185;
    let t187 = t4 * t155;
    let t188 = t4 * t187;
    let t189 = h_e * h_e;
    let t190 = t188 * t189;
    let t191 = s_e * t190;
    let t192 = t9 * t191;
    let t193 = t4 * t37;
    let t194 = t4 * t193;
    let t195 = t24 * t194;
    let t196 = 6.0 * t195;
    let t197 = t192 + t196;
    let t198 = s_e * t197;
    let t199 = p.m * t198;
    let t200 = t38 * t155;
    let t201 = h_e * t200;
    let t202 = t9 * t201;
    let t203 = s_e * t53;
    let t204 = t202 * t203;
    let t205 = 0.16666666666666666 * t204;
    let t206 = t182 - t205;
    let t207 = p.m * t206;
    let t208 = -12.0 * t207;
    let t209 = t4 * t59;
    let t210 = t4 * t209;
    let t211 = t24 * t210;
    let t212 = t187 * t189;
    let t213 = t9 * t212;
    let t214 = t53 * t213;
    let t215 = t11 * t13;
    let t216 = s_e * t215;
    let t217 = 7.0 * t13;
    let t218 = t12 - t217;
    let t219 = 0.16666666666666666 * t218;
    let t220 = t216 + t219;
    let t221 = qe[1] * t220;
    let t222 = 1.75 - s_e;
    let t223 = t13 * t222;
    let t224 = s_e * t223;
    let t225 = 10.0 * t13;
    let t226 = t12 - t225;
    let t227 = 0.08333333333333333 * t226;
    let t228 = t224 + t227;
    let t229 = qe[3] * t228;
    let t230 = t221 + t229;
    let t231 = 0.5 * t230;
    let t232 = s_e * t37;
    let t233 = 0.06666666666666667 - t232;
    let t234 = t155 * t233;
    let t235 = qde[1] * t234;
    let t236 = 0.4 - s_e;
    let t237 = t4 * t236;
    let t238 = t4 * t237;
    let t239 = t13 * t238;
    let t240 = qde[0] * t239;
    let t241 = qde[2] * t239;
    let t242 = 0.8 - s_e;
    let t243 = t59 * t242;
    let t244 = t4 * t243;
    let t245 = s_e * t244;
    let t246 = qde[3] * t245;
    let t247 = qde[5] * t209;
    let t248 = 0.2 * t247;
    let t249 = t246 - t248;
    let t250 = 0.5 * t249;
    let t251 = t250 - t241;
    let t252 = t240 + t251;
    let t253 = 2.0 * t252;
    let t254 = t235 - t253;
    let t255 = 0.625 * t254;
    let t256 = qe[0] * t144;
    let t257 = t4 * t210;
    let t258 = h_e * t257;
    let t259 = qe[1] * t258;
    let t260 = 1.9166666666666667 - s_e;
    let t261 = s_e * t260;
    let t262 = 0.75 - t261;
    let t263 = t4 * t262;
    let t264 = qe[2] * t263;
    let t265 = qe[3] * t180;
    let t266 = h_e * t265;
    let t267 = 0.5 * t266;
    let t268 = t264 - t267;
    let t269 = s_e * t268;
    let t270 = t0 * t209;
    let t271 = p.g * t270;
    let t272 = 0.25 * t271;
    let t273 = t155 * t1;
    let t274 = p.g * t273;
    let t275 = h_e * t274;
    let t276 = s_e * t275;
    let t277 = p.m * t276;
    let t278 = t51 * t53;
    let t279 = t9 * t278;
    let t280 = t38 * t148;
    let t281 = t14 * t280;
    let t282 = t24 * t281;
    let t283 = 6.0 * t282;
    let t284 = t279 + t283;
    let t285 = p.m * t284;
    let t286 = 4.0 * t285;
    let t287 = t53 * t201;
    let t288 = t9 * t287;
    let t289 = t24 * t40;
    let t290 = 6.0 * t289;
    let t291 = t288 + t290;
    let t292 = s_e * t291;
    let t293 = p.m * t292;
    let t294 = 2.0 * t293;
    let t295 = t38 * t38;
    let t296 = t9 * t295;
    let t297 = s_e * t203;
    let t298 = t296 * t297;
    let t299 = 0.16666666666666666 * t298;
    let t300 = t282 - t299;
    let t301 = p.m * t300;
    let t302 = -24.0 * t301;
    let t303 = t24 * t61;
    let t304 = t4 * t38;
    let t305 = h_e * t304;
    let t306 = t9 * t305;
    let t307 = t203 * t306;
    let t308 = 0.16666666666666666 * t307;
    let t309 = t303 - t308;
    let t310 = s_e * t309;
    let t311 = p.m * t310;
    let t312 = 12.0 * t311;
    let t313 = t12 - t86;
    let t314 = t12 * t313;
    let t315 = 2.6666666666666665 * t14;
    let t316 = t314 + t315;
    let t317 = qe[0] * t316;
    let t318 = qe[2] * t316;
    let t319 = s_e * t13;
    let t320 = 3.25 * t13;
    let t321 = t12 - t320;
    let t322 = 0.5 * t321;
    let t323 = t319 + t322;
    let t324 = qe[1] * t323;
    let t325 = 5.5 * t13;
    let t326 = t12 - t325;
    let t327 = 0.25 * t326;
    let t328 = t319 + t327;
    let t329 = qe[3] * t328;
    let t330 = t324 + t329;
    let t331 = 1.3333333333333333 * t330;
    let t332 = t331 - t318;
    let t333 = t317 + t332;
    let t334 = qde[4] * t333;
    let t335 = s_e * t122;
    let t336 = 0.2 - t335;
    let t337 = qde[1] * t336;
    let t338 = s_e * t11;
    let t339 = 0.9 - t338;
    let t340 = t13 * t339;
    let t341 = qde[0] * t340;
    let t342 = qde[2] * t340;
    let t343 = s_e * t114;
    let t344 = qde[3] * t343;
    let t345 = 0.2 * t128;
    let t346 = t344 - t345;
    let t347 = 0.5 * t346;
    let t348 = t347 - t342;
    let t349 = t341 + t348;
    let t350 = 2.0 * t349;
    let t351 = t337 - t350;
    let t352 = 1.6666666666666667 * t351;
    let t353 = t352 - t334;
    let t354 = t13 * t353;
    let t355 = qde[4] * t354;
    let t356 = qe[0] * t153;
    let t357 = qe[1] * t263;
    let t358 = t13 * t304;
    let t359 = qe[2] * t358;
    let t360 = 0.75 - s_e;
    let t361 = 1.3333333333333333 - s_e;
    let t362 = t360 * t361;
    let t363 = qe[3] * t362;
    let t364 = s_e * t363;
    let t365 = 0.25 * t170;
    let t366 = t38 * t1;
    let t367 = p.g * t366;
    let t368 = t53 * t367;
    let t369 = p.m * t368;
    let t370 = 2.0 * t369;
    let t371 = s_e * t68;
    let t372 = t9 * t371;
    let t373 = t13 * t149;
    let t374 = t24 * t373;
    let t375 = 6.0 * t374;
    let t376 = t372 + t375;
    let t377 = s_e * t376;
    let t378 = p.m * t377;
    let t379 = -2.0 * t378;
    let t380 = s_e * t212;
    let t381 = t9 * t380;
    let t382 = t24 * t193;
    let t383 = t374 - t308;
    let t384 = s_e * t383;
    let t385 = p.m * t384;
    let t386 = 12.0 * t385;
    let t387 = t24 * t209;
    let t388 = t155 * t189;
    let t389 = t9 * t388;
    let t390 = t53 * t389;
    let t391 = 4.5 * t13;
    let t392 = t12 - t391;
    let t393 = 0.25 * t392;
    let t394 = t319 + t393;
    let t395 = qe[0] * t394;
    let t396 = qe[2] * t394;
    let t397 = 1.25 - s_e;
    let t398 = s_e * t397;
    let t399 = 0.3333333333333333 - t398;
    let t400 = qe[1] * t399;
    let t401 = 0.16666666666666666 - t150;
    let t402 = qe[3] * t401;
    let t403 = t400 + t402;
    let t404 = 0.5 * t403;
    let t405 = t396 - t404;
    let t406 = t395 - t405;
    let t407 = t13 * t406;
    let t408 = qde[4] * t407;
    let t409 = 0.2 - s_e;
    let t410 = t37 * t409;
    let t411 = t4 * t410;
    let t412 = qde[1] * t411;
    let t413 = 0.6 - s_e;
    let t414 = t4 * t413;
    let t415 = t13 * t414;
    let t416 = qde[0] * t415;
    let t417 = qde[2] * t415;
    let t418 = s_e * t361;
    let t419 = 0.4 - t418;
    let t420 = s_e * t419;
    let t421 = qde[3] * t420;
    let t422 = qde[5] * t37;
    let t423 = 0.2 * t422;
    let t424 = t421 - t423;
    let t425 = 0.5 * t424;
    let t426 = t425 - t417;
    let t427 = t416 + t426;
    let t428 = 2.0 * t427;
    let t429 = t412 - t428;
    let t430 = s_e * t429;
    let t431 = 0.625 * t430;
    let t432 = t408 - t431;
    let t433 = qde[4] * t432;
    let t434 = qe[0] * t159;
    let t435 = h_e * t180;
    let t436 = qe[1] * t435;
    let t437 = qe[2] * t362;
    let t438 = qe[3] * t193;
    let t439 = h_e * t438;
    let t440 = t37 * t0;
    let t441 = p.g * t440;
    let t442 = 0.25 * t441;
    let t443 = t4 * t1;
    let t444 = p.g * t443;
    let t445 = h_e * t444;
    let t446 = t53 * t445;
    let t447 = p.m * t446;
    let t448 = -t447;
    let t449 = t12 * t226;
    let t450 = 21.0 * t14;
    let t451 = t449 + t450;
    let t452 = 0.08333333333333333 * t451;
    let t453 = t85 - t452;
    let t454 = qe[1] * t453;
    let t455 = t12 * t64;
    let t456 = 2.0 * t14;
    let t457 = t455 + t456;
    let t458 = qe[0] * t457;
    let t459 = qe[2] * t457;
    let t460 = 3.75 * t13;
    let t461 = t12 - t460;
    let t462 = 0.3333333333333333 * t461;
    let t463 = t319 + t462;
    let t464 = qe[3] * t463;
    let t465 = t464 - t459;
    let t466 = t458 + t465;
    let t467 = t13 * t466;
    let t468 = t454 + t467;
    let t469 = qde[4] * t468;
    let t470 = qde[1] * t210;
    let t471 = t13 * t155;
    let t472 = qde[0] * t471;
    let t473 = qde[2] * t471;
    let t474 = qde[3] * t193;
    let t475 = s_e * t474;
    let t476 = 0.16666666666666666 * t172;
    let t477 = qe[0] * t453;
    let t478 = qe[2] * t453;
    let t479 = 0.2222222222222222 * t326;
    let t480 = t216 + t479;
    let t481 = qe[1] * t480;
    let t482 = t13 * t38;
    let t483 = s_e * t482;
    let t484 = 11.0 * t13;
    let t485 = t12 - t484;
    let t486 = 0.05555555555555555 * t485;
    let t487 = t483 + t486;
    let t488 = qe[3] * t487;
    let t489 = t481 + t488;
    let t490 = 0.5 * t489;
    let t491 = t478 + t490;
    let t492 = t477 - t491;
    let t493 = qde[4] * t492;
    let t494 = t59 * t59;
    let t495 = t4 * t494;
    let t496 = t4 * t495;
    let t497 = qde[1] * t496;
    let t498 = t13 * t210;
    let t499 = qde[0] * t498;
    let t500 = qde[2] * t498;
    let t501 = t37 * t59;
    let t502 = t4 * t501;
    let t503 = qde[3] * t502;
    let t504 = s_e * t503;
    let t505 = 0.5 * t504;
    let t506 = t505 - t500;
    let t507 = t499 + t506;
    let t508 = 2.0 * t507;
    let t509 = t497 - t508;
    let t510 = 0.25 * t509;
    let t511 = t493 + t510;
    let t512 = qde[4] * t511;
    let t513 = qe[1] * t487;
    let t514 = qe[0] * t463;
    let t515 = qe[2] * t463;
    let t516 = qe[3] * t501;
    let t517 = 0.5 * t516;
    let t518 = t515 - t517;
    let t519 = t514 - t518;
    let t520 = t13 * t519;
    let t521 = 2.0 * t520;
    let t522 = t521 - t513;
    let t523 = qde[4] * t522;
    let t524 = qde[1] * t502;
    let t525 = t13 * t193;
    let t526 = qde[0] * t525;
    let t527 = qde[2] * t525;
    let t528 = t37 * t37;
    let t529 = qde[3] * t528;
    let t530 = s_e * t529;
    let t531 = 6.0 * t13;
    let t532 = t12 - t531;
    let t533 = t12 * t532;
    let t534 = 6.0 * t14;
    let t535 = t533 + t534;
    let t536 = t12 * t535;
    let t537 = qe[0] * t536;
    let t538 = qe[2] * t536;
    let t539 = 4.2 * t13;
    let t540 = t12 - t539;
    let t541 = t12 * t540;
    let t542 = 3.6 * t14;
    let t543 = t541 + t542;
    let t544 = qe[1] * t543;
    let t545 = 7.5 * t13;
    let t546 = t12 - t545;
    let t547 = t12 * t546;
    let t548 = t106 + t547;
    let t549 = qe[3] * t548;
    let t550 = 0.4 * t549;
    let t551 = t544 + t550;
    let t552 = 0.8333333333333334 * t551;
    let t553 = t538 - t552;
    let t554 = 2.0 * t553;
    let t555 = t554 - t537;
    let t556 = t12 * t555;
    let t557 = qe[0] * t556;
    let t558 = 1.6666666666666667 * t551;
    let t559 = t538 - t558;
    let t560 = t12 * t559;
    let t561 = qe[2] * t560;
    let t562 = 3.272727272727273 * t13;
    let t563 = t12 - t562;
    let t564 = t12 * t563;
    let t565 = 2.4545454545454546 * t14;
    let t566 = t564 + t565;
    let t567 = qe[1] * t566;
    let t568 = 4.909090909090909 * t13;
    let t569 = t12 - t568;
    let t570 = t12 * t569;
    let t571 = 4.909090909090909 * t14;
    let t572 = t570 + t571;
    let t573 = qe[3] * t572;
    let t574 = t567 + t573;
    let t575 = qe[1] * t574;
    let t576 = qe[3] * qe[3];
    let t577 = qde[1] * t492;
    let t578 = qde[0] * t468;
    let t579 = qde[2] * t468;
    let t580 = qde[3] * t522;
    let t581 = 0.5 * t580;
    let t582 = t581 - t579;
    let t583 = t578 + t582;
    let t584 = t577 + t583;
    let t585 = 4.0 * t584;
    let t586 = qe[0] * t109;
    let t587 = 18.0 * t14;
    let t588 = t587 - t19;
    let t589 = 0.05 * t588;
    let t590 = t589 - t16;
    let t591 = qe[2] * t590;
    let t592 = 2.3333333333333335 - s_e;
    let t593 = s_e * t592;
    let t594 = 1.6 - t593;
    let t595 = t13 * t594;
    let t596 = s_e * t595;
    let t597 = 0.06666666666666667 * t75;
    let t598 = t597 - t596;
    let t599 = qe[1] * t598;
    let t600 = 1.6666666666666667 - s_e;
    let t601 = s_e * t600;
    let t602 = 0.6 - t601;
    let t603 = t13 * t602;
    let t604 = s_e * t603;
    let t605 = 0.03333333333333333 * t64;
    let t606 = t605 - t604;
    let t607 = qe[3] * t606;
    let t608 = t599 + t607;
    let t609 = qe[1] * t234;
    let t610 = s_e * t594;
    let t611 = 0.3 - t610;
    let t612 = t13 * t611;
    let t613 = qe[2] * t612;
    let t614 = 0.2 - t150;
    let t615 = t4 * t614;
    let t616 = qe[3] * t615;
    let t617 = s_e * t616;
    let t618 = 0.5 * t617;
    let t619 = t618 - t613;
    let t620 = qe[2] * t340;
    let t621 = qe[3] * t602;
    let t622 = s_e * t621;
    let t623 = t622 - t620;
    let t624 = t13 * t623;
    let t625 = qe[2] * t624;
    let t626 = t419 * t576;
    let t627 = t53 * t626;
    let t628 = 0.25 * t627;
    let t629 = t625 - t628;
    let t630 = qde[1] * t209;
    let t631 = t4 * t13;
    let t632 = qde[0] * t631;
    let t633 = qde[2] * t631;
    let t634 = t37 * qde[3];
    let t635 = s_e * t634;
    let t636 = 0.5 * t635;
    let t637 = t636 - t633;
    let t638 = t632 + t637;
    let t639 = 2.0 * t638;
    let t640 = t630 - t639;
    let t641 = 0.1 * t640;
    let t642 = t19 * qe[0];
    let t643 = t19 * qe[2];
    let t644 = t43 * qe[1];
    let t645 = t64 * qe[3];
    let t646 = 0.5 * t645;
    let t647 = t644 + t646;
    let t648 = 0.6666666666666666 * t647;
    let t649 = t648 - t643;
    let t650 = t642 + t649;
    let t651 = t0 * t650;
    let t652 = p.g * t651;
    let t653 = 0.1 * t652;
    let t654 = qe[1] * t209;
    let t655 = qe[0] * t631;
    let t656 = qe[2] * t631;
    let t657 = t37 * qe[3];
    let t658 = s_e * t657;
    let t659 = 0.5 * t658;
    let t660 = t659 - t656;
    let t661 = t655 + t660;
    let t662 = 2.0 * t661;
    let t663 = t654 - t662;
    let t664 = t1 * t663;
    let t665 = p.g * t664;
    let t666 = p.m * t665;
    let t667 = 3.0 * t666;
    let t668 = qde[4] * t166;
    let t669 = t8 * qde[0];
    let t670 = t34 * qde[1];
    let t671 = t51 * qde[2];
    let t672 = t32 * qde[3];
    let t673 = h_e * t672;
    let t674 = t18 * qe[4];
    let t675 = t12 * t674;
    let t676 = t24 * t675;
    let t677 = 0.3333333333333333 * t177;
    let t678 = t676 + t677;
    let t679 = 0.25 * t678;
    let t680 = t33 * qde[0];
    let t681 = h_e * t188;
    let t682 = qde[1] * t681;
    let t683 = qde[2] * t200;
    let t684 = qde[3] * t187;
    let t685 = h_e * t684;
    let t686 = t43 * qe[4];
    let t687 = t24 * t686;
    let t688 = t51 * qde[0];
    let t689 = qde[1] * t201;
    let t690 = qde[2] * t295;
    let t691 = qde[3] * t304;
    let t692 = h_e * t691;
    let t693 = 0.3333333333333333 * t368;
    let t694 = t693 - t676;
    let t695 = 0.125 * t694;
    let t696 = t32 * qde[0];
    let t697 = h_e * t187;
    let t698 = qde[1] * t697;
    let t699 = qde[2] * t304;
    let t700 = qde[3] * t155;
    let t701 = h_e * t700;
    let t702 = t64 * qe[4];
    let t703 = t24 * t702;
    let t704 = qde[0] * t166;
    let t705 = t12 * qe[0];
    let t706 = t12 * qe[2];
    let t707 = qe[1] + qe[3];
    let t708 = 0.5 * t707;
    let t709 = t706 - t708;
    let t710 = t705 - t709;
    let t711 = t12 * t12;
    let t712 = t710 * t711;
    let t713 = qe[4] * t712;
    let t714 = 0.5 * t650;
    let t715 = t713 - t714;
    let t716 = qde[4] * t715;
    let t717 = 0.75 * t209;
    let t718 = t717 - t686;
    let t719 = qde[1] * t718;
    let t720 = t19 * qe[4];
    let t721 = t631 + t720;
    let t722 = qde[0] * t721;
    let t723 = qde[2] * t721;
    let t724 = 1.5 * t232;
    let t725 = t702 + t724;
    let t726 = qde[3] * t725;
    let t727 = 0.25 * t665;
    let t728 = t31 * qe[0];
    let t729 = h_e * t155;
    let t730 = qe[1] * t729;
    let t731 = t38 * qe[2];
    let t732 = t4 * qe[3];
    let t733 = h_e * t732;
    let t734 = qde[4] * t146;
    let t735 = p.m * t734;
    let t736 = 24.0 * t735;
    let t737 = t2 * t59;
    let t738 = t4 * t737;
    let t739 = t4 * t738;
    let t740 = t4 * t739;
    let t741 = qde[4] * t740;
    let t742 = p.m * t741;
    let t743 = -12.0 * t742;
    let t744 = -24.0 * t735;
    let t745 = t2 * t37;
    let t746 = t4 * t745;
    let t747 = t4 * t746;
    let t748 = s_e * t747;
    let t749 = qde[4] * t748;
    let t750 = p.m * t749;
    let t751 = 12.0 * t750;
    let t752 = t23 * qe[0];
    let t753 = t23 * qe[2];
    let t754 = t45 * qe[1];
    let t755 = t66 * qe[3];
    let t756 = t754 + t755;
    let t757 = 0.5 * t756;
    let t758 = t753 + t757;
    let t759 = t752 - t758;
    let t760 = qde[4] * t759;
    let t761 = qde[0] * t146;
    let t762 = qde[2] * t146;
    let t763 = qde[1] * t740;
    let t764 = qde[3] * t748;
    let t765 = qde[5] * t31;
    let t766 = 0.3333333333333333 * t765;
    let t767 = t764 - t766;
    let t768 = t767 - t763;
    let t769 = 0.5 * t768;
    let t770 = t769 - t762;
    let t771 = t761 + t770;
    let t772 = 0.5 * t771;
    let t773 = t760 - t772;
    let t774 = p.m * t773;
    let t775 = -48.0 * t774;
    let t776 = t8 * qe[0];
    let t777 = t34 * qe[1];
    let t778 = t51 * qe[2];
    let t779 = t32 * qe[3];
    let t780 = h_e * t779;
    let t781 = qde[4] * t31;
    let t782 = 0.5 * t781;
    let t783 = t53 * t187;
    let t784 = qde[4] * t783;
    let t785 = p.m * t784;
    let t786 = 12.0 * t785;
    let t787 = s_e * t258;
    let t788 = qde[4] * t787;
    let t789 = p.m * t788;
    let t790 = -6.0 * t789;
    let t791 = -12.0 * t785;
    let t792 = h_e * t194;
    let t793 = t53 * t792;
    let t794 = qde[4] * t793;
    let t795 = p.m * t794;
    let t796 = 6.0 * t795;
    let t797 = qe[0] * t181;
    let t798 = qe[2] * t181;
    let t799 = qe[1] * t194;
    let t800 = qe[3] * t210;
    let t801 = t799 + t800;
    let t802 = s_e * t801;
    let t803 = 0.5 * t802;
    let t804 = t803 - t798;
    let t805 = t797 + t804;
    let t806 = qde[4] * t805;
    let t807 = qde[1] * t258;
    let t808 = s_e * t187;
    let t809 = qde[0] * t808;
    let t810 = qde[2] * t808;
    let t811 = s_e * t194;
    let t812 = qde[3] * t811;
    let t813 = qde[5] * t155;
    let t814 = 0.3333333333333333 * t813;
    let t815 = t812 - t814;
    let t816 = h_e * t815;
    let t817 = 0.5 * t816;
    let t818 = t817 - t810;
    let t819 = t809 + t818;
    let t820 = 2.0 * t819;
    let t821 = t820 - t807;
    let t822 = s_e * t821;
    let t823 = 0.25 * t822;
    let t824 = t806 + t823;
    let t825 = p.m * t824;
    let t826 = 24.0 * t825;
    let t827 = t33 * qe[0];
    let t828 = qe[1] * t681;
    let t829 = qe[2] * t200;
    let t830 = qe[3] * t187;
    let t831 = h_e * t830;
    let t832 = qde[4] * t155;
    let t833 = 0.5 * t832;
    let t834 = t53 * t304;
    let t835 = t13 * t834;
    let t836 = qde[4] * t835;
    let t837 = p.m * t836;
    let t838 = 24.0 * t837;
    let t839 = t38 * t209;
    let t840 = t53 * t839;
    let t841 = qde[4] * t840;
    let t842 = p.m * t841;
    let t843 = -12.0 * t842;
    let t844 = -24.0 * t837;
    let t845 = t39 * t203;
    let t846 = qde[4] * t845;
    let t847 = p.m * t846;
    let t848 = 12.0 * t847;
    let t849 = t13 * t280;
    let t850 = qe[0] * t849;
    let t851 = qe[2] * t849;
    let t852 = t39 * qe[1];
    let t853 = t60 * qe[3];
    let t854 = t852 + t853;
    let t855 = s_e * t854;
    let t856 = 0.5 * t855;
    let t857 = t856 - t851;
    let t858 = t850 + t857;
    let t859 = t13 * t858;
    let t860 = qde[4] * t859;
    let t861 = qde[1] * t839;
    let t862 = qde[0] * t358;
    let t863 = qde[2] * t358;
    let t864 = s_e * t39;
    let t865 = qde[3] * t864;
    let t866 = qde[5] * t38;
    let t867 = 0.3333333333333333 * t866;
    let t868 = t865 - t867;
    let t869 = 0.5 * t868;
    let t870 = t869 - t863;
    let t871 = t862 + t870;
    let t872 = 2.0 * t871;
    let t873 = t861 - t872;
    let t874 = t53 * t873;
    let t875 = 0.25 * t874;
    let t876 = t860 - t875;
    let t877 = p.m * t876;
    let t878 = 48.0 * t877;
    let t879 = t51 * qe[0];
    let t880 = qe[1] * t201;
    let t881 = qe[2] * t295;
    let t882 = qe[3] * t304;
    let t883 = h_e * t882;
    let t884 = qde[4] * t38;
    let t885 = 0.5 * t884;
    let t886 = t155 * t203;
    let t887 = qde[4] * t886;
    let t888 = p.m * t887;
    let t889 = -12.0 * t888;
    let t890 = h_e * t210;
    let t891 = t53 * t890;
    let t892 = qde[4] * t891;
    let t893 = p.m * t892;
    let t894 = 6.0 * t893;
    let t895 = 12.0 * t888;
    let t896 = h_e * t193;
    let t897 = t203 * t896;
    let t898 = qde[4] * t897;
    let t899 = p.m * t898;
    let t900 = -6.0 * t899;
    let t901 = qe[0] * t373;
    let t902 = qe[2] * t373;
    let t903 = qe[1] * t193;
    let t904 = qe[3] * t209;
    let t905 = t903 + t904;
    let t906 = s_e * t905;
    let t907 = 0.5 * t906;
    let t908 = t907 - t902;
    let t909 = t901 + t908;
    let t910 = qde[4] * t909;
    let t911 = qde[1] * t890;
    let t912 = s_e * t155;
    let t913 = qde[0] * t912;
    let t914 = qde[2] * t912;
    let t915 = s_e * t193;
    let t916 = qde[3] * t915;
    let t917 = 0.3333333333333333 * t128;
    let t918 = t916 - t917;
    let t919 = h_e * t918;
    let t920 = 0.5 * t919;
    let t921 = t920 - t914;
    let t922 = t913 + t921;
    let t923 = 2.0 * t922;
    let t924 = t923 - t911;
    let t925 = s_e * t924;
    let t926 = 0.25 * t925;
    let t927 = t910 + t926;
    let t928 = s_e * t927;
    let t929 = p.m * t928;
    let t930 = -24.0 * t929;
    let t931 = t32 * qe[0];
    let t932 = qe[1] * t697;
    let t933 = qe[2] * t304;
    let t934 = qe[3] * t155;
    let t935 = h_e * t934;
    let t936 = t4 * qde[4];
    let t937 = 0.5 * t936;
    let t938 = qe[1] * t210;
    let t939 = qe[0] * t471;
    let t940 = qe[2] * t471;
    let t941 = s_e * t438;
    let t942 = 0.5 * t941;
    let t943 = t942 - t940;
    let t944 = t939 + t943;
    let t945 = 2.0 * t944;
    let t946 = t938 - t945;
    let t947 = t13 * t946;
    let t948 = qde[4] * t947;
    let t949 = 0.1111111111111111 * t765;
    let t950 = t948 + t949;
    let t951 = p.m * t950;
    let t952 = 36.0 * t951;
    let t953 = qe[1] * t496;
    let t954 = qe[0] * t498;
    let t955 = qe[2] * t498;
    let t956 = qe[3] * t502;
    let t957 = s_e * t956;
    let t958 = 0.5 * t957;
    let t959 = t958 - t955;
    let t960 = t954 + t959;
    let t961 = 2.0 * t960;
    let t962 = t953 - t961;
    let t963 = qde[4] * t962;
    let t964 = qde[5] * t729;
    let t965 = s_e * t964;
    let t966 = 0.1111111111111111 * t965;
    let t967 = t963 - t966;
    let t968 = p.m * t967;
    let t969 = -18.0 * t968;
    let t970 = t53 * t866;
    let t971 = 0.1111111111111111 * t970;
    let t972 = t971 - t948;
    let t973 = p.m * t972;
    let t974 = 36.0 * t973;
    let t975 = qe[1] * t502;
    let t976 = qe[0] * t525;
    let t977 = qe[2] * t525;
    let t978 = qe[3] * t528;
    let t979 = s_e * t978;
    let t980 = 0.5 * t979;
    let t981 = t980 - t977;
    let t982 = t976 + t981;
    let t983 = 2.0 * t982;
    let t984 = t975 - t983;
    let t985 = qde[4] * t984;
    let t986 = t4 * h_e;
    let t987 = qde[5] * t986;
    let t988 = s_e * t987;
    let t989 = 0.1111111111111111 * t988;
    let t990 = t985 - t989;
    let t991 = s_e * t990;
    let t992 = p.m * t991;
    let t993 = 18.0 * t992;
    let t994 = 2.0 * t488;
    let t995 = t481 + t994;
    let t996 = 0.25 * t995;
    let t997 = t478 + t996;
    let t998 = t477 - t997;
    let t999 = qe[1] * t998;
    let t1000 = t501 * t576;
    let t1001 = qde[1] * t962;
    let t1002 = qde[0] * t947;
    let t1003 = qde[2] * t947;
    let t1004 = qde[3] * t984;
    let t1005 = s_e * t1004;
    let t1006 = 0.5 * t1005;
    let t1007 = t1003 - t1006;
    let t1008 = t1007 - t1002;
    let t1009 = 2.0 * t1008;
    let t1010 = t1001 + t1009;
    let t1011 = 0.125 * t1010;
    let t1012 = 2.0 * t163;
    let t1013 = t147 + t1012;
    let t1014 = t145 - t1013;
    let t1015 = qe[0] * t1014;
    let t1016 = t193 * t576;
    let t1017 = h_e * t1016;
    let t1018 = s_e * t1017;
    let t1019 = 0.25 * t1018;
    let t1020 = t31 * qde[0];
    let t1021 = qde[1] * t729;
    let t1022 = t38 * qde[2];
    let t1023 = t4 * qde[3];
    let t1024 = h_e * t1023;
    let t1025 = t4 * qe[4];
    let t1026 = t13 * t1025;
    let t1027 = qde[4] * t1026;
    let t1028 = 1.5 * t1027;
    let t1029 = t209 * qe[4];
    let t1030 = qde[4] * t1029;
    let t1031 = 1.5 * t1030;
    let t1032 = t37 * qe[4];
    let t1033 = qde[4] * t1032;
    let t1034 = 1.5 * t1033;
    let t1035 = qde[4] * t650;
    let t1036 = 0.5 * t640;
    let t1037 = t1036 - t1035;
    let t1038 = qe[4] * t1037;
    let t1039 = 0.5 * t1038;
    let t1040 = t32 * qdde[4];
    let t1041 = t13 * t1040;
    let t1042 = p.m * t1041;
    let t1043 = -12.0 * t1042;
    let t1044 = t740 * qdde[4];
    let t1045 = p.m * t1044;
    let t1046 = 6.0 * t1045;
    let t1047 = 12.0 * t1042;
    let t1048 = t747 * qdde[4];
    let t1049 = s_e * t1048;
    let t1050 = p.m * t1049;
    let t1051 = -6.0 * t1050;
    let t1052 = qe[2] * t109;
    let t1053 = qe[3] * t118;
    let t1054 = qe[1] * t126;
    let t1055 = t1053 + t1054;
    let t1056 = 0.5 * t1055;
    let t1057 = t1052 + t1056;
    let t1058 = t586 - t1057;
    let t1059 = qdde[4] * t1058;
    let t1060 = t144 * qdde[1];
    let t1061 = t146 * qdde[0];
    let t1062 = t153 * qdde[2];
    let t1063 = t631 * qe[4];
    let t1064 = 0.3333333333333333 * t31;
    let t1065 = t1064 - t1063;
    let t1066 = t1065 * qdde[5];
    let t1067 = t159 * qdde[3];
    let t1068 = s_e * t1067;
    let t1069 = 2.0 * t1068;
    let t1070 = t1066 - t1069;
    let t1071 = 0.25 * t1070;
    let t1072 = t1062 + t1071;
    let t1073 = t1072 - t1061;
    let t1074 = 2.0 * t1073;
    let t1075 = t1060 + t1074;
    let t1076 = 0.2 * t1075;
    let t1077 = t1059 + t1076;
    let t1078 = p.m * t1077;
    let t1079 = 60.0 * t1078;
    let t1080 = t187 * qdde[4];
    let t1081 = t53 * t1080;
    let t1082 = p.m * t1081;
    let t1083 = -6.0 * t1082;
    let t1084 = t257 * qdde[4];
    let t1085 = h_e * t1084;
    let t1086 = s_e * t1085;
    let t1087 = p.m * t1086;
    let t1088 = 3.0 * t1087;
    let t1089 = 6.0 * t1082;
    let t1090 = t194 * qdde[4];
    let t1091 = h_e * t1090;
    let t1092 = t53 * t1091;
    let t1093 = p.m * t1092;
    let t1094 = -3.0 * t1093;
    let t1095 = qe[0] * t239;
    let t1096 = qe[2] * t239;
    let t1097 = qe[3] * t244;
    let t1098 = s_e * t1097;
    let t1099 = 0.5 * t1098;
    let t1100 = t1099 - t1096;
    let t1101 = t1095 + t1100;
    let t1102 = 2.0 * t1101;
    let t1103 = t609 - t1102;
    let t1104 = qdde[4] * t1103;
    let t1105 = t144 * qdde[0];
    let t1106 = s_e * t729;
    let t1107 = 0.3333333333333333 * t1106;
    let t1108 = t1029 + t1107;
    let t1109 = qdde[5] * t1108;
    let t1110 = t258 * qdde[1];
    let t1111 = t263 * qdde[2];
    let t1112 = t180 * qdde[3];
    let t1113 = h_e * t1112;
    let t1114 = t304 * qdde[4];
    let t1115 = t53 * t1114;
    let t1116 = t13 * t1115;
    let t1117 = p.m * t1116;
    let t1118 = -12.0 * t1117;
    let t1119 = t839 * qdde[4];
    let t1120 = t53 * t1119;
    let t1121 = p.m * t1120;
    let t1122 = 6.0 * t1121;
    let t1123 = 12.0 * t1117;
    let t1124 = t39 * qdde[4];
    let t1125 = t203 * t1124;
    let t1126 = p.m * t1125;
    let t1127 = -6.0 * t1126;
    let t1128 = qe[1] * t336;
    let t1129 = qe[0] * t340;
    let t1130 = qe[3] * t114;
    let t1131 = s_e * t1130;
    let t1132 = 0.5 * t1131;
    let t1133 = t1132 - t620;
    let t1134 = t1129 + t1133;
    let t1135 = 2.0 * t1134;
    let t1136 = t1128 - t1135;
    let t1137 = t13 * t1136;
    let t1138 = qdde[4] * t1137;
    let t1139 = t153 * qdde[0];
    let t1140 = t38 * t53;
    let t1141 = 0.3333333333333333 * t1140;
    let t1142 = t1063 + t1141;
    let t1143 = qdde[5] * t1142;
    let t1144 = t263 * qdde[1];
    let t1145 = t358 * qdde[2];
    let t1146 = t362 * qdde[3];
    let t1147 = s_e * t1146;
    let t1148 = t155 * qdde[4];
    let t1149 = t203 * t1148;
    let t1150 = p.m * t1149;
    let t1151 = 6.0 * t1150;
    let t1152 = t210 * qdde[4];
    let t1153 = h_e * t1152;
    let t1154 = t53 * t1153;
    let t1155 = p.m * t1154;
    let t1156 = -3.0 * t1155;
    let t1157 = -6.0 * t1150;
    let t1158 = t193 * qdde[4];
    let t1159 = h_e * t1158;
    let t1160 = t203 * t1159;
    let t1161 = p.m * t1160;
    let t1162 = 3.0 * t1161;
    let t1163 = qe[1] * t411;
    let t1164 = qe[0] * t415;
    let t1165 = qe[2] * t415;
    let t1166 = qe[3] * t419;
    let t1167 = s_e * t1166;
    let t1168 = 0.5 * t1167;
    let t1169 = t1168 - t1165;
    let t1170 = t1164 + t1169;
    let t1171 = 2.0 * t1170;
    let t1172 = t1163 - t1171;
    let t1173 = qdde[4] * t1172;
    let t1174 = t159 * qdde[0];
    let t1175 = s_e * t986;
    let t1176 = 0.3333333333333333 * t1175;
    let t1177 = t1032 + t1176;
    let t1178 = qdde[5] * t1177;
    let t1179 = t435 * qdde[1];
    let t1180 = t362 * qdde[2];
    let t1181 = t193 * qdde[3];
    let t1182 = h_e * t1181;
    let t1183 = 0.5 * t1182;
    let t1184 = t1180 - t1183;
    let t1185 = s_e * t1184;
    let t1186 = t947 * qdde[4];
    let t1187 = t1063 + t1064;
    let t1188 = qdde[5] * t1187;
    let t1189 = t187 * qdde[1];
    let t1190 = t155 * qdde[3];
    let t1191 = s_e * t1190;
    let t1192 = t962 * qdde[4];
    let t1193 = t1107 - t1029;
    let t1194 = qdde[5] * t1193;
    let t1195 = t740 * qdde[0];
    let t1196 = t839 * qdde[2];
    let t1197 = t210 * qdde[3];
    let t1198 = h_e * t1197;
    let t1199 = t1141 - t1063;
    let t1200 = qdde[5] * t1199;
    let t1201 = t984 * qdde[4];
    let t1202 = t747 * qdde[0];
    let t1203 = t1176 - t1032;
    let t1204 = qdde[5] * t1203;
    let t1205 = t792 * qdde[1];
    let t1206 = t39 * qdde[2];
    let t1207 = t1206 - t1183;
    let t1208 = s_e * t1207;
    let t1209 = 2.0 * t1208;
    let t1210 = t1205 + t1209;
    let t1211 = s_e * t1210;
    let t1212 = t1204 - t1211;
    let t1213 = 0.5 * t1212;
    let t1214 = t1213 - t1202;
    let t1215 = 0.3333333333333333 * t1214;
    let t1216 = t1201 - t1215;
    let t1217 = s_e * t1216;
    let t1218 = p.m * t1217;
    let t1219 = -18.0 * t1218;
    let t1220 = t1058 * qdde[0];
    let t1221 = qdde[1] * t1103;
    let t1222 = qdde[2] * t1137;
    let t1223 = s_e * t1172;
    let t1224 = qdde[3] * t1223;
    let t1225 = t650 * qdde[5];
    let t1226 = qe[4] * t1225;
    let t1227 = qdde[4] * t1187;
    let t1228 = 0.75 * t1227;
    let t1229 = qdde[4] * t1193;
    let t1230 = 0.75 * t1229;
    let t1231 = qdde[4] * t1199;
    let t1232 = 0.75 * t1231;
    let t1233 = qdde[4] * t1203;
    let t1234 = 0.75 * t1233;
    let t1235 = t650 * qe[4];
    let t1236 = qdde[4] * t1235;
    let t1237 = qdde[1] * t1108;
    let t1238 = qdde[0] * t1065;
    let t1239 = qdde[2] * t1142;
    let t1240 = qdde[3] * t1177;
    let t1241 = s_e * t1240;
    let t1242 = 0.5 * t1241;
    let t1243 = t1242 - t1239;
    let t1244 = t1238 - t1243;
    let t1245 = 6.0 * t211;
    let t1246 = t1245 - t214;
    let t1247 = s_e * t1246;
    let t1248 = p.m * t1247;
    let t1249 = 0.125 * t12;
    let t1250 = t1249 - t13;
    let t1251 = t12 * t1250;
    let t1252 = 1.875 * t14;
    let t1253 = t1251 + t1252;
    let t1254 = t85 - t1253;
    let t1255 = 0.5 * t259;
    let t1256 = t269 + t1255;
    let t1257 = s_e * t1256;
    let t1258 = t256 + t1257;
    let t1259 = t9 * t1258;
    let t1260 = t1259 - t272;
    let t1261 = qe[0] * t1254;
    let t1262 = qe[2] * t1254;
    let t1263 = t231 + t1262;
    let t1264 = t1261 - t1263;
    let t1265 = qde[4] * t1264;
    let t1266 = t255 + t1265;
    let t1267 = qde[4] * t1266;
    let t1268 = 0.25 * t1260;
    let t1269 = t1267 - t1268;
    let t1270 = p.m * t1269;
    let t1271 = -48.0 * t1270;
    let t1272 = -2.0 * t359;
    let t1273 = t364 + t1272;
    let t1274 = t1273 - t357;
    let t1275 = t53 * t1274;
    let t1276 = 0.5 * t1275;
    let t1277 = t1276 - t356;
    let t1278 = t9 * t1277;
    let t1279 = t365 + t1278;
    let t1280 = 0.6666666666666666 * t1279;
    let t1281 = t355 + t1280;
    let t1282 = p.m * t1281;
    let t1283 = -36.0 * t1282;
    let t1284 = -6.0 * t382;
    let t1285 = t1284 - t381;
    let t1286 = t53 * t1285;
    let t1287 = p.m * t1286;
    let t1288 = -6.0 * t387;
    let t1289 = t390 + t1288;
    let t1290 = t53 * t1289;
    let t1291 = p.m * t1290;
    let t1292 = 2.0 * t437;
    let t1293 = t1292 - t439;
    let t1294 = s_e * t1293;
    let t1295 = t436 + t1294;
    let t1296 = s_e * t1295;
    let t1297 = 0.5 * t1296;
    let t1298 = t434 + t1297;
    let t1299 = t9 * t1298;
    let t1300 = t1299 - t442;
    let t1301 = s_e * t1300;
    let t1302 = 0.25 * t1301;
    let t1303 = t433 + t1302;
    let t1304 = p.m * t1303;
    let t1305 = -48.0 * t1304;
    let t1306 = 0.5 * t470;
    let t1307 = -0.5 * t475;
    let t1308 = t473 + t1307;
    let t1309 = t1308 - t472;
    let t1310 = t1306 + t1309;
    let t1311 = t13 * t1310;
    let t1312 = t469 - t1311;
    let t1313 = qde[4] * t1312;
    let t1314 = t1313 - t476;
    let t1315 = p.m * t1314;
    let t1316 = -72.0 * t1315;
    let t1317 = 0.16666666666666666 * t1260;
    let t1318 = t512 - t1317;
    let t1319 = p.m * t1318;
    let t1320 = -72.0 * t1319;
    let t1321 = 0.3333333333333333 * t1279;
    let t1322 = t1313 - t1321;
    let t1323 = p.m * t1322;
    let t1324 = 72.0 * t1323;
    let t1325 = 0.5 * t524;
    let t1326 = -0.5 * t530;
    let t1327 = t527 + t1326;
    let t1328 = t1327 - t526;
    let t1329 = t1325 + t1328;
    let t1330 = s_e * t1329;
    let t1331 = t523 - t1330;
    let t1332 = qde[4] * t1331;
    let t1333 = 0.3333333333333333 * t1301;
    let t1334 = t1332 + t1333;
    let t1335 = p.m * t1334;
    let t1336 = -36.0 * t1335;
    let t1337 = -0.25 * t609;
    let t1338 = t619 + t1337;
    let t1339 = qe[1] * t1338;
    let t1340 = t629 + t1339;
    let t1341 = 2.0 * t591;
    let t1342 = t608 + t1341;
    let t1343 = t586 - t1342;
    let t1344 = qe[0] * t1343;
    let t1345 = t1340 - t1344;
    let t1346 = qde[5] * t1345;
    let t1347 = t1346 - t641;
    let t1348 = qde[5] * t1347;
    let t1349 = t1348 - t653;
    let t1350 = 1.6666666666666667 * t1349;
    let t1351 = 0.6111111111111112 * t575;
    let t1352 = 0.1111111111111111 * t12;
    let t1353 = t1352 - t13;
    let t1354 = t12 * t1353;
    let t1355 = 1.5 * t14;
    let t1356 = t1354 + t1355;
    let t1357 = t576 * t1356;
    let t1358 = t1351 + t1357;
    let t1359 = t561 + t1358;
    let t1360 = t557 - t1359;
    let t1361 = qde[4] * t1360;
    let t1362 = t1361 - t585;
    let t1363 = qde[4] * t1362;
    let t1364 = t1350 - t1363;
    let t1365 = p.m * t1364;
    let t1366 = -36.0 * t1365;
    let t1367 = 2.0 * t671;
    let t1368 = t1367 - t673;
    let t1369 = s_e * t1368;
    let t1370 = t670 + t1369;
    let t1371 = s_e * t1370;
    let t1372 = 0.5 * t1371;
    let t1373 = t669 + t1372;
    let t1374 = 0.3333333333333333 * t1373;
    let t1375 = t668 + t1374;
    let t1376 = qde[5] * t1375;
    let t1377 = t1376 - t679;
    let t1378 = p.m * t1377;
    let t1379 = -24.0 * t1378;
    let t1380 = 4.0 * t687;
    let t1381 = t276 + t1380;
    let t1382 = qde[4] * t1258;
    let t1383 = 2.0 * t683;
    let t1384 = t1383 - t685;
    let t1385 = s_e * t1384;
    let t1386 = t682 + t1385;
    let t1387 = s_e * t1386;
    let t1388 = 0.5 * t1387;
    let t1389 = t680 + t1388;
    let t1390 = h_e * t1389;
    let t1391 = s_e * t1390;
    let t1392 = 0.16666666666666666 * t1391;
    let t1393 = t1382 + t1392;
    let t1394 = qde[5] * t1393;
    let t1395 = -24.0 * t1394;
    let t1396 = t1381 + t1395;
    let t1397 = p.m * t1396;
    let t1398 = qde[4] * t1277;
    let t1399 = 2.0 * t690;
    let t1400 = t1399 - t692;
    let t1401 = s_e * t1400;
    let t1402 = t689 + t1401;
    let t1403 = s_e * t1402;
    let t1404 = 0.5 * t1403;
    let t1405 = t688 + t1404;
    let t1406 = t53 * t1405;
    let t1407 = 0.16666666666666666 * t1406;
    let t1408 = t1398 - t1407;
    let t1409 = qde[5] * t1408;
    let t1410 = t695 + t1409;
    let t1411 = p.m * t1410;
    let t1412 = 48.0 * t1411;
    let t1413 = qde[4] * t1298;
    let t1414 = 2.0 * t699;
    let t1415 = t1414 - t701;
    let t1416 = s_e * t1415;
    let t1417 = t698 + t1416;
    let t1418 = s_e * t1417;
    let t1419 = 0.5 * t1418;
    let t1420 = t696 + t1419;
    let t1421 = h_e * t1420;
    let t1422 = s_e * t1421;
    let t1423 = 0.16666666666666666 * t1422;
    let t1424 = t1413 + t1423;
    let t1425 = s_e * t1424;
    let t1426 = qde[5] * t1425;
    let t1427 = 24.0 * t1426;
    let t1428 = 2.0 * t703;
    let t1429 = t1428 - t446;
    let t1430 = t1427 + t1429;
    let t1431 = p.m * t1430;
    let t1432 = qde[4] * t1345;
    let t1433 = qde[2] * t1277;
    let t1434 = 2.0 * t1433;
    let t1435 = qde[3] * t1298;
    let t1436 = s_e * t1435;
    let t1437 = t1434 + t1436;
    let t1438 = qde[1] * t1258;
    let t1439 = t1437 - t1438;
    let t1440 = t704 - t1439;
    let t1441 = 0.2 * t1440;
    let t1442 = t1432 - t1441;
    let t1443 = qde[5] * t1442;
    let t1444 = 0.6666666666666666 * t719;
    let t1445 = -0.3333333333333333 * t726;
    let t1446 = t723 + t1445;
    let t1447 = t1446 - t722;
    let t1448 = t1444 + t1447;
    let t1449 = t716 + t1448;
    let t1450 = qde[4] * t1449;
    let t1451 = t1450 - t727;
    let t1452 = 0.1 * t1451;
    let t1453 = t1443 - t1452;
    let t1454 = p.m * t1453;
    let t1455 = 120.0 * t1454;
    let t1456 = 2.0 * t728;
    let t1457 = 2.0 * t731;
    let t1458 = t1457 - t733;
    let t1459 = s_e * t1458;
    let t1460 = t730 + t1459;
    let t1461 = s_e * t1460;
    let t1462 = t1456 + t1461;
    let t1463 = t0 * t1462;
    let t1464 = p.g * t1463;
    let t1465 = p.m * t1464;
    let t1466 = 2.0 * t778;
    let t1467 = t1466 - t780;
    let t1468 = s_e * t1467;
    let t1469 = t777 + t1468;
    let t1470 = s_e * t1469;
    let t1471 = 0.5 * t1470;
    let t1472 = t776 + t1471;
    let t1473 = qde[5] * t1472;
    let t1474 = t782 - t1473;
    let t1475 = p.m * t1474;
    let t1476 = -8.0 * t1475;
    let t1477 = 2.0 * t829;
    let t1478 = t1477 - t831;
    let t1479 = s_e * t1478;
    let t1480 = t828 + t1479;
    let t1481 = s_e * t1480;
    let t1482 = 0.5 * t1481;
    let t1483 = t827 + t1482;
    let t1484 = qde[5] * t1483;
    let t1485 = t833 - t1484;
    let t1486 = h_e * t1485;
    let t1487 = s_e * t1486;
    let t1488 = p.m * t1487;
    let t1489 = -4.0 * t1488;
    let t1490 = 2.0 * t881;
    let t1491 = t1490 - t883;
    let t1492 = s_e * t1491;
    let t1493 = t880 + t1492;
    let t1494 = s_e * t1493;
    let t1495 = 0.5 * t1494;
    let t1496 = t879 + t1495;
    let t1497 = qde[5] * t1496;
    let t1498 = t885 - t1497;
    let t1499 = t53 * t1498;
    let t1500 = p.m * t1499;
    let t1501 = -8.0 * t1500;
    let t1502 = 2.0 * t933;
    let t1503 = t1502 - t935;
    let t1504 = s_e * t1503;
    let t1505 = t932 + t1504;
    let t1506 = s_e * t1505;
    let t1507 = 0.5 * t1506;
    let t1508 = t931 + t1507;
    let t1509 = qde[5] * t1508;
    let t1510 = t937 - t1509;
    let t1511 = h_e * t1510;
    let t1512 = t53 * t1511;
    let t1513 = p.m * t1512;
    let t1514 = 4.0 * t1513;
    let t1515 = 0.5 * t458;
    let t1516 = t465 + t1515;
    let t1517 = qe[0] * t1516;
    let t1518 = 0.5 * t459;
    let t1519 = t1518 - t464;
    let t1520 = qe[2] * t1519;
    let t1521 = 0.25 * t1000;
    let t1522 = t1520 + t1521;
    let t1523 = t1517 + t1522;
    let t1524 = t13 * t1523;
    let t1525 = t999 + t1524;
    let t1526 = qde[4] * t1525;
    let t1527 = t1011 + t1526;
    let t1528 = p.m * t1527;
    let t1529 = -144.0 * t1528;
    let t1530 = 0.25 * t259;
    let t1531 = t269 + t1530;
    let t1532 = qe[1] * t1531;
    let t1533 = t359 - t364;
    let t1534 = qe[2] * t1533;
    let t1535 = t1019 + t1534;
    let t1536 = s_e * t1535;
    let t1537 = t1532 + t1536;
    let t1538 = s_e * t1537;
    let t1539 = t1015 + t1538;
    let t1540 = qde[5] * t1539;
    let t1541 = 2.0 * t1022;
    let t1542 = t1541 - t1024;
    let t1543 = s_e * t1542;
    let t1544 = t1021 + t1543;
    let t1545 = s_e * t1544;
    let t1546 = 0.5 * t1545;
    let t1547 = t1020 + t1546;
    let t1548 = 0.16666666666666666 * t1547;
    let t1549 = t1540 + t1548;
    let t1550 = p.m * t1549;
    let t1551 = 24.0 * t1550;
    let t1552 = t1473 - t1028;
    let t1553 = p.m * t1552;
    let t1554 = -8.0 * t1553;
    let t1555 = h_e * t1483;
    let t1556 = s_e * t1555;
    let t1557 = qde[5] * t1556;
    let t1558 = t1031 + t1557;
    let t1559 = p.m * t1558;
    let t1560 = -4.0 * t1559;
    let t1561 = t53 * t1496;
    let t1562 = qde[5] * t1561;
    let t1563 = t1028 + t1562;
    let t1564 = p.m * t1563;
    let t1565 = -8.0 * t1564;
    let t1566 = h_e * t1508;
    let t1567 = s_e * t1566;
    let t1568 = qde[5] * t1567;
    let t1569 = t1034 + t1568;
    let t1570 = s_e * t1569;
    let t1571 = p.m * t1570;
    let t1572 = 4.0 * t1571;
    let t1573 = t1039 + t1540;
    let t1574 = p.m * t1573;
    let t1575 = -24.0 * t1574;
    let t1576 = qde[4] * t1539;
    let t1577 = qde[0] * t1472;
    let t1578 = qde[1] * t1555;
    let t1579 = qde[2] * t1496;
    let t1580 = 2.0 * t1579;
    let t1581 = qde[3] * t1508;
    let t1582 = h_e * t1581;
    let t1583 = t1580 - t1582;
    let t1584 = s_e * t1583;
    let t1585 = t1578 + t1584;
    let t1586 = s_e * t1585;
    let t1587 = 0.5 * t1586;
    let t1588 = t1577 + t1587;
    let t1589 = 0.3333333333333333 * t1588;
    let t1590 = t1576 + t1589;
    let t1591 = p.m * t1590;
    let t1592 = -24.0 * t1591;
    let t1593 = 2.0 * t1111;
    let t1594 = t1593 - t1113;
    let t1595 = s_e * t1594;
    let t1596 = t1110 + t1595;
    let t1597 = s_e * t1596;
    let t1598 = 2.0 * t1597;
    let t1599 = t1109 + t1598;
    let t1600 = 0.25 * t1599;
    let t1601 = t1105 + t1600;
    let t1602 = 0.8 * t1601;
    let t1603 = t1104 + t1602;
    let t1604 = p.m * t1603;
    let t1605 = 15.0 * t1604;
    let t1606 = -2.0 * t1145;
    let t1607 = t1147 + t1606;
    let t1608 = t1607 - t1144;
    let t1609 = t53 * t1608;
    let t1610 = 2.0 * t1609;
    let t1611 = t1610 - t1143;
    let t1612 = 0.25 * t1611;
    let t1613 = t1612 - t1139;
    let t1614 = 0.8 * t1613;
    let t1615 = t1614 - t1138;
    let t1616 = p.m * t1615;
    let t1617 = -30.0 * t1616;
    let t1618 = 0.25 * t1178;
    let t1619 = 0.5 * t1179;
    let t1620 = t1185 + t1619;
    let t1621 = s_e * t1620;
    let t1622 = t1618 + t1621;
    let t1623 = t1174 + t1622;
    let t1624 = 0.8 * t1623;
    let t1625 = t1173 + t1624;
    let t1626 = s_e * t1625;
    let t1627 = p.m * t1626;
    let t1628 = -15.0 * t1627;
    let t1629 = t1191 + t1606;
    let t1630 = t1629 - t1189;
    let t1631 = t53 * t1630;
    let t1632 = t1631 - t1188;
    let t1633 = 0.5 * t1632;
    let t1634 = t1633 - t1061;
    let t1635 = 0.3333333333333333 * t1634;
    let t1636 = t1635 - t1186;
    let t1637 = p.m * t1636;
    let t1638 = 36.0 * t1637;
    let t1639 = 2.0 * t1195;
    let t1640 = 2.0 * t1196;
    let t1641 = t1640 - t1198;
    let t1642 = s_e * t1641;
    let t1643 = t1110 + t1642;
    let t1644 = s_e * t1643;
    let t1645 = t1639 + t1644;
    let t1646 = t1194 - t1645;
    let t1647 = 0.16666666666666666 * t1646;
    let t1648 = t1192 - t1647;
    let t1649 = p.m * t1648;
    let t1650 = 18.0 * t1649;
    let t1651 = t1200 + t1631;
    let t1652 = 0.5 * t1651;
    let t1653 = t1652 - t1061;
    let t1654 = 0.3333333333333333 * t1653;
    let t1655 = t1654 - t1186;
    let t1656 = p.m * t1655;
    let t1657 = -36.0 * t1656;
    let t1658 = qdde[4] * t1525;
    let t1659 = 2.0 * t1222;
    let t1660 = -0.4 * t1226;
    let t1661 = t1660 - t1224;
    let t1662 = t1659 + t1661;
    let t1663 = t1221 + t1662;
    let t1664 = 0.25 * t1663;
    let t1665 = t1220 + t1664;
    let t1666 = 0.4166666666666667 * t1665;
    let t1667 = t1658 + t1666;
    let t1668 = p.m * t1667;
    let t1669 = 144.0 * t1668;
    let t1670 = qdde[5] * t1472;
    let t1671 = t1670 - t1228;
    let t1672 = p.m * t1671;
    let t1673 = 8.0 * t1672;
    let t1674 = qdde[5] * t1556;
    let t1675 = t1674 - t1230;
    let t1676 = p.m * t1675;
    let t1677 = 4.0 * t1676;
    let t1678 = qdde[5] * t1561;
    let t1679 = t1232 - t1678;
    let t1680 = p.m * t1679;
    let t1681 = -8.0 * t1680;
    let t1682 = qdde[5] * t1567;
    let t1683 = t1682 - t1234;
    let t1684 = s_e * t1683;
    let t1685 = p.m * t1684;
    let t1686 = -4.0 * t1685;
    let t1687 = qdde[5] * t1539;
    let t1688 = 0.5 * t1237;
    let t1689 = t1244 + t1688;
    let t1690 = t1689 - t1236;
    let t1691 = 0.25 * t1690;
    let t1692 = t1687 + t1691;
    let t1693 = p.m * t1692;
    let t1694 = 24.0 * t1693;
    out.rhs_position[0][0] += t29;
    out.rhs_position[0][1] += t50;
    out.rhs_position[0][2] += t58;
    out.rhs_position[0][3] += t74;
    out.rhs_position[0][4] += t175;
    out.rhs_position[0][5] += t179;
    out.rhs_position[1][0] += t186;
    out.rhs_position[1][1] += t199;
    out.rhs_position[1][2] += t208;
    out.rhs_position[1][3] += t1248;
    out.rhs_position[1][4] += t1271;
    out.rhs_position[1][5] += t277;
    out.rhs_position[2][0] += t286;
    out.rhs_position[2][1] += t294;
    out.rhs_position[2][2] += t302;
    out.rhs_position[2][3] += t312;
    out.rhs_position[2][4] += t1283;
    out.rhs_position[2][5] += t370;
    out.rhs_position[3][0] += t379;
    out.rhs_position[3][1] += t1287;
    out.rhs_position[3][2] += t386;
    out.rhs_position[3][3] += t1291;
    out.rhs_position[3][4] += t1305;
    out.rhs_position[3][5] += t448;
    out.rhs_position[4][0] += t1316;
    out.rhs_position[4][1] += t1320;
    out.rhs_position[4][2] += t1324;
    out.rhs_position[4][3] += t1336;
    out.rhs_position[4][4] += t1366;
    out.rhs_position[4][5] += t667;
    out.rhs_position[5][0] += t1379;
    out.rhs_position[5][1] += t1397;
    out.rhs_position[5][2] += t1412;
    out.rhs_position[5][3] += t1431;
    out.rhs_position[5][4] += t1455;
    out.rhs_position[5][5] += t1465;
    out.rhs_velocity[0][0] += t736;
    out.rhs_velocity[0][1] += t743;
    out.rhs_velocity[0][2] += t744;
    out.rhs_velocity[0][3] += t751;
    out.rhs_velocity[0][4] += t775;
    out.rhs_velocity[0][5] += t1476;
    out.rhs_velocity[1][0] += t786;
    out.rhs_velocity[1][1] += t790;
    out.rhs_velocity[1][2] += t791;
    out.rhs_velocity[1][3] += t796;
    out.rhs_velocity[1][4] += t826;
    out.rhs_velocity[1][5] += t1489;
    out.rhs_velocity[2][0] += t838;
    out.rhs_velocity[2][1] += t843;
    out.rhs_velocity[2][2] += t844;
    out.rhs_velocity[2][3] += t848;
    out.rhs_velocity[2][4] += t878;
    out.rhs_velocity[2][5] += t1501;
    out.rhs_velocity[3][0] += t889;
    out.rhs_velocity[3][1] += t894;
    out.rhs_velocity[3][2] += t895;
    out.rhs_velocity[3][3] += t900;
    out.rhs_velocity[3][4] += t930;
    out.rhs_velocity[3][5] += t1514;
    out.rhs_velocity[4][0] += t952;
    out.rhs_velocity[4][1] += t969;
    out.rhs_velocity[4][2] += t974;
    out.rhs_velocity[4][3] += t993;
    out.rhs_velocity[4][4] += t1529;
    out.rhs_velocity[4][5] += t1551;
    out.rhs_velocity[5][0] += t1554;
    out.rhs_velocity[5][1] += t1560;
    out.rhs_velocity[5][2] += t1565;
    out.rhs_velocity[5][3] += t1572;
    out.rhs_velocity[5][4] += t1575;
    out.rhs_velocity[5][5] += t1592;
    out.mass_position[0][0] += t1043;
    out.mass_position[0][1] += t1046;
    out.mass_position[0][2] += t1047;
    out.mass_position[0][3] += t1051;
    out.mass_position[0][4] += t1079;
    out.mass_position[1][0] += t1083;
    out.mass_position[1][1] += t1088;
    out.mass_position[1][2] += t1089;
    out.mass_position[1][3] += t1094;
    out.mass_position[1][4] += t1605;
    out.mass_position[2][0] += t1118;
    out.mass_position[2][1] += t1122;
    out.mass_position[2][2] += t1123;
    out.mass_position[2][3] += t1127;
    out.mass_position[2][4] += t1617;
    out.mass_position[3][0] += t1151;
    out.mass_position[3][1] += t1156;
    out.mass_position[3][2] += t1157;
    out.mass_position[3][3] += t1162;
    out.mass_position[3][4] += t1628;
    out.mass_position[4][0] += t1638;
    out.mass_position[4][1] += t1650;
    out.mass_position[4][2] += t1657;
    out.mass_position[4][3] += t1219;
    out.mass_position[4][4] += t1669;
    out.mass_position[5][0] += t1673;
    out.mass_position[5][1] += t1677;
    out.mass_position[5][2] += t1681;
    out.mass_position[5][3] += t1686;
    out.mass_position[5][4] += t1694;
}
/// Evaluates the exact derivatives `dr/dq`, `dr/dq'`, `dr/du` and `(dM/dq) qdd` at one state and acceleration `qdd`, what Newton's method and linearization need. Assembled over the mesh from one element kernel (173 operations: 36 adds, 135 multiplies, 0 divides, 2 calls per element, 1695 operations: 434 adds, 1258 multiplies, 1 divides, 2 calls for the particle on its element) and the derivatives of the terms outside the elements (24 operations: 2 adds, 20 multiplies, 0 divides, 2 calls).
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
