# Universal Robots UR10e, standard (Denavit-Hartenberg/Paul) convention, from Universal Robots'
# published "DH parameters for calculations of kinematics and dynamics" (universal-robots.com
# support article, UR10e row): d1 0.1807, a2 -0.6127, a3 -0.57155, d4 0.17415, d5 0.11985,
# d6 0.11655, alpha1 pi/2, alpha4 pi/2, alpha5 -pi/2. Every joint turns +-360 deg (UR10e technical
# specifications: working range +-360 deg on all joints).
# Axes 2, 3, 4 are parallel and axes 5 and 6 meet: closed form by the three-parallel-axes plan.
name: Universal Robots UR10e
convention: standard
ik: closed
joints:   # base to tip; alpha/a are alpha_i/a_i in the standard convention
  - { name: shoulder_pan,  alpha: pi/2,  a: 0,        d: 0.1807,  theta: q1, limits: [-360deg, 360deg], velocity: 120deg }
  - { name: shoulder_lift, alpha: 0,     a: -0.6127,  d: 0,       theta: q2, limits: [-360deg, 360deg], velocity: 120deg }
  - { name: elbow,         alpha: 0,     a: -0.57155, d: 0,       theta: q3, limits: [-360deg, 360deg], velocity: 180deg }
  - { name: wrist_1,       alpha: pi/2,  a: 0,        d: 0.17415, theta: q4, limits: [-360deg, 360deg], velocity: 180deg }
  - { name: wrist_2,       alpha: -pi/2, a: 0,        d: 0.11985, theta: q5, limits: [-360deg, 360deg], velocity: 180deg }
  - { name: wrist_3,       alpha: 0,     a: 0,        d: 0.11655, theta: q6, limits: [-360deg, 360deg], velocity: 180deg }
