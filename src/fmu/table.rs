//! `flexlink_fmu_model.h`: the per-model part of an FMU's C, which binds one model's kernels
//! to the names the model-independent implementation uses and holds the variable table.

use std::fmt::Write as _;

use crate::fmu::description::number;
use crate::fmu::variables::{Kind, Variables};

/// A C string literal of `text`.
fn c_string(text: &str) -> String {
    let mut out = String::from("\"");
    for c in text.chars() {
        match c {
            '"' => out.push_str("\\\""),
            '\\' => out.push_str("\\\\"),
            c if c.is_ascii_graphic() || c == ' ' => out.push(c),
            _ => out.push('?'),
        }
    }
    out.push('"');
    out
}

/// The header for the model `name` (its kernels in `NAME.h`) with GUID `guid`.
pub fn model_header(name: &str, source: &str, guid: &str, vars: &Variables) -> String {
    let upper = name.to_uppercase();
    let mut h = String::new();
    let _ = writeln!(
        h,
        "/* @generated from {} by flexlink fmu; do not edit. */\n\
         /* The model `{name}` for flexlink_fmu.h: its kernels under the names used there, and\n   \
         the variable table, value reference = position, as in modelDescription.xml. */\n\
         #include \"{name}.h\"\n",
        source.replace("*/", "* /")
    );
    let vr = |kind| vars.first(kind).unwrap_or(0);
    for (macro_name, value) in [
        ("FMU_MODEL_NAME", c_string(name)),
        ("FMU_GUID", c_string(guid)),
        ("FMU_N", format!("{upper}_N")),
        ("FMU_NP", format!("{upper}_NP")),
        ("FMU_NU", format!("{upper}_NU")),
        ("FMU_NO", format!("{upper}_NO")),
        ("FMU_VR_Q0", vr(Kind::Coordinate(0)).to_string()),
        (
            "FMU_VR_DER_QD0",
            vr(Kind::VelocityDerivative(0)).to_string(),
        ),
    ] {
        let _ = writeln!(h, "#define {macro_name} {value}");
    }
    let _ = writeln!(
        h,
        "\ntypedef {name}_params fmu_params;\ntypedef {name}_output fmu_output;\n\
         #define fmu_params_from_array {name}_params_from_array\n\
         #define fmu_eval {name}_eval\n#define fmu_mass_and_rhs {name}_mass_and_rhs\n\
         #ifdef {upper}_HAS_ACCELERATIONS\n#define FMU_HAS_ACCELERATIONS 1\n\
         typedef {name}_prepared fmu_prepared;\n#define fmu_prepare {name}_prepare\n\
         #define fmu_accelerations_prepared {name}_accelerations_prepared\n#endif\n"
    );
    h.push_str("static const fmu_variable fmu_variables[] = {\n");
    for v in &vars.list {
        let (kind, index) = v.kind.c_enumerator();
        let _ = writeln!(
            h,
            "    {{{}, {kind}, {index}, {}, {}}},",
            c_string(&v.name),
            number(v.start.unwrap_or(0.0)),
            u8::from(v.integer)
        );
    }
    h.push_str("};\n");
    h
}
