//! The compile-time IK self-check: the plan's interpreter (the very function the generated code
//! calls on its `const` plan) run at sample joint vectors spread over the branches, with the
//! numeric DH chain as its forward kinematics. Each sample must be among the solutions of its
//! pose, and every solution must reproduce the pose; a mismatch is a compile error naming the
//! plan's step that lost the sample.
//!
//! What this covers: the plan (its family, every folded constant, the steps' branch enumeration
//! and limits handling) and the interpreter. What it does not: the generated verification
//! function (`forward_parts_sin_cos`, covered by the FK self-check) and the emitted literal of the
//! plan, which is compared with a plan built at run time by the tests
//! (`tests/tests/inverse_emitted_matches_runtime.rs`).

use std::cell::RefCell;

use dh_runtime::ik::plan::{ArmAngle, Mode, Plan, Redundant, MAX_SOLUTIONS};
use dh_runtime::nalgebra::{Isometry3, Matrix3, Vector3};
use dh_runtime::pose::pose_error;
use dh_runtime::rng::SplitMix64;
use dh_runtime::{Description, FixedChain, ForwardKinematics, Solutions};

/// Joint vectors checked.
pub const SAMPLES: usize = 8;

/// How far (radians, metres) a returned solution may be from the sample, and a solution's pose
/// from the sample's: far above rounding, far below any real mistake.
const TOLERANCE: f64 = 1e-9;

/// The numeric chain's tool pose (`Chain::end_pose`: base, each DH row's transform, tool,
/// multiplied in order), each row's transform computed once per joint value: the branches the
/// solver verifies and the 2π-equivalents of its solutions share most joint values.
struct Reference {
    chain: FixedChain<6>,
    /// For each joint, the values met so far and the row's transform at them.
    links: RefCell<[Vec<Met>; 6]>,
}

/// A joint value (its bits) and its DH row's transform.
type Met = (u64, Isometry3<f64>);

impl ForwardKinematics<6> for Reference {
    /// The chain's tool pose at `q`.
    fn forward(&self, q: &[f64; 6]) -> Isometry3<f64> {
        let chain = self.chain.chain();
        let mut pose = *chain.base();
        for (joint, &value) in q.iter().enumerate() {
            pose *= self.link(joint, value);
        }
        pose * *chain.tool()
    }
}

impl Reference {
    fn link(&self, joint: usize, value: f64) -> Isometry3<f64> {
        let bits = value.to_bits();
        if let Some((_, link)) = self.links.borrow()[joint].iter().find(|(b, _)| *b == bits) {
            return *link;
        }
        let link = self
            .chain
            .chain()
            .link_transform(joint, value)
            .expect("a six-joint chain");
        self.links.borrow_mut()[joint].push((bits, link));
        link
    }

    /// Forgets the joint values met so far (each sample meets its own).
    fn clear(&self) {
        self.links.borrow_mut().iter_mut().for_each(Vec::clear);
    }
}

/// Checks `plan` against the numeric chain of `description`.
pub fn run(description: &Description, plan: &Plan) -> Result<(), String> {
    let chain = Reference {
        chain: FixedChain::<6>::from_description(description).map_err(|e| e.to_string())?,
        links: RefCell::new(Default::default()),
    };
    let verify = |_: &[(f64, f64); 6], q: &[f64; 6]| matrix_pose(&chain, q);
    let name = |j: usize| description.joints[j].name.clone();
    let mut rng = SplitMix64::new(0x1c_5e1f);
    let mut solutions = Box::new(Solutions::<6, MAX_SOLUTIONS>::new());
    for attempt in 0..SAMPLES {
        let drawn: [f64; 6] = draw(&mut rng, description);
        // Spread over the branches: the drawn pose's branch number `attempt` becomes the sample.
        solutions.clear();
        chain.clear();
        let pose = chain.forward(&drawn);
        let seed = [0.0; 6];
        if plan
            .solve_into(&pose, &seed, Mode::Branches, &mut solutions, verify, name)
            .is_err()
        {
            return Err(failure(plan, &pose, &drawn, "returned no solution"));
        }
        let sample = solutions[attempt % solutions.len()];
        let pose = chain.forward(&sample);
        solutions.clear();
        if let Err(error) =
            plan.solve_into(&pose, &sample, Mode::Every, &mut solutions, verify, name)
        {
            return Err(failure(plan, &pose, &sample, &format!("failed: {error}")));
        }
        contains_and_reproduces(&chain, &solutions, &sample, &pose)
            .map_err(|what| failure(plan, &pose, &sample, &what))?;
    }
    Ok(())
}

/// Checks the plan of a 7-joint arm with one joint held against the numeric chain of
/// `description`: at [`SAMPLES`] joint vectors spread over the branches (and over the free
/// parameter's range), each sample must be among the solutions at its own parameter value and
/// every solution must reproduce the pose.
pub fn run_redundant(description: &Description, plan: &Redundant) -> Result<(), String> {
    let chain = FixedChain::<7>::from_description(description).map_err(|e| e.to_string())?;
    let verify = |_: &[(f64, f64); 7], q: &[f64; 7]| matrix_pose(&chain, q);
    let name = |j: usize| description.joints[j].name.clone();
    let held = plan.held_index();
    let family = plan.plan.family_name();
    let mut rng = SplitMix64::new(0x7e_5e1f);
    let mut solutions = Box::new(Solutions::<7, MAX_SOLUTIONS>::new());
    for attempt in 0..SAMPLES {
        let drawn: [f64; 7] = draw(&mut rng, description);
        let free = drawn[held];
        solutions.clear();
        let pose = chain.forward(&drawn);
        if let Err(error) = plan.solve_at_into(
            &pose,
            free,
            &[0.0; 7],
            Mode::Branches,
            &mut solutions,
            verify,
            name,
        ) {
            return Err(redundant_failure(
                family,
                &drawn,
                &format!("failed: {error}"),
            ));
        }
        let sample = solutions[attempt % solutions.len()];
        let pose = chain.forward(&sample);
        solutions.clear();
        if let Err(error) = plan.solve_at_into(
            &pose,
            plan.free_of(&sample),
            &sample,
            Mode::Every,
            &mut solutions,
            verify,
            name,
        ) {
            return Err(redundant_failure(
                family,
                &sample,
                &format!("failed: {error}"),
            ));
        }
        contains_and_reproduces(&chain, &solutions, &sample, &pose)
            .map_err(|what| redundant_failure(family, &sample, &what))?;
    }
    Ok(())
}

/// The IK self-check of an S-R-S arm with the arm angle free: for [`SAMPLES`] random joint vectors
/// within limits, the solutions at each sample's own arm angle must contain it and every one must
/// reproduce the pose.
pub fn run_arm_angle(description: &Description, plan: &ArmAngle) -> Result<(), String> {
    let chain = FixedChain::<7>::from_description(description).map_err(|e| e.to_string())?;
    let verify = |_: &[(f64, f64); 7], q: &[f64; 7]| matrix_pose(&chain, q);
    let name = |j: usize| description.joints[j].name.clone();
    let mut rng = SplitMix64::new(0xa7_a9_1e);
    let mut solutions = Box::new(Solutions::<7, MAX_SOLUTIONS>::new());
    for _ in 0..SAMPLES {
        let sample: [f64; 7] = draw(&mut rng, description);
        let pose = chain.forward(&sample);
        solutions.clear();
        if let Err(error) = plan.solve_at_into(
            &pose,
            plan.free_of(&sample),
            &sample,
            Mode::Every,
            &mut solutions,
            verify,
            name,
        ) {
            return Err(arm_angle_failure(&sample, &format!("failed: {error}")));
        }
        contains_and_reproduces(&chain, &solutions, &sample, &pose)
            .map_err(|what| arm_angle_failure(&sample, &what))?;
    }
    Ok(())
}

/// The pose of `q` as a plan's verification takes it: rotation matrix and translation.
fn matrix_pose<const N: usize>(
    chain: &impl ForwardKinematics<N>,
    q: &[f64; N],
) -> (Matrix3<f64>, Vector3<f64>) {
    let pose = chain.forward(q);
    (
        pose.rotation.to_rotation_matrix().into_inner(),
        pose.translation.vector,
    )
}

/// A joint vector uniform within the description's sample ranges.
fn draw<const N: usize>(rng: &mut SplitMix64, description: &Description) -> [f64; N] {
    std::array::from_fn(|j| {
        let (lower, upper) = description.joints[j].sample_range();
        rng.uniform(lower, upper)
    })
}

/// Whether `solutions` contain `sample` and every one reproduces `pose` (within [`TOLERANCE`]);
/// what is wrong otherwise, for the failure message.
fn contains_and_reproduces<const N: usize, const C: usize>(
    chain: &impl ForwardKinematics<N>,
    solutions: &Solutions<N, C>,
    sample: &[f64; N],
    pose: &Isometry3<f64>,
) -> Result<(), String> {
    let found = solutions.iter().any(|q| {
        q.iter()
            .zip(sample)
            .all(|(a, b)| (a - b).abs() <= TOLERANCE)
    });
    if !found {
        return Err("did not return it".into());
    }
    for q in solutions.iter() {
        let (position, angle) = pose_error(&chain.forward(q), pose);
        if position > TOLERANCE || angle > TOLERANCE {
            return Err(format!(
                "returned {q:?}, which misses it by {position:e} m, {angle:e} rad"
            ));
        }
    }
    Ok(())
}

fn arm_angle_failure(q: &[f64; 7], what: &str) -> String {
    format!(
        "dh-macro's IK self-check failed: for the pose of {q:?} at its own arm angle the \
         closed-form plan of the S-R-S arm {what}. No code was generated. This is a bug in \
         dh-macro: please report it with the YAML file."
    )
}

fn redundant_failure(family: &str, q: &[f64; 7], what: &str) -> String {
    format!(
        "dh-macro's IK self-check failed: for the pose of {q:?} at its own free parameter the \
         closed-form plan of the six joints left ({family}) {what}. No code was generated. This \
         is a bug in dh-macro: please report it with the YAML file."
    )
}

fn failure(
    plan: &Plan,
    pose: &dh_runtime::nalgebra::Isometry3<f64>,
    q: &[f64; 6],
    what: &str,
) -> String {
    let step = plan
        .missing_step(pose, q, 1e-6)
        .unwrap_or("the limits or the verification");
    format!(
        "dh-macro's IK self-check failed: for the pose of {q:?} the closed-form plan ({}) {what}; \
         the step that lost it: {step}. No code was generated. This is a bug in dh-macro: please \
         report it with the YAML file.",
        plan.family_name()
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use dh_runtime::ik::plan::Family;

    fn load(file: &str) -> Description {
        let path = format!("{}/../robots/{file}", env!("CARGO_MANIFEST_DIR"));
        Description::from_file(&path).unwrap()
    }

    #[test]
    fn the_built_in_plans_pass() {
        for file in [
            "kr210.yaml",
            "puma560.yaml",
            "ur5.yaml",
            "ur10e.yaml",
            "stanford.yaml",
        ] {
            let description = load(file);
            run(&description, &Plan::build(&description).unwrap())
                .unwrap_or_else(|e| panic!("{file}: {e}"));
        }
    }

    /// The remembered row transforms give the chain's own pose, bit for bit, whether a joint
    /// value is met for the first time or again.
    #[test]
    fn the_reference_is_the_chain() {
        let description = load("kr210.yaml");
        let chain = FixedChain::<6>::from_description(&description).unwrap();
        let reference = Reference {
            chain: chain.clone(),
            links: RefCell::new(Default::default()),
        };
        let mut rng = SplitMix64::new(7);
        let mut q: [f64; 6] = std::array::from_fn(|_| rng.uniform(-3.0, 3.0));
        for _ in 0..20 {
            // a new value for one joint, the others met before
            q[(rng.next_u64() % 6) as usize] = rng.uniform(-3.0, 3.0);
            let (expected, got) = (chain.forward(&q), reference.forward(&q));
            let bits = |pose: &Isometry3<f64>| {
                let t = pose.translation.vector;
                let r = pose.rotation.coords;
                [t[0], t[1], t[2], r[0], r[1], r[2], r[3]].map(f64::to_bits)
            };
            assert_eq!(bits(&got), bits(&expected), "{q:?}");
        }
    }

    #[test]
    fn the_seven_joint_plans_pass_and_a_wrong_axis_is_caught() {
        for file in ["iiwa14.yaml", "panda.yaml"] {
            let description = load(file);
            let plan = Redundant::build(&description).unwrap();
            run_redundant(&description, &plan).unwrap_or_else(|e| panic!("{file}: {e}"));
            let mut wrong = plan;
            wrong.point[0] += 1e-3;
            let message = run_redundant(&description, &wrong).unwrap_err();
            assert!(message.contains("IK self-check failed"), "{message}");
        }
    }

    /// Fault injection: a wrong constant in a step is caught and the step is named.
    #[test]
    fn a_wrong_constant_is_reported_with_its_step() {
        let description = load("kr210.yaml");
        let mut plan = Plan::build(&description).unwrap();
        let Family::Spherical(spherical) = &mut plan.family else {
            panic!("the KR210 has a spherical wrist");
        };
        spherical.wrist.reference_turned[1] += 1e-3;
        let message = run(&description, &plan).unwrap_err();
        assert!(
            message.contains("the step that lost it: wrist"),
            "{message}"
        );

        let mut plan = Plan::build(&load("ur5.yaml")).unwrap();
        let Family::Parallel(parallel) = &mut plan.family else {
            panic!("the UR5 has three parallel axes");
        };
        parallel.elbow.half_square_sum *= 1.001;
        let message = run(&load("ur5.yaml"), &plan).unwrap_err();
        assert!(
            message.contains("the step that lost it: elbow"),
            "{message}"
        );
    }
}
