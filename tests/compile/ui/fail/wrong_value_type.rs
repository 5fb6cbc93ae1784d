#[derive(dh_macro::Kinematics)]
#[dh(file = "ui/fail/wrong_value_type.yaml")]
pub struct Robot;

fn main() {}
