#[derive(dh_macro::Kinematics)]
#[dh(urdf = "ui/fail/urdf_xacro.urdf")]
pub struct Arm;

fn main() {}
