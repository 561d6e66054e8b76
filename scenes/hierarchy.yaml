# An articulated arm: each joint turns relative to its parent, so a bone's world
# rotation is the product of the joints above it, q_shoulder q_elbow q_wrist.
# Skeletal animation keeps exactly this per bone: a quaternion, a scale and a
# translation (here the bone's length along its parent's +Y).
format: 1
output: {width: 960, height: 540, samples: 16}
camera: {position: [5, 4, 10], look_at: [0, 2, 0], fov: 38}
background: {top: [0.6, 0.7, 0.85], bottom: [0.92, 0.93, 0.95]}
ambient: 0.12
lights:
  - {type: directional, direction: [-1, -2, -1.2], intensity: 0.9}
  - {type: point, position: [-4, 6, 6], intensity: 25}
materials:
  floor: {color: [0.85, 0.85, 0.85], color2: [0.55, 0.58, 0.65], pattern: checker, scale: 1}
  joint: {color: [0.2, 0.2, 0.22], specular: 0.8, shininess: 96}
  upper: {color: [0.85, 0.3, 0.2], specular: 0.3}
  lower: {color: [0.95, 0.7, 0.2], specular: 0.3}
  hand: {color: [0.25, 0.55, 0.9], specular: 0.3}
shapes:
  bone: {type: cylinder, radius: 0.16, height: 1.0}
  ball: {type: sphere, radius: 0.25}
  pedestal: {type: cylinder, radius: 0.8, height: 0.3}
nodes:
  - {name: floor, shape: plane, material: floor, scale: 2}
  - name: base
    shape: pedestal
    material: joint
    translate: [0, 0.15, 0]
    children:
      - name: shoulder
        translate: [0, 0.15, 0]
        rotate: [{axis: [0, 1, 0], angle: 30}, {axis: [0, 0, 1], angle: 20}]
        children:
          - {name: shoulder_ball, shape: ball, material: joint}
          - {name: upper_arm, shape: bone, material: upper, translate: [0, 1.0, 0], scale: [1, 2, 1]}
          - name: elbow
            translate: [0, 2.0, 0]
            rotate: {axis: [0, 0, 1], angle: 55}
            children:
              - {name: elbow_ball, shape: ball, material: joint}
              - {name: forearm, shape: bone, material: lower, translate: [0, 0.8, 0], scale: [0.85, 1.6, 0.85]}
              - name: wrist
                translate: [0, 1.6, 0]
                rotate: {euler: [-40, 0, 30], order: ZYX}
                children:
                  - {name: wrist_ball, shape: ball, material: joint, scale: 0.8}
                  - {name: palm, shape: box, material: hand, translate: [0, 0.45, 0], scale: [0.6, 0.7, 0.2]}
                  - {name: finger_axes, shape: axes, translate: [0, 0.8, 0], scale: 0.6}
  - name: sun
    translate: [3.2, 3.2, -2.5]
    children:
      - {name: planet_body, shape: sphere, material: upper, scale: 0.6}
      - name: orbit
        rotate: {axis: [0.2, 1, 0], angle: 140}
        children:
          - name: moon
            shape: sphere
            material: hand
            translate: [1.4, 0, 0]
            scale: 0.25
