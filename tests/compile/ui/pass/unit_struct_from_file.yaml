name: planar two-link
ik: numeric
joints:
  - { name: shoulder, alpha: 0, a: 0,   d: 0, theta: q1, limits: [-170deg, 170deg] }
  - { name: elbow,    alpha: 0, a: 0.5, d: 0, theta: q2, limits: [-150deg, 150deg] }
tool:
  - tx: 0.4
