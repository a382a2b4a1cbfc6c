//! The FMI 3.0 C ABI in process: arrays of any size map onto the model as a scenario built by
//! hand does; the FMU state is restored bit for bit (get/set and serialize/deserialize into a
//! new instance); an early stop is `terminateSimulation`; bad calls are errors naming what is
//! wrong.

use std::ffi::{c_char, c_void, CStr, CString};
use std::sync::Mutex;

use railtwin_fmu::fmi3_c::*;
use railtwin_fmu::variables::table;
use railtwin_fmu::variables_fmi3::{VR_N_FASTENERS, VR_N_SENSORS};
use railtwin_model::{FailedFastener, FastenerStiffness, Scenario, Simulation};

const H: f64 = 1e-3;

/// The log of one instance: `(status, message)`.
type Log = Mutex<Vec<(i32, String)>>;

extern "C" fn record(env: *mut c_void, status: i32, _category: *const c_char, msg: *const c_char) {
    // SAFETY: `env` is the test's `Log`, `msg` the FMU's NUL-terminated message.
    let log = unsafe { &*env.cast::<Log>() };
    let m = unsafe { CStr::from_ptr(msg) }
        .to_string_lossy()
        .into_owned();
    log.lock().unwrap().push((status, m));
}

struct Fmu3 {
    c: fmi3Instance,
    log: Box<Log>,
}

impl Fmu3 {
    fn new() -> Self {
        let log: Box<Log> = Box::default();
        let token = CString::new(railtwin_fmu::guid()).unwrap();
        let env: *mut c_void = (&*log as *const Log).cast_mut().cast();
        // SAFETY: every string is NUL-terminated; `log` outlives the instance (freed in drop).
        let c = unsafe {
            fmi3InstantiateCoSimulation(
                c"t".as_ptr(),
                token.as_ptr(),
                c"/tmp/resources/".as_ptr(),
                0,
                0,
                0,
                0,
                std::ptr::null(),
                0,
                env,
                Some(record),
                std::ptr::null_mut(),
            )
        };
        assert!(!c.is_null(), "{:?}", log.lock().unwrap());
        Self { c, log }
    }

    fn last_message(&self) -> String {
        self.log
            .lock()
            .unwrap()
            .last()
            .map(|m| m.1.clone())
            .unwrap_or_default()
    }

    fn set(&self, vrs: &[u32], x: &[f64]) -> i32 {
        // SAFETY: both arrays hold the lengths passed.
        unsafe { fmi3SetFloat64(self.c, vrs.as_ptr(), vrs.len(), x.as_ptr(), x.len()) }
    }

    fn get(&self, vrs: &[u32], n: usize) -> Vec<f64> {
        let mut out = vec![0.0; n];
        // SAFETY: both arrays hold the lengths passed.
        let s = unsafe { fmi3GetFloat64(self.c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), n) };
        assert_eq!(s, fmi3OK, "{}", self.last_message());
        out
    }

    fn sizes(&self, fasteners: u64, sensors: u64) {
        let (vrs, x) = ([VR_N_FASTENERS, VR_N_SENSORS], [fasteners, sensors]);
        // SAFETY: a live instance; both arrays hold two elements.
        unsafe {
            assert_eq!(fmi3EnterConfigurationMode(self.c), fmi3OK);
            let s = fmi3SetUInt64(self.c, vrs.as_ptr(), 2, x.as_ptr(), 2);
            assert_eq!(s, fmi3OK, "{}", self.last_message());
            assert_eq!(fmi3ExitConfigurationMode(self.c), fmi3OK);
        }
    }

    fn enter_init(&self) {
        // SAFETY: a live instance.
        assert_eq!(
            unsafe { fmi3EnterInitializationMode(self.c, 0, 0.0, 0.0, 0, 0.0) },
            fmi3OK
        );
    }

    fn exit_init(&self) {
        // SAFETY: a live instance.
        let s = unsafe { fmi3ExitInitializationMode(self.c) };
        assert_eq!(s, fmi3OK, "{}", self.last_message());
    }

    /// One communication step: `(status, terminateSimulation, lastSuccessfulTime)`.
    fn step(&self, k: usize) -> (i32, bool, f64) {
        let (mut event, mut terminate, mut early, mut last) = (7u8, 7u8, 7u8, -1.0);
        // SAFETY: a live instance; the out-pointers point to locals.
        let s = unsafe {
            fmi3DoStep(
                self.c,
                k as f64 * H,
                H,
                1,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        assert_eq!((event, early), (0, 0));
        (s, terminate == 1, last)
    }
}

impl Drop for Fmu3 {
    fn drop(&mut self) {
        // SAFETY: the instance is live and freed once.
        unsafe { fmi3FreeInstance(self.c) }
    }
}

fn vr(name: &str) -> u32 {
    table().vr_of(name).unwrap()
}

#[test]
fn arrays_of_2000_fasteners_and_100_sensors_equal_a_scenario_built_by_hand() {
    let f = Fmu3::new();
    f.sizes(2000, 100);
    f.enter_init();
    let (x0, ls) = (-39.8, 0.625);
    let x_end = x0 + 1999.0 * ls;
    let x_failed = x0 + 1800.0 * ls;
    let mut gamma = vec![0.0; 2000];
    gamma[1800] = 0.7;
    let mut factor = vec![1.0; 2000];
    factor[1795] = 1.3;
    factor[1999] = 0.5;
    let sensors: Vec<f64> = (0..100).map(|i| x_failed - 10.0 + i as f64 * 0.2).collect();
    assert_eq!(
        f.set(
            &[vr("track.x_end_m"), vr("run.x_front_start_m")],
            &[x_end, x_failed - 3.0]
        ),
        fmi3OK
    );
    assert_eq!(f.set(&[vr("fastener_gamma[1]")], &gamma), fmi3OK);
    assert_eq!(
        f.set(&[vr("fastener_stiffness_factor[1]")], &factor),
        fmi3OK
    );
    assert_eq!(f.set(&[vr("sensor_x_m[1]")], &sensors), fmi3OK);
    f.exit_init();

    let mut sc = Scenario::default();
    sc.track.x_end_m = x_end;
    sc.run.x_front_start_m = x_failed - 3.0;
    sc.run.distance_m = 0.0;
    sc.track.failed_fasteners = vec![FailedFastener {
        x_m: x_failed,
        gamma: 0.7,
    }];
    sc.track.fastener_stiffness = [(1795.0, 1.3), (1999.0, 0.5)]
        .iter()
        .map(|&(i, factor)| FastenerStiffness {
            x_m: x0 + i * ls,
            factor,
            damping_factor: 1.0,
        })
        .collect();
    sc.output.rail_sensors_x_m = sensors.clone();
    let mut sim = Simulation::new(&sc).unwrap();
    let outs = [
        vr("contact_force_n[1]"),
        vr("sensor_rail_displacement_m[1]"),
    ];
    for k in 0..300 {
        assert_eq!(f.step(k), (fmi3OK, false, k as f64 * H + H));
        sim.advance_to((k + 1) as f64 * H).unwrap();
        let got = f.get(&outs, 101);
        let mut expected = vec![sim.contact_force_n()[0]];
        expected.extend(sensors.iter().map(|&x| sim.rail_displacement_at_m(x)));
        assert_eq!(got, expected, "step {k}");
    }
}

#[test]
fn state_get_set_and_serialized_into_a_new_instance_continue_bit_for_bit() {
    let f = Fmu3::new();
    f.sizes(300, 5);
    f.enter_init();
    let mut gamma = vec![0.0; 300];
    gamma[168] = 1.0;
    assert_eq!(f.set(&[vr("fastener_gamma[1]")], &gamma), fmi3OK);
    f.exit_init();
    for k in 0..200 {
        f.step(k);
    }
    let mut state: fmi3FMUState = std::ptr::null_mut();
    let mut size = 0usize;
    // SAFETY: a live instance; `state` and `size` are locals written by the FMU.
    unsafe {
        assert_eq!(fmi3GetFMUState(f.c, &mut state), fmi3OK);
        assert_eq!(fmi3SerializedFMUStateSize(f.c, state, &mut size), fmi3OK);
    }
    let mut bytes = vec![0u8; size];
    // SAFETY: `bytes` holds `size` bytes.
    assert_eq!(
        unsafe { fmi3SerializeFMUState(f.c, state, bytes.as_mut_ptr(), size) },
        fmi3OK
    );
    let outs = [
        vr("contact_force_n[1]"),
        vr("sensor_rail_displacement_m[1]"),
    ];
    let run = |f: &Fmu3| -> Vec<Vec<f64>> {
        (200..400)
            .map(|k| {
                assert_eq!(f.step(k).0, fmi3OK);
                f.get(&outs, 6)
            })
            .collect()
    };
    let expected = run(&f);
    // SAFETY: `state` is a live state of this instance.
    assert_eq!(unsafe { fmi3SetFMUState(f.c, state) }, fmi3OK);
    assert_eq!(run(&f), expected);
    // SAFETY: frees the state once.
    assert_eq!(unsafe { fmi3FreeFMUState(f.c, &mut state) }, fmi3OK);
    assert!(state.is_null());

    let g = Fmu3::new();
    let mut restored: fmi3FMUState = std::ptr::null_mut();
    // SAFETY: `bytes` holds `size` bytes; `restored` is a local written by the FMU.
    unsafe {
        let s = fmi3DeserializeFMUState(g.c, bytes.as_ptr(), size, &mut restored);
        assert_eq!(s, fmi3OK, "{}", g.last_message());
        assert_eq!(fmi3SetFMUState(g.c, restored), fmi3OK);
        let mut n = [0u64; 2];
        let vrs = [VR_N_FASTENERS, VR_N_SENSORS];
        assert_eq!(
            fmi3GetUInt64(g.c, vrs.as_ptr(), 2, n.as_mut_ptr(), 2),
            fmi3OK
        );
        assert_eq!(n, [300, 5]);
        assert_eq!(fmi3FreeFMUState(g.c, &mut restored), fmi3OK);
    }
    assert_eq!(run(&g), expected);
}

#[test]
fn the_vehicle_reaching_the_rail_end_is_terminate_simulation_with_the_last_time() {
    let f = Fmu3::new();
    // SAFETY: a live instance; no categories (all of them).
    assert_eq!(
        unsafe { fmi3SetDebugLogging(f.c, 1, 0, std::ptr::null()) },
        fmi3OK
    );
    f.enter_init();
    // 5.2 m before the rail end at 80 km/h: 0.234 s.
    assert_eq!(f.set(&[vr("run.x_front_start_m")], &[120.0]), fmi3OK);
    f.exit_init();
    let mut k = 0;
    let (s, terminate, last) = loop {
        let r = f.step(k);
        if r.1 || r.0 != fmi3OK {
            break r;
        }
        k += 1;
    };
    assert_eq!(s, fmi3OK, "{}", f.last_message());
    assert!(terminate);
    assert!((last - 0.234).abs() < 1e-3, "lastSuccessfulTime = {last}");
    assert!(
        f.last_message().contains("terminateSimulation is true"),
        "{}",
        f.last_message()
    );
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi3Terminate(f.c) }, fmi3OK);
}

#[test]
fn bad_calls_are_errors_naming_what_is_wrong() {
    let f = Fmu3::new();
    let x = [10u64];
    // SAFETY: a live instance; the arrays hold one element.
    let s = unsafe { fmi3SetUInt64(f.c, &VR_N_FASTENERS, 1, x.as_ptr(), 1) };
    assert_eq!(s, fmi3Error);
    assert!(
        f.last_message().contains("set in Configuration Mode"),
        "{}",
        f.last_message()
    );
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi3Reset(f.c) }, fmi3OK);
    f.enter_init();
    assert_eq!(f.set(&[vr("fastener_gamma[1]")], &[0.0; 511]), fmi3Error);
    assert!(
        f.last_message()
            .contains("nValues = 511, but the value references hold 512 values"),
        "{}",
        f.last_message()
    );
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi3Reset(f.c) }, fmi3OK);
    f.enter_init();
    // An element of the FMI 2.0 table that is not an FMI 3.0 variable.
    assert_eq!(f.set(&[vr("fastener_gamma[2]")], &[0.5]), fmi3Error);
    assert!(
        f.last_message().contains("unknown value reference"),
        "{}",
        f.last_message()
    );
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi3Reset(f.c) }, fmi3OK);
    f.enter_init();
    let mut g = [0.0; 512];
    g[400] = 1.0; // C index 400: fastener_gamma[401], beyond the default rail's 265 fasteners
    assert_eq!(f.set(&[vr("fastener_gamma[1]")], &g), fmi3OK);
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi3ExitInitializationMode(f.c) }, fmi3Error);
    assert!(
        f.last_message()
            .contains("fastener_gamma[401] = 1, but the configured rail")
            && f.last_message().starts_with("fmi3ExitInitializationMode"),
        "{}",
        f.last_message()
    );
    let mut i8s = [0i8];
    // SAFETY: a live instance; the arrays hold one element.
    let s = unsafe { fmi3GetInt8(f.c, &VR_N_SENSORS, 1, i8s.as_mut_ptr(), 1) };
    assert_eq!(s, fmi3Error);
    assert!(
        f.last_message().contains("of type UInt64, not Int8"),
        "{}",
        f.last_message()
    );
    // Model Exchange is refused with a message, not a crash.
    let log: Box<Log> = Box::default();
    // SAFETY: NUL-terminated strings; `log` outlives the call.
    let me = unsafe {
        fmi3InstantiateModelExchange(
            c"me".as_ptr(),
            c"x".as_ptr(),
            std::ptr::null(),
            0,
            0,
            (&*log as *const Log).cast_mut().cast(),
            Some(record),
        )
    };
    assert!(me.is_null());
    assert!(log.lock().unwrap()[0].1.contains("Co-Simulation only"));
}

/// The FMU's words: integers as the host passed them, floats in their shortest round-trip
/// form, and the state the instance is really in.
#[test]
fn messages_print_the_host_values_and_name_the_real_state() {
    let f = Fmu3::new();
    // 2^64 - 1 (the largest UInt64) is 18446744073709551615; through an f64 it would read
    // 18446744073709551616, printed 18446744073709552000.
    let big = [u64::MAX];
    // SAFETY: a live instance; the arrays hold one element.
    unsafe {
        assert_eq!(fmi3EnterConfigurationMode(f.c), fmi3OK);
        let s = fmi3SetUInt64(f.c, &VR_N_FASTENERS, 1, big.as_ptr(), 1);
        assert_eq!(s, fmi3Error);
    }
    assert!(
        f.last_message().contains(
            "n_fasteners = 18446744073709551615 is outside its allowed range [1, 1000000]"
        ),
        "{}",
        f.last_message()
    );
    // The instance is now in the Error state (FMI 3.0.2, 2.3.2: after fmi3Error only
    // getters, FMU-state functions, fmi3Terminate, fmi3Reset and fmi3FreeInstance), and the
    // message says so, not that structural parameters belong to Configuration Mode.
    let ten = [10u64];
    // SAFETY: as above.
    let s = unsafe { fmi3SetUInt64(f.c, &VR_N_FASTENERS, 1, ten.as_ptr(), 1) };
    assert_eq!(s, fmi3Error);
    let m = f.last_message();
    assert!(
        m.contains("the phase is Error (an earlier call returned fmi3Error")
            && !m.contains("set in Configuration Mode")
            && !m.contains("fmi2"),
        "{m}"
    );
    // A must-be-positive minimum prints as the smallest positive normal f64,
    // 2^-1022 = 2.2250738585072014e-308 (17 significant digits identify any f64), not as a
    // 310-character decimal.
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi3Reset(f.c) }, fmi3OK);
    f.enter_init();
    assert_eq!(f.set(&[vr("run.dt_s")], &[0.0]), fmi3Error);
    let m = f.last_message();
    assert!(
        m.contains("run.dt_s = 0 is outside its allowed range [2.2250738585072014e-308, 0.01]"),
        "{m}"
    );
    let longest = m.split_whitespace().map(str::len).max().unwrap();
    assert!(longest <= 30, "a {longest}-character word in {m}");
    // An array element is named as the FMI 2.0 variable is, counted from 1: the last of the
    // 512 elements (C index 511) is fastener_gamma[512].
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi3Reset(f.c) }, fmi3OK);
    f.enter_init();
    let mut g = [0.0; 512];
    g[511] = 1.5;
    assert_eq!(f.set(&[vr("fastener_gamma[1]")], &g), fmi3Error);
    let m = f.last_message();
    assert!(
        m.contains("fastener_gamma[512] = 1.5 is outside its allowed range [0, 1]"),
        "{m}"
    );
}
