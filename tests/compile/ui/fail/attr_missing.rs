#[derive(dh_macro::Kinematics)]
pub struct Robot;

fn main() {}
