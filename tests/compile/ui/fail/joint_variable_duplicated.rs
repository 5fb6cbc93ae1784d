#[derive(dh_macro::Kinematics)]
#[dh(file = "ui/fail/joint_variable_duplicated.yaml")]
pub struct Robot;

fn main() {}
