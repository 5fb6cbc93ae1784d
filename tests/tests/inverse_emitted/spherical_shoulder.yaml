# A spherical wrist at the shoulder: axes 1, 2, 3 meet in one point, axes 4 and 5 are parallel and
# axis 6 is not: the spherical-wrist family read from the tool back to the base (mirrored), with
# joint offsets.
name: spherical shoulder
convention: standard
ik: closed
joints:
  - { alpha: -pi/2, a: 0,   d: 0.4, theta: q1,        limits: [-170deg, 170deg] }
  - { alpha: pi/2,  a: 0,   d: 0,   theta: q2 + 0.2,  limits: [-120deg, 120deg] }
  - { alpha: -pi/2, a: 0,   d: 0.5, theta: q3,        limits: [-170deg, 170deg] }
  - { alpha: 0,     a: 0.6, d: 0,   theta: q4 - pi/2, limits: [-200deg, 200deg] }
  - { alpha: pi/2,  a: 0.4, d: 0,   theta: q5,        limits: [-150deg, 150deg] }
  - { alpha: 0,     a: 0,   d: 0.1, theta: q6,        limits: [-350deg, 350deg] }
