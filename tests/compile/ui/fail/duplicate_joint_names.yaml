name: two links
ik: none
joints:
  - { name: shoulder, alpha: 0, a: 0, d: 0.5, theta: q1 }
  - { name: shoulder, alpha: 0, a: 0.4, d: 0, theta: q2 }
