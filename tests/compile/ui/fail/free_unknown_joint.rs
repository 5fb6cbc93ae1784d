#[derive(dh_macro::Kinematics)]
#[dh(file = "ui/fail/free_unknown_joint.yaml")]
pub struct Robot;

fn main() {}
