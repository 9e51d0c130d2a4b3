//! The mesh of a model with element equations as every printer prints it, decided once: the
//! element count, the coordinates of one element, the degree-of-freedom rule that places them
//! in the model (the emitted `element_dof`), the selecting coordinate, and the program of the
//! mesh nodes (`lower` and `span` over the parameters), lowered from the one DAG
//! [`crate::lower::element::MeshKernels::geometry`].

use crate::emit::error::EmitError;
use crate::lower::element::MeshKernels;
use crate::mechanics::element::LOCAL;
use crate::mechanics::{ElementEquations, EquationsOfMotion};
use crate::plan::functions::dag_program;
use crate::plan::program::{Operand, Program};

/// An integer expression of the emitted element lookup, over the function's integer
/// arguments and locals (`e`, `i`, `node`) and the model's constants.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum IntExpr {
    /// An argument or local.
    Var(&'static str),
    /// A number.
    Literal(usize),
    /// A constant of the model, e.g. `FIELD_START` (each printer spells it).
    Const(&'static str),
    /// `a + b`.
    Add(Box<IntExpr>, Box<IntExpr>),
    /// `a - b`.
    Sub(Box<IntExpr>, Box<IntExpr>),
    /// `a * b`.
    Mul(Box<IntExpr>, Box<IntExpr>),
    /// `a / b`, rounded down.
    Div(Box<IntExpr>, Box<IntExpr>),
    /// `a % b`.
    Rem(Box<IntExpr>, Box<IntExpr>),
}

impl IntExpr {
    /// How tightly the operation binds: sums 1, products 2, leaves 3.
    pub(crate) fn precedence(&self) -> u8 {
        match self {
            IntExpr::Add(..) | IntExpr::Sub(..) => 1,
            IntExpr::Mul(..) | IntExpr::Div(..) | IntExpr::Rem(..) => 2,
            _ => 3,
        }
    }

    /// Its value, with `var` and `konst` giving the names' values.
    #[cfg(test)]
    pub(crate) fn eval(&self, var: &dyn Fn(&str) -> usize, konst: &dyn Fn(&str) -> usize) -> usize {
        let e = |x: &IntExpr| x.eval(var, konst);
        match self {
            IntExpr::Var(n) => var(n),
            IntExpr::Literal(k) => *k,
            IntExpr::Const(n) => konst(n),
            IntExpr::Add(a, b) => e(a) + e(b),
            IntExpr::Sub(a, b) => e(a) - e(b),
            IntExpr::Mul(a, b) => e(a) * e(b),
            IntExpr::Div(a, b) => e(a) / e(b),
            IntExpr::Rem(a, b) => e(a) % e(b),
        }
    }
}

fn bx(e: IntExpr) -> Box<IntExpr> {
    Box::new(e)
}

/// Where coordinate `i` of element `e` goes in the model: the first [`DofRule::local`] are the
/// deflection and slope of the element's two nodes (none at the clamped node 0), the rest the
/// model's coordinates that are not the field's (`ELEMENT_OTHERS`).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct DofRule {
    /// The number of the field's coordinates in one element (two nodes, two each).
    pub(crate) local: usize,
    /// The element's node that coordinate `i < local` belongs to: `e + i / 2`.
    pub(crate) node: IntExpr,
    /// The model coordinate of that node's entry, `node > 0`:
    /// `FIELD_START + 2 * (node - 1) + i % 2`.
    pub(crate) field: IntExpr,
    /// The index into `ELEMENT_OTHERS` of coordinate `i >= local`: `i - local`.
    pub(crate) other: IntExpr,
}

impl DofRule {
    /// The rule of the beam element [`crate::mechanics::ElementEquations::dof`] follows.
    pub(crate) fn beam() -> DofRule {
        use IntExpr::{Add, Const, Div, Literal, Mul, Rem, Sub, Var};
        DofRule {
            local: LOCAL,
            node: Add(bx(Var("e")), bx(Div(bx(Var("i")), bx(Literal(2))))),
            field: Add(
                bx(Add(
                    bx(Const("FIELD_START")),
                    bx(Mul(
                        bx(Literal(2)),
                        bx(Sub(bx(Var("node")), bx(Literal(1)))),
                    )),
                )),
                bx(Rem(bx(Var("i")), bx(Literal(2)))),
            ),
            other: Sub(bx(Var("i")), bx(Literal(LOCAL))),
        }
    }

    /// The model coordinate of coordinate `i` of element `e` under this rule.
    #[cfg(test)]
    pub(crate) fn dof(&self, el: &ElementEquations, e: usize, i: usize) -> Option<usize> {
        let konst = |n: &str| match n {
            "FIELD_START" => el.field_start,
            _ => 0,
        };
        if i < self.local {
            let node = self.node.eval(&|n| if n == "e" { e } else { i }, &konst);
            let vars = |n: &str| match n {
                "e" => e,
                "node" => node,
                _ => i,
            };
            (node > 0).then(|| self.field.eval(&vars, &konst))
        } else {
            let k = self.other.eval(&|n| if n == "e" { e } else { i }, &konst);
            el.global.get(k).copied()
        }
    }
}

/// The mesh of a model with element equations, as printed.
#[derive(Clone, Debug)]
pub(crate) struct ElementMesh {
    /// The number of elements.
    pub(crate) elements: usize,
    /// The coordinates of one element.
    pub(crate) ne: usize,
    /// The model index of the field's first coordinate.
    pub(crate) field_start: usize,
    /// The model indices of the element coordinates after the field's.
    pub(crate) others: Vec<usize>,
    /// The model coordinate that selects the particle's element, if there is a particle.
    pub(crate) selecting: Option<usize>,
    /// The element coordinate of the particle, what its `s_e` is computed from.
    pub(crate) at: usize,
    /// Where each element coordinate goes.
    pub(crate) dof: DofRule,
    /// The statements computing the mesh's lower end and span.
    pub(crate) nodes: Program,
    /// The lower end, valid after [`ElementMesh::nodes`].
    pub(crate) lower: Operand,
    /// The span, valid after [`ElementMesh::nodes`].
    pub(crate) span: Operand,
}

impl ElementMesh {
    /// The mesh of `el`; an error when its nodes move with the state.
    pub(crate) fn new(
        eom: &EquationsOfMotion,
        el: &ElementEquations,
        kernels: &MeshKernels,
        limit: usize,
    ) -> Result<ElementMesh, EmitError> {
        let geometry = &kernels.geometry;
        let nodes = dag_program(geometry, &geometry.dag, limit);
        if nodes.reads[1..].iter().any(|r| *r) {
            return Err(EmitError::MovingMesh {
                model: eom.name.clone(),
            });
        }
        let outputs = geometry.dag.outputs();
        let (lower, span) = (
            nodes.operands[outputs[0]].clone(),
            nodes.operands[outputs[1]].clone(),
        );
        Ok(ElementMesh {
            elements: el.elements,
            ne: el.coordinates.len(),
            field_start: el.field_start,
            others: el.global.clone(),
            selecting: el.particle.as_ref().and_then(|(c, _)| el.dof(0, *c)),
            at: el.particle.as_ref().map_or(0, |(c, _)| *c),
            dof: DofRule::beam(),
            nodes,
            lower,
            span,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_emitted_rule_places_every_coordinate_as_the_equations_do() {
        let text = include_str!("../../../tests/ui/mesh_model.flex");
        let eom = EquationsOfMotion::from_source(text).expect("model derives");
        let el = eom.elements().expect("element equations");
        let rule = DofRule::beam();
        for e in 0..el.elements {
            for i in 0..el.coordinates.len() + 2 {
                assert_eq!(
                    rule.dof(el, e, i),
                    el.dof(e, i),
                    "element {e}, coordinate {i}"
                );
            }
        }
    }
}
