//! The track options as FMU parameters: the FMU with `track.rail_beam = 1` (Timoshenko) and
//! `track.pad_length_m = 0.156` gives the contact force of railtwin-model run in process on
//! the same scenario, and one that differs from the paper's (Euler-Bernoulli rail, point
//! fasteners).

use railtwin_fmu::fmi::Model;
use railtwin_fmu::model::RailtwinModel;
use railtwin_fmu::variables::table;
use railtwin_model::scenario::RailBeamTheory;
use railtwin_model::{Scenario, Simulation};

/// Communication points of the comparison, s (0.02 s = 200 internal steps of 1e-4 s).
const T_END_S: f64 = 0.02;

fn set(m: &mut RailtwinModel, name: &str, x: f64) {
    let t = table();
    let var = t
        .get(
            t.vr_of(name)
                .unwrap_or_else(|| panic!("no variable {name}")),
        )
        .expect("vr in the table");
    m.set(var, x).expect("set");
}

/// The four contact forces after [`T_END_S`], N, of the FMU with the parameters `params`.
fn fmu_contact_forces_n(params: &[(&str, f64)]) -> [f64; 4] {
    let mut m = RailtwinModel::new();
    for &(name, x) in params {
        set(&mut m, name, x);
    }
    m.setup_experiment(0.0, None);
    m.exit_initialization().expect("initialization");
    for k in 1..=4 {
        m.do_step(T_END_S * f64::from(k) / 4.0).expect("step");
    }
    let t = table();
    [1, 2, 3, 4].map(|j| {
        let var = t
            .get(t.vr_of(&format!("contact_force_n[{j}]")).expect("output"))
            .expect("vr");
        m.get(var).expect("get")
    })
}

#[test]
fn timoshenko_rail_on_pads_is_the_in_process_model() {
    let fmu = fmu_contact_forces_n(&[("track.rail_beam", 1.0), ("track.pad_length_m", 0.156)]);
    // the in-process model on the same scenario: the paper's with the two options (the FMU
    // runs without a run length; the sensors do not change the contact force)
    let mut sc = Scenario::default();
    sc.track.rail_beam = RailBeamTheory::Timoshenko;
    sc.track.pad_length_m = 0.156;
    sc.run.distance_m = 0.0;
    let mut sim = Simulation::new(&sc).expect("in-process model");
    for k in 1..=4 {
        sim.advance_to(T_END_S * f64::from(k) / 4.0)
            .expect("advance");
    }
    let direct = sim.contact_force_n();
    for j in 0..4 {
        let rel = (fmu[j] - direct[j]).abs() / direct[j].abs();
        assert!(
            rel <= 1e-12,
            "wheelset {}: FMU {} N, in process {} N",
            j + 1,
            fmu[j],
            direct[j]
        );
    }
    // the paper's model: the same static wheel loads, but the ripple of the fastener spacing
    // and the vehicle's settling differ on a sheared rail on spread supports (measured
    // 0.4-1.2 % after 0.02 s, nine orders above the rounding allowed above)
    let paper = fmu_contact_forces_n(&[]);
    for j in 0..4 {
        let rel = (fmu[j] - paper[j]).abs() / paper[j].abs();
        assert!(
            rel > 1e-3,
            "wheelset {}: Timoshenko on pads {} N, paper {} N",
            j + 1,
            fmu[j],
            paper[j]
        );
    }
}

#[test]
fn rotary_inertia_and_the_section_are_parameters() {
    // the parameters reach the scenario the FMU builds
    let t = table();
    let mut values = railtwin_fmu::model::start_values();
    for (name, x) in [
        ("track.rail_beam", 1.0),
        ("track.rail_rotary_inertia", 0.0),
        ("track.rail_shear_coefficient", 0.5),
        ("track.rail_area_m2", 7.0e-3),
        ("track.rail_shear_modulus_pa", 8.0e10),
        ("track.pad_length_m", 0.2),
    ] {
        values[t.vr_of(name).expect(name) as usize] = x;
    }
    let sc = railtwin_fmu::model::scenario_from_values(&values).expect("scenario");
    assert_eq!(sc.track.rail_beam, RailBeamTheory::Timoshenko);
    assert!(!sc.track.rail_rotary_inertia);
    assert_eq!(sc.track.rail_shear_coefficient, 0.5);
    assert_eq!(sc.track.rail_area_m2, 7.0e-3);
    assert_eq!(sc.track.rail_shear_modulus_pa, 8.0e10);
    assert_eq!(sc.track.pad_length_m, 0.2);
    // the defaults are the paper's model
    let sc0 = railtwin_fmu::model::scenario_from_values(&railtwin_fmu::model::start_values())
        .expect("default scenario");
    assert_eq!(sc0.track.rail_beam, RailBeamTheory::EulerBernoulli);
    assert_eq!(sc0.track.pad_length_m, 0.0);
    assert!(sc0.track.rail_rotary_inertia);
    // a pad longer than the spacing is the scenario's error, naming the key
    values[t.vr_of("track.pad_length_m").expect("pad") as usize] = 0.7;
    let e = railtwin_fmu::model::scenario_from_values(&values).expect_err("pad > spacing");
    assert!(e.contains("track.pad_length_m"), "{e}");
}
