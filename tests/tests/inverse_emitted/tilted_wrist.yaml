# A KR210-like arm whose wrist axes are not orthogonal (axes 4 and 5 at 60°, 5 and 6 at 45°):
# the emitted solver's general wrist (two subproblem-2 branches, no half-turn flip), with joints 1
# and 6 free (no limits) and joint offsets.
name: tilted wrist
convention: modified
ik: closed
joints:
  - { name: joint_1, alpha: 0,     a: 0,      d: 0.75, theta: q1 + 0.1 }
  - { name: joint_2, alpha: -pi/2, a: 0.35,   d: 0,    theta: q2 - pi/2, limits: [-45deg, 85deg] }
  - { name: joint_3, alpha: 0,     a: 1.25,   d: 0,    theta: q3,        limits: [-210deg, 65deg] }
  - { name: joint_4, alpha: -pi/2, a: -0.054, d: 1.5,  theta: q4,        limits: [-350deg, 350deg] }
  - { name: joint_5, alpha: 60deg, a: 0,      d: 0,    theta: q5 + 0.2,  limits: [-125deg, 125deg] }
  - { name: joint_6, alpha: -45deg, a: 0,     d: 0,    theta: q6 }
tool:
  - tz: 0.2
