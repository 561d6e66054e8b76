# Lecture: a quaternion as a pair of complex numbers.
#
#   Q = s + a i + b j + c k = (s + a i) + (b + c i) j = z1 + z2 j
#
# since (c i) j = c (i j) = c k. Left, z1 = s + a i in its complex plane (real axis 1,
# imaginary axis i, red as x); right, z2 = b + c i in its own, whose real part is the
# coefficient of j (green, as y) and whose imaginary part that of k (blue, as z): the
# axis colours name the quaternion unit each number multiplies. The unit circles are
# |z| = 1; one unit is 1.8 scene units.
#
# Still: quatray render scenes/lectures/complex-pair.yaml
#
# Knobs: --set s=0.3 --set a=0.8 --set b=-0.5 --set c=0.6: the four numbers of Q, each
#        −1.2 to 1.2 (a zero z draws as a dot). A label sits left of its arrow's tip
#        when the arrow points left.
format: 1
include: [common/style.yaml]

params:
  s: {value: 0.8, min: -1.2, max: 1.2, step: 0.05, label: "s"}
  a: {value: 0.5, min: -1.2, max: 1.2, step: 0.05, label: "a (i)"}
  b: {value: -0.4, min: -1.2, max: 1.2, step: 0.05, label: "b (j)"}
  c: {value: 0.9, min: -1.2, max: 1.2, step: 0.05, label: "c (k)"}

output: {width: 960, height: 540, samples: 16}
check: {width: 480}

camera: {position: [0, 0.3, 10], look_at: [0, 0.3, 0], projection: orthographic, height: 7.8}
ambient: 0.35
lights:
  - {type: directional, direction: [-0.3, -0.5, -1], intensity: 0.7, shadows: false}

shapes:
  axis: {type: arrow, length: 4.8, radius: 0.02}
  unit_circle: {type: torus, major: 1.8, minor: 0.012}
  z1: {type: arrow, length: "=1.8*max(sqrt(s^2 + a^2), 0.01)", radius: 0.045}
  z2: {type: arrow, length: "=1.8*max(sqrt(b^2 + c^2), 0.01)", radius: 0.045}

nodes:
  - name: z1_plane
    translate: [-3.3, -0.2, 0]
    children:
      - {shape: unit_circle, material: guide, rotate: {axis: [1, 0, 0], angle: 90}}
      - {shape: axis, material: axis_u, translate: [-2.4, 0, 0], rotate: {axis: [0, 0, 1], angle: -90}, children: [{name: z1_plane_re, translate: [0, 4.8, 0]}]}
      - {shape: axis, material: axis_x, translate: [0, -2.4, 0], children: [{name: z1_plane_im, translate: [0, 4.8, 0]}]}
      - name: z1
        shape: z1
        material: before
        rotate: {axis: [0, 0, 1], angle: "=atan2d(a, s) - 90"}
        translate: [0, 0, 0.05]
        children: [{name: z1_tip, translate: [0, "=1.8*max(sqrt(s^2 + a^2), 0.01)", 0]}]
  - name: z2_plane
    translate: [3.3, -0.2, 0]
    children:
      - {shape: unit_circle, material: guide, rotate: {axis: [1, 0, 0], angle: 90}}
      - {shape: axis, material: axis_y, translate: [-2.4, 0, 0], rotate: {axis: [0, 0, 1], angle: -90}, children: [{name: z2_plane_re, translate: [0, 4.8, 0]}]}
      - {shape: axis, material: axis_z, translate: [0, -2.4, 0], children: [{name: z2_plane_im, translate: [0, 4.8, 0]}]}
      - name: z2
        shape: z2
        material: before
        rotate: {axis: [0, 0, 1], angle: "=atan2d(c, b) - 90"}
        translate: [0, 0, 0.05]
        children: [{name: z2_tip, translate: [0, "=1.8*max(sqrt(b^2 + c^2), 0.01)", 0]}]

labels:
  - {text: "<i>Q</i> = <i>s</i> + <i>a</i><b>i</b> + <i>b</i><b>j</b> + <i>c</i><b>k</b> = (<i>s</i> + <i>a</i><b>i</b>) + (<i>b</i> + <i>c</i><b>i</b>)<b>j</b> = <i>z</i><sub>1</sub> + <i>z</i><sub>2</sub><b>j</b>",
     at: [480, 8], align: center, size: 32, color: [0, 0, 0], font: DejaVu Serif}
  - {text: {en: "since (<i>c</i><b>i</b>)<b>j</b> = <i>c</i>(<b>ij</b>) = <i>c</i><b>k</b>:   <i>Q</i> = [{s:.2f}, {a:.2f}, {b:.2f}, {c:.2f}]", uk: "бо (<i>c</i><b>i</b>)<b>j</b> = <i>c</i>(<b>ij</b>) = <i>c</i><b>k</b>:   <i>Q</i> = [{s:.2f}, {a:.2f}, {b:.2f}, {c:.2f}]"},
     at: [480, 56], align: center, size: 26, color: [0.03, 0.03, 0.04], font: DejaVu Serif}
  - {text: "<i>z</i><sub>1</sub> = {s:.2f} + {a:.2f}<b>i</b>", anchor: z1_tip, offset: ["=10 - 250*(0.5 - 0.5*s/max(abs(s), 1e-9))", -34], size: 26, color: [0.5, 0.2, 0.0], font: DejaVu Serif}
  - {text: "<i>z</i><sub>2</sub> = {b:.2f} + {c:.2f}<b>i</b>", anchor: z2_tip, offset: ["=10 - 250*(0.5 - 0.5*b/max(abs(b), 1e-9))", -34], size: 26, color: [0.5, 0.2, 0.0], font: DejaVu Serif}
  - {text: "1", anchor: z1_plane_re, offset: [-16, 6], size: 26, color: [0, 0, 0], font: DejaVu Serif}
  - {text: "<b>i</b>", anchor: z1_plane_im, offset: [10, -4], size: 26, color: [0.45, 0.02, 0.01], font: DejaVu Serif}
  - {text: {en: "Re <i>z</i><sub>2</sub>: × <b>j</b>", uk: "Re <i>z</i><sub>2</sub>: × <b>j</b>"}, anchor: z2_plane_re, offset: [-120, 8], size: 24, color: [0.02, 0.25, 0.03], font: DejaVu Serif}
  - {text: {en: "Im <i>z</i><sub>2</sub>: × <b>k</b>", uk: "Im <i>z</i><sub>2</sub>: × <b>k</b>"}, anchor: z2_plane_im, offset: [10, -4], size: 24, color: [0.01, 0.06, 0.45], font: DejaVu Serif}
