# Lecture: why skinning blends joints as dual quaternions (Kavan, Collins, Žára and
# O'Sullivan 2007), the "candy wrapper".
#
# Two tubes, each skinned to a chain base → waist → tip; the waist turns about the
# tube's own axis, 0 → 180° in two seconds. Halfway along the blend region a vertex is
# half the base's and half the waist's. Linear blending averages the two positions:
# for a turn θ a point at radius r lands at r · |cos(θ/2)| from the axis, so at 180°
# the waist collapses to a point. Dual quaternions blend the two rigid motions into
# one, a turn by θ/2, and every radius stays r.
#
# The captions print both waists' radii live: linear r · |cos(θ/2)|, dual quaternion r.
# A test measures the posed tubes at many moments against these formulas
# (tests/unit/test_skin.cpp), so the numbers drawn are the meshes' own.
#
# Still:     quatray render scenes/lectures/candy-wrapper.yaml      (θ = 180°; --lang uk)
# Animation: quatray animate scenes/lectures/candy-wrapper.yaml --gif out/candy-wrapper.gif
#
# Knobs: --set turn=120 (the waist's final turn, 0 to 180 degrees) and --set radius=0.3.
format: 1
include: [common/style.yaml]

params:
  turn: {value: 180, min: 0, max: 180, step: 1, label: "final turn θ (degrees)"}
  radius: {value: 0.5, min: 0.2, max: 0.8, step: 0.05, label: "tube radius r"}

output: {width: 960, height: 540, samples: 16, time: 2}
animation: {duration: 2.5, fps: 12}
check: {width: 480, frames: [0, 12, 24]}

camera: {position: [0, 0.6, 11], look_at: [0, 0, 0], fov: 40}
ambient: 0.15
lights:
  - {type: directional, direction: [-1, -1.5, -2], intensity: 0.9}
materials:
  stripes: {color: [0.9, 0.45, 0.2], color2: [0.95, 0.92, 0.85], pattern: stripes, scale: 2.5,
            specular: 0.3}
shapes:
  # Bands along the height give the skin vertices to twist.
  tube: {type: cylinder, radius: "=radius", height: 4, segments: [96, 80]}
  triad: {type: axes, length: 0.8, radius: 0.025}
nodes:
  - name: linear
    translate: [-2.8, 0, 0]
    children:
      - {name: linear_base, translate: [0, -2, 0]}
      - name: linear_waist
        # θ(t) = turn · min(t / 2, 1): the still (t = 2) shows the whole turn.
        rotate: {axis: [0, 1, 0], angle: "=turn * min(t / 2, 1)"}
        children: [{name: linear_tip, translate: [0, 2, 0]}]
      - name: linear_tube
        shape: tube
        material: stripes
        skin: {joints: [linear_base, linear_waist, linear_tip], method: linear, blend: 1}
  - name: dual
    translate: [2.8, 0, 0]
    children:
      - {name: dual_base, translate: [0, -2, 0]}
      - name: dual_waist
        rotate: {axis: [0, 1, 0], angle: "=turn * min(t / 2, 1)"}
        children: [{name: dual_tip, translate: [0, 2, 0]}]
      - name: dual_tube
        shape: tube
        material: stripes
        skin: {joints: [dual_base, dual_waist, dual_tip], method: dual_quaternion, blend: 1}
  # The world's axes: each tube's axis is y.
  - name: world
    shape: triad
    translate: [0, -2, 0]
    children:
      - {name: world_x, translate: [0.8, 0, 0]}
      - {name: world_y, translate: [0, 0.8, 0]}
      - {name: world_z, translate: [0, 0, 0.8]}

labels:
  - {text: {en: "<b>linear blend</b>\nwaist radius {radius * abs(cosd(turn * min(t / 2, 1) / 2)):.3f}",
            uk: "<b>лінійне змішування</b>\nрадіус талії {radius * abs(cosd(turn * min(t / 2, 1) / 2)):.3f}"},
     anchor: linear, offset: [0, -215], size: 24, align: center, color: [0.03, 0.03, 0.04]}
  - {text: {en: "<b>dual quaternion</b>\nwaist radius {radius:.3f}",
            uk: "<b>дуальні кватерніони</b>\nрадіус талії {radius:.3f}"},
     anchor: dual, offset: [0, -215], size: 24, align: center, color: [0.03, 0.03, 0.04]}
  - {text: {en: "the waist turned θ = {turn * min(t / 2, 1):.0f}° about the tube's axis",
            uk: "талія повернулася на θ = {turn * min(t / 2, 1):.0f}° навколо осі труби"},
     at: [480, 496], size: 24, align: center, color: [0.03, 0.03, 0.04]}
  - {text: "<i>x</i>", anchor: world_x, offset: [6, -16], size: 24, color: [0.45, 0.02, 0.01]}
  - {text: "<i>y</i>", anchor: world_y, offset: [8, -20], size: 24, color: [0.02, 0.25, 0.03]}
  - {text: "<i>z</i>", anchor: world_z, offset: [6, -4], size: 24, color: [0.01, 0.06, 0.45]}
