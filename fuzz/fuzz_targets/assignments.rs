//! The command line's value lists (`--param a=1,b=2`).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    if let Ok(values) = flexlink::assign::parse_assignments(text) {
        assert!(values.values().all(|v| v.is_finite()));
        let names: Vec<&str> = values.keys().map(String::as_str).collect();
        let _ = flexlink::assign::similar(text, &names);
    }
});
