//! `modelDescription.xml`, generated from the variable table ([`crate::variables`]).
//!
//! The committed copy is `modelDescription/modelDescription.xml`; the test
//! `tests/model_description_golden.rs` fails when it is stale. Regenerate it with
//! `UPDATE_GOLDEN=1 cargo test -p railtwin-fmu --test model_description_golden` or
//! `railtwin fmu --write-model-description`.
//!
//! Elements in the order of the FMI 2.0 schema; ModelStructure lists outputs and initial
//! unknowns by their 1-based position in ModelVariables (= value reference + 1).

use quick_xml::events::{BytesDecl, Event};
use quick_xml::Writer;

pub use crate::model_description_common::DEFAULT_STEP_SIZE_S;
use crate::model_description_common::{
    causality, initial, into_text, variability, write_units_categories_experiment, GENERATION_TOOL,
    MODEL_DESCRIPTION, W,
};
use crate::text::num;
use crate::variables::{
    table, Causality, Initial, VarType, Variable, MODEL_IDENTIFIER, MODEL_NAME,
};

fn scalar_variable(w: &mut W, v: &Variable) -> std::io::Result<()> {
    let vr = v.vr.to_string();
    let mut attrs: Vec<(&str, &str)> = vec![
        ("name", &v.name),
        ("valueReference", &vr),
        ("description", &v.description),
        ("causality", causality(v.causality)),
        ("variability", variability(v.variability)),
    ];
    if let Some(i) = v.initial {
        attrs.push(("initial", initial(i)));
    }
    let (tag, start) = match v.ty {
        VarType::Real => ("Real", v.start.map(num)),
        VarType::Integer => ("Integer", v.start.map(|s| format!("{}", s as i64))),
        VarType::Boolean => ("Boolean", v.start.map(|s| (s != 0.0).to_string())),
        VarType::String => ("String", Some(String::new())),
    };
    let fmt_bound = |b: Option<f64>| {
        b.map(|x| {
            if v.ty == VarType::Integer {
                format!("{}", x as i64)
            } else {
                num(x)
            }
        })
    };
    let (min, max) = (fmt_bound(v.min), fmt_bound(v.max));
    w.create_element("ScalarVariable")
        .with_attributes(attrs)
        .write_inner_content(|w| {
            let mut a: Vec<(&str, &str)> = Vec::new();
            if let Some(u) = v.unit {
                a.push(("unit", u));
            }
            if let Some(m) = &min {
                a.push(("min", m));
            }
            if let Some(m) = &max {
                a.push(("max", m));
            }
            if let Some(s) = &start {
                a.push(("start", s));
            }
            w.create_element(tag).with_attributes(a).write_empty()?;
            Ok(())
        })?;
    Ok(())
}

/// The whole modelDescription.xml text (FMI 2.0).
pub fn model_description_xml() -> String {
    build().expect("writing XML to memory cannot fail")
}

/// The FMI version of a generated model description and of its `.fmu`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum FmiVersion {
    /// FMI 2.0: scalar variables only (`fastener_gamma[k]`, k = 1 .. 512; 16 sensors).
    V2,
    /// FMI 3.0: the fastener and sensor variables as arrays sized by structural parameters.
    V3,
}

impl FmiVersion {
    /// `"2.0"` or `"3.0"`.
    pub fn text(self) -> &'static str {
        match self {
            FmiVersion::V2 => "2.0",
            FmiVersion::V3 => "3.0",
        }
    }

    /// The folder of the Linux x86_64 binary under `binaries/`.
    pub fn linux_dir(self) -> &'static str {
        match self {
            FmiVersion::V2 => "linux64",
            FmiVersion::V3 => "x86_64-linux",
        }
    }

    /// The folder of the Windows x86_64 binary under `binaries/`.
    pub fn windows_dir(self) -> &'static str {
        match self {
            FmiVersion::V2 => "win64",
            FmiVersion::V3 => "x86_64-windows",
        }
    }
}

/// The modelDescription.xml text of an FMI version, both generated from the one variable table.
pub fn model_description_xml_for(version: FmiVersion) -> String {
    match version {
        FmiVersion::V2 => model_description_xml(),
        FmiVersion::V3 => crate::model_description_fmi3::model_description_xml(),
    }
}

fn build() -> std::io::Result<String> {
    let t = table();
    let mut w = Writer::new_with_indent(Vec::new(), b' ', 2);
    w.write_event(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)))?;
    let version = env!("CARGO_PKG_VERSION");
    w.create_element("fmiModelDescription")
        .with_attributes([
            ("fmiVersion", "2.0"),
            ("modelName", MODEL_NAME),
            ("guid", t.guid()),
            ("description", MODEL_DESCRIPTION),
            ("version", version),
            ("generationTool", GENERATION_TOOL),
            ("variableNamingConvention", "structured"),
            ("numberOfEventIndicators", "0"),
        ])
        .write_inner_content(|w| {
            w.create_element("CoSimulation")
                .with_attributes([
                    ("modelIdentifier", MODEL_IDENTIFIER),
                    ("needsExecutionTool", "false"),
                    ("canHandleVariableCommunicationStepSize", "true"),
                    ("canInterpolateInputs", "false"),
                    ("maxOutputDerivativeOrder", "0"),
                    ("canRunAsynchronuously", "false"),
                    ("canBeInstantiatedOnlyOncePerProcess", "false"),
                    ("canNotUseMemoryManagementFunctions", "true"),
                    ("canGetAndSetFMUstate", "true"),
                    ("canSerializeFMUstate", "true"),
                    ("providesDirectionalDerivative", "false"),
                ])
                .write_empty()?;
            write_units_categories_experiment(w, str::to_string)?;
            w.create_element("ModelVariables")
                .write_inner_content(|w| {
                    for v in &t.vars {
                        scalar_variable(w, v)?;
                    }
                    Ok(())
                })?;
            let outputs: Vec<String> = t
                .vars
                .iter()
                .filter(|v| v.causality == Causality::Output)
                .map(|v| (v.vr + 1).to_string())
                .collect();
            let initial_unknowns: Vec<String> = t
                .vars
                .iter()
                .filter(|v| {
                    v.causality == Causality::Output && v.initial == Some(Initial::Calculated)
                })
                .map(|v| (v.vr + 1).to_string())
                .collect();
            w.create_element("ModelStructure")
                .write_inner_content(|w| {
                    for (list, indices) in [
                        ("Outputs", &outputs),
                        ("InitialUnknowns", &initial_unknowns),
                    ] {
                        w.create_element(list).write_inner_content(|w| {
                            for i in indices {
                                w.create_element("Unknown")
                                    .with_attribute(("index", i.as_str()))
                                    .write_empty()?;
                            }
                            Ok(())
                        })?;
                    }
                    Ok(())
                })?;
            Ok(())
        })?;
    Ok(into_text(w))
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// `documentation/index.html` of the FMU: how to use it and every variable, from the table.
pub fn documentation_html() -> String {
    let t = table();
    let mut rows = String::new();
    for v in &t.vars {
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{:?}</td><td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            html_escape(&v.name),
            v.vr,
            v.ty,
            causality(v.causality),
            v.start.map_or(String::new(), num),
            v.unit.unwrap_or(""),
            html_escape(&v.description)
        ));
    }
    format!(
        r#"<!DOCTYPE html>
<html lang="en"><head><meta charset="utf-8"><title>railtwin FMU</title>
<style>body{{font-family:sans-serif;max-width:70em;margin:auto}}td,th{{border:1px solid #ccc;padding:2px 6px}}table{{border-collapse:collapse}}</style></head>
<body>
<h1>railtwin: metro vehicle over a track with failed fasteners (FMI 2.0 and FMI 3.0 Co-Simulation)</h1>
<p>The vertical vehicle/track model of Wang, Mao &amp; Hu (2015): a 10-DOF metro vehicle running at constant speed over an
Euler-Bernoulli rail (Hermite elements) on discrete spring-dashpot fasteners, coupled by Hertz contact, integrated with
Newmark-beta from the static equilibrium at the start time. Displacements are positive downward, pitch positive front-down.</p>
<h2>Use</h2>
<ul>
<li>Defaults are the paper's gamma = 1 case at 80 km/h: the fastener at x = 65.2 m (<code>fastener_gamma[169]</code>) has failed.
Start time 0, stop time 4.5 s (100 m), communication step 1 ms.</li>
<li>Indexed names count from 1: <code>fastener_gamma[k]</code> is the invalidation factor (0 healthy .. 1 failed) of the k-th fastener counted from the rail start
<code>track.x_start_m</code>; fasteners sit at <code>track.first_fastener_x_m + n * track.fastener_spacing_m</code> (n an integer). A nonzero gamma for a
fastener beyond the configured rail is an error at fmi2ExitInitializationMode.</li>
<li>All parameters are fixed: set them before fmi2ExitInitializationMode. The inputs <code>rail_irregularity_m[j]</code> (m, downward
positive) may be set before every step and are held over it.</li>
<li>Any communication step size works: the FMU sub-steps with <code>run.dt_s</code> and lands exactly on the communication point.</li>
<li>When the vehicle reaches a rail end or the coupling diverges, fmi2DoStep returns fmi2Discard, fmi2Terminated is true and
fmi2LastSuccessfulTime gives the last time reached.</li>
<li>The FMU state can be saved, restored and serialized (a versioned JSON document) and restored in another process.</li>
<li>FMI 3.0: the variables <code>fastener_gamma[k]</code>, <code>fastener_stiffness_factor[k]</code>, <code>sensor_x_m[k]</code> and
<code>sensor_rail_displacement_m[k]</code> of the table below are arrays of those names, of lengths <code>n_fasteners</code> (default 512)
and <code>n_sensors</code> (default 16), structural parameters set in Configuration Mode; an early stop is
<code>terminateSimulation</code> with <code>lastSuccessfulTime</code>.</li>
</ul>
<h2>Variables ({n} in all; GUID {guid})</h2>
<table><tr><th>name</th><th>value reference</th><th>type</th><th>causality</th><th>start</th><th>unit</th><th>description</th></tr>
{rows}</table>
</body></html>
"#,
        n = t.vars.len(),
        guid = t.guid(),
    )
}
