//! The assembled equations of every mesh evaluator against the exact term-by-term equations
//! on 1, 2, 3 and 8 elements (64 in release: `tests/at_scale/term_by_term.rs`); the bound and
//! its reasons are in `tests/common/term_by_term.rs`.

#[path = "../../common/term_by_term.rs"]
pub(crate) mod term_by_term_check;

#[test]
fn every_evaluator_assembles_the_term_by_term_equations_on_1_2_3_and_8_elements() {
    for elements in [1, 2, 3, 8] {
        let worst =
            term_by_term_check::every_evaluator_assembles_the_term_by_term_equations(elements);
        eprintln!("N = {elements}: largest error {worst:.1} units of roundoff of the terms' size");
    }
}
