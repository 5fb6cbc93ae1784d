# FANUC M-20iA, written in the modified (Craig) convention from the ortho-parallel (OPW) parameters
# a1 0.150, a2 -0.250, b 0, c1 0.525, c2 0.790, c3 0.835, c4 0.100, offsets [0, 0, -90deg, 0, 0, 180deg],
# sign corrections [1, 1, -1, -1, -1, -1] (ros-industrial/fanuc fanuc_m20ia_support/config/
# opw_parameters_m20ia.yaml; rs-opw-kinematics 3 ships the same as `Parameters::fanuc_m20ia`), in
# ROS-Industrial joint coordinates (joint 3 is the controller's J3 + J2). Limits and velocities from
# fanuc_m20ia_support/urdf/m20ia_macro.xacro; note joint 3's range (-185deg .. 273.12deg) exceeds one turn.
# Checked: tests/tests/peers_agree.rs compares this chain with rs-opw's forward kinematics (its flange
# is ROS-I tool0 here, no correction); the URDF joint origins agree with it to 1e-15 (offline check).
# The frames are chosen unlike the KR210's: joint 4's z axis points back along the forearm (alpha +90deg,
# d negative), twists +90deg at joints 5 and 6, and negated joint variables (-q3, -q6).
name: FANUC M-20iA
convention: modified
ik: closed
joints:   # base to tip; alpha/a are alpha_{i-1}/a_{i-1}
  - { name: joint_1, alpha: 0,     a: 0,    d: 0.525,  theta: q1,        limits: [-2.967060, 2.967060], velocity: 3.403392 }
  - { name: joint_2, alpha: -pi/2, a: 0.15, d: 0,      theta: q2 - pi/2, limits: [-1.745329, 2.792527], velocity: 3.054326 }
  - { name: joint_3, alpha: 0,     a: 0.79, d: 0,      theta: -q3,       limits: [-3.228859, 4.766843], velocity: 3.141593 }
  - { name: joint_4, alpha: pi/2,  a: 0.25, d: -0.835, theta: q4,        limits: [-3.490658, 3.490658], velocity: 6.283185 }
  - { name: joint_5, alpha: pi/2,  a: 0,    d: 0,      theta: q5,        limits: [-2.443461, 2.443461], velocity: 6.283185 }
  - { name: joint_6, alpha: pi/2,  a: 0,    d: 0,      theta: -q6,       limits: [-4.712389, 4.712389], velocity: 9.599311 }
tool:     # fixed transforms after the last joint, applied left to right
  - tz: 0.1     # c4: wrist centre to flange (ROS-I tool0)
