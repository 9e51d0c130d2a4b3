//! `modelDescription.xml` from the variable table, for FMI 2.0 and FMI 3.0.

use std::fmt::Write as _;

use super::version::FmiVersion;
use crate::fmu::variables::{Role, Variables};

/// What the description says besides the variables.
#[derive(Clone, Debug)]
pub struct Header<'a> {
    /// The model's name: the model identifier, the stem of the binary.
    pub name: &'a str,
    /// The GUID (FMI 2) or instantiation token (FMI 3).
    pub guid: &'a str,
    /// The model's documentation, one line.
    pub description: Option<&'a str>,
    /// The C files under `sources/` an importer compiles.
    pub sources: &'a [String],
}

/// Text safe inside an XML attribute.
fn escape(text: &str) -> String {
    let mut out = String::with_capacity(text.len());
    for c in text.chars() {
        match c {
            '&' => out.push_str("&amp;"),
            '<' => out.push_str("&lt;"),
            '>' => out.push_str("&gt;"),
            '"' => out.push_str("&quot;"),
            '\'' => out.push_str("&apos;"),
            c if (c as u32) < 0x20 => out.push(' '),
            c => out.push(c),
        }
    }
    out
}

/// A number as both XML's `xs:double` and C read it back exactly (`5e-1`).
pub fn number(x: f64) -> String {
    format!("{x:e}")
}

/// The description of `variables` for `version`.
pub fn model_description(header: &Header, variables: &Variables, version: FmiVersion) -> String {
    match version {
        FmiVersion::Two => fmi2(header, variables),
        FmiVersion::Three => fmi3(header, variables),
    }
}

fn fmi2(h: &Header, vars: &Variables) -> String {
    let mut x = String::new();
    let _ = writeln!(x, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
    let _ = write!(
        x,
        "<fmiModelDescription fmiVersion=\"2.0\" modelName=\"{}\" guid=\"{}\"",
        escape(h.name),
        escape(h.guid)
    );
    if let Some(d) = h.description {
        let _ = write!(x, " description=\"{}\"", escape(d));
    }
    let _ = writeln!(
        x,
        " generationTool=\"flexlink {}\" variableNamingConvention=\"flat\" \
         numberOfEventIndicators=\"0\">",
        env!("CARGO_PKG_VERSION")
    );
    let files: String = h
        .sources
        .iter()
        .map(|f| format!("      <File name=\"{}\"/>\n", escape(f)))
        .collect();
    let _ = writeln!(
        x,
        "  <ModelExchange modelIdentifier=\"{}\" canGetAndSetFMUstate=\"true\" \
         canSerializeFMUstate=\"true\" completedIntegratorStepNotNeeded=\"true\">\n    \
         <SourceFiles>\n{files}    </SourceFiles>\n  </ModelExchange>",
        escape(h.name)
    );
    let _ = writeln!(
        x,
        "  <CoSimulation modelIdentifier=\"{}\" canHandleVariableCommunicationStepSize=\"true\" \
         canGetAndSetFMUstate=\"true\" canSerializeFMUstate=\"true\">\n    \
         <SourceFiles>\n{files}    </SourceFiles>\n  </CoSimulation>",
        escape(h.name)
    );
    let units = vars.units();
    if !units.is_empty() {
        x.push_str("  <UnitDefinitions>\n");
        for u in units {
            let _ = writeln!(x, "    <Unit name=\"{}\"/>", escape(u));
        }
        x.push_str("  </UnitDefinitions>\n");
    }
    x.push_str("  <ModelVariables>\n");
    for (vr, v) in vars.list.iter().enumerate() {
        let (causality, variability, initial) = match v.role {
            Role::Parameter => ("parameter", "tunable", Some("exact")),
            Role::State => ("local", "continuous", Some("exact")),
            Role::Derivative => ("local", "continuous", Some("calculated")),
            Role::Input => ("input", "continuous", None),
            Role::Output => ("output", "continuous", None),
        };
        let _ = write!(
            x,
            "    <!-- {} -->\n    <ScalarVariable name=\"{}\" valueReference=\"{vr}\"",
            vr + 1,
            escape(&v.name)
        );
        if let Some(d) = &v.description {
            let _ = write!(x, " description=\"{}\"", escape(d));
        }
        let _ = write!(
            x,
            " causality=\"{causality}\" variability=\"{variability}\""
        );
        if let Some(i) = initial {
            let _ = write!(x, " initial=\"{i}\"");
        }
        x.push_str(">\n      <");
        x.push_str(if v.integer { "Integer" } else { "Real" });
        if let Some(u) = &v.unit {
            let _ = write!(x, " unit=\"{}\"", escape(u));
        }
        if let Some(derivative) = state_of(vars, vr) {
            let _ = write!(x, " derivative=\"{}\"", derivative + 1);
        }
        if let Some(s) = v.start {
            if v.integer {
                let _ = write!(x, " start=\"{}\"", s as i64);
            } else {
                let _ = write!(x, " start=\"{}\"", number(s));
            }
        }
        x.push_str("/>\n    </ScalarVariable>\n");
    }
    x.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    let unknowns = |role: Role| -> String {
        vars.list
            .iter()
            .enumerate()
            .filter(|(_, v)| v.role == role)
            .map(|(i, _)| format!("      <Unknown index=\"{}\"/>\n", i + 1))
            .collect()
    };
    let outputs = unknowns(Role::Output);
    let derivatives = unknowns(Role::Derivative);
    if !outputs.is_empty() {
        let _ = write!(x, "    <Outputs>\n{outputs}    </Outputs>\n");
    }
    let _ = write!(x, "    <Derivatives>\n{derivatives}    </Derivatives>\n");
    let initial: String = vars
        .list
        .iter()
        .enumerate()
        .filter(|(_, v)| matches!(v.role, Role::Output | Role::Derivative))
        .map(|(i, _)| format!("      <Unknown index=\"{}\"/>\n", i + 1))
        .collect();
    let _ = write!(
        x,
        "    <InitialUnknowns>\n{initial}    </InitialUnknowns>\n  </ModelStructure>\n\
         </fmiModelDescription>\n"
    );
    x
}

/// The value reference of the state whose derivative variable `vr` is.
fn state_of(vars: &Variables, vr: usize) -> Option<usize> {
    use crate::fmu::variables::Kind;
    match vars.list[vr].kind {
        Kind::CoordinateDerivative(i) => vars.first(Kind::Coordinate(i)),
        Kind::VelocityDerivative(i) => vars.first(Kind::Velocity(i)),
        _ => None,
    }
}

fn fmi3(h: &Header, vars: &Variables) -> String {
    let mut x = String::new();
    let _ = writeln!(x, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>");
    let _ = write!(
        x,
        "<fmiModelDescription fmiVersion=\"3.0\" modelName=\"{}\" instantiationToken=\"{}\"",
        escape(h.name),
        escape(h.guid)
    );
    if let Some(d) = h.description {
        let _ = write!(x, " description=\"{}\"", escape(d));
    }
    let _ = writeln!(
        x,
        " generationTool=\"flexlink {}\" variableNamingConvention=\"flat\">",
        env!("CARGO_PKG_VERSION")
    );
    let _ = writeln!(
        x,
        "  <ModelExchange modelIdentifier=\"{}\" canGetAndSetFMUState=\"true\" \
         canSerializeFMUState=\"true\" needsCompletedIntegratorStep=\"false\"/>",
        escape(h.name)
    );
    let _ = writeln!(
        x,
        "  <CoSimulation modelIdentifier=\"{}\" canHandleVariableCommunicationStepSize=\"true\" \
         canGetAndSetFMUState=\"true\" canSerializeFMUState=\"true\"/>",
        escape(h.name)
    );
    let units = vars.units();
    if !units.is_empty() {
        x.push_str("  <UnitDefinitions>\n");
        for u in units {
            let _ = writeln!(x, "    <Unit name=\"{}\"/>", escape(u));
        }
        x.push_str("  </UnitDefinitions>\n");
    }
    x.push_str("  <ModelVariables>\n");
    // FMI 3 names the independent variable; it takes the value reference after the table's,
    // so every other variable has the same reference as in FMI 2.
    let _ = writeln!(
        x,
        "    <Float64 name=\"time\" valueReference=\"{}\" causality=\"independent\" \
         variability=\"continuous\" description=\"Simulation time\" unit=\"s\"/>",
        vars.list.len()
    );
    for (vr, v) in vars.list.iter().enumerate() {
        let (causality, variability, initial) = match v.role {
            Role::Parameter => ("parameter", "tunable", Some("exact")),
            Role::State => ("local", "continuous", Some("exact")),
            Role::Derivative => ("local", "continuous", Some("calculated")),
            Role::Input => ("input", "continuous", None),
            Role::Output => ("output", "continuous", None),
        };
        let _ = write!(
            x,
            "    <{} name=\"{}\" valueReference=\"{vr}\"",
            if v.integer { "Int32" } else { "Float64" },
            escape(&v.name)
        );
        if let Some(d) = &v.description {
            let _ = write!(x, " description=\"{}\"", escape(d));
        }
        let _ = write!(
            x,
            " causality=\"{causality}\" variability=\"{variability}\""
        );
        if let Some(i) = initial {
            let _ = write!(x, " initial=\"{i}\"");
        }
        if let Some(u) = &v.unit {
            let _ = write!(x, " unit=\"{}\"", escape(u));
        }
        if let Some(state) = state_of(vars, vr) {
            let _ = write!(x, " derivative=\"{state}\"");
        }
        if let Some(s) = v.start {
            if v.integer {
                let _ = write!(x, " start=\"{}\"", s as i64);
            } else {
                let _ = write!(x, " start=\"{}\"", number(s));
            }
        }
        x.push_str("/>\n");
    }
    x.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    let with_role = |role: Role, tag: &str| -> String {
        vars.list
            .iter()
            .enumerate()
            .filter(|(_, v)| v.role == role)
            .map(|(vr, _)| format!("    <{tag} valueReference=\"{vr}\"/>\n"))
            .collect()
    };
    x.push_str(&with_role(Role::Output, "Output"));
    x.push_str(&with_role(Role::Derivative, "ContinuousStateDerivative"));
    let initial: String = vars
        .list
        .iter()
        .enumerate()
        .filter(|(_, v)| matches!(v.role, Role::Output | Role::Derivative))
        .map(|(vr, _)| format!("    <InitialUnknown valueReference=\"{vr}\"/>\n"))
        .collect();
    x.push_str(&initial);
    x.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    x
}
