//! The committed `modelDescription/modelDescription.xml` must be what the variable table
//! generates (the "generated file must be up to date" pattern). Regenerate on purpose with
//! `UPDATE_GOLDEN=1 cargo test -p railtwin-fmu --test model_description_golden`.

use std::path::PathBuf;

fn committed_path() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join("modelDescription")
        .join("modelDescription.xml")
}

#[test]
fn committed_model_description_is_up_to_date() {
    let generated = railtwin_fmu::model_description::model_description_xml();
    let path = committed_path();
    if std::env::var_os("UPDATE_GOLDEN").is_some_and(|v| v == "1") {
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
}
