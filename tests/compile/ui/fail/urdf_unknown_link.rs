#[derive(dh_macro::Kinematics)]
#[dh(urdf = "ui/fail/urdf_unknown_link.urdf")]
pub struct Arm;

fn main() {}
