jame: two links
ik: none
joints:
  -  name: shoulder, alpha: 0,  name:`shoulder, "-" is only val
