# `free:` must name one of the joints: a misspelt name is a located loader error with a suggestion.
name: iiwa 14 with a misspelt free joint
convention: standard
ik: closed
free: joint7
joints:
  - { name: joint_1, alpha: -pi/2, a: 0, d: 0.36,  theta: q1 }
  - { name: joint_2, alpha: pi/2,  a: 0, d: 0,     theta: q2 }
  - { name: joint_3, alpha: pi/2,  a: 0, d: 0.42,  theta: q3 }
  - { name: joint_4, alpha: -pi/2, a: 0, d: 0,     theta: q4 }
  - { name: joint_5, alpha: -pi/2, a: 0, d: 0.4,   theta: q5 }
  - { name: joint_6, alpha: pi/2,  a: 0, d: 0,     theta: q6 }
  - { name: joint_7, alpha: 0,     a: 0, d: 0.126, theta: q7 }
