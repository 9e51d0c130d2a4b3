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
        // Models compiled into the binary run on their kernels, any other is interpreted.
        let compiled = s.model.parent().is_some_and(|d| d.ends_with("model"));
        let expected = if compiled {
            "generated kernel"
        } else {
            "interpreted"
        };
        assert!(
            r.evaluator.contains(expected),
            "{}: {}",
            path.display(),
            r.evaluator
        );
        let scale = r
            .energy_initial
            .abs()
            .max(r.energy_final.abs())
            .max(r.input_work.abs());
        // HHT-alpha steps over the fastest elastic modes of the multi-element beams. The inputs
        // drive one of them (the hub torque starts as a step, and without hub inertia the mode
        // of the hub turning inside the first element gets faster with every element), and the
        // input work integrated from the dense output then differs from the work of the
        // discrete steps: 1e-4 to 1e-3 of the scale over 0.3 s, the same for alpha = 0, -0.05,
        // -0.1 and for half the step, so not the method's damping, and changing with the Newton
        // tolerance as the step sequence does. Their accuracy is checked against dopri5
        // trajectories instead (below, and `docs/mesh.md`). Every other run resolves its modes.
        let unresolved = r.method == simulate::Method::Hht && r.coordinates.len() > 4;
        assert!(
            r.energy_balance_error.is_finite()
                && (unresolved || r.energy_balance_error.abs() < 1e-4 * scale.max(1e-3)),
            "{}: balance {:e}",
            path.display(),
            r.energy_balance_error
        );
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

/// Heavy (dopri5 resolves modes near 2e4 rad/s): `cargo test --release --test it
/// hht_follows_dopri5 -- --ignored`.
#[test]
#[ignore]
fn hht_follows_dopri5_on_the_eight_element_beam_in_far_fewer_steps() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut hht = simulate::read_scenario(Some(&dir.join("default_8_elements.toml"))).unwrap();
    hht.t_end = 1.0;
    let mut dp = hht.clone();
    dp.integrator = simulate::IntegratorSpec {
        method: simulate::Method::Dopri5,
        rtol: Some(1e-10),
        atol: Some(1e-12),
        step: None,
        alpha: None,
        max_step: None,
        newton_rtol: None,
        newton_atol: None,
        finite_differences: false,
        dense_solve: false,
    };
    let a = simulate::run(&hht, &simulate::load_model, &mut |_| {}).unwrap();
    let b = simulate::run(&dp, &simulate::load_model, &mut |_| {}).unwrap();
    assert!(a.error.is_none() && b.error.is_none());
    assert!(a.evaluator.contains("beam_particle_8"), "{}", a.evaluator);
    assert_eq!(a.coordinates.len(), 18);
    assert!(
        a.stats.accepted * 50 < b.stats.accepted,
        "hht {} steps, dopri5 {}",
        a.stats.accepted,
        b.stats.accepted
    );
    let col = |r: &simulate::Report, name: &str| r.columns.iter().position(|c| c == name).unwrap();
    for (name, bound) in [("tip_deflection", 1e-3), ("theta", 1e-3), ("u", 1e-4)] {
        let (i, j) = (col(&a, name), col(&b, name));
        let worst = a
            .rows
            .iter()
            .zip(&b.rows)
            .map(|(x, y)| (x[i] - y[j]).abs())
            .fold(0.0_f64, f64::max);
        println!("{name}: worst difference {worst:.1e}");
        assert!(worst < bound, "{name} differs by {worst}");
    }
}
