#[derive(dh_macro::Kinematics)]
#[dh(urdf = "ui/fail/urdf_branching_without_tip.urdf")]
pub struct Arm;

fn main() {}
