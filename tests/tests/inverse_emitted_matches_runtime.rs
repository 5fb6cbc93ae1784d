//! The solver the macro emits (straight-line, constants folded, verified from sines and cosines)
//! against the runtime reference `SphericalWristArm::solve` on the same arm: the same solutions in
//! the same order within 1e-12, the same nearest solution, the same errors, on random poses of
//! every closed-form robot — reachable ones (some at the wrist and shoulder singularities), random
//! orientations at random positions (many out of reach or blocked by the limits) and far ones.

use dh_runtime::ik::SphericalWristArm;
use dh_runtime::nalgebra::{Isometry3, Matrix3, Translation3, UnitQuaternion, Vector3};
use dh_runtime::rng::SplitMix64;
use dh_runtime::{ForwardKinematics, IkError, InverseKinematics};
use robots::{AbbIrb2400, FanucM20ia, Kr210, Puma560};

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

type Parts = fn(&[f64; 6]) -> (Matrix3<f64>, Vector3<f64>);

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

fn agree<K>(robot: &K, geometry: &SphericalWristArm, parts: Parts, name: &str, seed: u64)
where
    K: InverseKinematics<6> + ForwardKinematics<6>,
{
    let mut rng = SplitMix64::new(seed);
    let reach = geometry.elbow_reach.1 + 0.5;
    let (mut solved, mut failed, mut conditioned) = (0, 0, 0);
    for n in 0..POSES {
        let pose = match n % 4 {
            0 | 1 => {
                let mut q = random_joints(&geometry.limits, &mut rng);
                if n % 40 == 1 {
                    q[4] = 0.0; // wrist singularity
                }
                robot.forward(&q)
            }
            2 => random_pose(&mut rng, reach),
            _ => random_pose(&mut rng, 1e3 * reach),
        };
        let emitted = robot.inverse(&pose);
        let reference = geometry.solve(&pose, &[0.0; 6], parts);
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
        let current = random_joints(&geometry.limits, &mut rng);
        let emitted = robot.inverse_nearest(&pose, &current);
        let reference = geometry.solve_nearest(&pose, &current, &[1.0; 6], parts);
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

#[test]
fn kr210() {
    agree(
        &Kr210,
        &Kr210::INVERSE_GEOMETRY,
        Kr210::forward_parts,
        "KR210",
        1,
    );
}

#[test]
fn puma560() {
    agree(
        &Puma560,
        &Puma560::INVERSE_GEOMETRY,
        Puma560::forward_parts,
        "PUMA 560",
        2,
    );
}

#[test]
fn irb2400() {
    agree(
        &AbbIrb2400,
        &AbbIrb2400::INVERSE_GEOMETRY,
        AbbIrb2400::forward_parts,
        "IRB 2400",
        3,
    );
}

#[test]
fn m20ia() {
    agree(
        &FanucM20ia,
        &FanucM20ia::INVERSE_GEOMETRY,
        FanucM20ia::forward_parts,
        "M-20iA",
        4,
    );
}

#[test]
fn tilted_wrist() {
    let geometry = &TiltedWrist::INVERSE_GEOMETRY;
    assert!(!geometry.half_turn_flip && geometry.limits[0].is_none());
    agree(
        &TiltedWrist,
        geometry,
        TiltedWrist::forward_parts,
        "tilted wrist",
        6,
    );
}

#[test]
fn mirrored() {
    let geometry = &Mirrored::INVERSE_GEOMETRY;
    assert!(geometry.parallel_sign < 0.0 && !geometry.shoulder_half_turn);
    agree(&Mirrored, geometry, Mirrored::forward_parts, "mirrored", 7);
}

/// Poses with the wrist centre on axis 1 (shoulder singularity): both keep joint 1 at the seed.
#[test]
fn shoulder_singular_poses_agree() {
    let mut rng = SplitMix64::new(5);
    let geometry = &Kr210::INVERSE_GEOMETRY;
    let in_tool = Vector3::from(geometry.wrist_centre_in_tool);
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
        let current = random_joints(&geometry.limits, &mut rng);
        let emitted = Kr210.inverse_nearest(&pose, &current);
        let reference = geometry.solve_nearest(&pose, &current, &[1.0; 6], Kr210::forward_parts);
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

/// The emitted solver evaluates no `sin_cos` to verify: the generated source of its check is the
/// sine-and-cosine variant of the forward kinematics.
#[test]
fn verification_uses_the_sin_cos_forward_kinematics() {
    let source = Kr210::GENERATED_SOURCE;
    assert!(source.contains("fn inverse_into("), "the solver is emitted");
    assert!(source.contains("Kr210::forward_parts_sin_cos(sin_cos)"));
    let start = source.find("pub fn forward_parts_sin_cos(").unwrap();
    let end = source[start..].find("\n    }\n").unwrap() + start;
    assert!(
        !source[start..end].contains(".sin"),
        "{}",
        &source[start..end]
    );
}
