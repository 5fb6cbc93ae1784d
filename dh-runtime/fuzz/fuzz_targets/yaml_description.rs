//! Bytes → the YAML loader (contract: `dh_runtime_fuzz::yaml_description`). libFuzzer's
//! `-timeout` bounds the time per input, so a hang is a finding too.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| dh_runtime_fuzz::yaml_description(data));
