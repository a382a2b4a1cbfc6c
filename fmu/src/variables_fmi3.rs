//! The FMI 3.0 view of the one variable table ([`crate::variables`]).
//!
//! FMI 3.0 has arrays whose size is a structural parameter, so the table's per-fastener and
//! per-sensor scalars become four arrays, and two structural parameters give their sizes:
//! - `n_fasteners` (UInt64, default 512 = the FMI 2.0 table's count): the length of
//!   `fastener_gamma` and `fastener_stiffness_factor`;
//! - `n_sensors` (UInt64, default 16): the length of `sensor_x_m` and of the output
//!   `sensor_rail_displacement_m`.
//!
//! Every other variable is the table's scalar, with the same name and value reference. An
//! array takes the value reference of its element 0 in the table and that element's
//! attributes (type, causality, range, unit); its start values are the table's elements in
//! order. Nothing is declared twice: the FMI 3.0 description and the FMI 3.0 C ABI read the
//! table through this module.

use crate::variables::{table, Binding, Output, Variable, N_FASTENER_GAMMAS, N_SENSORS};

/// Value reference of `n_fasteners` (outside the table's range, so that the table may grow).
pub const VR_N_FASTENERS: u32 = 1_000_000;
/// Value reference of `n_sensors`.
pub const VR_N_SENSORS: u32 = 1_000_001;
/// Value reference of `time`, the independent variable FMI 3.0 requires.
pub const VR_TIME: u32 = 1_000_002;
/// Largest `n_fasteners` (a 625 km rail at the paper's spacing).
pub const MAX_FASTENERS: u64 = 1_000_000;
/// Largest `n_sensors`.
pub const MAX_SENSORS: u64 = 100_000;

/// A structural parameter: the size of the fastener arrays or of the sensor arrays.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Size {
    Fasteners,
    Sensors,
}

impl Size {
    /// Name in modelDescription.xml.
    pub fn name(self) -> &'static str {
        match self {
            Size::Fasteners => "n_fasteners",
            Size::Sensors => "n_sensors",
        }
    }

    /// Value reference.
    pub fn vr(self) -> u32 {
        match self {
            Size::Fasteners => VR_N_FASTENERS,
            Size::Sensors => VR_N_SENSORS,
        }
    }

    /// Default (the FMI 2.0 table's count).
    pub fn start(self) -> u64 {
        match self {
            Size::Fasteners => N_FASTENER_GAMMAS as u64,
            Size::Sensors => N_SENSORS as u64,
        }
    }

    /// Largest allowed value (the smallest is 1).
    pub fn max(self) -> u64 {
        match self {
            Size::Fasteners => MAX_FASTENERS,
            Size::Sensors => MAX_SENSORS,
        }
    }

    /// Description in modelDescription.xml.
    pub fn description(self) -> &'static str {
        match self {
            Size::Fasteners => "Number of fasteners the arrays fastener_gamma and fastener_stiffness_factor describe, counted from the rail start (structural parameter: set it in Configuration Mode; fasteners beyond the configured rail must keep gamma 0 and factor 1)",
            Size::Sensors => "Number of rail sensors: the length of sensor_x_m and sensor_rail_displacement_m (structural parameter: set it in Configuration Mode; new sensor k, counted from 1, starts at 65.2 m + (k - 1) * 0.3125 m)",
        }
    }
}

/// One of the parameter arrays of FMI 3.0 (the model holds them: `crate::model::Arrays`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ArrayKind {
    Gamma,
    StiffnessFactor,
    SensorX,
}

/// What an array holds.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Array {
    /// A parameter array of the model ([`ArrayKind`]).
    Parameter(ArrayKind),
    /// The output `sensor_rail_displacement_m`.
    SensorDisplacement,
}

impl Array {
    /// The structural parameter that sizes it.
    pub fn size(self) -> Size {
        match self {
            Array::Parameter(ArrayKind::Gamma | ArrayKind::StiffnessFactor) => Size::Fasteners,
            Array::Parameter(ArrayKind::SensorX) | Array::SensorDisplacement => Size::Sensors,
        }
    }

    /// Description in modelDescription.xml.
    pub fn description(self) -> &'static str {
        match self {
            Array::Parameter(ArrayKind::Gamma) => "Invalidation factor of each fastener counted from the rail start, element 1 the first fastener at or after track.x_start_m (elements count from 1 in messages, as names do: element k is C index k - 1) (k = (1 - gamma) k_f, c = (1 - gamma) c_f; 0 = healthy, 1 = failed); the paper's failed fastener at 65.2 m is element 169 (C index 168)",
            Array::Parameter(ArrayKind::StiffnessFactor) => "Stiffness factor of each fastener counted from the rail start (k = factor (1 - gamma) k_f; 1 = nominal; a random track bed draws these)",
            Array::Parameter(ArrayKind::SensorX) => "Position of each rail sensor along the track (must lie on the rail)",
            Array::SensorDisplacement => "Rail displacement at each sensor (at sensor_x_m, downward positive)",
        }
    }
}

/// A variable of the FMI 3.0 interface.
#[derive(Debug, Clone, Copy)]
pub enum Var3 {
    /// A scalar of the table (same name and value reference).
    Scalar(&'static Variable),
    /// An array: the table's element 0 gives its value reference and attributes.
    Array(Array, &'static Variable),
    /// A structural parameter.
    Size(Size),
    /// `time`, the independent variable (s).
    Time,
}

/// The array a table variable is element `i` of, if any.
pub fn array_element(v: &Variable) -> Option<(Array, usize)> {
    match v.binding {
        Binding::FastenerGamma(i) => Some((Array::Parameter(ArrayKind::Gamma), i)),
        Binding::FastenerStiffness(i) => Some((Array::Parameter(ArrayKind::StiffnessFactor), i)),
        Binding::SensorX(i) => Some((Array::Parameter(ArrayKind::SensorX), i)),
        Binding::Output(Output::Sensor(i)) => Some((Array::SensorDisplacement, i)),
        _ => None,
    }
}

/// The FMI 3.0 variable with value reference `vr` (`None`: no such variable; the table's
/// array elements other than element 0 are not FMI 3.0 variables).
pub fn var3(vr: u32) -> Option<Var3> {
    match vr {
        VR_N_FASTENERS => return Some(Var3::Size(Size::Fasteners)),
        VR_N_SENSORS => return Some(Var3::Size(Size::Sensors)),
        VR_TIME => return Some(Var3::Time),
        _ => {}
    }
    let v = table().get(vr)?;
    match array_element(v) {
        None => Some(Var3::Scalar(v)),
        Some((a, 0)) => Some(Var3::Array(a, v)),
        Some(_) => None,
    }
}

/// Every FMI 3.0 variable in the order of modelDescription.xml: `time`, the structural
/// parameters, then the table's order (each array where its element 0 stands).
pub fn variables() -> Vec<Var3> {
    let mut out = vec![
        Var3::Time,
        Var3::Size(Size::Fasteners),
        Var3::Size(Size::Sensors),
    ];
    out.extend(table().vars.iter().filter_map(|v| var3(v.vr)));
    out
}

/// The start values of an array in the table, in element order.
pub fn array_starts(a: Array) -> Vec<Option<f64>> {
    table()
        .vars
        .iter()
        .filter(|v| array_element(v).is_some_and(|(b, _)| b == a))
        .map(|v| v.start)
        .collect()
}

/// The base name of an array (the table's element name without `[k]`).
pub fn array_name(template: &Variable) -> &str {
    template
        .name
        .split_once('[')
        .map_or(template.name.as_str(), |(b, _)| b)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn four_arrays_two_sizes_and_every_other_table_variable_once() {
        let vars = variables();
        let arrays: Vec<&str> = vars
            .iter()
            .filter_map(|v| match v {
                Var3::Array(_, t) => Some(array_name(t)),
                _ => None,
            })
            .collect();
        assert_eq!(
            arrays,
            [
                "fastener_gamma",
                "sensor_x_m",
                "sensor_rail_displacement_m",
                "fastener_stiffness_factor"
            ]
        );
        let scalars = vars.iter().filter(|v| matches!(v, Var3::Scalar(_))).count();
        let elements = 2 * N_FASTENER_GAMMAS + 2 * N_SENSORS;
        assert_eq!(scalars, table().vars.len() - elements);
        assert_eq!(array_starts(Array::Parameter(ArrayKind::Gamma)).len(), 512);
        assert_eq!(
            array_starts(Array::Parameter(ArrayKind::Gamma))[168],
            Some(1.0)
        );
        assert!(var3(table().vr_of("fastener_gamma[2]").unwrap()).is_none());
    }
}
