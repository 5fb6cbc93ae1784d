name: two huge links
joints:
  - { alpha: 0, a: 1e308, d: 1e308, theta: q1 }
  - { alpha: 0, a: 1e308, d: 1e308, theta: q2 }
