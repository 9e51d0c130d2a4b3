//! LaTeX rendering of canonical expressions, for pasting derived equations into a paper.

use crate::algebra::poly::{Atom, Expr, Monomial};

const GREEK: [&str; 24] = [
    "alpha", "beta", "gamma", "delta", "epsilon", "zeta", "eta", "theta", "iota", "kappa",
    "lambda", "mu", "nu", "xi", "pi", "rho", "sigma", "tau", "upsilon", "phi", "chi", "psi",
    "omega", "varphi",
];

/// `theta_dot` -> `\dot{\theta}`, `q1` -> `q_{1}`, `rho_a` -> `\rho_{a}`, `ei` -> `ei`.
pub fn latex_symbol(name: &str) -> String {
    for (suffix, accent) in [("_ddot", "\\ddot"), ("_dot", "\\dot")] {
        if let Some(base) = name.strip_suffix(suffix) {
            let inner = latex_symbol(base);
            // Put the accent on the letter, not on the subscript: \dot{q}_{1}.
            return match inner.split_once("_{") {
                Some((head, tail)) => format!("{accent}{{{head}}}_{{{tail}"),
                None => format!("{accent}{{{inner}}}"),
            };
        }
    }
    let (head, sub) = match name.split_once('_') {
        Some((h, s)) => (h, Some(s.to_string())),
        None => {
            let digits = name.trim_start_matches(|c: char| !c.is_ascii_digit());
            if !digits.is_empty()
                && digits.len() < name.len()
                && digits.chars().all(|c| c.is_ascii_digit())
            {
                (&name[..name.len() - digits.len()], Some(digits.to_string()))
            } else {
                (name, None)
            }
        }
    };
    let head = if GREEK.contains(&head) {
        format!("\\{head}")
    } else {
        head.to_string()
    };
    match sub {
        Some(s) => format!("{head}_{{{}}}", s.replace('_', ",")),
        None => head,
    }
}

fn atom_latex(atom: &Atom) -> String {
    match atom {
        Atom::Symbol(n) => latex_symbol(n),
        Atom::Sin(n) => format!("\\sin {}", latex_symbol(n)),
        Atom::Cos(n) => format!("\\cos {}", latex_symbol(n)),
    }
}

fn power(base: String, exponent: i32, is_trig: bool) -> String {
    match (exponent, is_trig) {
        (1, _) => base,
        (e, true) => base.replacen(' ', &format!("^{{{e}}} "), 1),
        (e, false) => format!("{base}^{{{e}}}"),
    }
}

fn monomial_latex(m: &Monomial) -> (String, String) {
    let (mut numer, mut denom) = (Vec::new(), Vec::new());
    for (atom, e) in m.factors() {
        if *e > 0 {
            numer.push(power(atom_latex(atom), *e, atom.is_trig()));
        } else {
            denom.push(power(atom_latex(atom), -*e, atom.is_trig()));
        }
    }
    (numer.join(" "), denom.join(" "))
}

impl Expr {
    /// The expression in LaTeX math mode, with negative powers as fractions.
    pub fn to_latex(&self) -> String {
        if self.is_zero() {
            return "0".into();
        }
        let mut out = String::new();
        for (i, (m, c)) in self
            .terms()
            .collect::<Vec<_>>()
            .into_iter()
            .rev()
            .enumerate()
        {
            let negative = c.is_negative();
            out.push_str(match (i, negative) {
                (0, true) => "-",
                (0, false) => "",
                (_, true) => " - ",
                (_, false) => " + ",
            });
            let c = c.abs();
            let (num, den) = c
                .to_string()
                .split_once('/')
                .map(|(a, b)| (a.to_string(), b.to_string()))
                .unwrap_or((c.to_string(), "1".into()));
            let (mnum, mden) = monomial_latex(m);
            if mden.is_empty() && den != "1" {
                // A plain rational coefficient reads best in front: \frac{13}{35} l \rho_{a}.
                out.push_str(&format!("\\frac{{{num}}}{{{den}}}"));
                if !mnum.is_empty() {
                    out.push(' ');
                    out.push_str(&mnum);
                }
                continue;
            }
            let top = match (num.as_str(), mnum.is_empty()) {
                ("1", false) => mnum,
                (_, true) => num,
                (_, false) => format!("{num} {mnum}"),
            };
            let bottom = match (den.as_str(), mden.is_empty()) {
                ("1", true) => String::new(),
                ("1", false) => mden,
                (_, true) => den,
                (_, false) => format!("{den} {mden}"),
            };
            if bottom.is_empty() {
                out.push_str(&top);
            } else {
                out.push_str(&format!("\\frac{{{top}}}{{{bottom}}}"));
            }
        }
        out
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn symbols_and_fractions() {
        assert_eq!(latex_symbol("theta_dot"), "\\dot{\\theta}");
        assert_eq!(latex_symbol("q1_dot"), "\\dot{q}_{1}");
        assert_eq!(latex_symbol("rho_a"), "\\rho_{a}");
        let e = Expr::parse("13/35*l*rho_a - 12*ei/l^3 + sin(theta)^2*g").unwrap();
        assert_eq!(
            e.to_latex(),
            "\\frac{13}{35} l \\rho_{a} + g \\sin^{2} \\theta - \\frac{12 ei}{l^{3}}"
        );
    }
}
