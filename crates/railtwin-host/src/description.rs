//! `modelDescription.xml` of an FMI 2.0 FMU, read with quick-xml (the parts a host needs).

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

use crate::HostError;

/// FMI base type of a variable.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

/// One `ScalarVariable`.
#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    pub name: String,
    pub value_reference: u32,
    pub ty: VarType,
    /// `causality` attribute (default `local`).
    pub causality: String,
    /// `variability` attribute (default `continuous`).
    pub variability: String,
    pub initial: Option<String>,
    /// `start` attribute, as written.
    pub start: Option<String>,
    pub unit: Option<String>,
    pub description: Option<String>,
}

/// The parts of a modelDescription.xml a Co-Simulation host needs.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ModelDescription {
    pub fmi_version: String,
    pub model_name: String,
    pub guid: String,
    /// `CoSimulation/@modelIdentifier` (the binary's name); `None` if the FMU has no CS interface.
    pub cs_model_identifier: Option<String>,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub can_handle_variable_step_size: bool,
    pub default_start_time_s: Option<f64>,
    pub default_stop_time_s: Option<f64>,
    pub default_step_size_s: Option<f64>,
    pub variables: Vec<ScalarVariable>,
    /// `ModelStructure/Outputs`: 1-based indices into `variables`.
    pub outputs: Vec<usize>,
}

impl ModelDescription {
    /// The variable named `name`.
    pub fn variable(&self, name: &str) -> Option<&ScalarVariable> {
        self.variables.iter().find(|v| v.name == name)
    }

    /// Parses a modelDescription.xml; `source` names it in errors.
    pub fn parse(xml: &str, source: &str) -> Result<Self, HostError> {
        let bad = |msg: String| HostError::ModelDescription {
            source_name: source.to_string(),
            message: msg,
        };
        let mut r = Reader::from_str(xml);
        r.config_mut().trim_text(true);
        let mut md = ModelDescription::default();
        let mut current: Option<ScalarVariable> = None;
        let mut in_outputs = false;
        loop {
            let pos = r.buffer_position();
            let ev = r
                .read_event()
                .map_err(|e| bad(format!("XML error at byte {pos}: {e}")))?;
            let empty = matches!(ev, Event::Empty(_));
            match ev {
                Event::Start(e) | Event::Empty(e) => {
                    let a = attrs(&e).map_err(|m| bad(format!("at byte {pos}: {m}")))?;
                    let get = |k: &str| a.iter().find(|(n, _)| n == k).map(|(_, v)| v.clone());
                    let flag = |k: &str| get(k).is_some_and(|v| v == "true");
                    let num = |k: &str| get(k).and_then(|v| v.parse::<f64>().ok());
                    match e.name().as_ref() {
                        b"fmiModelDescription" => {
                            md.fmi_version = get("fmiVersion").unwrap_or_default();
                            md.model_name = get("modelName").unwrap_or_default();
                            md.guid = get("guid").unwrap_or_default();
                        }
                        b"CoSimulation" => {
                            md.cs_model_identifier = get("modelIdentifier");
                            md.can_get_and_set_fmu_state = flag("canGetAndSetFMUstate");
                            md.can_serialize_fmu_state = flag("canSerializeFMUstate");
                            md.can_handle_variable_step_size =
                                flag("canHandleVariableCommunicationStepSize");
                        }
                        b"DefaultExperiment" => {
                            md.default_start_time_s = num("startTime");
                            md.default_stop_time_s = num("stopTime");
                            md.default_step_size_s = num("stepSize");
                        }
                        b"ScalarVariable" => {
                            let name = get("name").ok_or_else(|| {
                                bad(format!("ScalarVariable without name at byte {pos}"))
                            })?;
                            let vr = get("valueReference")
                                .and_then(|v| v.parse().ok())
                                .ok_or_else(|| {
                                    bad(format!(
                                        "ScalarVariable {name}: missing or bad valueReference"
                                    ))
                                })?;
                            current = Some(ScalarVariable {
                                name,
                                value_reference: vr,
                                ty: VarType::Real,
                                causality: get("causality").unwrap_or_else(|| "local".into()),
                                variability: get("variability")
                                    .unwrap_or_else(|| "continuous".into()),
                                initial: get("initial"),
                                start: None,
                                unit: None,
                                description: get("description"),
                            });
                        }
                        t @ (b"Real" | b"Integer" | b"Boolean" | b"String" | b"Enumeration") => {
                            if let Some(v) = current.as_mut() {
                                v.ty = match t {
                                    b"Real" => VarType::Real,
                                    b"Integer" => VarType::Integer,
                                    b"Boolean" => VarType::Boolean,
                                    b"String" => VarType::String,
                                    _ => VarType::Enumeration,
                                };
                                v.start = get("start");
                                v.unit = get("unit");
                            }
                        }
                        b"Outputs" if !empty => in_outputs = true,
                        b"Unknown" if in_outputs => {
                            let i = get("index").and_then(|v| v.parse().ok()).ok_or_else(|| {
                                bad("ModelStructure/Outputs/Unknown without index".into())
                            })?;
                            md.outputs.push(i);
                        }
                        _ => {}
                    }
                    if empty && e.name().as_ref() == b"ScalarVariable" {
                        md.variables.extend(current.take());
                    }
                }
                Event::End(e) => match e.name().as_ref() {
                    b"ScalarVariable" => {
                        if let Some(v) = current.take() {
                            md.variables.push(v);
                        }
                    }
                    b"Outputs" => in_outputs = false,
                    _ => {}
                },
                Event::Eof => break,
                _ => {}
            }
        }
        if md.fmi_version != "2.0" {
            return Err(bad(format!(
                "fmiVersion = {:?}: this host reads FMI 2.0",
                md.fmi_version
            )));
        }
        Ok(md)
    }
}

fn attrs(e: &BytesStart<'_>) -> Result<Vec<(String, String)>, String> {
    let mut out = Vec::new();
    for a in e.attributes() {
        let a = a.map_err(|e| format!("bad attribute: {e}"))?;
        let key = String::from_utf8_lossy(a.key.as_ref()).into_owned();
        let val = a
            .unescape_value()
            .map_err(|e| format!("attribute {key}: {e}"))?
            .into_owned();
        out.push((key, val));
    }
    Ok(out)
}
