//! Every scenario shipped in `scenarios/` over its whole duration (`tests/it` runs them cut
//! short), closing its energy balance to its method's bound, and HHT-alpha against dopri5 on
//! the eight-element beam.

use flexlink::simulate;

use super::balance;

#[test]
fn every_shipped_scenario_closes_its_energy_balance_over_its_whole_run() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut paths: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    paths.sort();
    assert!(paths.len() >= 10, "found {} scenarios", paths.len());
    for path in paths {
        let name = path.display().to_string();
        let s = simulate::read_scenario(Some(&path)).unwrap_or_else(|e| panic!("{e}"));
        let r = simulate::run(&s, &simulate::load_model, &mut |_| {})
            .unwrap_or_else(|e| panic!("{name}: {e}"));
        assert!(r.error.is_none(), "{name}: {:?}", r.error);
        let tol = balance::tolerance(&s.integrator, &r)
            .unwrap_or_else(|| panic!("{name}: no balance bound for rk4"));
        let used = balance::assert_closes(&name, &r, tol);
        println!(
            "{name}: t = {}, balance {:.2e} of scale {:.2e}, {used:.3} of the bound {tol:.1e}",
            r.t_final,
            r.energy_balance_error,
            balance::scale(&r)
        );
        assert!(used < 0.2, "{name}: {used:.2} of the bound");
    }
}

/// Heavy in a debug build: dopri5 resolves modes near 2e4 rad/s.
#[test]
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
