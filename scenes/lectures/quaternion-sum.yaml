# Lecture: adding quaternions and multiplying them by a number, part by part.
#
#   Q1 + Q2 = (s1 + s2) + (v1 + v2),     λ Q1 = λ s1 + λ v1
#
# Left, the scalar parts on a number line: s1 (orange), then s2 (gold) stacked on it,
# and beside them λ s1 (grey). Right, the vector parts: v1 (orange), v2 (gold) moved to
# v1's tip, their sum v1 + v2 (violet), and λ v1 (grey, along v1). In the animation v2
# slides onto v1's tip (0.5 to 1.5 s), then λ grows from 1 (2 to 3 s); the captions print
# every quaternion at the moment drawn. One unit is 1.4 scene units.
#
# Still:     quatray render scenes/lectures/quaternion-sum.yaml
# Animation: quatray animate scenes/lectures/quaternion-sum.yaml --gif out/quaternion-sum.gif
#
# Knobs: --set s1=0.5 --set a1=0.8 --set b1=0.2 --set c1=0.3, the same for Q2
#        (s2, a2, b2, c2), each −1 to 1; --set lam=-0.5 (λ, −2 to 2).
format: 1
include: [common/style.yaml]

params:
  s1: {value: 0.6, min: -1, max: 1, step: 0.05, label: "s1"}
  a1: {value: 0.9, min: -1, max: 1, step: 0.05, label: "a1 (i)"}
  b1: {value: 0.45, min: -1, max: 1, step: 0.05, label: "b1 (j)"}
  c1: {value: -0.3, min: -1, max: 1, step: 0.05, label: "c1 (k)"}
  s2: {value: 0.4, min: -1, max: 1, step: 0.05, label: "s2"}
  a2: {value: -0.5, min: -1, max: 1, step: 0.05, label: "a2 (i)"}
  b2: {value: 0.7, min: -1, max: 1, step: 0.05, label: "b2 (j)"}
  c2: {value: 0.2, min: -1, max: 1, step: 0.05, label: "c2 (k)"}
  lam: {value: 1.5, min: -2, max: 2, step: 0.05, label: "λ"}

output: {width: 960, height: 540, samples: 16, time: 3.5}
animation: {duration: 4, fps: 12}
check: {width: 480, frames: [12, 30, 42]}

camera: {position: [2.2, 3.3, 9.8], look_at: [0.3, 1.15, 0], fov: 37}
ambient: 0.25
lights:
  - {type: directional, direction: [-0.6, -2, -1.2], intensity: 0.8, shadows: false}
  - {type: point, position: [3, 6, 5], intensity: 16, shadows: false}

shapes:
  axis: {type: arrow, length: 2.4, radius: 0.02}
  line: {type: cylinder, radius: 0.02, height: 5.6}
  tick: {type: box, size: [0.5, 0.02, 0.02]}
  bar: {type: box, size: [0.14, 1, 0.14]}
  v: {type: arrow, length: 1, radius: 0.018}
  ghost_v: {type: arrow, length: 1, radius: 0.007}   # inside v1 where they overlap (equal radii would z-fight)

nodes:
  - {name: floor, shape: plane, material: floor, translate: [0, -2.1, 0]}
  - name: scalars
    translate: [-3.6, 0, 0]
    children:
      - {shape: line, material: guide}
      - {name: zero_tick, shape: tick, material: axis_u}
      - {shape: tick, material: guide, translate: [0, 1.4, 0]}
      - {shape: tick, material: guide, translate: [0, -1.4, 0]}
      - {name: s1_bar, shape: bar, material: before, translate: [-0.1, "=1.4*((0) + (s1))/2", 0], scale: [1, "=max(abs(1.4*((s1) - (0))), 0.002)", 1]}
      - {name: s2_bar, shape: bar, material: inverse, translate: [-0.1, "=1.4*((s1) + (s1 + s2))/2", 0], scale: [1, "=max(abs(1.4*((s1 + s2) - (s1))), 0.002)", 1]}
      - {name: lam_bar, shape: bar, material: ghost, translate: [0.15, "=1.4*((0) + (lerp(1, lam, smoothstep(t - 2))*s1))/2", 0], scale: [1, "=max(abs(1.4*((lerp(1, lam, smoothstep(t - 2))*s1) - (0))), 0.002)", 1]}
      - {name: sum_tip, translate: [-0.1, "=1.4*(s1 + s2)", 0]}
      - {name: lam_tip, translate: [0.15, "=1.4*lerp(1, lam, smoothstep(t - 2))*s1", 0]}
  - {name: i_axis, shape: axis, material: axis_x, rotate: {axis: [0, 0, 1], angle: -90}, children: [{name: i_tip, translate: [0, 2.4, 0]}]}
  - {name: j_axis, shape: axis, material: axis_y, children: [{name: j_tip, translate: [0, 2.4, 0]}]}
  - {name: k_axis, shape: axis, material: axis_z, rotate: {axis: [1, 0, 0], angle: 90}, children: [{name: k_tip, translate: [0, 2.4, 0]}]}
  - name: v1
    shape: v
    material: before
    rotate: [{axis: [0, 0, 1], angle: "=-acosd(clamp((b1)/max(sqrt((a1)^2 + (b1)^2 + (c1)^2), 1e-9), -1, 1))"}, {axis: [0, 1, 0], angle: "=atan2d(-(c1), a1)"}]
    scale: "=max(1.4*sqrt((a1)^2 + (b1)^2 + (c1)^2), 0.002)"
    children: [{name: v1_tip, translate: [0, 1, 0]}]
  - name: v2
    shape: v
    material: inverse
    translate: ["=1.4*a1*smoothstep(t - 0.5)", "=1.4*b1*smoothstep(t - 0.5)", "=1.4*c1*smoothstep(t - 0.5)"]
    rotate: [{axis: [0, 0, 1], angle: "=-acosd(clamp((b2)/max(sqrt((a2)^2 + (b2)^2 + (c2)^2), 1e-9), -1, 1))"}, {axis: [0, 1, 0], angle: "=atan2d(-(c2), a2)"}]
    scale: "=max(1.4*sqrt((a2)^2 + (b2)^2 + (c2)^2), 0.002)"
    children: [{name: v2_tip, translate: [0, 1, 0]}]
  - name: v_sum
    shape: v
    material: after
    rotate: [{axis: [0, 0, 1], angle: "=-acosd(clamp(((b1 + b2)*smoothstep(t - 0.5))/max(sqrt(((a1 + a2)*smoothstep(t - 0.5))^2 + ((b1 + b2)*smoothstep(t - 0.5))^2 + ((c1 + c2)*smoothstep(t - 0.5))^2), 1e-9), -1, 1))"}, {axis: [0, 1, 0], angle: "=atan2d(-((c1 + c2)*smoothstep(t - 0.5)), (a1 + a2)*smoothstep(t - 0.5))"}]
    scale: "=max(1.4*sqrt(((a1 + a2)*smoothstep(t - 0.5))^2 + ((b1 + b2)*smoothstep(t - 0.5))^2 + ((c1 + c2)*smoothstep(t - 0.5))^2), 0.002)"
    children: [{name: v_sum_tip, translate: [0, 1, 0]}]
  - name: lam_v1
    shape: ghost_v
    material: ghost
    rotate: [{axis: [0, 0, 1], angle: "=-acosd(clamp((lerp(1, lam, smoothstep(t - 2))*b1)/max(sqrt((lerp(1, lam, smoothstep(t - 2))*a1)^2 + (lerp(1, lam, smoothstep(t - 2))*b1)^2 + (lerp(1, lam, smoothstep(t - 2))*c1)^2), 1e-9), -1, 1))"}, {axis: [0, 1, 0], angle: "=atan2d(-(lerp(1, lam, smoothstep(t - 2))*c1), lerp(1, lam, smoothstep(t - 2))*a1)"}]
    scale: "=max(1.4*sqrt((lerp(1, lam, smoothstep(t - 2))*a1)^2 + (lerp(1, lam, smoothstep(t - 2))*b1)^2 + (lerp(1, lam, smoothstep(t - 2))*c1)^2), 0.002)"
    children: [{name: lam_v1_tip, translate: [0, 1, 0]}]

labels:
  - {text: "<i>Q</i><sub>1</sub> + <i>Q</i><sub>2</sub> = (<i>s</i><sub>1</sub> + <i>s</i><sub>2</sub>) + (<b>v</b><sub>1</sub> + <b>v</b><sub>2</sub>),   λ<i>Q</i><sub>1</sub> = λ<i>s</i><sub>1</sub> + λ<b>v</b><sub>1</sub>",
     at: [24, 8], size: 30, color: [0, 0, 0], font: DejaVu Serif}
  - {text: "<i>Q</i><sub>1</sub> = [{s1:.2f}, {a1:.2f}, {b1:.2f}, {c1:.2f}],  <i>Q</i><sub>2</sub> = [{s2:.2f}, {a2:.2f}, {b2:.2f}, {c2:.2f}]\n<i>Q</i><sub>1</sub> + <i>Q</i><sub>2</sub> = [{s1 + s2:.2f}, {a1 + a2:.2f}, {b1 + b2:.2f}, {c1 + c2:.2f}]\nλ = {lerp(1, lam, smoothstep(t - 2)):.2f}:  λ<i>Q</i><sub>1</sub> = [{lerp(1, lam, smoothstep(t - 2))*s1:.2f}, {lerp(1, lam, smoothstep(t - 2))*a1:.2f}, {lerp(1, lam, smoothstep(t - 2))*b1:.2f}, {lerp(1, lam, smoothstep(t - 2))*c1:.2f}]",
     at: [24, 52], size: 24, color: [0.03, 0.03, 0.04], font: DejaVu Serif}
  - {text: {en: "part by part: scalars to scalars, vectors to vectors", uk: "по частинах: скаляри до скалярів, вектори до векторів"},
     at: [480, 490], align: center, size: 26, color: [0.03, 0.03, 0.04], font: DejaVu Serif}
  - {text: "<i>s</i><sub>1</sub> + <i>s</i><sub>2</sub>", anchor: sum_tip, offset: [-96, -16], size: 24, color: [0.3, 0.2, 0.0], font: DejaVu Serif}
  - {text: "λ<i>s</i><sub>1</sub>", anchor: lam_tip, offset: [16, -16], size: 24, color: [0.15, 0.15, 0.17], font: DejaVu Serif}
  - {text: "0", anchor: zero_tick, offset: [-40, -14], size: 24, color: [0.1, 0.1, 0.12], font: DejaVu Serif}
  - {text: "<i>x</i> (<b>i</b>)", anchor: i_tip, offset: [8, -16], size: 24, color: [0.45, 0.02, 0.01], font: DejaVu Serif}
  - {text: "<i>y</i> (<b>j</b>)", anchor: j_tip, offset: [10, -18], size: 24, color: [0.02, 0.25, 0.03], font: DejaVu Serif}
  - {text: "<i>z</i> (<b>k</b>)", anchor: k_tip, offset: [-70, -6], size: 24, color: [0.01, 0.06, 0.45], font: DejaVu Serif}
  - {text: "<b>v</b><sub>1</sub>", anchor: v1_tip, offset: [6, 4], size: 26, color: [0.5, 0.2, 0.0], font: DejaVu Serif}
  - {text: "<b>v</b><sub>2</sub>", anchor: v2_tip, offset: [10, -20], size: 26, color: [0.3, 0.2, 0.0], font: DejaVu Serif}
  - {text: "<b>v</b><sub>1</sub> + <b>v</b><sub>2</sub>", anchor: v_sum_tip, offset: [-110, -26], size: 26, color: [0.22, 0.03, 0.4], font: DejaVu Serif}
  - {text: "λ<b>v</b><sub>1</sub>", anchor: lam_v1_tip, offset: [10, -10], size: 26, color: [0.15, 0.15, 0.17], font: DejaVu Serif}
