//! The numeric chain reproduces the write-up's Figure 2: the KR210's per-link matrices T₀₁ … T₆G,
//! written out here by hand from the write-up, at several joint values; plus the frame list and the
//! gripper correction built from them.

use dh_runtime::nalgebra::{Isometry3, Matrix4};
use dh_runtime::Chain;
use robots::Kr210;

fn kr210() -> Chain {
    Chain::new(&Kr210::DESCRIPTION)
}

/// The write-up's simplified T_{i-1,i} for row `index` (0-based) at joint value `q`.
fn figure2(index: usize, q: f64) -> Matrix4<f64> {
    let (s, c) = q.sin_cos();
    let rows = match index {
        0 => [[c, -s, 0.0, 0.0], [s, c, 0.0, 0.0], [0.0, 0.0, 1.0, 0.75]],
        1 => [[s, c, 0.0, 0.35], [0.0, 0.0, 1.0, 0.0], [c, -s, 0.0, 0.0]],
        2 => [[c, -s, 0.0, 1.25], [s, c, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0]],
        3 => [
            [c, -s, 0.0, -0.054],
            [0.0, 0.0, 1.0, 1.5],
            [-s, -c, 0.0, 0.0],
        ],
        4 => [[c, -s, 0.0, 0.0], [0.0, 0.0, -1.0, 0.0], [s, c, 0.0, 0.0]],
        5 => [[c, -s, 0.0, 0.0], [0.0, 0.0, 1.0, 0.0], [-s, -c, 0.0, 0.0]],
        _ => unreachable!("the KR210 has six rows"),
    };
    homogeneous(rows)
}

fn homogeneous(rows: [[f64; 4]; 3]) -> Matrix4<f64> {
    Matrix4::new(
        rows[0][0], rows[0][1], rows[0][2], rows[0][3], //
        rows[1][0], rows[1][1], rows[1][2], rows[1][3], //
        rows[2][0], rows[2][1], rows[2][2], rows[2][3], //
        0.0, 0.0, 0.0, 1.0,
    )
}

fn max_entry_difference(a: &Matrix4<f64>, b: &Matrix4<f64>) -> f64 {
    (a - b).abs().max()
}

const JOINT_VALUES: [f64; 7] = [0.0, 0.3, -0.7, 1.0, 2.5, -3.0, std::f64::consts::FRAC_PI_2];

#[test]
fn per_link_matrices_match_figure_2() {
    let chain = kr210();
    for index in 0..6 {
        for &q in &JOINT_VALUES {
            let link = chain.link_transform(index, q).unwrap().to_homogeneous();
            let expected = figure2(index, q);
            let difference = max_entry_difference(&link, &expected);
            assert!(
                difference < 1e-15,
                "T{index}{} at q = {q}: chain\n{link}differs from Figure 2\n{expected}by {difference:e}",
                index + 1
            );
        }
    }
    assert!(chain.link_transform(6, 0.0).is_none());
}

#[test]
fn gripper_row_and_correction_form_the_tool() {
    // T₆G of Figure 2 followed by the correction R_Z(π)·R_Y(−π/2) (with the write-up's typos fixed:
    // cos π = −1 and R_Y's entry (3, 3) = 0).
    let t6g = homogeneous([
        [1.0, 0.0, 0.0, 0.0],
        [0.0, 1.0, 0.0, 0.0],
        [0.0, 0.0, 1.0, 0.303],
    ]);
    let correction = homogeneous([
        [0.0, 0.0, 1.0, 0.0],
        [0.0, -1.0, 0.0, 0.0],
        [1.0, 0.0, 0.0, 0.0],
    ]);
    let expected = t6g * correction;
    let tool = kr210().tool().to_homogeneous();
    assert!(
        max_entry_difference(&tool, &expected) < 1e-15,
        "tool\n{tool}"
    );
}

#[test]
fn frames_are_the_running_products_of_the_link_matrices() {
    let chain = kr210();
    let q = [0.4, -0.3, 0.2, 1.1, -0.8, 2.0];
    let frames = chain.frames(&q).unwrap();
    assert_eq!(frames.len(), 8, "base, six joint frames, tool");
    let mut expected = Matrix4::identity();
    assert!(max_entry_difference(&frames[0].to_homogeneous(), &expected) < 1e-15);
    for (i, &qi) in q.iter().enumerate() {
        expected *= figure2(i, qi);
        let frame = frames[i + 1].to_homogeneous();
        assert!(
            max_entry_difference(&frame, &expected) < 1e-14,
            "frame {}",
            i + 1
        );
    }
    let end = chain.end_pose(&q).unwrap();
    assert_eq!(frames[7], end);
    assert_eq!(frames[6] * chain.tool(), end);
}

#[test]
fn wrong_joint_counts_are_errors_not_panics() {
    let chain = kr210();
    let short = [0.0; 5];
    let long = [0.0; 7];
    for q in [&short[..], &long[..]] {
        let error = chain.end_pose(q).unwrap_err();
        assert_eq!((error.expected, error.found), (6, q.len()));
        assert!(chain.frames(q).is_err());
        assert!(chain.jacobian(q).is_err());
        assert!(chain
            .inverse_numeric(&Isometry3::identity(), q, &Default::default())
            .is_err());
    }
    assert_eq!(
        chain.end_pose(&short).unwrap_err().to_string(),
        "expected 6 joint values (one per joint of the chain), got 5"
    );
}
