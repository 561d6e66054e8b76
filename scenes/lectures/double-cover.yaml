# Lecture: the double cover. q and −q are the same rotation, but not the same path.
#
# q = cos 45° + k sin 45° = [0.707, 0, 0, 0.707] turns by 90° about z; so does
# −q = [−0.707, 0, 0, −0.707] (= cos 135° − k sin 135°: 270° about −z). Unit
# quaternions cover each rotation twice.
#
# Both dials are keyed from no rotation to −q. Interpolating the quaternions as
# written (right, shorter_arc: false) goes from 1 towards −q: the long way, 270°
# clockwise. The shorter-arc rule (left, quatray's default for slerp, nlerp and
# squad) notices that q is nearer to 1 than −q (dot product > 0) and goes there
# instead: 90° counter-clockwise. They end in the same orientation.
# The beads mark each path; the small dials on the far left are q and −q at rest.
# Below, q is written as cos(θ/2) + k sin(θ/2) with θ = 90° the turn it makes.
#
# Still (t = 1.5 s, half-way): quatray render scenes/lectures/double-cover.yaml
# Animation: quatray animate scenes/lectures/double-cover.yaml --gif out/double-cover.gif
#
# Knobs: --set theta=150 (the turn θ of q about z, 0 to 175 degrees: the shorter arc
#        turns θ counter-clockwise, −q as written 360° − θ clockwise; from 180° on
#        −q is itself the nearer one and the two paths would be the same).
format: 1
include: [common/style.yaml]

params:
  theta: {value: 90, min: 5, max: 175, step: 5, label: "θ: the turn of q (degrees)"}

output: {width: 960, height: 540, samples: 16, time: 1.5}
animation: {duration: 3.5, fps: 12}
check: {width: 480, frames: [0, 18, 41]}

camera: {position: [0, 0, 10], look_at: [0, 0, 0], projection: orthographic, height: 8}
background: {top: [0.97, 0.97, 0.99], bottom: [0.85, 0.88, 0.92]}
ambient: 0.3
lights:
  - {type: directional, direction: [-0.4, -0.6, -1], intensity: 0.8, shadows: false}

materials:
  face: {color: [0.95, 0.95, 0.93], specular: 0.2}
  rim: {color: [0.3, 0.32, 0.36], specular: 0.4}
  pointer: {color: [0.15, 0.15, 0.2], specular: 0.4}

shapes:
  face: {type: cylinder, radius: 1.3, height: 0.06}
  rim: {type: torus, major: 1.3, minor: 0.04}
  pointer: {type: arrow, length: 1.15, radius: 0.06}
  bead: {type: sphere, radius: 0.07}
  mark: {type: sphere, radius: 0.1}
  triad: {type: axes, length: 0.7, radius: 0.03}

nodes:
  # A dial: a face towards the camera (+z), a rim, and a pointer along +x that the
  # rotation turns about z.
  - name: at_rest_q
    translate: [-4.9, 1.55, 0]
    scale: 0.55
    rotate: {quaternion: ["=cosd(theta/2)", 0, 0, "=sind(theta/2)"]}     # q
    children: &pointer [{shape: pointer, material: pointer, rotate: {axis: [0, 0, 1], angle: -90}, translate: [0, 0, 0.08]}]
  - name: at_rest_minus_q
    translate: [-4.9, -1.45, 0]
    scale: 0.55
    rotate: {quaternion: ["=-cosd(theta/2)", 0, 0, "=-sind(theta/2)"]}   # −q: the same pointer
    children: *pointer
  - {name: face_q, shape: face, material: face, translate: [-4.9, 1.55, -0.05], scale: 0.55, rotate: {axis: [1, 0, 0], angle: 90}}
  - {name: face_minus_q, shape: face, material: face, translate: [-4.9, -1.45, -0.05], scale: 0.55, rotate: {axis: [1, 0, 0], angle: 90}}

  - name: short_dial
    translate: [-1.3, -0.25, 0]
    children:
      - {shape: face, material: face, translate: [0, 0, -0.05], rotate: {axis: [1, 0, 0], angle: 90}}
      - {shape: rim, material: rim, rotate: {axis: [1, 0, 0], angle: 90}}
      - name: short_turn
        animate:
          keys:
            - {time: 0, rotate: {quaternion: [1, 0, 0, 0]}}
            - {time: 3, rotate: {quaternion: ["=-cosd(theta/2)", 0, 0, "=-sind(theta/2)"]}}   # −q
          ease: smooth                         # shorter_arc: true, the default
        children: *pointer
      - name: short_path                       # 0° to θ, counter-clockwise, a bead every θ/6
        material: after
        children:
          - {rotate: {axis: [0, 0, 1], angle: "=theta*1/6"}, children: [{shape: bead, translate: [1.5, 0, 0]}]}
          - {rotate: {axis: [0, 0, 1], angle: "=theta*2/6"}, children: [{shape: bead, translate: [1.5, 0, 0]}]}
          - {rotate: {axis: [0, 0, 1], angle: "=theta*3/6"}, children: [{shape: bead, translate: [1.5, 0, 0]}]}
          - {rotate: {axis: [0, 0, 1], angle: "=theta*4/6"}, children: [{shape: bead, translate: [1.5, 0, 0]}]}
          - {rotate: {axis: [0, 0, 1], angle: "=theta*5/6"}, children: [{shape: bead, translate: [1.5, 0, 0]}]}
      - {name: short_start, shape: mark, material: before, translate: [1.5, 0, 0]}        # where both start (0°)
      - {name: short_end, shape: mark, material: pointer, translate: ["=1.5*cosd(theta)", "=1.5*sind(theta)", 0]}   # where both end (θ)
      - {name: short_caption, translate: [0, -1.75, 0]}

  - name: long_dial
    translate: [3.9, -0.25, 0]
    children:
      - {shape: face, material: face, translate: [0, 0, -0.05], rotate: {axis: [1, 0, 0], angle: 90}}
      - {shape: rim, material: rim, rotate: {axis: [1, 0, 0], angle: 90}}
      - name: long_turn
        animate:
          keys:
            - {time: 0, rotate: {quaternion: [1, 0, 0, 0]}}
            - {time: 3, rotate: {quaternion: ["=-cosd(theta/2)", 0, 0, "=-sind(theta/2)"]}}   # −q
          ease: smooth
          shorter_arc: false                   # interpolate 1 → −q as written
        children: *pointer
      - name: long_path                        # 0° to −(360° − θ), clockwise, a bead every (360° − θ)/18
        material: ghost
        children:
          - {rotate: {axis: [0, 0, 1], angle: "=-(360 - theta)*1/18"}, children: [{shape: bead, translate: [1.5, 0, 0]}]}
          - {rotate: {axis: [0, 0, 1], angle: "=-(360 - theta)*2/18"}, children: [{shape: bead, translate: [1.5, 0, 0]}]}
          - {rotate: {axis: [0, 0, 1], angle: "=-(360 - theta)*3/18"}, children: [{shape: bead, translate: [1.5, 0, 0]}]}
          - {rotate: {axis: [0, 0, 1], angle: "=-(360 - theta)*4/18"}, children: [{shape: bead, translate: [1.5, 0, 0]}]}
          - {rotate: {axis: [0, 0, 1], angle: "=-(360 - theta)*5/18"}, children: [{shape: bead, translate: [1.5, 0, 0]}]}
          - {rotate: {axis: [0, 0, 1], angle: "=-(360 - theta)*6/18"}, children: [{shape: bead, translate: [1.5, 0, 0]}]}
          - {rotate: {axis: [0, 0, 1], angle: "=-(360 - theta)*7/18"}, children: [{shape: bead, translate: [1.5, 0, 0]}]}
          - {rotate: {axis: [0, 0, 1], angle: "=-(360 - theta)*8/18"}, children: [{shape: bead, translate: [1.5, 0, 0]}]}
          - {rotate: {axis: [0, 0, 1], angle: "=-(360 - theta)*9/18"}, children: [{shape: bead, translate: [1.5, 0, 0]}]}
          - {rotate: {axis: [0, 0, 1], angle: "=-(360 - theta)*10/18"}, children: [{shape: bead, translate: [1.5, 0, 0]}]}
          - {rotate: {axis: [0, 0, 1], angle: "=-(360 - theta)*11/18"}, children: [{shape: bead, translate: [1.5, 0, 0]}]}
          - {rotate: {axis: [0, 0, 1], angle: "=-(360 - theta)*12/18"}, children: [{shape: bead, translate: [1.5, 0, 0]}]}
          - {rotate: {axis: [0, 0, 1], angle: "=-(360 - theta)*13/18"}, children: [{shape: bead, translate: [1.5, 0, 0]}]}
          - {rotate: {axis: [0, 0, 1], angle: "=-(360 - theta)*14/18"}, children: [{shape: bead, translate: [1.5, 0, 0]}]}
          - {rotate: {axis: [0, 0, 1], angle: "=-(360 - theta)*15/18"}, children: [{shape: bead, translate: [1.5, 0, 0]}]}
          - {rotate: {axis: [0, 0, 1], angle: "=-(360 - theta)*16/18"}, children: [{shape: bead, translate: [1.5, 0, 0]}]}
          - {rotate: {axis: [0, 0, 1], angle: "=-(360 - theta)*17/18"}, children: [{shape: bead, translate: [1.5, 0, 0]}]}
      - {name: long_start, shape: mark, material: before, translate: [1.5, 0, 0]}        # where both start (0°)
      - {name: long_end, shape: mark, material: pointer, translate: ["=1.5*cosd(theta)", "=1.5*sind(theta)", 0]}   # where both end (θ)
      - {name: long_caption, translate: [0, -1.75, 0]}

  # The axes: z points out of the picture, the dials turn about it.
  - name: world
    shape: triad
    translate: [5.6, 1.7, 0]
    children:
      - {name: world_x, translate: [0.7, 0, 0]}
      - {name: world_y, translate: [0, 0.7, 0]}
      - {name: world_z, translate: [0, 0, 0.7]}

labels:
  - {text: {en: "<i>q</i> and −<i>q</i>: one rotation, two quaternions, two paths", uk: "<i>q</i> і −<i>q</i>: один поворот, два кватерніони, два шляхи"}, at: [480, 10], align: center, size: 30, color: [0, 0, 0]}
  - {text: "<i>q</i> =\n[{cosd(theta/2):.3f}, 0, 0, {sind(theta/2):.3f}]", at: [150, 66], align: center, size: 24, color: [0, 0, 0], font: DejaVu Serif}
  - {text: "−<i>q</i> =\n[−{cosd(theta/2):.3f}, 0, 0, −{sind(theta/2):.3f}]", at: [150, 262], align: center, size: 24, color: [0, 0, 0], font: DejaVu Serif}
  - {text: {en: "same\norientation", uk: "та сама\nорієнтація"}, at: [150, 200], align: center, size: 24, color: [0.1, 0.1, 0.12]}
  - {text: {en: "1 → −<i>q</i>, shorter arc (via <i>q</i>)\n{theta:.0f}° counter-clockwise", uk: "1 → −<i>q</i>, коротша дуга\n(через <i>q</i>): {theta:.0f}°\nпроти годинникової"}, anchor: short_caption, align: center, size: 24, color: [0.22, 0.03, 0.4]}
  - {text: {en: "1 → −<i>q</i> as written:\n{360 - theta:.0f}° clockwise,\nthe long way", uk: "1 → −<i>q</i> як записано:\n{360 - theta:.0f}° за годинниковою,\nдовгий шлях"}, anchor: long_caption, align: center, size: 24, color: [0.15, 0.15, 0.17]}
  - {text: "<i>x</i>", anchor: world_x, offset: [4, -14], size: 24, color: [0.45, 0.02, 0.01]}
  - {text: "<i>y</i>", anchor: world_y, offset: [8, -12], size: 24, color: [0.02, 0.25, 0.03]}
  - {text: "<i>z</i>", anchor: world_z, offset: [-22, -4], size: 24, color: [0.01, 0.06, 0.45]}
