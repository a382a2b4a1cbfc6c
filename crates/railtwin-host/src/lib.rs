//! # railtwin-host
//!
//! A small FMI 2.0 Co-Simulation importer: it unpacks a `.fmu` into a temporary directory,
//! reads its `modelDescription.xml`, loads `binaries/linux64/<modelIdentifier>.so` (on
//! Windows `binaries/win64/<modelIdentifier>.dll`) with libloading, and drives any conforming FMU through a safe API.
//!
//! ```no_run
//! use railtwin_host::{Fmu, StepResult};
//! let fmu = Fmu::open("dist/railtwin.fmu")?;
//! let mut inst = fmu.instantiate("run1")?;
//! inst.setup_experiment(0.0, Some(1.0))?;
//! inst.enter_initialization_mode()?;
//! inst.set_real_by_name("fastener_gamma[169]", 0.5)?;
//! inst.exit_initialization_mode()?;
//! let h = 1e-3;
//! for n in 0..1000 {
//!     if inst.do_step(n as f64 * h, h)? == StepResult::Discarded {
//!         break; // the model stopped early: see inst.last_successful_time()
//!     }
//!     let f1 = inst.get_real_by_name("contact_force_n[1]")?;
//! }
//! inst.terminate()?;
//! # Ok::<(), railtwin_host::HostError>(())
//! ```
//!
//! Errors carry the function, the status and the FMU's log messages of that call. An
//! instance may be moved to another thread; FMU states are handles owned by their instance.

pub mod description;
mod ffi;

use std::collections::HashSet;
use std::ffi::{c_char, c_int, CString};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use percent_encoding::{utf8_percent_encode, AsciiSet, CONTROLS};
use thiserror::Error;

pub use description::{ModelDescription, ScalarVariable, VarType};
pub use ffi::LogMessage;
use ffi::{Api, CallbackFunctions, LogBuffer};

/// Everything that can go wrong when hosting an FMU.
#[derive(Debug, Error)]
pub enum HostError {
    #[error("{path}: {message}")]
    Unpack { path: PathBuf, message: String },
    #[error("{source_name}: {message}")]
    ModelDescription {
        source_name: String,
        message: String,
    },
    #[error("loading {path}: {message}")]
    Load { path: PathBuf, message: String },
    #[error("fmi2Instantiate returned NULL{}", log_suffix(.log))]
    Instantiate { log: Vec<LogMessage> },
    #[error("{function} returned {}{}", status_name(*.status), log_suffix(.log))]
    Status {
        function: &'static str,
        status: i32,
        log: Vec<LogMessage>,
    },
    #[error("no variable named {0:?}")]
    UnknownName(String),
    #[error("{0}")]
    Usage(String),
}

impl HostError {
    /// The fmi2Status of a failed call, if that is what this error is.
    pub fn status(&self) -> Option<i32> {
        match self {
            HostError::Status { status, .. } => Some(*status),
            _ => None,
        }
    }

    /// The FMU's log messages attached to this error.
    pub fn log(&self) -> &[LogMessage] {
        match self {
            HostError::Status { log, .. } | HostError::Instantiate { log } => log,
            _ => &[],
        }
    }
}

fn status_name(s: i32) -> &'static str {
    match s {
        0 => "fmi2OK",
        1 => "fmi2Warning",
        2 => "fmi2Discard",
        3 => "fmi2Error",
        4 => "fmi2Fatal",
        5 => "fmi2Pending",
        _ => "an unknown status",
    }
}

fn log_suffix(log: &[LogMessage]) -> String {
    if log.is_empty() {
        String::new()
    } else {
        let m: Vec<&str> = log.iter().map(|m| m.message.as_str()).collect();
        format!(": {}", m.join("; "))
    }
}

/// fmi2Status values.
pub mod status {
    pub const OK: i32 = 0;
    pub const WARNING: i32 = 1;
    pub const DISCARD: i32 = 2;
    pub const ERROR: i32 = 3;
    pub const FATAL: i32 = 4;
}

/// An unpacked, loaded FMU. Cheap to share between threads (`Arc` inside).
pub struct Fmu {
    inner: Arc<FmuInner>,
}

struct FmuInner {
    api: Api,
    description: ModelDescription,
    dir: tempfile::TempDir,
}

const URI_PATH: &AsciiSet = &CONTROLS
    .add(b' ')
    .add(b'"')
    .add(b'#')
    .add(b'%')
    .add(b'<')
    .add(b'>')
    .add(b'?')
    .add(b'`')
    .add(b'{')
    .add(b'}');

/// The FMI 2.0 platform folder of this host's binaries: `linux64` or `win64`.
pub const PLATFORM_DIR: &str = if cfg!(windows) { "win64" } else { "linux64" };

/// A `file:` URI of an absolute local path (RFC 8089): `file:///tmp/x`, and on Windows
/// `file:///C:/x` (backslashes become slashes).
pub fn file_uri(p: &Path) -> String {
    let s = p.to_string_lossy().replace('\\', "/");
    let slash = if s.starts_with('/') { "" } else { "/" };
    format!("file://{slash}{}", utf8_percent_encode(&s, URI_PATH))
}

/// Where the FMU's resources are, for `fmi2Instantiate`.
#[derive(Debug, Clone, PartialEq)]
pub enum ResourceLocation {
    /// The unpacked `resources/` directory as a `file:///` URI.
    Default,
    /// A NULL pointer (for tests of an FMU's argument checks).
    Null,
    /// This string.
    Custom(String),
}

/// Options of [`Fmu::instantiate_with`].
#[derive(Debug, Clone)]
pub struct InstantiateOptions {
    pub instance_name: String,
    /// `loggingOn` of fmi2Instantiate.
    pub logging_on: bool,
    /// Print every log message to stderr as it arrives.
    pub echo_log: bool,
    /// Pass this GUID instead of the one in modelDescription.xml (tests).
    pub guid_override: Option<String>,
    pub resource_location: ResourceLocation,
}

impl InstantiateOptions {
    /// Default options with this instance name.
    pub fn new(name: &str) -> Self {
        Self {
            instance_name: name.to_string(),
            logging_on: false,
            echo_log: false,
            guid_override: None,
            resource_location: ResourceLocation::Default,
        }
    }
}

impl Fmu {
    /// Unpacks `path` (a .fmu zip) to a temporary directory, reads modelDescription.xml and
    /// loads the Co-Simulation binary of this platform ([`PLATFORM_DIR`]).
    pub fn open(path: impl AsRef<Path>) -> Result<Self, HostError> {
        let path = path.as_ref();
        let unpack = |m: String| HostError::Unpack {
            path: path.to_path_buf(),
            message: m,
        };
        let file = std::fs::File::open(path).map_err(|e| unpack(e.to_string()))?;
        let mut zip = zip::ZipArchive::new(file).map_err(|e| unpack(format!("not a zip: {e}")))?;
        let dir = tempfile::Builder::new()
            .prefix("railtwin-host-")
            .tempdir()
            .map_err(|e| unpack(format!("creating a temporary directory: {e}")))?;
        zip.extract(dir.path())
            .map_err(|e| unpack(format!("extracting: {e}")))?;
        let md_path = dir.path().join("modelDescription.xml");
        let xml = std::fs::read_to_string(&md_path)
            .map_err(|e| unpack(format!("modelDescription.xml: {e}")))?;
        let description =
            ModelDescription::parse(&xml, &format!("{}!modelDescription.xml", path.display()))?;
        let id = description.cs_model_identifier.clone().ok_or_else(|| {
            unpack("modelDescription.xml has no <CoSimulation> element".to_string())
        })?;
        let lib = dir
            .path()
            .join("binaries")
            .join(PLATFORM_DIR)
            .join(format!("{id}.{}", std::env::consts::DLL_EXTENSION));
        let api = Api::load(&lib)?;
        Ok(Self {
            inner: Arc::new(FmuInner {
                api,
                description,
                dir,
            }),
        })
    }

    /// The parsed modelDescription.xml.
    pub fn description(&self) -> &ModelDescription {
        &self.inner.description
    }

    /// The directory the FMU was unpacked to (removed when the last handle is dropped).
    pub fn unpacked_dir(&self) -> &Path {
        self.inner.dir.path()
    }

    /// `file:///.../resources` of the unpacked FMU (on Windows `file:///C:/.../resources`).
    pub fn resource_uri(&self) -> String {
        file_uri(&self.inner.dir.path().join("resources"))
    }

    /// `fmi2GetVersion` of the binary.
    pub fn version(&self) -> String {
        // SAFETY: fmi2GetVersion takes no argument and returns a static NUL-terminated string.
        let p = unsafe { (self.inner.api.get_version)() };
        cstr_lossy(p)
    }

    /// `fmi2GetTypesPlatform` of the binary.
    pub fn types_platform(&self) -> String {
        // SAFETY: as for fmi2GetVersion.
        let p = unsafe { (self.inner.api.get_types_platform)() };
        cstr_lossy(p)
    }

    /// Instantiates a Co-Simulation slave with logging off.
    pub fn instantiate(&self, name: &str) -> Result<Instance, HostError> {
        self.instantiate_with(InstantiateOptions::new(name))
    }

    /// Instantiates a Co-Simulation slave.
    pub fn instantiate_with(&self, opts: InstantiateOptions) -> Result<Instance, HostError> {
        let log = Box::new(LogBuffer {
            echo: opts.echo_log,
            ..LogBuffer::default()
        });
        let callbacks = Box::new(CallbackFunctions {
            logger: Some(ffi::logger()),
            allocate_memory: None,
            free_memory: None,
            step_finished: None,
            component_environment: (&*log as *const LogBuffer).cast_mut().cast(),
        });
        let usage = |m: &str| HostError::Usage(m.to_string());
        let name = CString::new(opts.instance_name.clone())
            .map_err(|_| usage("instance name contains NUL"))?;
        let guid = CString::new(
            opts.guid_override
                .clone()
                .unwrap_or_else(|| self.inner.description.guid.clone()),
        )
        .map_err(|_| usage("GUID contains NUL"))?;
        let res = match &opts.resource_location {
            ResourceLocation::Default => Some(self.resource_uri()),
            ResourceLocation::Null => None,
            ResourceLocation::Custom(s) => Some(s.clone()),
        };
        let res = res
            .map(CString::new)
            .transpose()
            .map_err(|_| usage("resource location contains NUL"))?;
        let res_ptr = res.as_ref().map_or(std::ptr::null(), |r| r.as_ptr());
        // SAFETY: every string is NUL-terminated and outlives the call; `callbacks` and `log`
        // are boxed and kept alive by the instance for the component's whole life (FMI 2.0
        // requires the callback struct to stay valid until fmi2FreeInstance).
        let c = unsafe {
            (self.inner.api.instantiate)(
                name.as_ptr(),
                1, // fmi2CoSimulation
                guid.as_ptr(),
                res_ptr,
                &*callbacks,
                0,
                c_int::from(opts.logging_on),
            )
        };
        if c.is_null() {
            let log = log.messages.lock().map(|m| m.clone()).unwrap_or_default();
            return Err(HostError::Instantiate { log });
        }
        Ok(Instance {
            fmu: self.inner.clone(),
            c,
            log,
            _callbacks: callbacks,
            states: HashSet::new(),
            log_mark: 0,
        })
    }
}

fn cstr_lossy(p: *const c_char) -> String {
    if p.is_null() {
        return String::new();
    }
    // SAFETY: a non-NULL string returned by the FMU is NUL-terminated and static.
    unsafe { std::ffi::CStr::from_ptr(p) }
        .to_string_lossy()
        .into_owned()
}

/// Outcome of [`Instance::do_step`].
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StepResult {
    /// fmi2OK or fmi2Warning: the FMU is at the communication point.
    Completed,
    /// fmi2Discard: the FMU stopped early ([`Instance::terminated`],
    /// [`Instance::last_successful_time`]).
    Discarded,
}

/// A saved FMU state: a handle owned by the instance that made it (freed with
/// [`Instance::free_state`] or when the instance is dropped).
#[derive(Debug, PartialEq, Eq, Hash)]
pub struct FmuState {
    ptr: usize,
}

/// One FMU instance (an fmi2Component).
pub struct Instance {
    fmu: Arc<FmuInner>,
    c: ffi::Component,
    log: Box<LogBuffer>,
    _callbacks: Box<CallbackFunctions>,
    states: HashSet<usize>,
    log_mark: usize,
}

// SAFETY: FMI 2.0 lets an instance be called from any thread as long as calls do not overlap;
// every method takes `&mut self`, so calls on one instance never overlap. The log buffer is
// behind a Mutex.
unsafe impl Send for Instance {}

impl Instance {
    fn api(&self) -> &Api {
        &self.fmu.api
    }

    /// The parsed modelDescription.xml.
    pub fn description(&self) -> &ModelDescription {
        &self.fmu.description
    }

    /// Every message the FMU logged so far.
    pub fn log_messages(&self) -> Vec<LogMessage> {
        self.log
            .messages
            .lock()
            .map(|m| m.clone())
            .unwrap_or_default()
    }

    fn new_messages(&mut self) -> Vec<LogMessage> {
        let all = self.log_messages();
        let new = all.get(self.log_mark..).unwrap_or(&[]).to_vec();
        self.log_mark = all.len();
        new
    }

    fn check(&mut self, function: &'static str, status: c_int) -> Result<i32, HostError> {
        if status <= status::WARNING {
            self.log_mark = self.log_messages().len();
            Ok(status)
        } else {
            Err(HostError::Status {
                function,
                status,
                log: self.new_messages(),
            })
        }
    }

    /// The value reference of the variable `name`.
    pub fn vr(&self, name: &str) -> Result<u32, HostError> {
        self.description()
            .variable(name)
            .map(|v| v.value_reference)
            .ok_or_else(|| HostError::UnknownName(name.to_string()))
    }

    /// `fmi2SetDebugLogging`.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), HostError> {
        let owned: Vec<CString> = categories
            .iter()
            .map(|c| CString::new(*c).map_err(|_| HostError::Usage("category contains NUL".into())))
            .collect::<Result<_, _>>()?;
        let ptrs: Vec<*const c_char> = owned.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: `ptrs` holds `ptrs.len()` valid C strings that outlive the call.
        let s = unsafe {
            (self.api().set_debug_logging)(self.c, c_int::from(on), ptrs.len(), ptrs.as_ptr())
        };
        self.check("fmi2SetDebugLogging", s).map(|_| ())
    }

    /// `fmi2SetupExperiment` (no tolerance).
    pub fn setup_experiment(&mut self, start_s: f64, stop_s: Option<f64>) -> Result<(), HostError> {
        // SAFETY: plain values on a live component.
        let s = unsafe {
            (self.api().setup_experiment)(
                self.c,
                0,
                0.0,
                start_s,
                c_int::from(stop_s.is_some()),
                stop_s.unwrap_or(0.0),
            )
        };
        self.check("fmi2SetupExperiment", s).map(|_| ())
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> Result<(), HostError> {
        // SAFETY: live component.
        let s = unsafe { (self.api().enter_initialization_mode)(self.c) };
        self.check("fmi2EnterInitializationMode", s).map(|_| ())
    }

    /// `fmi2ExitInitializationMode`.
    pub fn exit_initialization_mode(&mut self) -> Result<(), HostError> {
        // SAFETY: live component.
        let s = unsafe { (self.api().exit_initialization_mode)(self.c) };
        self.check("fmi2ExitInitializationMode", s).map(|_| ())
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> Result<(), HostError> {
        // SAFETY: live component.
        let s = unsafe { (self.api().terminate)(self.c) };
        self.check("fmi2Terminate", s).map(|_| ())
    }

    /// `fmi2Reset`.
    pub fn reset(&mut self) -> Result<(), HostError> {
        // SAFETY: live component.
        let s = unsafe { (self.api().reset)(self.c) };
        self.check("fmi2Reset", s).map(|_| ())
    }

    /// `fmi2GetReal`.
    pub fn get_real(&mut self, vrs: &[u32]) -> Result<Vec<f64>, HostError> {
        let mut out = vec![0.0; vrs.len()];
        // SAFETY: both arrays hold `vrs.len()` elements.
        let s = unsafe { (self.api().get_real)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check("fmi2GetReal", s).map(|_| out)
    }

    /// `fmi2GetReal` into a caller's buffer (no allocation; for tight loops).
    pub fn get_real_into(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), HostError> {
        if out.len() != vrs.len() {
            return Err(HostError::Usage(format!(
                "get_real_into: {} value references but room for {} values",
                vrs.len(),
                out.len()
            )));
        }
        // SAFETY: both arrays hold `vrs.len()` elements.
        let s = unsafe { (self.api().get_real)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check("fmi2GetReal", s).map(|_| ())
    }

    /// `fmi2SetReal`.
    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), HostError> {
        same_len(vrs.len(), values.len())?;
        // SAFETY: both arrays hold `vrs.len()` elements.
        let s = unsafe { (self.api().set_real)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check("fmi2SetReal", s).map(|_| ())
    }

    /// `fmi2GetInteger`.
    pub fn get_integer(&mut self, vrs: &[u32]) -> Result<Vec<i32>, HostError> {
        let mut out = vec![0; vrs.len()];
        // SAFETY: both arrays hold `vrs.len()` elements.
        let s =
            unsafe { (self.api().get_integer)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check("fmi2GetInteger", s).map(|_| out)
    }

    /// `fmi2SetInteger`.
    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), HostError> {
        same_len(vrs.len(), values.len())?;
        // SAFETY: both arrays hold `vrs.len()` elements.
        let s =
            unsafe { (self.api().set_integer)(self.c, vrs.as_ptr(), vrs.len(), values.as_ptr()) };
        self.check("fmi2SetInteger", s).map(|_| ())
    }

    /// `fmi2GetBoolean`.
    pub fn get_boolean(&mut self, vrs: &[u32]) -> Result<Vec<bool>, HostError> {
        let mut out = vec![0; vrs.len()];
        // SAFETY: both arrays hold `vrs.len()` elements.
        let s =
            unsafe { (self.api().get_boolean)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check("fmi2GetBoolean", s)
            .map(|_| out.iter().map(|b| *b != 0).collect())
    }

    /// `fmi2SetBoolean`.
    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), HostError> {
        same_len(vrs.len(), values.len())?;
        let v: Vec<c_int> = values.iter().map(|b| c_int::from(*b)).collect();
        // SAFETY: both arrays hold `vrs.len()` elements.
        let s = unsafe { (self.api().set_boolean)(self.c, vrs.as_ptr(), vrs.len(), v.as_ptr()) };
        self.check("fmi2SetBoolean", s).map(|_| ())
    }

    /// `fmi2SetString` (a value with a NUL byte is a usage error).
    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), HostError> {
        same_len(vrs.len(), values.len())?;
        let owned = values
            .iter()
            .map(|v| {
                std::ffi::CString::new(*v)
                    .map_err(|_| HostError::Usage(format!("string {v:?} holds a NUL byte")))
            })
            .collect::<Result<Vec<_>, _>>()?;
        let ptrs: Vec<crate::ffi::CStrPtr> = owned.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: both arrays hold `vrs.len()` elements; the strings outlive the call.
        let s = unsafe { (self.api().set_string)(self.c, vrs.as_ptr(), vrs.len(), ptrs.as_ptr()) };
        self.check("fmi2SetString", s).map(|_| ())
    }

    /// `fmi2GetString` (copied out at once: the FMU's pointers live until its next call).
    pub fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<String>, HostError> {
        let mut out: Vec<crate::ffi::CStrPtr> = vec![std::ptr::null(); vrs.len()];
        // SAFETY: both arrays hold `vrs.len()` elements.
        let s =
            unsafe { (self.api().get_string)(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()) };
        self.check("fmi2GetString", s)?;
        Ok(out
            .iter()
            .map(|p| {
                if p.is_null() {
                    String::new()
                } else {
                    // SAFETY: a non-NULL string from fmi2GetString is NUL-terminated and valid
                    // until the FMU's next call; it is copied here at once.
                    unsafe { std::ffi::CStr::from_ptr(*p) }
                        .to_string_lossy()
                        .into_owned()
                }
            })
            .collect())
    }

    /// Sets a String variable by name.
    pub fn set_string_by_name(&mut self, name: &str, value: &str) -> Result<(), HostError> {
        let vr = self.vr(name)?;
        self.set_string(&[vr], &[value])
    }

    /// Sets a Real, Integer or Boolean variable by name (integers and booleans from `value`).
    pub fn set_by_name(&mut self, name: &str, value: f64) -> Result<(), HostError> {
        let v = self
            .description()
            .variable(name)
            .ok_or_else(|| HostError::UnknownName(name.to_string()))?
            .clone();
        match v.ty {
            VarType::Real => self.set_real(&[v.value_reference], &[value]),
            VarType::Integer | VarType::Enumeration => {
                self.set_integer(&[v.value_reference], &[value as i32])
            }
            VarType::Boolean => self.set_boolean(&[v.value_reference], &[value != 0.0]),
            VarType::String => Err(HostError::Usage(format!("{name} is a String variable"))),
        }
    }

    /// Sets a Real variable by name.
    pub fn set_real_by_name(&mut self, name: &str, value: f64) -> Result<(), HostError> {
        let vr = self.vr(name)?;
        self.set_real(&[vr], &[value])
    }

    /// Reads a Real variable by name.
    pub fn get_real_by_name(&mut self, name: &str) -> Result<f64, HostError> {
        let vr = self.vr(name)?;
        Ok(self.get_real(&[vr])?[0])
    }

    /// Reads an Integer variable by name.
    pub fn get_integer_by_name(&mut self, name: &str) -> Result<i32, HostError> {
        let vr = self.vr(name)?;
        Ok(self.get_integer(&[vr])?[0])
    }

    /// `fmi2DoStep(t, h, noSetFMUStatePriorToCurrentPoint = false)`.
    pub fn do_step(&mut self, t_s: f64, h_s: f64) -> Result<StepResult, HostError> {
        // SAFETY: plain values on a live component.
        let s = unsafe { (self.api().do_step)(self.c, t_s, h_s, 0) };
        if s == status::DISCARD {
            self.log_mark = self.log_messages().len();
            return Ok(StepResult::Discarded);
        }
        self.check("fmi2DoStep", s).map(|_| StepResult::Completed)
    }

    /// `fmi2GetBooleanStatus(fmi2Terminated)`.
    pub fn terminated(&mut self) -> Result<bool, HostError> {
        let mut v: c_int = 0;
        // SAFETY: `v` is a valid out-pointer.
        let s = unsafe { (self.api().get_boolean_status)(self.c, 3, &mut v) };
        self.check("fmi2GetBooleanStatus", s).map(|_| v != 0)
    }

    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`.
    pub fn last_successful_time(&mut self) -> Result<f64, HostError> {
        let mut v = 0.0;
        // SAFETY: `v` is a valid out-pointer.
        let s = unsafe { (self.api().get_real_status)(self.c, 2, &mut v) };
        self.check("fmi2GetRealStatus", s).map(|_| v)
    }

    /// `fmi2GetFMUstate` (a new state).
    pub fn get_state(&mut self) -> Result<FmuState, HostError> {
        let mut p: ffi::FmuStatePtr = std::ptr::null_mut();
        // SAFETY: `p` is NULL, so the FMU allocates a new state.
        let s = unsafe { (self.api().get_fmu_state)(self.c, &mut p) };
        self.check("fmi2GetFMUstate", s)?;
        self.states.insert(p as usize);
        Ok(FmuState { ptr: p as usize })
    }

    /// `fmi2GetFMUstate` into an existing state (overwritten).
    pub fn update_state(&mut self, state: &FmuState) -> Result<(), HostError> {
        self.own(state)?;
        let mut p = state.ptr as ffi::FmuStatePtr;
        // SAFETY: `p` is a live state of this instance: the FMU overwrites it in place.
        let s = unsafe { (self.api().get_fmu_state)(self.c, &mut p) };
        self.check("fmi2GetFMUstate", s).map(|_| ())
    }

    fn own(&self, state: &FmuState) -> Result<(), HostError> {
        if self.states.contains(&state.ptr) {
            Ok(())
        } else {
            Err(HostError::Usage(
                "this FMU state belongs to another instance or was freed".into(),
            ))
        }
    }

    /// `fmi2SetFMUstate`.
    pub fn set_state(&mut self, state: &FmuState) -> Result<(), HostError> {
        self.own(state)?;
        // SAFETY: a live state of this instance.
        let s = unsafe { (self.api().set_fmu_state)(self.c, state.ptr as ffi::FmuStatePtr) };
        self.check("fmi2SetFMUstate", s).map(|_| ())
    }

    /// `fmi2FreeFMUstate`.
    pub fn free_state(&mut self, state: FmuState) -> Result<(), HostError> {
        self.own(&state)?;
        self.states.remove(&state.ptr);
        let mut p = state.ptr as ffi::FmuStatePtr;
        // SAFETY: a live state of this instance, freed once (removed from the set above).
        let s = unsafe { (self.api().free_fmu_state)(self.c, &mut p) };
        self.check("fmi2FreeFMUstate", s).map(|_| ())
    }

    /// `fmi2SerializedFMUstateSize` + `fmi2SerializeFMUstate`.
    pub fn serialize_state(&mut self, state: &FmuState) -> Result<Vec<u8>, HostError> {
        self.own(state)?;
        let mut n = 0usize;
        // SAFETY: a live state of this instance; `n` is a valid out-pointer.
        let s = unsafe {
            (self.api().serialized_fmu_state_size)(self.c, state.ptr as ffi::FmuStatePtr, &mut n)
        };
        self.check("fmi2SerializedFMUstateSize", s)?;
        let mut buf = vec![0u8; n];
        // SAFETY: `buf` has `n` writable bytes.
        let s = unsafe {
            (self.api().serialize_fmu_state)(
                self.c,
                state.ptr as ffi::FmuStatePtr,
                buf.as_mut_ptr().cast(),
                n,
            )
        };
        self.check("fmi2SerializeFMUstate", s).map(|_| buf)
    }

    /// `fmi2DeSerializeFMUstate`: a new state of this instance from bytes.
    pub fn deserialize_state(&mut self, bytes: &[u8]) -> Result<FmuState, HostError> {
        let mut p: ffi::FmuStatePtr = std::ptr::null_mut();
        // SAFETY: `bytes` holds `bytes.len()` bytes; `p` is NULL so the FMU allocates.
        let s = unsafe {
            (self.api().deserialize_fmu_state)(self.c, bytes.as_ptr().cast(), bytes.len(), &mut p)
        };
        self.check("fmi2DeSerializeFMUstate", s)?;
        self.states.insert(p as usize);
        Ok(FmuState { ptr: p as usize })
    }

    /// Raw access for tests of an FMU's argument checks (NULL pointers and the like): calls
    /// `f` with the component pointer and the function table.
    ///
    /// # Safety
    /// `f` must call the FMU's functions with arguments that are valid for the FMI 2.0 C API
    /// except where the test means to pass a NULL pointer the FMU must reject.
    pub unsafe fn raw<R>(&mut self, f: impl FnOnce(ffi::Component, &RawApi) -> R) -> R {
        f(self.c, &RawApi { api: &self.fmu.api })
    }
}

/// The raw C functions, for [`Instance::raw`].
pub struct RawApi<'a> {
    api: &'a Api,
}

impl RawApi<'_> {
    /// `fmi2GetReal` with raw pointers.
    ///
    /// # Safety
    /// The pointers must be NULL or valid for `n` elements.
    pub unsafe fn get_real(
        &self,
        c: ffi::Component,
        vr: *const u32,
        n: usize,
        out: *mut f64,
    ) -> i32 {
        // SAFETY: forwarded to the caller's contract.
        unsafe { (self.api.get_real)(c, vr, n, out) }
    }

    /// `fmi2SetReal` with raw pointers.
    ///
    /// # Safety
    /// The pointers must be NULL or valid for `n` elements.
    pub unsafe fn set_real(
        &self,
        c: ffi::Component,
        vr: *const u32,
        n: usize,
        v: *const f64,
    ) -> i32 {
        // SAFETY: forwarded to the caller's contract.
        unsafe { (self.api.set_real)(c, vr, n, v) }
    }

    /// `fmi2GetFMUstate` with a raw out-pointer.
    ///
    /// # Safety
    /// `out` must be NULL or point to a NULL `fmi2FMUstate`.
    pub unsafe fn get_fmu_state(&self, c: ffi::Component, out: *mut ffi::FmuStatePtr) -> i32 {
        // SAFETY: forwarded to the caller's contract.
        unsafe { (self.api.get_fmu_state)(c, out) }
    }

    /// `fmi2GetRealStatus` with a raw out-pointer.
    ///
    /// # Safety
    /// `out` must be NULL or valid.
    pub unsafe fn get_real_status(&self, c: ffi::Component, kind: i32, out: *mut f64) -> i32 {
        // SAFETY: forwarded to the caller's contract.
        unsafe { (self.api.get_real_status)(c, kind, out) }
    }

    /// `fmi2DoStep` on any component pointer (NULL included).
    ///
    /// # Safety
    /// `c` must be NULL or a live component.
    pub unsafe fn do_step(&self, c: ffi::Component, t: f64, h: f64) -> i32 {
        // SAFETY: forwarded to the caller's contract.
        unsafe { (self.api.do_step)(c, t, h, 0) }
    }
}

fn same_len(a: usize, b: usize) -> Result<(), HostError> {
    if a == b {
        Ok(())
    } else {
        Err(HostError::Usage(format!(
            "{a} value references but {b} values"
        )))
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        for p in std::mem::take(&mut self.states) {
            let mut p = p as ffi::FmuStatePtr;
            // SAFETY: every state in the set is live and belongs to this component.
            unsafe { (self.fmu.api.free_fmu_state)(self.c, &mut p) };
        }
        // SAFETY: the component is live and freed exactly once, here; the callbacks and the
        // log buffer it refers to are dropped only after this call.
        unsafe { (self.fmu.api.free_instance)(self.c) };
    }
}

/// Bit-exact helper for tests: the first difference of two equally long f64 slices.
pub fn first_bit_difference(a: &[f64], b: &[f64]) -> Option<usize> {
    a.iter()
        .zip(b)
        .position(|(x, y)| x.to_bits() != y.to_bits())
}
