//! The modules of `fmu/src` depend on each other in one direction: the words and the URI
//! helpers, the variable table, the descriptions generated from it, the FMI state machine
//! and the model glue, then the C ABI. A file may name (`crate::module`) only modules before
//! it in [`LAYERS`], so no two modules import each other, directly or through others.

use std::path::PathBuf;

/// Every module of the crate, lowest first (`lib.rs` declares them all and is not listed).
const LAYERS: &[&str] = &[
    // leaves
    "text",
    "uri",
    // the variable table
    "variables",
    "variables_fmi3",
    // the descriptions
    "model_description_common",
    "model_description_fmi3",
    "model_description",
    // the FMI state machine and the model glue
    "fmi",
    "model",
    // the library destructor and the C ABI
    "unload",
    "fmi2_c",
    "fmi3_c",
];

/// The modules a source text names as `crate::<module>` outside comments.
fn named_modules(src: &str) -> Vec<String> {
    let mut out = Vec::new();
    for line in src.lines() {
        let code = line.split("//").next().unwrap_or("");
        let mut rest = code;
        while let Some(p) = rest.find("crate::") {
            let after = &rest[p + "crate::".len()..];
            let name: String = after
                .chars()
                .take_while(|c| c.is_ascii_alphanumeric() || *c == '_')
                .collect();
            // `crate::{a, b}` is not used in this crate; a plain name is a module or an item
            // of lib.rs (`crate::guid`), which is not a module.
            if LAYERS.contains(&name.as_str()) {
                out.push(name);
            }
            rest = after;
        }
    }
    out
}

#[test]
fn every_module_names_only_modules_below_it() {
    let src = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("src");
    let mut files: Vec<String> = std::fs::read_dir(&src)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .filter(|f| f.ends_with(".rs") && f != "lib.rs")
        .map(|f| f.trim_end_matches(".rs").to_string())
        .collect();
    files.sort();
    let mut listed: Vec<String> = LAYERS.iter().map(|s| s.to_string()).collect();
    listed.sort();
    assert_eq!(
        files, listed,
        "every module of fmu/src has a place in LAYERS"
    );
    let mut wrong = Vec::new();
    for (rank, module) in LAYERS.iter().enumerate() {
        let text = std::fs::read_to_string(src.join(format!("{module}.rs"))).unwrap();
        for used in named_modules(&text) {
            let r = LAYERS.iter().position(|m| *m == used).unwrap();
            if r > rank {
                wrong.push(format!("{module} names {used}, which is above it"));
            }
        }
    }
    assert!(wrong.is_empty(), "{wrong:#?}");
}

#[test]
fn the_check_sees_a_module_named_in_code() {
    // The scanner itself: imports and paths in code count, comments do not.
    let src = "use crate::fmi::{Call};\nlet x = crate::model::num(1.0); // crate::fmi3_c\n/// [`crate::unload`]\n";
    assert_eq!(named_modules(src), ["fmi", "model"]);
}
