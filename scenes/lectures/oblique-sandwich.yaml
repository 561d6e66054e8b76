# Lecture: the sandwich about an oblique axis, step by step (the proof of the theorem).
#
#   e^(Uφ) V e^(−Uφ) = (cos²φ) V + (sin φ cos φ)(UV − VU) − (sin²φ) UVU
#   UV = U×V − U·V,  VU = −U×V − U·V,  UVU = −2(U·V)U + V(U·U)
#                    = (cos 2φ) V⊥ + (sin 2φ) U×V + V∥
#   V∥ = U(U·V) (teal, along U),  V⊥ = V − V∥ (magenta, across U),  U×V (brown)
#
# U is any unit axis (here not vertical). V∥ stays; V⊥ and U×V are perpendicular to U
# and to each other, as long as each other, and span the circle V's tip runs on. V′ is
# the renderer's own turn of V by 2φ about U (violet); the thin magenta and brown arrows
# from V∥'s tip are (cos 2φ) V⊥ and (sin 2φ) U×V, and they end at V′'s tip. The top
# caption prints the formula's V′ and the renderer's, pos(V_image_tip), at the moment.
#
# Still:     quatray render scenes/lectures/oblique-sandwich.yaml
# Animation: quatray animate scenes/lectures/oblique-sandwich.yaml --gif out/oblique-sandwich.gif
#            (φ grows from 0 in ease seconds)
#
# Knobs: --set phi=60 (the half angle φ, 0 to 180 degrees: V turns by 2φ),
#        --set ux=1 --set uy=1 --set uz=0 (the axis U, normalised; not all 0),
#        --set vx=1.5 --set vy=0 --set vz=0.5 (the vector V, not along U),
#        --set ease=3 (seconds φ takes to grow).
format: 1
include: [common/style.yaml]

params:
  phi: {value: 50, min: 0, max: 180, step: 1, label: "φ (degrees)"}
  ux: {value: 0.6, min: -1, max: 1, step: 0.05, label: "U, x"}
  uy: {value: 1, min: -1, max: 1, step: 0.05, label: "U, y"}
  uz: {value: 0.3, min: -1, max: 1, step: 0.05, label: "U, z"}
  vx: {value: 1.4, min: -2, max: 2, step: 0.05, label: "V, x"}
  vy: {value: 0.5, min: -2, max: 2, step: 0.05, label: "V, y"}
  vz: {value: 0.9, min: -2, max: 2, step: 0.05, label: "V, z"}
  ease: {value: 3, min: 0.1, max: 10, step: 0.1, label: "seconds to grow φ"}

output: {width: 960, height: 540, samples: 16, time: "=ease + 1"}
animation: {duration: "=ease + 1.5", fps: 12}
check: {width: 480, frames: [12, 24, 48]}

camera: {position: [1.9, 4.3, 5.9], look_at: [0.5, 0.75, 0.1], fov: 36}
ambient: 0.25
lights:
  - {type: directional, direction: [-0.6, -2, -1.2], intensity: 0.8, shadows: false}
  - {type: point, position: [3, 6, 4], intensity: 14, shadows: false}

shapes:
  floor: {type: plane, size: 12}
  triad: {type: axes, length: 0.8, radius: 0.025}
  axis_u: {type: arrow, length: 2.6, radius: 0.014}
  unit: {type: arrow, length: 1, radius: 0.022}       # scaled to each vector's length
  fat: {type: arrow, length: 1, radius: 0.032}        # V∥, drawn over U
  thin: {type: arrow, length: 1, radius: 0.011}
  v: {type: arrow, length: "=sqrt((vx)^2 + (vy)^2 + (vz)^2)", radius: 0.035}
  circle: {type: torus, major: "=max(sqrt(((vx - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*ux/sqrt(ux^2 + uy^2 + uz^2)))^2 + ((vy - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uy/sqrt(ux^2 + uy^2 + uz^2)))^2 + ((vz - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uz/sqrt(ux^2 + uy^2 + uz^2)))^2), 0.01)", minor: 0.007}

nodes:
  - {name: floor, shape: floor, material: floor, translate: [0, -0.4, 0]}
  - name: U
    shape: axis_u
    material: axis_u
    rotate: [{axis: [0, 0, 1], angle: "=-acosd(clamp((uy/sqrt(ux^2 + uy^2 + uz^2))/max(sqrt((ux/sqrt(ux^2 + uy^2 + uz^2))^2 + (uy/sqrt(ux^2 + uy^2 + uz^2))^2 + (uz/sqrt(ux^2 + uy^2 + uz^2))^2), 1e-9), -1, 1))"}, {axis: [0, 1, 0], angle: "=atan2d(-(uz/sqrt(ux^2 + uy^2 + uz^2)), ux/sqrt(ux^2 + uy^2 + uz^2))"}]
    children: [{name: U_tip, translate: [0, 2.6, 0]}]
  - name: V
    shape: v
    material: before
    rotate: [{axis: [0, 0, 1], angle: "=-acosd(clamp((vy)/max(sqrt((vx)^2 + (vy)^2 + (vz)^2), 1e-9), -1, 1))"}, {axis: [0, 1, 0], angle: "=atan2d(-(vz), vx)"}]
    children: [{name: V_tip, translate: [0, "=sqrt((vx)^2 + (vy)^2 + (vz)^2)", 0]}]
  - name: V_parallel
    shape: fat
    material: parallel
    rotate: [{axis: [0, 0, 1], angle: "=-acosd(clamp((((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uy/sqrt(ux^2 + uy^2 + uz^2))/max(sqrt((((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*ux/sqrt(ux^2 + uy^2 + uz^2))^2 + (((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uy/sqrt(ux^2 + uy^2 + uz^2))^2 + (((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uz/sqrt(ux^2 + uy^2 + uz^2))^2), 1e-9), -1, 1))"}, {axis: [0, 1, 0], angle: "=atan2d(-(((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uz/sqrt(ux^2 + uy^2 + uz^2)), ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*ux/sqrt(ux^2 + uy^2 + uz^2))"}]
    scale: "=max(abs(((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)), 0.002)"
    children: [{name: V_par_tip, translate: [0, 1, 0]}]
  - name: V_perpendicular
    shape: unit
    material: perpendicular
    translate: ["=((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*ux/sqrt(ux^2 + uy^2 + uz^2)", "=((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uy/sqrt(ux^2 + uy^2 + uz^2)", "=((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uz/sqrt(ux^2 + uy^2 + uz^2)"]
    rotate: [{axis: [0, 0, 1], angle: "=-acosd(clamp(((vy - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uy/sqrt(ux^2 + uy^2 + uz^2)))/max(sqrt(((vx - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*ux/sqrt(ux^2 + uy^2 + uz^2)))^2 + ((vy - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uy/sqrt(ux^2 + uy^2 + uz^2)))^2 + ((vz - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uz/sqrt(ux^2 + uy^2 + uz^2)))^2), 1e-9), -1, 1))"}, {axis: [0, 1, 0], angle: "=atan2d(-((vz - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uz/sqrt(ux^2 + uy^2 + uz^2))), (vx - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*ux/sqrt(ux^2 + uy^2 + uz^2)))"}]
    scale: "=max(sqrt(((vx - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*ux/sqrt(ux^2 + uy^2 + uz^2)))^2 + ((vy - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uy/sqrt(ux^2 + uy^2 + uz^2)))^2 + ((vz - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uz/sqrt(ux^2 + uy^2 + uz^2)))^2), 0.002)"
    children: [{name: V_perp_tip, translate: [0, 1, 0]}]
  - name: U_cross_V
    shape: unit
    material: cross
    translate: ["=((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*ux/sqrt(ux^2 + uy^2 + uz^2)", "=((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uy/sqrt(ux^2 + uy^2 + uz^2)", "=((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uz/sqrt(ux^2 + uy^2 + uz^2)"]
    rotate: [{axis: [0, 0, 1], angle: "=-acosd(clamp((((uz/sqrt(ux^2 + uy^2 + uz^2))*vx - (ux/sqrt(ux^2 + uy^2 + uz^2))*vz))/max(sqrt((((uy/sqrt(ux^2 + uy^2 + uz^2))*vz - (uz/sqrt(ux^2 + uy^2 + uz^2))*vy))^2 + (((uz/sqrt(ux^2 + uy^2 + uz^2))*vx - (ux/sqrt(ux^2 + uy^2 + uz^2))*vz))^2 + (((ux/sqrt(ux^2 + uy^2 + uz^2))*vy - (uy/sqrt(ux^2 + uy^2 + uz^2))*vx))^2), 1e-9), -1, 1))"}, {axis: [0, 1, 0], angle: "=atan2d(-(((ux/sqrt(ux^2 + uy^2 + uz^2))*vy - (uy/sqrt(ux^2 + uy^2 + uz^2))*vx)), ((uy/sqrt(ux^2 + uy^2 + uz^2))*vz - (uz/sqrt(ux^2 + uy^2 + uz^2))*vy))"}]
    scale: "=max(sqrt((((uy/sqrt(ux^2 + uy^2 + uz^2))*vz - (uz/sqrt(ux^2 + uy^2 + uz^2))*vy))^2 + (((uz/sqrt(ux^2 + uy^2 + uz^2))*vx - (ux/sqrt(ux^2 + uy^2 + uz^2))*vz))^2 + (((ux/sqrt(ux^2 + uy^2 + uz^2))*vy - (uy/sqrt(ux^2 + uy^2 + uz^2))*vx))^2), 0.002)"
    children: [{name: cross_tip, translate: [0, 1, 0]}]
  # The circle V's tip runs on: centre V∥, in the plane across U (the torus's normal
  # is +Y, turned onto U).
  - {name: tip_circle, shape: circle, material: guide, translate: ["=((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*ux/sqrt(ux^2 + uy^2 + uz^2)", "=((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uy/sqrt(ux^2 + uy^2 + uz^2)", "=((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uz/sqrt(ux^2 + uy^2 + uz^2)"], rotate: [{axis: [0, 0, 1], angle: "=-acosd(clamp((uy/sqrt(ux^2 + uy^2 + uz^2))/max(sqrt((ux/sqrt(ux^2 + uy^2 + uz^2))^2 + (uy/sqrt(ux^2 + uy^2 + uz^2))^2 + (uz/sqrt(ux^2 + uy^2 + uz^2))^2), 1e-9), -1, 1))"}, {axis: [0, 1, 0], angle: "=atan2d(-(uz/sqrt(ux^2 + uy^2 + uz^2)), ux/sqrt(ux^2 + uy^2 + uz^2))"}]}
  # V′ = q V q⁻¹, q = e^(Uφ): the renderer's turn by 2φ about U.
  - name: turned
    rotate: {axis: ["=ux", "=uy", "=uz"], angle: "=2*phi*smoothstep(t/ease)"}
    children:
      - {name: V_image, shape: v, material: after, rotate: [{axis: [0, 0, 1], angle: "=-acosd(clamp((vy)/max(sqrt((vx)^2 + (vy)^2 + (vz)^2), 1e-9), -1, 1))"}, {axis: [0, 1, 0], angle: "=atan2d(-(vz), vx)"}],
         children: [{name: V_image_tip, translate: [0, "=sqrt((vx)^2 + (vy)^2 + (vz)^2)", 0]}]}
  # The formula's pieces of V′, from V∥'s tip: (cos 2φ) V⊥, then (sin 2φ) U×V.
  - name: cos_part
    shape: thin
    material: perpendicular
    translate: ["=((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*ux/sqrt(ux^2 + uy^2 + uz^2)", "=((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uy/sqrt(ux^2 + uy^2 + uz^2)", "=((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uz/sqrt(ux^2 + uy^2 + uz^2)"]
    rotate: [{axis: [0, 0, 1], angle: "=-acosd(clamp((cosd(2*phi*smoothstep(t/ease))*(vy - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uy/sqrt(ux^2 + uy^2 + uz^2)))/max(sqrt((cosd(2*phi*smoothstep(t/ease))*(vx - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*ux/sqrt(ux^2 + uy^2 + uz^2)))^2 + (cosd(2*phi*smoothstep(t/ease))*(vy - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uy/sqrt(ux^2 + uy^2 + uz^2)))^2 + (cosd(2*phi*smoothstep(t/ease))*(vz - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uz/sqrt(ux^2 + uy^2 + uz^2)))^2), 1e-9), -1, 1))"}, {axis: [0, 1, 0], angle: "=atan2d(-(cosd(2*phi*smoothstep(t/ease))*(vz - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uz/sqrt(ux^2 + uy^2 + uz^2))), cosd(2*phi*smoothstep(t/ease))*(vx - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*ux/sqrt(ux^2 + uy^2 + uz^2)))"}]
    scale: "=max(abs(cosd(2*phi*smoothstep(t/ease)))*sqrt(((vx - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*ux/sqrt(ux^2 + uy^2 + uz^2)))^2 + ((vy - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uy/sqrt(ux^2 + uy^2 + uz^2)))^2 + ((vz - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uz/sqrt(ux^2 + uy^2 + uz^2)))^2), 0.002)"
  - name: sin_part
    shape: thin
    material: cross
    translate: ["=((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*ux/sqrt(ux^2 + uy^2 + uz^2) + cosd(2*phi*smoothstep(t/ease))*(vx - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*ux/sqrt(ux^2 + uy^2 + uz^2))", "=((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uy/sqrt(ux^2 + uy^2 + uz^2) + cosd(2*phi*smoothstep(t/ease))*(vy - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uy/sqrt(ux^2 + uy^2 + uz^2))", "=((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uz/sqrt(ux^2 + uy^2 + uz^2) + cosd(2*phi*smoothstep(t/ease))*(vz - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uz/sqrt(ux^2 + uy^2 + uz^2))"]
    rotate: [{axis: [0, 0, 1], angle: "=-acosd(clamp((sind(2*phi*smoothstep(t/ease))*((uz/sqrt(ux^2 + uy^2 + uz^2))*vx - (ux/sqrt(ux^2 + uy^2 + uz^2))*vz))/max(sqrt((sind(2*phi*smoothstep(t/ease))*((uy/sqrt(ux^2 + uy^2 + uz^2))*vz - (uz/sqrt(ux^2 + uy^2 + uz^2))*vy))^2 + (sind(2*phi*smoothstep(t/ease))*((uz/sqrt(ux^2 + uy^2 + uz^2))*vx - (ux/sqrt(ux^2 + uy^2 + uz^2))*vz))^2 + (sind(2*phi*smoothstep(t/ease))*((ux/sqrt(ux^2 + uy^2 + uz^2))*vy - (uy/sqrt(ux^2 + uy^2 + uz^2))*vx))^2), 1e-9), -1, 1))"}, {axis: [0, 1, 0], angle: "=atan2d(-(sind(2*phi*smoothstep(t/ease))*((ux/sqrt(ux^2 + uy^2 + uz^2))*vy - (uy/sqrt(ux^2 + uy^2 + uz^2))*vx)), sind(2*phi*smoothstep(t/ease))*((uy/sqrt(ux^2 + uy^2 + uz^2))*vz - (uz/sqrt(ux^2 + uy^2 + uz^2))*vy))"}]
    scale: "=max(abs(sind(2*phi*smoothstep(t/ease)))*sqrt((((uy/sqrt(ux^2 + uy^2 + uz^2))*vz - (uz/sqrt(ux^2 + uy^2 + uz^2))*vy))^2 + (((uz/sqrt(ux^2 + uy^2 + uz^2))*vx - (ux/sqrt(ux^2 + uy^2 + uz^2))*vz))^2 + (((ux/sqrt(ux^2 + uy^2 + uz^2))*vy - (uy/sqrt(ux^2 + uy^2 + uz^2))*vx))^2), 0.002)"

  # The world's axes.
  - name: world
    shape: triad
    translate: [-1.9, -0.38, 1.3]
    children:
      - {name: world_x, translate: [0.8, 0, 0]}
      - {name: world_y, translate: [0, 0.8, 0]}
      - {name: world_z, translate: [0, 0, 0.8]}

labels:
  - {text: {en: "The sandwich about any axis: only <b>V</b><sub>⊥</sub> turns", uk: "Сендвіч навколо будь-якої осі: повертається лише <b>V</b><sub>⊥</sub>"}, at: [24, 8], size: 30, color: [0, 0, 0], font: DejaVu Serif}
  - {text: "φ = {phi*smoothstep(t/ease):.0f}°:  <b>V</b>′ = cos 2φ <b>V</b><sub>⊥</sub> + sin 2φ <b>U</b>×<b>V</b> + <b>V</b><sub>∥</sub> = ({(cosd(2*phi*smoothstep(t/ease))*(vx - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*ux/sqrt(ux^2 + uy^2 + uz^2)) + sind(2*phi*smoothstep(t/ease))*((uy/sqrt(ux^2 + uy^2 + uz^2))*vz - (uz/sqrt(ux^2 + uy^2 + uz^2))*vy) + ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*ux/sqrt(ux^2 + uy^2 + uz^2)):.2f}, {(cosd(2*phi*smoothstep(t/ease))*(vy - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uy/sqrt(ux^2 + uy^2 + uz^2)) + sind(2*phi*smoothstep(t/ease))*((uz/sqrt(ux^2 + uy^2 + uz^2))*vx - (ux/sqrt(ux^2 + uy^2 + uz^2))*vz) + ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uy/sqrt(ux^2 + uy^2 + uz^2)):.2f}, {(cosd(2*phi*smoothstep(t/ease))*(vz - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uz/sqrt(ux^2 + uy^2 + uz^2)) + sind(2*phi*smoothstep(t/ease))*((ux/sqrt(ux^2 + uy^2 + uz^2))*vy - (uy/sqrt(ux^2 + uy^2 + uz^2))*vx) + ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uz/sqrt(ux^2 + uy^2 + uz^2)):.2f})\n<i>q</i> <b>V</b> <i>q</i><sup>−1</sup> = {pos(V_image_tip):.2f}",
     at: [24, 52], size: 24, color: [0.03, 0.03, 0.04], font: DejaVu Serif}
  - {text: "<b>V</b><sub>∥</sub> = <b>U</b>(<b>U</b>·<b>V</b>) = ({((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*ux/sqrt(ux^2 + uy^2 + uz^2):.2f}, {((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uy/sqrt(ux^2 + uy^2 + uz^2):.2f}, {((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uz/sqrt(ux^2 + uy^2 + uz^2):.2f})\n<b>V</b><sub>⊥</sub> = <b>V</b> − <b>V</b><sub>∥</sub> = ({(vx - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*ux/sqrt(ux^2 + uy^2 + uz^2)):.2f}, {(vy - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uy/sqrt(ux^2 + uy^2 + uz^2)):.2f}, {(vz - ((ux/sqrt(ux^2 + uy^2 + uz^2))*vx + (uy/sqrt(ux^2 + uy^2 + uz^2))*vy + (uz/sqrt(ux^2 + uy^2 + uz^2))*vz)*uz/sqrt(ux^2 + uy^2 + uz^2)):.2f})\n<b>U</b>×<b>V</b> = ({((uy/sqrt(ux^2 + uy^2 + uz^2))*vz - (uz/sqrt(ux^2 + uy^2 + uz^2))*vy):.2f}, {((uz/sqrt(ux^2 + uy^2 + uz^2))*vx - (ux/sqrt(ux^2 + uy^2 + uz^2))*vz):.2f}, {((ux/sqrt(ux^2 + uy^2 + uz^2))*vy - (uy/sqrt(ux^2 + uy^2 + uz^2))*vx):.2f})",
     at: [24, 120], size: 24, color: [0.03, 0.03, 0.04], font: DejaVu Serif}
  - {text: "<i>e</i><sup><b>U</b>φ</sup><b>V</b><i>e</i><sup>−<b>U</b>φ</sup> = cos²φ <b>V</b> + sin φ cos φ (<b>UV</b> − <b>VU</b>) − sin²φ <b>UVU</b>\n<b>UV</b> − <b>VU</b> = 2 <b>U</b>×<b>V</b>,   <b>UVU</b> = −2(<b>U</b>·<b>V</b>)<b>U</b> + <b>V</b>(<b>U</b>·<b>U</b>)",
     at: [936, 462], align: right, size: 24, color: [0.03, 0.03, 0.04], font: DejaVu Serif}
  - {text: "<b>U</b>", anchor: U_tip, offset: [10, -16], size: 28, color: [0, 0, 0], font: DejaVu Serif}
  - {text: "<b>V</b>", anchor: V_tip, offset: [12, -8], size: 28, color: [0.5, 0.2, 0.0], font: DejaVu Serif}
  - {text: "<b>V</b>′", anchor: V_image_tip, offset: [-46, -20], size: 28, color: [0.22, 0.03, 0.4], font: DejaVu Serif}
  - {text: "<b>V</b><sub>∥</sub>", anchor: V_par_tip, offset: [-50, -14], size: 26, color: [0.0, 0.22, 0.22], font: DejaVu Serif}
  - {text: "<b>V</b><sub>⊥</sub>", anchor: V_perp_tip, offset: [-44, 12], size: 26, color: [0.4, 0.02, 0.2], font: DejaVu Serif}
  - {text: "<b>U</b>×<b>V</b>", anchor: cross_tip, offset: [10, -10], size: 26, color: [0.3, 0.16, 0.02], font: DejaVu Serif}
  - {text: "<i>x</i>", anchor: world_x, offset: [6, -16], size: 24, color: [0.45, 0.02, 0.01], font: DejaVu Serif}
  - {text: "<i>y</i>", anchor: world_y, offset: [8, -20], size: 24, color: [0.02, 0.25, 0.03], font: DejaVu Serif}
  - {text: "<i>z</i>", anchor: world_z, offset: [6, -4], size: 24, color: [0.01, 0.06, 0.45], font: DejaVu Serif}
