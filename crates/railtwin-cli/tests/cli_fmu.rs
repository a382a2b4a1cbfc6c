//! `railtwin fmu`: packaging, the generated model description, bad input (exit 2, no output).

use std::io::Read;

mod common;
use common::railtwin;

fn committed_model_description() -> String {
    std::fs::read_to_string(concat!(
        env!("CARGO_MANIFEST_DIR"),
        "/../../modelDescription/modelDescription.xml"
    ))
    .unwrap()
}

#[test]
fn write_model_description_writes_the_committed_file() {
    let dir = tempfile::tempdir().unwrap();
    let out = railtwin(
        &[
            "fmu",
            "--write-model-description",
            "md/modelDescription.xml",
        ],
        dir.path(),
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let written = std::fs::read_to_string(dir.path().join("md/modelDescription.xml")).unwrap();
    assert_eq!(written, committed_model_description());
}

#[test]
fn packages_a_binary_into_the_fmu_layout() {
    let dir = tempfile::tempdir().unwrap();
    // Any ELF file stands in for the library: packaging copies it as it is.
    let mut fake = b"\x7fELF".to_vec();
    fake.extend_from_slice(&[0u8; 60]);
    std::fs::write(dir.path().join("lib.so"), &fake).unwrap();
    let out = railtwin(
        &["fmu", "--binary", "lib.so", "--out", "dist/x.fmu"],
        dir.path(),
    );
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let f = std::fs::File::open(dir.path().join("dist/x.fmu")).unwrap();
    let mut zip = zip::ZipArchive::new(f).unwrap();
    let mut md = String::new();
    zip.by_name("modelDescription.xml")
        .unwrap()
        .read_to_string(&mut md)
        .unwrap();
    assert_eq!(md, committed_model_description());
    let mut so = Vec::new();
    zip.by_name("binaries/linux64/railtwin.so")
        .unwrap()
        .read_to_end(&mut so)
        .unwrap();
    assert_eq!(so, fake);
    assert!(zip.by_name("documentation/index.html").is_ok());
}

#[test]
fn bad_binary_is_exit_2_with_no_output() {
    let dir = tempfile::tempdir().unwrap();
    std::fs::write(dir.path().join("notelf.so"), b"hello").unwrap();
    for (bin, words) in [("missing.so", "no such file"), ("notelf.so", "not an ELF")] {
        let out = railtwin(&["fmu", "--binary", bin, "--out", "dist/x.fmu"], dir.path());
        assert_eq!(out.status.code(), Some(2), "{bin}");
        let err = String::from_utf8_lossy(&out.stderr);
        assert!(err.contains(bin) && err.contains(words), "{err}");
        assert!(
            !dir.path().join("dist").exists(),
            "no output directory for bad input"
        );
    }
}
