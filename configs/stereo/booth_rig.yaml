# A human-scale parallel rig for room-sized scenes (the clean booth): 65 mm between the eyes,
# zero parallax 2.8 m in front, one multi-view EXR per frame.
interaxial: 0.065
convergence: 2.8
layout: multiview
