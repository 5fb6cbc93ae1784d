# Kinova Jaco2 6-DOF with the curved (non-spherical) wrist, standard (Denavit-Hartenberg/Paul)
# convention. Structure, twists and joint offsets from Kinova's "DH Parameters of Jaco" (v1.0.8, 2013)
# as transcribed in P. Corke's robotics-toolbox-python models/DH/Jaco.py; lengths of the Jaco2 6-DOF
# curved wrist: D1 0.2755, D2 0.4100, D3 0.2073, D4 = D5 0.0741, D6 0.1600, e2 0.0098 (Kinova Jaco2
# advanced specification). The wrist joints are 60deg apart (aa = 30deg), so
#   d4b = D3 + sin(aa)/sin(2 aa) D4,  d5b = sin(aa)/sin(2 aa) (D4 + D5),  d6b = sin(aa)/sin(2 aa) D5 + D6,
# written out below with sin(30deg)/sin(60deg) = 1/sqrt(3) = 0.5773502691896258.
# Joint 2 and 3 limits are the hardware stops (47 .. 313 deg, 19 .. 341 deg); joints 1, 4, 5, 6 turn
# without end and are bounded to one turn either way here.
name: Kinova Jaco2 6-DOF curved wrist
convention: standard
ik: numeric
joints:   # base to tip; alpha/a are alpha_i/a_i in the standard convention
  - { name: joint_1, alpha: pi/2,  a: 0,    d: 0.2755,                         theta: -q1,          limits: [-360deg, 360deg] }
  - { name: joint_2, alpha: pi,    a: 0.41, d: 0,                              theta: q2 - pi/2,    limits: [47deg, 313deg] }
  - { name: joint_3, alpha: pi/2,  a: 0,    d: -0.0098,                        theta: q3 + pi/2,    limits: [19deg, 341deg] }
  - { name: joint_4, alpha: 60deg, a: 0,    d: -(0.2073 + 0.0741 * 0.5773502691896258),  theta: q4,  limits: [-360deg, 360deg] }
  - { name: joint_5, alpha: 60deg, a: 0,    d: -(0.0741 + 0.0741) * 0.5773502691896258,  theta: q5 - pi, limits: [-360deg, 360deg] }
  - { name: joint_6, alpha: pi,    a: 0,    d: -(0.0741 * 0.5773502691896258 + 0.16), theta: q6 + 100deg, limits: [-360deg, 360deg] }
