//! Golden test: the KR210's simplified link matrices, as the macro documents them
//! (`Kr210::SYMBOLIC_TEXT`), equal the write-up's Figure 2 entry by entry, and `T_0_3` uses the
//! q2 + q3 sum.

use robots::Kr210;

/// The matrix called `name` in `text`, as rows of trimmed entries.
fn matrix(text: &str, name: &str) -> Vec<Vec<String>> {
    let header = format!("{name} =\n");
    let start = text
        .find(&header)
        .unwrap_or_else(|| panic!("{name} missing from:\n{text}"))
        + header.len();
    text[start..]
        .lines()
        .take(4)
        .map(|line| {
            let inner = line.trim().trim_start_matches('[').trim_end_matches(']');
            inner
                .split(',')
                .map(|cell| cell.trim().to_string())
                .collect()
        })
        .collect()
}

fn assert_matrix(name: &str, expected: [[&str; 4]; 4]) {
    let found = matrix(Kr210::SYMBOLIC_TEXT, name);
    for (i, row) in expected.iter().enumerate() {
        for (j, cell) in row.iter().enumerate() {
            assert_eq!(found[i][j], *cell, "{name} entry ({}, {})", i + 1, j + 1);
        }
    }
}

const BOTTOM: [&str; 4] = ["0", "0", "0", "1"];

#[test]
fn link_matrices_equal_figure_2() {
    assert_matrix(
        "T_0_1",
        [
            ["cos(q1)", "-sin(q1)", "0", "0"],
            ["sin(q1)", "cos(q1)", "0", "0"],
            ["0", "0", "1", "0.75"],
            BOTTOM,
        ],
    );
    // the −π/2 offset on q2 is the exact sin/cos swap, no residue
    assert_matrix(
        "T_1_2",
        [
            ["sin(q2)", "cos(q2)", "0", "0.35"],
            ["0", "0", "1", "0"],
            ["cos(q2)", "-sin(q2)", "0", "0"],
            BOTTOM,
        ],
    );
    assert_matrix(
        "T_2_3",
        [
            ["cos(q3)", "-sin(q3)", "0", "1.25"],
            ["sin(q3)", "cos(q3)", "0", "0"],
            ["0", "0", "1", "0"],
            BOTTOM,
        ],
    );
    assert_matrix(
        "T_3_4",
        [
            ["cos(q4)", "-sin(q4)", "0", "-0.054"],
            ["0", "0", "1", "1.5"],
            ["-sin(q4)", "-cos(q4)", "0", "0"],
            BOTTOM,
        ],
    );
    assert_matrix(
        "T_4_5",
        [
            ["cos(q5)", "-sin(q5)", "0", "0"],
            ["0", "0", "-1", "0"],
            ["sin(q5)", "cos(q5)", "0", "0"],
            BOTTOM,
        ],
    );
    assert_matrix(
        "T_5_6",
        [
            ["cos(q6)", "-sin(q6)", "0", "0"],
            ["0", "0", "1", "0"],
            ["-sin(q6)", "-cos(q6)", "0", "0"],
            BOTTOM,
        ],
    );
    assert_matrix(
        "T_6_G",
        [
            ["1", "0", "0", "0"],
            ["0", "1", "0", "0"],
            ["0", "0", "1", "0.303"],
            BOTTOM,
        ],
    );
}

/// Figure 3's correction R_Z(π)·R_Y(−π/2), computed from its unsimplified matrices (the printed
/// simplified R_Y has a 1 at (3,3) that must be 0, and the printed R_Z a 1 at (2,2) that must be −1).
#[test]
fn tool_correction_equals_figure_3_product() {
    assert_matrix(
        "T_G_tool",
        [
            ["0", "0", "1", "0"],
            ["0", "-1", "0", "0"],
            ["1", "0", "0", "0"],
            BOTTOM,
        ],
    );
}

#[test]
fn t_0_3_uses_the_sum_angle() {
    let t03 = matrix(Kr210::SYMBOLIC_TEXT, "T_0_3");
    assert_eq!(t03[0][0], "cos(q1)*sin(q2 + q3)");
    assert_eq!(t03[0][1], "cos(q1)*cos(q2 + q3)");
    assert_eq!(t03[2][0], "cos(q2 + q3)");
    assert_eq!(t03[2][1], "-sin(q2 + q3)");
    assert_eq!(t03[2][3], "1.25*cos(q2) + 0.75");
    let rotation_and_translation: String = t03.iter().flatten().cloned().collect();
    assert!(
        !rotation_and_translation.contains("(q3)"),
        "no lone q3 left: {t03:?}"
    );
}

#[test]
fn latex_has_the_same_matrices() {
    let latex = Kr210::SYMBOLIC_LATEX;
    assert!(latex.starts_with("\\begin{aligned}"));
    assert!(latex.contains(
        "T_{1,2} &= \\begin{bmatrix} \\sin(q_{2}) & \\cos(q_{2}) & 0 & 0.35 \\\\ 0 & 0 & 1 & 0 \\\\ \
         \\cos(q_{2}) & -\\sin(q_{2}) & 0 & 0 \\\\ 0 & 0 & 0 & 1 \\end{bmatrix}"
    ));
    assert!(latex.contains("\\cos(q_{1}) \\sin(q_{2} + q_{3})"));
}
