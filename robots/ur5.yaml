# Universal Robots UR5 (CB3), standard (Denavit-Hartenberg/Paul) convention, from Universal Robots'
# published "DH parameters for calculations of kinematics and dynamics" (universal-robots.com
# support article, UR5 row): d1 0.089159, a2 -0.425, a3 -0.39225, d4 0.10915, d5 0.09465,
# d6 0.0823, alpha1 pi/2, alpha4 pi/2, alpha5 -pi/2. Every joint turns +-360 deg (UR5 technical
# specifications: working range +-360 deg on all joints).
# Axes 2, 3, 4 are parallel and axes 5 and 6 meet: closed form by the three-parallel-axes plan.
name: Universal Robots UR5
convention: standard
ik: closed
joints:   # base to tip; alpha/a are alpha_i/a_i in the standard convention
  - { name: shoulder_pan,  alpha: pi/2,  a: 0,        d: 0.089159, theta: q1, limits: [-360deg, 360deg], velocity: 180deg }
  - { name: shoulder_lift, alpha: 0,     a: -0.425,   d: 0,        theta: q2, limits: [-360deg, 360deg], velocity: 180deg }
  - { name: elbow,         alpha: 0,     a: -0.39225, d: 0,        theta: q3, limits: [-360deg, 360deg], velocity: 180deg }
  - { name: wrist_1,       alpha: pi/2,  a: 0,        d: 0.10915,  theta: q4, limits: [-360deg, 360deg], velocity: 180deg }
  - { name: wrist_2,       alpha: -pi/2, a: 0,        d: 0.09465,  theta: q5, limits: [-360deg, 360deg], velocity: 180deg }
  - { name: wrist_3,       alpha: 0,     a: 0,        d: 0.0823,   theta: q6, limits: [-360deg, 360deg], velocity: 180deg }
