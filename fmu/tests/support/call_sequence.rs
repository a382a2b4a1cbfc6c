//! Random FMI call sequences with random arguments against the C ABI, in process. Shared by
//! the test `random_call_sequences.rs` and the cargo-fuzz target `fuzz/fuzz_targets/
//! call_sequences.rs`. Whatever the calls, every one must return a status and none may return
//! fmi2Fatal: this FMU returns Fatal only after catching a panic, so Fatal means a bug.

use std::ffi::{c_char, c_int, c_void, CStr, CString};

use railtwin_fmu::fmi2_c::*;

/// Reads choices from fuzz bytes (zeros when exhausted).
pub struct Bytes<'a> {
    data: &'a [u8],
    pos: usize,
}

impl<'a> Bytes<'a> {
    pub fn new(data: &'a [u8]) -> Self {
        Self { data, pos: 0 }
    }
    fn done(&self) -> bool {
        self.pos >= self.data.len()
    }
    fn u8(&mut self) -> u8 {
        let b = self.data.get(self.pos).copied().unwrap_or(0);
        self.pos += 1;
        b
    }
    fn one_in(&mut self, n: u8) -> bool {
        self.u8().is_multiple_of(n)
    }
    fn u16(&mut self) -> u16 {
        u16::from(self.u8()) | (u16::from(self.u8()) << 8)
    }
    /// A value from a list of interesting ones, or raw bits.
    fn f64(&mut self) -> f64 {
        const V: [f64; 20] = [
            0.0,
            -0.0,
            1e-3,
            1e-4,
            3.7e-4,
            -1e-3,
            f64::NAN,
            f64::INFINITY,
            f64::NEG_INFINITY,
            0.5,
            1.0,
            1.5,
            1e300,
            5e-324,
            0.01,
            65.2,
            120.0,
            -39.8,
            2.0,
            80.0,
        ];
        let c = self.u8();
        if (c as usize) < V.len() * 10 {
            V[c as usize % V.len()]
        } else {
            let mut b = [0u8; 8];
            b.iter_mut().for_each(|x| *x = self.u8());
            f64::from_le_bytes(b)
        }
    }
}

/// Non-variadic stand-in for the host's logger (see railtwin-host's ffi.rs for why this is
/// sound on x86_64/aarch64 Linux): checks that each message is a valid C string.
extern "C" fn logger_impl(
    env: *mut c_void,
    _name: *const c_char,
    status: c_int,
    _cat: *const c_char,
    fmt: *const c_char,
    arg: *const c_char,
) {
    assert!(!env.is_null());
    assert!((0..=4).contains(&status));
    // SAFETY: the FMU passes NUL-terminated strings; `arg` is passed when the format is "%s".
    let f = unsafe { CStr::from_ptr(fmt) };
    assert_eq!(f.to_bytes(), b"%s");
    let m = unsafe { CStr::from_ptr(arg) };
    assert!(!m.to_bytes().is_empty());
}

fn callbacks(env: *mut c_void) -> fmi2CallbackFunctions {
    // SAFETY: same fixed-register argument passing for the first six integer/pointer arguments
    // of variadic and non-variadic C calls on the supported targets.
    let logger = unsafe {
        std::mem::transmute::<
            extern "C" fn(
                *mut c_void,
                *const c_char,
                c_int,
                *const c_char,
                *const c_char,
                *const c_char,
            ),
            fmi2CallbackLogger,
        >(logger_impl)
    };
    fmi2CallbackFunctions {
        logger: Some(logger),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: env,
    }
}

/// What a sequence did.
#[derive(Debug, Default, Clone, Copy)]
pub struct Stats {
    pub calls: usize,
    /// fmi2DoStep calls that returned fmi2OK.
    pub steps_ok: usize,
}

/// Runs the call sequence the bytes describe.
pub fn run(data: &[u8]) -> Stats {
    let mut b = Bytes::new(data);
    let mut env_marker = 0u8;
    let cb = callbacks((&mut env_marker as *mut u8).cast());
    let guid = CString::new(railtwin_fmu::guid()).unwrap();
    let bad_guid = c"{bad}";
    let name = c"fuzz";
    let res = c"file:///tmp/railtwin-fuzz/resources";
    let n_vars = railtwin_fmu::variables::table().vars.len() as u32;
    let mut calls = 0usize;
    let mut steps_ok = 0usize;
    let mut comp: fmi2Component = std::ptr::null_mut();
    let mut states: Vec<fmi2FMUstate> = Vec::new();
    let mut blob: Vec<u8> = Vec::new();
    let mut t = 0.0f64;
    let check = |s: fmi2Status, what: &str| {
        assert!(
            (0..=3).contains(&s),
            "{what} returned {s} (fmi2Fatal = a caught panic)"
        );
        if std::env::var_os("FUZZ_TRACE").is_some() {
            eprintln!("{what} -> {s}");
        }
    };
    while !b.done() && calls < 200 {
        calls += 1;
        let op = b.u8() % 20;
        // SAFETY: every pointer passed is valid or NULL on purpose; components and states are
        // the FMU's own, freed once (and forgotten after).
        unsafe {
            if comp.is_null() && op != 0 {
                // Most calls need an instance: make one (sometimes badly).
                let g = if b.one_in(8) {
                    bad_guid.as_ptr()
                } else {
                    guid.as_ptr()
                };
                let r = if b.one_in(8) {
                    std::ptr::null()
                } else {
                    res.as_ptr()
                };
                comp = fmi2Instantiate(name.as_ptr(), 1, g, r, &cb, 0, c_int::from(b.one_in(2)));
                t = 0.0;
                continue;
            }
            match op {
                0 => check(
                    fmi2DoStep(std::ptr::null_mut(), 0.0, 1e-3, 0),
                    "DoStep(NULL)",
                ),
                1 => {
                    let stop = b.f64();
                    check(
                        fmi2SetupExperiment(comp, 0, 0.0, 0.0, c_int::from(b.one_in(4)), stop),
                        "SetupExperiment",
                    )
                }
                2 => {
                    check(fmi2EnterInitializationMode(comp), "EnterInit");
                    if b.one_in(2) {
                        check(fmi2ExitInitializationMode(comp), "ExitInit");
                    }
                }
                3 => {
                    if b.one_in(2) {
                        // The well-formed path to stepping, from any phase.
                        check(fmi2Reset(comp), "Reset");
                        check(
                            fmi2SetupExperiment(comp, 0, 0.0, 0.0, 0, 0.0),
                            "SetupExperiment",
                        );
                        check(fmi2EnterInitializationMode(comp), "EnterInit");
                        t = 0.0;
                    }
                    check(fmi2ExitInitializationMode(comp), "ExitInit")
                }
                4 => {
                    // A plausible setting (a gamma on the rail, a sensor, the start, an input).
                    let table = railtwin_fmu::variables::table();
                    let (name, v) = match b.u8() % 4 {
                        0 => (
                            format!("fastener_gamma[{}]", 1 + b.u16() % 265),
                            f64::from(b.u8()) / 255.0,
                        ),
                        1 => (
                            format!("sensor_x_m[{}]", 1 + b.u8() % 16),
                            60.0 + f64::from(b.u8()) / 25.0,
                        ),
                        2 => ("run.x_front_start_m".to_string(), f64::from(b.u8()) / 2.0),
                        _ => (
                            format!("rail_irregularity_m[{}]", 1 + b.u8() % 4),
                            (f64::from(b.u8()) - 128.0) * 1e-5,
                        ),
                    };
                    let vr = table.vr_of(&name).expect("a name of the table");
                    check(fmi2SetReal(comp, &vr, 1, &v), "SetReal")
                }
                5 => {
                    let vr = u32::from(b.u16()) % (n_vars + 8);
                    let mut v = b.f64();
                    let var = railtwin_fmu::variables::table().get(vr);
                    // Keep runs short: internal steps not finer than 10 us, speeds not so slow
                    // that the vehicle never leaves the rail.
                    if let Some(var) = var {
                        if var.name == "run.dt_s" && (v.is_nan() || v < 1e-5) {
                            v = 1e-4;
                        }
                        if var.name == "run.speed_kmh" && (v.is_nan() || v < 10.0) {
                            v = 80.0;
                        }
                    }
                    check(fmi2SetReal(comp, &vr, 1, &v), "SetReal")
                }
                6 => {
                    let vr = u32::from(b.u16()) % (n_vars + 8);
                    let v = c_int::from(b.u8() % 70) - 2;
                    check(fmi2SetInteger(comp, &vr, 1, &v), "SetInteger")
                }
                7 => {
                    let vrs: Vec<u32> = (0..(b.u8() % 8))
                        .map(|_| u32::from(b.u16()) % (n_vars + 8))
                        .collect();
                    let mut out = vec![0.0; vrs.len()];
                    check(
                        fmi2GetReal(comp, vrs.as_ptr(), vrs.len(), out.as_mut_ptr()),
                        "GetReal",
                    )
                }
                8..=10 => {
                    let h = match b.u8() % 4 {
                        0 => b.f64().min(0.02),
                        _ => 1e-3 * f64::from(b.u8() % 20),
                    };
                    let tt = if b.one_in(8) { b.f64() } else { t };
                    let s = fmi2DoStep(comp, tt, h, 0);
                    check(s, "DoStep");
                    if s == 0 {
                        t = tt + h;
                        steps_ok += 1;
                    }
                }
                11 => {
                    let mut st: fmi2FMUstate = std::ptr::null_mut();
                    let s = fmi2GetFMUstate(comp, &mut st);
                    check(s, "GetFMUstate");
                    if s == 0 {
                        states.push(st);
                    }
                }
                12 => {
                    if let Some(&st) = states.last() {
                        check(fmi2SetFMUstate(comp, st), "SetFMUstate");
                    }
                }
                13 => {
                    if let Some(&st) = states.last() {
                        let mut n = 0usize;
                        if fmi2SerializedFMUstateSize(comp, st, &mut n) == 0 {
                            blob = vec![0u8; n];
                            check(
                                fmi2SerializeFMUstate(comp, st, blob.as_mut_ptr().cast(), n),
                                "Serialize",
                            );
                        }
                    }
                }
                14 => {
                    let mut bytes = blob.clone();
                    if !bytes.is_empty() && b.one_in(2) {
                        let i = usize::from(b.u16()) % bytes.len();
                        bytes[i] = b.u8();
                    }
                    let mut st: fmi2FMUstate = std::ptr::null_mut();
                    let s =
                        fmi2DeSerializeFMUstate(comp, bytes.as_ptr().cast(), bytes.len(), &mut st);
                    check(s, "DeSerialize");
                    if s == 0 {
                        states.push(st);
                    }
                }
                15 => {
                    if let Some(mut st) = states.pop() {
                        check(fmi2FreeFMUstate(comp, &mut st), "FreeFMUstate");
                    }
                }
                16 => check(fmi2Reset(comp), "Reset"),
                17 => check(fmi2Terminate(comp), "Terminate"),
                18 => {
                    let mut v = 0.0;
                    let mut bv: c_int = 0;
                    check(
                        fmi2GetRealStatus(comp, c_int::from(b.u8() % 4), &mut v),
                        "GetRealStatus",
                    );
                    check(
                        fmi2GetBooleanStatus(comp, c_int::from(b.u8() % 4), &mut bv),
                        "GetBooleanStatus",
                    );
                }
                _ => {
                    for mut st in states.drain(..) {
                        check(fmi2FreeFMUstate(comp, &mut st), "FreeFMUstate");
                    }
                    fmi2FreeInstance(comp);
                    comp = std::ptr::null_mut();
                }
            }
        }
    }
    // SAFETY: as above.
    unsafe {
        if !comp.is_null() {
            for mut st in states.drain(..) {
                check(fmi2FreeFMUstate(comp, &mut st), "FreeFMUstate");
            }
            fmi2FreeInstance(comp);
        }
    }
    Stats { calls, steps_ok }
}
