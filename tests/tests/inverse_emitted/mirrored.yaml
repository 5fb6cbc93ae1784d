# An arm with axis 3 antiparallel to axis 2 (twist π), a lateral shoulder offset and negative
# twists elsewhere, in the standard convention: the emitted solver's other signs and its shoulder
# without a half-turn pair.
name: mirrored
convention: standard
ik: closed
joints:
  - { name: joint_1, alpha: pi/2,  a: 0.1,  d: 0.6,  theta: q1,        limits: [-170deg, 170deg] }
  - { name: joint_2, alpha: pi,    a: 0.9,  d: 0.2,  theta: q2 + pi/2, limits: [-100deg, 100deg] }
  - { name: joint_3, alpha: pi/2,  a: 0.1,  d: 0,    theta: q3,        limits: [-160deg, 160deg] }
  - { name: joint_4, alpha: -pi/2, a: 0,    d: 0.8,  theta: q4,        limits: [-200deg, 200deg] }
  - { name: joint_5, alpha: pi/2,  a: 0,    d: 0,    theta: q5,        limits: [-120deg, 120deg] }
  - { name: joint_6, alpha: 0,     a: 0,    d: 0.1,  theta: q6,        limits: [-270deg, 270deg] }
