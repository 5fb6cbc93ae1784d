#[derive(dh_macro::Kinematics)]
#[dh(file = "ui/fail/type_disagreeing.yaml")]
pub struct Robot;

fn main() {}
