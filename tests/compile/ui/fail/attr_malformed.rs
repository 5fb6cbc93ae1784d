#[derive(dh_macro::Kinematics)]
#[dh = "robot.yaml"]
pub struct NameValue;

#[derive(dh_macro::Kinematics)]
#[dh]
pub struct PathOnly;

#[derive(dh_macro::Kinematics)]
#[dh(file)]
pub struct KeyWithoutValue;

#[derive(dh_macro::Kinematics)]
#[dh(file = 3)]
pub struct NotAString;

fn main() {}
