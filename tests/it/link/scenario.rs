//! The PD hub step on the single flexible link (`scenarios/flexible_link_pd_step.toml`):
//! the hub settles, and the tip first moves against it, as the non-minimum-phase zeros of
//! `tau -> y` demand.

use std::process::Command;

#[test]
fn hub_step_settles_and_the_tip_undershoots() {
    let out_dir = std::env::temp_dir().join(format!("flexlink-link-{}", std::process::id()));
    let out = Command::new(env!("CARGO_BIN_EXE_flexlink"))
        .args([
            "simulate",
            "scenarios/flexible_link_pd_step.toml",
            "--json",
            "--out",
        ])
        .arg(&out_dir)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let summary: serde_json::Value = serde_json::from_slice(&out.stdout).unwrap();
    let q1 = summary["q"]["q1"].as_f64().unwrap();
    assert!((q1 - 0.5).abs() < 1e-3, "hub angle {q1}");
    let csv = std::fs::read_to_string(out_dir.join("flexible_link_pd_step.csv")).unwrap();
    let mut lines = csv.lines().filter(|l| !l.starts_with('#'));
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let (t, hub, tip, strain) = (col("t"), col("q1"), col("tip_position"), col("strain"));
    let rows: Vec<Vec<f64>> = lines
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect();
    let early: Vec<&Vec<f64>> = rows.iter().filter(|r| r[t] > 0.0 && r[t] < 0.1).collect();
    // While the hub has already turned forward, the tip is still behind the start.
    assert!(
        early.iter().any(|r| r[hub] > 0.0 && r[tip] < 0.0),
        "no undershoot of the tip"
    );
    // The gauge near the clamp sees the beam bend backwards first.
    assert!(early.iter().any(|r| r[strain] < 0.0));
    std::fs::remove_dir_all(&out_dir).ok();
}
