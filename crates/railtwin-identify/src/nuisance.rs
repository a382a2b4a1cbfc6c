//! The nuisance parameters of field data: what a recording brings that the nominal model
//! does not know, each estimated jointly with the fasteners unless switched off.
//!
//! | parameter | where | range | how it enters |
//! |---|---|---|---|
//! | train speed | per pass | stated +-5 % | factor on `run.speed_kmh` |
//! | clock offset | per pass | +-0.3 s | model time = recorder time + offset |
//! | car body mass | per pass | 0.8 .. 1.6 x | factor on the car body mass and pitch inertia |
//! | sensor gain | per sensor | +-30 % | measured = gain x model + offset; the gains of each quantity average 1 |
//! | sensor offset | per sensor | free | in the quantity's unit |
//! | fastener stiffness | global | 0.6 .. 1.4 x | factor on `track.fastener_stiffness_n_per_m` |
//! | fastener damping | global | 0.4 .. 2.5 x | factor on `track.fastener_damping_n_s_per_m` |
//! | rail bending stiffness | global | 0.5 .. 1.5 x | factor on `track.rail_youngs_modulus_pa` |
//! | wheelset (unsprung) mass | per pass with on-board sensors | 0.8 .. 1.2 x | factor on `vehicle.wheelset_mass_kg` |
//! | Hertz constant | per pass with on-board sensors | 0.5 .. 1.5 x | factor on `contact.hertz_constant_n_per_m1_5` |
//! | rail profile shift | per pass with a rail profile | +-0.3 m | the model rolls over `given(x + shift)` |
//!
//! The rail bending stiffness is the effective one of the model's beam: a real rail's shear
//! deformation and pads of finite length make the deflection basin under a wheel deeper and
//! narrower than the paper's Euler-Bernoulli rail on point supports gives with the same
//! bending stiffness, and a lower `E I` of the model's beam is what reproduces most of it
//! (the rest is the discrepancy term's, [`crate::field`]).
//!
//! The wheelset mass and the Hertz constant (off unless switched on) are what an on-board
//! record sees of the vehicle beyond its load: the wheel/rail force and the wheelset's
//! acceleration at the sleeper-passing frequency are set by the unsprung mass bouncing on
//! the contact spring over the rail's moving stiffness, and a worn wheel's contact is
//! softer than the nominal one. A wayside sensor sees the quasi-static wheel load, which
//! neither changes, so they are estimated only for passes with on-board sensors.
//!
//! The rail profile shift (off unless switched on) is the error of a measured profile's
//! chainage: a profile recorded by a track recording vehicle, or by the same train on an
//! earlier run, is placed along the rail by odometry, and centimetres of misplacement turn
//! its short wavelengths into a response the fasteners would otherwise have to explain. The
//! sign is that of `railtwin synth --profile-shift-m`: the given profile is the true one
//! shifted by `shift` (given(x) = true(x - shift)), so the model rolls over given(x + shift).
//!
//! A common gain of the sensors of one quantity moves that quantity like a physical
//! parameter: the contact forces like the axle load, the rail's deflections like the load
//! over the fastener stiffness, the accelerations like the unsprung mass's response. The
//! relative gains of each quantity are constrained to average 1 (each kind of transducer is
//! calibrated on average), so that the load and the track are determined by the data and the
//! gains only by their differences within a quantity; a quantity read by one sensor keeps
//! its gain 1 ([`crate::field`]'s gain basis).

use railtwin_model::Scenario;
use serde::{Deserialize, Serialize};

/// Which nuisance parameters are estimated (the experiment file's `[nuisance]` table; every
/// key defaults to `true` but `rail_bending`, `wheelset_mass`, `hertz` and `profile_shift`,
/// which are `false`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct NuisanceSwitches {
    /// Per pass: the train speed.
    pub speed: bool,
    /// Per pass: the clock offset between the recorder and the model.
    pub clock: bool,
    /// Per pass: the car body mass (passenger load).
    pub carbody_mass: bool,
    /// Per sensor: a gain (the relative gains of each quantity average 1).
    pub gains: bool,
    /// Per sensor: an offset.
    pub offsets: bool,
    /// Global: the nominal fastener stiffness.
    pub fastener_stiffness: bool,
    /// Global: the nominal fastener damping.
    pub fastener_damping: bool,
    /// Global: the rail's effective bending stiffness (in-process model only; off unless
    /// switched on).
    pub rail_bending: bool,
    /// Per pass with on-board sensors: the wheelset (unsprung) mass (off unless switched on).
    pub wheelset_mass: bool,
    /// Per pass with on-board sensors: the Hertz constant of the wheel/rail contact (off
    /// unless switched on).
    pub hertz: bool,
    /// Per pass with a rail profile: the shift of the given profile along the rail (off
    /// unless switched on).
    pub profile_shift: bool,
}

impl Default for NuisanceSwitches {
    fn default() -> Self {
        Self {
            speed: true,
            clock: true,
            carbody_mass: true,
            gains: true,
            offsets: true,
            fastener_stiffness: true,
            fastener_damping: true,
            rail_bending: false,
            wheelset_mass: false,
            hertz: false,
            profile_shift: false,
        }
    }
}

impl NuisanceSwitches {
    /// Every switch set to `on`.
    pub fn all(on: bool) -> Self {
        Self {
            speed: on,
            clock: on,
            carbody_mass: on,
            gains: on,
            offsets: on,
            fastener_stiffness: on,
            fastener_damping: on,
            rail_bending: on,
            wheelset_mass: on,
            hertz: on,
            profile_shift: on,
        }
    }
}

/// The `[nuisance]` key that switches the field method's parameter named `name` (its
/// name in the fit's parameter list and warnings: `fastener stiffness factor`, `mass factor
/// [0]`, `gain basis 1 [0]`, `offset[u_40] [0]`, ...); None for the fasteners and the
/// model-form terms (profile correction, discrepancy), which no switch holds.
pub fn switch_key(name: &str) -> Option<&'static str> {
    const KEYS: [(&str, &str); 11] = [
        ("fastener stiffness factor", "fastener_stiffness"),
        ("fastener damping factor", "fastener_damping"),
        ("rail bending stiffness factor", "rail_bending"),
        ("speed factor", "speed"),
        ("clock offset", "clock"),
        ("mass factor", "carbody_mass"),
        ("wheelset mass factor", "wheelset_mass"),
        ("hertz constant factor", "hertz"),
        ("profile shift m", "profile_shift"),
        ("gain basis", "gains"),
        ("offset[", "offsets"),
    ];
    KEYS.iter()
        .find(|(stem, _)| name.starts_with(stem))
        .map(|(_, key)| *key)
}

/// Bounds of the speed factor.
pub const SPEED_FACTOR_RANGE: (f64, f64) = (0.95, 1.05);
/// Bounds of the clock offset, s.
pub const CLOCK_OFFSET_RANGE_S: (f64, f64) = (-0.3, 0.3);
/// Bounds of the car body mass factor.
pub const MASS_FACTOR_RANGE: (f64, f64) = (0.8, 1.6);
/// Bounds of the global fastener stiffness factor.
pub const STIFFNESS_FACTOR_RANGE: (f64, f64) = (0.6, 1.4);
/// Bounds of the global fastener damping factor.
pub const DAMPING_FACTOR_RANGE: (f64, f64) = (0.4, 2.5);
/// Bounds of the rail bending stiffness factor.
pub const BENDING_FACTOR_RANGE: (f64, f64) = (0.5, 1.5);
/// Prior standard deviation of the rail bending stiffness factor: the effective bending
/// stiffness of the model's beam within +-30 % of the rail's as two standard deviations.
pub const BENDING_FACTOR_PRIOR_SD: f64 = 0.15;
/// Bounds of the wheelset (unsprung) mass factor.
pub const WHEELSET_MASS_FACTOR_RANGE: (f64, f64) = (0.8, 1.2);
/// Prior standard deviation of the wheelset mass factor: a wheelset's mass is known from
/// its drawings within +-10 % (two standard deviations).
pub const WHEELSET_MASS_PRIOR_SD: f64 = 0.05;
/// Bounds of the Hertz constant factor.
pub const HERTZ_FACTOR_RANGE: (f64, f64) = (0.5, 1.5);
/// Prior standard deviation of the Hertz constant factor: worn wheel and rail profiles
/// change the contact's constant by up to +-20 % (two standard deviations).
pub const HERTZ_PRIOR_SD: f64 = 0.1;
/// Bounds of the rail profile shift, m.
pub const PROFILE_SHIFT_RANGE_M: (f64, f64) = (-0.3, 0.3);
/// Prior standard deviation of the rail profile shift, m: a measured profile placed along
/// the rail within +-0.2 m (two standard deviations) by its odometry.
pub const PROFILE_SHIFT_PRIOR_SD_M: f64 = 0.1;
/// Prior standard deviation of the global stiffness and damping factors (the issue's +-30 %
/// as two standard deviations).
pub const GLOBAL_FACTOR_PRIOR_SD: f64 = 0.15;
/// Prior standard deviation of a relative sensor gain (+-10 % as two standard deviations).
pub const GAIN_PRIOR_SD: f64 = 0.05;

/// The physical nuisances of one pass as the forward model takes them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PassPhysics {
    /// Factor on the stated speed.
    pub speed_factor: f64,
    /// Factor on the car body mass and pitch inertia.
    pub mass_factor: f64,
    /// Factor on the nominal fastener stiffness.
    pub stiffness_factor: f64,
    /// Factor on the nominal fastener damping.
    pub damping_factor: f64,
    /// Factor on the rail's bending stiffness (its Young's modulus).
    pub bending_factor: f64,
    /// Factor on the wheelset (unsprung) mass.
    pub wheelset_mass_factor: f64,
    /// Factor on the Hertz constant.
    pub hertz_factor: f64,
    /// Shift of the given rail profile along the rail, m (the model rolls over
    /// `given(x + shift)`).
    pub profile_shift_m: f64,
}

impl Default for PassPhysics {
    fn default() -> Self {
        Self {
            speed_factor: 1.0,
            mass_factor: 1.0,
            stiffness_factor: 1.0,
            damping_factor: 1.0,
            bending_factor: 1.0,
            wheelset_mass_factor: 1.0,
            hertz_factor: 1.0,
            profile_shift_m: 0.0,
        }
    }
}

/// Scales the car body's mass and pitch inertia by `factor` (a uniform passenger load).
pub fn scale_carbody(sc: &mut Scenario, factor: f64) {
    sc.vehicle.carbody_mass_kg *= factor;
    sc.vehicle.carbody_pitch_inertia_kg_m2 *= factor;
}

/// `sc` with the physical nuisances of `p` applied.
pub fn apply(sc: &Scenario, p: &PassPhysics) -> Scenario {
    let mut s = sc.clone();
    s.run.speed_kmh *= p.speed_factor;
    scale_carbody(&mut s, p.mass_factor);
    s.track.fastener_stiffness_n_per_m *= p.stiffness_factor;
    s.track.fastener_damping_n_s_per_m *= p.damping_factor;
    s.track.rail_youngs_modulus_pa *= p.bending_factor;
    s.vehicle.wheelset_mass_kg *= p.wheelset_mass_factor;
    s.contact.hertz_constant_n_per_m1_5 *= p.hertz_factor;
    if p.profile_shift_m != 0.0 {
        shift_profile(&mut s, p.profile_shift_m);
    }
    s
}

/// Replaces the rail profile of `sc` (if any) by `given(x + shift_m)`: the given profile's
/// points (a generated one's, on the grid the model samples it over the rail, the same for
/// every shift so that the prediction is continuous in it) moved by `-shift_m` along the
/// rail.
fn shift_profile(sc: &mut Scenario, shift_m: f64) {
    let (x0, x1) = (sc.track.x_start_m, sc.track.x_end_m);
    if let Some(irr) = sc.irregularity.as_mut() {
        let prof = irr.profile(x0, x1);
        irr.set_linear_points(
            prof.x_m
                .iter()
                .zip(&prof.z_m)
                .map(|(x, z)| [x - shift_m, *z])
                .collect(),
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The shifted profile is the given one read `shift` further on: at every point of the
    /// rail, `given(x + shift)`, where both are defined; a generated profile is shifted as
    /// the model samples it.
    #[test]
    fn a_profile_shift_reads_the_given_profile_further_on() {
        let mut sc = Scenario::default();
        let (x0, x1) = (sc.track.x_start_m, sc.track.x_end_m);
        let irr = railtwin_model::IrregularityParams {
            points: (0..=400)
                .map(|i| {
                    let x = x0 + (x1 - x0) * f64::from(i) / 400.0;
                    [x, 1e-3 * (0.7 * x).sin() + 2e-4 * (5.3 * x).cos()]
                })
                .collect(),
            ..Default::default()
        };
        sc.irregularity = Some(irr.clone());
        for shift in [0.05, -0.123] {
            let p = PassPhysics {
                profile_shift_m: shift,
                ..PassPhysics::default()
            };
            let moved = apply(&sc, &p);
            moved.validate().expect("a shifted profile is valid");
            let (given, model) = (
                irr.profile(x0, x1),
                moved.irregularity.as_ref().expect("kept").profile(x0, x1),
            );
            for i in 1..200 {
                let x = x0 + 0.5 + (x1 - x0 - 1.0) * f64::from(i) / 200.0;
                let (a, b) = (model.at(x), given.at(x + shift));
                assert!(
                    (a - b).abs() < 1e-15,
                    "x = {x} m, shift {shift} m: {a} vs {b}"
                );
            }
        }
        // no shift: the scenario as it was
        assert_eq!(apply(&sc, &PassPhysics::default()), sc);
    }
}
