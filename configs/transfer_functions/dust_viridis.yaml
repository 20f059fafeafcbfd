# Dust concentration in [0, 1] (the clean-booth example) in viridis: the colour from the map,
# opacity rising with the concentration, per 10 cm of world length.
colormap: viridis
range: [0, 1]
unit_length: 0.1
points:
  - {value: 0.0, opacity: 0.0}
  - {value: 0.2, opacity: 0.0}
  - {value: 1.0, opacity: 0.6}
