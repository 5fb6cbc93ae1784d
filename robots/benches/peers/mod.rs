//! The peer kinematics libraries, set up for the same robots and joint coordinates as ours.
//!
//! Shared by the benchmarks (`mod peers;`) and by `tests/tests/peers_agree.rs` (which includes this
//! file by `#[path]`), so the benchmarks measure exactly the models that the test proves equal to our
//! chains. Poses cross the library boundaries as plain numbers: rs-opw-kinematics uses glam, `k` uses
//! nalgebra 0.30 and we use nalgebra 0.35.

use dh_runtime::nalgebra::{Isometry3, Quaternion, Translation3, UnitQuaternion, Vector3};
use dh_runtime::Description;
use rs_opw_kinematics::glam::{DQuat, DVec3};
use rs_opw_kinematics::kinematic_traits::{Kinematics, Pose};
use rs_opw_kinematics::kinematics_impl::OPWKinematics;
use rs_opw_kinematics::parameters::opw_kinematics::Parameters;

/// An rs-opw-kinematics model and the fixed rotation between our tool frame and its flange frame.
pub struct OpwPeer {
    /// The solver, without joint constraints (it then returns every solution wrapped into [-π, π]).
    pub kinematics: OPWKinematics,
    /// The parameters `kinematics` was built from.
    pub parameters: Parameters,
    /// rs-opw's flange frame in our tool frame: `flange = tool * tool_to_flange`.
    tool_to_flange: Isometry3<f64>,
}

impl OpwPeer {
    /// The KUKA KR210 of `robots/kr210.yaml`: the write-up's DH table in OPW form. Its flange frame
    /// is the URDF gripper frame (our tool frame) rotated by +90° about y.
    pub fn kr210() -> Self {
        let parameters = Parameters {
            a1: 0.35,
            a2: 0.054,
            b: 0.0,
            c1: 0.75,
            c2: 1.25,
            c3: 1.5,
            c4: 0.303,
            offsets: [0.0, 0.0, -std::f64::consts::FRAC_PI_2, 0.0, 0.0, 0.0],
            sign_corrections: [1; 6],
            ..Parameters::new()
        };
        Self::new(parameters, rotation_y(std::f64::consts::FRAC_PI_2))
    }

    /// The ABB IRB 2400/10 of `robots/irb2400.yaml`, from rs-opw's own published parameters. Our
    /// tool frame is ROS-Industrial's tool0 (x out of the flange), rs-opw's flange has z out of it.
    pub fn irb2400() -> Self {
        Self::new(
            Parameters::irb2400_10(),
            rotation_y(std::f64::consts::FRAC_PI_2),
        )
    }

    /// The FANUC M-20iA of `robots/m20ia.yaml`, from rs-opw's own published parameters, whose
    /// flange frame is ROS-Industrial's tool0 (our tool frame).
    pub fn m20ia() -> Self {
        Self::new(Parameters::fanuc_m20ia(), Isometry3::identity())
    }

    /// The PUMA 560 of `robots/puma560.yaml` (Corke's standard-convention table) in OPW form. rs-opw
    /// ships no PUMA; these parameters are our own transcription of the same table (the lateral
    /// shoulder offset is b, the elbow offset a2), so agreement checks the two models, not the source.
    /// Its flange frame is our tool frame.
    pub fn puma560() -> Self {
        use std::f64::consts::FRAC_PI_2;
        let parameters = Parameters {
            a1: 0.0,
            a2: 0.0203,
            b: -0.15005,
            c1: 0.672,
            c2: 0.4318,
            c3: 0.4318,
            c4: 0.0,
            offsets: [0.0, -FRAC_PI_2, FRAC_PI_2, 0.0, 0.0, 0.0],
            sign_corrections: [1, -1, -1, 1, -1, 1],
            ..Parameters::new()
        };
        Self::new(parameters, Isometry3::identity())
    }

    fn new(parameters: Parameters, tool_to_flange: Isometry3<f64>) -> Self {
        OpwPeer {
            kinematics: OPWKinematics::new(parameters),
            parameters,
            tool_to_flange,
        }
    }

    /// The flange pose, in rs-opw's own type, that corresponds to our tool pose `tool`.
    pub fn flange_pose(&self, tool: &Isometry3<f64>) -> Pose {
        let flange = tool * self.tool_to_flange;
        let t = flange.translation.vector;
        let r = flange.rotation.quaternion().coords;
        Pose::from_parts(
            DVec3::new(t.x, t.y, t.z),
            DQuat::from_xyzw(r.x, r.y, r.z, r.w),
        )
    }

    /// Our tool pose at joint values `q`, computed by rs-opw.
    pub fn forward(&self, q: &[f64; 6]) -> Isometry3<f64> {
        let flange = self.kinematics.forward(q);
        let t = flange.translation;
        let r = flange.rotation;
        let flange = Isometry3::from_parts(
            Translation3::new(t.x, t.y, t.z),
            UnitQuaternion::new_normalize(Quaternion::new(r.w, r.x, r.y, r.z)),
        );
        flange * self.tool_to_flange.inverse()
    }

    /// Every solution rs-opw finds for our tool pose `tool` (each joint wrapped into [-π, π]).
    pub fn inverse(&self, tool: &Isometry3<f64>) -> Vec<[f64; 6]> {
        self.kinematics.inverse(&self.flange_pose(tool))
    }
}

fn rotation_y(angle: f64) -> Isometry3<f64> {
    Isometry3::from_parts(
        Translation3::identity(),
        UnitQuaternion::from_axis_angle(&Vector3::y_axis(), angle),
    )
}

/// One URDF joint: its origin (translation only; the KR210's URDF has no origin rotations) and, for
/// a revolute joint, its axis.
struct UrdfJoint {
    name: &'static str,
    origin: [f64; 3],
    axis: Option<[f64; 3]>,
}

/// The KR210's URDF joints (kuka_arm's kr210.urdf.xacro), base to gripper frame.
const KR210_URDF: [UrdfJoint; 7] = [
    UrdfJoint {
        name: "joint_1",
        origin: [0.0, 0.0, 0.33],
        axis: Some([0.0, 0.0, 1.0]),
    },
    UrdfJoint {
        name: "joint_2",
        origin: [0.35, 0.0, 0.42],
        axis: Some([0.0, 1.0, 0.0]),
    },
    UrdfJoint {
        name: "joint_3",
        origin: [0.0, 0.0, 1.25],
        axis: Some([0.0, 1.0, 0.0]),
    },
    UrdfJoint {
        name: "joint_4",
        origin: [0.96, 0.0, -0.054],
        axis: Some([1.0, 0.0, 0.0]),
    },
    UrdfJoint {
        name: "joint_5",
        origin: [0.54, 0.0, 0.0],
        axis: Some([0.0, 1.0, 0.0]),
    },
    UrdfJoint {
        name: "joint_6",
        origin: [0.193, 0.0, 0.0],
        axis: Some([1.0, 0.0, 0.0]),
    },
    UrdfJoint {
        name: "gripper_joint",
        origin: [0.11, 0.0, 0.0],
        axis: None,
    },
];

/// The KR210 as a `k` serial chain built from its URDF joint origins, with the joint limits of
/// `description` (which must be the KR210's) so that `k`'s IK clamps like ours.
pub fn k_kr210(description: &Description) -> k::SerialChain<f64> {
    let mut limits = description
        .joints
        .iter()
        .map(|joint| joint.limits.map(|l| k::joint::Range::new(l.lower, l.upper)));
    let nodes: Vec<k::Node<f64>> = KR210_URDF
        .iter()
        .map(|joint| {
            let joint_type = match joint.axis {
                Some([x, y, z]) => k::JointType::Rotational {
                    axis: k::nalgebra::Unit::new_normalize(k::Vector3::new(x, y, z)),
                },
                None => k::JointType::Fixed,
            };
            let limits = if joint.axis.is_some() {
                limits.next().flatten()
            } else {
                None
            };
            let [x, y, z] = joint.origin;
            k::NodeBuilder::new()
                .name(joint.name)
                .joint_type(joint_type)
                .translation(k::Translation3::new(x, y, z))
                .limits(limits)
                .into_node()
        })
        .collect();
    for pair in nodes.windows(2) {
        pair[1].set_parent(&pair[0]);
    }
    k::SerialChain::from_end(nodes.last().expect("the KR210 has joints"))
}

/// Our tool pose at joint values `q`, computed by `k` (which caches nothing on this path).
pub fn k_forward(chain: &k::SerialChain<f64>, q: &[f64; 6]) -> Isometry3<f64> {
    chain.set_joint_positions_unchecked(q);
    from_k(&chain.end_transform())
}

/// Runs `k`'s Jacobian IK for the tool pose `target` (already in `k`'s type, see [`to_k`]) from
/// the joint values `seed`, and returns the joint values it converged to.
pub fn k_inverse(
    solver: &k::JacobianIkSolver<f64>,
    chain: &k::SerialChain<f64>,
    target: &k::Isometry3<f64>,
    seed: &[f64; 6],
) -> Result<[f64; 6], k::Error> {
    use k::InverseKinematicsSolver;
    chain.set_joint_positions_unchecked(seed);
    solver.solve(chain, target)?;
    let mut q = [0.0; 6];
    q.copy_from_slice(&chain.joint_positions());
    Ok(q)
}

/// A pose in `k`'s nalgebra version.
pub fn to_k(pose: &Isometry3<f64>) -> k::Isometry3<f64> {
    let t = pose.translation.vector;
    let r = pose.rotation.quaternion().coords;
    k::Isometry3::from_parts(
        k::Translation3::new(t.x, t.y, t.z),
        k::UnitQuaternion::new_normalize(k::nalgebra::Quaternion::new(r.w, r.x, r.y, r.z)),
    )
}

fn from_k(pose: &k::Isometry3<f64>) -> Isometry3<f64> {
    let t = pose.translation.vector;
    let r = pose.rotation.quaternion().coords;
    Isometry3::from_parts(
        Translation3::new(t.x, t.y, t.z),
        UnitQuaternion::new_normalize(Quaternion::new(r.w, r.x, r.y, r.z)),
    )
}

/// The `ik-geo` crate's closed-form solver, set up from our description: the joint axes and
/// the points between them at q = 0 as a product of exponentials (IK-Geo's `h` and `p`), with
/// consecutive intersecting axes sharing one point (where axes 5 and 6, or 4, 5 and 6, meet), as
/// its decompositions require. IK-Geo's end frame has the base's orientation at q = 0, so our
/// tool rotation R_M at q = 0 is divided out of every target.
pub struct IkGeoPeer {
    robot: ik_geo::robot::Robot,
    /// R_Mᵀ: our tool frame's rotation at q = 0, undone.
    zero_rotation_inverse: UnitQuaternion<f64>,
}

impl IkGeoPeer {
    /// The peer of `description`, whose closed-form plan must be the spherical-wrist family with
    /// parallel axes 2, 3 (IK-Geo's `spherical_two_parallel`) or the three-parallel-axes family
    /// (`three_parallel_two_intersecting`).
    pub fn new(description: &Description) -> Self {
        use dh_runtime::ik::plan::{Family, Geometry, Plan};
        use ik_geo::nalgebra as na;
        let plan = Plan::build(description).expect("a closed-form arm");
        let geometry = Geometry::from_description(description);
        let zero = geometry.zero;
        let in_tool = |c: [f64; 3]| (zero * dh_runtime::nalgebra::Point3::from(c)).coords;
        let mut points: Vec<Vector3<f64>> = geometry.joints.iter().map(|j| j.point).collect();
        let spherical = match &plan.family {
            Family::Spherical(s) => {
                let w = in_tool(s.wrist_in_tool);
                points[3] = w;
                points[4] = w;
                points[5] = w;
                true
            }
            Family::Parallel(p) => {
                let w = in_tool(p.intersection_in_tool);
                points[4] = w;
                points[5] = w;
                false
            }
        };
        let h = na::Matrix3x6::from_fn(|r, c| geometry.joints[c].direction[r]);
        let p = ik_geo::inverse_kinematics::auxiliary::Matrix3x7::from_fn(|r, c| match c {
            0 => points[0][r],
            6 => zero.translation.vector[r] - points[5][r],
            _ => points[c][r] - points[c - 1][r],
        });
        let robot = if spherical {
            ik_geo::robot::spherical_two_parallel(h, p)
        } else {
            ik_geo::robot::three_parallel_two_intersecting(h, p)
        };
        IkGeoPeer {
            robot,
            zero_rotation_inverse: zero.rotation.inverse(),
        }
    }

    /// IK-Geo's target for our tool pose: rotation `R_T R_Mᵀ` and the tool position.
    pub fn target(
        &self,
        pose: &Isometry3<f64>,
    ) -> (
        ik_geo::nalgebra::Matrix3<f64>,
        ik_geo::nalgebra::Vector3<f64>,
    ) {
        let rotation = (pose.rotation * self.zero_rotation_inverse).to_rotation_matrix();
        let m = rotation.matrix();
        let t = pose.translation.vector;
        (
            ik_geo::nalgebra::Matrix3::from_fn(|r, c| m[(r, c)]),
            ik_geo::nalgebra::Vector3::new(t.x, t.y, t.z),
        )
    }

    /// IK-Geo on a target from [`target`](Self::target): every solution it returns, with whether
    /// it is a least-squares approximation.
    pub fn solve(
        &self,
        target: &(
            ik_geo::nalgebra::Matrix3<f64>,
            ik_geo::nalgebra::Vector3<f64>,
        ),
    ) -> Vec<([f64; 6], bool)> {
        use ik_geo::robot::IKSolver;
        self.robot
            .ik(target.0, target.1)
            .into_iter()
            .map(|(q, least_squares)| (std::array::from_fn(|i| q[i]), least_squares))
            .collect()
    }

    /// IK-Geo's exact solutions (not least-squares) of our tool pose, each joint in (−π, π].
    pub fn inverse(&self, pose: &Isometry3<f64>) -> Vec<[f64; 6]> {
        self.solve(&self.target(pose))
            .into_iter()
            .filter(|(_, least_squares)| !least_squares)
            .map(|(q, _)| q)
            .collect()
    }
}
