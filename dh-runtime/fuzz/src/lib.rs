//! The contracts the fuzz targets hold each input to, as plain functions that panic on a
//! violation: the targets call them, and so do the stable test suite's replays of every input the
//! fuzzer once broke (`tests/tests/fuzz_regressions.rs` includes this file), so a fixed crash
//! stays fixed without nightly.

use dh_runtime::loader::expr::evaluate;
use dh_runtime::loader::source_lines;
use dh_runtime::urdf::{import, ImportOptions};
use dh_runtime::{Chain, Convention, Description, LoadError};

/// The YAML loader on `data`: no panic; every diagnostic located inside the text (a line of it, a
/// column within that line or just past its end); the rendering never panics; a description that
/// loads gives a `Chain` whose forward kinematics is finite for finite joints (at zero, at the
/// limits and at values taken from the input).
pub fn yaml_description(data: &[u8]) {
    let Ok(text) = std::str::from_utf8(data) else {
        return;
    };
    match Description::from_yaml_str(text, "fuzz.yaml") {
        Ok(description) => forward_is_finite(&description, data),
        Err(error) => located_within(text, &error),
    }
}

/// Every diagnostic of `error` points inside `text` (after a byte-order mark): a line of it and a
/// column within that line or just past its end, and shows that line; the rendering never panics.
fn located_within(text: &str, error: &LoadError) {
    let shown = text.strip_prefix('\u{feff}').unwrap_or(text);
    let lines = source_lines(shown);
    assert!(
        !error.diagnostics.is_empty(),
        "an error without a diagnostic"
    );
    for diagnostic in &error.diagnostics {
        assert!(
            diagnostic.line >= 1 && diagnostic.line <= lines.len(),
            "line {} outside the {} lines of the text: {diagnostic:?}",
            diagnostic.line,
            lines.len()
        );
        let width = lines[diagnostic.line - 1].chars().count();
        assert!(
            diagnostic.column >= 1 && diagnostic.column <= width + 1,
            "column {} outside line {} of {width} characters: {diagnostic:?}",
            diagnostic.column,
            diagnostic.line
        );
        if let Some(shown_line) = &diagnostic.source_line {
            assert_eq!(
                shown_line,
                lines[diagnostic.line - 1],
                "the rendering shows another line than the one located: {diagnostic:?}"
            );
        }
    }
    let _ = error.to_string();
}

/// The URDF importer on `data` (the first byte picks the convention, the rest is the file):
/// no panic; an error is located inside the text; an import that succeeds passes its own FK check
/// against the URDF chain, passes it again at other joint vectors, and its YAML reloads to the same
/// description, whose forward kinematics is finite.
pub fn urdf_import(data: &[u8]) {
    let Some((&first, rest)) = data.split_first() else {
        return;
    };
    let Ok(text) = std::str::from_utf8(rest) else {
        return;
    };
    let options = ImportOptions {
        convention: if first % 2 == 0 {
            Convention::Modified
        } else {
            Convention::Standard
        },
        ..ImportOptions::default()
    };
    match import(text, "fuzz.urdf", &options) {
        Ok(imported) => {
            assert!(imported.check.passes(), "{:?}", imported.check);
            let again = imported.check(100, u64::from(first));
            assert!(again.passes(), "at other joint vectors: {again:?}");
            let reloaded = Description::from_yaml_str(&imported.yaml, "imported.yaml")
                .unwrap_or_else(|e| {
                    panic!("the written YAML does not load: {e}\n{}", imported.yaml)
                });
            assert_eq!(reloaded, imported.description, "{}", imported.yaml);
            forward_is_finite(&imported.description, rest);
        }
        Err(error) => located_within(text, &error),
    }
}

fn forward_is_finite(description: &Description, data: &[u8]) {
    let chain = Chain::new(description);
    let n = description.dof();
    let lower = description
        .joints
        .iter()
        .map(|j| j.limits.map_or(1.0, |l| l.lower));
    let upper = description
        .joints
        .iter()
        .map(|j| j.limits.map_or(-1.0, |l| l.upper));
    let from_data = (0..n).map(|i| f64::from(data.get(i).copied().unwrap_or(7)) - 128.0);
    for q in [
        vec![0.0; n],
        lower.collect(),
        upper.collect(),
        from_data.collect(),
    ] {
        let pose = chain.end_pose(&q).expect("one value per joint");
        let matrix = pose.to_homogeneous();
        assert!(
            matrix.iter().all(|x| x.is_finite()),
            "forward kinematics at {q:?} is not finite: {matrix}"
        );
    }
}

/// The constant-expression evaluator on `text`: no panic; a value is finite; an error points inside
/// the text (its offset and width within the characters, or just past the end for "expected more").
pub fn constant_expression(text: &str) {
    let length = text.chars().count();
    match evaluate(text) {
        Ok(value) => {
            assert!(value.constant.is_finite(), "{text:?} gives {value:?}");
            if let Some(variable) = value.variable {
                assert!(variable.coefficient.is_finite(), "{text:?} gives {value:?}");
                assert!(
                    variable.offset + variable.width <= length,
                    "{text:?}: {value:?}"
                );
            }
        }
        Err(error) => {
            assert!(error.width >= 1, "{text:?}: {error:?}");
            assert!(
                error.offset + error.width <= length + 1,
                "{text:?} ({length} characters): {error:?}"
            );
            assert!(!error.message.is_empty());
        }
    }
}
