//! Model text through parse, semantic analysis, derivation and the rendering of diagnostics.
#![no_main]

use flexlink_codegen::{EquationsOfMotion, Limits};
use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    // Limits far below the defaults keep each input fast; the code paths are the same.
    let limits = Limits {
        work: 50_000,
        derivation_work: 50_000,
    };
    match EquationsOfMotion::from_source_within(text, limits) {
        Ok(eom) => {
            let _ = eom.residual();
        }
        Err(d) => {
            let _ = d.render("fuzz.flex", text);
        }
    }
});
