#[derive(dh_macro::Kinematics)]
#[dh(file = "ui/fail/several_problems.yaml")]
pub struct Robot;

fn main() {}
