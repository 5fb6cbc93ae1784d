# ABB IRB 4600-60/2.05 with its catalogue ranges (J1 +-180 deg, J4 and J6 +-400 deg), from the
# ortho-parallel parameters a1 0.175, a2 -0.175, b 0, c1 0.495, c2 0.900, c3 0.960, c4 0.135
# (ros-industrial abb_irb4600_support, opw_parameters_irb4600_60_205.yaml), written like
# robots/irb2400.yaml. Joint 1's range is exactly one turn: one value per angle, not two.
name: ABB IRB 4600-60/2.05
convention: modified
ik: closed
joints:
  - { name: joint_1, alpha: 0,    a: 0,     d: 0.495, theta: q1,         limits: [-180deg, 180deg] }
  - { name: joint_2, alpha: pi/2, a: 0.175, d: 0,     theta: -q2 + pi/2, limits: [-90deg, 150deg] }
  - { name: joint_3, alpha: 0,    a: 0.9,   d: 0,     theta: -q3,        limits: [-180deg, 75deg] }
  - { name: joint_4, alpha: pi/2, a: 0.175, d: 0.96,  theta: q4,         limits: [-400deg, 400deg] }
  - { name: joint_5, alpha: pi/2, a: 0,     d: 0,     theta: q5 + pi,    limits: [-125deg, 120deg] }
  - { name: joint_6, alpha: pi/2, a: 0,     d: 0,     theta: q6,         limits: [-400deg, 400deg] }
tool:
  - tz: 0.135
  - ry: -pi/2
