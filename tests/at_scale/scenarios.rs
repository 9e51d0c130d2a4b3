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
        velocity_error_per_step: false,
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

/// The 64-element slew's first 5 ms, where Radau IIA follows the mesh's highest modes: its
/// Jacobian blocks and both Newton matrices stay in the arrow pattern (no dense factorisation),
/// its displacements agree with dopri5 at 1e-10 within 10 `rtol` of each coordinate's largest
/// magnitude, and with the velocities' errors scaled by the step it steps over those modes.
#[test]
fn radau_on_the_64_element_mesh_follows_dopri5_in_the_arrow_pattern() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios");
    let mut base = simulate::read_scenario(Some(&dir.join("default_64_elements.toml"))).unwrap();
    base.t_end = 0.005;
    base.output_interval = 0.00025;
    let with = |method, rtol: f64, per_step| run(&base, method, rtol, per_step, false);
    let reference = with(simulate::Method::Dopri5, 1e-10, false);
    let rtol = 1e-6;
    let radau = with(simulate::Method::Radau, rtol, false);
    let per_step = with(simulate::Method::Radau, rtol, true);
    let n = reference.coordinates.len();
    assert_eq!(n, 130);
    assert_eq!(radau.rows.len(), reference.rows.len());
    let largest: Vec<f64> = (1..=n)
        .map(|c| reference.rows.iter().fold(0.0f64, |m, r| m.max(r[c].abs())))
        .collect();
    let error = reference
        .rows
        .iter()
        .zip(&radau.rows)
        .flat_map(|(a, b)| (1..=n).map(move |c| (a[c] - b[c]).abs()))
        .enumerate()
        .fold(0.0f64, |m, (k, d)| m.max(d / largest[k % n]));
    println!(
        "radau {} steps ({} factorisations, {} dense), per-step {} steps, dopri5 {}; error in q {error:.2e}",
        radau.stats.accepted,
        radau.stats.factorizations,
        radau.stats.dense_newton,
        per_step.stats.accepted,
        reference.stats.accepted
    );
    assert!(radau.stats.factorizations > 0);
    assert_eq!(
        radau.stats.dense_newton, 0,
        "a Newton matrix left the pattern"
    );
    assert!(error < 10.0 * rtol, "error in q {error:e}");
    assert!(
        per_step.stats.accepted * 10 < radau.stats.accepted,
        "per-step {} steps, full {}",
        per_step.stats.accepted,
        radau.stats.accepted
    );
    // The dense blocks and factorisations (`linear_solve = "dense"`) follow the same path to
    // round-off: over the first millisecond (the dense complex `L U` of 130 is slow).
    base.t_end = 0.001;
    let arrow = run(&base, simulate::Method::Radau, rtol, false, false);
    let dense = run(&base, simulate::Method::Radau, rtol, false, true);
    let worst = arrow
        .rows
        .iter()
        .zip(&dense.rows)
        .flat_map(|(a, b)| (1..=n).map(move |c| (a[c] - b[c]).abs()))
        .enumerate()
        .fold(0.0f64, |m, (k, d)| m.max(d / largest[k % n]));
    println!(
        "arrow against dense blocks over 1 ms: {worst:.1e} ({} and {} steps)",
        arrow.stats.accepted, dense.stats.accepted
    );
    assert!(
        worst < 0.1 * rtol,
        "arrow and dense blocks differ by {worst:e}"
    );
}

/// A run of `base` with the integrator replaced (`atol = rtol / 100`).
fn run(
    base: &simulate::Scenario,
    method: simulate::Method,
    rtol: f64,
    per_step: bool,
    dense_solve: bool,
) -> simulate::Report {
    let mut s = base.clone();
    s.integrator = simulate::IntegratorSpec {
        method,
        rtol: Some(rtol),
        atol: Some(rtol / 100.0),
        step: None,
        alpha: None,
        max_step: None,
        newton_rtol: None,
        newton_atol: None,
        finite_differences: false,
        dense_solve,
        velocity_error_per_step: per_step,
    };
    let r = simulate::run(&s, &simulate::load_model, &mut |_| {}).unwrap();
    assert!(r.error.is_none(), "{:?}", r.error);
    r
}

/// The 64-element slew from a consistent start (`data/default_64_consistent_start.toml`: the
/// sag under the particle's weight too, the input laws' set points ramped over 5 ms): nothing
/// rings the mesh's highest modes, and Radau IIA with every velocity held to the tolerances
/// takes a hundredth of the steps it takes from the shipped start, within 10 `rtol` of dopri5
/// at 1e-10 over the first 10 ms at `rtol` 1e-6 and 1e-8.
#[test]
fn radau_on_a_consistent_start_of_the_64_element_mesh_holds_rtol_in_few_steps() {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/at_scale/data");
    let mut base =
        simulate::read_scenario(Some(&dir.join("default_64_consistent_start.toml"))).unwrap();
    base.t_end = 0.01;
    base.output_interval = 0.0005;
    let reference = run(&base, simulate::Method::Dopri5, 1e-10, false, false);
    let n = reference.coordinates.len();
    assert_eq!(n, 130);
    let largest: Vec<f64> = (1..=n)
        .map(|c| reference.rows.iter().fold(0.0f64, |m, r| m.max(r[c].abs())))
        .collect();
    for (rtol, most_steps) in [(1e-6, 150), (1e-8, 1000)] {
        let radau = run(&base, simulate::Method::Radau, rtol, false, false);
        assert_eq!(radau.rows.len(), reference.rows.len());
        let error = reference
            .rows
            .iter()
            .zip(&radau.rows)
            .flat_map(|(a, b)| (1..=n).map(move |c| (a[c] - b[c]).abs()))
            .enumerate()
            .fold(0.0f64, |m, (k, d)| m.max(d / largest[k % n]));
        println!(
            "rtol {rtol:e}: radau {} steps ({} rejected), dopri5 {}; error in q {:.2} rtol",
            radau.stats.accepted,
            radau.stats.rejected,
            reference.stats.accepted,
            error / rtol
        );
        assert!(error < 10.0 * rtol, "rtol {rtol:e}: error in q {error:e}");
        assert!(
            radau.stats.accepted < most_steps,
            "rtol {rtol:e}: {} steps",
            radau.stats.accepted
        );
    }
}
