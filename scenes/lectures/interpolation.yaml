# Lecture: one object, the same three keys, five ways to interpolate between them.
#
# Keys: at 0 s no rotation, at 2 s euler [150, 0, 90], at 4 s euler [90, 90, 0].
# - slerp:  the shorter great arc between the quaternions, at constant angular speed.
# - squad:  Shoemake's spline: no jolt in angular velocity as it passes a key.
# - nlerp:  lerp the quaternions, then normalise: slerp's path, faster in the middle.
# - euler:  lerp the three written angles: another path altogether.
# - matrix: lerp the nine matrix entries: not a rotation in between, the object
#           shrinks and shears (at 0.75 s it is visibly flattened).
#
# Still (t = 0.75 s, about a third of the way to the second key):
#   quatray render scenes/lectures/interpolation.yaml
# Animation: quatray animate scenes/lectures/interpolation.yaml --gif out/interpolation.gif
#
# Knobs: the keys' Euler angles (XYZ, degrees, −360 to 360): --set x2=90 --set y2=45
#        --set z2=0 for the key at 2 s, and x4, y4, z4 for the key at 4 s
#        (--set x4=-270: the same key for slerp, squad and nlerp, another path for euler).
format: 1
include: [common/style.yaml]

params:
  x2: {value: 150, min: -360, max: 360, step: 5, label: "key at 2 s: degrees about x"}
  y2: {value: 0, min: -360, max: 360, step: 5, label: "key at 2 s: degrees about y"}
  z2: {value: 90, min: -360, max: 360, step: 5, label: "key at 2 s: degrees about z"}
  x4: {value: 90, min: -360, max: 360, step: 5, label: "key at 4 s: degrees about x"}
  y4: {value: 90, min: -360, max: 360, step: 5, label: "key at 4 s: degrees about y"}
  z4: {value: 0, min: -360, max: 360, step: 5, label: "key at 4 s: degrees about z"}

output: {width: 960, height: 540, samples: 16, time: 0.75}
animation: {duration: 4.5, fps: 12}
check: {width: 480, frames: [9, 24, 40]}

camera: {position: [0, 2.6, 13.5], look_at: [0, -0.35, 0], fov: 36}
background: {top: [0.97, 0.97, 0.99], bottom: [0.83, 0.86, 0.9]}
ambient: 0.2
lights:
  - {type: directional, direction: [-0.6, -1, -1.2], intensity: 0.9}
  - {type: point, position: [0, 4, 9], intensity: 16, shadows: false}

materials:
  # One object five times: one look (the gallery's turned body), told apart by place and caption.
  body: {color: [0.95, 0.93, 0.88], color2: [0.95, 0.45, 0.03], pattern: checker, scale: 2, specular: 0.3}
  floor: {color: [0.9, 0.9, 0.92], color2: [0.8, 0.82, 0.86], pattern: checker, scale: 0.5}

shapes:
  body: {type: box, size: [1.0, 1.6, 0.5]}
  frame: {type: axes, length: 1.1, radius: 0.04}
  floor: {type: plane, size: [40, 30]}

nodes:
  - {name: floor, shape: floor, material: floor, translate: [0, -1.8, 0]}

  - name: slerp
    translate: [-6, 0, 0]
    material: body
    animate:
      interpolation: slerp
      keys: &keys
        - {time: 0, rotate: {euler: [0, 0, 0]}}
        - {time: 2, rotate: {euler: [$x2, $y2, $z2]}}
        - {time: 4, rotate: {euler: [$x4, $y4, $z4]}}
    children: &object [{shape: body}, {shape: frame}]
  - name: squad
    translate: [-3, 0, 0]
    material: body
    animate: {interpolation: squad, keys: *keys}
    children: *object
  - name: nlerp
    translate: [0, 0, 0]
    material: body
    animate: {interpolation: nlerp, keys: *keys}
    children: *object
  - name: euler
    translate: [3, 0, 0]
    material: body
    animate: {interpolation: euler, keys: *keys}
    children: *object
  - name: matrix
    translate: [6, 0, 0]
    material: body
    animate: {interpolation: matrix, keys: *keys}
    children: *object

  - {name: slerp_caption, translate: [-6, -1.8, 1.6]}
  - {name: squad_caption, translate: [-3, -1.8, 1.6]}
  - {name: nlerp_caption, translate: [0, -1.8, 1.6]}
  - {name: euler_caption, translate: [3, -1.8, 1.6]}
  - {name: matrix_caption, translate: [6, -1.8, 1.6]}

labels:
  - {text: {en: "One object, the same keys, five interpolations", uk: "Один об'єкт, ті самі ключі, п'ять інтерполяцій"}, at: [480, 10], align: center, size: 32, color: [0, 0, 0]}
  - {text: {en: "keys: 0 s none,  2 s euler [{x2:.0f}°, {y2:.0f}°, {z2:.0f}°],  4 s euler [{x4:.0f}°, {y4:.0f}°, {z4:.0f}°]",
            uk: "ключі: 0 с немає,  2 с euler [{x2:.0f}°, {y2:.0f}°, {z2:.0f}°],  4 с euler [{x4:.0f}°, {y4:.0f}°, {z4:.0f}°]"}, at: [480, 54],
     align: center, size: 24, color: [0.03, 0.03, 0.04]}
  # The axes legend, each letter in its axis's colour (markup colours are sRGB: the
  # style's axis colours darkened, as the axis letters of every lecture figure).
  - {text: {en: "each object's axes: <span foreground='#b32719'><b>x</b></span> <span foreground='#278930'><b>y</b></span> <span foreground='#1945b3'><b>z</b></span>", uk: "осі кожного об'єкта: <span foreground='#b32719'><b>x</b></span> <span foreground='#278930'><b>y</b></span> <span foreground='#1945b3'><b>z</b></span>"}, at: [480, 90], align: center, size: 24, color: [0.03, 0.03, 0.04]}
  - {text: {en: "<b>slerp</b>\nshortest\narc, even\nturned {angle(slerp):.0f}°", uk: "<b>slerp</b>\nнайкоротша\nдуга, рівно\nповорот {angle(slerp):.0f}°"}, anchor: slerp_caption, align: center, size: 24, color: [0, 0, 0]}
  - {text: {en: "<b>squad</b>\nsmooth through\nthe keys\nturned {angle(squad):.0f}°", uk: "<b>squad</b>\nплавно\nчерез ключі\nповорот {angle(squad):.0f}°"}, anchor: squad_caption, align: center, size: 24, color: [0, 0, 0]}
  - {text: {en: "<b>nlerp</b>\nslerp's path,\nuneven speed\nturned {angle(nlerp):.0f}°", uk: "<b>nlerp</b>\nшлях slerp,\nнерівно\nповорот {angle(nlerp):.0f}°"}, anchor: nlerp_caption, align: center, size: 24, color: [0, 0, 0]}
  - {text: {en: "<b>euler</b>\nangles lerped:\nanother path\nturned {angle(euler):.0f}°", uk: "<b>euler</b>\nкути лінійно:\nінший шлях\nповорот {angle(euler):.0f}°"}, anchor: euler_caption, align: center, size: 24, color: [0, 0, 0]}
  - {text: {en: "<b>matrix</b>\nentries\nlerped:\nit shrinks!", uk: "<b>matrix</b>\nелементи\nлінійно:\nсплющено!"}, anchor: matrix_caption, align: center, size: 24, color: [0, 0, 0]}
