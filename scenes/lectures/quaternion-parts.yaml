# Lecture: a quaternion is a scalar and a vector, Q = s + v.
#
#   Q = s + a i + b j + c k = s + v,   v = a i + b j + c k
#   ℝ = {(s, 0, 0, 0)} ⊂ ℂ = {(s, a, 0, 0)} ⊂ ℍ = {(s, a, b, c)} ⊃ ℝ³ = {(0, a, b, c)}
#
# Left, the scalar part s on a number line; right, the vector part v = a i + b j + c k
# as an arrow, i, j, k along x, y, z. In the animation Q is built up one set at a time:
# s grows (Q is a real number), then a (a complex number s + a i), then b and c (a
# quaternion), then s shrinks to 0 (a pure quaternion: a vector of ℝ³). The caption
# prints Q at the moment drawn. One unit is 1.6 scene units.
#
# Still (the whole quaternion, t = 3 s): quatray render scenes/lectures/quaternion-parts.yaml
# Animation: quatray animate scenes/lectures/quaternion-parts.yaml --gif out/quaternion-parts.gif
#
# Knobs: --set s=-0.5, --set a=0.3, --set b=1, --set c=0.2: the four numbers of Q, each
#        −1.2 to 1.2.
format: 1
include: [common/style.yaml]

params:
  s: {value: 0.8, min: -1.2, max: 1.2, step: 0.05, label: "s, the scalar part"}
  a: {value: 0.9, min: -1.2, max: 1.2, step: 0.05, label: "a (along i)"}
  b: {value: 0.6, min: -1.2, max: 1.2, step: 0.05, label: "b (along j)"}
  c: {value: 0.7, min: -1.2, max: 1.2, step: 0.05, label: "c (along k)"}

output: {width: 960, height: 540, samples: 16, time: 3}
animation: {duration: 5, fps: 12}
check: {width: 480, frames: [12, 36, 54]}

camera: {position: [2.6, 3.4, 9.5], look_at: [0.2, 0.9, 0], fov: 36}
ambient: 0.25
lights:
  - {type: directional, direction: [-0.6, -2, -1.2], intensity: 0.8, shadows: false}
  - {type: point, position: [3, 6, 5], intensity: 16, shadows: false}

shapes:
  axis: {type: arrow, length: 2.3, radius: 0.025}
  line: {type: cylinder, radius: 0.02, height: 4.2}
  tick: {type: box, size: [0.22, 0.02, 0.02]}
  bar: {type: box, size: [0.16, 1, 0.16]}
  v: {type: arrow, length: 1, radius: 0.016}   # scaled by |v|: the head grows with it

nodes:
  - {name: floor, shape: plane, material: floor, translate: [0, -2.05, 0]}

  # The scalar part: a number line (ticks at −1, 0, 1) and a bar from 0 to s.
  - name: scalar_line
    translate: [-3.2, 0, 0]
    children:
      - {shape: line, material: guide}
      - {shape: tick, material: guide, translate: [0, -1.6, 0]}
      - {shape: tick, material: axis_u}
      - {shape: tick, material: guide, translate: [0, 1.6, 0]}
      - {name: line_top, translate: [0, 2.1, 0]}
      - {name: s_bar, shape: bar, material: before, translate: [0, "=0.8*(s*smoothstep(t)*(1 - smoothstep(t - 3)))", 0], scale: [1, "=max(abs(1.6*(s*smoothstep(t)*(1 - smoothstep(t - 3)))), 0.002)", 1]}
      - {name: s_tip, translate: [0, "=1.6*(s*smoothstep(t)*(1 - smoothstep(t - 3)))", 0]}

  # The vector part, in the frame of i, j, k.
  - {name: i_axis, shape: axis, material: axis_x, rotate: {axis: [0, 0, 1], angle: -90}, children: [{name: i_tip, translate: [0, 2.3, 0]}]}
  - {name: j_axis, shape: axis, material: axis_y, children: [{name: j_tip, translate: [0, 2.3, 0]}]}
  - {name: k_axis, shape: axis, material: axis_z, rotate: {axis: [1, 0, 0], angle: 90}, children: [{name: k_tip, translate: [0, 2.3, 0]}]}
  - name: v
    shape: v
    material: after
    rotate: [{axis: [0, 0, 1], angle: "=-acosd(clamp((b*smoothstep(t - 2))/max(sqrt((a*smoothstep(t - 1))^2 + (b*smoothstep(t - 2))^2 + (c*smoothstep(t - 2))^2), 1e-9), -1, 1))"}, {axis: [0, 1, 0], angle: "=atan2d(-(c*smoothstep(t - 2)), a*smoothstep(t - 1))"}]
    scale: "=max(1.6*sqrt((a*smoothstep(t - 1))^2 + (b*smoothstep(t - 2))^2 + (c*smoothstep(t - 2))^2), 0.002)"
    children: [{name: v_tip, translate: [0, 1, 0]}]
  # The feet of v on the floor of i and k and up j: where a, b, c are read.
  - {name: v_shadow, translate: ["=1.6*(a*smoothstep(t - 1))", 0, "=1.6*(c*smoothstep(t - 2))"]}

labels:
  - {text: "<i>Q</i> = <i>s</i> + <i>a</i><b>i</b> + <i>b</i><b>j</b> + <i>c</i><b>k</b> = <i>s</i> + <b>v</b>", at: [24, 8], size: 34, color: [0, 0, 0], font: DejaVu Serif}
  - {text: "<i>Q</i> = [{s*smoothstep(t)*(1 - smoothstep(t - 3)):.2f}, {a*smoothstep(t - 1):.2f}, {b*smoothstep(t - 2):.2f}, {c*smoothstep(t - 2):.2f}]", at: [24, 58], size: 26, color: [0.03, 0.03, 0.04], font: DejaVu Serif}
  - {text: "ℝ = {{(<i>s</i>, 0, 0, 0)}} ⊂ ℂ = {{(<i>s</i>, <i>a</i>, 0, 0)}} ⊂ ℍ ⊃ ℝ<sup>3</sup> = {{(0, <i>a</i>, <i>b</i>, <i>c</i>)}}",
     at: [480, 490], align: center, size: 26, color: [0.03, 0.03, 0.04], font: DejaVu Serif}
  - {text: {en: "scalar <i>s</i>", uk: "скаляр <i>s</i>"}, anchor: line_top, offset: [0, -36], align: center, size: 24, color: [0.5, 0.2, 0.0], font: DejaVu Serif}
  - {text: "0", anchor: scalar_line, offset: [-30, -14], size: 24, color: [0.1, 0.1, 0.12], font: DejaVu Serif}
  - {text: "<i>x</i> (<b>i</b>)", anchor: i_tip, offset: [8, -16], size: 24, color: [0.45, 0.02, 0.01], font: DejaVu Serif}
  - {text: "<i>y</i> (<b>j</b>)", anchor: j_tip, offset: [10, -18], size: 24, color: [0.02, 0.25, 0.03], font: DejaVu Serif}
  - {text: "<i>z</i> (<b>k</b>)", anchor: k_tip, offset: [-70, -6], size: 24, color: [0.01, 0.06, 0.45], font: DejaVu Serif}
  - {text: {en: "vector <b>v</b>", uk: "вектор <b>v</b>"}, anchor: v_tip, offset: [12, -30], size: 24, color: [0.22, 0.03, 0.4], font: DejaVu Serif}
