#[derive(dh_macro::Kinematics)]
#[dh(urdf = "ui/fail/urdf_malformed_xml.urdf")]
pub struct Arm;

fn main() {}
