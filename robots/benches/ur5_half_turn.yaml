# The UR5 of ur5.yaml with every joint limited to +-180 deg (one value per angle): the benchmark's
# `inverse` of a UR5 that lists no 2pi-equivalents.
name: Universal Robots UR5, joints +-180 deg
convention: standard
ik: closed
joints:
  - { alpha: pi/2,  a: 0,        d: 0.089159, theta: q1, limits: [-180deg, 180deg] }
  - { alpha: 0,     a: -0.425,   d: 0,        theta: q2, limits: [-180deg, 180deg] }
  - { alpha: 0,     a: -0.39225, d: 0,        theta: q3, limits: [-180deg, 180deg] }
  - { alpha: pi/2,  a: 0,        d: 0.10915,  theta: q4, limits: [-180deg, 180deg] }
  - { alpha: -pi/2, a: 0,        d: 0.09465,  theta: q5, limits: [-180deg, 180deg] }
  - { alpha: 0,     a: 0,        d: 0.0823,   theta: q6, limits: [-180deg, 180deg] }
