//! C99 syntax: a small tree of statements and blocks that one printer indents and braces, the
//! model's C names, and the printing of a [`Program`]'s statements as C. No text is assembled by
//! counting braces: a block owns its braces, a statement is one line.

use std::collections::BTreeSet;
use std::fmt::Write as _;

use crate::emit::tokens::{coordinate_const, input_const, output_const};
use crate::plan::mesh::IntExpr;
use crate::plan::program::{Index, Op, Operand, Place, Program, Stmt};

/// One C statement or block.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum C {
    /// One line, printed as given at the current indentation.
    Line(String),
    /// `head {`, the body indented, `}`.
    Block(String, Vec<C>),
}

/// A line.
pub(crate) fn line(text: impl Into<String>) -> C {
    C::Line(text.into())
}

/// A block.
pub(crate) fn block(head: impl Into<String>, body: Vec<C>) -> C {
    C::Block(head.into(), body)
}

/// One function definition, its prototype the same signature.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Function {
    /// Documentation, printed as a `/** */` comment above the prototype (or the definition of
    /// a `static` function).
    pub(crate) doc: String,
    /// Return type and name with the parameter list, e.g. `void m_eval(const m_params *p)`.
    pub(crate) signature: String,
    /// The statements.
    pub(crate) body: Vec<C>,
    /// Private to the source file.
    pub(crate) is_static: bool,
}

/// Prints statements at `depth` levels of four spaces.
pub(crate) fn print(out: &mut String, stmts: &[C], depth: usize) {
    let pad = "    ".repeat(depth);
    for s in stmts {
        match s {
            C::Line(text) => {
                let _ = writeln!(out, "{pad}{text}");
            }
            C::Block(head, body) => {
                let _ = writeln!(out, "{pad}{head} {{");
                print(out, body, depth + 1);
                let _ = writeln!(out, "{pad}}}");
            }
        }
    }
}

/// A `/** ... */` comment wrapped at 100 columns, at `depth`.
pub(crate) fn comment(out: &mut String, text: &str, depth: usize) {
    let pad = "    ".repeat(depth);
    let words: Vec<&str> = text.split_whitespace().collect();
    let mut lines: Vec<String> = vec![String::new()];
    for w in words {
        let last = lines.last_mut().map_or(0, |l| l.len());
        if last > 0 && pad.len() + 4 + last + 1 + w.len() > 100 {
            lines.push(String::new());
        }
        if let Some(l) = lines.last_mut() {
            if !l.is_empty() {
                l.push(' ');
            }
            l.push_str(w);
        }
    }
    if lines.len() == 1 && pad.len() + lines[0].len() + 7 <= 100 {
        let _ = writeln!(out, "{pad}/** {} */", lines[0]);
        return;
    }
    let _ = writeln!(out, "{pad}/**");
    for l in lines {
        let _ = writeln!(out, "{pad} * {l}");
    }
    let _ = writeln!(out, "{pad} */");
}

/// A signature on one line when it fits in 100 columns, else one parameter per line.
pub(crate) fn signature(text: &str) -> String {
    if text.len() <= 98 {
        return text.to_string();
    }
    let Some(open) = text.find('(') else {
        return text.to_string();
    };
    let (head, rest) = text.split_at(open + 1);
    let inner = rest.strip_suffix(')').unwrap_or(rest);
    let mut params = Vec::new();
    let (mut depth, mut start) = (0usize, 0usize);
    for (i, ch) in inner.char_indices() {
        match ch {
            '(' | '[' => depth += 1,
            ')' | ']' => depth = depth.saturating_sub(1),
            ',' if depth == 0 => {
                params.push(inner[start..i].trim());
                start = i + 1;
            }
            _ => {}
        }
    }
    params.push(inner[start..].trim());
    format!("{head}\n    {})", params.join(",\n    "))
}

/// Prints a function definition.
pub(crate) fn print_function(out: &mut String, f: &Function) {
    if f.is_static {
        comment(out, &f.doc, 0);
        let _ = writeln!(out, "{} {{", signature(&format!("static {}", f.signature)));
    } else {
        let _ = writeln!(out, "{} {{", signature(&f.signature));
    }
    print(out, &f.body, 1);
    out.push_str("}\n\n");
}

/// The C names of one model: everything is prefixed by the model's name, as C has one
/// namespace.
#[derive(Clone, Debug)]
pub(crate) struct CNames {
    /// The model's name, the prefix of types and functions, e.g. `beam_particle`.
    pub(crate) prefix: String,
    /// The prefix of macros, e.g. `BEAM_PARTICLE_`.
    pub(crate) upper: String,
    /// Whether the model has named outputs (C has no empty arrays).
    pub(crate) has_outputs: bool,
}

/// The qualifier every pointer argument carries: `restrict` in C, `__restrict` in C++.
pub(crate) const RESTRICT: &str = "FLEXLINK_RESTRICT";

impl CNames {
    /// The names of the model `name`.
    pub(crate) fn new(name: &str, has_outputs: bool) -> CNames {
        CNames {
            prefix: name.to_string(),
            upper: format!("{}_", name.to_uppercase()),
            has_outputs,
        }
    }

    /// A type or function of the model, e.g. `beam_particle_eval`.
    pub(crate) fn item(&self, name: &str) -> String {
        format!("{}_{name}", self.prefix)
    }

    /// A macro of the model, e.g. `BEAM_PARTICLE_THETA` from `THETA`.
    pub(crate) fn konst(&self, name: &str) -> String {
        format!("{}{name}", self.upper)
    }

    /// An index as C.
    fn index(&self, i: &Index) -> String {
        match i {
            Index::Coordinate(n) => self.konst(&coordinate_const(n).to_string()),
            Index::Input(n) => self.konst(&input_const(n).to_string()),
            Index::Output(n) => self.konst(&output_const(n).to_string()),
            Index::Literal(k) => k.to_string(),
        }
    }

    /// A place as C: struct arguments are pointers (`p->l`, `out->mass[..][..]`).
    pub(crate) fn place(&self, p: &Place) -> String {
        let mut s = if p.deref {
            format!("*{}", p.root)
        } else {
            p.root.to_string()
        };
        if let Some(f) = &p.field {
            let _ = write!(s, "->{f}");
        }
        for i in &p.index {
            let _ = write!(s, "[{}]", self.index(i));
        }
        s
    }

    /// An integer expression of the plan as C, parenthesized where precedence needs it.
    pub(crate) fn int_expr(&self, e: &IntExpr) -> String {
        let child = |c: &IntExpr, tighter: bool| {
            let t = self.int_expr(c);
            if c.precedence() < e.precedence() || (tighter && c.precedence() == e.precedence()) {
                format!("({t})")
            } else {
                t
            }
        };
        let binary = |a: &IntExpr, op: &str, b: &IntExpr, tighter: bool| {
            format!("{} {op} {}", child(a, false), child(b, tighter))
        };
        match e {
            IntExpr::Var(n) => n.to_string(),
            IntExpr::Literal(k) => k.to_string(),
            IntExpr::Const(n) => self.konst(n),
            IntExpr::Add(a, b) => binary(a, "+", b, false),
            IntExpr::Sub(a, b) => binary(a, "-", b, true),
            IntExpr::Mul(a, b) => binary(a, "*", b, true),
            IntExpr::Div(a, b) => binary(a, "/", b, true),
            IntExpr::Rem(a, b) => binary(a, "%", b, true),
        }
    }

    /// An operand as C.
    pub(crate) fn operand(&self, o: &Operand) -> String {
        match o {
            Operand::Temp(k) => format!("t{k}"),
            Operand::Shared(k) => format!("t[{k}]"),
            Operand::Const(c) => literal(*c),
            Operand::Place(p) => self.place(p),
        }
    }

    /// An operation as a C expression.
    fn operation(&self, op: &Op) -> String {
        let o = |a: &Operand| self.operand(a);
        match op {
            Op::Add(a, b) => format!("{} + {}", o(a), o(b)),
            Op::Sub(a, b) => format!("{} - {}", o(a), o(b)),
            Op::Mul(a, b) => format!("{} * {}", o(a), o(b)),
            Op::Div(a, b) => format!("{} / {}", o(a), o(b)),
            Op::Neg(a) => match a {
                Operand::Const(c) if c.is_sign_negative() => format!("-({})", o(a)),
                _ => format!("-{}", o(a)),
            },
            Op::Sin(a) => format!("sin({})", o(a)),
            Op::Cos(a) => format!("cos({})", o(a)),
        }
    }

    /// One statement; `call` is the call of part `k`.
    fn statement(&self, s: &Stmt, call: &dyn Fn(usize) -> String) -> C {
        line(match s {
            Stmt::Let(k, op) => format!("const double t{k} = {};", self.operation(op)),
            Stmt::Store(slot, k) => format!("t[{slot}] = t{k};"),
            Stmt::Part(k) => call(*k),
            Stmt::Assign(p, v) => format!("{} = {};", self.place(p), self.operand(v)),
            Stmt::AddAssign(p, v) => format!("{} += {};", self.place(p), self.operand(v)),
        })
    }

    /// The C statements of a program and its parts as static functions named `name_part<k>`
    /// taking `params` (declarations) and called with `args`.
    pub(crate) fn program(
        &self,
        program: &Program,
        name: &str,
        params: &[Param],
        args: &str,
    ) -> (Vec<C>, Vec<Function>) {
        let part = |k: usize| self.item(&format!("{name}_part{k}"));
        let call = |k: usize| format!("{}({args}, t);", part(k));
        let mut stmts = Vec::new();
        if !program.parts.is_empty() {
            stmts.push(line(format!("double t[{}];", program.shared)));
        }
        stmts.extend(program.statements.iter().map(|s| self.statement(s, &call)));
        let helpers = program
            .parts
            .iter()
            .enumerate()
            .map(|(k, body)| {
                let mut all: Vec<String> = params.iter().map(|p| p.decl.clone()).collect();
                all.push(format!("double *{RESTRICT} t"));
                let mut stmts = unused(params, &roots(body));
                stmts.extend(body.iter().map(|s| self.statement(s, &call)));
                Function {
                    doc: format!(
                        "Part {k} of `{}`, split to keep functions small.",
                        self.item(name)
                    ),
                    signature: format!("void {}({})", part(k), all.join(", ")),
                    body: stmts,
                    is_static: true,
                }
            })
            .collect();
        (stmts, helpers)
    }
}

/// A `double` literal that reads back to the same value.
pub(crate) fn literal(v: f64) -> String {
    // `{:?}` is the shortest text that round-trips and always has a `.` or an exponent.
    format!("{v:?}")
}

/// The argument names the statements read or write.
pub(crate) fn roots(stmts: &[Stmt]) -> BTreeSet<&'static str> {
    let mut set = BTreeSet::new();
    let mut add = |o: &Operand| {
        if let Operand::Place(p) = o {
            set.insert(p.root);
        }
    };
    for s in stmts {
        match s {
            Stmt::Let(_, op) => match op {
                Op::Add(a, b) | Op::Sub(a, b) | Op::Mul(a, b) | Op::Div(a, b) => {
                    add(a);
                    add(b);
                }
                Op::Neg(a) | Op::Sin(a) | Op::Cos(a) => add(a),
            },
            Stmt::Assign(p, v) | Stmt::AddAssign(p, v) => {
                add(&Operand::Place(p.clone()));
                add(v);
            }
            Stmt::Store(..) | Stmt::Part(_) => {}
        }
    }
    set
}

/// `(void)x;` for each parameter whose name is not in `used`, so that `-Wunused-parameter`
/// stays quiet about arguments a kernel does not need.
pub(crate) fn unused(params: &[Param], used: &BTreeSet<&str>) -> Vec<C> {
    params
        .iter()
        .filter(|p| !used.contains(p.name))
        .map(|p| line(format!("(void){};", p.name)))
        .collect()
}

/// One parameter of a C function: its name and its declaration.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Param {
    /// E.g. `q`.
    pub(crate) name: &'static str,
    /// E.g. `const double *FLEXLINK_RESTRICT q`.
    pub(crate) decl: String,
}

impl Param {
    /// A parameter.
    pub(crate) fn new(name: &'static str, decl: String) -> Param {
        Param { name, decl }
    }
}

/// The declarations joined as a parameter list.
pub(crate) fn list(params: &[Param]) -> String {
    params
        .iter()
        .map(|p| p.decl.as_str())
        .collect::<Vec<_>>()
        .join(", ")
}

/// The names joined as call arguments.
pub(crate) fn args(params: &[Param]) -> String {
    params.iter().map(|p| p.name).collect::<Vec<_>>().join(", ")
}
