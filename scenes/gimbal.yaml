# An animated gimbal: each ring turns about its own axis relative to its parent,
# keyframed and slerped. At 2 s the middle (pitch) ring reaches 90 degrees and the
# outer and inner axes line up: gimbal lock, one degree of freedom lost.
# Animate: quatray animate scenes/gimbal.yaml        (out/gimbal/frame_0000.png ...)
# GIF:     quatray animate scenes/gimbal.yaml --gif out/gimbal.gif --width 480 --height 270
format: 1

output: {width: 960, height: 540, samples: 16}
check: {frames: [0, 24, 48]}   # the moments `quatray check` compares with tests/golden
animation: {duration: 4, fps: 24}

camera:
  position: [6.5, 4.5, 9.5]
  look_at: [0, 2.1, 0]
  fov: 36

background: {top: [0.55, 0.68, 0.88], bottom: [0.95, 0.95, 0.97]}
ambient: 0.12

lights:
  - {type: directional, direction: [-1, -2, -1.5], intensity: 0.9}
  - {type: point, position: [4, 7, 5], intensity: 40, color: [1.0, 0.95, 0.85]}

materials:
  floor: {color: [0.85, 0.85, 0.85], color2: [0.25, 0.27, 0.32], pattern: checker, scale: 0.5, reflect: 0.25}
  yaw:   {color: [0.85, 0.25, 0.2], specular: 0.5, shininess: 64}
  pitch: {color: [0.95, 0.75, 0.2], specular: 0.5, shininess: 64}
  roll:  {color: [0.2, 0.55, 0.9], specular: 0.5, shininess: 64}
  steel: {color: [0.6, 0.62, 0.66], specular: 0.8, shininess: 128, reflect: 0.35}
  arrow: {color: [0.95, 0.95, 0.95], specular: 0.6, shininess: 96}
  globe: {color: [0.95, 0.95, 0.9], color2: [0.15, 0.35, 0.75], pattern: checker, scale: 2, specular: 0.4}

shapes:
  ring_outer:  {type: torus, major: 2.0, minor: 0.07}
  ring_middle: {type: torus, major: 1.7, minor: 0.07}
  ring_inner:  {type: torus, major: 1.4, minor: 0.07}
  pin: {type: cylinder, radius: 0.05, height: 0.34}
  stand: {type: cylinder, radius: 0.08, height: 2.0}
  base: {type: cylinder, radius: 0.7, height: 0.12}
  needle: {type: arrow, length: 2.2, radius: 0.06}

nodes:
  - name: floor
    shape: plane
    material: floor
    scale: 3

  - name: base
    shape: base
    material: steel
    translate: [0, 0.06, 0]
    children:
      - {name: stand, shape: stand, translate: [0, 0.27, 0], scale: [1, 0.21, 1]}

  # The rings start mutually perpendicular: outer in the XY plane, middle in XZ,
  # inner in YZ. Each ring contains its own pivot axis and the next one's.
  - name: gimbal
    translate: [0, 2.6, 0]
    children:
      - name: yaw                       # outer ring: turns about the vertical Y axis
        rotate: {axis: [0, 1, 0], angle: 35}
        animate:
          keys:
            - {time: 0, rotate: {axis: [0, 1, 0], angle: 35}}
            - {time: 2, rotate: {axis: [0, 1, 0], angle: 80}}
            - {time: 4, rotate: {axis: [0, 1, 0], angle: 35}}
          ease: smooth
        material: yaw
        children:
          - {name: yaw_ring, shape: ring_outer, rotate: {matrix: [[1, 0, 0], [0, 0, -1], [0, 1, 0]]}}
          - {name: yaw_pin_bottom, shape: pin, material: steel, translate: [0, -2.0, 0]}
          - {name: yaw_pin_top, shape: pin, material: steel, translate: [0, 2.0, 0]}
          - name: pitch                 # middle ring: turns about the outer ring's X axis
            rotate: {euler: [30, 0, 0]}
            animate:
              keys:
                - {time: 0, rotate: {euler: [0, 0, 0]}}
                - {time: 2, rotate: {euler: [90, 0, 0]}}
                - {time: 4, rotate: {euler: [0, 0, 0]}}
              ease: smooth
            material: pitch
            children:
              - {name: pitch_ring, shape: ring_middle}
              - {name: pitch_pin_left, shape: pin, material: steel, translate: [-1.85, 0, 0], rotate: {axis: [0, 0, 1], angle: 90}}
              - {name: pitch_pin_right, shape: pin, material: steel, translate: [1.85, 0, 0], rotate: {axis: [0, 0, 1], angle: 90}}
              - name: roll              # inner ring: turns about the middle ring's Z axis
                rotate: {quaternion: {w: 0.9762960, x: 0, y: 0, z: 0.2164396}}
                animate:
                  spin: {axis: [0, 0, 1], speed: 90}
                material: roll
                children:
                  - {name: roll_ring, shape: ring_inner, rotate: {quaternion: [0.7071068, 0, 0, 0.7071068]}}
                  - {name: roll_pin_front, shape: pin, material: steel, translate: [0, 0, 1.55], rotate: {axis: [1, 0, 0], angle: 90}}
                  - {name: roll_pin_back, shape: pin, material: steel, translate: [0, 0, -1.55], rotate: {axis: [1, 0, 0], angle: 90}}
                  - {name: needle, shape: needle, material: arrow, translate: [0, -1.1, 0]}
                  - {name: hub, shape: sphere, material: globe, scale: 0.3}

  - name: axes
    shape: axes
    translate: [-3.2, 0.0, 1.6]
    scale: 1.2

  - name: globe
    shape: sphere
    material: globe
    translate: [3.0, 0.75, 1.8]
    scale: 0.75
    rotate: [{axis: [1, 0, 0], angle: 30}, {axis: [0, 1, 0], angle: 20}]
