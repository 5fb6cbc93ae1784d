# Stanford (Scheinman) arm, standard (Denavit-Hartenberg/Paul) convention, joint 3 prismatic, from
# P. Corke's model (robotics-toolbox-matlab models/mdl_stanford.m; kinematics from Stanford AIM-177,
# Figure 2.3; limits from Dobrotin & Scheinman, IJCAI 1973, with Corke's estimated 12 .. 50 in stroke).
# Checked (offline): at q = 0 (boom retracted to zero) the tool is at (0, 0.154, 0.675), z pointing up.
name: Stanford arm
convention: standard
ik: numeric
joints:   # base to tip; alpha/a are alpha_i/a_i in the standard convention
  - { name: joint_1, alpha: -pi/2, a: 0, d: 0.412, theta: q1,    limits: [-170deg, 170deg] }
  - { name: joint_2, alpha: pi/2,  a: 0, d: 0.154, theta: q2,    limits: [-170deg, 170deg] }
  - { name: joint_3, type: prismatic, alpha: 0, a: 0, d: q3, theta: -pi/2, limits: [0.3048, 1.27] }
  - { name: joint_4, alpha: -pi/2, a: 0, d: 0,     theta: q4,    limits: [-170deg, 170deg] }
  - { name: joint_5, alpha: pi/2,  a: 0, d: 0,     theta: q5,    limits: [-90deg, 90deg] }
  - { name: joint_6, alpha: 0,     a: 0, d: 0.263, theta: q6,    limits: [-170deg, 170deg] }
