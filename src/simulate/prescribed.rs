//! `[prescribed]` in scenarios: coordinates that follow a law of time (`theta = "EXPR of t"`).
//! The law's velocity and acceleration are its exact time derivatives, taken on the
//! expression ([`super::derivative`]), never by differences; the run itself is
//! [`crate::rheonomic::Rheonomic`].

use flexlink_codegen::language::Ast;

use super::derivative::derivative;
use super::expr::{compile, Compiled};
use super::scenario::{Scenario, ScenarioError, Value};
use super::setup::{located, names_list, parse_error};
use crate::dynamics::Dynamics;
use crate::model::{Allocator, DefaultAllocator, Dim, Model, Vector};
use crate::rheonomic::{Motion, Rheonomic};

/// What a run integrates: a model under its input laws, with the prescribed coordinates.
pub(super) type System<'m, M, L, D> = Rheonomic<Dynamics<'m, M, L, D>, Prescription, D>;

/// The compiled laws of the prescribed coordinates: value, velocity, acceleration of each,
/// over the slots `t, params..`.
pub(super) struct Prescription {
    /// The prescribed coordinates, by index, in the order of `[prescribed]`.
    pub(super) index: Vec<usize>,
    /// Their names.
    pub(super) names: Vec<String>,
    laws: Vec<[Compiled; 3]>,
    slots: Vec<f64>,
}

impl Motion for Prescription {
    fn motion(&mut self, t: f64, q: &mut [f64], v: &mut [f64], a: &mut [f64]) {
        self.slots[0] = t;
        for (k, [f, df, ddf]) in self.laws.iter().enumerate() {
            q[k] = f(&self.slots);
            v[k] = df(&self.slots);
            a[k] = ddf(&self.slots);
        }
    }
}

/// Reads `[prescribed]` against the model: known coordinates, laws of `t` and the parameters
/// only, no initial value of their own, and no input law acting on the same coordinate.
pub(super) fn prescription<D: Dim, M: Model<D> + ?Sized>(
    model: &M,
    scenario: &Scenario,
    params: &[String],
    param_values: &[f64],
    start: (&Vector<D>, &Vector<D>),
) -> Result<Prescription, ScenarioError>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    let coords = model.coordinates();
    let mut slots = vec![0.0];
    slots.extend_from_slice(param_values);
    let slot = |name: &str| {
        if name == "t" {
            Some(0)
        } else {
            params.iter().position(|p| p == name).map(|i| i + 1)
        }
    };
    let mut out = Prescription {
        index: Vec::new(),
        names: Vec::new(),
        laws: Vec::new(),
        slots,
    };
    for v in &scenario.prescribed {
        let Some(i) = coords.iter().position(|c| *c == v.name) else {
            return Err(ScenarioError {
                location: v.at.clone(),
                message: format!(
                    "unknown coordinate `{}` in [prescribed]; the model's coordinates: {}",
                    v.name,
                    names_list(coords)
                ),
            });
        };
        let what = format!("[prescribed] `{}`", v.name);
        let ast = Ast::parse_str(&v.value).map_err(|e| parse_error(v, e.pos, &e.message, &what))?;
        let mut known = vec!["t".to_string()];
        known.extend(params.iter().cloned());
        let compiled = |a: &Ast| {
            compile(a, &slot).map_err(|e| {
                let mut e = located(v, e, &what);
                if e.message.starts_with("unknown name") {
                    e.message = format!(
                        "{}; a prescribed law may read `t` and the parameters: {}",
                        e.message,
                        names_list(&known)
                    );
                }
                e
            })
        };
        let f = compiled(&ast)?;
        let d1 = derivative(&ast, "t").map_err(|e| located(v, e, &what))?;
        let d2 = derivative(&d1, "t").map_err(|e| located(v, e, &what))?;
        out.laws.push([f, compiled(&d1)?, compiled(&d2)?]);
        out.index.push(i);
        out.names.push(v.name.clone());
    }
    for (table, values) in [
        ("initial", &scenario.initial),
        ("initial_velocity", &scenario.initial_velocity),
    ] {
        if let Some(v) = values.iter().find(|v| out.names.contains(&v.name)) {
            return Err(ScenarioError {
                location: v.at.clone(),
                message: format!(
                    "coordinate `{}` is prescribed in [prescribed]; its start is its law at t = 0, so it cannot be set in [{table}]",
                    v.name
                ),
            });
        }
    }
    check_inputs(model, scenario, &out, start)?;
    Ok(out)
}

/// A prescribed coordinate must not also be driven by an input law: the motion already says
/// what it does, and the force it needs is what the run measures. An input drives a
/// coordinate when its generalized force there is non-zero at the start or at a second state.
fn check_inputs<D: Dim, M: Model<D> + ?Sized>(
    model: &M,
    scenario: &Scenario,
    p: &Prescription,
    (q0, qd0): (&Vector<D>, &Vector<D>),
) -> Result<(), ScenarioError>
where
    DefaultAllocator: Allocator<D> + Allocator<D, D>,
{
    let inputs = model.inputs();
    let mut q1 = q0.clone();
    let mut qd1 = qd0.clone();
    for (k, (x, y)) in q1.iter_mut().zip(qd1.iter_mut()).enumerate() {
        *x += 0.1 + 0.013 * k as f64;
        *y += 0.2 - 0.017 * k as f64;
    }
    let mut forces = q0.clone();
    for law in &scenario.inputs {
        let Some(j) = inputs.iter().position(|n| *n == law.name) else {
            continue;
        };
        let mut unit = vec![0.0; inputs.len()];
        unit[j] = 1.0;
        for (q, qd) in [(q0, qd0), (&q1, &qd1)] {
            if model.generalized_forces(q, qd, &unit, &mut forces).is_err() {
                continue;
            }
            if let Some((k, _)) = p.index.iter().enumerate().find(|(_, &i)| forces[i] != 0.0) {
                return Err(conflict(&scenario.prescribed, &p.names[k], law));
            }
        }
    }
    Ok(())
}

fn conflict(prescribed: &[Value<String>], name: &str, law: &Value<String>) -> ScenarioError {
    let at = prescribed
        .iter()
        .find(|v| v.name == name)
        .map_or_else(|| law.at.clone(), |v| v.at.clone());
    ScenarioError {
        location: at,
        message: format!(
            "coordinate `{name}` is prescribed in [prescribed] and also driven by the input law `{}` in [inputs] (at {}); a prescribed coordinate takes whatever force its law needs, so drop one of them",
            law.name, law.at
        ),
    }
}
