# ABB IRB 2400/10, written in the modified (Craig) convention from the ortho-parallel (OPW) parameters
# a1 0.100, a2 -0.135, b 0, c1 0.615, c2 0.705, c3 0.755, c4 0.085, offsets [0, 0, -90deg, 0, 0, 0],
# sign corrections all +1 (Brandstötter et al. 2014 parameterisation as shipped by ros-industrial and by
# rs-opw-kinematics 3, `Parameters::irb2400_10`), in ROS-Industrial joint coordinates. Limits and
# velocities from ros-industrial/abb abb_irb2400_support/urdf/irb2400_macro.xacro.
# Checked: tests/tests/peers_agree.rs compares this chain with rs-opw's forward kinematics (times the
# tool0 correction RotY(-90deg)); the URDF joint origins agree with it to 1e-15 (offline check).
# The frames are chosen with twist signs unlike the KR210's (+90deg at joints 2, 4, 5 and 6), negated
# joint variables (-q2, -q3) and a pi offset on q5, so the IK derivation sees a different sign pattern.
name: ABB IRB 2400/10
convention: modified
ik: closed
joints:   # base to tip; alpha/a are alpha_{i-1}/a_{i-1}
  - { name: joint_1, alpha: 0,    a: 0,     d: 0.615, theta: q1,         limits: [-3.1416, 3.1416], velocity: 2.618 }
  - { name: joint_2, alpha: pi/2, a: 0.1,   d: 0,     theta: -q2 + pi/2, limits: [-1.7453, 1.9199], velocity: 2.618 }
  - { name: joint_3, alpha: 0,    a: 0.705, d: 0,     theta: -q3,        limits: [-1.0472, 1.1345], velocity: 2.618 }
  - { name: joint_4, alpha: pi/2, a: 0.135, d: 0.755, theta: q4,         limits: [-3.49, 3.49],     velocity: 6.2832 }
  - { name: joint_5, alpha: pi/2, a: 0,     d: 0,     theta: q5 + pi,    limits: [-2.0944, 2.0944], velocity: 6.2832 }
  - { name: joint_6, alpha: pi/2, a: 0,     d: 0,     theta: q6,         limits: [-6.9813, 6.9813], velocity: 7.854 }
tool:     # fixed transforms after the last joint, applied left to right
  - tz: 0.085   # c4: wrist centre to flange
  - ry: -pi/2   # OPW flange frame (z out of the flange) -> ROS-Industrial tool0 (x out of the flange)
