# Lecture: the sandwich product turns a vector by TWICE the quaternion's angle.
#
#   q = e^(U φ) = cos φ + U sin φ        (U a unit vector, the axis)
#   V' = q V q⁻¹ = e^(U φ) V e^(−U φ)
#
# Split V into its part along U and its part across U: V = V∥ + V⊥. The sandwich
# leaves V∥ alone and turns V⊥ about U by 2φ, so with φ = 45° the vector V turns by
# 90°. The grey arrow is where V would be if it turned by φ only.
#
# Still:     quatray render scenes/lectures/sandwich.yaml
# Animation: quatray animate scenes/lectures/sandwich.yaml --gif out/sandwich.gif
#            (φ grows from 0 to 45° in 3 s: the grey arrow turns by φ, V' by 2φ)
#
# Knobs: --set phi=30 (the half angle φ, 0 to 90 degrees; V' turns by 2φ) and
#        --set ease=2 (seconds φ takes to grow from 0 to its value; the still, 1 s
#        later, and the animation's length follow it).
format: 1
include: [common/style.yaml]

params:
  phi: {value: 45, min: 0, max: 90, step: 1, label: "φ (degrees)"}
  ease: {value: 3, min: 0.1, max: 10, step: 0.1, label: "seconds to grow φ"}

output: {width: 960, height: 540, samples: 16, time: "=ease + 1"}
animation: {duration: "=ease + 1.5", fps: 12}
check: {width: 480, frames: [12, 24, 48]}

camera: {position: [3.3, 3.6, 5.4], look_at: [0.25, 1.35, -0.6], fov: 36}
ambient: 0.25
lights:
  - {type: directional, direction: [-0.6, -2, -1.2], intensity: 0.8, shadows: false}
  - {type: point, position: [3, 6, 4], intensity: 14, shadows: false}

materials:
  circle: {color: [0.55, 0.55, 0.6]}

shapes:
  floor: {type: plane, size: 9}
  axis_u: {type: arrow, length: 2.5, radius: 0.025}
  v: {type: arrow, length: 2.0, radius: 0.045}        # |V| = |(1.6, 1.2, 0)| = 2
  v_par: {type: arrow, length: 1.2, radius: 0.06}     # V∥ = (0, 1.2, 0)
  v_perp: {type: arrow, length: 1.6, radius: 0.035}   # V⊥ = (1.6, 0, 0), drawn from V∥'s tip
  ghost: {type: arrow, length: 2.0, radius: 0.028}
  tip_circle: {type: torus, major: 1.6, minor: 0.008}  # the circle V's tip runs on, about U
  bead: {type: sphere, radius: 0.035}
  triad: {type: axes, length: 0.8, radius: 0.025}

nodes:
  - {name: floor, shape: floor, material: floor}

  # U, the unit axis (drawn 2.5 long): straight up.
  - {name: U, shape: axis_u, material: axis_u, children: [{name: U_tip, translate: [0, 2.5, 0]}]}

  # V = (1.6, 1.2, 0): the arrow (along +Y) tipped 53.13° about −Z points along it.
  - name: V
    shape: v
    material: before
    rotate: {axis: [0, 0, -1], angle: 53.130102}
    children: [{name: V_tip, translate: [0, 2, 0]}]
  - {name: V_parallel, shape: v_par, material: parallel, children: [{name: V_par_mid, translate: [0, 0.6, 0]}]}
  - name: V_perpendicular
    shape: v_perp
    material: perpendicular
    translate: [0, 1.2, 0]
    rotate: {axis: [0, 0, -1], angle: 90}
    children: [{name: V_perp_mid, translate: [0, 0.8, 0]}]

  - {name: circle, shape: tip_circle, material: circle, translate: [0, 1.2, 0]}

  # The image V' = q V q⁻¹: the same arrows under q = cos φ + U sin φ (U = +Y), written
  # as the quaternion itself, φ growing smoothly from 0. It turns them by 2φ about U.
  - name: turned
    rotate: {quaternion: ["=cosd(phi*smoothstep(t/ease))", 0, "=sind(phi*smoothstep(t/ease))", 0]}
    children:
      - name: V_image
        shape: v
        material: after
        rotate: {axis: [0, 0, -1], angle: 53.130102}
        children: [{name: V_image_tip, translate: [0, 2, 0]}]
      - name: V_image_perpendicular
        shape: v_perp
        material: perpendicular
        translate: [0, 1.2, 0]
        rotate: {axis: [0, 0, -1], angle: 90}

  # Where V would be if it turned by φ: the half-way mark.
  - name: half_turn
    rotate: {axis: [0, 1, 0], angle: "=phi*smoothstep(t/ease)"}
    children:
      - {name: V_ghost, shape: ghost, material: ghost, rotate: {axis: [0, 0, -1], angle: 53.130102},
         children: [{name: ghost_tip, translate: [0, 2, 0]}]}

  # The arc V's tip has swept from V to V' (0 to 2φ about U), a bead every 2φ/8.
  - name: arc
    translate: [0, 1.2, 0]
    material: after
    children:
      - {rotate: {axis: [0, 1, 0], angle: "=2*phi*smoothstep(t/ease)/8"}, children: [{shape: bead, translate: [1.6, 0, 0]}]}
      - {rotate: {axis: [0, 1, 0], angle: "=2*phi*smoothstep(t/ease)*2/8"}, children: [{shape: bead, translate: [1.6, 0, 0]}]}
      - {rotate: {axis: [0, 1, 0], angle: "=2*phi*smoothstep(t/ease)*3/8"}, children: [{shape: bead, translate: [1.6, 0, 0]}]}
      - {name: arc_middle, rotate: {axis: [0, 1, 0], angle: "=phi*smoothstep(t/ease)"}, children: [{name: arc_mid_bead, shape: bead, translate: [1.6, 0, 0]}]}
      - {rotate: {axis: [0, 1, 0], angle: "=2*phi*smoothstep(t/ease)*5/8"}, children: [{shape: bead, translate: [1.6, 0, 0]}]}
      - {rotate: {axis: [0, 1, 0], angle: "=2*phi*smoothstep(t/ease)*6/8"}, children: [{shape: bead, translate: [1.6, 0, 0]}]}
      - {rotate: {axis: [0, 1, 0], angle: "=2*phi*smoothstep(t/ease)*7/8"}, children: [{shape: bead, translate: [1.6, 0, 0]}]}
  # Where the arc's label hangs: outside the circle at 3/4 of the turn drawn so far, away
  # from the grey arrow's tip (which is the arc's middle, φ).
  - {name: arc_label_at, translate: [0, 1.2, 0], rotate: {axis: [0, 1, 0], angle: "=1.5*phi*smoothstep(t/ease)"},
     children: [{name: arc_label, translate: [1.85, 0, 0]}]}

  # The world's axes (U is y).
  - name: world
    shape: triad
    translate: [-2.2, 0, 1.1]
    children:
      - {name: world_x, translate: [0.8, 0, 0]}
      - {name: world_y, translate: [0, 0.8, 0]}
      - {name: world_z, translate: [0, 0, 0.8]}

labels:
  - {text: {en: "<b>V</b>′ = <i>e</i><sup><b>U</b>φ</sup> <b>V</b> <i>e</i><sup>−<b>U</b>φ</sup> turns <b>V</b> about <b>U</b> by 2φ, not φ",
            uk: "<b>V</b>′ = <i>e</i><sup><b>U</b>φ</sup> <b>V</b> <i>e</i><sup>−<b>U</b>φ</sup> повертає <b>V</b> навколо <b>U</b> на 2φ, а не на φ"},
     at: [24, 12], size: 30, color: [0.05, 0.05, 0.08], font: DejaVu Serif}
  - {text: {en: "<i>q</i> = cos φ + <b>U</b> sin φ = [{cosd(phi*smoothstep(t/ease)):.3f}, 0, {sind(phi*smoothstep(t/ease)):.3f}, 0]\n<b>V</b> = <b>V</b><sub>∥</sub> + <b>V</b><sub>⊥</sub>: only <b>V</b><sub>⊥</sub> turns",
            uk: "<i>q</i> = cos φ + <b>U</b> sin φ = [{cosd(phi*smoothstep(t/ease)):.3f}, 0, {sind(phi*smoothstep(t/ease)):.3f}, 0]\n<b>V</b> = <b>V</b><sub>∥</sub> + <b>V</b><sub>⊥</sub>: повертається лише <b>V</b><sub>⊥</sub>"},
     at: [24, 56], size: 24, color: [0.03, 0.03, 0.04], font: DejaVu Serif}
  - {text: "<b>U</b>", anchor: U_tip, offset: [10, -14], size: 28, color: [0.0, 0.0, 0.0], font: DejaVu Serif}
  - {text: "<b>V</b>", anchor: V_tip, offset: [14, -10], size: 28, color: [0.5, 0.2, 0.0], font: DejaVu Serif}
  - {text: "<b>V</b>′", anchor: V_image_tip, offset: [-44, -44], size: 28, color: [0.22, 0.03, 0.4], font: DejaVu Serif}
  - {text: "<b>V</b><sub>∥</sub>", anchor: V_par_mid, offset: [-50, -10], size: 26, color: [0.0, 0.22, 0.22], font: DejaVu Serif}
  - {text: "<b>V</b><sub>⊥</sub>", anchor: V_perp_mid, offset: [-34, 6], size: 26, color: [0.4, 0.02, 0.2], font: DejaVu Serif}
  - {text: {en: "φ = {phi*smoothstep(t/ease):.0f}°", uk: "φ = {phi*smoothstep(t/ease):.0f}°"}, anchor: ghost_tip, offset: [16, 12], size: 24, color: [0.15, 0.15, 0.17], font: DejaVu Serif}
  - {text: "2φ = {2*phi*smoothstep(t/ease):.0f}°", anchor: arc_label, offset: [-10, -40], size: 26, color: [0.22, 0.03, 0.4], font: DejaVu Serif}
  - {text: {en: "grey: <b>V</b> turned by φ only", uk: "сіра: <b>V</b>, повернутий лише на φ"}, at: [936, 496], align: right, size: 24, color: [0.15, 0.15, 0.17], font: DejaVu Serif}
  - {text: "<i>x</i>", anchor: world_x, offset: [6, -16], size: 24, color: [0.45, 0.02, 0.01], font: DejaVu Serif}
  - {text: "<i>y</i>", anchor: world_y, offset: [8, -20], size: 24, color: [0.02, 0.25, 0.03], font: DejaVu Serif}
  - {text: "<i>z</i>", anchor: world_z, offset: [6, -4], size: 24, color: [0.01, 0.06, 0.45], font: DejaVu Serif}
