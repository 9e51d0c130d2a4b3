//! The `Jacobians` struct the emitted `jacobians` function fills: the exact derivatives of
//! `M(q) q'' + K q = r(q, q', inputs)` at one state and acceleration.

use proc_macro2::TokenStream;
use quote::quote;

/// The struct and its zero constant.
pub(crate) fn jacobians_struct() -> TokenStream {
    quote! {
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
    }
}
