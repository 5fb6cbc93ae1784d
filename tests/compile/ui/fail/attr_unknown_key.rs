#[derive(dh_macro::Kinematics)]
#[dh(fiel = "../../robots/kr210.yaml")]
pub struct Typo;

#[derive(dh_macro::Kinematics)]
#[dh(file = "../../robots/kr210.yaml", convention = "standard")]
pub struct Unrelated;

fn main() {}
