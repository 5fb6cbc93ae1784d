//! Operation counts of the generated tool pose, exactly as generated today: the KR210 needs 6
//! `sin_cos` evaluations, 49 multiplications and 26 additions; the PUMA 560 6, 48 and 24 (a
//! hand-optimised PUMA-class pose needs 48 and 23). A change in the simplification shows here. The
//! constants are checked against the generated source itself, counted independently.

use dh_runtime::OpCounts;
use robots::{Kr210, Puma560};

/// The body of `forward_parts` in `source`.
fn forward_parts(source: &str) -> &str {
    let start = source
        .find("pub fn forward_parts(")
        .expect("forward_parts is generated");
    let end = source[start..].find("\n    }\n").expect("function ends") + start;
    &source[start..end]
}

/// Counts the operations in the text of the function: binary operators are printed with spaces.
fn count(body: &str) -> OpCounts {
    let code = &body[body.find('{').expect("body")..];
    OpCounts {
        // the emitted trigonometry (also `trig::sin_cos(x).0` where only the sine is used), and
        // std's calls in case any slip in
        sin_cos: code.matches("::dh_runtime::__private::sin_cos(").count()
            + code.matches(".sin_cos()").count()
            + code.matches(".sin()").count()
            + code.matches(".cos()").count(),
        multiplications: code.matches(" * ").count(),
        // angle arguments like `(q[1] + q[2])` are additions too
        additions: code.matches(" + ").count() + code.matches(" - ").count(),
    }
}

#[test]
fn kr210_and_puma560_cost_exactly_what_they_cost_today() {
    let counts = |sin_cos, multiplications, additions| OpCounts {
        sin_cos,
        multiplications,
        additions,
    };
    // the PUMA's 24 additions: the hand-optimised pose's 23 and the `q2 + q3` of its sum angle
    for (robot, generated, expected) in [
        ("KR210", Kr210::OP_COUNTS, counts(6, 49, 26)),
        ("PUMA 560", Puma560::OP_COUNTS, counts(6, 48, 24)),
    ] {
        assert_eq!(generated, expected, "{robot}");
    }
}

#[test]
fn counts_agree_with_the_generated_source() {
    for (source, counts) in [
        (Kr210::GENERATED_SOURCE, Kr210::OP_COUNTS),
        (Puma560::GENERATED_SOURCE, Puma560::OP_COUNTS),
    ] {
        let found = count(forward_parts(source));
        assert_eq!(found, counts);
    }
}

/// The body of the `Jacobian` impl's `fn_name` in `source`.
fn jacobian_function<'a>(source: &'a str, fn_name: &str) -> &'a str {
    let start = source
        .find(&format!("fn {fn_name}("))
        .expect("the Jacobian impl is generated");
    let end = source[start..].find("\n    }\n").expect("function ends") + start;
    &source[start..end]
}

/// The KR210's Jacobian costs 5 `sin_cos` (q6 does not move the tool point or any axis), 74
/// multiplications and 47 additions; with the pose (`forward_with_jacobian`) 6, 99 and 59, against
/// the pose's own 6, 49 and 26: the Jacobian shares the pose's sines, cosines and subexpressions.
#[test]
fn kr210_jacobian_costs_exactly_what_it_costs_today() {
    let counts = |sin_cos, multiplications, additions| OpCounts {
        sin_cos,
        multiplications,
        additions,
    };
    let source = Kr210::GENERATED_SOURCE;
    assert_eq!(Kr210::JACOBIAN_OP_COUNTS, counts(5, 74, 47));
    assert_eq!(
        count(jacobian_function(source, "jacobian")),
        Kr210::JACOBIAN_OP_COUNTS
    );
    assert_eq!(
        count(jacobian_function(source, "forward_with_jacobian")),
        counts(6, 99, 59)
    );
    assert_eq!(
        count(jacobian_function(Puma560::GENERATED_SOURCE, "jacobian")),
        Puma560::JACOBIAN_OP_COUNTS
    );
}
