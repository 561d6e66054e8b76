# An articulated arm from a glTF file (scenes/models/arm.gltf), imported twice.
# The file keeps, per bone, a translation, a rotation stored [x, y, z, w] (scalar last,
# as glTF does) and a scale; quatray turns the quaternions scalar-first and composes
# the bones parent to child. Its animation "wave" drives three joints with glTF's
# three samplers: the shoulder LINEAR (slerp) between −30° and 20° about z, the elbow
# CUBICSPLINE (Hermite, zero tangents) between 40° and 100°, the wrist STEP in 45°
# ticks about its bone. The second copy is the same file turned 180° about y (it
# plays every animation of the file, which is the same one): the two mirror each other.
# Both copies share the file's three meshes: three prototypes for six boxes.
# Render:  quatray render scenes/gltf-arm.yaml --time 1
# Animate: quatray animate scenes/gltf-arm.yaml --gif out/gltf-arm.gif
# Or look at the file alone: quatray render scenes/models/arm.gltf
format: 1

output: {width: 960, height: 540, samples: 16, time: 1, label_units: output}
animation: {duration: 4, fps: 24}
check: {frames: [0, 24, 60, 90]}

camera: {position: [0, 3.4, 9.5], look_at: [0, 1.6, 0], fov: 38}
background: {top: [0.55, 0.65, 0.8], bottom: [0.93, 0.94, 0.96]}
ambient: 0.15
lights:
  - {type: directional, direction: [-0.5, -1.5, -1], intensity: 0.85}
  - {type: point, position: [3, 6, 6], intensity: 18, shadows: false}
materials:
  floor: {color: [0.85, 0.85, 0.87], color2: [0.72, 0.73, 0.77], pattern: checker, scale: 1}
  robot: {specular: 0.4, shininess: 48}

nodes:
  - {name: floor, shape: plane, material: floor, scale: 1.5}
  - {name: left, import: models/arm.gltf, animation: wave, material: robot, translate: [-1.8, 0, 0]}
  - name: right
    import: models/arm.gltf
    material: robot
    translate: [1.8, 0, 0]
    rotate: {axis: [0, 1, 0], angle: 180}

labels:
  - {text: "glTF: rotations stored [<i>x</i>, <i>y</i>, <i>z</i>, <i>w</i>], composed parent to child", at: [480, 16], align: center, size: 26, color: [0, 0, 0]}
  - {text: "shoulder LINEAR (slerp) · elbow CUBICSPLINE · wrist STEP", at: [480, 56], align: center, size: 19, color: [0.03, 0.03, 0.04]}
