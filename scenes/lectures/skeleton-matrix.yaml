# Lecture: skeletal animation keeps each bone as (quaternion, scale, translation) and
# composes them as one matrix.
#
#   M = T(t) · R(q) · S(s)        (scale, then rotate, then translate)
#   M_world(forearm) = M_upper · M_forearm
#
# Two bones, each stored as its parent-relative (q, s, t): the upper arm at the
# shoulder t1, turned by a1 about z and scaled by s1; the forearm at t2 = (0, 2.0, 0) in
# the upper arm's frame (its end), turned by a2 and scaled by s2. The captions print
# both bones' (q, s, t) and the forearm's world matrix M_upper · M_forearm, worked out by
# hand from them, live; beside it the renderer's own q(forearm) and pos(forearm) (the
# matrix's last column), which must agree (a test checks it). In the animation the
# shoulder turns during the first two seconds, the elbow from 1 s to 3 s.
#
# Still:     quatray render scenes/lectures/skeleton-matrix.yaml
# Animation: quatray animate scenes/lectures/skeleton-matrix.yaml --gif out/skeleton-matrix.gif
#
# Knobs: --set a1=30 --set a2=90 (the joints' angles about z, −180 to 180 degrees),
#        --set s1=1.2 --set s2=0.6 (the bones' uniform scales, 0.3 to 1.5),
#        --set t1x=-3 --set t1y=-1 (the shoulder's position).
format: 1
include: [common/style.yaml]

params:
  a1: {value: -40, min: -180, max: 180, step: 1, label: "shoulder angle (degrees about z)"}
  a2: {value: 70, min: -180, max: 180, step: 1, label: "elbow angle (degrees about z)"}
  s1: {value: 1, min: 0.3, max: 1.5, step: 0.05, label: "upper arm's scale"}
  s2: {value: 0.8, min: 0.3, max: 1.5, step: 0.05, label: "forearm's scale"}
  t1x: {value: -3.6, min: -4, max: 4, step: 0.1, label: "shoulder x"}
  t1y: {value: -1.6, min: -3, max: 3, step: 0.1, label: "shoulder y"}

output: {width: 960, height: 540, samples: 16, time: 3.5}
animation: {duration: 4, fps: 12}
check: {width: 480, frames: [12, 24, 42]}

camera: {position: [0, 0, 14], look_at: [0, 0, 0], fov: 30}
ambient: 0.3
lights:
  - {type: directional, direction: [-0.4, -0.6, -1], intensity: 0.8, shadows: false}
  - {type: point, position: [-2, 4, 8], intensity: 14, shadows: false}

materials:
  upper: {color: [0.95, 0.45, 0.03], specular: 0.4}
  fore: {color: [0.45, 0.12, 0.75], specular: 0.4}
  joint: {color: [0.2, 0.2, 0.24], specular: 0.5}

shapes:
  bone: {type: box, size: [0.34, 2.0, 0.34]}
  joint: {type: sphere, radius: 0.26}
  frame: {type: axes, length: 0.9, radius: 0.03}

nodes:
  - name: upper
    translate: ["=t1x", "=t1y", 0]
    rotate: {axis: [0, 0, 1], angle: "=a1*smoothstep(t/2)"}
    scale: "=s1"
    children:
      - {shape: joint, material: joint}
      - {shape: frame}
      - {shape: bone, material: upper, translate: [0, 1.0, 0]}
      - name: fore
        translate: [0, 2.0, 0]
        rotate: {axis: [0, 0, 1], angle: "=a2*smoothstep((t - 1)/2)"}
        scale: "=s2"
        children:
          - {shape: joint, material: joint}
          - {shape: frame}
          - {shape: bone, material: fore, translate: [0, 1.0, 0]}
          - {name: hand, translate: [0, 2.0, 0], children: [{shape: joint, material: joint, scale: 0.6}]}

labels:
  - {text: {en: "A bone is (<i>q</i>, <i>s</i>, <b>t</b>); the chain is one matrix", uk: "Кістка — це (<i>q</i>, <i>s</i>, <b>t</b>); ланцюг — одна матриця"}, at: [24, 8], size: 30, color: [0, 0, 0], font: DejaVu Serif}
  - {text: {en: "upper: <i>q</i> = [{cosd(a1*smoothstep(t/2)/2):.3f}, 0, 0, {sind(a1*smoothstep(t/2)/2):.3f}],  <i>s</i> = {s1:.2f},  <b>t</b> = ({t1x:.1f}, {t1y:.1f}, 0)",
            uk: "плече: <i>q</i> = [{cosd(a1*smoothstep(t/2)/2):.3f}, 0, 0, {sind(a1*smoothstep(t/2)/2):.3f}],  <i>s</i> = {s1:.2f},  <b>t</b> = ({t1x:.1f}, {t1y:.1f}, 0)"},
     at: [24, 54], size: 24, color: [0.5, 0.2, 0.0], font: DejaVu Serif}
  - {text: {en: "forearm: <i>q</i> = [{cosd(a2*smoothstep((t - 1)/2)/2):.3f}, 0, 0, {sind(a2*smoothstep((t - 1)/2)/2):.3f}],  <i>s</i> = {s2:.2f},  <b>t</b> = (0, 2, 0)",
            uk: "передпліччя: <i>q</i> = [{cosd(a2*smoothstep((t - 1)/2)/2):.3f}, 0, 0, {sind(a2*smoothstep((t - 1)/2)/2):.3f}],  <i>s</i> = {s2:.2f},  <b>t</b> = (0, 2, 0)"},
     at: [24, 88], size: 24, color: [0.22, 0.03, 0.4], font: DejaVu Serif}
  - {text: "<i>M</i> = <i>T</i>(<b>t</b>) <i>R</i>(<i>q</i>) <i>S</i>(<i>s</i>)", at: [560, 160], size: 26, color: [0.03, 0.03, 0.04], font: DejaVu Serif}
  - {text: {en: "forearm in the world:\n<i>M</i><sub>upper</sub> <i>M</i><sub>forearm</sub> =", uk: "передпліччя у світі:\n<i>M</i><sub>плече</sub> <i>M</i><sub>передпл.</sub> ="},
     at: [560, 222], size: 24, color: [0.03, 0.03, 0.04], font: DejaVu Serif}
  - {text: "⎡\n⎢\n⎢\n⎣", at: [560, 300], size: 24, color: [0.03, 0.03, 0.04], font: DejaVu Sans Mono}
  - {text: "{s1*s2*cosd(a1*smoothstep(t/2) + a2*smoothstep((t - 1)/2)):.2f}\n{s1*s2*sind(a1*smoothstep(t/2) + a2*smoothstep((t - 1)/2)):.2f}\n{0:.2f}\n{0:.2f}", at: [656, 300], align: right, size: 24, color: [0.03, 0.03, 0.04], font: DejaVu Sans Mono}
  - {text: "{-s1*s2*sind(a1*smoothstep(t/2) + a2*smoothstep((t - 1)/2)):.2f}\n{s1*s2*cosd(a1*smoothstep(t/2) + a2*smoothstep((t - 1)/2)):.2f}\n{0:.2f}\n{0:.2f}", at: [748, 300], align: right, size: 24, color: [0.03, 0.03, 0.04], font: DejaVu Sans Mono}
  - {text: "{0:.2f}\n{0:.2f}\n{s1*s2:.2f}\n{0:.2f}", at: [840, 300], align: right, size: 24, color: [0.03, 0.03, 0.04], font: DejaVu Sans Mono}
  - {text: "{(t1x - s1*2.0*sind(a1*smoothstep(t/2))):.2f}\n{(t1y + s1*2.0*cosd(a1*smoothstep(t/2))):.2f}\n{0:.2f}\n{1:.2f}", at: [932, 300], align: right, size: 24, color: [0.03, 0.03, 0.04], font: DejaVu Sans Mono}
  - {text: "⎤\n⎥\n⎥\n⎦", at: [938, 300], size: 24, color: [0.03, 0.03, 0.04], font: DejaVu Sans Mono}
  - {text: {en: "the renderer: <i>q</i> = {q(fore):.3f}\nposition = {pos(fore):.2f}", uk: "рендерер: <i>q</i> = {q(fore):.3f}\nположення = {pos(fore):.2f}"},
     at: [936, 440], align: right, size: 24, color: [0.03, 0.03, 0.04], font: DejaVu Serif}
  - {text: {en: "each bone's axes: <span foreground='#b32719'><b>x</b></span> <span foreground='#278930'><b>y</b></span> <span foreground='#1945b3'><b>z</b></span>", uk: "осі кожної кістки: <span foreground='#b32719'><b>x</b></span> <span foreground='#278930'><b>y</b></span> <span foreground='#1945b3'><b>z</b></span>"}, at: [24, 496], size: 24, color: [0.03, 0.03, 0.04]}
  - {text: {en: "shoulder", uk: "плече"}, anchor: upper, offset: [-30, 16], align: right, size: 24, color: [0.02, 0.02, 0.02]}
  - {text: {en: "elbow", uk: "лікоть"}, anchor: fore, offset: [18, 6], size: 24, color: [0.02, 0.02, 0.02]}
  - {text: {en: "hand", uk: "кисть"}, anchor: hand, offset: [16, -30], size: 24, color: [0.02, 0.02, 0.02]}
