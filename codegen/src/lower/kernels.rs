//! All kernels of a model in one value: the whole-model kernels, or on a mesh the element
//! kernels with the terms outside the elements, and the fused accelerations.

use crate::lower::accelerations::Accelerations;
use crate::lower::dag::CseError;
use crate::lower::element::MeshKernels;
use crate::lower::kernel::Kernel;
use crate::mechanics::{EquationsOfMotion, Form};

/// The kernels of a model: fused, mass alone, mass and right-hand side, forces, dissipation.
#[derive(Clone, Debug)]
pub struct Kernels {
    /// M, K, r, T, V and the outputs.
    pub fused: Kernel,
    /// M alone.
    pub mass: Kernel,
    /// M and r.
    pub mass_rhs: Kernel,
    /// The generalized forces Q.
    pub forces: Kernel,
    /// The dissipated power `q' . dD/dq'` (over the whole model, also on a mesh).
    pub dissipation: Kernel,
    /// On a mesh with element equations, the element kernels; the four kernels above then
    /// hold only the terms outside the elements.
    pub mesh: Option<MeshKernels>,
    /// The exact derivatives `dr/dq`, `dr/dq'`, `dr/du` and `(dM/dq) q''`
    /// ([`Kernel::jacobians`]); on a mesh with element kernels only the terms outside the
    /// elements, as for the four kernels above (the elements' are in [`MeshKernels`]).
    pub jacobians: Option<Kernel>,
    /// The positions of the `shape` items, over the parameters and coordinates; `None` on a
    /// mesh whose shapes are element kernels ([`MeshKernels`]), which is all that is emitted
    /// for it (building this program of the whole mesh cost a tenth of a 64-element model's
    /// generation).
    pub shapes: Option<Kernel>,
    /// The fused accelerations (M, `r - K q` and the straight-line `L D L^T` solve); `None`
    /// on a mesh, whose runtime assembles M and solves with its arrow structure.
    pub accelerations: Option<Accelerations>,
}

impl Kernels {
    /// Builds all kernels of a model: on a mesh with a generic element (in either mesh form),
    /// element kernels and the terms outside the elements, whatever the number of elements;
    /// otherwise the kernels of the whole model ([`Kernels::term_by_term`]).
    pub fn new(eom: &EquationsOfMotion) -> Result<Kernels, CseError> {
        let el = match &eom.form {
            Form::Elements { elements, .. }
            | Form::Whole {
                elements: Some(elements),
                ..
            } => elements,
            Form::Lumped | Form::Whole { elements: None, .. } => {
                return Kernels::term_by_term(eom);
            }
        };
        let mesh = MeshKernels::new(eom, el)?;
        let [fused, mass_rhs, mass, forces] = mesh.rest.clone();
        Ok(Kernels {
            fused,
            mass,
            mass_rhs,
            forces,
            dissipation: Kernel::dissipation(eom)?,
            jacobians: Some(mesh.rest_jacobians.clone()),
            shapes: match mesh.shapes {
                Some(_) => None,
                None => Some(Kernel::shapes(eom)?),
            },
            mesh: Some(mesh),
            accelerations: None,
        })
    }

    /// The kernels of the whole model with one program per mesh element for the terms that
    /// depend on the element holding a coordinate: the reference the element kernels are
    /// checked against, and what the interpreter evaluates.
    pub fn term_by_term(eom: &EquationsOfMotion) -> Result<Kernels, CseError> {
        Ok(Kernels {
            fused: Kernel::fused(eom)?,
            mass: Kernel::mass(eom)?,
            mass_rhs: Kernel::mass_rhs(eom)?,
            forces: Kernel::forces(eom)?,
            dissipation: Kernel::dissipation(eom)?,
            mesh: None,
            jacobians: Some(Kernel::jacobians(eom)?),
            shapes: Some(Kernel::shapes(eom)?),
            // With a coordinate on the mesh, M and r differ by element: no one fused solve.
            accelerations: match eom.regions() {
                None => Some(Accelerations::new(eom)?),
                Some(_) => None,
            },
        })
    }
}
