//! Scenario TOML through its parser, then every expression and condition it holds through the
//! expression parser and the compiler of input laws.
#![no_main]

use flexlink::simulate::{compile, Scenario};
use flexlink_codegen::{Ast, Condition};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    let Ok(s) = Scenario::parse(text, "fuzz.toml", std::path::Path::new(".")) else {
        return;
    };
    let slot = |name: &str| (name.len() % 3 == 0).then_some(name.len() % 4);
    for v in s.inputs.iter().chain(&s.record) {
        if let Ok(ast) = Ast::parse_str(&v.value) {
            if let Ok(f) = compile(&ast, &slot) {
                let _ = f(&[0.5, -1.0, 2.0, 0.0]);
            }
        }
    }
    for v in &s.stop_when {
        let _ = Condition::parse_str(&v.value);
    }
});
