//! `scenarios/spin_up.toml` and `spin_up_no_stiffening.toml`: a prescribed spin-up of a long
//! beam with and without the foreshortening of its centerline, and so with and without
//! centrifugal stiffening (Kane, Ryan and Banerjee's test), on the model as derived, with no
//! stiffening term added by hand.

use flexlink::simulate::{self, Report};

use super::balance;

fn scenarios() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("scenarios")
}

fn run(file: &str) -> Report {
    let s = simulate::read_scenario(Some(&scenarios().join(file))).unwrap();
    let r = simulate::run(&s, &simulate::load_model, &mut |_| {}).unwrap();
    assert!(r.error.is_none(), "{file}: {:?}", r.error);
    assert!(
        r.evaluator.contains("derived at start-up"),
        "{}",
        r.evaluator
    );
    r
}

/// `spin_up.toml` on its model with `truncate w above 1;` appended: the consistent
/// first-order equations (the linear theory of Kane, Ryan and Banerjee).
fn run_first_order() -> Report {
    let s = simulate::read_scenario(Some(&scenarios().join("spin_up.toml"))).unwrap();
    let loader = |path: &std::path::Path, text: &str| {
        simulate::load_model(path, &format!("{text}truncate w above 1;\n"))
    };
    let r = simulate::run(&s, &loader, &mut |_| {}).unwrap();
    assert!(r.error.is_none(), "{:?}", r.error);
    r
}

/// The most negative tip deflection and its time.
fn peak(r: &Report) -> (f64, f64) {
    let (tip, times) = (column(r, "tip_deflection"), column(r, "t"));
    tip.iter().zip(&times).fold(
        (0.0_f64, 0.0),
        |m, (&x, &t)| if x < m.0 { (x, t) } else { m },
    )
}

fn column(r: &Report, name: &str) -> Vec<f64> {
    let i = r.columns.iter().position(|c| c == name).unwrap();
    r.rows.iter().map(|row| row[i]).collect()
}

#[test]
fn the_stiffened_beam_settles_and_the_unstiffened_one_diverges_past_the_first_frequency() {
    let stiff = run("spin_up.toml");
    let soft = run("spin_up_no_stiffening.toml");
    // The hub rate passes 3.8 rad/s where the law says: w/ts (t - ts/(2 pi) sin(2 pi t/ts)).
    let rate = |t: f64| {
        0.4 * (t - 15.0 / (2.0 * std::f64::consts::PI)
            * (2.0 * std::f64::consts::PI * t / 15.0).sin())
    };
    let (mut lo, mut hi) = (0.0, 15.0);
    while hi - lo > 1e-13 {
        let mid = 0.5 * (lo + hi);
        if rate(mid) > 3.8 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    for r in [&stiff, &soft] {
        assert_eq!(r.recorded.len(), 1, "{:?}", r.recorded);
        assert!(
            (r.recorded[0].t - hi).abs() < 1e-10,
            "{} vs {hi}",
            r.recorded[0].t
        );
    }
    let json = simulate::json(&stiff);
    assert_eq!(json["recorded_events"][0]["condition"], "theta_dot > 3.8");
    assert_eq!(json["recorded_events"][0]["t"], stiff.recorded[0].t);
    assert!(json["rejected"].as_u64().unwrap() > 0, "the step adapted");
    let summary = simulate::summary(&soft);
    assert!(
        summary.contains("event        `theta_dot > 3.8` at t = 8.5"),
        "{summary}"
    );
    assert!(
        summary.contains("stopped      `abs(tip_deflection) > l` at t = "),
        "{summary}"
    );
    // With stiffening: the tip lags during the ramp, then rings down about the steady spin.
    // Kane, Ryan and Banerjee (1987) publish the peak of their first-order theory: -0.5723 m
    // at 6.75 s. The inextensible beam as derived gives -0.5759 m at 6.78 s (0.63 %; its
    // cubic and quartic terms deepen the peak), its first-order equations -0.5744 m at 6.76 s
    // (0.37 %), on rows 0.02 s apart; eight elements move neither by 2e-5 m.
    let tip = column(&stiff, "tip_deflection");
    let first_order = run_first_order();
    for (r, what) in [(&stiff, "derived"), (&first_order, "first order")] {
        let (peak, at) = peak(r);
        assert!(
            (peak - -0.5723).abs() <= 0.01 * 0.5723,
            "{what}: peak tip deflection {peak} m, published -0.5723 m"
        );
        assert!(
            (at - 6.75).abs() <= 0.05,
            "{what}: peak at t = {at} s, published 6.75 s"
        );
    }
    let (nonlinear, linear) = (peak(&stiff).0, peak(&first_order).0);
    assert!(
        nonlinear < linear && linear - nonlinear < 3e-3 * linear.abs(),
        "{nonlinear} vs {linear}"
    );
    assert!(tip.last().unwrap().abs() < 1e-2, "{}", tip.last().unwrap());
    assert_eq!(stiff.t_final, 20.0);
    // The balance closes to the bound of HHT-alpha with error control, rtol per step
    // (`tests/common/balance.rs`), for both runs.
    for (r, file) in [
        (&stiff, "spin_up.toml"),
        (&soft, "spin_up_no_stiffening.toml"),
    ] {
        let s = simulate::read_scenario(Some(&scenarios().join(file))).unwrap();
        let tol = balance::tolerance(&s.integrator, r).unwrap();
        let used = balance::assert_closes(file, r, tol);
        assert!(used < 0.2, "{file}: {used:.2} of the bound");
    }
    // Without: the deflection exceeds the beam's length soon after the rate passes the first
    // frequency, and ends the run.
    assert_eq!(soft.events.len(), 1);
    assert!(soft.t_final > hi && soft.t_final < 15.0, "{}", soft.t_final);
    // While the spin is slow the two models agree.
    let (t, soft_tip) = (column(&soft, "t"), column(&soft, "tip_deflection"));
    for i in (0..t.len()).filter(|&i| t[i] <= 2.0) {
        assert!(
            (tip[i] - soft_tip[i]).abs() <= 1e-3 * tip[i].abs().max(1e-3),
            "t = {}: {} vs {}",
            t[i],
            tip[i],
            soft_tip[i]
        );
    }
}
