#[derive(dh_macro::Kinematics)]
#[dh(file = "ui/fail/yaml_syntax_error.yaml")]
pub struct Robot;

fn main() {}
