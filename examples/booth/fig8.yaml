# Paper figure 8: the dust concentration colour-mapped onto the work table (the table's colour
# is the transfer function's colour of the volume value at each hit, `color_mapped: true`);
# the volume itself is only a faint haze. Data: see README.md.
volume: {file: booth.vtk}

transfer_function:
  unit_length: 1.0
  points:                       # a blue-cyan-green-yellow-red ramp; faint opacity
    - {value: 0.0, color: [0.05, 0.05, 0.6], opacity: 0.0}
    - {value: 0.15, color: [0.0, 0.35, 1.0], opacity: 0.01}
    - {value: 0.3, color: [0.0, 0.85, 0.9], opacity: 0.03}
    - {value: 0.45, color: [0.1, 0.9, 0.2], opacity: 0.06}
    - {value: 0.65, color: [1.0, 0.9, 0.0], opacity: 0.15}
    - {value: 1.0, color: [1.0, 0.1, 0.0], opacity: 0.35}

volume_shading: {enabled: false, emission: 1.0, diffuse: 0.0, specular: 0.0, shininess: 20}

materials:
  mapped: {color: [0.72, 0.72, 0.76], ambient: 0.45, diffuse: 0.6, specular: 0.2, shininess: 30,
           color_mapped: true}
  paint: {color: [0.9, 0.45, 0.12], ambient: 0.25, diffuse: 0.7, specular: 0.3, shininess: 20}
  aluminium: {color: [0.82, 0.82, 0.85], ambient: 0.3, diffuse: 0.6, specular: 0.2, shininess: 10}
  lamp: {color: [1.0, 1.0, 0.92], ambient: 0.9, diffuse: 0.3, specular: 0.1, shininess: 5}

meshes:
  - {file: table.obj, name: table, material: mapped, solid: auto}
  - {file: balancer.obj, name: balancer, material: paint, solid: auto}
  - {file: ceiling_grid.obj, name: ceiling_grid, material: aluminium, solid: sheet}
  - {file: lights.obj, name: lights, material: lamp, solid: auto}

lighting:
  lights:
    - {direction: [0.4, 0.7, -1.0], intensity: 0.9}
    - {direction: [-0.6, 0.2, -1.0], intensity: 0.35}
  headlight: false
  depth_cue: {k1: 1.0, k2: 0.08}

# From the booth's front-left upper corner, outside it, looking at the table (as figures 6, 7).
camera: {projection: perspective, position: [-0.2, -1.6, 2.15], look_at: [1.5, 1.2, 1.25], up: [0, 0, 1], fov_y: 50}

image: {width: 1280, height: 720, background: [0, 0, 0]}
render: {step: 0, index: exact}
output: {exr: out/fig8.exr, pixel_type: half, compression: zip, depth: true, png: out/fig8.png,
         legend: {title: dust concentration}}   # colour bar on the PNG preview only
