#[derive(dh_macro::Kinematics)]
#[dh(file = "../../robots/kr210.yaml")]
#[dh(file = "../../robots/kr210.yaml")]
pub struct TwoAttributes;

#[derive(dh_macro::Kinematics)]
#[dh(file = "../../robots/kr210.yaml", file = "../../robots/kr210.yaml")]
pub struct TwoKeys;

fn main() {}
