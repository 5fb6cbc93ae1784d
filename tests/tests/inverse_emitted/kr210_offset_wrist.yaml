# The KR210 written with its joint 5 zero a quarter turn off the straight wrist (theta: q5 - pi/2,
# joint 5's limits shifted by 90deg accordingly): the same arm, so the same poses; the wrist
# singularity is at q5 = 90deg. The solver must stay exact there (no cancelling square root).
name: KR210 with joint 5 offset
convention: modified
ik: closed
joints:
  - { name: joint_1, alpha: 0,     a: 0,      d: 0.75, theta: q1,        limits: [-185deg, 185deg] }
  - { name: joint_2, alpha: -pi/2, a: 0.35,   d: 0,    theta: q2 - pi/2, limits: [-45deg, 85deg] }
  - { name: joint_3, alpha: 0,     a: 1.25,   d: 0,    theta: q3,        limits: [-210deg, 65deg] }
  - { name: joint_4, alpha: -pi/2, a: -0.054, d: 1.5,  theta: q4,        limits: [-350deg, 350deg] }
  - { name: joint_5, alpha: pi/2,  a: 0,      d: 0,    theta: q5 - pi/2, limits: [-35deg, 215deg] }
  - { name: joint_6, alpha: -pi/2, a: 0,      d: 0,    theta: q6,        limits: [-350deg, 350deg] }
tool:
  - tz: 0.303
  - rz: pi
  - ry: -pi/2
