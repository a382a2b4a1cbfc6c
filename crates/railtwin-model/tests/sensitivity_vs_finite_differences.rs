//! The forward sensitivities are the exact derivative of the discrete recursion: on a small
//! case (60 m of rail, 2000 steps of 0.1 ms) they match central finite differences of the
//! simulation itself to 1e-6 relative, for every read-out (rail displacement and acceleration
//! at two sensors; contact force, wheelset acceleration and rail deflection under each of the
//! four wheels), for three fasteners (gamma 0.4, 0.1, 0.9) under both bogies.
//!
//! "Relative" is to the natural size of each read-out's sensitivities (its largest value over
//! time and the three fasteners), the usual `|g - g_fd|_inf / |g|_inf` per output.
//!
//! Why the tolerance is fair: the simulation itself carries round-off noise of ~1e-13 m in
//! displacement (the static start solves with the ill-conditioned static stiffness, and the
//! average-acceleration rule keeps that noise undamped), which a difference divides by h:
//! with h = 1e-5 it alone gives 1e-2 relative. So the differences use a large h = 0.04 and
//! remove the truncation error by Richardson extrapolation: D(h), D(h/2), D(h/4) combined to
//! O(h^6). Measured: worst 3.2e-7 with h = 0.04, 6.1e-7 with h = 0.02 (noise-limited), while
//! dropping the damping term `c_f v` of the fastener forcing gives 1.2e-2.

use railtwin_model::{FailedFastener, Scenario, Sensitivities, Simulation};

fn small_case() -> Scenario {
    let mut sc = Scenario::default();
    // Rail from -30.425 to 30.2 m (on the node grid -39.8 + k 0.625), vehicle front at 10 m:
    // the front bogie runs over the fasteners at 10.2 and 11.45 m, the rear one over -2.3 m.
    sc.track.x_start_m = -30.425;
    sc.track.x_end_m = 30.2;
    sc.run.x_front_start_m = 10.0;
    sc.run.distance_m = 4.0;
    sc.run.tolerance_m = 1e-13;
    sc.track.failed_fasteners = vec![
        FailedFastener {
            x_m: 10.2,
            gamma: 0.4,
        },
        FailedFastener {
            x_m: 11.45,
            gamma: 0.1,
        },
        FailedFastener {
            x_m: -2.3,
            gamma: 0.9,
        },
    ];
    sc
}

const STEPS: usize = 2000;
const SENSORS_X_M: [f64; 2] = [10.2, -1.0];

/// Every read-out of the identification, as a flat list per step.
fn outputs(sim: &Simulation) -> Vec<f64> {
    let mut y = Vec::new();
    for x in SENSORS_X_M {
        y.push(sim.rail_displacement_at_m(x));
        y.push(sim.rail_acceleration_at_m_s2(x));
    }
    let f = sim.contact_force_n();
    let a = sim.vehicle_acceleration();
    let u = sim.rail_displacement_under_wheels_m();
    for w in 0..4 {
        y.push(f[w]);
        y.push(a[6 + w]);
        y.push(u[w]);
    }
    y
}

fn run(sc: &Scenario) -> Vec<Vec<f64>> {
    let mut sim = Simulation::new(sc).unwrap();
    let mut out = vec![outputs(&sim)];
    for _ in 0..STEPS {
        sim.step().unwrap();
        out.push(outputs(&sim));
    }
    out
}

/// The read-outs of the sensitivities at the start and after each of `STEPS` steps.
fn carry<R>(
    sim: &mut Simulation,
    sens: &mut Sensitivities,
    read: impl Fn(&Sensitivities) -> R,
) -> Vec<R> {
    let mut out = vec![read(sens)];
    for _ in 0..STEPS {
        sim.step().unwrap();
        sens.step(sim).unwrap();
        out.push(read(sens));
    }
    out
}

/// Central differences `D(h) = (y(p + h) - y(p - h)) / 2h` at `h`, `h/2`, `h/4` (each run a
/// triple `(h, y(p + h), y(p - h))`), extrapolated twice (Richardson): truncation error
/// O(h^6).
fn richardson<Y>(runs: &[(f64, Y, Y)], read: impl Fn(&Y) -> f64) -> f64 {
    let d: Vec<f64> = runs
        .iter()
        .map(|(hh, yp, ym)| (read(yp) - read(ym)) / (2.0 * hh))
        .collect();
    let r1 = (4.0 * d[1] - d[0]) / 3.0;
    let r2 = (4.0 * d[2] - d[1]) / 3.0;
    (16.0 * r2 - r1) / 15.0
}

/// Every read-out of the sensitivities, in the order of [`outputs`]: per sensor point the
/// rail displacement and acceleration, per wheelset the contact force, the wheelset
/// acceleration and the rail deflection under the wheel; one value per parameter each.
fn read_all(sens: &Sensitivities, pts: &[railtwin_model::rail::RailPoint]) -> Vec<Vec<f64>> {
    let mut rows = Vec::new();
    let mut buf = vec![0.0; sens.n_params()];
    for pt in pts {
        sens.rail_displacement(pt, &mut buf);
        rows.push(buf.clone());
        sens.rail_acceleration(pt, &mut buf);
        rows.push(buf.clone());
    }
    for w in 0..4 {
        sens.contact_force(w, &mut buf);
        rows.push(buf.clone());
        sens.wheelset_acceleration(w, &mut buf);
        rows.push(buf.clone());
        sens.rail_displacement_under_wheel(w, &mut buf);
        rows.push(buf.clone());
    }
    rows
}

/// The natural size of each read-out's sensitivities: the largest over time and parameters.
fn scales(exact: &[Vec<Vec<f64>>]) -> Vec<f64> {
    (0..exact[0].len())
        .map(|series| {
            exact
                .iter()
                .flat_map(|row| row[series].iter())
                .fold(0.0f64, |a, v| a.max(v.abs()))
        })
        .collect()
}

#[test]
fn sensitivities_match_central_finite_differences() {
    let sc = small_case();
    let mut sim = Simulation::new(&sc).unwrap();
    let rail = sim.rail().clone();
    let index_at = |x: f64| {
        rail.fasteners
            .iter()
            .position(|f| (f.x_m - x).abs() < 1e-9)
            .unwrap()
    };
    // failed fasteners (gamma 0.4 and 0.9) and a nearly healthy one (0.02; gamma < 0 is outside
    // the model, so central differences need gamma > h); the formulas are the same at 0
    let xs = [10.2, 11.45, -2.3];
    let idx: Vec<usize> = xs.iter().map(|&x| index_at(x)).collect();
    let mut sens = Sensitivities::new(&sim, &idx).unwrap();
    let sensor_points: Vec<_> = SENSORS_X_M.iter().map(|&x| rail.locate(x)).collect();
    let exact = carry(&mut sim, &mut sens, |sens| read_all(sens, &sensor_points));

    let h = 0.04;
    let mut names: Vec<String> = SENSORS_X_M
        .iter()
        .flat_map(|x| {
            [
                format!("rail_displacement@{x}"),
                format!("rail_acceleration@{x}"),
            ]
        })
        .collect();
    for w in 1..=4 {
        for q in [
            "contact_force",
            "wheelset_acceleration",
            "rail_deflection_under_wheel",
        ] {
            names.push(format!("{q}#{w}"));
        }
    }
    let n_series = exact[0].len();
    assert_eq!(names.len(), n_series);
    let scale = scales(&exact);
    let mut worst = 0.0f64;
    for (p, &x) in xs.iter().enumerate() {
        let gamma0 = sc
            .track
            .failed_fasteners
            .iter()
            .find(|f| (f.x_m - x).abs() < 1e-9)
            .map_or(0.0, |f| f.gamma);
        let with = |g: f64| {
            let mut s = sc.clone();
            s.track
                .failed_fasteners
                .retain(|f| (f.x_m - x).abs() > 1e-9);
            s.track
                .failed_fasteners
                .push(FailedFastener { x_m: x, gamma: g });
            run(&s)
        };
        // Central differences D(h) = (y(g + h) - y(g - h)) / 2h at h, h/2, h/4, extrapolated
        // twice (Richardson): truncation error O(h^6).
        let runs: Vec<_> = [h, h / 2.0, h / 4.0]
            .iter()
            .map(|&hh| (hh, with(gamma0 + hh), with(gamma0 - hh)))
            .collect();
        let fd_of = |t: usize, s: usize| richardson(&runs, |y| y[t][s]);
        for series in 0..n_series {
            assert!(scale[series] > 0.0, "{} has no sensitivity", names[series]);
            let err = (0..=STEPS).fold(0.0f64, |a, t| {
                a.max((exact[t][series][p] - fd_of(t, series)).abs())
            });
            let rel = err / scale[series];
            worst = worst.max(rel);
            assert!(
                rel <= 1e-6,
                "fastener at {x} m (gamma {gamma0}), {}: max |exact - FD| = {err:e}, scale {:e}, relative {rel:e}",
                names[series],
                scale[series]
            );
        }
    }
    eprintln!("worst relative difference exact vs finite differences: {worst:e}");
}

/// General support parameters (`Sensitivities::of_support`): a factor on the stiffness of
/// every fastener (one parameter with a term on each, `dk = k_i`), a factor on the damping
/// of every fastener (`dc = c_i`), and one fastener's stiffness and damping together
/// through `fastener_stiffness` factors. Checked against Richardson-extrapolated central
/// differences of the scenario's own keys, as above, to 1e-6 relative.
#[test]
#[allow(clippy::needless_range_loop)] // p indexes the parameters of both sides
fn support_parameter_sensitivities_match_finite_differences() {
    use railtwin_model::{FastenerStiffness, FastenerTerm, SupportParam};
    let sc = small_case();
    let mut sim = Simulation::new(&sc).unwrap();
    let rail = sim.rail().clone();
    let x_one = 11.45;
    let one = rail
        .fasteners
        .iter()
        .position(|f| (f.x_m - x_one).abs() < 1e-9)
        .unwrap();
    let f1 = &rail.fasteners[one];
    let params = vec![
        SupportParam::stiffness_scale(&rail, 1.0),
        SupportParam::damping_scale(&rail, 1.0),
        SupportParam {
            terms: vec![FastenerTerm {
                fastener: one,
                dk_n_per_m: f1.stiffness_n_per_m,
                dc_n_s_per_m: f1.damping_n_s_per_m,
            }],
            profile: None,
        },
    ];
    let m = params.len();
    let mut sens = Sensitivities::of_support(&sim, &params).unwrap();
    let pts: Vec<_> = SENSORS_X_M.iter().map(|&x| rail.locate(x)).collect();
    let read = |sens: &Sensitivities| {
        let mut rows = Vec::new();
        let mut buf = vec![0.0; m];
        for pt in &pts {
            sens.rail_displacement(pt, &mut buf);
            rows.push(buf.clone());
        }
        for w in 0..4 {
            sens.contact_force(w, &mut buf);
            rows.push(buf.clone());
        }
        rows
    };
    let exact = carry(&mut sim, &mut sens, read);
    // the same read-outs of a run: rail displacement at the sensors, the contact forces
    let pick = |y: &[f64]| {
        let mut v = vec![y[0], y[2]];
        v.extend((0..4).map(|w| y[4 + 3 * w]));
        v
    };
    let scaled = |p: usize, s: f64| {
        let mut c = sc.clone();
        match p {
            0 => c.track.fastener_stiffness_n_per_m *= s,
            1 => c.track.fastener_damping_n_s_per_m *= s,
            _ => {
                // stiffness and damping of the one fastener times (1 + s - 1): factors on top
                // of its gamma
                c.track.fastener_stiffness.push(FastenerStiffness {
                    x_m: x_one,
                    factor: s,
                    damping_factor: s,
                });
            }
        }
        run(&c).iter().map(|y| pick(y)).collect::<Vec<_>>()
    };
    let n_series = exact[0].len();
    let scale: Vec<f64> = (0..n_series)
        .map(|s| {
            exact
                .iter()
                .flat_map(|row| row[s].iter())
                .fold(0.0f64, |a, v| a.max(v.abs()))
        })
        .collect();
    let h = 0.04;
    let mut worst = 0.0f64;
    for p in 0..m {
        let runs: Vec<_> = [h, h / 2.0, h / 4.0]
            .iter()
            .map(|&hh| (hh, scaled(p, 1.0 + hh), scaled(p, 1.0 - hh)))
            .collect();
        for s in 0..n_series {
            let err = (0..=STEPS).fold(0.0f64, |a, t| {
                a.max((exact[t][s][p] - richardson(&runs, |y: &Vec<Vec<f64>>| y[t][s])).abs())
            });
            let rel = err / scale[s];
            worst = worst.max(rel);
            assert!(rel <= 1e-6, "parameter {p}, read-out {s}: relative {rel:e}");
        }
    }
    eprintln!("support parameters: worst relative difference {worst:e}");
}

/// Parameters of the rail profile ([`railtwin_model::ProfileHat`]): hats of half width
/// 0.25 m on a profile given as points every 0.05 m (so that `r + p phi` is a profile of the
/// same points, exactly), under the front wheelset's start (the static start moves with it),
/// on its path over a fastener and under the rear bogie's path.
/// Checked against Richardson-extrapolated central differences of the profile's points, as
/// above, to 1e-6 relative, on every read-out.
#[test]
#[allow(clippy::needless_range_loop)] // p indexes the parameters of both sides
fn profile_hat_sensitivities_match_finite_differences() {
    use railtwin_model::{HatShape, IrregularityParams, ProfileHat, SupportParam};
    let mut sc = small_case();
    // a smooth profile of 1 mm amplitude, given every 0.05 m
    let points: Vec<[f64; 2]> = (0..=1_300)
        .map(|k| {
            let x = -30.0 + 0.05 * f64::from(k);
            [x, 1e-3 * (0.9 * x).sin() + 3e-4 * (4.1 * x + 0.3).cos()]
        })
        .collect();
    sc.irregularity = Some(IrregularityParams {
        points: points.clone(),
        ..Default::default()
    });
    let mut sim = Simulation::new(&sc).unwrap();
    let rail = sim.rail().clone();
    let hats = [
        ProfileHat {
            x_m: 10.0,
            half_width_m: 0.25,
            shape: HatShape::Linear,
        },
        ProfileHat {
            x_m: 11.45,
            half_width_m: 0.25,
            shape: HatShape::Linear,
        },
        ProfileHat {
            x_m: 0.6,
            half_width_m: 0.25,
            shape: HatShape::Linear,
        },
    ];
    let params: Vec<SupportParam> = hats
        .iter()
        .map(|h| SupportParam {
            terms: Vec::new(),
            profile: Some(*h),
        })
        .collect();
    let m = params.len();
    let mut sens = Sensitivities::of_support(&sim, &params).unwrap();
    let pts: Vec<_> = SENSORS_X_M.iter().map(|&x| rail.locate(x)).collect();
    let exact = carry(&mut sim, &mut sens, |sens| read_all(sens, &pts));
    // the scenario with the parameter p at value s: the profile's points + s phi
    let at = |p: usize, s: f64| {
        let mut c = sc.clone();
        let h = hats[p];
        c.irregularity.as_mut().unwrap().points =
            points.iter().map(|&[x, z]| [x, z + s * h.at(x)]).collect();
        run(&c)
    };
    let n_series = exact[0].len();
    let scale = scales(&exact);
    // a hat's unit is 1 m of profile: steps of 20 um against a profile of 1 mm
    let h = 2e-5;
    let mut worst = 0.0f64;
    for p in 0..m {
        let runs: Vec<_> = [h, h / 2.0, h / 4.0]
            .iter()
            .map(|&hh| (hh, at(p, hh), at(p, -hh)))
            .collect();
        for s in 0..n_series {
            assert!(scale[s] > 0.0, "read-out {s} has no sensitivity");
            let err = (0..=STEPS).fold(0.0f64, |a, t| {
                a.max((exact[t][s][p] - richardson(&runs, |y: &Vec<Vec<f64>>| y[t][s])).abs())
            });
            let rel = err / scale[s];
            worst = worst.max(rel);
            assert!(rel <= 1e-6, "parameter {p}, read-out {s}: relative {rel:e}");
        }
    }
    eprintln!("profile hats: worst relative difference {worst:e}");
}
