//! The packaged .fmu: layout, the committed modelDescription.xml, a binary that loads on
//! glibc 2.17 (highest GLIBC symbol version <= 2.17) and exports only the fmi* functions, and a
//! Windows DLL that exports only them and `DllMain`.

mod common;

use std::io::Read;
use std::process::Command;

fn entry(zip: &mut zip::ZipArchive<std::fs::File>, name: &str) -> Vec<u8> {
    let mut f = zip
        .by_name(name)
        .unwrap_or_else(|e| panic!("{name} is missing from the .fmu: {e}"));
    let mut v = Vec::new();
    f.read_to_end(&mut v).unwrap();
    v
}

/// Every `GLIBC_x.y[.z]` version named in the binary (the version needs live in .dynstr).
fn glibc_versions(bin: &[u8]) -> Vec<Vec<u32>> {
    let pat = b"GLIBC_";
    let mut out = Vec::new();
    for i in 0..bin.len().saturating_sub(pat.len()) {
        if &bin[i..i + pat.len()] != pat {
            continue;
        }
        let rest = &bin[i + pat.len()..];
        let n = rest
            .iter()
            .take_while(|b| b.is_ascii_digit() || **b == b'.')
            .count();
        let s = std::str::from_utf8(&rest[..n]).unwrap();
        let v: Vec<u32> = s.split('.').filter_map(|p| p.parse().ok()).collect();
        if !v.is_empty() {
            out.push(v);
        }
    }
    out.sort();
    out.dedup();
    out
}

#[test]
fn fmu_layout_and_committed_model_description() {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(common::fmu_path()).unwrap()).unwrap();
    let md = entry(&mut zip, "modelDescription.xml");
    let committed = std::fs::read(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../modelDescription/modelDescription.xml"
    ))
    .unwrap();
    assert!(
        md == committed,
        "the .fmu's modelDescription.xml is not the committed one: rebuild the FMU"
    );
    entry(&mut zip, "binaries/linux64/railtwin.so");
    assert!(entry(&mut zip, "binaries/win64/railtwin.dll").starts_with(b"MZ"));
    let doc = String::from_utf8(entry(&mut zip, "documentation/index.html")).unwrap();
    assert!(doc.contains("fastener_gamma[169]"));
    for i in 0..zip.len() {
        let name = zip.by_index(i).unwrap().name().to_string();
        assert!(!name.contains('\\'), "zip entry with a backslash: {name}");
    }
}

#[test]
fn binary_needs_at_most_glibc_2_17_and_exports_only_fmi_functions() {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(common::fmu_path()).unwrap()).unwrap();
    let bin = entry(&mut zip, "binaries/linux64/railtwin.so");
    let versions = glibc_versions(&bin);
    assert!(
        !versions.is_empty(),
        "no GLIBC symbol versions found: not a glibc binary?"
    );
    let highest = versions.last().unwrap().clone();
    eprintln!("highest GLIBC symbol version: {highest:?}");
    assert!(
        highest <= vec![2, 17],
        "the binary needs GLIBC_{highest:?}: build it with scripts/build-fmu.sh (cargo zigbuild --target x86_64-unknown-linux-gnu.2.17)"
    );
    let dir = tempfile::tempdir().unwrap();
    let so = dir.path().join("railtwin.so");
    std::fs::write(&so, &bin).unwrap();
    let out = Command::new("nm")
        .args(["-D", "--defined-only"])
        .arg(&so)
        .output()
        .expect("run nm (binutils)");
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout);
    let symbols: Vec<&str> = text
        .lines()
        .filter_map(|l| l.split_whitespace().nth(2))
        .collect();
    let names: Vec<String> = symbols.iter().map(|s| s.to_string()).collect();
    check_fmi_exports(&names, &[]);
    let needed = Command::new("objdump")
        .arg("-p")
        .arg(&so)
        .output()
        .expect("run objdump");
    let text = String::from_utf8_lossy(&needed.stdout);
    assert!(!text.contains("libgcc_s"), "the binary needs libgcc_s");
}

/// The names in the export table of a PE DLL (`objdump -p`).
fn pe_exports(dll: &std::path::Path) -> Vec<String> {
    let out = Command::new("objdump")
        .arg("-p")
        .arg(dll)
        .output()
        .expect("run objdump");
    assert!(out.status.success());
    let text = String::from_utf8_lossy(&out.stdout).into_owned();
    let table = text
        .split("[Ordinal/Name Pointer] Table")
        .nth(1)
        .expect("the DLL has an export name table");
    table
        .lines()
        .skip(1)
        .take_while(|l| !l.trim().is_empty())
        .filter_map(|l| l.split(']').nth(1).map(|n| n.trim().to_string()))
        .collect()
}

#[test]
fn windows_dll_exports_only_fmi_functions_and_dllmain() {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(common::fmu_path()).unwrap()).unwrap();
    let dll = entry(&mut zip, "binaries/win64/railtwin.dll");
    let dir = tempfile::tempdir().unwrap();
    let path = dir.path().join("railtwin.dll");
    std::fs::write(&path, &dll).unwrap();
    check_fmi_exports(&pe_exports(&path), &["DllMain"]);
}

/// Every function `fmi2Functions.h` of FMI 2.0 declares: the 25 common to both interface types
/// (FMI 2.0.4, section 2.1), the 9 of Co-Simulation (section 4.2) and the 10 of Model Exchange
/// (section 3.2). A loader such as fmuloader resolves all 44, whatever the FMU's type.
const FMI2_FUNCTIONS: [&str; 44] = [
    // common
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    // Co-Simulation
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
    // Model Exchange
    "fmi2EnterEventMode",
    "fmi2NewDiscreteStates",
    "fmi2EnterContinuousTimeMode",
    "fmi2CompletedIntegratorStep",
    "fmi2SetTime",
    "fmi2SetContinuousStates",
    "fmi2GetDerivatives",
    "fmi2GetEventIndicators",
    "fmi2GetContinuousStates",
    "fmi2GetNominalsOfContinuousStates",
];

/// The exports are the 44 functions of fmi2Functions.h ([`FMI2_FUNCTIONS`]), the 75 of
/// FMI 3.0 (fmi3Functions.h, 3.0.2) and `extra`, nothing else.
fn check_fmi_exports(names: &[String], extra: &[&str]) {
    let other: Vec<&String> = names
        .iter()
        .filter(|n| {
            !n.starts_with("fmi2") && !n.starts_with("fmi3") && !extra.contains(&n.as_str())
        })
        .collect();
    assert!(
        other.is_empty(),
        "exports that are not fmi* or {extra:?}: {other:?}"
    );
    let count = |p: &str| names.iter().filter(|n| n.starts_with(p)).count();
    let mut fmi2: Vec<&str> = names
        .iter()
        .map(String::as_str)
        .filter(|n| n.starts_with("fmi2"))
        .collect();
    fmi2.sort_unstable();
    let mut expected = FMI2_FUNCTIONS.to_vec();
    expected.sort_unstable();
    assert_eq!(fmi2, expected, "the functions of fmi2Functions.h");
    assert_eq!(count("fmi3"), 75, "FMI 3.0 has 75 functions: {names:?}");
}
