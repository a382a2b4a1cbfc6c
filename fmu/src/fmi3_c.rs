//! The C ABI of FMI 3.0 Co-Simulation: the 75 `fmi3*` functions of `fmi3Functions.h` (3.0.2),
//! over the same model core and FMI state machine as FMI 2.0 ([`crate::fmi`], [`crate::model`]).
//!
//! An FMI 3.0 instance is the same component as an FMI 2.0 one, with the model switched to
//! arrays ([`RailtwinModel::use_arrays`]); the pointer helpers, the panic guard and the FMU
//! state functions are those of [`crate::fmi2_c`]. What FMI 3.0 adds:
//! - the variables of [`crate::variables_fmi3`]: arrays whose length is a structural parameter
//!   (`n_fasteners`, `n_sensors`, set in Configuration Mode), the independent `time`;
//! - getters and setters with `nValues` (an array contributes its current length);
//! - `fmi3DoStep`'s out-arguments: an early stop of the model is `terminateSimulation = true`
//!   with `lastSuccessfulTime`, status fmi3OK (the FMU is then in the StepFailed phase: only
//!   getters, FMU-state functions, terminate, reset and free are legal);
//! - the logger `(env, status, category, message)`, not variadic. Messages of the shared FMI
//!   layer name FMI 2.0 functions; [`fmi3_message`] renames them to their FMI 3.0 names.
//!
//! Model Exchange, Scheduled Execution, Event Mode, clocks, derivatives, binaries and the
//! variable types this FMU does not have are exported (hosts resolve every function) and
//! return fmi3Error with a message.
//!
//! # Safety (for every exported function)
//! As in [`crate::fmi2_c`]: the caller is an FMI 3.0 host; `instance` is NULL or returned by
//! `fmi3InstantiateCoSimulation` and not yet freed, used by one thread at a time; arrays are
//! NULL or hold the given number of elements; strings are NULL or NUL-terminated.
#![allow(
    non_snake_case,
    non_camel_case_types,
    non_upper_case_globals,
    clippy::missing_safety_doc
)]

use std::ffi::{c_char, c_void};
use std::panic::{catch_unwind, AssertUnwindSafe};

use crate::fmi::{Call, CallResult, InstantiateArgs, LogSink, Model, Phase, Status};
use crate::fmi2_c::{
    c_str, c_string, free_instance, get_strings, guarded, guarded_component, into_component,
    set_debug_logging, set_strings, slice, slice_mut, write_out, Inst,
};
use crate::variables::{element_name, VarType};
use crate::variables_fmi3::{array_name, var3, Array, Size, Var3};

/// `fmi3Instance`, `fmi3InstanceEnvironment` and `fmi3FMUState` are `void*`, as in FMI 2.0.
pub use crate::fmi2_c::{
    fmi2Component as fmi3Instance, fmi2ComponentEnvironment as fmi3InstanceEnvironment,
    fmi2FMUstate as fmi3FMUState, fmi2Status as fmi3Status, fmi2String as fmi3String,
    fmi2ValueReference as fmi3ValueReference,
};
/// `bool` in C: received and written as a byte (0 or 1), never read as a Rust `bool`.
pub type fmi3Boolean = u8;
/// `uint8_t`.
pub type fmi3Byte = u8;

pub const fmi3OK: fmi3Status = 0;
pub const fmi3Error: fmi3Status = 3;

/// `fmi3LogMessageCallback`.
pub type fmi3LogMessageCallback =
    unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String);

/// A message of the shared FMI layer with FMI 3.0 names.
pub fn fmi3_message(m: &str) -> String {
    crate::text::fmi3_text(m)
}

/// The host's FMI 3.0 logger.
struct HostLogger3 {
    logger: Option<fmi3LogMessageCallback>,
    env: fmi3InstanceEnvironment,
}

impl LogSink for HostLogger3 {
    fn log(&self, _instance_name: &str, status: Status, category: &str, message: &str) {
        let Some(f) = self.logger else { return };
        let (cat, msg) = (c_string(category), c_string(&fmi3_message(message)));
        // SAFETY: `f` is the host's logMessage callback, valid for the instance's life; both
        // strings are NUL-terminated and outlive the call.
        unsafe { f(self.env, status as fmi3Status, cat.as_ptr(), msg.as_ptr()) };
    }
}

fn instantiate(
    name: fmi3String,
    token: fmi3String,
    resources: fmi3String,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    env: fmi3InstanceEnvironment,
    logger: Option<fmi3LogMessageCallback>,
) -> fmi3Instance {
    crate::unload::host_calls();
    let r = catch_unwind(AssertUnwindSafe(|| {
        let sink = HostLogger3 { logger, env };
        let fail = |m: &str| {
            sink.log("", Status::Error, "logStatusError", m);
            std::ptr::null_mut()
        };
        let (Ok(name), Ok(token), Ok(res)) = (c_str(name), c_str(token), c_str(resources)) else {
            return fail("fmi3InstantiateCoSimulation: a string argument is not UTF-8");
        };
        let Some(name) = name else {
            return fail("fmi3InstantiateCoSimulation: instanceName is NULL");
        };
        if event_mode_used != 0 {
            return fail("fmi3InstantiateCoSimulation: eventModeUsed is true, but this FMU has no Event Mode (hasEventMode=\"false\")");
        }
        // resourcePath may be NULL (FMI 3.0): the FMU reads no resources.
        let uri = crate::uri::path_to_file_uri(res.unwrap_or("/"));
        let args = InstantiateArgs {
            instance_name: name,
            co_simulation: true,
            guid: token,
            resource_location: Some(&uri),
            logging_on: logging_on != 0,
        };
        Inst::instantiate(args, Box::new(sink)).map_or(std::ptr::null_mut(), |mut inst| {
            inst.model.use_arrays();
            into_component(inst)
        })
    }));
    r.unwrap_or(std::ptr::null_mut())
}

/// The FMI 3.0 type a getter or setter handles.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Ty3 {
    Float64,
    Int32,
    UInt64,
    Boolean,
}

impl Ty3 {
    /// The table type of this FMI 3.0 type (`None`: UInt64, only the structural parameters).
    fn table_type(self) -> Option<VarType> {
        match self {
            Ty3::Float64 => Some(VarType::Real),
            Ty3::Int32 => Some(VarType::Integer),
            Ty3::Boolean => Some(VarType::Boolean),
            Ty3::UInt64 => None,
        }
    }
}

/// The FMI 3.0 type name of a variable.
fn type_name(v: &Var3) -> &'static str {
    match v {
        Var3::Size(_) => "UInt64",
        Var3::Time => "Float64",
        Var3::Scalar(t) | Var3::Array(_, t) => match t.ty {
            VarType::Real => "Float64",
            VarType::Integer => "Int32",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        },
    }
}

fn size_of(i: &Inst, s: Size) -> usize {
    let a = i.model.arrays();
    match s {
        Size::Fasteners => a.map_or(0, |a| a.gamma.len()),
        Size::Sensors => a.map_or(0, |a| a.sensor_x_m.len()),
    }
}

/// The variable with value reference `vr` if it has type `ty`.
fn var_of(i: &mut Inst, func: &str, vr: u32, ty: Ty3) -> CallResult<Var3> {
    let Some(v) = var3(vr) else {
        return i.bad_argument(func, &format!("unknown value reference {vr}"));
    };
    let ok = match (&v, ty.table_type()) {
        (Var3::Size(_), None) | (Var3::Time, Some(VarType::Real)) => true,
        (Var3::Scalar(t) | Var3::Array(_, t), Some(tt)) => t.ty == tt,
        _ => false,
    };
    if !ok {
        let name = match &v {
            Var3::Size(s) => s.name().to_string(),
            Var3::Time => "time".into(),
            Var3::Scalar(t) => t.name.clone(),
            Var3::Array(_, t) => array_name(t).to_string(),
        };
        return i.bad_argument(
            func,
            &format!(
                "value reference {vr} is {name} of type {}, not {ty:?}",
                type_name(&v)
            ),
        );
    }
    Ok(v)
}

/// Number of values of a variable now (an array: its current length).
fn count(i: &Inst, v: &Var3) -> usize {
    match v {
        Var3::Array(a, _) => size_of(i, a.size()),
        _ => 1,
    }
}

/// Checks `nValues` against what the value references hold.
fn check_count(i: &mut Inst, func: &str, vars: &[Var3], n_values: usize) -> CallResult<()> {
    let total: usize = vars.iter().map(|v| count(i, v)).sum();
    if total != n_values {
        return i.bad_argument(
            func,
            &format!("nValues = {n_values}, but the value references hold {total} values (arrays count their current length)"),
        );
    }
    Ok(())
}

/// Reads the values of `vrs` (as f64) in order.
fn get_all(
    i: &mut Inst,
    func: &str,
    ty: Ty3,
    vrs: &[u32],
    n_values: usize,
) -> CallResult<Vec<f64>> {
    let vars = vrs
        .iter()
        .map(|vr| var_of(i, func, *vr, ty))
        .collect::<CallResult<Vec<_>>>()?;
    check_count(i, func, &vars, n_values)?;
    let mut out = Vec::with_capacity(n_values);
    for v in &vars {
        match v {
            Var3::Size(s) => {
                i.check_call(Call::FmuState, func)?;
                out.push(size_of(i, *s) as f64);
            }
            Var3::Time => {
                i.check_call(Call::FmuState, func)?;
                out.push(i.model.time_s());
            }
            Var3::Scalar(t) => {
                let mut x = [0.0];
                i.get(func, t.ty, &[t.vr], &mut x)?;
                out.push(x[0]);
            }
            Var3::Array(Array::Parameter(kind), _) => {
                i.check_call(Call::Get, func)?;
                let a = i
                    .model
                    .arrays()
                    .map(|a| a.get(*kind).clone())
                    .unwrap_or_default();
                out.extend(a);
            }
            Var3::Array(Array::SensorDisplacement, t) => {
                i.check_call(Call::Get, func)?;
                match i.model.sensor_displacements_m() {
                    Ok(x) => out.extend(x),
                    Err(e) => {
                        return i.fail(Status::Error, &format!("{func}: {}: {e}", array_name(t)))
                    }
                }
            }
        }
    }
    Ok(out)
}

/// Writes the values (as f64) to `vrs` in order.
fn set_all(i: &mut Inst, func: &str, ty: Ty3, vrs: &[u32], values: &[f64]) -> CallResult<()> {
    let vars = vrs
        .iter()
        .map(|vr| var_of(i, func, *vr, ty))
        .collect::<CallResult<Vec<_>>>()?;
    // Sizes first would change what the arrays hold: a structural parameter is set alone or
    // with scalars, never with an array it sizes in the same call.
    check_count(i, func, &vars, values.len())?;
    let mut k = 0;
    for v in &vars {
        match v {
            // Only fmi3SetUInt64 reaches a structural parameter (`var_of` checks the type),
            // with the host's integers: see `set_sizes`.
            Var3::Size(s) => {
                return i.bad_argument(
                    func,
                    &format!(
                        "{} is a UInt64 variable (set it with fmi3SetUInt64)",
                        s.name()
                    ),
                )
            }
            Var3::Time => {
                return i.bad_argument(func, "cannot set time (the independent variable)")
            }
            Var3::Scalar(t) => {
                i.set(func, t.ty, &[t.vr], &values[k..k + 1])?;
                k += 1;
            }
            Var3::Array(a, t) => {
                i.check_call(Call::Set, func)?;
                let n = count(i, v);
                for (e, x) in values[k..k + n].iter().enumerate() {
                    let name = element_name(array_name(t), e);
                    i.check_settable(func, t, &name, *x)?;
                    if let Array::Parameter(kind) = a {
                        i.model.set_array_element(*kind, e, *x);
                    }
                }
                k += n;
            }
        }
    }
    Ok(())
}

/// `fmi3SetUInt64`: the structural parameters, with the host's integers as they are (never
/// through an f64, so that a message prints the value the host passed).
fn set_sizes(i: &mut Inst, func: &str, vrs: &[u32], values: &[u64]) -> CallResult<()> {
    let vars = vrs
        .iter()
        .map(|vr| var_of(i, func, *vr, Ty3::UInt64))
        .collect::<CallResult<Vec<_>>>()?;
    check_count(i, func, &vars, values.len())?;
    for (v, &x) in vars.iter().zip(values) {
        let Var3::Size(s) = v else {
            return i.bad_argument(func, "only the structural parameters are UInt64 variables");
        };
        match i.phase() {
            Phase::ConfigurationMode => {}
            p @ (Phase::Instantiated | Phase::InitializationMode | Phase::StepComplete) => {
                return i.bad_argument(
                    func,
                    &format!(
                        "cannot set {} in phase {p:?}: a structural parameter is set in \
                         Configuration Mode (fmi3EnterConfigurationMode)",
                        s.name()
                    ),
                )
            }
            p => {
                return i.bad_argument(
                    func,
                    &format!("cannot set {}: the phase is {}", s.name(), p.words()),
                )
            }
        }
        if !(1..=s.max()).contains(&x) {
            return i.bad_argument(
                func,
                &format!(
                    "{} = {x} is outside its allowed range [1, {}]",
                    s.name(),
                    s.max()
                ),
            );
        }
        let n = usize::try_from(x).ok();
        match s {
            Size::Fasteners => i.model.resize_arrays(n, None),
            Size::Sensors => i.model.resize_arrays(None, n),
        }
    }
    Ok(())
}

/// A getter or setter of a type this FMU has no variables of.
fn no_variables_of_type(
    i: &mut Inst,
    func: &str,
    ty: &str,
    vr: *const fmi3ValueReference,
    nvr: usize,
) -> CallResult<()> {
    let Some(vrs) = slice(vr, nvr) else {
        return i.bad_argument(func, "valueReferences is NULL but nValueReferences > 0");
    };
    match vrs.first() {
        None => Ok(()),
        Some(vr) => {
            let what = var3(*vr).map_or("an unknown value reference".to_string(), |v| {
                format!("of type {}", type_name(&v))
            });
            i.bad_argument(
                func,
                &format!(
                    "value reference {vr} is {what}, not {ty} (this FMU has no {ty} variables)"
                ),
            )
        }
    }
}

/// A function of an interface or capability this FMU does not have.
fn not_supported(i: &mut Inst, func: &str, why: &str) -> CallResult<()> {
    i.bad_argument(func, &format!("not supported: {why}"))
}

#[allow(clippy::too_many_arguments)]
fn do_step(
    i: &mut Inst,
    t: f64,
    h: f64,
    event: *mut fmi3Boolean,
    terminate: *mut fmi3Boolean,
    early: *mut fmi3Boolean,
    last: *mut f64,
) -> CallResult<()> {
    let r = i.do_step(t, h);
    let stopped = i.phase() == Phase::StepFailed;
    if r.is_ok() || stopped {
        write_out(event, 0);
        write_out(early, 0);
        write_out(terminate, u8::from(stopped));
        let reached = if stopped {
            i.model.last_successful_time_s()
        } else {
            t + h
        };
        write_out(last, reached);
    }
    match r {
        // An early stop is terminateSimulation = true with status OK (FMI 3.0, fmi3DoStep).
        Err(Status::Discard) if stopped => Ok(()),
        r => r,
    }
}

fn bool_to_f64(b: fmi3Boolean) -> f64 {
    f64::from(u8::from(b != 0))
}

// ----- the exported functions -----

#[no_mangle]
pub extern "C" fn fmi3GetVersion() -> *const c_char {
    c"3.0".as_ptr()
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetDebugLogging(
    c: fmi3Instance,
    on: fmi3Boolean,
    n: usize,
    cats: *const fmi3String,
) -> fmi3Status {
    guarded(c, "fmi3SetDebugLogging", |i| {
        set_debug_logging(i, i32::from(on), n, cats)
    })
}

/// The instantiation functions of the other interface types: log why and return NULL.
macro_rules! refused_instantiation {
    ($($f:ident ( $($a:ident : $t:ty),* ) => $what:literal, $env:ident, $logger:ident;)*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $f($($a: $t),*) -> fmi3Instance {
                refused!($($a),*);
                refuse_instantiation($env, $logger, $what)
            }
        )*
    };
}

/// Marks the arguments a refused instantiation does not read as read.
macro_rules! refused {
    ($($a:ident),*) => {
        $(let _ = &$a;)*
    };
}

refused_instantiation! {
    fmi3InstantiateModelExchange(name: fmi3String, token: fmi3String, res: fmi3String, visible: fmi3Boolean, logging_on: fmi3Boolean, env: fmi3InstanceEnvironment, logger: Option<fmi3LogMessageCallback>) => "ModelExchange", env, logger;
    fmi3InstantiateScheduledExecution(name: fmi3String, token: fmi3String, res: fmi3String, visible: fmi3Boolean, logging_on: fmi3Boolean, env: fmi3InstanceEnvironment, logger: Option<fmi3LogMessageCallback>, clock_update: *mut c_void, lock: *mut c_void, unlock: *mut c_void) => "ScheduledExecution", env, logger;
}

#[no_mangle]
pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
    name: fmi3String,
    token: fmi3String,
    res: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    _early_return_allowed: fmi3Boolean,
    _required: *const fmi3ValueReference,
    _n_required: usize,
    env: fmi3InstanceEnvironment,
    logger: Option<fmi3LogMessageCallback>,
    _intermediate_update: *mut c_void,
) -> fmi3Instance {
    instantiate(name, token, res, logging_on, event_mode_used, env, logger)
}

fn refuse_instantiation(
    env: fmi3InstanceEnvironment,
    logger: Option<fmi3LogMessageCallback>,
    what: &str,
) -> fmi3Instance {
    let _ = catch_unwind(AssertUnwindSafe(|| {
        HostLogger3 { logger, env }.log(
            "",
            Status::Error,
            "logStatusError",
            &format!(
                "fmi3Instantiate{}: this FMU supports Co-Simulation only",
                what.replace(' ', "")
            ),
        )
    }));
    std::ptr::null_mut()
}

#[no_mangle]
pub unsafe extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
    free_instance(c)
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterInitializationMode(
    c: fmi3Instance,
    _tol_defined: fmi3Boolean,
    _tol: f64,
    start: f64,
    stop_defined: fmi3Boolean,
    stop: f64,
) -> fmi3Status {
    guarded(c, "fmi3EnterInitializationMode", |i| {
        i.setup_experiment(start, (stop_defined != 0).then_some(stop))?;
        i.enter_initialization_mode()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3ExitInitializationMode(c: fmi3Instance) -> fmi3Status {
    guarded(c, "fmi3ExitInitializationMode", |i| {
        i.exit_initialization_mode()
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterEventMode(c: fmi3Instance) -> fmi3Status {
    guarded(c, "fmi3EnterEventMode", |i| {
        not_supported(
            i,
            "fmi3EnterEventMode",
            "this FMU has no Event Mode (hasEventMode=\"false\")",
        )
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3Terminate(c: fmi3Instance) -> fmi3Status {
    guarded(c, "fmi3Terminate", |i| i.terminate())
}

#[no_mangle]
pub unsafe extern "C" fn fmi3Reset(c: fmi3Instance) -> fmi3Status {
    guarded(c, "fmi3Reset", |i| {
        i.reset()?;
        i.model.use_arrays();
        Ok(())
    })
}

/// `fmi3Get<Type>` and `fmi3Set<Type>` of a type with variables: the values travel as f64
/// through [`get_all`] and [`set_all`] (`$to`, `$from`: the conversions).
macro_rules! typed_access {
    ($get:ident, $set:ident, $t:ty, $ty3:expr, $to:expr, $from:expr) => {
        #[no_mangle]
        pub unsafe extern "C" fn $get(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *mut $t,
            n: usize,
        ) -> fmi3Status {
            guarded(c, stringify!($get), |i| {
                let (Some(vrs), Some(out)) = (slice(vr, nvr), slice_mut(values, n)) else {
                    return i.bad_argument(stringify!($get), NULL_ARRAYS);
                };
                let x = get_all(i, stringify!($get), $ty3, vrs, n)?;
                for (o, x) in out.iter_mut().zip(x) {
                    *o = $to(x);
                }
                Ok(())
            })
        }

        #[no_mangle]
        pub unsafe extern "C" fn $set(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            values: *const $t,
            n: usize,
        ) -> fmi3Status {
            guarded(c, stringify!($set), |i| {
                let (Some(vrs), Some(vals)) = (slice(vr, nvr), slice(values, n)) else {
                    return i.bad_argument(stringify!($set), NULL_ARRAYS);
                };
                let x: Vec<f64> = vals.iter().map(|v| $from(*v)).collect();
                set_all(i, stringify!($set), $ty3, vrs, &x)
            })
        }
    };
}

const NULL_ARRAYS: &str = "valueReferences or values is NULL but its size > 0";

typed_access!(
    fmi3GetFloat64,
    fmi3SetFloat64,
    f64,
    Ty3::Float64,
    |x| x,
    |x| x
);
typed_access!(
    fmi3GetInt32,
    fmi3SetInt32,
    i32,
    Ty3::Int32,
    |x| x as i32,
    f64::from
);
#[no_mangle]
pub unsafe extern "C" fn fmi3GetUInt64(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut u64,
    n: usize,
) -> fmi3Status {
    guarded(c, "fmi3GetUInt64", |i| {
        let (Some(vrs), Some(out)) = (slice(vr, nvr), slice_mut(values, n)) else {
            return i.bad_argument("fmi3GetUInt64", NULL_ARRAYS);
        };
        // The sizes are at most MAX_FASTENERS: exact as f64.
        let x = get_all(i, "fmi3GetUInt64", Ty3::UInt64, vrs, n)?;
        for (o, x) in out.iter_mut().zip(x) {
            *o = x as u64;
        }
        Ok(())
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3SetUInt64(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const u64,
    n: usize,
) -> fmi3Status {
    guarded(c, "fmi3SetUInt64", |i| {
        let (Some(vrs), Some(vals)) = (slice(vr, nvr), slice(values, n)) else {
            return i.bad_argument("fmi3SetUInt64", NULL_ARRAYS);
        };
        set_sizes(i, "fmi3SetUInt64", vrs, vals)
    })
}
typed_access!(
    fmi3GetBoolean,
    fmi3SetBoolean,
    fmi3Boolean,
    Ty3::Boolean,
    |x| u8::from(x != 0.0),
    bool_to_f64
);

macro_rules! no_such_type {
    ($get:ident, $set:ident, $t:ty, $name:literal) => {
        #[no_mangle]
        pub unsafe extern "C" fn $get(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            _values: *mut $t,
            _n: usize,
        ) -> fmi3Status {
            guarded(c, stringify!($get), |i| {
                i.check_call(Call::Get, stringify!($get))?;
                no_variables_of_type(i, stringify!($get), $name, vr, nvr)
            })
        }

        #[no_mangle]
        pub unsafe extern "C" fn $set(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            nvr: usize,
            _values: *const $t,
            _n: usize,
        ) -> fmi3Status {
            guarded(c, stringify!($set), |i| {
                i.check_call(Call::Set, stringify!($set))?;
                no_variables_of_type(i, stringify!($set), $name, vr, nvr)
            })
        }
    };
}

no_such_type!(fmi3GetFloat32, fmi3SetFloat32, f32, "Float32");
no_such_type!(fmi3GetInt8, fmi3SetInt8, i8, "Int8");
no_such_type!(fmi3GetUInt8, fmi3SetUInt8, u8, "UInt8");
no_such_type!(fmi3GetInt16, fmi3SetInt16, i16, "Int16");
no_such_type!(fmi3GetUInt16, fmi3SetUInt16, u16, "UInt16");
no_such_type!(fmi3GetUInt32, fmi3SetUInt32, u32, "UInt32");
no_such_type!(fmi3GetInt64, fmi3SetInt64, i64, "Int64");
/// `fmi3GetString`: scalars only (this FMU has no String arrays), so `nValues = nvr`.
#[no_mangle]
pub unsafe extern "C" fn fmi3GetString(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *mut fmi3String,
    n: usize,
) -> fmi3Status {
    guarded_component(c, "fmi3GetString", |comp| {
        if n != nvr {
            return comp.inst.bad_argument(
                "fmi3GetString",
                &format!(
                    "nValues = {n} for {nvr} value references (the String variables are scalars)"
                ),
            );
        }
        get_strings(comp, "fmi3GetString", vr, nvr, values)
    })
}

/// `fmi3SetString`: scalars only, `nValues = nvr`.
#[no_mangle]
pub unsafe extern "C" fn fmi3SetString(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    nvr: usize,
    values: *const fmi3String,
    n: usize,
) -> fmi3Status {
    guarded(c, "fmi3SetString", |i| {
        if n != nvr {
            return i.bad_argument(
                "fmi3SetString",
                &format!(
                    "nValues = {n} for {nvr} value references (the String variables are scalars)"
                ),
            );
        }
        set_strings(i, "fmi3SetString", vr, nvr, values)
    })
}

crate::fmi2_c::fmu_state_exports!(
    fmi3GetFMUState,
    fmi3SetFMUState,
    fmi3FreeFMUState,
    fmi3SerializedFMUStateSize,
    fmi3SerializeFMUState,
    fmi3DeserializeFMUState,
    fmi3Byte
);

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterConfigurationMode(c: fmi3Instance) -> fmi3Status {
    guarded(c, "fmi3EnterConfigurationMode", |i| {
        i.enter_configuration_mode("fmi3EnterConfigurationMode")
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3ExitConfigurationMode(c: fmi3Instance) -> fmi3Status {
    guarded(c, "fmi3ExitConfigurationMode", |i| {
        i.exit_configuration_mode("fmi3ExitConfigurationMode")
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3EnterStepMode(c: fmi3Instance) -> fmi3Status {
    guarded(c, "fmi3EnterStepMode", |i| {
        not_supported(i, "fmi3EnterStepMode", "this FMU has no Event Mode (hasEventMode=\"false\"): it is in Step Mode after fmi3ExitInitializationMode")
    })
}

#[no_mangle]
pub unsafe extern "C" fn fmi3DoStep(
    c: fmi3Instance,
    t: f64,
    h: f64,
    _no_set_prior: fmi3Boolean,
    event: *mut fmi3Boolean,
    terminate: *mut fmi3Boolean,
    early: *mut fmi3Boolean,
    last: *mut f64,
) -> fmi3Status {
    guarded(c, "fmi3DoStep", |i| {
        do_step(i, t, h, event, terminate, early, last)
    })
}

/// Functions of capabilities this FMU does not have (each declared false or absent in
/// modelDescription.xml, or of another interface type): all take the instance first and
/// return fmi3Error with a message naming the capability.
macro_rules! unsupported {
    ($($f:ident ( $($a:ident : $t:ty),* ) => $why:literal;)*) => {
        $(
            #[no_mangle]
            pub unsafe extern "C" fn $f(c: fmi3Instance, $($a: $t),*) -> fmi3Status {
                $(let _ = $a;)*
                guarded(c, stringify!($f), |i| not_supported(i, stringify!($f), $why))
            }
        )*
    };
}

unsupported! {
    fmi3GetBinary(vr: *const fmi3ValueReference, nvr: usize, sizes: *mut usize, values: *mut *const fmi3Byte, n: usize) => "this FMU has no Binary variables";
    fmi3SetBinary(vr: *const fmi3ValueReference, nvr: usize, sizes: *const usize, values: *const *const fmi3Byte, n: usize) => "this FMU has no Binary variables";
    fmi3GetClock(vr: *const fmi3ValueReference, n: usize, values: *mut fmi3Boolean) => "this FMU has no clocks";
    fmi3SetClock(vr: *const fmi3ValueReference, n: usize, values: *const fmi3Boolean) => "this FMU has no clocks";
    fmi3GetNumberOfVariableDependencies(vr: fmi3ValueReference, n: *mut usize) => "this FMU does not provide variable dependencies";
    fmi3GetVariableDependencies(vr: fmi3ValueReference, e: *mut usize, ind: *mut fmi3ValueReference, ei: *mut usize, k: *mut i32, n: usize) => "this FMU does not provide variable dependencies";
    fmi3GetDirectionalDerivative(u: *const fmi3ValueReference, nu: usize, k: *const fmi3ValueReference, nk: usize, s: *const f64, ns: usize, d: *mut f64, nd: usize) => "providesDirectionalDerivatives is false";
    fmi3GetAdjointDerivative(u: *const fmi3ValueReference, nu: usize, k: *const fmi3ValueReference, nk: usize, s: *const f64, ns: usize, d: *mut f64, nd: usize) => "providesAdjointDerivatives is false";
    fmi3GetIntervalDecimal(vr: *const fmi3ValueReference, n: usize, x: *mut f64, q: *mut i32) => "this FMU has no clocks";
    fmi3GetIntervalFraction(vr: *const fmi3ValueReference, n: usize, x: *mut u64, r: *mut u64, q: *mut i32) => "this FMU has no clocks";
    fmi3GetShiftDecimal(vr: *const fmi3ValueReference, n: usize, x: *mut f64) => "this FMU has no clocks";
    fmi3GetShiftFraction(vr: *const fmi3ValueReference, n: usize, x: *mut u64, r: *mut u64) => "this FMU has no clocks";
    fmi3SetIntervalDecimal(vr: *const fmi3ValueReference, n: usize, x: *const f64) => "this FMU has no clocks";
    fmi3SetIntervalFraction(vr: *const fmi3ValueReference, n: usize, x: *const u64, r: *const u64) => "this FMU has no clocks";
    fmi3SetShiftDecimal(vr: *const fmi3ValueReference, n: usize, x: *const f64) => "this FMU has no clocks";
    fmi3SetShiftFraction(vr: *const fmi3ValueReference, n: usize, x: *const u64, r: *const u64) => "this FMU has no clocks";
    fmi3EvaluateDiscreteStates() => "providesEvaluateDiscreteStates is false";
    fmi3UpdateDiscreteStates(a: *mut fmi3Boolean, b: *mut fmi3Boolean, d: *mut fmi3Boolean, e: *mut fmi3Boolean, f: *mut fmi3Boolean, t: *mut f64) => "this FMU has no Event Mode (hasEventMode=\"false\")";
    fmi3EnterContinuousTimeMode() => "Model Exchange (this FMU is Co-Simulation only)";
    fmi3CompletedIntegratorStep(no_set: fmi3Boolean, e: *mut fmi3Boolean, t: *mut fmi3Boolean) => "Model Exchange (this FMU is Co-Simulation only)";
    fmi3SetTime(t: f64) => "Model Exchange (this FMU is Co-Simulation only)";
    fmi3SetContinuousStates(x: *const f64, n: usize) => "Model Exchange (this FMU is Co-Simulation only)";
    fmi3GetContinuousStateDerivatives(x: *mut f64, n: usize) => "Model Exchange (this FMU is Co-Simulation only)";
    fmi3GetEventIndicators(x: *mut f64, n: usize) => "Model Exchange (this FMU is Co-Simulation only)";
    fmi3GetContinuousStates(x: *mut f64, n: usize) => "Model Exchange (this FMU is Co-Simulation only)";
    fmi3GetNominalsOfContinuousStates(x: *mut f64, n: usize) => "Model Exchange (this FMU is Co-Simulation only)";
    fmi3GetNumberOfEventIndicators(n: *mut usize) => "Model Exchange (this FMU is Co-Simulation only)";
    fmi3GetNumberOfContinuousStates(n: *mut usize) => "Model Exchange (this FMU is Co-Simulation only)";
    fmi3GetOutputDerivatives(vr: *const fmi3ValueReference, nvr: usize, o: *const i32, x: *mut f64, n: usize) => "maxOutputDerivativeOrder is 0";
    fmi3ActivateModelPartition(clock: fmi3ValueReference, t: f64) => "Scheduled Execution (this FMU is Co-Simulation only)";
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_of_the_shared_layer_get_fmi3_names() {
        assert_eq!(
            fmi3_message("fmi2SetupExperiment: stopTime = 1 must be >= startTime"),
            "fmi3EnterInitializationMode: stopTime = 1 must be >= startTime"
        );
        assert_eq!(
            fmi3_message("fmi2DeSerializeFMUstate: not a railtwin FMU state"),
            "fmi3DeserializeFMUState: not a railtwin FMU state"
        );
        assert_eq!(
            fmi3_message("stopped; fmi2Terminated is true, fmi2LastSuccessfulTime = 2"),
            "stopped; terminateSimulation is true, lastSuccessfulTime = 2"
        );
        assert_eq!(fmi3_message("fmi2DoStep: x"), "fmi3DoStep: x");
    }

    #[test]
    fn a_null_instance_is_an_error_not_a_crash() {
        // SAFETY: NULL instances are allowed by the FMI contract checks of this FMU.
        let s = unsafe {
            fmi3DoStep(
                std::ptr::null_mut(),
                0.0,
                1e-3,
                0,
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut(),
                std::ptr::null_mut(),
            )
        };
        assert_eq!(s, fmi3Error);
    }
}
