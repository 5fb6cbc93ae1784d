#[derive(dh_macro::Kinematics)]
#[dh(file = "ui/fail/free_middle_joint.yaml")]
pub struct Robot;

fn main() {}
