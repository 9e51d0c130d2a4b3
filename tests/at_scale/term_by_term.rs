//! The assembled equations of every mesh evaluator against the exact term-by-term equations on
//! 64 elements (the smaller meshes run in `tests/it/generated/term_by_term.rs`; the bound and
//! its reasons are in `tests/common/term_by_term.rs`).

#[path = "../common/term_by_term.rs"]
mod term_by_term_check;

#[test]
fn every_evaluator_assembles_the_term_by_term_equations_on_64_elements() {
    let worst = term_by_term_check::every_evaluator_assembles_the_term_by_term_equations(64);
    eprintln!("N = 64: largest error {worst:.1} units of roundoff of the terms' size");
}
