//! Every scenario shipped in `scenarios/` parses, loads its model and runs cleanly (cut short,
//! to keep the suite fast), closing its energy balance to its method's accuracy; the full runs are
//! in `tests/at_scale` (release).

use flexlink::simulate;

use super::balance;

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
        // Cut short; HHT-alpha with error control takes its first steps at the scale of its
        // absolute tolerance (the spin-up starts from rest), and runs 2 s to be judged by its
        // relative one.
        let adaptive = s.integrator.method == simulate::Method::Hht && s.integrator.rtol.is_some();
        s.t_end = s.t_end.min(if adaptive { 2.0 } else { 0.3 });
        let r =
            simulate::run(&s, &simulate::load_model, &mut |_| {}).unwrap_or_else(|e| panic!("{e}"));
        assert!(r.error.is_none(), "{}: {:?}", path.display(), r.error);
        // Models compiled into the binary run on their kernels, any other is compiled at run
        // time, and a mesh, which the run-time compiler leaves alone, is interpreted and says so.
        let compiled = s.model.parent().is_some_and(|d| d.ends_with("model"));
        let expected = match (&r.fallback, compiled) {
            (_, true) => "generated kernel",
            (Some(why), false) => {
                assert!(why.contains("mesh"), "{}: {why}", path.display());
                "interpreted"
            }
            (None, false) => "compiled at run time",
        };
        assert!(
            r.evaluator.contains(expected),
            "{}: {}",
            path.display(),
            r.evaluator
        );
        // The bound follows from the method and its tolerances (`tests/common/balance.rs`).
        let tol = balance::tolerance(&s.integrator, &r)
            .unwrap_or_else(|| panic!("{}: no balance bound for rk4", path.display()));
        let used = balance::assert_closes(&path.display().to_string(), &r, tol);
        println!("{}: {:.3} of the bound {tol:.1e}", path.display(), used);
        assert!(used < 0.2, "{}: {used:.2} of the bound", path.display());
    }
    assert!(count >= 4, "found {count} scenarios");
    assert_eq!(
        std::fs::read_to_string(dir.join("default.toml")).unwrap(),
        simulate::DEFAULT_SCENARIO
    );
}

#[test]
fn hht_runs_the_stiff_five_element_beam_in_far_fewer_steps_than_dopri5() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut hht = simulate::read_scenario(Some(&dir.join("stiff_beam_hht.toml"))).unwrap();
    hht.t_end = 0.2;
    let mut dp = hht.clone();
    dp.integrator = simulate::IntegratorSpec {
        method: simulate::Method::Dopri5,
        rtol: Some(1e-8),
        atol: Some(1e-10),
        step: None,
        alpha: None,
        max_step: None,
        newton_rtol: None,
        newton_atol: None,
        finite_differences: false,
        dense_solve: false,
        velocity_error_per_step: false,
    };
    let a = simulate::run(&hht, &simulate::load_model, &mut |_| {}).unwrap();
    let b = simulate::run(&dp, &simulate::load_model, &mut |_| {}).unwrap();
    assert!(
        a.error.is_none() && b.error.is_none(),
        "{:?} {:?}",
        a.error,
        b.error
    );
    assert_eq!(a.coordinates.len(), 12);
    assert!(
        a.stats.accepted * 10 < b.stats.accepted,
        "hht {} steps, dopri5 {}",
        a.stats.accepted,
        b.stats.accepted
    );
    // The slow motion agrees; the fast elastic ringing is what HHT-alpha damps.
    let col = |r: &simulate::Report, name: &str| r.columns.iter().position(|c| c == name).unwrap();
    let (ta, tb) = (col(&a, "theta"), col(&b, "theta"));
    let worst = a
        .rows
        .iter()
        .zip(&b.rows)
        .map(|(x, y)| (x[ta] - y[tb]).abs())
        .fold(0.0_f64, f64::max);
    assert!(worst < 1e-3, "theta differs by {worst}");
}
