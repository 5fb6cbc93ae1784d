#[derive(dh_macro::Kinematics)]
#[dh(urdf = "ui/fail/urdf_zero_axis.urdf")]
pub struct Arm;

fn main() {}
