# The honest half of the lesson: the same two skins as skin-twist.yaml, linear blend
# beside dual quaternion, but the waist bends 90° (an elbow, each tube outwards) instead of
# twisting. A bend's two rotations are far apart only in the bend itself, and the
# blend of positions and the blend of rotations come out alike: linear blending loses a
# little volume inside the elbow, dual quaternions bulge a little outside it.
format: 1
output: {width: 960, height: 540, samples: 16, time: 2, label_units: output}
animation: {duration: 2, fps: 24}
check: {frames: [0, 24, 48]}
camera: {position: [0, 0.6, 11], look_at: [0, -0.5, 0], fov: 40}
background: {top: [0.6, 0.7, 0.85], bottom: [0.92, 0.93, 0.95]}
ambient: 0.15
lights:
  - {type: directional, direction: [-1, -1.5, -2], intensity: 0.9}
materials:
  stripes: {color: [0.9, 0.45, 0.2], color2: [0.95, 0.92, 0.85], pattern: stripes, scale: 2.5,
            specular: 0.3}
shapes:
  # Bands along the height give the skin vertices to bend.
  tube: {type: cylinder, radius: 0.5, height: 4, segments: [96, 80]}
nodes:
  - name: linear
    translate: [-2, 0, 0]
    children:
      - {name: linear_base, translate: [0, -2, 0]}
      - name: linear_waist
        animate: {spin: {axis: [0, 0, 1], speed: 45}}
        children: [{name: linear_tip, translate: [0, 2, 0]}]
      - name: linear_tube
        shape: tube
        material: stripes
        skin: {joints: [linear_base, linear_waist, linear_tip], method: linear, blend: 0.5}
  - name: dual
    translate: [2, 0, 0]
    children:
      - {name: dual_base, translate: [0, -2, 0]}
      - name: dual_waist
        animate: {spin: {axis: [0, 0, -1], speed: 45}}
        children: [{name: dual_tip, translate: [0, 2, 0]}]
      - name: dual_tube
        shape: tube
        material: stripes
        skin: {joints: [dual_base, dual_waist, dual_tip], method: dual_quaternion, blend: 0.5}
labels:
  - {text: "linear blend", anchor: linear, offset: [0, -200], size: 26, align: center,
     color: [0.1, 0.1, 0.15]}
  - {text: "dual quaternion", anchor: dual, offset: [0, -200], size: 26, align: center,
     color: [0.1, 0.1, 0.15]}
