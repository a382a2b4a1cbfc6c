//! The generic FMI 2.0 Co-Simulation layer: the call-sequence state machine of the standard,
//! argument checks, status escalation and logging. It knows nothing of railways: the model
//! behind it implements [`Model`].
//!
//! Rules (FMI 2.0.4, section 4.2.4, the state machine of a Co-Simulation slave):
//! - every call is checked against the phases in which the standard allows it ([`allowed`]);
//!   a call in the wrong phase returns `fmi2Error` and logs why;
//! - status escalation: after a call returned `fmi2Error` the instance is in the `Error` phase
//!   (only getters, FMU-state functions, terminate, reset and free are legal: hosts call
//!   `fmi2Terminate` and `fmi2FreeInstance` after an error, and may); after `fmi2Fatal` only
//!   `fmi2FreeInstance` is;
//! - an early stop of the model (`fmi2DoStep` returns `fmi2Discard`) puts the instance in the
//!   `StepFailed` phase, with `fmi2Terminated` true and `fmi2LastSuccessfulTime` set.
//!
//! Messages with status Error or Fatal are always passed to the logger (a host must learn why a
//! call failed); the others only when logging is on and their category is enabled.

use serde::{de::DeserializeOwned, Deserialize, Serialize};

use crate::text::num;
use crate::variables::{Causality, VarType, Variability, Variable};

/// `fmi2Status`.
#[derive(Debug, Clone, Copy, PartialEq, Eq, PartialOrd, Ord)]
pub enum Status {
    Ok = 0,
    Warning = 1,
    Discard = 2,
    Error = 3,
    Fatal = 4,
}

/// Phase of an instance in the FMI 2.0 CS state machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Phase {
    Instantiated,
    /// FMI 3.0 only: structural parameters may be set (`fmi3EnterConfigurationMode`).
    ConfigurationMode,
    InitializationMode,
    StepComplete,
    /// After `fmi2DoStep` returned `fmi2Discard`.
    StepFailed,
    Terminated,
    Error,
    Fatal,
}

impl Phase {
    /// The phase as messages name it: its name, and for the states reached by an error or an
    /// early stop, what brought the instance there and what is still allowed (FMI 2.0.4,
    /// section 4.2.4; FMI 3.0.2, section 4.2).
    pub fn words(self) -> String {
        match self {
            Phase::Error => "Error (an earlier call returned fmi2Error; only getters, the FMU-state \
                             functions, fmi2Terminate, fmi2Reset and fmi2FreeInstance are allowed)"
                .into(),
            Phase::Fatal => {
                "Fatal (an earlier call returned fmi2Fatal; only fmi2FreeInstance is allowed)".into()
            }
            Phase::StepFailed => "StepFailed (the model stopped early; only getters, the FMU-state \
                                  functions, fmi2Terminate, fmi2Reset and fmi2FreeInstance are allowed)"
                .into(),
            p => format!("{p:?}"),
        }
    }
}

/// A value of a variable of type `ty` as messages print it: integers and booleans as such,
/// reals in their shortest round-trip form ([`num`]).
pub fn value_words(ty: VarType, x: f64) -> String {
    match ty {
        VarType::Integer if x.is_finite() => format!("{}", x as i64),
        VarType::Boolean => (x != 0.0).to_string(),
        _ => num(x),
    }
}

/// The calls of the interface, for the state machine.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Call {
    SetDebugLogging,
    SetupExperiment,
    EnterInitializationMode,
    ExitInitializationMode,
    Terminate,
    Reset,
    Get,
    Set,
    FmuState,
    DirectionalDerivative,
    SetRealInputDerivatives,
    GetRealOutputDerivatives,
    DoStep,
    CancelStep,
    GetStatus,
    /// FMI 3.0: `fmi3EnterConfigurationMode`.
    EnterConfigurationMode,
    /// FMI 3.0: `fmi3ExitConfigurationMode`.
    ExitConfigurationMode,
}

/// Whether `call` is legal in `phase` (FMI 2.0.4 Table "state machine of a CS slave").
pub fn allowed(call: Call, phase: Phase) -> bool {
    use Phase::*;
    match call {
        Call::SetDebugLogging => phase != Fatal,
        Call::SetupExperiment | Call::EnterInitializationMode => phase == Instantiated,
        Call::ExitInitializationMode => phase == InitializationMode,
        // FMI 2.0 lists only StepComplete and StepFailed; hosts also terminate after an error
        // (the FMU Compliance Checker always does), which does no harm.
        Call::Terminate => matches!(phase, StepComplete | StepFailed | Error),
        Call::Reset | Call::FmuState => phase != Fatal,
        Call::Get | Call::DirectionalDerivative => matches!(
            phase,
            InitializationMode | StepComplete | StepFailed | Terminated | Error
        ),
        Call::Set => matches!(phase, Instantiated | InitializationMode | StepComplete),
        Call::SetRealInputDerivatives => matches!(phase, InitializationMode | StepComplete),
        Call::GetRealOutputDerivatives => {
            matches!(phase, StepComplete | StepFailed | Terminated | Error)
        }
        Call::DoStep => phase == StepComplete,
        // No asynchronous steps: there is never a step in progress to cancel.
        Call::CancelStep => false,
        Call::GetStatus => matches!(phase, StepComplete | StepFailed | Terminated | Error),
        Call::EnterConfigurationMode => phase == Instantiated,
        Call::ExitConfigurationMode => phase == ConfigurationMode,
    }
}

pub use crate::variables::LOG_CATEGORIES;

/// Category of a message of status `s`.
pub fn category_of(s: Status) -> &'static str {
    match s {
        Status::Ok => "logEvents",
        Status::Warning => "logStatusWarning",
        Status::Discard => "logStatusDiscard",
        Status::Error => "logStatusError",
        Status::Fatal => "logStatusFatal",
    }
}

/// Where an instance sends its messages (the C layer wraps the host's callback).
pub trait LogSink {
    fn log(&self, instance_name: &str, status: Status, category: &str, message: &str);
}

/// Outcome of a model step.
#[derive(Debug, Clone, PartialEq)]
pub enum StepOutcome {
    /// Landed on the communication point.
    Completed,
    /// The model cannot go on (early stop): the state is that of the last successful step.
    Stopped { reason: String },
}

/// What a model offers the FMI layer. Errors are messages naming what is wrong; the layer
/// adds the function name and the status.
pub trait Model: Sized {
    /// A saved state (for fmi2GetFMUstate), self-contained.
    type Snapshot: Clone + Serialize + DeserializeOwned;

    /// The GUID this binary implements.
    fn guid() -> &'static str;
    /// A fresh model with every variable at its start value.
    fn new() -> Self;
    /// The variable with value reference `vr`.
    fn variable(vr: u32) -> Option<&'static Variable>;
    /// `fmi2SetupExperiment`.
    fn setup_experiment(&mut self, start_time_s: f64, stop_time_s: Option<f64>);
    /// Leaves initialization mode: builds the model from the parameters.
    fn exit_initialization(&mut self) -> Result<(), String>;
    /// Reads a variable (any type, held as f64). In initialization mode an output may need the
    /// model built first; that may fail.
    fn get(&mut self, var: &Variable) -> Result<f64, String>;
    /// Writes a parameter or input (already checked for type, causality, phase and range).
    fn set(&mut self, var: &Variable, value: f64) -> Result<(), String>;
    /// Reads a String variable.
    fn get_string(&self, var: &Variable) -> Result<String, String>;
    /// Writes a String parameter (already checked for type, causality and phase).
    fn set_string(&mut self, var: &Variable, value: &str) -> Result<(), String>;
    /// Current communication time, s.
    fn time_s(&self) -> f64;
    /// One communication step from `time_s()` to `t_end_s`. The model may end within
    /// rounding of `t_end_s` rather than on it (its own time grid); the FMI layer checks the
    /// host's next communication point against `t_end_s`, not against `time_s()`.
    fn do_step(&mut self, t_end_s: f64) -> Result<StepOutcome, String>;
    /// Time of the last successful step after an early stop, s.
    fn last_successful_time_s(&self) -> f64;
    /// Saves the whole state.
    fn snapshot(&self) -> Self::Snapshot;
    /// Restores a saved state (possibly from another instance or process).
    fn restore(&mut self, s: &Self::Snapshot) -> Result<(), String>;
}

/// A saved FMU state: the phase plus the model's state.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct FmuState<S> {
    /// Always [`STATE_FORMAT`].
    pub format: String,
    /// [`STATE_FORMAT_VERSION`].
    pub version: u32,
    /// GUID of the FMU that wrote it.
    pub guid: String,
    pub phase: Phase,
    /// `fmi2SetupExperiment` start time, s.
    pub start_time_s: f64,
    /// `fmi2SetupExperiment` stop time, s (`None`: not defined).
    pub stop_time_s: Option<f64>,
    /// End of the last communication step as the host computed it (`t + h`), s; `None`
    /// before the first step (states of older builds lack it: the model's time is used).
    #[serde(default)]
    pub host_time_s: Option<f64>,
    pub model: S,
}

/// Format tag of a serialized FMU state.
pub const STATE_FORMAT: &str = "railtwin-fmu-state";
/// Version of the serialized FMU state layout (bumped when it changes).
pub const STATE_FORMAT_VERSION: u32 = 1;

/// Result of a call: the status to return (messages are logged already).
pub type CallResult<T> = Result<T, Status>;

/// One FMU instance: the model, its phase, its logger.
pub struct Instance<M: Model> {
    name: String,
    phase: Phase,
    logging_on: bool,
    /// `None`: every category enabled.
    categories: Option<Vec<String>>,
    sink: Box<dyn LogSink>,
    start_time_s: f64,
    stop_time_s: Option<f64>,
    /// End of the last communication step as the host computed it (`t + h`): the time the
    /// next `currentCommunicationPoint` is checked against. The model's own time may differ
    /// from it by rounding (see [`Model::do_step`]).
    host_time_s: Option<f64>,
    pub model: M,
}

/// What `fmi2Instantiate` was given (after the C layer read the pointers).
pub struct InstantiateArgs<'a> {
    pub instance_name: &'a str,
    pub co_simulation: bool,
    pub guid: Option<&'a str>,
    pub resource_location: Option<&'a str>,
    pub logging_on: bool,
}

impl<M: Model> Instance<M> {
    /// `fmi2Instantiate`: checks the arguments, logs and returns `None` if one is wrong.
    pub fn instantiate(args: InstantiateArgs<'_>, sink: Box<dyn LogSink>) -> Option<Self> {
        let fail = |msg: String| {
            sink.log(args.instance_name, Status::Error, "logStatusError", &msg);
            None
        };
        if !args.co_simulation {
            return fail("fmi2Instantiate: this FMU supports fmi2CoSimulation only, the host asked for fmi2ModelExchange".into());
        }
        match args.guid {
            None => return fail("fmi2Instantiate: fmuGUID is NULL".into()),
            Some(g) if g != M::guid() => {
                return fail(format!(
                    "fmi2Instantiate: fmuGUID {g} does not match this binary's {} (modelDescription.xml and binary come from different builds)",
                    M::guid()
                ))
            }
            Some(_) => {}
        }
        match args.resource_location {
            None => return fail("fmi2Instantiate: fmuResourceLocation is NULL (expected a file: URI of the FMU's resources directory)".into()),
            Some(r) => {
                if let Err(e) = crate::uri::file_uri_to_path(r) {
                    return fail(format!("fmi2Instantiate: fmuResourceLocation {r:?}: {e}"));
                }
            }
        }
        Some(Self {
            name: args.instance_name.to_string(),
            phase: Phase::Instantiated,
            logging_on: args.logging_on,
            categories: None,
            sink,
            start_time_s: 0.0,
            stop_time_s: None,
            host_time_s: None,
            model: M::new(),
        })
    }

    /// The instance name given at instantiation.
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The current phase.
    pub fn phase(&self) -> Phase {
        self.phase
    }

    /// Logs a message if its status and the logging settings say so.
    pub fn log(&self, status: Status, message: &str) {
        let cat = category_of(status);
        let always = status >= Status::Error;
        let enabled = self
            .categories
            .as_ref()
            .is_none_or(|c| c.iter().any(|x| x == cat));
        if always || (self.logging_on && enabled) {
            self.sink.log(&self.name, status, cat, message);
        }
    }

    /// Logs `message` with `status`, escalates the phase, and returns `Err(status)`.
    pub fn fail<T>(&mut self, status: Status, message: &str) -> CallResult<T> {
        self.log(status, message);
        match status {
            Status::Fatal => self.phase = Phase::Fatal,
            Status::Error if self.phase != Phase::Fatal => self.phase = Phase::Error,
            _ => {}
        }
        Err(status)
    }

    /// Marks the instance fatal after a panic in the model (called by the C layer).
    pub fn fatal(&mut self, message: &str) {
        let _ = self.fail::<()>(Status::Fatal, message);
    }

    fn check(&mut self, call: Call, func: &str) -> CallResult<()> {
        if allowed(call, self.phase) {
            Ok(())
        } else {
            self.fail(
                Status::Error,
                &format!("{func}: not allowed in phase {}", self.phase.words()),
            )
        }
    }

    /// `fmi2SetDebugLogging`: `categories` empty = all categories.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> CallResult<()> {
        self.check(Call::SetDebugLogging, "fmi2SetDebugLogging")?;
        for c in categories {
            if !LOG_CATEGORIES.iter().any(|(n, _)| n == c) {
                let known: Vec<&str> = LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
                return self.fail(
                    Status::Error,
                    &format!(
                        "fmi2SetDebugLogging: unknown log category {c:?} (known: {})",
                        known.join(", ")
                    ),
                );
            }
        }
        self.logging_on = on;
        self.categories = if categories.is_empty() {
            None
        } else {
            Some(categories.iter().map(|c| c.to_string()).collect())
        };
        Ok(())
    }

    /// `fmi2SetupExperiment`.
    pub fn setup_experiment(&mut self, start_s: f64, stop_s: Option<f64>) -> CallResult<()> {
        self.check(Call::SetupExperiment, "fmi2SetupExperiment")?;
        if !start_s.is_finite() {
            return self.fail(
                Status::Error,
                &format!(
                    "fmi2SetupExperiment: startTime = {} is not finite",
                    num(start_s)
                ),
            );
        }
        if let Some(stop) = stop_s {
            if !stop.is_finite() || stop < start_s {
                return self.fail(
                    Status::Error,
                    &format!(
                        "fmi2SetupExperiment: stopTime = {} must be finite and >= startTime = {}",
                        num(stop),
                        num(start_s)
                    ),
                );
            }
        }
        self.start_time_s = start_s;
        self.stop_time_s = stop_s;
        self.host_time_s = None;
        self.model.setup_experiment(start_s, stop_s);
        Ok(())
    }

    /// `fmi2EnterInitializationMode`.
    pub fn enter_initialization_mode(&mut self) -> CallResult<()> {
        self.check(Call::EnterInitializationMode, "fmi2EnterInitializationMode")?;
        self.phase = Phase::InitializationMode;
        Ok(())
    }

    /// `fmi3EnterConfigurationMode` (FMI 3.0): structural parameters may be set.
    pub fn enter_configuration_mode(&mut self, func: &str) -> CallResult<()> {
        self.check(Call::EnterConfigurationMode, func)?;
        self.phase = Phase::ConfigurationMode;
        Ok(())
    }

    /// `fmi3ExitConfigurationMode` (FMI 3.0): back to the instantiated phase.
    pub fn exit_configuration_mode(&mut self, func: &str) -> CallResult<()> {
        self.check(Call::ExitConfigurationMode, func)?;
        self.phase = Phase::Instantiated;
        Ok(())
    }

    /// Checks that `call` is legal in the current phase (fails with `fmi*Error` otherwise).
    pub fn check_call(&mut self, call: Call, func: &str) -> CallResult<()> {
        self.check(call, func)
    }

    /// `fmi2ExitInitializationMode`: builds the model.
    pub fn exit_initialization_mode(&mut self) -> CallResult<()> {
        self.check(Call::ExitInitializationMode, "fmi2ExitInitializationMode")?;
        match self.model.exit_initialization() {
            Ok(()) => {
                self.phase = Phase::StepComplete;
                self.log(
                    Status::Ok,
                    "fmi2ExitInitializationMode: model built, static equilibrium at the start time",
                );
                Ok(())
            }
            Err(e) => self.fail(Status::Error, &format!("fmi2ExitInitializationMode: {e}")),
        }
    }

    /// `fmi2Terminate`.
    pub fn terminate(&mut self) -> CallResult<()> {
        self.check(Call::Terminate, "fmi2Terminate")?;
        self.phase = Phase::Terminated;
        Ok(())
    }

    /// `fmi2Reset`: back to the instantiated phase, every variable at its start value.
    pub fn reset(&mut self) -> CallResult<()> {
        self.check(Call::Reset, "fmi2Reset")?;
        self.model = M::new();
        self.start_time_s = 0.0;
        self.stop_time_s = None;
        self.host_time_s = None;
        self.phase = Phase::Instantiated;
        Ok(())
    }

    fn var(&mut self, func: &str, vr: u32, ty: VarType) -> CallResult<&'static Variable> {
        match M::variable(vr) {
            Some(v) if v.ty == ty => Ok(v),
            Some(v) => self.fail(
                Status::Error,
                &format!(
                    "{func}: value reference {vr} is {} of type {:?}, not {ty:?}",
                    v.name, v.ty
                ),
            ),
            None => self.fail(
                Status::Error,
                &format!("{func}: unknown value reference {vr}"),
            ),
        }
    }

    /// `fmi2GetReal` / `fmi2GetInteger` / `fmi2GetBoolean` (values as f64).
    pub fn get(&mut self, func: &str, ty: VarType, vrs: &[u32], out: &mut [f64]) -> CallResult<()> {
        self.check(Call::Get, func)?;
        for (vr, o) in vrs.iter().zip(out.iter_mut()) {
            let v = self.var(func, *vr, ty)?;
            match self.model.get(v) {
                Ok(x) => *o = x,
                Err(e) => return self.fail(Status::Error, &format!("{func}: {}: {e}", v.name)),
            }
        }
        Ok(())
    }

    /// `fmi2SetReal` / `fmi2SetInteger` / `fmi2SetBoolean` (values as f64).
    pub fn set(&mut self, func: &str, ty: VarType, vrs: &[u32], values: &[f64]) -> CallResult<()> {
        self.check(Call::Set, func)?;
        for (vr, x) in vrs.iter().zip(values) {
            let v = self.var(func, *vr, ty)?;
            self.check_settable(func, v, &v.name, *x)?;
            if let Err(e) = self.model.set(v, *x) {
                return self.fail(Status::Error, &format!("{func}: {}: {e}", v.name));
            }
        }
        Ok(())
    }

    /// Fails unless the variable `v` (named `name`: an array element of FMI 3.0 has `v`'s
    /// attributes and its own name) may be set in the current phase (its causality, and the
    /// phase for a fixed parameter).
    fn check_phase(&mut self, func: &str, v: &Variable, name: &str) -> CallResult<()> {
        let vr = v.vr;
        let phase_ok = match (v.causality, v.variability) {
            (Causality::Output | Causality::Local, _) => false,
            (Causality::Parameter, Variability::Fixed) => {
                matches!(self.phase, Phase::Instantiated | Phase::InitializationMode)
            }
            _ => self.phase != Phase::ConfigurationMode,
        };
        if phase_ok {
            return Ok(());
        }
        let why = if v.causality == Causality::Output {
            "it is an output".to_string()
        } else if v.causality == Causality::Local {
            "it is a computed (local) variable".to_string()
        } else {
            match self.phase {
                Phase::Error | Phase::Fatal | Phase::StepFailed => {
                    format!("the phase is {}", self.phase.words())
                }
                p => format!(
                    "it is a fixed parameter and the phase is {p:?} (set it before fmi2ExitInitializationMode)"
                ),
            }
        };
        self.fail(
            Status::Error,
            &format!("{func}: cannot set {name} (value reference {vr}): {why}"),
        )
    }

    /// Whether `x` may be written to the variable `v` (named `name`, see [`Self::check_phase`])
    /// in the current phase: causality, phase of a fixed parameter, finiteness and the
    /// declared range.
    pub fn check_settable(
        &mut self,
        func: &str,
        v: &Variable,
        name: &str,
        x: f64,
    ) -> CallResult<()> {
        self.check_phase(func, v, name)?;
        let in_range =
            x.is_finite() && v.min.is_none_or(|m| x >= m) && v.max.is_none_or(|m| x <= m);
        if !in_range {
            let range = format!(
                "[{}, {}]",
                v.min.map_or("-inf".into(), |m| value_words(v.ty, m)),
                v.max.map_or("inf".into(), |m| value_words(v.ty, m))
            );
            return self.fail(
                Status::Error,
                &format!(
                    "{func}: {name} = {} is outside its allowed range {range} (finite values only)",
                    value_words(v.ty, x)
                ),
            );
        }
        Ok(())
    }

    /// `fmi2GetString` / `fmi3GetString`.
    pub fn get_strings(&mut self, func: &str, vrs: &[u32]) -> CallResult<Vec<String>> {
        self.check(Call::Get, func)?;
        let mut out = Vec::with_capacity(vrs.len());
        for vr in vrs {
            let v = self.var(func, *vr, VarType::String)?;
            match self.model.get_string(v) {
                Ok(x) => out.push(x),
                Err(e) => return self.fail(Status::Error, &format!("{func}: {}: {e}", v.name)),
            }
        }
        Ok(out)
    }

    /// `fmi2SetString` / `fmi3SetString` (`None`: a NULL string, an error).
    pub fn set_strings(
        &mut self,
        func: &str,
        vrs: &[u32],
        values: &[Option<&str>],
    ) -> CallResult<()> {
        self.check(Call::Set, func)?;
        for (vr, x) in vrs.iter().zip(values) {
            let v = self.var(func, *vr, VarType::String)?;
            self.check_phase(func, v, &v.name)?;
            let Some(x) = x else {
                return self.fail(
                    Status::Error,
                    &format!("{func}: {}: the value is a NULL string", v.name),
                );
            };
            if let Err(e) = self.model.set_string(v, x) {
                return self.fail(Status::Error, &format!("{func}: {}: {e}", v.name));
            }
        }
        Ok(())
    }

    /// `fmi2DoStep`. Time handling (FMI 2.0, `fmi2DoStep`: the FMU may take
    /// `(tc - ts) + hc` as its increment):
    /// - `currentCommunicationPoint` is compared with the end of the previous step as the host
    ///   computed it (`t + h` of the last call), not with a time the FMU accumulates: a host
    ///   that adds `t += h` passes that very number back, a host computing `t = i h` differs
    ///   from it by rounding. A mismatch within [`time_tolerance`] is ignored; up to
    ///   [`GAP_FRACTION`] of the step it is logged as a warning (status `fmi2Warning`); more is
    ///   a gap (a skipped or repeated step) and rejected with `fmi2Error`.
    /// - the model steps from its own time to `currentCommunicationPoint + h`.
    /// - `stopTime`: a step that starts before it may end after it (hosts with a fixed output
    ///   interval overshoot); the model is defined there and computes it, with a message in the
    ///   `logEvents` category. A step that starts at or after `stopTime` and ends after it is
    ///   an error.
    pub fn do_step(&mut self, t_s: f64, h_s: f64) -> CallResult<()> {
        self.check(Call::DoStep, "fmi2DoStep")?;
        if !h_s.is_finite() || h_s <= 0.0 {
            return self.fail(
                Status::Error,
                &format!(
                    "fmi2DoStep: communicationStepSize = {} must be finite and > 0",
                    num(h_s)
                ),
            );
        }
        if !t_s.is_finite() {
            return self.fail(
                Status::Error,
                &format!(
                    "fmi2DoStep: currentCommunicationPoint = {} is not finite",
                    num(t_s)
                ),
            );
        }
        let now = self.host_time_s.unwrap_or_else(|| self.model.time_s());
        let mismatch = t_s - now;
        let tol = time_tolerance(now, h_s);
        let mut status = Status::Ok;
        if mismatch.abs() > tol {
            let what = if mismatch > 0.0 { "after" } else { "before" };
            if mismatch.abs() > GAP_FRACTION * h_s {
                return self.fail(
                    Status::Error,
                    &format!(
                        "fmi2DoStep: currentCommunicationPoint = {} s is {:.4e} s {what} the end of the previous step, {} s: \
                         a gap in time (a skipped or repeated step?); this FMU accepts differences up to {} s \
                         ({GAP_FRACTION} of communicationStepSize = {} s); to go back in time, restore a state with fmi2SetFMUstate",
                        num(t_s),
                        mismatch.abs(),
                        num(now),
                        num(GAP_FRACTION * h_s),
                        num(h_s)
                    ),
                );
            }
            status = Status::Warning;
            self.log(
                Status::Warning,
                &format!(
                    "fmi2DoStep: currentCommunicationPoint = {} s is {:.4e} s {what} the end of the previous step, {} s \
                     (more than rounding, {tol:.4e} s); the FMU steps from its own time to {} s",
                    num(t_s),
                    mismatch.abs(),
                    num(now),
                    num(t_s + h_s)
                ),
            );
        }
        let t_end = t_s + h_s;
        if let Some(stop) = self.stop_time_s {
            let tol = time_tolerance(stop, h_s);
            if t_end > stop + tol {
                if t_s >= stop - tol {
                    return self.fail(
                        Status::Error,
                        &format!(
                            "fmi2DoStep: the step from {} s to {} s starts at or after stopTime = {} s (fmi2SetupExperiment)",
                            num(t_s),
                            num(t_end),
                            num(stop)
                        ),
                    );
                }
                self.log(
                    Status::Ok,
                    &format!(
                        "fmi2DoStep: the step ends at {} s, {:.4e} s after stopTime = {} s; computed (the model is defined beyond stopTime)",
                        num(t_end),
                        t_end - stop,
                        num(stop)
                    ),
                );
            }
        }
        match self.model.do_step(t_end) {
            Ok(StepOutcome::Completed) => {
                self.host_time_s = Some(t_end);
                match status {
                    Status::Ok => Ok(()),
                    s => Err(s),
                }
            }
            Ok(StepOutcome::Stopped { reason }) => {
                self.phase = Phase::StepFailed;
                let t = self.model.last_successful_time_s();
                self.host_time_s = None;
                self.log(
                    Status::Discard,
                    &format!(
                        "fmi2DoStep: the model stopped at t = {} s: {reason}; fmi2Terminated is true, fmi2LastSuccessfulTime = {}",
                        num(t),
                        num(t)
                    ),
                );
                Err(Status::Discard)
            }
            Err(e) => self.fail(Status::Error, &format!("fmi2DoStep: {e}")),
        }
    }

    /// `fmi2GetBooleanStatus(fmi2Terminated)`.
    pub fn terminated_status(&mut self) -> CallResult<bool> {
        self.check(Call::GetStatus, "fmi2GetBooleanStatus")?;
        Ok(self.phase == Phase::StepFailed)
    }

    /// `fmi2GetRealStatus(fmi2LastSuccessfulTime)`.
    pub fn last_successful_time_status(&mut self) -> CallResult<f64> {
        self.check(Call::GetStatus, "fmi2GetRealStatus")?;
        Ok(if self.phase == Phase::StepFailed {
            self.model.last_successful_time_s()
        } else {
            self.host_time_s.unwrap_or_else(|| self.model.time_s())
        })
    }

    /// A status query this FMU has no answer for: `fmi2Discard` (FMI 2.0: the status
    /// information is not available), without escalation.
    pub fn status_unavailable(&mut self, func: &str, what: &str) -> CallResult<()> {
        self.check(Call::GetStatus, func)?;
        self.log(
            Status::Discard,
            &format!("{func}: {what} is not available (this FMU never returns fmi2Pending)"),
        );
        Err(Status::Discard)
    }

    /// A function of an unsupported capability (flag false in modelDescription.xml).
    pub fn unsupported(&mut self, call: Call, func: &str, capability: &str) -> CallResult<()> {
        self.check(call, func)?;
        self.fail(
            Status::Error,
            &format!("{func}: not supported ({capability} is false in modelDescription.xml)"),
        )
    }

    /// `fmi2CancelStep`: there is never a step in progress.
    pub fn cancel_step(&mut self) -> CallResult<()> {
        self.fail(
            Status::Error,
            "fmi2CancelStep: no asynchronous step is in progress (canRunAsynchronuously is false)",
        )
    }

    /// `fmi2GetFMUstate`.
    pub fn get_state(&mut self) -> CallResult<FmuState<M::Snapshot>> {
        self.check(Call::FmuState, "fmi2GetFMUstate")?;
        Ok(FmuState {
            format: STATE_FORMAT.into(),
            version: STATE_FORMAT_VERSION,
            guid: M::guid().into(),
            phase: self.phase,
            start_time_s: self.start_time_s,
            stop_time_s: self.stop_time_s,
            host_time_s: self.host_time_s,
            model: self.model.snapshot(),
        })
    }

    /// `fmi2SetFMUstate`.
    pub fn set_state(&mut self, s: &FmuState<M::Snapshot>) -> CallResult<()> {
        self.check(Call::FmuState, "fmi2SetFMUstate")?;
        if let Err(e) = check_header(s) {
            return self.fail(Status::Error, &format!("fmi2SetFMUstate: {e}"));
        }
        self.model.setup_experiment(s.start_time_s, s.stop_time_s);
        match self.model.restore(&s.model) {
            Ok(()) => {
                self.phase = s.phase;
                self.start_time_s = s.start_time_s;
                self.stop_time_s = s.stop_time_s;
                self.host_time_s = s.host_time_s;
                self.log(
                    Status::Ok,
                    &format!(
                        "fmi2SetFMUstate: restored t = {} s",
                        num(self.model.time_s())
                    ),
                );
                Ok(())
            }
            Err(e) => self.fail(Status::Error, &format!("fmi2SetFMUstate: {e}")),
        }
    }

    /// Checks that the phase allows FMU-state calls (free, size, serialize).
    pub fn check_state_call(&mut self, func: &str) -> CallResult<()> {
        self.check(Call::FmuState, func)
    }

    /// `fmi2SerializeFMUstate` payload: self-contained JSON.
    pub fn serialize_state(&mut self, s: &FmuState<M::Snapshot>) -> CallResult<Vec<u8>> {
        self.check(Call::FmuState, "fmi2SerializeFMUstate")?;
        match serde_json::to_vec(s) {
            Ok(v) => Ok(v),
            Err(e) => self.fail(Status::Error, &format!("fmi2SerializeFMUstate: {e}")),
        }
    }

    /// `fmi2DeSerializeFMUstate`.
    pub fn deserialize_state(&mut self, bytes: &[u8]) -> CallResult<FmuState<M::Snapshot>> {
        self.check(Call::FmuState, "fmi2DeSerializeFMUstate")?;
        let parsed: Result<FmuState<M::Snapshot>, String> =
            serde_json::from_slice(bytes).map_err(|e| format!("not a railtwin FMU state: {e}"));
        match parsed.and_then(|s| check_header(&s).map(|()| s)) {
            Ok(s) => Ok(s),
            Err(e) => self.fail(Status::Error, &format!("fmi2DeSerializeFMUstate: {e}")),
        }
    }

    /// An error found by the C layer before reaching the model (a NULL pointer, ...).
    pub fn bad_argument<T>(&mut self, func: &str, what: &str) -> CallResult<T> {
        self.fail(Status::Error, &format!("{func}: {what}"))
    }
}

fn check_header<S>(s: &FmuState<S>) -> Result<(), String> {
    if s.format != STATE_FORMAT || s.version != STATE_FORMAT_VERSION {
        return Err(format!(
            "state format {} version {} (this FMU reads {STATE_FORMAT} version {STATE_FORMAT_VERSION})",
            s.format, s.version
        ));
    }
    if s.phase == Phase::Fatal {
        return Err("the state was saved in the Fatal phase".into());
    }
    Ok(())
}

/// Largest difference between times near `t_s` (with communication steps of `h_s`) that is
/// rounding: 1e-9 of the step or 64 eps |t|, whichever is larger, plus what a host
/// that adds `t += h` can accumulate over `t / h` steps of half an ulp each
/// (`eps t^2 / (2 h)`), never more than 1e-3 of the step.
pub fn time_tolerance(t_s: f64, h_s: f64) -> f64 {
    let t = t_s.abs().max(1.0);
    let h = h_s.abs();
    let base = (1e-9 * h).max(64.0 * f64::EPSILON * t);
    let drift = f64::EPSILON * t * t / (2.0 * h.max(f64::MIN_POSITIVE));
    (base + drift).min(1e-3 * h).max(base)
}

/// A `currentCommunicationPoint` more than this fraction of the communication step away from
/// the end of the previous step is a gap in time (a skipped or repeated step): `fmi2Error`.
/// Between [`time_tolerance`] and this, a warning.
pub const GAP_FRACTION: f64 = 1e-2;
