//! C99 kernels: the same programs as the Rust module ([`crate::plan::program`]), printed as a
//! header `NAME.h` (macros, structs, prototypes, the documentation) and a source `NAME.c`
//! (straight-line `double` code with `const` temporaries, `sin`/`cos` from `<math.h>`, no
//! allocation, no globals, every pointer `restrict`).
//!
//! - [`syntax`]: the tree of C statements and its printer, the model's C names, and the printing
//!   of a program's statements.
//! - [`header`]: macros, structs and the parameter functions.
//! - [`kernels`]: the kernel functions of [`crate::emit::functions::kernel_functions`], and the
//!   mesh functions of a model with piecewise terms.
//! - [`assembly`]: the functions assembled over a mesh from the element kernels.
//! - [`element_kernel`]: one element kernel, of the terms or of the exact derivatives.
//! - [`mesh`]: element kernels and the assembly loops of a model with element equations.
//! - [`mesh_jacobian`]: the element kernels of its exact derivatives and their assembly.
//! - [`accelerations`]: the fused accelerations with their pivot checks, on prepared parameters
//!   (`NAME_prepared`, `NAME_prepare`) and on the parameters themselves.

pub(crate) mod accelerations;
pub(crate) mod assembly;
pub(crate) mod element_kernel;
pub(crate) mod header;
pub(crate) mod kernels;
pub(crate) mod mesh;
pub(crate) mod mesh_jacobian;
pub(crate) mod syntax;

use std::fmt::Write as _;

use crate::emit::body::MAX_OPERATIONS_PER_FUNCTION;
use crate::emit::c::accelerations::accelerations_function;
use crate::emit::c::header::{macros, params_functions, types};
use crate::emit::c::kernels::{kernel_function, no_mesh, piecewise_mesh};
use crate::emit::c::mesh::mesh_model;
use crate::emit::c::syntax::{comment, print_function, signature, CNames, Function, RESTRICT};
use crate::emit::error::EmitError;
use crate::emit::module::check_names;
use crate::emit::workspace::preamble;
use crate::lower::kernels::Kernels;
use crate::mechanics::EquationsOfMotion;
use crate::plan::functions::{
    dissipated_power, kernel_functions, Destination, KernelFunction, Names, Reads,
};

/// The two files of a model's C kernels.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct CFiles {
    /// The model's name, the stem of both files and the prefix of every C name.
    pub name: String,
    /// `NAME.h`: the declarations.
    pub header: String,
    /// `NAME.c`: the definitions; it includes `"NAME.h"`.
    pub source: String,
}

/// Words C reserves that a model's name or parameter may not be (Rust reserves the others).
const C_KEYWORDS: [&str; 24] = [
    "auto", "case", "char", "default", "do", "double", "extern", "float", "goto", "int", "long",
    "register", "restrict", "short", "signed", "sizeof", "switch", "typedef", "union", "unsigned",
    "volatile", "inline", "void", "while",
];

/// The C kernels of a model; `source` is the model file named in the `@generated` line.
pub fn c_files(eom: &EquationsOfMotion, source: &str) -> Result<CFiles, EmitError> {
    Kernels::new(eom)?.c_files(eom, source)
}

impl Kernels {
    /// [`c_files`] from kernels already built.
    pub fn c_files(&self, eom: &EquationsOfMotion, source: &str) -> Result<CFiles, EmitError> {
        files(eom, self, source, MAX_OPERATIONS_PER_FUNCTION)
    }
}

/// Every public and static function of the source in definition order, the mesh macros and
/// the mesh types.
type Items = (Vec<Function>, Vec<(String, String, String)>, String);

/// The functions of the model in the order the source defines them (a static function before
/// its caller), with the mesh macros and types: the same kernel functions the Rust module has.
fn items(
    eom: &EquationsOfMotion,
    kernels: &Kernels,
    names: &Names,
    cn: &CNames,
    limit: usize,
) -> Result<Items, EmitError> {
    let mut functions = params_functions(eom, cn);
    if let Some(mesh) = &kernels.mesh {
        let el = &mesh.equations;
        let m = mesh_model(eom, el, mesh, names, cn, limit)?;
        functions.extend(m.functions);
        let forces = KernelFunction {
            name: "generalized_forces",
            kernel: &kernels.forces,
            reads: Reads::State,
            destination: Destination::Forces,
            doc: "Evaluates the generalized forces Q of the inputs and `force` items (part of r)."
                .into(),
        };
        for f in [forces, dissipated_power(&kernels.dissipation)] {
            let (function, helpers) = kernel_function(&f, names, cn, limit);
            functions.extend(helpers);
            functions.push(function);
        }
        return Ok((functions, m.macros, m.types));
    }
    let mesh_macros = match &kernels.mass.elements {
        Some(el) => {
            functions.extend(piecewise_mesh(
                el,
                &kernels.mass,
                names,
                cn,
                limit,
                &eom.name,
            )?);
            let selecting =
                crate::emit::tokens::coordinate_const(&names.coordinates[el.coordinate]);
            vec![
                (
                    "ELEMENTS".into(),
                    "Number of mesh elements.".into(),
                    el.pieces.len().to_string(),
                ),
                (
                    "ELEMENT_COORDINATE".into(),
                    "The coordinate that selects the mesh element whose terms apply.".into(),
                    cn.konst(&selecting.to_string()),
                ),
            ]
        }
        None => {
            functions.extend(no_mesh(cn, &eom.name));
            vec![
                (
                    "ELEMENTS".into(),
                    "Number of mesh elements; one without a mesh.".into(),
                    "1".into(),
                ),
                (
                    "ELEMENT_COORDINATE".into(),
                    "The coordinate that selects the mesh element; -1 for none.".into(),
                    "(-1)".into(),
                ),
            ]
        }
    };
    for f in kernel_functions(kernels) {
        let (function, helpers) = kernel_function(&f, names, cn, limit);
        functions.extend(helpers);
        functions.push(function);
    }
    let mut types = String::new();
    if let Some(acc) = &kernels.accelerations {
        let (fused, prepared) = accelerations_function(acc, names, cn, limit);
        functions.extend(fused);
        types = prepared;
    }
    Ok((functions, mesh_macros, types))
}

/// A clear error for a name C cannot take.
fn check_c_names(eom: &EquationsOfMotion) -> Result<(), EmitError> {
    let taken = std::iter::once(eom.name.as_str()).chain(eom.parameter_names());
    for name in taken {
        if C_KEYWORDS.contains(&name) {
            return Err(EmitError::CKeyword {
                name: name.to_string(),
            });
        }
    }
    Ok(())
}

/// The header and source text.
fn files(
    eom: &EquationsOfMotion,
    kernels: &Kernels,
    source: &str,
    limit: usize,
) -> Result<CFiles, EmitError> {
    let limit = limit.max(1);
    check_names(eom)?;
    check_c_names(eom)?;
    let names = Names::of(eom);
    let cn = CNames::new(&eom.name, !eom.outputs.is_empty());
    let (functions, mut mesh_macros, mesh_types) = items(eom, kernels, &names, &cn, limit)?;
    if kernels.accelerations.is_some() {
        mesh_macros.push((
            "HAS_ACCELERATIONS".into(),
            "Defined when the model has the fused `accelerations` (not on a mesh).".into(),
            "1".into(),
        ));
    }
    if kernels.jacobians.is_some() {
        mesh_macros.push((
            "HAS_JACOBIANS".into(),
            "Defined when the model has the exact derivatives `jacobians`.".into(),
            "1".into(),
        ));
    }
    let preamble = preamble(eom, kernels, source);
    let guard = format!("FLEXLINK_{}H", cn.upper);
    let mut h = preamble.clone();
    h.push_str(
        "//\n// C99: no allocation, no globals; every pointer argument is `restrict`, so no output\n\
         // may overlap an input or another output. Vectors are indexed by the macros below; link\n\
         // with the math library (`-lm`).\n",
    );
    let _ = writeln!(h, "#ifndef {guard}\n#define {guard}\n");
    let _ = writeln!(
        h,
        "/** `restrict` in C, `__restrict` in C++ (which has no `restrict`). */\n\
         #ifndef {RESTRICT}\n#ifdef __cplusplus\n#define {RESTRICT} __restrict\n#else\n\
         #define {RESTRICT} restrict\n#endif\n#endif\n"
    );
    h.push_str("#ifdef __cplusplus\nextern \"C\" {\n#endif\n\n");
    macros(&mut h, eom, &cn, &mesh_macros);
    h.push('\n');
    types(&mut h, eom, &cn, kernels.jacobians.is_some());
    h.push_str(&mesh_types);
    for f in functions.iter().filter(|f| !f.is_static) {
        comment(&mut h, &f.doc, 0);
        let _ = writeln!(h, "{};\n", signature(&f.signature));
    }
    let _ = writeln!(h, "#ifdef __cplusplus\n}}\n#endif\n\n#endif /* {guard} */");
    let mut c = preamble;
    let _ = writeln!(
        c,
        "\n#include \"{}.h\"\n\n#include <math.h>\n#include <stddef.h>\n",
        eom.name
    );
    for f in &functions {
        print_function(&mut c, f);
    }
    // One newline at the end of the file.
    while c.ends_with("\n\n") {
        c.pop();
    }
    Ok(CFiles {
        name: eom.name.clone(),
        header: h,
        source: c,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::process::Command;

    const CFLAGS: [&str; 5] = ["-std=c99", "-Wall", "-Wextra", "-pedantic", "-Werror"];

    fn model(text: &str) -> EquationsOfMotion {
        EquationsOfMotion::from_source(text).expect("model derives")
    }

    /// Compiles `files` with a driver printing `eval` at one state; its output, or `None` with
    /// a message when there is no C compiler.
    fn eval_in_c(files: &CFiles, tag: &str) -> Option<String> {
        let cc = std::env::var("CC").unwrap_or_else(|_| "cc".into());
        if Command::new(&cc).arg("--version").output().is_err() {
            eprintln!("skipping: no C compiler `{cc}` on this machine");
            return None;
        }
        let dir = std::env::temp_dir().join(format!("flexlink-c-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).expect("scratch directory");
        let name = &files.name;
        let upper = name.to_uppercase();
        std::fs::write(dir.join(format!("{name}.h")), &files.header).expect("header");
        std::fs::write(dir.join(format!("{name}.c")), &files.source).expect("source");
        let driver = format!(
            "#include <stdio.h>\n#include \"{name}.h\"\nint main(void) {{\n\
             double a[{upper}_NP], q[{upper}_N], qd[{upper}_N], u[{upper}_NU];\n\
             for (int i = 0; i < {upper}_NP; i++) a[i] = 0.7 + 0.1 * i;\n\
             for (int i = 0; i < {upper}_N; i++) {{ q[i] = 0.3 - 0.05 * i; qd[i] = 0.2 * i - 0.4; }}\n\
             for (int i = 0; i < {upper}_NU; i++) u[i] = 0.5 * i - 0.3;\n\
             {name}_params p = {name}_params_from_array(a);\n{name}_output o;\n\
             {name}_eval(&p, q, qd, u, &o);\n\
             for (int i = 0; i < {upper}_N; i++) for (int j = 0; j < {upper}_N; j++) printf(\"%a %a \", o.mass[i][j], o.stiffness[i][j]);\n\
             for (int i = 0; i < {upper}_N; i++) printf(\"%a \", o.rhs[i]);\n\
             printf(\"%a %a\\n\", o.kinetic, o.potential);\n}}\n"
        );
        std::fs::write(dir.join("driver.c"), driver).expect("driver");
        let exe = dir.join("driver");
        let build = Command::new(&cc)
            .args(CFLAGS)
            .arg(dir.join("driver.c"))
            .arg(dir.join(format!("{name}.c")))
            .args(["-lm", "-o"])
            .arg(&exe)
            .output()
            .expect("the compiler runs");
        assert!(
            build.status.success(),
            "{}",
            String::from_utf8_lossy(&build.stderr)
        );
        let run = Command::new(&exe).output().expect("the driver runs");
        Some(String::from_utf8_lossy(&run.stdout).into_owned())
    }

    #[test]
    fn split_kernels_compute_the_same_bits_as_whole_ones() {
        for (tag, text) in [
            (
                "split-beam",
                include_str!("../../../../model/beam_particle.flex"),
            ),
            (
                "split-mesh",
                include_str!("../../../../tests/ui/mesh_model.flex"),
            ),
        ] {
            let eom = model(text);
            let kernels = Kernels::new(&eom).expect("kernels build");
            let whole = files(&eom, &kernels, "m.flex", MAX_OPERATIONS_PER_FUNCTION).expect("C");
            let split = files(&eom, &kernels, "m.flex", 60).expect("C");
            assert!(!whole.source.contains("_part0("), "{tag}");
            assert!(
                split.source.contains("_eval_part0(")
                    || split.source.contains("_eval_particle_part0("),
                "{tag}"
            );
            assert!(split.source.contains("_part1("), "{tag}");
            let Some(a) = eval_in_c(&whole, &format!("{tag}-whole")) else {
                return;
            };
            let b = eval_in_c(&split, &format!("{tag}-parts")).unwrap_or_default();
            assert!(a.split_whitespace().count() > 10, "{a}");
            assert_eq!(a, b, "{tag}");
        }
    }

    #[test]
    fn the_files_are_deterministic_and_name_the_model_as_given() {
        let eom = model(include_str!("../../../../model/flexible_link.flex"));
        let a = c_files(&eom, "model/flexible_link.flex").expect("C");
        assert_eq!(a, c_files(&eom, "model/flexible_link.flex").expect("C"));
        let first =
            "// @generated from model/flexible_link.flex by flexlink generate; do not edit.\n";
        assert!(a.header.starts_with(first) && a.source.starts_with(first));
        assert!(a.source.contains("#include \"flexible_link.h\""));
        // No allocation, no globals: nothing but functions at file scope.
        for banned in ["malloc", "static double", "static const double"] {
            assert!(!a.source.contains(banned), "{banned}");
        }
    }

    #[test]
    fn a_parameter_named_as_a_c_keyword_is_a_clear_error() {
        let eom = model("model k; param long; coord x; kinetic = 1/2*long*dt(x)^2; potential = 0;");
        let error = c_files(&eom, "k.flex").expect_err("`long` is a C keyword");
        assert_eq!(
            error.to_string(),
            "`long` is a C keyword; rename it to emit C kernels"
        );
    }
}
