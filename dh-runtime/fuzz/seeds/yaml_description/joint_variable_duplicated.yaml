name: two links
ik: none
joints:
  - { alpha: 0, a: 0, d: q1, theta: q1 }
  - { alpha: 0, a: 0.4, d: 0, theta: q2 }
