//! Exact identities of the symbolic core, and the Hermite beam-element integrals every
//! finite-element beam model rests on.

use flexlink_codegen::{Expr, Rational};

fn e(text: &str) -> Expr {
    Expr::parse(text).unwrap_or_else(|err| panic!("{text}: {err}"))
}

#[test]
fn expansion_cancels_exactly() {
    assert!(e("x*(y+1) - x*y - x").is_zero());
    assert_eq!(e("(a + b)^2"), e("a^2 + 2*a*b + b^2"));
    assert_eq!(e("(a - b)*(a + b)"), e("a^2 - b^2"));
    assert_eq!(e("l^-1*l"), e("1"));
    assert_eq!(e("x/l^2*l"), e("x*l^-1"));
}

#[test]
fn pythagorean_identity_is_canonical() {
    assert_eq!(e("sin(t)^2 + cos(t)^2"), e("1"));
    assert_eq!(e("cos(t)^4 - sin(t)^4"), e("cos(t)^2 - sin(t)^2"));
    assert_eq!(e("cos(t)^3"), e("cos(t) - sin(t)^2*cos(t)"));
    assert_ne!(e("sin(t)^2"), e("sin(s)^2"));
}

#[test]
fn rationals_stay_exact() {
    let third = e("1/3");
    assert_eq!(&(&third + &third) + &third, e("1"));
    assert_eq!(e("0.1 + 0.2"), e("3/10"));
    // Coefficients far beyond 64 bits must promote, not wrap.
    let big = e("(2*x + 3)^80");
    let value = big.coefficient("x", 0).as_constant().unwrap();
    assert_eq!(value, Rational::integer(3).pow(80).unwrap());
    assert!(value > Rational::integer(i64::MAX));
}

/// Hermite shape functions of one beam element of length `l`, in the seed's convention.
fn hermite() -> (Expr, Expr) {
    let n1 = e("3*(x/l)^2 - 2*(x/l)^3");
    let n2 = e("l*((x/l)^3 - (x/l)^2)");
    (n1, n2)
}

fn integral(f: &Expr) -> Expr {
    f.integrate("x", &e("0"), &e("l")).unwrap()
}

#[test]
fn hermite_element_integrals() {
    let (n1, n2) = hermite();
    assert_eq!(integral(&(&n1 * &n1)), e("13/35*l"));
    assert_eq!(integral(&(&n1 * &n2)), e("-11/210*l^2"));
    assert_eq!(integral(&(&n2 * &n2)), e("1/105*l^3"));
    assert_eq!(integral(&(&e("x") * &n1)), e("7/20*l^2"));
    assert_eq!(integral(&(&e("x") * &n2)), e("-1/20*l^3"));
    let n1xx = n1.diff("x").diff("x");
    let n2xx = n2.diff("x").diff("x");
    assert_eq!(integral(&(&n1xx * &n1xx)), e("12/l^3"));
    assert_eq!(integral(&(&n1xx * &n2xx)), e("-6/l^2"));
    assert_eq!(integral(&(&n2xx * &n2xx)), e("4/l"));
    assert_eq!(integral(&n1), e("1/2*l"));
    assert_eq!(integral(&n2), e("-1/12*l^2"));
}

#[test]
fn shape_functions_satisfy_their_boundary_values() {
    let (n1, n2) = hermite();
    let at = |f: &Expr, x: &str| f.subs("x", &e(x)).unwrap();
    assert_eq!(at(&n1, "l"), e("1"));
    assert_eq!(at(&n1.diff("x"), "l"), e("0"));
    assert_eq!(at(&n2, "l"), e("0"));
    assert_eq!(at(&n2.diff("x"), "l"), e("1"));
    for f in [&n1, &n2] {
        assert!(at(f, "0").is_zero());
        assert!(at(&f.diff("x"), "0").is_zero());
    }
}

#[test]
fn truncation_drops_high_order_terms() {
    let f = e("q1^2*u + q1*q2 + q1*u^3 + 5");
    assert_eq!(f.truncate(&["q1", "q2"], 1), e("q1*u^3 + 5"));
    assert_eq!(f.truncate(&["q1", "q2"], 2), f);
}

#[test]
fn bad_input_is_an_error_not_a_panic() {
    for bad in [
        "x/(x + 1)",
        "x^y",
        "sin(x/2)",
        "sin(x^2)",
        "cos(x + 1)",
        "1/0",
        "x^0.5",
        "foo(x)",
        "[x, y]",
        "3 +",
        "x $ y",
        "(x + 1)^-1",
    ] {
        let err = Expr::parse(bad);
        assert!(err.is_err(), "{bad} should fail");
    }
    let msg = Expr::parse("x/(x + 1)").unwrap_err().to_string();
    assert!(msg.contains("`x + 1`") && msg.starts_with("1:4:"), "{msg}");
    let msg = Expr::parse("y + sin(x^2)").unwrap_err().to_string();
    assert!(msg.contains("sin(x^2)") && msg.contains("1:5"), "{msg}");
    // An integer combination of symbols is an angle, expanded exactly.
    assert_eq!(
        Expr::parse("sin(2*x)").unwrap(),
        Expr::parse("2*sin(x)*cos(x)").unwrap()
    );
}

#[test]
fn exact_evaluation_loses_nothing_to_cancellation() {
    use flexlink_codegen::equations::solve_positive_definite;
    // (x - y)^2 expanded: at x = 1e8 + 1, y = 1e8 the three terms cancel to 1.
    let f = e("x^2 - 2*x*y + y^2");
    let value = |name: &str| if name == "x" { 1e8 + 1.0 } else { 1e8 };
    let exact = f.eval_exact(&|n| Rational::from_f64(value(n))).unwrap();
    assert_eq!(exact, Rational::ONE);
    // The same sum in floating point keeps nothing of it.
    let float = f.eval(&|n| Some(value(n))).unwrap();
    assert!((float - 1.0).abs() > 0.5, "{float}");
    assert_eq!(Rational::from_f64(0.5), Rational::new(1, 2));
    assert!(Rational::from_f64(f64::NAN).is_none());
    let q = |n| Rational::integer(n);
    let m = vec![vec![q(4), q(2)], vec![q(2), q(3)]];
    assert_eq!(
        solve_positive_definite(&m, &[q(2), q(1)]),
        Some(vec![Rational::new(1, 2).unwrap(), q(0)])
    );
    let indefinite = vec![vec![q(1), q(2)], vec![q(2), q(1)]];
    assert_eq!(solve_positive_definite(&indefinite, &[q(1), q(1)]), None);
}
