# The iiwa 14 with joint 3 free: holding a middle joint changes the geometry of the six joints left
# with the held value, so the closed form refuses it, points at `free:` and names the joints that
# work (1 and 7).
name: iiwa 14 with joint 3 free
convention: standard
ik: closed
free: joint_3
joints:
  - { name: joint_1, alpha: -pi/2, a: 0, d: 0.36,  theta: q1 }
  - { name: joint_2, alpha: pi/2,  a: 0, d: 0,     theta: q2 }
  - { name: joint_3, alpha: pi/2,  a: 0, d: 0.42,  theta: q3 }
  - { name: joint_4, alpha: -pi/2, a: 0, d: 0,     theta: q4 }
  - { name: joint_5, alpha: -pi/2, a: 0, d: 0.4,   theta: q5 }
  - { name: joint_6, alpha: pi/2,  a: 0, d: 0,     theta: q6 }
  - { name: joint_7, alpha: 0,     a: 0, d: 0.126, theta: q7 }
