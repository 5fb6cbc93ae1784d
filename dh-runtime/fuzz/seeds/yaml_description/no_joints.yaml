name: nothing to move
ik: none
joints: []
