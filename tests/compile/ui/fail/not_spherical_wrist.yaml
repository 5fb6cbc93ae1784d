# A UR5 whose last link is offset sideways (a5 = 0.05 m): its axes 5 and 6 no longer meet, so it
# fits neither the spherical-wrist family nor the three-parallel-axes family (nor their mirrored
# forms); `ik: closed` must say why, point at the rows, and suggest `ik: numeric` or `ik: none`.
name: UR5 with an offset wrist
convention: standard
ik: closed
joints:
  - { alpha: pi/2,  a: 0,        d: 0.089159, theta: q1 }
  - { alpha: 0,     a: -0.425,   d: 0,        theta: q2 }
  - { alpha: 0,     a: -0.39225, d: 0,        theta: q3 }
  - { alpha: pi/2,  a: 0,        d: 0.10915,  theta: q4 }
  - { alpha: -pi/2, a: 0.05,     d: 0.09465,  theta: q5 }
  - { alpha: 0,     a: 0,        d: 0.0823,   theta: q6 }
