//! FMI 3.0 `modelDescription.xml`, generated from the same variable table as the FMI 2.0 one
//! (through its FMI 3.0 view, [`crate::variables_fmi3`]).
//!
//! The committed copy is `modelDescription/fmi3/modelDescription.xml`, checked by
//! `tests/model_description_golden.rs` (`UPDATE_GOLDEN=1` regenerates both).
//!
//! Differences from FMI 2.0 (FMI 3.0.2, sections 2.4 and 4.4): one element per variable named
//! by its type (`Float64`, `Int32`, `UInt64`, `Boolean`) with the attributes on it; the
//! fastener and sensor variables as arrays with a `<Dimension valueReference=.../>` naming
//! their structural parameter (`n_fasteners`, `n_sensors`), whose start values list the
//! elements; `instantiationToken` instead of `guid` (the same hash of the table, checked by
//! `fmi3InstantiateCoSimulation`); ModelStructure lists variables by value reference.

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;

use crate::model_description_common::{
    causality, initial, into_text, variability, write_units_categories_experiment, GENERATION_TOOL,
    MODEL_DESCRIPTION, W,
};
use crate::text::{fmi3_text, num};
use crate::variables::{
    table, Causality, Initial, VarType, Variable, MODEL_IDENTIFIER, MODEL_NAME,
};
use crate::variables_fmi3::{array_name, array_starts, variables, Var3, VR_TIME};

/// The FMI 3.0 element name of a table type.
fn type_tag(ty: VarType) -> &'static str {
    match ty {
        VarType::Real => "Float64",
        VarType::Integer => "Int32",
        VarType::Boolean => "Boolean",
        VarType::String => "String",
    }
}

/// A value of a type as FMI 3.0 text.
fn value_text(ty: VarType, x: f64) -> String {
    match ty {
        VarType::Real => num(x),
        VarType::Integer => format!("{}", x as i64),
        VarType::Boolean => (x != 0.0).to_string(),
        // strings have no numeric value: their start is a <Start value=""/> child
        VarType::String => String::new(),
    }
}

/// Writes one variable element: a scalar of the table, or an array (`name`, `starts` and the
/// structural parameter of its `<Dimension>` given), or a structural parameter.
fn variable(w: &mut W, v: &Var3) -> std::io::Result<()> {
    let (t, name, description, starts, dim): (
        &Variable,
        &str,
        &str,
        Vec<Option<f64>>,
        Option<u32>,
    ) = match v {
        Var3::Time => {
            let vr = VR_TIME.to_string();
            return w
                .create_element("Float64")
                .with_attributes([
                    ("name", "time"),
                    ("valueReference", vr.as_str()),
                    ("description", "Simulation time"),
                    ("causality", "independent"),
                    ("variability", "continuous"),
                    ("unit", "s"),
                ])
                .write_empty()
                .map(|_| ());
        }
        Var3::Size(s) => {
            let (vr, start, max) = (
                s.vr().to_string(),
                s.start().to_string(),
                s.max().to_string(),
            );
            return w
                .create_element("UInt64")
                .with_attributes([
                    ("name", s.name()),
                    ("valueReference", vr.as_str()),
                    ("description", fmi3_text(s.description()).as_str()),
                    ("causality", "structuralParameter"),
                    ("variability", "fixed"),
                    ("min", "1"),
                    ("max", max.as_str()),
                    ("start", start.as_str()),
                ])
                .write_empty()
                .map(|_| ());
        }
        Var3::Scalar(t) => (
            t,
            t.name.as_str(),
            t.description.as_str(),
            vec![t.start],
            None,
        ),
        Var3::Array(a, t) => (
            t,
            array_name(t),
            a.description(),
            array_starts(*a),
            Some(a.size().vr()),
        ),
    };
    let vr = t.vr.to_string();
    let mut attrs: Vec<(&str, String)> = vec![
        ("name", name.to_string()),
        ("valueReference", vr),
        ("description", fmi3_text(description)),
        ("causality", causality(t.causality).to_string()),
        ("variability", variability(t.variability).to_string()),
    ];
    if let Some(i) = t.initial {
        attrs.push(("initial", initial(i).to_string()));
    }
    if let Some(u) = t.unit {
        attrs.push(("unit", u.to_string()));
    }
    for (key, b) in [("min", t.min), ("max", t.max)] {
        if let Some(x) = b {
            attrs.push((key, value_text(t.ty, x)));
        }
    }
    if t.start.is_some() {
        let list: Vec<String> = starts
            .iter()
            .map(|s| value_text(t.ty, s.unwrap_or(0.0)))
            .collect();
        attrs.push(("start", list.join(" ")));
    }
    let el = w
        .create_element(type_tag(t.ty))
        .with_attributes(attrs.iter().map(|(k, v)| (*k, v.as_str())));
    if t.ty == VarType::String {
        // FMI 3.0: a String's start value is a child element (every String here starts empty)
        return el
            .write_inner_content(|w| {
                w.create_element("Start")
                    .with_attribute(("value", ""))
                    .write_empty()?;
                Ok(())
            })
            .map(|_| ());
    }
    match dim {
        None => el.write_empty().map(|_| ()),
        Some(d) => el
            .write_inner_content(|w| {
                w.create_element("Dimension")
                    .with_attribute(("valueReference", d.to_string().as_str()))
                    .write_empty()?;
                Ok(())
            })
            .map(|_| ()),
    }
}

/// The whole FMI 3.0 modelDescription.xml text.
pub fn model_description_xml() -> String {
    build().expect("writing XML to memory cannot fail")
}

fn build() -> std::io::Result<String> {
    let t = table();
    let vars = variables();
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    w.create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "3.0"),
            ("modelName", MODEL_NAME),
            ("instantiationToken", t.guid()),
            ("description", MODEL_DESCRIPTION),
            ("version", env!("CARGO_PKG_VERSION")),
            ("generationTool", GENERATION_TOOL),
            ("variableNamingConvention", "structured"),
        ])
        .write_inner_content(|w| {
            w.create_element("CoSimulation")
                .with_attributes([
                    ("modelIdentifier", MODEL_IDENTIFIER),
                    ("needsExecutionTool", "false"),
                    ("canBeInstantiatedOnlyOncePerProcess", "false"),
                    ("canGetAndSetFMUState", "true"),
                    ("canSerializeFMUState", "true"),
                    ("providesDirectionalDerivatives", "false"),
                    ("providesAdjointDerivatives", "false"),
                    ("providesPerElementDependencies", "false"),
                    ("canHandleVariableCommunicationStepSize", "true"),
                    ("maxOutputDerivativeOrder", "0"),
                    ("providesIntermediateUpdate", "false"),
                    ("mightReturnEarlyFromDoStep", "false"),
                    ("canReturnEarlyAfterIntermediateUpdate", "false"),
                    ("hasEventMode", "false"),
                    ("providesEvaluateDiscreteStates", "false"),
                ])
                .write_empty()?;
            write_units_categories_experiment(w, fmi3_text)?;
            w.create_element("ModelVariables")
                .write_inner_content(|w| {
                    for v in &vars {
                        variable(w, v)?;
                    }
                    Ok(())
                })?;
            let outputs: Vec<&Variable> = vars
                .iter()
                .filter_map(|v| match v {
                    Var3::Scalar(t) | Var3::Array(_, t) => Some(*t),
                    Var3::Size(_) | Var3::Time => None,
                })
                .filter(|t| t.causality == Causality::Output)
                .collect();
            w.create_element("ModelStructure")
                .write_inner_content(|w| {
                    for (tag, calculated_only) in [("Output", false), ("InitialUnknown", true)] {
                        for o in &outputs {
                            if calculated_only && o.initial != Some(Initial::Calculated) {
                                continue;
                            }
                            w.create_element(tag)
                                .with_attribute(("valueReference", o.vr.to_string().as_str()))
                                .write_empty()?;
                        }
                    }
                    Ok(())
                })?;
            Ok(())
        })?;
    Ok(into_text(w))
}
