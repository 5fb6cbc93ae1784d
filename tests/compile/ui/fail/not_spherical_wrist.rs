#[derive(dh_macro::Kinematics)]
#[dh(file = "ui/fail/not_spherical_wrist.yaml")]
pub struct Robot;

fn main() {}
