#[derive(dh_macro::Kinematics)]
#[dh(file = "ui/fail/no_joints.yaml")]
pub struct Robot;

fn main() {}
