#[derive(dh_macro::Kinematics)]
#[dh(file = "ui/fail/free_arm_angle_not_srs.yaml")]
pub struct Robot;

fn main() {}
