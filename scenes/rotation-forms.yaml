# One rotation written five ways: every copy of the block must sit identically.
# A quarter turn clockwise about +Z (seen from the camera) sends +Y to +X:
#   axis-angle {axis: [0, 0, 1], angle: -90}
#   quaternion [cos 45°, 0, 0, -sin 45°]        (scalar first)
#   euler [0, 0, -90]                           (angles about X, Y, Z)
#   matrix with columns = images of x, y, z:    x -> -y, y -> x, z -> z
#   a list: -30° then -60° about Z              (q_B q_A)
# `quatray explain scenes/rotation-forms.yaml` prints the same world q for all five.
format: 1
output: {width: 960, height: 420, samples: 16}
camera: {position: [3, 6, 15], look_at: [0, -0.3, 0], fov: 38}
background: {top: [0.93, 0.94, 0.97], bottom: [0.8, 0.83, 0.9]}
ambient: 0.15
lights:
  - {type: directional, direction: [-0.5, -1, -2], intensity: 0.9}
materials:
  floor: {color: [0.85, 0.86, 0.9], color2: [0.72, 0.74, 0.8], pattern: checker, scale: 0.5}
  block: {color: [0.95, 0.7, 0.2], color2: [0.25, 0.3, 0.6], pattern: checker, scale: 2, specular: 0.3}
shapes:
  slab: {type: box, size: [0.6, 2.0, 0.6]}
  pointer: {type: arrow, length: 1.0, radius: 0.05}
  floor: {type: plane, size: [26, 8]}
nodes:
  - {name: floor, shape: floor, material: floor, translate: [0, -1.2, 0]}
  - name: axis_angle
    translate: [-7, 0, 0]
    rotate: {axis: [0, 0, 1], angle: -90}
    children: &model
      - {shape: slab, material: block}
      - {shape: pointer, translate: [0, 1.0, 0]}
      - {shape: axes, scale: 0.9, translate: [0, 0, 0.31]}
  - name: quaternion
    translate: [-3.5, 0, 0]
    rotate: {quaternion: [0.70710678, 0, 0, -0.70710678]}
    children: *model
  - name: euler
    translate: [0, 0, 0]
    rotate: {euler: [0, 0, -90], order: XYZ}
    children: *model
  - name: matrix
    translate: [3.5, 0, 0]
    rotate: {matrix: [[0, 1, 0], [-1, 0, 0], [0, 0, 1]]}
    children: *model
  - name: composed_list
    translate: [7, 0, 0]
    rotate: [{axis: [0, 0, 1], angle: -30}, {quaternion: {w: 0.8660254, x: 0, y: 0, z: -0.5}}]
    children: *model
