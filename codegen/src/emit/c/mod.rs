//! C99 kernels: the same programs as the Rust module ([`crate::emit::program`]), printed as a
//! header `NAME.h` (macros, structs, prototypes, the documentation) and a source `NAME.c`
//! (straight-line `double` code with `const` temporaries, `sin`/`cos` from `<math.h>`, no
//! allocation, no globals, every pointer `restrict`).
//!
//! - [`syntax`]: the tree of C statements and its printer, the model's C names, and the printing
//!   of a program's statements.
//! - [`header`]: macros, structs and the parameter functions.
//! - [`kernels`]: the kernel functions of [`crate::emit::functions::kernel_functions`], and the
//!   mesh functions of a model with piecewise terms.
//! - [`mesh`]: element kernels and the assembly loops of a model with element equations.

pub(crate) mod header;
pub(crate) mod kernels;
pub(crate) mod mesh;
pub(crate) mod syntax;

use std::fmt::Write as _;

use crate::emit::body::MAX_OPERATIONS_PER_FUNCTION;
use crate::emit::c::header::{macros, params_functions, types};
use crate::emit::c::kernels::{kernel_function, no_mesh, piecewise_mesh};
use crate::emit::c::mesh::mesh_model;
use crate::emit::c::syntax::{comment, print_function, signature, CNames, Function, RESTRICT};
use crate::emit::error::EmitError;
use crate::emit::functions::{
    dissipated_power, kernel_functions, Destination, KernelFunction, Names, Reads,
};
use crate::emit::module::check_names;
use crate::emit::workspace::preamble;
use crate::lower::kernel::Kernels;
use crate::mechanics::EquationsOfMotion;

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

fn items(
    eom: &EquationsOfMotion,
    kernels: &Kernels,
    names: &Names,
    cn: &CNames,
    limit: usize,
) -> Result<Items, EmitError> {
    let mut functions = params_functions(eom, cn);
    if let Some(mesh) = &kernels.mesh {
        let el = eom.elements.as_ref().ok_or_else(|| EmitError::MovingMesh {
            model: eom.name.clone(),
        })?;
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
    Ok((functions, mesh_macros, String::new()))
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
    if kernels.jacobians.is_some() {
        mesh_macros.push((
            "HAS_JACOBIANS".into(),
            "Defined when the model has the exact derivatives `jacobians` (not on a mesh of \
             element kernels)."
                .into(),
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
