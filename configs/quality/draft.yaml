# Draft: a quick look at composition, colours and motion. A quarter of the image size (a 640x360
# scene renders 160x90), a four times coarser volume step, rays stop at 95 % opacity, PNG
# previews on. Not for measurements.
image_scale: 0.25
step_scale: 4
termination_opacity: 0.95
previews: true
