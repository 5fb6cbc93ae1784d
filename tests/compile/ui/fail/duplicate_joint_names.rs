#[derive(dh_macro::Kinematics)]
#[dh(file = "ui/fail/duplicate_joint_names.yaml")]
pub struct Robot;

fn main() {}
