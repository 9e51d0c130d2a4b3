//! Every scenario shipped in `scenarios/` parses, loads its model and runs cleanly (cut short,
//! to keep the suite fast), closing its energy balance to its method's accuracy.

use flexlink::simulate;

#[test]
fn every_shipped_scenario_runs() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut count = 0;
    for entry in std::fs::read_dir(&dir).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|e| e != "toml") {
            continue;
        }
        count += 1;
        let mut s = simulate::read_scenario(Some(&path)).unwrap_or_else(|e| panic!("{e}"));
        assert!(
            s.model.exists(),
            "{}: no model `{}`",
            path.display(),
            s.model.display()
        );
        s.t_end = s.t_end.min(0.3);
        let r =
            simulate::run(&s, &simulate::load_model, &mut |_| {}).unwrap_or_else(|e| panic!("{e}"));
        assert!(r.error.is_none(), "{}: {:?}", path.display(), r.error);
        assert!(
            r.evaluator.contains("generated kernel"),
            "{}: {}",
            path.display(),
            r.evaluator
        );
        let scale = r
            .energy_initial
            .abs()
            .max(r.energy_final.abs())
            .max(r.input_work.abs());
        assert!(
            r.energy_balance_error.abs() < 1e-4 * scale.max(1e-3),
            "{}: balance {:e}",
            path.display(),
            r.energy_balance_error
        );
    }
    assert!(count >= 3, "found {count} scenarios");
    assert_eq!(
        std::fs::read_to_string(dir.join("default.toml")).unwrap(),
        simulate::DEFAULT_SCENARIO
    );
}
