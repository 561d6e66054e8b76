# Lecture: rotations do not commute.
#
#   A = 90° about x,  B = 90° about y   (both about the fixed world axes)
#   "A, then B" is the product q_B q_A;  "B, then A" is q_A q_B.
#
# The same object starts in the middle (its own axes: red x, green y, blue z) and is
# turned by A then B on the left, by B then A on the right. The two end poses differ,
# so q_B q_A ≠ q_A q_B. In the animation each turn takes a second: the slerp from
# q_A to q_B q_A is q_B^t q_A, exactly "B applied a fraction t at a time", and that
# is how the turns are written below.
#
# Still (the end poses, t = 2.5 s): quatray render scenes/lectures/composition.yaml
# Animation: quatray animate scenes/lectures/composition.yaml --gif out/composition.gif
#
# Knobs: --set a=45 (the angle of A about x, −180 to 180 degrees) and
#        --set b=45 (the angle of B about y, −180 to 180 degrees).
format: 1
include: [common/style.yaml]

params:
  a: {value: 90, min: -180, max: 180, step: 1, label: "A: degrees about x"}
  b: {value: 90, min: -180, max: 180, step: 1, label: "B: degrees about y"}

output: {width: 960, height: 540, samples: 16, time: 2.5}
animation: {duration: 3, fps: 12}
check: {width: 480, frames: [6, 18, 30]}

camera: {position: [0, 2.8, 13], look_at: [0, -0.1, 0], fov: 29}
background: {top: [0.97, 0.97, 0.99], bottom: [0.83, 0.86, 0.9]}
ambient: 0.2
lights:
  - {type: directional, direction: [-1, -2.5, -2], intensity: 0.9}
  - {type: point, position: [0, 5, 9], intensity: 20, shadows: false}

materials:
  floor: {color: [0.9, 0.9, 0.92], color2: [0.8, 0.82, 0.86], pattern: checker, scale: 1}
  body: {color: [0.95, 0.93, 0.88], color2: [0.95, 0.45, 0.03], pattern: checker, scale: 1.5, specular: 0.3}
  start: {color: [0.8, 0.8, 0.8], color2: [0.45, 0.45, 0.5], pattern: checker, scale: 1.5}

shapes:
  body: {type: box, size: [1.2, 1.6, 0.8]}
  frame: {type: axes, length: 1.35, radius: 0.045}

nodes:
  - {name: floor, shape: plane, translate: [0, -1.7, 0], scale: 2, material: floor}

  - name: start
    translate: [0, 0, 0]
    children:
      - {shape: body, material: body}
      - {shape: frame}
      - {name: start_x, translate: [1.35, 0, 0]}
      - {name: start_y, translate: [0, 1.35, 0]}
      - {name: start_z, translate: [0, 0, 1.35]}

  # Each turn is applied a smooth fraction at a time: A during the first second, B
  # during the next. A list of rotations is applied first to last, so the left one is
  # q_B(b·s(t − 1)) q_A(a·s(t)), s the smoothstep: q_B q_A from t = 2 on.
  - name: a_then_b                # q_B q_A: A about x first, then B about y
    translate: [-3.4, 0, 0]
    rotate: [{axis: [1, 0, 0], angle: "=a*smoothstep(t)"}, {axis: [0, 1, 0], angle: "=b*smoothstep(t - 1)"}]
    children:
      - {shape: body, material: body}
      - {shape: frame}
      - {name: a_then_b_x, translate: [1.35, 0, 0]}
      - {name: a_then_b_y, translate: [0, 1.35, 0]}
      - {name: a_then_b_z, translate: [0, 0, 1.35]}

  - name: b_then_a                # q_A q_B: B about y first, then A about x
    translate: [3.4, 0, 0]
    rotate: [{axis: [0, 1, 0], angle: "=b*smoothstep(t)"}, {axis: [1, 0, 0], angle: "=a*smoothstep(t - 1)"}]
    children:
      - {shape: body, material: body}
      - {shape: frame}
      - {name: b_then_a_x, translate: [1.35, 0, 0]}
      - {name: b_then_a_y, translate: [0, 1.35, 0]}
      - {name: b_then_a_z, translate: [0, 0, 1.35]}

  # Anchors for the captions, under each object.
  - {name: left_caption, translate: [-3.4, -1.7, 1.2]}
  - {name: middle_caption, translate: [0, -1.7, 1.2]}
  - {name: right_caption, translate: [3.4, -1.7, 1.2]}

labels:
  - {text: "<i>e</i><sup><b>j</b>β/2</sup> <i>e</i><sup><b>i</b>α/2</sup> ≠ <i>e</i><sup><b>i</b>α/2</sup> <i>e</i><sup><b>j</b>β/2</sup>",
     at: [480, 8], align: center, size: 40, color: [0, 0, 0], font: DejaVu Serif}
  - {text: {en: "<i>A</i> = α = {a:.0f}° about <i>x</i> (<b>U</b><sub>1</sub> = <b>i</b>),  <i>B</i> = β = {b:.0f}° about <i>y</i> (<b>U</b><sub>2</sub> = <b>j</b>)\nboth turns: <b>V</b> ↦ <i>e</i><sup><b>U</b><sub>2</sub>β/2</sup> <i>e</i><sup><b>U</b><sub>1</sub>α/2</sup> <b>V</b> <i>e</i><sup>−<b>U</b><sub>1</sub>α/2</sup> <i>e</i><sup>−<b>U</b><sub>2</sub>β/2</sup>",
            uk: "<i>A</i> = α = {a:.0f}° навколо <i>x</i> (<b>U</b><sub>1</sub> = <b>i</b>),  <i>B</i> = β = {b:.0f}° навколо <i>y</i> (<b>U</b><sub>2</sub> = <b>j</b>)\nобидва повороти: <b>V</b> ↦ <i>e</i><sup><b>U</b><sub>2</sub>β/2</sup> <i>e</i><sup><b>U</b><sub>1</sub>α/2</sup> <b>V</b> <i>e</i><sup>−<b>U</b><sub>1</sub>α/2</sup> <i>e</i><sup>−<b>U</b><sub>2</sub>β/2</sup>"},
     at: [480, 64], align: center, size: 24, color: [0.03, 0.03, 0.04], font: DejaVu Serif}
  - {text: "<i>x</i>", anchor: start_x, offset: [4, -30], size: 26, color: [0.45, 0.02, 0.01], font: DejaVu Serif}
  - {text: "<i>y</i>", anchor: start_y, offset: [8, -20], size: 26, color: [0.02, 0.25, 0.03], font: DejaVu Serif}
  - {text: "<i>z</i>", anchor: start_z, offset: [-26, -8], size: 26, color: [0.01, 0.06, 0.45], font: DejaVu Serif}
  - {text: {en: "<i>A</i>, then <i>B</i>:  <i>q</i><sub>B</sub><i>q</i><sub>A</sub>\n= {q(a_then_b):.2f}", uk: "<i>A</i>, потім <i>B</i>:  <i>q</i><sub>B</sub><i>q</i><sub>A</sub>\n= {q(a_then_b):.2f}"}, anchor: left_caption,
     align: center, offset: [0, 8], size: 24, color: [0, 0, 0], font: DejaVu Serif}
  - {text: {en: "start", uk: "початок"}, anchor: middle_caption, align: center, offset: [0, 8], size: 24, color: [0.05, 0.05, 0.06]}
  - {text: {en: "<i>B</i>, then <i>A</i>:  <i>q</i><sub>A</sub><i>q</i><sub>B</sub>\n= {q(b_then_a):.2f}", uk: "<i>B</i>, потім <i>A</i>:  <i>q</i><sub>A</sub><i>q</i><sub>B</sub>\n= {q(b_then_a):.2f}"}, anchor: right_caption,
     align: center, offset: [0, 8], size: 24, color: [0, 0, 0], font: DejaVu Serif}
  # Where each turned object's x, y, z went.
  - {text: "<i>x</i>", anchor: a_then_b_x, offset: [6, -16], size: 24, color: [0.45, 0.02, 0.01], font: DejaVu Serif}
  - {text: "<i>y</i>", anchor: a_then_b_y, offset: [8, -20], size: 24, color: [0.02, 0.25, 0.03], font: DejaVu Serif}
  - {text: "<i>z</i>", anchor: a_then_b_z, offset: [6, -4], size: 24, color: [0.01, 0.06, 0.45], font: DejaVu Serif}
  - {text: "<i>x</i>", anchor: b_then_a_x, offset: [6, -16], size: 24, color: [0.45, 0.02, 0.01], font: DejaVu Serif}
  - {text: "<i>y</i>", anchor: b_then_a_y, offset: [8, -20], size: 24, color: [0.02, 0.25, 0.03], font: DejaVu Serif}
  - {text: "<i>z</i>", anchor: b_then_a_z, offset: [6, -4], size: 24, color: [0.01, 0.06, 0.45], font: DejaVu Serif}
