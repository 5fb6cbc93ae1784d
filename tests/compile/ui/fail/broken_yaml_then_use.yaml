name: KUKA KR210
joints:
  - { name: joint_1, alpha: 0,     a: 0,      d: 0.75, theta: q1 }
  - { name: joint_2, alpha: -pi/2, a: 0.35,   d: 0,    theta: q2 - pi/2 }
  - { name: joint_3, alpha: 0,     a: 1.25,   d: 0,    theta: q3 }
  - { name: joint_4, alpha: -pi/2, a: -0.054, d: 1.5,  theta: q4 }
  - { name: joint_5, alpha: pi/2,  a: 0,      d: 0,    theta: q5 }
  - { name: joint_6, alpha: -pi/2, a: 0,      d: 0,    theta: q6 x }
