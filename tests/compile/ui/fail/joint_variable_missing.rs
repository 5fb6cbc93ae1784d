#[derive(dh_macro::Kinematics)]
#[dh(file = "ui/fail/joint_variable_missing.yaml")]
pub struct Robot;

fn main() {}
