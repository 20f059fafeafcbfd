# A close-up rig for objects on a desk: 30 mm between the eyes, zero parallax at 0.6 m, one file
# per eye (output.exr and output.png need %V).
interaxial: 0.03
convergence: 0.6
layout: separate
