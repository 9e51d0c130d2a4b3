// @generated from model/beam_particle_8.flex by flexlink generate; do not edit.
// eval: 7 outputs, 23 temporaries, 5 adds, 16 multiplies, 0 divides, 2 calls
// mass_and_rhs: 4 outputs, 16 temporaries, 4 adds, 10 multiplies, 0 divides, 2 calls
// mass_matrix: 2 outputs, 2 temporaries, 0 adds, 2 multiplies, 0 divides, 0 calls
// eval_element: 50 outputs, 212 temporaries, 65 adds, 144 multiplies, 1 divides, 2 calls
// mass_and_rhs_element: 27 outputs, 123 temporaries, 35 adds, 86 multiplies, 0 divides, 2 calls
// mass_matrix_element: 21 outputs, 57 temporaries, 16 adds, 41 multiplies, 0 divides, 0 calls
// eval_particle: 50 outputs, 157 temporaries, 45 adds, 109 multiplies, 1 divides, 2 calls
// mass_and_rhs_particle: 27 outputs, 136 temporaries, 38 adds, 95 multiplies, 1 divides, 2 calls
// mass_matrix_particle: 21 outputs, 70 temporaries, 17 adds, 52 multiplies, 1 divides, 0 calls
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
/// The element's terms of `eval` on one element from `x_e` to `x_e + h_e`, added to `out` (212 operations: 65 adds, 144 multiplies, 1 divides, 2 calls).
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
    out.mass[0][0] += t3;
    out.mass[2][2] += t3;
    let t4 = h_e * h_e;
    let t5 = p.rho_a * t4;
    let t6 = 0.05238095238095238 * t5;
    out.mass[0][1] += t6;
    out.mass[1][0] += t6;
    let t7 = 0.12857142857142856 * t2;
    out.mass[0][2] += t7;
    out.mass[2][0] += t7;
    let t8 = -0.030952380952380953 * t5;
    out.mass[0][3] += t8;
    out.mass[3][0] += t8;
    let t9 = 3.3333333333333335 * x_e;
    let t10 = h_e + t9;
    let t11 = 0.15 * t2;
    let t12 = t10 * t11;
    out.mass[0][5] += t12;
    out.mass[5][0] += t12;
    let t13 = t2 * t4;
    let t14 = 0.009523809523809525 * t13;
    out.mass[1][1] += t14;
    out.mass[3][3] += t14;
    let t15 = 0.030952380952380953 * t5;
    out.mass[1][2] += t15;
    out.mass[2][1] += t15;
    let t16 = -0.007142857142857143 * t13;
    out.mass[1][3] += t16;
    out.mass[3][1] += t16;
    let t17 = 2.5 * x_e;
    let t18 = h_e + t17;
    let t19 = 0.03333333333333333 * t5;
    let t20 = t18 * t19;
    out.mass[1][5] += t20;
    out.mass[5][1] += t20;
    let t21 = -0.05238095238095238 * t5;
    out.mass[2][3] += t21;
    out.mass[3][2] += t21;
    let t22 = 1.4285714285714286 * x_e;
    let t23 = h_e + t22;
    let t24 = 0.35 * t2;
    let t25 = t23 * t24;
    out.mass[2][5] += t25;
    out.mass[5][2] += t25;
    let t26 = 1.6666666666666667 * x_e;
    let t27 = h_e + t26;
    let t28 = -0.05 * t5;
    let t29 = t27 * t28;
    out.mass[3][5] += t29;
    out.mass[5][3] += t29;
    let t30 = 0.5909090909090909 * qe[3];
    let t31 = qe[1] - t30;
    let t32 = 0.4074074074074074 * h_e;
    let t33 = t31 * t32;
    let t34 = qe[2] + t33;
    let t35 = 0.6923076923076923 * t34;
    let t36 = qe[0] + t35;
    let t37 = qe[0] * t36;
    let t38 = 1.6923076923076923 * qe[3];
    let t39 = qe[1] - t38;
    let t40 = h_e * t39;
    let t41 = 0.16666666666666666 * t40;
    let t42 = qe[2] + t41;
    let t43 = qe[2] * t42;
    let t44 = 1.5 * qe[3];
    let t45 = qe[1] - t44;
    let t46 = qe[1] * t4;
    let t47 = t45 * t46;
    let t48 = qe[3] * qe[3];
    let t49 = t4 * t48;
    let t50 = 3.0 * x_e;
    let t51 = h_e + t50;
    let t52 = h_e * t51;
    let t53 = x_e * t50;
    let t54 = t52 + t53;
    let t55 = 35.0 * t54;
    let t56 = t47 + t49;
    let t57 = t55 + t56;
    let t58 = 0.02564102564102564 * t57;
    let t59 = t37 + t43;
    let t60 = t58 + t59;
    let t61 = t3 * t60;
    out.mass[5][5] += t61;
    let t62 = 1.0 / h_e;
    let t63 = p.ei * t62;
    let t64 = t62 * t63;
    let t65 = t62 * t64;
    let t66 = 12.0 * t65;
    out.stiffness[0][0] += t66;
    out.stiffness[2][2] += t66;
    let t67 = 6.0 * t64;
    out.stiffness[0][1] += t67;
    out.stiffness[1][0] += t67;
    out.stiffness[0][3] += t67;
    out.stiffness[3][0] += t67;
    let t68 = -12.0 * t65;
    out.stiffness[0][2] += t68;
    out.stiffness[2][0] += t68;
    let t69 = 4.0 * t63;
    out.stiffness[1][1] += t69;
    out.stiffness[3][3] += t69;
    let t70 = -6.0 * t64;
    out.stiffness[1][2] += t70;
    out.stiffness[2][1] += t70;
    out.stiffness[2][3] += t70;
    out.stiffness[3][2] += t70;
    let t71 = 2.0 * t63;
    out.stiffness[1][3] += t71;
    out.stiffness[3][1] += t71;
    let t72 = 0.34615384615384615 * t34;
    let t73 = qe[0] + t72;
    let t74 = qde[5] * qde[5];
    let t75 = t73 * t74;
    let t76 = t0 * p.g;
    let t77 = 1.3461538461538463 * t76;
    let t78 = t75 - t77;
    let t79 = t3 * t78;
    out.rhs[0] += t79;
    let t80 = 0.75 * qe[3];
    let t81 = qe[1] - t80;
    let t82 = 0.3076923076923077 * h_e;
    let t83 = t81 * t82;
    let t84 = qe[2] + t83;
    let t85 = 0.5909090909090909 * t84;
    let t86 = qe[0] + t85;
    let t87 = t74 * t86;
    let t88 = 1.5909090909090908 * t76;
    let t89 = t87 - t88;
    let t90 = t6 * t89;
    out.rhs[1] += t90;
    let t91 = 0.08333333333333333 * t40;
    let t92 = qe[2] + t91;
    let t93 = 2.888888888888889 * t92;
    let t94 = qe[0] + t93;
    let t95 = t74 * t94;
    let t96 = 3.888888888888889 * t76;
    let t97 = t95 - t96;
    let t98 = t7 * t97;
    out.rhs[2] += t98;
    let t99 = 1.3333333333333333 * qe[3];
    let t100 = qe[1] - t99;
    let t101 = 0.13636363636363635 * h_e;
    let t102 = t100 * t101;
    let t103 = qe[2] + t102;
    let t104 = 1.6923076923076923 * t103;
    let t105 = qe[0] + t104;
    let t106 = t74 * t105;
    let t107 = 2.6923076923076925 * t76;
    let t108 = t106 - t107;
    let t109 = t8 * t108;
    out.rhs[3] += t109;
    let t110 = qde[0] * t73;
    let t111 = qde[2] * t94;
    let t112 = qde[1] * t86;
    let t113 = 0.5909090909090909 * qde[3];
    let t114 = t105 * t113;
    let t115 = t112 - t114;
    let t116 = t32 * t115;
    let t117 = t111 + t116;
    let t118 = 0.34615384615384615 * t117;
    let t119 = t110 + t118;
    let t120 = qde[5] * t119;
    let t121 = qe[0] * t1;
    let t122 = qe[2] * t1;
    let t123 = h_e * t1;
    let t124 = qe[1] * t123;
    let t125 = qe[3] * t123;
    let t126 = 2.0 * x_e;
    let t127 = h_e + t126;
    let t128 = 6.0 * t127;
    let t129 = t0 * t128;
    let t130 = t124 - t129;
    let t131 = t130 - t125;
    let t132 = 0.16666666666666666 * t131;
    let t133 = t121 + t122;
    let t134 = t132 + t133;
    let t135 = 0.6730769230769231 * p.g;
    let t136 = t134 * t135;
    let t137 = t120 - t136;
    let t138 = -0.7428571428571429 * t2;
    let t139 = t137 * t138;
    out.rhs[5] += t139;
    let t140 = qde[5] * t60;
    let t141 = qde[0] * t10;
    let t142 = qde[2] * t23;
    let t143 = qde[1] * t18;
    let t144 = 1.5 * qde[3];
    let t145 = t27 * t144;
    let t146 = t143 - t145;
    let t147 = 0.09523809523809523 * h_e;
    let t148 = t146 * t147;
    let t149 = t142 + t148;
    let t150 = 2.3333333333333335 * t149;
    let t151 = t141 + t150;
    let t152 = 0.8076923076923077 * t151;
    let t153 = t140 + t152;
    let t154 = qde[5] * t153;
    let t155 = qde[1] - t113;
    let t156 = t32 * t155;
    let t157 = qde[2] + t156;
    let t158 = 0.6923076923076923 * t157;
    let t159 = qde[0] + t158;
    let t160 = qde[0] * t159;
    let t161 = 1.6923076923076923 * qde[3];
    let t162 = qde[1] - t161;
    let t163 = 0.16666666666666666 * h_e;
    let t164 = t162 * t163;
    let t165 = qde[2] + t164;
    let t166 = qde[2] * t165;
    let t167 = qde[1] - t144;
    let t168 = qde[1] * t167;
    let t169 = qde[3] * qde[3];
    let t170 = t168 + t169;
    let t171 = 0.02564102564102564 * t4;
    let t172 = t170 * t171;
    let t173 = t166 + t172;
    let t174 = t160 + t173;
    let t175 = t154 + t174;
    let t176 = 0.18571428571428572 * t2;
    let t177 = t175 * t176;
    out.kinetic += t177;
    let t178 = qe[0] * t65;
    let t179 = qe[2] * t65;
    let t180 = qe[1] * t64;
    let t181 = qe[3] * t64;
    let t182 = 0.08333333333333333 * t2;
    let t183 = t76 * t182;
    let t184 = t180 + t181;
    let t185 = t179 - t184;
    let t186 = t183 + t185;
    let t187 = qe[2] * t186;
    let t188 = qe[1] * t63;
    let t189 = qe[3] * t63;
    let t190 = 0.041666666666666664 * t5;
    let t191 = t76 * t190;
    let t192 = t188 + t189;
    let t193 = t191 + t192;
    let t194 = qe[1] * t193;
    let t195 = t191 - t189;
    let t196 = qe[3] * t195;
    let t197 = 0.25 * p.g;
    let t198 = t2 * t197;
    let t199 = t127 * t198;
    let t200 = t1 * t199;
    let t201 = t194 + t200;
    let t202 = t201 - t196;
    let t203 = 0.3333333333333333 * t202;
    let t204 = -2.0 * t179;
    let t205 = t178 + t184;
    let t206 = t183 + t204;
    let t207 = t205 + t206;
    let t208 = qe[0] * t207;
    let t209 = t187 + t208;
    let t210 = t203 + t209;
    let t211 = 6.0 * t210;
    out.potential += t211;
}
/// The element's terms of `mass_and_rhs` on one element from `x_e` to `x_e + h_e`, added to `out` (123 operations: 35 adds, 86 multiplies, 0 divides, 2 calls).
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
    out.mass[0][0] += t3;
    out.mass[2][2] += t3;
    let t4 = h_e * h_e;
    let t5 = p.rho_a * t4;
    let t6 = 0.05238095238095238 * t5;
    out.mass[0][1] += t6;
    out.mass[1][0] += t6;
    let t7 = 0.12857142857142856 * t2;
    out.mass[0][2] += t7;
    out.mass[2][0] += t7;
    let t8 = -0.030952380952380953 * t5;
    out.mass[0][3] += t8;
    out.mass[3][0] += t8;
    let t9 = 3.3333333333333335 * x_e;
    let t10 = h_e + t9;
    let t11 = 0.15 * t2;
    let t12 = t10 * t11;
    out.mass[0][5] += t12;
    out.mass[5][0] += t12;
    let t13 = t2 * t4;
    let t14 = 0.009523809523809525 * t13;
    out.mass[1][1] += t14;
    out.mass[3][3] += t14;
    let t15 = 0.030952380952380953 * t5;
    out.mass[1][2] += t15;
    out.mass[2][1] += t15;
    let t16 = -0.007142857142857143 * t13;
    out.mass[1][3] += t16;
    out.mass[3][1] += t16;
    let t17 = 2.5 * x_e;
    let t18 = h_e + t17;
    let t19 = 0.03333333333333333 * t5;
    let t20 = t18 * t19;
    out.mass[1][5] += t20;
    out.mass[5][1] += t20;
    let t21 = -0.05238095238095238 * t5;
    out.mass[2][3] += t21;
    out.mass[3][2] += t21;
    let t22 = 1.4285714285714286 * x_e;
    let t23 = h_e + t22;
    let t24 = 0.35 * t2;
    let t25 = t23 * t24;
    out.mass[2][5] += t25;
    out.mass[5][2] += t25;
    let t26 = 1.6666666666666667 * x_e;
    let t27 = h_e + t26;
    let t28 = -0.05 * t5;
    let t29 = t27 * t28;
    out.mass[3][5] += t29;
    out.mass[5][3] += t29;
    let t30 = 0.5909090909090909 * qe[3];
    let t31 = qe[1] - t30;
    let t32 = 0.4074074074074074 * h_e;
    let t33 = t31 * t32;
    let t34 = qe[2] + t33;
    let t35 = 0.34615384615384615 * t34;
    let t36 = qe[0] + t35;
    let t37 = qe[0] * t36;
    let t38 = 1.6923076923076923 * qe[3];
    let t39 = qe[1] - t38;
    let t40 = 0.08333333333333333 * h_e;
    let t41 = t39 * t40;
    let t42 = qe[2] + t41;
    let t43 = 2.888888888888889 * t42;
    let t44 = qe[0] + t43;
    let t45 = 0.75 * qe[3];
    let t46 = qe[1] - t45;
    let t47 = 0.3076923076923077 * h_e;
    let t48 = t46 * t47;
    let t49 = qe[2] + t48;
    let t50 = 0.5909090909090909 * t49;
    let t51 = qe[0] + t50;
    let t52 = h_e * t51;
    let t53 = 1.3333333333333333 * qe[3];
    let t54 = qe[1] - t53;
    let t55 = 0.13636363636363635 * h_e;
    let t56 = t54 * t55;
    let t57 = qe[2] + t56;
    let t58 = 1.6923076923076923 * t57;
    let t59 = qe[0] + t58;
    let t60 = h_e * t59;
    let t61 = x_e * x_e;
    let t62 = 0.34615384615384615 * t44;
    let t63 = qe[2] * t62;
    let t64 = 0.14102564102564102 * t52;
    let t65 = qe[1] * t64;
    let t66 = 0.08333333333333333 * t60;
    let t67 = qe[3] * t66;
    let t68 = t37 + t63;
    let t69 = t65 - t67;
    let t70 = t68 + t69;
    let t71 = qde[5] * qde[5];
    let t72 = t36 * t71;
    let t73 = t0 * p.g;
    let t74 = 1.3461538461538463 * t73;
    let t75 = t72 - t74;
    let t76 = t3 * t75;
    out.rhs[0] += t76;
    let t77 = t51 * t71;
    let t78 = 1.5909090909090908 * t73;
    let t79 = t77 - t78;
    let t80 = t6 * t79;
    out.rhs[1] += t80;
    let t81 = t44 * t71;
    let t82 = 3.888888888888889 * t73;
    let t83 = t81 - t82;
    let t84 = t7 * t83;
    out.rhs[2] += t84;
    let t85 = t59 * t71;
    let t86 = 2.6923076923076925 * t73;
    let t87 = t85 - t86;
    let t88 = t8 * t87;
    out.rhs[3] += t88;
    let t89 = qde[0] * t36;
    let t90 = qde[2] * t62;
    let t91 = qde[1] * t64;
    let t92 = qde[3] * t66;
    let t93 = t89 + t90;
    let t94 = t91 - t92;
    let t95 = t93 + t94;
    let t96 = qde[5] * t95;
    let t97 = qe[0] * t1;
    let t98 = qe[2] * t1;
    let t99 = h_e * t1;
    let t100 = qe[1] * t99;
    let t101 = qe[3] * t99;
    let t102 = 2.0 * x_e;
    let t103 = h_e + t102;
    let t104 = 6.0 * t103;
    let t105 = t0 * t104;
    let t106 = t100 - t105;
    let t107 = t106 - t101;
    let t108 = 0.16666666666666666 * t107;
    let t109 = t97 + t98;
    let t110 = t108 + t109;
    let t111 = 0.6730769230769231 * p.g;
    let t112 = t110 * t111;
    let t113 = t96 - t112;
    let t114 = -0.7428571428571429 * t2;
    let t115 = t113 * t114;
    out.rhs[5] += t115;
    let t116 = 0.37142857142857144 * t70;
    let t117 = 0.3333333333333333 * h_e;
    let t118 = x_e + t117;
    let t119 = h_e * t118;
    let t120 = t61 + t119;
    let t121 = t116 + t120;
    let t122 = t2 * t121;
    out.mass[5][5] += t122;
}
/// The element's terms of `mass_matrix` on one element from `x_e` to `x_e + h_e`, added to `out` (57 operations: 16 adds, 41 multiplies, 0 divides, 0 calls).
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
    out.mass[0][0] += t1;
    out.mass[2][2] += t1;
    let t2 = h_e * h_e;
    let t3 = p.rho_a * t2;
    let t4 = 0.05238095238095238 * t3;
    out.mass[0][1] += t4;
    out.mass[1][0] += t4;
    let t5 = 0.12857142857142856 * t0;
    out.mass[0][2] += t5;
    out.mass[2][0] += t5;
    let t6 = -0.030952380952380953 * t3;
    out.mass[0][3] += t6;
    out.mass[3][0] += t6;
    let t7 = 3.3333333333333335 * x_e;
    let t8 = h_e + t7;
    let t9 = 0.15 * t0;
    let t10 = t8 * t9;
    out.mass[0][5] += t10;
    out.mass[5][0] += t10;
    let t11 = t0 * t2;
    let t12 = 0.009523809523809525 * t11;
    out.mass[1][1] += t12;
    out.mass[3][3] += t12;
    let t13 = 0.030952380952380953 * t3;
    out.mass[1][2] += t13;
    out.mass[2][1] += t13;
    let t14 = -0.007142857142857143 * t11;
    out.mass[1][3] += t14;
    out.mass[3][1] += t14;
    let t15 = 2.5 * x_e;
    let t16 = h_e + t15;
    let t17 = 0.03333333333333333 * t3;
    let t18 = t16 * t17;
    out.mass[1][5] += t18;
    out.mass[5][1] += t18;
    let t19 = -0.05238095238095238 * t3;
    out.mass[2][3] += t19;
    out.mass[3][2] += t19;
    let t20 = 1.4285714285714286 * x_e;
    let t21 = h_e + t20;
    let t22 = 0.35 * t0;
    let t23 = t21 * t22;
    out.mass[2][5] += t23;
    out.mass[5][2] += t23;
    let t24 = 1.6666666666666667 * x_e;
    let t25 = h_e + t24;
    let t26 = -0.05 * t3;
    let t27 = t25 * t26;
    out.mass[3][5] += t27;
    out.mass[5][3] += t27;
    let t28 = 1.5 * qe[3];
    let t29 = qe[1] - t28;
    let t30 = qe[1] * t29;
    let t31 = qe[3] * qe[3];
    let t32 = 35.0 + t31;
    let t33 = t30 + t32;
    let t34 = 0.5909090909090909 * qe[3];
    let t35 = qe[1] - t34;
    let t36 = qe[0] * t35;
    let t37 = x_e * x_e;
    let t38 = 0.6923076923076923 * qe[2];
    let t39 = qe[0] + t38;
    let t40 = qe[0] * t39;
    let t41 = qe[2] * qe[2];
    let t42 = t40 + t41;
    let t43 = 0.37142857142857144 * t42;
    let t44 = 0.009523809523809525 * h_e;
    let t45 = t33 * t44;
    let t46 = 0.5909090909090909 * qe[1];
    let t47 = t46 - qe[3];
    let t48 = qe[2] * t47;
    let t49 = t36 + t48;
    let t50 = 0.10476190476190476 * t49;
    let t51 = x_e + t45;
    let t52 = t50 + t51;
    let t53 = h_e * t52;
    let t54 = t37 + t43;
    let t55 = t53 + t54;
    let t56 = t0 * t55;
    out.mass[5][5] += t56;
}
/// The particle's terms of `eval` on one element from `x_e` to `x_e + h_e`, added to `out` (157 operations: 45 adds, 109 multiplies, 1 divides, 2 calls).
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
    let t4 = -2.0 * t2;
    let t5 = t3 * t3;
    let t6 = t4 * t5;
    let t7 = h_e * t3;
    let t8 = s_e * t3;
    let t9 = t7 * t8;
    let t10 = -t9;
    let t11 = 1.5 - s_e;
    let t12 = s_e * s_e;
    let t13 = -2.0 * t11;
    let t14 = t12 * t13;
    let t15 = t7 * t12;
    let t16 = qe[0] * t6;
    let t17 = qe[1] * t10;
    let t18 = qe[2] * t14;
    let t19 = qe[3] * t15;
    let t20 = t16 + t18;
    let t21 = t17 + t19;
    let t22 = t20 + t21;
    let t23 = 1.0 / h_e;
    let t24 = s_e * t23;
    let t25 = 6.0 * t3;
    let t26 = t24 * t25;
    let t27 = 0.3333333333333333 - s_e;
    let t28 = -3.0 * t3;
    let t29 = t27 * t28;
    let t30 = 0.6666666666666666 - s_e;
    let t31 = 3.0 * s_e;
    let t32 = t30 * t31;
    let t33 = qe[0] - qe[2];
    let t34 = t26 * t33;
    let t35 = qe[1] * t29;
    let t36 = qe[3] * t32;
    let t37 = t35 + t36;
    let t38 = t34 + t37;
    let t39 = qde[0] * t6;
    let t40 = qde[1] * t10;
    let t41 = qde[2] * t14;
    let t42 = qde[3] * t15;
    let t43 = t39 + t41;
    let t44 = t40 + t42;
    let t45 = t43 + t44;
    let t46 = 2.0 * t24;
    let t47 = t46 - t23;
    let t48 = 1.5 * t24;
    let t49 = t48 - t23;
    let t50 = 3.0 * t24;
    let t51 = t50 - t23;
    let t52 = -6.0 * t33;
    let t53 = t23 * t52;
    let t54 = t47 * t53;
    let t55 = -4.0 * qe[1];
    let t56 = t49 * t55;
    let t57 = -2.0 * qe[3];
    let t58 = t51 * t57;
    let t59 = t54 + t56;
    let t60 = t58 + t59;
    let t61 = qde[0] - qde[2];
    let t62 = t26 * t61;
    let t63 = qde[1] * t29;
    let t64 = qde[3] * t32;
    let t65 = t63 + t64;
    let t66 = t62 + t65;
    let t67 = p.m * t6;
    let t68 = t6 * t67;
    out.mass[0][0] += t68;
    let t69 = t10 * t67;
    out.mass[0][1] += t69;
    out.mass[1][0] += t69;
    let t70 = p.m * t14;
    let t71 = t6 * t70;
    out.mass[0][2] += t71;
    out.mass[2][0] += t71;
    let t72 = p.m * t15;
    let t73 = t6 * t72;
    out.mass[0][3] += t73;
    out.mass[3][0] += t73;
    let t74 = p.m * t38;
    let t75 = t6 * t74;
    out.mass[0][4] += t75;
    out.mass[4][0] += t75;
    let t76 = p.m * qe[4];
    let t77 = t6 * t76;
    let t78 = -t77;
    out.mass[0][5] += t78;
    out.mass[5][0] += t78;
    let t79 = p.m * t10;
    let t80 = t10 * t79;
    out.mass[1][1] += t80;
    let t81 = t10 * t70;
    out.mass[1][2] += t81;
    out.mass[2][1] += t81;
    let t82 = t10 * t72;
    out.mass[1][3] += t82;
    out.mass[3][1] += t82;
    let t83 = t10 * t74;
    out.mass[1][4] += t83;
    out.mass[4][1] += t83;
    let t84 = t10 * t76;
    let t85 = -t84;
    out.mass[1][5] += t85;
    out.mass[5][1] += t85;
    let t86 = t14 * t70;
    out.mass[2][2] += t86;
    let t87 = t14 * t72;
    out.mass[2][3] += t87;
    out.mass[3][2] += t87;
    let t88 = t14 * t74;
    out.mass[2][4] += t88;
    out.mass[4][2] += t88;
    let t89 = t14 * t76;
    let t90 = -t89;
    out.mass[2][5] += t90;
    out.mass[5][2] += t90;
    let t91 = t15 * t72;
    out.mass[3][3] += t91;
    let t92 = t15 * t74;
    out.mass[3][4] += t92;
    out.mass[4][3] += t92;
    let t93 = t15 * t76;
    let t94 = -t93;
    out.mass[3][5] += t94;
    out.mass[5][3] += t94;
    let t95 = t38 * t74;
    out.mass[4][4] += t95;
    let t96 = qe[4] * t38;
    let t97 = t22 * t22;
    let t98 = p.m * t97;
    out.mass[5][5] += t98;
    let t99 = qde[4] * t60;
    let t100 = t66 - qde[5];
    let t101 = 2.0 * t100;
    let t102 = t99 + t101;
    let t103 = qde[4] * t102;
    let t104 = qde[5] * t22;
    let t105 = qde[5] * t104;
    let t106 = t0 * p.g;
    let t107 = t105 + t106;
    let t108 = t107 - t103;
    let t109 = p.m * t108;
    let t110 = t6 * t109;
    out.rhs[0] += t110;
    let t111 = t10 * t109;
    out.rhs[1] += t111;
    let t112 = t14 * t109;
    out.rhs[2] += t112;
    let t113 = t15 * t109;
    out.rhs[3] += t113;
    let t114 = 2.0 * t66;
    let t115 = t99 + t114;
    let t116 = qde[4] * t115;
    let t117 = t107 - t116;
    let t118 = t38 * t117;
    let t119 = qde[5] * t45;
    let t120 = 2.0 * t119;
    let t121 = t118 - t120;
    let t122 = p.m * t121;
    out.rhs[4] += t122;
    let t123 = qe[4] * t115;
    let t124 = p.g * t1;
    let t125 = qe[4] * qde[5];
    let t126 = qde[5] * t97;
    let t127 = 2.0 * qe[4];
    let t128 = t45 * t127;
    let t129 = t128 - t126;
    let t130 = qde[5] * t129;
    let t131 = t45 * t45;
    let t132 = t130 - t131;
    let t133 = p.m * t22;
    let t134 = t106 * t133;
    let t135 = -t134;
    out.potential += t135;
    let t136 = t22 - t96;
    let t137 = p.m * t136;
    out.mass[4][5] += t137;
    out.mass[5][4] += t137;
    let t138 = -2.0 * t104;
    let t139 = t38 * t138;
    let t140 = t123 + t139;
    let t141 = qde[4] * t140;
    let t142 = -2.0 * t119;
    let t143 = t142 - t124;
    let t144 = t22 * t143;
    let t145 = t141 + t144;
    let t146 = p.m * t145;
    out.rhs[5] += t146;
    let t147 = -0.5 * t132;
    let t148 = 0.5 * qde[4];
    let t149 = t38 * t148;
    let t150 = t45 - t125;
    let t151 = t149 + t150;
    let t152 = t38 * t151;
    let t153 = t104 + t152;
    let t154 = qde[4] * t153;
    let t155 = t147 + t154;
    let t156 = p.m * t155;
    out.kinetic += t156;
}
/// The particle's terms of `mass_and_rhs` on one element from `x_e` to `x_e + h_e`, added to `out` (136 operations: 38 adds, 95 multiplies, 1 divides, 2 calls).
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
    let t4 = -2.0 * t2;
    let t5 = t3 * t3;
    let t6 = t4 * t5;
    let t7 = h_e * t3;
    let t8 = s_e * t3;
    let t9 = t7 * t8;
    let t10 = -t9;
    let t11 = 1.5 - s_e;
    let t12 = s_e * s_e;
    let t13 = -2.0 * t11;
    let t14 = t12 * t13;
    let t15 = t7 * t12;
    let t16 = qe[0] * t6;
    let t17 = qe[1] * t10;
    let t18 = qe[2] * t14;
    let t19 = qe[3] * t15;
    let t20 = t16 + t18;
    let t21 = t17 + t19;
    let t22 = t20 + t21;
    let t23 = 1.0 / h_e;
    let t24 = s_e * t23;
    let t25 = 6.0 * t3;
    let t26 = t24 * t25;
    let t27 = 0.3333333333333333 - s_e;
    let t28 = -3.0 * t3;
    let t29 = t27 * t28;
    let t30 = 0.6666666666666666 - s_e;
    let t31 = 3.0 * s_e;
    let t32 = t30 * t31;
    let t33 = qe[0] - qe[2];
    let t34 = t26 * t33;
    let t35 = qe[1] * t29;
    let t36 = qe[3] * t32;
    let t37 = t35 + t36;
    let t38 = t34 + t37;
    let t39 = qde[0] * t6;
    let t40 = qde[1] * t10;
    let t41 = qde[2] * t14;
    let t42 = qde[3] * t15;
    let t43 = t39 + t41;
    let t44 = t40 + t42;
    let t45 = t43 + t44;
    let t46 = 2.0 * t24;
    let t47 = t46 - t23;
    let t48 = 1.5 * t24;
    let t49 = t48 - t23;
    let t50 = 3.0 * t24;
    let t51 = t50 - t23;
    let t52 = -6.0 * t33;
    let t53 = t23 * t52;
    let t54 = t47 * t53;
    let t55 = -4.0 * qe[1];
    let t56 = t49 * t55;
    let t57 = -2.0 * qe[3];
    let t58 = t51 * t57;
    let t59 = t54 + t56;
    let t60 = t58 + t59;
    let t61 = qde[0] - qde[2];
    let t62 = t26 * t61;
    let t63 = qde[1] * t29;
    let t64 = qde[3] * t32;
    let t65 = t63 + t64;
    let t66 = t62 + t65;
    let t67 = p.m * t6;
    let t68 = t6 * t67;
    out.mass[0][0] += t68;
    let t69 = t10 * t67;
    out.mass[0][1] += t69;
    out.mass[1][0] += t69;
    let t70 = p.m * t14;
    let t71 = t6 * t70;
    out.mass[0][2] += t71;
    out.mass[2][0] += t71;
    let t72 = p.m * t15;
    let t73 = t6 * t72;
    out.mass[0][3] += t73;
    out.mass[3][0] += t73;
    let t74 = p.m * t38;
    let t75 = t6 * t74;
    out.mass[0][4] += t75;
    out.mass[4][0] += t75;
    let t76 = p.m * qe[4];
    let t77 = t6 * t76;
    let t78 = -t77;
    out.mass[0][5] += t78;
    out.mass[5][0] += t78;
    let t79 = p.m * t10;
    let t80 = t10 * t79;
    out.mass[1][1] += t80;
    let t81 = t10 * t70;
    out.mass[1][2] += t81;
    out.mass[2][1] += t81;
    let t82 = t10 * t72;
    out.mass[1][3] += t82;
    out.mass[3][1] += t82;
    let t83 = t10 * t74;
    out.mass[1][4] += t83;
    out.mass[4][1] += t83;
    let t84 = t10 * t76;
    let t85 = -t84;
    out.mass[1][5] += t85;
    out.mass[5][1] += t85;
    let t86 = t14 * t70;
    out.mass[2][2] += t86;
    let t87 = t14 * t72;
    out.mass[2][3] += t87;
    out.mass[3][2] += t87;
    let t88 = t14 * t74;
    out.mass[2][4] += t88;
    out.mass[4][2] += t88;
    let t89 = t14 * t76;
    let t90 = -t89;
    out.mass[2][5] += t90;
    out.mass[5][2] += t90;
    let t91 = t15 * t72;
    out.mass[3][3] += t91;
    let t92 = t15 * t74;
    out.mass[3][4] += t92;
    out.mass[4][3] += t92;
    let t93 = t15 * t76;
    let t94 = -t93;
    out.mass[3][5] += t94;
    out.mass[5][3] += t94;
    let t95 = t38 * t74;
    out.mass[4][4] += t95;
    let t96 = qe[4] * t38;
    let t97 = p.m * t22;
    let t98 = t22 * t97;
    out.mass[5][5] += t98;
    let t99 = qde[4] * t60;
    let t100 = t66 - qde[5];
    let t101 = 2.0 * t100;
    let t102 = t99 + t101;
    let t103 = qde[4] * t102;
    let t104 = qde[5] * t22;
    let t105 = qde[5] * t104;
    let t106 = t0 * p.g;
    let t107 = t105 + t106;
    let t108 = t107 - t103;
    let t109 = p.m * t108;
    let t110 = t6 * t109;
    out.rhs[0] += t110;
    let t111 = t10 * t109;
    out.rhs[1] += t111;
    let t112 = t14 * t109;
    out.rhs[2] += t112;
    let t113 = t15 * t109;
    out.rhs[3] += t113;
    let t114 = 2.0 * t66;
    let t115 = t99 + t114;
    let t116 = qde[4] * t115;
    let t117 = t107 - t116;
    let t118 = t38 * t117;
    let t119 = qde[5] * t45;
    let t120 = 2.0 * t119;
    let t121 = t118 - t120;
    let t122 = p.m * t121;
    out.rhs[4] += t122;
    let t123 = qe[4] * t115;
    let t124 = p.g * t1;
    let t125 = t22 - t96;
    let t126 = p.m * t125;
    out.mass[4][5] += t126;
    out.mass[5][4] += t126;
    let t127 = -2.0 * t104;
    let t128 = t38 * t127;
    let t129 = t123 + t128;
    let t130 = qde[4] * t129;
    let t131 = -2.0 * t119;
    let t132 = t131 - t124;
    let t133 = t22 * t132;
    let t134 = t130 + t133;
    let t135 = p.m * t134;
    out.rhs[5] += t135;
}
/// The particle's terms of `mass_matrix` on one element from `x_e` to `x_e + h_e`, added to `out` (70 operations: 17 adds, 52 multiplies, 1 divides, 0 calls).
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
    let t2 = -2.0 * t0;
    let t3 = t1 * t1;
    let t4 = t2 * t3;
    let t5 = h_e * t1;
    let t6 = s_e * t1;
    let t7 = t5 * t6;
    let t8 = -t7;
    let t9 = 1.5 - s_e;
    let t10 = s_e * s_e;
    let t11 = -2.0 * t9;
    let t12 = t10 * t11;
    let t13 = t5 * t10;
    let t14 = qe[0] * t4;
    let t15 = qe[1] * t8;
    let t16 = qe[2] * t12;
    let t17 = qe[3] * t13;
    let t18 = t14 + t16;
    let t19 = t15 + t17;
    let t20 = t18 + t19;
    let t21 = s_e / h_e;
    let t22 = 0.3333333333333333 - s_e;
    let t23 = 0.6666666666666666 - s_e;
    let t24 = qe[0] - qe[2];
    let t25 = 6.0 * t1;
    let t26 = t24 * t25;
    let t27 = t21 * t26;
    let t28 = -3.0 * qe[1];
    let t29 = t1 * t22;
    let t30 = t28 * t29;
    let t31 = s_e * qe[3];
    let t32 = 3.0 * t23;
    let t33 = t31 * t32;
    let t34 = t30 + t33;
    let t35 = t27 + t34;
    let t36 = p.m * t4;
    let t37 = t4 * t36;
    out.mass[0][0] += t37;
    let t38 = t8 * t36;
    out.mass[0][1] += t38;
    out.mass[1][0] += t38;
    let t39 = p.m * t12;
    let t40 = t4 * t39;
    out.mass[0][2] += t40;
    out.mass[2][0] += t40;
    let t41 = p.m * t13;
    let t42 = t4 * t41;
    out.mass[0][3] += t42;
    out.mass[3][0] += t42;
    let t43 = p.m * t35;
    let t44 = t4 * t43;
    out.mass[0][4] += t44;
    out.mass[4][0] += t44;
    let t45 = p.m * qe[4];
    let t46 = t4 * t45;
    let t47 = -t46;
    out.mass[0][5] += t47;
    out.mass[5][0] += t47;
    let t48 = p.m * t8;
    let t49 = t8 * t48;
    out.mass[1][1] += t49;
    let t50 = t8 * t39;
    out.mass[1][2] += t50;
    out.mass[2][1] += t50;
    let t51 = t8 * t41;
    out.mass[1][3] += t51;
    out.mass[3][1] += t51;
    let t52 = t8 * t43;
    out.mass[1][4] += t52;
    out.mass[4][1] += t52;
    let t53 = t8 * t45;
    let t54 = -t53;
    out.mass[1][5] += t54;
    out.mass[5][1] += t54;
    let t55 = t12 * t39;
    out.mass[2][2] += t55;
    let t56 = t12 * t41;
    out.mass[2][3] += t56;
    out.mass[3][2] += t56;
    let t57 = t12 * t43;
    out.mass[2][4] += t57;
    out.mass[4][2] += t57;
    let t58 = t12 * t45;
    let t59 = -t58;
    out.mass[2][5] += t59;
    out.mass[5][2] += t59;
    let t60 = t13 * t41;
    out.mass[3][3] += t60;
    let t61 = t13 * t43;
    out.mass[3][4] += t61;
    out.mass[4][3] += t61;
    let t62 = t13 * t45;
    let t63 = -t62;
    out.mass[3][5] += t63;
    out.mass[5][3] += t63;
    let t64 = t35 * t43;
    out.mass[4][4] += t64;
    let t65 = qe[4] * t35;
    let t66 = p.m * t20;
    let t67 = t20 * t66;
    out.mass[5][5] += t67;
    let t68 = t20 - t65;
    let t69 = p.m * t68;
    out.mass[4][5] += t69;
    out.mass[5][4] += t69;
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
    out[0] = t0;
    let t1 = sin(qe[5]);
    out[1] = t1;
    let t2 = qde[5] * qde[5];
    out[2] = t2;
    let t3 = t0 * p.g;
    let t4 = 1.3461538461538463 * t3;
    out[3] = t4;
    let t5 = 1.5909090909090908 * t3;
    out[4] = t5;
    let t6 = 3.888888888888889 * t3;
    out[5] = t6;
    let t7 = 2.6923076923076925 * t3;
    out[6] = t7;
    let t8 = 0.6730769230769231 * p.g;
    out[7] = t8;
}
/// The beam element's right-hand side and the entries of its mass matrix that change with the state ([`ELEMENT_MASS_CHANGING`]) on one element from `x_e` to `x_e + h_e`, written to `out`; `shared` from [`element_shared`] at the same state (93 operations: 31 adds, 62 multiplies, 0 divides, 0 calls).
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
    let t2 = 0.4074074074074074 * h_e;
    let t3 = t1 * t2;
    let t4 = qe[2] + t3;
    let t5 = 0.34615384615384615 * t4;
    let t6 = qe[0] + t5;
    let t7 = t6 * shared[2];
    let t8 = shared[3] - t7;
    let t9 = h_e * p.rho_a;
    let t10 = -0.37142857142857144 * t9;
    let t11 = t8 * t10;
    out.rhs[0] = t11;
    let t12 = 0.75 * qe[3];
    let t13 = qe[1] - t12;
    let t14 = 0.3076923076923077 * h_e;
    let t15 = t13 * t14;
    let t16 = qe[2] + t15;
    let t17 = 0.5909090909090909 * t16;
    let t18 = qe[0] + t17;
    let t19 = shared[2] * t18;
    let t20 = shared[4] - t19;
    let t21 = h_e * h_e;
    let t22 = p.rho_a * t21;
    let t23 = -0.05238095238095238 * t22;
    let t24 = t20 * t23;
    out.rhs[1] = t24;
    let t25 = 1.6923076923076923 * qe[3];
    let t26 = qe[1] - t25;
    let t27 = 0.08333333333333333 * h_e;
    let t28 = t26 * t27;
    let t29 = qe[2] + t28;
    let t30 = 2.888888888888889 * t29;
    let t31 = qe[0] + t30;
    let t32 = shared[2] * t31;
    let t33 = shared[5] - t32;
    let t34 = -0.12857142857142856 * t9;
    let t35 = t33 * t34;
    out.rhs[2] = t35;
    let t36 = 1.3333333333333333 * qe[3];
    let t37 = qe[1] - t36;
    let t38 = 0.13636363636363635 * h_e;
    let t39 = t37 * t38;
    let t40 = qe[2] + t39;
    let t41 = 1.6923076923076923 * t40;
    let t42 = qe[0] + t41;
    let t43 = shared[2] * t42;
    let t44 = shared[6] - t43;
    let t45 = 0.030952380952380953 * t22;
    let t46 = t44 * t45;
    out.rhs[3] = t46;
    let t47 = qde[0] * t6;
    let t48 = h_e * t18;
    let t49 = h_e * t42;
    let t50 = 0.34615384615384615 * t31;
    let t51 = qde[2] * t50;
    let t52 = 0.14102564102564102 * t48;
    let t53 = qde[1] * t52;
    let t54 = 0.08333333333333333 * t49;
    let t55 = qde[3] * t54;
    let t56 = t47 + t51;
    let t57 = t53 - t55;
    let t58 = t56 + t57;
    let t59 = qde[5] * t58;
    let t60 = qe[0] * shared[1];
    let t61 = qe[2] * shared[1];
    let t62 = h_e * shared[1];
    let t63 = qe[1] * t62;
    let t64 = qe[3] * t62;
    let t65 = 2.0 * x_e;
    let t66 = h_e + t65;
    let t67 = 6.0 * t66;
    let t68 = shared[0] * t67;
    let t69 = t68 - t63;
    let t70 = t64 + t69;
    let t71 = 0.16666666666666666 * t70;
    let t72 = t60 + t61;
    let t73 = t71 - t72;
    let t74 = t73 * shared[7];
    let t75 = t59 + t74;
    let t76 = -0.7428571428571429 * t9;
    let t77 = t75 * t76;
    out.rhs[5] = t77;
    let t78 = qe[0] * t6;
    let t79 = x_e * x_e;
    let t80 = qe[2] * t50;
    let t81 = qe[1] * t52;
    let t82 = qe[3] * t54;
    let t83 = t78 + t80;
    let t84 = t81 - t82;
    let t85 = t83 + t84;
    let t86 = 0.37142857142857144 * t85;
    let t87 = 0.3333333333333333 * h_e;
    let t88 = x_e + t87;
    let t89 = h_e * t88;
    let t90 = t79 + t89;
    let t91 = t86 + t90;
    let t92 = t9 * t91;
    out.mass[0] = t92;
    out.rhs[4] = 0.0;
}
/// The terms of `eval` outside the elements alone (23 operations: 5 adds, 16 multiplies, 0 divides, 2 calls), what a runtime that assembles the element kernels itself adds to theirs.
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
#[allow(unused_variables)]
pub fn eval_rest(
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
    out.mass[THETA][THETA] = t3;
    let t4 = t0 * p.g;
    let t5 = qd[THETA] * qd[THETA];
    let t6 = q[U] * t5;
    let t7 = t6 - t4;
    let t8 = p.m * t7;
    let t9 = inputs[IN_F] + t8;
    out.rhs[U] = t9;
    let t10 = p.g * t1;
    let t11 = qd[THETA] * qd[U];
    let t12 = 2.0 * t11;
    let t13 = t10 + t12;
    let t14 = p.m * q[U];
    let t15 = t13 * t14;
    let t16 = inputs[IN_TAU] - t15;
    out.rhs[THETA] = t16;
    let t17 = t2 * t5;
    let t18 = qd[U] * qd[U];
    let t19 = t17 + t18;
    let t20 = 0.5 * p.m;
    let t21 = t19 * t20;
    out.kinetic = t21;
    let t22 = t4 * t14;
    out.potential = t22;
    out.mass[U][U] = p.m;
    out.outputs[OUT_TIP_DEFLECTION] = q[Q15];
}
/// Evaluates M, K, r, T, V and the outputs at one state. Assembled over the mesh from one element kernel (212 operations: 65 adds, 144 multiplies, 1 divides, 2 calls per element, 157 operations: 45 adds, 109 multiplies, 1 divides, 2 calls for the particle on its element) and the terms outside the elements (23 operations: 5 adds, 16 multiplies, 0 divides, 2 calls).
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
    out.mass[THETA][THETA] = t3;
    let t4 = t0 * p.g;
    let t5 = qd[THETA] * qd[THETA];
    let t6 = q[U] * t5;
    let t7 = t6 - t4;
    let t8 = p.m * t7;
    let t9 = inputs[IN_F] + t8;
    out.rhs[U] = t9;
    let t10 = p.g * t1;
    let t11 = qd[THETA] * qd[U];
    let t12 = 2.0 * t11;
    let t13 = t10 + t12;
    let t14 = p.m * q[U];
    let t15 = t13 * t14;
    let t16 = inputs[IN_TAU] - t15;
    out.rhs[THETA] = t16;
    let t17 = t2 * t5;
    let t18 = qd[U] * qd[U];
    let t19 = t17 + t18;
    let t20 = 0.5 * p.m;
    let t21 = t19 * t20;
    out.kinetic = t21;
    let t22 = t4 * t14;
    out.potential = t22;
    out.mass[U][U] = p.m;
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
/// The terms of `mass_and_rhs` outside the elements alone (16 operations: 4 adds, 10 multiplies, 0 divides, 2 calls), what a runtime that assembles the element kernels itself adds to theirs.
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
#[allow(unused_variables)]
pub fn mass_and_rhs_rest(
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
    let t2 = p.m * q[U];
    let t3 = q[U] * t2;
    mass[THETA][THETA] = t3;
    let t4 = t0 * p.g;
    let t5 = q[U] * qd[THETA];
    let t6 = qd[THETA] * t5;
    let t7 = t6 - t4;
    let t8 = p.m * t7;
    let t9 = inputs[IN_F] + t8;
    rhs[U] = t9;
    let t10 = p.g * t1;
    let t11 = qd[THETA] * qd[U];
    let t12 = 2.0 * t11;
    let t13 = t10 + t12;
    let t14 = t2 * t13;
    let t15 = inputs[IN_TAU] - t14;
    rhs[THETA] = t15;
    mass[U][U] = p.m;
}
/// Evaluates M(q) and r(q, q', inputs) alone, what a time step needs besides the constant K. Assembled over the mesh from one element kernel (123 operations: 35 adds, 86 multiplies, 0 divides, 2 calls per element, 136 operations: 38 adds, 95 multiplies, 1 divides, 2 calls for the particle on its element) and the terms outside the elements (16 operations: 4 adds, 10 multiplies, 0 divides, 2 calls).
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
    let t2 = p.m * q[U];
    let t3 = q[U] * t2;
    mass[THETA][THETA] = t3;
    let t4 = t0 * p.g;
    let t5 = q[U] * qd[THETA];
    let t6 = qd[THETA] * t5;
    let t7 = t6 - t4;
    let t8 = p.m * t7;
    let t9 = inputs[IN_F] + t8;
    rhs[U] = t9;
    let t10 = p.g * t1;
    let t11 = qd[THETA] * qd[U];
    let t12 = 2.0 * t11;
    let t13 = t10 + t12;
    let t14 = t2 * t13;
    let t15 = inputs[IN_TAU] - t14;
    rhs[THETA] = t15;
    mass[U][U] = p.m;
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
/// Evaluates the mass matrix M(q) alone. Assembled over the mesh from one element kernel (57 operations: 16 adds, 41 multiplies, 0 divides, 0 calls per element, 70 operations: 17 adds, 52 multiplies, 1 divides, 0 calls for the particle on its element) and the terms outside the elements (2 operations: 0 adds, 2 multiplies, 0 divides, 0 calls).
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
pub fn mass_matrix(p: &Params, q: &[f64; N], out: &mut [[f64; N]; N]) {
    *out = [[0.0; N]; N];
    let t0 = p.m * q[U];
    let t1 = q[U] * t0;
    out[THETA][THETA] = t1;
    out[U][U] = p.m;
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
/// The element's terms of `jacobians` on one element from `x_e` to `x_e + h_e`, added to `out` (150 operations: 36 adds, 112 multiplies, 0 divides, 2 calls).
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
    let t3 = h_e * p.rho_a;
    let t4 = t2 * t3;
    let t5 = 0.37142857142857144 * t4;
    out.rhs_position[0][0] += t5;
    out.rhs_position[2][2] += t5;
    let t6 = h_e * h_e;
    let t7 = t2 * t6;
    let t8 = p.rho_a * t7;
    let t9 = 0.05238095238095238 * t8;
    out.rhs_position[0][1] += t9;
    out.rhs_position[1][0] += t9;
    let t10 = 0.12857142857142856 * t4;
    out.rhs_position[0][2] += t10;
    out.rhs_position[2][0] += t10;
    let t11 = -0.030952380952380953 * t8;
    out.rhs_position[0][3] += t11;
    out.rhs_position[3][0] += t11;
    let t12 = t0 * p.g;
    let t13 = 0.5 * t3;
    let t14 = t12 * t13;
    out.rhs_position[0][5] += t14;
    out.rhs_position[2][5] += t14;
    let t15 = t3 * t7;
    let t16 = 0.009523809523809525 * t15;
    out.rhs_position[1][1] += t16;
    out.rhs_position[3][3] += t16;
    let t17 = 0.030952380952380953 * t8;
    out.rhs_position[1][2] += t17;
    out.rhs_position[2][1] += t17;
    let t18 = -0.007142857142857143 * t15;
    out.rhs_position[1][3] += t18;
    out.rhs_position[3][1] += t18;
    let t19 = p.rho_a * t6;
    let t20 = t12 * t19;
    let t21 = 0.08333333333333333 * t20;
    out.rhs_position[1][5] += t21;
    let t22 = -0.05238095238095238 * t8;
    out.rhs_position[2][3] += t22;
    out.rhs_position[3][2] += t22;
    let t23 = -0.08333333333333333 * t20;
    out.rhs_position[3][5] += t23;
    let t24 = 0.5909090909090909 * qde[3];
    let t25 = qde[1] - t24;
    let t26 = 0.4074074074074074 * h_e;
    let t27 = t25 * t26;
    let t28 = qde[2] + t27;
    let t29 = 0.34615384615384615 * t28;
    let t30 = qde[0] + t29;
    let t31 = qde[5] * t30;
    let t32 = 0.6730769230769231 * t12;
    let t33 = t31 - t32;
    let t34 = -0.7428571428571429 * t3;
    let t35 = t33 * t34;
    out.rhs_position[5][0] += t35;
    let t36 = 0.75 * qde[3];
    let t37 = qde[1] - t36;
    let t38 = 0.3076923076923077 * h_e;
    let t39 = t37 * t38;
    let t40 = qde[2] + t39;
    let t41 = 0.5909090909090909 * t40;
    let t42 = qde[0] + t41;
    let t43 = qde[5] * t42;
    let t44 = 0.7954545454545454 * t12;
    let t45 = t43 - t44;
    let t46 = -0.10476190476190476 * p.rho_a;
    let t47 = t6 * t46;
    let t48 = t45 * t47;
    out.rhs_position[5][1] += t48;
    let t49 = 1.6923076923076923 * qde[3];
    let t50 = qde[1] - t49;
    let t51 = 0.08333333333333333 * h_e;
    let t52 = t50 * t51;
    let t53 = qde[2] + t52;
    let t54 = 2.888888888888889 * t53;
    let t55 = qde[0] + t54;
    let t56 = qde[5] * t55;
    let t57 = 1.9444444444444444 * t12;
    let t58 = t56 - t57;
    let t59 = -0.2571428571428571 * t3;
    let t60 = t58 * t59;
    out.rhs_position[5][2] += t60;
    let t61 = 1.3333333333333333 * qde[3];
    let t62 = qde[1] - t61;
    let t63 = 0.13636363636363635 * h_e;
    let t64 = t62 * t63;
    let t65 = qde[2] + t64;
    let t66 = 1.6923076923076923 * t65;
    let t67 = qde[0] + t66;
    let t68 = qde[5] * t67;
    let t69 = 1.3461538461538463 * t12;
    let t70 = t68 - t69;
    let t71 = 0.06190476190476191 * p.rho_a;
    let t72 = t6 * t71;
    let t73 = t70 * t72;
    out.rhs_position[5][3] += t73;
    let t74 = t1 * qe[0];
    let t75 = t1 * qe[2];
    let t76 = h_e * t1;
    let t77 = qe[1] * t76;
    let t78 = qe[3] * t76;
    let t79 = 2.0 * x_e;
    let t80 = h_e + t79;
    let t81 = 6.0 * t80;
    let t82 = t0 * t81;
    let t83 = t77 + t82;
    let t84 = t83 - t78;
    let t85 = 0.16666666666666666 * t84;
    let t86 = t74 + t75;
    let t87 = t85 + t86;
    let t88 = p.g * t13;
    let t89 = t87 * t88;
    out.rhs_position[5][5] += t89;
    let t90 = 0.5909090909090909 * qe[3];
    let t91 = qe[1] - t90;
    let t92 = t26 * t91;
    let t93 = qe[2] + t92;
    let t94 = 0.34615384615384615 * t93;
    let t95 = qe[0] + t94;
    let t96 = qde[5] * t3;
    let t97 = t95 * t96;
    let t98 = 0.7428571428571429 * t97;
    out.rhs_velocity[0][5] += t98;
    let t99 = 0.75 * qe[3];
    let t100 = qe[1] - t99;
    let t101 = t38 * t100;
    let t102 = qe[2] + t101;
    let t103 = 0.5909090909090909 * t102;
    let t104 = qe[0] + t103;
    let t105 = qde[5] * t6;
    let t106 = p.rho_a * t104;
    let t107 = t105 * t106;
    let t108 = 0.10476190476190476 * t107;
    out.rhs_velocity[1][5] += t108;
    let t109 = 1.6923076923076923 * qe[3];
    let t110 = qe[1] - t109;
    let t111 = t51 * t110;
    let t112 = qe[2] + t111;
    let t113 = 2.888888888888889 * t112;
    let t114 = qe[0] + t113;
    let t115 = t96 * t114;
    let t116 = 0.2571428571428571 * t115;
    out.rhs_velocity[2][5] += t116;
    let t117 = 1.3333333333333333 * qe[3];
    let t118 = qe[1] - t117;
    let t119 = t63 * t118;
    let t120 = qe[2] + t119;
    let t121 = 1.6923076923076923 * t120;
    let t122 = qe[0] + t121;
    let t123 = p.rho_a * t122;
    let t124 = t105 * t123;
    let t125 = -0.06190476190476191 * t124;
    out.rhs_velocity[3][5] += t125;
    let t126 = -0.7428571428571429 * t97;
    out.rhs_velocity[5][0] += t126;
    let t127 = -0.10476190476190476 * t107;
    out.rhs_velocity[5][1] += t127;
    let t128 = -0.2571428571428571 * t115;
    out.rhs_velocity[5][2] += t128;
    let t129 = 0.06190476190476191 * t124;
    out.rhs_velocity[5][3] += t129;
    let t130 = qde[0] * t95;
    let t131 = qde[2] * t114;
    let t132 = qde[1] * t104;
    let t133 = t24 * t122;
    let t134 = t132 - t133;
    let t135 = t26 * t134;
    let t136 = t131 + t135;
    let t137 = 0.34615384615384615 * t136;
    let t138 = t130 + t137;
    let t139 = t34 * t138;
    out.rhs_velocity[5][5] += t139;
    let t140 = qdde[5] * t3;
    let t141 = 0.7428571428571429 * t140;
    let t142 = t95 * t141;
    out.mass_position[5][0] += t142;
    let t143 = qdde[5] * t6;
    let t144 = 0.10476190476190476 * t143;
    let t145 = t106 * t144;
    out.mass_position[5][1] += t145;
    let t146 = 0.2571428571428571 * t140;
    let t147 = t114 * t146;
    out.mass_position[5][2] += t147;
    let t148 = -0.06190476190476191 * t143;
    let t149 = t123 * t148;
    out.mass_position[5][3] += t149;
}
/// The particle's terms of `jacobians` on one element from `x_e` to `x_e + h_e`, added to `out` (469 operations: 142 adds, 324 multiplies, 1 divides, 2 calls).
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
    let t4 = -2.0 * t2;
    let t5 = t3 * t3;
    let t6 = t4 * t5;
    let t7 = s_e * t3;
    let t8 = h_e * t3;
    let t9 = t7 * t8;
    let t10 = -t9;
    let t11 = 1.5 - s_e;
    let t12 = s_e * s_e;
    let t13 = -2.0 * t11;
    let t14 = t12 * t13;
    let t15 = t8 * t12;
    let t16 = qe[0] * t6;
    let t17 = qe[1] * t10;
    let t18 = qe[2] * t14;
    let t19 = qe[3] * t15;
    let t20 = t16 + t18;
    let t21 = t17 + t19;
    let t22 = t20 + t21;
    let t23 = 1.0 / h_e;
    let t24 = 6.0 * t23;
    let t25 = t7 * t24;
    let t26 = 0.3333333333333333 - s_e;
    let t27 = -3.0 * t3;
    let t28 = t26 * t27;
    let t29 = 0.6666666666666666 - s_e;
    let t30 = 3.0 * s_e;
    let t31 = t29 * t30;
    let t32 = qe[0] - qe[2];
    let t33 = t25 * t32;
    let t34 = qe[1] * t28;
    let t35 = qe[3] * t31;
    let t36 = t34 + t35;
    let t37 = t33 + t36;
    let t38 = qde[0] * t6;
    let t39 = qde[1] * t10;
    let t40 = qde[2] * t14;
    let t41 = qde[3] * t15;
    let t42 = t38 + t40;
    let t43 = t39 + t41;
    let t44 = t42 + t43;
    let t45 = 0.5 - s_e;
    let t46 = 12.0 * t45;
    let t47 = t23 * t46;
    let t48 = t23 * t47;
    let t49 = t24 * t29;
    let t50 = t24 * t26;
    let t51 = t32 * t48;
    let t52 = qe[1] * t49;
    let t53 = qe[3] * t50;
    let t54 = t51 + t52;
    let t55 = t53 + t54;
    let t56 = qde[0] - qde[2];
    let t57 = t25 * t56;
    let t58 = qde[1] * t28;
    let t59 = qde[3] * t31;
    let t60 = t58 + t59;
    let t61 = t57 + t60;
    let t62 = t48 * t56;
    let t63 = qde[1] * t49;
    let t64 = qde[3] * t50;
    let t65 = t62 + t63;
    let t66 = t64 + t65;
    let t67 = qde[4] * qde[4];
    let t68 = t48 * t67;
    let t69 = qde[5] * qde[5];
    let t70 = t6 * t69;
    let t71 = t70 - t68;
    let t72 = p.m * t71;
    let t73 = t6 * t72;
    out.rhs_position[0][0] += t73;
    let t74 = t49 * t67;
    let t75 = t10 * t69;
    let t76 = t75 - t74;
    let t77 = p.m * t76;
    let t78 = t6 * t77;
    out.rhs_position[0][1] += t78;
    let t79 = t14 * t69;
    let t80 = t68 + t79;
    let t81 = p.m * t80;
    let t82 = t6 * t81;
    out.rhs_position[0][2] += t82;
    let t83 = t50 * t67;
    let t84 = t15 * t69;
    let t85 = t84 - t83;
    let t86 = p.m * t85;
    let t87 = t6 * t86;
    out.rhs_position[0][3] += t87;
    let t88 = t23 * t32;
    let t89 = qe[1] + qe[3];
    let t90 = 0.5 * t89;
    let t91 = t88 + t90;
    let t92 = qde[4] * t23;
    let t93 = t92 * t92;
    let t94 = t91 * t93;
    let t95 = qde[4] * t66;
    let t96 = 0.5 * t69;
    let t97 = t37 * t96;
    let t98 = t95 - t97;
    let t99 = 0.16666666666666666 * t98;
    let t100 = t94 - t99;
    let t101 = t6 * t100;
    let t102 = qde[4] * t55;
    let t103 = qde[5] - t61;
    let t104 = 2.0 * t103;
    let t105 = t102 - t104;
    let t106 = qde[4] * t105;
    let t107 = t22 * t69;
    let t108 = t0 * p.g;
    let t109 = t107 + t108;
    let t110 = t109 - t106;
    let t111 = 0.08333333333333333 * t25;
    let t112 = t110 * t111;
    let t113 = t101 + t112;
    let t114 = 12.0 * p.m;
    let t115 = t113 * t114;
    out.rhs_position[0][4] += t115;
    let t116 = p.g * t1;
    let t117 = p.m * t116;
    let t118 = t6 * t117;
    let t119 = -t118;
    out.rhs_position[0][5] += t119;
    let t120 = t10 * t72;
    out.rhs_position[1][0] += t120;
    let t121 = t10 * t77;
    out.rhs_position[1][1] += t121;
    let t122 = t10 * t81;
    out.rhs_position[1][2] += t122;
    let t123 = t10 * t86;
    out.rhs_position[1][3] += t123;
    let t124 = t28 * t110;
    let t125 = t10 * t117;
    let t126 = -t125;
    out.rhs_position[1][5] += t126;
    let t127 = t14 * t72;
    out.rhs_position[2][0] += t127;
    let t128 = t14 * t77;
    out.rhs_position[2][1] += t128;
    let t129 = t14 * t81;
    out.rhs_position[2][2] += t129;
    let t130 = t14 * t86;
    out.rhs_position[2][3] += t130;
    let t131 = t14 * t100;
    let t132 = t131 - t112;
    let t133 = t114 * t132;
    out.rhs_position[2][4] += t133;
    let t134 = t14 * t117;
    let t135 = -t134;
    out.rhs_position[2][5] += t135;
    let t136 = t15 * t72;
    out.rhs_position[3][0] += t136;
    let t137 = t15 * t77;
    out.rhs_position[3][1] += t137;
    let t138 = t15 * t81;
    out.rhs_position[3][2] += t138;
    let t139 = t15 * t86;
    out.rhs_position[3][3] += t139;
    let t140 = t31 * t110;
    let t141 = t15 * t117;
    let t142 = -t141;
    out.rhs_position[3][5] += t142;
    let t143 = 2.0 * t61;
    let t144 = t102 + t143;
    let t145 = qde[4] * t144;
    let t146 = t145 - t109;
    let t147 = t25 * t146;
    let t148 = t37 * t71;
    let t149 = t148 - t147;
    let t150 = p.m * t149;
    out.rhs_position[4][0] += t150;
    let t151 = t28 * t146;
    let t152 = t37 * t76;
    let t153 = t152 - t151;
    let t154 = p.m * t153;
    out.rhs_position[4][1] += t154;
    let t155 = t37 * t80;
    let t156 = t147 + t155;
    let t157 = p.m * t156;
    out.rhs_position[4][2] += t157;
    let t158 = t31 * t146;
    let t159 = t37 * t85;
    let t160 = t159 - t158;
    let t161 = p.m * t160;
    out.rhs_position[4][3] += t161;
    let t162 = t55 * t146;
    let t163 = t37 * t116;
    let t164 = p.m * t163;
    let t165 = -t164;
    out.rhs_position[4][5] += t165;
    let t166 = t6 * t37;
    let t167 = t22 * t25;
    let t168 = t166 + t167;
    let t169 = qde[5] * t168;
    let t170 = qde[4] * qe[4];
    let t171 = 0.5 * t170;
    let t172 = t48 * t171;
    let t173 = t169 - t172;
    let t174 = qde[4] * t173;
    let t175 = qde[5] * t44;
    let t176 = 0.5 * t116;
    let t177 = t175 + t176;
    let t178 = t6 * t177;
    let t179 = t174 + t178;
    let t180 = -2.0 * p.m;
    let t181 = t179 * t180;
    out.rhs_position[5][0] += t181;
    let t182 = t10 * t37;
    let t183 = t22 * t28;
    let t184 = t182 + t183;
    let t185 = qde[5] * t184;
    let t186 = t49 * t171;
    let t187 = t185 - t186;
    let t188 = qde[4] * t187;
    let t189 = t10 * t177;
    let t190 = t188 + t189;
    let t191 = t180 * t190;
    out.rhs_position[5][1] += t191;
    let t192 = t14 * t37;
    let t193 = t192 - t167;
    let t194 = qde[5] * t193;
    let t195 = t172 + t194;
    let t196 = qde[4] * t195;
    let t197 = t14 * t177;
    let t198 = t196 + t197;
    let t199 = t180 * t198;
    out.rhs_position[5][2] += t199;
    let t200 = t15 * t37;
    let t201 = t22 * t31;
    let t202 = t200 + t201;
    let t203 = qde[5] * t202;
    let t204 = t50 * t171;
    let t205 = t203 - t204;
    let t206 = qde[4] * t205;
    let t207 = t15 * t177;
    let t208 = t206 + t207;
    let t209 = t180 * t208;
    out.rhs_position[5][3] += t209;
    let t210 = t37 * t37;
    let t211 = t22 * t55;
    let t212 = t210 + t211;
    let t213 = qde[5] * t212;
    let t214 = qe[4] * t66;
    let t215 = t37 * t44;
    let t216 = t22 * t61;
    let t217 = t215 + t216;
    let t218 = qde[5] * t217;
    let t219 = 0.5 * t163;
    let t220 = p.m * t22;
    let t221 = t108 * t220;
    let t222 = -t221;
    out.rhs_position[5][5] += t222;
    let t223 = qde[4] * p.m;
    let t224 = t25 * t223;
    let t225 = t6 * t224;
    let t226 = -2.0 * t225;
    out.rhs_velocity[0][0] += t226;
    let t227 = t28 * t223;
    let t228 = -2.0 * t227;
    let t229 = t6 * t228;
    out.rhs_velocity[0][1] += t229;
    let t230 = 2.0 * t225;
    out.rhs_velocity[0][2] += t230;
    let t231 = t31 * t223;
    let t232 = -2.0 * t231;
    let t233 = t6 * t232;
    out.rhs_velocity[0][3] += t233;
    let t234 = t102 - t103;
    let t235 = p.m * t234;
    let t236 = -2.0 * t235;
    let t237 = t6 * t236;
    out.rhs_velocity[0][4] += t237;
    let t238 = qde[5] * t22;
    let t239 = qde[4] + t238;
    let t240 = p.m * t239;
    let t241 = 2.0 * t240;
    let t242 = t6 * t241;
    out.rhs_velocity[0][5] += t242;
    let t243 = t10 * t224;
    let t244 = -2.0 * t243;
    out.rhs_velocity[1][0] += t244;
    let t245 = t10 * t228;
    out.rhs_velocity[1][1] += t245;
    let t246 = 2.0 * t243;
    out.rhs_velocity[1][2] += t246;
    let t247 = t10 * t232;
    out.rhs_velocity[1][3] += t247;
    let t248 = t10 * t236;
    out.rhs_velocity[1][4] += t248;
    let t249 = t10 * t241;
    out.rhs_velocity[1][5] += t249;
    let t250 = t14 * t224;
    let t251 = -2.0 * t250;
    out.rhs_velocity[2][0] += t251;
    let t252 = t14 * t228;
    out.rhs_velocity[2][1] += t252;
    let t253 = 2.0 * t250;
    out.rhs_velocity[2][2] += t253;
    let t254 = t14 * t232;
    out.rhs_velocity[2][3] += t254;
    let t255 = t14 * t236;
    out.rhs_velocity[2][4] += t255;
    let t256 = t14 * t241;
    out.rhs_velocity[2][5] += t256;
    let t257 = t15 * t224;
    let t258 = -2.0 * t257;
    out.rhs_velocity[3][0] += t258;
    let t259 = t15 * t228;
    out.rhs_velocity[3][1] += t259;
    let t260 = 2.0 * t257;
    out.rhs_velocity[3][2] += t260;
    let t261 = t15 * t232;
    out.rhs_velocity[3][3] += t261;
    let t262 = t15 * t236;
    out.rhs_velocity[3][4] += t262;
    let t263 = t15 * t241;
    out.rhs_velocity[3][5] += t263;
    let t264 = qde[4] * t37;
    let t265 = t25 * t264;
    let t266 = qde[5] * t6;
    let t267 = t265 + t266;
    let t268 = t180 * t267;
    out.rhs_velocity[4][0] += t268;
    let t269 = t28 * t264;
    let t270 = qde[5] * t10;
    let t271 = t269 + t270;
    let t272 = t180 * t271;
    out.rhs_velocity[4][1] += t272;
    let t273 = qde[5] * t14;
    let t274 = t273 - t265;
    let t275 = t180 * t274;
    out.rhs_velocity[4][2] += t275;
    let t276 = t31 * t264;
    let t277 = qde[5] * t15;
    let t278 = t276 + t277;
    let t279 = t180 * t278;
    out.rhs_velocity[4][3] += t279;
    let t280 = t61 + t102;
    let t281 = t37 * t180;
    let t282 = t280 * t281;
    out.rhs_velocity[4][4] += t282;
    let t283 = t37 * t238;
    let t284 = t283 - t44;
    let t285 = 2.0 * p.m;
    let t286 = t284 * t285;
    out.rhs_velocity[4][5] += t286;
    let t287 = qe[4] * t25;
    let t288 = qde[4] * t287;
    let t289 = t6 * t238;
    let t290 = t289 - t288;
    let t291 = t180 * t290;
    out.rhs_velocity[5][0] += t291;
    let t292 = qe[4] * t28;
    let t293 = qde[4] * t292;
    let t294 = t10 * t238;
    let t295 = t294 - t293;
    let t296 = t180 * t295;
    out.rhs_velocity[5][1] += t296;
    let t297 = t14 * t238;
    let t298 = t288 + t297;
    let t299 = t180 * t298;
    out.rhs_velocity[5][2] += t299;
    let t300 = qe[4] * t31;
    let t301 = qde[4] * t300;
    let t302 = t15 * t238;
    let t303 = t302 - t301;
    let t304 = t180 * t303;
    out.rhs_velocity[5][3] += t304;
    let t305 = qe[4] * t280;
    let t306 = t305 - t283;
    let t307 = t285 * t306;
    out.rhs_velocity[5][4] += t307;
    let t308 = t44 + t264;
    let t309 = t22 * t180;
    let t310 = t308 * t309;
    out.rhs_velocity[5][5] += t310;
    let t311 = p.m * qdde[4];
    let t312 = t25 * t311;
    let t313 = t6 * t312;
    out.mass_position[0][0] += t313;
    let t314 = t28 * t311;
    let t315 = t6 * t314;
    out.mass_position[0][1] += t315;
    let t316 = -t313;
    out.mass_position[0][2] += t316;
    let t317 = t31 * t311;
    let t318 = t6 * t317;
    out.mass_position[0][3] += t318;
    let t319 = t6 - t14;
    let t320 = qdde[2] * t319;
    let t321 = qdde[4] * t37;
    let t322 = qdde[0] * t6;
    let t323 = qdde[1] * t10;
    let t324 = qdde[3] * t15;
    let t325 = qe[4] * qdde[5];
    let t326 = t324 - t325;
    let t327 = t323 + t326;
    let t328 = 0.5 * t327;
    let t329 = t322 + t328;
    let t330 = 2.0 * t329;
    let t331 = t330 - t320;
    let t332 = t321 + t331;
    let t333 = t25 * t332;
    let t334 = qdde[4] * t55;
    let t335 = qdde[1] * t28;
    let t336 = qdde[3] * t31;
    let t337 = t336 - qdde[5];
    let t338 = t334 + t335;
    let t339 = t337 + t338;
    let t340 = t6 * t339;
    let t341 = t333 + t340;
    let t342 = p.m * t341;
    out.mass_position[0][4] += t342;
    let t343 = t10 * t312;
    out.mass_position[1][0] += t343;
    let t344 = t10 * t314;
    out.mass_position[1][1] += t344;
    let t345 = -t343;
    out.mass_position[1][2] += t345;
    let t346 = t10 * t317;
    out.mass_position[1][3] += t346;
    let t347 = qdde[0] - qdde[2];
    let t348 = t25 * t347;
    let t349 = qdde[2] * t14;
    let t350 = t322 + t349;
    let t351 = t321 + t350;
    let t352 = t326 + t351;
    let t353 = t28 * t352;
    let t354 = t14 * t312;
    out.mass_position[2][0] += t354;
    let t355 = t14 * t314;
    out.mass_position[2][1] += t355;
    let t356 = -t354;
    out.mass_position[2][2] += t356;
    let t357 = t14 * t317;
    out.mass_position[2][3] += t357;
    let t358 = qdde[0] * t319;
    let t359 = t328 + t349;
    let t360 = t14 * t339;
    let t361 = t15 * t312;
    out.mass_position[3][0] += t361;
    let t362 = t15 * t314;
    out.mass_position[3][1] += t362;
    let t363 = -t361;
    out.mass_position[3][2] += t363;
    let t364 = t15 * t317;
    out.mass_position[3][3] += t364;
    let t365 = t323 - t325;
    let t366 = t351 + t365;
    let t367 = t31 * t366;
    let t368 = t327 + t350;
    let t369 = 0.5 * t368;
    let t370 = t321 + t369;
    let t371 = t25 * t370;
    let t372 = qdde[5] * t6;
    let t373 = qdde[5] * t10;
    let t374 = qdde[5] * t14;
    let t375 = qdde[5] * t15;
    let t376 = t335 + t336;
    let t377 = t348 + t376;
    let t378 = t37 * t377;
    let t379 = t6 - t287;
    let t380 = qdde[4] * t379;
    let t381 = qdde[5] * t22;
    let t382 = 2.0 * t381;
    let t383 = t6 * t382;
    let t384 = t380 + t383;
    let t385 = p.m * t384;
    out.mass_position[5][0] += t385;
    let t386 = t10 - t292;
    let t387 = qdde[4] * t386;
    let t388 = t10 * t382;
    let t389 = t387 + t388;
    let t390 = p.m * t389;
    out.mass_position[5][1] += t390;
    let t391 = t14 + t287;
    let t392 = qdde[4] * t391;
    let t393 = t14 * t382;
    let t394 = t392 + t393;
    let t395 = p.m * t394;
    out.mass_position[5][2] += t395;
    let t396 = t15 - t300;
    let t397 = qdde[4] * t396;
    let t398 = t15 * t382;
    let t399 = t397 + t398;
    let t400 = p.m * t399;
    out.mass_position[5][3] += t400;
    let t401 = t334 + t377;
    let t402 = qe[4] * t401;
    let t403 = t37 * t382;
    let t404 = 12.0 * t100;
    let t405 = t10 * t404;
    let t406 = t124 + t405;
    let t407 = p.m * t406;
    out.rhs_position[1][4] += t407;
    let t408 = t15 * t404;
    let t409 = t140 + t408;
    let t410 = p.m * t409;
    out.rhs_position[3][4] += t410;
    let t411 = t37 * t404;
    let t412 = -2.0 * qde[5];
    let t413 = t61 * t412;
    let t414 = t413 - t162;
    let t415 = t411 + t414;
    let t416 = p.m * t415;
    out.rhs_position[4][4] += t416;
    let t417 = 6.0 * qe[4];
    let t418 = t94 * t417;
    let t419 = 0.5 * t102;
    let t420 = t61 + t214;
    let t421 = t419 + t420;
    let t422 = t421 - t213;
    let t423 = qde[4] * t422;
    let t424 = t219 + t418;
    let t425 = t218 + t424;
    let t426 = t425 - t423;
    let t427 = t180 * t426;
    out.rhs_position[5][4] += t427;
    let t428 = 2.0 * t335;
    let t429 = t337 + t428;
    let t430 = t348 + t429;
    let t431 = t334 + t430;
    let t432 = t10 * t431;
    let t433 = t353 + t432;
    let t434 = p.m * t433;
    out.mass_position[1][4] += t434;
    let t435 = -2.0 * t359;
    let t436 = t435 - t358;
    let t437 = t436 - t321;
    let t438 = t25 * t437;
    let t439 = t360 + t438;
    let t440 = p.m * t439;
    out.mass_position[2][4] += t440;
    let t441 = 2.0 * t336;
    let t442 = t441 - qdde[5];
    let t443 = t348 + t442;
    let t444 = t338 + t443;
    let t445 = t15 * t444;
    let t446 = t367 + t445;
    let t447 = p.m * t446;
    out.mass_position[3][4] += t447;
    let t448 = 2.0 * t371;
    let t449 = t372 + t448;
    let t450 = p.m * t449;
    out.mass_position[4][0] += t450;
    let t451 = 2.0 * t370;
    let t452 = t28 * t451;
    let t453 = t373 + t452;
    let t454 = p.m * t453;
    out.mass_position[4][1] += t454;
    let t455 = -2.0 * t371;
    let t456 = t374 + t455;
    let t457 = p.m * t456;
    out.mass_position[4][2] += t457;
    let t458 = t31 * t451;
    let t459 = t375 + t458;
    let t460 = p.m * t459;
    out.mass_position[4][3] += t460;
    let t461 = t55 * t451;
    let t462 = t378 + t461;
    let t463 = p.m * t462;
    out.mass_position[4][4] += t463;
    let t464 = t323 + t324;
    let t465 = t350 + t464;
    let t466 = t403 - t465;
    let t467 = t466 - t402;
    let t468 = p.m * t467;
    out.mass_position[5][4] += t468;
}
/// The derivatives of the terms outside the elements alone (20 operations: 2 adds, 16 multiplies, 0 divides, 2 calls), what a runtime that assembles the element kernels itself adds to theirs.
#[allow(clippy::approx_constant, clippy::excessive_precision, clippy::too_many_lines)]
#[allow(unused_variables)]
pub fn jacobians_rest(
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
    let t3 = p.m * t2;
    out.rhs_position[U][U] = t3;
    let t4 = t0 * p.g;
    let t5 = p.m * t4;
    let t6 = -t5;
    out.rhs_position[U][THETA] = t6;
    let t7 = p.m * q[U];
    let t8 = p.g * t7;
    let t9 = t1 * t8;
    out.rhs_position[THETA][THETA] = t9;
    let t10 = qd[THETA] * t7;
    let t11 = 2.0 * t10;
    out.rhs_velocity[U][THETA] = t11;
    let t12 = -2.0 * t10;
    out.rhs_velocity[THETA][U] = t12;
    let t13 = -2.0 * qd[U];
    let t14 = t7 * t13;
    out.rhs_velocity[THETA][THETA] = t14;
    let t15 = 2.0 * qdd[THETA];
    let t16 = t7 * t15;
    out.mass_position[THETA][U] = t16;
    let t17 = qd[THETA] * t13;
    let t18 = t17 - t4;
    let t19 = p.m * t18;
    out.rhs_position[THETA][U] = t19;
    out.rhs_input[U][IN_F] = 1.0;
    out.rhs_input[THETA][IN_TAU] = 1.0;
}
/// Evaluates the exact derivatives `dr/dq`, `dr/dq'`, `dr/du` and `(dM/dq) qdd` at one state and acceleration `qdd`, what Newton's method and linearization need. Assembled over the mesh from one element kernel (150 operations: 36 adds, 112 multiplies, 0 divides, 2 calls per element, 469 operations: 142 adds, 324 multiplies, 1 divides, 2 calls for the particle on its element) and the derivatives of the terms outside the elements (20 operations: 2 adds, 16 multiplies, 0 divides, 2 calls).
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
    let t3 = p.m * t2;
    out.rhs_position[U][U] = t3;
    let t4 = t0 * p.g;
    let t5 = p.m * t4;
    let t6 = -t5;
    out.rhs_position[U][THETA] = t6;
    let t7 = p.m * q[U];
    let t8 = p.g * t7;
    let t9 = t1 * t8;
    out.rhs_position[THETA][THETA] = t9;
    let t10 = qd[THETA] * t7;
    let t11 = 2.0 * t10;
    out.rhs_velocity[U][THETA] = t11;
    let t12 = -2.0 * t10;
    out.rhs_velocity[THETA][U] = t12;
    let t13 = -2.0 * qd[U];
    let t14 = t7 * t13;
    out.rhs_velocity[THETA][THETA] = t14;
    let t15 = 2.0 * qdd[THETA];
    let t16 = t7 * t15;
    out.mass_position[THETA][U] = t16;
    let t17 = qd[THETA] * t13;
    let t18 = t17 - t4;
    let t19 = p.m * t18;
    out.rhs_position[THETA][U] = t19;
    out.rhs_input[U][IN_F] = 1.0;
    out.rhs_input[THETA][IN_TAU] = 1.0;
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
    out[0] += t4;
    let t5 = qe[0] * t1;
    let t6 = t0 * x_e;
    let t7 = t5 + t6;
    out[1] += t7;
    let t8 = qe[1] - qe[3];
    let t9 = h_e * t8;
    let t10 = qe[0] + qe[2];
    let t11 = 4.0 * t10;
    let t12 = t9 + t11;
    let t13 = 0.5 * h_e;
    let t14 = x_e + t13;
    let t15 = t1 * t14;
    let t16 = t0 * t14;
    let t17 = x_e + h_e;
    let t18 = t1 * t17;
    let t19 = t0 * qe[2];
    let t20 = t18 - t19;
    out[4] += t20;
    let t21 = t0 * t17;
    let t22 = t1 * qe[2];
    let t23 = t21 + t22;
    out[5] += t23;
    let t24 = -0.125 * t12;
    let t25 = t0 * t24;
    let t26 = t15 + t25;
    out[2] += t26;
    let t27 = 0.125 * t12;
    let t28 = t1 * t27;
    let t29 = t16 + t28;
    out[3] += t29;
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
    let t3 = qe[1] * t2;
    let t4 = 1.0 - s_e;
    let t5 = qe[3] * t4;
    let t6 = t3 + t5;
    let t7 = h_e * t6;
    let t8 = 1.5 - s_e;
    let t9 = qe[0] * t8;
    let t10 = qe[2] * t8;
    let t11 = t10 - t9;
    let t12 = 2.0 * t11;
    let t13 = t12 - t7;
    let t14 = s_e * t13;
    let t15 = qe[1] * h_e;
    let t16 = t14 + t15;
    let t17 = s_e * t16;
    let t18 = qe[0] + t17;
    let t19 = t0 * t18;
    let t20 = t1 * qe[4];
    let t21 = t20 - t19;
    out[0] += t21;
    let t22 = t1 * t18;
    let t23 = t0 * qe[4];
    let t24 = t22 + t23;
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
    type Prepared = ();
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
    fn prepare(_: &Params) {}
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
/// Adds one element's terms in the module's form to the interface's.
fn add_terms(t: &ElementTerms, out: &mut ::flexlink_kernel_api::ElementTerms<NE>) {
    for i in 0..NE {
        for j in 0..NE {
            out.mass[i][j] += t.mass[i][j];
            out.stiffness[i][j] += t.stiffness[i][j];
        }
        out.rhs[i] += t.rhs[i];
    }
    out.kinetic += t.kinetic;
    out.potential += t.potential;
}
impl ::flexlink_kernel_api::MeshKernel<N, NE> for Kernel {
    const LAYOUT: ::flexlink_kernel_api::MeshLayout = ::flexlink_kernel_api::MeshLayout {
        elements: ELEMENTS,
        field_start: FIELD_START,
        others: &ELEMENT_OTHERS,
        selecting: ::core::option::Option::Some(4usize),
    };
    const REST_READS_FIELD: bool = false;
    const ELEMENT_MASS_CHANGING: &'static [(usize, usize)] = &ELEMENT_MASS_CHANGING;
    const ELEMENT_SHARED: usize = ELEMENT_SHARED;
    fn element_shared(p: &Params, qe: &[f64; NE], qde: &[f64; NE], out: &mut [f64]) {
        let mut o = [0.0; ELEMENT_SHARED];
        element_shared(p, qe, qde, &mut o);
        for (a, b) in out.iter_mut().zip(&o) {
            *a = *b;
        }
    }
    fn rhs_and_changing_mass_element(
        p: &Params,
        x_e: f64,
        h_e: f64,
        (qe, qde): (&[f64; NE], &[f64; NE]),
        shared: &[f64],
        rhs: &mut [f64; NE],
        mass: &mut [f64],
    ) {
        let mut s = [0.0; ELEMENT_SHARED];
        for (a, b) in s.iter_mut().zip(shared) {
            *a = *b;
        }
        let mut c = ElementChange::ZERO;
        rhs_and_changing_mass_element(p, x_e, h_e, qe, qde, &s, &mut c);
        *rhs = c.rhs;
        for (a, b) in mass.iter_mut().zip(&c.mass) {
            *a = *b;
        }
    }
    fn mesh_span(p: &Params) -> (f64, f64) {
        let nodes = mesh_nodes(p);
        (nodes[0], nodes[ELEMENTS] - nodes[0])
    }
    fn eval_element(
        p: &Params,
        x_e: f64,
        h_e: f64,
        qe: &[f64; NE],
        qde: &[f64; NE],
        out: &mut ::flexlink_kernel_api::ElementTerms<NE>,
    ) {
        let mut t = ElementTerms::ZERO;
        eval_element(p, x_e, h_e, qe, qde, &mut t);
        out.mass = t.mass;
        out.stiffness = t.stiffness;
        out.rhs = t.rhs;
        out.kinetic = t.kinetic;
        out.potential = t.potential;
    }
    fn mass_and_rhs_element(
        p: &Params,
        x_e: f64,
        h_e: f64,
        qe: &[f64; NE],
        qde: &[f64; NE],
        out: &mut ::flexlink_kernel_api::ElementTerms<NE>,
    ) {
        let mut t = ElementTerms::ZERO;
        mass_and_rhs_element(p, x_e, h_e, qe, qde, &mut t);
        out.mass = t.mass;
        out.rhs = t.rhs;
    }
    fn jacobians_element(
        p: &Params,
        x_e: f64,
        h_e: f64,
        (qe, qde, qdde): (&[f64; NE], &[f64; NE], &[f64; NE]),
        out: &mut ::flexlink_kernel_api::ElementJacobians<NE>,
    ) {
        let mut t = ElementJacobians::ZERO;
        jacobians_element(p, x_e, h_e, qe, qde, qdde, &mut t);
        out.rhs_position = t.rhs_position;
        out.rhs_velocity = t.rhs_velocity;
        out.mass_position = t.mass_position;
    }
    fn eval_particle(
        p: &Params,
        x_e: f64,
        h_e: f64,
        qe: &[f64; NE],
        qde: &[f64; NE],
        out: &mut ::flexlink_kernel_api::ElementTerms<NE>,
    ) {
        let mut t = ElementTerms::ZERO;
        eval_particle(p, x_e, h_e, qe, qde, &mut t);
        add_terms(&t, out);
    }
    fn mass_and_rhs_particle(
        p: &Params,
        x_e: f64,
        h_e: f64,
        qe: &[f64; NE],
        qde: &[f64; NE],
        out: &mut ::flexlink_kernel_api::ElementTerms<NE>,
    ) {
        let mut t = ElementTerms::ZERO;
        mass_and_rhs_particle(p, x_e, h_e, qe, qde, &mut t);
        add_terms(&t, out);
    }
    fn jacobians_particle(
        p: &Params,
        x_e: f64,
        h_e: f64,
        (qe, qde, qdde): (&[f64; NE], &[f64; NE], &[f64; NE]),
        out: &mut ::flexlink_kernel_api::ElementJacobians<NE>,
    ) {
        let mut t = ElementJacobians::ZERO;
        t.rhs_position = out.rhs_position;
        t.rhs_velocity = out.rhs_velocity;
        t.mass_position = out.mass_position;
        jacobians_particle(p, x_e, h_e, qe, qde, qdde, &mut t);
        out.rhs_position = t.rhs_position;
        out.rhs_velocity = t.rhs_velocity;
        out.mass_position = t.mass_position;
    }
    fn eval_rest(
        p: &Params,
        q: &[f64; N],
        qd: &[f64; N],
        inputs: &[f64],
        out: &mut ::flexlink_kernel_api::Evaluation<N>,
    ) -> ::core::result::Result<(), ::flexlink_kernel_api::KernelError> {
        let inputs = ::flexlink_kernel_api::inputs::<NU>(inputs)?;
        let mut o = Output::ZERO;
        eval_rest(p, q, qd, inputs, &mut o);
        out.mass = o.mass;
        out.stiffness = o.stiffness;
        out.rhs = o.rhs;
        out.kinetic = o.kinetic;
        out.potential = o.potential;
        ::core::result::Result::Ok(())
    }
    fn mass_and_rhs_rest(
        p: &Params,
        q: &[f64; N],
        qd: &[f64; N],
        inputs: &[f64],
        mass: &mut [[f64; N]; N],
        rhs: &mut [f64; N],
    ) -> ::core::result::Result<(), ::flexlink_kernel_api::KernelError> {
        let inputs = ::flexlink_kernel_api::inputs::<NU>(inputs)?;
        mass_and_rhs_rest(p, q, qd, inputs, mass, rhs);
        ::core::result::Result::Ok(())
    }
    fn jacobians_rest(
        p: &Params,
        (q, qd, qdd): (&[f64; N], &[f64; N], &[f64; N]),
        inputs: &[f64],
        out: &mut ::flexlink_kernel_api::Jacobians<N>,
        rhs_input: &mut [f64],
    ) -> ::core::result::Result<(), ::flexlink_kernel_api::KernelError> {
        let inputs = ::flexlink_kernel_api::inputs::<NU>(inputs)?;
        let rhs_input = ::flexlink_kernel_api::outputs::<{ N * NU }>(rhs_input)?;
        let mut j = Jacobians::ZERO;
        jacobians_rest(p, q, qd, inputs, qdd, &mut j);
        out.rhs_position = j.rhs_position;
        out.rhs_velocity = j.rhs_velocity;
        out.mass_position = j.mass_position;
        for (i, row) in j.rhs_input.iter().enumerate() {
            for (c, v) in row.iter().enumerate() {
                rhs_input[c * N + i] = *v;
            }
        }
        ::core::result::Result::Ok(())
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
