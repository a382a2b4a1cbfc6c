//! The track options: the Timoshenko rail (the interdependent-interpolation element of
//! Friedman & Kosmatka 1993) and rail pads of finite length.
//!
//! Element checks: at `phi = 0` the element is the Hermite element; rigid-body modes carry
//! no strain energy and the kinetic energy of a rigid translation and a rigid rotation are
//! `m l` and `m l^3 / 12 + rho I l`; the shape functions solve the homogeneous Timoshenko
//! equations, and the stiffness and mass matrices are the energy integrals of them.
//! Closed forms: a clamped-clamped shear-flexible beam under a central load (the element is
//! nodally exact); the pinned-pinned frequency of the rail between fasteners (a Timoshenko
//! simply supported span); the Winkler beam for pads that cover the whole spacing.
//! The convergence table of docs/model.md is printed by `convergence_table` (ignored):
//! `cargo test --release -p railtwin-model --test timoshenko_rail -- --ignored --nocapture`.

use nalgebra::{DMatrix, SymmetricEigen};
use railtwin_model::rail::{
    element_mass, element_stiffness, hermite, timoshenko_element_mass,
    timoshenko_element_stiffness, timoshenko_rotation_shape, timoshenko_shape, RailBeam,
};
use railtwin_model::{FailedFastener, RailBeamTheory, Scenario, Sensitivities, Simulation};

/// The paper's rail (Table 2) with the Timoshenko defaults of the scenario.
struct RailData {
    ei: f64,
    m: f64,
    kga: f64,
    rho_i: f64,
    kf: f64,
    ls: f64,
}

fn rail_data() -> RailData {
    let t = Scenario::default().track;
    RailData {
        ei: t.rail_youngs_modulus_pa * t.rail_second_moment_m4,
        m: t.rail_mass_kg_per_m,
        kga: t.rail_shear_coefficient * t.rail_shear_modulus_pa * t.rail_area_m2,
        rho_i: t.rail_mass_kg_per_m * t.rail_second_moment_m4 / t.rail_area_m2,
        kf: t.fastener_stiffness_n_per_m,
        ls: t.fastener_spacing_m,
    }
}

/// `[1.2e-3, ...]`.
fn sci(v: &[f64]) -> String {
    let items: Vec<String> = v.iter().map(|e| format!("{e:.1e}")).collect();
    format!("[{}]", items.join(", "))
}

fn max_abs(a: &[[f64; 4]; 4]) -> f64 {
    a.iter().flatten().fold(0.0f64, |s, v| s.max(v.abs()))
}

fn mat_vec(a: &[[f64; 4]; 4], x: [f64; 4]) -> [f64; 4] {
    std::array::from_fn(|i| (0..4).map(|j| a[i][j] * x[j]).sum())
}

fn quad(a: &[[f64; 4]; 4], x: [f64; 4]) -> f64 {
    let y = mat_vec(a, x);
    (0..4).map(|i| x[i] * y[i]).sum()
}

#[test]
fn phi_zero_is_the_hermite_element() {
    let d = rail_data();
    for l in [0.625, 0.3125, 0.078125, 1.7] {
        let (k0, k) = (
            element_stiffness(d.ei, l),
            timoshenko_element_stiffness(d.ei, l, 0.0),
        );
        let (m0, m) = (
            element_mass(d.m, l),
            timoshenko_element_mass(d.m, 0.0, l, 0.0),
        );
        for i in 0..4 {
            for j in 0..4 {
                assert!(
                    (k[i][j] - k0[i][j]).abs() <= 1e-15 * max_abs(&k0),
                    "K[{i}][{j}] at l = {l}: {} vs {}",
                    k[i][j],
                    k0[i][j]
                );
                assert!(
                    (m[i][j] - m0[i][j]).abs() <= 1e-15 * max_abs(&m0),
                    "M[{i}][{j}] at l = {l}: {} vs {}",
                    m[i][j],
                    m0[i][j]
                );
            }
        }
        for s in 0..=20 {
            let xi = l * f64::from(s) / 20.0;
            let (h, n) = (hermite(xi, l), timoshenko_shape(xi, l, 0.0));
            for k in 0..4 {
                assert!(
                    (h[k] - n[k]).abs() <= 1e-15 * l.max(1.0),
                    "N{k} at xi = {xi}"
                );
            }
        }
    }
}

#[test]
fn element_is_symmetric_and_rigid_modes_are_free_of_strain() {
    let d = rail_data();
    for l in [0.625, 0.15625, 0.078125] {
        let phi = 12.0 * d.ei / (d.kga * l * l);
        let k = timoshenko_element_stiffness(d.ei, l, phi);
        let m = timoshenko_element_mass(d.m, d.rho_i, l, phi);
        for i in 0..4 {
            for j in 0..4 {
                assert_eq!(k[i][j], k[j][i], "K symmetric");
                assert_eq!(m[i][j], m[j][i], "M symmetric");
            }
        }
        // Rigid translation (w = 1, th = 0) and rigid rotation about the element's middle
        // (w = x - l/2, th = 1): K q = 0.
        let translation = [1.0, 0.0, 1.0, 0.0];
        let rotation = [-0.5 * l, 1.0, 0.5 * l, 1.0];
        for q in [translation, rotation] {
            let f = mat_vec(&k, q);
            let scale = max_abs(&k) * l;
            for v in f {
                assert!(
                    v.abs() <= 1e-13 * scale,
                    "rigid mode force {v} at l = {l}, phi = {phi}"
                );
            }
        }
        // Kinetic energy of the rigid modes: m l and m l^3 / 12 + rho I l.
        let t = quad(&m, translation);
        assert!(
            (t - d.m * l).abs() <= 1e-13 * d.m * l,
            "translation mass {t}"
        );
        let r = quad(&m, rotation);
        let r_exact = d.m * l * l * l / 12.0 + d.rho_i * l;
        assert!(
            (r - r_exact).abs() <= 1e-13 * r_exact,
            "rotation inertia {r} vs {r_exact}"
        );
        // The stiffness is positive semi-definite with exactly two zero modes: a bending mode
        // (th1 = -th2 = 1, w = 0) has positive energy.
        assert!(quad(&k, [0.0, 1.0, 0.0, -1.0]) > 0.0);
    }
}

/// `d/dx` of a polynomial of degree <= 3 by a central difference and its Richardson step
/// (exact to rounding for cubics: the error term is `h^4 f^(5)`).
fn deriv(f: impl Fn(f64) -> f64, x: f64, h: f64) -> f64 {
    let d1 = (f(x + h) - f(x - h)) / (2.0 * h);
    let d2 = (f(x + 2.0 * h) - f(x - 2.0 * h)) / (4.0 * h);
    (4.0 * d1 - d2) / 3.0
}

#[test]
fn shape_functions_solve_the_timoshenko_equations_and_give_the_element_matrices() {
    let d = rail_data();
    let l = 0.3125;
    let phi = 12.0 * d.ei / (d.kga * l * l);
    let h = 1e-3 * l;
    let w = |k: usize| move |x: f64| timoshenko_shape(x, l, phi)[k];
    let th = |k: usize| move |x: f64| timoshenko_rotation_shape(x, l, phi)[k];
    // Nodal values: the shape functions interpolate the DOFs.
    let (w0, w1, t0, t1) = (
        timoshenko_shape(0.0, l, phi),
        timoshenko_shape(l, l, phi),
        timoshenko_rotation_shape(0.0, l, phi),
        timoshenko_rotation_shape(l, l, phi),
    );
    let e = |k: usize| -> [f64; 4] { std::array::from_fn(|i| f64::from(u8::from(i == k))) };
    for i in 0..4 {
        assert!((w0[i] - e(0)[i]).abs() < 1e-15 && (w1[i] - e(2)[i]).abs() < 1e-15);
        assert!((t0[i] - e(1)[i]).abs() < 1e-14 && (t1[i] - e(3)[i]).abs() < 1e-14);
    }
    for k in 0..4 {
        for s in 1..10 {
            let x = l * f64::from(s) / 10.0;
            // kappa G A (w'' - th') = 0 and E I th'' + kappa G A (w' - th) = 0
            let dw = |x: f64| deriv(w(k), x, h);
            let dth = |x: f64| deriv(th(k), x, h);
            let shear = deriv(dw, x, h) - dth(x);
            let moment = d.ei * deriv(dth, x, h) + d.kga * (dw(x) - th(k)(x));
            let scale_w = if k % 2 == 0 { 1.0 / (l * l) } else { 1.0 / l };
            assert!(
                shear.abs() <= 1e-6 * scale_w,
                "N{k}: w'' - th' = {shear} at {x}"
            );
            assert!(
                moment.abs() <= 1e-6 * d.ei * scale_w,
                "N{k}: EI th'' + kGA (w' - th) = {moment} at {x}"
            );
        }
    }
    // K = int EI th'^T th' + kGA (w' - th)^T (w' - th), M = int m w^T w + rho I th^T th,
    // by a 6-point Gauss rule on the cubic shape functions (exact for the mass; the
    // derivatives by differences, good to ~1e-9).
    let gauss6: [(f64, f64); 6] = [
        (-0.932_469_514_203_152, 0.171_324_492_379_170_35),
        (-0.661_209_386_466_264_5, 0.360_761_573_048_138_6),
        (-0.238_619_186_083_196_9, 0.467_913_934_572_691_04),
        (0.238_619_186_083_196_9, 0.467_913_934_572_691_04),
        (0.661_209_386_466_264_5, 0.360_761_573_048_138_6),
        (0.932_469_514_203_152, 0.171_324_492_379_170_35),
    ];
    let mut kq = [[0.0; 4]; 4];
    let mut mq = [[0.0; 4]; 4];
    for (g, wg) in gauss6 {
        let x = 0.5 * l * (1.0 + g);
        let wt = 0.5 * l * wg;
        let n = timoshenko_shape(x, l, phi);
        let r = timoshenko_rotation_shape(x, l, phi);
        let dn: [f64; 4] = std::array::from_fn(|k| deriv(w(k), x, h));
        let dr: [f64; 4] = std::array::from_fn(|k| deriv(th(k), x, h));
        for i in 0..4 {
            for j in 0..4 {
                kq[i][j] += wt * (d.ei * dr[i] * dr[j] + d.kga * (dn[i] - r[i]) * (dn[j] - r[j]));
                mq[i][j] += wt * (d.m * n[i] * n[j] + d.rho_i * r[i] * r[j]);
            }
        }
    }
    let k = timoshenko_element_stiffness(d.ei, l, phi);
    let m = timoshenko_element_mass(d.m, d.rho_i, l, phi);
    for i in 0..4 {
        for j in 0..4 {
            assert!(
                (kq[i][j] - k[i][j]).abs() <= 1e-7 * max_abs(&k),
                "K[{i}][{j}]: energy {} vs element {}",
                kq[i][j],
                k[i][j]
            );
            assert!(
                (mq[i][j] - m[i][j]).abs() <= 1e-13 * max_abs(&m),
                "M[{i}][{j}]: energy {} vs element {}",
                mq[i][j],
                m[i][j]
            );
        }
    }
}

/// A straight rail from `-half` to `+half` with fasteners every `spacing` m (one at 0,
/// stiffness `kf`), healthy, of the paper's rail, `elements` elements per spacing.
fn rail_scenario(half_m: f64, spacing_m: f64, kf: f64, elements: u32) -> Scenario {
    let mut sc = Scenario::default();
    sc.track.failed_fasteners.clear();
    sc.track.fastener_spacing_m = spacing_m;
    sc.track.fastener_stiffness_n_per_m = kf;
    sc.track.first_fastener_x_m = 0.0;
    sc.track.x_start_m = -half_m;
    sc.track.x_end_m = half_m;
    sc.track.elements_per_spacing = elements;
    sc.run.distance_m = 1.0;
    sc
}

/// Static deflection at `at_m` under a point load `load_n` at `x = 0`, m.
fn static_deflection(rail: &RailBeam, load_n: f64, at_m: f64) -> f64 {
    let mut u = vec![0.0; rail.n_dofs()];
    rail.locate(0.0).spread(load_n, &mut u);
    rail.static_factor().unwrap().solve_in_place(&mut u);
    rail.locate(at_m).interpolate(&u)
}

/// Clamped-clamped shear-flexible beam of span L under a central load P: for `0 <= x <= L/2`,
/// `w(x) = P x^2 (3 L - 4 x) / (48 E I) + P x / (2 kappa G A)`; at the middle
/// `P L^3 / (192 E I) + P L / (4 kappa G A)`. The element is exact at the nodes.
#[test]
fn clamped_beam_under_a_central_load_matches_the_closed_form() {
    let d = rail_data();
    let (span, p) = (1.25, 68.6e3);
    for elements in [2u32, 4, 6, 10] {
        for theory in [RailBeamTheory::EulerBernoulli, RailBeamTheory::Timoshenko] {
            let mut sc = rail_scenario(0.5 * span, span / f64::from(elements), 0.0, 1);
            sc.track.rail_beam = theory;
            let rail = RailBeam::new(&sc);
            let shear = if theory == RailBeamTheory::Timoshenko {
                1.0 / d.kga
            } else {
                0.0
            };
            let mut worst = 0.0f64;
            for node in 1..elements {
                let x = span * f64::from(node) / f64::from(elements);
                let s = x.min(span - x);
                let exact =
                    p * s * s * (3.0 * span - 4.0 * s) / (48.0 * d.ei) + p * s * shear / 2.0;
                let w = static_deflection(&rail, p, x - 0.5 * span);
                worst = worst.max(((w - exact) / exact).abs());
            }
            let mid = static_deflection(&rail, p, 0.0);
            let exact_mid = p * span.powi(3) / (192.0 * d.ei) + p * span * shear / 4.0;
            eprintln!(
                "{theory:?}, {elements} elements: mid {mid:.9e} m vs {exact_mid:.9e} m, worst node error {worst:.1e}"
            );
            assert!(worst <= 1e-11, "{theory:?}, {elements} elements: {worst:e}");
        }
    }
    // The shear part is large on this short span: the Timoshenko beam is 84 % more flexible.
    let ratio = 1.0 + (span / (4.0 * d.kga)) / (span.powi(3) / (192.0 * d.ei));
    assert!(ratio > 1.5, "shear share {ratio}");
}

/// The free vibration of a periodic cell (one fastener spacing, `n` elements, a point fastener
/// at its first node) with the Bloch factor `lambda = +1` (periodic) or `-1` (anti-periodic):
/// `(frequencies in Hz, the displacement at the fastener of each mode relative to the mode's
/// largest displacement)`, lowest first.
fn cell_modes(theory: RailBeamTheory, n: usize, lambda: f64, kf: f64) -> Vec<(f64, f64)> {
    let d = rail_data();
    let l = d.ls / n as f64;
    let (k_e, m_e) = match theory {
        RailBeamTheory::EulerBernoulli => (element_stiffness(d.ei, l), element_mass(d.m, l)),
        RailBeamTheory::Timoshenko => {
            let phi = 12.0 * d.ei / (d.kga * l * l);
            (
                timoshenko_element_stiffness(d.ei, l, phi),
                timoshenko_element_mass(d.m, d.rho_i, l, phi),
            )
        }
    };
    // Nodes 0 .. n; node n is lambda times node 0.
    let full = 2 * (n + 1);
    let mut kk = DMatrix::<f64>::zeros(full, full);
    let mut mm = DMatrix::<f64>::zeros(full, full);
    for e in 0..n {
        for a in 0..4 {
            for b in 0..4 {
                kk[(2 * e + a, 2 * e + b)] += k_e[a][b];
                mm[(2 * e + a, 2 * e + b)] += m_e[a][b];
            }
        }
    }
    kk[(0, 0)] += kf;
    let mut t = DMatrix::<f64>::zeros(full, 2 * n);
    for i in 0..2 * n {
        t[(i, i)] = 1.0;
    }
    t[(2 * n, 0)] = lambda;
    t[(2 * n + 1, 1)] = lambda;
    let kr = t.transpose() * kk * &t;
    let mr = t.transpose() * mm * &t;
    let chol = mr.cholesky().expect("mass positive definite");
    let linv = chol.l().try_inverse().unwrap();
    let a = &linv * kr * linv.transpose();
    let a = (&a + a.transpose()) * 0.5;
    let eig = SymmetricEigen::new(a);
    let vecs = linv.transpose() * eig.eigenvectors;
    let mut modes: Vec<(f64, f64)> = (0..2 * n)
        .map(|c| {
            let u_max = (0..n).fold(0.0f64, |s, i| s.max(vecs[(2 * i, c)].abs()));
            let u_rel = if u_max > 0.0 {
                vecs[(0, c)].abs() / u_max
            } else {
                0.0
            };
            (
                eig.eigenvalues[c].max(0.0).sqrt() / (2.0 * std::f64::consts::PI),
                u_rel,
            )
        })
        .collect();
    modes.sort_by(|a, b| a.0.total_cmp(&b.0));
    modes
}

/// The pinned-pinned mode of the anti-periodic cell: its lowest mode with no displacement at
/// the fastener (a sine of half-wavelength `l_s`), Hz.
fn pinned_pinned_hz(theory: RailBeamTheory, n: usize) -> f64 {
    let d = rail_data();
    cell_modes(theory, n, -1.0, d.kf)
        .into_iter()
        .find(|m| m.1 < 1e-6)
        .expect("a mode with a node at the fastener")
        .0
}

/// A simply supported span `l_s`, first mode `k = pi / l_s`: Euler-Bernoulli `w^2 = E I k^4 /
/// m`; Timoshenko the lower root of `m J w^4 - (kGA k^2 J + m E I k^2 + m kGA) w^2 + kGA E I
/// k^4 = 0` (`J = rho I`), Hz.
fn pinned_pinned_closed_form_hz(theory: RailBeamTheory) -> f64 {
    let d = rail_data();
    let k = std::f64::consts::PI / d.ls;
    let w2 = match theory {
        RailBeamTheory::EulerBernoulli => d.ei * k.powi(4) / d.m,
        RailBeamTheory::Timoshenko => {
            let a = d.m * d.rho_i;
            let b = d.kga * k * k * d.rho_i + d.m * d.ei * k * k + d.m * d.kga;
            let c = d.kga * d.ei * k.powi(4);
            2.0 * c / (b + (b * b - 4.0 * a * c).sqrt())
        }
    };
    w2.sqrt() / (2.0 * std::f64::consts::PI)
}

#[test]
fn pinned_pinned_frequency_converges_to_the_closed_form() {
    for theory in [RailBeamTheory::EulerBernoulli, RailBeamTheory::Timoshenko] {
        let exact = pinned_pinned_closed_form_hz(theory);
        let errs: Vec<f64> = [1usize, 2, 4, 8]
            .iter()
            .map(|&n| (pinned_pinned_hz(theory, n) - exact).abs() / exact)
            .collect();
        eprintln!(
            "{theory:?}: pinned-pinned {exact:.2} Hz, errors {}",
            sci(&errs)
        );
        // Hermite: error ~ h^4 (ratio 16 per halving). The Timoshenko element: ~ h^2 (ratio
        // 4): phi = 12 E I / (kappa G A l^2) grows as the elements shrink below the rail's
        // depth, and its interpolation tends to a quadratic w with a linear th (the shear
        // strain is then resolved one order lower).
        let (order, tol) = match theory {
            RailBeamTheory::EulerBernoulli => (4.0, 1e-4),
            RailBeamTheory::Timoshenko => (2.0, 3e-3),
        };
        for w in errs.windows(2).skip(1) {
            let p = (w[0] / w[1]).log2();
            assert!(
                (p - order).abs() < 0.2,
                "{theory:?}: order {p} from {errs:?}"
            );
        }
        assert!(errs[3] < tol, "{theory:?}: {errs:?}");
    }
    // Shear and rotary inertia lower the pinned-pinned frequency (about 1.1 kHz for a 0.625 m
    // span) by several per cent; the closed forms say by how much, and the elements agree.
    let (eb, ti) = (
        pinned_pinned_closed_form_hz(RailBeamTheory::EulerBernoulli),
        pinned_pinned_closed_form_hz(RailBeamTheory::Timoshenko),
    );
    // The Timoshenko elements extrapolated from 4 and 8 per spacing (order 2).
    let (t4, t8) = (
        pinned_pinned_hz(RailBeamTheory::Timoshenko, 4),
        pinned_pinned_hz(RailBeamTheory::Timoshenko, 8),
    );
    let fe = (4.0 * t8 - t4) / 3.0 / pinned_pinned_hz(RailBeamTheory::EulerBernoulli, 8);
    assert!(ti < 0.8 * eb, "Timoshenko {ti} vs Euler-Bernoulli {eb}");
    assert!(
        (fe - ti / eb).abs() < 1e-4,
        "FE ratio {fe} vs closed form {}",
        ti / eb
    );
}

#[test]
fn low_frequencies_and_static_deflection_barely_feel_shear() {
    // The rail bouncing on its fasteners (periodic cell, ~ sqrt(kf / (m ls)) / 2 pi) and the
    // static deflection under a wheel: shear changes them by well under 1 %.
    let d = rail_data();
    let bounce = |t| cell_modes(t, 8, 1.0, d.kf)[0].0;
    // (On a continuous support the bounce is a rigid translation and feels no shear at
    // all; between discrete fasteners the rail bends a little.)
    let (eb, ti) = (
        bounce(RailBeamTheory::EulerBernoulli),
        bounce(RailBeamTheory::Timoshenko),
    );
    assert!(ti < eb && (eb - ti) / eb < 5e-3, "bounce {eb} vs {ti} Hz");
}

/// Timoshenko beam on a uniform Winkler foundation `k` under a point load `P` at 0 (no
/// inertia): away from the load `E I w'''' - (E I k / kGA) w'' + k w = 0`, so for `x > 0`
/// `w = Re(C e^{r x})`, `r = -a + i b`, `a^2 = beta^2 + alpha / 4`, `b^2 = beta^2 - alpha / 4`,
/// `alpha = k / kGA`, `beta^4 = k / (4 E I)`. At `0+`: the shear force carries half the load,
/// `kGA (w' - th) = -P / 2`, and `th = 0` by symmetry, with `th = w' + (E I / kGA) (w''' -
/// alpha w')`: two real conditions on `C`. Returns `w(0)`, m. (`kGA -> inf` gives `P beta /
/// (2 k)`.)
fn timoshenko_winkler_deflection(p: f64, k: f64, ei: f64, kga: f64) -> f64 {
    let alpha = k / kga;
    let beta2 = (k / (4.0 * ei)).sqrt();
    let (a, b) = ((beta2 + alpha / 4.0).sqrt(), (beta2 - alpha / 4.0).sqrt());
    // r = -a + i b; r^3 = (-a)^3 + 3 (-a)^2 (i b) + 3 (-a) (i b)^2 + (i b)^3
    let (r1re, r1im) = (-a, b);
    let (r3re, r3im) = (-a * a * a + 3.0 * a * b * b, 3.0 * a * a * b - b * b * b);
    // C = c1 - i c2: Re(C r^n) = c1 Re(r^n) + c2 Im(r^n)
    // (i)  w'(0) = -P / (2 kGA)
    // (ii) th(0) = 0: (1 - E I alpha / kGA) w'(0) + (E I / kGA) w'''(0) = 0
    let g = ei / kga;
    let rhs1 = -p / (2.0 * kga);
    let (m11, m12) = (r1re, r1im);
    let (m21, m22) = (
        (1.0 - g * alpha) * r1re + g * r3re,
        (1.0 - g * alpha) * r1im + g * r3im,
    );
    let det = m11 * m22 - m12 * m21;
    (rhs1 * m22) / det
}

/// Pads as long as the spacing under a Timoshenko rail: the uniform Winkler foundation of a
/// shear-flexible beam. The mesh converges to the closed form, and the shear share of the
/// deflection under the load (4.0 %) is the closed form's.
#[test]
fn timoshenko_rail_on_a_uniform_foundation_matches_the_closed_form() {
    let d = rail_data();
    let (p, k) = (68.6e3, d.kf / d.ls);
    let exact = timoshenko_winkler_deflection(p, k, d.ei, d.kga);
    let exact_eb = p * (k / (4.0 * d.ei)).powf(0.25) / (2.0 * k);
    // the closed form tends to the Euler-Bernoulli one as kGA grows
    let stiff = timoshenko_winkler_deflection(p, k, d.ei, 1e6 * d.kga);
    assert!(
        (stiff - exact_eb).abs() < 1e-5 * exact_eb,
        "{stiff} vs {exact_eb}"
    );
    let fe = |n: u32, t: RailBeamTheory| {
        let mut sc = rail_scenario(30.0, d.ls, d.kf, n);
        sc.track.rail_beam = t;
        sc.track.pad_length_m = d.ls;
        sc.validate().unwrap();
        static_deflection(&RailBeam::new(&sc), p, 0.0)
    };
    let errs: Vec<f64> = [1u32, 2, 4, 8, 16]
        .iter()
        .map(|&n| ((fe(n, RailBeamTheory::Timoshenko) - exact) / exact).abs())
        .collect();
    eprintln!(
        "Timoshenko-Winkler {exact:.7e} m (Euler-Bernoulli {exact_eb:.7e} m, +{:.2} %): errors {}",
        100.0 * (exact / exact_eb - 1.0),
        sci(&errs)
    );
    // Order 2: the element is exact for nodal loads only; under a distributed foundation
    // its interpolation (tending to a quadratic w as phi grows) is one order down on
    // Hermite's 4.
    for w in errs.windows(2).skip(1) {
        let p = (w[0] / w[1]).log2();
        assert!((p - 2.0).abs() < 0.2, "order {p} from {errs:?}");
    }
    assert!(errs[4] < 2e-5, "{errs:?}");
    // Extrapolated (order 2) from l_s / 8 and l_s / 16: the shear share of the closed form.
    let t = (4.0 * fe(16, RailBeamTheory::Timoshenko) - fe(8, RailBeamTheory::Timoshenko)) / 3.0;
    assert!(
        ((t - exact) / exact).abs() < 1e-6,
        "extrapolated {t} vs {exact}"
    );
    let ratio = t / fe(16, RailBeamTheory::EulerBernoulli);
    assert!(
        (ratio - exact / exact_eb).abs() < 1e-6,
        "shear share {ratio} vs {}",
        exact / exact_eb
    );
}

#[test]
fn each_pad_carries_its_fastener_stiffness() {
    for theory in [RailBeamTheory::EulerBernoulli, RailBeamTheory::Timoshenko] {
        for (n, a) in [(1u32, 0.156), (2, 0.156), (3, 0.3), (4, 0.625), (8, 0.2)] {
            let mut sc = Scenario::default();
            sc.track.rail_beam = theory;
            sc.track.elements_per_spacing = n;
            sc.track.pad_length_m = a;
            sc.track.failed_fasteners = vec![FailedFastener {
                x_m: 65.2,
                gamma: 0.3,
            }];
            sc.validate().unwrap();
            let rail = RailBeam::new(&sc);
            let u_dof = |i: usize| i.is_multiple_of(2);
            let mut checked = 0;
            for f in &rail.fasteners {
                let x0 = f.x_m - 0.5 * a;
                let x1 = f.x_m + 0.5 * a;
                // pads whose elements have no clamped node: a rigid translation is possible
                let le = rail.element_length_m;
                if x0 < rail.x_start_m + 1.01 * le || x1 > rail.x_end_m - 1.01 * le {
                    continue;
                }
                let total: f64 = rail
                    .support_pattern(f.x_m)
                    .iter()
                    .filter(|(i, j, _)| u_dof(*i) && u_dof(*j))
                    .map(|&(i, j, w)| if i == j { w } else { 2.0 * w })
                    .sum();
                assert!(
                    (total * f.stiffness_n_per_m - f.stiffness_n_per_m).abs()
                        <= 1e-14 * f.stiffness_n_per_m,
                    "pad at {}: {total}",
                    f.x_m
                );
                checked += 1;
            }
            assert!(checked > 200);
        }
    }
}

/// The assembled foundation: over a rigid translation of the whole rail, `r^T (K - K_0) r`
/// is the sum of `(1 - gamma) k_f` of all pads, the failed one included. The rail ends half
/// a spacing beyond the outer fasteners, and the pads stay clear of the clamped end
/// elements (n >= 4, a <= l_s / 2), whose clamped node carries no DOF.
#[test]
fn the_assembled_pads_carry_the_fastener_stiffness() {
    let d = rail_data();
    for theory in [RailBeamTheory::EulerBernoulli, RailBeamTheory::Timoshenko] {
        for (n, a) in [(4u32, 0.156), (4, 0.3), (8, 0.2), (16, 0.3125)] {
            let mut sc = rail_scenario(30.3125, d.ls, d.kf, n);
            sc.track.rail_beam = theory;
            sc.track.pad_length_m = a;
            sc.track.failed_fasteners = vec![FailedFastener {
                x_m: 0.0,
                gamma: 0.3,
            }];
            sc.validate().unwrap();
            let rail = RailBeam::new(&sc);
            let mut bare = sc.clone();
            bare.track.fastener_stiffness_n_per_m = 0.0;
            let k0 = RailBeam::new(&bare).stiffness;
            let r: Vec<f64> = (0..rail.n_dofs())
                .map(|i| f64::from(u8::from(i % 2 == 0)))
                .collect();
            let (mut kr, mut k0r) = (vec![0.0; r.len()], vec![0.0; r.len()]);
            rail.stiffness.mul_vec(&r, &mut kr);
            k0.mul_vec(&r, &mut k0r);
            let total: f64 = (0..r.len()).map(|i| r[i] * (kr[i] - k0r[i])).sum();
            let expect: f64 = rail.fasteners.iter().map(|f| f.stiffness_n_per_m).sum();
            assert_eq!(rail.fasteners.len(), 97);
            assert!(
                (expect - 96.7 * d.kf).abs() < 1e-6 * d.kf,
                "96 healthy and one at gamma 0.3"
            );
            // (K - K_0 cancels the bending stiffness, up to 1e12 N/m per entry at l_s / 16:
            // its rounding, not the pads', sets the tolerance: 1e-15 of its entries' sum)
            let bending: f64 = k0.lower.iter().flatten().map(|v| v.abs()).sum();
            assert!(
                (total - expect).abs() <= 1e-15 * bending + 1e-13 * expect,
                "{theory:?}, n = {n}, a = {a}: {total} vs {expect}"
            );
        }
    }
}

/// A pad of vanishing length is the point spring: the assembled stiffness of a 1 um pad
/// differs from the point fastener's by `O(a^2 / l^2)` of `k_f`.
#[test]
fn a_short_pad_is_the_point_spring() {
    for theory in [RailBeamTheory::EulerBernoulli, RailBeamTheory::Timoshenko] {
        for n in [1u32, 2, 4] {
            let mut sc = Scenario::default();
            sc.track.rail_beam = theory;
            sc.track.elements_per_spacing = n;
            let point = RailBeam::new(&sc);
            sc.track.pad_length_m = 1e-6;
            let pad = RailBeam::new(&sc);
            let kf = sc.track.fastener_stiffness_n_per_m;
            let mut worst = 0.0f64;
            for (a, b) in point.stiffness.lower.iter().zip(&pad.stiffness.lower) {
                for k in 0..4 {
                    worst = worst.max((a[k] - b[k]).abs() / kf);
                }
            }
            let damping = pad.pad_damping.as_ref().unwrap();
            let cf = sc.track.fastener_damping_n_s_per_m;
            for (i, row) in damping.lower.iter().enumerate() {
                worst = worst.max((row[0] - point.damping_diag[i]).abs() / cf);
                for v in &row[1..] {
                    worst = worst.max(v.abs() / cf);
                }
            }
            // Hermite: the pad's moments about the node cancel, O((a / l)^2). The Timoshenko
            // displacement functions have a slope at the node (the shear strain jumps
            // there: `N1 ~ 1 - phi / (1 + phi) xi / l`), so the limit is O(a / l).
            let tol = match theory {
                RailBeamTheory::EulerBernoulli => 1e-9,
                RailBeamTheory::Timoshenko => 1e-6 / pad.element_length_m,
            };
            assert!(worst < tol, "{theory:?}, n = {n}: {worst:e}");
        }
    }
}

/// Pads as long as the spacing make a uniform Winkler foundation `k = k_f / l_s`: the
/// deflection under a point load tends to `P beta / (2 k)`, `beta = (k / (4 E I))^(1/4)`
/// (1.3125 mm at 68.6 kN, docs/model.md), with the mesh.
#[test]
fn pads_covering_the_spacing_are_the_winkler_beam() {
    let d = rail_data();
    let p = 68.6e3;
    let k = d.kf / d.ls;
    let beta = (k / (4.0 * d.ei)).powf(0.25);
    let exact = p * beta / (2.0 * k);
    let errs: Vec<f64> = [1u32, 2, 4, 8, 16]
        .iter()
        .map(|&n| {
            let mut sc = rail_scenario(30.0, d.ls, d.kf, n);
            sc.track.pad_length_m = d.ls;
            sc.validate().unwrap();
            let w = static_deflection(&RailBeam::new(&sc), p, 0.0);
            ((w - exact) / exact).abs()
        })
        .collect();
    eprintln!("Winkler beam {exact:.6e} m: errors {}", sci(&errs));
    assert!(errs.windows(2).all(|w| w[1] < w[0]), "{errs:?}");
    assert!(errs[4] < 1e-7, "{errs:?}");
}

/// Static deflection under a wheel load at a fastener and at the middle of a spacing, for the
/// mesh `n` elements per spacing, m.
fn paper_static(theory: RailBeamTheory, n: u32, pad_m: f64) -> (f64, f64) {
    let d = rail_data();
    let mut sc = rail_scenario(30.0, d.ls, d.kf, n);
    sc.track.rail_beam = theory;
    sc.track.pad_length_m = pad_m;
    sc.validate().unwrap();
    let rail = RailBeam::new(&sc);
    let at = |x: f64| {
        let mut u = vec![0.0; rail.n_dofs()];
        rail.locate(x).spread(68.6e3, &mut u);
        rail.static_factor().unwrap().solve_in_place(&mut u);
        rail.locate(x).interpolate(&u)
    };
    (at(0.0), at(0.5 * d.ls))
}

#[test]
fn static_deflection_on_pads_converges_with_the_mesh() {
    for theory in [RailBeamTheory::EulerBernoulli, RailBeamTheory::Timoshenko] {
        let w: Vec<(f64, f64)> = [2u32, 4, 8, 16, 32]
            .iter()
            .map(|&n| paper_static(theory, n, 0.156))
            .collect();
        let best = w[4];
        let errs: Vec<f64> = w[..4]
            .iter()
            .map(|v| {
                ((v.0 - best.0) / best.0)
                    .abs()
                    .max(((v.1 - best.1) / best.1).abs())
            })
            .collect();
        eprintln!(
            "{theory:?}, 0.156 m pads: {w:?}, differences to ls/32 {}",
            sci(&errs)
        );
        assert!(errs.windows(2).all(|e| e[1] < e[0]), "{theory:?}: {errs:?}");
        // (Hermite ~ h^4; the Timoshenko element on a distributed foundation ~ h^2, see
        // `timoshenko_rail_on_a_uniform_foundation_matches_the_closed_form`)
        let tol = match theory {
            RailBeamTheory::EulerBernoulli => 1e-5,
            RailBeamTheory::Timoshenko => 1e-4,
        };
        assert!(errs[3] < tol, "{theory:?}: {errs:?}");
        // A pad moves the support away from a load over the fastener and towards a load
        // between fasteners: more deflection at the fastener, less at mid-span than on
        // point fasteners.
        let point = paper_static(theory, 16, 0.0);
        assert!(
            best.0 > point.0 && best.1 < point.1,
            "{best:?} vs {point:?}"
        );
    }
}

/// The scenario keys: ranges, and the defaults are the paper's model.
#[test]
fn track_options_are_validated() {
    let d = Scenario::default();
    assert_eq!(d.track.rail_beam, RailBeamTheory::EulerBernoulli);
    assert_eq!(d.track.pad_length_m, 0.0);
    let bad = |f: &dyn Fn(&mut Scenario), key: &str| {
        let mut sc = Scenario::default();
        f(&mut sc);
        let e = sc.validate().unwrap_err().to_string();
        assert!(e.contains(key), "{e}");
    };
    bad(
        &|s| s.track.rail_shear_coefficient = 0.0,
        "track.rail_shear_coefficient",
    );
    bad(
        &|s| s.track.rail_shear_coefficient = f64::NAN,
        "track.rail_shear_coefficient",
    );
    bad(&|s| s.track.rail_area_m2 = 1.0, "track.rail_area_m2");
    bad(
        &|s| {
            s.track.rail_beam = RailBeamTheory::Timoshenko;
            s.track.rail_shear_modulus_pa = 2.0e11;
        },
        "track.rail_shear_modulus_pa",
    );
    bad(&|s| s.track.pad_length_m = -0.1, "track.pad_length_m");
    bad(&|s| s.track.pad_length_m = 0.7, "track.pad_length_m");
    let mut ok = Scenario::default();
    ok.track.rail_beam = RailBeamTheory::Timoshenko;
    ok.track.pad_length_m = 0.625;
    ok.validate().unwrap();
}

fn short_run(theory: RailBeamTheory, n: u32, pad_m: f64) -> Scenario {
    let mut sc = Scenario::default();
    // 60 m of rail, front wheelset from 10 m over the fasteners at 10.2 and 11.45 m
    sc.track.x_start_m = -30.425;
    sc.track.x_end_m = 30.2;
    sc.run.x_front_start_m = 10.0;
    sc.run.distance_m = 2.0;
    sc.run.tolerance_m = 1e-13;
    sc.track.rail_beam = theory;
    sc.track.elements_per_spacing = n;
    sc.track.pad_length_m = pad_m;
    sc.track.failed_fasteners = vec![FailedFastener {
        x_m: 10.2,
        gamma: 0.5,
    }];
    sc
}

/// Contact-force deviation from the static wheel load and window-vs-full-rail difference,
/// both relative to the wheel load, over 800 steps.
fn window_and_full(sc: &Scenario) -> (f64, f64) {
    let load = sc.vehicle.total_mass_kg() * sc.run.gravity_m_s2 / 4.0;
    let mut full = Simulation::new(sc).unwrap();
    let mut win_sc = sc.clone();
    win_sc.run.moving_window = true;
    let mut win = Simulation::new(&win_sc).unwrap();
    let (mut worst, mut diff) = (0.0f64, 0.0f64);
    for _ in 0..800 {
        full.step().unwrap();
        win.step().unwrap();
        let (f, g) = (full.contact_force_n(), win.contact_force_n());
        for w in 0..4 {
            worst = worst.max((f[w] - load).abs() / load);
            diff = diff.max((f[w] - g[w]).abs() / load);
        }
    }
    (worst, diff)
}

/// The Timoshenko rail on pads runs: the contact force stays near the static wheel load
/// (68.6 kN), and the moving window (25 m beyond the wheelsets) is as faithful to the full
/// rail as it is for the paper's rail.
#[test]
fn a_run_on_the_timoshenko_rail_and_pads() {
    let (w_ref, d_ref) = window_and_full(&short_run(RailBeamTheory::EulerBernoulli, 2, 0.0));
    let (worst, diff) = window_and_full(&short_run(RailBeamTheory::Timoshenko, 2, 0.156));
    eprintln!(
        "paper rail: force within {w_ref:.2e}, window {d_ref:.2e}; Timoshenko on pads: {worst:.2e}, window {diff:.2e}"
    );
    assert!(worst < 0.05, "contact force off the wheel load by {worst}");
    assert!(
        diff <= 3.0 * d_ref,
        "moving window vs full rail {diff:e} (paper rail {d_ref:e})"
    );
}

/// The forward sensitivities with pads (banded support and damping) are the derivative of
/// the simulation: against central differences in the gamma of the fastener at 10.2 m,
/// extrapolated (Richardson), on 400 steps.
#[test]
fn sensitivities_on_pads_match_finite_differences() {
    const STEPS: usize = 400;
    let sc = short_run(RailBeamTheory::Timoshenko, 2, 0.156);
    let read = |sim: &Simulation| {
        let mut y = vec![
            sim.rail_displacement_at_m(10.2),
            sim.rail_acceleration_at_m_s2(10.2),
        ];
        y.extend(sim.contact_force_n());
        y
    };
    let mut sim = Simulation::new(&sc).unwrap();
    let k = sim
        .rail()
        .fasteners
        .iter()
        .position(|f| (f.x_m - 10.2).abs() < 1e-9)
        .unwrap();
    let mut sens = Sensitivities::new(&sim, &[k]).unwrap();
    let pt = sim.rail().locate(10.2);
    let mut exact = Vec::new();
    let mut buf = [0.0];
    for _ in 0..STEPS {
        sim.step().unwrap();
        sens.step(&sim).unwrap();
        let mut row = Vec::new();
        sens.rail_displacement(&pt, &mut buf);
        row.push(buf[0]);
        sens.rail_acceleration(&pt, &mut buf);
        row.push(buf[0]);
        for w in 0..4 {
            sens.contact_force(w, &mut buf);
            row.push(buf[0]);
        }
        exact.push(row);
    }
    let run = |g: f64| {
        let mut s = sc.clone();
        s.track.failed_fasteners[0].gamma = g;
        let mut sim = Simulation::new(&s).unwrap();
        (0..STEPS)
            .map(|_| {
                sim.step().unwrap();
                read(&sim)
            })
            .collect::<Vec<_>>()
    };
    let h = 0.04;
    let d: Vec<Vec<Vec<f64>>> = [h, h / 2.0, h / 4.0]
        .iter()
        .map(|&hh| {
            let (p, m) = (run(0.5 + hh), run(0.5 - hh));
            p.iter()
                .zip(&m)
                .map(|(a, b)| a.iter().zip(b).map(|(x, y)| (x - y) / (2.0 * hh)).collect())
                .collect()
        })
        .collect();
    for series in 0..6 {
        let scale = exact.iter().fold(0.0f64, |s, r| s.max(r[series].abs()));
        assert!(scale > 0.0);
        let mut err = 0.0f64;
        for t in 0..STEPS {
            let r1 = (4.0 * d[1][t][series] - d[0][t][series]) / 3.0;
            let r2 = (4.0 * d[2][t][series] - d[1][t][series]) / 3.0;
            let fd = (16.0 * r2 - r1) / 15.0;
            err = err.max((fd - exact[t][series]).abs() / scale);
        }
        eprintln!("series {series}: {err:.1e}");
        assert!(err < 1e-5, "series {series}: {err:e}");
    }
}

/// The convergence table of docs/model.md ("Track options").
#[test]
#[ignore]
fn convergence_table() {
    let d = rail_data();
    use RailBeamTheory::{EulerBernoulli as Eb, Timoshenko as Ti};
    println!("| el/spacing | beam | w under the load at a fastener (mm) | w, load mid-span (mm) | w at a fastener, 0.156 m pads (mm) | bounce, q = 0 (Hz) | pinned-pinned (Hz) | q = pi / l_s, fastener moving (Hz) |");
    println!("|---|---|---|---|---|---|---|---|");
    for n in [1u32, 2, 4, 8] {
        for (t, name) in [(Eb, "E-B"), (Ti, "Timoshenko")] {
            let (w0, wm) = paper_static(t, n, 0.0);
            let pads = paper_static(t, n, 0.156).0;
            let per = cell_modes(t, n as usize, 1.0, d.kf);
            let anti = cell_modes(t, n as usize, -1.0, d.kf);
            let pp = pinned_pinned_hz(t, n as usize);
            let moving = anti.iter().find(|m| m.1 > 1e-6).map_or(f64::NAN, |m| m.0);
            println!(
                "| {n} | {name} | {:.5} | {:.5} | {:.5} | {:.2} | {pp:.1} | {moving:.1} |",
                w0 * 1e3,
                wm * 1e3,
                pads * 1e3,
                per[0].0,
            );
        }
    }
    let (p, k) = (68.6e3, d.kf / d.ls);
    println!(
        "closed forms: pinned-pinned span l_s: E-B {:.1} Hz, Timoshenko {:.1} Hz; uniform Winkler foundation k_f / l_s: E-B {:.5} mm, Timoshenko {:.5} mm",
        pinned_pinned_closed_form_hz(Eb),
        pinned_pinned_closed_form_hz(Ti),
        p * (k / (4.0 * d.ei)).powf(0.25) / (2.0 * k) * 1e3,
        timoshenko_winkler_deflection(p, k, d.ei, d.kga) * 1e3
    );
}

/// What the wheelset 1 of a pass reads of one fastener (gamma 0.2 at 58.95 m, the front
/// wheelset from 40 m for 30 m at 80 km/h): the change the failure makes in its contact
/// force, wheelset acceleration and rail deflection under the wheel.
fn failure_signature(theory: RailBeamTheory, n: u32, pad_m: f64) -> [Vec<f64>; 3] {
    let run = |gamma: f64| {
        let mut sc = Scenario::default();
        sc.run.x_front_start_m = 40.0;
        sc.run.distance_m = 30.0;
        sc.track.rail_beam = theory;
        sc.track.elements_per_spacing = n;
        sc.track.pad_length_m = pad_m;
        if gamma > 0.0 {
            sc.track.failed_fasteners = vec![FailedFastener { x_m: 58.95, gamma }];
        }
        let mut sim = Simulation::new(&sc).unwrap();
        let mut out: [Vec<f64>; 3] = Default::default();
        for _ in 0..sc.run.n_steps() {
            sim.step().unwrap();
            out[0].push(sim.contact_force_n()[0]);
            // the vehicle's DOFs: car body (z, pitch), bogies (z, pitch each), wheelsets
            out[1].push(sim.vehicle_acceleration()[6]);
            out[2].push(sim.rail_displacement_under_wheels_m()[0]);
        }
        out
    };
    let (failed, healthy) = (run(0.2), run(0.0));
    [0, 1, 2].map(|q| {
        failed[q]
            .iter()
            .zip(&healthy[q])
            .map(|(a, b)| a - b)
            .collect()
    })
}

/// `d` (sampled every `dt_s`) smoothed by a Gaussian of standard deviation `sigma_s`.
fn low_pass(d: &[f64], dt_s: f64, sigma_s: f64) -> Vec<f64> {
    let half = (4.0 * sigma_s / dt_s).ceil() as usize;
    let w: Vec<f64> = (0..=2 * half)
        .map(|k| (-0.5 * ((k as f64 - half as f64) * dt_s / sigma_s).powi(2)).exp())
        .collect();
    (0..d.len())
        .map(|i| {
            let (mut s, mut ws) = (0.0, 0.0);
            for (k, wk) in w.iter().enumerate() {
                if let Some(v) = (i + k).checked_sub(half).and_then(|j| d.get(j)) {
                    s += wk * v;
                    ws += wk;
                }
            }
            s / ws
        })
        .collect()
}

/// How much more each fastener counts under the wheel on the Timoshenko rail than on the
/// paper's rail: the least-squares factor of the change a failure makes in each of the
/// wheelset's signals (another rail's, 8 elements per spacing, on the paper's, 1 element:
/// what a fit of the paper's rail that reads the fastener from that signal multiplies its
/// deviation by), below about 11 Hz (a Gaussian low-pass of 12 ms, half power at 11 Hz: the
/// band where the paper's rail on 1 and on 8 elements agree, so that the change has the same
/// shape on every rail) and as computed (where the change rings at the wheelset-on-track
/// resonance, whose frequency, phase and damping differ between the rails and meshes). The
/// docs/identify.md table "Why the paper's rail misreads on-board supports" is printed
/// here: `cargo test --release -p railtwin-model --test timoshenko_rail -- --nocapture shear`.
/// Shear flexibility concentrates the load on the fasteners nearest the wheel, so the
/// factor exceeds 1 in the force and the acceleration; the deflection under the wheel,
/// which the foundation as a whole carries, barely feels it; pads alone change little.
#[test]
fn shear_makes_each_fastener_count_more_under_the_wheel() {
    let project = |a: &[f64], b: &[f64]| {
        let ab: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
        let bb: f64 = b.iter().map(|y| y * y).sum();
        ab / bb
    };
    let (dt, sigma) = (Scenario::default().run.dt_s, 0.012);
    let paper = failure_signature(RailBeamTheory::EulerBernoulli, 1, 0.0);
    let paper_low = paper.clone().map(|d| low_pass(&d, dt, sigma));
    let mut factors = Vec::new();
    for (name, theory, n, pad) in [
        (
            "paper's rail, 8 el.",
            RailBeamTheory::EulerBernoulli,
            8,
            0.0,
        ),
        (
            "pads 0.156 m, 8 el.",
            RailBeamTheory::EulerBernoulli,
            8,
            0.156,
        ),
        ("Timoshenko, 8 el.", RailBeamTheory::Timoshenko, 8, 0.0),
        (
            "Timoshenko on pads, 8 el.",
            RailBeamTheory::Timoshenko,
            8,
            0.156,
        ),
    ] {
        let other = failure_signature(theory, n, pad);
        let low = [0, 1, 2].map(|q| project(&low_pass(&other[q], dt, sigma), &paper_low[q]));
        let full = [0, 1, 2].map(|q| project(&other[q], &paper[q]));
        eprintln!(
            "| {name} | {:.2} / {:.2} / {:.2} | {:.2} / {:.2} / {:.2} |",
            low[0], low[1], low[2], full[0], full[1], full[2]
        );
        factors.push(low);
    }
    // below 11 Hz: the finer paper's rail and the pads within 5 % of the paper's rail in
    // every signal; the shear-flexible rail above it by 10 % in force and acceleration,
    // within 5 % in deflection
    for f in &factors[..2] {
        assert!(f.iter().all(|v| (v - 1.0).abs() < 0.05), "{f:?}");
    }
    for f in &factors[2..] {
        assert!(
            f[0] > 1.1 && f[1] > 1.1 && (f[2] - 1.0).abs() < 0.05,
            "{f:?}"
        );
    }
}
