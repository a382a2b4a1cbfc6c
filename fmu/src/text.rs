//! The FMU's words: how numbers and FMI function names are written in modelDescription.xml
//! and in log messages. A leaf module (it imports nothing of the crate), so that the variable
//! table, the descriptions, the FMI layer and the C ABI can all use it.
//!
//! - [`num`]: a float in its shortest form that reads back to the same f64 (Rust's `Display`
//!   and `LowerExp` print the shortest round-trip digits), as a plain decimal for magnitudes
//!   from 1e-15 to below 1e21 and in exponent form otherwise: `f64::MIN_POSITIVE` is
//!   `2.2250738585072014e-308`, not a 310-digit decimal.
//! - integers (counts, sizes, indices, UInt64 values) are printed from their integer type,
//!   never through an f64 (`2^64 - 1` is `18446744073709551615`, not `18446744073709552000`).
//! - [`fmi3_text`]: a text of the shared FMI layer (or of the variable table) with the FMI 3.0
//!   names of the FMI 2.0 functions and flags it mentions.

/// A number as text that reads back to the same f64 (xs:double in modelDescription.xml, and
/// every float in a message): plain decimals, and the exponent form for magnitudes below
/// 1e-15 or from 1e21 on. Non-finite values as `NaN`, `inf`, `-inf`.
pub fn num(x: f64) -> String {
    let a = x.abs();
    if a != 0.0 && a.is_finite() && !(1e-15..1e21).contains(&a) {
        format!("{x:e}")
    } else {
        format!("{x}")
    }
}

/// FMI 2.0 names and their FMI 3.0 names, in the order they are applied (longest first); any
/// other `fmi2` becomes `fmi3`.
const RENAMES: &[(&str, &str)] = &[
    ("fmi2SerializedFMUstateSize", "fmi3SerializedFMUStateSize"),
    ("fmi2DeSerializeFMUstate", "fmi3DeserializeFMUState"),
    ("fmi2SerializeFMUstate", "fmi3SerializeFMUState"),
    ("fmi2GetFMUstate", "fmi3GetFMUState"),
    ("fmi2SetFMUstate", "fmi3SetFMUState"),
    ("fmi2FreeFMUstate", "fmi3FreeFMUState"),
    ("fmi2SetupExperiment", "fmi3EnterInitializationMode"),
    ("fmi2Instantiate", "fmi3InstantiateCoSimulation"),
    (
        "fmi2Terminated is true, fmi2LastSuccessfulTime",
        "terminateSimulation is true, lastSuccessfulTime",
    ),
    // An early stop: fmi2DoStep returns fmi2Discard; fmi3DoStep returns fmi3OK with
    // terminateSimulation = true (FMI 3.0.2, fmi3DoStep).
    (
        "(fmi2Discard)",
        "(fmi3DoStep returns terminateSimulation = true)",
    ),
    ("fmuGUID", "instantiationToken"),
    ("fmuResourceLocation", "resourcePath"),
    ("fmi2", "fmi3"),
];

/// A text of the shared FMI layer or of the variable table with FMI 3.0 names.
pub fn fmi3_text(m: &str) -> String {
    RENAMES
        .iter()
        .fold(m.to_string(), |acc, (a, b)| acc.replace(a, b))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shortest_round_trip_forms() {
        // The smallest positive normal f64 is 2^-1022 = 2.2250738585072014e-308 (IEEE 754
        // binary64; 17 significant digits identify any f64).
        assert_eq!(num(f64::MIN_POSITIVE), "2.2250738585072014e-308");
        assert_eq!(num(1e-4), "0.0001");
        assert_eq!(num(80.0), "80");
        assert_eq!(num(0.1 + 0.2), "0.30000000000000004");
        assert_eq!(num(1e300), "1e300");
        assert_eq!(num(-0.0), "-0");
        assert_eq!(num(f64::INFINITY), "inf");
        for x in [
            f64::MIN_POSITIVE,
            5e-324,
            1.7976931348623157e308,
            1.0 / 3.0,
            65.2,
        ] {
            assert_eq!(num(x).parse::<f64>().unwrap().to_bits(), x.to_bits());
            assert!(num(x).len() <= 24, "{}", num(x));
        }
    }

    #[test]
    fn fmi3_names() {
        assert_eq!(
            fmi3_text("fmi2SetupExperiment: stopTime = 1 must be >= startTime"),
            "fmi3EnterInitializationMode: stopTime = 1 must be >= startTime"
        );
        assert_eq!(
            fmi3_text("read at fmi2ExitInitializationMode; more ends the run (fmi2Discard)"),
            "read at fmi3ExitInitializationMode; more ends the run (fmi3DoStep returns terminateSimulation = true)"
        );
    }
}
