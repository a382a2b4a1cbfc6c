//! What the FMI 2.0 and the FMI 3.0 `modelDescription.xml` share: the model's description,
//! the attribute words of causality, variability and initial, `<UnitDefinitions>`,
//! `<LogCategories>` and `<DefaultExperiment>`. Both descriptions build on this module
//! ([`crate::model_description`] and [`crate::model_description_fmi3`]); it builds on the
//! variable table only.

use quick_xml::Writer;
use railtwin_model::Scenario;

use crate::text::num;
use crate::variables::{Causality, Initial, Variability, LOG_CATEGORIES, UNITS};

/// The model's description in modelDescription.xml (FMI 2.0 and 3.0).
pub const MODEL_DESCRIPTION: &str = "Metro vehicle (10 DOF) on a direct-fixation track with failed rail fasteners: Euler-Bernoulli rail of Hermite elements on discrete fasteners, Hertz contact, Newmark-beta (Wang, Mao & Hu 2015, corrected as in docs/model.md)";

/// `generationTool` of modelDescription.xml.
pub const GENERATION_TOOL: &str = "railtwin-fmu (generated from fmu/src/variables.rs)";

/// Communication step of the default experiment, s (1 ms: ten internal steps of 0.1 ms).
pub const DEFAULT_STEP_SIZE_S: f64 = 1e-3;

/// The `causality` attribute.
pub fn causality(c: Causality) -> &'static str {
    match c {
        Causality::Parameter => "parameter",
        Causality::Input => "input",
        Causality::Output => "output",
        Causality::Local => "local",
    }
}

/// The `variability` attribute.
pub fn variability(v: Variability) -> &'static str {
    match v {
        Variability::Fixed => "fixed",
        Variability::Discrete => "discrete",
        Variability::Continuous => "continuous",
    }
}

/// The `initial` attribute.
pub fn initial(i: Initial) -> &'static str {
    match i {
        Initial::Exact => "exact",
        Initial::Calculated => "calculated",
    }
}

/// The XML writer of both descriptions.
pub type W = Writer<Vec<u8>>;

/// `<UnitDefinitions>`, `<LogCategories>` and `<DefaultExperiment>`: the same in FMI 2.0 and
/// FMI 3.0 but for the words (`words` gives the category descriptions the FMI version's
/// names: [`crate::text::fmi3_text`] for FMI 3.0).
pub fn write_units_categories_experiment(
    w: &mut W,
    words: fn(&str) -> String,
) -> std::io::Result<()> {
    let sc = Scenario::default();
    let stop = sc.run.distance_m / sc.run.speed_m_s();
    w.create_element("UnitDefinitions")
        .write_inner_content(|w| {
            for u in UNITS {
                let el = w.create_element("Unit").with_attribute(("name", u.name));
                match u.base {
                    None => {
                        el.write_empty()?;
                    }
                    Some((exp, factor)) => {
                        el.write_inner_content(|w| {
                            let names = ["kg", "m", "s", "rad"];
                            let vals: Vec<(String, String)> = names
                                .iter()
                                .zip(exp)
                                .filter(|(_, e)| *e != 0)
                                .map(|(n, e)| (n.to_string(), e.to_string()))
                                .collect();
                            let mut a: Vec<(&str, &str)> =
                                vals.iter().map(|(n, e)| (n.as_str(), e.as_str())).collect();
                            let f = num(factor);
                            if factor != 1.0 {
                                a.push(("factor", &f));
                            }
                            w.create_element("BaseUnit")
                                .with_attributes(a)
                                .write_empty()?;
                            Ok(())
                        })?;
                    }
                }
            }
            Ok(())
        })?;
    w.create_element("LogCategories").write_inner_content(|w| {
        for (name, desc) in LOG_CATEGORIES {
            let desc = words(desc);
            w.create_element("Category")
                .with_attributes([("name", *name), ("description", desc.as_str())])
                .write_empty()?;
        }
        Ok(())
    })?;
    let (stop_s, step_s) = (num(stop), num(DEFAULT_STEP_SIZE_S));
    w.create_element("DefaultExperiment")
        .with_attributes([
            ("startTime", "0"),
            ("stopTime", stop_s.as_str()),
            ("stepSize", step_s.as_str()),
        ])
        .write_empty()?;
    Ok(())
}

/// The text a writer wrote, with a final newline.
pub fn into_text(w: W) -> String {
    let mut s = String::from_utf8(w.into_inner()).expect("the writer writes UTF-8");
    s.push('\n');
    s
}
