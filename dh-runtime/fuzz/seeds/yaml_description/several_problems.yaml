# Independent problems of one file are all reported, in file order.
name: three links
ik: none
joints:
  - { alpha: 0, a: 0, d: 0.5, theta: q1, limits: [1, -1] }
  - { alpha: 0, lenght: 0.4, d: 0, theta: q2 }
  - { alpha: 0, a: 0.4, d: 0, theta: q2 }
tool:
  - tz: 0.1m
