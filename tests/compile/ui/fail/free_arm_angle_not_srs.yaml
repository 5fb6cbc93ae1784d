# The Panda with `free: arm_angle`: its wrist axes 5, 6, 7 do not meet in a point (a7 = 0.088),
# so it is not S-R-S and the arm angle is refused at the `free:` line, saying what was found.
name: Panda with the arm angle free
convention: modified
ik: closed
free: arm_angle
joints:
  - { name: joint_1, alpha: 0,     a: 0,       d: 0.333, theta: q1, limits: [-2.8973, 2.8973] }
  - { name: joint_2, alpha: -pi/2, a: 0,       d: 0,     theta: q2, limits: [-1.7628, 1.7628] }
  - { name: joint_3, alpha: pi/2,  a: 0,       d: 0.316, theta: q3, limits: [-2.8973, 2.8973] }
  - { name: joint_4, alpha: pi/2,  a: 0.0825,  d: 0,     theta: q4, limits: [-3.0718, -0.0698] }
  - { name: joint_5, alpha: -pi/2, a: -0.0825, d: 0.384, theta: q5, limits: [-2.8973, 2.8973] }
  - { name: joint_6, alpha: pi/2,  a: 0,       d: 0,     theta: q6, limits: [-0.0175, 3.7525] }
  - { name: joint_7, alpha: pi/2,  a: 0.088,   d: 0,     theta: q7, limits: [-2.8973, 2.8973] }
tool:
  - tz: 0.107
