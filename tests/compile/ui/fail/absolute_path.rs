#[derive(dh_macro::Kinematics)]
#[dh(file = "/opt/robots/arm.yaml")]
pub struct Robot;

#[derive(dh_macro::Kinematics)]
#[dh(file = "")]
pub struct Empty;

fn main() {}
