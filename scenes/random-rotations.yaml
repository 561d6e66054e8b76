# 500 arrows from one point, each turned by a uniformly random rotation (the
# scatter's Shoemake quaternions): their tips cover the unit sphere evenly, with
# no crowding at any pole. Random Euler angles would bunch them near the poles.
# quatray render scenes/random-rotations.yaml
format: 1
output: {width: 800, height: 600, samples: 16}
camera: {position: [0, 1.2, 4.2], look_at: [0, 0, 0], fov: 38}
background: {top: [0.97, 0.97, 0.99], bottom: [0.82, 0.85, 0.9]}
ambient: 0.2
lights:
  - {type: directional, direction: [-1, -1.5, -1], intensity: 0.85}
materials:
  arrow: {color: [0.2, 0.45, 0.85], specular: 0.4, shininess: 64}
  core: {color: [0.9, 0.35, 0.2], specular: 0.3}
shapes:
  needle: {type: arrow, length: 1.0, radius: 0.012}
nodes:
  - {name: core, shape: sphere, material: core, scale: 0.06}
  - name: urchin
    shape: needle
    material: arrow
    scatter: {count: 500, seed: 1843, within: [[0, 0, 0], [0, 0, 0]], orientation: uniform}
