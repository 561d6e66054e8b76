# Lecture: gimbal lock. Euler angles are three nested rings; quaternions are not.
#
# Left: a gimbal. The outer ring turns about the world's y (yaw), the middle ring
# about the outer ring's x (pitch), the inner ring about the middle ring's z (roll);
# the object inside turns with the inner ring: R = R_y(yaw) R_x(pitch) R_z(roll).
# Its three angles are interpolated one by one from (0°, 0°, 0°) to (90°, 90°, 90°),
# each eased by the smoothstep s(t/3) over three seconds.
# As the middle ring reaches 90° it lies in the outer ring's plane and the roll axis
# lines up with the yaw axis: one degree of freedom is gone. (90°, 90°, 90°) is then
# just 90° about x, the same as (0°, 90°, 0°), since R_x(90°) R_z(b) = R_y(−b) R_x(90°).
#
# The ring colours are the axes they turn about: yaw green (y), pitch red (x), roll blue
# (z), as in every lecture figure (common/style.yaml); the object is the orange wing.
#
# Right: the same object slerped between the same two orientations, identity and
# 90° about x: one steady turn about one axis, no rings, no lock.
#
# Still (the locked end, t = 3 s): quatray render scenes/lectures/gimbal-lock.yaml
# Animation: quatray animate scenes/lectures/gimbal-lock.yaml --gif out/gimbal-lock.gif
#
# Knobs: the end angles, each −180 to 180 degrees: --set yaw=45, --set pitch=60 (away
#        from ±90° the rings do not lock, and the end pose is no longer a turn about
#        x alone), --set roll=30.
format: 1
include: [common/style.yaml]

params:
  yaw: {value: 90, min: -180, max: 180, step: 1, label: "yaw at the end (degrees about y)"}
  pitch: {value: 90, min: -180, max: 180, step: 1, label: "pitch at the end (degrees about x)"}
  roll: {value: 90, min: -180, max: 180, step: 1, label: "roll at the end (degrees about z)"}

output: {width: 960, height: 540, samples: 16, time: 3}
animation: {duration: 4, fps: 12}
check: {width: 480, frames: [0, 18, 36]}

camera: {position: [4.5, 4.4, 12], look_at: [0.1, 1.9, 0], fov: 36}
ambient: 0.18
lights:
  - {type: directional, direction: [-1, -2, -1.5], intensity: 0.9}
  - {type: point, position: [2, 7, 7], intensity: 30, shadows: false}

materials:
  floor: {color: [0.9, 0.9, 0.92], color2: [0.8, 0.82, 0.86], pattern: checker, scale: 1}
  yaw: {color: [0.08, 0.55, 0.12], specular: 0.5, shininess: 64}     # about y: axis_y's green
  pitch: {color: [0.8, 0.08, 0.06], specular: 0.5, shininess: 64}    # about x: axis_x's red
  roll: {color: [0.06, 0.2, 0.85], specular: 0.5, shininess: 64}     # about z: axis_z's blue
  steel: {color: [0.6, 0.62, 0.66], specular: 0.8, shininess: 128}
  body: {color: [0.95, 0.45, 0.03], specular: 0.5, shininess: 64}   # the object: style's before

shapes:
  ring_outer: {type: torus, major: 2.0, minor: 0.07}
  ring_middle: {type: torus, major: 1.7, minor: 0.07}
  ring_inner: {type: torus, major: 1.4, minor: 0.07}
  pin: {type: cylinder, radius: 0.05, height: 0.34}
  stand: {type: cylinder, radius: 0.06, height: 1}
  frame: {type: axes, length: 1.05, radius: 0.05}
  wing: {type: box, size: [1.5, 0.06, 0.35]}

nodes:
  - {name: floor, shape: plane, material: floor, scale: 2}

  - name: gimbal
    translate: [-2.9, 2.5, 0]
    children:
      - {name: stand, shape: stand, material: steel, translate: [0, -1.25, 0], scale: [1, 0.5, 1]}
      - name: yaw                     # outer ring, in the xy plane: turns about y
        material: yaw
        rotate: {axis: [0, 1, 0], angle: "=yaw*smoothstep(t/3)"}
        children:
          - {shape: ring_outer, rotate: {axis: [1, 0, 0], angle: 90}}
          - {shape: pin, material: steel, translate: [0, 2.0, 0]}
          - {shape: pin, material: steel, translate: [0, -2.0, 0]}
          - name: pitch               # middle ring, in the xz plane: turns about x
            material: pitch
            rotate: {axis: [1, 0, 0], angle: "=pitch*smoothstep(t/3)"}
            children:
              - {shape: ring_middle}
              - {shape: pin, material: steel, translate: [1.85, 0, 0], rotate: {axis: [0, 0, 1], angle: 90}}
              - {shape: pin, material: steel, translate: [-1.85, 0, 0], rotate: {axis: [0, 0, 1], angle: 90}}
              - name: roll            # inner ring, in the yz plane: turns about z
                material: roll
                rotate: {axis: [0, 0, 1], angle: "=roll*smoothstep(t/3)"}
                children:
                  - {shape: ring_inner, rotate: {axis: [0, 0, 1], angle: 90}}
                  - {shape: pin, material: steel, translate: [0, 0, 1.55], rotate: {axis: [1, 0, 0], angle: 90}}
                  - {shape: pin, material: steel, translate: [0, 0, -1.55], rotate: {axis: [1, 0, 0], angle: 90}}
                  - {name: euler_object, material: body, children: [{shape: frame}, {shape: wing}]}

  # The same object, slerped from identity to the orientation the gimbal ends in,
  # R_y(yaw) R_x(pitch) R_z(roll): roll first, then pitch, then yaw (at the defaults,
  # 90° about x).
  - name: slerped
    translate: [3.3, 2.5, 0]
    animate:
      keys:
        - {time: 0, rotate: {quaternion: [1, 0, 0, 0]}}
        - {time: 3, rotate: &end [{axis: [0, 0, 1], angle: $roll}, {axis: [1, 0, 0], angle: $pitch}, {axis: [0, 1, 0], angle: $yaw}]}
      ease: smooth
    children:
      - material: body
        children: [{shape: frame}, {shape: wing}, {name: x_tip, translate: [1.05, 0, 0]},
                   {name: y_tip, translate: [0, 1.05, 0]}, {name: z_tip, translate: [0, 0, 1.05]}]
  - {name: slerp_end, rotate: *end}          # that orientation, still: its axis and angle for the caption
  - {name: slerp_stand, shape: stand, material: steel, translate: [3.3, 0.75, 0], scale: [1, 1.5, 1]}

  - {name: left_caption, translate: [-2.9, 0, 2.2]}
  - {name: right_caption, translate: [3.3, 0, 0.9]}

labels:
  - {text: {en: "Gimbal lock at pitch 90°", uk: "Блокування кардана при тангажі 90°"},
     at: [480, 8], align: center, size: 32, color: [0, 0, 0]}
  - {text: {en: "(90°, 90°, 90°) is the same orientation as (0°, 90°, 0°):\n<i>R</i><sub><i>x</i></sub>(90°) <i>R</i><sub><i>z</i></sub>(<i>b</i>) = <i>R</i><sub><i>y</i></sub>(−<i>b</i>) <i>R</i><sub><i>x</i></sub>(90°)",
            uk: "(90°, 90°, 90°) — та сама орієнтація, що й (0°, 90°, 0°):\n<i>R</i><sub><i>x</i></sub>(90°) <i>R</i><sub><i>z</i></sub>(<i>b</i>) = <i>R</i><sub><i>y</i></sub>(−<i>b</i>) <i>R</i><sub><i>x</i></sub>(90°)"},
     at: [940, 56], align: right, size: 24, color: [0.03, 0.03, 0.04], font: DejaVu Serif}
  - {text: {en: "rings about", uk: "кільця:"}, at: [16, 190], size: 24, color: [0, 0, 0]}
  - {text: {en: "yaw: <i>y</i>", uk: "рискання: <i>y</i>"}, at: [16, 222], size: 24, color: [0.02, 0.25, 0.03]}
  - {text: {en: "pitch: <i>x</i>", uk: "тангаж: <i>x</i>"}, at: [16, 254], size: 24, color: [0.45, 0.02, 0.01]}
  - {text: {en: "roll: <i>z</i>", uk: "крен: <i>z</i>"}, at: [16, 286], size: 24, color: [0.01, 0.06, 0.45]}
  - {text: "<i>x</i>", anchor: x_tip, offset: [6, -16], size: 26, color: [0.45, 0.02, 0.01], font: DejaVu Serif}
  - {text: "<i>y</i>", anchor: y_tip, offset: [16, -46], size: 26, color: [0.02, 0.25, 0.03], font: DejaVu Serif}
  - {text: "<i>z</i>", anchor: z_tip, offset: [-24, -6], size: 26, color: [0.01, 0.06, 0.45], font: DejaVu Serif}
  - {text: {en: "Euler angles lerped\n(0°, 0°, 0°) → ({yaw:.0f}°, {pitch:.0f}°, {roll:.0f}°)", uk: "кути Ейлера, лінійно\n(0°, 0°, 0°) → ({yaw:.0f}°, {pitch:.0f}°, {roll:.0f}°)"}, anchor: left_caption,
     align: center, size: 24, color: [0, 0, 0]}
  - {text: {en: "slerp: one turn of {angle(slerp_end):.0f}°\nabout {axis(slerp_end):.2f}, now at {angle(slerped):.0f}°", uk: "slerp: один поворот на {angle(slerp_end):.0f}°\nнавколо {axis(slerp_end):.2f}, зараз {angle(slerped):.0f}°"}, anchor: right_caption,
     align: center, size: 24, color: [0, 0, 0]}
