# Three iso-concentration shells of the clean-booth dust (paper figure 6 look): the volume is
# clear, only the contours at 0.2, 0.4 and 0.7 show, each about 4 cm thick.
unit_length: 0.04
points:
  - {value: 0.0, color: [0.2, 0.4, 1.0], opacity: 0.0}
  - {value: 1.0, color: [1.0, 0.2, 0.1], opacity: 0.0}
iso_contours:
  - {value: 0.2, color: [0.25, 0.5, 1.0], opacity: 0.45, thickness: 0.02}
  - {value: 0.4, color: [0.35, 0.95, 0.3], opacity: 0.7, thickness: 0.02}
  - {value: 0.7, color: [1.0, 0.3, 0.1], opacity: 0.95, thickness: 0.02}
