# Lecture: what "a random rotation" means.
#
# Left: 4 000 arrows (drawn as the dots at their tips) turned by uniformly random rotations (scatter's default,
# Shoemake's method: q = [√(1−u1) sin 2πu2, √(1−u1) cos 2πu2, √u1 sin 2πu3,
# √u1 cos 2πu3] from three uniform numbers). The tips cover the sphere evenly.
#
# Right: 4 000 arrows turned by three Euler angles each drawn uniformly from
# [0°, 360°) (about y, then x, then z). That is not uniform over the rotations:
# the tips crowd the poles (the camera looks down at the top one, marked), twice as densely as they should,
# because equal steps of the middle angle cover less and less of the sphere towards
# the poles, where the other two angles turn about (nearly) the same axis.
#
# Both sets come from the same seed and the same three random numbers per arrow;
# only the map from numbers to rotations differs.
#
# Still: quatray render scenes/lectures/uniform-random.yaml
#
# Knobs: --set count=1000 (arrows in each set, 100 to 5 000; more hide the crowding,
#        the dots then cover both spheres) and
#        --set seed=8 (another draw of the same three numbers per arrow, for both sets).
format: 1

params:
  count: {value: 4000, min: 100, max: 5000, step: 100, label: "arrows in each set"}
  seed: {value: 7, min: 0, max: 1000000, step: 1, label: "random seed"}

output: {width: 960, height: 540, samples: 16}
check: {width: 480}

camera: {position: [0, 10.5, 4.2], look_at: [0, 0, 0.25], fov: 30}
background: {top: [0.97, 0.97, 0.99], bottom: [0.83, 0.86, 0.9]}
ambient: 0.25
lights:
  - {type: directional, direction: [-0.5, -1, -1], intensity: 0.8, shadows: false}
  - {type: point, position: [0, 5, 8], intensity: 20, shadows: false}

materials:
  uniform: {color: [0.15, 0.45, 0.85], specular: 0.4}
  naive: {color: [0.85, 0.25, 0.15], specular: 0.4}
  core: {color: [0.93, 0.93, 0.95], specular: 0.2}
  pole: {color: [0.05, 0.05, 0.06]}

shapes:
  dot: {type: mesh, file: tip.obj}      # a small ball 1.5 from the origin, along +y
  core: {type: sphere, radius: 1.46}    # hides the far side's dots
  pole_ring: {type: torus, major: 0.32, minor: 0.018}   # marks the north pole

nodes:
  # Each set's node is turned so that its z axis points up: the naive set's poles
  # (its ±z) are then at the top and bottom of the picture.
  - name: uniform
    shape: dot
    material: uniform
    translate: [-2.3, 0, 0]
    rotate: {axis: [1, 0, 0], angle: -90}
    scatter: {count: $count, seed: $seed, within: [[0, 0, 0], [0, 0, 0]]}
  - name: naive
    shape: dot
    material: naive
    translate: [2.3, 0, 0]
    rotate: {axis: [1, 0, 0], angle: -90}
    scatter: {count: $count, seed: $seed, within: [[0, 0, 0], [0, 0, 0]], orientation: euler, euler_order: YXZ}
  - {name: uniform_core, shape: core, material: core, translate: [-2.3, 0, 0]}
  - {name: naive_core, shape: core, material: core, translate: [2.3, 0, 0]}
  - {name: uniform_pole, shape: pole_ring, material: pole, translate: [-2.3, 1.52, 0]}
  - {name: naive_pole, shape: pole_ring, material: pole, translate: [2.3, 1.52, 0]}
  - {name: uniform_caption, translate: [-2.3, 0, 1.75]}
  - {name: naive_caption, translate: [2.3, 0, 1.75]}

labels:
  - {text: "Random rotations: uniform, or naive Euler angles?", at: [480, 14], align: center, size: 30, color: [0, 0, 0]}
  - {text: "<b>uniform</b> (Shoemake)\ntips cover the sphere evenly", anchor: uniform_caption, align: center, size: 19, color: [0.0, 0.05, 0.3]}
  - {text: "<b>naive</b>: three angles uniform in [0°, 360°)\ntips crowd the poles", anchor: naive_caption, align: center, size: 19, color: [0.3, 0.03, 0.01]}
  - {text: "pole (ringed)", anchor: uniform_pole, align: center, offset: [0, -118], size: 16, color: [0.05, 0.05, 0.06]}
  - {text: "pole (ringed)", anchor: naive_pole, align: center, offset: [0, -118], size: 16, color: [0.05, 0.05, 0.06]}
