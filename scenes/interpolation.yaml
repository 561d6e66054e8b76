# The same object, the same keys, five ways of interpolating between them.
# Left to right: slerp (red), squad (orange), nlerp (yellow), euler (green),
# matrix (blue). Keys: at 0 s no rotation, at 2 s euler [150, 0, 90], at 4 s back.
# - slerp: the shortest arc at constant angular speed.
# - squad: smooth through the middle key (no jolt in angular velocity).
# - nlerp: the same path as slerp, but faster in the middle, slower at the ends.
# - euler: the three written angles lerped one by one: a different, wobbly path.
# - matrix: the entries lerped and not re-orthonormalised: the object shrinks and
#   shears on the way (around 1 s it is visibly flattened).
# quatray animate scenes/interpolation.yaml --gif out/interpolation.gif --width 480 --height 200
format: 1
output: {width: 960, height: 400, samples: 16}
check: {frames: [0, 24, 36, 72]}   # the moments `quatray check` compares with tests/golden
animation: {duration: 4, fps: 24}
camera: {position: [0, 2.5, 12.5], look_at: [0, -0.2, 0], fov: 38}
background: {top: [0.95, 0.95, 0.97], bottom: [0.8, 0.83, 0.88]}
ambient: 0.18
lights:
  - {type: directional, direction: [-0.6, -1, -1.2], intensity: 0.9}
materials:
  slerp:  {color: [0.85, 0.2, 0.15], color2: [0.95, 0.95, 0.95], pattern: checker, scale: 2, specular: 0.3}
  squad:  {color: [0.95, 0.55, 0.1], color2: [0.95, 0.95, 0.95], pattern: checker, scale: 2, specular: 0.3}
  nlerp:  {color: [0.9, 0.8, 0.15], color2: [0.95, 0.95, 0.95], pattern: checker, scale: 2, specular: 0.3}
  euler:  {color: [0.2, 0.65, 0.25], color2: [0.95, 0.95, 0.95], pattern: checker, scale: 2, specular: 0.3}
  matrix: {color: [0.2, 0.4, 0.85], color2: [0.95, 0.95, 0.95], pattern: checker, scale: 2, specular: 0.3}
  floor:  {color: [0.85, 0.86, 0.9], color2: [0.75, 0.77, 0.82], pattern: checker, scale: 0.5}
shapes:
  body: {type: box, size: [1.0, 1.6, 0.5]}
  floor: {type: plane, size: [30, 10]}
nodes:
  - {name: floor, shape: floor, material: floor, translate: [0, -1.8, 0]}
  - name: slerp
    translate: [-6, 0, 0]
    material: slerp
    animate: &keys
      interpolation: slerp
      keys:
        - {time: 0, rotate: {euler: [0, 0, 0]}}
        - {time: 2, rotate: {euler: [150, 0, 90]}}
        - {time: 4, rotate: {euler: [0, 0, 0]}}
    children: &object
      - {shape: body}
      - {shape: axes, scale: 1.1}
  - name: squad
    translate: [-3, 0, 0]
    material: squad
    animate:
      interpolation: squad
      keys: [{time: 0, rotate: {euler: [0, 0, 0]}}, {time: 2, rotate: {euler: [150, 0, 90]}}, {time: 4, rotate: {euler: [0, 0, 0]}}]
    children: *object
  - name: nlerp
    translate: [0, 0, 0]
    material: nlerp
    animate:
      interpolation: nlerp
      keys: [{time: 0, rotate: {euler: [0, 0, 0]}}, {time: 2, rotate: {euler: [150, 0, 90]}}, {time: 4, rotate: {euler: [0, 0, 0]}}]
    children: *object
  - name: euler
    translate: [3, 0, 0]
    material: euler
    animate:
      interpolation: euler
      keys: [{time: 0, rotate: {euler: [0, 0, 0]}}, {time: 2, rotate: {euler: [150, 0, 90]}}, {time: 4, rotate: {euler: [0, 0, 0]}}]
    children: *object
  - name: matrix
    translate: [6, 0, 0]
    material: matrix
    animate:
      interpolation: matrix
      keys: [{time: 0, rotate: {euler: [0, 0, 0]}}, {time: 2, rotate: {euler: [150, 0, 90]}}, {time: 4, rotate: {euler: [0, 0, 0]}}]
    children: *object
