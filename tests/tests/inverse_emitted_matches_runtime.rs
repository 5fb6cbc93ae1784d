//! The solver the macro emits (its `const` plan run by the inlined interpreter, constants folded,
//! branches verified by the generated forward kinematics from their sines and cosines) against
//! the same plan built and interpreted at run time (`dh_runtime::ik::ClosedForm`, verified by the
//! numeric chain): the same solutions in the same order within 1e-12, the same nearest solution,
//! the same errors, on random poses of every closed-form robot — reachable ones (some at the wrist
//! and shoulder singularities), random orientations at random positions (many out of reach or
//! blocked by the limits) and far ones.

use dh_runtime::ik::ClosedForm;
use dh_runtime::nalgebra::{Isometry3, Translation3, UnitQuaternion, Vector3};
use dh_runtime::rng::SplitMix64;
use dh_runtime::{Description, ForwardKinematics, IkError, InverseKinematics};
use robots::{AbbIrb2400, FanucM20ia, Kr210, Puma560, StanfordArm, Ur10e, Ur5};

/// A non-orthogonal wrist with free joints (`inverse_emitted/tilted_wrist.yaml`).
#[derive(dh_macro::Kinematics)]
#[dh(file = "tests/inverse_emitted/tilted_wrist.yaml")]
struct TiltedWrist;

/// Antiparallel axes 2 and 3, a lateral shoulder offset (`inverse_emitted/mirrored.yaml`).
#[derive(dh_macro::Kinematics)]
#[dh(file = "tests/inverse_emitted/mirrored.yaml")]
struct Mirrored;

/// Poses per robot.
const POSES: usize = 20_000;

/// Largest difference between a solution of the emitted solver and the reference.
const AGREEMENT: f64 = 1e-12;

/// Where the problem itself amplifies rounding (joint 1 with the wrist centre near axis 1,
/// joints 4 and 6 near the wrist singularity), the two solvers' different but equally exact
/// operation orders may differ by more than [`AGREEMENT`] in the joints; they must still agree to
/// this in the joints and to `AGREEMENT` in the pose. Within [`NEAR_WRIST_SINGULAR`] of q5 = 0
/// joints 4 and 6 are nearly free (only q4 ± q6 is determined), and only the pose and the other
/// joints are compared.
const LOOSE: f64 = 1e-8;
const NEAR_WRIST_SINGULAR: f64 = 1e-6;

fn random_pose(rng: &mut SplitMix64, reach: f64) -> Isometry3<f64> {
    let axis = Vector3::new(
        rng.uniform(-1.0, 1.0),
        rng.uniform(-1.0, 1.0),
        rng.uniform(-1.0, 1.0),
    );
    let rotation = UnitQuaternion::from_scaled_axis(axis * rng.uniform(0.0, 3.1));
    let translation = Translation3::new(
        rng.uniform(-reach, reach),
        rng.uniform(-reach, reach),
        rng.uniform(-reach, reach),
    );
    Isometry3::from_parts(translation, rotation)
}

fn random_joints(limits: &[Option<(f64, f64)>; 6], rng: &mut SplitMix64) -> [f64; 6] {
    std::array::from_fn(|j| {
        let (lower, upper) = limits[j].unwrap_or((-3.0, 3.0));
        rng.uniform(lower, upper)
    })
}

/// How far `value` lies outside `[lower, upper]`.
fn gap(value: f64, lower: f64, upper: f64) -> f64 {
    (lower - value).max(value - upper)
}

/// The two errors agree: the same kind, the same distance, the same joint with the same
/// violation (the flipped wrist has the same q5 gap with the other sign, and rounding breaks
/// that tie either way).
fn same_error(a: &IkError, b: &IkError) -> bool {
    match (a, b) {
        (IkError::Unreachable { distance: x }, IkError::Unreachable { distance: y }) => {
            (x - y).abs() <= 1e-9 * (1.0 + x.abs())
        }
        (
            IkError::OutsideLimits {
                joint: j1,
                value: v1,
                lower,
                upper,
                ..
            },
            IkError::OutsideLimits {
                joint: j2,
                value: v2,
                ..
            },
        ) => j1 == j2 && (gap(*v1, *lower, *upper) - gap(*v2, *lower, *upper)).abs() <= 1e-9,
        _ => a == b,
    }
}

/// Largest joint difference.
fn difference(a: &[f64; 6], b: &[f64; 6]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max)
}

/// Within [`AGREEMENT`], or within [`LOOSE`] in the joints (near the wrist singularity: but for
/// joints 4 and 6) and within [`AGREEMENT`] in the pose.
fn same_solution<K: ForwardKinematics<6>>(robot: &K, a: &[f64; 6], b: &[f64; 6]) -> bool {
    if difference(a, b) <= AGREEMENT {
        return true;
    }
    let compared: &[usize] = if a[4].abs() < NEAR_WRIST_SINGULAR {
        &[0, 1, 2, 4]
    } else {
        &[0, 1, 2, 3, 4, 5]
    };
    let joints_agree = compared.iter().all(|&j| (a[j] - b[j]).abs() <= LOOSE);
    let (position, angle) = dh_runtime::pose::pose_error(&robot.forward(a), &robot.forward(b));
    joints_agree && position <= AGREEMENT && angle <= AGREEMENT
}

fn limits_of(description: &Description) -> [Option<(f64, f64)>; 6] {
    std::array::from_fn(|j| description.joints[j].limits.map(|l| (l.lower, l.upper)))
}

/// How far the arm reaches from the base origin at most (for random poses around it).
fn reach_of(description: &Description) -> f64 {
    let chain = dh_runtime::Chain::new(description);
    let mut rng = SplitMix64::new(3);
    (0..200)
        .map(|_| {
            let q: [f64; 6] = dh_runtime::check::random_joints(&chain, &mut rng).unwrap();
            chain.end_pose(&q).unwrap().translation.vector.norm()
        })
        .fold(0.0, f64::max)
}

fn agree<K>(robot: &K, description: &Description, name: &str, seed: u64)
where
    K: InverseKinematics<6> + ForwardKinematics<6>,
{
    let runtime = ClosedForm::new(description).unwrap();
    let limits = limits_of(description);
    let mut rng = SplitMix64::new(seed);
    let reach = reach_of(description) + 0.5;
    let (mut solved, mut failed, mut conditioned) = (0, 0, 0);
    for n in 0..POSES {
        let pose = match n % 4 {
            0 | 1 => {
                let mut q = random_joints(&limits, &mut rng);
                if n % 40 == 1 {
                    q[4] = 0.0; // wrist singularity
                }
                robot.forward(&q)
            }
            2 => random_pose(&mut rng, reach),
            _ => random_pose(&mut rng, 1e3 * reach),
        };
        let emitted = robot.inverse(&pose);
        let reference = runtime.inverse(&pose);
        match (&emitted, &reference) {
            (Ok(e), Ok(r)) => {
                solved += 1;
                assert_eq!(e.len(), r.len(), "{name} pose {n}: {e:?} vs {r:?}");
                for (a, b) in e.iter().zip(r.iter()) {
                    if !same_solution(robot, a, b) {
                        panic!("{name} pose {n}: {a:?} vs {b:?}");
                    }
                    if difference(a, b) > AGREEMENT {
                        conditioned += 1;
                    }
                }
            }
            (Err(e), Err(r)) => {
                failed += 1;
                assert!(same_error(e, r), "{name} pose {n}: {e:?} vs {r:?}");
            }
            _ => panic!("{name} pose {n}: {emitted:?} vs {reference:?}"),
        }

        // Nearest to a random seed (which is also the seed of the singular joints).
        let current = random_joints(&limits, &mut rng);
        let emitted = robot.inverse_nearest(&pose, &current);
        let reference = runtime.inverse_nearest(&pose, &current);
        match (&emitted, &reference) {
            (Ok(e), Ok(r)) => assert!(
                same_solution(robot, e, r),
                "{name} nearest {n}: {e:?} vs {r:?}"
            ),
            (Err(e), Err(r)) => assert!(same_error(e, r), "{name} nearest {n}: {e:?} vs {r:?}"),
            _ => panic!("{name} nearest {n}: {emitted:?} vs {reference:?}"),
        }
    }
    // Both kinds of outcome were exercised, and the ill-conditioned cases are rare.
    assert!(
        solved > POSES / 3 && failed > POSES / 5,
        "{name}: {solved} solved, {failed} failed"
    );
    assert!(
        conditioned * 100 < solved,
        "{name}: {conditioned} solutions of {solved} poses outside {AGREEMENT}"
    );
}

fn load(file: &str) -> Description {
    let path = format!("{}/../robots/{file}", env!("CARGO_MANIFEST_DIR"));
    Description::from_file(&path).unwrap()
}

fn local(file: &str) -> Description {
    let path = format!(
        "{}/tests/inverse_emitted/{file}",
        env!("CARGO_MANIFEST_DIR")
    );
    Description::from_file(&path).unwrap()
}

#[test]
fn kr210() {
    agree(&Kr210, &load("kr210.yaml"), "KR210", 1);
}

#[test]
fn puma560() {
    agree(&Puma560, &load("puma560.yaml"), "PUMA 560", 2);
}

#[test]
fn irb2400() {
    agree(&AbbIrb2400, &load("irb2400.yaml"), "IRB 2400", 3);
}

#[test]
fn m20ia() {
    agree(&FanucM20ia, &load("m20ia.yaml"), "M-20iA", 4);
}

#[test]
fn ur5() {
    agree(&Ur5, &load("ur5.yaml"), "UR5", 8);
}

#[test]
fn ur10e() {
    agree(&Ur10e, &load("ur10e.yaml"), "UR10e", 9);
}

#[test]
fn stanford() {
    agree(&StanfordArm, &load("stanford.yaml"), "Stanford", 10);
}

#[test]
fn tilted_wrist() {
    let description = local("tilted_wrist.yaml");
    let dh_runtime::__private::Family::Spherical(plan) = TiltedWrist::IK_PLAN.family else {
        panic!("a spherical wrist");
    };
    assert!(!plan.wrist.orthogonal && TiltedWrist::IK_PLAN.limits[0].is_none());
    agree(&TiltedWrist, &description, "tilted wrist", 6);
}

#[test]
fn mirrored() {
    let description = local("mirrored.yaml");
    let dh_runtime::__private::Family::Spherical(plan) = Mirrored::IK_PLAN.family else {
        panic!("a spherical wrist");
    };
    let dh_runtime::__private::Position::Parallel {
        elbow, shoulder, ..
    } = plan.position
    else {
        panic!("parallel axes 2 and 3");
    };
    assert!(elbow.parallel_sign < 0.0 && !shoulder.half_turn);
    agree(&Mirrored, &description, "mirrored", 7);
}

/// Poses with the wrist centre on axis 1 (shoulder singularity): both keep joint 1 at the seed.
#[test]
fn shoulder_singular_poses_agree() {
    let mut rng = SplitMix64::new(5);
    let runtime = ClosedForm::new(&load("kr210.yaml")).unwrap();
    let limits = limits_of(&load("kr210.yaml"));
    let in_tool = Kr210::wrist_centre(&Isometry3::identity()).coords;
    for n in 0..2_000 {
        let rotation = UnitQuaternion::from_scaled_axis(Vector3::new(
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
            rng.uniform(-1.0, 1.0),
        ));
        // Put the wrist centre on axis 1 (the base z axis) at a reachable height.
        let wrist = Vector3::new(0.0, 0.0, rng.uniform(0.5, 2.5));
        let translation = wrist - rotation * in_tool;
        let pose = Isometry3::from_parts(Translation3::from(translation), rotation);
        let current = random_joints(&limits, &mut rng);
        let emitted = Kr210.inverse_nearest(&pose, &current);
        let reference = runtime.inverse_nearest(&pose, &current);
        match (&emitted, &reference) {
            (Ok(e), Ok(r)) => {
                let difference = e
                    .iter()
                    .zip(r)
                    .map(|(x, y)| (x - y).abs())
                    .fold(0.0, f64::max);
                assert!(difference <= AGREEMENT, "pose {n}: {e:?} vs {r:?}");
            }
            (Err(e), Err(r)) => assert!(same_error(e, r), "pose {n}: {e:?} vs {r:?}"),
            _ => panic!("pose {n}: {emitted:?} vs {reference:?}"),
        }
    }
}

/// The emitted solver verifies its branches with the sine-and-cosine forward kinematics (no
/// trigonometric function: `forward_parts_sin_cos` reads the solver's pairs), and the arm with a
/// prismatic joint, which has none, with `forward_parts`.
#[test]
fn verification_uses_the_sin_cos_forward_kinematics() {
    let source = Kr210::GENERATED_SOURCE;
    let solver = &source[source
        .find("fn inverse_into<")
        .expect("the solver is emitted")..];
    let solver = &solver[..solver.find("\n    }\n").unwrap()];
    assert!(
        solver.contains("| Self::forward_parts_sin_cos("),
        "{solver}"
    );
    let start = source.find("pub fn forward_parts_sin_cos(").unwrap();
    let end = source[start..].find("\n    }\n").unwrap() + start;
    let body = &source[start..end];
    // The generated forward kinematics evaluates trigonometry only as `__private::sin_cos(..)`.
    assert!(source.contains("::dh_runtime::__private::sin_cos(q[0])"));
    assert!(!body.contains("__private::sin_cos"), "{body}");
    assert!(body.contains("sin_cos[5]"), "{body}");
    let stanford = StanfordArm::GENERATED_SOURCE;
    let solver = &stanford[stanford.find("fn inverse_into<").unwrap()..];
    assert!(solver.contains("| Self::forward_parts(q)"), "{solver}");
}
