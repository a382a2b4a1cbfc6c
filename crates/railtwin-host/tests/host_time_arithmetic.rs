//! The FMU gives the right answers whatever time arithmetic the host uses (issue 10).
//!
//! Hosts such as the FMU Compliance Checker accumulate their time, `t += h`, so their
//! communication points drift from `i * h` by rounding (4e-12 s after 45,000 steps of 1e-4 s)
//! and a step may end a hair past a whole number of internal steps. The FMU must neither take
//! a sliver of an internal step (a 1e-13 s Newmark step blows up) nor reject the drift; it
//! must reject a real gap.
//!
//! References:
//! - `t += h` against `t = i h` through the same FMU: for `h` a whole number of internal
//!   steps (1e-3, 1e-4, 2.5e-3 s with dt = 1e-4 s) both hosts must give the very same
//!   internal steps, so the contact force must agree bit for bit; for 3.3e-4 s (three full
//!   steps and a rest of 0.3 dt per communication step) the two hosts' points differ by up
//!   to an ulp of t, so rests and wheel positions differ by that much at every step and the
//!   differences add up over the run (7.8e-10 relative after the 13,636 steps to 4.5 s, 2e-11
//!   after 100): 1e-9 relative.
//! - random communication steps (1e-5 .. 1e-2 s): the in-process model advanced to the same
//!   times (1e-12 relative: the FMU adds nothing), and, independently, a run with a ten times
//!   finer internal step through the same times: the random run's discretization error must
//!   not exceed that of the plain `t = i dt` run (measured against the same fine run) by more
//!   than a factor 2 (Newmark is second order in the longest step, which is dt in both; the
//!   shorter sub-steps can only be more accurate).

mod common;

use railtwin_host::{Fmu, Instance, InstantiateOptions, StepResult};
use railtwin_model::{Scenario, Simulation};

const STOP_S: f64 = 4.5;

/// A deterministic generator (SplitMix64) for the random step lengths.
struct SplitMix(u64);

impl SplitMix {
    fn next_f64(&mut self) -> f64 {
        self.0 = self.0.wrapping_add(0x9e37_79b9_7f4a_7c15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xbf58_476d_1ce4_e5b9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94d0_49bb_1331_11eb);
        z ^= z >> 31;
        (z >> 11) as f64 / (1u64 << 53) as f64
    }
}

/// Log-uniform step lengths from 1e-5 to 1e-2 s whose accumulated sum reaches `stop_s`.
fn random_steps(seed: u64, stop_s: f64) -> Vec<f64> {
    let mut g = SplitMix(seed);
    let mut out = Vec::new();
    let mut t = 0.0;
    while t < stop_s {
        let h = 10f64.powf(-5.0 + 3.0 * g.next_f64());
        out.push(h);
        t += h;
    }
    out
}

/// An instance with logging on (every category), set up from 0 to `stop_s`.
fn instance(fmu: &Fmu, name: &str, stop_s: f64, params: &[(&str, f64)]) -> Instance {
    let mut opts = InstantiateOptions::new(name);
    opts.logging_on = true;
    common::initialized_with(fmu, opts, stop_s, |inst| {
        for (k, v) in params {
            inst.set_by_name(k, *v).unwrap();
        }
    })
}

/// Steps `inst` through `calls` (`(t, h)` as the host computes them) and returns
/// contact_force_n[1] after each; every step must complete with no warning or error logged.
fn run(inst: &mut Instance, calls: &[(f64, f64)]) -> Vec<f64> {
    let vr = inst.vr("contact_force_n[1]").unwrap();
    let mut out = Vec::with_capacity(calls.len());
    let mut f = [0.0];
    for &(t, h) in calls {
        let r = inst
            .do_step(t, h)
            .unwrap_or_else(|e| panic!("step at {t} s: {e}"));
        assert_eq!(r, StepResult::Completed, "step at {t} s");
        inst.get_real_into(&[vr], &mut f).unwrap();
        out.push(f[0]);
    }
    let bad: Vec<_> = inst
        .log_messages()
        .into_iter()
        .filter(|m| m.status != 0)
        .collect();
    assert!(bad.is_empty(), "messages with a non-OK status: {bad:?}");
    out
}

/// `(t, h)` of a host that adds `t += h`, `n` times.
fn accumulated(h: f64, n: usize) -> Vec<(f64, f64)> {
    let mut t = 0.0;
    (0..n)
        .map(|_| {
            let c = (t, h);
            t += h;
            c
        })
        .collect()
}

/// `(t, h)` of a host that computes `t = i h`.
fn multiplied(h: f64, n: usize) -> Vec<(f64, f64)> {
    (0..n).map(|i| (i as f64 * h, h)).collect()
}

fn largest_relative_difference(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs() / x.abs().max(y.abs()).max(1e-300))
        .fold(0.0, f64::max)
}

#[test]
fn accumulated_time_gives_the_results_of_t_equals_i_h() {
    let fmu = common::open();
    for (h, whole_steps) in [(1e-3, true), (1e-4, true), (3.3e-4, false), (2.5e-3, true)] {
        let n = (STOP_S / h).round() as usize;
        let acc = accumulated(h, n);
        let drift = acc
            .iter()
            .enumerate()
            .map(|(i, (t, _))| (t - i as f64 * h).abs())
            .fold(0.0, f64::max);
        let mut a = instance(&fmu, "accumulated", STOP_S + h, &[]);
        let fa = run(&mut a, &acc);
        let mut b = instance(&fmu, "multiplied", STOP_S + h, &[]);
        let fb = run(&mut b, &multiplied(h, n));
        let rel = largest_relative_difference(&fa, &fb);
        let peak = fa.iter().copied().fold(f64::MIN, f64::max);
        eprintln!(
            "h = {h:e} s, {n} steps: host drift up to {drift:e} s, largest relative difference \
             {rel:e}, peak contact_force_n[1] {peak:.4} N"
        );
        if whole_steps {
            assert_eq!(fa, fb, "h = {h}: not bit-identical");
        } else {
            assert!(rel <= 1e-9, "h = {h}: {rel:e}");
        }
        // The paper's case: the leading wheel passes the failed fastener (gamma = 1) with a
        // peak in the paper's band (Fig. 6: about 70.4 kN at 80 km/h), far from a blow-up.
        assert!((70_000.0..71_000.0).contains(&peak), "h = {h}: peak {peak}");
    }
}

/// Every Real output of one run: `(name, unit, values after each step)`.
fn run_all_outputs(inst: &mut Instance, calls: &[(f64, f64)]) -> Vec<(String, String, Vec<f64>)> {
    let outputs: Vec<(String, String, u32)> = inst
        .description()
        .variables
        .iter()
        .filter(|v| v.causality == "output" && v.ty == railtwin_host::VarType::Real)
        .map(|v| {
            let unit = v.unit.clone().unwrap_or_default();
            (v.name.clone(), unit, v.value_reference)
        })
        .collect();
    let vrs: Vec<u32> = outputs.iter().map(|o| o.2).collect();
    let mut values = vec![Vec::with_capacity(calls.len()); vrs.len()];
    let mut y = vec![0.0; vrs.len()];
    for &(t, h) in calls {
        let r = inst
            .do_step(t, h)
            .unwrap_or_else(|e| panic!("step at {t} s: {e}"));
        assert_eq!(r, StepResult::Completed, "step at {t} s");
        inst.get_real_into(&vrs, &mut y).unwrap();
        for (v, x) in values.iter_mut().zip(&y) {
            v.push(*x);
        }
    }
    outputs
        .into_iter()
        .zip(values)
        .map(|((name, unit, _), v)| (name, unit, v))
        .collect()
}

/// What `t += h` against `t = i h` changes, output by output, for h = 3.3e-4 s (three
/// internal steps and a rest of 0.3 dt per communication step, so the two hosts' rests differ
/// by an ulp of t at every step): the largest difference over the 13,636 steps to 4.5 s
/// relative to the output's largest magnitude over the run (a pointwise relative difference
/// means nothing for an output that crosses zero).
///
/// Measured (docs/fmu.md, "Host time arithmetic"): the contact forces 7.7e-10 of their maxima,
/// every displacement (car body, bogies, wheelsets, rail under the wheels, sensors)
/// at most 8.2e-10, x_front_m 1.2e-13, the pitches at most 2.7e-9 (the car body's, the
/// smallest signal: 7.9e-14 rad of 2.9e-5 rad), and carbody_acceleration_m_s2 3.1e-5: the
/// acceleration of a Newmark step is its displacement increment divided by beta dt^2, here
/// over the rest of 0.3 dt, so the rest's ulp-sized differences weigh on it far more than on
/// the displacements. Asserted with bounds above the measurements: 1e-9 for N and m,
/// 5e-9 for rad, 1e-4 for m/s2.
#[test]
fn accumulated_time_output_by_output() {
    let fmu = common::open();
    let h = 3.3e-4;
    let n = (STOP_S / h).round() as usize;
    let mut a = instance(&fmu, "accumulated", STOP_S + h, &[]);
    let ya = run_all_outputs(&mut a, &accumulated(h, n));
    let mut b = instance(&fmu, "multiplied", STOP_S + h, &[]);
    let yb = run_all_outputs(&mut b, &multiplied(h, n));
    assert!(ya.len() >= 36, "{} outputs", ya.len());
    let bound = |unit: &str| match unit {
        "N" | "m" => 1e-9,
        "rad" => 5e-9,
        "m/s2" => 1e-4,
        u => panic!("an output in {u}: give it a bound"),
    };
    let mut worst: Vec<(String, f64, String)> = Vec::new();
    for ((name, unit, fa), (_, _, fb)) in ya.iter().zip(&yb) {
        let peak = fb.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let diff = fa
            .iter()
            .zip(fb)
            .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
        let rel = diff / peak.max(f64::MIN_POSITIVE);
        eprintln!(
            "{name}: largest difference {diff:.3e} {unit}, {rel:.3e} of its maximum {peak:.4e}"
        );
        match worst.iter_mut().find(|w| w.0 == *unit) {
            Some(w) if rel > w.1 => *w = (unit.clone(), rel, name.clone()),
            Some(_) => {}
            None => worst.push((unit.clone(), rel, name.clone())),
        }
        assert!(rel <= bound(unit), "{name}: {rel:e} of its maximum");
    }
    for (unit, rel, name) in &worst {
        eprintln!("largest in {unit}: {rel:.3e} of its maximum ({name})");
    }
    // The acceleration does differ (else the bound would be untested).
    let acc = worst
        .iter()
        .find(|w| w.0 == "m/s2")
        .expect("an acceleration output");
    assert!(acc.1 > 1e-9, "{acc:?}");
}

/// The issue's own case: steps a hair longer than a whole number of internal steps
/// (h = 1e-3 + 2e-13 s), which used to leave a 2e-13 s Newmark step per communication step.
/// The host's clock runs ahead of the 1 ms grid by i * 2e-13 s (9e-10 s at the end), so the
/// contact force may differ from the plain 1 ms run by the force's rate of change times that
/// offset (bounded with the largest rate the plain run shows between two samples, and a factor 2).
#[test]
fn steps_a_hair_longer_than_whole_internal_steps() {
    let fmu = common::open();
    let h0 = 1e-3;
    let n = (STOP_S / h0).round() as usize;
    let mut plain = instance(&fmu, "plain", STOP_S + 1.0, &[]);
    let fp = run(&mut plain, &multiplied(h0, n));
    let h = h0 + 2e-13;
    let calls = accumulated(h, n);
    let mut hair = instance(&fmu, "hair", STOP_S + 1.0, &[]);
    let fh = run(&mut hair, &calls);
    let rate = fp
        .windows(2)
        .map(|w| (w[1] - w[0]).abs() / h0)
        .fold(0.0, f64::max);
    let mut worst = 0.0f64;
    for (i, ((t, hh), (a, b))) in calls.iter().zip(fh.iter().zip(&fp)).enumerate() {
        let offset = (t + hh) - (i + 1) as f64 * h0;
        let bound = 2.0 * rate * offset.abs() + 1e-9 * b.abs();
        assert!(
            (a - b).abs() <= bound,
            "step {i}: {a} vs {b}, bound {bound:e}"
        );
        worst = worst.max((a - b).abs() / b.abs());
    }
    eprintln!(
        "h = 1e-3 + 2e-13 s: largest relative difference from the plain 1 ms run {worst:e} \
         (largest rate {rate:e} N/s)"
    );
}

#[test]
fn random_steps_match_the_in_process_model_at_the_same_times() {
    let fmu = common::open();
    let steps = random_steps(10, STOP_S);
    let mut t = 0.0;
    let calls: Vec<(f64, f64)> = steps
        .iter()
        .map(|&h| {
            let c = (t, h);
            t += h;
            c
        })
        .collect();
    let mut inst = instance(&fmu, "random", t + 1.0, &[]);
    let f = run(&mut inst, &calls);
    let mut sim = Simulation::new(&Scenario::default()).unwrap();
    let mut worst = 0.0f64;
    for (k, &(t, h)) in calls.iter().enumerate() {
        sim.advance_to(t + h).unwrap();
        let expected = sim.contact_force_n()[0];
        worst = worst.max((f[k] - expected).abs() / expected.abs());
    }
    eprintln!(
        "{} random steps to {t} s: largest relative difference FMU vs in-process {worst:e}",
        calls.len()
    );
    assert!(worst <= 1e-12, "{worst:e}");
}

/// Contact force of wheelset 1 of the scenario `sc` advanced to each of `times`.
fn sampled(sc: &Scenario, times: &[f64]) -> Vec<f64> {
    let mut sim = Simulation::new(sc).unwrap();
    times
        .iter()
        .map(|&t| {
            sim.advance_to(t).unwrap();
            sim.contact_force_n()[0]
        })
        .collect()
}

/// The random run's discretization error against a run with dt / 10 through the same times,
/// over the passage of the failed fastener (`window_s` of travel starting 10 m before it).
fn random_steps_accuracy(window_s: f64, seeds: &[u64]) {
    let fmu = common::open();
    let mut sc = Scenario::default();
    sc.run.x_front_start_m = 55.0;
    sc.run.distance_m = 70.0;
    let dt = sc.run.dt_s;
    let mut fine = sc.clone();
    fine.run.dt_s = dt / 10.0;
    // The plain run: t = i dt, against the fine run at the same times.
    let grid: Vec<f64> = (1..=(window_s / dt).round() as usize)
        .map(|i| i as f64 * dt)
        .collect();
    let grid_error = largest_relative_difference(&sampled(&sc, &grid), &sampled(&fine, &grid));
    for &seed in seeds {
        let steps = random_steps(seed, window_s);
        let mut t = 0.0;
        let calls: Vec<(f64, f64)> = steps
            .iter()
            .map(|&h| {
                let c = (t, h);
                t += h;
                c
            })
            .collect();
        let mut inst = instance(&fmu, "random", t + 1.0, &[("run.x_front_start_m", 55.0)]);
        let f = run(&mut inst, &calls);
        let ends: Vec<f64> = calls.iter().map(|(t, h)| t + h).collect();
        let random_error = largest_relative_difference(&f, &sampled(&fine, &ends));
        eprintln!(
            "seed {seed}: {} random steps over {window_s} s: error vs dt/10 {random_error:e}, \
             the t = i dt run's {grid_error:e}",
            calls.len()
        );
        assert!(
            random_error <= 2.0 * grid_error,
            "seed {seed}: {random_error:e} > 2 x {grid_error:e}"
        );
    }
}

#[test]
fn random_steps_are_as_accurate_as_whole_internal_steps() {
    random_steps_accuracy(1.0, &[1, 2]);
}

/// The long version: the whole paper run (4.5 s of travel from 55 m would leave the rail,
/// so 3 s) and more seeds.
#[test]
#[ignore = "about 30 s; cargo test --release -p railtwin-host --test host_time_arithmetic -- --ignored --nocapture"]
fn random_steps_are_as_accurate_as_whole_internal_steps_long() {
    random_steps_accuracy(3.0, &[1, 2, 3, 4, 5, 6, 7, 8]);
}

/// A host clock that drifts by rounding for 1e5 steps is accepted without a warning; its
/// results are those of `t = i h`.
#[test]
fn rounding_drift_over_1e5_steps_is_accepted() {
    let fmu = common::open();
    // dt = h = 1e-5 s: 1e5 whole internal steps in 1 s of travel.
    let h = 1e-5;
    let n = 100_000;
    let params = [("run.dt_s", h)];
    let acc = accumulated(h, n);
    let drift = acc
        .iter()
        .enumerate()
        .map(|(i, (t, _))| (t - i as f64 * h).abs())
        .fold(0.0, f64::max);
    assert!(drift > 1e-13, "the host's clock drifts: {drift:e} s");
    let mut a = instance(&fmu, "drift", 2.0, &params);
    let fa = run(&mut a, &acc);
    let mut b = instance(&fmu, "exact", 2.0, &params);
    let fb = run(&mut b, &multiplied(h, n));
    eprintln!("1e5 steps of 1e-5 s: host drift up to {drift:e} s, results bit-identical");
    assert_eq!(fa, fb);
    // A host that mixes both (t = i h, but the previous step ended at the accumulated time):
    // a mismatch of rounding size, accepted silently as well.
    let mut c = instance(&fmu, "mixed", 2.0, &params);
    let mut t = 0.0;
    for i in 0..1000 {
        let tc = if i % 2 == 0 { i as f64 * h } else { t };
        assert_eq!(c.do_step(tc, h).unwrap(), StepResult::Completed);
        t = tc + h;
    }
    assert!(c.log_messages().iter().all(|m| m.status == 0));
}

#[test]
fn a_skipped_step_is_rejected_with_a_message_and_a_small_mismatch_is_a_warning() {
    let fmu = common::open();
    let h = 1e-3;
    let mut inst = instance(&fmu, "gap", 1.0, &[]);
    for i in 0..10 {
        inst.do_step(i as f64 * h, h).unwrap();
    }
    // 1e-5 of the step off: more than rounding, less than a gap: a warning, then on.
    let t = 10.0 * h + 1e-8;
    assert_eq!(inst.do_step(t, h).unwrap(), StepResult::Completed);
    let warnings: Vec<_> = inst
        .log_messages()
        .into_iter()
        .filter(|m| m.status == 1)
        .collect();
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(
        warnings[0].message.contains("more than rounding"),
        "{warnings:?}"
    );
    // Skip one step: rejected.
    let t = t + 2.0 * h;
    let e = inst
        .do_step(t, h)
        .expect_err("a skipped step must be rejected");
    assert_eq!(e.status(), Some(3));
    assert!(
        e.log().iter().any(|m| m.message.contains("a gap in time")),
        "{:?}",
        e.log()
    );
    inst.terminate().unwrap();
}
