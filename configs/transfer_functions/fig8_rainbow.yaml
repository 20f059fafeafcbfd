# The paper's figure 8 look: the blue-cyan-green-yellow-red rainbow over concentrations [0, 1]
# for colour-mapped surfaces, the volume itself only a faint haze.
colormap: rainbow
range: [0, 1]
unit_length: 1.0
points:
  - {value: 0.0, opacity: 0.0}
  - {value: 0.3, opacity: 0.03}
  - {value: 1.0, opacity: 0.35}
