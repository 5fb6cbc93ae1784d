//! The `dh` command-line tool, run as a user runs it: every subcommand on real inputs, the numbers
//! checked against the numeric chain of the robot's own YAML description.

use std::path::PathBuf;

use assert_cmd::Command;
use dh_runtime::nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion};
use dh_runtime::{Chain, Description};
use serde_json::Value;

fn dh() -> Command {
    Command::cargo_bin("dh").expect("the dh binary is built for the tests")
}

/// Runs `dh args…`, expecting success, and returns standard output.
fn run_ok(args: &[&str]) -> String {
    let output = dh().args(args).output().expect("dh runs");
    assert!(
        output.status.success(),
        "dh {args:?} failed: {}",
        String::from_utf8_lossy(&output.stderr)
    );
    String::from_utf8(output.stdout).expect("UTF-8 output")
}

/// Runs `dh args…`, expecting failure, and returns standard error.
fn run_err(args: &[&str]) -> String {
    let output = dh().args(args).output().expect("dh runs");
    assert!(!output.status.success(), "dh {args:?} should fail");
    let stderr = String::from_utf8(output.stderr).expect("UTF-8 output");
    assert!(
        !stderr.contains("panicked"),
        "dh {args:?} panicked: {stderr}"
    );
    stderr
}

fn json(text: &str) -> Value {
    serde_json::from_str(text).unwrap_or_else(|e| panic!("not JSON ({e}): {text}"))
}

fn kr210_chain() -> Chain {
    Chain::new(&robots::Kr210::DESCRIPTION)
}

/// The pose in a JSON answer (`position`, `quaternion` x y z w).
fn pose_of(value: &Value) -> Isometry3<f64> {
    let f = |v: &Value| v.as_f64().expect("a number");
    let (p, q) = (&value["position"], &value["quaternion"]);
    Isometry3::from_parts(
        Translation3::new(f(&p["x"]), f(&p["y"]), f(&p["z"])),
        UnitQuaternion::from_quaternion(Quaternion::new(
            f(&q["w"]),
            f(&q["x"]),
            f(&q["y"]),
            f(&q["z"]),
        )),
    )
}

fn joints_of(value: &Value) -> Vec<f64> {
    value
        .as_array()
        .expect("an array of joint values")
        .iter()
        .map(|v| v.as_f64().expect("a number"))
        .collect()
}

fn max_difference(a: &[f64], b: &[f64]) -> f64 {
    assert_eq!(a.len(), b.len());
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// x y z qx qy qz qw of a pose, as command-line arguments.
fn pose_args(pose: &Isometry3<f64>) -> Vec<String> {
    let (p, q) = (pose.translation.vector, pose.rotation.coords);
    [p.x, p.y, p.z, q.x, q.y, q.z, q.w]
        .iter()
        .map(|v| format!("{v:.17}"))
        .collect()
}

/// A fresh directory under the system's temporary directory.
fn temp_dir(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("dh-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).expect("temp dir");
    dir
}

const Q: [f64; 6] = [0.4, 0.3, -0.5, 1.2, 0.7, -0.9];

#[test]
fn robots_lists_every_built_in_robot() {
    let out = run_ok(&["robots"]);
    for (name, dof, ik) in [
        ("kr210", 6, "closed"),
        ("puma560", 6, "closed"),
        ("ur5", 6, "closed"),
        ("ur10e", 6, "closed"),
        ("stanford", 6, "closed"),
        ("iiwa14", 7, "closed"),
        ("panda", 7, "closed"),
        ("jaco2", 6, "numeric"),
    ] {
        let line = out
            .lines()
            .find(|l| l.starts_with(name))
            .unwrap_or_else(|| panic!("{name} missing from:\n{out}"));
        assert!(line.contains(&format!(" {dof} ")), "{line}");
        assert!(line.contains(&format!(" {ik} ")), "{line}");
    }
    assert!(out.contains("KUKA KR210"));
}

#[test]
fn fk_of_zero_is_the_kr210_zero_pose() {
    let out = json(&run_ok(&[
        "fk", "kr210", "0", "0", "0", "0", "0", "0", "--json",
    ]));
    let pose = pose_of(&out["pose"]);
    let chain = kr210_chain().end_pose(&[0.0; 6]).unwrap();
    assert!((pose.translation.vector - chain.translation.vector).norm() < 1e-12);
    assert!((pose.translation.x - 2.153).abs() < 1e-12);
    assert!(pose.translation.y.abs() < 1e-12);
    assert!((pose.translation.z - 1.946).abs() < 1e-12);
    assert!(pose.rotation.angle() < 1e-12);
    assert_eq!(
        out["pose"]["matrix"][0][3].as_f64(),
        Some(pose.translation.x)
    );
}

#[test]
fn fk_matches_the_chain_in_text_and_in_degrees() {
    let chain = kr210_chain().end_pose(&Q).unwrap();
    let degrees: Vec<String> = Q.iter().map(|v| format!("{}", v.to_degrees())).collect();
    let mut args = vec!["fk", "kr210", "--deg", "--json"];
    args.extend(degrees.iter().map(String::as_str));
    let pose = pose_of(&json(&run_ok(&args))["pose"]);
    assert!((pose.translation.vector - chain.translation.vector).norm() < 1e-12);
    assert!(pose.rotation.angle_to(&chain.rotation) < 1e-12);

    let text = run_ok(&["fk", "kr210", "0", "0", "0", "0", "0", "0"]);
    assert!(text.contains("x   2.153000"), "{text}");
    assert!(text.contains("z   1.946000"), "{text}");
    assert!(text.contains("quaternion"));
    assert!(text.contains("matrix"));
}

#[test]
fn fk_rejects_bad_input_with_a_message() {
    let e = run_err(&["fk", "kr210", "0", "0", "0"]);
    assert!(e.contains("expected 6 joint values, found 3"), "{e}");
    let e = run_err(&["fk", "kr2100", "0"]);
    assert!(e.contains("unknown robot `kr2100`"), "{e}");
    assert!(e.contains("kr210"), "{e}");
    let e = run_err(&["fk", "kr210", "0", "0", "0", "0", "0", "x"]);
    assert!(e.contains("invalid value 'x'"), "{e}");
    let output = dh()
        .args(["fk", "kr210", "0", "2", "0", "0", "0", "0"])
        .output()
        .unwrap();
    assert!(
        output.status.success(),
        "a joint outside its limits still has a pose"
    );
    let note = String::from_utf8_lossy(&output.stderr);
    assert!(
        note.contains("joint 2 (`joint_2`) = 2 is outside its limits"),
        "{note}"
    );
    let e = run_err(&["fk", "kr210", "0", "0", "0", "0", "0", "NaN"]);
    assert!(e.contains("joint 6 is not a finite number"), "{e}");
}

#[test]
fn ik_lists_every_solution_and_picks_the_nearest() {
    let chain = kr210_chain();
    let pose = chain.end_pose(&Q).unwrap();
    let mut args: Vec<String> = ["ik", "kr210", "--json", "--pose"]
        .map(String::from)
        .to_vec();
    args.extend(pose_args(&pose));
    args.push("--nearest".into());
    args.extend(Q.iter().map(|v| format!("{}", v + 0.01)));
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let out = json(&run_ok(&args));

    let solutions = out["solutions"].as_array().expect("solutions");
    assert!(solutions.len() >= 8, "{} solutions", solutions.len());
    let mut found = false;
    for s in solutions {
        let q = joints_of(&s["joints"]);
        found |= max_difference(&q, &Q) < 1e-9;
        let reached = chain.end_pose(&q).unwrap();
        assert!((reached.translation.vector - pose.translation.vector).norm() < 1e-9);
        assert!(s["position_error"].as_f64().unwrap() < 1e-9);
        assert!(s["orientation_error"].as_f64().unwrap() < 1e-9);
        let wrist = s["branch"]["wrist"].as_str().unwrap();
        assert_eq!(wrist == "flip", q[4] < 0.0);
    }
    assert!(found, "the source joints are among the solutions");
    let nearest = joints_of(&out["nearest"]["joints"]);
    assert!(max_difference(&nearest, &Q) < 1e-9, "{nearest:?}");
    assert_eq!(out["nearest"]["branch"]["shoulder"], "front");
    assert_eq!(out["nearest"]["branch"]["elbow"], "up");
}

#[test]
fn ik_labels_the_four_arm_configurations() {
    // High over the base with the elbow folded back: all four arm configurations are within limits.
    let chain = kr210_chain();
    let source = [0.0, 0.3, -2.2, 0.0, 0.5, 0.0];
    let mut args: Vec<String> = ["ik", "kr210", "--json", "--pose"]
        .map(String::from)
        .to_vec();
    args.extend(pose_args(&chain.end_pose(&source).unwrap()));
    let args: Vec<&str> = args.iter().map(String::as_str).collect();
    let out = json(&run_ok(&args));
    // The KR210 is stretched (forearm in line with the upper arm) at q3 = -pi/2 - atan(0.054 / 1.5).
    let stretched = -std::f64::consts::FRAC_PI_2 - (0.054f64 / 1.5).atan();
    let mut seen = std::collections::BTreeSet::new();
    for s in out["solutions"].as_array().unwrap() {
        let q = joints_of(&s["joints"]);
        let branch = &s["branch"];
        let front = branch["shoulder"] == "front";
        // Paul's PUMA indicators: the elbow is up when q3 is on the zero pose's side of stretched
        // with the shoulder in front, or on the other side with the shoulder behind.
        let expect_up = (q[2] > stretched) == front;
        assert_eq!(branch["elbow"] == "up", expect_up, "{q:?}: {branch}");
        assert_eq!(front, q[0].cos() > 0.0, "{q:?}: {branch}");
        seen.insert(format!("{} {}", branch["shoulder"], branch["elbow"]));
    }
    let seen: Vec<String> = seen.into_iter().collect();
    assert_eq!(
        seen,
        [
            "\"back\" \"down\"",
            "\"back\" \"up\"",
            "\"front\" \"down\"",
            "\"front\" \"up\""
        ]
    );
}

#[test]
fn ik_rpy_and_quaternion_forms_agree() {
    let by_rpy = json(&run_ok(&[
        "ik", "kr210", "--json", "--rpy", "1.8", "0.2", "1.5", "0", "0", "0.5",
    ]));
    let q = UnitQuaternion::from_euler_angles(0.0, 0.0, 0.5);
    let by_quaternion = json(&run_ok(&[
        "ik",
        "kr210",
        "--json",
        "--pose",
        "1.8",
        "0.2",
        "1.5",
        &q.i.to_string(),
        &q.j.to_string(),
        &q.k.to_string(),
        &q.w.to_string(),
    ]));
    let (a, b) = (
        by_rpy["solutions"].as_array().unwrap(),
        by_quaternion["solutions"].as_array().unwrap(),
    );
    assert!(!a.is_empty());
    assert_eq!(a.len(), b.len());
    for (a, b) in a.iter().zip(b) {
        assert!(max_difference(&joints_of(&a["joints"]), &joints_of(&b["joints"])) < 1e-12);
        assert_eq!(a["branch"], b["branch"]);
    }
}

#[test]
fn ik_reports_unreachable_and_invalid_poses() {
    let e = run_err(&["ik", "kr210", "--pose", "9", "0", "1", "0", "0", "0", "1"]);
    assert!(e.contains("unreachable"), "{e}");
    let e = run_err(&["ik", "kr210", "--pose", "2", "0", "1", "0", "0", "0", "0"]);
    assert!(e.contains("invalid pose"), "{e}");
    let e = run_err(&["ik", "kr210"]);
    assert!(e.contains("--pose"), "{e}");
}

#[test]
fn solve_reports_bad_lines_and_solves_the_rest() {
    let chain = kr210_chain();
    let dir = temp_dir("solve");
    let good = [
        Q,
        [0.1, 0.2, 0.1, 0.3, 0.5, 0.2],
        [0.12, 0.21, 0.1, 0.3, 0.52, 0.2],
    ];
    let mut text = String::from("x,y,z,qx,qy,qz,qw\n");
    for (i, q) in good.iter().enumerate() {
        text.push_str(&pose_args(&chain.end_pose(q).unwrap()).join(","));
        text.push('\n');
        if i == 0 {
            text.push_str("1.0,2.0,oops,0,0,0,1\n"); // line 3: malformed
            text.push_str("9.0,0,1.0,0,0,0,1\n"); // line 4: out of reach
        }
    }
    let poses = dir.join("poses.csv");
    let joints = dir.join("joints.csv");
    std::fs::write(&poses, text).unwrap();
    let output = dh()
        .args(["solve", "kr210"])
        .arg(&poses)
        .arg("--out")
        .arg(&joints)
        .output()
        .unwrap();
    assert!(
        !output.status.success(),
        "a failed line makes the exit code non-zero"
    );
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.contains("poses.csv:3: column `z`: `oops` is not a number"),
        "{stderr}"
    );
    assert!(stderr.contains("poses.csv:4: pose unreachable"), "{stderr}");
    assert!(stderr.contains("3 of 5 poses solved, 2 failed"), "{stderr}");
    assert!(!stderr.contains("panicked"));

    let written = std::fs::read_to_string(&joints).unwrap();
    let rows: Vec<Vec<&str>> = written.lines().map(|l| l.split(',').collect()).collect();
    assert_eq!(rows[0][..2], ["line", "joint_1"]);
    assert_eq!(rows.len(), 6, "{written}");
    let solved: Vec<(usize, Vec<f64>)> = rows[1..]
        .iter()
        .filter(|r| !r[1].is_empty())
        .map(|r| {
            let q = r[1..7].iter().map(|v| v.parse().unwrap()).collect();
            (r[0].parse().unwrap(), q)
        })
        .collect();
    assert_eq!(
        solved.iter().map(|(line, _)| *line).collect::<Vec<_>>(),
        [2, 5, 6]
    );
    // Continuity: the first pose from the zero vector is solved near it, then each near the last.
    for ((_, q), source) in solved.iter().zip(&good) {
        let reached = chain.end_pose(q).unwrap();
        let wanted = chain.end_pose(source).unwrap();
        assert!((reached.translation.vector - wanted.translation.vector).norm() < 1e-9);
        assert!(reached.rotation.angle_to(&wanted.rotation) < 1e-9);
    }
    assert!(max_difference(&solved[1].1, &good[1]) < 1e-9);
    assert!(max_difference(&solved[2].1, &good[2]) < 1e-9);
    assert!(rows[2][7].contains("not a number"), "{written}");
}

/// Quoted fields: a comment column whose text holds commas and quotes is one field, a quoted
/// number is a number, and an error message with a comma comes back as one quoted field.
#[test]
fn solve_reads_and_writes_quoted_fields() {
    let chain = kr210_chain();
    let dir = temp_dir("solve-quoted");
    let pose = pose_args(&chain.end_pose(&Q).unwrap());
    let quoted: Vec<String> = pose.iter().map(|v| format!("\"{v}\"")).collect();
    let text = format!(
        "note,x,y,z,qx,qy,qz,qw\n\
         \"shelf, top \"\"A\"\"\",{}\n\
         plain,{}\n\
         \"bad\",1,2,\"1,5\",0,0,0,1\n",
        pose.join(","),
        quoted.join(",")
    );
    let poses = dir.join("poses.csv");
    std::fs::write(&poses, text).unwrap();
    let start: Vec<String> = Q.iter().map(|v| v.to_string()).collect();
    let output = dh()
        .args(["solve", "kr210"])
        .arg(&poses)
        .arg("--start")
        .args(&start)
        .output()
        .unwrap();
    assert!(!output.status.success());
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(
        stderr.contains("poses.csv:4: column `z`: `1,5` is not a number"),
        "{stderr}"
    );
    assert!(stderr.contains("2 of 3 poses solved, 1 failed"), "{stderr}");

    let stdout = String::from_utf8_lossy(&output.stdout);
    let mut reader = csv::Reader::from_reader(stdout.as_bytes());
    let rows: Vec<csv::StringRecord> = reader.records().map(Result::unwrap).collect();
    assert_eq!(rows.len(), 3, "{stdout}");
    for row in &rows[..2] {
        let q: Vec<f64> = (1..7).map(|i| row[i].parse().unwrap()).collect();
        assert!(max_difference(&q, &Q) < 1e-9, "{stdout}");
    }
    assert_eq!(&rows[2][0], "4");
    assert_eq!(&rows[2][7], "column `z`: `1,5` is not a number");
    assert!(
        stdout.contains("\"column `z`: `1,5` is not a number\""),
        "the comma keeps the message quoted: {stdout}"
    );
}

#[test]
fn solve_without_header_writes_to_stdout() {
    let chain = kr210_chain();
    let dir = temp_dir("solve-stdout");
    let poses = dir.join("poses.csv");
    std::fs::write(
        &poses,
        pose_args(&chain.end_pose(&Q).unwrap()).join(", ") + "\n",
    )
    .unwrap();
    let out = run_ok(&["solve", "kr210", poses.to_str().unwrap()]);
    let row: Vec<f64> = out
        .lines()
        .nth(1)
        .unwrap()
        .split(',')
        .skip(1)
        .take(6)
        .map(|v| v.parse().unwrap())
        .collect();
    let reached = chain.end_pose(&row).unwrap();
    assert!(
        reached
            .translation
            .vector
            .metric_distance(&chain.end_pose(&Q).unwrap().translation.vector)
            < 1e-9
    );
    let e = run_err(&["solve", "kr210", dir.join("missing.csv").to_str().unwrap()]);
    assert!(e.contains("missing.csv"), "{e}");
}

#[test]
fn solve_starts_from_the_given_joints() {
    // A pose with elbow-up and elbow-down solutions: from zero the elbow-up one is nearer.
    let chain = kr210_chain();
    let folded = [0.0, 0.3, -2.2, 0.0, 0.5, 0.0];
    let dir = temp_dir("solve-start");
    let poses = dir.join("poses.csv");
    std::fs::write(
        &poses,
        pose_args(&chain.end_pose(&folded).unwrap()).join(",") + "\n",
    )
    .unwrap();
    let first_row = |extra: &[&str]| -> Vec<f64> {
        let mut args = vec!["solve", "kr210", poses.to_str().unwrap()];
        args.extend(extra);
        let out = run_ok(&args);
        let row = out.lines().nth(1).unwrap().to_string();
        row.split(',')
            .skip(1)
            .take(6)
            .map(|v| v.parse().unwrap())
            .collect()
    };
    let from_zero = first_row(&[]);
    assert!(from_zero[2] > -1.6, "elbow up from zero: {from_zero:?}");
    let from_folded = first_row(&["--start", "0", "0.3", "-2.2", "0", "0.5", "0"]);
    assert!(
        max_difference(&from_folded, &folded) < 1e-9,
        "{from_folded:?}"
    );
    let e = run_err(&[
        "solve",
        "kr210",
        poses.to_str().unwrap(),
        "--start",
        "0",
        "1",
    ]);
    assert!(e.contains("expected 6 joint values, found 2"), "{e}");
}

#[test]
fn show_prints_the_table_and_the_transforms() {
    let text = run_ok(&["show", "kr210"]);
    assert!(text.contains("modified (Craig)"));
    assert!(text.contains("q2 - pi/2"), "{text}");
    assert!(text.contains("-0.054"));
    assert!(text.contains("[-185°, 185°]"));
    assert!(text.contains("tool: tz 0.303, rz pi, ry -pi/2"), "{text}");
    // The write-up's T_1_2, with the -pi/2 offset turned into the sin/cos swap.
    assert!(text.contains("[sin(q2), cos(q2),  0, 0.35]"), "{text}");
    let markdown = run_ok(&["show", "kr210", "--format", "markdown"]);
    assert!(
        markdown.contains("| 2 | joint_2 | -pi/2 | 0.35 | 0 | q2 - pi/2 |"),
        "{markdown}"
    );
    let latex = run_ok(&["show", "kr210", "--format", "latex"]);
    assert!(latex.contains("\\begin{bmatrix}"));
    let rust = run_ok(&["show", "kr210", "--format", "rust"]);
    assert!(rust.contains("impl ::dh_runtime::ForwardKinematics<6> for Kr210"));
    let puma = run_ok(&["show", "puma560"]);
    assert!(puma.contains("standard (Paul)"));
}

#[test]
fn check_holds_the_generated_code_against_the_chain() {
    let out = json(&run_ok(&["check", "kr210", "--samples", "600", "--json"]));
    assert_eq!(out["forward"]["samples"], 600);
    assert!(out["forward"]["worst_position"].as_f64().unwrap() < 1e-12);
    assert!(out["forward"]["worst_orientation"].as_f64().unwrap() < 1e-12);
    let inverse = &out["inverse"];
    assert_eq!(inverse["samples"], 600);
    assert_eq!(inverse["misses"], 0);
    assert_eq!(inverse["nearest_misses"], 0);
    assert_eq!(inverse["errors"], 0);
    assert_eq!(inverse["outside_limits"], 0);
    assert!(inverse["solutions"].as_u64().unwrap() >= 600);
    assert!(inverse["worst_position"].as_f64().unwrap() < 1e-9);
    let text = run_ok(&["check", "puma560", "--samples", "100"]);
    assert!(text.contains("source found in"), "{text}");
    for robot in ["ur5", "ur10e", "stanford"] {
        let out = json(&run_ok(&["check", robot, "--samples", "300", "--json"]));
        assert_eq!(out["ik"], "closed-form", "{robot}");
        assert_eq!(out["inverse"]["misses"], 0, "{robot}");
        assert_eq!(out["inverse"]["errors"], 0, "{robot}");
    }
}

#[test]
fn seven_joint_arms_list_the_solutions_at_a_free_parameter() {
    let q = [0.3, 0.5, -0.2, -1.2, 0.4, 1.1, 0.25];
    let panda = robots::registry::find("panda").unwrap();
    let pose = dh_runtime::pose::to_position_quaternion(&panda.forward(&q).unwrap());
    let pose: Vec<String> = pose.iter().map(|v| v.to_string()).collect();
    let mut args = vec!["ik", "panda", "--pose"];
    args.extend(pose.iter().map(String::as_str));
    args.extend(["--free", "0.25", "--json"]);
    let out = json(&run_ok(&args));
    assert_eq!(out["free"]["joint"], 7);
    let solutions = out["solutions"].as_array().unwrap();
    assert!(!solutions.is_empty());
    let mut found = false;
    for solution in solutions {
        let joints: Vec<f64> = solution["joints"]
            .as_array()
            .unwrap()
            .iter()
            .map(|v| v.as_f64().unwrap())
            .collect();
        assert_eq!(joints[6], 0.25);
        assert!(solution["position_error"].as_f64().unwrap() < 1e-12);
        found |= joints.iter().zip(&q).all(|(a, b)| (a - b).abs() < 1e-9);
    }
    assert!(found, "{out}");
    // --nearest searches the whole family: from q with joint 7 off, q itself.
    let mut args = vec!["ik", "panda", "--pose"];
    args.extend(pose.iter().map(String::as_str));
    args.extend([
        "--nearest",
        "0.3",
        "0.5",
        "-0.2",
        "-1.2",
        "0.4",
        "1.1",
        "0.2",
        "--json",
    ]);
    let out = json(&run_ok(&args));
    let nearest: Vec<f64> = out["nearest"]["joints"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert!(out["nearest"]["position_error"].as_f64().unwrap() < 1e-12);
    let distance = |a: &[f64]| -> f64 {
        let seed = [0.3, 0.5, -0.2, -1.2, 0.4, 1.1, 0.2];
        a.iter()
            .zip(seed)
            .map(|(x, y)| (x - y) * (x - y))
            .sum::<f64>()
            .sqrt()
    };
    assert!(distance(&nearest) <= distance(&q) + 1e-12, "{nearest:?}");
    // A 6-joint robot has no free parameter.
    let stderr = run_err(&[
        "ik", "kr210", "--pose", "2", "0", "1.9", "0", "0", "0", "1", "--free", "0",
    ]);
    assert!(stderr.contains("7-joint"), "{stderr}");
    // `dh check` round-trips them at their own parameter; `dh show` names the free joint.
    for robot in ["iiwa14", "panda"] {
        let out = json(&run_ok(&["check", robot, "--samples", "300", "--json"]));
        assert_eq!(out["inverse"]["misses"], 0, "{robot}");
        assert_eq!(out["inverse"]["errors"], 0, "{robot}");
        assert_eq!(out["inverse"]["outside_limits"], 0, "{robot}");
        // The search over the family is local: rare misses near singularities.
        assert!(
            out["inverse"]["nearest_misses"].as_u64().unwrap() <= 6,
            "{robot}: {out}"
        );
        let shown = run_ok(&["show", robot]);
        assert!(
            shown.contains("Closed-form IK with joint 7 (`joint_7`) free"),
            "{shown}"
        );
    }
}

/// A minimal well-formedness check: every tag closed in order, nothing after the root.
fn assert_well_formed_svg(path: &std::path::Path) {
    let text = std::fs::read_to_string(path).unwrap();
    assert!(text.trim_start().starts_with("<svg"), "{}", path.display());
    let mut open: Vec<String> = Vec::new();
    let mut rest = text.as_str();
    while let Some(start) = rest.find('<') {
        let end = rest[start..].find('>').expect("tag closed") + start;
        let tag = &rest[start + 1..end];
        rest = &rest[end + 1..];
        if tag.starts_with('?') || tag.starts_with('!') || tag.ends_with('/') {
            continue;
        }
        let name = tag.split_whitespace().next().unwrap_or("");
        if let Some(closing) = name.strip_prefix('/') {
            assert_eq!(open.pop().as_deref(), Some(closing), "{}", path.display());
        } else {
            open.push(name.to_string());
        }
    }
    assert!(open.is_empty(), "unclosed {open:?} in {}", path.display());
    assert!(rest.trim().is_empty());
}

#[test]
fn demo_runs_the_task_many_times_without_a_failure() {
    let dir = temp_dir("demo-runs");
    let out = run_ok(&["demo", "--runs", "20", "--out", dir.to_str().unwrap()]);
    assert!(out.contains("20 runs (seed 1)"), "{out}");
    assert!(out.contains("0 IK failures"), "{out}");
    assert!(out.contains("wrist 4-6"), "{out}");

    // One CSV row per run, every slot visited, every error at rounding level.
    let csv = std::fs::read_to_string(dir.join("runs.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let column = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 20);
    let mut slots = std::collections::BTreeSet::new();
    for row in &rows {
        assert_eq!(row.len(), header.len());
        let number = |name: &str| -> f64 { row[column(name)].parse().unwrap() };
        assert_eq!(number("failures"), 0.0);
        for error in ["worst_position", "worst_orientation", "worst_wrist_centre"] {
            assert!(number(error) <= 1e-12, "{error} {}", number(error));
        }
        assert!(number("travel_nearest_joint_4") <= number("travel_first_joint_4") + 1e-9);
        slots.insert(row[column("slot")].to_string());
    }
    assert_eq!(slots.len(), 9);
    assert_well_formed_svg(&dir.join("runs.svg"));

    let summary = json(&run_ok(&[
        "demo",
        "--runs",
        "9",
        "--json",
        "--out",
        dir.to_str().unwrap(),
    ]));
    assert_eq!(summary["runs"], 9);
    assert_eq!(summary["poses"], 9 * 1201);
    assert_eq!(summary["failures"]["nearest"], 0);
    assert_eq!(summary["failures"]["first"], 0);
    assert!(summary["worst"]["end_effector_position"].as_f64().unwrap() <= 1e-12);
    assert!(summary["travel"]["nearest"]["joint_6"].as_f64().unwrap() > 0.0);
    for slot in summary["slots"].as_array().unwrap() {
        assert_eq!(slot["runs"], 1);
    }
    assert!(run_err(&["demo", "--json"]).contains("--runs"));
}

#[test]
fn demo_with_the_wrist_held_moves_the_gripper_exactly_and_the_wrist_less() {
    let dir = temp_dir("demo-wrist-hold");
    let out = run_ok(&[
        "demo",
        "--runs",
        "20",
        "--wrist",
        "hold",
        "--out",
        dir.to_str().unwrap(),
    ]);
    assert!(out.contains("0 IK failures"), "{out}");
    assert!(out.contains("wrist-hold/nearest"), "{out}");

    let csv = std::fs::read_to_string(dir.join("runs.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let column = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), 20);
    let (mut held, mut nearest) = (0.0, 0.0);
    for row in &rows {
        assert_eq!(row.len(), header.len());
        let number = |name: &str| -> f64 { row[column(name)].parse().unwrap() };
        assert_eq!(number("failures"), 0.0);
        for error in ["worst_position", "worst_orientation", "worst_wrist_centre"] {
            assert!(number(error) <= 1e-12, "{error} {}", number(error));
        }
        for joint in ["joint_4", "joint_5", "joint_6"] {
            held += number(&format!("travel_wrist-hold_{joint}"));
            nearest += number(&format!("travel_nearest_{joint}"));
        }
    }
    assert!(
        held < nearest,
        "wrist travel: held {held}, nearest {nearest}"
    );
    assert_well_formed_svg(&dir.join("runs.svg"));

    let summary = json(&run_ok(&[
        "demo",
        "--runs",
        "9",
        "--wrist",
        "hold",
        "--json",
        "--out",
        dir.to_str().unwrap(),
    ]));
    assert_eq!(summary["failures"]["wrist-hold"], 0);
    let goal = |key: &str| summary["wrist_hold"][key].as_f64().unwrap();
    assert!(goal("worst_path_position") <= 1e-12, "{summary}");
    assert!(goal("worst_grasp_orientation") <= 1e-12, "{summary}");
    assert!(goal("worst_drop_orientation") <= 1e-12, "{summary}");
    assert!(summary["travel"]["wrist-hold"]["joint_5"].as_f64().unwrap() > 0.0);

    let single = run_ok(&["demo", "--wrist", "hold", "--out", dir.to_str().unwrap()]);
    assert!(single.contains("wrist-hold/nearest"), "{single}");
    let trajectory = std::fs::read_to_string(dir.join("trajectory.csv")).unwrap();
    assert!(trajectory
        .lines()
        .next()
        .unwrap()
        .contains("wrist_hold_joint_6"));
    assert_well_formed_svg(&dir.join("joints.svg"));
}

#[test]
fn demo_writes_csv_and_svg_and_reports() {
    let dir = temp_dir("demo");
    let out = run_ok(&["demo", "--out", dir.to_str().unwrap()]);
    assert!(out.contains("worst: end effector"), "{out}");
    assert!(out.contains("joint travel"), "{out}");
    assert!(out.contains(&format!("wrote {}", dir.join("trajectory.csv").display())));

    let csv = std::fs::read_to_string(dir.join("trajectory.csv")).unwrap();
    let mut lines = csv.lines();
    let header: Vec<&str> = lines.next().unwrap().split(',').collect();
    let column = |name: &str| header.iter().position(|h| *h == name).unwrap();
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert!(rows.len() > 1000);
    let chain = kr210_chain();
    let mut stages = String::new();
    for row in &rows {
        assert_eq!(row.len(), header.len());
        let number = |name: &str| -> f64 { row[column(name)].parse().unwrap() };
        for name in [
            "x",
            "y",
            "z",
            "qx",
            "qy",
            "qz",
            "qw",
            "joint_1",
            "first_joint_6",
        ] {
            assert!(number(name).is_finite());
        }
        assert!(number("position_error") < 1e-9);
        assert!(number("wrist_centre_error") < 1e-9);
        let q: Vec<f64> = (1..=6).map(|j| number(&format!("joint_{j}"))).collect();
        let reached = chain.end_pose(&q).unwrap();
        let wanted = Translation3::new(number("x"), number("y"), number("z"));
        assert!((reached.translation.vector - wanted.vector).norm() < 1e-9);
        let stage = row[column("stage")];
        if !stages.ends_with(stage) {
            stages.push_str(stage);
        }
    }
    assert_eq!(stages, "ABCD");
    assert_well_formed_svg(&dir.join("joints.svg"));
    assert_well_formed_svg(&dir.join("arm.svg"));

    // The demo's trajectory is a valid input of `dh solve`; its progress bar (over 1000 poses) stays
    // hidden when standard error is not a terminal.
    let output = dh()
        .args(["solve", "kr210"])
        .arg(dir.join("trajectory.csv"))
        .output()
        .unwrap();
    assert!(output.status.success());
    assert_eq!(
        String::from_utf8_lossy(&output.stdout).lines().count(),
        rows.len() + 1
    );
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(stderr.lines().count(), 1, "only the summary: {stderr}");
    assert!(
        stderr.contains(&format!("{0} of {0} poses solved", rows.len())),
        "{stderr}"
    );
}

/// A repository path from this crate's directory.
fn repo(path: &str) -> String {
    format!("{}/../{path}", env!("CARGO_MANIFEST_DIR"))
}

/// The number in `text` right after `label` (`3.4e-15` of `... label 3.4e-15 m`).
fn number_after(text: &str, label: &str) -> f64 {
    let rest = &text[text
        .find(label)
        .unwrap_or_else(|| panic!("no `{label}` in {text}"))
        + label.len()..];
    let word: String = rest
        .trim_start()
        .chars()
        .take_while(|c| !c.is_whitespace() && *c != ',')
        .collect();
    word.parse()
        .unwrap_or_else(|_| panic!("`{word}` is not a number in {text}"))
}

#[test]
fn import_writes_the_kr210_table_and_prints_its_check() {
    let dir = temp_dir("import");
    let out = dir.join("kr210.yaml");
    let printed = run_ok(&[
        "import",
        &repo("tests/urdf/kr210.urdf"),
        "--base",
        "base_link",
        "--tip",
        "gripper_link",
        "--name",
        "KUKA KR210",
        "-o",
        out.to_str().unwrap(),
    ]);
    assert!(
        printed.contains(
            "6 joints from `base_link` to `gripper_link`, modified convention, ik: closed"
        ),
        "{printed}"
    );
    let position = number_after(&printed, "within limits:");
    let orientation = number_after(&printed, "m,");
    assert!(position <= 1e-12 && orientation <= 1e-12, "{printed}");
    let imported = Description::from_file(&out).expect("the written YAML loads");
    let written = Description::from_file(repo("robots/kr210.yaml")).unwrap();
    let table = |d: &Description| -> Vec<[f64; 4]> {
        d.joints
            .iter()
            .map(|j| [j.alpha, j.a, j.d, j.theta])
            .collect()
    };
    assert_eq!(table(&imported), table(&written));
    assert_eq!(imported.tool, written.tool);
    assert_eq!(imported.name, "KUKA KR210");

    // The standard convention, to standard output, the check on standard error.
    let output = dh()
        .args([
            "import",
            &repo("tests/urdf/kr210.urdf"),
            "--base",
            "base_link",
            "--tip",
            "gripper_link",
            "--convention",
            "standard",
        ])
        .output()
        .unwrap();
    assert!(output.status.success());
    let yaml = String::from_utf8(output.stdout).unwrap();
    assert!(yaml.contains("convention: standard"), "{yaml}");
    assert!(Description::from_yaml_str(&yaml, "stdout").is_ok());
    assert!(String::from_utf8(output.stderr)
        .unwrap()
        .contains("check: worst FK difference"));
}

#[test]
fn import_refuses_a_branching_tree_without_a_tip_and_lists_the_leaves() {
    let stderr = run_err(&["import", &repo("tests/urdf/kr210.urdf")]);
    assert!(
        stderr.contains("2 leaves, `right_gripper_finger_link`, `left_gripper_finger_link`"),
        "{stderr}"
    );
    assert!(stderr.contains("kr210.urdf:2:2"), "{stderr}");
}

/// `dh fk --file` with the KR210's YAML (and its URDF) gives the built-in robot's poses.
#[test]
fn fk_with_a_file_agrees_with_the_built_in_robot() {
    let q: Vec<String> = Q.iter().map(|v| v.to_string()).collect();
    let q: Vec<&str> = q.iter().map(String::as_str).collect();
    let built_in =
        pose_of(&json(&run_ok(&[&["fk", "kr210"][..], &q, &["--json"]].concat()))["pose"]);
    let yaml = repo("robots/kr210.yaml");
    let urdf = repo("tests/urdf/kr210.urdf");
    let files: [&[&str]; 2] = [
        &["--file", &yaml],
        &[
            "--file",
            &urdf,
            "--base",
            "base_link",
            "--tip",
            "gripper_link",
        ],
    ];
    for file in files {
        let answer = json(&run_ok(&[&["fk"][..], file, &q, &["--json"]].concat()));
        assert_eq!(answer["forward"], "numeric chain (runtime description)");
        let pose = pose_of(&answer["pose"]);
        let (position, orientation) = dh_runtime::pose::pose_error(&pose, &built_in);
        assert!(
            position <= 1e-12 && orientation <= 1e-12,
            "{file:?}: {position:e} {orientation:e}"
        );
    }
    let text = run_ok(&[&["fk", "--file", &yaml][..], &q].concat());
    assert!(
        text.contains("FK: numeric chain (runtime description)"),
        "{text}"
    );
    let stderr = run_err(&["fk", "kr210", "--file", &yaml, "0", "0", "0", "0", "0", "0"]);
    assert!(
        stderr.contains("is not a joint value") || stderr.contains("not both"),
        "{stderr}"
    );
}

/// `dh ik --file` answers with the closed form interpreted at run time and says so: the same
/// solutions as the built-in robot's generated solver, and the same nearest one.
#[test]
fn ik_with_a_file_agrees_with_the_built_in_robot() {
    let pose = kr210_chain().end_pose(&Q).unwrap();
    let pose = pose_args(&pose);
    let pose: Vec<&str> = pose.iter().map(String::as_str).collect();
    let near: Vec<String> = Q.iter().map(|v| (v + 0.05).to_string()).collect();
    let near: Vec<&str> = near.iter().map(String::as_str).collect();
    let ask = |robot: &[&str]| {
        json(&run_ok(
            &[
                &["ik"][..],
                robot,
                &["--pose"],
                &pose,
                &["--nearest"],
                &near,
                &["--json"],
            ]
            .concat(),
        ))
    };
    let built_in = ask(&["kr210"]);
    let yaml = repo("robots/kr210.yaml");
    let from_file = ask(&["--file", &yaml]);
    assert_eq!(
        from_file["ik"],
        "closed form (the plan interpreted at run time)"
    );
    let expected = joints_of(&built_in["nearest"]["joints"]);
    let nearest = joints_of(&from_file["nearest"]["joints"]);
    assert!(max_difference(&expected, &Q) < 1e-12);
    assert!(
        max_difference(&nearest, &expected) <= 1e-12,
        "{nearest:?} vs {expected:?}"
    );
    let all = |answer: &Value| -> Vec<Vec<f64>> {
        answer["solutions"]
            .as_array()
            .unwrap()
            .iter()
            .map(|s| joints_of(&s["joints"]))
            .collect()
    };
    let (generated, interpreted) = (all(&built_in), all(&from_file));
    assert_eq!(generated.len(), interpreted.len());
    for (a, b) in generated.iter().zip(&interpreted) {
        assert!(max_difference(a, b) <= 1e-12, "{a:?} vs {b:?}");
    }
    let text = run_ok(&[&["ik", "--file", &yaml, "--pose"][..], &pose].concat());
    assert!(
        text.contains("IK: closed form (the plan interpreted at run time)"),
        "{text}"
    );
}

/// A file that asks for the closed form of an arm in no family is answered by the numeric solver,
/// and the tool says why.
#[test]
fn ik_with_a_file_outside_the_families_falls_back_to_the_numeric_solver() {
    let yaml = repo("tests/compile/ui/fail/not_spherical_wrist.yaml");
    let text = run_ok(&[
        "ik",
        "--file",
        &yaml,
        "--rpy",
        // the numeric chain's pose at q = (0.1, 0.2, 0.3, 0.4, 0.5, 0.6), rounded
        "-0.659952",
        "-0.272593",
        "-0.238701",
        "2.820561",
        "-1.163894",
        "-1.450751",
    ]);
    assert!(
        text.contains("IK: numeric solver (runtime description)"),
        "{text}"
    );
    assert!(
        text.contains("(the file asks for `ik: closed`, but"),
        "{text}"
    );
}

#[test]
fn show_and_check_take_a_file() {
    let urdf = repo("tests/urdf/ur5.urdf");
    let shown = run_ok(&[
        "show",
        "--file",
        &urdf,
        "--base",
        "base_link",
        "--tip",
        "tool0",
    ]);
    assert!(shown.contains("shoulder_pan_joint"), "{shown}");
    assert!(shown.contains("the numeric transforms at q = 0"), "{shown}");
    assert!(shown.contains("T_0_tool(0)"), "{shown}");
    let stderr = run_err(&[
        "show", "--file", &urdf, "--tip", "tool0", "--format", "rust",
    ]);
    assert!(stderr.contains("come from the derive"), "{stderr}");
    let checked = json(&run_ok(&[
        "check",
        "--file",
        &urdf,
        "--base",
        "base_link",
        "--tip",
        "tool0",
        "--samples",
        "200",
        "--json",
    ]));
    assert_eq!(checked["backends"]["reference"], "the URDF chain");
    assert!(checked["forward"]["worst_position"].as_f64().unwrap() <= 1e-12);
    assert!(checked["forward"]["worst_orientation"].as_f64().unwrap() <= 1e-12);
    let stderr = run_err(&["check", "--file", &repo("tests/urdf/missing.urdf")]);
    assert!(stderr.contains("cannot read the URDF file"), "{stderr}");
}

#[test]
fn jacobian_matches_the_chain_in_both_frames() {
    let chain = kr210_chain();
    let q = [0.1, 0.2, -0.3, 0.4, 0.5, 0.6];
    let args: Vec<String> = q.iter().map(f64::to_string).collect();
    let mut command = vec!["jacobian", "kr210"];
    command.extend(args.iter().map(String::as_str));
    let reference = chain.jacobian(&q).unwrap();
    let rows = |value: &Value| -> Vec<Vec<f64>> {
        value["jacobian"]
            .as_array()
            .expect("rows")
            .iter()
            .map(joints_of)
            .collect()
    };
    let mut json_command = command.clone();
    json_command.push("--json");
    let base = json(&run_ok(&json_command));
    assert_eq!(base["frame"], "base");
    for (i, row) in rows(&base).iter().enumerate() {
        let expected: Vec<f64> = reference.row(i).iter().copied().collect();
        assert!(max_difference(row, &expected) < 1e-12, "row {i}: {row:?}");
    }
    let singular = joints_of(&base["singular_values"]);
    assert_eq!(singular.len(), 6);
    let product: f64 = singular.iter().product();
    let manipulability = base["manipulability"].as_f64().unwrap();
    assert!((manipulability - product).abs() < 1e-12);
    assert!((manipulability - reference.determinant().abs()).abs() < 1e-12);

    json_command.push("--tool");
    let tool = json(&run_ok(&json_command));
    assert_eq!(tool["frame"], "tool");
    let rotation = chain.end_pose(&q).unwrap().rotation.inverse();
    for j in 0..6 {
        let column = |value: &Value, rows_from: usize| {
            let r = rows(value);
            dh_runtime::nalgebra::Vector3::new(
                r[rows_from][j],
                r[rows_from + 1][j],
                r[rows_from + 2][j],
            )
        };
        for half in [0, 3] {
            let expected = rotation * column(&base, half);
            assert!((column(&tool, half) - expected).norm() < 1e-12);
        }
    }

    let text = run_ok(&command);
    assert!(
        text.contains("geometric Jacobian in the base frame"),
        "{text}"
    );
    assert!(text.contains("manipulability"), "{text}");
}

#[test]
fn jacobian_at_the_wrist_singularity_and_bad_input() {
    let singular = json(&run_ok(&[
        "jacobian", "kr210", "0.1", "0.2", "-0.3", "0.4", "0", "0.6", "--json",
    ]));
    assert!(singular["manipulability"].as_f64().unwrap().abs() < 1e-12);
    assert!(
        singular["condition_number"].is_null()
            || singular["condition_number"].as_f64().unwrap() > 1e12
    );
    let error = run_err(&["jacobian", "kr210", "0", "0", "0"]);
    assert!(error.contains("6"), "{error}");
}

#[test]
fn the_arm_angle_is_named_as_the_free_parameter() {
    let q = [0.3, 0.5, -0.2, -1.2, 0.4, 1.1, 0.25];
    let robot = robots::registry::find("iiwa14_arm_angle").unwrap();
    assert_eq!(robot.redundancy().unwrap().joint, None);
    let pose = dh_runtime::pose::to_position_quaternion(&robot.forward(&q).unwrap());
    let pose: Vec<String> = pose.iter().map(|v| v.to_string()).collect();
    let psi = dh_runtime::RedundantInverseKinematics::free_of(&robots::Iiwa14ArmAngle, &q);
    let psi = psi.to_string();
    let mut args = vec!["ik", "iiwa14_arm_angle", "--pose"];
    args.extend(pose.iter().map(String::as_str));
    args.extend(["--free", &psi]);
    let text = run_ok(&args);
    assert!(
        text.contains(
            "free parameter: the arm angle (the elbow's turn about the shoulder-wrist line"
        ),
        "{text}"
    );
    args.push("--json");
    let out = json(&run_ok(&args));
    assert_eq!(out["free"]["arm_angle"], true);
    let found = out["solutions"].as_array().unwrap().iter().any(|solution| {
        let joints = solution["joints"].as_array().unwrap();
        joints
            .iter()
            .zip(&q)
            .all(|(a, b)| (a.as_f64().unwrap() - b).abs() < 1e-9)
    });
    assert!(found, "{out}");
    let out = json(&run_ok(&[
        "check",
        "iiwa14_arm_angle",
        "--samples",
        "300",
        "--json",
    ]));
    assert_eq!(out["inverse"]["misses"], 0, "{out}");
    assert_eq!(out["inverse"]["errors"], 0, "{out}");
    assert_eq!(out["inverse"]["outside_limits"], 0, "{out}");
    let shown = run_ok(&["show", "iiwa14_arm_angle"]);
    assert!(
        shown.contains("Closed-form IK with the arm angle free (S-R-S)"),
        "{shown}"
    );
}
