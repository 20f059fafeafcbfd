# Preview: half size, twice the step, close to the final look. PNG previews on.
image_scale: 0.5
step_scale: 2
termination_opacity: 0.99
previews: true
