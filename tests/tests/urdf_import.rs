//! `dh_runtime::urdf::import` on real URDF files (`tests/urdf/`, see `LICENSES.md` there): the
//! imported description's forward kinematics equals the URDF chain's, evaluated independently by the
//! `k` crate, within 1e-12 over 10 000 random joint vectors within limits, in both conventions; its
//! YAML reloads to the same description; the KR210's table is the write-up's; `ik: closed` exactly
//! when the closed-form analysis accepts the arm.

use dh_runtime::nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion};
use dh_runtime::pose::pose_error;
use dh_runtime::rng::SplitMix64;
use dh_runtime::urdf::{import_file, ImportOptions, Imported};
use dh_runtime::{Chain, Convention, Description, IkMode};

/// (file, base link, tip link).
const ROBOTS: [(&str, &str, &str); 6] = [
    ("kr210.urdf", "base_link", "gripper_link"),
    ("ur5.urdf", "base_link", "tool0"),
    ("ur10.urdf", "base_link", "tool0"),
    ("panda.urdf", "panda_link0", "panda_hand_tcp"),
    ("iiwa14.urdf", "base_link", "tool0"),
    ("so101.urdf", "base_link", "gripper_frame_link"),
];

const SAMPLES: usize = 10_000;

fn path(file: &str) -> String {
    format!("{}/urdf/{file}", env!("CARGO_MANIFEST_DIR"))
}

fn imported(file: &str, base: &str, tip: &str, convention: Convention) -> Imported {
    let options = ImportOptions {
        base: Some(base.into()),
        tip: Some(tip.into()),
        convention,
        name: None,
    };
    import_file(path(file), &options).unwrap_or_else(|e| panic!("{file}: {e}"))
}

/// The tip link's pose in the base link's frame by `k`, from the URDF file alone.
struct KChain {
    tip: k::SerialChain<f64>,
    base: Option<k::SerialChain<f64>>,
}

impl KChain {
    fn new(file: &str, base: &str, tip: &str) -> KChain {
        let chain = k::Chain::<f64>::from_urdf_file(path(file)).expect("k reads the URDF");
        let tip = k::SerialChain::from_end(chain.find_link(tip).expect("tip link"));
        let base = chain.find_link(base).map(k::SerialChain::from_end);
        assert!(
            base.as_ref().is_none_or(|b| b.dof() == 0),
            "only fixed joints above the base"
        );
        KChain { tip, base }
    }

    fn pose(&self, q: &[f64]) -> Isometry3<f64> {
        self.tip.set_joint_positions_unchecked(q);
        let tip = ours(&self.tip.end_transform());
        match &self.base {
            Some(base) => ours(&base.end_transform()).inverse() * tip,
            None => tip,
        }
    }
}

/// A pose of `k`'s nalgebra as one of ours (the crates use different nalgebra versions).
fn ours(pose: &k::nalgebra::Isometry3<f64>) -> Isometry3<f64> {
    let t = pose.translation.vector;
    let r = pose.rotation.coords;
    Isometry3::from_parts(
        Translation3::new(t.x, t.y, t.z),
        UnitQuaternion::new_unchecked(Quaternion::new(r.w, r.x, r.y, r.z)),
    )
}

/// The worst (position, orientation) difference between the description's chain and `k`.
fn worst_difference(description: &Description, reference: &KChain) -> (f64, f64) {
    let chain = Chain::new(description);
    assert_eq!(reference.tip.dof(), description.dof());
    let mut rng = SplitMix64::new(2012);
    let mut q = vec![0.0; description.dof()];
    let (mut position, mut orientation) = (0.0f64, 0.0f64);
    for _ in 0..SAMPLES {
        for (value, joint) in q.iter_mut().zip(description.joints.iter()) {
            let (lower, upper) = joint.sample_range();
            *value = rng.uniform(lower, upper);
        }
        let (p, o) = pose_error(&chain.end_pose(&q).unwrap(), &reference.pose(&q));
        position = position.max(p);
        orientation = orientation.max(o);
    }
    (position, orientation)
}

#[test]
fn real_urdfs_import_exactly_in_both_conventions() {
    for (file, base, tip) in ROBOTS {
        let reference = KChain::new(file, base, tip);
        for convention in [Convention::Modified, Convention::Standard] {
            let imported = imported(file, base, tip, convention);
            let description = &imported.description;
            let (position, orientation) = worst_difference(description, &reference);
            println!(
                "{file} {convention:?}: worst FK difference to k {position:.1e} m, {orientation:.1e} rad \
                 (import's own check {:.1e} m, {:.1e} rad)",
                imported.check.worst_position, imported.check.worst_orientation
            );
            assert!(
                position <= 1e-12 && orientation <= 1e-12,
                "{file} {convention:?}: {position:e} m, {orientation:e} rad"
            );
            let reloaded = Description::from_yaml_str(&imported.yaml, file).unwrap_or_else(|e| {
                panic!("{file}: the YAML does not load:\n{e}\n{}", imported.yaml)
            });
            assert_eq!(
                &reloaded, description,
                "{file}: the YAML reloads to another description"
            );
        }
    }
}

#[test]
fn names_limits_and_velocities_carry_over() {
    let panda = imported(
        "panda.urdf",
        "panda_link0",
        "panda_hand_tcp",
        Convention::Modified,
    );
    let joint4 = &panda.description.joints[3];
    assert_eq!(joint4.name, "panda_joint4");
    assert_eq!(
        joint4.limits.map(|l| (l.lower, l.upper)),
        Some((-3.0718, -0.0698))
    );
    assert_eq!(joint4.velocity, Some(2.175));
    assert_eq!(
        joint4.sign, -1.0,
        "the URDF's joint 4 turns about −z of the table's frame"
    );
    assert!(panda.yaml.contains("theta: -q4"), "{}", panda.yaml);
}

/// The write-up's table (`robots/kr210.yaml`): the same α, a, d and θ offsets (−π/2 on q2), and the
/// same tool transform `tz 0.303, rz pi, ry -pi/2` (the gripper row and the write-up's correction).
#[test]
fn the_kr210_table_is_the_write_ups() {
    let written =
        Description::from_file(concat!(env!("CARGO_MANIFEST_DIR"), "/../robots/kr210.yaml"))
            .expect("robots/kr210.yaml");
    let imported = imported(
        "kr210.urdf",
        "base_link",
        "gripper_link",
        Convention::Modified,
    );
    let table = |d: &Description| -> Vec<[f64; 5]> {
        d.joints
            .iter()
            .map(|j| [j.alpha, j.a, j.d, j.theta, j.sign])
            .collect()
    };
    assert_eq!(table(&imported.description), table(&written));
    assert_eq!(imported.description.base, written.base);
    assert_eq!(imported.description.tool, written.tool);
    assert_eq!(imported.description.ik, IkMode::Closed);
}

#[test]
fn ik_is_closed_exactly_when_the_analysis_accepts_the_arm() {
    for (file, base, tip) in ROBOTS {
        let imported = imported(file, base, tip, Convention::Modified);
        let accepted = dh_runtime::ik::Plan::build(&imported.description).is_ok();
        assert_eq!(
            imported.description.ik == IkMode::Closed,
            accepted,
            "{file}"
        );
        assert_eq!(imported.ik_reason.is_none(), accepted, "{file}");
    }
}

/// The UR arms (three parallel axes) are in a family of the closed form.
#[test]
fn the_ur_arms_get_a_closed_form() {
    for file in ["ur5.urdf", "ur10.urdf"] {
        let imported = imported(file, "base_link", "tool0", Convention::Modified);
        assert_eq!(
            imported.description.ik,
            IkMode::Closed,
            "{file}: {:?}",
            imported.ik_reason
        );
    }
}

/// The Lynxmotion AL5D's URDF writes π as 3.141592653 and π/2 as 1.570796325: its axes 2 and 3 are
/// 5.9e-10 rad from parallel, so their common normal lies some 1e8 m away and no DH table holds the
/// chain to 1e-12. The import says so at the joint, instead of writing a wrong table.
#[test]
fn nearly_parallel_axes_are_refused_with_the_reason() {
    let options = ImportOptions {
        base: Some("base".into()),
        tip: Some("link4".into()),
        ..ImportOptions::default()
    };
    let error = import_file(path("al5d.urdf"), &options)
        .unwrap_err()
        .to_string();
    assert!(error.contains("al5d.urdf:24:6"), "{error}");
    assert!(
        error.contains("axes 2 and 3 are 5.9e-10 rad from parallel"),
        "{error}"
    );
    assert!(error.contains("cannot hold this chain to 1e-12"), "{error}");
}
