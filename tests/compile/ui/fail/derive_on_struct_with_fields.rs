#[derive(dh_macro::Kinematics)]
#[dh(file = "../../robots/kr210.yaml")]
pub struct Robot {
    pub speed: f64,
}

fn main() {}
