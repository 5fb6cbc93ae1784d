//! Bytes → the URDF importer (contract: `dh_runtime_fuzz::urdf_import`). libFuzzer's `-timeout`
//! bounds the time per input.
#![no_main]

libfuzzer_sys::fuzz_target!(|data: &[u8]| dh_runtime_fuzz::urdf_import(data));
