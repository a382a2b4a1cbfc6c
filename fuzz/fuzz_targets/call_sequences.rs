//! cargo-fuzz target: random FMI 2.0 call sequences and arguments against the FMU's C ABI.
//! A crash, an abort, or a call returning fmi2Fatal (= a caught panic) is a finding.
//!
//! Run (one stable toolchain is enough): `RUSTC_BOOTSTRAP=1 cargo fuzz run call_sequences`
//! from the repository root; `-- -runs=N` or `-- -max_total_time=S` to bound it.

#![no_main]

#[path = "../../fmu/tests/support/call_sequence.rs"]
mod call_sequence;

libfuzzer_sys::fuzz_target!(|data: &[u8]| {
    call_sequence::run(data);
});
