//! `railtwin fmu`: packages the FMI 2.0 Co-Simulation FMU.
//!
//! The `.fmu` is a zip with `modelDescription.xml` (generated from the variable table of
//! railtwin-fmu), `binaries/linux64/railtwin.so` (the railtwin-fmu cdylib) and
//! `documentation/index.html`. The default output is `dist/railtwin.fmu`.
//! `scripts/build-fmu.sh` builds the binary for glibc >= 2.17 (cargo-zigbuild) and calls this.

use std::io::Write;
use std::path::{Path, PathBuf};

use railtwin_fmu::model_description::{documentation_html, model_description_xml};
use railtwin_fmu::variables::MODEL_IDENTIFIER;

use crate::{atomic_file, CliError};

/// Default output path of `railtwin fmu`.
pub const DEFAULT_OUT: &str = "dist/railtwin.fmu";

/// Arguments of `railtwin fmu`.
#[derive(Debug, clap::Args)]
pub struct FmuArgs {
    /// Where to write the .fmu.
    #[arg(long, default_value = DEFAULT_OUT)]
    pub out: PathBuf,
    /// The railtwin-fmu shared library to package. Default: the first that exists of
    /// <target>/x86_64-unknown-linux-gnu/release/librailtwin_fmu.so (the glibc 2.17 build of
    /// scripts/build-fmu.sh) and <target>/release/librailtwin_fmu.so, next to this executable.
    #[arg(long)]
    pub binary: Option<PathBuf>,
    /// Instead of packaging, write modelDescription.xml (generated from the variable table) to
    /// this path, e.g. modelDescription/modelDescription.xml (the committed copy).
    #[arg(long, value_name = "PATH")]
    pub write_model_description: Option<PathBuf>,
}

/// Runs `railtwin fmu`.
pub fn run(args: FmuArgs) -> Result<(), CliError> {
    if let Some(path) = args.write_model_description {
        write_atomically(&path, model_description_xml().as_bytes())?;
        println!("wrote {}", path.display());
        return Ok(());
    }
    let binary = match args.binary {
        Some(b) => {
            if !b.is_file() {
                return Err(CliError::BadFile {
                    path: b,
                    message: "--binary: no such file (build it with scripts/build-fmu.sh or cargo build --release -p railtwin-fmu)".into(),
                });
            }
            b
        }
        None => default_binary()?,
    };
    let lib = std::fs::read(&binary).map_err(|e| CliError::io(&binary, e))?;
    if !lib.starts_with(b"\x7fELF") {
        return Err(CliError::BadFile {
            path: binary,
            message: "--binary: not an ELF shared library (expected librailtwin_fmu.so)".into(),
        });
    }
    let zip = package(&lib).map_err(|e| CliError::Other(format!("building the zip: {e}")))?;
    write_atomically(&args.out, &zip)?;
    println!(
        "wrote {} ({} bytes; binary {})",
        args.out.display(),
        zip.len(),
        binary.display()
    );
    Ok(())
}

/// The .fmu zip of a binary, in memory.
pub fn package(lib: &[u8]) -> Result<Vec<u8>, zip::result::ZipError> {
    let mut buf = std::io::Cursor::new(Vec::new());
    {
        let mut z = zip::ZipWriter::new(&mut buf);
        let deflate = zip::write::SimpleFileOptions::default()
            .compression_method(zip::CompressionMethod::Deflated);
        let exe = deflate.unix_permissions(0o755);
        z.start_file("modelDescription.xml", deflate)?;
        z.write_all(model_description_xml().as_bytes())?;
        z.add_directory("binaries/", deflate)?;
        z.add_directory("binaries/linux64/", deflate)?;
        z.start_file(format!("binaries/linux64/{MODEL_IDENTIFIER}.so"), exe)?;
        z.write_all(lib)?;
        z.add_directory("documentation/", deflate)?;
        z.start_file("documentation/index.html", deflate)?;
        z.write_all(documentation_html().as_bytes())?;
        z.add_directory("resources/", deflate)?;
        z.finish()?;
    }
    Ok(buf.into_inner())
}

fn default_binary() -> Result<PathBuf, CliError> {
    let exe = std::env::current_exe()
        .map_err(|e| CliError::Other(format!("locating this executable: {e}")))?;
    let dir = exe.parent().unwrap_or(Path::new("."));
    // <target>/release/railtwin -> <target>
    let target = dir.parent().unwrap_or(dir);
    let candidates = [
        target.join("x86_64-unknown-linux-gnu/release/librailtwin_fmu.so"),
        dir.join("librailtwin_fmu.so"),
        target.join("release/librailtwin_fmu.so"),
    ];
    candidates
        .iter()
        .find(|p| p.is_file())
        .cloned()
        .ok_or_else(|| {
            CliError::Other(format!(
                "no railtwin-fmu binary found (looked for {}); build it with scripts/build-fmu.sh, or pass --binary",
                candidates
                    .iter()
                    .map(|p| p.display().to_string())
                    .collect::<Vec<_>>()
                    .join(", ")
            ))
        })
}

/// Writes to a temporary file in the same directory, then renames: no partial output.
fn write_atomically(path: &Path, bytes: &[u8]) -> Result<(), CliError> {
    let mut tmp = atomic_file::temp_beside(path, ".tmp")?;
    tmp.write_all(bytes).map_err(|e| CliError::io(path, e))?;
    atomic_file::persist(tmp, path)?;
    Ok(())
}
