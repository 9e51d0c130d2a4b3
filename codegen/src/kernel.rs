//! Kernels: the DAGs of a model's outputs (M, K, r, energies, named outputs, forces) together
//! with what each input and output means.

use crate::dag::{CseError, Dag, InputClass};
use crate::mechanics::EquationsOfMotion;
use crate::poly::Expr;

/// Where one output of a [`Kernel`] goes.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Slot {
    /// `M[i][j]`, upper triangle only (`i <= j`); the lower one is its mirror.
    Mass(usize, usize),
    /// `K[i][j]`, upper triangle only.
    Stiffness(usize, usize),
    /// `r[i]`.
    Rhs(usize),
    /// Kinetic energy.
    Kinetic,
    /// Potential energy.
    Potential,
    /// The named output at this index.
    Output(usize),
    /// The generalized force `Q[i]` of the inputs and `force` items.
    Force(usize),
}

/// A DAG together with what its inputs and outputs mean.
#[derive(Clone, Debug, PartialEq)]
pub struct Kernel {
    /// Input names and classes, in input-vector order.
    pub inputs: Vec<(String, InputClass)>,
    /// The meaning of each DAG output.
    pub slots: Vec<Slot>,
    /// The program.
    pub dag: Dag,
}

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

    /// M (upper triangle), K (upper triangle), r, T, V and the named outputs, sharing one DAG.
    pub fn fused(eom: &EquationsOfMotion) -> Result<Kernel, CseError> {
        let n = eom.coordinates.len();
        let mut slots = Vec::new();
        let mut exprs = Vec::new();
        for i in 0..n {
            for j in i..n {
                slots.push(Slot::Mass(i, j));
                exprs.push(eom.mass[i][j].clone());
            }
        }
        for i in 0..n {
            for j in i..n {
                slots.push(Slot::Stiffness(i, j));
                exprs.push(eom.stiffness[i][j].clone());
            }
        }
        for i in 0..n {
            slots.push(Slot::Rhs(i));
            exprs.push(eom.rhs[i].clone());
        }
        slots.push(Slot::Kinetic);
        exprs.push(eom.kinetic.clone());
        slots.push(Slot::Potential);
        exprs.push(eom.potential.clone());
        for (k, (_, e)) in eom.outputs.iter().enumerate() {
            slots.push(Slot::Output(k));
            exprs.push(e.clone());
        }
        Kernel::new(Kernel::state_inputs(eom), slots, &exprs)
    }

    /// M (upper triangle) and r, what an integrator needs per step besides the constant K.
    pub fn mass_rhs(eom: &EquationsOfMotion) -> Result<Kernel, CseError> {
        let n = eom.coordinates.len();
        let mut slots = Vec::new();
        let mut exprs = Vec::new();
        for i in 0..n {
            for j in i..n {
                slots.push(Slot::Mass(i, j));
                exprs.push(eom.mass[i][j].clone());
            }
        }
        for i in 0..n {
            slots.push(Slot::Rhs(i));
            exprs.push(eom.rhs[i].clone());
        }
        Kernel::new(Kernel::state_inputs(eom), slots, &exprs)
    }

    /// M alone (upper triangle), over the parameters and coordinates only.
    pub fn mass(eom: &EquationsOfMotion) -> Result<Kernel, CseError> {
        let n = eom.coordinates.len();
        let inputs: Vec<(String, InputClass)> = Kernel::state_inputs(eom)
            .into_iter()
            .filter(|(_, c)| matches!(c, InputClass::Parameter | InputClass::Coordinate))
            .collect();
        let mut slots = Vec::new();
        let mut exprs = Vec::new();
        for i in 0..n {
            for j in i..n {
                slots.push(Slot::Mass(i, j));
                exprs.push(eom.mass[i][j].clone());
            }
        }
        Kernel::new(inputs, slots, &exprs)
    }

    /// The generalized forces Q, over the full state and the inputs.
    pub fn forces(eom: &EquationsOfMotion) -> Result<Kernel, CseError> {
        let slots = (0..eom.forces.len()).map(Slot::Force).collect();
        Kernel::new(Kernel::state_inputs(eom), slots, &eom.forces)
    }

    fn new(
        inputs: Vec<(String, InputClass)>,
        slots: Vec<Slot>,
        exprs: &[Expr],
    ) -> Result<Kernel, CseError> {
        let dag = Dag::build(&inputs, exprs)?;
        Ok(Kernel { inputs, slots, dag })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const EXACT: &str = include_str!("../../model/beam_particle.flex");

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
        let dag = Dag::build(&inputs, &exprs).expect("dag builds");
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
    fn upper_mass_and_rhs_need_at_most_350_operations() {
        let eom = EquationsOfMotion::from_source(EXACT).expect("model derives");
        let kernel = Kernel::mass_rhs(&eom).expect("kernel builds");
        let count = kernel.dag.op_count();
        assert!(count.total() <= 350, "{count}");
    }

    #[test]
    fn wrong_buffer_lengths_are_errors() {
        let inputs = vec![("x".to_string(), InputClass::Coordinate)];
        let dag = Dag::build(&inputs, &[Expr::symbol("x")]).expect("dag builds");
        let err = dag.eval(&[], &mut [0.0; 4], &mut [0.0]).unwrap_err();
        assert!(matches!(
            err,
            CseError::BufferLength {
                buffer: "inputs",
                ..
            }
        ));
        let err = Dag::build(&inputs, &[Expr::symbol("y")]).unwrap_err();
        assert_eq!(err.to_string(), "symbol `y` is not an input of the kernel");
    }
}
