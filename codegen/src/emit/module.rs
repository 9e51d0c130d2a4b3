//! The model-level items of a kernel module: `Params`, the counts and index constants, the
//! name arrays and the `Output` struct; checked for clashing names first.

use proc_macro2::{Ident, Literal, TokenStream};
use quote::quote;

use crate::emit::error::EmitError;
use crate::emit::tokens::{coordinate_const, describe, doc, ident, input_const, output_const};
use crate::lang::parse::Declaration;
use crate::mechanics::EquationsOfMotion;

/// Constant names must be unique: a coordinate `n` and the count `N` would clash.
pub(crate) fn check_names(eom: &EquationsOfMotion) -> Result<(), EmitError> {
    let mut names: Vec<String> = ["N", "NP", "NU", "NO", "COORDINATES", "PARAMETERS"]
        .iter()
        .chain(["INPUTS", "OUTPUTS"].iter())
        .map(|s| s.to_string())
        .collect();
    names.extend(
        eom.coordinates
            .iter()
            .map(|d| coordinate_const(&d.name.name).to_string()),
    );
    names.extend(
        eom.inputs
            .iter()
            .map(|(d, _)| input_const(&d.name.name).to_string()),
    );
    names.extend(
        eom.outputs
            .iter()
            .map(|(d, _)| output_const(&d.name.name).to_string()),
    );
    let mut sorted = names.clone();
    sorted.sort();
    if let Some(w) = sorted.windows(2).find(|w| w[0] == w[1]) {
        return Err(EmitError::NameClash { name: w[0].clone() });
    }

    Ok(())
}

/// Every model-level item, with the mesh items (`mesh`) among the constants.
pub(crate) fn module_items(eom: &EquationsOfMotion, mesh_consts: TokenStream) -> TokenStream {
    let n = eom.coordinates.len();
    let np = eom.parameters.len();
    let nu = eom.inputs.len();
    let no = eom.outputs.len();
    let param_fields = eom.parameters.iter().map(|d| {
        let f = ident(&d.name.name);
        let doc = doc(&describe(d, "Parameter"));
        quote!(#doc pub #f: f64,)
    });
    let param_names: Vec<&str> = eom.parameter_names();
    let param_idents: Vec<Ident> = param_names.iter().map(|s| ident(s)).collect();
    let param_index: Vec<Literal> = (0..np).map(Literal::usize_unsuffixed).collect();
    let coord_consts = eom.coordinates.iter().enumerate().map(|(i, d)| {
        let c = coordinate_const(&d.name.name);
        let doc = doc(&format!("Index of {}", describe(d, "coordinate")));
        let i = Literal::usize_unsuffixed(i);
        quote!(#doc pub const #c: usize = #i;)
    });
    let input_consts = eom.inputs.iter().enumerate().map(|(i, (d, on))| {
        let c = input_const(&d.name.name);
        let on = eom
            .coordinates
            .get(*on)
            .map_or(String::new(), |c| format!(" It acts on `{}`.", c.name.name));
        let doc = doc(&format!("Index of {}{on}", describe(d, "input")));
        let i = Literal::usize_unsuffixed(i);
        quote!(#doc pub const #c: usize = #i;)
    });
    let output_consts = eom.outputs.iter().enumerate().map(|(i, (d, _))| {
        let c = output_const(&d.name.name);
        let doc = doc(&format!("Index of {}", describe(d, "output")));
        let i = Literal::usize_unsuffixed(i);
        quote!(#doc pub const #c: usize = #i;)
    });
    let coord_names = eom.coordinate_names();
    let input_names = eom.input_names();
    let output_names: Vec<&str> = eom
        .outputs
        .iter()
        .map(|(d, _)| d.name.name.as_str())
        .collect();
    let (n_lit, np_lit, nu_lit, no_lit) = (
        Literal::usize_unsuffixed(n),
        Literal::usize_unsuffixed(np),
        Literal::usize_unsuffixed(nu),
        Literal::usize_unsuffixed(no),
    );

    let unit = |d: &Declaration| d.unit.clone().unwrap_or_default();
    let coord_units = eom.coordinates.iter().map(unit);
    let input_units = eom.inputs.iter().map(|(d, _)| unit(d));
    let output_units = eom.outputs.iter().map(|(d, _)| unit(d));
    let ns: usize = eom
        .shapes
        .iter()
        .map(|s| s.dimension * s.points.len())
        .sum();
    let ns_lit = Literal::usize_unsuffixed(ns);
    let model_doc = doc(&format!("Parameters of the model `{}`.", eom.name));
    quote! {
        #model_doc
        #[derive(Clone, Copy, Debug, Default, PartialEq)]
        pub struct Params {
            #(#param_fields)*
        }

        impl Params {
            /// The parameters from values in [`PARAMETERS`] order.
            pub const fn from_array(values: [f64; NP]) -> Params {
                Params { #(#param_idents: values[#param_index],)* }
            }

            /// The values in [`PARAMETERS`] order.
            pub const fn to_array(&self) -> [f64; NP] {
                [#(self.#param_idents,)*]
            }
        }

        /// Number of coordinates: rows and columns of M and K, length of r.
        pub const N: usize = #n_lit;
        /// Number of parameters.
        pub const NP: usize = #np_lit;
        /// Number of inputs.
        pub const NU: usize = #nu_lit;
        /// Number of named outputs.
        pub const NO: usize = #no_lit;
        #(#coord_consts)*
        #(#input_consts)*
        #(#output_consts)*
        #mesh_consts
        /// Coordinate names in index order; velocities are `<name>_dot`.
        pub const COORDINATES: [&str; N] = [#(#coord_names),*];
        /// Parameter names in [`Params::from_array`] order.
        pub const PARAMETERS: [&str; NP] = [#(#param_names),*];
        /// Input names in index order.
        pub const INPUTS: [&str; NU] = [#(#input_names),*];
        /// Output names in index order.
        pub const OUTPUTS: [&str; NO] = [#(#output_names),*];
        /// Units of the coordinates as the model declares them (`""` where it gives none).
        pub const COORDINATE_UNITS: [&str; N] = [#(#coord_units),*];
        /// Units of the inputs.
        pub const INPUT_UNITS: [&str; NU] = [#(#input_units),*];
        /// Units of the outputs.
        pub const OUTPUT_UNITS: [&str; NO] = [#(#output_units),*];
        /// Number of shape values [`shapes`] writes: `x` and `y` of every point of every
        /// `shape` item.
        pub const NS: usize = #ns_lit;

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
    }
}
