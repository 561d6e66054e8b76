# Lecture: hierarchies. Each part turns relative to its parent; the world pose of
# a part is the product of the poses above it, parent first.
#
# Left, an arm that waves: a skeleton keeps per bone a quaternion and a translation
# (its offset along the parent bone), exactly as here. The hand's world rotation is
#   q_hand = q_shoulder q_elbow q_wrist
# so bending the elbow carries the wrist and hand, but not the shoulder.
#
# Right, a planet and its moon: the planet sits on an arm that spins about the sun
# (an orbit is a spinning parent with a translated child); the moon's orbit is a
# child of the planet, so it goes round the planet while the planet goes round the sun.
#
# Still:     quatray render scenes/lectures/hierarchy.yaml
# Animation: quatray animate scenes/lectures/hierarchy.yaml --gif out/hierarchy.gif
#
# Knobs: --set shoulder=40 (how far the arm is raised, 0 to 90 degrees about −z),
#        --set elbow=30 (the elbow's bend at rest, 0 to 100 degrees) and
#        --set bend=60 (how much further it bends as the arm swings, 0 to 60 degrees),
#        --set wave=60 (the wrist's wave, ± 0 to 80 degrees),
#        --set orbit=30 (the planet's orbit about the sun, −360 to 360 degrees per
#        second) and --set moon=120 (the moon's orbit about the planet, likewise).
format: 1
include: [common/style.yaml]

params:
  shoulder: {value: 55, min: 0, max: 90, step: 1, label: "shoulder raised by (degrees about −z)"}
  elbow: {value: 60, min: 0, max: 100, step: 1, label: "elbow bent at rest (degrees)"}
  bend: {value: 35, min: 0, max: 60, step: 1, label: "elbow bends further by (degrees)"}
  wave: {value: 35, min: 0, max: 80, step: 1, label: "wrist waves by ± (degrees)"}
  orbit: {value: 60, min: -360, max: 360, step: 5, label: "planet's orbit (degrees per second)"}
  moon: {value: 240, min: -360, max: 360, step: 5, label: "moon's orbit (degrees per second)"}

output: {width: 960, height: 540, samples: 16, time: 0.5}
animation: {duration: 6, fps: 12}
check: {width: 480, frames: [0, 6, 40]}

camera: {position: [1.2, 6.5, 11.5], look_at: [1.0, 2.3, 0], fov: 38}
background: {top: [0.97, 0.97, 0.99], bottom: [0.83, 0.86, 0.9]}
ambient: 0.15
lights:
  - {type: directional, direction: [-1, -2, -1.2], intensity: 0.85, shadows: false}
  - {type: point, position: [-3, 7, 7], intensity: 30, shadows: false}

materials:
  floor: {color: [0.9, 0.9, 0.92], color2: [0.8, 0.82, 0.86], pattern: checker, scale: 1}
  joint: {color: [0.2, 0.2, 0.22], specular: 0.8, shininess: 96}
  # The arm's parts in sand tones: no hue of the legend (red, green, blue are axes).
  upper: {color: [0.8, 0.7, 0.52], specular: 0.3}
  lower: {color: [0.9, 0.82, 0.64], specular: 0.3}
  hand: {color: [0.88, 0.8, 0.62], specular: 0.3}
  sun: {color: [1.0, 0.75, 0.2], emission: [0.55, 0.35, 0.05]}
  planet: {color: [0.2, 0.45, 0.85], color2: [0.3, 0.7, 0.35], pattern: checker, scale: 3, specular: 0.3}
  moon: {color: [0.75, 0.75, 0.72], specular: 0.2}
  orbit: {color: [0.5, 0.52, 0.56]}

shapes:
  bone: {type: cylinder, radius: 0.16, height: 1.0}
  ball: {type: sphere, radius: 0.25}
  pedestal: {type: cylinder, radius: 0.7, height: 0.3}
  finger: {type: cylinder, radius: 0.05, height: 0.4}
  planet_orbit: {type: torus, major: 2.3, minor: 0.012}
  moon_orbit: {type: torus, major: 0.75, minor: 0.01}
  triad: {type: axes, length: 0.9, radius: 0.03}

nodes:
  - {name: floor, shape: plane, material: floor, scale: 2}

  - name: base
    shape: pedestal
    material: joint
    translate: [-2.6, 0.15, 0]
    children:
      - name: shoulder                  # raised sideways, swinging a little
        translate: [0, 0.15, 0]
        animate:
          keys:                         # raised about −z; at the swing 7° more, then 20° about y
            - {time: 0, rotate: {axis: [0, 0, -1], angle: $shoulder}}
            - {time: 1.5, rotate: [{axis: [0, 0, -1], angle: "=shoulder + 7"}, {axis: [0, 1, 0], angle: 20}]}
            - {time: 3, rotate: {axis: [0, 0, -1], angle: $shoulder}}
            - {time: 4.5, rotate: [{axis: [0, 0, -1], angle: "=shoulder + 7"}, {axis: [0, 1, 0], angle: 20}]}
            - {time: 6, rotate: {axis: [0, 0, -1], angle: $shoulder}}
          ease: smooth
        children:
          - {name: shoulder_ball, shape: ball, material: joint}
          - {name: upper_arm, shape: bone, material: upper, translate: [0, 1.0, 0], scale: [1, 2, 1]}
          - name: elbow                 # bone offset 2 along the upper arm; bends and straightens
            translate: [0, 2.0, 0]
            animate:
              keys:
                - {time: 0, rotate: {axis: [0, 0, 1], angle: $elbow}}
                - {time: 1.5, rotate: {axis: [0, 0, 1], angle: "=elbow + bend"}}
                - {time: 3, rotate: {axis: [0, 0, 1], angle: $elbow}}
                - {time: 4.5, rotate: {axis: [0, 0, 1], angle: "=elbow + bend"}}
                - {time: 6, rotate: {axis: [0, 0, 1], angle: $elbow}}
              ease: smooth
            children:
              - {name: elbow_ball, shape: ball, material: joint}
              - {name: forearm, shape: bone, material: lower, translate: [0, 0.8, 0], scale: [0.85, 1.6, 0.85]}
              - name: wrist             # waves: ±wave about the forearm's z, twice a second
                translate: [0, 1.6, 0]
                animate:
                  keys:
                    - {time: 0, rotate: {axis: [0, 0, 1], angle: $wave}}
                    - {time: 0.5, rotate: {axis: [0, 0, 1], angle: "=-wave"}}
                    - {time: 1, rotate: {axis: [0, 0, 1], angle: $wave}}
                    - {time: 1.5, rotate: {axis: [0, 0, 1], angle: "=-wave"}}
                    - {time: 2, rotate: {axis: [0, 0, 1], angle: $wave}}
                    - {time: 2.5, rotate: {axis: [0, 0, 1], angle: "=-wave"}}
                    - {time: 3, rotate: {axis: [0, 0, 1], angle: $wave}}
                    - {time: 3.5, rotate: {axis: [0, 0, 1], angle: "=-wave"}}
                    - {time: 4, rotate: {axis: [0, 0, 1], angle: $wave}}
                    - {time: 4.5, rotate: {axis: [0, 0, 1], angle: "=-wave"}}
                    - {time: 5, rotate: {axis: [0, 0, 1], angle: $wave}}
                    - {time: 5.5, rotate: {axis: [0, 0, 1], angle: "=-wave"}}
                    - {time: 6, rotate: {axis: [0, 0, 1], angle: $wave}}
                  ease: smooth
                children:
                  - {name: wrist_ball, shape: ball, material: joint, scale: 0.8}
                  - {name: palm, shape: box, material: hand, translate: [0, 0.45, 0], scale: [0.6, 0.7, 0.2]}
                  - {shape: finger, material: hand, translate: [-0.22, 0.95, 0]}
                  - {shape: finger, material: hand, translate: [-0.07, 1.0, 0]}
                  - {shape: finger, material: hand, translate: [0.08, 0.98, 0]}
                  - {shape: finger, material: hand, translate: [0.22, 0.92, 0]}
                  - {name: hand_tip, translate: [0, 1.2, 0]}

  - name: solar_system
    translate: [3.4, 2.6, -0.8]
    scale: 1.2
    children:
      - {name: sun, shape: sphere, material: sun, scale: 0.55}
      - {name: planet_path, shape: planet_orbit, material: orbit}
      - name: planet_arm                # the orbit: a spinning parent ...
        animate: {spin: {axis: [0, 1, 0], speed: $orbit}}
        children:
          - name: planet                # ... with a translated child, itself spinning
            translate: [2.3, 0, 0]
            children:
              - {name: planet_ball, shape: sphere, material: planet, scale: 0.32, animate: {spin: {axis: [0, 1, 0], speed: 180}}}
              - {name: moon_path, shape: moon_orbit, material: orbit}
              - name: moon_arm          # the moon's orbit, a child of the planet
                animate: {spin: {axis: [0, 1, 0], speed: $moon}}
                children: [{name: moon, shape: sphere, material: moon, translate: [0.75, 0, 0], scale: 0.1}]

  # The world's axes.
  - name: world
    shape: triad
    translate: [-5.0, 0.01, 0.9]
    children:
      - {name: world_x, translate: [0.9, 0, 0]}
      - {name: world_y, translate: [0, 0.9, 0]}
      - {name: world_z, translate: [0, 0, 0.9]}

labels:
  - {text: {en: "World pose = parent's world pose · local pose", uk: "Світова поза = світова поза батька · локальна поза"}, at: [480, 10], align: center, size: 30, color: [0, 0, 0]}
  - {text: {en: "<i>q</i><sub>hand</sub> = <i>q</i><sub>shoulder</sub> <i>q</i><sub>elbow</sub> <i>q</i><sub>wrist</sub>\n= {q(hand_tip):.3f}",
            uk: "<i>q</i><sub>кисть</sub> = <i>q</i><sub>плече</sub> <i>q</i><sub>лікоть</sub> <i>q</i><sub>зап'ясток</sub>\n= {q(hand_tip):.3f}"},
     at: [30, 60], size: 26, color: [0, 0, 0], font: DejaVu Serif}
  - {text: {en: "moon = sun · planet's orbit\n· planet · moon's orbit", uk: "місяць = сонце · орбіта планети\n· планета · орбіта місяця"}, at: [940, 60], align: right, size: 24, color: [0.03, 0.03, 0.04]}
  - {text: {en: "shoulder", uk: "плече"}, anchor: shoulder, offset: [-24, -14], align: right, size: 24, color: [0.02, 0.02, 0.02]}
  - {text: {en: "elbow", uk: "лікоть"}, anchor: elbow, offset: [14, -8], size: 24, color: [0.02, 0.02, 0.02]}
  - {text: {en: "wrist", uk: "зап'ясток"}, anchor: wrist, offset: [14, -8], size: 24, color: [0.02, 0.02, 0.02]}
  - {text: {en: "sun", uk: "сонце"}, anchor: sun, offset: [0, 46], align: center, size: 24, color: [0.02, 0.02, 0.02]}
  - {text: {en: "planet", uk: "планета"}, anchor: planet, offset: [0, 22], align: center, size: 24, color: [0.02, 0.02, 0.02]}
  - {text: {en: "moon", uk: "місяць"}, anchor: moon, offset: [0, -42], align: center, size: 24, color: [0.02, 0.02, 0.02]}
  - {text: "<i>x</i>", anchor: world_x, offset: [6, -16], size: 24, color: [0.45, 0.02, 0.01]}
  - {text: "<i>y</i>", anchor: world_y, offset: [8, -20], size: 24, color: [0.02, 0.25, 0.03]}
  - {text: "<i>z</i>", anchor: world_z, offset: [6, -4], size: 24, color: [0.01, 0.06, 0.45]}
