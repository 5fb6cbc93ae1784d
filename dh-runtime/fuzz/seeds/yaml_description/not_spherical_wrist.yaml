# A UR5-style arm: its last three axes do not meet in one point, so there is no
# spherical-wrist closed form; `ik: closed` must say so and suggest `ik: numeric`.
name: UR5-like
convention: standard
ik: closed
joints:
  - { alpha: pi/2,  a: 0,       d: 0.089159, theta: q1 }
  - { alpha: 0,     a: -0.425,  d: 0,        theta: q2 }
  - { alpha: 0,     a: -0.39225, d: 0,       theta: q3 }
  - { alpha: pi/2,  a: 0,       d: 0.10915,  theta: q4 }
  - { alpha: -pi/2, a: 0,       d: 0.09465,  theta: q5 }
  - { alpha: 0,     a: 0,       d: 0.0823,   theta: q6 }
