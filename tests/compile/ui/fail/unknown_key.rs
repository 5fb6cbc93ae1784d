#[derive(dh_macro::Kinematics)]
#[dh(file = "ui/fail/unknown_key.yaml")]
pub struct Robot;

fn main() {}
