# Every feature of the symbolic engine in one small arm, none of them right-angle friendly: a base
# transform, a negative joint sign, a joint offset that is not a multiple of pi/2, a 60deg twist, two
# anti-parallel axes (alpha = pi, a difference angle), a prismatic joint with a negative sign, and a
# tool with a translation and a rotation about a skew angle.
name: feature test arm
convention: standard
ik: none
base:
  - tz: 0.2
  - rx: 0.1
  - ry: pi/2
joints:
  - { alpha: pi/2,  a: 0,    d: 0.5,      theta: -q1,        limits: [-3, 3] }
  - { alpha: pi,    a: 0.6,  d: 0.1,      theta: q2 + 0.3,   limits: [-2, 2] }
  - { alpha: 60deg, a: 0.4,  d: 0,        theta: q3 - pi/2,  limits: [-2, 2] }
  - { alpha: 0,     a: 0.1,  d: 0.2 - q4, theta: 0.25,       limits: [0, 0.5] }
  - { alpha: -pi/3, a: 0,    d: 0.1,      theta: q5,         limits: [-3, 3] }
tool:
  - tx: 0.05
  - ry: 0.2
