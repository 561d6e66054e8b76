# A hierarchy in motion: a spinning sun, a planet orbiting it while spinning about
# its own tilted axis, and a moon orbiting the planet. An orbit is a spinning
# parent with a translated child; a child's own spin does not move it.
#   world(moon) = orbit(t) · T(planet) · moon_orbit(t) · T(moon) · spin(t)
# The sun glows through the `emission` material key (a quatray extension).
# quatray animate scenes/solar-system.yaml --gif out/solar-system.gif --width 480 --height 270
format: 1
output: {width: 960, height: 540, samples: 16}
check: {frames: [0, 36, 72]}   # the moments `quatray check` compares with tests/golden
animation: {duration: 6, fps: 24}
camera: {position: [0, 7, 12], look_at: [0, 0, 0], fov: 40}
background: {top: [0.0, 0.0, 0.005], bottom: [0.01, 0.01, 0.03]}
ambient: 0.08
lights:
  - {type: point, position: [0, 0, 0], intensity: 30, color: [1, 0.95, 0.85], shadows: false}   # inside the sun
  - {type: directional, direction: [0, -1, -1], intensity: 0.25, shadows: false}
materials:
  sun: {color: [1.0, 0.8, 0.3], color2: [1.0, 0.6, 0.15], pattern: stripes, scale: 3, diffuse: 0.2, emission: [0.8, 0.55, 0.15]}
  earth: {color: [0.15, 0.4, 0.85], color2: [0.25, 0.7, 0.3], pattern: checker, scale: 3, specular: 0.3}
  moon: {color: [0.75, 0.75, 0.72], color2: [0.45, 0.45, 0.45], pattern: checker, scale: 5}
  orbit: {color: [0.35, 0.35, 0.45], diffuse: 0.5}
shapes:
  sun: {type: sphere, radius: 1.2}
  orbit_ring: {type: torus, major: 5, minor: 0.015}
nodes:
  - name: sun
    shape: sun
    material: sun
    animate: {spin: {axis: [0, 1, 0], speed: 20}}
  - {name: earth_orbit_path, shape: orbit_ring, material: orbit}
  - name: earth_orbit              # a pure group: the orbit is its spin
    animate: {spin: {axis: [0, 1, 0], speed: 60}}
    children:
      - name: earth_place
        translate: [5, 0, 0]
        children:
          - name: earth
            shape: sphere
            material: earth
            scale: 0.6
            rotate: {axis: [0, 0, 1], angle: 23.4}   # axial tilt
            animate: {spin: {axis: [-0.397, 0.918, 0], speed: 180}}
          - {name: earth_axis, shape: arrow, rotate: {axis: [0, 0, 1], angle: 23.4}, translate: [0, 0, 0], scale: [1, 1.0, 1]}
          - name: moon_orbit
            animate: {spin: {axis: [0, 1, 0], speed: 240}}
            children:
              - {name: moon, shape: sphere, material: moon, translate: [1.4, 0, 0], scale: 0.2}
