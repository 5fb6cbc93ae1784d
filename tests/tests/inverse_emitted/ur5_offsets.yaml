# The UR5 with joint zeros moved (q2 - pi/2, q4 + pi/2, joint 3 counted the other way), a base
# turn and a tilted tool: the same three-parallel-axes family, other constants. Joint 5 keeps its
# zero, so its singularity stays at q5 = 0.
name: UR5 with offsets
convention: standard
ik: closed
joints:
  - { alpha: pi/2,  a: 0,        d: 0.089159, theta: q1,        limits: [-180deg, 180deg] }
  - { alpha: 0,     a: -0.425,   d: 0,        theta: q2 - pi/2, limits: [-180deg, 180deg] }
  - { alpha: 0,     a: -0.39225, d: 0,        theta: -q3,       limits: [-180deg, 180deg] }
  - { alpha: pi/2,  a: 0,        d: 0.10915,  theta: q4 + pi/2, limits: [-180deg, 180deg] }
  - { alpha: -pi/2, a: 0,        d: 0.09465,  theta: q5,        limits: [-180deg, 180deg] }
  - { alpha: 0,     a: 0,        d: 0.0823,   theta: q6,        limits: [-180deg, 180deg] }
base:
  - rz: 0.4
tool:
  - tz: 0.05
  - rx: 0.3
