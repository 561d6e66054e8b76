# Rotations do not commute. Left: A then B (q_B q_A). Right: B then A (q_A q_B).
# A = 90° about X, B = 90° about Y, both about the fixed world axes.
# The object's axes (red +X, green +Y, blue +Z) end up where q v q^-1 says:
#   left,  A then B: green -> +X (right), red -> -Z (away), blue -> -Y (down)
#   right, B then A: green -> +Z (toward the camera), red -> +Y (up), blue -> +X
format: 1
output: {width: 960, height: 480, samples: 16}
camera: {position: [4, 4, 12], look_at: [0, 0.2, 0], fov: 34}
background: {top: [0.96, 0.96, 0.98], bottom: [0.82, 0.85, 0.9]}
ambient: 0.15
lights:
  - {type: directional, direction: [-1, -2, -1.5]}
materials:
  body: {color: [0.9, 0.9, 0.88], color2: [0.85, 0.3, 0.2], pattern: checker, scale: 1.5, specular: 0.3}
  floor: {color: [0.8, 0.8, 0.82], color2: [0.65, 0.67, 0.72], pattern: checker, scale: 0.5}
shapes:
  body: {type: box, size: [1.2, 1.6, 0.8]}
nodes:
  - {name: floor, shape: plane, material: floor, translate: [0, -1.6, 0], scale: 3}
  - name: a_then_b
    translate: [-2.4, 0, 0]
    rotate: [{axis: [1, 0, 0], angle: 90}, {axis: [0, 1, 0], angle: 90}]
    children: &object
      - {shape: body, material: body}
      - {shape: axes, scale: 1.5}
  - name: b_then_a
    translate: [2.4, 0, 0]
    rotate: [{axis: [0, 1, 0], angle: 90}, {axis: [1, 0, 0], angle: 90}]
    children: *object
