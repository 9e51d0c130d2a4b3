//! Hand-written [`Kernel`] impls of the shipped generated modules, until the generator emits
//! them itself: each module will then carry exactly the impl below as `pub struct Kernel;`
//! plus `impl ::flexlink_kernel_api::Kernel<N> for Kernel`, written with the module's own
//! unqualified names in place of `k::`, and this file will be deleted.
//!
//! The shape is the same for every module: constants copied, every function forwarding to the
//! module's function of the same name, slices checked for length by the API crate's helpers.

use flexlink_kernel_api::{Evaluation, Jacobians, Kernel, KernelError};

/// The `jacobians` method of a module that emits `jacobians` (every model but those on a mesh
/// of element kernels), inside the impl of [`forward!`].
macro_rules! jacobians {
    () => {
        fn jacobians(
            p: &k::Params,
            q: &[f64; k::N],
            qd: &[f64; k::N],
            inputs: &[f64],
            qdd: &[f64; k::N],
            out: &mut Jacobians<{ k::N }>,
            rhs_input: &mut [f64],
        ) -> Result<bool, KernelError> {
            let inputs = flexlink_kernel_api::inputs::<{ k::NU }>(inputs)?;
            if rhs_input.len() != k::N * k::NU {
                return Err(KernelError::OutputLength {
                    expected: k::N * k::NU,
                    got: rhs_input.len(),
                });
            }
            let mut j = k::Jacobians::ZERO;
            k::jacobians(p, q, qd, inputs, qdd, &mut j);
            out.rhs_position = j.rhs_position;
            out.rhs_velocity = j.rhs_velocity;
            out.mass_position = j.mass_position;
            for (i, row) in j.rhs_input.iter().enumerate() {
                for (c, v) in row.iter().enumerate() {
                    rhs_input[c * k::N + i] = *v;
                }
            }
            Ok(true)
        }
    };
}

macro_rules! forward {
    ($unit:ident, $name:literal, $($module:ident)::+ $(, $jacobians:ident)?) => {
        #[doc = concat!("The kernel of `", $name, "` (`", stringify!($($module)::+), "`).")]
        #[derive(Clone, Copy, Debug, Default)]
        pub struct $unit;

        const _: () = {
            use $($module)::+ as k;

            impl Kernel<{ k::N }> for $unit {
                type Params = k::Params;
                const NAME: &'static str = $name;
                const COORDINATES: [&'static str; k::N] = k::COORDINATES;
                const PARAMETERS: &'static [&'static str] = &k::PARAMETERS;
                const INPUTS: &'static [&'static str] = &k::INPUTS;
                const OUTPUTS: &'static [&'static str] = &k::OUTPUTS;
                const ELEMENT_COORDINATE: Option<usize> = k::ELEMENT_COORDINATE;

                fn params_from_slice(values: &[f64]) -> Option<k::Params> {
                    Some(k::Params::from_array(values.try_into().ok()?))
                }

                fn eval(
                    p: &k::Params,
                    q: &[f64; k::N],
                    qd: &[f64; k::N],
                    inputs: &[f64],
                    out: &mut Evaluation<{ k::N }>,
                ) -> Result<(), KernelError> {
                    let inputs = flexlink_kernel_api::inputs::<{ k::NU }>(inputs)?;
                    let mut o = k::Output::ZERO;
                    k::eval(p, q, qd, inputs, &mut o);
                    out.mass = o.mass;
                    out.stiffness = o.stiffness;
                    out.rhs = o.rhs;
                    out.kinetic = o.kinetic;
                    out.potential = o.potential;
                    Ok(())
                }

                fn mass_and_rhs(
                    p: &k::Params,
                    q: &[f64; k::N],
                    qd: &[f64; k::N],
                    inputs: &[f64],
                    mass: &mut [[f64; k::N]; k::N],
                    rhs: &mut [f64; k::N],
                ) -> Result<(), KernelError> {
                    let inputs = flexlink_kernel_api::inputs::<{ k::NU }>(inputs)?;
                    k::mass_and_rhs(p, q, qd, inputs, mass, rhs);
                    Ok(())
                }

                fn generalized_forces(
                    p: &k::Params,
                    q: &[f64; k::N],
                    qd: &[f64; k::N],
                    inputs: &[f64],
                    out: &mut [f64; k::N],
                ) -> Result<(), KernelError> {
                    let inputs = flexlink_kernel_api::inputs::<{ k::NU }>(inputs)?;
                    k::generalized_forces(p, q, qd, inputs, out);
                    Ok(())
                }

                fn dissipated_power(p: &k::Params, q: &[f64; k::N], qd: &[f64; k::N]) -> f64 {
                    let mut power = 0.0;
                    k::dissipated_power(p, q, qd, &mut power);
                    power
                }
                fn outputs(
                    p: &k::Params,
                    q: &[f64; k::N],
                    qd: &[f64; k::N],
                    out: &mut [f64],
                ) -> Result<(), KernelError> {
                    let out = flexlink_kernel_api::outputs::<{ k::NO }>(out)?;
                    let mut o = k::Output::ZERO;
                    k::eval(p, q, qd, &[0.0; k::NU], &mut o);
                    *out = o.outputs;
                    Ok(())
                }

                fn element_of(p: &k::Params, q: &[f64; k::N]) -> Option<usize> {
                    k::element_of(p, q)
                }

                fn mesh_bounds(p: &k::Params) -> (f64, f64) {
                    let nodes = k::mesh_nodes(p);
                    (nodes[0], nodes[k::ELEMENTS])
                }

                $($jacobians!();)?
            }
        };
    };
}

forward!(
    BeamParticle,
    "beam_particle",
    flexlink_kernels::beam_particle,
    jacobians
);
forward!(
    BeamParticleSeed,
    "beam_particle_seed",
    flexlink_kernels::beam_particle_seed,
    jacobians
);
forward!(
    BeamParticle8,
    "beam_particle_8",
    flexlink_kernels::beam_particle_8
);
forward!(
    FlexibleLink,
    "flexible_link",
    flexlink_kernels::flexible_link,
    jacobians
);
forward!(
    TwoLinkFlexible,
    "two_link_flexible",
    flexlink_kernels::two_link_flexible
);
forward!(
    BeamParticleMacro,
    "beam_particle",
    crate::kernels::beam_particle_macro,
    jacobians
);
