# KUKA LBR iiwa 14 R820 with the arm angle as the free parameter: the DH table, limits and
# sources of iiwa14.yaml (KUKA's LBR iiwa 14 R820 datasheet; checked against iiwa_stack's
# iiwa14.xacro), with `free: arm_angle` instead of `free: joint_7`.
# The iiwa is S-R-S: axes 1, 2, 3 meet at the shoulder (0, 0, 0.36), axes 5, 6, 7 at the wrist,
# joint 4 is the elbow. The arm angle is the turn of the elbow about the shoulder-wrist line from
# the arm plane of the solution with joint 3 at 0 (Shimizu et al. 2008).
name: KUKA LBR iiwa 14 R820 (arm angle)
convention: standard
ik: closed
free: arm_angle
joints:   # base to tip; alpha/a are alpha_i/a_i in the standard convention
  - { name: joint_1, alpha: -pi/2, a: 0, d: 0.36,  theta: q1, limits: [-170deg, 170deg], velocity: 85deg }
  - { name: joint_2, alpha: pi/2,  a: 0, d: 0,     theta: q2, limits: [-120deg, 120deg], velocity: 85deg }
  - { name: joint_3, alpha: pi/2,  a: 0, d: 0.42,  theta: q3, limits: [-170deg, 170deg], velocity: 100deg }
  - { name: joint_4, alpha: -pi/2, a: 0, d: 0,     theta: q4, limits: [-120deg, 120deg], velocity: 75deg }
  - { name: joint_5, alpha: -pi/2, a: 0, d: 0.4,   theta: q5, limits: [-170deg, 170deg], velocity: 130deg }
  - { name: joint_6, alpha: pi/2,  a: 0, d: 0,     theta: q6, limits: [-120deg, 120deg], velocity: 135deg }
  - { name: joint_7, alpha: 0,     a: 0, d: 0.126, theta: q7, limits: [-175deg, 175deg], velocity: 135deg }

