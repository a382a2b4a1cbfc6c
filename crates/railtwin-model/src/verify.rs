//! Analytic and convergence checks of the model, each against an independent reference:
//! closed-form solutions, a second method, or the observed order of convergence.
//!
//! `railtwin verify` prints them; the test suite asserts every one of them.

use crate::newmark::Newmark;
use crate::rail::{element_mass, element_stiffness, RailBeam};
use crate::scenario::Scenario;
use crate::simulation::Simulation;
use crate::vehicle::{wheel_dof, Vehicle, THT1, THT2, THV, ZT1, ZT2, ZV};

/// One check: a computed value against its reference, with the tolerance it must meet.
#[derive(Debug, Clone, PartialEq)]
pub struct Check {
    /// Short name (test-style: method and problem).
    pub name: &'static str,
    /// What is compared, in words, with units.
    pub what: String,
    /// The model's value.
    pub value: f64,
    /// The independent reference.
    pub reference: f64,
    /// `|value - reference|` measure used (relative unless `absolute`).
    pub error: f64,
    /// The allowed error.
    pub tolerance: f64,
}

impl Check {
    fn new(
        name: &'static str,
        what: String,
        value: f64,
        reference: f64,
        error: f64,
        tol: f64,
    ) -> Self {
        Self {
            name,
            what,
            value,
            reference,
            // a NaN error (a failed computation) fails the check
            error: if error.is_finite() {
                error
            } else {
                f64::INFINITY
            },
            tolerance: tol,
        }
    }

    fn relative(name: &'static str, what: String, value: f64, reference: f64, tol: f64) -> Self {
        let error = ((value - reference) / reference).abs();
        Self::new(name, what, value, reference, error, tol)
    }

    fn absolute(name: &'static str, what: String, value: f64, reference: f64, tol: f64) -> Self {
        let error = (value - reference).abs();
        Self::new(name, what, value, reference, error, tol)
    }

    /// Whether the check passes.
    pub fn passed(&self) -> bool {
        self.error <= self.tolerance
    }
}

/// Integrates `m u'' + c u' + k u = force(t)` with Newmark average acceleration from
/// `(u0, v0)` to `t_end` in `n` steps, with the same [`Newmark`] formulas as the model.
pub fn newmark_sdof(
    m: f64,
    c: f64,
    k: f64,
    force: impl Fn(f64) -> f64,
    (u0, v0): (f64, f64),
    t_end: f64,
    n: usize,
) -> (f64, f64) {
    let dt = t_end / n as f64;
    let nm = Newmark::average_acceleration(dt);
    let k_hat = k + nm.a0 * m + nm.a1 * c;
    let (mut u, mut v) = (u0, v0);
    let mut a = (force(0.0) - c * v - k * u) / m;
    for i in 1..=n {
        let (hm, hc) = nm.history(u, v, a);
        let u1 = (force(i as f64 * dt) + m * hm + c * hc) / k_hat;
        let a1 = nm.acceleration(u1, u, v, a);
        v = nm.velocity(v, a, a1);
        a = a1;
        u = u1;
    }
    (u, v)
}

/// Observed order of accuracy from errors at steps `dt` and `dt / 2`.
fn order(e_coarse: f64, e_fine: f64) -> f64 {
    (e_coarse / e_fine).log2()
}

/// Newmark on an undamped SDOF (1 Hz, u0 = 1): error at t = 1.3 s against `cos(w t)`, and
/// its order of convergence (theory: 2, from the period error `(w dt)^2 / 12`). The time is
/// not an extremum of `cos`, where a phase error would show only at second order.
pub fn newmark_sdof_free_vibration() -> Vec<Check> {
    let w = 2.0 * std::f64::consts::PI;
    let t_end = 1.3;
    let run = |n| newmark_sdof(1.0, 0.0, w * w, |_| 0.0, (1.0, 0.0), t_end, n).0;
    let err = |n| (run(n) - (w * t_end).cos()).abs();
    let (e1, e2, e3) = (err(130), err(260), err(520));
    vec![
        Check::absolute(
            "newmark_sdof_free_vibration",
            "u(1.3 s), dt = 1/400 s, vs cos(w t) [m]".into(),
            run(520),
            (w * t_end).cos(),
            1e-3,
        ),
        Check::absolute(
            "newmark_sdof_free_vibration_order",
            format!("observed order, dt = 1/200 -> 1/400 (errors {e2:.2e}, {e3:.2e})"),
            order(e2, e3),
            2.0,
            0.05,
        ),
        Check::absolute(
            "newmark_sdof_free_vibration_order_coarse",
            format!("observed order, dt = 1/100 -> 1/200 (errors {e1:.2e}, {e2:.2e})"),
            order(e1, e2),
            2.0,
            0.05,
        ),
    ]
}

/// Closed-form response of `m u'' + c u' + k u = F0 sin(W t)` from rest.
pub fn forced_sdof_exact(m: f64, c: f64, k: f64, f0: f64, big_w: f64, t: f64) -> f64 {
    let wn = (k / m).sqrt();
    let zeta = c / (2.0 * m * wn);
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    // particular: X sin(W t - phi)
    let denom = ((k - m * big_w * big_w).powi(2) + (c * big_w).powi(2)).sqrt();
    let x = f0 / denom;
    let phi = (c * big_w).atan2(k - m * big_w * big_w);
    // homogeneous: e^{-zeta wn t} (A cos wd t + B sin wd t), u(0) = v(0) = 0
    let a = x * phi.sin();
    let up0_dot = x * big_w * (-phi).cos();
    let b = (-up0_dot + zeta * wn * a) / wd;
    x * (big_w * t - phi).sin() + (-zeta * wn * t).exp() * (a * (wd * t).cos() + b * (wd * t).sin())
}

/// Newmark on a damped SDOF under a harmonic force, from rest, against the closed form, and
/// its order of convergence (theory: 2).
pub fn newmark_sdof_forced_vibration() -> Vec<Check> {
    // A wheelset-on-Hertz-spring-like oscillator: 900 kg, 5 % damping, 10 Hz; forced at 7 Hz.
    let (m, k) = (
        900.0,
        900.0 * (2.0 * std::f64::consts::PI * 10.0_f64).powi(2),
    );
    let c = 2.0 * 0.05 * (k * m).sqrt();
    let (f0, big_w) = (1.0e4, 2.0 * std::f64::consts::PI * 7.0);
    let t_end = 0.5;
    let exact = forced_sdof_exact(m, c, k, f0, big_w, t_end);
    let run = |n| newmark_sdof(m, c, k, |t| f0 * (big_w * t).sin(), (0.0, 0.0), t_end, n).0;
    let err = |n| (run(n) - exact).abs();
    let (e1, e2) = (err(1000), err(2000));
    vec![
        Check::relative(
            "newmark_sdof_forced_vibration",
            "u(0.5 s), dt = 2.5e-4 s, vs closed form [m]".into(),
            run(2000),
            exact,
            1e-3,
        ),
        Check::absolute(
            "newmark_sdof_forced_vibration_order",
            format!("observed order, dt = 5e-4 -> 2.5e-4 s (errors {e1:.2e}, {e2:.2e})"),
            order(e1, e2),
            2.0,
            0.05,
        ),
    ]
}

/// A straight rail from `-half_length` to `+half_length` with fasteners every `spacing` m
/// (one of them at 0), healthy, of the paper's rail, on `elements` elements per spacing.
fn test_rail(half_length_m: f64, spacing_m: f64, kf: f64, elements: u32) -> RailBeam {
    let mut sc = Scenario::default();
    sc.track.failed_fasteners.clear();
    sc.track.fastener_spacing_m = spacing_m;
    sc.track.fastener_stiffness_n_per_m = kf;
    sc.track.first_fastener_x_m = 0.0;
    sc.track.x_start_m = -half_length_m;
    sc.track.x_end_m = half_length_m;
    sc.track.elements_per_spacing = elements;
    RailBeam::new(&sc)
}

/// Static deflection under a point load at `x = 0`, m.
fn static_deflection(rail: &RailBeam, load_n: f64, at_m: f64) -> f64 {
    let mut u = vec![0.0; rail.n_dofs()];
    rail.locate(0.0).spread(load_n, &mut u);
    match rail.stiffness.factor() {
        Some(f) => f.solve_in_place(&mut u),
        None => return f64::NAN,
    }
    rail.locate(at_m).interpolate(&u)
}

/// The rail on a dense row of fasteners tends to the Winkler beam: deflection under a point
/// load `P beta / (2 k)`, `beta = (k / (4 E I))^(1/4)`, `k = k_f / l_s` (docs/model.md: 1.3125
/// mm at 68.6 kN). The fastener spacing `s` is refined at constant stiffness per metre.
///
/// Expected order: the discrete springs sample the foundation reaction `k w(x)` as a
/// trapezoidal rule samples an integral. By Euler-Maclaurin the error is
/// `s^2 B2/2! [f'] + s^4 B4/4! [f'''] + ...`; the first term vanishes because the load sits
/// on a spring and the deflection is symmetric about it (`w'(0) = 0`): order 4.
pub fn rail_static_winkler() -> Vec<Check> {
    let d = Scenario::default();
    let t = &d.track;
    let p = 68.6e3;
    let k = t.fastener_stiffness_n_per_m / t.fastener_spacing_m;
    let ei = t.rail_youngs_modulus_pa * t.rail_second_moment_m4;
    let beta = (k / (4.0 * ei)).powf(0.25);
    let exact = p * beta / (2.0 * k);
    let half = 30.0;
    let errs: Vec<(u32, f64, f64)> = [1u32, 2, 4, 8, 16]
        .iter()
        .map(|&m| {
            let s = t.fastener_spacing_m / f64::from(m);
            let rail = test_rail(half, s, t.fastener_stiffness_n_per_m / f64::from(m), 1);
            let w = static_deflection(&rail, p, 0.0);
            (m, w, ((w - exact) / exact).abs())
        })
        .collect();
    let last = errs[errs.len() - 1];
    let prev = errs[errs.len() - 2];
    let monotone = errs.windows(2).all(|w| w[1].2 < w[0].2);
    let list: Vec<String> = errs
        .iter()
        .map(|(m, _, e)| format!("ls/{m}: {e:.1e}"))
        .collect();
    vec![
        Check::relative(
            "rail_static_winkler",
            format!(
                "deflection under 68.6 kN, fasteners every ls/16, vs P beta/(2k) [m] ({})",
                list.join(", ")
            ),
            last.1,
            exact,
            2e-4,
        ),
        Check::absolute(
            "rail_static_winkler_order",
            format!("observed order in the support spacing, ls/8 -> ls/16 (monotone: {monotone})"),
            if monotone {
                order(prev.2, last.2)
            } else {
                f64::NAN
            },
            4.0,
            0.2,
        ),
        Check::relative(
            "rail_static_winkler_reference",
            "P beta/(2k) at 68.6 kN vs docs/model.md's 1.3125 mm [m]".into(),
            exact,
            1.3125e-3,
            5e-4,
        ),
    ]
}

/// Transfer-matrix (shooting) solution of the clamped beam on discrete springs under a point
/// load over the middle spring, by symmetry on the right half: state `(w, w', w'', w''')`
/// carried exactly across each span (the free beam is a cubic), with the jump
/// `EI [w'''] = -k w` at each spring. Independent of the finite elements.
pub fn discrete_beam_transfer_matrix(
    p_n: f64,
    ei: f64,
    kf: f64,
    k_centre: f64,
    spacing_m: f64,
    spans: usize,
    at_span: usize,
) -> f64 {
    let span = |y: [f64; 4]| {
        let s = spacing_m;
        [
            y[0] + y[1] * s + y[2] * s * s / 2.0 + y[3] * s * s * s / 6.0,
            y[1] + y[2] * s + y[3] * s * s / 2.0,
            y[2] + y[3] * s,
            y[3],
        ]
    };
    // Shoot from x = 0+ with (w0, w0'') = given, w' = 0, w''' = (P - k_centre w0) / (2 EI).
    let shoot = |w0: f64, w2: f64, p: f64, upto: usize| {
        let mut y = [w0, 0.0, w2, (p - k_centre * w0) / (2.0 * ei)];
        for i in 1..=upto {
            y = span(y);
            if i < spans {
                y[3] -= kf * y[0] / ei;
            }
        }
        y
    };
    // End conditions w = w' = 0 at x = spans * spacing are linear in (w0, w0'').
    let base = shoot(0.0, 0.0, p_n, spans);
    let ya = shoot(1.0, 0.0, 0.0, spans);
    let yb = shoot(0.0, 1.0, 0.0, spans);
    let det = ya[0] * yb[1] - yb[0] * ya[1];
    let w0 = (-base[0] * yb[1] + yb[0] * base[1]) / det;
    let w2 = (-ya[0] * base[1] + base[0] * ya[1]) / det;
    shoot(w0, w2, p_n, at_span)[0]
}

/// Point load exactly over a fastener of the paper's rail: finite elements (paper mesh and
/// refined) against the transfer-matrix solution of the discretely supported beam.
pub fn rail_static_discrete_support() -> Vec<Check> {
    let d = Scenario::default();
    let t = &d.track;
    let p = 68.6e3;
    let ei = t.rail_youngs_modulus_pa * t.rail_second_moment_m4;
    let spans = 24;
    let half = spans as f64 * t.fastener_spacing_m;
    let mut out = Vec::new();
    for (elements, at_span, name) in [
        (1u32, 0usize, "rail_static_discrete_support_under_load"),
        (1, 1, "rail_static_discrete_support_next_fastener"),
        (4, 0, "rail_static_discrete_support_refined_mesh"),
    ] {
        let reference = discrete_beam_transfer_matrix(
            p,
            ei,
            t.fastener_stiffness_n_per_m,
            t.fastener_stiffness_n_per_m,
            t.fastener_spacing_m,
            spans,
            at_span,
        );
        let rail = test_rail(
            half,
            t.fastener_spacing_m,
            t.fastener_stiffness_n_per_m,
            elements,
        );
        let x = at_span as f64 * t.fastener_spacing_m;
        out.push(Check::relative(
            name,
            format!("deflection at x = {x} m, {elements} element(s) per spacing, vs transfer matrix [m]"),
            static_deflection(&rail, p, x),
            reference,
            1e-8,
        ));
    }
    out
}

/// Element matrices: a rigid translation carries the element's mass `m l` and no strain
/// energy; a rigid rotation has no strain energy either.
pub fn rail_element_rigid_modes() -> Vec<Check> {
    let d = Scenario::default();
    let t = &d.track;
    let l = t.fastener_spacing_m;
    let m = element_mass(t.rail_mass_kg_per_m, l);
    let k = element_stiffness(t.rail_youngs_modulus_pa * t.rail_second_moment_m4, l);
    let quad = |a: &[[f64; 4]; 4], v: [f64; 4]| {
        let mut s = 0.0;
        for i in 0..4 {
            for j in 0..4 {
                s += v[i] * a[i][j] * v[j];
            }
        }
        s
    };
    let translation = [1.0, 0.0, 1.0, 0.0];
    let rotation = [0.0, 1.0, l, 1.0];
    let k_scale = t.rail_youngs_modulus_pa * t.rail_second_moment_m4 / (l * l * l);
    vec![
        Check::relative(
            "rail_element_mass_translation",
            "rigid translation: v^T M_e v vs m_r l [kg]".into(),
            quad(&m, translation),
            t.rail_mass_kg_per_m * l,
            1e-12,
        ),
        Check::absolute(
            "rail_element_stiffness_rigid_modes",
            "rigid modes: (|v^T K_e v| translation + rotation) / (E I / l^3)".into(),
            (quad(&k, translation).abs() + quad(&k, rotation).abs()) / k_scale,
            0.0,
            1e-12,
        ),
    ]
}

/// The vehicle's static wheel loads equal the total weight / 4 (68.60 kN with Table 1).
pub fn vehicle_static_wheel_loads() -> Vec<Check> {
    let d = Scenario::default();
    let v = Vehicle::new(&d.vehicle, d.run.gravity_m_s2);
    let (_, loads) = v.static_equilibrium([0.0; 4]);
    let w4 = d.vehicle.total_mass_kg() * d.run.gravity_m_s2 / 4.0;
    let sim_loads = Simulation::new(&d)
        .map(|s| s.contact_force_n())
        .unwrap_or([f64::NAN; 4]);
    vec![
        Check::relative(
            "vehicle_static_wheel_loads",
            "largest deviation of a static wheel load from W/4 [N]".into(),
            loads.iter().map(|f| (f - w4).abs()).fold(0.0, f64::max) + w4,
            w4,
            1e-12,
        ),
        Check::relative(
            "vehicle_static_wheel_loads_paper",
            "W/4 vs the paper's axle load 68.60 kN [N]".into(),
            w4,
            68.60e3,
            1e-12,
        ),
        Check::relative(
            "coupled_static_contact_forces",
            "largest deviation of a t = 0 contact force from W/4 [N]".into(),
            sim_loads.iter().map(|f| (f - w4).abs()).fold(0.0, f64::max) + w4,
            w4,
            1e-12,
        ),
    ]
}

/// The vehicle's stiffness and damping match the coefficients printed in Eqs. 1-10 (as
/// corrected in docs/model.md) and are symmetric. (The rail's matrices are stored as one
/// symmetric band, so they are symmetric by construction.)
pub fn vehicle_matrices_match_paper() -> Vec<Check> {
    let d = Scenario::default();
    let p = &d.vehicle;
    let veh = Vehicle::new(p, d.run.gravity_m_s2);
    let (lt, lw) = (p.bogie_half_spacing_m, p.axle_half_spacing_m);
    let mut worst: f64 = 0.0;
    for (mat, s, pr) in [
        (
            &veh.stiffness,
            p.secondary_stiffness_n_per_m,
            p.primary_stiffness_n_per_m,
        ),
        (
            &veh.damping,
            p.secondary_damping_n_s_per_m,
            p.primary_damping_n_s_per_m,
        ),
    ] {
        // (row, col, coefficient) read off Eqs. 1-10; every other entry is zero.
        let w = wheel_dof;
        let mut expected = vec![
            (ZV, ZV, 2.0 * s),
            (ZV, ZT1, -s),
            (ZV, ZT2, -s),
            (THV, THV, 2.0 * s * lt * lt),
            (THV, ZT1, -s * lt),
            (THV, ZT2, s * lt),
            (ZT1, ZT1, 2.0 * pr + s),
            (ZT1, ZV, -s),
            (ZT1, THV, -s * lt),
            (ZT1, w(0), -pr),
            (ZT1, w(1), -pr),
            (THT1, THT1, 2.0 * pr * lw * lw),
            (THT1, w(0), -pr * lw),
            (THT1, w(1), pr * lw),
            (ZT2, ZT2, 2.0 * pr + s),
            (ZT2, ZV, -s),
            (ZT2, THV, s * lt),
            (ZT2, w(2), -pr),
            (ZT2, w(3), -pr),
            (THT2, THT2, 2.0 * pr * lw * lw),
            (THT2, w(2), -pr * lw),
            (THT2, w(3), pr * lw),
        ];
        for (wi, t, th, sign) in [
            (0, ZT1, THT1, -1.0),
            (1, ZT1, THT1, 1.0),
            (2, ZT2, THT2, -1.0),
            (3, ZT2, THT2, 1.0),
        ] {
            expected.push((w(wi), w(wi), pr));
            expected.push((w(wi), t, -pr));
            expected.push((w(wi), th, sign * pr * lw));
        }
        let mut e = nalgebra::SMatrix::<f64, 10, 10>::zeros();
        for (i, j, v) in expected {
            e[(i, j)] = v;
        }
        let scale = e.amax();
        worst = worst.max((mat - e).amax() / scale);
        worst = worst.max((mat - mat.transpose()).amax() / scale);
    }
    vec![Check::absolute(
        "vehicle_matrices_match_paper",
        "largest relative deviation of K_V, C_V from Eqs. 1-10, or from symmetry".into(),
        worst,
        0.0,
        1e-15,
    )]
}

/// After the static start the equations of motion give zero acceleration everywhere.
pub fn static_start_zero_acceleration() -> Vec<Check> {
    let d = Scenario::default();
    let (veh, rail) = match Simulation::new(&d) {
        Ok(s) => (
            s.vehicle_acceleration()
                .iter()
                .fold(0.0_f64, |m, a| m.max(a.abs())),
            s.state().rail_a.iter().fold(0.0_f64, |m, a| m.max(a.abs())),
        ),
        Err(_) => (f64::NAN, f64::NAN),
    };
    vec![
        Check::absolute(
            "static_start_vehicle_acceleration",
            "largest |vehicle acceleration| at t = 0, in units of g".into(),
            veh / d.run.gravity_m_s2,
            0.0,
            1e-9,
        ),
        Check::absolute(
            "static_start_rail_acceleration",
            "largest |rail DOF acceleration| at t = 0, in units of g".into(),
            rail / d.run.gravity_m_s2,
            0.0,
            1e-9,
        ),
    ]
}

/// Every check.
pub fn all_checks() -> Vec<Check> {
    let mut v = Vec::new();
    v.extend(newmark_sdof_free_vibration());
    v.extend(newmark_sdof_forced_vibration());
    v.extend(rail_element_rigid_modes());
    v.extend(rail_static_winkler());
    v.extend(rail_static_discrete_support());
    v.extend(vehicle_static_wheel_loads());
    v.extend(vehicle_matrices_match_paper());
    v.extend(static_start_zero_acceleration());
    v.extend(coupled_model_time_step_order());
    v
}

/// The coupled model converges at the order of its integrator: the rail deflection under
/// wheelset 1 at t = 2.4 s of the paper's gamma = 1 run, for dt = 4e-4, 2e-4, 1e-4 s
/// (average-acceleration Newmark: order 2).
pub fn coupled_model_time_step_order() -> Vec<Check> {
    let t_end = 2.4;
    let u_at = |dt: f64| -> f64 {
        let mut sc = Scenario::default();
        sc.run.dt_s = dt;
        let Ok(mut sim) = Simulation::new(&sc) else {
            return f64::NAN;
        };
        for _ in 0..(t_end / dt).round() as usize {
            if sim.step().is_err() {
                return f64::NAN;
            }
        }
        sim.rail_displacement_under_wheels_m()[0]
    };
    let (u1, u2, u3) = (u_at(4e-4), u_at(2e-4), u_at(1e-4));
    let observed = ((u1 - u2) / (u2 - u3)).abs().log2();
    vec![Check::absolute(
        "coupled_model_time_step_order",
        format!(
            "observed order of the rail deflection under wheelset 1 at t = 2.4 s, dt = 4e-4, 2e-4, 1e-4 s (differences {:.2e}, {:.2e} m)",
            (u1 - u2).abs(),
            (u2 - u3).abs()
        ),
        observed,
        2.0,
        0.15,
    )]
}
