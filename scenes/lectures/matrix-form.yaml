# Lecture: a quaternion as a 4x4 real matrix.
#
#   q = s + a i + b j + c k  ↦  L(q) = [s −a −b −c; a s −c b; b c s −a; c −b a s]
#
# L(q) is the matrix of "multiply by q on the left": L(q) p = q p for p = (p0, p1, p2, p3)
# as a column. Sums of quaternions go to sums of matrices, products to products
# (L(q1 q2) = L(q1) L(q2)), and the conjugate to the transpose: L(q̄) = L(q)ᵀ (gold,
# below: its rows are the columns above). The object is turned by the same q, a turn
# by θ about U: q = cos(θ/2) + U sin(θ/2). In the animation θ grows from 0, and every
# entry is printed live (the same numbers as q(object) in explain).
#
# Still:     quatray render scenes/lectures/matrix-form.yaml
# Animation: quatray animate scenes/lectures/matrix-form.yaml --gif out/matrix-form.gif
#
# Knobs: --set theta=90 (the turn θ, −360 to 360 degrees) and --set ux=0 --set uy=0
#        --set uz=1 (the axis U, normalised; not all 0).
format: 1
include: [common/style.yaml]

params:
  theta: {value: 120, min: -360, max: 360, step: 1, label: "θ (degrees)"}
  ux: {value: 1, min: -1, max: 1, step: 0.05, label: "U, x"}
  uy: {value: 1, min: -1, max: 1, step: 0.05, label: "U, y"}
  uz: {value: 1, min: -1, max: 1, step: 0.05, label: "U, z"}

output: {width: 960, height: 540, samples: 16, time: 3.5}
animation: {duration: 4, fps: 12}
check: {width: 480, frames: [12, 24, 42]}

camera: {position: [0.2, 1.6, 6.6], look_at: [2.3, 0.0, 0], fov: 36}
ambient: 0.22
lights:
  - {type: directional, direction: [-1, -2.5, -2], intensity: 0.9}
  - {type: point, position: [0, 5, 9], intensity: 20, shadows: false}

materials:
  body: {color: [0.95, 0.93, 0.88], color2: [0.95, 0.45, 0.03], pattern: checker, scale: 1.5, specular: 0.3}

shapes:
  body: {type: box, size: [0.9, 1.2, 0.6]}
  frame: {type: axes, length: 1.1, radius: 0.045}
  axis_u: {type: arrow, length: 1.9, radius: 0.025}

nodes:
  - {name: floor, shape: plane, material: floor, translate: [0, -1.9, 0], scale: 2}
  # U, drawn through the object's centre.
  - name: U
    shape: axis_u
    material: axis_u
    rotate: [{axis: [0, 0, 1], angle: "=-acosd(uy/sqrt(ux^2 + uy^2 + uz^2))"}, {axis: [0, 1, 0], angle: "=atan2d(-uz, ux)"}]
    children: [{name: U_tip, translate: [0, 1.9, 0]}]
  - name: object
    rotate: {quaternion: ["=cosd(theta*smoothstep(t/3)/2)", "=ux/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2)", "=uy/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2)", "=uz/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2)"]}
    children:
      - {shape: body, material: body}
      - {shape: frame}
      - {name: obj_x, translate: [1.1, 0, 0]}
      - {name: obj_y, translate: [0, 1.1, 0]}
      - {name: obj_z, translate: [0, 0, 1.1]}

labels:
  - {text: {en: "A quaternion as a real 4×4 matrix", uk: "Кватерніон як дійсна матриця 4×4"}, at: [24, 8], size: 32, color: [0, 0, 0]}
  - {text: "<i>q</i> = [{cosd(theta*smoothstep(t/3)/2):.3f}, {ux/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2):.3f}, {uy/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2):.3f}, {uz/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2):.3f}],  θ = {theta*smoothstep(t/3):.0f}°",
     at: [24, 54], size: 24, color: [0.03, 0.03, 0.04], font: DejaVu Serif}
  - {text: {en: "sum ↦ sum,  product ↦ product,  <i>q̄</i> ↦ transpose", uk: "сума ↦ сума,  добуток ↦ добуток,  <i>q̄</i> ↦ транспонована"},
     at: [24, 90], size: 24, color: [0.03, 0.03, 0.04], font: DejaVu Serif}
  - {text: "<i>L</i>(<i>q</i>) =", at: [450, 202], size: 28, color: [0.03, 0.03, 0.04], font: DejaVu Serif}
  - {text: "<i>L</i>(<i>q̄</i>) =\n= <i>L</i>(<i>q</i>)<sup>T</sup>", at: [430, 370], size: 28, color: [0.3, 0.2, 0.0], font: DejaVu Serif}
  - {text: "⎡\n⎢\n⎢\n⎣", at: [560, 150], size: 24, color: [0.03, 0.03, 0.04], font: DejaVu Sans Mono}
  - {text: "{cosd(theta*smoothstep(t/3)/2):.2f}\n{ux/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2):.2f}\n{uy/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2):.2f}\n{uz/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2):.2f}", at: [656, 150], align: right, size: 24, color: [0.03, 0.03, 0.04], font: DejaVu Sans Mono}
  - {text: "{-(ux/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2)):.2f}\n{cosd(theta*smoothstep(t/3)/2):.2f}\n{uz/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2):.2f}\n{-(uy/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2)):.2f}", at: [748, 150], align: right, size: 24, color: [0.03, 0.03, 0.04], font: DejaVu Sans Mono}
  - {text: "{-(uy/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2)):.2f}\n{-(uz/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2)):.2f}\n{cosd(theta*smoothstep(t/3)/2):.2f}\n{ux/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2):.2f}", at: [840, 150], align: right, size: 24, color: [0.03, 0.03, 0.04], font: DejaVu Sans Mono}
  - {text: "{-(uz/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2)):.2f}\n{uy/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2):.2f}\n{-(ux/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2)):.2f}\n{cosd(theta*smoothstep(t/3)/2):.2f}", at: [932, 150], align: right, size: 24, color: [0.03, 0.03, 0.04], font: DejaVu Sans Mono}
  - {text: "⎤\n⎥\n⎥\n⎦", at: [938, 150], size: 24, color: [0.03, 0.03, 0.04], font: DejaVu Sans Mono}
  - {text: "⎡\n⎢\n⎢\n⎣", at: [560, 350], size: 24, color: [0.3, 0.2, 0.0], font: DejaVu Sans Mono}
  - {text: "{cosd(theta*smoothstep(t/3)/2):.2f}\n{-(ux/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2)):.2f}\n{-(uy/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2)):.2f}\n{-(uz/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2)):.2f}", at: [656, 350], align: right, size: 24, color: [0.3, 0.2, 0.0], font: DejaVu Sans Mono}
  - {text: "{ux/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2):.2f}\n{cosd(theta*smoothstep(t/3)/2):.2f}\n{-(uz/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2)):.2f}\n{uy/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2):.2f}", at: [748, 350], align: right, size: 24, color: [0.3, 0.2, 0.0], font: DejaVu Sans Mono}
  - {text: "{uy/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2):.2f}\n{uz/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2):.2f}\n{cosd(theta*smoothstep(t/3)/2):.2f}\n{-(ux/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2)):.2f}", at: [840, 350], align: right, size: 24, color: [0.3, 0.2, 0.0], font: DejaVu Sans Mono}
  - {text: "{uz/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2):.2f}\n{-(uy/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2)):.2f}\n{ux/sqrt(ux^2 + uy^2 + uz^2)*sind(theta*smoothstep(t/3)/2):.2f}\n{cosd(theta*smoothstep(t/3)/2):.2f}", at: [932, 350], align: right, size: 24, color: [0.3, 0.2, 0.0], font: DejaVu Sans Mono}
  - {text: "⎤\n⎥\n⎥\n⎦", at: [938, 350], size: 24, color: [0.3, 0.2, 0.0], font: DejaVu Sans Mono}
  - {text: "<b>U</b>", anchor: U_tip, offset: [8, -28], size: 26, color: [0, 0, 0], font: DejaVu Serif}
  - {text: "<i>x</i>", anchor: obj_x, offset: [4, -28], size: 26, color: [0.45, 0.02, 0.01], font: DejaVu Serif}
  - {text: "<i>y</i>", anchor: obj_y, offset: [18, -12], size: 26, color: [0.02, 0.25, 0.03], font: DejaVu Serif}
  - {text: "<i>z</i>", anchor: obj_z, offset: [6, 0], size: 26, color: [0.01, 0.06, 0.45], font: DejaVu Serif}
