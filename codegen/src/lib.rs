//! flexlink-codegen: the exact symbolic engine, the model language, the Euler-Lagrange
//! derivation and the Rust emitter.
//!
//! Layers, each using only the ones above it in this list:
//! `algebra` (exact rationals, canonical polynomials, calculus), `lang` (the model language:
//! parser, semantic analysis, diagnostics), `mechanics` (Euler-Lagrange, meshes), `lower` (one
//! DAG of everything a kernel computes, built by CSE and factoring) and `emit` (Rust and C99 printing).
//! The public names are re-exported here; `docs/architecture.md` draws the pipeline.
#![forbid(unsafe_code)]

mod algebra;
mod emit;
mod lang;
mod lower;
mod mechanics;

pub use algebra::calculus::TimeCoordinate;
pub use algebra::limits::{work_done, MAX_PRODUCTS, MAX_TERMS};
pub use algebra::poly::{AlgebraError, Atom, Expr, Monomial, Name};
pub use algebra::rational::Rational;
pub use algebra::trig::{
    sin_cos_multiple, Angle, AngleError, MAX_ANGLE_COEFFICIENT, MAX_ANGLE_EXPANSION_TERMS,
};
pub use emit::body::MAX_OPERATIONS_PER_FUNCTION;
pub use emit::c::{c_files, CFiles};
pub use emit::error::{EmitError, GenerateError};
pub use emit::items::{kernel_items, kernel_items_split};
pub use emit::source::{
    c_files_from_source, expand_model, generate_c_files, generate_file, kernel_file_from_path,
    kernel_file_from_source, kernel_items_from_source, Expansion, Written, WrittenC,
};
pub use emit::stub::{minimal_stub_items, stub_items};
pub use emit::workspace::{generate_workspace, kernel_file, GeneratedFile};
pub use lang::ast::{Ast, AstKind, BinOp, CmpOp, Condition, EvalError, ParseError, Pos, Span};
pub use lang::diagnostic::{Diagnostic, Diagnostics};
pub use lang::latex::latex_symbol;
pub use lang::numeric::{
    numeric_function, numeric_function_names, NumericFunction, NUMERIC_FUNCTIONS,
};
pub use lang::parse::{Declaration, Item, ModelFile, Named};
pub use lang::sema::{
    local_names, ElementModel, Limits, Model, ParticleTerms, Regions, Shape, ShapePieces,
    ELEMENT_LENGTH, ELEMENT_START, MAX_DERIVATION_WORK, MAX_WORK, PARTICLE_LOCAL,
};
pub use lang::spelling;
pub use lang::text::ExprError;
pub use lower::accelerations::Accelerations;
pub use lower::dag::{CseError, Dag, InputClass, Node, OpCount};
pub use lower::element::{element_inputs, ElementKernelSet, MeshKernels};
pub use lower::kernel::{Block, ElementKernels, Kernel, Kernels, Slot};
pub use lower::prepared::{split_at_parameters, Prepared};
pub use mechanics::element::Evaluator;
pub use mechanics::evaluate::{ExactEquations, NumericEquations};
pub use mechanics::jacobian;
pub use mechanics::linearize::Linearization;
pub use mechanics::mesh::locate;
pub use mechanics::solve::solve_positive_definite;
pub use mechanics::{ElementEquations, EquationsOfMotion, PieceEquations, RegionEquations};
