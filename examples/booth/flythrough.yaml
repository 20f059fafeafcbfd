# Flythrough of the clean booth (paper figure 6 look): the camera comes in under the ceiling
# and circles the table along a centripetal Catmull-Rom path at constant speed.
# Render: voxsurf render flythrough.yaml   (frames 1-72, 640x360, out/flythrough.####.exr)
animation: {fps: 24, frames: "1-72", resident_steps: 2}

volume: {file: booth.vtk}

transfer_function:
  unit_length: 0.04             # iso shells are ~4 cm thick, so opacity is given per 4 cm
  points:                       # the volume itself is clear; only the contours show
    - {value: 0.0, color: [0.2, 0.4, 1.0], opacity: 0.0}
    - {value: 1.0, color: [1.0, 0.2, 0.1], opacity: 0.0}
  iso_contours:
    - {value: 0.2, color: [0.25, 0.5, 1.0], opacity: 0.45, thickness: 0.02}
    - {value: 0.4, color: [0.35, 0.95, 0.3], opacity: 0.7, thickness: 0.02}
    - {value: 0.7, color: [1.0, 0.3, 0.1], opacity: 0.95, thickness: 0.02}

volume_shading: {enabled: true, emission: 0.35, diffuse: 0.65, specular: 0.25, shininess: 20}

materials:
  steel: {color: [0.72, 0.72, 0.76], ambient: 0.25, diffuse: 0.65, specular: 0.35, shininess: 30}
  paint: {color: [0.9, 0.45, 0.12], ambient: 0.25, diffuse: 0.7, specular: 0.3, shininess: 20}
  aluminium: {color: [0.82, 0.82, 0.85], ambient: 0.3, diffuse: 0.6, specular: 0.2, shininess: 10}
  lamp: {color: [1.0, 1.0, 0.92], ambient: 0.9, diffuse: 0.3, specular: 0.1, shininess: 5}

meshes:
  - {file: table.obj, name: table, material: steel, solid: auto}
  - {file: balancer.obj, name: balancer, material: paint, solid: auto}
  - {file: ceiling_grid.obj, name: ceiling_grid, material: aluminium, solid: sheet}
  - {file: lights.obj, name: lights, material: lamp, solid: auto}

lighting:
  lights:
    - {direction: [0.4, 0.7, -1.0], intensity: 0.9}    # from the front, above the camera
    - {direction: [-0.6, 0.2, -1.0], intensity: 0.35}  # fill from the right
  headlight: false
  depth_cue: {k1: 1.0, k2: 0.08}

camera:
  projection: perspective
  fov_y: 55
  path:
    constant_speed: true
    keys:
      - {frame: 1,  position: [-0.9, -1.6, 2.45], look_at: [1.5, 1.2, 1.3]}
      - {frame: 18, position: [0.2, -0.2, 2.2],  look_at: [1.5, 1.2, 0.9]}
      - {frame: 36, position: [1.5, -0.5, 1.6],  look_at: [1.5, 1.2, 0.85]}
      - {frame: 54, position: [3.0, 1.2, 1.55],  look_at: [1.5, 1.2, 0.85]}
      - {frame: 72, position: [1.6, 2.9, 1.5],   look_at: [1.5, 1.2, 0.85]}

image: {width: 640, height: 360, background: [0, 0, 0]}
render: {step: 0.01, index: exact}
output: {exr: out/flythrough.####.exr, pixel_type: half, compression: zip, depth: true, png: out/flythrough.####.png}
