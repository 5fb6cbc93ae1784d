//! Structured input → a built-in robot's inverse kinematics (contract: `robots_fuzz::inverse`):
//! poses from joint vectors within the limits and driven onto singular surfaces, non-unit and
//! non-finite rotations, huge but finite positions; seeds for `inverse_nearest`.
#![no_main]

libfuzzer_sys::fuzz_target!(|input: robots_fuzz::Input| robots_fuzz::inverse(&input));
