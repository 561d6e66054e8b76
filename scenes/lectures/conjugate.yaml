# Lecture: conjugate, norm and inverse, and why the sandwich uses q⁻¹.
#
#   q = s + v,   q̄ = s − v,   q q̄ = s² + a² + b² + c² = |q|²,   q⁻¹ = q̄ / |q|²
#
# For any q ≠ 0, q V q̄ = |q|² (q̂ V q̂⁻¹), q̂ = q / |q|: a non-unit q turns V and also
# stretches it by |q|² (grey). q V q⁻¹ = q V q̄ / |q|² divides the stretch out: the same
# turn, |V| kept (violet). Only the direction of q matters for the turn.
# Black: q's vector part v; gold: q̄'s, −v. In the animation q grows from 1 to
# s + a i + b j + c k: the grey arrow stretches as |q|² grows, the violet one only turns.
#
# Still:     quatray render scenes/lectures/conjugate.yaml
# Animation: quatray animate scenes/lectures/conjugate.yaml --gif out/conjugate.gif
#
# Knobs: --set s=0.5 --set a=0 --set b=1.2 --set c=0.3: the quaternion q (each −1.5 to 1.5,
#        not all 0); --set vx=1 --set vy=0.3 --set vz=0: the vector V.
format: 1
include: [common/style.yaml]

params:
  s: {value: 0.9, min: -1.5, max: 1.5, step: 0.05, label: "s of q"}
  a: {value: 0, min: -1.5, max: 1.5, step: 0.05, label: "a of q (i)"}
  b: {value: 0, min: -1.5, max: 1.5, step: 0.05, label: "b of q (j)"}
  c: {value: 0.9, min: -1.5, max: 1.5, step: 0.05, label: "c of q (k)"}
  vx: {value: 1.2, min: -2, max: 2, step: 0.05, label: "V, x"}
  vy: {value: 0.5, min: -2, max: 2, step: 0.05, label: "V, y"}
  vz: {value: 0, min: -2, max: 2, step: 0.05, label: "V, z"}

output: {width: 960, height: 540, samples: 16, time: 3}
animation: {duration: 3, fps: 12}
check: {width: 480, frames: [6, 12, 30]}

camera: {position: [5.6, 2.9, 5.2], look_at: [-1.3, 1.7, 0.4], fov: 40}
ambient: 0.25
lights:
  - {type: directional, direction: [-0.6, -2, -1.2], intensity: 0.8, shadows: false}
  - {type: point, position: [3, 6, 4], intensity: 14, shadows: false}

shapes:
  floor: {type: plane, size: 10}
  triad: {type: axes, length: 0.8, radius: 0.025}
  v: {type: arrow, length: "=sqrt((vx)^2 + (vy)^2 + (vz)^2)", radius: 0.04}
  part: {type: arrow, length: 1, radius: 0.02}
  v_thin: {type: arrow, length: "=sqrt((vx)^2 + (vy)^2 + (vz)^2)", radius: 0.022}   # q V q̄: scaled by |q|², thinner than V′
  v_thick: {type: arrow, length: "=sqrt((vx)^2 + (vy)^2 + (vz)^2)", radius: 0.05}

nodes:
  - {name: floor, shape: floor, material: floor, translate: [0, -0.01, 0]}
  # Everything from an origin 1.3 above the floor, so that −v shows.
  - name: origin
    translate: [0, 1.3, 0]
    children:
      - name: V
        shape: v
        material: before
        rotate: [{axis: [0, 0, 1], angle: "=-acosd(clamp((vy)/max(sqrt((vx)^2 + (vy)^2 + (vz)^2), 1e-9), -1, 1))"}, {axis: [0, 1, 0], angle: "=atan2d(-(vz), vx)"}]
        children: [{name: V_tip, translate: [0, "=sqrt((vx)^2 + (vy)^2 + (vz)^2)", 0]}]

      # q's vector part v and q̄'s, −v (one unit long per unit of the numbers).
      - name: q_vector
        shape: part
        material: axis_u
        rotate: [{axis: [0, 0, 1], angle: "=-acosd(clamp((b*smoothstep(t/2))/max(sqrt((a*smoothstep(t/2))^2 + (b*smoothstep(t/2))^2 + (c*smoothstep(t/2))^2), 1e-9), -1, 1))"}, {axis: [0, 1, 0], angle: "=atan2d(-(c*smoothstep(t/2)), a*smoothstep(t/2))"}]
        scale: "=max(sqrt((a*smoothstep(t/2))^2 + (b*smoothstep(t/2))^2 + (c*smoothstep(t/2))^2), 0.002)"
        children: [{name: q_vector_tip, translate: [0, 1, 0]}]
      - name: conj_vector
        shape: part
        material: inverse
        rotate: [{axis: [1, 0, 0], angle: 180}, {axis: [0, 0, 1], angle: 0}, {axis: [0, 0, 1], angle: "=-acosd(clamp((b*smoothstep(t/2))/max(sqrt((a*smoothstep(t/2))^2 + (b*smoothstep(t/2))^2 + (c*smoothstep(t/2))^2), 1e-9), -1, 1))"}, {axis: [0, 1, 0], angle: "=atan2d(-(c*smoothstep(t/2)), a*smoothstep(t/2))"}]
        scale: "=max(sqrt((a*smoothstep(t/2))^2 + (b*smoothstep(t/2))^2 + (c*smoothstep(t/2))^2), 0.002)"
        children: [{name: conj_vector_tip, translate: [0, 1, 0]}]

      # q V q̄: the renderer's turn by q (it normalises the quaternion), stretched by |q|².
      - name: q_V_qbar
        rotate: {quaternion: ["=lerp(1, s, smoothstep(t/2))", "=a*smoothstep(t/2)", "=b*smoothstep(t/2)", "=c*smoothstep(t/2)"]}
        scale: "=((lerp(1, s, smoothstep(t/2)))^2 + (a*smoothstep(t/2))^2 + (b*smoothstep(t/2))^2 + (c*smoothstep(t/2))^2)"
        children:
          - {name: stretched, shape: v_thin, material: ghost, rotate: [{axis: [0, 0, 1], angle: "=-acosd(clamp((vy)/max(sqrt((vx)^2 + (vy)^2 + (vz)^2), 1e-9), -1, 1))"}, {axis: [0, 1, 0], angle: "=atan2d(-(vz), vx)"}],
             children: [{name: stretched_tip, translate: [0, "=sqrt((vx)^2 + (vy)^2 + (vz)^2)", 0]}]}
      # q V q⁻¹: the same turn, no stretch.
      - name: q_V_qinv
        rotate: {quaternion: ["=lerp(1, s, smoothstep(t/2))", "=a*smoothstep(t/2)", "=b*smoothstep(t/2)", "=c*smoothstep(t/2)"]}
        children:
          - {name: turned, shape: v_thick, material: after, rotate: [{axis: [0, 0, 1], angle: "=-acosd(clamp((vy)/max(sqrt((vx)^2 + (vy)^2 + (vz)^2), 1e-9), -1, 1))"}, {axis: [0, 1, 0], angle: "=atan2d(-(vz), vx)"}],
             children: [{name: turned_tip, translate: [0, "=sqrt((vx)^2 + (vy)^2 + (vz)^2)", 0]}]}

  # The world's axes.
  - name: world
    shape: triad
    translate: [-2.6, 0.02, 2.0]
    children:
      - {name: world_x, translate: [0.8, 0, 0]}
      - {name: world_y, translate: [0, 0.8, 0]}
      - {name: world_z, translate: [0, 0, 0.8]}

labels:
  - {text: "<i>q</i><sup>−1</sup> = <i>q̄</i> / |<i>q</i>|<sup>2</sup>,  <i>q q̄</i> = <i>s</i><sup>2</sup> + <i>a</i><sup>2</sup> + <i>b</i><sup>2</sup> + <i>c</i><sup>2</sup>", at: [24, 8], size: 32, color: [0, 0, 0], font: DejaVu Serif}
  - {text: "<i>q</i> = [{lerp(1, s, smoothstep(t/2)):.2f}, {a*smoothstep(t/2):.2f}, {b*smoothstep(t/2):.2f}, {c*smoothstep(t/2):.2f}],  |<i>q</i>| = {sqrt(((lerp(1, s, smoothstep(t/2)))^2 + (a*smoothstep(t/2))^2 + (b*smoothstep(t/2))^2 + (c*smoothstep(t/2))^2)):.3f}\n<i>q̄</i> = [{lerp(1, s, smoothstep(t/2)):.2f}, {-(a*smoothstep(t/2)):.2f}, {-(b*smoothstep(t/2)):.2f}, {-(c*smoothstep(t/2)):.2f}]\n<i>q</i><sup>−1</sup> = [{(lerp(1, s, smoothstep(t/2)))/((lerp(1, s, smoothstep(t/2)))^2 + (a*smoothstep(t/2))^2 + (b*smoothstep(t/2))^2 + (c*smoothstep(t/2))^2):.3f}, {-(a*smoothstep(t/2))/((lerp(1, s, smoothstep(t/2)))^2 + (a*smoothstep(t/2))^2 + (b*smoothstep(t/2))^2 + (c*smoothstep(t/2))^2):.3f}, {-(b*smoothstep(t/2))/((lerp(1, s, smoothstep(t/2)))^2 + (a*smoothstep(t/2))^2 + (b*smoothstep(t/2))^2 + (c*smoothstep(t/2))^2):.3f}, {-(c*smoothstep(t/2))/((lerp(1, s, smoothstep(t/2)))^2 + (a*smoothstep(t/2))^2 + (b*smoothstep(t/2))^2 + (c*smoothstep(t/2))^2):.3f}]",
     at: [24, 56], size: 24, color: [0.03, 0.03, 0.04], font: DejaVu Serif}
  - {text: {en: "grey: <i>q</i> <b>V</b> <i>q̄</i> = |<i>q</i>|<sup>2</sup> <b>V</b>′, {((lerp(1, s, smoothstep(t/2)))^2 + (a*smoothstep(t/2))^2 + (b*smoothstep(t/2))^2 + (c*smoothstep(t/2))^2):.2f}× as long\nviolet: <i>q</i> <b>V</b> <i>q</i><sup>−1</sup> = <b>V</b>′, as long as <b>V</b>",
            uk: "сіра: <i>q</i> <b>V</b> <i>q̄</i> = |<i>q</i>|<sup>2</sup> <b>V</b>′, довша в {((lerp(1, s, smoothstep(t/2)))^2 + (a*smoothstep(t/2))^2 + (b*smoothstep(t/2))^2 + (c*smoothstep(t/2))^2):.2f} раза\nфіолетова: <i>q</i> <b>V</b> <i>q</i><sup>−1</sup> = <b>V</b>′, завдовжки як <b>V</b>"},
     at: [936, 462], align: right, size: 24, color: [0.03, 0.03, 0.04], font: DejaVu Serif}
  - {text: "<b>V</b>", anchor: V_tip, offset: [12, -10], size: 28, color: [0.5, 0.2, 0.0], font: DejaVu Serif}
  - {text: "<b>v</b>", anchor: q_vector_tip, offset: [10, -26], size: 26, color: [0, 0, 0], font: DejaVu Serif}
  - {text: "−<b>v</b>", anchor: conj_vector_tip, offset: [-10, 6], size: 26, color: [0.4, 0.28, 0.0], font: DejaVu Serif}
  - {text: "<i>q</i> <b>V</b> <i>q̄</i>", anchor: stretched_tip, offset: [14, -74], size: 26, color: [0.15, 0.15, 0.17], font: DejaVu Serif}
  - {text: "<i>q</i> <b>V</b> <i>q</i><sup>−1</sup>", anchor: turned_tip, offset: [14, -38], size: 26, color: [0.22, 0.03, 0.4], font: DejaVu Serif}
  - {text: "<i>x</i>", anchor: world_x, offset: [6, -16], size: 24, color: [0.45, 0.02, 0.01], font: DejaVu Serif}
  - {text: "<i>y</i>", anchor: world_y, offset: [8, -20], size: 24, color: [0.02, 0.25, 0.03], font: DejaVu Serif}
  - {text: "<i>z</i>", anchor: world_z, offset: [6, -4], size: 24, color: [0.01, 0.06, 0.45], font: DejaVu Serif}
