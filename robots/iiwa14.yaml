# KUKA LBR iiwa 14 R820, 7 joints, standard (Denavit-Hartenberg/Paul) convention: d1 0.36 (0.1575 +
# 0.2025), d3 0.42, d5 0.40, d7 0.126 (0.081 + 0.045 to the flange), every a zero. Limits and velocities
# from KUKA's LBR iiwa 14 R820 datasheet (+-170, 120, 170, 120, 170, 120, 175 deg; 85, 85, 100, 75, 130,
# 135, 135 deg/s).
# Checked (offline): equals the joint origins of iiwa_stack's iiwa_description/urdf/iiwa14.xacro up to
# link_ee_kuka to 1e-15 with theta = q at every joint.
# Redundant (7 joints): closed form with joint 7 held at the free parameter. Axes 1, 2, 3 meet at
# the shoulder and axes 5, 6 (and 7) at the wrist, so joints 1-6 are a spherical wrist at the
# shoulder read from the tool back (the mirrored family); joint 1 would do as well.
name: KUKA LBR iiwa 14 R820
convention: standard
ik: closed
free: joint_7
joints:   # base to tip; alpha/a are alpha_i/a_i in the standard convention
  - { name: joint_1, alpha: -pi/2, a: 0, d: 0.36,  theta: q1, limits: [-170deg, 170deg], velocity: 85deg }
  - { name: joint_2, alpha: pi/2,  a: 0, d: 0,     theta: q2, limits: [-120deg, 120deg], velocity: 85deg }
  - { name: joint_3, alpha: pi/2,  a: 0, d: 0.42,  theta: q3, limits: [-170deg, 170deg], velocity: 100deg }
  - { name: joint_4, alpha: -pi/2, a: 0, d: 0,     theta: q4, limits: [-120deg, 120deg], velocity: 75deg }
  - { name: joint_5, alpha: -pi/2, a: 0, d: 0.4,   theta: q5, limits: [-170deg, 170deg], velocity: 130deg }
  - { name: joint_6, alpha: pi/2,  a: 0, d: 0,     theta: q6, limits: [-120deg, 120deg], velocity: 135deg }
  - { name: joint_7, alpha: 0,     a: 0, d: 0.126, theta: q7, limits: [-175deg, 175deg], velocity: 135deg }
