//! Property tests: the exact operations agree with numerics and with each other.

use flexlink_codegen::{
    symbolic::Atom, symbolic::Monomial, symbolic::TimeCoordinate, Expr, Rational,
};
use proptest::prelude::*;

const SYMBOLS: [&str; 3] = ["x", "y", "t"];

/// A random polynomial in x, y, sin(t), cos(t) with small rational coefficients.
fn polynomial() -> impl Strategy<Value = Expr> {
    let term = (-20i64..20, 1i64..6, 0i32..4, 0i32..3, 0i32..3, 0i32..2);
    prop::collection::vec(term, 0..6).prop_map(|terms| {
        let mut e = Expr::zero();
        for (n, d, px, py, ps, pc) in terms {
            let m = Monomial::atom(Atom::Symbol("x".into()), px)
                .mul(&Monomial::atom(Atom::Symbol("y".into()), py))
                .mul(&Monomial::atom(Atom::Sin("t".into()), ps))
                .mul(&Monomial::atom(Atom::Cos("t".into()), pc));
            e.add_term(m, Rational::new(n, d).unwrap());
        }
        e
    })
}

fn point() -> impl Strategy<Value = [f64; 3]> {
    [-1.5f64..1.5, -1.5f64..1.5, -3.0f64..3.0]
}

fn eval(e: &Expr, p: [f64; 3]) -> f64 {
    e.eval(&|n| SYMBOLS.iter().position(|s| *s == n).map(|i| p[i]))
        .unwrap()
}

fn close(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= tol * (1.0 + a.abs().max(b.abs()))
}

proptest! {
    #[test]
    fn derivative_matches_central_differences(f in polynomial(), p in point(), var in 0usize..3) {
        let h = 1e-5;
        let (mut lo, mut hi) = (p, p);
        lo[var] -= h;
        hi[var] += h;
        let numeric = (eval(&f, hi) - eval(&f, lo)) / (2.0 * h);
        let exact = eval(&f.diff(SYMBOLS[var]), p);
        prop_assert!(close(numeric, exact, 1e-6), "{numeric} vs {exact} for {f}");
    }

    #[test]
    fn product_rule_holds_exactly(a in polynomial(), b in polynomial(), var in 0usize..3) {
        let v = SYMBOLS[var];
        prop_assert_eq!((&a * &b).diff(v), &(&a.diff(v) * &b) + &(&a * &b.diff(v)));
    }

    #[test]
    fn chain_rule_through_substitution(f in polynomial(), g in polynomial()) {
        // d/dx f(x, y := g) = f_x(y := g) + f_y(y := g) * g_x, with g free of y.
        let g = g.subs("y", &Expr::int(2)).unwrap();
        let composed = f.subs("y", &g).unwrap();
        let expected = &f.diff("x").subs("y", &g).unwrap() + &(&f.diff("y").subs("y", &g).unwrap() * &g.diff("x"));
        prop_assert_eq!(composed.diff("x"), expected);
    }

    #[test]
    fn time_derivative_is_the_chain_rule(f in polynomial()) {
        // With x(t) and t(t) = the angle, d/dt f = f_x x' + f_t t'.
        let coords = [TimeCoordinate::named("x"), TimeCoordinate::named("t")];
        let expected = &(&f.diff("x") * &Expr::symbol("x_dot")) + &(&f.diff("t") * &Expr::symbol("t_dot"));
        prop_assert_eq!(f.time_derivative(&coords), expected);
    }

    #[test]
    fn expansion_agrees_with_evaluation(a in polynomial(), b in polynomial(), p in point()) {
        let (va, vb) = (eval(&a, p), eval(&b, p));
        prop_assert!(close(eval(&(&a * &b), p), va * vb, 1e-9));
        prop_assert!(close(eval(&(&a + &b), p), va + vb, 1e-9));
        prop_assert!(close(eval(&a.pow(2).unwrap(), p), va * va, 1e-9));
    }

    #[test]
    fn print_parse_round_trip(f in polynomial()) {
        let text = f.to_string();
        prop_assert_eq!(Expr::parse(&text).unwrap(), f);
    }

    #[test]
    fn integration_matches_quadrature(f in polynomial(), p in point(), upper in 0.1f64..2.0) {
        // 8-point Gauss-Legendre is exact for polynomials of degree <= 15 in x.
        let exact = f.integrate("x", &Expr::int(0), &Expr::symbol("b")).unwrap();
        let value = exact.eval(&|n| match n { "b" => Some(upper), "y" => Some(p[1]), "t" => Some(p[2]), _ => None }).unwrap();
        let (nodes, weights) = gauss_legendre_8();
        let quadrature: f64 = nodes.iter().zip(weights).map(|(s, w)| {
            let x = 0.5 * upper * (s + 1.0);
            0.5 * upper * w * eval(&f, [x, p[1], p[2]])
        }).sum();
        prop_assert!(close(value, quadrature, 1e-11), "{value} vs {quadrature}");
    }
}

fn gauss_legendre_8() -> ([f64; 8], [f64; 8]) {
    let n = [
        0.1834346424956498,
        0.525532409916329,
        0.7966664774136267,
        0.9602898564975363,
    ];
    let w = [
        0.362683783378362,
        0.3137066458778873,
        0.2223810344533745,
        0.1012285362903763,
    ];
    (
        [-n[3], -n[2], -n[1], -n[0], n[0], n[1], n[2], n[3]],
        [w[3], w[2], w[1], w[0], w[0], w[1], w[2], w[3]],
    )
}

proptest! {
    #[test]
    fn parsing_arbitrary_text_never_panics(text in "[xyt0-9+*/^() .,\\-\\[\\]sincos_]{0,24}") {
        let _ = Expr::parse(&text);
    }
}
