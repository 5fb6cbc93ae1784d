name: two links
ik: none
joints:
  - { alpha: 0, a: 0, d: 0.5, theta: q1, limits: [90deg, -90deg] }
  - { alpha: 0, a: 0.4, d: 0, theta: q2 }
