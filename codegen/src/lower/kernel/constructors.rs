//! The constructors of a model's kernels: which expression of the equations each slot holds,
//! the shared terms and, on a mesh, one program per element.

use crate::algebra::poly::Expr;
use crate::lower::cse;
use crate::lower::dag::{CseError, InputClass};
use crate::mechanics::jacobian::JacobianBlock;
use crate::mechanics::{EquationsOfMotion, PieceEquations, PointEquations};

use super::{Block, ElementKernels, Kernel, Slot};

impl Kernel {
    /// The input vector of the fused kernel: parameters, coordinates, velocities, inputs.
    pub fn state_inputs(eom: &EquationsOfMotion) -> Vec<(String, InputClass)> {
        let mut v: Vec<(String, InputClass)> = Vec::new();
        v.extend(
            eom.parameter_names()
                .into_iter()
                .map(|n| (n.to_string(), InputClass::Parameter)),
        );
        v.extend(
            eom.coordinate_names()
                .into_iter()
                .map(|n| (n.to_string(), InputClass::Coordinate)),
        );
        v.extend(
            eom.time_coordinates()
                .into_iter()
                .map(|c| (c.velocity.to_string(), InputClass::Velocity)),
        );
        v.extend(
            eom.input_names()
                .into_iter()
                .map(|n| (n.to_string(), InputClass::Input)),
        );
        v
    }

    /// M (upper triangle), K (upper triangle), r, T, V, the dissipated power and the named
    /// outputs, sharing one DAG.
    pub fn fused(eom: &EquationsOfMotion) -> Result<Kernel, CseError> {
        let n = eom.coordinates.len();
        let slots = upper(n, Slot::Mass)
            .chain(upper(n, Slot::Stiffness))
            .chain((0..n).map(Slot::Rhs))
            .chain([Slot::Kinetic, Slot::Potential, Slot::DissipatedPower])
            .chain((0..eom.outputs.len()).map(Slot::Output))
            .collect();
        Kernel::new(eom, Kernel::state_inputs(eom), slots)
    }

    /// M (upper triangle) and r, what an integrator needs per step besides the constant K.
    pub fn mass_rhs(eom: &EquationsOfMotion) -> Result<Kernel, CseError> {
        let n = eom.coordinates.len();
        let slots = upper(n, Slot::Mass).chain((0..n).map(Slot::Rhs)).collect();
        Kernel::new(eom, Kernel::state_inputs(eom), slots)
    }

    /// M alone (upper triangle), over the parameters and coordinates only.
    pub fn mass(eom: &EquationsOfMotion) -> Result<Kernel, CseError> {
        let inputs: Vec<(String, InputClass)> = Kernel::state_inputs(eom)
            .into_iter()
            .filter(|(_, c)| matches!(c, InputClass::Parameter | InputClass::Coordinate))
            .collect();
        let slots = upper(eom.coordinates.len(), Slot::Mass).collect();
        Kernel::new(eom, inputs, slots)
    }

    /// The generalized forces Q, over the full state and the inputs.
    pub fn forces(eom: &EquationsOfMotion) -> Result<Kernel, CseError> {
        // The per-element energies carry no forces, so this kernel needs no elements.
        let slots = (0..eom.forces.len()).map(Slot::Force).collect();
        let inputs = Kernel::state_inputs(eom);
        let dag = cse::optimise(&inputs, &eom.forces)?;
        Ok(Kernel {
            inputs,
            slots,
            dag,
            elements: None,
        })
    }

    /// The dissipated power `q' . dD/dq'`, over the parameters, coordinates and velocities.
    pub fn dissipation(eom: &EquationsOfMotion) -> Result<Kernel, CseError> {
        // The per-element energies carry no dissipation, so this kernel needs no elements.
        let inputs: Vec<(String, InputClass)> = Kernel::state_inputs(eom)
            .into_iter()
            .filter(|(_, c)| *c != InputClass::Input)
            .collect();
        let dag = cse::optimise(&inputs, std::slice::from_ref(&eom.dissipated_power))?;
        Ok(Kernel {
            inputs,
            slots: vec![Slot::DissipatedPower],
            dag,
            elements: None,
        })
    }

    /// The positions of every `shape` item (the components of each point, `x`, `y` and in
    /// space `z`, shape after shape),
    /// over the parameters and coordinates; on a mesh, a point at a coordinate (a particle)
    /// has one program per element.
    pub fn shapes(eom: &EquationsOfMotion) -> Result<Kernel, CseError> {
        let inputs: Vec<(String, InputClass)> = Kernel::state_inputs(eom)
            .into_iter()
            .filter(|(_, c)| matches!(c, InputClass::Parameter | InputClass::Coordinate))
            .collect();
        let flat =
            |points: &[Vec<Expr>]| -> Vec<Expr> { points.iter().flatten().cloned().collect() };
        let base: Vec<Expr> = eom.shapes.iter().flat_map(|s| flat(&s.points)).collect();
        let slots = (0..base.len()).map(Slot::Shape).collect();
        // The pieces hold the outputs from the first shape that depends on the element on.
        let before = eom.shapes.iter().take_while(|s| s.pieces.is_none());
        let first = before.map(|s| s.dimension * s.points.len()).sum();
        // One piece per element of the mesh, in either mesh form.
        let pieces = eom.selection().and_then(|(_, breaks)| {
            eom.shapes.iter().any(|s| s.pieces.is_some()).then(|| {
                (0..breaks.len().saturating_sub(1))
                    .map(|e| {
                        eom.shapes
                            .iter()
                            .skip_while(|s| s.pieces.is_none())
                            .flat_map(|s| match s.pieces.as_ref().and_then(|p| p.points.get(e)) {
                                Some(points) => flat(points),
                                None => vec![Expr::zero(); s.dimension * s.points.len()],
                            })
                            .collect()
                    })
                    .collect()
            })
        });
        Kernel::from_exprs(eom, inputs, slots, (base, &[]), (pieces, first))
    }

    /// The exact derivatives of the right-hand side and of the mass matrix contracted with the
    /// accelerations, over the state, the inputs and the accelerations `<coord>_ddot`: every
    /// entry of `dr/dq`, `dr/dq'`, `dr/du` and `(dM/dq) q''`, block by block, row-major,
    /// sharing one DAG (on a mesh, one program per element as for the other kernels).
    pub fn jacobians(eom: &EquationsOfMotion) -> Result<Kernel, CseError> {
        let mut inputs = Kernel::state_inputs(eom);
        inputs.extend(
            eom.time_coordinates()
                .into_iter()
                .map(|c| (c.acceleration.to_string(), InputClass::Acceleration)),
        );
        let slots = derivative_slots(eom.coordinates.len(), eom.inputs.len());
        let pick = |block: &JacobianBlock| -> Vec<Expr> {
            slots.iter().map(|s| block_expr(block, *s)).collect()
        };
        let (block, definitions) = eom.base_jacobian();
        let base = pick(&block);
        let pieces = eom.regions().map(|r| {
            (0..r.pieces.len())
                .filter_map(|e| eom.element_jacobian_block(e))
                .map(|b| pick(&b))
                .collect::<Vec<_>>()
        });
        Kernel::from_exprs(eom, inputs, slots, (base, &definitions), (pieces, 0))
    }

    /// The kernel of `slots` over `inputs`, with per-element programs on a mesh.
    fn new(
        eom: &EquationsOfMotion,
        inputs: Vec<(String, InputClass)>,
        slots: Vec<Slot>,
    ) -> Result<Kernel, CseError> {
        // Without a mesh, M, r, T and V read the values at the particle, defined once.
        let (exprs, definitions): (Vec<Expr>, _) = match eom.point() {
            Some(point) => (
                slots.iter().map(|s| point_expr(eom, point, *s)).collect(),
                point.definitions(),
            ),
            None => (slots.iter().map(|s| base_expr(eom, *s)).collect(), vec![]),
        };
        let pieces = eom.regions().map(|regions| {
            regions
                .pieces
                .iter()
                .map(|piece| slots.iter().map(|s| piece_expr(piece, *s)).collect())
                .collect()
        });
        Kernel::from_exprs(eom, inputs, slots, (exprs, &definitions), (pieces, 0))
    }

    /// The kernel of `slots` holding `exprs` (reading `definitions`) over `inputs`, plus on a
    /// mesh one program per element of `pieces` (each with one expression per slot from
    /// `first` on).
    fn from_exprs(
        eom: &EquationsOfMotion,
        inputs: Vec<(String, InputClass)>,
        slots: Vec<Slot>,
        (exprs, definitions): (Vec<Expr>, &[(String, Expr)]),
        (pieces, first): (Option<Vec<Vec<Expr>>>, usize),
    ) -> Result<Kernel, CseError> {
        let dag = cse::optimise_defined(&inputs, definitions, &exprs)?;
        let elements = match (eom.selection(), pieces) {
            (Some((coordinate, breaks)), Some(piece_exprs)) => {
                let name = eom
                    .coordinates
                    .get(coordinate)
                    .map(|d| d.name.name.as_str())
                    .unwrap_or_default();
                let input = inputs
                    .iter()
                    .position(|(n, c)| n == name && *c == InputClass::Coordinate)
                    .ok_or_else(|| CseError::UnknownSymbol { name: name.into() })?;
                // Elements past the first have the same shape (four free node coordinates,
                // shifted), so the factoring that wins on the second serves all the others;
                // the first, clamped at the hub, gets its own search.
                let mut pieces = Vec::with_capacity(piece_exprs.len());
                let mut choice = None;
                for (e, exprs) in piece_exprs.into_iter().enumerate() {
                    let dag = match choice {
                        Some(c) => cse::build_with(&inputs, &[], &exprs, c)?,
                        None => {
                            let (dag, c) = cse::optimise_choice(&inputs, &[], &exprs)?;
                            if e == 1 {
                                choice = Some(c);
                            }
                            dag
                        }
                    };
                    pieces.push(dag);
                }
                Some(ElementKernels {
                    coordinate,
                    input,
                    nodes: cse::optimise(&inputs, breaks)?,
                    pieces,
                    first,
                })
            }
            _ => None,
        };
        Ok(Kernel {
            inputs,
            slots,
            dag,
            elements,
        })
    }
}

/// The slots of the upper triangle of an `n x n` matrix, row by row.
fn upper(n: usize, slot: fn(usize, usize) -> Slot) -> impl Iterator<Item = Slot> {
    (0..n).flat_map(move |i| (i..n).map(move |j| slot(i, j)))
}

/// The expression a slot holds in the terms every element shares.
fn base_expr(eom: &EquationsOfMotion, slot: Slot) -> Expr {
    match slot {
        Slot::Mass(i, j) => eom.mass[i][j].clone(),
        Slot::Stiffness(i, j) => eom.stiffness[i][j].clone(),
        Slot::Rhs(i) => eom.rhs[i].clone(),
        Slot::Kinetic => eom.kinetic.clone(),
        Slot::Potential => eom.potential.clone(),
        Slot::Output(k) => eom.outputs[k].1.clone(),
        Slot::Force(i) => eom.forces[i].clone(),
        Slot::DissipatedPower => eom.dissipated_power.clone(),
        Slot::Shape(k) => eom
            .shapes
            .iter()
            .flat_map(|s| s.points.iter().flatten())
            .nth(k)
            .cloned()
            .unwrap_or_else(Expr::zero),
        Slot::Derivative(..) | Slot::Pivot(_) | Slot::PivotScale(_) | Slot::Acceleration(_) => {
            Expr::zero()
        }
    }
}

/// The expression of a slot over the values at the particle: M, K, r, T and V from `point`,
/// the others as [`base_expr`] has them.
pub(crate) fn point_expr(eom: &EquationsOfMotion, point: &PointEquations, slot: Slot) -> Expr {
    match slot {
        Slot::Mass(..) | Slot::Stiffness(..) | Slot::Rhs(_) | Slot::Kinetic | Slot::Potential => {
            piece_expr(&point.terms, slot)
        }
        _ => base_expr(eom, slot),
    }
}

/// The expression a slot holds in one element's terms; forces, dissipation and outputs have
/// none.
pub(crate) fn piece_expr(piece: &PieceEquations, slot: Slot) -> Expr {
    match slot {
        Slot::Mass(i, j) => piece.mass[i][j].clone(),
        Slot::Stiffness(i, j) => piece.stiffness[i][j].clone(),
        Slot::Rhs(i) => piece.rhs[i].clone(),
        Slot::Kinetic => piece.kinetic.clone(),
        Slot::Potential => piece.potential.clone(),
        // Forces, dissipation, outputs and the values of the solve: none in a piece.
        _ => Expr::zero(),
    }
}

/// Every entry of the derivative blocks of `n` coordinates and `nu` inputs, block by block,
/// row-major, in the order of [`Kernel::jacobians`].
pub(crate) fn derivative_slots(n: usize, nu: usize) -> Vec<Slot> {
    let square =
        |b: Block| (0..n).flat_map(move |i| (0..n).map(move |j| Slot::Derivative(b, i, j)));
    square(Block::RhsPosition)
        .chain(square(Block::RhsVelocity))
        .chain((0..n).flat_map(|i| (0..nu).map(move |k| Slot::Derivative(Block::RhsInput, i, k))))
        .chain(square(Block::MassPosition))
        .collect()
}

/// The expression of a derivative slot in one block; other slots have none.
pub(crate) fn block_expr(block: &JacobianBlock, slot: Slot) -> Expr {
    match slot {
        Slot::Derivative(Block::RhsPosition, i, j) => block.rhs_position[i][j].clone(),
        Slot::Derivative(Block::RhsVelocity, i, j) => block.rhs_velocity[i][j].clone(),
        Slot::Derivative(Block::RhsInput, i, k) => block.rhs_input[i][k].clone(),
        Slot::Derivative(Block::MassPosition, i, j) => block.mass_position[i][j].clone(),
        _ => Expr::zero(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::lower::element::MeshKernels;

    const EXACT: &str = include_str!("../../../../model/beam_particle.flex");

    /// A small deterministic generator (xorshift), so failures reproduce.
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f64 {
            self.0 ^= self.0 << 13;
            self.0 ^= self.0 >> 7;
            self.0 ^= self.0 << 17;
            (self.0 >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    fn exprs_of(eom: &EquationsOfMotion) -> Vec<Expr> {
        let mut v: Vec<Expr> = eom.mass.iter().flatten().cloned().collect();
        v.extend(eom.rhs.iter().cloned());
        v.push(eom.kinetic.clone());
        v.push(eom.potential.clone());
        v
    }

    #[test]
    fn dag_agrees_with_the_polynomials() {
        let eom = EquationsOfMotion::from_source(EXACT).expect("model derives");
        let inputs = Kernel::state_inputs(&eom);
        let exprs = exprs_of(&eom);
        let dag = cse::optimise(&inputs, &exprs).expect("dag builds");
        let mut rng = Rng(0x9e37_79b9_7f4a_7c15);
        let mut scratch = vec![0.0; dag.scratch_len()];
        let mut out = vec![0.0; exprs.len()];
        for _ in 0..50 {
            let x: Vec<f64> = inputs.iter().map(|_| 0.5 + rng.next()).collect();
            dag.eval(&x, &mut scratch, &mut out).expect("lengths match");
            let env = |name: &str| inputs.iter().position(|(n, _)| n == name).map(|i| x[i]);
            for (e, got) in exprs.iter().zip(&out) {
                // Sum of absolute term values: the scale rounding errors are relative to.
                let scale: f64 = e
                    .terms()
                    .map(|(m, c)| {
                        (Expr::monomial(m.clone(), c.clone())
                            .eval(&env)
                            .unwrap_or(f64::NAN))
                        .abs()
                    })
                    .sum();
                let want = e.eval(&env).expect("all symbols bound");
                assert!(
                    (got - want).abs() <= 1e-13 * scale.max(1e-300),
                    "{e}: {got} vs {want}"
                );
            }
        }
    }

    #[test]
    fn upper_mass_and_rhs_read_the_field_at_the_particle_once() {
        // 314 operations when the particle's terms were expanded in `u`; about 172 by hand.
        let eom = EquationsOfMotion::from_source(EXACT).expect("model derives");
        let kernel = Kernel::mass_rhs(&eom).expect("kernel builds");
        let count = kernel.dag.op_count();
        assert!(count.total() <= 190, "{count}");
    }

    #[test]
    fn the_particle_on_its_element_needs_at_most_300_operations() {
        // 693 operations when its terms were expanded in `s_e`.
        let eom =
            EquationsOfMotion::from_source(include_str!("../../../../model/beam_particle_8.flex"))
                .expect("model derives");
        let el = eom.elements().expect("a mesh");
        let mesh = MeshKernels::new(&eom, el).expect("kernels build");
        let particle = mesh.particle.expect("a particle");
        let count = particle.mass_rhs.dag.op_count();
        assert!(count.total() <= 300, "{count}");
    }

    /// A rotating beam of three elements carrying a particle (exact kinematics).
    const MESH: &str = "model mesh; param rho_a; param ei; param l; param m; param g;
        space x in 0..l elements 3;
        field w = hermite(x, q);
        coord u; coord theta; input tau -> theta; input f -> u;
        let p = rot(theta) * [x, w];
        let particle = at(p, x, u);
        kinetic = integral(1/2*rho_a*dot(dt(p), dt(p))) + 1/2*m*dot(dt(particle), dt(particle));
        potential = integral(1/2*ei*d(w, x, 2)^2 + rho_a*g*p[1]) + m*g*particle[1];";

    #[test]
    fn the_pieces_of_the_shapes_hold_the_particle_alone() {
        // A beam's samples do not depend on the particle's element: on N elements a piece
        // holding them as zeros made the shapes N^2 in memory (200 MB at N = 1024).
        let source = format!("{MESH}\nshape beam = p over x; shape payload = particle;");
        let eom = EquationsOfMotion::from_source(&source).expect("model derives");
        let kernel = Kernel::shapes(&eom).expect("kernel builds");
        let el = kernel.elements.as_ref().expect("the shapes have elements");
        let beam = 2 * eom.shapes[0].points.len();
        assert_eq!((el.first, kernel.slots.len()), (beam, beam + 2));
        assert!(el.pieces.iter().all(|p| p.outputs().len() == 2));
        let mut scratch = vec![0.0; kernel.scratch_len()];
        let mut out = vec![0.0; kernel.slots.len()];
        let mut x: Vec<f64> = kernel.inputs.iter().map(|_| 0.3).collect();
        let l = x[2];
        for u in [0.1, 0.5, 0.9] {
            x[el.input] = u * l;
            let env = |name: &str| {
                kernel
                    .inputs
                    .iter()
                    .position(|(n, _)| n == name)
                    .map(|i| x[i])
            };
            kernel
                .eval(&x, &mut scratch, &mut out)
                .expect("lengths match");
            let regions = eom.regions().expect("mesh");
            let e = eom.element(regions, &env).expect("on the mesh");
            let pieces = eom.shapes[1]
                .pieces
                .as_ref()
                .expect("the particle's pieces");
            let payload: Vec<f64> = eom.shapes[1].points[0]
                .iter()
                .zip(&pieces.points[e][0])
                .map(|(b, p)| b.eval(&env).unwrap() + p.eval(&env).unwrap())
                .collect();
            for (got, want) in out[beam..].iter().zip(&payload) {
                assert!(
                    (got - want).abs() <= 1e-12 * want.abs().max(1.0),
                    "{got} {want}"
                );
            }
            let tip = eom.shapes[0].points.last().expect("samples")[1]
                .eval(&env)
                .unwrap();
            assert!((out[beam - 1] - tip).abs() <= 1e-12 * tip.abs().max(1.0));
        }
    }

    #[test]
    fn mesh_kernel_agrees_with_the_reference_evaluation_in_every_element() {
        let eom = EquationsOfMotion::from_source(MESH).expect("model derives");
        let kernel = Kernel::fused(&eom).expect("kernel builds");
        let el = kernel.elements.as_ref().expect("the kernel has elements");
        assert_eq!((el.pieces.len(), el.coordinate), (3, 6));
        let mut rng = Rng(0x2545_f491_4f6c_dd1d);
        let mut scratch = vec![0.0; kernel.scratch_len()];
        let mut out = vec![0.0; kernel.slots.len()];
        let mut seen = [0; 3];
        for k in 0..60 {
            let mut x: Vec<f64> = kernel.inputs.iter().map(|_| 0.5 + rng.next()).collect();
            let l = x[2];
            // Inside each element in turn, and on every node (where u = k/3 l exactly).
            x[el.input] = if k % 4 == 0 {
                ((k / 4) % 4) as f64 / 3.0 * l
            } else {
                l * ((k % 3) as f64 + rng.next()) / 3.0
            };
            let env = |name: &str| {
                kernel
                    .inputs
                    .iter()
                    .position(|(n, _)| n == name)
                    .map(|i| x[i])
            };
            let want = eom.evaluate(&env).expect("on the mesh");
            let regions = eom.regions().expect("mesh");
            let e = eom.element(regions, &env).expect("on the mesh");
            seen[e] += 1;
            let got = kernel
                .eval(&x, &mut scratch, &mut out)
                .expect("lengths match");
            assert_eq!(got, (e, true));
            let piece = &regions.pieces[e];
            for (slot, v) in kernel.slots.iter().zip(&out) {
                let base = &base_expr(&eom, *slot);
                let extra = piece_expr(piece, *slot);
                let w = base.eval(&env).expect("bound") + extra.eval(&env).expect("bound");
                let scale = |e: &Expr| -> f64 {
                    e.terms()
                        .map(|(m, c)| {
                            let term = Expr::monomial(m.clone(), c.clone());
                            term.eval(&env).unwrap_or(f64::NAN).abs()
                        })
                        .sum()
                };
                let s = scale(base) + scale(&extra);
                assert!(
                    (v - w).abs() <= 1e-13 * s,
                    "{slot:?}: {v} vs {w}, scale {s}"
                );
            }
            // The reference's own evaluation selects the same element.
            for (i, r) in want.rhs.iter().enumerate() {
                let v = out[kernel
                    .slots
                    .iter()
                    .position(|s| *s == Slot::Rhs(i))
                    .unwrap_or(0)];
                assert!(
                    (v - r).abs() <= 1e-9 * (1.0 + r.abs()),
                    "r[{i}]: {v} vs {r}"
                );
            }
        }
        assert!(seen.iter().all(|&n| n > 10), "{seen:?}");
        let short = kernel.eval(&vec![0.5; kernel.inputs.len()], &mut [0.0; 3], &mut out);
        assert!(matches!(
            short,
            Err(CseError::BufferLength {
                buffer: "scratch",
                ..
            })
        ));
    }
}
