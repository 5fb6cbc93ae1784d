#[derive(dh_macro::Kinematics)]
#[dh(file = "ui/fail/joint_variable_wrong_field.yaml")]
pub struct Robot;

fn main() {}
