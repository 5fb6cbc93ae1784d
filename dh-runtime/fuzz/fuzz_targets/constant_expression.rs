//! Strings → the constant-expression evaluator (contract: `dh_runtime_fuzz::constant_expression`).
#![no_main]

libfuzzer_sys::fuzz_target!(|text: &str| dh_runtime_fuzz::constant_expression(text));
