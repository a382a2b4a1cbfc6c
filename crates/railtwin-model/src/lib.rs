//! # railtwin-model
//!
//! The vertical vehicle/track model of Wang, Mao & Hu (2015), "Numerical simulation of a
//! metro vehicle running over rail with fastening system failure using finite element
//! method", corrected and completed as in the project's `docs/model.md`:
//!
//! - [`vehicle`]: the 10-DOF multibody vehicle (Eqs. 1-10, 12);
//! - [`rail`]: the Euler-Bernoulli rail of Hermite elements on discrete fasteners with
//!   invalidation factors (Eqs. 13-19); as options, a Timoshenko rail and rail pads of
//!   finite length;
//! - [`contact`]: the Hertz contact with loss of contact (Eq. 11);
//! - [`newmark`]: Newmark-beta time integration;
//! - [`simulation`]: the coupled stepper (Section 3), started from static equilibrium;
//! - [`scenario`]: every input with the paper's values as defaults;
//! - [`irregularity`]: the vertical rail profile (given points or a standard spectrum).
//! - [`sensitivity`]: exact forward sensitivities of a run w.r.t. fastener gammas.
//!
//! The physics knows nothing of FMI, files or optimisers: it is a stepper with a small API
//! (create from a [`Scenario`], [`Simulation::step`], read any output, read and write its
//! whole [`ModelState`]).

pub mod banded;
pub mod batch;
pub mod contact;
pub mod error;
pub mod irregularity;
pub mod newmark;
pub mod rail;
pub mod scenario;
pub mod sensitivity;
pub mod simulation;
pub mod split_ldl;
pub mod vehicle;
pub mod verify;

pub use error::ModelError;
pub use irregularity::{Interpolation, IrregularityParams, RailProfile, Spectrum};
pub use scenario::{
    ContactParams, FailedFastener, FastenerStiffness, OutputParams, RailBeamTheory, RunParams,
    Scenario, TrackParams, VehicleParams,
};
pub use sensitivity::{FastenerTerm, HatShape, ProfileHat, Sensitivities, SupportParam};
pub use simulation::{ModelState, Simulation, SolverStats, StepInfo, STATE_VERSION};
