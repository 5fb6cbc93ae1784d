//! Closed-form inverse kinematics of an S-R-S arm with the arm angle free (the iiwa 14,
//! `free: arm_angle`): `inverse_at` at a configuration's own arm angle contains it, every solution
//! reproduces the pose and respects the limits, `inverse_nearest` searches the family, sweeping
//! the arm angle gives a continuous family, and the stretched arm (the arm angle's singularity)
//! gives exact answers, never NaN.

use dh_runtime::nalgebra::{Isometry3, SMatrix, Vector3};
use dh_runtime::numeric_ik::{inverse_nearest_generated, NumericIkOptions};
use dh_runtime::rng::SplitMix64;
use dh_runtime::{
    Description, ForwardKinematics, IkError, InverseKinematics, Jacobian,
    RedundantInverseKinematics,
};
use robots::Iiwa14ArmAngle as Arm;

mod inverse_support;

use inverse_support::seven::{self, max_difference, squared_distance};

/// Random joint vectors: the 100 000.
const SAMPLES: usize = 100_000;

static DESCRIPTION: Description = Arm::DESCRIPTION;

fn description() -> &'static Description {
    &DESCRIPTION
}

fn random_joints(rng: &mut SplitMix64) -> [f64; 7] {
    seven::random_joints(description(), rng)
}

fn within_limits(q: &[f64; 7]) -> bool {
    seven::within_limits(description(), q)
}

/// How far inside its limits the joint nearest a limit is (negative: outside).
fn limit_margin(q: &[f64; 7]) -> f64 {
    seven::limit_margin(description(), q)
}

fn pose_error(a: &Isometry3<f64>, b: &Isometry3<f64>) -> (f64, f64) {
    dh_runtime::pose::pose_error(a, b)
}

fn wrap(x: f64) -> f64 {
    dh_runtime::ik::angles::wrap(x)
}

/// Joint `joint`'s upper limit for a positive `side`, its lower one else.
fn on_limit(joint: usize, side: f64) -> f64 {
    let limits = description().joints[joint].limits.unwrap();
    if side > 0.0 {
        limits.upper
    } else {
        limits.lower
    }
}

/// The unit direction of the self-motion at `q` (the null space of the 6×7 Jacobian), by
/// cofactors. Independent of the solver.
fn null_direction(q: &[f64; 7]) -> SMatrix<f64, 7, 1> {
    seven::null_direction(&Arm.jacobian(q))
}

/// How far `q` is from the singularities of the S-R-S solution: the volumes spanned by the
/// shoulder's and the wrist's current axes (axes 1 and 3, or 5 and 7, in line) and the arm's
/// smallest singular value (the stretched elbow), the least of the three.
fn conditioning(q: &[f64; 7]) -> f64 {
    let jacobian = Arm.jacobian(q);
    let axis = |j: usize| Vector3::new(jacobian[(3, j)], jacobian[(4, j)], jacobian[(5, j)]);
    let spanned = |a: usize| axis(a).dot(&axis(a + 1).cross(&axis(a + 2))).abs();
    let smallest = (jacobian * jacobian.transpose())
        .symmetric_eigenvalues()
        .min()
        .max(0.0)
        .sqrt();
    spanned(0).min(spanned(4)).min(smallest)
}

/// Above this [`conditioning`] a seed off the source across the family must give back the source.
const WELL_CONDITIONED: f64 = 1e-2;

/// The joint speed along the family per unit of arm angle at `q`: the self-motion's direction
/// scaled by the arm angle's rate along it (a central difference of `free_of`).
fn speed(q: &[f64; 7]) -> (f64, SMatrix<f64, 7, 1>) {
    let n = null_direction(q);
    let h = 1e-6;
    let ahead: [f64; 7] = std::array::from_fn(|j| q[j] + h * n[j]);
    let behind: [f64; 7] = std::array::from_fn(|j| q[j] - h * n[j]);
    let rate = wrap(Arm.free_of(&ahead) - Arm.free_of(&behind)) / (2.0 * h);
    let tangent = n / rate;
    (tangent.amax(), tangent)
}

#[test]
fn round_trip_over_the_family() {
    let mut rng = SplitMix64::new(81);
    let options = NumericIkOptions::DEFAULT;
    let (mut checked, mut skipped, mut compared, mut numeric_closer) = (0, 0, 0, 0);
    let (mut worst_position, mut worst_angle, mut worst_found) = (0.0f64, 0.0f64, 0.0f64);
    let mut first_numeric_closer: Option<String> = None;
    while checked < SAMPLES {
        let source = random_joints(&mut rng);
        // Away from the shoulder's and the wrist's singularities, where a joint is left to the
        // seed, and from the stretched elbow (the singular bands below cover it).
        if conditioning(&source) < 1e-4 {
            skipped += 1;
            continue;
        }
        checked += 1;
        let pose = Arm.forward(&source);
        let psi = Arm.free_of(&source);
        assert!(psi.is_finite() && psi.abs() <= std::f64::consts::PI);
        let solutions = Arm
            .inverse_at(&pose, psi)
            .unwrap_or_else(|e| panic!("inverse_at of {source:?} at {psi} failed: {e}"));
        let closest = solutions
            .iter()
            .map(|q| max_difference(q, &source))
            .fold(f64::INFINITY, f64::min);
        assert!(
            closest <= 1e-9,
            "{source:?} (arm angle {psi}) is not among {solutions:?} (closest {closest:e})"
        );
        worst_found = worst_found.max(closest);
        for q in solutions.iter() {
            let (position, angle) = pose_error(&Arm.forward(q), &pose);
            assert!(
                position <= 1e-12 && angle <= 1e-12,
                "{q:?} misses the pose of {source:?} by {position:e} m, {angle:e} rad"
            );
            assert!(within_limits(q), "{q:?}");
            // Every solution is at the arm angle asked for.
            assert!(
                wrap(Arm.free_of(q) - psi).abs() <= 1e-9,
                "{q:?} has arm angle {}, not {psi}",
                Arm.free_of(q)
            );
            worst_position = worst_position.max(position);
            worst_angle = worst_angle.max(angle);
        }

        // A seed off the source across the family: the source is the nearest point of it.
        if checked % 10 == 0 {
            let n = null_direction(&source);
            let noise = SMatrix::<f64, 7, 1>::from_fn(|_, _| rng.uniform(-1e-3, 1e-3));
            let across = noise - n * n.dot(&noise);
            let seed: [f64; 7] = std::array::from_fn(|j| source[j] + across[j]);
            let nearest = Arm
                .inverse_nearest(&pose, &seed)
                .unwrap_or_else(|e| panic!("inverse_nearest from {seed:?} failed: {e}"));
            if conditioning(&source) >= WELL_CONDITIONED && limit_margin(&source) > 1e-2 {
                assert!(
                    max_difference(&nearest, &source) <= 1e-9,
                    "inverse_nearest from {seed:?} gave {nearest:?}, not {source:?} ({:e})",
                    max_difference(&nearest, &source)
                );
            }
            // Any seed nearby: exact, within the limits, and no farther than the numeric solver.
            let seed: [f64; 7] = std::array::from_fn(|j| source[j] + rng.uniform(-0.05, 0.05));
            let nearest = Arm
                .inverse_nearest(&pose, &seed)
                .unwrap_or_else(|e| panic!("inverse_nearest from {seed:?} failed: {e}"));
            let (position, angle) = pose_error(&Arm.forward(&nearest), &pose);
            assert!(
                position <= 1e-12 && angle <= 1e-12,
                "{position:e} m, {angle:e} rad"
            );
            assert!(within_limits(&nearest), "{nearest:?}");
            // Compared where the numeric answer is as exact as ours must be (see
            // `inverse_redundant.rs`: an inexact one clamped onto a limit lies off the family).
            let numeric =
                inverse_nearest_generated(&Arm, &description().joints, &pose, &seed, &options)
                    .ok()
                    .filter(|numeric| {
                        let (position, angle) = pose_error(&Arm.forward(numeric), &pose);
                        position <= 1e-12 && angle <= 1e-12
                    });
            if let Some(numeric) = numeric {
                compared += 1;
                let (ours, theirs) = (
                    squared_distance(&nearest, &seed).sqrt(),
                    squared_distance(&numeric, &seed).sqrt(),
                );
                if ours > theirs + 1e-9 {
                    numeric_closer += 1;
                    if first_numeric_closer.is_none() {
                        first_numeric_closer = Some(format!(
                            "from {seed:?} inverse_nearest gave {nearest:?} ({ours}), the \
                             numeric solver {numeric:?} ({theirs})"
                        ));
                    }
                }
            }
        }
    }
    eprintln!(
        "iiwa14 (arm angle): {checked} configurations ({skipped} skipped near a singularity), \
         worst pose error {worst_position:e} m, {worst_angle:e} rad, source found within \
         {worst_found:e} rad; inverse_nearest compared with the numeric solver {compared} times, \
         the numeric solver closer {numeric_closer} times"
    );
    assert!(
        numeric_closer * 100 <= compared,
        "the numeric solver was closer {numeric_closer} times in {compared} (first: {})",
        first_numeric_closer.unwrap_or_default()
    );
}

/// Sweeps the arm angle over its whole range (modulo 2π) in steps of 1e-3 rad from a
/// configuration's own value, both ways, following the solution nearest the previous one: each
/// step moves the joints by about the self-motion's speed times the step (no branch jump), until
/// the branch leaves the limits or nears a singularity.
#[test]
fn the_family_is_continuous_in_the_arm_angle() {
    const STEP: f64 = 1e-3;
    let mut rng = SplitMix64::new(82);
    let (mut steps, mut full_turns) = (0, 0);
    for _ in 0..20 {
        let source = random_joints(&mut rng);
        if conditioning(&source) < 1e-2 {
            continue;
        }
        let pose = Arm.forward(&source);
        for direction in [1.0, -1.0] {
            let mut previous = source;
            let mut psi = Arm.free_of(&source);
            let mut travelled = 0.0;
            loop {
                if travelled >= std::f64::consts::TAU {
                    full_turns += 1;
                    assert!(
                        max_difference(&previous, &source) <= 1e-6,
                        "a full turn of the arm angle from {source:?} ends at {previous:?}"
                    );
                    break;
                }
                if conditioning(&previous) < 1e-2 {
                    break;
                }
                psi = wrap(psi + direction * STEP);
                travelled += STEP;
                let Ok(solutions) = Arm.inverse_at(&pose, psi) else {
                    break;
                };
                let next = solutions
                    .iter()
                    .min_by(|a, b| {
                        squared_distance(a, &previous).total_cmp(&squared_distance(b, &previous))
                    })
                    .copied()
                    .expect("a solution");
                let (speed, tangent) = speed(&previous);
                let moved = max_difference(&next, &previous);
                if moved > 2.0 * speed * STEP + 1e-9 {
                    // The branch left the limits here (its neighbour is another branch).
                    let predicted: [f64; 7] =
                        std::array::from_fn(|j| previous[j] + direction * STEP * tangent[j]);
                    assert!(
                        limit_margin(&predicted) < 1e-5,
                        "the family jumps by {moved} at arm angle {psi} (speed {speed}) for the \
                         pose of {source:?}"
                    );
                    break;
                }
                previous = next;
                steps += 1;
            }
        }
    }
    eprintln!("{steps} steps of 1e-3 rad, {full_turns} full turns of the arm angle");
    assert!(steps > 1000, "only {steps} steps");
}

/// The bound on how far the nearest solution may lie from a source at ε from the stretched arm:
/// the elbow's two values merge there and the wrist distance determines q4 to about
/// rounding / ε, and no better than √(rounding) (≈ 1e-8 rad); the other joints follow q4's error
/// amplified by the shoulder's and the wrist's conditioning (divided by it at the call).
fn stretched_band(epsilon: f64) -> f64 {
    (1e-14 / epsilon).clamp(1e-9, 1e-6)
}

#[test]
fn the_stretched_arm_gives_exact_answers() {
    let mut rng = SplitMix64::new(83);
    let mut worst = [0.0f64; 5];
    let epsilons = [1e-3, 1e-6, 1e-9, 1e-12, 0.0];
    let mut cases = 0;
    while cases < 2000 {
        let mut source = random_joints(&mut rng);
        source[3] = 0.5;
        // The shoulder's and the wrist's conditioning (the elbow bent): the error of q4 reaches
        // the other joints amplified by up to its inverse.
        let conditioned = conditioning(&source);
        if conditioned < 1e-2 {
            continue;
        }
        cases += 1;
        for (k, &epsilon) in epsilons.iter().enumerate() {
            for sign in [1.0, -1.0] {
                source[3] = sign * epsilon;
                let pose = Arm.forward(&source);
                let psi = Arm.free_of(&source);
                assert!(psi.is_finite(), "the arm angle of {source:?} is {psi}");
                let solutions = Arm
                    .inverse_at(&pose, psi)
                    .unwrap_or_else(|e| panic!("stretched {source:?}: {e}"));
                for q in solutions.iter() {
                    assert!(q.iter().all(|x| x.is_finite()), "{q:?}");
                    let (position, angle) = pose_error(&Arm.forward(q), &pose);
                    assert!(
                        position <= 1e-12 && angle <= 1e-12,
                        "stretched at {epsilon:e}: {q:?} misses the pose of {source:?} by \
                         {position:e} m, {angle:e} rad"
                    );
                    assert!(within_limits(q), "{q:?}");
                }
                let closest = solutions
                    .iter()
                    .map(|q| max_difference(q, &source))
                    .fold(f64::INFINITY, f64::min);
                assert!(
                    closest <= stretched_band(epsilon.max(1e-300)) / conditioned,
                    "stretched at {epsilon:e}: {source:?} not among {solutions:?} ({closest:e})"
                );
                worst[k] = worst[k].max(closest);
                // Any other arm angle: exact too (the whole arm turns about its own line).
                let other = wrap(psi + rng.uniform(-3.0, 3.0));
                match Arm.inverse_at(&pose, other) {
                    Ok(solutions) => {
                        for q in solutions.iter() {
                            let (position, angle) = pose_error(&Arm.forward(q), &pose);
                            assert!(position <= 1e-12 && angle <= 1e-12, "{q:?}");
                        }
                    }
                    Err(IkError::OutsideLimits { .. }) => {}
                    Err(e) => panic!("stretched {source:?} at {other}: {e}"),
                }
                // The search over the family: a pose-reproducing answer or a typed error.
                if let Ok(nearest) = Arm.inverse_nearest(&pose, &source) {
                    let (position, angle) = pose_error(&Arm.forward(&nearest), &pose);
                    assert!(position <= 1e-12 && angle <= 1e-12, "{nearest:?}");
                }
            }
        }
    }
    for (epsilon, worst) in epsilons.iter().zip(worst) {
        eprintln!("stretched at {epsilon:e}: the source found within {worst:e} rad");
    }
}

#[test]
fn the_reference_plane_is_joint_3_at_0() {
    let mut rng = SplitMix64::new(84);
    let mut at_zero = 0;
    for _ in 0..1000 {
        let mut q = random_joints(&mut rng);
        q[2] = 0.0;
        if conditioning(&q) < 1e-3 {
            continue;
        }
        let psi = Arm.free_of(&q);
        // Joint 3 at 0 is the reference plane or its mirror image across S→W.
        assert!(
            psi.abs() <= 1e-9 || (psi.abs() - std::f64::consts::PI).abs() <= 1e-9,
            "{q:?}: arm angle {psi}"
        );
        if psi.abs() <= 1e-9 {
            at_zero += 1;
            // The solutions at the reference include it (`inverse` is `inverse_at(pose, 0)`).
            let pose = Arm.forward(&q);
            let solutions = Arm.inverse(&pose).unwrap();
            assert!(solutions.iter().any(|s| max_difference(s, &q) <= 1e-9));
            assert_eq!(solutions, Arm.inverse_at(&pose, Arm.reference()).unwrap());
        }
    }
    assert!(at_zero > 100, "{at_zero}");
    assert_eq!(Arm.reference(), 0.0);
    assert_eq!(
        Arm.free_range(),
        (-std::f64::consts::PI, std::f64::consts::PI)
    );
}

#[test]
fn errors_are_typed() {
    let q = [0.3, 0.5, -0.2, -1.2, 0.4, 1.1, 0.2];
    let pose = Arm.forward(&q);
    assert!(matches!(
        Arm.inverse_at(&pose, f64::NAN),
        Err(IkError::InvalidJoints { .. })
    ));
    // The arm angle is periodic.
    let psi = Arm.free_of(&q);
    let turned = Arm.inverse_at(&pose, psi + std::f64::consts::TAU).unwrap();
    assert!(turned.iter().any(|s| max_difference(s, &q) <= 1e-9));
    let far = Isometry3::translation(5.0, 0.0, 0.0);
    match Arm.inverse_at(&far, 0.0) {
        Err(IkError::Unreachable { distance }) => assert!(distance > 3.0, "{distance}"),
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        Arm.inverse_nearest(&far, &q),
        Err(IkError::Unreachable { .. })
    ));
    assert!(matches!(
        Arm.inverse_nearest(&pose, &[f64::NAN; 7]),
        Err(IkError::InvalidJoints { .. })
    ));
    let nan = Isometry3::translation(f64::NAN, 0.0, 0.0);
    assert!(matches!(
        Arm.inverse_at(&nan, 0.0),
        Err(IkError::InvalidPose { .. })
    ));
}

/// At (or within 1e-12 .. 1e-9 of) the wrist's singularity (q6 = 0: axes 5 and 7 in line) or the
/// shoulder's (q2 = 0: axes 1 and 3), only q5 ± q7 (q1 ± q3) is determined, and the solver keeps
/// one of the two at the seed's value: the other can come out beyond its limits though the source
/// is within them (q7 "would need 3.095" with q5 = −π/2 in the fuzz input
/// `fuzz_regressions/inverse/iiwa14_arm_angle_campaign_wrist_singular_joint_7_beyond_its_limit`).
/// The pair then trades within the limits: every source is solved at its own arm angle, each
/// solution within the limits and reproducing the pose within 1e-10.
#[test]
fn the_singular_wrist_and_shoulder_trade_within_the_limits() {
    let offsets = [0.0, 1e-12, 1e-11, 1e-10, 1e-9];
    let mut rng = SplitMix64::new(1224);
    for k in 0..4_000 {
        let mut source = random_joints(&mut rng);
        let joint = if k % 2 == 0 { 5 } else { 1 };
        let sign = if k / 2 % 2 == 0 { 1.0 } else { -1.0 };
        source[joint] = sign * offsets[k / 4 % offsets.len()];
        seven::assert_solved_at_own_parameter(&Arm, description(), &source);
    }
}

/// Near the shoulder's singularity (q2 from 3e-5 to 3e-4) with the elbow near stretched (q4
/// 1e-7 off) and joint 3 exactly at its limit: the stretched elbow's rounding, multiplied by
/// 1 / sin q2, put joint 3 up to 1e-6 beyond its limit, past the snap's window; joints 1 and 3
/// trade it back (the fuzz inputs `iiwa14_arm_angle_stretched_elbow_near_the_shoulder_singularity_*`).
#[test]
fn near_the_shoulder_singularity_joint_3_trades_onto_its_limit() {
    let mut rng = SplitMix64::new(2212);
    let seconds = [3e-5, 1e-4, 2.2e-4, 3e-4];
    for k in 0..2_000 {
        let mut source = random_joints(&mut rng);
        let side = |bit: usize| if k >> bit & 1 == 0 { 1.0 } else { -1.0 };
        source[1] = side(0) * seconds[k / 8 % seconds.len()];
        source[2] = on_limit(2, side(1));
        source[3] = side(2) * 1e-7;
        seven::assert_solved_at_own_parameter(&Arm, description(), &source);
    }
}

/// Within 1e-10 of the wrist's singularity (q6 from 2e-11 to 9.9e-11), where the arm angle's
/// solver once counted joint 5 as free and kept its seed, which misses the pose by up to 2 |q6|
/// (1.8e-10 rad in the fuzz input `fuzz_regressions/inverse/
/// iiwa14_arm_angle_wrist_within_1e-10_of_singular_joint_3_at_its_limit_misses_by_1.8e-10`, whose
/// joint 3 at its limit kept the polish from closing it): joint 5 now comes from the tilt, and
/// every source, some with joint 3 at its limit and joint 2 near the shoulder's singularity, is
/// solved at its own arm angle, each solution within the limits and reproducing the pose within
/// 1e-10.
#[test]
fn within_1e_10_of_the_singular_wrist_joint_5_is_not_free() {
    let sixths = [2e-11, 5e-11, 9e-11, 9.9e-11];
    let mut rng = SplitMix64::new(2412);
    for k in 0..4_000 {
        let mut source = random_joints(&mut rng);
        let side = |bit: usize| if k >> bit & 1 == 0 { 1.0 } else { -1.0 };
        source[5] = side(0) * sixths[k / 16 % sixths.len()];
        if k >> 1 & 1 == 0 {
            source[2] = on_limit(2, side(2));
        }
        if k >> 3 & 1 == 0 {
            source[1] = side(2) * 2.2e-4;
        }
        seven::assert_solved_at_own_parameter(&Arm, description(), &source);
    }
}

/// Near the stretched elbow (q4 1e-6 to 1e-5 off) with joints 5 and 6 both exactly at their
/// limits: holding joint 6 on its limit makes the others follow, and they push joint 5 beyond
/// its own by more than the closed form's hair (1.4e-7 against the 1e-7 window in the fuzz input
/// `fuzz_regressions/inverse/iiwa14_arm_angle_stretched_elbow_joints_5_6_at_their_limits_pushed_beyond`);
/// such a pushed joint is held too. Every source is solved at its own arm angle, each solution
/// within the limits and reproducing the pose within 1e-10.
#[test]
fn near_the_stretched_elbow_a_joint_the_followers_push_beyond_its_limit_is_held() {
    let elbows = [1e-6, 2e-6, 5e-6, 1e-5];
    let seconds = [1e-4, 1e-3, 1e-2];
    let mut rng = SplitMix64::new(2413);
    for k in 0..2_000 {
        let mut source = random_joints(&mut rng);
        let side = |bit: usize| if k >> bit & 1 == 0 { 1.0 } else { -1.0 };
        source[3] = side(0) * elbows[k / 8 % elbows.len()];
        source[1] = side(1) * seconds[k / 32 % seconds.len()];
        source[4] = on_limit(4, side(2));
        source[5] = on_limit(5, side(2));
        seven::assert_solved_at_own_parameter(&Arm, description(), &source);
    }
}

/// Near the stretched elbow (q4 3e-8 to 3e-7 off) and near the shoulder's singularity (q2 1e-4
/// to 3e-3 off) with joint 1 exactly at its limit, joint 6 at its own in half the sources: the
/// distance fixes the elbow only to √(rounding) there and joint 1 divides the upper arm's
/// direction by sin q2, so joint 1 comes out up to some 1e-6 beyond its limit (the fuzz inputs
/// `fuzz_regressions/inverse/iiwa14_arm_angle_inverse_at_stretched_elbow_near_*_at_their_limits_no_solution`
/// and `..._joint_1_at_its_limit_no_solution`), past the arm angle's old first window of 1e-7.
/// The followers now hold the arm angle beside the pose and the window is 1e-5: every source is
/// solved at its own arm angle, each solution within the limits, reproducing the pose within
/// 1e-10 and at the arm angle asked for within 1e-9 / |q2| (see below).
#[test]
fn near_the_stretched_elbow_and_the_shoulder_singularity_joint_1_at_its_limit_is_held_on_the_arm_angle(
) {
    let elbows = [3e-8, 1e-7, 3e-7];
    let seconds = [1e-4, 1e-3, 3e-3];
    let mut rng = SplitMix64::new(2414);
    for k in 0..2_000 {
        let mut source = random_joints(&mut rng);
        let side = |bit: usize| if k >> bit & 1 == 0 { 1.0 } else { -1.0 };
        source[3] = side(0) * elbows[k / 16 % elbows.len()];
        source[1] = side(1) * seconds[k / 48 % seconds.len()];
        source[0] = on_limit(0, side(2));
        if k >> 3 & 1 == 0 {
            source[5] = on_limit(5, side(2));
        }
        seven::assert_solved_at_own_parameter(&Arm, description(), &source);
        // With the elbow stretched the shoulder–wrist line lies about |q2| off joint 1's axis,
        // where the arm angle's reference plane is undefined: the pose fixes the arm angle only
        // to 1e-9 over that.
        let psi = Arm.free_of(&source);
        let pose = Arm.forward(&source);
        for q in Arm.inverse_at(&pose, psi).unwrap().iter() {
            assert!(
                wrap(Arm.free_of(q) - psi).abs() <= 1e-9 / source[1].abs(),
                "{source:?}: {q:?} has arm angle {}, not {psi}",
                Arm.free_of(q)
            );
        }
    }
}
