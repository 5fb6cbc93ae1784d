# Unimation PUMA 560, standard (Denavit-Hartenberg/Paul) convention, from P. Corke's model
# (robotics-toolbox-python, roboticstoolbox/models/DH/Puma560.py; kinematic parameters from Corke and
# Armstrong-Helouvry, "A search for consensus among model parameters reported for the PUMA 560 robot",
# ICRA 1994; joint limits from Wang & Chen, IEEE Trans. RA 7(4) 1991). d1 = 0.672 m is the height of the
# shoulder axis above the mounting surface (Corke's MATLAB model uses d1 = 0); d3 = 0.15005 m is the
# lateral shoulder offset, a3 = 0.0203 m the elbow offset.
# Checked: with d1 = 0 the zero pose is Corke's published fkine(qz) = (0.4521, -0.15005, 0.4318) (offline).
# tests/tests/peers_agree.rs compares the chain with our OPW transcription of the same table run by
# rs-opw-kinematics (b = -0.15005, a2 = 0.0203; an independent model, not an independent source).
name: PUMA 560
convention: standard
ik: closed
joints:   # base to tip; alpha/a are alpha_i/a_i in the standard convention
  - { name: joint_1, alpha: pi/2,  a: 0,      d: 0.672,   theta: q1, limits: [-160deg, 160deg] }
  - { name: joint_2, alpha: 0,     a: 0.4318, d: 0,       theta: q2, limits: [-45deg, 225deg] }
  - { name: joint_3, alpha: -pi/2, a: 0.0203, d: 0.15005, theta: q3, limits: [-225deg, 45deg] }
  - { name: joint_4, alpha: pi/2,  a: 0,      d: 0.4318,  theta: q4, limits: [-110deg, 170deg] }
  - { name: joint_5, alpha: -pi/2, a: 0,      d: 0,       theta: q5, limits: [-100deg, 100deg] }
  - { name: joint_6, alpha: 0,     a: 0,      d: 0,       theta: q6, limits: [-266deg, 266deg] }
