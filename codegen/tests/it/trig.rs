//! sin and cos of integer combinations of symbols: the exact expansion agrees with `f64`
//! numerics, satisfies the classical identities structurally, and differentiates in time by
//! the chain rule.

use flexlink_codegen::{
    symbolic::AngleError, symbolic::Atom, symbolic::TimeCoordinate,
    symbolic::MAX_ANGLE_COEFFICIENT, AlgebraError, Expr, Rational,
};
use proptest::prelude::*;

const SYMBOLS: [&str; 3] = ["a1", "a2", "a3"];

fn e(text: &str) -> Expr {
    Expr::parse(text).unwrap_or_else(|err| panic!("{text}: {err}"))
}

fn sin(angle: &Expr) -> Expr {
    Expr::sin_of(angle).unwrap_or_else(|err| panic!("{err}"))
}

fn cos(angle: &Expr) -> Expr {
    Expr::cos_of(angle).unwrap_or_else(|err| panic!("{err}"))
}

/// `sum_i n_i*a_i` with `|n_i| <= max`.
fn combination(coefficients: &[i64]) -> Expr {
    coefficients
        .iter()
        .zip(SYMBOLS)
        .map(|(n, s)| Expr::symbol(s).scale(&Rational::integer(*n)))
        .sum()
}

fn angle(max: i64) -> impl Strategy<Value = Expr> {
    prop::collection::vec(-max..=max, SYMBOLS.len()).prop_map(|n| combination(&n))
}

fn point() -> impl Strategy<Value = [f64; 3]> {
    [-3.5f64..3.5, -3.5f64..3.5, -3.5f64..3.5]
}

fn lookup(p: [f64; 3]) -> impl Fn(&str) -> Option<f64> {
    move |n| SYMBOLS.iter().position(|s| *s == n).map(|i| p[i])
}

fn eval(f: &Expr, p: [f64; 3]) -> f64 {
    f.eval(&lookup(p)).unwrap()
}

/// `sum |c * m(p)|` over the terms: the scale of the rounding error of evaluating `f` at `p`.
fn magnitude(f: &Expr, p: [f64; 3]) -> f64 {
    let env = lookup(p);
    f.terms()
        .map(|(m, c)| {
            m.factors().iter().fold(c.to_f64().abs(), |acc, (atom, k)| {
                let x = env(atom.name()).unwrap();
                let base = match atom {
                    Atom::Symbol(_) => x,
                    Atom::Sin(_) => x.sin(),
                    Atom::Cos(_) => x.cos(),
                };
                acc * base.abs().powi(*k)
            })
        })
        .sum()
}

/// `|a - b| <= tol * (1 + max(|a|, |b|))`: relative for large values, absolute near zero.
fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + a.abs().max(b.abs()))
}

/// `|expanded(p) - expected| <= tol * (1 + sum of |terms|)`: relative to the size of what was
/// summed, which is what rounding in the evaluation is proportional to.
fn agrees(f: &Expr, p: [f64; 3], expected: f64, tol: f64) -> Result<(), TestCaseError> {
    let value = eval(f, p);
    let scale = 1.0 + magnitude(f, p);
    prop_assert!(
        (value - expected).abs() <= tol * scale,
        "{value} vs {expected} (scale {scale}) for {f}"
    );
    Ok(())
}

#[test]
fn classical_formulas_are_structural() {
    // sin(a + b) - (sin a cos b + cos a sin b) is the zero expression, not merely numerically 0.
    assert!((sin(&e("a + b")) - e("sin(a)*cos(b) + cos(a)*sin(b)")).is_zero());
    assert_eq!(cos(&e("a + b")), e("cos(a)*cos(b) - sin(a)*sin(b)"));
    assert_eq!(sin(&e("a - b")), e("sin(a)*cos(b) - cos(a)*sin(b)"));
    assert_eq!(cos(&e("2*t")), e("1 - 2*sin(t)^2"));
    assert_eq!(cos(&e("2*t")), e("cos(t)^2 - sin(t)^2"));
    assert_eq!(cos(&e("3*t")), e("4*cos(t)^3 - 3*cos(t)"));
    assert_eq!(
        sin(&e("-3*x + y")),
        e("sin(y)*(4*cos(x)^3 - 3*cos(x)) - cos(y)*(3*sin(x) - 4*sin(x)^3)")
    );
    // A two-link arm: link 2's base frame turns by theta1 + a4 + theta2.
    let turn = e("theta1 + a4 + theta2");
    let expected = &(&sin(&e("theta1 + a4")) * &cos(&e("theta2")))
        + &(&cos(&e("theta1 + a4")) * &sin(&e("theta2")));
    assert_eq!(sin(&turn), expected);
    assert_eq!(
        &sin(&turn).pow(2).unwrap() + &cos(&turn).pow(2).unwrap(),
        Expr::int(1)
    );
}

#[test]
fn rotation_pair_matches_the_separate_calls() {
    let turn = e("theta1 - 2*theta2");
    let (s, c) = Expr::sin_cos_of(&turn).unwrap();
    assert_eq!((s, c), (sin(&turn), cos(&turn)));
    let err = Expr::sin_cos_of(&e("theta + 1")).unwrap_err();
    assert_eq!(
        err.to_string(),
        "`rot(theta + 1)`: constant term `1` is not allowed; sin and cos take an integer \
         combination of symbols, such as `theta1 + theta2` or `2*theta`"
    );
}

#[test]
fn the_largest_multiple_is_exact() {
    let n = MAX_ANGLE_COEFFICIENT as i64;
    let t = Expr::symbol("t");
    let full = cos(&t.scale(&Rational::integer(n)));
    let half = t.scale(&Rational::integer(n / 2));
    // cos(2u) = 1 - 2 sin(u)^2, with coefficients beyond 64 bits kept exact.
    assert_eq!(
        full,
        &Expr::int(1) - &sin(&half).pow(2).unwrap().scale(&2.into())
    );
    assert_eq!(full.len(), 33);
    let too_big = t.scale(&Rational::integer(n + 1));
    assert!(matches!(
        Expr::cos_of(&too_big),
        Err(AlgebraError::TrigCombination {
            reason: AngleError::CoefficientTooLarge { .. },
            ..
        })
    ));
}

proptest! {
    #[test]
    fn expansion_evaluates_to_sin_and_cos(a in angle(4), p in point()) {
        let x = eval(&a, p);
        let (s, c) = (eval(&sin(&a), p), eval(&cos(&a), p));
        prop_assert!(close(s, x.sin(), 1e-12), "{s} vs {} for sin({a})", x.sin());
        prop_assert!(close(c, x.cos(), 1e-12), "{c} vs {} for cos({a})", x.cos());
    }

    #[test]
    fn larger_multiples_evaluate_within_rounding(a in angle(6), p in point()) {
        // Coefficients grow like 2.4^n per symbol, so rounding grows with the summed terms.
        let x = eval(&a, p);
        agrees(&sin(&a), p, x.sin(), 1e-12)?;
        agrees(&cos(&a), p, x.cos(), 1e-12)?;
    }

    #[test]
    fn single_multiples_evaluate_up_to_the_limit(n in -64i64..=64, x in -3.5f64..3.5) {
        let a = combination(&[n]);
        let p = [x, 0.0, 0.0];
        let nx = n as f64 * x;
        agrees(&sin(&a), p, nx.sin(), 1e-12)?;
        agrees(&cos(&a), p, nx.cos(), 1e-12)?;
    }

    #[test]
    fn sum_formulas_hold_exactly(a in angle(3), b in angle(3)) {
        let sum = &a + &b;
        let (sa, ca, sb, cb) = (sin(&a), cos(&a), sin(&b), cos(&b));
        prop_assert_eq!(sin(&sum), &(&sa * &cb) + &(&ca * &sb));
        prop_assert_eq!(cos(&sum), &(&ca * &cb) - &(&sa * &sb));
        let difference = &a - &b;
        prop_assert_eq!(sin(&difference), &(&sa * &cb) - &(&ca * &sb));
        prop_assert_eq!(cos(&difference), &(&ca * &cb) + &(&sa * &sb));
    }

    #[test]
    fn multiples_compose(n in -32i64..=32, m in -32i64..=32) {
        let (u, v) = (combination(&[n]), combination(&[m]));
        let w = combination(&[n + m]);
        prop_assert_eq!(sin(&w), &(&sin(&u) * &cos(&v)) + &(&cos(&u) * &sin(&v)));
        prop_assert_eq!(cos(&w), &(&cos(&u) * &cos(&v)) - &(&sin(&u) * &sin(&v)));
    }

    #[test]
    fn pythagoras_of_a_sum(a in angle(4)) {
        prop_assert_eq!(&sin(&a).pow(2).unwrap() + &cos(&a).pow(2).unwrap(), Expr::int(1));
    }

    #[test]
    fn double_angle(a in angle(4)) {
        let twice = a.scale(&2.into());
        prop_assert_eq!(sin(&twice), (&sin(&a) * &cos(&a)).scale(&2.into()));
        prop_assert_eq!(cos(&twice), &Expr::int(1) - &sin(&a).pow(2).unwrap().scale(&2.into()));
    }

    #[test]
    fn sin_is_odd_and_cos_even(a in angle(6)) {
        prop_assert_eq!(sin(&-&a), -sin(&a));
        prop_assert_eq!(cos(&-&a), cos(&a));
    }

    #[test]
    fn time_derivative_is_the_chain_rule(a in angle(4)) {
        let coordinates = SYMBOLS.map(TimeCoordinate::named);
        let rate = a.time_derivative(&coordinates);
        prop_assert_eq!(sin(&a).time_derivative(&coordinates), &cos(&a) * &rate);
        prop_assert_eq!(cos(&a).time_derivative(&coordinates), -(&sin(&a) * &rate));
    }

    #[test]
    fn time_derivative_matches_finite_differences(
        a in angle(3),
        amplitude in [-2.0f64..2.0, -2.0f64..2.0, -2.0f64..2.0],
        omega in [0.2f64..3.0, 0.2f64..3.0, 0.2f64..3.0],
        phase in [-3.0f64..3.0, -3.0f64..3.0, -3.0f64..3.0],
        t in -2.0f64..2.0,
    ) {
        // Trajectories a_i(t) = A_i sin(w_i t + phi_i).
        let at = |t: f64| std::array::from_fn::<f64, 3, _>(|i| amplitude[i] * (omega[i] * t + phase[i]).sin());
        let velocity: [f64; 3] = std::array::from_fn(|i| amplitude[i] * omega[i] * (omega[i] * t + phase[i]).cos());
        let acceleration: [f64; 3] = std::array::from_fn(|i| -omega[i] * omega[i] * at(t)[i]);
        let state = |n: &str| {
            SYMBOLS.iter().enumerate().find_map(|(i, s)| {
                if n == *s { Some(at(t)[i]) }
                else if n.strip_prefix(s) == Some("_dot") { Some(velocity[i]) }
                else if n.strip_prefix(s) == Some("_ddot") { Some(acceleration[i]) }
                else { None }
            })
        };
        let coordinates = SYMBOLS.map(TimeCoordinate::named);
        let f = sin(&a);
        let first = f.time_derivative(&coordinates);
        let second = first.time_derivative(&coordinates);
        let h = 1e-4;
        let (lo, mid, hi) = (eval(&f, at(t - h)), eval(&f, at(t)), eval(&f, at(t + h)));
        let numeric_first = (hi - lo) / (2.0 * h);
        let numeric_second = (hi - 2.0 * mid + lo) / (h * h);
        let (exact_first, exact_second) = (first.eval(&state).unwrap(), second.eval(&state).unwrap());
        // A rate of up to 3 * 2 * 3 * 3 = 54 rad/s: errors O(h^2 * rate^3) and O(eps / h^2).
        prop_assert!((numeric_first - exact_first).abs() <= 1e-6 * (1.0 + exact_first.abs()) + 1e-8 * 54f64.powi(3), "{numeric_first} vs {exact_first}");
        prop_assert!((numeric_second - exact_second).abs() <= 1e-3 * (1.0 + exact_second.abs()) + 1e-8 * 54f64.powi(4), "{numeric_second} vs {exact_second}");
    }

    #[test]
    fn two_link_turn_rate(p in point(), v in point()) {
        // d/dt sin(a1 + a2) = cos(a1 + a2) (a1' + a2'), structurally and numerically.
        let turn = e("a1 + a2");
        let coordinates = SYMBOLS.map(TimeCoordinate::named);
        let rate = sin(&turn).time_derivative(&coordinates);
        prop_assert_eq!(&rate, &(&cos(&turn) * &e("a1_dot + a2_dot")));
        let h = 1e-6;
        let path = |t: f64| [p[0] + v[0] * t, p[1] + v[1] * t, p[2]];
        let numeric = ((p[0] + p[1] + (v[0] + v[1]) * h).sin() - (p[0] + p[1] - (v[0] + v[1]) * h).sin()) / (2.0 * h);
        let through_expansion = (eval(&sin(&turn), path(h)) - eval(&sin(&turn), path(-h))) / (2.0 * h);
        let exact = rate.eval(&|n| match n {
            "a1" => Some(p[0]), "a2" => Some(p[1]),
            "a1_dot" => Some(v[0]), "a2_dot" => Some(v[1]),
            _ => None,
        }).unwrap();
        prop_assert!((numeric - exact).abs() <= 1e-7 * (1.0 + exact.abs()), "{numeric} vs {exact}");
        prop_assert!((through_expansion - exact).abs() <= 1e-7 * (1.0 + exact.abs()), "{through_expansion} vs {exact}");
    }

    #[test]
    fn refused_arguments_are_typed(n in 1i64..40, d in 2i64..9, k in 65i64..100_000, c in 1i64..50) {
        let x = Expr::symbol("x");
        let reason = |argument: &Expr| match Expr::sin_of(argument) {
            Err(AlgebraError::TrigCombination { function, argument: printed, reason }) => {
                assert_eq!(function, "sin");
                assert_eq!(printed, argument.to_string());
                Some(reason)
            }
            _ => None,
        };
        let fraction = x.scale(&Rational::new(n * d + 1, d).unwrap());
        let r = reason(&fraction);
        prop_assert!(matches!(r, Some(AngleError::NonIntegerCoefficient { .. })), "{:?}", r);
        let shifted = &x + &Expr::int(c);
        let r = reason(&shifted);
        prop_assert!(matches!(r, Some(AngleError::ConstantTerm { .. })), "{:?}", r);
        let large = x.scale(&Rational::integer(k));
        let r = reason(&large);
        prop_assert!(matches!(r, Some(AngleError::CoefficientTooLarge { .. })), "{:?}", r);
        let product = &x * &Expr::symbol("l");
        let r = reason(&product);
        prop_assert!(matches!(r, Some(AngleError::NonLinearTerm { .. })), "{:?}", r);
    }
}
