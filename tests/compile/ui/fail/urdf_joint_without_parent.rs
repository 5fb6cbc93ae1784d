#[derive(dh_macro::Kinematics)]
#[dh(urdf = "ui/fail/urdf_joint_without_parent.urdf")]
pub struct Arm;

fn main() {}
