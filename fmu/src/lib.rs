//! # railtwin-fmu
//!
//! railtwin-model as an FMI 2.0 Co-Simulation FMU, in the layers of the Reference FMUs:
//!
//! - [`variables`]: the one variable table, the only source of the interface (names, value
//!   references, causality, variability, start values, units, and the mapping onto the
//!   scenario and the model's outputs);
//! - [`model`]: the safe model glue (values by value reference, the scenario built at
//!   `fmi2ExitInitializationMode`, sub-stepping a communication step with
//!   `Simulation::advance_to`, FMU state snapshots);
//! - [`fmi`]: the generic FMI layer (call-sequence state machine, status escalation,
//!   logging, time tolerance), which knows nothing of railways;
//! - [`fmi2_c`]: the C ABI, the only file with raw pointers and `unsafe`;
//! - [`model_description`]: `modelDescription.xml` generated from the table.
//!
//! The modules depend on each other in one direction (checked by `tests/module_layers.rs`):
//! [`text`] and [`uri`] (leaves); the variable table ([`variables`], [`variables_fmi3`]); the
//! descriptions ([`model_description_common`], [`model_description_fmi3`],
//! [`model_description`]); the FMI state machine and the model glue ([`fmi`], [`model`]); the
//! library destructor and the C ABI ([`unload`], [`fmi2_c`], [`fmi3_c`]).
//!
//! No global mutable state: the table is built once per load of the library, immutable, and
//! freed by the library destructor ([`unload`]: ELF `.fini_array`, Windows `DllMain`) when the host unloads the FMU (a load/unload loop keeps
//! its memory flat); each instance owns its model. Many instances may run in many threads.

pub mod fmi;
pub mod fmi2_c;
pub mod fmi3_c;
pub mod model;
pub mod model_description;
pub mod model_description_common;
pub mod model_description_fmi3;
pub mod text;
pub mod unload;
pub mod uri;
pub mod variables;
pub mod variables_fmi3;

/// The GUID of this build's interface (a hash of the variable table).
pub fn guid() -> &'static str {
    variables::table().guid()
}
