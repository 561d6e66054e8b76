# Lecture: what "a random rotation" means.
#
# Left: 4 000 arrows (drawn as the dots at their tips) turned by uniformly random
# rotations (scatter's default, Shoemake's method: q = [√(1−u1) sin 2πu2,
# √(1−u1) cos 2πu2, √u1 sin 2πu3, √u1 cos 2πu3] from three uniform numbers). The tips
# cover the sphere evenly: a cap of angular radius ρ about a pole holds the share
# (1 − cos ρ)/2 of them.
#
# Right: 4 000 arrows turned by three Euler angles a, b, c each drawn uniformly from
# [0°, 360°), turned about y, then x, then z (euler_order YXZ). The arrow lies along
# y, so the first angle never moves its tip: the tip is R_z(c) R_x(b) y, whose height
# along z is sin b. Heights sin b of a uniform b crowd ±1: the cap of radius ρ about
# the pole holds the share 2ρ/360°, not (1 − cos ρ)/2, and the density at the pole
# itself is unbounded.
#
# The ring marks that cap (ρ = ring degrees about the pole, the camera looks down at
# it); the caption prints the expected counts in it, from count and ring. With the
# default seed the scene's own generator puts 278 naive tips and 53 uniform ones in
# it (tests/unit/test_lecture_captions.cpp counts them).
#
# Both sets come from the same seed and the same three random numbers per arrow;
# only the map from numbers to rotations differs.
#
# Still: quatray render scenes/lectures/uniform-random.yaml
#
# Knobs: --set count=1000 (arrows in each set, 100 to 5 000; more hide the crowding,
#        the dots then cover both spheres), --set seed=8 (another draw of the same
#        three numbers per arrow, for both sets) and --set ring=20 (the ring's angular
#        radius ρ, 4 to 40 degrees).
format: 1
include: [common/style.yaml]

params:
  count: {value: 4000, min: 100, max: 5000, step: 100, label: "arrows in each set"}
  seed: {value: 7, min: 0, max: 1000000, step: 1, label: "random seed"}
  ring: {value: 12, min: 4, max: 40, step: 1, label: "ring's angular radius (degrees)"}

output: {width: 960, height: 540, samples: 16}
check: {width: 480}

camera: {position: [0, 10.5, 4.2], look_at: [0, 0, 0.45], fov: 35}
background: {top: [0.97, 0.97, 0.99], bottom: [0.83, 0.86, 0.9]}
ambient: 0.25
lights:
  - {type: directional, direction: [-0.5, -1, -1], intensity: 0.8, shadows: false}
  - {type: point, position: [0, 5, 8], intensity: 20, shadows: false}

materials:
  core: {color: [0.93, 0.93, 0.95], specular: 0.2}
  pole: {color: [0.05, 0.05, 0.06]}

shapes:
  dot: {type: mesh, file: tip.obj}      # a small ball 1.5 from the origin, along +y
  triad: {type: axes, length: 0.7, radius: 0.025}
  core: {type: sphere, radius: 1.46}    # hides the far side's dots
  pole_ring: {type: torus, major: "=1.56*sind(ring)", minor: 0.018}   # the cap of radius ring° about the pole (seen from the centre: tips are 1.5 out)

nodes:
  # Each set's node is turned so that its z axis points up: the naive set's poles
  # (its ±z) are then at the top and bottom of the picture.
  - name: uniform
    shape: dot
    material: after
    translate: [-2.3, 0, 0]
    rotate: {axis: [1, 0, 0], angle: -90}
    scatter: {count: $count, seed: $seed, within: [[0, 0, 0], [0, 0, 0]]}
  - name: naive
    shape: dot
    material: ghost
    translate: [2.3, 0, 0]
    rotate: {axis: [1, 0, 0], angle: -90}
    scatter: {count: $count, seed: $seed, within: [[0, 0, 0], [0, 0, 0]], orientation: euler, euler_order: YXZ}
  - {name: uniform_core, shape: core, material: core, translate: [-2.3, 0, 0]}
  - {name: naive_core, shape: core, material: core, translate: [2.3, 0, 0]}
  - {name: uniform_pole, shape: pole_ring, material: pole, translate: [-2.3, "=1.56*cosd(ring)", 0]}
  - {name: naive_pole, shape: pole_ring, material: pole, translate: [2.3, "=1.56*cosd(ring)", 0]}
  - {name: uniform_caption, translate: [-2.5, 0, 1.55]}
  - {name: naive_caption, translate: [2.5, 0, 1.55]}

  # Both sets' own axes (the x, y, z of the caption), turned as they are: z up.
  - name: frame
    shape: triad
    translate: [-0.3, 0, 0.4]
    rotate: {axis: [1, 0, 0], angle: -90}
    children:
      - {name: frame_x, translate: [0.7, 0, 0]}
      - {name: frame_y, translate: [0, 0.7, 0]}
      - {name: frame_z, translate: [0, 0, 0.7]}

labels:
  - {text: {en: "Random rotations: uniform, or naive Euler angles?", uk: "Випадкові повороти: рівномірні чи наївні кути Ейлера?"},
     at: [480, 10], align: center, size: 30, color: [0, 0, 0]}
  - {text: {en: "naive: a, b, c uniform, turned about y, x, z. The arrow lies along y,\nso a never moves its tip; b sets its height, sin b: tips crowd the poles",
            uk: "наївні: a, b, c рівномірні, повороти навколо y, x, z. Стрілка вздовж y,\nтож a не рухає її кінця; b задає висоту sin b: кінці тиснуться до полюсів"},
     at: [480, 56], align: center, size: 24, color: [0.03, 0.03, 0.04]}
  - {text: {en: "<b>uniform</b> (Shoemake)\nin the {ring:.0f}° ring:\n{count*(1-cosd(ring))/2:.0f} of {count:.0f} expected",
            uk: "<b>рівномірні</b> (Шумейк)\nу кільці {ring:.0f}°:\nочікувано {count*(1-cosd(ring))/2:.0f} з {count:.0f}"},
     anchor: uniform_caption, align: center, size: 24, color: [0.22, 0.03, 0.4]}
  - {text: {en: "<b>naive</b> Euler angles\nin the ring: {count*ring/180:.0f} expected,\n{(ring/180)/((1-cosd(ring))/2):.1f}× as dense",
            uk: "<b>наївні</b> кути Ейлера\nу кільці: очікувано {count*ring/180:.0f},\nу {(ring/180)/((1-cosd(ring))/2):.1f} раза щільніше"},
     anchor: naive_caption, align: center, size: 24, color: [0.15, 0.15, 0.17]}
  - {text: "<i>x</i>", anchor: frame_x, offset: [6, -16], size: 24, color: [0.45, 0.02, 0.01]}
  - {text: "<i>y</i>", anchor: frame_y, offset: [8, -20], size: 24, color: [0.02, 0.25, 0.03]}
  - {text: "<i>z</i>", anchor: frame_z, offset: [-22, -10], size: 24, color: [0.01, 0.06, 0.45]}
