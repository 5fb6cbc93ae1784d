//! The smallest use: a unit struct whose kinematics come from a YAML file beside it.

use dh_runtime::ForwardKinematics;

#[derive(dh_macro::Kinematics)]
#[dh(file = "ui/pass/unit_struct_from_file.yaml")]
pub struct TwoLink;

fn main() {
    assert_eq!(TwoLink::DOF, 2);
    assert_eq!(TwoLink::JOINT_NAMES, ["shoulder", "elbow"]);
    // Stretched out along x: 0.5 m upper arm plus 0.4 m tool.
    let reach = TwoLink.forward(&[0.0, 0.0]).translation.vector;
    assert!(
        (reach.x - 0.9).abs() < 1e-12 && reach.y.abs() < 1e-12,
        "{reach}"
    );
    // Elbow at a right angle: the tool points along y from the elbow.
    let bent = TwoLink
        .forward(&[0.0, std::f64::consts::FRAC_PI_2])
        .translation
        .vector;
    assert!(
        (bent.x - 0.5).abs() < 1e-12 && (bent.y - 0.4).abs() < 1e-12,
        "{bent}"
    );
}
