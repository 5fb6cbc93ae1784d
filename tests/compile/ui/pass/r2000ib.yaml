# FANUC R-2000iB/165F with J3 -132 deg .. 230 deg (more than one turn), from the ortho-parallel
# parameters a1 0.312, a2 -0.075, b 0, c1 0.670, c2 1.075, c3 1.280, c4 0.215 (ros-industrial
# fanuc_r2000ib_support), written like robots/m20ia.yaml; catalogue ranges J1 +-185 deg,
# J2 -60 .. 76 deg, J4 +-360 deg, J5 +-125 deg, J6 +-360 deg.
name: FANUC R-2000iB/165F
convention: modified
ik: closed
joints:
  - { name: joint_1, alpha: 0,     a: 0,     d: 0.67,  theta: q1,        limits: [-185deg, 185deg] }
  - { name: joint_2, alpha: -pi/2, a: 0.312, d: 0,     theta: q2 - pi/2, limits: [-60deg, 76deg] }
  - { name: joint_3, alpha: 0,     a: 1.075, d: 0,     theta: -q3,       limits: [-132deg, 230deg] }
  - { name: joint_4, alpha: pi/2,  a: 0.075, d: -1.28, theta: q4,        limits: [-360deg, 360deg] }
  - { name: joint_5, alpha: pi/2,  a: 0,     d: 0,     theta: q5,        limits: [-125deg, 125deg] }
  - { name: joint_6, alpha: pi/2,  a: 0,     d: 0,     theta: -q6,       limits: [-360deg, 360deg] }
tool:
  - tz: 0.215
