#[derive(dh_macro::Kinematics)]
#[dh(file = "ui/fail/no_such_robot.yaml")]
pub struct Robot;

fn main() {}
