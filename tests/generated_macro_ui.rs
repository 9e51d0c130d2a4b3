//! What users see when they misuse `flexlink_macros::model!`: one message at the literal.

#[test]
fn macro_misuse_reports_one_error_at_the_literal() {
    let t = trybuild::TestCases::new();
    t.compile_fail("tests/ui/missing_model.rs");
    t.compile_fail("tests/ui/not_a_string.rs");
}
