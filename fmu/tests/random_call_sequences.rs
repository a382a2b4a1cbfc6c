//! Random FMI call sequences and arguments (the driver of the cargo-fuzz target, fed here by a
//! fixed-seed generator so that it runs in every test run): no call returns fmi2Fatal, none
//! crashes the process.

#[path = "support/call_sequence.rs"]
mod call_sequence;

/// xorshift64*: reproducible bytes.
fn bytes(seed: u64, n: usize) -> Vec<u8> {
    let mut x = seed.max(1);
    (0..n)
        .map(|_| {
            x ^= x >> 12;
            x ^= x << 25;
            x ^= x >> 27;
            (x.wrapping_mul(0x2545_f491_4f6c_dd1d) >> 56) as u8
        })
        .collect()
}

#[test]
fn random_call_sequences_never_crash_or_return_fatal() {
    let (mut calls, mut steps) = (0, 0);
    for seed in 1..=1000u64 {
        let s = call_sequence::run(&bytes(seed, 512));
        calls += s.calls;
        steps += s.steps_ok;
    }
    eprintln!("{calls} FMI calls in 1000 random sequences, {steps} successful steps");
    assert!(calls > 100_000, "only {calls} calls made");
    // The sequences must reach the stepping phase often, or they test little.
    assert!(steps > 500, "only {steps} successful steps");
}
