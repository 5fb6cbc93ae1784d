//! Every input the fuzzers once broke (`dh-runtime/fuzz`, `robots/fuzz`), replayed on stable
//! through the same contract functions the fuzz targets call, so that a fixed crash stays fixed.
//! Each input is a file under `fuzz_regressions/<target>/`, named for what it broke; the targets'
//! seed corpora (`<crate>/fuzz/seeds/<target>/`) are replayed too.

#[path = "../../dh-runtime/fuzz/src/lib.rs"]
mod runtime_contracts;

#[path = "../../robots/fuzz/src/lib.rs"]
mod robot_contracts;

use std::path::Path;

use arbitrary::{Arbitrary, Unstructured};

/// The files of `fuzz_regressions/<target>/` (if any) and of `<fuzz crate>/seeds/<target>/`, each
/// with its path.
fn inputs(fuzz_crate: &str, target: &str) -> Vec<(String, Vec<u8>)> {
    let root = Path::new(env!("CARGO_MANIFEST_DIR"));
    let regressions = root.join("tests/fuzz_regressions").join(target);
    let seeds = root
        .join("..")
        .join(fuzz_crate)
        .join("fuzz/seeds")
        .join(target);
    let mut inputs = Vec::new();
    for dir in [regressions, seeds] {
        let Ok(entries) = std::fs::read_dir(&dir) else {
            continue;
        };
        for entry in entries {
            let path = entry.unwrap().path();
            inputs.push((path.display().to_string(), std::fs::read(&path).unwrap()));
        }
    }
    inputs.sort();
    assert!(!inputs.is_empty(), "no inputs for `{target}`");
    inputs
}

#[test]
fn yaml_description() {
    for (name, data) in inputs("dh-runtime", "yaml_description") {
        println!("{name}");
        runtime_contracts::yaml_description(&data);
    }
}

#[test]
fn constant_expression() {
    for (name, data) in inputs("dh-runtime", "constant_expression") {
        println!("{name}");
        if let Ok(text) = std::str::from_utf8(&data) {
            runtime_contracts::constant_expression(text);
        }
    }
}

#[test]
fn urdf_import() {
    for (name, data) in inputs("dh-runtime", "urdf_import") {
        println!("{name}");
        runtime_contracts::urdf_import(&data);
    }
}

#[test]
fn inverse() {
    for (name, data) in inputs("robots", "inverse") {
        println!("{name}");
        // As libfuzzer-sys's `fuzz_target!` builds it: too short an input is skipped, else the
        // whole input, the last field taking the rest.
        if data.len() < robot_contracts::Input::size_hint(0).0 {
            continue;
        }
        let Ok(input) = robot_contracts::Input::arbitrary_take_rest(Unstructured::new(&data))
        else {
            continue;
        };
        robot_contracts::inverse(&input);
    }
}
