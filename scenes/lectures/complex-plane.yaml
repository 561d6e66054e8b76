# Lecture: the complex plane, the case quaternions generalise.
#
# Multiplying by the unit complex number e^(iφ) = cos φ + i sin φ turns every point
# of the plane by φ about 0: z ↦ e^(iφ) z. Here the plane is the xy plane (real
# axis right, imaginary axis up) and φ = 50°: the arrow z (at arg z = 20°) and the
# letter F turn together, rigidly, about the normal k.
#
# Quaternions do the same in space: for a vector v in the plane perpendicular to a
# unit axis k, the sandwich with q = e^(kφ/2) gives q v q⁻¹ = e^(kφ) v, the complex
# multiplication again. The turn below is written as that quaternion:
# q = cos(φ/2) + k sin(φ/2), [0.906, 0, 0, 0.423] at φ = 50°.
#
# Still:     quatray render scenes/lectures/complex-plane.yaml
# Animation: quatray animate scenes/lectures/complex-plane.yaml --gif out/complex-plane.gif
#            (φ grows from 0 to 50° in 2.5 s)
#
# Knobs: --set phi=120 (the angle φ of e^(iφ), −180 to 180 degrees),
#        --set arg=60 (arg z, the angle of the arrow z, 0 to 360 degrees) and
#        --set ease=4 (seconds φ takes to grow from 0 to its value; the still, 1 s
#        later, and the animation's length follow it).
format: 1
include: [common/style.yaml]

params:
  phi: {value: 50, min: -180, max: 180, step: 1, label: "φ (degrees)"}
  arg: {value: 20, min: 0, max: 360, step: 1, label: "arg z (degrees)"}
  ease: {value: 2.5, min: 0.1, max: 10, step: 0.1, label: "seconds to grow φ"}

output: {width: 960, height: 540, samples: 16, time: "=ease + 1"}
animation: {duration: "=ease + 1", fps: 12}
check: {width: 480, frames: [10, 20, 41]}

camera: {position: [0.9, 0.6, 10], look_at: [0.9, 0.6, 0], projection: orthographic, height: 7.6}
background: {top: [0.97, 0.97, 0.99], bottom: [0.88, 0.9, 0.93]}
ambient: 0.35
lights:
  - {type: directional, direction: [-0.3, -0.5, -1], intensity: 0.7}

materials:
  plane: {color: [0.96, 0.96, 0.97], color2: [0.89, 0.9, 0.93], pattern: checker, scale: 1}
  axis: {color: [0.2, 0.2, 0.24]}
  circle: {color: [0.45, 0.47, 0.52]}

shapes:
  grid: {type: box, size: [7.6, 7.6, 0.02]}
  axis: {type: arrow, length: 3.3, radius: 0.02}
  unit_circle: {type: torus, major: 2.4, minor: 0.012}   # |z| = 1 (one unit = 2.4)
  z: {type: arrow, length: 2.4, radius: 0.045}
  bar: {type: box, size: [1, 1, 0.06]}
  bead: {type: sphere, radius: 0.04}
  grid_line: {type: box, size: [4.8, 0.025, 0.01]}

nodes:
  - {name: grid, shape: grid, material: plane, translate: [0, 0, -0.08]}
  - {name: real_axis, shape: axis, material: axis_x, translate: [-3.3, 0, 0], rotate: {axis: [0, 0, 1], angle: -90}, scale: [1, 2, 1],
     children: [{name: real_tip, translate: [0, 3.3, 0]}]}
  - {name: imaginary_axis, shape: axis, material: axis_y, translate: [0, -3.3, 0], scale: [1, 2, 1],
     children: [{name: imaginary_tip, translate: [0, 3.3, 0]}]}
  - {name: circle, shape: unit_circle, material: circle, rotate: {axis: [1, 0, 0], angle: 90}}

  # z = e^(i arg z) (the arrow, along +y, tipped by arg z − 90°) and an F, before the
  # turn (pale) ...
  - name: before
    material: before
    children:
      - {name: z_arrow, shape: z, rotate: {axis: [0, 0, 1], angle: "=arg - 90"}, children: [{name: z_tip, translate: [0, 2.4, 0]}]}
      - name: letter_F
        translate: [-2.0, -0.3, 0]
        children:
          - {shape: bar, translate: [0, 0, 0], scale: [0.22, 1.3, 1]}       # the stem
          - {shape: bar, translate: [0.35, 0.54, 0], scale: [0.7, 0.22, 1]} # the top arm
          - {shape: bar, translate: [0.25, 0.05, 0], scale: [0.5, 0.2, 1]}  # the middle arm

  # ... and after multiplying by e^(iφ): the quaternion e^(kφ/2) = cos(φ/2) + k sin(φ/2),
  # φ growing smoothly from 0.
  - name: after
    rotate: {quaternion: ["=cosd(phi/2*smoothstep(t/ease))", 0, 0, "=sind(phi/2*smoothstep(t/ease))"]}
    translate: [0, 0, 0.02]
    material: after
    children:
      # The plane itself turns: the square |Re|, |Im| ≤ 1 as grid lines half a unit apart.
      - {shape: grid_line, translate: [0, -2.4, -0.05]}
      - {shape: grid_line, translate: [0, -1.2, -0.05]}
      - {shape: grid_line, translate: [0, 1.2, -0.05]}
      - {shape: grid_line, translate: [0, 2.4, -0.05]}
      - {shape: grid_line, translate: [-2.4, 0, -0.05], rotate: {axis: [0, 0, 1], angle: 90}}
      - {shape: grid_line, translate: [-1.2, 0, -0.05], rotate: {axis: [0, 0, 1], angle: 90}}
      - {shape: grid_line, translate: [1.2, 0, -0.05], rotate: {axis: [0, 0, 1], angle: 90}}
      - {shape: grid_line, translate: [2.4, 0, -0.05], rotate: {axis: [0, 0, 1], angle: 90}}
      - {name: turned_z, shape: z, rotate: {axis: [0, 0, 1], angle: "=arg - 90"}, children: [{name: turned_tip, translate: [0, 2.4, 0]}]}
      - name: turned_F
        translate: [-2.0, -0.3, 0]
        children:
          - {shape: bar, translate: [0, 0, 0], scale: [0.22, 1.3, 1]}
          - {shape: bar, translate: [0.35, 0.54, 0], scale: [0.7, 0.22, 1]}
          - {shape: bar, translate: [0.25, 0.05, 0], scale: [0.5, 0.2, 1]}

  # The arc z's tip has swept so far: arg z to arg z + φ, a bead every φ/10.
  - name: arc
    material: after
    children:
      - {rotate: {axis: [0, 0, 1], angle: "=arg + phi*smoothstep(t/ease)*1/10"}, children: [{shape: bead, translate: [2.4, 0, 0]}]}
      - {rotate: {axis: [0, 0, 1], angle: "=arg + phi*smoothstep(t/ease)*2/10"}, children: [{shape: bead, translate: [2.4, 0, 0]}]}
      - {rotate: {axis: [0, 0, 1], angle: "=arg + phi*smoothstep(t/ease)*3/10"}, children: [{shape: bead, translate: [2.4, 0, 0]}]}
      - {rotate: {axis: [0, 0, 1], angle: "=arg + phi*smoothstep(t/ease)*4/10"}, children: [{shape: bead, translate: [2.4, 0, 0]}]}
      - {rotate: {axis: [0, 0, 1], angle: "=arg + phi*smoothstep(t/ease)*5/10"}, children: [{shape: bead, translate: [2.4, 0, 0]}]}
      - {rotate: {axis: [0, 0, 1], angle: "=arg + phi*smoothstep(t/ease)*6/10"}, children: [{shape: bead, translate: [2.4, 0, 0]}]}
      - {rotate: {axis: [0, 0, 1], angle: "=arg + phi*smoothstep(t/ease)*7/10"}, children: [{shape: bead, translate: [2.4, 0, 0]}]}
      - {rotate: {axis: [0, 0, 1], angle: "=arg + phi*smoothstep(t/ease)*8/10"}, children: [{shape: bead, translate: [2.4, 0, 0]}]}
      - {rotate: {axis: [0, 0, 1], angle: "=arg + phi*smoothstep(t/ease)*9/10"}, children: [{shape: bead, translate: [2.4, 0, 0]}]}
  - {name: arc_label_at, rotate: {axis: [0, 0, 1], angle: "=arg + phi*smoothstep(t/ease)/2"}, children: [{name: arc_mid, translate: [2.4, 0, 0]}]}

labels:
  - {text: {en: "Multiplying by <i>e</i><sup><i>iφ</i></sup> turns the whole plane by φ", uk: "Множення на <i>e</i><sup><i>iφ</i></sup> повертає всю площину на φ"},
     at: [24, 12], size: 30, color: [0, 0, 0], font: DejaVu Serif}
  - {text: "φ = {phi*smoothstep(t/ease):.0f}°:  <i>z</i> ↦ <i>e</i><sup><i>iφ</i></sup><i>z</i>", at: [24, 56], size: 26, color: [0, 0, 0], font: DejaVu Serif}
  - {text: {en: "In space, for <i>v</i> ⟂ <b>k</b>:\n<i>q v q</i><sup>−1</sup> = <i>e</i><sup><b>k</b>φ</sup><i>v</i>,  <i>q</i> = <i>e</i><sup><b>k</b>φ/2</sup>\n= [{cosd(phi*smoothstep(t/ease)/2):.3f}, 0, 0, {sind(phi*smoothstep(t/ease)/2):.3f}]",
            uk: "У просторі, для <i>v</i> ⟂ <b>k</b>:\n<i>q v q</i><sup>−1</sup> = <i>e</i><sup><b>k</b>φ</sup><i>v</i>,  <i>q</i> = <i>e</i><sup><b>k</b>φ/2</sup>\n= [{cosd(phi*smoothstep(t/ease)/2):.3f}, 0, 0, {sind(phi*smoothstep(t/ease)/2):.3f}]"},
     at: [940, 400], align: right, size: 24, color: [0.02, 0.02, 0.03], font: DejaVu Serif}
  - {text: "Re (<i>x</i>)", anchor: real_tip, offset: [-62, 8], size: 24, color: [0.45, 0.02, 0.01], font: DejaVu Serif}
  - {text: "Im (<i>y</i>)", anchor: imaginary_tip, offset: [10, -4], size: 24, color: [0.02, 0.25, 0.03], font: DejaVu Serif}
  - {text: "<i>z</i>", anchor: z_tip, offset: [10, -12], size: 28, color: [0.5, 0.2, 0.0], font: DejaVu Serif}
  - {text: "<i>e</i><sup><i>iφ</i></sup><i>z</i>", anchor: turned_tip, offset: [-34, -40], size: 28, color: [0.22, 0.03, 0.4], font: DejaVu Serif}
  - {text: "φ", anchor: arc_mid, offset: [8, -8], size: 26, color: [0.22, 0.03, 0.4], font: DejaVu Serif}
