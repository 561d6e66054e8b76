# Lecture: Hamilton's rules as turns of the basis.
#
#   i² = j² = k² = ijk = −1,   ij = k, jk = i, ki = j,   ji = −k, kj = −i, ik = −j
#
# The unit quaternion i = cos 90° + i sin 90° turns space by 180° about x (q v q⁻¹
# turns by twice the angle written in q), j by 180° about y, k by 180° about z.
# Products are turns one after the other, the right factor first: ij is "turn by j,
# then by i". The frames show it:
#   - j, then i: the frame ends turned by 180° about z, and the product is k;
#   - i, then j: the same pose, but the product is ji = −k (q and −q are one rotation:
#     the sign is what the order changes, the pose is not);
#   - i, then i: the frame is back where it started, and i² = −1 (a full turn is −1,
#     two full turns are 1).
# Each caption prints the product the renderer composed, q(node), at the moment drawn.
#
# Still:     quatray render scenes/lectures/hamilton.yaml
# Animation: quatray animate scenes/lectures/hamilton.yaml --gif out/hamilton.gif
#            (the first turn during the first second, the second during the next)
#
# Top left: the basis, i, j, k along x, y, z.
#
# Knobs: --set half=45 (the half angle of each factor, e^(i·half) = cos + i sin: 90
#        gives Hamilton's units, 45 quarter turns whose products differ in pose too).
format: 1
include: [common/style.yaml]

params:
  half: {value: 90, min: 0, max: 90, step: 1, label: "half angle of each unit (degrees; 90: i, j, k)"}

output: {width: 960, height: 540, samples: 16, time: 2.5}
animation: {duration: 3, fps: 12}
check: {width: 480, frames: [6, 18, 30]}

camera: {position: [0, 2.8, 14], look_at: [0, -0.3, 0], fov: 29}
ambient: 0.2
lights:
  - {type: directional, direction: [-1, -2.5, -2], intensity: 0.9}
  - {type: point, position: [0, 5, 9], intensity: 20, shadows: false}

materials:
  body: {color: [0.95, 0.93, 0.88], color2: [0.95, 0.45, 0.03], pattern: checker, scale: 1.5, specular: 0.3}
  floor_grey: {color: [0.9, 0.9, 0.92], color2: [0.8, 0.82, 0.86], pattern: checker, scale: 1}

shapes:
  body: {type: box, size: [0.9, 1.2, 0.6]}
  frame: {type: axes, length: 1.1, radius: 0.045}

nodes:
  - {name: floor, shape: plane, translate: [0, -1.7, 0], scale: 2, material: floor_grey}

  # The basis, small, at the top left: i, j, k along x, y, z.
  - name: start
    translate: [-5.7, 1.2, 0]
    scale: 0.7
    children:
      - {shape: frame}
      - {name: start_x, translate: [1.1, 0, 0]}
      - {name: start_y, translate: [0, 1.1, 0]}
      - {name: start_z, translate: [0, 0, 1.1]}

  # Each factor e^(U·half) is a turn by 2·half about U, applied a smooth fraction at a
  # time; a list of rotations is applied first to last, so [j, i] is the product i j.
  - name: j_then_i
    translate: [-3.7, -0.2, 0]
    rotate: [{axis: [0, 1, 0], angle: "=2*half*smoothstep(t)"}, {axis: [1, 0, 0], angle: "=2*half*smoothstep(t - 1)"}]
    children:
      - {shape: body, material: body}
      - {shape: frame}
      - {name: j_then_i_x, translate: [1.1, 0, 0]}
      - {name: j_then_i_y, translate: [0, 1.1, 0]}
      - {name: j_then_i_z, translate: [0, 0, 1.1]}
  - name: i_then_j
    translate: [0, -0.2, 0]
    rotate: [{axis: [1, 0, 0], angle: "=2*half*smoothstep(t)"}, {axis: [0, 1, 0], angle: "=2*half*smoothstep(t - 1)"}]
    children:
      - {shape: body, material: body}
      - {shape: frame}
      - {name: i_then_j_x, translate: [1.1, 0, 0]}
      - {name: i_then_j_y, translate: [0, 1.1, 0]}
      - {name: i_then_j_z, translate: [0, 0, 1.1]}
  - name: i_then_i
    translate: [3.7, -0.2, 0]
    rotate: [{axis: [1, 0, 0], angle: "=2*half*smoothstep(t)"}, {axis: [1, 0, 0], angle: "=2*half*smoothstep(t - 1)"}]
    children:
      - {shape: body, material: body}
      - {shape: frame}
      - {name: i_then_i_x, translate: [1.1, 0, 0]}
      - {name: i_then_i_y, translate: [0, 1.1, 0]}
      - {name: i_then_i_z, translate: [0, 0, 1.1]}

  - {name: ji_caption, translate: [-3.7, -1.7, 1.3]}
  - {name: ij_caption, translate: [0, -1.7, 1.3]}
  - {name: ii_caption, translate: [3.7, -1.7, 1.3]}

labels:
  - {text: "<b>i</b><sup>2</sup> = <b>j</b><sup>2</sup> = <b>k</b><sup>2</sup> = <b>ijk</b> = −1",
     at: [480, 6], align: center, size: 38, color: [0, 0, 0], font: DejaVu Serif}
  - {text: "<b>ij</b> = <b>k</b>,  <b>jk</b> = <b>i</b>,  <b>ki</b> = <b>j</b>;    <b>ji</b> = −<b>k</b>,  <b>kj</b> = −<b>i</b>,  <b>ik</b> = −<b>j</b>",
     at: [480, 58], align: center, size: 26, color: [0.03, 0.03, 0.04], font: DejaVu Serif}
  - {text: {en: "<b>i</b> = cos 90° + <b>i</b> sin 90° turns by 180° about <i>x</i>\n(<b>j</b> about <i>y</i>, <b>k</b> about <i>z</i>); the right factor acts first",
            uk: "<b>i</b> = cos 90° + <b>i</b> sin 90° — поворот на 180° навколо <i>x</i>\n(<b>j</b> — навколо <i>y</i>, <b>k</b> — <i>z</i>); першим діє правий множник"},
     at: [940, 98], align: right, size: 24, color: [0.03, 0.03, 0.04], font: DejaVu Serif}
  - {text: "<i>x</i> (<b>i</b>)", anchor: start_x, offset: [4, -30], size: 24, color: [0.45, 0.02, 0.01], font: DejaVu Serif}
  - {text: "<i>y</i> (<b>j</b>)", anchor: start_y, offset: [8, -22], size: 24, color: [0.02, 0.25, 0.03], font: DejaVu Serif}
  - {text: "<i>z</i> (<b>k</b>)", anchor: start_z, offset: [6, 2], size: 24, color: [0.01, 0.06, 0.45], font: DejaVu Serif}
  - {text: {en: "<b>j</b>, then <b>i</b>: <b>ij</b>\n= {q(j_then_i):.1f}", uk: "<b>j</b>, потім <b>i</b>: <b>ij</b>\n= {q(j_then_i):.1f}"},
     anchor: ji_caption, align: center, size: 24, color: [0, 0, 0], font: DejaVu Serif}
  - {text: {en: "<b>i</b>, then <b>j</b>: <b>ji</b>\n= {q(i_then_j):.1f}", uk: "<b>i</b>, потім <b>j</b>: <b>ji</b>\n= {q(i_then_j):.1f}"},
     anchor: ij_caption, align: center, size: 24, color: [0, 0, 0], font: DejaVu Serif}
  - {text: {en: "<b>i</b>, then <b>i</b>: <b>i</b><sup>2</sup>\n= {q(i_then_i):.1f}", uk: "<b>i</b>, потім <b>i</b>: <b>i</b><sup>2</sup>\n= {q(i_then_i):.1f}"},
     anchor: ii_caption, align: center, size: 24, color: [0, 0, 0], font: DejaVu Serif}
  # Where each turned frame's x, y, z went.
  - {text: "<i>x</i>", anchor: j_then_i_x, offset: [-6, -34], size: 24, color: [0.45, 0.02, 0.01], font: DejaVu Serif}
  - {text: "<i>y</i>", anchor: j_then_i_y, offset: [8, -20], size: 24, color: [0.02, 0.25, 0.03], font: DejaVu Serif}
  - {text: "<i>z</i>", anchor: j_then_i_z, offset: [6, -4], size: 24, color: [0.01, 0.06, 0.45], font: DejaVu Serif}
  - {text: "<i>x</i>", anchor: i_then_j_x, offset: [-6, -34], size: 24, color: [0.45, 0.02, 0.01], font: DejaVu Serif}
  - {text: "<i>y</i>", anchor: i_then_j_y, offset: [8, -20], size: 24, color: [0.02, 0.25, 0.03], font: DejaVu Serif}
  - {text: "<i>z</i>", anchor: i_then_j_z, offset: [6, -4], size: 24, color: [0.01, 0.06, 0.45], font: DejaVu Serif}
  - {text: "<i>x</i>", anchor: i_then_i_x, offset: [-6, -34], size: 24, color: [0.45, 0.02, 0.01], font: DejaVu Serif}
  - {text: "<i>y</i>", anchor: i_then_i_y, offset: [8, -20], size: 24, color: [0.02, 0.25, 0.03], font: DejaVu Serif}
  - {text: "<i>z</i>", anchor: i_then_i_z, offset: [6, -4], size: 24, color: [0.01, 0.06, 0.45], font: DejaVu Serif}
