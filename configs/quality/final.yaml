# Final: the scene's own size and step (render.step, or its default), rays run to 99.9 %
# opacity. PNG previews follow the scene's output.png.
image_scale: 1
step_scale: 1
termination_opacity: 0.999
