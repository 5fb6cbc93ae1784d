name: two links
joints:
  - { alpha: 0, a: 0, d: 0.5, theta: q1
  - { alpha: 0, a: 0.4, d: 0, theta: q2 }
