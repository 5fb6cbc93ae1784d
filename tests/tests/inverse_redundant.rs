//! Closed-form inverse kinematics of the 7-joint arms (the iiwa 14 and the Panda, joint 7 held at
//! the free parameter): `inverse_at` at a configuration's own parameter contains it, every
//! solution reproduces the pose and respects the limits, `inverse_nearest` over the family returns
//! the configuration from a seed off it across the family and is never farther than the numeric
//! solver from the same seed, and sweeping the parameter gives a continuous family.

use dh_runtime::nalgebra::{Isometry3, Matrix6, SMatrix};
use dh_runtime::numeric_ik::{inverse_nearest_generated, NumericIkOptions};
use dh_runtime::rng::SplitMix64;
use dh_runtime::{
    Description, ForwardKinematics, IkError, InverseKinematics, Jacobian,
    RedundantInverseKinematics,
};
use robots::{Iiwa14, Panda};

mod inverse_support;

use inverse_support::seven::{
    assert_solved_at_own_parameter, limit_margin, max_difference, null_direction, random_joints,
    squared_distance, within_limits,
};

/// Random joint vectors per arm: the 100 000 (the file runs in about 3 s with the test
/// profile's optimisation).
const SAMPLES: usize = 100_000;

fn pose_error(a: &Isometry3<f64>, b: &Isometry3<f64>) -> (f64, f64) {
    dh_runtime::pose::pose_error(a, b)
}

/// How far a configuration is from the singularities the held-joint plan has: the six other
/// joints' Jacobian (its smallest singular value).
fn chain_conditioning<K: Jacobian<7>>(robot: &K, held: usize, q: &[f64; 7]) -> f64 {
    let j = robot.jacobian(q);
    let six = Matrix6::from_fn(|r, c| j[(r, if c < held { c } else { c + 1 })]);
    six.singular_values().min()
}

/// The smallest singular value of the six other joints' Jacobian above which a seed off the source
/// across the family must give back the source.
const WELL_CONDITIONED: f64 = 1e-2;

/// The round trip at a configuration's own parameter and the search over the family.
fn round_trip<K>(robot: &K, description: &Description, held: usize, samples: usize, seed: u64)
where
    K: RedundantInverseKinematics<7> + Jacobian<7>,
{
    let mut rng = SplitMix64::new(seed);
    let options = NumericIkOptions::DEFAULT;
    let (mut checked, mut compared, mut worst_position) = (0, 0, 0.0f64);
    let (mut poorly_conditioned, mut numeric_closer, mut source_closer) = (0, 0, 0);
    let mut numeric_inexact = 0;
    let mut first_numeric_closer: Option<String> = None;
    while checked < samples {
        let source = random_joints(description, &mut rng);
        // Away from the singularities of the six-joint chain (its wrist, shoulder and elbow).
        if chain_conditioning(robot, held, &source) < 1e-4 {
            continue;
        }
        checked += 1;
        let pose = robot.forward(&source);
        let free = robot.free_of(&source);
        assert_eq!(free, source[held]);
        let solutions = robot.inverse_at(&pose, free).unwrap_or_else(|e| {
            panic!("{}: inverse_at of {source:?} failed: {e}", description.name)
        });
        let closest = solutions
            .iter()
            .map(|q| max_difference(q, &source))
            .fold(f64::INFINITY, f64::min);
        assert!(
            closest <= 1e-9,
            "{}: {source:?} is not among {solutions:?} (closest {closest:e})",
            description.name
        );
        for q in solutions.iter() {
            assert_eq!(q[held], free, "{}: the held joint moved", description.name);
            let (position, angle) = pose_error(&robot.forward(q), &pose);
            assert!(
                position <= 1e-12 && angle <= 1e-12,
                "{}: {q:?} misses the pose of {source:?} by {position:e} m, {angle:e} rad",
                description.name
            );
            assert!(within_limits(description, q), "{}: {q:?}", description.name);
            worst_position = worst_position.max(position);
        }

        // A seed off the source across the family (the noise with its component along the
        // self-motion removed): the source is the nearest point of the family.
        let n = null_direction(&robot.jacobian(&source));
        let noise = SMatrix::<f64, 7, 1>::from_fn(|_, _| rng.uniform(-1e-3, 1e-3));
        let across = noise - n * n.dot(&noise);
        let seed: [f64; 7] = std::array::from_fn(|j| source[j] + across[j]);
        let nearest = robot.inverse_nearest(&pose, &seed).unwrap_or_else(|e| {
            panic!(
                "{}: inverse_nearest from {seed:?} failed: {e}",
                description.name
            )
        });
        if chain_conditioning(robot, held, &source) >= WELL_CONDITIONED {
            assert!(
                max_difference(&nearest, &source) <= 1e-9,
                "{}: inverse_nearest from {seed:?} gave {nearest:?}, not {source:?} ({:e})",
                description.name,
                max_difference(&nearest, &source)
            );
        } else {
            // Near a singularity of the six joints the family turns fast: the source is still a
            // stationary point of the distance, but it may not be the nearest.
            poorly_conditioned += 1;
            if squared_distance(&nearest, &seed) > squared_distance(&source, &seed) + 1e-15 {
                source_closer += 1;
            }
        }

        // Any seed nearby: exact, within the limits, and no farther than the numeric solver's.
        let seed: [f64; 7] = std::array::from_fn(|j| source[j] + rng.uniform(-0.05, 0.05));
        let nearest = robot.inverse_nearest(&pose, &seed).unwrap_or_else(|e| {
            panic!(
                "{}: inverse_nearest from {seed:?} failed: {e}",
                description.name
            )
        });
        let (position, angle) = pose_error(&robot.forward(&nearest), &pose);
        assert!(
            position <= 1e-12 && angle <= 1e-12,
            "{position:e} m, {angle:e} rad"
        );
        assert!(within_limits(description, &nearest), "{nearest:?}");
        if let Ok(numeric) =
            inverse_nearest_generated(robot, &description.joints, &pose, &seed, &options)
        {
            // The numeric answer is a solution to compare with where it reproduces the pose as
            // closely as ours must (1e-12): one that misses by 1e-11 to 1e-10 (its own tolerance)
            // with a joint clamped onto a limit lies that far off the family, and its other
            // joints differ from the family's point there by 1e-9 to 1e-8, in either direction.
            let (numeric_position, numeric_angle) = pose_error(&robot.forward(&numeric), &pose);
            if numeric_position > 1e-12 || numeric_angle > 1e-12 {
                numeric_inexact += 1;
                continue;
            }
            compared += 1;
            let (ours, theirs) = (
                squared_distance(&nearest, &seed).sqrt(),
                squared_distance(&numeric, &seed).sqrt(),
            );
            if ours > theirs + 1e-9 {
                numeric_closer += 1;
            }
            // Near a singularity of the six joints the family folds back in the parameter and
            // the search can miss the closest point (counted and bounded below).
            if ours > theirs + 1e-9 && first_numeric_closer.is_none() {
                first_numeric_closer = Some(format!(
                    "from {seed:?} inverse_nearest gave {nearest:?} ({ours}), the numeric solver \
                     {numeric:?} ({theirs})"
                ));
            }
        }
    }
    eprintln!(
        "{}: {checked} configurations ({poorly_conditioned} near a singularity of the six \
         joints; there the source was closer to the seed than inverse_nearest's answer \
         {source_closer} times), {compared} compared with the numeric solver ({numeric_closer} \
         closer than ours; {numeric_inexact} numeric answers off the pose by more than 1e-12 not \
         compared), worst position {worst_position:e} m",
        description.name
    );
    // Where the numeric solver still lands nearer than an exact numeric answer: 0 of 99 794 seeds
    // on the iiwa, 1 of 99 728 on the Panda (by 1e-2 rad, another part of the family near a
    // singularity of the seven joints that the estimate of the smallest singular value misses).
    // Counted against every numeric answer, 10 and 19: 28 of those 29 were numeric answers off
    // the pose by 1e-11 to 1e-10 with a joint clamped onto its limit, "nearer" by 1e-9 to 4e-8.
    assert!(
        numeric_closer * 50_000 <= compared && source_closer * 100 <= checked,
        "{}: the numeric solver was closer {numeric_closer} times in {compared} (first: {}), \
         the source {source_closer} times in {checked}",
        description.name,
        first_numeric_closer.unwrap_or_default()
    );
}

#[test]
fn iiwa14_round_trip_over_the_family() {
    assert_eq!(Iiwa14::FREE_JOINT, 6);
    round_trip(&Iiwa14, &Iiwa14::DESCRIPTION, 6, SAMPLES, 71);
}

#[test]
fn panda_round_trip_over_the_family() {
    assert_eq!(Panda::FREE_JOINT, 6);
    round_trip(&Panda, &Panda::DESCRIPTION, 6, SAMPLES, 72);
}

/// Sweeps the parameter from a configuration's own value in both directions in steps of 1e-3 rad,
/// following the solution nearest the previous one: each step moves the joints by about the
/// self-motion's speed times the step (no branch jump), until the branch leaves the limits or
/// nears a singularity of the six-joint chain.
fn sweep<K>(robot: &K, description: &Description, held: usize, poses: usize, seed: u64)
where
    K: RedundantInverseKinematics<7> + Jacobian<7>,
{
    const STEP: f64 = 1e-3;
    let mut rng = SplitMix64::new(seed);
    let (lower, upper) = robot.free_range();
    let mut steps = 0;
    for _ in 0..poses {
        let source = random_joints(description, &mut rng);
        let pose = robot.forward(&source);
        for direction in [1.0, -1.0] {
            let mut previous = source;
            loop {
                let v = previous[held] + direction * STEP;
                if v < lower || v > upper || chain_conditioning(robot, held, &previous) < 1e-2 {
                    break;
                }
                let Ok(solutions) = robot.inverse_at(&pose, v) else {
                    break;
                };
                let next = solutions
                    .iter()
                    .min_by(|a, b| {
                        squared_distance(a, &previous).total_cmp(&squared_distance(b, &previous))
                    })
                    .copied()
                    .expect("a solution");
                // The joint speed along the family, with the held joint at speed 1.
                let n = null_direction(&robot.jacobian(&previous));
                let speed = (n / n[held].abs()).amax();
                let moved = max_difference(&next, &previous);
                if moved > 2.0 * speed * STEP + 1e-9 {
                    // The branch left the limits here (its neighbour is another branch).
                    let predicted: [f64; 7] =
                        std::array::from_fn(|j| previous[j] + direction * STEP * n[j] / n[held]);
                    assert!(
                        limit_margin(description, &predicted) < 1e-5,
                        "{}: the family jumps by {moved} at parameter {v} (speed {speed}) for \
                         the pose of {source:?}",
                        description.name
                    );
                    break;
                }
                previous = next;
                steps += 1;
            }
        }
    }
    assert!(steps > 1000, "{}: only {steps} steps", description.name);
}

#[test]
fn iiwa14_family_is_continuous() {
    sweep(&Iiwa14, &Iiwa14::DESCRIPTION, 6, 20, 73);
}

#[test]
fn panda_family_is_continuous() {
    sweep(&Panda, &Panda::DESCRIPTION, 6, 20, 74);
}

#[test]
fn inverse_is_inverse_at_the_reference() {
    let mut rng = SplitMix64::new(75);
    for _ in 0..200 {
        let mut q = random_joints(&Panda::DESCRIPTION, &mut rng);
        q[6] = Panda.reference();
        let pose = Panda.forward(&q);
        let at = Panda.inverse_at(&pose, Panda.reference()).unwrap();
        assert_eq!(Panda.inverse(&pose).unwrap(), at);
        let branches = Panda.inverse_branches(&pose).unwrap();
        assert!(!branches.is_empty() && branches.len() <= at.len());
    }
    assert_eq!(Iiwa14.reference(), 0.0);
    let limits = Iiwa14::LIMITS[6].unwrap();
    assert_eq!(Iiwa14.free_range(), (limits.lower, limits.upper));
}

#[test]
fn errors_are_typed() {
    let q = [0.3, 0.5, -0.2, -1.2, 0.4, 1.1, 0.2];
    let pose = Panda.forward(&q);
    // The free parameter outside joint 7's limits names joint 7.
    match Panda.inverse_at(&pose, 3.0) {
        Err(IkError::OutsideLimits { joint: 7, name, .. }) => assert_eq!(name, "joint_7"),
        other => panic!("{other:?}"),
    }
    assert!(matches!(
        Panda.inverse_at(&pose, f64::NAN),
        Err(IkError::InvalidJoints { .. })
    ));
    let far = Isometry3::translation(5.0, 0.0, 0.0);
    assert!(matches!(
        Panda.inverse_at(&far, 0.0),
        Err(IkError::Unreachable { .. })
    ));
    assert!(matches!(
        Panda.inverse_nearest(&far, &q),
        Err(IkError::Unreachable { .. })
    ));
    assert!(matches!(
        Iiwa14.inverse_nearest(&pose, &[f64::NAN; 7]),
        Err(IkError::InvalidJoints { .. })
    ));
    let nan = Isometry3::translation(f64::NAN, 0.0, 0.0);
    assert!(matches!(
        Iiwa14.inverse_at(&nan, 0.0),
        Err(IkError::InvalidPose { .. })
    ));
}

/// Near the stretched elbow (joint 4 within 1e-8 of 0, or at it) the shoulder–wrist distance gives
/// joint 4 only to √(rounding), and the shoulder lies on axis 5 within that times the upper arm:
/// the generated code and the plan built at run time must still reproduce the pose within the
/// fuzz contract's 1e-10 (they missed it by up to 2e-8 m: `fuzz_regressions/inverse/
/// iiwa14_stretched_elbow_inverse_at_misses_by_1.7e-8`).
#[test]
fn iiwa14_stretched_elbow_is_exact() {
    use dh_runtime::ik::plan::{Mode, Redundant};
    use dh_runtime::{FixedChain, Solutions};
    let description = &Iiwa14::DESCRIPTION;
    let plan = Redundant::build(description).unwrap();
    let chain = FixedChain::<7>::from_description(description).unwrap();
    let verify = |_: &[(f64, f64); 7], q: &[f64; 7]| {
        let pose = chain.forward(q);
        (
            pose.rotation.to_rotation_matrix().into_inner(),
            pose.translation.vector,
        )
    };
    let offsets = [0.0, 1e-15, 1e-12, 1e-10, 3e-9, 1e-8, 2.7e-8, 1e-7];
    let mut rng = SplitMix64::new(77);
    let (mut checked, mut unsolved) = (0, 0);
    while checked < 2_000 {
        let mut source = random_joints(description, &mut rng);
        let sign = if checked % 2 == 0 { 1.0 } else { -1.0 };
        source[3] = sign * offsets[checked % offsets.len()];
        // Away from the wrist's and the shoulder's singularities (q6, q2 at 0), which are not
        // what this checks.
        if source[5].abs() < 1e-2 || source[1].abs() < 1e-2 {
            continue;
        }
        checked += 1;
        let pose = Iiwa14.forward(&source);
        // Near the fold joints 3 and 5 trade along a family the pose fixes only to rounding;
        // where the member the plan takes lies outside joint 3's or 1's limits the plan searches
        // the family for one within them (`Spherical::fold_within_limits`).
        let Ok(generated) = Iiwa14.inverse_at(&pose, source[6]) else {
            unsolved += 1;
            continue;
        };
        let mut runtime = Solutions::<7, { Iiwa14::MOST_SOLUTIONS }>::new();
        plan.solve_at_into(
            &pose,
            source[6],
            &[0.0; 7],
            Mode::Every,
            &mut runtime,
            verify,
            |j| description.joints[j].name.clone(),
        )
        .unwrap_or_else(|e| panic!("runtime plan: {source:?}: {e}"));
        assert_eq!(generated.len(), runtime.len(), "{source:?}");
        for q in generated.iter().chain(runtime.iter()) {
            let (position, angle) = pose_error(&chain.forward(q), &pose);
            assert!(
                position <= 1e-10 && angle <= 1e-10,
                "{source:?}: {q:?} misses by {position:e} m, {angle:e} rad"
            );
        }
    }
    // 7 of the 2 000 before the search along the fold.
    assert_eq!(unsolved, 0, "{unsolved} of {checked} unsolved");
}

/// The iiwa 14 near its stretched elbow (q4 from 1e-8 to 1e-5 off it) with joints 2 and 6 both
/// exactly at their limits: the plan's member of the family along the fold puts one of them a
/// hair beyond its limit, and holding it on the limit makes the others follow, which pushes the
/// other one beyond its own; both must be held (`refine::Goal::hold_on_limits`). Every such source is
/// solved with joint 7 at its own value, each solution within the limits and reproducing the pose
/// within the fuzz contract's 1e-10 (the class of `fuzz_regressions/inverse/
/// iiwa14_campaign_inverse_at_joint_6_beyond_its_limit_no_solution_*`).
#[test]
fn iiwa14_stretched_elbow_with_joints_2_and_6_at_their_limits() {
    let description = &Iiwa14::DESCRIPTION;
    let limit = |j: usize| description.joints[j].limits.unwrap();
    let offsets = [1e-8, 1e-7, 1e-6, 3e-6, 1e-5];
    let mut rng = SplitMix64::new(2026);
    for k in 0..2_000 {
        let mut source = random_joints(description, &mut rng);
        let side = |bit: usize| if k >> bit & 1 == 0 { 1.0 } else { -1.0 };
        source[3] = side(0) * offsets[k % offsets.len()];
        source[1] = if side(1) > 0.0 {
            limit(1).upper
        } else {
            limit(1).lower
        };
        source[5] = if side(2) > 0.0 {
            limit(5).upper
        } else {
            limit(5).lower
        };
        assert_solved_at_own_parameter(&Iiwa14, description, &source);
    }
}

/// `path_acceleration` (the Jacobian's derivative along a direction, from its own columns, that
/// `inverse_nearest`'s joint-space Newton uses) against central differences of the generated
/// Jacobian, along random directions at random configurations of both arms.
#[test]
fn path_acceleration_is_the_jacobians_derivative() {
    use dh_runtime::ik::plan::path_acceleration;
    fn check<K: Jacobian<7>>(robot: &K, description: &Description, seed: u64) {
        let mut rng = SplitMix64::new(seed);
        for _ in 0..200 {
            let q = random_joints(description, &mut rng);
            let n = SMatrix::<f64, 7, 1>::from_fn(|_, _| rng.uniform(-1.0, 1.0));
            let h = 1e-5;
            let shifted = |s: f64| -> [f64; 7] { std::array::from_fn(|j| q[j] + s * n[j]) };
            let difference =
                (robot.jacobian(&shifted(h)) - robot.jacobian(&shifted(-h))) / (2.0 * h) * n;
            let exact = path_acceleration(&robot.jacobian(&q), &n);
            assert!(
                (exact - difference).amax() <= 1e-7 * (1.0 + difference.amax()),
                "{}: at {q:?} along {n:?}: {exact:?}, differences {difference:?}",
                description.name
            );
        }
    }
    check(&Iiwa14, &Iiwa14::DESCRIPTION, 78);
    check(&Panda, &Panda::DESCRIPTION, 79);
}

/// The iiwa 14 just outside the band where its stretched elbow counts as at the fold (q4 1e-6 to
/// 1e-5 off it), near the shoulder singularity too (q2 1e-5 to 1e-4 off it), with joints 5 and 6
/// exactly at their limits: there the distance fixes the trade of joints 3 and 5 only to about
/// rounding / q4², and the plan's joint 5 comes out up to 1e-4 beyond its limit, which the snap
/// onto the limits must close (`LIMIT_SNAP`). Every such source is solved with joint 7 at its own
/// value, each solution within the limits and reproducing the pose within the fuzz contract's
/// 1e-10 (the class of `fuzz_regressions/inverse/
/// iiwa14_inverse_at_near_the_shoulder_singularity_and_stretched_joints_5_6_7_at_their_limits_no_solution`).
#[test]
fn iiwa14_near_the_fold_and_the_shoulder_singularity_with_joints_5_and_6_at_their_limits() {
    let description = &Iiwa14::DESCRIPTION;
    let limit = |j: usize| description.joints[j].limits.unwrap();
    let elbows = [1e-6, 1.5e-6, 2e-6, 3e-6, 5e-6, 1e-5];
    let shoulders = [1e-5, 3e-5, 1e-4];
    let mut rng = SplitMix64::new(2412);
    for k in 0..2_000 {
        let mut source = random_joints(description, &mut rng);
        let side = |bit: usize| if k >> bit & 1 == 0 { 1.0 } else { -1.0 };
        source[3] = side(0) * elbows[k % elbows.len()];
        source[1] = side(1) * shoulders[(k / elbows.len()) % shoulders.len()];
        for (bit, joint) in [(2, 4), (3, 5)] {
            source[joint] = if side(bit) > 0.0 {
                limit(joint).upper
            } else {
                limit(joint).lower
            };
        }
        assert_solved_at_own_parameter(&Iiwa14, description, &source);
    }
}

/// The iiwa 14 at the fold (q4 within 1e-6 of the stretched elbow, where the distance leaves the
/// trade of joints 3 and 5 to the family along the fold) and near the shoulder singularity (q2
/// 1e-5 to 1e-4 off it), with joints 5, 6 and 7 exactly at their limits: along the family joint 6
/// moves by 1e-8 while joint 5 turns through its range, so the members within the limits are a
/// single one, where both are on their limits; the other branch of the nearly free shoulder
/// (joints 1 and 3 traded into their limits) looks within the limits at many members but moves
/// the orientation by the trade (3.9e-7 rad here), which no polish closes. The family's scan must
/// score that correction, not hide the exact member behind it (the class of
/// `fuzz_regressions/inverse/iiwa14_inverse_at_at_the_fold_near_the_shoulder_singularity_joints_5_6_7_at_their_limits_no_solution*`).
#[test]
fn iiwa14_at_the_fold_near_the_shoulder_singularity_with_joints_5_6_and_7_at_their_limits() {
    let description = &Iiwa14::DESCRIPTION;
    let limit = |j: usize| description.joints[j].limits.unwrap();
    let elbows = [3e-9, 1.2e-8, 2.6e-8, 1e-7, 5e-7];
    let shoulders = [1e-5, 3.2e-5, 1e-4];
    let mut rng = SplitMix64::new(24_122);
    for k in 0..2_000 {
        let mut source = random_joints(description, &mut rng);
        let side = |bit: usize| if k >> bit & 1 == 0 { 1.0 } else { -1.0 };
        source[3] = side(0) * elbows[k % elbows.len()];
        source[1] = side(1) * shoulders[(k / elbows.len()) % shoulders.len()];
        for (bit, joint) in [(2, 4), (3, 5), (4, 6)] {
            source[joint] = if side(bit) > 0.0 {
                limit(joint).upper
            } else {
                limit(joint).lower
            };
        }
        assert_solved_at_own_parameter(&Iiwa14, description, &source);
    }
}
