#[derive(dh_macro::Kinematics)]
#[dh(file = "../../robots/kr210.yaml", urdf = "urdf/kr210.urdf")]
pub struct Both;

#[derive(dh_macro::Kinematics)]
#[dh(file = "../../robots/kr210.yaml", tip = "gripper_link")]
pub struct YamlWithTip;

fn main() {}
