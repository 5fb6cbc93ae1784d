#[derive(dh_macro::Kinematics)]
#[dh(urdf = "ui/fail/urdf_mimic.urdf")]
pub struct Arm;

fn main() {}
