//! The committed `modelDescription/modelDescription.xml` (FMI 2.0) and
//! `modelDescription/fmi3/modelDescription.xml` (FMI 3.0) must be what the variable table
//! generates (the "generated file must be up to date" pattern). Regenerate both on purpose with
//! `UPDATE_GOLDEN=1 cargo test -p railtwin-fmu --test model_description_golden`.

use std::path::{Path, PathBuf};

use railtwin_fmu::model_description::{model_description_xml_for, FmiVersion};

fn committed_path(version: FmiVersion) -> PathBuf {
    let dir = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join("modelDescription");
    match version {
        FmiVersion::V2 => dir.join("modelDescription.xml"),
        FmiVersion::V3 => dir.join("fmi3").join("modelDescription.xml"),
    }
}

#[test]
fn committed_model_description_is_up_to_date() {
    check_golden(FmiVersion::V2);
}

#[test]
fn committed_fmi3_model_description_is_up_to_date() {
    check_golden(FmiVersion::V3);
}

fn check_golden(version: FmiVersion) {
    let generated = model_description_xml_for(version);
    let path = committed_path(version);
    if std::env::var_os("UPDATE_GOLDEN").is_some_and(|v| v == "1") {
        std::fs::create_dir_all(path.parent().unwrap_or(Path::new("."))).expect("mkdir");
        std::fs::write(&path, &generated).expect("write modelDescription.xml");
        return;
    }
    let committed = std::fs::read_to_string(&path).unwrap_or_else(|e| {
        panic!(
            "{}: {e}; generate it with UPDATE_GOLDEN=1 cargo test -p railtwin-fmu --test model_description_golden",
            path.display()
        )
    });
    if committed != generated {
        let line = committed
            .lines()
            .zip(generated.lines())
            .position(|(a, b)| a != b)
            .map_or(
                committed.lines().count().min(generated.lines().count()),
                |i| i,
            )
            + 1;
        panic!(
            "{} is stale (first difference at line {line}): the variable table changed. \
             Regenerate it with UPDATE_GOLDEN=1 cargo test -p railtwin-fmu --test model_description_golden \
             (or `railtwin fmu --write-model-description`) and commit it.",
            path.display()
        );
    }
}

#[test]
fn guid_in_xml_is_the_binary_guid() {
    let xml = railtwin_fmu::model_description::model_description_xml();
    assert!(xml.contains(&format!("guid=\"{}\"", railtwin_fmu::guid())));
    let xml3 = model_description_xml_for(FmiVersion::V3);
    assert!(xml3.contains(&format!("instantiationToken=\"{}\"", railtwin_fmu::guid())));
}

/// The attributes of every element of a committed description, in document order.
fn elements(version: FmiVersion) -> Vec<(String, Vec<(String, String)>)> {
    let text = std::fs::read_to_string(committed_path(version)).expect("committed description");
    let mut r = quick_xml::Reader::from_str(&text);
    let mut out = Vec::new();
    loop {
        match r.read_event().expect("well-formed XML") {
            quick_xml::events::Event::Start(e) | quick_xml::events::Event::Empty(e) => {
                let attrs = e
                    .attributes()
                    .map(|a| {
                        let a = a.expect("attribute");
                        (
                            String::from_utf8(a.key.as_ref().to_vec()).unwrap(),
                            a.unescape_value().expect("attribute text").into_owned(),
                        )
                    })
                    .collect();
                out.push((
                    String::from_utf8(e.name().as_ref().to_vec()).unwrap(),
                    attrs,
                ));
            }
            quick_xml::events::Event::Eof => break,
            _ => {}
        }
    }
    out
}

/// Every number in both committed descriptions is short and reads back to the table's f64.
/// Any f64 is identified by 17 significant digits (IEEE 754 binary64), so a shortest
/// round-trip text is at most 24 characters (`-d.dddddddddddddddde-308`); a bound, min or
/// start printed as a full decimal expansion (`f64::MIN_POSITIVE` has 308 zeros) is longer.
#[test]
fn numbers_are_short_and_read_back_to_the_table() {
    let table = railtwin_fmu::variables::table();
    for version in [FmiVersion::V2, FmiVersion::V3] {
        let mut vr: Option<u32> = None;
        let mut checked = 0;
        for (tag, attrs) in elements(version) {
            if tag == "ScalarVariable" {
                vr = attrs
                    .iter()
                    .find(|(k, _)| k == "valueReference")
                    .map(|(_, v)| v.parse().unwrap());
            }
            if let Some((_, v)) = attrs.iter().find(|(k, _)| k == "valueReference") {
                if version == FmiVersion::V3 {
                    vr = v.parse().ok();
                }
            }
            for (key, value) in &attrs {
                let numeric = matches!(
                    key.as_str(),
                    "min"
                        | "max"
                        | "start"
                        | "nominal"
                        | "factor"
                        | "offset"
                        | "startTime"
                        | "stopTime"
                        | "stepSize"
                        | "tolerance"
                );
                if !numeric {
                    continue;
                }
                for word in value.split_whitespace() {
                    assert!(
                        word.len() <= 24,
                        "{version:?}: {tag} {key}=\"{word}\" is {} characters long",
                        word.len()
                    );
                    if matches!(word, "true" | "false") {
                        continue;
                    }
                    let x: f64 = word.parse().unwrap_or_else(|e| panic!("{word}: {e}"));
                    // A scalar's min, max and start are the table's values bit for bit.
                    let var = vr.and_then(|vr| table.get(vr));
                    if let (Some(var), false) = (var, value.contains(' ')) {
                        let expected = match key.as_str() {
                            "min" => var.min,
                            "max" => var.max,
                            "start" => var.start,
                            _ => None,
                        };
                        if let Some(e) = expected {
                            assert_eq!(x.to_bits(), e.to_bits(), "{}: {key}", var.name);
                            checked += 1;
                        }
                    }
                }
            }
        }
        assert!(checked > 50, "{version:?}: only {checked} values compared");
    }
}

/// The FMI 3.0 description speaks FMI 3.0: the standard has no fmi2* function or status, so
/// none may appear in it (descriptions name fmi3ExitInitializationMode, fmi3Error, ...).
#[test]
fn the_fmi3_description_names_no_fmi2_function() {
    let text = std::fs::read_to_string(committed_path(FmiVersion::V3)).unwrap();
    let found: Vec<&str> = text
        .lines()
        .filter(|l| l.contains("fmi2") || l.contains("fmuGUID"))
        .collect();
    assert!(found.is_empty(), "{found:#?}");
    assert!(text.contains("read at fmi3ExitInitializationMode"));
    let text2 = std::fs::read_to_string(committed_path(FmiVersion::V2)).unwrap();
    assert!(
        !text2.contains("fmi3"),
        "the FMI 2.0 description names FMI 3.0 functions"
    );
}
