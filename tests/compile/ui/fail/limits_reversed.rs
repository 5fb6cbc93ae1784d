#[derive(dh_macro::Kinematics)]
#[dh(file = "ui/fail/limits_reversed.yaml")]
pub struct Robot;

fn main() {}
