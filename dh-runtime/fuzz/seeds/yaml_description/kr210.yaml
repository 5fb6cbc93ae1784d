# KUKA KR210, from the pick-and-place write-up's DH table (modified convention, Craig).
# Checked against the URDF joint origins in tests/tests/kr210_urdf.rs.
name: KUKA KR210
convention: modified
ik: closed
joints:   # base to tip; alpha/a are alpha_{i-1}/a_{i-1}
  - { name: joint_1, alpha: 0,     a: 0,      d: 0.75, theta: q1,        limits: [-185deg, 185deg], velocity: 123deg }
  - { name: joint_2, alpha: -pi/2, a: 0.35,   d: 0,    theta: q2 - pi/2, limits: [-45deg, 85deg],   velocity: 115deg }
  - { name: joint_3, alpha: 0,     a: 1.25,   d: 0,    theta: q3,        limits: [-210deg, 65deg],  velocity: 112deg }
  - { name: joint_4, alpha: -pi/2, a: -0.054, d: 1.5,  theta: q4,        limits: [-350deg, 350deg], velocity: 179deg }
  - { name: joint_5, alpha: pi/2,  a: 0,      d: 0,    theta: q5,        limits: [-125deg, 125deg], velocity: 172deg }
  - { name: joint_6, alpha: -pi/2, a: 0,      d: 0,    theta: q6,        limits: [-350deg, 350deg], velocity: 219deg }
tool:     # fixed transforms after the last joint, applied left to right
  - tz: 0.303   # the gripper row G of the DH table
  - rz: pi      # DH gripper frame -> URDF gripper frame (the write-up's correction matrix)
  - ry: -pi/2
