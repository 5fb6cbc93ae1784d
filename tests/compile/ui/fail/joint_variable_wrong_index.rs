#[derive(dh_macro::Kinematics)]
#[dh(file = "ui/fail/joint_variable_wrong_index.yaml")]
pub struct Robot;

fn main() {}
