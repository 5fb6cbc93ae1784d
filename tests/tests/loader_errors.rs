//! The loader's answers to wrong descriptions: one test per kind of rejected input, each checking
//! the exact `line:column`, the key and the message of the rendered error. And the reference
//! robot, `robots/kr210.yaml`, which must load to exactly the write-up's DH table.

use std::f64::consts::{FRAC_PI_2, PI};

use dh_runtime::{Convention, Description, Elementary, IkMode, JointKind, LoadError};
use dh_tests::robot_file;

const ORIGIN: &str = "arm.yaml";

/// A two-joint arm with `row` as its second joint (line 4).
fn with_second_row(row: &str) -> String {
    format!(
        "name: test arm\n\
         joints:\n  \
         - {{ alpha: 0, a: 0, d: 0.5, theta: q1 }}\n  \
         {row}\n"
    )
}

fn load(yaml: &str) -> Result<Description, LoadError> {
    Description::from_yaml_str(yaml, ORIGIN)
}

fn rejected(yaml: &str) -> (LoadError, String) {
    match load(yaml) {
        Ok(description) => panic!("accepted:\n{yaml}\nas {description:?}"),
        Err(error) => {
            let rendered = error.to_string();
            (error, rendered)
        }
    }
}

/// Asserts that the file's only problem is at `line:column`, about `key`, with a message
/// containing every fragment; returns the rendering for further checks.
fn assert_single(yaml: &str, line: usize, column: usize, key: &str, fragments: &[&str]) -> String {
    let (error, rendered) = rejected(yaml);
    assert_eq!(
        error.diagnostics.len(),
        1,
        "expected one problem:\n{rendered}"
    );
    assert_located(&rendered, line, column, key, fragments);
    rendered
}

fn assert_located(rendered: &str, line: usize, column: usize, key: &str, fragments: &[&str]) {
    let place = format!("--> {ORIGIN}:{line}:{column}\n");
    assert!(rendered.contains(&place), "no `{place}` in:\n{rendered}");
    if !key.is_empty() {
        let key = format!("`{key}`");
        assert!(rendered.contains(&key), "no {key} in:\n{rendered}");
    }
    for fragment in fragments {
        assert!(
            rendered.contains(fragment),
            "no `{fragment}` in:\n{rendered}"
        );
    }
}

#[test]
fn kr210_loads_to_the_writeup_table() {
    let robot = robot_file("kr210.yaml");
    assert_eq!(robot.name, "KUKA KR210");
    assert_eq!(robot.convention, Convention::Modified);
    assert_eq!(robot.ik, IkMode::Closed);
    assert!(robot.base.is_empty());

    // (alpha_{i-1}, a_{i-1}, d_i, theta offset, limits in degrees, velocity in degrees per second)
    let table = [
        (0.0, 0.0, 0.75, 0.0, (-185.0, 185.0), 123.0),
        (-FRAC_PI_2, 0.35, 0.0, -FRAC_PI_2, (-45.0, 85.0), 115.0),
        (0.0, 1.25, 0.0, 0.0, (-210.0, 65.0), 112.0),
        (-FRAC_PI_2, -0.054, 1.5, 0.0, (-350.0, 350.0), 179.0),
        (FRAC_PI_2, 0.0, 0.0, 0.0, (-125.0, 125.0), 172.0),
        (-FRAC_PI_2, 0.0, 0.0, 0.0, (-350.0, 350.0), 219.0),
    ];
    assert_eq!(robot.dof(), table.len());
    for (i, (joint, &(alpha, a, d, theta, (lower, upper), velocity))) in
        robot.joints.iter().zip(&table).enumerate()
    {
        assert_eq!(joint.name, format!("joint_{}", i + 1));
        assert_eq!(joint.kind, JointKind::Revolute);
        assert_eq!(joint.sign, 1.0);
        assert_eq!(
            (joint.alpha, joint.a, joint.d, joint.theta),
            (alpha, a, d, theta),
            "row {}",
            i + 1
        );
        let limits = joint.limits.expect("limits");
        assert_eq!(
            (limits.lower, limits.upper),
            (f64::to_radians(lower), f64::to_radians(upper))
        );
        assert_eq!(joint.velocity, Some(f64::to_radians(velocity)));
    }
    assert_eq!(
        robot.tool[..],
        [
            Elementary::Tz(0.303),
            Elementary::Rz(PI),
            Elementary::Ry(-FRAC_PI_2)
        ]
    );
}

#[test]
fn byte_order_mark_and_crlf_line_ends_are_accepted() {
    let kr210 = include_str!("../../robots/kr210.yaml");
    let reference = load(kr210).unwrap_or_else(|e| panic!("{e}"));
    let with_bom = format!("\u{feff}{kr210}");
    assert_eq!(load(&with_bom).unwrap_or_else(|e| panic!("{e}")), reference);
    let crlf = kr210.replace('\n', "\r\n");
    assert_eq!(load(&crlf).unwrap_or_else(|e| panic!("{e}")), reference);
    let crlf_bad =
        with_second_row("- { alpha: pi//2, a: 0, d: 0, theta: q2 }").replace('\n', "\r\n");
    let (_, rendered) = rejected(&crlf_bad);
    assert_located(&rendered, 4, 17, "joints[2].alpha", &["found `pi//2`"]);
    assert!(!rendered.contains('\r'), "{rendered:?}");
}

#[test]
fn joint_variable_forms_and_defaults() {
    let robot = load(
        "name: forms\n\
         convention: standard\n\
         ik: numeric\n\
         joints:\n\
         \x20 - { alpha: 0, a: 0, d: 0, theta: pi/2 + q1 }\n\
         \x20 - { alpha: 0, a: 0, d: 0, theta: -q2 }\n\
         \x20 - { name: slide, type: prismatic, alpha: 90deg, a: 0, d: 0.1 - q3, theta: (45/2)deg }\n\
         \x20 - alpha: 0\n\
         \x20   a: 0.1\n\
         \x20   d: 0\n\
         \x20   theta: \"q4 - pi/2\"\n\
         base:\n\
         \x20 - tz: 0.4\n",
    )
    .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(robot.convention, Convention::Standard);
    assert_eq!(robot.ik, IkMode::Numeric);
    let j = &robot.joints;
    assert_eq!((j[0].sign, j[0].theta), (1.0, FRAC_PI_2));
    assert_eq!((j[1].sign, j[1].theta), (-1.0, 0.0));
    assert_eq!(
        (j[2].name.as_ref(), j[2].kind, j[2].sign, j[2].d),
        ("slide", JointKind::Prismatic, -1.0, 0.1)
    );
    assert_eq!((j[2].alpha, j[2].theta), (FRAC_PI_2, 22.5_f64.to_radians()));
    assert_eq!(
        (j[3].name.as_ref(), j[3].theta, j[3].limits),
        ("joint_4", -FRAC_PI_2, None)
    );
    assert_eq!(robot.base[..], [Elementary::Tz(0.4)]);
}

#[test]
fn unknown_key_in_a_joint_suggests_the_near_miss() {
    let rendered = assert_single(
        &with_second_row("- { alpah: 0, a: 0, d: 0, theta: q2 }"),
        4,
        7,
        "joints[2].alpah",
        &[
            "error: unknown key `alpah`, expected one of `alpha`, `a`, `d`, `theta`, `name`, `type`, `limits`, `velocity`",
            "^^^^^ did you mean `alpha`?",
        ],
    );
    // The misspelt key is not reported a second time as a missing `alpha`.
    assert!(!rendered.contains("missing"), "{rendered}");
}

#[test]
fn unknown_key_that_is_another_word_for_a_known_one() {
    let rendered = assert_single(
        &with_second_row("- { alpha: 0, length: 0.4, d: 0, theta: q2 }"),
        4,
        17,
        "joints[2].length",
        &["unknown key `length`", "did you mean `a`?"],
    );
    assert!(!rendered.contains("missing"), "{rendered}");
}

#[test]
fn unknown_top_level_key() {
    assert_single(
        "name: x\njoint:\n  - { alpha: 0, a: 0, d: 0, theta: q1 }\n",
        2,
        1,
        "joint",
        &["unknown key `joint`, expected one of `name`, `convention`, `ik`, `free`, `joints`, `base`, `tool`", "did you mean `joints`?"],
    );
}

#[test]
fn free_on_an_arm_without_seven_joints() {
    assert_single(
        "name: x\nfree: j1\njoints:\n  - { name: j1, alpha: 0, a: 0, d: 0, theta: q1 }\n",
        2,
        7,
        "free",
        &["`free:` names the joint a 7-joint arm's closed form leaves free; this arm has 1 joints"],
    );
}

#[test]
fn free_names_a_joint() {
    let seven: String = (1..=7)
        .map(|i| format!("  - {{ name: j{i}, alpha: 0, a: 0, d: 0, theta: q{i} }}\n"))
        .collect();
    let robot = dh_runtime::Description::from_yaml_str(
        &format!("name: x\nfree: j7\njoints:\n{seven}"),
        "x.yaml",
    )
    .unwrap();
    assert_eq!(robot.free, dh_runtime::Free::Joint(6));
    assert_single(
        &format!("name: x\nfree: j8\njoints:\n{seven}"),
        2,
        7,
        "free",
        &["unknown joint name `j8`, expected `j1`, `j2`"],
    );
}

#[test]
fn a_mapping_where_a_number_is_expected() {
    assert_single(
        &with_second_row("- { alpha: { x: 1 }, a: 0, d: 0, theta: q2 }"),
        4,
        14,
        "joints[2].alpha",
        &["expected an angle like `-pi/2` or `90deg`, found a mapping"],
    );
}

#[test]
fn joints_that_are_not_a_list() {
    assert_single(
        "name: x\njoints: 6\n",
        2,
        9,
        "joints",
        &["expected a list of joints for `joints`, found `6`"],
    );
    assert_single(
        &with_second_row("- [0, 0, 0, q2]"),
        4,
        5,
        "joints[2]",
        &["expected joint 2 as a mapping, found a list"],
    );
}

#[test]
fn malformed_expression_points_inside_the_value() {
    assert_single(
        &with_second_row("- { alpha: pi//2, a: 0, d: 0, theta: q2 }"),
        4,
        17,
        "joints[2].alpha",
        &[
            "expected an angle like `-pi/2` or `90deg`, found `pi//2`",
            "^ expected a number, `pi`, or `(`, found `/`",
        ],
    );
    assert_single(
        &with_second_row("- { alpha: 0, a: 2 * foo, d: 0, theta: q2 }"),
        4,
        24,
        "joints[2].a",
        &[
            "expected a length in metres",
            "found `2 * foo`",
            "^^^ unknown name `foo`",
        ],
    );
    assert_single(
        &with_second_row("- { alpha: 0, a: 0, d: 0, theta: \"q2 - (pi/2\" }"),
        4,
        47,
        "joints[2].theta",
        &["expected `)` to close the `(`"],
    );
}

#[test]
fn missing_joint_variable() {
    assert_single(
        &with_second_row("- { alpha: 0, a: 0, d: 0.2, theta: pi/2 }"),
        4,
        38,
        "joints[2].theta",
        &[
            "joint 2 has no joint variable `q2`",
            "write `theta: q2`",
            "`d: q2` for a prismatic one",
        ],
    );
}

#[test]
fn joint_variable_in_both_theta_and_d() {
    assert_single(
        &with_second_row("- { alpha: 0, a: 0, d: q2, theta: q2 }"),
        4,
        37,
        "joints[2].theta",
        &["joint 2 has its joint variable in both `theta` and `d`"],
    );
}

#[test]
fn joint_variable_twice_in_one_value() {
    assert_single(
        &with_second_row("- { alpha: 0, a: 0, d: 0, theta: q2 + q2 }"),
        4,
        41,
        "joints[2].theta",
        &["found `q2 + q2`", "the joint variable appears twice"],
    );
}

#[test]
fn joint_variable_in_the_wrong_field() {
    assert_single(
        &with_second_row("- { alpha: q2, a: 0, d: 0, theta: q2 }"),
        4,
        14,
        "joints[2].alpha",
        &[
            "the joint variable `q2` cannot appear in `joints[2].alpha`",
            "only `theta` (revolute joint) or `d` (prismatic joint)",
        ],
    );
    assert_single(
        &with_second_row("- { alpha: 0, a: 0, d: 0, theta: q2, limits: [-q2, 1] }"),
        4,
        50,
        "joints[2].limits",
        &["cannot appear in `joints[2].limits`"],
    );
    // The variable moved out of `theta` is one mistake, not also a missing variable.
    assert_single(
        &with_second_row("- { alpha: q2, a: 0, d: 0, theta: 0 }"),
        4,
        14,
        "joints[2].alpha",
        &["cannot appear in `joints[2].alpha`"],
    );
}

#[test]
fn joint_variable_with_the_wrong_index() {
    assert_single(
        &with_second_row("- { alpha: 0, a: 0, d: 0, theta: q3 - pi/2 }"),
        4,
        36,
        "joints[2].theta",
        &[
            "joint 2 uses the wrong joint variable `q3`",
            "^^ expected `q2`",
        ],
    );
}

#[test]
fn joint_variable_scaled_or_squared() {
    assert_single(
        &with_second_row("- { alpha: 0, a: 0, d: 0, theta: 2*q2 }"),
        4,
        38,
        "joints[2].theta",
        &[
            "must enter `theta` as `q2` or `-q2`, plus or minus a constant",
            "multiplied by 2",
        ],
    );
    assert_single(
        &with_second_row("- { alpha: 0, a: 0, d: 0, theta: q2*q2 }"),
        4,
        38,
        "joints[2].theta",
        &["cannot multiply itself"],
    );
}

#[test]
fn type_disagreeing_with_the_variable() {
    assert_single(
        &with_second_row("- { type: prismatic, alpha: 0, a: 0, d: 0, theta: q2 }"),
        4,
        13,
        "joints[2].type",
        &["joint 2 is declared `prismatic`, but its joint variable is in `theta`"],
    );
    assert_single(
        &with_second_row("- { type: rotary, alpha: 0, a: 0, d: 0, theta: q2 }"),
        4,
        13,
        "joints[2].type",
        &["unknown joint type `rotary`, expected `revolute` or `prismatic`"],
    );
}

#[test]
fn limits_reversed_or_malformed() {
    assert_single(
        &with_second_row("- { alpha: 0, a: 0, d: 0, theta: q2, limits: [85deg, -45deg] }"),
        4,
        49,
        "joints[2].limits",
        &["the lower limit must be below the upper limit, found [85deg, -45deg]"],
    );
    assert_single(
        &with_second_row("- { alpha: 0, a: 0, d: 0, theta: q2, limits: [1, 1] }"),
        4,
        49,
        "joints[2].limits",
        &["lower limit must be below"],
    );
    assert_single(
        &with_second_row("- { alpha: 0, a: 0, d: 0, theta: q2, limits: [1] }"),
        4,
        48,
        "joints[2].limits",
        &["expected `[lower, upper]`, found a list of 1"],
    );
}

#[test]
fn non_finite_values() {
    for (value, label) in [
        ("1e999", "too large to be a finite number"),
        (".nan", "not a finite number"),
        (".inf", "not a finite number"),
        ("-.inf", "not a finite number"),
    ] {
        assert_single(
            &with_second_row(&format!("- {{ alpha: 0, a: {value}, d: 0, theta: q2 }}")),
            4,
            20,
            "joints[2].a",
            &[&format!("found `{value}`"), label],
        );
    }
    assert_single(
        &with_second_row("- { alpha: 0, a: 1e308 * 10, d: 0, theta: q2 }"),
        4,
        20,
        "joints[2].a",
        &["not a finite number"],
    );
}

#[test]
fn duplicate_joint_names() {
    assert_single(
        "name: x\njoints:\n  - { name: elbow, alpha: 0, a: 0, d: 0, theta: q1 }\n  - { name: elbow, alpha: 0, a: 0, d: 0, theta: q2 }\n",
        4,
        13,
        "joints[2].name",
        &["duplicate joint name `elbow`", "joint 1 (line 3) has the same name"],
    );
    // A default name counts too.
    assert_single(
        "name: x\njoints:\n  - { alpha: 0, a: 0, d: 0, theta: q1 }\n  - { name: joint_1, alpha: 0, a: 0, d: 0, theta: q2 }\n",
        4,
        13,
        "joints[2].name",
        &["duplicate joint name `joint_1`"],
    );
}

#[test]
fn no_joints() {
    assert_single(
        "name: x\njoints: []\n",
        2,
        9,
        "joints",
        &["the robot has no joints"],
    );
}

#[test]
fn too_many_joints() {
    let rows = |n: usize| -> String {
        (1..=n)
            .map(|i| format!("  - {{ alpha: 0, a: 0.1, d: 0, theta: q{i} }}\n"))
            .collect()
    };
    let robot =
        load(&format!("name: snake\njoints:\n{}", rows(64))).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(robot.dof(), 64);
    assert_single(
        &format!("name: snake\njoints:\n{}", rows(65)),
        67,
        5,
        "joints",
        &["at most 64 joints are supported, found 65"],
    );
}

#[test]
fn missing_required_keys() {
    assert_single(
        "joints:\n  - { alpha: 0, a: 0, d: 0, theta: q1 }\n",
        1,
        1,
        "name",
        &["the description is missing the required key `name`"],
    );
    assert_single(
        &with_second_row("- { alpha: 0, theta: q2 }"),
        4,
        5,
        "joints[2]",
        &["`joints[2]` is missing the required keys `a` and `d`"],
    );
}

#[test]
fn tool_items_with_zero_or_two_keys() {
    let tool = |items: &str| {
        format!(
            "{}tool:\n{items}",
            with_second_row("- { alpha: 0, a: 0, d: 0, theta: q2 }")
        )
    };
    assert_single(
        &tool("  - tz: 0.1\n  - { rz: pi, ry: 1 }\n"),
        7,
        15,
        "tool[2].ry",
        &[
            "one transform per list item, found `ry` together with `rz`",
            "write each as its own item",
        ],
    );
    assert_single(
        &tool("  - {}\n"),
        6,
        5,
        "tool[1]",
        &["expected a transform", "found an empty mapping"],
    );
    assert_single(
        &tool("  - tk: 1\n"),
        6,
        5,
        "tool[1].tk",
        &[
            "unknown key `tk`, expected one of `tx`, `ty`, `tz`, `rx`, `ry`, `rz`",
            "did you mean `tx`?",
        ],
    );
    assert_single(
        &tool("  - tz 0.3\n"),
        6,
        5,
        "tool[1]",
        &["expected a transform", "found `tz 0.3`"],
    );
    assert_single(
        &tool("  - tz: 10deg\n"),
        6,
        9,
        "tool[1].tz",
        &["found the angle `10deg`"],
    );
}

#[test]
fn duplicate_keys() {
    assert_single(
        &with_second_row("- { alpha: 0, a: 0, d: 0, theta: q2, a: 1 }"),
        4,
        40,
        "joints[2].a",
        &["duplicate key `a`", "`a` is already given on line 4"],
    );
}

#[test]
fn unknown_convention_and_ik_mode() {
    let yaml = "name: x\nconvention: modifed\nik: analytic\njoints:\n  - { alpha: 0, a: 0, d: 0, theta: q1 }\n";
    let (error, rendered) = rejected(yaml);
    assert_eq!(error.diagnostics.len(), 2, "{rendered}");
    assert_located(
        &rendered,
        2,
        13,
        "convention",
        &[
            "unknown convention `modifed`, expected `modified` or `standard`",
            "did you mean `modified`?",
        ],
    );
    assert_located(
        &rendered,
        3,
        5,
        "ik",
        &["unknown inverse kinematics mode `analytic`, expected `closed`, `numeric` or `none`"],
    );
}

#[test]
fn degrees_in_a_length_and_bad_velocities() {
    assert_single(
        &with_second_row("- { alpha: 0, a: 90deg, d: 0, theta: q2 }"),
        4,
        20,
        "joints[2].a",
        &["found the angle `90deg`"],
    );
    assert_single(
        &with_second_row("- { alpha: 0, a: 0, d: 0, theta: q2, velocity: -1 }"),
        4,
        50,
        "joints[2].velocity",
        &["a velocity limit must be positive"],
    );
}

#[test]
fn units_other_than_deg() {
    let tool = "name: x\njoints:\n  - { alpha: 0, a: 0, d: 0, theta: q1 }\ntool:\n  - tz: 0.1m\n";
    assert_single(
        tool,
        5,
        12,
        "tool[1].tz",
        &[
            "found `0.1m`",
            "^ lengths are plain numbers in metres; drop the unit",
        ],
    );
}

#[test]
fn tab_indentation() {
    assert_single(
        "name: x\njoints:\n\t- { alpha: 0, a: 0, d: 0, theta: q1 }\n",
        3,
        1,
        "",
        &["a tab indents this line; YAML indents with spaces"],
    );
}

#[test]
fn yaml_syntax_error() {
    let yaml = "name: x\njoints:\n  - { alpha: 0, a: 0, d: 0, theta: q1, limits: [-1, 1 }\n";
    let (error, rendered) = rejected(yaml);
    assert_eq!(error.diagnostics.len(), 1, "{rendered}");
    assert!(
        rendered.starts_with("error: invalid YAML: did not find expected ',' or ']'"),
        "{rendered}"
    );
    assert!(rendered.contains("--> arm.yaml:3:55\n"), "{rendered}");
    assert!(
        rendered.contains("while parsing a flow sequence that starts at line 3, column 48"),
        "{rendered}"
    );
}

#[test]
fn empty_and_non_mapping_documents() {
    assert_single("", 1, 1, "", &["the description is empty"]);
    let (_, rendered) = rejected("- 1\n- 2\n");
    assert_located(
        &rendered,
        1,
        1,
        "",
        &["expected a mapping with `name` and `joints`, found a list"],
    );
}

#[test]
fn every_independent_problem_is_reported_in_file_order() {
    let yaml = "name: x\n\
                joints:\n\
                \x20 - { alpah: 0, a: 0, d: 0, theta: q1 }\n\
                \x20 - { alpha: pi//2, a: 0, d: 0, theta: q3 }\n\
                \x20 - { alpha: 0, a: 0, d: 0, theta: q3, limits: [2, 1] }\n\
                tool:\n\
                \x20 - { tz: 1, rz: 2 }\n";
    let (error, rendered) = rejected(yaml);
    let places: Vec<(usize, usize)> = error
        .diagnostics
        .iter()
        .map(|d| (d.line, d.column))
        .collect();
    assert_eq!(
        places,
        [(3, 7), (4, 17), (4, 40), (5, 49), (7, 14)],
        "{rendered}"
    );
    // One rustc-style block per problem.
    assert_eq!(rendered.matches("error: ").count(), 5, "{rendered}");
}

#[test]
fn block_style_values_are_located_too() {
    let yaml = "name: x\njoints:\n  - alpha: 0\n    a: 0\n    d: 0\n    theta: q1 -\n";
    assert_single(
        yaml,
        6,
        16,
        "joints[1].theta",
        &["found `q1 -`", "found the end of the value"],
    );
}

#[test]
fn missing_file_is_an_error_with_the_path() {
    let error = Description::from_file("no/such/robot.yaml").unwrap_err();
    assert_eq!(error.diagnostics.len(), 1);
    assert_eq!(error.diagnostics[0].line, 0);
    let rendered = error.to_string();
    assert!(
        rendered.starts_with("error: cannot read the robot description `no/such/robot.yaml`"),
        "{rendered}"
    );
    assert!(rendered.contains("--> no/such/robot.yaml\n"), "{rendered}");
}

#[test]
fn unreadable_file_is_an_error_naming_it_as_given() {
    let directory = env!("CARGO_MANIFEST_DIR");
    let error = Description::from_file_named(directory, "robots/arm.yaml").unwrap_err();
    assert_eq!(error.diagnostics[0].line, 0);
    let rendered = error.to_string();
    assert!(rendered.contains("--> robots/arm.yaml\n"), "{rendered}");
    assert!(
        rendered.contains(&format!("cannot read the robot description `{directory}`")),
        "{rendered}"
    );
}

#[test]
fn values_beyond_any_arm_are_rejected() {
    // 1e308 is finite, but two such links overflow forward kinematics to infinity.
    let rendered = assert_single(
        &with_second_row("- { alpha: 0, a: 1e308, d: 0, theta: q2 }"),
        4,
        20,
        "joints[2].a",
        &["expected a length in metres", "1e308 is beyond any arm"],
    );
    assert!(rendered.contains("at most 1e6"), "{rendered}");
    assert_single(
        &with_second_row("- { alpha: 0, a: 0, d: 0, theta: q2, limits: [-2e6, 1] }"),
        4,
        49,
        "joints[2].limits",
        &["expected an angle", "2e6 is beyond any arm"],
    );
    assert!(load(&with_second_row(
        "- { alpha: 0, a: 999999, d: 0, theta: q2 }"
    ))
    .is_ok());
}
