//! A reader that stops early (`flexlink derive m.flex | head`) ends the command quietly.

use std::io::Read;
use std::process::{Command, Stdio};

#[test]
fn closing_stdout_early_is_not_a_panic() {
    let mut child = Command::new(env!("CARGO_BIN_EXE_flexlink"))
        // About 140 kB of output: more than a pipe buffer holds, so the writes must fail.
        .args(["expand", "(a+b+c+d+e+f)^12"])
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let mut first = [0u8; 16];
    child.stdout.take().unwrap().read_exact(&mut first).unwrap();
    // The read end is dropped here: further writes fail with a broken pipe.
    let out = child.wait_with_output().unwrap();
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
}
