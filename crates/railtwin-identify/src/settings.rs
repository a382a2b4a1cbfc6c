//! Settings of the field method ([`crate::Method::Field`]): the experiment file's
//! `[nuisance]` switches and `[search]` keys, and the method's fixed choices (rounds, mesh
//! check, truncation of the sensitivities). The experiment file fills them
//! ([`crate::experiment`]); the field method ([`crate::field`]) and the line
//! ([`crate::line`]) read them.

use crate::nuisance::NuisanceSwitches;
use serde::Deserialize;

/// The functions a rail profile's correction is made of (`search.profile_basis`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum ProfileBasis {
    /// Linear hats every [`PROFILE_HAT_SPACING_M`], each coefficient with the prior
    /// `N(0, profile_sd_m^2)`: a piecewise linear correction, whose kinks the contact
    /// force and the wheelset acceleration see as a support's change would not look.
    Linear,
    /// Cubic B-splines every [`PROFILE_BSPLINE_SPACING_M`], each coefficient with the prior
    /// `N(0, 2 profile_sd_m^2)` (a knot's value is `(c_(k-1) + 4 c_k + c_(k+1)) / 6`, so
    /// that of independent coefficients has the standard deviation `profile_sd_m`): a
    /// correction as smooth as the profile read through a cubic spline.
    #[default]
    Cubic,
}

/// Spacing of the linear hats of a rail profile's correction (`search.profile_sd_m` with
/// `search.profile_basis = "linear"`), m: the correction is linear between them, so it
/// carries wavelengths from about twice this up, those of a measured profile's error that
/// move the on-board signals most (1-3 m).
pub const PROFILE_HAT_SPACING_M: f64 = 0.5;
/// Knot spacing of the cubic B-splines of a rail profile's correction
/// (`search.profile_basis = "cubic"`, the default), m: that of a profile measured every
/// 0.25 m, the spacing of a track recording car's profile.
pub const PROFILE_BSPLINE_SPACING_M: f64 = 0.25;
/// The largest `search.profile_sd_m` accepted, m.
pub const PROFILE_SD_MAX_M: f64 = 1e-3;

/// Settings of the field method (the experiment file's `[nuisance]` and `[search]` keys).
#[derive(Debug, Clone, PartialEq)]
pub struct FieldSettings {
    pub switches: NuisanceSwitches,
    /// Probability of one or more false detections on a healthy stretch.
    pub false_alarm_rate: f64,
    /// Huber threshold in noise standard deviations (0: plain least squares).
    pub huber: f64,
    /// Fit / test / spread rounds at most.
    pub max_rounds: u32,
    /// Correct the estimates for the rail mesh's error, estimated from a finer mesh.
    pub mesh_check: bool,
    /// How many times finer that mesh is (2: elements of half the length).
    pub mesh_refine: u32,
    /// Least number of beam elements per fastener spacing of the fit's rail when on-board
    /// signals are fitted (in-process model). They are read under the moving wheel, between
    /// the rail's nodes, where the paper's mesh of one element per spacing is least exact:
    /// on field-like data its error there is larger than the mesh correction can settle
    /// (one failure of two found), with two elements it settles in two rounds.
    pub on_board_elements_per_spacing: u32,
    /// Reach of a fastener's sensitivity beyond the vehicle, m (`None`: carried through
    /// the whole run). A fastener's Jacobian column is computed only while the vehicle is
    /// within this distance of it, and taken as zero before and after
    /// ([`railtwin_model::Sensitivities::set_reach`]): 12 m leaves 1.6e-3 of the column
    /// (the car body's response after the vehicle has passed) and carries about 40 % of
    /// the columns of a stretch at a time.
    pub sensitivity_reach_m: Option<f64>,
    /// Rail rows of the sensitivities carried only within this distance of the outer
    /// wheelsets, m (`None`: the whole rail; [`railtwin_model::Sensitivities::set_row_window`]).
    /// 20 m leaves 2e-2 of the contact force's and wheelset acceleration's columns (waves
    /// reflected at the window's edges) and carries a fixed length of rail whatever the
    /// rail's length: the segments of a line use it; a stretch carries the whole rail.
    pub sensitivity_row_margin_m: Option<f64>,
    /// Estimate the clock offset of a pass with on-board signals alone (if `clock` is
    /// switched on). On board a clock offset is a shift of the vehicle along the rail: the
    /// sleeper ripple fixes it modulo a fastener spacing, failures and a given rail profile
    /// absolutely, so a small offset (within a few tenths of a spacing) can be fitted. Off
    /// for a stretch (give position-referenced times); the segments of a line use it to
    /// absorb what the pass's speed leaves of their position.
    pub on_board_clock: bool,
    /// How far the lag between the data and the nominal run is searched for the start of
    /// speed and clock with `on_board_clock`, s (at least 0.45 sleeper periods, which is
    /// what the sleeper ripple alone can tell apart; further only where a rail profile makes
    /// the response a unique pattern along the rail: a line's pilot far down the line).
    pub on_board_lag_search_s: f64,
    /// Start an estimated speed of an on-board pass from its own record (the sleeper-passing
    /// frequency). Off for a line's pilots: their stated speed is the whole record's sleeper
    /// line ([`crate::line::record_speed_kmh`]), which a segment's few seconds resolve a
    /// hundred times worse (a pilot's own start, then refined by the front-to-rear wheelset
    /// delay, came out 0.33 % off on a field-like line, and the pilot settled two sleepers
    /// off).
    pub on_board_speed_scan: bool,
    /// Whether a fastener's support parameter scales its damping with its stiffness (as
    /// gamma does) or its stiffness only (as the scatter of pads does).
    pub support_damping: bool,
    /// Fit a model-form discrepancy term per pass and quantity (the experiment file's
    /// `search.discrepancy`; [`crate::field`]'s `discrepancy` module): what the model's
    /// physics get wrong the same way at every sensor of a kind is carried by the term, not
    /// by the supports and the nuisances, and reported. On by default: every real track's
    /// physics differ from the model's; a term found within its noise after a round is
    /// dropped from the rounds that follow, so data the model explains are fitted as without
    /// it.
    pub discrepancy: bool,
    /// The standard deviation of the given rail profile's error, m (the experiment file's
    /// `search.profile_sd_m`; `None`: the profile is taken as exact). With it the fit
    /// estimates a correction of the profile of each pass with a profile, on functions
    /// ([`ProfileBasis`]) under the wheels' path whose prior gives the corrected profile this
    /// standard deviation at the knots (in-process model only).
    pub profile_sd_m: Option<f64>,
    /// The functions of that correction (the experiment file's `search.profile_basis`).
    pub profile_basis: ProfileBasis,
}

impl Default for FieldSettings {
    fn default() -> Self {
        Self {
            switches: NuisanceSwitches::default(),
            false_alarm_rate: 0.01,
            huber: 3.0,
            max_rounds: 8,
            mesh_check: true,
            mesh_refine: 2,
            on_board_elements_per_spacing: 2,
            sensitivity_reach_m: Some(12.0),
            sensitivity_row_margin_m: None,
            on_board_clock: false,
            on_board_lag_search_s: 0.0,
            on_board_speed_scan: true,
            support_damping: true,
            discrepancy: true,
            profile_sd_m: None,
            profile_basis: ProfileBasis::default(),
        }
    }
}
