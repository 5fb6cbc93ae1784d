#[derive(dh_macro::Kinematics)]
#[dh(file = "ui/fail/no_such_robot.yaml")]
pub struct Robot;

// A misspelt name: the message suggests the file that is there.
#[derive(dh_macro::Kinematics)]
#[dh(file = "ui/fail/unknown_kye.yaml")]
pub struct Misspelt;

fn main() {}
