//! Output paths checked before the work starts: a command that runs for minutes must not
//! find at its end that its result cannot be written. A directory given for a file, a file
//! given for a directory, a parent that is a file, or a directory without write permission is
//! a usage error (exit 2) naming the option and the path, before any run. The checks make
//! nothing: they write and remove a probe file in the nearest directory that exists, so a
//! command that then fails on bad input still leaves no directory behind.

use std::path::{Path, PathBuf};

use crate::CliError;

/// `path` (the value of `option`) can be written as a file: it is not a directory, and the
/// directory that will hold it exists, or can be made, and takes a new file.
pub fn check_file(option: &str, path: &Path) -> Result<(), CliError> {
    if path.is_dir() {
        return Err(CliError::usage(
            option,
            format!(
                "{} is a directory; give the path of a file (for example {})",
                path.display(),
                path.join("result").display()
            ),
        ));
    }
    let parent = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    writable_dir(option, &parent)
}

/// `dir` (the value of `option`) can hold output files: it is a directory, or can be made
/// one, that takes a new file.
pub fn check_dir(option: &str, dir: &Path) -> Result<(), CliError> {
    if dir.exists() && !dir.is_dir() {
        return Err(CliError::usage(
            option,
            format!(
                "{} exists and is not a directory; give a directory (it is made if missing)",
                dir.display()
            ),
        ));
    }
    writable_dir(option, dir)
}

/// `dir`, or the nearest of its ancestors that exists, is a directory that takes a new file
/// (a probe file is written there and removed).
fn writable_dir(option: &str, dir: &Path) -> Result<(), CliError> {
    let mut existing = dir;
    while !existing.exists() {
        match existing.parent() {
            Some(p) if !p.as_os_str().is_empty() => existing = p,
            _ => {
                existing = Path::new(".");
                break;
            }
        }
    }
    if !existing.is_dir() {
        return Err(CliError::usage(
            option,
            format!(
                "{} cannot be made: {} is not a directory",
                dir.display(),
                existing.display()
            ),
        ));
    }
    let probe = tempfile::Builder::new()
        .prefix(".railtwin-")
        .suffix(".probe")
        .tempfile_in(existing);
    match probe {
        Ok(tmp) => {
            drop(tmp);
            Ok(())
        }
        Err(e) => Err(CliError::usage(
            option,
            format!(
                "{} cannot be written (in {}: {e})",
                dir.display(),
                existing.display()
            ),
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_directory_given_for_a_file_is_a_usage_error() {
        let d = tempfile::tempdir().unwrap();
        let e = check_file("--out", d.path()).unwrap_err();
        assert_eq!(e.exit_code(), 2);
        assert!(e.chain().starts_with("--out: "), "{}", e.chain());
        assert!(e.chain().contains("is a directory"), "{}", e.chain());
    }

    #[test]
    fn a_file_given_for_a_directory_is_a_usage_error() {
        let d = tempfile::tempdir().unwrap();
        let f = d.path().join("afile");
        std::fs::write(&f, "keep").unwrap();
        let e = check_dir("--out-dir", &f).unwrap_err();
        assert_eq!(e.exit_code(), 2);
        assert!(e.chain().contains("is not a directory"), "{}", e.chain());
        assert_eq!(std::fs::read_to_string(&f).unwrap(), "keep");
    }

    #[test]
    fn a_new_file_in_a_new_directory_passes_and_makes_nothing() {
        let d = tempfile::tempdir().unwrap();
        check_file("--out", &d.path().join("a/b/result.json")).unwrap();
        check_dir("--out-dir", &d.path().join("c")).unwrap();
        let left: Vec<_> = std::fs::read_dir(d.path()).unwrap().collect();
        assert!(left.is_empty(), "made or left behind: {left:?}");
    }

    #[test]
    fn a_parent_that_is_a_file_is_a_usage_error() {
        let d = tempfile::tempdir().unwrap();
        std::fs::write(d.path().join("afile"), "").unwrap();
        let e = check_file("--out", &d.path().join("afile/result.json")).unwrap_err();
        assert_eq!(e.exit_code(), 2);
    }
}
