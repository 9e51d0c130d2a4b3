//! The variable table of an FMU: one list, in value-reference order, that both
//! `modelDescription.xml` and the C table `flexlink_fmu_model.h` are written from, so the two
//! cannot disagree.

use std::collections::BTreeMap;

use flexlink_codegen::{language::Declaration, EquationsOfMotion};

/// What a variable stands for; the index counts within its kind.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Kind {
    /// A parameter of the model, in declaration order.
    Parameter(usize),
    /// A coordinate `q_i`.
    Coordinate(usize),
    /// A velocity `q'_i`, named `NAME_dot`.
    Velocity(usize),
    /// `der(NAME)`, the derivative of coordinate `i`: its velocity.
    CoordinateDerivative(usize),
    /// `der(NAME_dot)`, the acceleration `q''_i`.
    VelocityDerivative(usize),
    /// An input of the model.
    Input(usize),
    /// A named `output` item.
    Output(usize),
    /// The kinetic energy `kinetic`.
    Kinetic,
    /// The potential energy `potential`.
    Potential,
    /// Their sum `energy`.
    Energy,
    /// The Co-Simulation integrator: 0 for Dopri5, 1 for RK4 substeps.
    Integrator,
    /// Dopri5's tolerance (relative and absolute).
    Tolerance,
    /// RK4's largest substep.
    MaxStep,
}

impl Kind {
    /// The C enumerator of `flexlink_fmu.h` and the index it carries.
    pub fn c_enumerator(self) -> (&'static str, usize) {
        match self {
            Kind::Parameter(i) => ("FMU_PARAMETER", i),
            Kind::Coordinate(i) => ("FMU_Q", i),
            Kind::Velocity(i) => ("FMU_QD", i),
            Kind::CoordinateDerivative(i) => ("FMU_DER_Q", i),
            Kind::VelocityDerivative(i) => ("FMU_DER_QD", i),
            Kind::Input(i) => ("FMU_INPUT", i),
            Kind::Output(i) => ("FMU_OUTPUT", i),
            Kind::Kinetic => ("FMU_KINETIC", 0),
            Kind::Potential => ("FMU_POTENTIAL", 0),
            Kind::Energy => ("FMU_ENERGY", 0),
            Kind::Integrator => ("FMU_CS_INTEGRATOR", 0),
            Kind::Tolerance => ("FMU_CS_TOLERANCE", 0),
            Kind::MaxStep => ("FMU_CS_MAX_STEP", 0),
        }
    }
}

/// How the importer sees a variable (FMI's causality, variability and initial together).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Role {
    /// A tunable parameter with a start value.
    Parameter,
    /// A continuous state with a start value.
    State,
    /// A state derivative, computed.
    Derivative,
    /// A continuous input with a start value.
    Input,
    /// A continuous output, computed.
    Output,
}

/// One variable of the FMU; its value reference is its position in [`Variables::list`].
#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    /// The name, as the columns of `flexlink simulate`'s CSV.
    pub name: String,
    /// What it stands for.
    pub kind: Kind,
    /// How the importer sees it.
    pub role: Role,
    /// Its unit, when the model declares one.
    pub unit: Option<String>,
    /// Its documentation, one line.
    pub description: Option<String>,
    /// The start value of a parameter, state or input.
    pub start: Option<f64>,
    /// An Integer variable (the integrator choice) rather than a Real.
    pub integer: bool,
}

/// The FMU's variables and the sizes of the model.
#[derive(Clone, Debug, PartialEq)]
pub struct Variables {
    /// Every variable in value-reference order.
    pub list: Vec<Variable>,
    /// The number of coordinates.
    pub coordinates: usize,
}

/// Default Dopri5 tolerance of Co-Simulation: tight, since a step of the kernels is cheap.
pub const DEFAULT_TOLERANCE: f64 = 1e-8;

impl Variables {
    /// The table of `eom` with the parameters' start values from `params` (0 when not given).
    pub fn of(eom: &EquationsOfMotion, params: &BTreeMap<String, f64>) -> Variables {
        let mut list = Vec::new();
        let first_line = |d: &Declaration| {
            d.doc
                .as_deref()
                .map(|doc| doc.split_whitespace().collect::<Vec<_>>().join(" "))
                .filter(|doc| !doc.is_empty())
        };
        let var = |name: String, kind, role, unit: Option<String>, description, start| Variable {
            name,
            kind,
            role,
            unit: unit.filter(|u| !u.is_empty()),
            description,
            start,
            integer: false,
        };
        for (i, p) in eom.parameters.iter().enumerate() {
            let start = params.get(&p.name.name).copied().unwrap_or(0.0);
            list.push(var(
                p.name.name.clone(),
                Kind::Parameter(i),
                Role::Parameter,
                p.unit.clone(),
                first_line(p),
                Some(start),
            ));
        }
        let coords = &eom.coordinates;
        for (i, c) in coords.iter().enumerate() {
            list.push(var(
                c.name.name.clone(),
                Kind::Coordinate(i),
                Role::State,
                c.unit.clone(),
                first_line(c),
                Some(0.0),
            ));
        }
        for (i, c) in coords.iter().enumerate() {
            list.push(var(
                format!("{}_dot", c.name.name),
                Kind::Velocity(i),
                Role::State,
                Some(per_second(c.unit.as_deref())),
                Some(format!("Velocity of `{}`", c.name.name)),
                Some(0.0),
            ));
        }
        for (i, c) in coords.iter().enumerate() {
            list.push(var(
                format!("der({})", c.name.name),
                Kind::CoordinateDerivative(i),
                Role::Derivative,
                Some(per_second(c.unit.as_deref())),
                None,
                None,
            ));
        }
        for (i, c) in coords.iter().enumerate() {
            list.push(var(
                format!("der({}_dot)", c.name.name),
                Kind::VelocityDerivative(i),
                Role::Derivative,
                Some(per_second(Some(&per_second(c.unit.as_deref())))),
                Some(format!("Acceleration of `{}`", c.name.name)),
                None,
            ));
        }
        for (i, (d, _)) in eom.inputs.iter().enumerate() {
            list.push(var(
                d.name.name.clone(),
                Kind::Input(i),
                Role::Input,
                d.unit.clone(),
                first_line(d),
                Some(0.0),
            ));
        }
        for (i, (d, _)) in eom.outputs.iter().enumerate() {
            list.push(var(
                d.name.name.clone(),
                Kind::Output(i),
                Role::Output,
                d.unit.clone(),
                first_line(d),
                None,
            ));
        }
        for (name, kind, description) in [
            ("kinetic", Kind::Kinetic, "Kinetic energy T"),
            ("potential", Kind::Potential, "Potential energy V"),
            ("energy", Kind::Energy, "Total energy T + V"),
        ] {
            list.push(var(
                name.into(),
                kind,
                Role::Output,
                Some("J".into()),
                Some(description.into()),
                None,
            ));
        }
        list.push(Variable {
            integer: true,
            ..var(
                "cs.integrator".into(),
                Kind::Integrator,
                Role::Parameter,
                None,
                Some("Co-Simulation integrator: 0 adaptive Dopri5, 1 fixed RK4 substeps".into()),
                Some(0.0),
            )
        });
        list.push(var(
            "cs.tolerance".into(),
            Kind::Tolerance,
            Role::Parameter,
            None,
            Some("Dopri5's relative and absolute tolerance (Co-Simulation)".into()),
            Some(DEFAULT_TOLERANCE),
        ));
        list.push(var(
            "cs.max_step".into(),
            Kind::MaxStep,
            Role::Parameter,
            Some("s".into()),
            Some("Largest RK4 substep (Co-Simulation)".into()),
            Some(1e-3),
        ));
        Variables {
            list,
            coordinates: coords.len(),
        }
    }

    /// The value reference of the first variable of a kind (`Kind::Coordinate(0)`, ...).
    pub fn first(&self, kind: Kind) -> Option<usize> {
        self.list.iter().position(|v| v.kind == kind)
    }

    /// The distinct units in order of first use, for `UnitDefinitions`.
    pub fn units(&self) -> Vec<&str> {
        let mut units: Vec<&str> = Vec::new();
        for u in self.list.iter().filter_map(|v| v.unit.as_deref()) {
            if !units.contains(&u) {
                units.push(u);
            }
        }
        units
    }
}

/// A unit per second, written as `simulate`'s CSV writes the units of velocities.
fn per_second(unit: Option<&str>) -> String {
    match unit.unwrap_or("") {
        "" => "1/s".to_string(),
        u if u.contains(' ') || u.contains('/') => format!("({u})/s"),
        u => format!("{u}/s"),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_follow_the_csv_columns_and_units_their_coordinates() {
        let eom = EquationsOfMotion::from_source(
            "model m; param k: \"N/m\"; coord x: \"m\"; input f: \"N\" -> x; \
             kinetic = 1/2*dt(x)^2; potential = 1/2*k*x^2; output y: \"m\" = x;",
        )
        .expect("model derives");
        let params = BTreeMap::from([("k".to_string(), 4.0)]);
        let v = Variables::of(&eom, &params);
        let names: Vec<&str> = v.list.iter().map(|v| v.name.as_str()).collect();
        assert_eq!(
            names,
            [
                "k",
                "x",
                "x_dot",
                "der(x)",
                "der(x_dot)",
                "f",
                "y",
                "kinetic",
                "potential",
                "energy",
                "cs.integrator",
                "cs.tolerance",
                "cs.max_step"
            ]
        );
        assert_eq!(v.list[0].start, Some(4.0));
        assert_eq!(v.list[2].unit.as_deref(), Some("m/s"));
        assert_eq!(v.list[4].unit.as_deref(), Some("(m/s)/s"));
        assert_eq!(v.first(Kind::VelocityDerivative(0)), Some(4));
        assert_eq!(v.units(), ["N/m", "m", "m/s", "(m/s)/s", "N", "J", "s"]);
    }
}
