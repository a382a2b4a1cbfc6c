//! The C ABI of the FMU: the 44 `fmi2*` functions of `fmi2Functions.h` (FMI 2.0: 25 common,
//! 9 Co-Simulation, 10 Model Exchange), and nothing else. The Model Exchange functions are
//! exported because loaders resolve the whole header; they return fmi2Error with a message.
//!
//! Every exported function is a one-line forward into [`guarded`] (or [`instantiate`] /
//! [`free_instance`]) and a helper of this file. This file is the only place that touches raw
//! pointers: null checks, `slice::from_raw_parts`, C strings, the host's logger callback.
//! Every call runs inside `catch_unwind`: a panic becomes `fmi2Fatal` with a log message and
//! never unwinds into the host.
//!
//! # Safety (for every exported function)
//! The caller is an FMI 2.0 host: `c` is NULL or a component returned by `fmi2Instantiate` and
//! not yet freed, used by one thread at a time; array arguments are NULL or point to at least
//! the given number of elements; strings are NULL or NUL-terminated; FMU states are NULL or
//! were returned by `fmi2GetFMUstate`/`fmi2DeSerializeFMUstate` of this FMU and not yet freed.
#![allow(
    non_snake_case,
    non_camel_case_types,
    non_upper_case_globals,
    clippy::missing_safety_doc
)]

use std::ffi::{c_char, c_int, c_uint, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::fmi::{Call, CallResult, FmuState, Instance, InstantiateArgs, LogSink, Status};
use crate::model::{RailtwinModel, Snapshot};
use crate::variables::VarType;

pub type fmi2Component = *mut c_void;
pub type fmi2ComponentEnvironment = *mut c_void;
pub type fmi2FMUstate = *mut c_void;
pub type fmi2ValueReference = c_uint;
pub type fmi2Real = f64;
pub type fmi2Integer = c_int;
pub type fmi2Boolean = c_int;
pub type fmi2Char = c_char;
pub type fmi2String = *const fmi2Char;
pub type fmi2Byte = c_char;
pub type fmi2Status = c_int;
pub type fmi2Type = c_int;
pub type fmi2StatusKind = c_int;

pub const fmi2OK: fmi2Status = 0;
pub const fmi2Error: fmi2Status = 3;
pub const fmi2Fatal: fmi2Status = 4;
pub const fmi2CoSimulation: fmi2Type = 1;
pub const fmi2LastSuccessfulTime: fmi2StatusKind = 2;
pub const fmi2Terminated: fmi2StatusKind = 3;

/// `fmi2CallbackLogger`: `(env, instanceName, status, category, message, ...)`.
pub type fmi2CallbackLogger = unsafe extern "C" fn(
    fmi2ComponentEnvironment,
    fmi2String,
    fmi2Status,
    fmi2String,
    fmi2String,
    ...
);

/// `fmi2CallbackFunctions`.
#[repr(C)]
pub struct fmi2CallbackFunctions {
    pub logger: Option<fmi2CallbackLogger>,
    pub allocateMemory: Option<unsafe extern "C" fn(usize, usize) -> *mut c_void>,
    pub freeMemory: Option<unsafe extern "C" fn(*mut c_void)>,
    pub stepFinished: Option<unsafe extern "C" fn(fmi2ComponentEnvironment, fmi2Status)>,
    pub componentEnvironment: fmi2ComponentEnvironment,
}

pub(crate) type Inst = Instance<RailtwinModel>;
type State = FmuState<Snapshot>;

pub(crate) const COMPONENT_MAGIC: u64 = 0x7261_696c_7477_696e; // "railtwin"
const STATE_MAGIC: u64 = 0x7274_7374_6174_6531; // "rtstate1"

/// What an `fmi2Component` points to.
pub(crate) struct Component {
    pub(crate) magic: u64,
    pub(crate) inst: Inst,
    /// The strings of the last fmi2GetString / fmi3GetString (valid until the next call).
    pub(crate) strings_out: Vec<CString>,
}

/// What an `fmi2FMUstate` points to.
pub(crate) struct StateBox {
    magic: u64,
    state: State,
}

/// The host's logger: called with the format `"%s"` and the message as its argument, with
/// the host's `componentEnvironment` passed back.
struct HostLogger {
    logger: Option<fmi2CallbackLogger>,
    env: fmi2ComponentEnvironment,
}

pub(crate) fn c_string(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).unwrap_or_default()
}

impl LogSink for HostLogger {
    fn log(&self, instance_name: &str, status: Status, category: &str, message: &str) {
        let Some(f) = self.logger else { return };
        let (name, cat, msg) = (
            c_string(instance_name),
            c_string(category),
            c_string(message),
        );
        // SAFETY: `f` is the host's logger from fmi2CallbackFunctions, valid for the instance's
        // life; every string is NUL-terminated and outlives the call; the format "%s" takes
        // exactly the one string argument passed.
        unsafe {
            f(
                self.env,
                name.as_ptr(),
                status as fmi2Status,
                cat.as_ptr(),
                c"%s".as_ptr(),
                msg.as_ptr(),
            )
        };
    }
}

fn panic_text(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_string()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".to_string()
    }
}

/// The component behind `c`, or `None` for NULL or a pointer that is not a live component.
pub(crate) fn component(c: fmi2Component) -> Option<*mut Component> {
    if c.is_null() {
        return None;
    }
    let p = c.cast::<Component>();
    // SAFETY: a non-NULL `c` is a pointer returned by fmi2Instantiate (the FMI contract); the
    // magic number, cleared at free, catches the common misuse of a freed component.
    (unsafe { (*p).magic } == COMPONENT_MAGIC).then_some(p)
}

/// Runs `f` on the instance behind `c`, catching panics (-> fmi2Fatal + log).
pub(crate) fn guarded(
    c: fmi2Component,
    func: &str,
    f: impl FnOnce(&mut Inst) -> CallResult<()>,
) -> fmi2Status {
    guarded_component(c, func, |comp| f(&mut comp.inst))
}

/// [`guarded`] with the whole component.
pub(crate) fn guarded_component(
    c: fmi2Component,
    func: &str,
    f: impl FnOnce(&mut Component) -> CallResult<()>,
) -> fmi2Status {
    let Some(p) = component(c) else {
        return fmi2Error;
    };
    // SAFETY: `p` is a live component (checked above), used by one thread at a time (FMI).
    let r = catch_unwind(AssertUnwindSafe(|| f(unsafe { &mut *p })));
    match r {
        Ok(Ok(())) => fmi2OK,
        Ok(Err(s)) => s as fmi2Status,
        Err(payload) => {
            let msg = format!("{func}: internal error (panic): {}", panic_text(&*payload));
            // SAFETY: as above; the panicked closure's borrow has ended.
            let inst = unsafe { &mut (*p).inst };
            let _ = catch_unwind(AssertUnwindSafe(|| inst.fatal(&msg)));
            fmi2Fatal
        }
    }
}

/// A slice from a C array; `None` if the pointer is NULL while `n > 0`.
pub(crate) fn slice<'a, T>(p: *const T, n: usize) -> Option<&'a [T]> {
    if n == 0 {
        return Some(&[]);
    }
    if p.is_null() {
        return None;
    }
    // SAFETY: the host passes an array of at least `n` elements (FMI contract), not NULL.
    Some(unsafe { std::slice::from_raw_parts(p, n) })
}

/// A mutable slice from a C array; `None` if the pointer is NULL while `n > 0`.
pub(crate) fn slice_mut<'a, T>(p: *mut T, n: usize) -> Option<&'a mut [T]> {
    if n == 0 {
        return Some(&mut []);
    }
    if p.is_null() {
        return None;
    }
    // SAFETY: the host passes a writable array of at least `n` elements, not aliased.
    Some(unsafe { std::slice::from_raw_parts_mut(p, n) })
}

/// A C string; `Ok(None)` for NULL, `Err` if it is not UTF-8.
pub(crate) fn c_str<'a>(p: fmi2String) -> Result<Option<&'a str>, String> {
    if p.is_null() {
        return Ok(None);
    }
    // SAFETY: a non-NULL fmi2String is NUL-terminated (FMI contract).
    let s = unsafe { CStr::from_ptr(p) };
    s.to_str()
        .map(Some)
        .map_err(|e| format!("string is not UTF-8: {e}"))
}

/// Writes through an out-pointer; `false` if it is NULL.
pub(crate) fn write_out<T>(p: *mut T, v: T) -> bool {
    if p.is_null() {
        return false;
    }
    // SAFETY: a non-NULL out-pointer points to writable memory for one `T` (FMI contract).
    unsafe { p.write(v) };
    true
}

/// The state behind an `fmi2FMUstate`, or `None`.
fn state_ref<'a>(s: fmi2FMUstate) -> Option<&'a mut StateBox> {
    if s.is_null() {
        return None;
    }
    let p = s.cast::<StateBox>();
    // SAFETY: a non-NULL FMU state was returned by this FMU and not yet freed (FMI contract);
    // the magic number catches a freed state.
    let b = unsafe { &mut *p };
    (b.magic == STATE_MAGIC).then_some(b)
}

// ----- helpers behind the exported functions -----

fn instantiate(
    name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resources: fmi2String,
    functions: *const fmi2CallbackFunctions,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    crate::unload::host_calls();
    let r = catch_unwind(AssertUnwindSafe(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-NULL `functions` points to the host's callback struct (FMI contract);
        // only the two fields are copied out.
        let (logger, env) = unsafe { ((*functions).logger, (*functions).componentEnvironment) };
        let sink = HostLogger { logger, env };
        let strings = (c_str(name), c_str(guid), c_str(resources));
        let (Ok(name), Ok(guid), Ok(res)) = strings else {
            sink.log(
                "",
                Status::Error,
                "logStatusError",
                "fmi2Instantiate: a string argument is not UTF-8",
            );
            return std::ptr::null_mut();
        };
        let Some(name) = name else {
            sink.log(
                "",
                Status::Error,
                "logStatusError",
                "fmi2Instantiate: instanceName is NULL",
            );
            return std::ptr::null_mut();
        };
        let args = InstantiateArgs {
            instance_name: name,
            co_simulation: fmu_type == fmi2CoSimulation,
            guid,
            resource_location: res,
            logging_on: logging_on != 0,
        };
        Inst::instantiate(args, Box::new(sink)).map_or(std::ptr::null_mut(), into_component)
    }));
    r.unwrap_or(std::ptr::null_mut())
}

/// A new instance as the component handed to the host (counted for the unload hook).
pub(crate) fn into_component(inst: Inst) -> fmi2Component {
    crate::unload::instance_created();
    Box::into_raw(Box::new(Component {
        magic: COMPONENT_MAGIC,
        inst,
        strings_out: Vec::new(),
    }))
    .cast()
}

pub(crate) fn free_instance(c: fmi2Component) {
    let Some(p) = component(c) else { return };
    let _ = catch_unwind(AssertUnwindSafe(|| {
        // SAFETY: `p` is a live component created by Box::into_raw in `instantiate`; the magic
        // is cleared before the box is dropped, so a second free is ignored.
        unsafe {
            (*p).magic = 0;
            drop(Box::from_raw(p));
        }
    }));
    crate::unload::instance_freed();
}

pub(crate) fn set_debug_logging(
    i: &mut Inst,
    on: fmi2Boolean,
    n: usize,
    cats: *const fmi2String,
) -> CallResult<()> {
    let Some(ptrs) = slice(cats, n) else {
        return i.bad_argument(
            "fmi2SetDebugLogging",
            "categories is NULL but nCategories > 0",
        );
    };
    let mut names = Vec::with_capacity(n);
    for (k, p) in ptrs.iter().enumerate() {
        match c_str(*p) {
            Ok(Some(s)) => names.push(s),
            Ok(None) => {
                return i.bad_argument("fmi2SetDebugLogging", &format!("categories[{k}] is NULL"))
            }
            Err(e) => {
                return i.bad_argument("fmi2SetDebugLogging", &format!("categories[{k}]: {e}"))
            }
        }
    }
    i.set_debug_logging(on != 0, &names)
}

fn get_values<T: Copy>(
    i: &mut Inst,
    func: &str,
    ty: VarType,
    vr: *const fmi2ValueReference,
    n: usize,
    out: *mut T,
    conv: impl Fn(f64) -> T,
) -> CallResult<()> {
    let (Some(vrs), Some(out)) = (slice(vr, n), slice_mut(out, n)) else {
        return i.bad_argument(func, "vr or value is NULL but nvr > 0");
    };
    let mut tmp = vec![0.0; n];
    i.get(func, ty, vrs, &mut tmp)?;
    for (o, x) in out.iter_mut().zip(tmp) {
        *o = conv(x);
    }
    Ok(())
}

fn set_values<T: Copy>(
    i: &mut Inst,
    func: &str,
    ty: VarType,
    vr: *const fmi2ValueReference,
    n: usize,
    values: *const T,
    conv: impl Fn(T) -> f64,
) -> CallResult<()> {
    let (Some(vrs), Some(vals)) = (slice(vr, n), slice(values, n)) else {
        return i.bad_argument(func, "vr or value is NULL but nvr > 0");
    };
    let tmp: Vec<f64> = vals.iter().map(|v| conv(*v)).collect();
    i.set(func, ty, vrs, &tmp)
}

/// `fmi2GetString` / `fmi3GetString` (`func`): the strings stay valid until the next call.
pub(crate) fn get_strings(
    comp: &mut Component,
    func: &str,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2String,
) -> CallResult<()> {
    let Some(vrs) = slice(vr, n) else {
        return comp.inst.bad_argument(func, "vr is NULL but nvr > 0");
    };
    let Some(out) = slice_mut(value, n) else {
        return comp.inst.bad_argument(func, "value is NULL but nvr > 0");
    };
    let got = comp.inst.get_strings(func, vrs)?;
    comp.strings_out = got.iter().map(|s| c_string(s)).collect();
    for (o, s) in out.iter_mut().zip(&comp.strings_out) {
        *o = s.as_ptr();
    }
    Ok(())
}

/// `fmi2SetString` / `fmi3SetString` (`func`).
pub(crate) fn set_strings(
    i: &mut Inst,
    func: &str,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2String,
) -> CallResult<()> {
    let (Some(vrs), Some(ptrs)) = (slice(vr, n), slice(value, n)) else {
        return i.bad_argument(func, "vr or value is NULL but nvr > 0");
    };
    let mut values = Vec::with_capacity(n);
    for p in ptrs {
        match c_str(*p) {
            Ok(v) => values.push(v),
            Err(e) => return i.bad_argument(func, &e),
        }
    }
    i.set_strings(func, vrs, &values)
}

pub(crate) fn get_state(i: &mut Inst, out: *mut fmi2FMUstate) -> CallResult<()> {
    if out.is_null() {
        return i.bad_argument("fmi2GetFMUstate", "FMUstate is NULL");
    }
    let st = i.get_state()?;
    store_state(i, "fmi2GetFMUstate", out, st)
}

/// Writes a state to `*out`: into the existing state if `*out` is not NULL (FMI 2.0: the FMU
/// overwrites it), else into a new one.
fn store_state(i: &mut Inst, func: &str, out: *mut fmi2FMUstate, st: State) -> CallResult<()> {
    // SAFETY: `out` is not NULL (checked by the callers) and points to an fmi2FMUstate.
    let existing = unsafe { *out };
    if existing.is_null() {
        let b = Box::new(StateBox {
            magic: STATE_MAGIC,
            state: st,
        });
        write_out(out, Box::into_raw(b).cast());
        return Ok(());
    }
    match state_ref(existing) {
        Some(b) => {
            b.state = st;
            Ok(())
        }
        None => i.bad_argument(func, "*FMUstate is neither NULL nor a state of this FMU"),
    }
}

pub(crate) fn set_state(i: &mut Inst, s: fmi2FMUstate) -> CallResult<()> {
    match state_ref(s) {
        Some(b) => {
            let st = b.state.clone();
            i.set_state(&st)
        }
        None => i.bad_argument(
            "fmi2SetFMUstate",
            "FMUstate is NULL or not a state of this FMU",
        ),
    }
}

pub(crate) fn free_state(i: &mut Inst, s: *mut fmi2FMUstate) -> CallResult<()> {
    i.check_state_call("fmi2FreeFMUstate")?;
    if s.is_null() {
        return Ok(());
    }
    // SAFETY: `s` is not NULL and points to an fmi2FMUstate (FMI contract).
    let p = unsafe { *s };
    if p.is_null() {
        return Ok(());
    }
    if state_ref(p).is_none() {
        return i.bad_argument("fmi2FreeFMUstate", "*FMUstate is not a state of this FMU");
    }
    // SAFETY: `p` is a live StateBox created by Box::into_raw in `store_state`; the magic is
    // cleared first so a double free is detected, and *s is set to NULL (FMI 2.0).
    unsafe {
        (*p.cast::<StateBox>()).magic = 0;
        drop(Box::from_raw(p.cast::<StateBox>()));
        *s = std::ptr::null_mut();
    }
    Ok(())
}

pub(crate) fn serialized_size(i: &mut Inst, s: fmi2FMUstate, size: *mut usize) -> CallResult<()> {
    let Some(b) = state_ref(s) else {
        return i.bad_argument(
            "fmi2SerializedFMUstateSize",
            "FMUstate is NULL or not a state of this FMU",
        );
    };
    let bytes = i.serialize_state(&b.state)?;
    if !write_out(size, bytes.len()) {
        return i.bad_argument("fmi2SerializedFMUstateSize", "size is NULL");
    }
    Ok(())
}

pub(crate) fn serialize(
    i: &mut Inst,
    s: fmi2FMUstate,
    out: *mut fmi2Byte,
    size: usize,
) -> CallResult<()> {
    let Some(b) = state_ref(s) else {
        return i.bad_argument(
            "fmi2SerializeFMUstate",
            "FMUstate is NULL or not a state of this FMU",
        );
    };
    let bytes = i.serialize_state(&b.state)?;
    if bytes.len() > size {
        return i.bad_argument(
            "fmi2SerializeFMUstate",
            &format!("size = {size} is smaller than the {} bytes of the state (ask fmi2SerializedFMUstateSize)", bytes.len()),
        );
    }
    let Some(dst) = slice_mut(out, bytes.len()) else {
        return i.bad_argument("fmi2SerializeFMUstate", "serializedState is NULL");
    };
    for (d, s) in dst.iter_mut().zip(&bytes) {
        *d = *s as fmi2Byte;
    }
    Ok(())
}

pub(crate) fn deserialize(
    i: &mut Inst,
    bytes: *const fmi2Byte,
    size: usize,
    out: *mut fmi2FMUstate,
) -> CallResult<()> {
    let Some(src) = slice(bytes.cast::<u8>(), size) else {
        return i.bad_argument("fmi2DeSerializeFMUstate", "serializedState is NULL");
    };
    if out.is_null() {
        return i.bad_argument("fmi2DeSerializeFMUstate", "FMUstate is NULL");
    }
    let st = i.deserialize_state(src)?;
    store_state(i, "fmi2DeSerializeFMUstate", out, st)
}

fn real_status(i: &mut Inst, kind: fmi2StatusKind, value: *mut fmi2Real) -> CallResult<()> {
    if kind != fmi2LastSuccessfulTime {
        return i.status_unavailable("fmi2GetRealStatus", &format!("status kind {kind}"));
    }
    let t = i.last_successful_time_status()?;
    if !write_out(value, t) {
        return i.bad_argument("fmi2GetRealStatus", "value is NULL");
    }
    Ok(())
}

fn boolean_status(i: &mut Inst, kind: fmi2StatusKind, value: *mut fmi2Boolean) -> CallResult<()> {
    if kind != fmi2Terminated {
        return i.status_unavailable("fmi2GetBooleanStatus", &format!("status kind {kind}"));
    }
    let t = i.terminated_status()?;
    if !write_out(value, fmi2Boolean::from(t)) {
        return i.bad_argument("fmi2GetBooleanStatus", "value is NULL");
    }
    Ok(())
}

fn bool_to_f64(b: fmi2Boolean) -> f64 {
    if b != 0 {
        1.0
    } else {
        0.0
    }
}

// ----- the exported functions -----

#[no_mangle]
pub extern "C" fn fmi2GetTypesPlatform() -> *const c_char {
    c"default".as_ptr()
}

#[no_mangle]
pub extern "C" fn fmi2GetVersion() -> *const c_char {
    c"2.0".as_ptr()
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetDebugLogging(
    c: fmi2Component,
    on: fmi2Boolean,
    n: usize,
    cats: *const fmi2String,
) -> fmi2Status {
    guarded(c, "fmi2SetDebugLogging", |i| {
        set_debug_logging(i, on, n, cats)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Instantiate(
    name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resources: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    instantiate(name, fmu_type, guid, resources, functions, logging_on)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
    free_instance(c)
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetupExperiment(
    c: fmi2Component,
    _tol_defined: fmi2Boolean,
    _tol: fmi2Real,
    start: fmi2Real,
    stop_defined: fmi2Boolean,
    stop: fmi2Real,
) -> fmi2Status {
    guarded(c, "fmi2SetupExperiment", |i| {
        i.setup_experiment(start, (stop_defined != 0).then_some(stop))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
    guarded(c, "fmi2EnterInitializationMode", |i| {
        i.enter_initialization_mode()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
    guarded(c, "fmi2ExitInitializationMode", |i| {
        i.exit_initialization_mode()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
    guarded(c, "fmi2Terminate", |i| i.terminate())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
    guarded(c, "fmi2Reset", |i| i.reset())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    guarded(c, "fmi2GetReal", |i| {
        get_values(i, "fmi2GetReal", VarType::Real, vr, n, value, |x| x)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    guarded(c, "fmi2GetInteger", |i| {
        get_values(i, "fmi2GetInteger", VarType::Integer, vr, n, value, |x| {
            x as fmi2Integer
        })
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    guarded(c, "fmi2GetBoolean", |i| {
        get_values(i, "fmi2GetBoolean", VarType::Boolean, vr, n, value, |x| {
            fmi2Boolean::from(x != 0.0)
        })
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    guarded_component(c, "fmi2GetString", |comp| {
        get_strings(comp, "fmi2GetString", vr, n, value)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetReal(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    guarded(c, "fmi2SetReal", |i| {
        set_values(i, "fmi2SetReal", VarType::Real, vr, n, value, |x| x)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetInteger(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    guarded(c, "fmi2SetInteger", |i| {
        set_values(
            i,
            "fmi2SetInteger",
            VarType::Integer,
            vr,
            n,
            value,
            f64::from,
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetBoolean(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    guarded(c, "fmi2SetBoolean", |i| {
        set_values(
            i,
            "fmi2SetBoolean",
            VarType::Boolean,
            vr,
            n,
            value,
            bool_to_f64,
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetString(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2String,
) -> fmi2Status {
    guarded(c, "fmi2SetString", |i| {
        set_strings(i, "fmi2SetString", vr, n, value)
    })
}

/// The six FMU-state functions of FMI 2.0 or FMI 3.0 (the same helpers under each version's
/// names; `$byte` is the version's byte type of serialized states).
macro_rules! fmu_state_exports {
    ($get:ident, $set:ident, $free:ident, $size:ident, $ser:ident, $de:ident, $byte:ty) => {
        #[no_mangle]
        pub unsafe extern "C" fn $get(
            c: *mut std::ffi::c_void,
            state: *mut *mut std::ffi::c_void,
        ) -> std::ffi::c_int {
            $crate::fmi2_c::guarded(c, stringify!($get), |i| $crate::fmi2_c::get_state(i, state))
        }

        #[no_mangle]
        pub unsafe extern "C" fn $set(
            c: *mut std::ffi::c_void,
            state: *mut std::ffi::c_void,
        ) -> std::ffi::c_int {
            $crate::fmi2_c::guarded(c, stringify!($set), |i| $crate::fmi2_c::set_state(i, state))
        }

        #[no_mangle]
        pub unsafe extern "C" fn $free(
            c: *mut std::ffi::c_void,
            state: *mut *mut std::ffi::c_void,
        ) -> std::ffi::c_int {
            $crate::fmi2_c::guarded(c, stringify!($free), |i| {
                $crate::fmi2_c::free_state(i, state)
            })
        }

        #[no_mangle]
        pub unsafe extern "C" fn $size(
            c: *mut std::ffi::c_void,
            state: *mut std::ffi::c_void,
            size: *mut usize,
        ) -> std::ffi::c_int {
            $crate::fmi2_c::guarded(c, stringify!($size), |i| {
                $crate::fmi2_c::serialized_size(i, state, size)
            })
        }

        #[no_mangle]
        pub unsafe extern "C" fn $ser(
            c: *mut std::ffi::c_void,
            state: *mut std::ffi::c_void,
            bytes: *mut $byte,
            size: usize,
        ) -> std::ffi::c_int {
            $crate::fmi2_c::guarded(c, stringify!($ser), |i| {
                $crate::fmi2_c::serialize(i, state, bytes.cast(), size)
            })
        }

        #[no_mangle]
        pub unsafe extern "C" fn $de(
            c: *mut std::ffi::c_void,
            bytes: *const $byte,
            size: usize,
            state: *mut *mut std::ffi::c_void,
        ) -> std::ffi::c_int {
            $crate::fmi2_c::guarded(c, stringify!($de), |i| {
                $crate::fmi2_c::deserialize(i, bytes.cast(), size, state)
            })
        }
    };
}
pub(crate) use fmu_state_exports;

fmu_state_exports!(
    fmi2GetFMUstate,
    fmi2SetFMUstate,
    fmi2FreeFMUstate,
    fmi2SerializedFMUstateSize,
    fmi2SerializeFMUstate,
    fmi2DeSerializeFMUstate,
    fmi2Byte
);

#[no_mangle]
pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
    c: fmi2Component,
    _u: *const fmi2ValueReference,
    _nu: usize,
    _k: *const fmi2ValueReference,
    _nk: usize,
    _dk: *const fmi2Real,
    _du: *mut fmi2Real,
) -> fmi2Status {
    guarded(c, "fmi2GetDirectionalDerivative", |i| {
        i.unsupported(
            Call::DirectionalDerivative,
            "fmi2GetDirectionalDerivative",
            "providesDirectionalDerivative",
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _n: usize,
    _order: *const fmi2Integer,
    _value: *const fmi2Real,
) -> fmi2Status {
    guarded(c, "fmi2SetRealInputDerivatives", |i| {
        i.unsupported(
            Call::SetRealInputDerivatives,
            "fmi2SetRealInputDerivatives",
            "canInterpolateInputs",
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
    c: fmi2Component,
    _vr: *const fmi2ValueReference,
    _n: usize,
    _order: *const fmi2Integer,
    _value: *mut fmi2Real,
) -> fmi2Status {
    guarded(c, "fmi2GetRealOutputDerivatives", |i| {
        i.unsupported(
            Call::GetRealOutputDerivatives,
            "fmi2GetRealOutputDerivatives",
            "maxOutputDerivativeOrder > 0",
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2DoStep(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    guarded(c, "fmi2DoStep", |i| i.do_step(t, h))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
    guarded(c, "fmi2CancelStep", |i| i.cancel_step())
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    _value: *mut fmi2Status,
) -> fmi2Status {
    guarded(c, "fmi2GetStatus", |i| {
        i.status_unavailable("fmi2GetStatus", &format!("status kind {kind}"))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetRealStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    guarded(c, "fmi2GetRealStatus", |i| real_status(i, kind, value))
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetIntegerStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    _value: *mut fmi2Integer,
) -> fmi2Status {
    guarded(c, "fmi2GetIntegerStatus", |i| {
        i.status_unavailable("fmi2GetIntegerStatus", &format!("status kind {kind}"))
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetBooleanStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    guarded(c, "fmi2GetBooleanStatus", |i| {
        boolean_status(i, kind, value)
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi2GetStringStatus(
    c: fmi2Component,
    kind: fmi2StatusKind,
    _value: *mut fmi2String,
) -> fmi2Status {
    guarded(c, "fmi2GetStringStatus", |i| {
        i.status_unavailable("fmi2GetStringStatus", &format!("status kind {kind}"))
    })
}

/// `fmi2EventInfo` (FMI 2.0, Model Exchange): only its address travels here, never read.
pub type fmi2EventInfo = c_void;

/// The ten Model Exchange functions of `fmi2Functions.h` (FMI 2.0.4, section 3.2): exported
/// because hosts and loaders (fmuloader) resolve every function of the header at load time,
/// but this FMU is Co-Simulation only (`fmi2Instantiate` refuses `fmi2ModelExchange`), so each
/// returns fmi2Error with a log message, and never reads its pointers.
macro_rules! model_exchange_only {
    ($($f:ident ( $($a:ident : $t:ty),* );)*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $f(c: fmi2Component, $($a: $t),*) -> fmi2Status {
                $(let _ = $a;)*
                guarded(c, stringify!($f), |i| {
                    i.bad_argument(
                        stringify!($f),
                        "not supported: a Model Exchange function, and this FMU is Co-Simulation only \
                         (modelDescription.xml has no <ModelExchange> element)",
                    )
                })
            }
        )*
    };
}

model_exchange_only! {
    fmi2EnterEventMode();
    fmi2NewDiscreteStates(event_info: *mut fmi2EventInfo);
    fmi2EnterContinuousTimeMode();
    fmi2CompletedIntegratorStep(no_set_prior: fmi2Boolean, enter_event_mode: *mut fmi2Boolean, terminate: *mut fmi2Boolean);
    fmi2SetTime(time: fmi2Real);
    fmi2SetContinuousStates(x: *const fmi2Real, nx: usize);
    fmi2GetDerivatives(derivatives: *mut fmi2Real, nx: usize);
    fmi2GetEventIndicators(indicators: *mut fmi2Real, ni: usize);
    fmi2GetContinuousStates(x: *mut fmi2Real, nx: usize);
    fmi2GetNominalsOfContinuousStates(x_nominal: *mut fmi2Real, nx: usize);
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::sync::Mutex;

    /// Non-variadic stand-in for a host logger: records `(status, message)` (the FMU always
    /// calls it with the format "%s" and the message as the one variadic argument, which on
    /// x86_64/aarch64 Linux arrives in the same register as a sixth fixed argument).
    extern "C" fn record(
        env: *mut c_void,
        _name: fmi2String,
        status: fmi2Status,
        _cat: fmi2String,
        _fmt: fmi2String,
        msg: fmi2String,
    ) {
        // SAFETY: `env` is the test's Mutex; `msg` is the FMU's NUL-terminated message.
        let log = unsafe { &*env.cast::<Mutex<Vec<(i32, String)>>>() };
        let m = unsafe { CStr::from_ptr(msg) }
            .to_string_lossy()
            .into_owned();
        log.lock().unwrap().push((status, m));
    }

    #[test]
    fn a_panic_becomes_fatal_with_a_log_message_and_only_free_is_left() {
        let log: Mutex<Vec<(i32, String)>> = Mutex::new(Vec::new());
        // SAFETY: see `record`.
        let logger = unsafe {
            std::mem::transmute::<
                extern "C" fn(
                    *mut c_void,
                    fmi2String,
                    fmi2Status,
                    fmi2String,
                    fmi2String,
                    fmi2String,
                ),
                fmi2CallbackLogger,
            >(record)
        };
        let cb = fmi2CallbackFunctions {
            logger: Some(logger),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: (&log as *const Mutex<Vec<(i32, String)>>).cast_mut().cast(),
        };
        let guid = CString::new(crate::guid()).unwrap();
        let c = instantiate(
            c"p".as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            c"file:///tmp".as_ptr(),
            &cb,
            0,
        );
        assert!(!c.is_null());
        let s = guarded(c, "fmi2Test", |_| panic!("boom 100% sure"));
        assert_eq!(s, fmi2Fatal);
        {
            let l = log.lock().unwrap();
            let (st, m) = l.last().unwrap();
            assert_eq!(*st, 4);
            assert!(
                m.contains("fmi2Test: internal error (panic): boom 100% sure"),
                "{m}"
            );
        }
        // After Fatal every call but free is refused.
        // SAFETY: `c` is a live component of this FMU.
        unsafe {
            assert_eq!(fmi2EnterInitializationMode(c), fmi2Error);
            assert_eq!(fmi2Reset(c), fmi2Error);
            fmi2FreeInstance(c);
        }
    }

    #[test]
    fn model_exchange_functions_are_errors_with_a_message() {
        let log: Mutex<Vec<(i32, String)>> = Mutex::new(Vec::new());
        // SAFETY: see `record`.
        let logger = unsafe {
            std::mem::transmute::<
                extern "C" fn(
                    *mut c_void,
                    fmi2String,
                    fmi2Status,
                    fmi2String,
                    fmi2String,
                    fmi2String,
                ),
                fmi2CallbackLogger,
            >(record)
        };
        let cb = fmi2CallbackFunctions {
            logger: Some(logger),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: (&log as *const Mutex<Vec<(i32, String)>>).cast_mut().cast(),
        };
        let guid = CString::new(crate::guid()).unwrap();
        let c = instantiate(
            c"me".as_ptr(),
            fmi2CoSimulation,
            guid.as_ptr(),
            c"file:///tmp".as_ptr(),
            &cb,
            0,
        );
        assert!(!c.is_null());
        // SAFETY: `c` is a live component; the Model Exchange stubs never read their
        // pointers, so NULL ones are fine; a NULL component is an error, not a crash.
        unsafe {
            assert_eq!(fmi2EnterEventMode(c), fmi2Error);
            assert_eq!(fmi2SetTime(std::ptr::null_mut(), 1.0), fmi2Error);
            assert_eq!(fmi2GetDerivatives(c, std::ptr::null_mut(), 3), fmi2Error);
        }
        {
            let l = log.lock().unwrap();
            let (st, m) = l.first().unwrap();
            assert_eq!(*st, 3);
            assert!(
                m.starts_with("fmi2EnterEventMode: not supported: a Model Exchange function"),
                "{m}"
            );
        }
        // SAFETY: `c` is live and freed once.
        unsafe { fmi2FreeInstance(c) };
    }
}
