//! Output files written whole or not at all: a temporary file in the destination's directory
//! (so the rename is atomic), renamed over the destination only on success. Dropped without
//! [`persist`], the temporary file is removed and an existing destination is left as it was.

use std::path::{Path, PathBuf};

use tempfile::NamedTempFile;

use crate::CliError;

/// The directory of `path` (`.` for a bare file name), created if missing.
fn parent_dir(path: &Path) -> Result<PathBuf, CliError> {
    let dir = match path.parent() {
        Some(d) if !d.as_os_str().is_empty() => d.to_path_buf(),
        _ => PathBuf::from("."),
    };
    std::fs::create_dir_all(&dir).map_err(|e| CliError::io(&dir, e))?;
    Ok(dir)
}

/// A temporary file beside `path`, named `.railtwin-XXXXXX<suffix>` (the suffix keeps the
/// extension for writers that choose their format by it).
pub fn temp_beside(path: &Path, suffix: &str) -> Result<NamedTempFile, CliError> {
    let dir = parent_dir(path)?;
    let mut b = tempfile::Builder::new();
    b.prefix(".railtwin-").suffix(suffix);
    #[cfg(unix)]
    {
        // The mode of any new file, 0666 less the umask (tempfile's default is 0600).
        use std::os::unix::fs::PermissionsExt;
        b.permissions(std::fs::Permissions::from_mode(0o666));
    }
    b.tempfile_in(&dir).map_err(|e| CliError::io(&dir, e))
}

/// Gives the finished files `paths` the mode a new file gets here (0666 less the umask), for
/// files written by library code that creates them 0600 (`railtwin synth`'s). The mode is
/// read from a probe file made in the same directory, so no process-wide umask is touched.
pub fn honour_umask(paths: &[PathBuf]) -> Result<(), CliError> {
    #[cfg(unix)]
    for path in paths {
        let probe = temp_beside(path, ".mode")?;
        let mode = probe
            .as_file()
            .metadata()
            .map_err(|e| CliError::io(path, e))?
            .permissions();
        drop(probe);
        std::fs::set_permissions(path, mode).map_err(|e| CliError::io(path, e))?;
    }
    #[cfg(not(unix))]
    let _ = paths;
    Ok(())
}

/// Renames the finished temporary file to `path`.
pub fn persist(tmp: NamedTempFile, path: &Path) -> Result<PathBuf, CliError> {
    tmp.as_file()
        .sync_all()
        .map_err(|e| CliError::io(path, e))?;
    tmp.persist(path).map_err(|e| CliError::io(path, e.error))?;
    Ok(path.to_path_buf())
}
