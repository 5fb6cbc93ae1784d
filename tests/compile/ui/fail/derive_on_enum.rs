#[derive(dh_macro::Kinematics)]
#[dh(file = "../../robots/kr210.yaml")]
pub enum Robot {
    Arm,
}

fn main() {}
