//! flexlink-codegen: the exact symbolic engine, the model language, the Euler-Lagrange
//! derivation and the Rust emitter.
//!
//! Layers, each using only the ones above it in this list:
//! `algebra` (exact rationals, canonical polynomials, calculus), `lang` (the model language:
//! parser, semantic analysis, diagnostics), `mechanics` (Euler-Lagrange, meshes), `lower` (one
//! DAG of everything a kernel computes, built by CSE and factoring), `plan` (whole functions as
//! a language-neutral tree, decided once per model) and `emit` (Rust and C99 printers of the plan).
//! What a user calls is exported at the root: derive a model, generate Rust or C to tokens or
//! to a file, the diagnostics, the equations and their evaluation. The rest is grouped in
//! modules: [`language`] (the model language's syntax and limits), [`symbolic`] (the exact
//! algebra), [`equations`] (the parts of derived equations), [`printers`] (the emitters' finer
//! entry points) and [`ir`] (the lowered programs, not a stable interface).
//! `docs/architecture.md` draws the pipeline.
#![forbid(unsafe_code)]

mod algebra;
mod emit;
mod lang;
mod lower;
mod mechanics;
mod plan;

pub use algebra::poly::{AlgebraError, Expr};
pub use algebra::rational::Rational;
pub use emit::error::{EmitError, GenerateError};
pub use emit::items::kernel_items;
pub use emit::source::{
    c_files_from_source, expand_model, generate_c_files, generate_file, kernel_file_from_source,
    Expansion, Written, WrittenC,
};
pub use lang::ast::{Pos, Span};
pub use lang::diagnostic::{Diagnostic, Diagnostics};
pub use lang::sema::{Limits, Model};
pub use mechanics::evaluate::{ExactEquations, NumericEquations};
pub use mechanics::linearize::Linearization;
pub use mechanics::EquationsOfMotion;

/// The model language: its syntax tree, the items of a file, the numeric functions input laws
/// may call, spelling hints, and the limits of the semantic analysis.
pub mod language {
    pub use crate::lang::ast::{Ast, AstKind, BinOp, CmpOp, Condition, EvalError, ParseError};
    pub use crate::lang::latex::latex_symbol;
    pub use crate::lang::numeric::{
        numeric_function, numeric_function_names, NumericFunction, NUMERIC_FUNCTIONS,
    };
    pub use crate::lang::parse::{Declaration, Item, ModelFile, Named};
    pub use crate::lang::sema::{
        local_names, ElementModel, ParticleTerms, Regions, Shape, ShapePieces, ELEMENT_LENGTH,
        ELEMENT_START, MAX_DERIVATION_WORK, MAX_WORK, PARTICLE_LOCAL,
    };
    pub use crate::lang::spelling;
    pub use crate::lang::text::ExprError;
}

/// The exact algebra under the derivation: names, monomials, time coordinates, angles and the
/// work limits of expansion.
pub mod symbolic {
    pub use crate::algebra::calculus::TimeCoordinate;
    pub use crate::algebra::limits::{work_done, MAX_PRODUCTS, MAX_TERMS};
    pub use crate::algebra::poly::{Atom, Monomial, Name};
    pub use crate::algebra::trig::{
        sin_cos_multiple, Angle, AngleError, MAX_ANGLE_COEFFICIENT, MAX_ANGLE_EXPANSION_TERMS,
    };
}

/// The parts of derived equations: the terms of a region or an element of a mesh, the
/// Jacobians, locating a coordinate on a mesh and the exact solve used by the checks.
pub mod equations {
    pub use crate::mechanics::element::Evaluator as ElementEvaluator;
    pub use crate::mechanics::jacobian;
    pub use crate::mechanics::mesh::locate;
    pub use crate::mechanics::solve::solve_positive_definite;
    pub use crate::mechanics::{
        ElementEquations, Form, PieceEquations, RegionEquations, Selection,
    };
}

/// The emitters' finer entry points: split and stub items for the procedural macro, the C
/// files of equations already derived, and this repository's checked-in kernel workspace.
pub mod printers {
    pub use crate::emit::body::MAX_OPERATIONS_PER_FUNCTION;
    pub use crate::emit::c::{c_files, CFiles};
    pub use crate::emit::items::kernel_items_split;
    pub use crate::emit::source::{kernel_file_from_path, kernel_items_from_source};
    pub use crate::emit::stub::{minimal_stub_items, stub_items};
    pub use crate::emit::workspace::{generate_workspace, kernel_file, GeneratedFile};
}

/// The lowered programs: the shared-subexpression DAG, the kernels and their slots, the
/// element kernels of a mesh, the fused accelerations and the prepared form. What the
/// printers, the interpreter and the run-time compiler consume; not a stable interface.
pub mod ir {
    pub use crate::lower::accelerations::Accelerations;
    pub use crate::lower::dag::{CseError, Dag, InputClass, Node, OpCount};
    pub use crate::lower::element::{ElementKernelSet, MeshKernels};
    pub use crate::lower::element_change::ChangeKernels;
    pub use crate::lower::element_inputs::element_inputs;
    pub use crate::lower::kernel::{Block, ElementKernels, Kernel, Slot};
    pub use crate::lower::kernels::Kernels;
    pub use crate::lower::prepared::{split_at_parameters, Prepared};
}
