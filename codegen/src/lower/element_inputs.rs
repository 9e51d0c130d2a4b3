//! The inputs an element kernel reads: the parameters, the element's place on the mesh
//! (`x_e`, `h_e`), the particle's local coordinate `s_e`, the element's coordinates, their
//! velocities and, for the derivatives, their accelerations. Shared by the element kernels and
//! the kernels of what changes in an element from one state to the next.

use crate::lang::sema::{ELEMENT_LENGTH, ELEMENT_START, PARTICLE_LOCAL};
use crate::lower::dag::InputClass;
use crate::mechanics::{ElementEquations, EquationsOfMotion};

/// The inputs of an element kernel: parameters, `x_e`, `h_e` and the particle's `s_e` (as
/// parameters), the element's coordinates and their velocities.
pub fn element_inputs(eom: &EquationsOfMotion, el: &ElementEquations) -> Vec<(String, InputClass)> {
    let mut v: Vec<(String, InputClass)> = eom
        .parameter_names()
        .into_iter()
        .chain([ELEMENT_START, ELEMENT_LENGTH, PARTICLE_LOCAL])
        .map(|n| (n.to_string(), InputClass::Parameter))
        .collect();
    v.extend(
        el.coordinates
            .iter()
            .map(|c| (c.clone(), InputClass::Coordinate)),
    );
    v.extend(
        el.coordinates
            .iter()
            .map(|c| (format!("{c}_dot"), InputClass::Velocity)),
    );
    v
}

/// The accelerations `<c>_ddot` of the coordinates `names`, as kernel inputs.
pub(crate) fn accelerations<S: AsRef<str>>(names: &[S]) -> Vec<(String, InputClass)> {
    names
        .iter()
        .map(|c| (format!("{}_ddot", c.as_ref()), InputClass::Acceleration))
        .collect()
}
