//! The declarations of a model's C header: counts and index macros with the units of the
//! declarations in their comments, name initializers, the parameter struct and the output
//! structs, with the documentation of the Rust module.

use std::fmt::Write as _;

use crate::emit::c::syntax::{block, comment, line, CNames, Function, Param, C, RESTRICT};
use crate::emit::tokens::{coordinate_const, describe, input_const, output_const};
use crate::mechanics::EquationsOfMotion;

/// `/** doc */` and `#define NAME value`.
fn define(out: &mut String, doc: &str, name: &str, value: &str) {
    comment(out, doc, 0);
    let _ = writeln!(out, "#define {name} {value}");
}

/// The count and index macros and the name initializers; `mesh` holds the mesh macros.
pub(crate) fn macros(
    out: &mut String,
    eom: &EquationsOfMotion,
    cn: &CNames,
    mesh: &[(String, String, String)],
) {
    let k = |name: &str| cn.konst(name);
    let counts = [
        (
            "N",
            "Number of coordinates: rows and columns of M and K, length of r.",
            eom.coordinates.len(),
        ),
        ("NP", "Number of parameters.", eom.parameters.len()),
        ("NU", "Number of inputs.", eom.inputs.len()),
        ("NO", "Number of named outputs.", eom.outputs.len()),
    ];
    for (name, doc, value) in counts {
        define(out, doc, &k(name), &value.to_string());
    }
    for (i, d) in eom.coordinates.iter().enumerate() {
        let name = k(&coordinate_const(&d.name.name).to_string());
        define(
            out,
            &format!("Index of {}", describe(d, "coordinate")),
            &name,
            &i.to_string(),
        );
    }
    for (i, (d, on)) in eom.inputs.iter().enumerate() {
        let on = eom
            .coordinates
            .get(*on)
            .map_or(String::new(), |c| format!(" It acts on `{}`.", c.name.name));
        let name = k(&input_const(&d.name.name).to_string());
        define(
            out,
            &format!("Index of {}{on}", describe(d, "input")),
            &name,
            &i.to_string(),
        );
    }
    for (i, (d, _)) in eom.outputs.iter().enumerate() {
        let name = k(&output_const(&d.name.name).to_string());
        define(
            out,
            &format!("Index of {}", describe(d, "output")),
            &name,
            &i.to_string(),
        );
    }
    for (name, doc, value) in mesh {
        define(out, doc, &k(name), value);
    }
    let quoted = |names: Vec<&str>| {
        let q: Vec<String> = names.iter().map(|n| format!("\"{n}\"")).collect();
        format!("{{{}}}", q.join(", "))
    };
    let output_names: Vec<&str> = eom
        .outputs
        .iter()
        .map(|(d, _)| d.name.name.as_str())
        .collect();
    let lists = [
        (
            "COORDINATES",
            "Coordinate names in index order; velocities are `<name>_dot`.",
            eom.coordinate_names(),
        ),
        (
            "PARAMETERS",
            "Parameter names in the order of `params_from_array`.",
            eom.parameter_names(),
        ),
        ("INPUTS", "Input names in index order.", eom.input_names()),
        ("OUTPUTS", "Output names in index order.", output_names),
    ];
    for (name, doc, names) in lists {
        // An empty initializer is not C99: a model without inputs has no `INPUTS`.
        if !names.is_empty() {
            let doc = format!(
                "{doc} An initializer: `static const char *const names[] = {};`.",
                k(name)
            );
            define(out, &doc, &k(name), &quoted(names));
        }
    }
}

/// A struct type: `typedef struct NAME { fields } NAME;`, each field `(decl, doc)`.
pub(crate) fn record(out: &mut String, doc: &str, name: &str, fields: &[(String, String)]) {
    comment(out, doc, 0);
    let _ = writeln!(out, "typedef struct {name} {{");
    for (decl, doc) in fields {
        comment(out, doc, 1);
        let _ = writeln!(out, "    {decl};");
    }
    if fields.is_empty() {
        // C99 has no empty struct.
        let _ = writeln!(out, "    /** The model has no parameters. */");
        let _ = writeln!(out, "    char empty;");
    }
    let _ = writeln!(out, "}} {name};\n");
}

/// The parameter, output and (with `jacobians`) Jacobian structs.
pub(crate) fn types(out: &mut String, eom: &EquationsOfMotion, cn: &CNames, jacobians: bool) {
    let fields: Vec<(String, String)> = eom
        .parameters
        .iter()
        .map(|d| (format!("double {}", d.name.name), describe(d, "Parameter")))
        .collect();
    record(
        out,
        &format!("Parameters of the model `{}`.", eom.name),
        &cn.item("params"),
        &fields,
    );
    let n = cn.konst("N");
    let mut fields = vec![
        (
            format!("double mass[{n}][{n}]"),
            "Mass matrix M(q), symmetric.".to_string(),
        ),
        (
            format!("double stiffness[{n}][{n}]"),
            "Constant stiffness K.".into(),
        ),
        (
            format!("double rhs[{n}]"),
            "Right-hand side r(q, q', inputs) of M q'' + K q = r.".into(),
        ),
        ("double kinetic".into(), "Kinetic energy T.".into()),
        ("double potential".into(), "Potential energy V.".into()),
        (
            "double dissipated_power".into(),
            "Power `q' . dD/dq'` taken out by the dissipation function D.".into(),
        ),
    ];
    if !eom.outputs.is_empty() {
        fields.push((
            format!("double outputs[{}]", cn.konst("NO")),
            "The named outputs.".into(),
        ));
    }
    record(
        out,
        "Everything `eval` computes; matrices and vectors are indexed by the coordinate macros, \
         `outputs` by the `OUT_` macros.",
        &cn.item("output"),
        &fields,
    );
    if jacobians {
        let mut fields = vec![
            (
                format!("double rhs_position[{n}][{n}]"),
                "`dr_i/dq_j`.".to_string(),
            ),
            (
                format!("double rhs_velocity[{n}][{n}]"),
                "`dr_i/dq'_j`.".into(),
            ),
        ];
        if !eom.inputs.is_empty() {
            fields.push((
                format!("double rhs_input[{n}][{}]", cn.konst("NU")),
                "`dr_i/du_k`.".into(),
            ));
        }
        fields.push((
            format!("double mass_position[{n}][{n}]"),
            "`sum_k dM_ik/dq_j qdd_k`.".into(),
        ));
        record(
            out,
            "The exact derivatives `jacobians` computes at one state and acceleration `qdd`; rows \
             are equations, columns coordinates (or inputs), all indexed by the macros. With \
             `f = M^-1 (r - K q)`: `df/dq = M^-1 (rhs_position - K - mass_position)`, \
             `df/dq' = M^-1 rhs_velocity`, `df/du = M^-1 rhs_input`.",
            &cn.item("derivatives"),
            &fields,
        );
    }
}

/// `params_from_array` and `params_to_array`.
pub(crate) fn params_functions(eom: &EquationsOfMotion, cn: &CNames) -> Vec<Function> {
    let ty = cn.item("params");
    let mut from = vec![line(format!("{ty} p;"))];
    let mut to = Vec::new();
    for (i, d) in eom.parameters.iter().enumerate() {
        from.push(line(format!("p.{} = values[{i}];", d.name.name)));
        to.push(line(format!("values[{i}] = p->{};", d.name.name)));
    }
    if eom.parameters.is_empty() {
        from = vec![
            line("(void)values;"),
            line(format!("{ty} p;")),
            line("p.empty = 0;"),
        ];
        to = vec![line("(void)p;"), line("(void)values;")];
    }
    from.push(line("return p;"));
    let values = |c: &str| Param::new("values", format!("{c}double *{RESTRICT} values"));
    vec![
        Function {
            doc: format!(
                "The parameters from values in `{}` order.",
                cn.konst("PARAMETERS")
            ),
            signature: format!(
                "{ty} {}({})",
                cn.item("params_from_array"),
                values("const ").decl
            ),
            body: from,
            is_static: false,
        },
        Function {
            doc: format!("The values in `{}` order.", cn.konst("PARAMETERS")),
            signature: format!(
                "void {}(const {ty} *{RESTRICT} p, {})",
                cn.item("params_to_array"),
                values("").decl
            ),
            body: to,
            is_static: false,
        },
    ]
}

/// The statements that set every entry of `n x n` matrix `m` to zero.
pub(crate) fn zero_matrix(m: &str, n: &str) -> C {
    block(
        format!("for (int i = 0; i < {n}; i++)"),
        vec![block(
            format!("for (int j = 0; j < {n}; j++)"),
            vec![line(format!("{m}[i][j] = 0.0;"))],
        )],
    )
}
