#[derive(dh_macro::Kinematics)]
#[dh(file = "/opt/robots/arm.yaml")]
pub struct Robot;

fn main() {}
