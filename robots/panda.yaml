# Franka Emika Panda, 7 joints, modified (Craig) convention, from Franka's published kinematics
# (Franka Control Interface documentation, "Robot and interface specifications": the DH table with
# a, d, alpha per joint in Craig's convention, the flange at d = 0.107, and the joint limits
# q_min/q_max and velocity limits dq_max of the Panda): d1 0.333, d3 0.316, a4 0.0825, a5 -0.0825,
# d5 0.384, a7 0.088; alpha -pi/2, pi/2, pi/2, -pi/2, pi/2, pi/2 for joints 2-7.
# Redundant (7 joints): closed form with joint 7 held at the free parameter. Axes 1, 2, 3 meet at
# the shoulder and axes 5, 6 at the wrist, so joints 1-6 are a spherical wrist at the shoulder read
# from the tool back (the mirrored family). Holding joint 1 leaves no closed form (axes 5, 6, 7 do
# not meet: a7 = 0.088).
name: Franka Emika Panda
convention: modified
ik: closed
free: joint_7
joints:   # base to tip; alpha/a are alpha_(i-1)/a_(i-1) in the modified convention
  - { name: joint_1, alpha: 0,     a: 0,       d: 0.333, theta: q1, limits: [-2.8973, 2.8973],  velocity: 2.1750 }
  - { name: joint_2, alpha: -pi/2, a: 0,       d: 0,     theta: q2, limits: [-1.7628, 1.7628],  velocity: 2.1750 }
  - { name: joint_3, alpha: pi/2,  a: 0,       d: 0.316, theta: q3, limits: [-2.8973, 2.8973],  velocity: 2.1750 }
  - { name: joint_4, alpha: pi/2,  a: 0.0825,  d: 0,     theta: q4, limits: [-3.0718, -0.0698], velocity: 2.1750 }
  - { name: joint_5, alpha: -pi/2, a: -0.0825, d: 0.384, theta: q5, limits: [-2.8973, 2.8973],  velocity: 2.6100 }
  - { name: joint_6, alpha: pi/2,  a: 0,       d: 0,     theta: q6, limits: [-0.0175, 3.7525],  velocity: 2.6100 }
  - { name: joint_7, alpha: pi/2,  a: 0.088,   d: 0,     theta: q7, limits: [-2.8973, 2.8973],  velocity: 2.6100 }
tool:     # the flange
  - tz: 0.107
