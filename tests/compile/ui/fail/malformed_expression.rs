#[derive(dh_macro::Kinematics)]
#[dh(file = "ui/fail/malformed_expression.yaml")]
pub struct Robot;

fn main() {}
